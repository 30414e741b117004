# sourced by the shell tests of tests/cli: `check DESCRIPTION CONDITION...` runs the condition,
# prints "ok   DESCRIPTION" or "FAIL DESCRIPTION", and a failure sets fail=1 (the script's exit)
fail=0
check() {
  local what=$1
  shift
  if "$@"; then echo "ok   $what"; else echo "FAIL $what"; fail=1; fi
}
