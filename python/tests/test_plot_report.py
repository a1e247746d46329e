"""Figures and the HTML report; the report is rendered by headless Chromium."""
import json
import os
import re
import shutil
import subprocess

import pytest

import ancat
from ancat import plot, report
from conftest import GARDERMOEN, MEASUREMENTS, SOURCE, executable


def names(folder):
    return sorted(os.path.splitext(f)[0] for f in os.listdir(os.path.join(folder, "figures")) if f.endswith(".png"))


def test_run_figures(run_result):
    written = plot.plot(run_result["out"])
    assert {"contact_force_p0", "spectrum_p0", "statistics"} <= set(names(run_result["out"]))
    for path in written:
        assert os.path.getsize(path) > 2000
        if path.endswith(".svg"):
            assert "<svg" in open(path).read(2000)


def test_damping_shape_mc_identify_figures(tmp_path, campaign_result, identify_result):
    d = ancat.damping(ancat.Config(GARDERMOEN, {"damping.model": "spatial", "damping.measurements": MEASUREMENTS}),
                      out=tmp_path / "d")["out"]
    plot.plot(d, ("png",))
    assert names(d) == ["damping_profile", "damping_ratio"]
    plot.plot(campaign_result["out"], ("png",))
    assert "boxplot_p0_20Hz_max_N" in names(campaign_result["out"])
    assert "variance_p0_200Hz_max_N" in names(campaign_result["out"])
    plot.plot(identify_result["out"], ("png",))
    assert "zeta_fits" in names(identify_result["out"])
    assert "stabilisation_contact_SA_1" in names(identify_result["out"])


def test_ancat_plot_command(run_result):
    done = executable("plot", run_result["out"], "--format", "png")
    assert done.returncode == 0, done.stderr
    not_results = executable("plot", os.path.dirname(run_result["out"]))
    assert not_results.returncode == 2 and "not an ancat results folder" in not_results.stderr


def render(path):
    """The DOM of `path` after loading in headless Chromium (scripts run)."""
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    assert chromium, "chromium is installed by scripts/install-deps"
    done = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--virtual-time-budget=5000",
                           "--dump-dom", "file://" + os.path.abspath(path)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


def test_run_report_renders_with_its_figures_tables_and_provenance(run_result):
    done = executable("report", run_result["out"])
    assert done.returncode == 0, done.stderr
    dom = render(os.path.join(run_result["out"], "report.html"))
    decoded = re.search(r'id="decoded">(\d+) of (\d+)<', dom)
    assert decoded, "the page's script did not run"
    assert int(decoded.group(1)) == int(decoded.group(2)) >= 3  # every figure decoded
    assert re.search(r'<table id="statistics">.*?20Hz.*?</table>', dom, re.S)
    assert '<table id="en50367">' in dom
    assert re.search(r"input SHA-256</td><td>[0-9a-f]{64}<", dom)
    assert '<pre id="input">' in dom and "EN 50318:2002 reference catenary" in dom
    assert "http://" not in dom.replace("http://www.w3.org", "")  # self-contained


def test_identify_and_mc_reports_render(campaign_result, identify_result):
    for folder, table in ((identify_result["out"], "rayleigh"), (campaign_result["out"], "campaign")):
        path = report.report(folder)
        dom = render(path)
        assert f'<table id="{table}">' in dom
        if table == "campaign":  # the damping measurements behind the samples, with their hash
            assert re.search(r"measurements SHA-256</td><td>[0-9a-f]{64}<", dom)
        decoded = re.search(r'id="decoded">(\d+) of (\d+)<', dom)
        assert decoded and int(decoded.group(1)) == int(decoded.group(2)) > 0


def test_a_failed_identification_is_drawn_and_reported_without_an_earlier_studys_fits(tmp_path, identify_result):
    # A study that fits nothing, written over an earlier successful one: the earlier damping.csv,
    # rayleigh.csv and zeta_curve.csv go, summary.json says why each point failed, and the figures
    # and the report show this study alone (before: plot and report crashed on the missing files,
    # or drew the earlier fits).
    folder = tmp_path / "ident"
    shutil.copytree(identify_result["out"], folder)
    source = os.path.join(SOURCE, "examples", "identification", "identify.toml")
    with pytest.raises(ancat.NumericalError, match="no point and passage gave a Rayleigh fit"):
        ancat.identify(ancat.Config(source, {"identify.min_stable_fraction": 1.0}), out=folder)
    for name in ("damping.csv", "rayleigh.csv", "zeta_curve.csv"):
        assert not (folder / name).exists(), name
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["fitted"] is False and summary["fits"] and all(f["status"] == "failed" for f in summary["fits"])
    plot.plot(folder, ("png",))
    drawn = names(folder)
    assert "stabilisation_contact_SA_1" in drawn and "zeta_fits" not in drawn
    dom = render(report.report(folder))
    assert 'id="no-fit"' in dom
    assert '<table id="failed-fits">' in dom and "no stable physical mode" in dom
    assert '<table id="rayleigh">' not in dom


