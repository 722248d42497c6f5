#!/usr/bin/env bash
# Builds the libFuzzer target over the scenario loader (clang-14, ASan + UBSan) into
# build-fuzz/ and runs it, seeded from tests/fuzz/corpus/, scenarios/ and the bad-input suite's
# inputs (build/tests/bad_input_test, when built). Usage:
#   bash scripts/fuzz.sh [RUNS]      run RUNS executions (default 1000000) on a work corpus
#   bash scripts/fuzz.sh --minimise  merge the work corpus into a fresh tests/fuzz/corpus/
# A crash leaves crash-* in build-fuzz/; copy it (minimised with -minimize_crash=1) into the
# corpus once fixed, so the replay test keeps it fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DFB_FUZZ=ON -DFB_BUILD_TESTS=OFF >build-fuzz-configure.log 2>&1 || {
  cat build-fuzz-configure.log; exit 1; }
cmake --build build-fuzz -j"$(nproc)" --target scenario_fuzz
work=build-fuzz/corpus
mkdir -p "$work"
cp tests/fuzz/corpus/* "$work"/ 2>/dev/null || true
find scenarios -name '*.json' -exec cp {} "$work"/ \;
# The bad-input suite's inputs, when the normal build has it (it writes them as it runs).
if [ -x build/tests/bad_input_test ]; then
  FORCEBENCH_FUZZ_SEEDS="$PWD/$work" build/tests/bad_input_test --gtest_filter='Boundary/*' \
    >/dev/null 2>&1 || true
fi
fuzz=build-fuzz/tests/fuzz/scenario_fuzz
opts=(-dict=tests/fuzz/scenario.dict -max_len=8192 -timeout=10 -rss_limit_mb=4096
      -print_final_stats=1)
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1
if [ "${1:-}" = "--minimise" ]; then
  rm -rf tests/fuzz/corpus.new && mkdir tests/fuzz/corpus.new
  "$fuzz" "${opts[@]}" -merge=1 tests/fuzz/corpus.new "$work"
  rm -rf tests/fuzz/corpus && mv tests/fuzz/corpus.new tests/fuzz/corpus
  ls tests/fuzz/corpus | wc -l
  exit 0
fi
"$fuzz" "${opts[@]}" -runs="${1:-1000000}" -artifact_prefix=build-fuzz/ "$work"
