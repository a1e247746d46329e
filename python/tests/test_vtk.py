"""ParaView output: a .pvd collection of .vtu snapshots consistent with series.h5."""
import os
import xml.etree.ElementTree as ET

import numpy as np

import ancat


def arrays(path):
    root = ET.parse(path).getroot()
    piece = root.find("UnstructuredGrid/Piece")
    out = {"points": int(piece.get("NumberOfPoints")), "cells": int(piece.get("NumberOfCells"))}
    for array in root.iter("DataArray"):
        name = array.get("Name") or "positions"
        values = np.array(array.text.split(), dtype=float)
        components = int(array.get("NumberOfComponents", "1"))
        out[name] = values.reshape(-1, components) if components > 1 else values
    return out


def test_snapshots_match_the_series(tmp_path, short_line):
    scale = 25.0
    result = ancat.run(short_line.copy({"run.distance_m": 10.0, "run.vtk_every_s": 0.04, "run.vtk_scale": scale}),
                       out=tmp_path / "v")
    folder = os.path.join(result["out"], "vtk")
    collection = ET.parse(os.path.join(folder, "run.pvd")).getroot()
    datasets = collection.findall("Collection/DataSet")
    times = [float(d.get("timestep")) for d in datasets if d.get("part") == "0"]
    assert len(times) >= 3 and np.allclose(np.diff(times), 0.04, atol=2e-3)  # on the step grid
    series_t = result["series"]["time_s"]
    static = None
    for n, t in enumerate(times):
        grid = arrays(os.path.join(folder, f"catenary_{n:05d}.vtu"))
        assert grid["positions"].shape == (grid["points"], 3)
        assert set(np.unique(grid["wire"])) == {0, 1, 3}  # contact, messenger, droppers (no stitch here)
        assert np.array_equal(grid["uplift_m"], grid["displacement_m"][:, 2])
        # Points are the static positions plus the scaled displacement.
        here = grid["positions"] - scale * grid["displacement_m"]
        static = here if static is None else static
        np.testing.assert_allclose(here, static, atol=1e-7)
        # The steady-arm uplift in series.h5 at this time equals the snapshot's at that node.
        step = int(np.argmin(np.abs(series_t - t)))
        for k, x in enumerate(result["summary"]["layout"]["supports_x_m"]):
            at = np.where(np.abs(static[:, 0] - x) < 1e-3)[0]  # static x: design x + axial strain
            registration = at[np.argmin(static[at, 2])]  # the contact wire is the lowest wire
            assert abs(grid["uplift_m"][registration] - result["series"]["support_uplift_m"][k][step]) < 1e-8
        heads = arrays(os.path.join(folder, f"pantographs_{n:05d}.vtu"))
        assert heads["points"] == 1
        force = result["pantographs"][0]["contact_force_N"][step]
        assert abs(heads["contact_force_N"][0] - force) < 1e-6 * max(1.0, abs(force))
