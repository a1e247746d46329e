"""Shared results folders for the Python tests (short runs on the built-in examples)."""
import os
import subprocess

import pytest

import ancat

SOURCE = os.environ.get("ANCAT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXE = os.environ.get("ANCAT")
EN50318 = os.path.join(SOURCE, "examples", "en50318-2002.toml")
GARDERMOEN = os.path.join(SOURCE, "examples", "gardermoen-s25.toml")
MEASUREMENTS = os.path.join(SOURCE, "examples", "damping-measurements-example.csv")
SHORT = {"layout.span_count": 3, "mesh.element_length_m": 1.0, "mesh.contact_element_length_m": 1.0,
         "run.formulation": "linearised", "run.planar": True, "run.time_step_s": 1e-3, "run.distance_m": 30.0}


def executable(*args):
    """Runs the ancat program (the CLI's own messages, for comparison)."""
    assert EXE, "ANCAT (the ancat executable) must be set"
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)


@pytest.fixture(scope="session")
def short_line():
    return ancat.load_config(EN50318, SHORT)


@pytest.fixture(scope="session")
def run_result(tmp_path_factory, short_line):
    return ancat.run(short_line, out=tmp_path_factory.mktemp("run"))


@pytest.fixture(scope="session")
def identify_result(tmp_path_factory):
    return ancat.identify(os.path.join(SOURCE, "examples", "identification", "identify.toml"),
                          out=tmp_path_factory.mktemp("identify"))


@pytest.fixture(scope="session")
def campaign_result(tmp_path_factory, short_line):
    config = short_line.copy({"run.distance_m": 4.0, "damping.measurements": MEASUREMENTS})
    return ancat.campaign(config, samples=2, seed=3, speeds=[200, 250], threads=2,
                          out=tmp_path_factory.mktemp("mc"))
