"""Figures of an ancat results folder (matplotlib), for reports.

    python -m ancat.plot DIR [--format png --format svg]      (or: ancat plot DIR)

The kind of folder is recognised from its files:
  run        summary.json + series.h5: contact force of each pantograph over distance (raw, each
             analysis cut-off) with span and dropper marks; its amplitude spectrum; the statistics
             table with the EN 50367 limits; steady-arm uplift in the section
  shape      shape.json: static geometry of the wires; dropper lengths
  elasticity elasticity.csv: the elasticity curve
  damping    damping_profile.csv: alpha, beta along the span with the measurement points (mean and
             standard deviation); the damping ratio zeta(f) of each point
  mc         campaign.json: boxplots over the samples against speed and the variance against speed,
             per pantograph and cut-off (the seed paper's Figures 13-18); while the campaign runs,
             campaign.partial.json (the samples so far, said in each title)
  identify   stabilisation.csv: stabilisation diagram of each point and passage; the fitted zeta(f)
             with the identified modes
Figures go to DIR/figures/<name>.<format>, replacing the folder's earlier figures. For the folder
of `ancat run --speeds`, each <speed>kmh/ run folder gets its own.
"""

import argparse
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["figure.max_open_warning"] = 0
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import read_csv, read_series  # noqa: E402

STAT_LABELS = {"mean_N": "mean (N)", "std_N": "standard deviation (N)", "max_N": "maximum (N)",
               "min_N": "minimum (N)", "stat_max_N": "Fm + 3σ (N)", "stat_min_N": "Fm − 3σ (N)",
               "contact_loss_percent": "contact loss (%)"}


def _json(path):
    with open(path) as f:
        return json.load(f)


def _figure(width=8.0, height=4.0):
    fig, ax = plt.subplots(figsize=(width, height), dpi=100)
    ax.grid(True, alpha=0.3)
    return fig, ax


def _marks(ax, layout, x0, x1):
    """Supports (solid) and droppers (dotted) between x0 and x1."""
    for x in layout.get("supports_x_m", []):
        if x0 <= x <= x1:
            ax.axvline(x, color="0.45", lw=0.8, zorder=0)
    for x in layout.get("droppers_x_m", []):
        if x0 <= x <= x1:
            ax.axvline(x, color="0.75", lw=0.5, ls=":", zorder=0)


def campaign_file(folder):
    """The campaign's summary in folder: campaign.json once the campaign is complete, else
    campaign.partial.json (the runs so far, "complete": false), else None."""
    for name in ("campaign.json", "campaign.partial.json"):
        if os.path.exists(os.path.join(folder, name)):
            return os.path.join(folder, name)
    return None


def not_complete_note(campaign):
    """" (not complete: 40, 38 of 300 samples)" for a partial campaign, else ""."""
    if campaign.get("complete") is not False:
        return ""
    done = ", ".join(str(campaign["speeds"][f"{v:g}"]["stochastic"]["samples_ok"]) for v in campaign["speeds_kmh"])
    return f" (not complete: {done} of {campaign['samples']} samples)"


def kind_of(folder):
    """"run", "shape", "elasticity", "damping", "mc", "identify" or None."""
    has = lambda name: os.path.exists(os.path.join(folder, name))  # noqa: E731
    if campaign_file(folder):
        return "mc"
    if has("stabilisation.csv"):
        return "identify"
    if has("damping_profile.csv"):
        return "damping"
    if has("series.h5") and has("summary.json"):
        return "run"
    if has("shape.json"):
        return "shape"
    if has("elasticity.csv"):
        return "elasticity"
    return None


def inadequate_bands(summary):
    """{"200Hz": reason, ...}: the cut-offs whose mesh and time step are not adequate (summary.json)."""
    return {band: entry.get("reason", "") for band, entry in summary.get("band_adequacy", {}).items()
            if not entry.get("adequate", True)}


