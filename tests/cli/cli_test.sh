#!/usr/bin/env bash
# Command-line behaviour of ancat: help, version, the built-in example, exit codes and one-line
# error messages naming file, line and key. Usage: ANCAT=path/to/ancat cli_test.sh SOURCE_DIR
set -u
source_dir=$1
source "$(dirname "$0")/checks.sh"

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
# The printed sag is the model's, against the parabola w·L²/(8T) (6.5e-6 apart: the catenary and
# the bending stiffness; tests/verification/cable_sag_test.cpp has the refined reference).
check example-sag 0 /usr/bin/python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))['results']
assert abs(r['midspan_sag_m'] / r['parabolic_sag_m'] - 1) < 2e-5, r" "$work/res/summary.json"

printf '[wire]\nspan_length_m = 50.0\ntension_N = "a lot"\n' >"$work/bad.toml"
check bad-type 2 "$ANCAT" static "$work/bad.toml" --out "$work/bad"
expect_text bad-type "$work/err" "bad.toml:3: wire.tension_N: expected a number"
[ "$(wc -l <"$work/err")" -eq 1 ] || { echo "FAIL bad-type: error is not one line"; failures=$((failures + 1)); }

printf '[wire]\ntension_N = 15000.0\nspan_lenght_m = 50.0\n' >"$work/typo.toml"
check unknown-key 2 "$ANCAT" static "$work/typo.toml" --out "$work/typo"
expect_text unknown-key "$work/err" "typo.toml:3: wire.span_lenght_m: unknown key (did you mean wire.span_length_m?)"

check missing-file 2 "$ANCAT" static "$work/none.toml"
expect_text missing-file "$work/err" "none.toml: cannot open the file"
check bad-override 2 "$ANCAT" static --set mesh.element_count=3 --out "$work/ovr"
expect_text bad-override "$work/err" "--set: mesh.element_count: must be an even integer"

# Catenary inputs: template, check, shape finding, elasticity and every kind of bad input.
check print-defaults 0 "$ANCAT" config --print-defaults
cp "$work/out" "$work/template.toml"
check template-is-valid 0 "$ANCAT" config --check "$work/template.toml"
expect_text template-is-valid "$work/out" "valid catenary"
expect_text template-is-valid "$work/out" "; run at 300 km/h, 1 pantograph(s), nonlinear, time step 0.0005 s"
# Run settings that passed and then misled (a review of the run geometry): refused, or warned about.
en="$source_dir/examples/en50318-2002.toml"
check pantograph-no-uplift 2 "$ANCAT" config --check "$en" --set 'run.pantograph[0].static_force_N=0'
expect_text pantograph-no-uplift "$work/err" "static_force_N: must be > 0 (the pantograph presses the wire up)"
check pantograph-soft-contact 2 "$ANCAT" config --check "$en" --set 'run.pantograph[0].contact_stiffness_N_per_m=5'
expect_text pantograph-soft-contact "$work/err" "static penetration static_force_N / k_s = 24 m must be below 0.1 m"
check pantograph-aero-pulls-down 2 "$ANCAT" mc "$en" --out "$work/mcaero" --samples 1 --speeds 200,250 \
  --set run.speed_kmh=200 --set 'run.pantograph=[{model = "en50318-2002", start_m = 60.0, aero_a2_N_per_kmh2 = -0.002}]' \
  --set "damping.measurements=$source_dir/examples/damping-measurements-example.csv"
expect_text pantograph-aero-pulls-down "$work/err" "--speeds: speeds: pantograph 0: the uplift force at 250 km/h is -5 N"
check pantographs-coincident 2 "$ANCAT" config --check "$source_dir/examples/gardermoen-s25.toml" \
  --set 'run.pantograph[1].start_m=250.5'
expect_text pantographs-coincident "$work/err" "run.pantograph[1].start_m: 250.5 m is within 1 m of pantograph 0's start (250 m)"
check distance-no-default 2 "$ANCAT" config --check "$en" --set 'run.pantograph[0].start_m=560'
expect_text distance-no-default "$work/err" "run.distance_m: no default: the leading pantograph starts at 560 m, in the last span"
check cutoff-tiny 2 "$ANCAT" config --check "$en" --set 'analysis.cutoffs_Hz=[1e-20]'
expect_text cutoff-tiny "$work/err" "cut-offs must be in [0.1, 1000] Hz"
check run-warnings 0 "$ANCAT" config --check "$en" --set 'analysis.range_m=[550.0, 590.0]' --set run.time_step_s=5e-3 \
  --set 'run.pantograph[0].lower_at_m=560.0'
expect_text run-warnings "$work/err" "warning: pantograph 0 runs 60–540 m and never reaches the analysis section 550–590 m"
expect_text run-warnings "$work/err" "warning: run.pantograph[0].lower_at_m = 560 m is never reached: the pantograph stops at 540 m"
expect_text run-warnings "$work/err" "warning: analysis.cutoffs_Hz: 200 Hz needs run.time_step_s below 0.00225 s"
# A static lift that fails (1e12 N) ends the run before its first step: exit 1 naming the
# pantographs, nothing written (before: the summary indexed the empty series).
lift=(--set layout.span_count=3 --set mesh.element_length_m=1.0 --set mesh.contact_element_length_m=1.0
      --set run.distance_m=1 --set run.formulation=linearised --set "run.pantograph[0].static_force_N=1e12"
      --set "run.pantograph[0].contact_stiffness_N_per_m=1e14")
check static-lift-fails 1 "$ANCAT" run "$en" --out "$work/lift" "${lift[@]}"
expect_text static-lift-fails "$work/err" "static lift of the pantographs failed"
expect_text static-lift-fails "$work/err" "(pantographs' uplift forces and start positions: 1e+12 N at 60 m)"
[ ! -e "$work/lift/summary.json" ] || { echo "FAIL static-lift-fails: a summary.json of nothing"; failures=$((failures + 1)); }
check static-lift-fails-speeds 1 "$ANCAT" run "$en" --out "$work/lifts" "${lift[@]}" --speeds 200,250
expect_text static-lift-fails-speeds "$work/out" "failed before the first step: static lift of the pantographs failed"
# The run half is checked too (before: a bad [run], [analysis] or [damping] key passed as "valid").
check config-check-run 2 "$ANCAT" config --check "$source_dir/examples/gardermoen-s25.toml" --set run.time_step_s=1
expect_text config-check-run "$work/err" "run.time_step_s: must be in"
check config-check-analysis 2 "$ANCAT" config --check "$source_dir/examples/gardermoen-s25.toml" \
  --set "analysis.cutoffs_Hz=[20.0, 20.0]"
