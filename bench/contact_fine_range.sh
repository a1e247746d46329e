#!/usr/bin/env bash
# The contact wire fine only around the analysis section (mesh.contact_fine_range_m, ADR 0006
# "Fewer unknowns"), against the contact wire fine everywhere, on the settings of the seed's
# Section V campaign (examples/paper/section5.sh: the seed case, 2 x DSA380 200 m apart, statistics
# over spans 6-13 = 310.3-727.4 m, "200Hz" preset, linearised planar, constant damping). Both
# meshes run in this one call, one core (taskset -c 0), Release build.
#   bench/contact_fine_range.sh [SPEED] [full]
#     SPEED: km/h, default 280.
#     without full: cost per step, from the difference of a 1 m and a 20 m run of each mesh (start-up
#       drops out), and the ratio (about a minute);
#     full: the whole runs (719 m, about 3 + 2.5 min at 280 km/h on this machine), their wall times
#       and every 20/200 Hz statistic of both pantographs with its change.
set -euo pipefail
cd "$(dirname "$0")/.."
ancat=build/release/apps/ancat/ancat
speed=${1:-280}
mode=${2:-}
source bench/seed_case.sh
scratch_folder
range="[250.3, 787.4]"  # spans 6-13 with contact_fine_margin_m = 60 m on either side
common=(--set 'run.band="200Hz"' --set run.formulation=linearised --set run.planar=true
        --set "analysis.spans=[6, 13]" --speed "$speed")
run_mesh() {  # run_mesh NAME DISTANCE [extra args]
  local name=$1 distance=$2
  shift 2
  local limit=()
  [ "$distance" != whole ] && limit=(--set "run.distance_m=$distance")
  taskset -c 0 "$ancat" run examples/gardermoen-s25.toml --out "$out/$name-$distance" "${common[@]}" "${limit[@]}" \
    "$@" >/dev/null
}
if [ "$mode" = full ]; then
  run_mesh everywhere whole
  run_mesh ranged whole --set "mesh.contact_fine_range_m=$range"
  python3 - "$out/everywhere-whole/summary.json" "$out/ranged-whole/summary.json" "$speed" "$range" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
print(f"seed case, {sys.argv[3]} km/h, spans 6-13, 200Hz preset, linearised planar, whole line (one core)")
for name, s in (("contact wire 0.1 m everywhere", a), (f"0.1 m in {sys.argv[4]} m, 0.25 m elsewhere", b)):
    print(f'  {name:46s} dof {s["dof"]:6d}  wall {s["wall_time_s"]:7.1f} s  RTF {s["real_time_factor"]:.4f}')
print(f'  wall ranged / everywhere {b["wall_time_s"] / a["wall_time_s"]:.3f}')
print(f'  {"pantograph band statistic":40s} {"everywhere":>12s} {"ranged":>12s} {"change":>10s}')
for p, (pa, pb) in enumerate(zip(a["pantographs"], b["pantographs"])):
    for band in ("20Hz", "200Hz"):
        for key, va in pa["stats"][band].items():
            vb = pb["stats"][band][key]
            change = f"{100 * (vb - va) / abs(va):+.3f} %" if va else ("0" if vb == va else "new")
            print(f'  {p} {band:5s} {key:31s} {va:12.6g} {vb:12.6g} {change:>10s}')
PY
  exit 0
fi
for name in everywhere ranged; do
  extra=()
  [ "$name" = ranged ] && extra=(--set "mesh.contact_fine_range_m=$range")
  run_mesh "$name" 1 "${extra[@]}"
  run_mesh "$name" 20 "${extra[@]}"
done
python3 - "$out" "$speed" "$range" <<'PY'
import json, sys
out, speed, rng = sys.argv[1], float(sys.argv[2]), sys.argv[3]
steps = 719.4 / (speed / 3.6) / 1e-4
per = {}
for name in ("everywhere", "ranged"):
    a, b = (json.load(open(f"{out}/{name}-{d}/summary.json")) for d in (1, 20))
    per[name] = (b["wall_time_s"] - a["wall_time_s"]) / (b["steps"] - a["steps"])
    label = "contact wire 0.1 m everywhere" if name == "everywhere" else f"0.1 m in {rng} m, 0.25 m elsewhere"
    print(f'{label:46s} dof {b["dof"]:6d}  marginal {1e3 * per[name]:5.2f} ms/step -> whole run '
          f'({steps:.0f} steps) {per[name] * steps:6.1f} s')
print(f'ranged / everywhere per step {per["ranged"] / per["everywhere"]:.3f} ({speed:g} km/h, spans 6-13)')
PY
