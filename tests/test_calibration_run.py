"""`softjump calibrate`: files are replaced only by complete results; --check names stale files."""

from __future__ import annotations

import hashlib

import pytest

from softjump import paths
from softjump.calibration import CalibrationError, run, sba_actuator


def _digest(robot, name):
    path = paths.calibration_file(robot, name)
    return hashlib.sha256(path.read_bytes()).hexdigest() if path.exists() else None


def test_failed_calibration_leaves_the_shipped_file_untouched(monkeypatch):
    # The SBA section of sba_analytic (0.5 mm chamber roofs of Ecoflex-50) balloons in the FEM
    # before 20 kPa, so no complete map exists: calibrate must fail, naming why, and keep the file.
    monkeypatch.setattr(sba_actuator, "SHIPPED_REFINEMENT", sba_actuator.CHECK_REFINEMENT)
    before = _digest("bhsba", "sba")
    with pytest.raises(CalibrationError, match="balloon"):
        run.calibrate(("bhsba",), progress=False)
    assert _digest("bhsba", "sba") == before


def test_sba_section_balloons_below_20_kpa_on_the_coarse_mesh():
    # Plane-strain membrane estimate for a clamped roof strip (thickness t, span w): inflation
    # runs away at p ~ mu t / (w / 2) = 38 kPa * 0.5 / 1 ~ 19 kPa; the FEM map must end there.
    with pytest.raises(CalibrationError) as info:
        sba_actuator.compute(sba_actuator.CHECK_REFINEMENT)
    ends_pa = float(str(info.value).split("ends at ")[1].split(" Pa")[0])
    assert 3.0e3 < ends_pa < 20.0e3


def test_check_reports_a_non_fem_shipped_file_as_stale():
    cal_source = paths.calibration_file("bhsba", "sba").read_text()
    if '"source": "fem"' in cal_source:
        pytest.skip("SBA file already from the FEM")
    with pytest.raises(CalibrationError, match="bhsba/sba"):
        run.check(("bhsba",), progress=False)
