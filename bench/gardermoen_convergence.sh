#!/usr/bin/env bash
# Convergence study of issue #5 on the Gardermoen case (2 pantographs 200 m apart, 220 km/h): the
# 20 Hz and 200 Hz statistics of both pantographs over spans 6-8 (310-460 m) as the element length
# and the time step are halved together (all wires' elements; the messenger and stitch wire at 2.5×
# the contact wire's in the 200 Hz band, as in the example). Fast path (linearised, planar). Usage:
#   bench/gardermoen_convergence.sh [OUT_DIR]   (about 25 min on one core)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/convergence}
ancat=${ANCAT:-build/release/apps/ancat/ancat}
mkdir -p "$out"
common=(--set run.formulation=linearised --set run.planar=true --set run.distance_m=430
        --set "analysis.spans=[6, 8]")
# band, contact-wire element, other wires' element, time step
while read -r band element other dt; do
  name="$band-$element-$dt"
  [ -f "$out/$name/summary.json" ] && continue  # resume
  "$ancat" run examples/gardermoen-s25.toml --out "$out/$name" "${common[@]}" \
    --set mesh.element_length_m=$other --set mesh.contact_element_length_m=$element \
    --set run.time_step_s=$dt > "$out/$name.log"
done <<'CASES'
20Hz 0.5 0.5 1e-3
20Hz 0.25 0.25 5e-4
20Hz 0.125 0.125 2.5e-4
200Hz 0.2 0.5 2e-4
200Hz 0.1 0.25 1e-4
200Hz 0.05 0.125 5e-5
CASES
/usr/bin/python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
keys = ["mean_N", "std_N", "max_N", "min_N", "std_0_5Hz_N", "std_5_20Hz_N", "height_range_m"]
for band, cases in (("20Hz", [("0.5", "1e-3"), ("0.25", "5e-4"), ("0.125", "2.5e-4")]),
                    ("200Hz", [("0.2", "2e-4"), ("0.1", "1e-4"), ("0.05", "5e-5")])):
    runs = [json.load(open(f"{out}/{band}-{e}-{dt}/summary.json")) for e, dt in cases]
    print(f"\n{band} statistics; change relative to the finest run")
    print("| pantograph | statistic | " + " | ".join(f"{e} m, {dt} s" for e, dt in cases) + " | change coarse | change middle |")
    print("| --- | --- | " + " | ".join("---" for _ in cases) + " | --- | --- |")
    for p in range(len(runs[0]["pantographs"])):
        for key in keys:
            values = [r["pantographs"][p]["stats"][band][key] * (1e3 if key == "height_range_m" else 1) for r in runs]
            fine = values[-1]
            rel = [100 * (v - fine) / fine for v in values[:2]]
            print(f"| {p} | {key.replace('height_range_m', 'height_range_mm')} | " +
                  " | ".join(f"{v:.2f}" for v in values) + f" | {rel[0]:+.2f} % | {rel[1]:+.2f} % |")
    print("wall: " + ", ".join(f"{r['wall_time_s']:.0f} s" for r in runs))
PY
