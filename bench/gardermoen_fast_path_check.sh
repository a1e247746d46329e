#!/usr/bin/env bash
# The fast path against the nonlinear model on the seed case at 0-200 Hz settings (issue #14
# item 4): Gardermoen, 2 x DSA380 200 m apart, run.band = "200Hz" (contact wire 0.1 m, others
# 0.25 m) with dt 1e-4 s (the preset's step, set explicitly: the figures of docs/validation.md §3.2), 3D with the example's stagger, constant Rayleigh damping, 220 and 280 km/h,
# analysis over spans 6-9 (310-510 m, four spans) for both pantographs. Prints every 20 Hz and
# 200 Hz statistic of both pantographs (contact-loss percentage, count and longest loss included),
# nonlinear and linearised, and the linearised run's difference. Resumes: finished runs are kept.
# Usage: bench/gardermoen_fast_path_check.sh [OUT_DIR]   (about 50 min on one core)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/fast-path-check}
ancat=${ANCAT:-build/release/apps/ancat/ancat}
mkdir -p "$out"
common=(--set 'run.band="200Hz"' --set run.time_step_s=1e-4 --set run.distance_m=460 --set "analysis.spans=[6, 9]")
for speed in 220 280; do
  for formulation in linearised nonlinear; do
    name=$formulation-$speed
    [ -f "$out/$name/summary.json" ] && continue  # resume
    "$ancat" run examples/gardermoen-s25.toml --out "$out/$name" "${common[@]}" --speed "$speed" \
      --set run.formulation=$formulation > "$out/$name.log"
  done
done
/usr/bin/python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
keys = ["mean_N", "std_N", "max_N", "min_N", "stat_max_N", "stat_min_N", "std_0_5Hz_N", "std_5_20Hz_N",
        "height_range_m", "contact_loss_percent", "contact_losses", "longest_loss_s"]
for speed in (220, 280):
    runs = {f: json.load(open(f"{out}/{f}-{speed}/summary.json")) for f in ("nonlinear", "linearised")}
    for band in ("200Hz", "20Hz"):
        print(f"\n{speed} km/h, {band}: nonlinear, linearised (difference)")
        print("| pantograph | statistic | nonlinear | linearised | difference |")
        print("| --- | --- | --- | --- | --- |")
        for p, name in enumerate(("leading", "trailing")):
            for key in keys:
                scale = 1e3 if key in ("height_range_m", "longest_loss_s") else 1.0
                a = runs["nonlinear"]["pantographs"][p]["stats"][band][key] * scale
                b = runs["linearised"]["pantographs"][p]["stats"][band][key] * scale
                diff = f"{100 * (b - a) / abs(a):+.2f} %" if a != 0 else f"{b - a:+.3f}"
                label = key.replace("height_range_m", "height_range_mm").replace("longest_loss_s", "longest_loss_ms")
                print(f"| {name} | {label} | {a:.3f} | {b:.3f} | {diff} |")
    print("uplift at the steady arms, largest (mm): " + ", ".join(
        f"{f} {1e3 * max(u['uplift_max_m'] for u in r['uplift_max_m']):.2f}" for f, r in runs.items()))
    print("wall: " + ", ".join(f"{f} {r['wall_time_s'] / 60:.1f} min" for f, r in runs.items()))
PY
