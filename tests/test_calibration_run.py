"""`softjump calibrate`: files are replaced only by complete results; --check names stale files."""

from __future__ import annotations

import hashlib
import shutil

import numpy as np
import pytest

from softjump import paths
from softjump.bhsba import actuator_fem
from softjump.calibration import CalibrationError, run


def _digest(robot, name):
    path = paths.calibration_file(robot, name)
    return hashlib.sha256(path.read_bytes()).hexdigest() if path.exists() else None


def test_failed_calibration_leaves_the_shipped_file_untouched(monkeypatch, tmp_path):
    # A section whose map ends before 20 kPa (here: every spine-held sweep fails at 15 kPa, as
    # a section with thinner roofs would balloon) must fail `calibrate`, naming why, and keep
    # the shipped file. The files live in a copy, so a regression cannot overwrite the package's.
    shipped = paths.calibration_file

    def copy_of(robot, name):
        path = tmp_path / robot / f"{name}.json"
        if not path.exists() and shipped(robot, name).exists():
            path.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(shipped(robot, name), path)
        return path

    monkeypatch.setattr(paths, "calibration_file", copy_of)
    monkeypatch.setattr(actuator_fem, "SHIPPED_REFINEMENT", actuator_fem.CHECK_REFINEMENT)
    monkeypatch.setattr(
        actuator_fem,
        "free_bending",
        lambda refinement: (np.array([0.0, 30e3]), np.array([0.0, 1.0]), "max pressure"),
    )
    monkeypatch.setattr(
        actuator_fem,
        "spine_states",
        lambda refinement, angles, pressures: {
            float(a): actuator_fem.Sweep(
                [(0.0, 0.0, 1e-6), (10e3, -1e-3, 1.1e-6)], "no convergence at 15000 Pa", 15e3
            )
            for a in angles
        },
    )
    before = _digest("bhsba", actuator_fem.NAME)
    with pytest.raises(CalibrationError, match="balloon"):
        run.calibrate(((actuator_fem, "bhsba", "sba_fem"),), progress=False)
    assert _digest("bhsba", actuator_fem.NAME) == before


def test_map_end_is_below_the_first_failed_sweep():
    """The map ends at the last grid pressure below 0.9 x the first failing sweep pressure."""
    pressures = np.arange(0.0, 160e3 + 1, 10e3)
    table = {0.0: actuator_fem.Sweep([]), -1.0: actuator_fem.Sweep([], "no convergence", 69780.3)}
    end, why = actuator_fem.map_end_pa(table, pressures)
    assert end == 60e3 and "balloon limit near 6.978e+04 Pa at -57 deg" in why
    assert actuator_fem.map_end_pa({0.0: actuator_fem.Sweep([])}, pressures)[0] == 160e3


@pytest.mark.slow
def test_check_passes_for_the_shipped_sba_file():
    """`softjump calibrate --check` for bhsba: the FEM file (sba_fem.json) is current (inputs hash) and
    its required values agree with the coarse-mesh recompute within CHECK_RTOL (~45 s)."""
    report = run.check(((actuator_fem, "bhsba", "sba_fem"),), progress=False)
    entry = report[f"bhsba/{actuator_fem.NAME}"]
    assert report["stale"] is False and entry["source"] == "fem"
    for key in actuator_fem.REQUIRED:
        assert entry[key]["relative_difference"] < run.CHECK_RTOL
