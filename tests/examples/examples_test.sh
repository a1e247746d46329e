#!/usr/bin/env bash
# Every example of examples/README.md runs as written, at short settings (issue #13 item 7).
# Usage: ANCAT=path/to/ancat examples_test.sh SOURCE_DIR
set -u
source_dir=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$source_dir"
export ANCAT
failures=0
check() {  # check NAME COMMAND...
  local name=$1
  shift
  if "$@" >"$work/out" 2>&1; then echo "ok   $name"; else echo "FAIL $name"; tail -20 "$work/out"; failures=$((failures + 1)); fi
}
expect_file() {  # expect_file NAME FILE
  [ -s "$2" ] || { echo "FAIL $1: no $2"; failures=$((failures + 1)); }
}
check tensioned-wire "$ANCAT" static examples/tensioned-wire.toml --set modal.mode_count=6 --out "$work/wire"
expect_file tensioned-wire "$work/wire/summary.json"
check en50318-run "$ANCAT" run examples/en50318-2002.toml --speed 250 --set run.distance_m=3 --out "$work/en"
expect_file en50318-run "$work/en/summary.json"
check gardermoen-run "$ANCAT" run examples/gardermoen-s25.toml --set run.formulation=linearised \
  --set run.distance_m=2 --out "$work/g"
expect_file gardermoen-run "$work/g/series.h5"
check gardermoen-shape "$ANCAT" shape examples/gardermoen-s25.toml --out "$work/gs"
check gardermoen-damping "$ANCAT" damping examples/gardermoen-s25.toml --set damping.model=spatial --out "$work/gd"
expect_file gardermoen-damping "$work/gd/damping_points.csv"
# run.sh regenerates the synthetic records in place (deterministic: the same bytes).
check identification bash examples/identification/run.sh "$work/id"
expect_file identification "$work/id/damping.csv"
short="run.distance_m=2"
check paper-table1 env ANCAT_EXAMPLE_SET="$short" bash examples/paper/table1.sh "$work/t1"
expect_file paper-table1 "$work/t1/table1.md"
check paper-section4 env ANCAT_EXAMPLE_SET="$short" bash examples/paper/section4.sh "$work/s4" 2
grep -q "| trailing | 200Hz | spatial |" "$work/s4/section4.md" ||
  { echo "FAIL paper-section4: table incomplete"; cat "$work/s4/section4.md"; failures=$((failures + 1)); }
check paper-section5 env ANCAT_EXAMPLE_SET="$short" bash examples/paper/section5.sh "$work/s5" 1 220 2
expect_file paper-section5 "$work/s5/campaign.json"
check paper-section5-table /usr/bin/python3 examples/paper/section5_table.py "$work/s5/campaign.json"
check paper-section5-publish /usr/bin/python3 examples/paper/section5_publish.py "$work/s5/campaign.json" "$work/s5-docs"
expect_file paper-section5-publish "$work/s5-docs/campaign-220kmh.json"
# A campaign not yet complete (campaign.partial.json) is tabulated but not published.
/usr/bin/python3 -c "
import json, sys
c = json.load(open(sys.argv[1])); c['complete'] = False; json.dump(c, open(sys.argv[2], 'w'))" \
  "$work/s5/campaign.json" "$work/s5/campaign.partial.json"
check paper-section5-table-partial /usr/bin/python3 examples/paper/section5_table.py "$work/s5/campaign.partial.json"
if /usr/bin/python3 examples/paper/section5_publish.py "$work/s5/campaign.partial.json" "$work/s5-partial-docs" \
    >"$work/out" 2>&1 || ! grep -q "the campaign is not complete" "$work/out" || [ -e "$work/s5-partial-docs" ]; then
  echo "FAIL paper-section5-publish-partial: published, or not refused with its reason"; cat "$work/out"
  failures=$((failures + 1))
else
  echo "ok   paper-section5-publish-partial"
fi
[ "$failures" -eq 0 ] && echo "all examples ran" || echo "$failures example(s) failed"
exit $((failures > 0))
