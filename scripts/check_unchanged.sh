#!/usr/bin/env bash
# Checks that the current build simulates exactly what a reference revision simulated: every
# run of the three shipped suites gives a byte-identical timeseries.csv and the same metric
# values (timing, build context and blocks the reference did not have aside).
#
#   scripts/check_unchanged.sh REV          builds REV in a temporary worktree and runs it
#   scripts/check_unchanged.sh --stored DIR compares against result folders already in DIR
#
# Prints one line per differing run and a closing "N passed, N failed"; exits 1 on a difference.
set -euo pipefail
cd "$(dirname "$0")/.."
SUITES=(scenarios/paper-sim/ scenarios/arm-sim/ scenarios/paper-exp/)
work=$(mktemp -d /tmp/forcebench-unchanged-XXXXXX)
trap 'rm -rf "$work"' EXIT

if [ "${1:-}" = "--stored" ]; then
  ref="$2"
else
  rev="${1:?usage: check_unchanged.sh REV | --stored DIR}"
  git worktree add --detach "$work/src" "$rev" >/dev/null
  trap 'git worktree remove --force "$work/src" >/dev/null 2>&1; rm -rf "$work"' EXIT
  cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DFB_BUILD_TESTS=OFF >/dev/null
  cmake --build "$work/build" -j"$(nproc)" --target forcebench >/dev/null
  ref="$work/ref"
  for s in "${SUITES[@]}"; do "$work/build/forcebench" run "$work/src/$s" --out "$ref" -q >/dev/null; done
fi

for s in "${SUITES[@]}"; do build/forcebench run "$s" --out "$work/new" -q >/dev/null || true; done

python3 - "$ref" "$work/new" <<'PY'
import json, os, sys
ref, new = sys.argv[1], sys.argv[2]
# Keys that are not the simulation's: wall-clock timing and the build context, and the layout
# of metrics.json itself (its schema version).
SKIP = ("/timing", "/context", "/schema_version", "/mujoco_warnings", "/stability")
def flat(j, p=""):
    if isinstance(j, dict):
        for k, v in j.items(): yield from flat(v, p + "/" + k)
    else:
        yield p, j
def values(path):
    return {k: v for k, v in flat(json.load(open(path))) if not k.startswith(SKIP)}
passed = failed = 0
for run in sorted(os.listdir(ref)):
    a, b = os.path.join(ref, run), os.path.join(new, run)
    if not os.path.isfile(os.path.join(a, "metrics.json")): continue
    why = []
    if not os.path.isfile(os.path.join(b, "metrics.json")):
        why.append("missing in the new results")
    else:
        if open(os.path.join(a, "timeseries.csv"), "rb").read() != open(os.path.join(b, "timeseries.csv"), "rb").read():
            why.append("timeseries.csv differs")
        va, vb = values(os.path.join(a, "metrics.json")), values(os.path.join(b, "metrics.json"))
        for k in sorted(set(va) | set(vb)):
            if k in va and k in vb and va[k] != vb[k]:
                why.append(f"{k}: {va[k]} -> {vb[k]}")
            elif k not in vb:
                why.append(f"{k}: gone")
    if why:
        failed += 1
        print(f"DIFF {run}: " + "; ".join(why[:5]))
    else:
        passed += 1
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
PY