expect_text config-check-analysis "$work/err" "analysis.cutoffs_Hz: 20 Hz is given twice"
check shape 0 "$ANCAT" shape "$source_dir/examples/en50318-2002.toml" --out "$work/shape" --set layout.span_count=3
for f in shape.json droppers.csv geometry.csv; do
  [ -s "$work/shape/$f" ] || { echo "FAIL shape: no $f"; failures=$((failures + 1)); }
done
expect_text shape "$work/shape/droppers.csv" "span,index,x_m,unstrained_length_m,installed_length_m,force_N"
expect_text shape "$work/shape/geometry.csv" "wire,node,x_m,y_m,z_m"
check elasticity 0 "$ANCAT" elasticity "$source_dir/examples/en50318-2002.toml" --out "$work/el" \
  --set layout.span_count=3 --span 1 --step 2.0
expect_text elasticity "$work/el/elasticity.csv" "x_m,uplift_m,elasticity_mm_per_N"
expect_text elasticity "$work/el/elasticity.json" "uniformity"
# Progress for a log (issue #17 item 4): header first, then progress lines.
head -n 1 "$work/out" | grep -q "^ancat .* elasticity: " || { echo "FAIL elasticity: the header is not the first line"; failures=$((failures + 1)); }
expect_text elasticity "$work/out" " % after 0:0"
# A step that would overflow the count of load positions (or mean 10^8 static solves), a negative span.
check elasticity-tiny-step 2 "$ANCAT" elasticity "$source_dir/examples/en50318-2002.toml" --out "$work/el2" --step 1e-9
expect_text elasticity-tiny-step "$work/err" "--step: step: must be in [0.01, 1000] m"
check elasticity-negative-span 2 "$ANCAT" elasticity "$source_dir/examples/en50318-2002.toml" --out "$work/el2" --span -5
expect_text elasticity-negative-span "$work/err" "--span: span: must be a span index from 0"

check run 0 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/run" --speed 250 \
  --set layout.span_count=3 --set mesh.element_length_m=1.0 --set run.distance_m=3 --set run.output_csv=true \
  --set "run.uplift_points_m=[90.0, 95.0]"
expect_text run "$work/out" "en50318-2002"
# Not on a terminal: the header comes first and progress lines follow while the run goes.
head -n 1 "$work/out" | grep -q "^ancat .* run: " || { echo "FAIL run: the header is not the first line"; failures=$((failures + 1)); }
expect_text run "$work/out" " % after 0:00, about "
expect_text run "$work/run/summary.json" '"real_time_factor"'
expect_text run "$work/run/summary.json" '"20Hz"'
expect_text run "$work/run/summary.json" '"std_5_20Hz_N"'
expect_text run "$work/run/summary.json" '"mean_within_target"'
expect_text run "$work/out" "0-20 Hz"
# Honest bands: 1 m elements are adequate for neither band; the console and summary.json say so.
expect_text run "$work/out" "NOT ADEQUATE for 0-200 Hz: contact-wire elements"
expect_text run "$work/run/summary.json" '"adequate": false'
expect_text run "$work/run/series.csv" "t_s,x_m_0,contact_force_N_0,slack_droppers"
# h5py comes with scripts/install-deps (python3-h5py): without it this check fails, not skips.
check run-h5py 0 /usr/bin/python3 -c "
import h5py, sys
f = h5py.File(sys.argv[1], 'r')
n = f['time_s'].shape[0]
assert n > 10 and f['pantograph_0/contact_force_N'].shape[0] == n, n
assert f['support_uplift_m'].shape == (4, n)
assert abs(f['pantograph_0/contact_force_N'][0] - 120.0) < 1e-6
assert f['pantograph_0/displacement_m'].shape == (2, n)
assert f['point_uplift_m'].shape == (2, n) and list(f['uplift_points_x_m'][:]) == [90.0, 95.0]
assert f['pantograph_0/uniform_time_s'].shape[0] > 10
print('series.h5 ok', n)" "$work/run/series.h5"
check run-analysis 0 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/run-a" --speed 250 \
  --set layout.span_count=3 --set mesh.element_length_m=1.0 --set run.distance_m=40 \
  --set run.formulation=linearised --set run.planar=true \
  --set "analysis.spans=[1, 1]" --set "analysis.cutoffs_Hz=[5.0, 20.0]"
if /usr/bin/python3 -c "import json" 2>/dev/null; then
  check run-analysis-json 0 /usr/bin/python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))
assert s['analysis']['range_m'] == [60.0, 120.0], s['analysis']
p = s['pantographs'][0]
assert sorted(p['stats']) == ['20Hz', '5Hz', 'en50367'], sorted(p['stats'])
assert p['stats']['5Hz']['std_N'] < p['stats']['20Hz']['std_N']
assert 0.0 < p['stats']['20Hz']['height_range_m'] < 0.2
assert [u['support'] for u in s['uplift_max_m']] == [1, 2], s['uplift_max_m']
assert s['settings']['planar'] is True
print('analysis ok')" "$work/run-a/summary.json"
fi
check run-bad-spans 2 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/rs" \
  --set layout.span_count=3 --set "analysis.spans=[2, 9]"
expect_text run-bad-spans "$work/err" "analysis.spans: must be [first, last] span indices with 0 <= first <= last < 3"

check damping 0 "$ANCAT" damping "$source_dir/examples/gardermoen-s25.toml" --out "$work/damping" \
  --set damping.model=spatial
