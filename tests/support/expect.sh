# The check helper the CLI test scripts share (sourced, not run).
# expect NAME RC TEXT CMD...: CMD exits with RC and its output (stdout and stderr) holds TEXT;
# for RC 2, stderr is exactly one line. An empty TEXT asks for the exit code only. Counts into
# the caller's passed and failed, and keeps CMD's streams in $tmp/out.txt and $tmp/err.txt.
expect() {
  local name="$1" rc="$2" text="$3"
  shift 3
  "$@" >"$tmp/out.txt" 2>"$tmp/err.txt"
  local got=$? lines
  lines=$(wc -l <"$tmp/err.txt")
  if [ "$got" -eq "$rc" ] &&
    { [ -z "$text" ] || grep -qF -- "$text" "$tmp/out.txt" "$tmp/err.txt"; } &&
    { [ "$rc" -ne 2 ] || [ "$lines" -eq 1 ]; }; then
    passed=$((passed + 1))
    echo "ok    $name"
  else
    failed=$((failed + 1))
    echo "FAIL  $name: exit $got (expected $rc), expected to read: $text"
    sed 's/^/      /' "$tmp/out.txt" "$tmp/err.txt" | tail -20
  fi
  [ "$rc" -ne 2 ] || sed 's/^/      /' "$tmp/err.txt"
}
