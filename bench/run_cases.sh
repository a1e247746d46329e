#!/usr/bin/env bash
# Whole-run benchmarks (issue #4): wall time and real-time factor of `ancat run` on the named cases,
# one core (taskset -c 0), Release build. Usage: bench/run_cases.sh [quick]
#   quick: short distances only (a few minutes); without it the EN 50318 case runs in full.
set -euo pipefail
cd "$(dirname "$0")/.."
ancat=build/release/apps/ancat/ancat
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
distance_en=480
[ "${1:-}" = quick ] && distance_en=60

report() {  # report NAME SUMMARY
  python3 - "$1" "$2" <<'PY'
import json, sys
s = json.load(open(sys.argv[2]))
steps = max(s["steps"], 1)
print(f'{sys.argv[1]:58s} dof {s["dof"]:6d}  steps {s["steps"]:6d}  wall {s["wall_time_s"]:8.2f} s  '
      f'simulated {s["simulated_time_s"]:6.3f} s  RTF {s["real_time_factor"]:6.3f}  '
      f'{1e3 * s["wall_time_s"] / steps:6.2f} ms/step  newton/step {s["newton_iterations"] / steps:4.2f}')
PY
}

for variant in nonlinear linearised linearised-planar; do
  formulation=${variant%-planar}
  planar=false; [ "$variant" != "$formulation" ] && planar=true
  taskset -c 0 "$ancat" run examples/en50318-2002.toml --out "$out/en-$variant" \
    --set run.distance_m=$distance_en --set run.formulation=$formulation --set run.planar=$planar > /dev/null
  report "EN 50318:2002, 300 km/h, 0.25 m, dt 5e-4 s, $variant, ${distance_en} m" "$out/en-$variant/summary.json"
done

# Gardermoen, 2 pantographs, 220 km/h, 0-200 Hz settings (contact wire 0.1 m, dt 1e-4 s): a short
# stretch; the per-step cost scales the full run (≈ 719 m, 118 000 steps).
# The per-step cost is the difference of two distances, so that the start-up (static lift,
# factorisation) drops out.
distance_gm=20
[ "${1:-}" = quick ] && distance_gm=6
for variant in nonlinear linearised linearised-planar; do
  formulation=${variant%-planar}
  planar=false; [ "$variant" != "$formulation" ] && planar=true
  for d in 1 $distance_gm; do
    taskset -c 0 "$ancat" run examples/gardermoen-s25.toml --out "$out/gm-$variant-$d" \
      --set run.distance_m=$d --set run.time_step_s=1e-4 --set mesh.contact_element_length_m=0.1 \
      --set mesh.element_length_m=0.25 --set run.formulation=$formulation --set run.planar=$planar > /dev/null
  done
  report "Gardermoen, 2 x DSA380, 220 km/h, 0.1 m, dt 1e-4 s, $variant, $distance_gm m" "$out/gm-$variant-$distance_gm/summary.json"
  python3 - "$out/gm-$variant-1/summary.json" "$out/gm-$variant-$distance_gm/summary.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
per_step = (b["wall_time_s"] - a["wall_time_s"]) / (b["steps"] - a["steps"])
steps = 719.0 / (220 / 3.6) / 1e-4
print(f'{"":58s} marginal {1e3 * per_step:6.2f} ms/step -> full run (719 m, {steps:.0f} steps) {per_step * steps / 60:5.1f} min')
PY
done