expect_text damping "$work/damping/damping_profile.csv" "eta,alpha_contact,beta_contact,alpha_messenger,beta_messenger,alpha_stitch,beta_stitch"
expect_text damping "$work/damping/damping_elements.csv" "element,wire,x_a_m,x_b_m,alpha_a_per_s,beta_a_s,alpha_b_per_s,beta_b_s"
expect_text damping "$work/damping/damping_ratio.csv" "f_Hz,contact_SA,contact_D1"
[ "$(wc -l <"$work/damping/damping_profile.csv")" -eq 202 ] || { echo "FAIL damping: not 201 profile points"; failures=$((failures + 1)); }
expect_text damping "$work/damping/damping_points.csv" "wire,point,eta,passages,alpha_mean_per_s,alpha_std_per_s,beta_mean_s,beta_std_s,alpha_weight,beta_weight"
# Per-point moments as input (the points file restated in the moments form) give the same profile.
/usr/bin/python3 -c "
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
with open(sys.argv[2], 'w') as f:
    f.write('wire,point,eta,alpha_mean_per_s,alpha_std_per_s,beta_mean_s,beta_std_s\\n')
    for r in rows:
        f.write(','.join([r['wire'], r['point'], r['eta'], r['alpha_mean_per_s'], r['alpha_std_per_s'],
                          r['beta_mean_s'], r['beta_std_s']]) + '\\n')" "$work/damping/damping_points.csv" "$work/moments.csv"
check damping-moments 0 "$ANCAT" damping "$source_dir/examples/gardermoen-s25.toml" --out "$work/dmom" \
  --set damping.model=spatial --set "damping.measurements=$work/moments.csv"
check damping-moments-same-profile 0 /usr/bin/python3 -c "
import csv, sys
a = list(csv.reader(open(sys.argv[1]))); b = list(csv.reader(open(sys.argv[2])))
assert len(a) == len(b) == 202
worst = max(abs(float(x) - float(y)) / max(abs(float(x)), 1e-30) for ra, rb in zip(a[1:], b[1:]) for x, y in zip(ra, rb))
assert worst < 1e-8, worst
print('moments input: profile within', worst)" "$work/damping/damping_profile.csv" "$work/dmom/damping_profile.csv"
check damping-inverse-variance 0 "$ANCAT" damping "$source_dir/examples/gardermoen-s25.toml" --out "$work/div" \
  --set damping.model=spatial --set damping.spline_weights=inverse_variance
check damping-bad-distribution 2 "$ANCAT" damping "$source_dir/examples/gardermoen-s25.toml" --out "$work/dbd" \
  --set damping.model=stochastic --set damping.distribution=uniform
expect_text damping-bad-distribution "$work/err" "damping.distribution: must be \"truncated_normal\" or \"lognormal\""
check damping-missing-file 2 "$ANCAT" damping "$source_dir/examples/gardermoen-s25.toml" --out "$work/dm" \
  --set damping.model=spatial --set damping.measurements=nowhere.csv
expect_text damping-missing-file "$work/err" "damping.measurements: file 'nowhere.csv' not found"

# Monte Carlo: thread count does not change campaign.json; an interrupted campaign resumes to the
# same result (the cut last line is redone); an existing campaign is not overwritten silently.
mc_args=(--samples 2 --seed 3 --speeds 200,250 --set layout.span_count=3 --set mesh.element_length_m=1.0
         --set run.distance_m=4 --set run.formulation=linearised --set run.planar=true
         --set "damping.measurements=$source_dir/examples/damping-measurements-example.csv")
check mc-1-thread 0 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mc1" --threads 1 "${mc_args[@]}"
check mc-2-threads 0 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mc2" --threads 2 "${mc_args[@]}"
check mc-threads-identical 0 cmp "$work/mc1/campaign.json" "$work/mc2/campaign.json"
# A campaign writes no series: run.output_csv / run.vtk_every_s said to be ignored, not silently
# (stopped at once by the memory bound that follows: the warning comes before anything runs).
check mc-ignores-series 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mcser" "${mc_args[@]}" \
  --set run.output_csv=true --set run.vtk_every_s=0.01 --max-memory 1M
expect_text mc-ignores-series "$work/err" "warning: ancat mc writes no time series: run.vtk_every_s and run.output_csv are ignored"
# A campaign may be extended on --resume, not shortened: fewer samples or a speed left out are
# refused by name (the store is not damaged, and its runs stay).
cp -r "$work/mc1" "$work/mcshort"
check mc-resume-fewer-samples 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mcshort" --resume \
  --samples 1 "${mc_args[@]:2}"
expect_text mc-resume-fewer-samples "$work/err" "holds samples up to #1, beyond --samples 1: a campaign may be extended, not shortened (give --samples 2 or more"
check mc-resume-speed-left-out 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mcshort" --resume \
  "${mc_args[@]:0:4}" --speeds 200 "${mc_args[@]:6}"
expect_text mc-resume-speed-left-out "$work/err" "has runs at 250 km/h"
check mc-resume-not-shortened 0 cmp "$work/mc1/samples.jsonl" "$work/mcshort/samples.jsonl"
# Keys that name results or size outputs: a cut-off given twice (its results would collide after the
# whole run), a ParaView snapshot every step, a campaign of 10^9 samples or a seed ancat run cannot replay.
check cutoff-twice 2 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/cut2" \
  --set 'analysis.cutoffs_Hz=[20.0, 200.0, 20.0000001]'
expect_text cutoff-twice "$work/err" "analysis.cutoffs_Hz: 20 Hz is given twice"
check vtk-every-step 2 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/vtk2" --set run.vtk_every_s=1e-9
expect_text vtk-every-step "$work/err" "run.vtk_every_s: must be 0 (no ParaView output) or >= 1e-3 s"
check mc-samples-bound 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mcbig" --samples 2000000000 \
  "${mc_args[@]:2}"
expect_text mc-samples-bound "$work/err" "--samples: samples: must be in [0, 1000000]"
[ -e "$work/mcbig/samples.jsonl" ] && { echo "FAIL mc-samples-bound: samples.jsonl written"; failures=$((failures + 1)); }
check mc-seed-bound 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mcseed" "${mc_args[@]:0:2}" \
  --seed 9999999999999999 "${mc_args[@]:4}"
expect_text mc-seed-bound "$work/err" "--seed: seed: must be < 9.007e15"
# A speed given twice would be run twice and its samples counted twice: refused before anything runs.
check mc-speed-twice 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mctwice" "${mc_args[@]:0:4}" \
  --speeds 200,200km/h "${mc_args[@]:6}"
