#!/usr/bin/env bash
# forcebench bench --json as Google Benchmark's compare.py reads it (Debian's libbenchmark-tools,
# installed by scripts/setup.sh): two short benches of the slider's HI run, compared; every entry
# of the files, the harness/raw ratio entries among them, must be a row of compare.py's table.
# Exits 77 (ctest: skipped) with one line when compare.py or its Python modules are missing.
#   check_compare.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1")
src=$(realpath "$2")
compare=/usr/share/benchmark/compare.py
py=/usr/bin/python3
if [ ! -f "$compare" ] || ! "$py" -c "import numpy, scipy" 2>/dev/null; then
  echo "skipped: $compare or python3-scipy is not installed (bash scripts/setup.sh installs them)"
  exit 77
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/forcebench-bench-json-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cd "$src"
# Short: one scenario's run, 0.4 s simulated, two rounds, no peak-RSS run.
for side in old new; do
  "$build/forcebench" bench scenarios/paper-sim/plane.json --only '*-hi' --duration 0.4 \
    --set /task/tracking_start_s=0.2 --rounds 2 --no-rss --json "$tmp/$side.json" >/dev/null 2>&1
done
"$py" "$compare" --no-color benchmarks "$tmp/old.json" "$tmp/new.json" >"$tmp/out.txt" 2>&1 || {
  cat "$tmp/out.txt"
  echo "FAIL: compare.py exited non-zero"
  exit 1
}
failed=0
for name in sim-slider-plane-hi/ratio sim-slider-plane-hi/harness sim-slider-plane-hi/raw \
  sim-slider-plane-hi/harness_median sim-slider-plane-hi/raw_median; do
  if grep -q "^$name " "$tmp/out.txt"; then
    echo "ok    $name"
  else
    echo "FAIL  $name is not in compare.py's output"
    failed=1
  fi
done
[ "$failed" -eq 0 ] || cat "$tmp/out.txt"
exit "$failed"
