#!/usr/bin/env bash
# Spatial (element-wise) damping, the Monte Carlo's workload (issue #14): this build against OLD
# (an earlier ancat binary or git revision) in one call, one core (taskset -c 0), Release build. The seed case at 0-200 Hz
# settings (Gardermoen, 2 x DSA380, contact wire 0.1 m, others 0.25 m, dt 1e-4 s, linearised,
# damping.model = "spatial" on examples/damping-measurements-example.csv):
#   single run at 220 km/h, planar and 3D;
#   the Section V batch: `ancat run --speeds 250,280` (one sample's two speeds on one factor), planar.
# Marginal CPU time between two distances (start-up drops out), least of REPS interleaved
# repetitions (this VM's timings scatter by +-5 %; a second process on the other core slows both).
#   bench/spatial_damping.sh OLD [quick] [REPS]   (quick: 2 m and 6 m; else 2 m and 12 m)
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/seed_case.sh
seed_case_setup "bench/spatial_damping.sh OLD [quick] [REPS]" "$@"
near=2; far=12
[ "$mode" = quick ] && far=6
settings=("${seed_case_200hz[@]}" --set 'damping.model="spatial"')
for case in planar 3d batch; do
  planar=true; [ "$case" = 3d ] && planar=false
  speeds=(--speed 220); [ "$case" = batch ] && speeds=(--speeds 250,280)
  runs=1; [ "$case" = batch ] && runs=2
  for rep in $(seq "$reps"); do
    for side in old new; do
      binary=$new; [ "$side" = old ] && binary=$old
      for d in $near $far; do
        cpu_seconds taskset -c 0 "$binary" run "$line" "${settings[@]}" --set run.planar=$planar "${speeds[@]}" \
          --set run.distance_m=$d --out "$out/$case-$side-$d-$rep" >"$out/$case-$side-$d-$rep.cpu"
      done
    done
  done
  python3 - "$out" "$case" "$near" "$far" "$reps" "$runs" <<'PY'
import sys
out, case, near, far, reps, runs = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5]), int(sys.argv[6])
best, wall = {}, {}
for side in ("old", "new"):
    figures = lambda d, rep: [float(v) for v in open(f"{out}/{case}-{side}-{d:g}-{rep}.cpu").read().split()]
    extra = [(figures(far, rep)[0] - figures(near, rep)[0], figures(far, rep)[1] - figures(near, rep)[1])
             for rep in range(1, reps + 1)]
    best[side], wall[side] = min(extra)  # the repetition with the least CPU time, and its wall time
speeds = [220.0] if case != "batch" else [250.0, 280.0]
run_steps = sum((far - near) / (s / 3.6) / 1e-4 for s in speeds)  # steps of all runs over the extra distance
simulated = sum((far - near) / (s / 3.6) for s in speeds)  # simulated seconds of all runs over it
for side in ("old", "new"):
    print(f"{case:6s} {side}: {best[side]:7.2f} s CPU, {wall[side]:7.2f} s wall for the extra {far - near:g} m of "
          f"{runs} run(s)  {1e3 * best[side] / run_steps:6.3f} ms per run-step  RTF {simulated / wall[side]:6.4f}"
          + (f"  new/old {best['new'] / best['old']:5.3f}" if side == "new" else ""))
PY
done