expect_text mc-speed-twice "$work/err" "--speeds: speeds: 200 km/h is given twice ('200' and '200km/h')"
[ -e "$work/mctwice/samples.jsonl" ] && { echo "FAIL mc-speed-twice: samples.jsonl written"; failures=$((failures + 1)); }
check run-speed-twice 2 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/runtwice" --speeds 250,69.44444444m/s
expect_text run-speed-twice "$work/err" "250 km/h is given twice ('250' and '69.44444444m/s')"
# One campaign per folder (issue #15 item 3): while another process holds the folder's lock, a second
# ancat mc on it stops with exit 2 and says so, touching nothing; once the holder is gone (here:
# killed), --resume proceeds.
mkdir -p "$work/mclock"
flock -o "$work/mclock/campaign.lock" sleep 30 &
holder=$!
for _ in $(seq 50); do flock -n "$work/mclock/campaign.lock" true 2>/dev/null || break; sleep 0.1; done
check mc-folder-locked 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mclock" "${mc_args[@]}"
expect_text mc-folder-locked "$work/err" "is in use by another ancat mc: wait for it to finish, or give another --out"
[ -e "$work/mclock/samples.jsonl" ] && { echo "FAIL mc-folder-locked: samples.jsonl written"; failures=$((failures + 1)); }
kill -9 "$holder" 2>/dev/null; wait "$holder" 2>/dev/null
check mc-lock-gone-with-holder 0 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mclock" --samples 0 \
  "${mc_args[@]:2}"
if command -v mpirun >/dev/null; then  # 2 MPI ranks give the same campaign as one process
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 check mc-2-ranks 0 mpirun -n 2 --oversubscribe \
    "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mcm" "${mc_args[@]}"
  expect_text mc-2-ranks "$work/out" "spread over 2 MPI ranks"
  check mc-ranks-identical 0 cmp "$work/mc1/campaign.json" "$work/mcm/campaign.json"
fi
# A store that cannot grow (a full disk, made with a file size limit just above the campaign record):
# the campaign stops at the first line it cannot append, says which run is not stored, leaves no
# fragment of it, and --resume completes it to the same campaign.json. Under MPI a rank that cannot
# write stops every rank (before, the others waited for it for ever: `timeout` turns a hang into a failure).
record_kib=$(( ($(head -1 "$work/mc1/samples.jsonl" | wc -c) + 1023) / 1024 ))
limited() {  # limited KIB RANK COMMAND...: COMMAND with a file size limit (on MPI rank RANK only, or "all")
  local kib=$1 on=$2
  shift 2
  bash -c 'kib=$1 on=$2; shift 2; if [ "$on" = all ] || [ "${OMPI_COMM_WORLD_RANK:-0}" = "$on" ]; then trap "" XFSZ; ulimit -f "$kib"; fi; exec "$@"' \
    limited "$kib" "$on" "$@"
}
check mc-store-full 2 limited "$record_kib" all "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mcfull" \
  --threads 1 "${mc_args[@]}"
expect_text mc-store-full "$work/err" "/mcfull/samples.jsonl (disk full?): the "
expect_text mc-store-full "$work/err" " is not stored; "
check mc-store-full-no-fragment 0 /usr/bin/python3 -c "
import json, sys
[json.loads(l) for l in open(sys.argv[1])]" "$work/mcfull/samples.jsonl"
check mc-store-full-resumed 0 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mcfull" --resume \
  --threads 1 "${mc_args[@]}"
check mc-store-full-resumed-identical 0 cmp "$work/mc1/campaign.json" "$work/mcfull/campaign.json"
if command -v mpirun >/dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  # The limit would also stop Open MPI's shared-memory transport from sizing its segment: TCP over
  # the loopback interface, there on every host, carries the limited ranks' messages instead.
  mpi_tcp=(-n 2 --oversubscribe --mca btl self,tcp --mca btl_tcp_if_include lo)
  check mc-rank-1-store-full 2 timeout 300 mpirun "${mpi_tcp[@]}" bash -c "$(declare -f limited); limited \"\$@\"" \
    limited "$record_kib" 1 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mcmfull" "${mc_args[@]}"
  # Each rank prints its reason before it exits, but mpirun kills the other rank once one has
  # exited non-zero: which of the two messages is there depends on the scheduling (under load, a
  # single one). Either names what happened; that nothing hangs is the exit code within the timeout.
  either_text() {  # either_text NAME FILE EXTENDED_REGEX
    grep -qE -- "$3" "$2" || { echo "FAIL $1: /$3/ not in output"; cat "$2"; failures=$((failures + 1)); }
  }
  either_text mc-rank-1-store-full "$work/err" "another MPI rank stopped the campaign|cannot append to .*samples.jsonl"
  check mc-rank-0-cannot-begin 2 timeout 300 mpirun "${mpi_tcp[@]}" bash -c "$(declare -f limited); limited \"\$@\"" \
    limited 1 0 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mcm0" "${mc_args[@]}"
  either_text mc-rank-0-cannot-begin "$work/err" "MPI rank 0 could not write|cannot write .*samples.jsonl"
  check mc-rank-store-full-resumed 0 mpirun -n 2 --oversubscribe "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" \
    --out "$work/mcmfull" --resume "${mc_args[@]}"
  check mc-rank-store-full-identical 0 cmp "$work/mc1/campaign.json" "$work/mcmfull/campaign.json"
  unset OMPI_ALLOW_RUN_AS_ROOT OMPI_ALLOW_RUN_AS_ROOT_CONFIRM
fi
# One sample replayed alone with ancat run gives the campaign's figures for it.
check mc-replay 0 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/replay" --speed 250 \
  "${mc_args[@]:6}" --set damping.model=stochastic --set damping.seed=3 --set damping.sample=1
check mc-replay-identical 0 /usr/bin/python3 -c "
import json, sys
run = json.load(open(sys.argv[1]))['pantographs'][0]['stats']['20Hz']
lines = [json.loads(l) for l in open(sys.argv[2])]
assert 'campaign' in lines[0] and lines[0]['campaign']['seed'] == 3, lines[0]
line = [l for l in lines if l.get('kind') == 'stochastic' and l['index'] == 1 and l['speed_kmh'] == 250.0][0]
mc = line['pantographs'][0]['stats']['20Hz']
assert all(run[k] == mc[k] for k in mc), (run, mc)
print('replayed sample identical')" "$work/replay/summary.json" "$work/mc1/samples.jsonl"
# Several speeds as one batch (shared iteration matrix): each speed's figures are those of the run alone.
check run-speeds 0 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/speeds" --speeds 200,250km/h \
  "${mc_args[@]:6}" --set run.distance_m=6
