#!/usr/bin/env bash
# The seed's Table 1: one pantograph at 160 km/h on the Gardermoen line (examples/gardermoen-s25.toml)
# against the measured figures, 0-20 Hz. The WBL 85 is not published; the DSA380 preset stands in for
# it unchanged (static 70 N + its own aerodynamic law, 94.4 N at 160 km/h; no calibration against the
# measurement). Usage: examples/paper/table1.sh [OUT_DIR] [--set key=value]...
# Writes OUT_DIR/table1.md (default results/table1) and the run folders beside it.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-results/table1}
shift || true
ancat=${ANCAT:-build/release/apps/ancat/ancat}
# ANCAT_EXAMPLE_SET="key=value ...": extra --set overrides for every run (CI runs the example short).
extra=(); for kv in ${ANCAT_EXAMPLE_SET:-}; do extra+=(--set "$kv"); done
mkdir -p "$out"
# One pantograph: drop the trailing one from the example and start the leading one in span 0.
/usr/bin/python3 - examples/gardermoen-s25.toml "$out/gardermoen-160.toml" <<'PY'
import os, re, sys
text = open(sys.argv[1]).read()
text, n = re.subn(r'\[\[run\.pantograph\]\]\s*# trailing[^\[]*', '', text)
assert n == 1, "trailing pantograph block not found"
text = text.replace('start_m = 250.0', 'start_m = 5.0')
text = text.replace('measurements = "damping-measurements-example.csv"',
                    'measurements = "' + os.path.abspath('examples/damping-measurements-example.csv') + '"')
open(sys.argv[2], 'w').write(text)
PY
for formulation in nonlinear linearised; do
  [ -f "$out/$formulation/summary.json" ] && continue  # done before
  "$ancat" run "$out/gardermoen-160.toml" --speed 160 --out "$out/$formulation" \
    --set run.formulation=$formulation --set run.distance_m=900 --set "analysis.spans=[2, 17]" \
    --set "analysis.cutoffs_Hz=[5.0, 20.0]" "$@" "${extra[@]}" > "$out/$formulation.log"
done
/usr/bin/python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
measured = [("Mean [N]", "mean_N", 92.14, 0.22), ("Std. (0-20 Hz) [N]", "std_N", 11.53, 8.15),
            ("Std. (0-5 Hz) [N]", "std_0_5Hz_N", 9.01, 1.66), ("Std. (5-20 Hz) [N]", "std_5_20Hz_N", 6.33, 9.64),
            ("Max. [N]", "max_N", 126.64, 0.95), ("Min. [N]", "min_N", 52.85, 8.12),
            ("Range of contact point height [mm]", "height_range_m", 78.0, 12.18)]
runs = {f: json.load(open(f"{out}/{f}/summary.json")) for f in ("nonlinear", "linearised")}
lines = ["| quantity | measured | ancat nonlinear | error | ancat linearised | error | seed model error |",
         "| --- | --- | --- | --- | --- | --- | --- |"]
for label, key, value, seed_error in measured:
    row = [label, f"{value:g}"]
    for f in ("nonlinear", "linearised"):
        s = runs[f]["pantographs"][0]["stats"]["20Hz"]
        v = s[key] * (1e3 if key == "height_range_m" else 1.0)
        row += [f"{v:.2f}", f"{100 * (v - value) / value:+.1f} %"]
    row.append(f"{seed_error:.2f} %")
    lines.append("| " + " | ".join(row) + " |")
window = runs["nonlinear"]["pantographs"][0]["analysis_window_m"]
lines.append("")
lines.append(f"Section {window[0]:.1f}-{window[1]:.1f} m (spans 2-17), 0-20 Hz, "
             f"mesh {runs['nonlinear']['settings']['element_length_m']} m, dt {runs['nonlinear']['settings']['time_step_s']} s; "
             f"wall {runs['nonlinear']['wall_time_s']:.0f} s nonlinear, {runs['linearised']['wall_time_s']:.0f} s linearised.")
open(f"{out}/table1.md", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
