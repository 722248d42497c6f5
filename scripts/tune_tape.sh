#!/usr/bin/env bash
# The paper's experiment claims, searched (docs/paper/experiment.md): tunes DAHI exp
# and recip on the steel tape with forcebench tune (scenarios/tune/tape-*.json: trained on the
# clamped and elastic supports, validated on the moving one) and writes the results as the
# preset files scenarios/presets/tape-tuned-dahi-{exp,recip}.preset.json (preset "tape-tuned");
# then runs the suite's DAHI runs at its full 50 s with that preset and evaluates
# scenarios/paper-exp/claims.json with them (scripts/tape_claims.py; HI and AHI, which are not
# tuned, from the committed baseline). Prints each step's wall time.
# Usage: bash scripts/tune_tape.sh [OUT] [JOBS]   (default results/tape-tune, 2). Runs at
# nice 10; rerunning reuses every finished evaluation run.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-results/tape-tune}
JOBS=${2:-2}
FB=build/forcebench
mkdir -p "$OUT"
step() { local t0=$SECONDS; "$@"; echo "== $((SECONDS - t0)) s wall: $*" >&2; }
for mode in exp recip; do
  step nice -n 10 "$FB" tune "scenarios/tune/tape-$mode.json" --out "$OUT" -j "$JOBS" \
    --write-preset "scenarios/presets/tape-tuned-dahi-$mode.preset.json"
done
# Both modes side by side (one process each).
for mode in exp recip; do
  step nice -n 10 "$FB" run scenarios/paper-exp --only "*-dahi-$mode" --out "$OUT/suite" -q \
    --no-key-frames --set /control/controller/preset=tape-tuned &
done
wait
python3 scripts/tape_claims.py "$OUT/suite"
