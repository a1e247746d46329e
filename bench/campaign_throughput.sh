#!/usr/bin/env bash
# Campaign throughput (issue #14's target: >= 100 runs per hour on this 2-core machine): `ancat mc`
# on the seed case at 0-200 Hz settings (Gardermoen, 2 x DSA380, contact wire 0.1 m, others
# 0.25 m, dt 1e-4 s, linearised planar), spatial damping from examples/damping-measurements-example.csv,
# the five speeds of Section V per sample (the constant and mean-spatial references and SAMPLES
# stochastic samples at each), --threads 2 (both cores: run it on an otherwise idle machine), Release
# build; OLD and this build in turn, in one call.
# Each campaign runs over two distances; the difference (start-up — shape finding, one factor per
# damping model — drops out) gives the wall time per run and metre, and from it the runs per hour of
# campaigns over the seed case's 719.4 m.
#   bench/campaign_throughput.sh OLD [quick] [SAMPLES]
#     OLD: an ancat binary or a git revision (bench/seed_case.sh's ancat_of); quick: 1 m and 4 m
#     (else 2 m and 10 m); SAMPLES: stochastic samples per speed (default 2)
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/seed_case.sh
seed_case_setup "bench/campaign_throughput.sh OLD [quick] [SAMPLES]" "$@"
samples=${3:-2}
near=2; far=10
[ "$mode" = quick ] && { near=1; far=4; }
speeds=160,190,220,250,280
settings=("${seed_case_200hz[@]}" --set run.planar=true)
for side in old new; do
  binary=$new; [ "$side" = old ] && binary=$old
  for d in $near $far; do
    start=$(date +%s.%N)
    "$binary" mc "$line" "${settings[@]}" --set run.distance_m=$d --samples "$samples" --seed 1 --speeds $speeds \
      --threads 2 --out "$out/$side-$d" >/dev/null
    end=$(date +%s.%N)
    echo "$start $end" >"$out/$side-$d.wall"
  done
done
python3 - "$out" "$near" "$far" <<'PY'
import json, sys
out, near, far = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
def measured(side, d):
    start, end = (float(v) for v in open(f"{out}/{side}-{d:g}.wall").read().split())
    campaign = json.load(open(f"{out}/{side}-{d:g}/campaign.json"))
    runs = 0
    for entry in campaign["speeds"].values():
        runs += sum(entry[k] is not None for k in ("constant", "mean_spatial"))
        runs += entry["stochastic"]["samples_ok"] + entry["stochastic"]["samples_failed"]
    return end - start, runs
line_m = 719.4  # the seed case's run: the statistics' spans 6-13 and the pantographs' separation
figures = {}
for side in ("old", "new"):
    (wall_near, runs), (wall_far, runs_far) = measured(side, near), measured(side, far)
    assert runs == runs_far, (runs, runs_far)
    per_run_metre = (wall_far - wall_near) / (runs * (far - near))
    figures[side] = 3600.0 / (per_run_metre * line_m)
    print(f"{side}: {runs} runs, wall {wall_near:6.1f} s over {near:g} m, {wall_far:6.1f} s over {far:g} m: "
          f"{1e3 * per_run_metre:7.1f} ms per run-metre -> {figures[side]:5.1f} runs per hour of {line_m:g} m"
          + (f"  new/old {figures['new'] / figures['old']:5.3f}" if side == "new" else ""))
PY
