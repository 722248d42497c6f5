#!/usr/bin/env bash
# The out-of-tree controller path end to end, as a user takes it: cmake --install into a
# temporary prefix, build examples/plugin_controller against it with find_package(forcebench),
# then with the installed CLI: the contract suite on the plugin, list and the scenario
# reference, a scenario run, a sweep on forked workers, FORCEBENCH_PLUGINS; and the plugins
# that must be refused, each with its one-line error and exit code 2.
#   check_plugin.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build="$1"
src="$2"
tmp=$(mktemp -d /tmp/forcebench-plugin-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
set -e
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
for d in example:examples/plugin_controller bad:tests/plugin; do
  cmake -S "$src/${d#*:}" -B "$tmp/${d%%:*}" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
    -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$tmp/${d%%:*}" >/dev/null
done
set +e
fb="$tmp/prefix/bin/forcebench"
so="$tmp/example/libvd_admittance.so"
cp "$src/examples/plugin_controller/"*.json "$tmp/"
cd "$tmp"
passed=0
failed=0

source "$src/tests/support/expect.sh"

real=$(readlink -f "$so")
expect "the example exports only its entry points" 0 "3" \
  bash -c "nm -D --defined-only '$so' | grep -c ' T forcebench_plugin_' && \
           ! nm -DC --defined-only '$so' | grep -q 'fb::'"
expect "contract suite on the plugin" 0 "7 passed, 0 failed" "$fb" check-controller "$so"
sed 's/^/      /' "$tmp/out.txt"
expect "the built-in pi by name" 0 "7 passed, 0 failed" "$fb" check-controller pi
expect "list shows the plugin's controller and where it comes from" 0 \
  "vd-admittance: variable-damping admittance, b = min(b_0 + γ|Δf'|, b_max) (example plugin) (plugin $real)" \
  "$fb" --plugin "$so" list
expect "--plugin after the command" 0 "b0_N_s_per_m" "$fb" list --plugin "$so"
expect "the scenario reference" 0 "From the plugin \`$real\`." "$fb" list --reference --plugin "$so"
expect "FORCEBENCH_PLUGINS with a folder" 0 "(plugin $real)" \
  env FORCEBENCH_PLUGINS="$tmp/example" "$fb" list
expect "the same plugin twice is loaded once" 0 "vd-admittance" \
  "$fb" --plugin "$so" --plugin "$real" validate plane.json
expect "a run" 0 "plugin-slider-plane-vd-admittance" \
  "$fb" run plane.json --plugin "$so" --out "$tmp/results" --no-key-frames
sed 's/^/      /' "$tmp/out.txt"
expect "metrics.json names the plugin" 0 "completed $real" python3 -c "
import json; m = json.load(open('$tmp/results/plugin-slider-plane-vd-admittance/metrics.json'))
print(m['outcome']['status'], m['controller']['plugin'])"
expect "the example's runs are long enough to settle" 0 "settled settled" python3 -c "
import json
print(*(json.load(open('$tmp/results/plugin-slider-plane-%s/metrics.json' % r))['stability']
        ['verdict'] for r in ('hi', 'vd-admittance')))"
expect "run names --plugin in its help" 0 "--plugin PATH" "$fb" run --help
expect "without the plugin, the message says how to load one" 2 "registered with --plugin FILE" \
  "$fb" run plane.json --out "$tmp/none"
expect "a sweep on 2 forked workers" 0 "3 tasks: 3 run, 0 reused, 0 not completed" \
  "$fb" sweep gamma.sweep.json -j 2 --plugin "$so" --out "$tmp/sweeps"
expect "the sweep's summary" 0 "3" bash -c \
  "grep -c ',completed,' '$tmp/sweeps/plugin-gamma/summary.csv'"
expect "without the plugin the controller is unknown" 2 "vd-admittance" \
  "$fb" validate plane.json
expect "a missing file" 2 "$tmp/nope.so: no such plugin file" "$fb" --plugin "$tmp/nope.so" list
echo "not a library" >"$tmp/text.so"
expect "a file that is no shared library" 2 "$tmp/text.so: cannot load the plugin (" \
  "$fb" --plugin "$tmp/text.so" list
expect "a shared library that is no plugin" 2 \
  "libnot_a_plugin.so: not a forcebench plugin (no forcebench_plugin_abi_version" \
  "$fb" --plugin "$tmp/bad/libnot_a_plugin.so" list
expect "another ABI version" 2 "libwrong_abi.so: plugin ABI version 2, this forcebench loads version 1" \
  "$fb" --plugin "$tmp/bad/libwrong_abi.so" list
expect "another build" 2 "libwrong_tag.so: plugin built for \"forcebench 0.0.0, other\", this forcebench is \"forcebench " \
  "$fb" check-controller "$tmp/bad/libwrong_tag.so"
expect "a name that is taken" 2 \
  "libduplicate_name.so: controller \"pi\" is already registered (built-in); give it another name" \
  "$fb" --plugin "$tmp/bad/libduplicate_name.so" list
expect "a plugin that throws" 2 \
  "libthrows.so: the plugin failed while listing its controllers: cannot open the calibration file" \
  "$fb" --plugin "$tmp/bad/libthrows.so" list
expect "a plugin with no controller" 2 "libno_rows.so: the plugin registers no controller" \
  "$fb" --plugin "$tmp/bad/libno_rows.so" list
expect "an empty plugin folder" 2 "$tmp/prefix/share: the plugin folder holds no .so file" \
  "$fb" --plugin "$tmp/prefix/share" list
expect "a controller that aborts fails its checks, the others still run" 1 \
  "aborts               defaults_pass_check            passed" \
  "$fb" check-controller "$tmp/bad/libaborts.so" pi
grep -q "aborts               reset_is_idempotent            failed   the process died of signal 6 (Aborted)" \
  "$tmp/out.txt" && grep -q "^pi .*update_allocates_nothing  *passed" "$tmp/out.txt" &&
  grep -q "^9 passed, 5 failed$" "$tmp/out.txt" || {
  failed=$((failed + 1))
  echo "FAIL  the abort is named and pi is still checked:"
  sed 's/^/      /' "$tmp/out.txt"
} && passed=$((passed + 1)) && echo "ok    the abort is named and pi is still checked"
expect "check-controller with an unknown name" 2 "neither a plugin file nor a registered controller" \
  "$fb" check-controller no-such-controller
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
