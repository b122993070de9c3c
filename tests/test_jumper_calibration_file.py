"""The shipped jumper shell calibration is current with its generator, and its U_s reading holds."""

from __future__ import annotations

import pytest

from softjump import calibration, jsonio
from softjump.calibration import jumper_seed, jumper_shell
from softjump.jumper import SnapModel


def test_shipped_shell_file_is_current():
    shipped = calibration.load("jumper", "shell", required=jumper_seed.REQUIRED)
    if shipped.source == "seed":
        expected = calibration.files.inputs_hash(
            jsonio.to_jsonable(jumper_seed._INPUTS), jumper_seed.SOLVER_VERSION
        )
        assert shipped.values == pytest.approx(jumper_seed.values())
    else:  # the FEM file copied over (README, "Calibration")
        expected = calibration.files.inputs_hash(
            jsonio.to_jsonable(jumper_shell.inputs(jumper_shell.SHIPPED_REFINEMENT)),
            jumper_shell.SOLVER_VERSION,
        )
    assert shipped.inputs_sha256 == expected, "regenerate models/jumper/calibration/shell.json"


def test_seed_snap_energy_is_the_parabolic_area():
    """ASSUMPTION in jumper_seed: the path dips parabolically from p_c to the 22 kPa of seed 000
    §3.1 between 1.7 and 2.4 mL; the area under p_c is (2/3) (28 - 22) kPa * 0.7 mL = 2.8 mJ."""
    snap = SnapModel.load()
    if snap.source != "seed":
        pytest.skip("shipped calibration is not the seed reading")
    assert snap.snap_energy_j == pytest.approx(2.0 / 3.0 * 6e3 * 0.7e-6, rel=1e-9)
    assert snap.snap_pressure_pa == 28e3 and snap.snap_volume_change_m3 == 1.7e-6


def test_the_fem_file_loads_through_the_same_loader():
    """The jumper's loader does not care which source: the FEM result loads as a SnapModel."""
    path = calibration.files.paths.calibration_file("jumper", jumper_shell.NAME)
    if not path.exists():
        pytest.skip("no FEM jumper calibration written")
    fem = SnapModel.load(path=path)
    assert fem.source == "fem"
    assert fem.theta_2_rad > fem.theta_1_rad and fem.snap_energy_j > 0.0
