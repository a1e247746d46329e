"""One self-contained HTML page of an ancat results folder.

    python -m ancat.report DIR        (or: ancat report DIR)  →  DIR/report.html

The page embeds every figure of ancat.plot (PNG, base64), the summary tables of the folder's kind,
and the inputs with their provenance: the input file (path, SHA-256, text), the overrides, the
ancat version, the measurement files it names, and when the results were written. No external
resources: the file can be mailed or archived as it is.
"""

import argparse
import base64
import datetime
import hashlib
import html
import io
import json
import os
import sys

from . import plot as plots
from . import read_csv


def _json(path):
    with open(path) as f:
        return json.load(f)


def _table(header, rows, table_id=None):
    head = "".join(f"<th>{html.escape(str(h))}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in row) + "</tr>" for row in rows)
    ident = f' id="{table_id}"' if table_id else ""
    return f"<table{ident}><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def _number(value, digits=4):
    return f"{value:.{digits}g}" if isinstance(value, (int, float)) else str(value)


def _setting(value):
    """A setting as read: floats to 10 significant digits (719.4, not 719.3999999999997)."""
    return f"{value:.10g}" if isinstance(value, float) else value


def _shown(path):
    """A path as the report shows it: relative to the working folder when inside it (no machine's
    absolute paths in a report that travels), else as given."""
    full, here = os.path.abspath(path), os.getcwd()
    if full == here or full.startswith(here + os.sep):
        return os.path.relpath(full, here)
    return path


def _file_provenance(path, base):
    """(shown path, sha256, text or None) of an input file named in a summary."""
    candidates = [path] if os.path.isabs(path) else [path, os.path.join(base, path)]
    for candidate in candidates:
        if os.path.isfile(candidate):
            with open(candidate, "rb") as f:
                data = f.read()
            text = data.decode("utf-8", errors="replace") if len(data) < 200_000 else None
            return _shown(candidate), hashlib.sha256(data).hexdigest(), text
    return path, "(file not found when the report was made)", None


def _run_tables(summary):
    rows = []
    inadequate = plots.inadequate_bands(summary)
    for k, p in enumerate(summary["pantographs"]):
        for band, s in p["stats"].items():
            if band == "en50367":
                continue
            rows.append([f"{k} ({p['model']})", band + (" (NOT ADEQUATE)" if band in inadequate else ""), _number(s["mean_N"]), _number(s["std_N"]), _number(s["max_N"]),
                         _number(s["min_N"]), _number(s["stat_max_N"]), _number(s["stat_min_N"]),
                         _number(s["contact_loss_percent"], 3), _number(1e3 * s["height_range_m"], 3)])
    out = "<h2>Contact-force statistics</h2>" + _table(
        ["pantograph", "band", "Fm (N)", "σ (N)", "max (N)", "min (N)", "Fm+3σ (N)", "Fm−3σ (N)", "loss (%)",
         "height range (mm)"], rows, "statistics")
    for band, reason in inadequate.items():
        out += (f"<p class='warning' id='inadequate-{html.escape(band)}'><b>{html.escape(band)} statistics NOT "
                f"ADEQUATE</b>: {html.escape(reason)}. They are computed, but the mesh and time step do not "
                "resolve this band (docs/validation.md §3).</p>")
    checks = []
    for k, p in enumerate(summary["pantographs"]):
        e = p["stats"].get("en50367")
        if e:
            checks.append([k, f"Fm ≤ {e['mean_target_N']:.1f} N", "yes" if e["mean_within_target"] else "NO",
                           "yes" if e["max_within_350N"] else "NO", "yes" if e["stat_min_positive"] else "NO"])
    if checks:
        out += "<h3>EN 50367 limits (0–20 Hz)</h3>" + _table(
            ["pantograph", "mean target", "mean within", "max ≤ 350 N", "Fm − 3σ > 0"], checks, "en50367")
        out += f"<p class='note'>{html.escape(summary['pantographs'][0]['stats']['en50367']['reference'])}</p>"
    s = summary["settings"]
    out += "<h2>Run settings</h2>" + _table(["setting", "value"], [[k, _setting(v)] for k, v in s.items()] + [
        ["DOF", summary["dof"]], ["steps", summary["steps"]], ["wall time (s)", _number(summary["wall_time_s"])],
        ["simulated time (s)", _number(summary["simulated_time_s"])],
        ["real-time factor", _number(summary["real_time_factor"])]], "settings")
    return out


def _error(value, count, least):
    """A Monte Carlo error as text; "—" with fewer than `least` samples (not estimated: campaign.json
    holds 0 there)."""
    return "—" if count < least else _number(value)


def _mc_tables(campaign):
    rows, failures = [], []
    # campaign.json's keys sort as text ("280" before "90", "200Hz" before "20Hz"): in numeric order here
    for speed, entry in sorted(campaign["speeds"].items(), key=lambda item: float(item[0])):
        stochastic = entry["stochastic"]
        failures += [[speed, f["index"], f.get("message", "")] for f in stochastic.get("failures", [])]
        for p, bands in sorted(stochastic["pantographs"].items(), key=lambda item: int(item[0])):
            for band, stats in sorted(bands.items(), key=lambda item: float(item[0].rstrip("Hz"))):
                for stat in ("std_N", "max_N", "min_N", "contact_loss_percent"):
                    if stat in stats:
                        v = stats[stat]
                        rows.append([speed, p, band, stat, v["count"], _number(v["mean"]), _number(v["std"]),
                                     _number(v["variance"]),
                                     _error(v["variance_standard_error"], v["count"], 4)
                                     if "variance_standard_error" in v else "",
                                     _number(v["min"]), _number(v["median"]),
                                     _number(v["max"]), _error(v["standard_error"], v["count"], 2)])
    out = f"<h2>Monte Carlo statistics over the stochastic samples{html.escape(plots.not_complete_note(campaign))}</h2>" + _table(
        ["speed (km/h)", "pantograph", "band", "statistic", "samples", "mean", "std", "variance",
         "MC error of the variance", "min", "median", "max", "MC error of the mean"], rows, "campaign")
    if failures:
        out += "<h2>Failed samples</h2>" + _table(["speed (km/h)", "sample", "reason"], failures, "failures")
    return out


def _csv_table(path, title, table_id):
    columns = read_csv(path, text=plots.NAME_COLUMNS)
    names = list(columns)
    count = len(columns[names[0]]) if names else 0
    rows = [[_number(columns[n][i]) if not isinstance(columns[n][i], str) else columns[n][i] for n in names]
            for i in range(count)]
    return f"<h2>{html.escape(title)}</h2>" + _table(names, rows, table_id)


def _identify_tables(folder, summary):
    """The Rayleigh fits (only this study's: none when it fitted nothing) and the points and
    passages without a fit, with the reason."""
    out = ""
    if plots.identification_fitted(folder) and os.path.exists(os.path.join(folder, "rayleigh.csv")):
        out += _csv_table(os.path.join(folder, "rayleigh.csv"), "Rayleigh fits (95 % intervals)", "rayleigh")
    else:
        out += '<h2>Rayleigh fits</h2><p id="no-fit">No point and passage gave a Rayleigh fit.</p>'
    failed = [f for f in summary.get("fits", []) if f.get("status") == "failed"]
    if failed:
        rows = [[f.get("wire", ""), f.get("point", ""), f.get("passage", ""), f.get("message", "")] for f in failed]
        out += "<h2>Points and passages without a fit</h2>" + _table(["wire", "point", "passage", "reason"], rows,
                                                                      "failed-fits")
    return out


def report(folder):
    """Writes folder/report.html and returns its path."""
    kind = plots.kind_of(folder)
    if kind is None:
        raise ValueError(f"{folder}: not an ancat results folder")
    summary_path = {"run": "summary.json", "mc": os.path.basename(plots.campaign_file(folder) or ""),
                    "identify": "summary.json", "shape": "shape.json"}.get(kind)
    # A failed identification of an older build wrote no summary.json.
    summary = _json(os.path.join(folder, summary_path)) \
        if summary_path and os.path.exists(os.path.join(folder, summary_path)) else {}
    sections = []
    if kind == "run":
        sections.append(_run_tables(summary))
    elif kind == "mc":
        sections.append(_mc_tables(summary))
    elif kind == "identify":
        sections.append(_identify_tables(folder, summary))
    elif kind == "damping" and os.path.exists(os.path.join(folder, "damping_points.csv")):
        sections.append(_csv_table(os.path.join(folder, "damping_points.csv"), "Measurement points", "points"))

    figures = []
    for name, fig in plots.figures(folder):
        buffer = io.BytesIO()
        fig.tight_layout()
        fig.savefig(buffer, format="png")
        plots.plt.close(fig)
        data = base64.b64encode(buffer.getvalue()).decode("ascii")
        figures.append(f'<figure><img class="figure" alt="{html.escape(name)}" src="data:image/png;base64,{data}">'
                       f"<figcaption>{html.escape(name)}</figcaption></figure>")

    provenance = [["results folder", _shown(folder)], ["kind", kind],
                  ["ancat version", summary.get("ancat_version", "")],
                  ["report made", datetime.datetime.now().astimezone().isoformat(timespec="seconds")]]
    written = os.path.join(folder, summary_path) if summary_path else None
    if written and os.path.exists(written):
        provenance.append(["results written", datetime.datetime.fromtimestamp(os.path.getmtime(written))
                           .astimezone().isoformat(timespec="seconds")])
    inputs_html = ""
    source = summary.get("input")
    if source:
        shown, digest, text = _file_provenance(source, folder)
        provenance += [["input file", shown], ["input SHA-256", digest]]
        recorded = summary.get("identity", {}).get("input_sha256")  # a campaign records the input it ran
        if recorded and recorded != digest:
            provenance.append(["input SHA-256 when run", f"{recorded} (NOT the file shown: it changed or is another)"])
            text = None
        measurements = summary.get("damping_measurements") or summary.get("settings", {}).get("damping_measurements")
        if measurements:
            shown_m, digest_m, _ = _file_provenance(measurements, os.path.dirname(shown))
            provenance += [["damping measurements", shown_m], ["measurements SHA-256", digest_m]]
        overrides = summary.get("overrides") or summary.get("identity", {}).get("overrides")
        if overrides:
            provenance.append(["overrides (--set)", "; ".join(overrides)])
        if text is not None:
            inputs_html = f"<h2>Input file</h2><pre id='input'>{html.escape(text)}</pre>"
    title = f"ancat {kind} results: {os.path.basename(os.path.abspath(folder))}"
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>
<style>
body {{ font-family: sans-serif; max-width: 1100px; margin: 2em auto; color: #222; }}
table {{ border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 0.85em; }}
th, td {{ border: 1px solid #bbb; padding: 2px 6px; text-align: right; }}
th {{ background: #eee; }} td:first-child {{ text-align: left; }}
figure {{ margin: 1em 0; }} img.figure {{ max-width: 100%; }} figcaption {{ font-size: 0.8em; color: #666; }}
pre {{ background: #f6f6f6; padding: 0.6em; font-size: 0.75em; overflow-x: auto; }} .note {{ font-size: 0.8em; }}
</style></head>
<body data-kind="{kind}">
<h1>{html.escape(title)}</h1>
<h2>Provenance</h2>{_table(["item", "value"], provenance, "provenance")}
{''.join(sections)}
<h2>Figures</h2>
<div id="figures">{''.join(figures)}</div>
{inputs_html}
<p id="rendered" class="note">figures decoded: <span id="decoded">not yet</span></p>
<script>
window.addEventListener("load", function () {{
  var images = document.querySelectorAll("img.figure"), ok = 0;
  for (var i = 0; i < images.length; ++i) if (images[i].complete && images[i].naturalWidth > 0) ++ok;
  document.getElementById("decoded").textContent = ok + " of " + images.length;
}});
</script>
</body></html>
"""
    path = os.path.join(folder, "report.html")
    temporary = path + f".tmp.{os.getpid()}"
    with open(temporary, "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(temporary, path)
    return path


def main(argv=None):
    parser = argparse.ArgumentParser(prog="ancat report", description="HTML report of an ancat results folder.")
    parser.add_argument("folder")
    args = parser.parse_args(argv)
    try:  # one folder, or each speed's of an ancat run --speeds folder
        paths = [report(folder) for folder in plots.results_folders(args.folder)]
    except (ValueError, OSError, KeyError) as error:
        print(f"ancat: {error}", file=sys.stderr)
        return 2
    for path in paths:
        print(f"report: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
