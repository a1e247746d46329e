#!/usr/bin/env bash
# Whole-run benchmarks (issue #4): wall time and real-time factor of `ancat run` on the named cases,
# one core (taskset -c 0), Release build. Usage: bench/run_cases.sh [quick] [OLD]
#   quick: short distances only (a few minutes); without it the EN 50318 case runs in full.
#   OLD: the build to compare with: an ancat binary, or a git revision built in build/ref-<rev>
#        (default: HEAD when src/ or apps/ have uncommitted changes, else HEAD~1; "none": this
#        build alone). Each case runs with it and with this build in turn, and both lines are
#        printed with the ratio of their wall times (and of their marginal per-step costs).
set -euo pipefail
cd "$(dirname "$0")/.."
new=build/release/apps/ancat/ancat
mode=${1:-}
old=${2:-}
[ -n "$mode" ] && [ "$mode" != quick ] && [ -z "$old" ] && { old=$mode; mode=; }
source bench/seed_case.sh
if [ -z "$old" ]; then  # the previous build: the last commit when the tree has changes, else the one before
  old=HEAD~1
  git diff --quiet HEAD -- src apps CMakeLists.txt || old=HEAD
fi
old_given=$old
if [ "$old" = none ]; then
  old=
  bench_provenance ""
  echo "# OLD none: this build's figures alone"
else
  old=$(ancat_of "$old")
  bench_provenance "$old" "$old_given"
fi
scratch_folder
distance_en=480
[ "$mode" = quick ] && distance_en=60
sides=(new)
[ -n "$old" ] && sides=(old new)

report() {  # report NAME SUMMARY [OLD_SUMMARY]
  python3 - "$@" <<'PY'
import json, sys
s = json.load(open(sys.argv[2]))
steps = max(s["steps"], 1)
ratio = ""
if len(sys.argv) > 3:
    o = json.load(open(sys.argv[3]))
    ratio = f'  new/old wall {s["wall_time_s"] / o["wall_time_s"]:5.3f}'
print(f'{sys.argv[1]:62s} dof {s["dof"]:6d}  steps {s["steps"]:6d}  wall {s["wall_time_s"]:8.2f} s  '
      f'simulated {s["simulated_time_s"]:6.3f} s  RTF {s["real_time_factor"]:6.3f}  '
      f'{1e3 * s["wall_time_s"] / steps:6.2f} ms/step  newton/step {s["newton_iterations"] / steps:4.2f}{ratio}')
PY
}

binary() { if [ "$1" = old ]; then echo "$old"; else echo "$new"; fi; }

for variant in nonlinear linearised linearised-planar; do
  formulation=${variant%-planar}
  planar=false; [ "$variant" != "$formulation" ] && planar=true
  for side in "${sides[@]}"; do
    taskset -c 0 "$(binary "$side")" run examples/en50318-2002.toml --out "$out/$side-en-$variant" \
      --set run.distance_m=$distance_en --set run.formulation=$formulation --set run.planar=$planar > /dev/null
    extra=(); [ "$side" = new ] && [ -n "$old" ] && extra=("$out/old-en-$variant/summary.json")
    report "$side: EN 50318:2002, 300 km/h, 0.25 m, dt 5e-4 s, $variant, ${distance_en} m" \
      "$out/$side-en-$variant/summary.json" "${extra[@]}"
  done
done

# Gardermoen, 2 pantographs, 220 km/h, 0-200 Hz settings (contact wire 0.1 m, dt 1e-4 s): a short
# stretch; the per-step cost scales the full run (≈ 719 m, 118 000 steps).
# The per-step cost is the difference of two distances, so that the start-up (static lift,
# factorisation) drops out.
distance_gm=20
[ "$mode" = quick ] && distance_gm=6
gardermoen=$out/gardermoen-s25.toml  # this case gives its mesh and step itself
seed_case_line "$gardermoen"
for variant in nonlinear linearised linearised-planar; do
  formulation=${variant%-planar}
  planar=false; [ "$variant" != "$formulation" ] && planar=true
  for side in "${sides[@]}"; do
    for d in 1 $distance_gm; do
      taskset -c 0 "$(binary "$side")" run "$gardermoen" --out "$out/$side-gm-$variant-$d" \
        --set run.distance_m=$d --set run.time_step_s=1e-4 --set mesh.contact_element_length_m=0.1 \
        --set mesh.element_length_m=0.25 --set run.formulation=$formulation --set run.planar=$planar > /dev/null
    done
    extra=(); [ "$side" = new ] && [ -n "$old" ] && extra=("$out/old-gm-$variant-$distance_gm/summary.json")
    report "$side: Gardermoen, 2 x DSA380, 220 km/h, 0.1 m, dt 1e-4 s, $variant, $distance_gm m" \
      "$out/$side-gm-$variant-$distance_gm/summary.json" "${extra[@]}"
    marginal=("$out/$side-gm-$variant-1/summary.json" "$out/$side-gm-$variant-$distance_gm/summary.json")
    [ "$side" = new ] && [ -n "$old" ] &&
      marginal+=("$out/old-gm-$variant-1/summary.json" "$out/old-gm-$variant-$distance_gm/summary.json")
    python3 - "${marginal[@]}" <<'PY'
import json, sys
def marginal(near, far):
    a, b = json.load(open(near)), json.load(open(far))
    wall = b["wall_time_s"] - a["wall_time_s"]
    return wall / (b["steps"] - a["steps"]), (b["simulated_time_s"] - a["simulated_time_s"]) / wall
per_step, rtf = marginal(*sys.argv[1:3])
steps = 719.0 / (220 / 3.6) / 1e-4
ratio = f"  new/old marginal {per_step / marginal(*sys.argv[3:5])[0]:5.3f}" if len(sys.argv) > 3 else ""
print(f'{"":62s} marginal {1e3 * per_step:6.2f} ms/step, RTF {rtf:6.4f} -> full run (719 m, {steps:.0f} steps) '
      f'{per_step * steps / 60:5.1f} min{ratio}')
PY
  done
done
