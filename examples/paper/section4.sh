#!/usr/bin/env bash
# The seed's Section IV with the example damping data (examples/damping-measurements-example.csv,
# illustrative, not a real line): constant (EN 50318:2018 Rayleigh) against spatially distributed
# (per-point means, smoothing splines) damping on examples/gardermoen-s25.toml.
#   A. 220 km/h, leading and trailing pantograph (200 m apart), 20 Hz and 200 Hz statistics:
#      0-20 Hz settings (elements 0.25 m, dt 5e-4 s) and 0-200 Hz settings (contact wire 0.1 m,
#      dt 1e-4 s, planar) — docs/validation.md §3 for the settings.
#   B. trailing pantograph at 160-280 km/h in 30 km/h steps, 0-20 Hz settings.
# Linearised formulation (the fast path; within 1 % of the nonlinear one on these statistics).
# The run folders hold series.h5 (time histories behind Figures 9-10) and summary.json (the
# statistics behind Figures 11-12); OUT/section4.md gathers the tables.
# Usage: examples/paper/section4.sh [OUT_DIR] [JOBS]   (about 40 min of one core; JOBS parallel runs)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-results/section4}
jobs=${2:-2}
ancat=${ANCAT:-build/release/apps/ancat/ancat}
# ANCAT_EXAMPLE_SET="key=value ...": extra --set overrides for every run (CI runs the example short).
extra=(); for kv in ${ANCAT_EXAMPLE_SET:-}; do extra+=(--set "$kv"); done
mkdir -p "$out"
common=(--set run.formulation=linearised --set "analysis.spans=[6, 13]"
        --set "damping.measurements=$PWD/examples/damping-measurements-example.csv")
low=(--set mesh.element_length_m=0.25 --set mesh.contact_element_length_m=0.25 --set run.time_step_s=5e-4)
high=(--set mesh.element_length_m=0.25 --set mesh.contact_element_length_m=0.1 --set run.time_step_s=1e-4
      --set run.planar=true)
cases=()
for model in constant spatial; do
  cases+=("A-220-$model-20Hz|220|$model|low" "A-220-$model-200Hz|220|$model|high")
  for speed in 160 190 220 250 280; do cases+=("B-$speed-$model|$speed|$model|low"); done
done
run_case() {
  IFS='|' read -r name speed model settings <<<"$1"
  [ -f "$out/$name/summary.json" ] && return 0
  local grid=("${low[@]}"); [ "$settings" = high ] && grid=("${high[@]}")
  "$ancat" run examples/gardermoen-s25.toml --speed "$speed" --out "$out/$name" "${common[@]}" "${grid[@]}" \
    --set damping.model=$model "${extra[@]}" > "$out/$name.log" 2>&1 || echo "run $name failed (see $out/$name.log)"
}
export -f run_case
export out ancat ANCAT_EXAMPLE_SET
running=0
for c in "${cases[@]}"; do
  run_case "$c" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n; running=$((running - 1)); fi
done
wait
/usr/bin/python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
def stats(name, p, band):
    path = f"{out}/{name}/summary.json"
    if not os.path.exists(path): return None
    return json.load(open(path))["pantographs"][p]["stats"].get(band)
keys = [("mean_N", "mean"), ("std_N", "σ"), ("max_N", "max"), ("min_N", "min"), ("stat_max_N", "Fm+3σ"),
        ("stat_min_N", "Fm−3σ"), ("contact_loss_percent", "loss %")]
lines = ["## A. 220 km/h, spans 6-13 (310-727 m)", "",
         "| pantograph | band | damping | " + " | ".join(k[1] for k in keys) + " |",
         "| --- | --- | --- | " + " | ".join("---" for _ in keys) + " |"]
for p, label in ((0, "leading"), (1, "trailing")):
    for band, settings in (("20Hz", "20Hz"), ("200Hz", "200Hz")):
        for model in ("constant", "spatial"):
            s = stats(f"A-220-{model}-{settings}", p, band)
            if s: lines.append(f"| {label} | {band} | {model} | " + " | ".join(f"{s[k]:.2f}" for k, _ in keys) + " |")
lines += ["", "## B. Trailing pantograph, 0-20 Hz, spans 6-13", "",
          "| speed (km/h) | damping | " + " | ".join(k[1] for k in keys) + " |",
          "| --- | --- | " + " | ".join("---" for _ in keys) + " |"]
for speed in (160, 190, 220, 250, 280):
    for model in ("constant", "spatial"):
        s = stats(f"B-{speed}-{model}", 1, "20Hz")
        if s: lines.append(f"| {speed} | {model} | " + " | ".join(f"{s[k]:.2f}" for k, _ in keys) + " |")
open(f"{out}/section4.md", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
