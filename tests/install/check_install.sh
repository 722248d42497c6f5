#!/usr/bin/env bash
# cmake --install into a temporary prefix; build tests/install against it with
# find_package(forcebench); run the program and the installed CLI on the same run from a
# folder outside the source tree; both must give the same overshoot, and the installed CLI must
# read the installed models.
#   check_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"
src="$2"
tmp=$(mktemp -d /tmp/forcebench-install-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
cmake -S "$src/tests/install" -B "$tmp/use" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$tmp/use" >/dev/null
cp "$src/scenarios/paper-sim/plane.json" "$tmp/plane.json"
cd "$tmp"
lib=$("$tmp/use/use_forcebench" plane.json '*-dahi-exp')
echo "library: $lib"
models=$(env -u FORCEBENCH_MODELS "$tmp/prefix/bin/forcebench" list | grep '^models (in ')
echo "cli: $models"
[ "$models" = "models (in $tmp/prefix/share/forcebench/models):" ] || {
  echo "the installed CLI does not read the installed models"; exit 1; }
env -u FORCEBENCH_MODELS "$tmp/prefix/bin/forcebench" run plane.json --only '*-dahi-exp' \
  --out "$tmp/out" -q >/dev/null
cli=$(python3 -c "import json,sys; print('%.17g' % json.load(open(sys.argv[1]))['force_true']['contact']['overshoot_pct'])" \
  "$tmp/out/sim-slider-plane-dahi-exp/metrics.json")
echo "cli overshoot_pct=$cli"
case "$lib" in
  "sim-slider-plane-dahi-exp completed overshoot_pct=$cli warnings=0") echo "1 passed, 0 failed" ;;
  *) echo "library and CLI disagree"; echo "0 passed, 1 failed"; exit 1 ;;
esac
