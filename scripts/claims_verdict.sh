#!/usr/bin/env bash
# How the paper fared: each suite's claims file checked on a results folder, one line per suite
# (how many claims hold, how many are expected to fail, how many failed, and the docs page that
# explains them), then one line per claim that is not a plain pass. The main job prints it.
#
# usage: scripts/claims_verdict.sh [RESULTS]   (default: results; FORCEBENCH names the binary)
set -euo pipefail
cd "$(dirname "$0")/.."
results=${1:-results}
fb=${FORCEBENCH:-build/forcebench}

verdict() {  # SUITE PAGE
  local out rc=0 page="docs/paper/$2#what-does-not-reproduce-and-why"
  out=$("$fb" check "$results" --claims "scenarios/$1/claims.json" --brief) || rc=$?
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
  # The check's claims table, its columns found by their headers; the note column is left out
  # (the docs page gives each reason in full).
  awk -v page="$page" '
    function trim(s) { sub(/ +$/, "", s); return s }
    /^claims / { on = 1; next }
    on && /^claim / { v = index($0, "verdict"); a = index($0, "values");
                      st = index($0, "statement"); n = index($0, "note"); next }
    on && /^$/ { on = 0; next }
    on { printf "  %s %s: %s: %s; see %s\n", trim(substr($0, v, a - v)), trim(substr($0, 1, v - 1)),
                trim(substr($0, st, n - st)), trim(substr($0, a, st - a)), page }' <<<"$out"
}
verdict paper-sim simulation.md
verdict arm-sim arm.md
verdict paper-exp experiment.md