expect_text run-speeds "$work/out" "2 speeds (200, 250 km/h) as one batch"
check run-speeds-alone 0 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/speed250" --speed 250 \
  "${mc_args[@]:6}" --set run.distance_m=6
check run-speeds-identical 0 /usr/bin/python3 -c "
import json, sys
batch, alone = (json.load(open(p)) for p in sys.argv[1:3])
assert batch['pantographs'] == alone['pantographs'] and batch['steps'] == alone['steps'], 'batched run differs'
print('batched run identical')" "$work/speeds/250kmh/summary.json" "$work/speed250/summary.json"
check run-speeds-and-speed 2 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/both" --speeds 200,250 \
  --speed 250
expect_text run-speeds-and-speed "$work/err" "give --speed or --speeds, not both"
[ "$(wc -l <"$work/mc1/samples.jsonl")" -eq 9 ] || { echo "FAIL mc: not a campaign line and 8 sample lines"; failures=$((failures + 1)); }
mkdir -p "$work/mc3"
head -n 4 "$work/mc1/samples.jsonl" >"$work/mc3/samples.jsonl"
printf '{"speed_kmh":250.0,"kind":"stoch' >>"$work/mc3/samples.jsonl"
check mc-resume 0 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mc3" --resume "${mc_args[@]}"
expect_text mc-resume "$work/out" "5 run(s) to do (3 already in samples.jsonl)"
check mc-resume-identical 0 cmp "$work/mc1/campaign.json" "$work/mc3/campaign.json"
# --resume refuses anything that would mix settings into the campaign, and says what differs; the
# campaign's files are left as they were.
cp "$work/mc3/samples.jsonl" "$work/mc3-before.jsonl"
check mc-resume-changed-setting 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mc3" --resume \
  "${mc_args[@]}" --set run.distance_m=3
expect_text mc-resume-changed-setting "$work/err" "refused: run.distance_m is 3 here but 4 in the campaign"
check mc-resume-changed-seed 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mc3" --resume \
  --samples 2 --seed 4 "${mc_args[@]:4}"
expect_text mc-resume-changed-seed "$work/err" "refused: the seed is 4 here but 3 in the campaign"
cp "$source_dir/examples/en50318-2002.toml" "$work/edited.toml"
echo "# a comment changes the file, not the settings" >>"$work/edited.toml"
mkdir -p "$work/mc4" && cp "$work/mc3/samples.jsonl" "$work/mc4/samples.jsonl"
check mc-resume-changed-file 2 "$ANCAT" mc "$work/edited.toml" --out "$work/mc4" --resume "${mc_args[@]}"
expect_text mc-resume-changed-file "$work/err" "refused: the input file differs from the campaign's (SHA-256"
cp "$source_dir/examples/damping-measurements-example.csv" "$work/dm.csv"
check mc-references 0 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mc6" \
  "${mc_args[@]:2}" --samples 0 --set "damping.measurements=$work/dm.csv"
sed -i '2s/0.01816/0.01817/' "$work/dm.csv"
check mc-resume-changed-measurements 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mc6" \
  --resume "${mc_args[@]:2}" --samples 0 --set "damping.measurements=$work/dm.csv"
expect_text mc-resume-changed-measurements "$work/err" "refused: the damping measurements differ (SHA-256"
check mc-resume-left-alone 0 cmp "$work/mc3/samples.jsonl" "$work/mc3-before.jsonl"
check mc-resume-more-samples 0 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mc3" --resume \
  "${mc_args[@]:2}" --samples 3
expect_text mc-resume-more-samples "$work/out" "2 run(s) to do (8 already in samples.jsonl)"
check mc-extended-summary 0 /usr/bin/python3 -c "
import json, os, sys
c = json.load(open(sys.argv[1] + '/campaign.json'))
assert c['complete'] is True and c['samples'] == 3, (c.get('complete'), c['samples'])
assert all(c['speeds'][v]['stochastic']['samples_ok'] == 3 for v in ('200', '250')), c['speeds']
assert not os.path.exists(sys.argv[1] + '/campaign.partial.json')
print('extended campaign summarised')" "$work/mc3"
# A damaged line inside the store (not the last, which an interruption may cut) is reported with
# its line number, never silently dropped; so is a run stored twice (issue #15 item 2).
mkdir -p "$work/mc7" "$work/mc8"
{ head -n 3 "$work/mc1/samples.jsonl"; printf '{"speed_kmh":200.0,"kind":"stoch\n'; tail -n +4 "$work/mc1/samples.jsonl"; } \
  >"$work/mc7/samples.jsonl"
check mc-resume-damaged-line 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mc7" --resume "${mc_args[@]}"
expect_text mc-resume-damaged-line "$work/err" "samples.jsonl:4: samples.jsonl: damaged run line (not valid JSON)"
{ cat "$work/mc1/samples.jsonl"; sed -n 3p "$work/mc1/samples.jsonl"; } >"$work/mc8/samples.jsonl"
# Which run line 3 holds depends on which member of a batch finished first: name it from the line.
repeated=$(sed -n 3p "$work/mc1/samples.jsonl" | /usr/bin/python3 -c \
  "import json, sys; r = json.load(sys.stdin); print(f\"the {r['kind']} run {r['index']} at {r['speed_kmh']:g} km/h\")")
check mc-resume-repeated-run 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mc8" --resume "${mc_args[@]}"
expect_text mc-resume-repeated-run "$work/err" "samples.jsonl:10: samples.jsonl: $repeated is already on line 3"
tail -n +2 "$work/mc1/samples.jsonl" >"$work/mc5.jsonl" && mkdir -p "$work/mc5" && mv "$work/mc5.jsonl" "$work/mc5/samples.jsonl"
check mc-resume-no-record 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mc5" --resume "${mc_args[@]}"
expect_text mc-resume-no-record "$work/err" "has no campaign record on its first line"
# A failing sample is recorded with its reason and the campaign goes on (here every run fails: the
# nonlinear Newton cannot reach 1e-30 m).
check mc-failing-samples 0 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mcf" "${mc_args[@]}" \
  --set run.formulation=nonlinear --set run.newton_tolerance_m=1e-30
