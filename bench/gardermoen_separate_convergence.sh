#!/usr/bin/env bash
# Convergence with the mesh and the time step varied SEPARATELY (issue #14 item 3), at a speed
# where the trailing pantograph loses contact: Gardermoen, 2 x DSA380 200 m apart, 250 km/h, spans
# 6-8 (310-460 m), linearised, planar. Reports every 20 Hz and 200 Hz statistic of both pantographs
# (contact-loss percentage, count and longest loss included) as the change against the halved run.
#   BAND=200Hz (default): reference contact wire 0.1 m, other wires 0.25 m, dt 1e-4 s (the "200Hz"
#     preset); dt halved (5e-5 s) and coarsened (2e-4, 5e-4 s) with the mesh kept, the mesh halved
#     (0.05 / 0.125 m) and coarsened (0.2 / 0.5 m) with dt kept (about 40 min on one core).
#   BAND=20Hz: reference every wire 0.25 m, dt 5e-4 s (the "20Hz" preset); dt halved (2.5e-4 s) and
#     coarsened (1e-3 s), the mesh halved (0.125 m) and coarsened (0.5 m everywhere; the contact wire
#     kept at 0.25 m and the others at 0.5 m) (a few minutes).
# Usage: [BAND=200Hz|20Hz] [SPEED=km/h] bench/gardermoen_separate_convergence.sh [OUT_DIR]
# (SPEED default 250; 280-300 km/h for a case with contact losses)
set -euo pipefail
cd "$(dirname "$0")/.."
speed=${SPEED:-250}
band=${BAND:-200Hz}
suffix=""; [ "$band" = 20Hz ] && suffix="-20Hz"
out=${1:-results/convergence-separate-${speed}kmh$suffix}
ancat=${ANCAT:-build/release/apps/ancat/ancat}
mkdir -p "$out"
common=(--set run.formulation=linearised --set run.planar=true --set run.distance_m=430
        --set "analysis.spans=[6, 8]" --speed "$speed")
# name, contact-wire element, other wires' element, time step; then the studies: title, halved run, others
if [ "$band" = 20Hz ]; then
  cases='reference 0.25 0.25 5e-4
dt-2.5e-4 0.25 0.25 2.5e-4
dt-1e-3 0.25 0.25 1e-3
mesh-0.125 0.125 0.125 5e-4
mesh-0.5 0.5 0.5 5e-4
mesh-0.25-0.5 0.25 0.5 5e-4'
  studies='time step (mesh 0.25 m)|dt-2.5e-4|reference dt-1e-3
mesh (dt 5e-4 s)|mesh-0.125|reference mesh-0.5 mesh-0.25-0.5'
else
  cases='reference 0.1 0.25 1e-4
dt-5e-5 0.1 0.25 5e-5
dt-2e-4 0.1 0.25 2e-4
dt-5e-4 0.1 0.25 5e-4
mesh-0.05 0.05 0.125 1e-4
mesh-0.2 0.2 0.5 1e-4'
  studies='time step (mesh 0.1 m / 0.25 m)|dt-5e-5|reference dt-2e-4 dt-5e-4
mesh (dt 1e-4 s)|mesh-0.05|reference mesh-0.2'
fi
while read -r name element other dt; do
  [ -f "$out/$name/summary.json" ] && continue  # resume
  "$ancat" run examples/gardermoen-s25.toml --out "$out/$name" "${common[@]}" \
    --set mesh.element_length_m=$other --set mesh.contact_element_length_m=$element \
    --set run.time_step_s=$dt > "$out/$name.log"
done <<<"$cases"
export STUDIES="$studies" CASES="$cases"
/usr/bin/python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
keys = ["mean_N", "std_N", "max_N", "min_N", "std_0_5Hz_N", "std_5_20Hz_N", "height_range_m",
        "contact_loss_percent", "contact_losses", "longest_loss_s"]
import os
run = {line.split()[0]: json.load(open(f"{out}/{line.split()[0]}/summary.json"))
       for line in os.environ["CASES"].splitlines() if line.strip()}
studies = [(t, h, o.split()) for t, h, o in (line.split("|") for line in os.environ["STUDIES"].splitlines())]
def value(name, p, band, key):
    v = run[name]["pantographs"][p]["stats"][band][key]
    return v * 1e3 if key in ("height_range_m", "longest_loss_s") else v
for band in ("20Hz", "200Hz"):
    for study, halved, others in studies:
        print(f"\n{band}, {study}: value, and change against {halved} (the halved run)")
        print("| pantograph | statistic | " + " | ".join([halved] + others) + " |")
        print("| --- | --- | " + " | ".join("---" for _ in [halved] + others) + " |")
        for p in range(len(run["reference"]["pantographs"])):
            for key in keys:
                fine = value(halved, p, band, key)
                cells = [f"{fine:.3f}"]
                for n in others:
                    v = value(n, p, band, key)
                    cells.append(f"{v:.3f} ({100 * (v - fine) / fine:+.2f} %)" if fine != 0 else f"{v:.3f}")
                label = key.replace("height_range_m", "height_range_mm").replace("longest_loss_s", "longest_loss_ms")
                print(f"| {p} | {label} | " + " | ".join(cells) + " |")
print("\nwall: " + ", ".join(f"{n} {r['wall_time_s']:.0f} s" for n, r in run.items()))
# Contact losses over the whole run (the event list), also where they fall outside analysis.spans.
import h5py
print("\nwhole run, contact losses from the events: pantograph: count, longest (ms), loss % of the run, first separation")
for name in run:
    with h5py.File(f"{out}/{name}/series.h5", "r") as f:
        ev = f["events"]
        p_of, t_of, x_of, sep = (list(ev[k][:]) for k in ("pantograph", "t_s", "x_m", "separation"))
    cells = []
    for p in range(len(run[name]["pantographs"])):
        mine = [(t, x, s) for q, t, x, s in zip(p_of, t_of, x_of, sep) if int(q) == p]
        losses = [(mine[i][0], mine[i + 1][0] if i + 1 < len(mine) else run[name]["simulated_time_s"], mine[i][1])
                  for i in range(len(mine)) if mine[i][2]]
        if not losses:
            cells.append(f"{p}: none")
            continue
        total = sum(b - a for a, b, _ in losses)
        cells.append(f"{p}: {len(losses)}, {1e3 * max(b - a for a, b, _ in losses):.4f} ms, "
                     f"{100 * total / run[name]['simulated_time_s']:.4f} %, t {losses[0][0]:.6f} s at x {losses[0][2]:.3f} m")
    print(f"| {name} | " + " | ".join(cells) + " |")
PY
