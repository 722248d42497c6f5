#!/usr/bin/env bash
# The package as a user meets it, away from the trees it was built in:
#   - the build-tree package: examples/plugin_controller built with CMAKE_PREFIX_PATH=BUILD_DIR,
#     run by the build tree's CLI with key frames; the library example of
#     docs/getting-started/install.md's run, by the same CLI: the reference results;
#   - cmake --install into a temporary prefix, copied to another folder and the first removed;
#   - then, where the source and build trees are hidden (a private mount namespace with an
#     empty tmpfs over each; unshare -m needs root), against the moved prefix: the library
#     example of install.md and tests/install/use_forcebench.cc built and run, the plugin
#     built and run with --plugin, a sweep with --plot, bench without scenarios, list;
#   - every metrics.json equal to the reference's but for /timing and the plugin's path,
#     timeseries.csv and the contact sheet byte for byte, key frames written.
#   check_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail

if [ "${1:-}" = --inside ]; then
  # The part that runs where the trees are hidden: $2 the work folder, $3 the moved prefix.
  tmp=$2
  prefix=$3
  fb="$prefix/bin/forcebench"
  cd "$tmp"
  step() { echo "inside: $*" >&2; }
  step "the library example of install.md against the moved prefix"
  cmake -S my-program -B build-my-program -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
  cmake --build build-my-program >/dev/null
  (cd lib && ../build-my-program/my_program ../plane.json)
  step "tests/install/use_forcebench.cc against the moved prefix"
  cmake -S use -B build-use -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build-use >/dev/null
  build-use/use_forcebench - '*-dahi-exp' >use.txt  # the moved prefix's shipped suite
  step "the plugin against the moved prefix, run with --plugin"
  cmake -S plugin -B build-plugin -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
    >/dev/null
  cmake --build build-plugin >/dev/null
  "$fb" --plugin build-plugin/libvd_admittance.so run plugin/plane.json --out installed/plugin -q
  step "a sweep with --plot"
  "$fb" --plugin build-plugin/libvd_admittance.so sweep plugin/gamma.sweep.json -j 2 \
    --out installed/sweeps -q --plot
  step "bench without scenarios, outside any source folder"
  "$fb" bench --only sim-slider-plane-dahi-exp --rounds 1 --duration 1.5 --no-rss >bench.txt
  env -u FORCEBENCH_MODELS "$fb" list >list.txt
  "$fb" --version >version.txt
  # What is left of the trees (the build folder vanishes when it lies inside the source).
  for d in "$4" "$5"; do
    if [ -d "$d" ]; then find "$d" -mindepth 1 -maxdepth 1; fi
  done >hidden.txt
  exit 0
fi

