#!/usr/bin/env bash
# Command-line behaviour of ancat: help, version, the built-in example, exit codes and one-line
# error messages naming file, line and key. Usage: ANCAT=path/to/ancat cli_test.sh SOURCE_DIR
set -u
source_dir=$1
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

check help 0 "$ANCAT" --help
expect_text help "$work/out" "static"
check version 0 "$ANCAT" --version
expect_text version "$work/out" "ancat "
check no-subcommand 2 "$ANCAT"
check unknown-option 2 "$ANCAT" static --bogus

check example 0 "$ANCAT" static "$source_dir/examples/tensioned-wire.toml" --out "$work/res" --set modal.mode_count=4
expect_text example "$work/out" "mid-span sag"
[ -s "$work/res/summary.json" ] || { echo "FAIL example: no summary.json"; failures=$((failures + 1)); }
[ -s "$work/res/geometry.csv" ] || { echo "FAIL example: no geometry.csv"; failures=$((failures + 1)); }
grep -q '"converged": true' "$work/res/summary.json" || { echo "FAIL example: summary not converged"; failures=$((failures + 1)); }

printf '[wire]\nspan_length_m = 50.0\ntension_N = "a lot"\n' >"$work/bad.toml"
check bad-type 2 "$ANCAT" static "$work/bad.toml" --out "$work/bad"
expect_text bad-type "$work/err" "bad.toml:3: wire.tension_N: expected a number"
[ "$(wc -l <"$work/err")" -eq 1 ] || { echo "FAIL bad-type: error is not one line"; failures=$((failures + 1)); }

printf '[wire]\ntension_N = 15000.0\nspan_lenght_m = 50.0\n' >"$work/typo.toml"
check unknown-key 2 "$ANCAT" static "$work/typo.toml" --out "$work/typo"
expect_text unknown-key "$work/err" "typo.toml:3: wire.span_lenght_m: unknown key"

check missing-file 2 "$ANCAT" static "$work/none.toml"
expect_text missing-file "$work/err" "none.toml: cannot open the file"
check bad-override 2 "$ANCAT" static --set mesh.element_count=3 --out "$work/ovr"
expect_text bad-override "$work/err" "--set: mesh.element_count: must be an even integer"

if [ "$failures" -ne 0 ]; then echo "$failures CLI check(s) failed"; exit 1; fi
echo "all CLI checks passed"
