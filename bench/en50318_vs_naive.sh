#!/usr/bin/env bash
# Issue #14's EN 50318 target against its fixed yardstick: the EN 50318:2002 case at 300 km/h with
# run.band = "20Hz" (0.25 m, dt 5e-4 s), linearised planar (the fast path), and the naive planar
# Python model of bench/naive_planar_reference.py on the same mesh and time step, one core each
# (taskset -c 0), in this one call. Prints both and ancat's speed-up per simulated second (target
# >= 15), and ancat's real-time factor (target >= 10).
#   bench/en50318_vs_naive.sh [DISTANCE_M]   (default 480: the standard's whole run)
set -euo pipefail
cd "$(dirname "$0")/.."
distance=${1:-480}
ancat=build/release/apps/ancat/ancat
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
taskset -c 0 "$ancat" run examples/en50318-2002.toml --out "$out/en" --set 'run.band="20Hz"' \
  --set run.formulation=linearised --set run.planar=true --set run.distance_m="$distance" >/dev/null
naive=$(taskset -c 0 /usr/bin/python3 bench/naive_planar_reference.py 0.25 5e-4 "$distance")
echo "$naive"
/usr/bin/python3 - "$out/en/summary.json" "$naive" <<'PY'
import json, re, sys
s = json.load(open(sys.argv[1]))
per_s = s["wall_time_s"] / s["simulated_time_s"]
naive = float(re.search(r"([0-9.]+) s per simulated s", sys.argv[2]).group(1))
print(f"ancat (linearised planar, 20Hz preset): {s['dof']} DOF, {s['steps']} steps, wall {s['wall_time_s']:.2f} s for "
      f"{s['simulated_time_s']:.3f} s simulated, {per_s:.3f} s per simulated s, real-time factor "
      f"{s['real_time_factor']:.2f} (target >= 10)")
print(f"ancat against the naive planar Python reference per simulated second: {naive / per_s:.2f}x (target >= 15)")
PY
