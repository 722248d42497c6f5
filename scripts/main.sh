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
# How the paper fared: each suite's claims file on the runs above. The check's table is cut
# before its last column (the reason, which the docs page gives in full).
claims_verdict() {  # SUITE PAGE
  local out rc=0
  out=$(build/forcebench check results --claims "scenarios/$1/claims.json" --brief) || rc=$?
  if [ "$rc" -eq 2 ]; then
    echo "$out"
    exit 2
  fi
  local passed failed xfail
  passed=$(sed -n 's/^\([0-9]*\) passed, [0-9]* failed$/\1/p' <<<"$out")
  failed=$(sed -n 's/^[0-9]* passed, \([0-9]*\) failed$/\1/p' <<<"$out")
  xfail=$(grep -o '[0-9]* expected failure' <<<"$out" | grep -o '^[0-9]*' || echo 0)
  echo "$1: $passed of $((passed + failed + xfail)) claims hold, $xfail expected to fail," \
    "$failed failed (docs/paper/$2)"
  awk -v page="docs/paper/$2" '
    function trim(s) { sub(/ +$/, "", s); return s }
    /^claims / { on = 1; next }
    on && /^claim / { v = index($0, "verdict"); a = index($0, "values");
                      st = index($0, "statement"); n = index($0, "note"); next }
    on && /^$/ { on = 0; next }
    on { printf "  %s %s: %s: %s; see %s\n", trim(substr($0, v, a - v)), trim(substr($0, 1, v - 1)),
                trim(substr($0, st, n - st)), trim(substr($0, a, st - a)), page }' <<<"$out"
}
echo "== how the paper fared: its claims on these runs (forcebench check results --claims" \
  "scenarios/<suite>/claims.json) =="
claims_verdict paper-sim simulation.md
claims_verdict arm-sim arm.md
claims_verdict paper-exp experiment.md
echo
echo "== key frames: results/<run>/key_frames/<moment>.png and results/<run>/contact_sheet.png =="
n=$(find results -mindepth 2 -maxdepth 2 -name contact_sheet.png | wc -l)
if [ "$n" -gt 0 ]; then
  echo "$n contact sheets, e.g. results/sim-slider-plane-dahi-exp/contact_sheet.png," \
    "results/sim-arm-sine-dahi-exp/contact_sheet.png, results/exp-clamped-dahi-exp/contact_sheet.png"
else
  echo "no contact sheets (see the note above)"
fi