check mc-failures-recorded 0 /usr/bin/python3 -c "
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1] + '/samples.jsonl')][1:]
assert len(lines) == 8 and all(l['status'] == 'failed' and 'Newton' in l['message'] for l in lines), lines[0]
c = json.load(open(sys.argv[1] + '/campaign.json'))
assert c['speeds']['200']['stochastic']['samples_failed'] == 2
print('failures recorded')" "$work/mcf"
check mc-no-overwrite 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mc1" "${mc_args[@]}"
expect_text mc-no-overwrite "$work/err" "samples.jsonl exists: pass --resume"

check run-bad-speed 2 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --speed 900 --out "$work/rb"
expect_text run-bad-speed "$work/err" "--speed: speed: must be in (0, 600) km/h"
# Speeds carry their unit: a bare number is km/h, m/s is converted; the header says km/h.
check run-speed-mps 0 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --speed 25m/s --out "$work/rs" \
  --set layout.span_count=3 --set mesh.element_length_m=1.0 --set mesh.contact_element_length_m=1.0 \
  --set run.distance_m=1
expect_text run-speed-mps "$work/out" "90 km/h"
check run-speed-unit 2 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --speed 83.3mps --out "$work/rb"
expect_text run-speed-unit "$work/err" "'83.3mps' is not a speed: a number (km/h), 300km/h or 83.3m/s"

check validate-bad-case 2 "$ANCAT" validate --case nope --out "$work/val"
expect_text validate-bad-case "$work/err" "--case: case: unknown case 'nope'"

# The EN 50318 validation and its start-point spread: tests/cli/validate_test.sh (ctest cli.validate_*).

bad_config() {  # bad_config NAME CODE EXPECTED_TEXT SED_EXPRESSION
  sed "$4" "$work/template.toml" >"$work/$1.toml"
  check "$1" "$2" "$ANCAT" shape "$work/$1.toml" --out "$work/$1" --set layout.span_count=2
  expect_text "$1" "$work/err" "$3"
  [ "$(wc -l <"$work/err")" -eq 1 ] || { echo "FAIL $1: error is not one line"; cat "$work/err"; failures=$((failures + 1)); }
}
bad_config missing-key 2 "wires.contact.tension_N: required key is missing" '/^tension_N = 20000.0/d'
presag_line=$(grep -n '^presag_m = 0.0 ' "$work/template.toml" | cut -d: -f1)
bad_config wrong-type 2 ":$presag_line: layout.presag_m: expected a number" 's/^presag_m = 0.0 /presag_m = "none"/'
bad_config negative-length 2 "layout.span_length_m: must be > 0" 's/^span_length_m = 60.0 /span_length_m = -60.0 /'
bad_config dropper-outside 2 "layout.dropper_positions_m: dropper at 61" 's/49.5, 55.0\]/49.5, 61.0]/'
bad_config unknown-key 2 "supports.stager_m: unknown key" 's/^stagger_m = 0.2 /stager_m = 0.2 /'
bad_config impossible-design 1 "the first-guess messenger is not above the contact wire" \
  's/^system_height_m = 1.2 /system_height_m = 0.3 /'
bad_config not-convergent 1 "shape finding did not converge in 1 iterations" 's/^max_iterations = 40/max_iterations = 1/'

# Identification: the synthetic example runs, its damping.csv feeds ancat damping; bad input is
# named by file, line and key.
check identify 0 "$ANCAT" identify "$source_dir/examples/identification/identify.toml" --out "$work/ident"
for f in damping.csv rayleigh.csv modes.csv stabilisation.csv zeta_curve.csv summary.json; do
  [ -s "$work/ident/$f" ] || { echo "FAIL identify: no $f"; failures=$((failures + 1)); }
done
expect_text identify "$work/ident/damping.csv" "wire,point,eta,passage,alpha_per_s,beta_s"
expect_text identify "$work/ident/stabilisation.csv" "wire,point,passage,order,f_Hz,zeta,status"
[ "$(wc -l <"$work/ident/damping.csv")" -eq 21 ] || { echo "FAIL identify: not 20 fits"; failures=$((failures + 1)); }
check identify-feeds-damping 0 "$ANCAT" damping "$source_dir/examples/gardermoen-s25.toml" --out "$work/idd" \
  --set damping.model=spatial --set "damping.measurements=$work/ident/damping.csv"
expect_text identify-feeds-damping "$work/out" "4 points from"
cp "$source_dir/examples/identification/"passage-1.csv "$work/"
printf '[identify]\n[[identify.channel]]\ncolumn = "contact_SA"\nwire = "feeder"\neta = 0.0\n[[identify.passage]]\nfile = "passage-1.csv"\n' >"$work/id-bad.toml"
check identify-bad-wire 2 "$ANCAT" identify "$work/id-bad.toml" --out "$work/idb"
expect_text identify-bad-wire "$work/err" "id-bad.toml:4: identify.channel[0].wire: must be"
check identify-missing-column 2 "$ANCAT" identify "$work/id-bad.toml" --out "$work/idb" \
  --set 'identify.channel=[{column = "nope", eta = 0.5}]'
expect_text identify-missing-column "$work/err" "passage-1.csv:2: nope: no such column in the header"
check identify-bad-method 2 "$ANCAT" identify "$source_dir/examples/identification/identify.toml" --out "$work/idb" \
  --set identify.method=fft
expect_text identify-bad-method "$work/err" "identify.method: must be"
# An integer no int holds (the conversion would be undefined: 2^32 became INT_MIN, read as "automatic").
check identify-huge-integer 2 "$ANCAT" identify "$source_dir/examples/identification/identify.toml" --out "$work/idb" \
  --set identify.block_rows=4294967296
expect_text identify-huge-integer "$work/err" "identify.block_rows: "
expect_text identify-huge-integer "$work/err" "(at most 2147483647)"
# Point and passage names go into CSV files (no quoting) and figure names: a comma or "/" refused.
check identify-point-name 2 "$ANCAT" identify "$work/id-bad.toml" --out "$work/idb" \
  --set 'identify.channel=[{column = "contact_SA", point = "SA/left", eta = 0.0}]'