def run_figures(folder):
    summary = _json(os.path.join(folder, "summary.json"))
    inadequate = inadequate_bands(summary)
    series = read_series(os.path.join(folder, "series.h5"))
    layout = summary.get("layout", {})
    x0, x1 = summary["analysis"]["range_m"]
    speed = summary["settings"]["speed_kmh"] / 3.6
    out = []
    for k, (entry, data) in enumerate(zip(summary["pantographs"], series["pantographs"])):
        t, force = data["uniform_time_s"], data["uniform_contact_force_N"]
        x = entry["start_m"] + speed * t
        fig, ax = _figure(10, 4)
        ax.plot(x, force, color="0.7", lw=0.6, label="raw")
        for name in sorted(data):
            if name.startswith("uniform_contact_force_") and name.endswith("Hz_N"):
                cutoff = name[len("uniform_contact_force_"):-len("Hz_N")]
                flagged = f"{cutoff}Hz" in inadequate
                ax.plot(x, data[name], lw=1.0, ls="--" if flagged else "-",
                        label=f"0–{cutoff} Hz" + (" (settings NOT adequate)" if flagged else ""))
        _marks(ax, layout, x.min(), x.max())
        # The analysis section where this pantograph has data (not past the end of its run).
        shade0, shade1 = max(x0, x.min()), min(x1, x.max())
        if shade1 > shade0:
            ax.axvspan(shade0, shade1, color="tab:green", alpha=0.05, label="analysis section")
        ax.set_xlim(x.min(), x.max())
        ax.set_xlabel("contact position (m)")
        ax.set_ylabel("contact force (N)")
        ax.set_title(f"Pantograph {k} ({entry['model']}), {summary['settings']['speed_kmh']:g} km/h")
        ax.legend(loc="upper right", fontsize=8, ncol=4)
        out.append((f"contact_force_p{k}", fig))

        inside = (x >= x0) & (x <= x1)
        in_section = inside.sum() > 16
        segment = force[inside] - force[inside].mean() if in_section else force - force.mean()
        step = t[1] - t[0]
        spectrum = 2.0 * np.abs(np.fft.rfft(segment)) / len(segment)
        f = np.fft.rfftfreq(len(segment), step)
        fig, ax = _figure(8, 4)
        keep = (f > 0) & (f <= 200)
        ax.semilogy(f[keep], spectrum[keep], lw=0.7)
        for cutoff in summary["analysis"]["cutoffs_Hz"]:
            ax.axvline(cutoff, color="tab:red", ls="--", lw=0.8)
        span_frequency = speed / np.median(np.diff(layout["supports_x_m"])) if layout.get("supports_x_m") else None
        if span_frequency:
            ax.axvline(span_frequency, color="0.5", ls=":", lw=0.8, label=f"span passing {span_frequency:.2f} Hz")
            ax.legend(fontsize=8)
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel("amplitude (N)")
        where = "analysis section" if in_section else "whole run (the analysis section holds too few samples)"
        ax.set_title(f"Spectrum of the contact force, pantograph {k}, {where}")
        out.append((f"spectrum_p{k}", fig))

    # Statistics with the EN 50367 limits.
    rows, cells = [], []
    for k, entry in enumerate(summary["pantographs"]):
        for band, stats in entry["stats"].items():
            if band == "en50367":
                continue
            rows.append(f"p{k} {band}" + (" NOT ADEQUATE" if band in inadequate else ""))
            # A statistic that is not a number (null in the JSON) shows as "—", not as a crash.
            def cell(key, digits):
                value = stats.get(key)
                return f"{value:.{digits}f}" if isinstance(value, (int, float)) else "—"
            cells.append([cell("mean_N", 1), cell("std_N", 1), cell("max_N", 1), cell("min_N", 1),
                          cell("stat_max_N", 1), cell("stat_min_N", 1), cell("contact_loss_percent", 3)])
        limits = entry["stats"].get("en50367")
        if limits:
            rows.append(f"p{k} EN 50367")
            cells.append([f"≤ {limits['mean_target_N']:.1f}", "", "≤ 350", "", "", "> 0", ""])
    fig, ax = plt.subplots(figsize=(9, 0.45 * (len(rows) + 2)), dpi=100)
    ax.axis("off")
    table = ax.table(cellText=cells, rowLabels=rows, loc="center",
                     colLabels=["Fm (N)", "σ (N)", "max (N)", "min (N)", "Fm+3σ (N)", "Fm−3σ (N)", "loss (%)"])
    table.auto_set_font_size(False)
    table.set_fontsize(8)
    title = "Contact-force statistics in the analysis section and the EN 50367 limits"
    for band, reason in inadequate.items():
        title += f"\n{band} NOT ADEQUATE: {reason}"
    ax.set_title(title, fontsize=9)
    out.append(("statistics", fig))

    if summary.get("uplift_max_m"):
        fig, ax = _figure(8, 3.5)
        xs = [u["x_m"] for u in summary["uplift_max_m"]]
        ax.bar(xs, [1e3 * u["uplift_max_m"] for u in summary["uplift_max_m"]], width=3.0)
        ax.set_xlabel("support position (m)")
        ax.set_ylabel("maximum steady-arm uplift (mm)")
        ax.set_title("Steady-arm uplift in the analysis section")
        out.append(("uplift", fig))
    return out