build=$(cd "$1" && pwd -P)
src=$(cd "$2" && pwd -P)
self="$(cd "$(dirname "$0")" && pwd -P)/$(basename "$0")"
tmp=$(mktemp -d /tmp/forcebench-install-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
ok() {
  passed=$((passed + 1))
  echo "ok    $1"
}
bad() {
  failed=$((failed + 1))
  echo "FAIL  $1"
}
check() {  # NAME CMD...: CMD succeeds
  local name=$1
  shift
  if "$@"; then ok "$name"; else bad "$name"; fi
}
unset FORCEBENCH_MODELS FORCEBENCH_PRESET_PATH FORCEBENCH_RENDER_MODULE FORCEBENCH_PLUGINS
cd "$tmp"

# The consumers' sources, copied out of the source tree before it is hidden. The library
# example is the program install.md shows, taken from the page.
mkdir -p my-program lib use
for f in CMakeLists.txt main.cc; do
  sed -n "/^cat > my-program\/$f <<'EOF'\$/,/^EOF\$/p" "$src/docs/getting-started/install.md" |
    sed '1d;$d' >"my-program/$f"
  [ -s "my-program/$f" ] || { echo "install.md shows no my-program/$f"; exit 1; }
done
cp "$src/tests/install/CMakeLists.txt" "$src/tests/install/use_forcebench.cc" use/
cp -r "$src/examples/plugin_controller" plugin
cp "$src/scenarios/paper-sim/plane.json" plane.json
cp "$self" inside.sh

# The reference: the build tree's CLI, and the plugin built against the build-tree package.
cmake -S plugin -B build-plugin-ref -DCMAKE_PREFIX_PATH="$build" -DCMAKE_BUILD_TYPE=Release \
  >/dev/null
cmake --build build-plugin-ref >/dev/null
check "the build-tree package builds the plugin" test -f build-plugin-ref/libvd_admittance.so
"$build/forcebench" --plugin build-plugin-ref/libvd_admittance.so run plugin/plane.json \
  --out reference/plugin -q
"$build/forcebench" run plane.json --only '*-dahi-exp' --set /task/force_N=20 \
  --out reference/lib -q

# Installed, copied elsewhere, the first prefix removed.
cmake --install "$build" --prefix "$tmp/first" >/dev/null
cp -a "$tmp/first" "$tmp/moved"
rm -rf "$tmp/first"
prefix="$tmp/moved"

# The source and build trees hidden: the build folder first, as it may lie inside the source.
if unshare -m --propagation private true 2>/dev/null; then
  unshare -m --propagation private bash -c '
    set -e
    mount -t tmpfs fb-hidden "$1"
    mount -t tmpfs fb-hidden "$2"
    exec bash "$3/inside.sh" --inside "$3" "$4" "$1" "$2"' _ "$build" "$src" "$tmp" "$prefix"
  check "the source and build trees were hidden" test ! -s hidden.txt
else
  echo "note: unshare -m is not permitted here (it needs root); the trees stay visible"
  bash inside.sh --inside "$tmp" "$prefix" "$build" "$src"
fi

# The same results, to the last digit. Key frames are written where this build renders.
key_frames=unavailable
if "$build/forcebench" --version | grep -q 'rendering: OSMesa)'; then key_frames=written; fi
same_run() {  # NAME REF_DIR INSTALLED_DIR
  local name=$1 a=$2 b=$3 why
  if why=$(python3 - "$a/metrics.json" "$b/metrics.json" "$key_frames" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
want_key_frames = sys.argv[3]
for m in (a, b):
    m.pop("timing", None)
    m.get("controller", {}).pop("plugin", None)
if a["key_frames"]["status"] != want_key_frames:
    print("key frames", a["key_frames"]["status"], a["key_frames"].get("reason", ""))
elif a != b:
    diff = [k for k in sorted(set(a) | set(b)) if a.get(k) != b.get(k)]
    print("metrics.json differs in", ", ".join(diff))
PY
  ) && [ -z "$why" ] && cmp -s "$a/timeseries.csv" "$b/timeseries.csv" &&
    { [ "$key_frames" != written ] || cmp -s "$a/contact_sheet.png" "$b/contact_sheet.png"; }; then
    ok "$name"
  else
    bad "$name: ${why:-timeseries.csv or contact_sheet.png differs}"
  fi
}
same_run "the library example from the moved prefix = the build tree's CLI" \
  reference/lib/sim-slider-plane-dahi-exp lib/results-lib/sim-slider-plane-dahi-exp
for run in plugin-slider-plane-vd-admittance plugin-slider-plane-hi; do
  same_run "$run: the moved prefix's CLI and plugin = the build tree's" \
    "reference/plugin/$run" "installed/plugin/$run"
done
lib=$(cat use.txt)
want=$("$build/forcebench" run plane.json --only '*-dahi-exp' --out reference/use -q >/dev/null &&
  python3 -c "import json,sys; print('%.17g' % json.load(open(sys.argv[1]))['force_true']['contact']['overshoot_pct'])" \
    reference/use/sim-slider-plane-dahi-exp/metrics.json)
check "use_forcebench from the moved prefix, on its shipped suite: $lib" \
  test "$lib" = "sim-slider-plane-dahi-exp completed overshoot_pct=$want warnings=0"
check "the sweep's figure, drawn by the installed plot_sweep.py" \
  test -s installed/sweeps/plugin-gamma/figure.png
check "bench without scenarios ran the shipped suites' run" grep -q '^sim-slider-plane-dahi-exp ' \
  bench.txt
check "list names the moved prefix's models" grep -qxF "models (in $prefix/share/forcebench/models):" \
  list.txt
if [ "$key_frames" = written ]; then
  check "--version: the moved prefix renders" grep -q 'rendering: OSMesa)' version.txt
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
