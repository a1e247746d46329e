#!/usr/bin/env bash
# Sensitivity of the EN 50318:2002 validation figures at 250 km/h to the inputs the standard does not
# fix (tags A, G, weak S1 in examples/en50318-2002.toml; issue #5 item 3). Each line is one
# `ancat validate` with one override, fast path (linearised, planar: exact here, the case has no
# stagger; within 0.6 % of the nonlinear formulation). Usage: bench/en50318_sensitivity.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ancat=build/release/apps/ancat/ancat
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
base=(--set run.formulation=linearised --set run.planar=true)
printf '%-48s %8s %8s %8s %8s %8s\n' "override" "Fm_N" "std_N" "Fm-3s_N" "max_N" "min_N"
while read -r label override; do
  extra=()
  [ "$override" != "-" ] && extra=(--set "$override")
  "$ancat" validate --out "$out/v" "${base[@]}" "${extra[@]}" > /dev/null || true
  /usr/bin/python3 - "$label" "$out/v/validation.json" <<'PY'
import json, sys
rows = {r["quantity"]: r["value"] for r in json.load(open(sys.argv[2]))["speeds"]["250"]["rows"]}
print(f'{sys.argv[1]:48s} {rows["mean_N"]:8.2f} {rows["std_N"]:8.2f} {rows["stat_min_N"]:8.2f} '
      f'{rows["max_N"]:8.2f} {rows["min_N"]:8.2f}')
PY
done <<'CASES'
reference -
system_height_1.0_m(A) supports.system_height_m=1.0
system_height_1.4_m(A) supports.system_height_m=1.4
steady_arm_mass_0.5_kg(A) supports.steady_arm_mass_kg=0.5
steady_arm_mass_2.0_kg(A) supports.steady_arm_mass_kg=2.0
contact_clamp_mass_x0.5(A) droppers.contact_clamp_mass_kg=0.0825
contact_clamp_mass_x2(A) droppers.contact_clamp_mass_kg=0.33
dropper_mass_0(A) droppers.mass_per_length_kg_per_m=0.0
contact_EA_x0.8(S1weak/A) wires.contact.axial_stiffness_N=1.2e7
messenger_EA_x0.8(S1weak/A) wires.messenger.axial_stiffness_N=9.31e6
presag_30mm(A) layout.presag_m=0.03
alpha_0(S1weak/A) damping.alpha_per_s=0.0
beta_0.5e-4_s(S1weak/A) damping.beta_s=5e-5
beta_2e-4_s(S1weak/A) damping.beta_s=2e-4
hht_alpha_0(numerical) run.hht_alpha=0.0
CASES
