"""The shipped jumper shell calibrations: the FEM one the robot loads, the seed one kept beside it."""

from __future__ import annotations

import pytest

from softjump import calibration, jsonio
from softjump.jumper import SnapModel, shell_seed


def test_shipped_seed_file_is_current():
    shipped = calibration.load("jumper", shell_seed.NAME, required=shell_seed.REQUIRED)
    assert shipped.source == "seed"
    expected = calibration.files.inputs_hash(
        jsonio.to_jsonable(shell_seed._INPUTS), shell_seed.SOLVER_VERSION
    )
    assert shipped.values == pytest.approx(shell_seed.values())
    assert shipped.inputs_sha256 == expected, "run python -m softjump.jumper.shell_seed"


def test_seed_snap_energy_is_the_parabolic_area():
    """ASSUMPTION in shell_seed: the path dips parabolically from p_c to the 22 kPa of seed 000
    §3.1 between 1.7 and 2.4 mL; the area under p_c is (2/3) (28 - 22) kPa * 0.7 mL = 2.8 mJ."""
    snap = SnapModel.load(name=shell_seed.NAME)
    assert snap.source == "seed"
    assert snap.snap_energy_j == pytest.approx(2.0 / 3.0 * 6e3 * 0.7e-6, rel=1e-9)
    assert snap.snap_pressure_pa == 28e3 and snap.snap_volume_change_m3 == 1.7e-6


def test_the_robot_loads_the_fem_calibration_with_the_fit_by_default():
    """Same loader, either source; the default is the FEM file with the shipped fit's U_s, V_1,
    theta_1 and theta_2 (issue 12); `fitted=False` gives the FEM file alone."""
    from softjump.jumper import fitted

    fem, seed = SnapModel.load(fitted=False), SnapModel.load(name=shell_seed.NAME)
    assert fem.source == "fem"
    assert fem.theta_2_rad > fem.theta_1_rad and fem.snap_energy_j > 0.0
    shipped = SnapModel.load()
    assert shipped.source == "fem+fit"
    for key in fitted.SHELL_KEYS:
        assert getattr(shipped, key) == fitted.values()[key]
    assert shipped.snap_pressure_pa == fem.snap_pressure_pa  # the FEM's, not fitted
    # The FEM's pressure maximum lies above its syringe snap, fitted to the seed's 28 kPa
    # (softjump/fem/README.md): within 5 % of the seed's p_c.
    assert fem.snap_pressure_pa == pytest.approx(seed.snap_pressure_pa, rel=0.05)


def test_a_snap_energy_beyond_p_c_v_2_is_refused(tmp_path, reseal_calibration):
    """U_s = p_c (V_2 - V_1) + E_1 - E_2 <= p_c V_2 (E_1 <= p_c V_1 on the rising path, E_2 >=
    0); both shipped files keep it (16.2 <= 58.7 mJ, 2.8 <= 67.2 mJ), a 1 J edit does not."""
    import json

    from softjump import paths

    for name in ("shell", shell_seed.NAME):
        snap = SnapModel.load(name=name)
        assert snap.snap_energy_j <= snap.snap_pressure_pa * snap.post_snap_volume_change_m3
    raw = json.loads(paths.calibration_file("jumper", "shell").read_text())
    raw["values"]["snap_energy_j"] = 1.0
    bad = reseal_calibration(raw, tmp_path / "shell.json")
    with pytest.raises(calibration.CalibrationError, match="exceeds p_c V_2"):
        SnapModel.load(path=bad)
