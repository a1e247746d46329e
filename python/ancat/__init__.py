"""ancat: pantograph-catenary dynamic interaction with spatially distributed damping.

Every function calls the library directly (ancat._ancat): results are dicts and NumPy arrays built
in memory, files are written only into `out=` when it is given, nothing is printed; runs report
progress through a callback and stop on Ctrl-C with KeyboardInterrupt. `cli(...)` runs the command
line itself, printing as the program does. Errors are Python exceptions with the command
line's messages: ConfigError (a ValueError: bad input, naming file, line and key), IoError (an
OSError) and NumericalError (a RuntimeError: where and why a computation failed).

    import ancat
    line = ancat.load_config("examples/gardermoen-s25.toml", {"run.distance_m": 40})
    result = ancat.run(line)                      # summary dict + time series as arrays
    force = result["pantographs"][0]["contact_force_20Hz_N"]
    profile = ancat.damping_profile(line.set("damping.model", "spatial"))

`quiet=` is still accepted and has no effect.
"""

import contextlib
import csv
import io
import json
import os
import tempfile

import numpy as np

from ._ancat import ConfigError, IoError, NumericalError, version  # noqa: F401
from . import _ancat

__all__ = ["Config", "ConfigError", "IoError", "NumericalError", "version", "load_config", "shape",
           "elasticity", "run", "damping", "damping_profile", "campaign", "identify", "cli", "progress_bar"]