def shape_figures(folder):
    out = []
    geometry = read_csv(os.path.join(folder, "geometry.csv"))
    fig, ax = _figure(10, 4)
    for wire in sorted(set(geometry["wire"])):
        mask = geometry["wire"] == wire
        order = np.argsort(geometry["x_m"][mask])
        x, z = geometry["x_m"][mask][order], geometry["z_m"][mask][order]
        if len(x) > 2:  # separate pieces (the stitch wires) are not joined across their gaps
            gaps = np.diff(x)
            breaks = np.where(gaps > 5.0 * np.median(gaps))[0] + 1
            x, z = np.insert(x, breaks, np.nan), np.insert(z, breaks, np.nan)
        ax.plot(x, z, lw=0.8, label=str(wire))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("height z (m)")
    ax.set_title("Static geometry after shape finding")
    ax.legend(fontsize=8)
    out.append(("geometry", fig))
    droppers = read_csv(os.path.join(folder, "droppers.csv"))
    fig, ax = _figure(10, 3.5)
    ax.plot(droppers["x_m"], droppers["unstrained_length_m"], "o", ms=3, label="unstrained (to cut)")
    ax.plot(droppers["x_m"], droppers["installed_length_m"], ".", ms=3, label="installed")
    ax.set_xlabel("dropper position (m)")
    ax.set_ylabel("length (m)")
    ax.set_title("Dropper lengths")
    ax.legend(fontsize=8)
    out.append(("dropper_lengths", fig))
    return out


def elasticity_figures(folder):
    curve = read_csv(os.path.join(folder, "elasticity.csv"))
    fig, ax = _figure(8, 3.5)
    ax.plot(curve["x_m"], curve["elasticity_mm_per_N"])
    ax.set_xlabel("load position (m)")
    ax.set_ylabel("elasticity (mm/N)")
    ax.set_title("Static elasticity of the contact wire")
    return [("elasticity", fig)]


def damping_figures(folder):
    profile = read_csv(os.path.join(folder, "damping_profile.csv"))
    points_path = os.path.join(folder, "damping_points.csv")
    points = read_csv(points_path) if os.path.exists(points_path) else None
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), dpi=100)
    for ax, coefficient, unit in ((axes[0], "alpha", "1/s"), (axes[1], "beta", "s")):
        for wire, color in (("contact", "tab:blue"), ("messenger", "tab:orange"), ("stitch", "tab:green")):
            ax.plot(profile["eta"], profile[f"{coefficient}_{wire}"], color=color, label=wire)
            if points is not None:
                mask = points["wire"] == wire
                mean = points[f"{coefficient}_mean_{'per_s' if coefficient == 'alpha' else 's'}"][mask]
                std = points[f"{coefficient}_std_{'per_s' if coefficient == 'alpha' else 's'}"][mask]
                ax.errorbar(points["eta"][mask], mean, yerr=std, fmt="o", ms=4, color=color, capsize=3)
        ax.set_xlabel("normalised span position η")
        ax.set_ylabel(f"{coefficient} ({unit})")
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("Damping profiles along the span (lines) and the measurement points (mean ± σ)")
    out = [("damping_profile", fig)]
    ratio = read_csv(os.path.join(folder, "damping_ratio.csv"))
    fig, ax = _figure(8, 4)
    names = [name for name in ratio if name != "f_Hz"]
    colors = plt.cm.tab20(np.linspace(0.0, 1.0, max(len(names), 1), endpoint=False)) if len(names) > 10 else \
        [f"C{i}" for i in range(len(names))]
    for name, color in zip(names, colors):  # one distinguishable colour per point (tab20 above ten)
        ax.loglog(ratio["f_Hz"], ratio[name], lw=0.9, color=color, label=name)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("damping ratio ζ")
    ax.set_title("Rayleigh damping ratio ζ(f) = α/(4πf) + πβf of each point")
    ax.legend(fontsize=7, ncol=2)
    out.append(("damping_ratio", fig))
    return out


