"""Runs and campaigns through the library (issue #13 item 6): in memory, with progress, stoppable."""
import glob
import json
import os
import signal
import tempfile

import numpy as np
import pytest

import ancat
from conftest import MEASUREMENTS, executable


def temporary_folders():
    return set(glob.glob(os.path.join(tempfile.gettempdir(), "ancat-*")))


def test_run_in_memory_reports_progress_and_leaves_no_files(short_line):
    before = temporary_folders()
    fractions = []
    result = ancat.run(short_line.copy({"run.distance_m": 10.0}), progress=fractions.append)
    assert result["out"] is None
    assert temporary_folders() == before
    assert len(fractions) >= 50 and fractions == sorted(fractions) and 0.98 <= fractions[-1] <= 1.0
    p = result["pantographs"][0]
    assert p["contact_force_N"].shape == result["series"]["time_s"].shape
    assert isinstance(p["contact_force_20Hz_N"], np.ndarray) and p["stats"]["20Hz"]["max_N"] > 0


def test_elasticity_reports_progress(short_line):
    fractions = []
    result = ancat.elasticity(short_line, step_m=10.0, progress=fractions.append)
    assert len(fractions) == len(result["curve"]["x_m"]) >= 5
    assert fractions == sorted(fractions) and fractions[-1] == 1.0


def test_run_gives_the_command_lines_numbers(short_line, tmp_path):
    config = short_line.copy({"run.distance_m": 8.0})
    result = ancat.run(config)
    done = executable("run", config.path, "--out", tmp_path / "cli", *config.set_arguments())
    assert done.returncode == 0, done.stderr
    cli = json.load(open(tmp_path / "cli" / "summary.json"))
    for mine, theirs in zip(result["summary"]["pantographs"], cli["pantographs"]):
        assert mine["stats"] == theirs["stats"] and mine["raw"] == theirs["raw"]
    assert result["summary"]["steps"] == cli["steps"]


def test_ctrl_c_stops_a_run_with_keyboard_interrupt(short_line):
    calls = []

    def interrupt(fraction):
        calls.append(fraction)
        if len(calls) == 3:
            os.kill(os.getpid(), signal.SIGINT)  # what Ctrl-C does

    with pytest.raises(KeyboardInterrupt):
        ancat.run(short_line, progress=interrupt)
    assert 3 <= len(calls) <= 4  # stopped at the next report, long before the end
    # The library is left usable.
    assert ancat.run(short_line.copy({"run.distance_m": 2.0}))["summary"]["completed"]


def test_an_exception_in_the_callback_stops_the_run(short_line):
    def fail(fraction):
        if fraction > 0.1:
            raise ValueError("stop here")

    with pytest.raises(ValueError, match="stop here"):
        ancat.run(short_line, progress=fail)


def test_campaign_in_memory_with_progress(short_line):
    before = temporary_folders()
    fractions = []
    config = short_line.copy({"run.distance_m": 4.0, "damping.measurements": MEASUREMENTS})
    result = ancat.campaign(config, samples=1, seed=3, speeds=[200], threads=2, progress=fractions.append)
    assert result["out"] is None and temporary_folders() == before
    assert len(result["samples"]) == 3 and sorted(fractions) == pytest.approx([1 / 3, 2 / 3, 1.0])
    assert result["campaign"]["speeds"]["200"]["stochastic"]["samples_ok"] == 1


def test_identification_in_memory_gives_the_command_lines_tables(tmp_path):
    from conftest import SOURCE
    config = os.path.join(SOURCE, "examples", "identification", "identify.toml")
    before = temporary_folders()
    result = ancat.identify(config)
    assert result["out"] is None and temporary_folders() == before
    done = executable("identify", config, "--out", tmp_path / "cli")
    assert done.returncode == 0, done.stderr
    for name in ("damping", "rayleigh", "modes", "stabilisation", "zeta_curve"):
        theirs = ancat.read_csv(tmp_path / "cli" / f"{name}.csv")
        assert result[name].keys() == theirs.keys(), name
        for column in theirs:
            assert np.array_equal(result[name][column], theirs[column], equal_nan=theirs[column].dtype.kind == "f")
    assert result["summary"]["points"] == json.load(open(tmp_path / "cli" / "summary.json"))["points"]


@pytest.mark.parametrize("study", ["shape", "elasticity", "damping"])
def test_static_studies_in_memory_give_the_command_lines_tables(short_line, tmp_path, study):
    config = short_line.copy({"damping.model": "spatial", "damping.measurements": MEASUREMENTS})
    before = temporary_folders()
    mine = {"shape": lambda: ancat.shape(config), "elasticity": lambda: ancat.elasticity(config, step_m=5.0),
            "damping": lambda: ancat.damping(config)}[study]()
    assert mine["out"] is None and temporary_folders() == before
    extra = ["--step", "5"] if study == "elasticity" else []
    done = executable(study, config.path, "--out", tmp_path, *extra, *config.set_arguments())
    assert done.returncode == 0, done.stderr
    files = {"shape": {"droppers": "droppers.csv", "geometry": "geometry.csv"},
             "elasticity": {"curve": "elasticity.csv"},
             "damping": {k: f"damping_{k}.csv" for k in ("profile", "elements", "ratio", "points")}}[study]
    for key, name in files.items():
        theirs = ancat.read_csv(tmp_path / name)
        assert all(np.array_equal(mine[key][c], theirs[c]) for c in theirs), name