expect_text identify-point-name "$work/err" "identify.channel[0].point: must not contain a comma, a quote, /"
check identify-passage-name 2 "$ANCAT" identify "$work/id-bad.toml" --out "$work/idb" \
  --set 'identify.channel=[{column = "contact_SA", eta = 0.0}]' \
  --set 'identify.passage=[{file = "passage-1.csv", name = "1, north"}]'
expect_text identify-passage-name "$work/err" "identify.passage[0].name: must not contain a comma"
# Resources: model orders bounded; a data matrix above --max-memory is refused before it is built
# (before: a large block_rows built it, or ran out of memory, with nothing shown).
check identify-huge-order 2 "$ANCAT" identify "$source_dir/examples/identification/identify.toml" --out "$work/idb" \
  --set identify.max_order=5000
expect_text identify-huge-order "$work/err" "identify.max_order: must be 1 to 1000"
check identify-max-memory 1 "$ANCAT" identify "$source_dir/examples/identification/identify.toml" --out "$work/idm" \
  --max-memory 1K
expect_text identify-max-memory "$work/err" "and its SVD need about"
expect_text identify-max-memory "$work/err" "above the memory limit of 1 kB: lower block_rows, rate_Hz or the window"
# A study without any fit, written over an earlier study's results: exit 1, the earlier fits
# removed (an old damping.csv would pass for this study's), summary.json saying why.
cp -r "$work/ident" "$work/ident-none"
check identify-no-fit 1 "$ANCAT" identify "$source_dir/examples/identification/identify.toml" --out "$work/ident-none" \
  --set identify.min_stable_fraction=1.0
expect_text identify-no-fit "$work/err" "no point and passage gave a Rayleigh fit"
for f in damping.csv rayleigh.csv zeta_curve.csv; do
  [ ! -e "$work/ident-none/$f" ] || { echo "FAIL identify-no-fit: an earlier study's $f is left"; failures=$((failures + 1)); }
done
expect_text identify-no-fit "$work/ident-none/summary.json" '"fitted": false'
expect_text identify-no-fit "$work/ident-none/summary.json" "no stable physical mode"
# η is written as given (before: the stream's 6 digits, 0.123457 for 0.123456789).
check identify-eta-digits 0 "$ANCAT" identify "$source_dir/examples/identification/identify.toml" --out "$work/ideta" \
  --set 'identify.channel=[{column = "contact_SA", point = "SA", eta = 0.123456789}]'
