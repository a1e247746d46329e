#!/usr/bin/env bash
# ancat validate from the command line: the EN 50318:2002 case at full settings (part "en50318", about
# 2.5 min) or the start-point spread at coarse settings (part "spread", about 2 min) — two parts so
# that ctest runs them beside each other and beside cli_test.sh.
# Usage: ANCAT=path/to/ancat validate_test.sh SOURCE_DIR en50318|spread
set -u
source_dir=$1
part=$2
source "$(dirname "$0")/checks.sh"
case "$part" in
en50318)
# EN 50318:2002 validation at full settings (about 2.5 min). Every quantity must pass except the two
# known deviations at 250 km/h (σ and Fm − 3σ; docs/validation.md, issue #5): the check fails if
# another quantity leaves its range or if these come back into range (then update this list).
check validate-en50318 1 "$ANCAT" validate --out "$work/val-full"
expect_text validate-en50318 "$work/out" "SOME QUANTITIES OUT OF RANGE"
# The known deviations say so, with their cause and the page that documents them (issue #17 item 6).
expect_text validate-en50318 "$work/out" "known deviations of this reconstructed case (docs/validation.md"
expect_text validate-en50318 "$work/out" "250 km/h, standard deviation (N): about 0.5 N (2 %) under 26-31 N"
expect_text validate-en50318 "$work/out" "ancat validate --spread\` shows how far each figure moves"
# With overrides nothing is excused: a 3 m run fails for its own reasons, not the documented ones.
check validate-overrides-not-excused 1 "$ANCAT" validate --set run.distance_m=3 --out "$work/val-short"
expect_text validate-overrides-not-excused "$work/out" "with the --set overrides: not a documented deviation"
head -n 1 "$work/out" | grep -q "^ancat .* validate: " || { echo "FAIL validate: the header is not the first line"; failures=$((failures + 1)); }
expect_text validate-overrides-not-excused "$work/out" "validate:  10 % after "
if grep -q "known deviations of this" "$work/out"; then
  echo "FAIL validate-overrides-not-excused: a run with overrides claims known deviations"; failures=$((failures + 1))
fi
check validate-known-deviations 0 /usr/bin/python3 -c "
import json, sys
v = json.load(open(sys.argv[1]))
failing = sorted((speed, row['quantity']) for speed, entry in v['speeds'].items() for row in entry['rows']
                 if not row['pass'])
assert failing == [('250', 'stat_min_N'), ('250', 'std_N')], failing
explained = sorted((speed, row['quantity']) for speed, entry in v['speeds'].items() for row in entry['rows']
                   if row.get('known_deviation'))
assert explained == failing, explained
print('validation: only the known deviations', failing)" "$work/val-full/validation.json"
  ;;
spread)
# The start-point spread (issue #16): coarse settings; the nominal figures and verdict are those of
# the same validation without --spread, the spread's first value is the nominal one, nothing else
# depends on the thread count.
coarse=(--set mesh.element_length_m=1.0 --set mesh.contact_element_length_m=0.5 --set run.time_step_s=2e-3)
check validate-coarse 1 "$ANCAT" validate "${coarse[@]}" --out "$work/val-coarse"
check validate-spread 1 "$ANCAT" validate "${coarse[@]}" --spread=3 --threads 2 --out "$work/val-spread"
expect_text validate-spread "$work/out" "250 km/h: start-point spread (3 start points 60.0-100.0 m; the verdict is the nominal run's"
check validate-spread-one-thread 1 "$ANCAT" validate "${coarse[@]}" --spread=3 --out "$work/val-spread1"
check validate-spread-json 0 /usr/bin/python3 -c "
import json, sys
plain, spread, one = (json.load(open(f)) for f in sys.argv[1:4])
assert spread['pass'] == plain['pass']
for speed, entry in spread['speeds'].items():
    assert entry['spread_start_m'] == [60.0, 80.0, 100.0], entry['spread_start_m']
    for row, nominal, single in zip(entry['rows'], plain['speeds'][speed]['rows'], one['speeds'][speed]['rows']):
        assert row['value'] == nominal['value'] and row['pass'] == nominal['pass'], (speed, row['quantity'])
        s = row['spread']
        assert len(s['values']) == 3 and s['values'][0] == row['value'], s
        assert s['min'] == min(s['values']) and s['max'] == max(s['values']), s
        assert s == single['spread'], 'the spread depends on the thread count'
    assert len({row['spread']['values'][1] for row in entry['rows']}) > 1
    assert any(row['spread']['min'] < row['spread']['max'] for row in entry['rows']), 'no spread at all'
print('spread: nominal unchanged, three start points, thread count irrelevant')" \
  "$work/val-coarse/validation.json" "$work/val-spread/validation.json" "$work/val-spread1/validation.json"
# An entry of an array of tables can be overridden; a spread that reaches the section is refused.
check validate-spread-too-far 2 "$ANCAT" validate --set "run.pantograph[0].start_m=200" --spread --out "$work/vsf"
expect_text validate-spread-too-far "$work/err" "--spread: spread: the last start point (250.0 m) must lie before the analysis section (240.0 m)"
check validate-spread-count 2 "$ANCAT" validate --spread=1 --out "$work/vsc"
  ;;
*) echo "unknown part '$part' (en50318 or spread)"; exit 2 ;;
esac
finish "validate ($part)"
