#!/usr/bin/env bash
# Screenshot of an HTML report in headless Chromium, to look at what a reviewer sees. Installs
# Debian's chromium when it is missing (needs root or sudo then). Not part of CI.
#
# usage: scripts/report_screenshot.sh REPORT.html OUT.png [WIDTH,HEIGHT]   (default 1280,2000)
set -euo pipefail
if [ $# -lt 2 ]; then
  sed -n '2,5p' "$0"
  exit 2
fi
html=$(realpath "$1")
out=$(realpath -m "$2")
size=${3:-1280,2000}
if ! command -v chromium >/dev/null; then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends chromium </dev/null
fi
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$profile" --screenshot="$out" --window-size="$size" \
  "file://$html" 2>/dev/null
echo "report_screenshot: $out"
