#!/usr/bin/env bash
# forcebench check's reports as their readers' tools see them, on a report of the gate's
# fixtures that holds every kind of row (failures, an improvement, a new run, a run made from
# other inputs, claims that hold, fail and are expected to fail), two figures and contact sheets:
#   html      html-validate (pinned in scripts/setup.sh) finds 0 errors in DIR/index.html, and
#             every src and href of the page names a file inside DIR
#   markdown  markdownlint-cli2 passes the Markdown report under the repository's rules
# Exits 77 (ctest: skipped) with one line when the tool is not installed.
#   check_report.sh html|markdown BUILD_DIR SOURCE_DIR
set -euo pipefail
mode=$1
build=$(realpath "$2")
src=$(realpath "$3")
fb="$build/forcebench"
case $mode in
  html) tool="$src/build-npm/node_modules/.bin/html-validate" ;;
  markdown) tool="$src/build-npm/node_modules/.bin/markdownlint-cli2" ;;
  *) echo "check_report.sh: unknown mode $mode (html or markdown)" >&2; exit 2 ;;
esac
if [ ! -x "$tool" ]; then
  echo "skipped: $(basename "$tool") is not installed (bash scripts/setup.sh installs it into build-npm/)"
  exit 77
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/forcebench-report-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
data="$src/tests/data/gate"

# The fixtures' run2 against a baseline of run1 made now (so that it records inputs), one run of
# which was made from another seed, each with a contact sheet; the figures outside the report.
cp -r "$data/run2" "$tmp/results"
sed -i 's/"seed": 1/"seed": 2/' "$tmp/results/within/scenario.resolved.json"
for r in "$tmp"/results/*/; do printf 'png' >"$r/contact_sheet.png"; done
printf 'png' >"$tmp/force.png"
mkdir -p "$tmp/plots" && printf 'png' >"$tmp/plots/force.png"
"$fb" baseline "$data/run1" -o "$tmp/fixture.baseline.json" >/dev/null
cat >"$tmp/claims.json" <<'JSON'
{"schema_version": 1, "kind": "forcebench-claims", "suite": "fixture",
 "metrics": {"over": "/force_true/contact/overshoot_pct"},
 "claims": [
   {"id": "holds", "section": "a <section> & more", "text": "better | within: less overshoot",
    "relation": "over[better] < over[within]"},
   {"id": "fails", "section": "s", "text": "worse < better", "relation": "over[worse] < over[better]"},
   {"id": "known", "section": "s", "text": "t", "relation": "over[worse] < 1",
    "expected_to_fail": "a \"known\" gap"}]}
JSON
rc=0
"$fb" check "$tmp/results" --baseline "$tmp/fixture.baseline.json" --claims "$tmp/claims.json" \
  --html "$tmp/report" --markdown "$tmp/report/summary.md" --junit "$tmp/report/junit.xml" \
  --figure "$tmp/force.png" --figure "$tmp/plots/force.png" >"$tmp/check.txt" || rc=$?
if [ "$rc" -ne 1 ]; then
  cat "$tmp/check.txt"
  echo "FAIL: forcebench check exited $rc, expected 1 (the fixtures fail)"
  exit 1
fi
grep -q ' input-changed ' "$tmp/check.txt" || { echo "FAIL: no input-changed row"; exit 1; }

if [ "$mode" = html ]; then
  if ! "$tool" "$tmp/report/index.html"; then
    echo "FAIL: html-validate finds errors in check's HTML report"
    exit 1
  fi
  echo "ok    html-validate: 0 errors"
  # Moved away from the results, the report folder still holds everything it shows.
  mv "$tmp/report" "$tmp/artifact"
  rm -rf "$tmp/results" "$tmp/force.png" "$tmp/plots"
  /usr/bin/env python3 - "$tmp/artifact" <<'PY'
import os, re, sys
root = sys.argv[1]
page = open(os.path.join(root, "index.html"), encoding="utf-8").read()
links = re.findall(r'(?:src|href)="([^"]*)"', page)
bad = [l for l in links if not l or l.startswith("/") or ":" in l or ".." in l.split("/")
       or not os.path.isfile(os.path.join(root, l))]
if len(links) < 2 + 12:  # two figures and twelve contact sheets
    sys.exit("FAIL: %d images in the page, expected 14" % len(links))
if bad:
    sys.exit("FAIL: links that do not resolve inside the report folder: %s" % ", ".join(bad))
print("ok    %d images, each inside the report folder" % len(links))
PY
else
  # The repository's rules without its globs (a config file's globs add to the command line's).
  /usr/bin/env python3 - "$src/.markdownlint-cli2.jsonc" "$tmp/report/.markdownlint-cli2.jsonc" <<'PY'
import json, re, sys
text = open(sys.argv[1], encoding="utf-8").read()
text = re.sub(r"^\s*//.*$", "", text, flags=re.M)
json.dump({"config": json.loads(text)["config"]}, open(sys.argv[2], "w"))
PY
  head -n 1 "$tmp/report/summary.md" | grep -q '^# forcebench check: FAILED' ||
    { echo "FAIL: summary.md does not start with its heading"; exit 1; }
  if ! (cd "$tmp/report" && "$tool" summary.md); then
    echo "FAIL: markdownlint-cli2 finds problems in check's Markdown report"
    exit 1
  fi
  echo "ok    markdownlint-cli2: summary.md clean"
fi
