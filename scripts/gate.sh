#!/usr/bin/env bash
# The regression gate forcebench runs on itself in CI: simulate the three suites, then check
# them against the committed baselines (scenarios/baselines/) and the claims files next to each
# suite. Writes OUT/results/<run>/ and the report folder OUT/report/: junit.xml, summary.md and
# index.html with force and σ plots and a copy of the checked runs' contact sheets, so that the
# folder alone is the CI artifact. Exit code: that of forcebench check (0 pass, 1 a regression or
# a run made from other inputs than its baseline's, 2 bad input). ctest runs it as the test
# "gate".
#
# usage: scripts/gate.sh [FORCEBENCH] [OUT]   (defaults: build/forcebench, build/gate)
set -euo pipefail
cd "$(dirname "$0")/.."
fb=$(realpath "${1:-build/forcebench}")
out=${2:-build/gate}
rm -rf "$out/results" "$out/report"
mkdir -p "$out/results" "$out/report"

suites=(paper-sim arm-sim paper-exp)
t0=$(date +%s)
for s in "${suites[@]}"; do
  # A run that diverges makes run exit 1; the check then reports the changed outcome.
  rc=0
  "$fb" run "scenarios/$s/" --out "$out/results" -q >"$out/report/$s-summary.txt" || rc=$?
  if [ "$rc" -eq 2 ]; then exit 2; fi
done
echo "gate: 54 runs in $(( $(date +%s) - t0 )) s"

# The plots are for the reviewer, not part of the verdict: skipped without matplotlib. Debian's
# python3 (which has python3-matplotlib) even when another python3 comes first on PATH.
py=/usr/bin/python3
[ -x "$py" ] || py=python3
figures=()
plot() {  # OUT_NAME TITLE PATTERN [plot_runs.py options]
  local name=$1 title=$2 pattern=$3
  shift 3
  # shellcheck disable=SC2086
  if "$py" scripts/plot_runs.py "$out/report/$name.png" $out/results/$pattern --title "$title" \
      "$@" 2>/dev/null; then
    figures+=(--figure "$out/report/$name.png")
  fi
}
if "$py" -c "import matplotlib" 2>/dev/null; then
  plot paper-sim-plane-contact "paper-sim: slider, plane, contact stage" "sim-slider-plane-*" --t1 1
  plot paper-sim-sine "paper-sim: slider, sine surface" "sim-slider-sine-*"
  plot arm-sim-sine "arm-sim: arm, sine surface" "sim-arm-sine-*"
  plot paper-exp-clamped "paper-exp: arm on the clamped tape" "exp-clamped-*"
  plot paper-exp-moving-elastic "paper-exp: arm on the tape, moving elastic support" \
    "exp-moving-elastic-*"
fi

args=()
for s in "${suites[@]}"; do
  args+=(--baseline "scenarios/baselines/$s.baseline.json" --claims "scenarios/$s/claims.json")
done
"$fb" check "$out/results" "${args[@]}" --brief --junit "$out/report/junit.xml" \
  --markdown "$out/report/summary.md" --html "$out/report" "${figures[@]}"
