#!/usr/bin/env bash
# The main job: install what is missing, build, run the paper's scenario suites and print
# their summary tables. Results land in results/<run>/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
echo
echo "== paper simulation suite (paper §IV): slider on the spring plate =="
build/forcebench run scenarios/paper-sim/ --out results
echo
echo "== the same suite on the 2-DOF arm =="
build/forcebench run scenarios/arm-sim/ --out results
echo
echo "== arm vs slider (true force) =="
build/forcebench compare results results --prefix sim-arm- sim-slider-
echo
echo "== paper experiment suite (paper §V): the arm on the steel tape, f_d = 3 N, 50 s each =="
build/forcebench run scenarios/paper-exp/ --out results