def mc_figures(folder):
    campaign = _json(campaign_file(folder))
    partial = not_complete_note(campaign)
    speeds = campaign["speeds_kmh"]
    inadequate = inadequate_bands(campaign)
    out = []
    # Every pantograph and band of any speed ({"0": {band: {stat: ...}}}; a speed whose samples all
    # failed has none), in numeric order.
    bands_of = {}
    for v in speeds:
        for p, entry in campaign["speeds"][f"{v:g}"]["stochastic"]["pantographs"].items():
            bands_of.setdefault(p, set()).update(entry)
    for p in sorted(bands_of, key=int):
        for band in sorted(bands_of[p], key=lambda b: float(b.rstrip("Hz"))):
            for stat in ("max_N", "std_N", "min_N", "contact_loss_percent"):
                boxes, variances, found, counts = [], [], [], []
                for v in speeds:
                    pantographs = campaign["speeds"][f"{v:g}"]["stochastic"]["pantographs"]
                    if p not in pantographs or band not in pantographs[p] or stat not in pantographs[p][band]:
                        continue
                    s = pantographs[p][band][stat]
                    boxes.append({"label": f"{v:g}", "med": s["median"], "q1": s["q1"], "q3": s["q3"],
                                  "whislo": s["min"], "whishi": s["max"], "mean": s["mean"], "fliers": []})
                    variances.append(s["variance"])
                    found.append(v)
                    counts.append(s["count"])
                if not boxes:
                    continue
                fig, ax = _figure(7, 4)
                mean_style = {"marker": "^", "markerfacecolor": "tab:green", "markeredgecolor": "tab:green"}
                ax.bxp(boxes, showmeans=True, meanprops=mean_style)
                # Legend entries for what the boxes show: the samples' mean and median.
                ax.plot([], [], ls="none", label="mean of the samples", **mean_style)
                ax.plot([], [], color="tab:orange", label="median (box: quartiles, whiskers: min-max)")
                # The reference runs at each speed (the seed's Figures 11-12: constant against the
                # mean spatial damping).
                for kind, marker, color in (("constant", "s", "tab:red"), ("mean_spatial", "D", "tab:purple")):
                    xs, ys = [], []
                    for position, v in enumerate(found, start=1):
                        reference = campaign["speeds"][f"{v:g}"].get(kind, {})
                        runs = reference.get("pantographs", [])
                        if reference.get("status") == "ok" and int(p) < len(runs) and band in runs[int(p)]["stats"]:
                            xs.append(position)
                            ys.append(runs[int(p)]["stats"][band][stat])
                    if xs:
                        ax.plot(xs, ys, marker, color=color, ms=5, label=kind.replace("_", " "))
                ax.legend(fontsize=7)
                flag = " (settings NOT adequate)" if band in inadequate else ""
                ax.set_xlabel("speed (km/h)")
                ax.set_ylabel(STAT_LABELS.get(stat, stat))
                samples = f"{min(counts)}" if min(counts) == max(counts) else f"{min(counts)}-{max(counts)}"
                ax.set_title(f"Pantograph {p}, {band}{flag}: {STAT_LABELS.get(stat, stat)} over "
                             f"{samples} samples{partial}")
                out.append((f"boxplot_p{p}_{band}_{stat}", fig))
                fig, ax = _figure(7, 3.5)
                ax.plot(found, variances, "o-")
                ax.set_xlabel("speed (km/h)")
                label = STAT_LABELS.get(stat, stat)
                unit = label[label.rfind("(") + 1:-1] if label.endswith(")") else ""
                ax.set_ylabel(f"variance of the {label.split(' (')[0]}" + (f" ({unit}²)" if unit else ""))
                ax.set_title(f"Pantograph {p}, {band}{flag}: variance against speed{partial}")
                out.append((f"variance_p{p}_{band}_{stat}", fig))
    return out


