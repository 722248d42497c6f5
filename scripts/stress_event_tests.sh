#!/usr/bin/env bash
# Runs the tests that signal, kill or race other processes N times in a row (default 20) while
# busy loops load the CPU (LOADS of them, default one per core), and reports each failure. These
# tests wait for events (a run started, a file appeared), never for a clock, so they must pass
# every time.
#
# usage: [LOADS=K] scripts/stress_event_tests.sh [N] [BUILD]   (defaults: 20, build)
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-20}
build=${2:-build}
tests=(
  "tune_test:Tune.SigintStopsWithOneLineAndNothingFinal"
  "signal_test:*"
  "sweep_run_test:SweepLocal.ResumeAfterSigkillGivesAByteIdenticalSummary"
  "shared_output_test:*"
)
for t in "${tests[@]}"; do
  [ -x "$build/tests/${t%%:*}" ] || { echo "stress: $build/tests/${t%%:*} not built" >&2; exit 2; }
done

load=()
for _ in $(seq "${LOADS:-$(nproc)}"); do
  (while :; do :; done) &
  load+=($!)
done
trap 'kill "${load[@]}" 2>/dev/null' EXIT

log=$(mktemp -d)
failures=0
for i in $(seq "$n"); do
  for t in "${tests[@]}"; do
    bin=${t%%:*} filter=${t#*:}
    if ! "$build/tests/$bin" --gtest_filter="$filter" --gtest_brief=1 >"$log/out" 2>&1; then
      failures=$((failures + 1))
      echo "stress: round $i: $bin --gtest_filter=$filter FAILED:"
      sed 's/^/  /' "$log/out"
    fi
  done
  echo "stress: round $i of $n done, $failures failure(s) so far"
done
rm -rf "$log"
echo "stress: $((n * ${#tests[@]})) test runs under ${#load[@]} busy loop(s), $failures failed"
[ "$failures" -eq 0 ]
