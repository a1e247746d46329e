#!/usr/bin/env bash
# Behaviour check for refactorings (issue #13): runs the same cases with an old and a new ancat and
# compares every number of their results (≤ 1e-12 relative; wall times, versions and paths aside).
#   bench/behaviour_unchanged.sh OLD [NEW] [quick]
#     OLD: an ancat binary, or a git revision that is built Release in build/ref-<rev>
#     NEW: an ancat binary (default build/release/apps/ancat/ancat)
#     quick: shorter runs (the Gardermoen run over 60 m instead of the whole line)
# Cases: `ancat validate` (EN 50318:2002, both speeds, validation.json); the Gardermoen example,
# linearised, 2 pantographs at 220 km/h (summary.json); a 4-sample `ancat mc` campaign on it at two
# speeds (campaign.json); `ancat identify` on the identification example, per point and joint
# (summary.json, and every CSV byte for byte). Prints one line per case and exits 1 if any differs.
set -euo pipefail
cd "$(dirname "$0")/.."
old=${1:?usage: bench/behaviour_unchanged.sh OLD [NEW] [quick]}
new=${2:-build/release/apps/ancat/ancat}
mode=${3:-}
[ "$new" = quick ] && { new=build/release/apps/ancat/ancat; mode=quick; }
source bench/seed_case.sh
old_given=$old
old=$(ancat_of "$old")  # a binary, or a revision built in build/ref-<rev>
bench_provenance "$old" "$old_given"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
distance=()
[ "$mode" = quick ] && distance=(--set run.distance_m=60)
# The Gardermoen example without run.band (band "20Hz" is the keys' own defaults).
seed_case_line "$work/gardermoen-s25.toml"
line=("$work/gardermoen-s25.toml" --set run.formulation=linearised)
mc=(--samples 4 --seed 11 --speeds 220,250 --set run.distance_m=20 --threads 2)

for side in old new; do
  bin=${!side}
  "$bin" validate --out "$work/$side/validate" >/dev/null || true  # exit 1: known deviations
  "$bin" run "${line[@]}" "${distance[@]}" --out "$work/$side/run" >/dev/null
  "$bin" mc "${line[@]}" "${mc[@]}" --out "$work/$side/mc" >/dev/null
  "$bin" identify examples/identification/identify.toml --out "$work/$side/identify" >/dev/null
  "$bin" identify examples/identification/identify.toml --set identify.joint=true \
    --out "$work/$side/identify-joint" >/dev/null
done
csv_failed=0
for folder in identify identify-joint; do
  for file in "$work/old/$folder"/*.csv; do
    name=$folder/$(basename "$file")
    if cmp -s "$file" "$work/new/$name"; then
      printf '%-9s %-9s %-26s byte for byte\n' same identify "$name"
    else
      printf '%-9s %-9s %-26s differs\n' DIFFERENT identify "$name"; csv_failed=1
    fi
  done
done

/usr/bin/python3 - "$work" <<'PY'
import json, math, sys
work = sys.argv[1]
IGNORED = {"wall_time_s", "shape_wall_time_s", "real_time_factor", "ancat_version", "input", "file", "out"}
# Outputs added since (an older ancat lacks them; they are not compared).
ADDED = {"band_adequacy"}

def compare(a, b, path, worst):
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) - IGNORED - ADDED != set(b) - IGNORED - ADDED:
            raise ValueError(f"{path}: keys differ: {sorted(set(a) ^ set(b))}")
        for k in a:
            if k not in IGNORED and k not in ADDED:
                compare(a[k], b[k], f"{path}/{k}", worst)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            raise ValueError(f"{path}: lengths {len(a)} and {len(b)}")
        for i, (x, y) in enumerate(zip(a, b)):
            compare(x, y, f"{path}[{i}]", worst)
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        scale = max(abs(a), abs(b))
        d = 0.0 if a == b else abs(a - b) / scale
        if d > worst[0]:
            worst[0], worst[1] = d, path
    elif a != b:
        raise ValueError(f"{path}: {a!r} and {b!r}")

failed = False
for name, file in (("validate", "validate/validation.json"), ("run", "run/summary.json"),
                   ("mc", "mc/campaign.json"), ("identify", "identify/summary.json"),
                   ("identify", "identify-joint/summary.json")):
    old, new = (json.load(open(f"{work}/{side}/{file}")) for side in ("old", "new"))
    worst = [0.0, ""]
    try:
        compare(old, new, "", worst)
        ok = worst[0] <= 1e-12
        detail = f"largest relative difference {worst[0]:.3g}" + (f" at {worst[1]}" if worst[0] else "")
    except ValueError as error:
        ok, detail = False, str(error)
    failed |= not ok
    print(f"{'same' if ok else 'DIFFERENT':9s} {name:9s} {file:26s} {detail}")
sys.exit(1 if failed else 0)
PY
exit $csv_failed
