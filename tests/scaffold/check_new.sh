#!/usr/bin/env bash
# forcebench new, as a user takes it: `new controller` builds against the build-tree package
# (CMAKE_PREFIX_PATH=BUILD_DIR) as generated, passes check-controller, and its scenario runs and
# settles; `new scenario` (also --like a shipped file) and `new sweep` write files that validate
# and expand; a second `new` of the same name, a bad name and a name taken are refused with one
# line and exit 2, and nothing is written.
#   check_new.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build=$(cd "$1" && pwd -P)
src=$(cd "$2" && pwd -P)
fb="$build/forcebench"
tmp=$(mktemp -d /tmp/forcebench-new-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
passed=0
failed=0

source "$src/tests/support/expect.sh"

expect "new controller" 0 "wrote my-law/ (my_law.cc, CMakeLists.txt, my-law.json)" \
  "$fb" new controller my-law
cp "$tmp/out.txt" "$tmp/new-controller.txt"
expect "it says how to build it against this build tree" 0 "-DCMAKE_PREFIX_PATH=$build" \
  cat "$tmp/new-controller.txt"
expect "the law's place is marked" 0 "// LAW: from the measured force" cat my-law/my_law.cc
expect "it builds against the build-tree package" 0 "" bash -c \
  "cmake -S my-law -B my-law/build -DCMAKE_PREFIX_PATH='$build' >/dev/null &&
   cmake --build my-law/build >/dev/null && test -f my-law/build/libmy_law.so"
so=my-law/build/libmy_law.so
expect "check-controller passes it as generated" 0 "7 passed, 0 failed" \
  "$fb" check-controller "$so"
expect "its scenario runs" 0 "my-law-plane-my-law" \
  "$fb" --plugin "$so" run my-law/my-law.json --out results -q --no-key-frames
expect "and settles" 0 "completed settled" python3 -c "
import json; m = json.load(open('results/my-law-plane-my-law/metrics.json'))
print(m['outcome']['status'], m['stability']['verdict'])"
expect "a second new controller of that name is refused" 2 "my-law: already exists" \
  "$fb" new controller my-law
expect "a controller name that is taken is refused" 2 "NAME \"dahi\": a controller of that name is already registered (built-in)" \
  "$fb" new controller dahi
expect "a controller name that is no name is refused" 2 "NAME \"My_Law\": not a valid controller name" \
  "$fb" new controller My_Law
expect "nothing was written for the refused names" 0 "" bash -c "test ! -e dahi && test ! -e My_Law"

expect "new scenario" 0 "wrote press.json (2 runs)" "$fb" new scenario press
expect "it validates" 0 "ok press-dahi-exp" "$fb" validate press.json
expect "new scenario --like a shipped file" 0 "wrote sub/sine.json (6 runs)" \
  bash -c "mkdir -p sub && '$fb' new scenario sine --like '$src/scenarios/paper-sim/sine.json' --dir sub"
expect "the copy keeps the file and takes the new name" 0 "ok sine-ahi-0.05" \
  "$fb" validate sub/sine.json
expect "a second new scenario of that name is refused" 2 "press.json: already exists" \
  "$fb" new scenario press
expect "a scenario name that is no file name is refused" 2 "NAME \"../x\": not a valid scenario name" \
  "$fb" new scenario ../x
echo "not a scenario" >notes.txt
expect "--like a file that is no JSON" 2 "--like notes.txt:1:2: invalid JSON" \
  "$fb" new scenario other --like notes.txt
expect "nothing was written for it" 0 "" test ! -e other.json

expect "new sweep" 0 "wrote forces.sweep.json (3 tasks)" "$fb" new sweep forces
expect "it expands" 0 "3 tasks" "$fb" sweep forces.sweep.json --dry-run
expect "new sweep --base a scenario" 0 "wrote press-forces.sweep.json (6 tasks)" \
  "$fb" new sweep press-forces --base press.json
expect "a second new sweep of that name is refused" 2 "forces.sweep.json: already exists" \
  "$fb" new sweep forces
expect "--dir that is no folder" 2 "--dir nowhere: not a folder" "$fb" new sweep other --dir nowhere
expect "no temporary file is left behind" 0 "" bash -c "! ls -a . sub | grep -q '\.tmp-'"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
