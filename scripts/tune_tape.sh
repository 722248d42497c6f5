#!/usr/bin/env bash
# The paper's experiment claims, searched (README, "The paper's experiments"): tunes DAHI exp
# and recip on the steel tape with forcebench tune (scenarios/tune/tape-*.json: trained on the
# clamped and elastic supports, validated on the moving one), copies the results to
# scenarios/presets/, then runs the whole paper-exp suite at its full 50 s with the tuned DAHI
# values and checks scenarios/paper-exp/claims.json on it. Prints each step's wall time.
# Usage: bash scripts/tune_tape.sh [OUT] [JOBS]   (default results/tape-tune, 2). It runs at
# nice 10; rerunning reuses every finished evaluation run.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-results/tape-tune}
JOBS=${2:-2}
FB=build/forcebench
mkdir -p "$OUT" scenarios/presets
step() { local t0=$SECONDS; "$@"; echo "== $(( SECONDS - t0 )) s wall: $*" >&2; }
for mode in exp recip; do
  step nice -n 10 "$FB" tune "scenarios/tune/tape-$mode.json" --out "$OUT" -j "$JOBS" \
    --write-preset "scenarios/presets/tape-tuned-dahi-$mode.preset.json"
done
# The tuned values, as --set overrides of the suite's DAHI runs of each mode.
sets() {
  python3 -c "import json,sys; v=json.load(open(sys.argv[1]))['values']; \
print(' '.join('--set /control/controller/%s=%r' % (k, v[k]) for k in ('alpha_per_N','beta_s_per_N')))" "$1"
}
SUITE="$OUT/suite"
step nice -n 10 "$FB" run scenarios/paper-exp --only '*-hi' --only '*-ahi-*' --out "$SUITE" -q \
  --no-key-frames
for mode in exp recip; do
  # shellcheck disable=SC2046
  step nice -n 10 "$FB" run scenarios/paper-exp --only "*-dahi-$mode" --out "$SUITE" -q \
    --no-key-frames $(sets "$OUT/tape-$mode/preset.json")
done
"$FB" check "$SUITE" --claims scenarios/paper-exp/claims.json --markdown "$OUT/claims.md" || true
