#!/usr/bin/env bash
# Install what is missing, build, and run every test. ctest's summary line is the verdict.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 900
