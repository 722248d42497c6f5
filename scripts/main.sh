#!/usr/bin/env bash
# The main job: install what is missing, build, run the paper's scenario suites and print
# their summary tables. Results land in results/<run>/, each with its key frames and
# contact_sheet.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
# A build without off-screen rendering runs every suite without key frames, and says so once.
KEY=()
if build/forcebench --version | grep -q "rendering: none"; then
  echo "note: this build has no off-screen rendering (OSMesa): no key frames are written"
  KEY=(--no-key-frames)
fi
echo
echo "== paper simulation suite (paper §IV): slider on the spring plate =="
build/forcebench run scenarios/paper-sim/ --out results "${KEY[@]}"
echo
echo "== the same suite on the 2-DOF arm =="
build/forcebench run scenarios/arm-sim/ --out results "${KEY[@]}"
echo
echo "== arm vs slider (true force): Δ = arm − slider, in % of the slider =="
build/forcebench compare results results --prefix sim-slider- sim-arm-
echo
echo "== paper experiment suite (paper §V): the arm on the steel tape, f_d = 3 N, 50 s each =="
build/forcebench run scenarios/paper-exp/ --out results "${KEY[@]}"
echo "The paper gives no α, β for its experiment: the suite's DAHI runs use the paper-exp"
echo "presets, derived by a rule from the simulation presets (docs/concepts/controllers.md)."
echo "Presets tuned on the tape ship as tape-tuned; to run them:"
echo "  build/forcebench run scenarios/paper-exp/ --only '*-dahi-*'" \
  "--set /control/controller/preset=tape-tuned --out results/tape-tuned"
echo "and their results beside these are in docs/paper/experiment.md."
echo
echo "== how the paper fared: its claims on these runs (scripts/claims_verdict.sh) =="
bash scripts/claims_verdict.sh results
echo
echo "== key frames: results/<run>/key_frames/<moment>.png and results/<run>/contact_sheet.png =="
n=$(find results -mindepth 2 -maxdepth 2 -name contact_sheet.png | wc -l)
if [ "$n" -gt 0 ]; then
  echo "$n contact sheets, e.g. results/sim-slider-plane-dahi-exp/contact_sheet.png," \
    "results/sim-arm-sine-dahi-exp/contact_sheet.png, results/exp-clamped-dahi-exp/contact_sheet.png"
else
  echo "no contact sheets (see the note above)"
fi