def _toml(value):
    """A Python value in TOML syntax, for --set key=value."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float, np.integer, np.floating)):
        return repr(float(value)) if isinstance(value, (float, np.floating)) else str(int(value))
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {_toml(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"cannot write {type(value).__name__} as a TOML value")


def cli(*args):
    """Runs `ancat <args>` in this process, printing as the program does; returns its exit code
    (errors raise)."""
    return _ancat.cli([os.fspath(a) if isinstance(a, os.PathLike) else str(a) for a in args])


class Config:
    """A configuration file with key overrides (dotted keys, as `--set`)."""

    def __init__(self, path, overrides=None):
        self.path = os.fspath(path)
        self.overrides = dict(overrides or {})

    def set(self, key, value):
        """Overrides `key` (e.g. "run.speed_kmh") and returns self."""
        self.overrides[key] = value
        return self

    def copy(self, overrides=None):
        """A copy with further overrides."""
        merged = dict(self.overrides)
        merged.update(overrides or {})
        return Config(self.path, merged)

    def set_arguments(self):
        """The overrides as command-line arguments."""
        out = []
        for key, value in self.overrides.items():
            out += ["--set", f"{key}={_toml(value)}"]
        return out

    def set_strings(self):
        """The overrides as "key=value" strings."""
        return [f"{k}={_toml(v)}" for k, v in self.overrides.items()]

    def __repr__(self):
        return f"Config({self.path!r}, {self.overrides!r})"


def load_config(path, overrides=None):
    """Reads and validates a catenary configuration (raises ConfigError naming file, line and key)."""
    config = Config(path, overrides)
    _ancat.check(config.path, config.set_strings())
    return config


def _as_config(config):
    return config if isinstance(config, Config) else Config(config)


def read_csv(path, text=()):
    """A CSV file (a path, or an open text stream) as a dict of columns (NumPy float arrays where
    every value is a number; the columns named in `text` always as strings, so that a point named
    "07" stays "07")."""
    with (contextlib.nullcontext(path) if hasattr(path, "read") else open(path, newline="")) as f:
        reader = csv.DictReader(line for line in f if not line.startswith("#"))
        rows = list(reader)
        names = reader.fieldnames or []
    columns = {}
    for name in names:  # a header without rows gives empty columns
        values = [r[name] for r in rows]
        if name in text:
            columns[name] = np.array(values, dtype=str)
            continue
        try:
            columns[name] = np.array([float(v) if v != "" else np.nan for v in values])
        except ValueError:
            columns[name] = np.array(values)
    return columns


def _json(path):
    with open(path) as f:
        return json.load(f)


def _out(out):
    """The results folder as a string ("" for none), created when given."""
    if out is None:
        return ""
    os.makedirs(out, exist_ok=True)
    return os.fspath(out)


def _tables(found):
    return {name: read_csv(io.StringIO(text)) for name, text in found.items()}


def shape(config, out=None, quiet=True):
    """Shape finding, in memory: {"summary": shape.json's dict, "droppers", "geometry": columns,
    "out"}; the files only into `out` when given."""
    del quiet
    config = _as_config(config)
    found = _ancat.shape(config.path, config.set_strings(), _out(out))
    return {"out": _out(out) or None, "summary": found["summary"], **_tables(found["tables"])}


def elasticity(config, span=None, force_N=None, step_m=None, out=None, quiet=True, progress=None):
    """Static elasticity of a span, in memory: {"summary", "curve" (x_m, uplift_m,
    elasticity_mm_per_N), "out"}; the files only into `out` when given. `progress(fraction)` after
    each load position (`progress=True`: progress_bar())."""
    del quiet
    config = _as_config(config)
    if progress is True:
        progress = progress_bar("elasticity")
    found = _ancat.elasticity(config.path, config.set_strings(), -1 if span is None else int(span),
                              200.0 if force_N is None else float(force_N), 0.5 if step_m is None else float(step_m),
                              _out(out), progress)
    return {"out": _out(out) or None, "summary": found["summary"], "curve": _tables(found["tables"])["elasticity"]}


def read_series(path):
    """series.h5 of a run as nested dicts of NumPy arrays."""
    import h5py
    with h5py.File(path, "r") as f:
        series = {"time_s": f["time_s"][:], "support_uplift_m": f["support_uplift_m"][:],
                  "uplift_points_x_m": f["uplift_points_x_m"][:], "point_uplift_m": f["point_uplift_m"][:],
                  "slack_droppers": f["slack_droppers"][:],
                  "events": {k: f["events"][k][:] for k in f["events"].keys()}, "pantographs": []}
        k = 0
        while f"pantograph_{k}" in f:
            group = f[f"pantograph_{k}"]
            series["pantographs"].append({name: group[name][:] for name in group.keys()})
            k += 1
    return series


def progress_bar(label="ancat"):
    """A progress callback: a tqdm bar when tqdm is installed, else one line on stderr that is
    redrawn on a terminal (and written every 10 % otherwise)."""
    try:
        from tqdm.auto import tqdm
        bar = tqdm(total=100, desc=label, unit="%")

        def update(fraction):
            bar.update(round(100 * fraction) - bar.n)
            if fraction >= 1.0:
                bar.close()
        return update
    except ImportError:
        import sys
        terminal = sys.stderr.isatty()
        last = [-1]

        def update(fraction):
            percent = int(100 * fraction)
            if terminal:
                sys.stderr.write(f"\r{label}: {percent:3d} %" + ("\n" if fraction >= 1.0 else ""))
            elif percent // 10 > last[0] // 10:
                sys.stderr.write(f"{label}: {percent} %\n")
            last[0] = percent
            sys.stderr.flush()
        return update


def _merge_pantographs(summary, series):
    pantographs = []
    for entry, data in zip(summary["pantographs"], series["pantographs"]):
        merged = dict(entry)
        merged.update(data)
        for name, values in data.items():  # uniform_contact_force_20Hz_N → contact_force_20Hz_N
            if name.startswith("uniform_contact_force_") and name.endswith("Hz_N"):
                merged["contact_force_" + name[len("uniform_contact_force_"):]] = values
        pantographs.append(merged)
    return pantographs


def run(config, speed_kmh=None, out=None, progress=None, quiet=True):
    """A dynamic run, in memory: {"summary": summary.json's dict, "series": series.h5's arrays,
    "pantographs": per pantograph the two merged, "out": out or None}.

    result["pantographs"][k] merges the summary and the series of pantograph k (x_m,
    contact_force_N, uniform_time_s, uniform_contact_force_N, contact_force_20Hz_N, ...). With
    `out`, summary.json and series.h5 are written there as by `ancat run`. `progress(fraction)` is
    called every 1 % of the distance (`progress=True`: progress_bar()); Ctrl-C raises
    KeyboardInterrupt. `quiet` is kept for compatibility: nothing is printed.
    """
    del quiet
    config = _as_config(config)
    if out is not None:
        os.makedirs(out, exist_ok=True)
    if progress is True:
        progress = progress_bar("run")
    result = _ancat.run(config.path, config.set_strings(), float(speed_kmh or 0.0),
                        os.fspath(out) if out is not None else "", progress)
    summary, series = result["summary"], result["series"]
    return {"out": os.fspath(out) if out is not None else None, "summary": summary, "series": series,
            "pantographs": _merge_pantographs(summary, series)}


def damping_profile(config, points=201):
    """alpha(eta), beta(eta) of the three wires as NumPy arrays (directly, no files)."""
    config = _as_config(config)
    return _ancat.damping_profile(config.path, config.set_strings(), points)


def damping(config, out=None, quiet=True):
    """`ancat damping`, in memory: {"profile", "elements", "ratio", "points" (if measured): columns,
    "out"}; the files only into `out` when given."""
    del quiet
    config = _as_config(config)
    return {"out": _out(out) or None, **_tables(_ancat.damping_tables(config.path, config.set_strings(), _out(out)))}


def campaign(config, samples, seed=1, speeds=None, threads=1, out=None, resume=False, progress=None,
             quiet=True):
    """`ancat mc` through the library: {"campaign": campaign.json's dict, "samples": the runs of
    samples.jsonl, "out": dir}. The campaign's store (samples.jsonl, campaign.json) is in `out`
    (default: a temporary folder, removed afterwards); `progress(fraction)` after each run."""
    del quiet
    config = _as_config(config)
    if progress is True:
        progress = progress_bar("campaign")
    with contextlib.ExitStack() as stack:
        folder = os.fspath(out) if out is not None else stack.enter_context(tempfile.TemporaryDirectory(prefix="ancat-"))
        result = _ancat.campaign(config.path, config.set_strings(), int(samples), int(seed),
                                 [float(s) for s in (speeds or [])], int(threads), folder, bool(resume), progress)
        with open(os.path.join(folder, "samples.jsonl")) as f:
            lines = [json.loads(line) for line in f if line.strip()]
    lines = [line for line in lines if "kind" in line]  # the first line records the campaign
    return {"out": os.fspath(out) if out is not None else None, "campaign": result["campaign"], "samples": lines}


def identify(config, out=None, quiet=True):
    """`ancat identify` through the library, in memory: {"summary": summary.json's dict, and
    "modes", "rayleigh", "stabilisation", "damping", "zeta_curve": columns (NumPy arrays), "out"};
    the files are written only into `out` when it is given."""
    del quiet
    config = _as_config(config)
    if out is not None:
        os.makedirs(out, exist_ok=True)
    found = _ancat.identify(config.path, config.set_strings(), os.fspath(out) if out is not None else "")
    result = {"out": os.fspath(out) if out is not None else None, "summary": found["summary"]}
    for name, text in found["tables"].items():
        result[name] = read_csv(io.StringIO(text))
    return result
