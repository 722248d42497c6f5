#!/usr/bin/env bash
# Install what is missing, build, and run every test: first a sanitized build (ASan + UBSan,
# leak check) of the unit tests and the input-boundary tests (bad input through the sanitized
# CLI, the fuzz corpus replay), then every test under ctest, whose summary line is the verdict.
# scripts/sanitize.sh runs every test sanitized.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/cmake_env.sh
bash scripts/build.sh

SANITIZED_TESTS=(control_law_test controller_contract_test sensor_model_test metrics_test
                 arm_kinematics_test mujoco_guard_test scenario_errors_test bad_input_test
                 fuzz_corpus_test)
# The same build folder and settings as scripts/sanitize.sh, which then builds only the rest.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DFB_SANITIZE=ON \
  >build-asan-configure.log 2>&1 || { cat build-asan-configure.log; exit 1; }
cmake --build build-asan -j"$(nproc)" --target forcebench "${SANITIZED_TESTS[@]}"
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export LSAN_OPTIONS=suppressions="$PWD/tests/lsan.supp"
# MuJoCo 2.2.2 leaks the half-made mjData when mj_makeData fails; one case provokes that on
# purpose (it runs in the normal build).
LEAKS_IN_MUJOCO=MujocoGuard.ErrorsInSetupCallsAreMujocoErrors
for t in "${SANITIZED_TESTS[@]}"; do
  echo "sanitized: $t"
  build-asan/tests/"$t" --gtest_brief=1 --gtest_filter="-$LEAKS_IN_MUJOCO"
done
echo "sanitized: ${#SANITIZED_TESTS[@]} test programs passed"

(cd build && ctest --output-on-failure -j"$(nproc)" --timeout 900)
