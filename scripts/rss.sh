#!/usr/bin/env bash
# Peak resident memory (GNU time's "Maximum resident set size") of one forcebench run of each
# plant, with and without key frames and frames, and of a long slider run:
#   scripts/rss.sh [FORCEBENCH] [OUT_DIR]      (defaults: build/forcebench, a temporary folder)
# Prints one line per case: the case, then peak RSS in MB (10^6 bytes).
set -euo pipefail
cd "$(dirname "$0")/.."
exe="${1:-build/forcebench}"
out="${2:-$(mktemp -d /tmp/forcebench-rss-XXXXXX)}"
mkdir -p "$out"
rss() {  # NAME ARGS...: one run, its peak RSS
  local name="$1"; shift
  /usr/bin/time -f '%M' -o "$out/time.txt" "$exe" run "$@" -q --out "$out/r" >/dev/null 2>"$out/err" ||
    { echo "$name: failed"; cat "$out/err"; exit 1; }
  printf '%-34s %7.1f MB\n' "$name" "$(echo "$(tail -1 "$out/time.txt") / 1000" | bc -l)"
}
slider=(scenarios/paper-sim/plane.json --only '*-dahi-exp')
sine=(scenarios/arm-sim/sine.json --only '*-dahi-exp')
tape=(scenarios/paper-exp/clamped.json --only '*-hi')
rss "slider, no key frames" "${slider[@]}" --no-key-frames
rss "slider, key frames" "${slider[@]}"
rss "slider, frames" "${slider[@]}" --frames
rss "arm on sine plate, no key frames" "${sine[@]}" --no-key-frames
rss "arm on sine plate, key frames" "${sine[@]}"
rss "arm on sine plate, frames" "${sine[@]}" --frames
rss "arm on tape, no key frames" "${tape[@]}" --no-key-frames
rss "arm on tape, key frames" "${tape[@]}"
rss "arm on tape 10 s, frames" "${tape[@]}" --frames --set /task/duration_s=10 --set /task/tracking_start_s=5
rss "slider 200 s, no key frames" "${slider[@]}" --no-key-frames --set /task/duration_s=200
rss "slider 2000 s, no key frames" "${slider[@]}" --no-key-frames --set /task/duration_s=2000
rm -rf "$out/r"
