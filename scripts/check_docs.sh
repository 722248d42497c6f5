#!/usr/bin/env bash
# The documentation as a reader meets it: the site builds with `mkdocs build --strict` (every page
# in the nav, no broken link between pages), README.md, CHANGELOG.md and docs/ pass markdownlint
# under .markdownlint-cli2.jsonc, every relative link and image resolves, every sh block a reader
# copies says whether a test runs it, every block that quotes a file is that file, and no file
# cites what the repository does not hold.
#
# usage: scripts/check_docs.sh [SITE_DIR]   (default: build/site)
set -euo pipefail
cd "$(dirname "$0")/.."
site=${1:-build/site}
rc=0
py=/usr/bin/python3
[ -x "$py" ] || py=python3

if command -v mkdocs >/dev/null 2>&1; then
  if mkdocs build --strict --quiet --site-dir "$site"; then
    echo "mkdocs: built into $site"
  else
    echo "mkdocs: build --strict failed"
    rc=1
  fi
else
  echo "mkdocs: not installed (bash scripts/setup.sh installs Debian's mkdocs)"
  rc=1
fi

lint=build-npm/node_modules/.bin/markdownlint-cli2
if [ -x "$lint" ]; then
  if "$lint" >/tmp/markdownlint.$$ 2>&1; then
    echo "markdownlint: clean"
  else
    cat /tmp/markdownlint.$$
    echo "markdownlint: findings above"
    rc=1
  fi
  rm -f /tmp/markdownlint.$$
else
  echo "markdownlint: skipped, markdownlint-cli2 is not installed (bash scripts/setup.sh installs" \
    "it from the npm registry where that is reachable)"
fi

for check in links markers embedded words; do
  "$py" scripts/check_docs.py "$check" || rc=1
done
exit "$rc"
