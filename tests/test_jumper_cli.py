"""`softjump jump` and `softjump design` at the user's edge: JSON in SI, errors exit 2."""

from __future__ import annotations

import json
import math

import pytest

from softjump.cli import main
from softjump.jumper import SnapModel


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_jump_json_is_si(capsys):
    out = _json(capsys, ["jump", "--pressure", "40", "--json"])
    assert out["pressure_pa"] == pytest.approx(40e3)
    assert out["jumped"] is True
    assert 0.0 < out["launch_angle_rad"] < math.pi / 2
    # Eq. 4 on the shipped shell: U_s from the FEM file, U_a = 0.12 p_i V_1 (preset pressure).
    snap, energy = SnapModel.load(), out["energy"]
    assert energy["snap_energy_j"] == pytest.approx(snap.snap_energy_j)
    assert energy["ejection_energy_j"] == pytest.approx(0.12 * 40e3 * snap.snap_volume_change_m3)
    assert energy["total_energy_j"] == pytest.approx(
        energy["snap_energy_j"] + energy["ejection_energy_j"]
    )
    # The trajectory of C (every 1 ms) reaches the reported apex and landing point.
    trajectory = out["trajectory"]
    z = [c[2] for c in trajectory["centroid_m"]]
    assert max(z) == pytest.approx(out["apex_height_m"], abs=2e-3)
    assert len(trajectory["time_s"]) == len(z) == len(trajectory["in_contact"])


def test_quasi_static_reports_the_syringe_time(capsys):
    out = _json(capsys, ["jump", "--quasi-static", "--json"])
    assert out["mode"] == "quasi_static"
    # Eq. 3: (V_1 + p_c/p_0 V_system) / 0.1 mL/s, V_system from the seed's own 28 -> 22 kPa
    # drop over the 0.7 mL jump: 0.7 mL * p_0 / 6 kPa; closed form on the shipped calibration.
    snap = SnapModel.load()
    v_system_ml = 0.7 * 101.325 / 6.0
    v1_ml, pc_kpa = snap.snap_volume_change_m3 * 1e6, snap.snap_pressure_pa / 1e3
    expected_s = (v1_ml + pc_kpa / 101.325 * v_system_ml) / 0.1
    assert out["inflation_time_s"] == pytest.approx(expected_s, rel=1e-3)
    # Against the seed's numbers (1.7 mL at 28 kPa): the FEM's V_1 is 20 % short, the time 6 %.
    seed_s = (1.7 + 28 / 101.325 * v_system_ml) / 0.1
    assert out["inflation_time_s"] == pytest.approx(seed_s, rel=0.10)


def test_below_snap_pressure_quotes_both_pressures(capsys):
    pc_kpa = SnapModel.load().snap_pressure_pa / 1e3
    assert main(["jump", "--pressure", "20"]) == 2
    err = capsys.readouterr().err
    assert f"20 kPa is below the snapping pressure p_c = {pc_kpa:.8g} kPa" in err


@pytest.mark.parametrize(
    "argv, message",
    [
        (["jump", "--pressure", "-5"], "got -5.0"),
        (["jump", "--pressure", "nan"], "finite"),
        (["jump", "--pressure", "1e6"], "got 1000000.0"),
        (["design", "pillar", "--distance", "80", "--height", "900"], "--height"),
        (["design", "pillar", "--distance", "80", "--height", "450"], "out of reach"),
        (["design", "pillar", "--distance", "0", "--height", "130"], "height 130 mm"),
        (["jump", "--pressure", "28.24"], "p_c = 28.24"),  # p_c 28.2469 kPa, not "28.2"
        (["fourchamber", "gait", "--pressure", "150"], "[0, 100] (in kPa), got 150"),
        (["fourchamber", "gait", "--steer-fraction", "0.5"], "needs --steer"),
        (["bhsba", "payload", "--stretch", "25"], "[0, 20] (in mm), got 25"),
        (["bhsba", "design", "--rest-angle", "50", "--crawler"], "--crawler"),
        (["bhsba", "design", "--snap-pressure", "5"], "fails its MuJoCo check"),
        (
            [
                "fem",
                "cap",
                "--radius",
                "10",
                "--thickness",
                "1",
                "--half-angle",
                "0.001",
                "--young",
                "100",
                "--poisson",
                "0.3",
            ],
            "--half-angle",
        ),
    ],
)
def test_bad_input_exits_2_naming_the_value(capsys, argv, message):
    assert main(argv) == 2
    assert message in capsys.readouterr().err