STATUS_STYLE = {"new": ("x", "0.7"), "f": ("+", "tab:orange"), "f+zeta": ("^", "tab:blue"),
                "stable": ("o", "tab:green")}


NAME_COLUMNS = ("wire", "point", "passage")


def _file_name(text):
    """`text` fit for a file name: characters other than letters, digits, "-", "_", "." and "+" become "_"."""
    return "".join(c if c.isascii() and (c.isalnum() or c in "-_.+") else "_" for c in text)


def identification_fitted(folder):
    """Whether the identification in `folder` fitted some point and passage (summary.json's
    "fitted"; an older build's failed study wrote no summary.json). Without a fit, damping.csv,
    rayleigh.csv and zeta_curve.csv in the folder are not this study's."""
    path = os.path.join(folder, "summary.json")
    return os.path.exists(path) and _json(path).get("fitted", True) is not False


def identify_figures(folder):
    poles = read_csv(os.path.join(folder, "stabilisation.csv"), text=NAME_COLUMNS)
    modes_path = os.path.join(folder, "modes.csv")
    modes = read_csv(modes_path, text=NAME_COLUMNS) if os.path.exists(modes_path) else {}
    modes = {name: modes.get(name, np.array([], dtype=str if name in NAME_COLUMNS else float))
             for name in ("wire", "point", "passage", "f_Hz", "zeta")}
    out = []
    keys = sorted(set(zip(poles.get("wire", []), poles.get("point", []), poles.get("passage", []))))
    for wire, point, passage in keys:  # a diagram without poles (header only) draws nothing
        mask = (poles["wire"] == wire) & (poles["point"] == point) & (poles["passage"] == passage)
        fig, ax = _figure(8, 4.5)
        for status, (marker, color) in STATUS_STYLE.items():
            m = mask & (poles["status"] == status)
            ax.scatter(poles["f_Hz"][m], poles["order"][m], marker=marker, s=14, color=color, label=status)
        chosen = (modes["wire"] == wire) & (modes["point"] == point) & (modes["passage"] == passage)
        for f in modes["f_Hz"][chosen]:
            ax.axvline(f, color="tab:green", lw=0.6, alpha=0.6)
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel("model order")
        ax.set_title(f"Stabilisation diagram: {wire} {point}, passage {passage}")
        ax.legend(fontsize=7, loc="lower right")
        out.append((_file_name(f"stabilisation_{wire}_{point}_{passage}"), fig))
    curve_path = os.path.join(folder, "zeta_curve.csv")
    fitted = identification_fitted(folder) and os.path.exists(curve_path)
    if not fitted and not len(modes["f_Hz"]):
        return out
    fig, ax = _figure(8, 4.5)
    if fitted:
        curve = read_csv(curve_path)
        names = [name for name in curve if name != "f_Hz"]
        # One colour per point, its passages as lines of that colour, one legend entry per point.
        # The curve's columns are rayleigh.csv's rows, in order (a column name alone is ambiguous:
        # point and passage names may hold "_").
        fits_path = os.path.join(folder, "rayleigh.csv")
        fits = read_csv(fits_path, text=NAME_COLUMNS) if os.path.exists(fits_path) else {}
        if len(fits.get("point", [])) == len(names):
            owners = [f"{w} {p}" for w, p in zip(fits["wire"], fits["point"])]
        else:
            owners = [name.rsplit("_", 1)[0] for name in names]
        by_point = {}
        for owner, name in zip(owners, names):
            by_point.setdefault(owner, []).append(name)
        for i, (point, columns) in enumerate(by_point.items()):
            for j, name in enumerate(columns):
                ax.plot(curve["f_Hz"], curve[name], lw=0.7, alpha=0.8, color=f"C{i % 10}",
                        label=f"{point} ({len(columns)} passage{'s' if len(columns) > 1 else ''})" if j == 0 else None)
    ax.scatter(modes["f_Hz"], modes["zeta"], s=10, color="k", zorder=3, label="identified modes")
    top = max(np.nanmax(modes["f_Hz"]) * 1.5, 5.0) if len(modes["f_Hz"]) else 20.0
    ax.set_xlim(0, top)
    ax.set_ylim(0, max(0.02, 1.3 * np.nanmax(modes["zeta"])) if len(modes["zeta"]) else 0.05)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("damping ratio ζ")
    ax.set_title("Identified modes and the fitted Rayleigh ζ(f) of each point and passage" if fitted else
                 "Identified modes (no point and passage gave a Rayleigh fit: see summary.json)")
    ax.legend(fontsize=8)
    out.append(("zeta_fits", fig))
    return out


