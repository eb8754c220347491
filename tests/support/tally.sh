# Shared by the end-to-end shell tests (sourced, not run): a scratch directory removed on exit,
# and a tally of checks: `ok` counts a pass, `bad WHAT` a failure (printed); `tally NAME` prints
# the counts and fails when any check did.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }
tally() {
  echo "$1: $passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}
