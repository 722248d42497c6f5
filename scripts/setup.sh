#!/usr/bin/env bash
# Installs the Debian 12 packages forcebench needs, only those that are missing. Idempotent,
# never prompts; needs root (or sudo) only when something is missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build git pkg-config
  libmujoco-dev libqhull-dev       # MuJoCo 2.2.2 (its CMake target names qhull's include dir)
  libeigen3-dev libcli11-dev nlohmann-json3-dev
  libnlopt-cxx-dev                 # forcebench tune (NLopt)
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev liblodepng-dev    # off-screen rendering and PNG
  clang-format
  clang-14 libfuzzer-14-dev libclang-rt-14-dev   # scripts/fuzz.sh (libFuzzer)
  ffmpeg python3-matplotlib        # video and plots
  slurm-wlm munge                  # the Slurm backend's test (scripts/slurm_local.sh)
  mkdocs                           # the documentation site (scripts/check_docs.sh)
  libbenchmark-tools python3-scipy # Google Benchmark's compare.py, for bench --json's test
)
# Checkers from the npm registry, pinned, installed into build-npm/: markdownlint-cli2 for the
# documentation and check's Markdown report (scripts/check_docs.sh, tests/report/), html-validate
# (8.x runs on Node 16.14 and later) for check's HTML report, actionlint (a WebAssembly build, run
# through node) and gitlab-ci-local for scripts/check_ci_files.sh (4.56.0: later releases stop on
# Node 20 before reading the file).
NPM_TOOLS=(markdownlint-cli2@0.14.0 html-validate@8.29.0 actionlint@2.0.6 gitlab-ci-local@4.56.0)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# Node.js and npm only where no node is installed (a node from elsewhere is kept).
if ! command -v npm >/dev/null 2>&1; then missing+=(nodejs npm); fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} Debian packages present"
else
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" </dev/null
fi

# The npm tools: a test that needs one says so and skips where the registry cannot be reached.
cd "$(dirname "$0")/.."
npm_missing=()
for t in "${NPM_TOOLS[@]}"; do
  name=${t%@*} version=${t##*@}
  have=$(node -p "require('./build-npm/node_modules/$name/package.json').version" 2>/dev/null || true)
  [ "$have" = "$version" ] || npm_missing+=("$t")
done
if [ ${#npm_missing[@]} -eq 0 ]; then
  echo "setup: all ${#NPM_TOOLS[@]} npm tools present"
# All of them at once: without a package.json, npm removes what a --no-save install leaves out.
elif npm install --prefix build-npm --no-save --no-package-lock --no-audit --no-fund \
    "${NPM_TOOLS[@]}" </dev/null >build-npm.log 2>&1; then
  echo "setup: installed ${npm_missing[*]} into build-npm/"
else
  echo "setup: could not install ${npm_missing[*]} from the npm registry (see build-npm.log);" \
    "the checks that need them are skipped"
fi
