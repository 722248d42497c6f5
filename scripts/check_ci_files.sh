#!/usr/bin/env bash
# Validates the CI files forcebench ships and runs: the GitHub workflows with actionlint
# (.github/workflows/ci.yml, examples/ci/github/forcebench.yml), the GitLab file with
# gitlab-ci-local --list (examples/ci/gitlab/.gitlab-ci.yml). Both tools are pinned npm packages
# that scripts/setup.sh installs into build-npm/; where one is missing its check is skipped with
# one line. Each validator is first shown a broken copy, which it must refuse.
#   check_ci_files.sh
# Prints one line per file and finding, and "N passed, N failed"; exits 1 when a file fails.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
npm_bin="$root/build-npm/node_modules"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/ci-files.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
result() {  # RC NAME
  if [ "$1" -eq 0 ]; then
    passed=$((passed + 1))
    echo "ok    $2"
  else
    failed=$((failed + 1))
    echo "FAIL  $2"
  fi
}

github=(.github/workflows/ci.yml examples/ci/github/forcebench.yml)
if [ -f "$npm_bin/actionlint/package.json" ] && command -v node >/dev/null; then
  # The actionlint of the pinned npm package (a WebAssembly build) predates GitHub's `vars`
  # context (repository variables), which the shipped workflow reads: that one finding is
  # left out, every other one counts.
  cat >"$tmp/actionlint.cjs" <<'JS'
const { createLinter } = require(process.env.ACTIONLINT_DIR);
const fs = require("fs");
createLinter().then((lint) => {
  let findings = 0;
  for (const file of process.argv.slice(2)) {
    for (const e of lint(fs.readFileSync(file, "utf8"), file)) {
      if (e.kind === "expression" && /^undefined variable "vars"\./.test(e.message)) continue;
      console.log(`${file}:${e.line}:${e.column}: ${e.message} [${e.kind}]`);
      findings++;
    }
  }
  process.exit(findings ? 1 : 0);
});
JS
  lint() { (cd "$root" && ACTIONLINT_DIR="$npm_bin/actionlint" node "$tmp/actionlint.cjs" "$@"); }
  sed 's/runs-on: ubuntu-latest/runs-on: ubuntu-latest\n    timeout-minutes: soon/' \
    "$root/.github/workflows/ci.yml" >"$tmp/broken.yml"
  lint "$tmp/broken.yml" >"$tmp/out.txt" 2>&1
  [ $? -eq 1 ] && grep -q 'timeout-minutes' "$tmp/out.txt"
  result $? "actionlint refuses a broken workflow"
  for f in "${github[@]}"; do
    lint "$f"
    result $? "actionlint: $f"
  done
else
  echo "skipped: actionlint is not installed (bash scripts/setup.sh installs it into build-npm/)"
fi

gitlab=examples/ci/gitlab/.gitlab-ci.yml
glcl="$npm_bin/gitlab-ci-local/src/index.js"
if [ -f "$glcl" ] && command -v node >/dev/null; then
  # gitlab-ci-local reads .gitlab-ci.yml of its working folder and writes its state beside it:
  # each file is checked in a folder of its own.
  glcl_list() {  # FILE
    local d
    d=$(mktemp -d "$tmp/gitlab.XXXXXX")
    cp "$1" "$d/.gitlab-ci.yml"
    (cd "$d" && node "$glcl" --list </dev/null)
  }
  sed 's/^  image: debian:12$/  imagex: debian:12/' "$root/$gitlab" >"$tmp/broken-gitlab.yml"
  ! glcl_list "$tmp/broken-gitlab.yml" >"$tmp/out.txt" 2>&1
  result $? "gitlab-ci-local refuses a broken file"
  glcl_list "$root/$gitlab" >"$tmp/out.txt" 2>&1 && grep -q '^forcebench-gate ' "$tmp/out.txt"
  rc=$?
  [ $rc -eq 0 ] || sed 's/^/      /' "$tmp/out.txt"
  result $rc "gitlab-ci-local --list: $gitlab"
else
  echo "skipped: gitlab-ci-local is not installed (bash scripts/setup.sh installs it into build-npm/)"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
