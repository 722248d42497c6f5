#!/usr/bin/env bash
# scripts/claims_verdict.sh (the main job's "how the paper fared") on the gate's runs: one line
# per suite with nothing failed, one xfail line per claim its claims file expects to fail, each
# naming a docs page and a heading that exist.
#
# usage: tests/claims_verdict_test.sh FORCEBENCH RESULTS
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(FORCEBENCH="$1" bash scripts/claims_verdict.sh "$2")
echo "$out"
fail() { echo "claims_verdict_test: $*" >&2; exit 1; }
for suite in paper-sim arm-sim paper-exp; do
  line=$(grep "^$suite: " <<<"$out") || fail "no line for $suite"
  [[ $line =~ ^$suite:\ ([0-9]+)\ of\ ([0-9]+)\ claims\ hold,\ ([0-9]+)\ expected\ to\ fail,\ 0\ failed\ \(docs/paper/[a-z]+\.md\)$ ]] ||
    fail "unexpected line: $line"
  want=$(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); \
print(sum(1 for c in d['claims'] if c.get('expected_to_fail')))" "scenarios/$suite/claims.json")
  [ "${BASH_REMATCH[3]}" -ge "$want" ] || fail "$suite: ${BASH_REMATCH[3]} expected failures, the file marks $want"
done
xfails=$(grep -c '^  xfail ' <<<"$out" || true)
total=0
for n in $(sed -n 's/^.*claims hold, \([0-9]*\) expected to fail.*$/\1/p' <<<"$out"); do
  total=$((total + n))
done
[ "$xfails" -eq "$total" ] || fail "$xfails xfail lines for $total expected failures"
while read -r page; do
  file=${page%%#*} anchor=${page#*#}
  [ -f "$file" ] || fail "$file does not exist"
  grep -q "^## What does not reproduce, and why$" "$file" || fail "$file has no #$anchor"
done < <(grep -o 'see docs/paper/[a-z]*\.md#[a-z-]*' <<<"$out" | sed 's/^see //' | sort -u)
echo "claims_verdict_test: passed"
