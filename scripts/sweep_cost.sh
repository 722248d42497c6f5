#!/usr/bin/env bash
# The sweep runner's own cost in instructions, which a shared machine does not disturb:
#   bash scripts/sweep_cost.sh [N]        (N paper-sim slider tasks, default 4; needs valgrind)
# Counts, with callgrind, every instruction of `forcebench sweep` on N AHI tasks at -j 1
# (expansion, validation, the pool, its worker, the summary) and of `forcebench run` on the
# same N resolved scenarios in one process, and prints the difference per task and as a share
# of the run. A forked worker's profile starts with the parent's counts at the fork; dumping
# it at the first task (--dump-before) puts those into part 1, which is left out.
set -euo pipefail
cd "$(dirname "$0")/.."
n="${1:-4}"
exe="${FORCEBENCH:-$PWD/build/forcebench}"  # another build to compare
command -v valgrind >/dev/null || { echo "sweep_cost.sh: needs valgrind" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/cost.json" <<EOF
{"schema_version": 1, "name": "cost",
 "base": [{"file": "$PWD/scenarios/paper-sim/plane.json", "only": ["*-ahi-0.05"]}],
 "axes": [{"name": "sigma", "pointer": "/control/controller/sigma",
           "range": {"from": 0.01, "to": 0.08, "steps": $n}}]}
EOF
"$exe" sweep "$tmp/cost.json" --no-run -q --out "$tmp/out" >/dev/null
mkdir "$tmp/scenarios"
python3 - "$tmp/out/cost/tasks.jsonl" "$tmp/scenarios" <<'EOF'
import json, sys
for i, line in enumerate(open(sys.argv[1])):
    json.dump(json.loads(line)["scenario"], open("%s/task%03d.json" % (sys.argv[2], i), "w"))
EOF
# The binary is hashed once per sweep; warm the file cache so both runs read it alike.
cat "$exe" >/dev/null
valgrind --tool=callgrind --callgrind-out-file="$tmp/sweep.%p" \
  --dump-before='fb::RunTaskHere*' \
  "$exe" sweep "$tmp/cost.json" -j 1 --force -q --out "$tmp/out" 2>"$tmp/sweep.err"
valgrind --tool=callgrind --callgrind-out-file="$tmp/run.%p" \
  "$exe" run "$tmp/scenarios" -q --out "$tmp/runs" >/dev/null 2>"$tmp/run.err"
total() { cat "$@" | awk '/^summary:/ {s += $2} END {printf "%.0f\n", s}'; }
sweep=$(total $(ls "$tmp"/sweep.* | grep -v '\.1$'))
run=$(total "$tmp"/run.*)
awk -v s="$sweep" -v r="$run" -v n="$n" 'BEGIN {
  printf "forcebench run, %d tasks in one process:  %.4g instructions (%.4g per task)\n", n, r, r / n
  printf "forcebench sweep -j 1, the same tasks:      %.4g instructions\n", s
  printf "runner cost per task: %.4g instructions = %.2f %% of a run\n", (s - r) / n, 100 * (s - r) / r
}'
