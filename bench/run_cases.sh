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

for formulation in nonlinear linearised; do
  taskset -c 0 "$ancat" run examples/en50318-2002.toml --out "$out/en-$formulation" \
    --set run.distance_m=$distance_en --set run.formulation=$formulation > /dev/null
  report "EN 50318:2002, 300 km/h, 0.25 m, dt 5e-4 s, $formulation, ${distance_en} m" "$out/en-$formulation/summary.json"
done

# Gardermoen, 2 pantographs, 220 km/h, 0-200 Hz settings (contact wire 0.1 m, dt 1e-4 s): a short
# stretch; the per-step cost scales the full run (≈ 719 m, 118 000 steps).
for formulation in nonlinear linearised; do
  taskset -c 0 "$ancat" run examples/gardermoen-s25.toml --out "$out/gm-$formulation" \
    --set run.distance_m=2 --set run.time_step_s=1e-4 --set mesh.contact_element_length_m=0.1 \
    --set mesh.element_length_m=0.25 --set run.formulation=$formulation > /dev/null
  report "Gardermoen, 2 x DSA380, 220 km/h, 0.1 m, dt 1e-4 s, $formulation, 2 m" "$out/gm-$formulation/summary.json"
done