expect_text identify-eta-digits "$work/ideta/damping.csv" "contact,SA,0.123456789,1,"
# A damaged HDF5 record on which libhdf5 itself crashes (fuzz finding, issue #15): read in a child
# process, it comes back as one line naming the file, exit 2.
mkdir -p "$work/id-h5" && cp "$source_dir"/examples/identification/* "$work/id-h5/"
cp "$source_dir/tests/fuzz/regressions/hdf5_record/hdf5-library-null-dereference" "$work/id-h5/passage-5.h5"
check identify-damaged-h5 2 "$ANCAT" identify "$work/id-h5/identify.toml" --out "$work/id-h5/out"
expect_text identify-damaged-h5 "$work/err" "cannot read HDF5 record"
expect_text identify-damaged-h5 "$work/err" "the HDF5 library failed on it (killed by SIGSEGV): the file is damaged"
[ "$(wc -l <"$work/err")" -eq 1 ] || { echo "FAIL identify-damaged-h5: error is not one line"; cat "$work/err"; failures=$((failures + 1)); }

# Closed loop: a passage simulated with known Rayleigh damping (α = 0.2 1/s, β = 3e-4 s) on the
# 3-span EN 50318 line, the pantograph lowered at 61 m so that the catenary then vibrates freely;
# the uplift of six points, resampled to a uniform 2 ms grid, identified jointly (ERA) gives α and β
# back within 10 %.
check closed-loop-run 0 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/cl" --speed 20 \
  --set layout.span_count=3 --set mesh.element_length_m=1.0 --set mesh.contact_element_length_m=1.0 \
  --set run.time_step_s=2e-3 --set run.formulation=linearised --set run.planar=true \
  --set damping.alpha_per_s=0.2 --set damping.beta_s=3e-4 \
  --set "run.uplift_points_m=[20.0, 45.0, 75.0, 90.0, 100.0, 140.0]" \
  --set 'run.pantograph=[{model = "en50318-2002", start_m = 60.0, lower_at_m = 61.0}]'
/usr/bin/python3 -c "
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1]); t = f['time_s'][:]; u = f['point_uplift_m'][:]
grid = np.arange(0.0, t[-1], 0.002)
np.savetxt(sys.argv[2], np.column_stack([grid] + [np.interp(grid, t, row) for row in u]), delimiter=',',
           header='time_s,' + ','.join('p%d' % k for k in range(len(u))), comments='')" \
  "$work/cl/series.h5" "$work/cl/uplift.csv"
{ printf '[identify]\nmethod = "era"\njoint = true\nrate_Hz = 50.0\nfrequency_range_Hz = [0.5, 10.0]\n'
  printf 'window_s = [2.0, 10.7]\n'
  for k in 0 1 2 3 4 5; do printf '[[identify.channel]]\ncolumn = "p%d"\neta = 0.5\n' "$k"; done
  printf '[[identify.passage]]\nfile = "uplift.csv"\n'; } >"$work/cl/identify.toml"
check closed-loop-identify 0 "$ANCAT" identify "$work/cl/identify.toml" --out "$work/cl/id"
check closed-loop-recovers-alpha-beta 0 /usr/bin/python3 -c "
import csv, sys
r = next(csv.DictReader(open(sys.argv[1])))
a, b = float(r['alpha_per_s']), float(r['beta_s'])
print('closed loop: alpha %.4f (0.2), beta %.3e (3e-4), %s modes' % (a, b, r['modes']))
assert abs(a / 0.2 - 1) < 0.10 and abs(b / 3e-4 - 1) < 0.10, (a, b)" "$work/cl/id/rayleigh.csv"
# The same with automatic windows: each channel's differs, the joint record starts at the latest.
grep -v '^window_s' "$work/cl/identify.toml" >"$work/cl/identify-auto.toml"
check closed-loop-automatic-window 0 "$ANCAT" identify "$work/cl/identify-auto.toml" --out "$work/cl/ida" \
  --set identify.threshold=0.95 --set identify.guard_s=0.5
check closed-loop-automatic-window-recovers 0 /usr/bin/python3 -c "
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
a, b = float(rows[0]['alpha_per_s']), float(rows[0]['beta_s'])
assert len({r['window_start_s'] for r in rows}) == 1  # one joint window
assert abs(a / 0.2 - 1) < 0.10 and abs(b / 3e-4 - 1) < 0.10, (a, b)" "$work/cl/ida/rayleigh.csv"

# Resources (issue #15 item 4): a model over --max-memory stops before it is built, with the
# figures; a bad size, an --out that cannot be created and a full disk are exit 2 naming the path,
# and a full disk leaves no half-written file.
check run-max-memory 2 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/mem" --max-memory 10M
expect_text run-max-memory "$work/err" "--max-memory: max_memory: the model needs about"
[ -e "$work/mem" ] && { echo "FAIL run-max-memory: results folder created"; failures=$((failures + 1)); }
check mc-max-memory 2 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mem" --threads 64 \
  --max-memory 1G "${mc_args[@]:2}"
expect_text mc-max-memory "$work/err" "use fewer --threads"
check run-max-memory-bad 2 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --max-memory lots
expect_text run-max-memory-bad "$work/err" "'lots' is not a size"
touch "$work/a-file"
check run-out-unwritable 2 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/a-file/sub" "${mc_args[@]:6}"
expect_text run-out-unwritable "$work/err" "cannot create folder $work/a-file/sub"
mkdir -p "$work/full"
if mount -t tmpfs -o size=64k tmpfs "$work/full" 2>/dev/null; then
  check run-disk-full 2 "$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/full/run" "${mc_args[@]:6}" \
    --set run.distance_m=60
  expect_text run-disk-full "$work/err" "$work/full/run/series.h5"
  leftovers=$(find "$work/full" -name '*.tmp.*' | wc -l)
  [ "$leftovers" -eq 0 ] || { echo "FAIL run-disk-full: $leftovers half-written file(s) left"; failures=$((failures + 1)); }
  umount "$work/full"
else
  echo "skip run-disk-full: cannot mount a small tmpfs here (not root?)"
fi

# Interrupts (issue #15 item 2). SIGTERM stops ancat run at the next step: what was simulated is
# written (summary.json "status": "interrupted", series.h5) and it exits 143.
wait_for_text() {  # wait_for_text FILE TEXT: up to 60 s
  for _ in $(seq 600); do grep -qF -- "$2" "$1" 2>/dev/null && return 0; sleep 0.1; done
  return 1
}
"$ANCAT" run "$source_dir/examples/en50318-2002.toml" --out "$work/int" "${mc_args[@]:6:2}" --set run.distance_m=110 \
  >"$work/int.out" 2>"$work/int.err" &
runner=$!
wait_for_text "$work/int.out" "shape finding:" && sleep 1
kill -TERM "$runner"; wait "$runner"; code=$?
[ "$code" -eq 143 ] || { echo "FAIL run-sigterm: exit $code, expected 143"; cat "$work/int.out" "$work/int.err"; failures=$((failures + 1)); }
expect_text run-sigterm "$work/int.err" "interrupted by SIGTERM at t = "
check run-sigterm-written 0 /usr/bin/python3 -c "
import json, sys, h5py
s = json.load(open(sys.argv[1] + '/summary.json'))
assert s['status'] == 'interrupted' and not s['completed'] and 0 < s['time_reached_s'] < 110 / (300 / 3.6), s['status']
with h5py.File(sys.argv[1] + '/series.h5') as f:
    assert abs(f['time_s'][-1] - s['time_reached_s']) < 1e-12
print('interrupted at t = %.3f s, written' % s['time_reached_s'])" "$work/int"
# SIGTERM during ancat mc: the finished runs are on disk, the ones in flight abandoned, exit 143;
# --resume completes the campaign to the campaign.json of an uninterrupted one.
int_args=(--samples 2 --seed 3 --speeds 200,250 "${mc_args[@]:6:2}" --set run.distance_m=40
          --set run.formulation=linearised --set "damping.measurements=$source_dir/examples/damping-measurements-example.csv")
check mc-uninterrupted 0 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mcu" "${int_args[@]}"
"$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mci" "${int_args[@]}" >"$work/mci.out" 2>"$work/mci.err" &
runner=$!
wait_for_text "$work/mci.out" "[2/"
kill -TERM "$runner"; wait "$runner"; code=$?
[ "$code" -eq 143 ] || { echo "FAIL mc-sigterm: exit $code, expected 143"; cat "$work/mci.out" "$work/mci.err"; failures=$((failures + 1)); }
expect_text mc-sigterm "$work/mci.err" "interrupted by SIGTERM: "
[ -e "$work/mci/campaign.json" ] && { echo "FAIL mc-sigterm: campaign.json written"; failures=$((failures + 1)); }
# ... but campaign.partial.json summarises exactly the runs stored, and says it is not complete.
check mc-sigterm-partial 0 /usr/bin/python3 -c "
import json, sys
p = json.load(open(sys.argv[1] + '/campaign.partial.json'))
runs = [json.loads(l) for l in open(sys.argv[1] + '/samples.jsonl')][1:]
assert p['complete'] is False, p.get('complete')
for v in ('200', '250'):
    stored = [r for r in runs if r['speed_kmh'] == float(v)]
    s = [r for r in stored if r['kind'] == 'stochastic']
    assert p['speeds'][v]['stochastic']['samples_ok'] == len(s), (v, p['speeds'][v]['stochastic'], len(s))
    for kind in ('constant', 'mean_spatial'):
        assert (p['speeds'][v][kind] is None) == (not any(r['kind'] == kind for r in stored)), (v, kind)
assert 2 <= len(runs) < 8, len(runs)
print('partial summary of', len(runs), 'runs')" "$work/mci"
check mc-sigterm-resume 0 "$ANCAT" mc "$source_dir/examples/en50318-2002.toml" --out "$work/mci" --resume "${int_args[@]}"
check mc-sigterm-resume-identical 0 cmp "$work/mcu/campaign.json" "$work/mci/campaign.json"
for d in mcu mci; do
  [ -e "$work/$d/campaign.partial.json" ] && { echo "FAIL mc-partial-removed: $d"; failures=$((failures + 1)); }
done

finish "CLI"