def test_identification_names_stay_text_and_an_empty_diagram_draws_nothing(tmp_path):
    # Point and passage names that look like numbers stay as written ("07", not 7.0), a name with
    # a character no file name may hold is made safe, and a diagram without poles (header only, no
    # summary.json: an older build's failed study) neither crashes the figures nor the report.
    folder = tmp_path / "names"
    folder.mkdir()
    (folder / "stabilisation.csv").write_text("wire,point,passage,order,f_Hz,zeta,status\n"
                                              "contact,07,2,4,1.5,0.01,stable\ncontact,a:b,x_1,4,1.5,0.01,new\n")
    (folder / "modes.csv").write_text("wire,point,eta,passage,order,f_Hz,zeta,stable,zeta_spread,f_spread_Hz\n"
                                      "contact,07,0.5,2,4,1.5,0.01,3,0.001,0.01\n")
    found = dict(plot.figures(folder))
    assert "stabilisation_contact_07_2" in found and "stabilisation_contact_a_b_x_1" in found
    assert found["stabilisation_contact_07_2"].axes[0].get_title() == "Stabilisation diagram: contact 07, passage 2"
    assert "Identified modes (no point and passage gave a Rayleigh fit" in found["zeta_fits"].axes[0].get_title()
    empty = tmp_path / "empty"
    empty.mkdir()
    (empty / "stabilisation.csv").write_text("wire,point,passage,order,f_Hz,zeta,status\n")
    (empty / "modes.csv").write_text("wire,point,eta,passage,order,f_Hz,zeta,stable,zeta_spread,f_spread_Hz\n")
    assert plot.figures(empty) == []
    assert 'id="no-fit"' in render(report.report(empty))


def test_a_campaign_not_yet_complete_is_drawn_and_reported_as_such(tmp_path, campaign_result):
    # campaign.partial.json alone (a campaign still running or interrupted): figures and report of
    # the samples so far, each saying so.
    partial = json.load(open(os.path.join(campaign_result["out"], "campaign.json")))
    partial["complete"] = False
    folder = tmp_path / "running"
    folder.mkdir()
    json.dump(partial, open(folder / "campaign.partial.json", "w"))
    assert plot.kind_of(str(folder)) == "mc"
    figures = dict(plot.figures(str(folder)))
    assert "not complete: 2, 2 of 2 samples" in figures["boxplot_p0_20Hz_max_N"].axes[0].get_title()
    for fig in figures.values():
        plot.plt.close(fig)
    html_text = open(report.report(str(folder))).read()
    assert "Monte Carlo statistics over the stochastic samples (not complete: 2, 2 of 2 samples)" in html_text
    # Complete, the same figures say nothing of it.
    done = dict(plot.figures(campaign_result["out"]))
    assert "not complete" not in done["boxplot_p0_20Hz_max_N"].axes[0].get_title()
    for fig in done.values():
        plot.plt.close(fig)


def test_the_folder_of_run_speeds_is_drawn_and_reported_speed_by_speed(tmp_path, run_result):
    # `ancat run --speeds` writes one run folder per speed: plot and report treat each (before:
    # "not an ancat results folder", exit 2).
    parent = tmp_path / "speeds"
    for speed in ("250kmh", "90kmh"):
        shutil.copytree(run_result["out"], parent / speed, ignore=shutil.ignore_patterns("figures", "report.html"))
    (parent / "notes").mkdir()
    assert plot.results_folders(str(parent)) == [str(parent / "90kmh"), str(parent / "250kmh")]
    done = executable("plot", parent, "--format", "png")
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == [f"{len(names(parent / s))} file(s) in {parent / s}/figures/" for s in
                                        ("90kmh", "250kmh")]
    assert "contact_force_p0" in names(parent / "90kmh") and "contact_force_p0" in names(parent / "250kmh")
    done = executable("report", parent)
    assert done.returncode == 0, done.stderr
    assert all((parent / s / "report.html").exists() for s in ("90kmh", "250kmh"))
    with pytest.raises(ValueError, match="holds one run folder per speed"):
        plot.figures(str(parent))


def test_a_campaign_with_failed_speeds_is_drawn_and_tabled_in_numeric_order(tmp_path, campaign_result):
    # A speed whose samples all failed, listed first, whose key sorts last as text ("90" > "250").
    campaign = json.load(open(os.path.join(campaign_result["out"], "campaign.json")))
    failed = json.loads(json.dumps(campaign["speeds"]["200"]))
    failed["stochastic"].update({"samples_ok": 0, "samples_failed": 2, "pantographs": {}, "failures": [
        {"index": 0, "message": "Newton failed at t = 1 s"}, {"index": 1, "message": "Newton failed at t = 2 s"}]})
    campaign["speeds"]["90"] = failed
    campaign["speeds_kmh"] = [90.0] + campaign["speeds_kmh"]
    folder = tmp_path / "edited"
    folder.mkdir()
    json.dump(campaign, open(folder / "campaign.json", "w"))
    figures = dict(plot.figures(str(folder)))
    assert "boxplot_p0_20Hz_max_N" in figures  # before: none, the first speed having no pantographs
    assert "over 2 samples" in figures["boxplot_p0_20Hz_max_N"].axes[0].get_title()
    for fig in figures.values():
        plot.plt.close(fig)
    html_text = open(report.report(str(folder))).read()
    table = html_text[html_text.index('<table id="campaign">'):]
    speeds = re.findall(r"<tr><td>(\d+)</td><td>0</td><td>(\d+Hz)</td><td>max_N</td><td>2</td>", table)
    assert speeds == [("200", "20Hz"), ("200", "200Hz"), ("250", "20Hz"), ("250", "200Hz")], speeds
    # Two samples: the variance's Monte Carlo error is not estimated (campaign.json holds 0), not "0".
    row = re.search(r"<tr><td>200</td><td>0</td><td>20Hz</td><td>max_N</td>(.*?)</tr>", table).group(1)
    assert re.findall(r"<td>(.*?)</td>", row)[4] == "—"
    assert "Failed samples" in html_text and "Newton failed at t = 2 s" in html_text


