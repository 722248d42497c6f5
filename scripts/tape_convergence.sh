#!/usr/bin/env bash
# Prints the steel tape's convergence study: stiffness and frequency error against beam
# theory, and wall-clock cost per simulated second, for N = 10 ... 80 segments, as a markdown
# table. Builds tape_beam_test into build-tape/ (or $BUILD_DIR) and runs its disabled case.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${BUILD_DIR:-build-tape}"
mkdir -p "$BUILD_DIR"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >"$BUILD_DIR/configure.log" 2>&1 || {
  cat "$BUILD_DIR/configure.log"; exit 1; }
cmake --build "$BUILD_DIR" -j"$(nproc)" --target tape_beam_test >/dev/null
"$BUILD_DIR/tests/tape_beam_test" --gtest_also_run_disabled_tests \
  --gtest_filter='TapeConvergence.*' | grep -E '^(\||Errors)'
