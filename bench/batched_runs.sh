#!/usr/bin/env bash
# Batched runs (issue #14 item 1): the seed case at 0-200 Hz settings (Gardermoen, 2 x DSA380,
# contact wire 0.1 m, others 0.25 m, dt 1e-4 s, linearised) at the five speeds of Section V,
# one core (taskset -c 0), Release build. Three ways, in turn, in one call:
#   old:   OLD binary, the five runs one after the other (`ancat run --speed S` each);
#   alone: this build, the same;
#   batch: this build, `ancat run --speeds 160,190,220,250,280` (one batch on one shared factor).
# The marginal cost per run-step is the difference between two distances (start-up drops out).
#   bench/batched_runs.sh OLD [quick] [planar|3d]   (OLD: an ancat binary or a git revision; quick: 2 m and 6 m)
set -euo pipefail
cd "$(dirname "$0")/.."
old=${1:?usage: bench/batched_runs.sh OLD [quick] [planar|3d]}
new=build/release/apps/ancat/ancat
mode=${2:-}
reduction=${3:-planar}
planar=true; [ "$reduction" = 3d ] && planar=false
near=2; far=12
[ "$mode" = quick ] && far=6
speeds=(160 190 220 250 280)
source bench/seed_case.sh
old_given=$old
old=$(ancat_of "$old")
bench_provenance "$old" "$old_given"
scratch_folder
line=$out/gardermoen-s25.toml
seed_case_line "$line"
settings=("${seed_case_200hz[@]}" --set run.planar=$planar)
for d in $near $far; do
  for s in "${speeds[@]}"; do
    taskset -c 0 "$old" run "$line" "${settings[@]}" --set run.distance_m=$d --speed "$s" --out "$out/old-$d/${s}kmh" >/dev/null
    taskset -c 0 "$new" run "$line" "${settings[@]}" --set run.distance_m=$d --speed "$s" --out "$out/alone-$d/${s}kmh" >/dev/null
  done
  taskset -c 0 "$new" run "$line" "${settings[@]}" --set run.distance_m=$d --speeds "$(IFS=,; echo "${speeds[*]}")" \
    --out "$out/batch-$d" >/dev/null
done
python3 - "$out" $near $far "$reduction" "${speeds[@]}" <<'PY'
import json, sys
out, near, far, reduction, speeds = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]
def load(way, d):
    return [json.load(open(f"{out}/{way}-{d}/{s}kmh/summary.json")) for s in speeds]
def wall(way, runs):  # one after the other: the sum; a batch: its longest run (they start together)
    return max(r["wall_time_s"] for r in runs) if way == "batch" else sum(r["wall_time_s"] for r in runs)
print(f"Gardermoen, 2 x DSA380, 0.1 m / 0.25 m, dt 1e-4 s, linearised, {reduction}, speeds {','.join(speeds)} km/h;"
      f" marginal cost from {near} m to {far} m, one core")
base = None
for way in ("old", "alone", "batch"):
    a, b = load(way, near), load(way, far)
    steps = sum(r["steps"] for r in b) - sum(r["steps"] for r in a)
    simulated = sum(r["simulated_time_s"] for r in b) - sum(r["simulated_time_s"] for r in a)
    seconds = wall(way, b) - wall(way, a)
    per_step = seconds / steps
    base = base or per_step
    full = sum(719.0 / (float(s) / 3.6) / 1e-4 for s in speeds) * per_step / 60
    print(f"  {way:6s} {1e3 * per_step:6.3f} ms per run-step  real-time factor {simulated / seconds:6.4f}"
          f"  old/this {base / per_step:5.2f}x  -> the five full runs (719 m) {full:6.1f} min")
PY
