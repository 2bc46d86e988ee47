# Shared by the tool tests in tests/tools/*.sh (sourced, not run): a scratch directory removed on
# exit, `check NAME COMMAND...` (the command must succeed) and `summary` (prints the closing
# "N passed, N failed" line that ctest's log shows, and fails when anything did).
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
check() {
  local name=$1
  shift
  if "$@"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $name"; fi
}
summary() {
  echo "$pass passed, $fail failed"
  test "$fail" -eq 0
}
