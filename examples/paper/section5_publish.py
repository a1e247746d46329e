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

# The seed's Figure 16 (variance of the maximum, N²), read off the figure: leading 200 Hz and
# trailing 200 Hz at 250 and 280 km/h (docs/damping-study.md's 12-sample table).
SEED_MAX_VARIANCE = {("1", "200Hz", 250): 19.46, ("1", "200Hz", 280): 26.57, ("0", "200Hz", 280): 4.44,
                     ("0", "20Hz", 280): 1.08}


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
    os.makedirs(sys.argv[2], exist_ok=True)
    for speed in campaign["speeds_kmh"]:
        path = os.path.join(sys.argv[2], f"campaign-{speed:g}kmh.json")
        write_atomically(path, per_speed(campaign, speed))
        print(f"wrote {path}", file=sys.stderr)
    print("| speed (km/h) | samples | leading 20 Hz | leading 200 Hz | trailing 20 Hz | trailing 200 Hz | seed (leading 200 Hz / trailing 200 Hz) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for speed in campaign["speeds_kmh"]:
        entry = campaign["speeds"][f"{speed:g}"]["stochastic"]
        cells = []
        for p in ("0", "1"):
            for band in ("20Hz", "200Hz"):
                s = entry["pantographs"][p][band]["max_N"]
                cells.append(f"{s['variance']:.2f} ± {s['variance_standard_error']:.2f}")
        seed = [SEED_MAX_VARIANCE.get((p, "200Hz", int(speed))) for p in ("0", "1")]
        seed_text = " / ".join("–" if v is None else f"{v:g}" for v in seed)
        print(f"| {speed:g} | {entry['samples_ok']} | " + " | ".join(cells) + f" | {seed_text} |")
    print()
    for speed in campaign["speeds_kmh"]:
        entry = campaign["speeds"][f"{speed:g}"]
        s = entry["stochastic"]["pantographs"]["1"]["200Hz"]["contact_loss_percent"]
        refs = [entry[k]["pantographs"][1]["stats"]["200Hz"]["contact_loss_percent"] if entry.get(k, {}).get("status") == "ok"
                else float("nan") for k in ("constant", "mean_spatial")]
        print(f"- {speed:g} km/h, trailing pantograph, contact loss: constant damping {refs[0]:.3f} %, mean-spatial "
              f"{refs[1]:.3f} %, the {s['count']} stochastic samples {s['min']:.3f}–{s['max']:.3f} % (mean "
              f"{s['mean']:.3f} ± {s['standard_error']:.3f} %)")


if __name__ == "__main__":
    main()
