"""The Python API: results as arrays and dicts, errors as exceptions with the CLI's messages."""
import os

import numpy as np
import pytest

import ancat
from conftest import EN50318, GARDERMOEN, MEASUREMENTS, SHORT, executable


def test_version_matches_the_program():
    assert executable("--version").stdout.strip() == f"ancat {ancat.version}"


def test_bad_override_raises_config_error_with_the_cli_message(tmp_path):
    with pytest.raises(ancat.ConfigError) as error:
        ancat.load_config(EN50318, {"layout.span_count": "three"})
    cli = executable("config", "--check", EN50318, "--set", 'layout.span_count="three"')
    assert cli.returncode == 2
    assert cli.stderr.strip() == f"ancat: {error.value}"
    assert isinstance(error.value, ValueError)


def test_bad_file_line_and_key_are_named(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(open(EN50318).read().replace("tension_N = 20000.0", 'tension_N = "a lot"', 1))
    with pytest.raises(ancat.ConfigError, match=r"bad\.toml:\d+: wires\.contact\.tension_N: expected a number"):
        ancat.run(ancat.Config(bad, SHORT), out=tmp_path / "r")


def test_missing_file_is_an_io_or_config_error(tmp_path):
    with pytest.raises((ancat.ConfigError, ancat.IoError)):
        ancat.load_config(tmp_path / "nowhere.toml")


def test_numerical_failure_is_a_numerical_error(tmp_path):
    config = ancat.Config(EN50318, dict(SHORT, **{"shape.max_iterations": 1}))
    with pytest.raises(ancat.NumericalError, match="did not converge"):
        ancat.run(config, out=tmp_path / "r")


def test_run_returns_arrays_and_statistics(run_result):
    p = run_result["pantographs"][0]
    assert isinstance(p["contact_force_N"], np.ndarray)
    assert p["contact_force_N"].shape == run_result["series"]["time_s"].shape
    assert p["contact_force_20Hz_N"].shape == p["uniform_contact_force_N"].shape
    # Each band's series is the one its statistics come from, over the analysis window: mean, σ
    # (population), max and min match (a mean alone would not tell the bands apart: a zero-phase
    # low-pass keeps it), and the 20 Hz band is well below the 200 Hz one (29.7 against 34.9 N).
    x = p["start_m"] + run_result["summary"]["settings"]["speed_kmh"] / 3.6 * p["uniform_time_s"]
    x0, x1 = p["analysis_window_m"]
    inside = (x >= x0) & (x <= x1)
    assert inside.sum() > 100
    for band in ("20Hz", "200Hz"):
        stats, series = p["stats"][band], p[f"contact_force_{band}_N"][inside]
        for name, value in (("mean_N", series.mean()), ("std_N", series.std()), ("max_N", series.max()),
                            ("min_N", series.min())):
            assert value == pytest.approx(stats[name], rel=1e-9), (band, name)
    assert p["stats"]["20Hz"]["std_N"] < 0.95 * p["stats"]["200Hz"]["std_N"]


def test_speed_and_overrides_reach_the_run(tmp_path, short_line):
    result = ancat.run(short_line.copy({"run.distance_m": 5.0}), speed_kmh=180, out=tmp_path / "r")
    assert result["summary"]["settings"]["speed_kmh"] == 180
    assert result["summary"]["settings"]["distance_m"] == 5.0


def test_shape_returns_dropper_lengths(tmp_path):
    result = ancat.shape(ancat.Config(EN50318, {"layout.span_count": 3}), out=tmp_path / "s")
    assert result["summary"]["converged"]
    assert len(result["droppers"]["unstrained_length_m"]) == 27  # 9 droppers in each of 3 spans
    assert np.all(result["droppers"]["unstrained_length_m"] > 0)


def test_damping_profile_direct_equals_the_command(tmp_path):
    config = ancat.Config(GARDERMOEN, {"damping.model": "spatial", "damping.measurements": MEASUREMENTS})
    direct = ancat.damping_profile(config)
    files = ancat.damping(config, out=tmp_path / "d")
    for name in ("alpha_contact", "beta_messenger", "alpha_stitch"):
        np.testing.assert_allclose(direct[name], files["profile"][name], rtol=1e-9)
    assert len(direct["eta"]) == 201 and "points" in files


def test_campaign_returns_the_summary(campaign_result):
    speeds = campaign_result["campaign"]["speeds"]
    assert set(speeds) == {"200", "250"}
    assert len(campaign_result["samples"]) == 8  # 2 speeds × (2 references + 2 samples)
    assert speeds["250"]["stochastic"]["samples_ok"] == 2


def test_identify_returns_the_fits(identify_result):
    assert len(identify_result["rayleigh"]["alpha_per_s"]) == 20
    assert np.all(identify_result["rayleigh"]["beta_s"] > 0)
    assert identify_result["summary"]["method"] == "era"


def test_python_m_ancat_is_the_command_line(tmp_path):
    import subprocess
    import sys
    done = subprocess.run([sys.executable, "-m", "ancat", "config", "--check", EN50318, "--set", "layout.span_count=0"],
                          capture_output=True, text=True, env=dict(os.environ))
    cli = executable("config", "--check", EN50318, "--set", "layout.span_count=0")
    assert done.returncode == cli.returncode == 2
    assert done.stderr == cli.stderr


def test_read_csv_keeps_the_columns_of_an_empty_table(tmp_path):
    path = tmp_path / "modes.csv"
    path.write_text("# comment\nwire,point,f_Hz\n")
    columns = ancat.read_csv(path)
    assert list(columns) == ["wire", "point", "f_Hz"] and len(columns["f_Hz"]) == 0
    path.write_text("wire,point,f_Hz\ncontact,SA,1.5\n")
    columns = ancat.read_csv(path)
    assert columns["f_Hz"][0] == 1.5 and columns["point"][0] == "SA"
