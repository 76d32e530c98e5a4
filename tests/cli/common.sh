# Shared by the CLI test scripts (sourced): a work folder removed on exit, pass/fail counters and
# the two expectations every script uses. The sourcing script ends with `finish`.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_ok NAME COMMAND...: the command exits 0.
expect_ok() {
  local name="$1"; shift
  if "$@" > "$work/out.txt" 2>&1; then pass; else fail "$name (exit $?)"; cat "$work/out.txt"; fi
}

# expect_error NAME TEXT COMMAND...: the command exits non-zero and its output contains TEXT.
expect_error() {
  local name="$1" text="$2"; shift 2
  if "$@" > "$work/out.txt" 2>&1; then fail "$name: exited 0"; return; fi
  if grep -qF -- "$text" "$work/out.txt"; then pass; else fail "$name: output lacks \"$text\""; cat "$work/out.txt"; fi
}

# finish NAME: the closing line, and the exit status: non-zero on any failure.
finish() {
  echo "$1: $passes passed, $failures failed"
  [ "$failures" -eq 0 ]
}