MAKERS = {"run": run_figures, "shape": shape_figures, "elasticity": elasticity_figures,
          "damping": damping_figures, "mc": mc_figures, "identify": identify_figures}


def speed_folders(folder):
    """The run folders <speed>kmh/ of an `ancat run --speeds` results folder, in speed order ([]
    for any other folder)."""
    found = []
    if os.path.isdir(folder) and kind_of(folder) is None:
        for name in os.listdir(folder):
            match = re.fullmatch(r"(\d+(?:\.\d+)?)kmh", name)
            path = os.path.join(folder, name)
            if match and os.path.isdir(path) and kind_of(path) == "run":
                found.append((float(match.group(1)), path))
    return [path for _, path in sorted(found)]


def results_folders(folder):
    """The results folders `ancat plot` and `ancat report` treat for `folder`: itself, or the
    <speed>kmh/ run folders of an `ancat run --speeds` folder; ValueError if it holds neither."""
    if kind_of(folder) is not None:
        return [folder]
    runs = speed_folders(folder)
    if runs:
        return runs
    raise ValueError(f"{folder}: not an ancat results folder (no summary.json + series.h5, shape.json, "
                     "elasticity.csv, damping_profile.csv, campaign.json, campaign.partial.json or "
                     "stabilisation.csv, nor <speed>kmh/ run folders of ancat run --speeds)")


def figures(folder):
    """The (name, matplotlib Figure) pairs for a results folder; ValueError if it is not one."""
    kind = kind_of(folder)
    if kind is None:
        results_folders(folder)  # the error naming what a results folder holds
        raise ValueError(f"{folder}: holds one run folder per speed ({', '.join(os.path.basename(p) for p in speed_folders(folder))}): "
                         "ancat plot and ancat report treat each of them")
    found = MAKERS[kind](folder)
    if kind == "shape" and os.path.exists(os.path.join(folder, "elasticity.csv")):
        found += elasticity_figures(folder)
    return found


def plot(folder, formats=("png", "svg")):
    """Writes every figure of `folder` to folder/figures/ and returns the file paths; an earlier
    plot's .png and .svg files there that this one did not write are removed."""
    found = figures(folder)  # before any folder is made: a wrong folder leaves nothing behind
    target = os.path.join(folder, "figures")
    os.makedirs(target, exist_ok=True)
    written = []
    for name, fig in found:
        fig.tight_layout()
        for fmt in formats:
            path = os.path.join(target, f"{name}.{fmt}")
            temporary = path + f".tmp.{os.getpid()}.{fmt}"
            fig.savefig(temporary, format=fmt)
            os.replace(temporary, path)  # atomically: never a half-written figure
            written.append(path)
        plt.close(fig)
    # An earlier plot's figures that this one did not draw (a study rerun with other points, a
    # failed identification over a successful one) would pass for this results' figures: removed.
    for name in os.listdir(target):
        path = os.path.join(target, name)
        if name.endswith((".png", ".svg")) and path not in written and os.path.isfile(path):
            os.remove(path)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(prog="ancat plot", description="Figures of an ancat results folder.")
    parser.add_argument("folder")
    parser.add_argument("--format", action="append", choices=["png", "svg"], help="png, svg (default both)")
    args = parser.parse_args(argv)
    try:
        folders = results_folders(args.folder)  # one, or each speed's of an ancat run --speeds folder
        written = {folder: len(plot(folder, tuple(args.format or ("png", "svg")))) for folder in folders}
    except (ValueError, OSError, KeyError) as error:
        print(f"ancat: {error}", file=sys.stderr)
        return 2
    for folder in folders:
        print(f"{written[folder]} file(s) in {os.path.join(folder, 'figures')}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
