#!/usr/bin/env bash
# Configures and builds forcebench into build/ (Release). Extra arguments go to cmake.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/cmake_env.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >build-configure.log 2>&1 || {
  cat build-configure.log; exit 1; }
cmake --build build -j"$(nproc)"
