# Helpers of the CLI test scripts (sourced): a scratch folder $work removed on exit, a failure count,
# check NAME EXPECTED_CODE COMMAND... (runs it, output in $work/out and $work/err), expect_text, finish.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
check() {  # check NAME EXPECTED_CODE COMMAND...
  local name=$1 expected=$2
  shift 2
  "$@" >"$work/out" 2>"$work/err"
  local code=$?
  if [ "$code" -ne "$expected" ]; then
    echo "FAIL $name: exit $code, expected $expected"; cat "$work/out" "$work/err"; failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
}
expect_text() {  # expect_text NAME FILE TEXT
  if ! grep -qF -- "$3" "$2"; then echo "FAIL $1: '$3' not in output"; cat "$2"; failures=$((failures + 1)); fi
}

finish() {  # finish WHAT: the verdict of the script, its exit code
  if [ "$failures" -ne 0 ]; then echo "$failures $1 check(s) failed"; exit 1; fi
  echo "all $1 checks passed"
}