def test_report_of_a_non_results_folder_fails_cleanly(tmp_path):
    with pytest.raises(ValueError, match="not an ancat results folder"):
        report.report(str(tmp_path))


def test_plot_of_a_wrong_folder_leaves_nothing_behind(tmp_path):
    missing = tmp_path / "missing"
    done = executable("plot", str(missing))
    assert done.returncode == 2 and "not an ancat results folder" in done.stderr
    assert not missing.exists()  # no empty missing/figures/
    with pytest.raises(ValueError):
        plot.plot(str(tmp_path))
    assert not (tmp_path / "figures").exists()


def test_report_provenance_is_relative_and_settings_read_as_typed(run_result, tmp_path, monkeypatch):
    # A report travels: no absolute path of the machine it was made on when the folder is below
    # the working folder, and settings as a user reads them (no 719.3999999999997).
    folder = tmp_path / "work" / "results" / "run"
    shutil.copytree(run_result["out"], folder)
    monkeypatch.chdir(tmp_path / "work")
    text = open(report.report("results/run"), encoding="utf-8").read()
    assert "<td>results folder</td><td>results/run</td>" in text
    assert str(tmp_path) not in text.split("<h2>Input file</h2>")[0]
    assert report._setting(719.3999999999997) == "719.4" and report._setting(5e-4) == "0.0005"
    assert report._setting(True) is True and report._setting(220) == 220


def test_inadequate_band_is_flagged_in_the_report_and_figures(run_result, tmp_path):
    # The short line (1 m, 1e-3 s) is adequate for no band: both are computed but flagged (issue
    # #17 item 5); a band marked adequate is not.
    folder = tmp_path / "run"
    shutil.copytree(run_result["out"], folder)
    summary = ancat._json(os.path.join(folder, "summary.json"))
    assert summary["band_adequacy"]["200Hz"]["adequate"] is False
    summary["band_adequacy"]["20Hz"] = {"adequate": True}
    with open(folder / "summary.json", "w") as f:
        json.dump(summary, f)
    assert plot.inadequate_bands(summary) == {"200Hz": summary["band_adequacy"]["200Hz"]["reason"]}
    text = open(report.report(str(folder)), encoding="utf-8").read()
    assert "<td>200Hz (NOT ADEQUATE)</td>" in text and "id='inadequate-200Hz'" in text
    assert "<td>20Hz</td>" in text and "inadequate-20Hz" not in text
    figures = dict(plot.figures(str(folder)))
    labels = [line.get_label() for line in figures["contact_force_p0"].axes[0].get_lines()]
    assert "0–200 Hz (settings NOT adequate)" in labels and "0–20 Hz" in labels
    assert "200Hz NOT ADEQUATE" in figures["statistics"].axes[0].get_title()


def test_figures_have_units_legends_and_distinguishable_lines(campaign_result, identify_result):
    figures = dict(plot.figures(campaign_result["out"]))
    assert figures["variance_p0_20Hz_max_N"].axes[0].get_ylabel() == "variance of the maximum (N²)"
    legend = [t.get_text() for t in figures["boxplot_p0_20Hz_max_N"].axes[0].get_legend().get_texts()]
    assert "mean of the samples" in legend and any(t.startswith("median") for t in legend)
    # The campaign records its settings and flags the bands they do not resolve (issue #17 item 5).
    campaign = campaign_result["campaign"]
    assert campaign["settings"]["time_step_s"] > 0
    assert set(campaign["band_adequacy"]) == {"20Hz", "200Hz"} and not campaign["band_adequacy"]["200Hz"]["adequate"]
    assert "NOT adequate" in figures["boxplot_p0_200Hz_max_N"].axes[0].get_title()
    fits = dict(plot.figures(identify_result["out"]))["zeta_fits"].axes[0]
    entries = [t.get_text() for t in fits.get_legend().get_texts()]
    assert "identified modes" in entries and len(entries) == 5  # four points and the modes
    colors = {tuple(line.get_color()) if not isinstance(line.get_color(), str) else line.get_color()
              for line in fits.get_lines()}
    assert len(colors) >= 4
