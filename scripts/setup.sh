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
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} Debian packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" </dev/null
