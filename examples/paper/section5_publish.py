#!/usr/bin/python3
"""A finished Section V campaign into the docs: one campaign.json per speed (the campaign's own file
cut to that speed: settings, identity and provenance kept) into DEST_DIR, and on standard output the
summary tables of docs/damping-study.md — the variance of the maximum contact force over the samples
with its Monte Carlo error, against the seed's Figure 16, and the trailing pantograph's contact loss.
The full table is examples/paper/section5_table.py's.

Usage: /usr/bin/python3 examples/paper/section5_publish.py OUT_DIR/campaign.json docs/data/section5
"""
import copy
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from section5_table import error_text, reference_texts  # noqa: E402  (the sibling script)

# The seed's Figure 16 (variance of the maximum, N²), read off the figure, by (pantograph, band,
# speed in km/h): the values docs/damping-study.md's 12-sample table compares with.
SEED_MAX_VARIANCE = {("1", "200Hz", 250): 19.46, ("1", "200Hz", 280): 26.57, ("0", "200Hz", 280): 4.44,
                     ("0", "20Hz", 280): 1.08}


def mc_error(statistic, key, least, digits):
    """The Monte Carlo error `key` of a statistic as text: "—" below `least` samples (campaign.json
    holds 0 there) and where the campaign.json lacks it (an older build wrote no variance error)."""
    value = statistic.get(key)
    return "—" if value is None else error_text(value, statistic.get("count", 0), least, digits)


def per_speed(campaign, speed):
    """The campaign.json of one speed: every top-level entry kept, speeds cut to this one."""
    key = f"{speed:g}"
    one = copy.deepcopy(campaign)
    one["speeds_kmh"] = [speed]
    one["speeds"] = {key: campaign["speeds"][key]}
    return one


def write_atomically(path, data):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1, sort_keys=True)
        f.write("\n")
    os.replace(tmp, path)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__.strip().splitlines()[-1])
    campaign = json.load(open(sys.argv[1]))
    if campaign.get("complete") is False:  # campaign.partial.json: the runs so far, not for the docs
        sys.exit(f"{sys.argv[1]}: the campaign is not complete (ancat mc --resume finishes it; "
                 "section5_table.py shows the figures so far)")
    os.makedirs(sys.argv[2], exist_ok=True)
    for speed in campaign["speeds_kmh"]:
        path = os.path.join(sys.argv[2], f"campaign-{speed:g}kmh.json")
        write_atomically(path, per_speed(campaign, speed))
        print(f"wrote {path}", file=sys.stderr)
    speeds = campaign["speeds_kmh"]
    columns = [(p, band) for p in ("0", "1") for band in ("20Hz", "200Hz")]
    print("| speed (km/h) | samples | leading 20 Hz | leading 200 Hz | trailing 20 Hz | trailing 200 Hz |")
    print("| --- | --- | --- | --- | --- | --- |")
    for speed in speeds:
        entry = campaign["speeds"][f"{speed:g}"]["stochastic"]
        cells = []
        for p, band in columns:
            s = entry["pantographs"].get(p, {}).get(band, {}).get("max_N")
            if not s or not s.get("count"):
                cells.append("–")
            else:
                cells.append(f"{s['variance']:.2f} ± {mc_error(s, 'variance_standard_error', 4, 2)}")
        print(f"| {speed:g} | {entry['samples_ok']} | " + " | ".join(cells) + " |")
    seed = [" / ".join(f"{SEED_MAX_VARIANCE[(p, band, round(s))]:g}" if (p, band, round(s)) in SEED_MAX_VARIANCE
                       else "–" for s in speeds) for p, band in columns]
    print(f"| seed, {' / '.join(f'{s:g}' for s in speeds)} | | " + " | ".join(seed) + " |")
    print()
    for speed in speeds:
        entry = campaign["speeds"][f"{speed:g}"]
        s = entry["stochastic"]["pantographs"].get("1", {}).get("200Hz", {}).get("contact_loss_percent")
        if not s or not s.get("count"):
            continue
        refs = reference_texts(entry, "1", "200Hz", "contact_loss_percent", missing="–", unit=" %")
        print(f"- {speed:g} km/h, trailing pantograph, contact loss: constant damping {refs[0]}, mean-spatial "
              f"{refs[1]}, the {s['count']} stochastic samples {s['min']:.3f}–{s['max']:.3f} % (mean "
              f"{s['mean']:.3f} ± {mc_error(s, 'standard_error', 2, 3)} %)")


if __name__ == "__main__":
    main()
