#!/usr/bin/env bash
# Mixed precision (issue #14 item 2): run.precision = "double" against "mixed" (the factor and the
# packed M and C in float, K in double, sums in double) with this build, and OLD (an earlier ancat binary or git revision, double) beside
# them, in one call, one core (taskset -c 0), Release build. Cases: the seed case at 0-200 Hz
# settings (Gardermoen, 2 x DSA380, 220 km/h, contact wire 0.1 m, others 0.25 m, dt 1e-4 s,
# linearised), planar and 3D. Marginal ms/step = difference of two distances (start-up drops
# out); each figure is the least of REPS interleaved repetitions (this VM's timings scatter).
# Also prints the largest relative difference of any 20/200 Hz statistic, mixed vs double.
#   bench/mixed_precision.sh OLD [quick] [REPS]   (quick: 1 m and 5 m; else 1 m and 12 m)
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/seed_case.sh
seed_case_setup "bench/mixed_precision.sh OLD [quick] [REPS]" "$@"
near=1; far=12
[ "$mode" = quick ] && far=5
settings=("${seed_case_200hz[@]}")
for reduction in planar 3d; do
  planar=true; [ "$reduction" = 3d ] && planar=false
  for rep in $(seq "$reps"); do
    for way in old double mixed; do
      for d in $near $far; do
        binary=$new; extra=()
        [ "$way" = old ] && binary=$old
        [ "$way" = mixed ] && extra=(--set run.precision=mixed)
        taskset -c 0 "$binary" run "$line" "${settings[@]}" --set run.planar=$planar "${extra[@]}" \
          --set run.distance_m=$d --out "$out/$reduction-$way-$d-$rep" >/dev/null
      done
    done
  done
  python3 - "$out" "$reduction" "$near" "$far" "$reps" <<'PY'
import json, sys
out, reduction, near, far, reps = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5])
def load(way, d, rep):
    return json.load(open(f"{out}/{reduction}-{way}-{d}-{rep}/summary.json"))
best, rtf = {}, {}
for way in ("old", "double", "mixed"):
    per_step = []
    for rep in range(1, reps + 1):
        a, b = load(way, near, rep), load(way, far, rep)
        wall = b["wall_time_s"] - a["wall_time_s"]
        # RTF from the simulated time, not 1e-4 s per step: steps cut for contact events are shorter.
        per_step.append((wall / (b["steps"] - a["steps"]), (b["simulated_time_s"] - a["simulated_time_s"]) / wall))
    best[way], rtf[way] = min(per_step)
steps = 719.0 / (220 / 3.6) / 1e-4
for way in ("old", "double", "mixed"):
    print(f"{reduction:6s} {way:7s} {1e3 * best[way]:6.3f} ms/step  RTF {rtf[way]:6.4f}  "
          f"full run (719 m) {best[way] * steps / 60:5.1f} min  vs old {best['old'] / best[way]:5.2f}x")
a = load("double", far, 1); b = load("mixed", far, 1)
largest = 0.0
for p, q in zip(a["pantographs"], b["pantographs"]):
    for band in ("20Hz", "200Hz"):
        for key, value in p["stats"][band].items():
            if isinstance(value, float) and value != 0.0:
                largest = max(largest, abs(q["stats"][band][key] - value) / abs(value))
print(f"{reduction:6s} largest relative difference of a 20/200 Hz statistic, mixed vs double: {largest:.2e}")
PY
done
