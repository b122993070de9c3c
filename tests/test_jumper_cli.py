"""`softjump jump` and `softjump design` at the user's edge: JSON in SI, errors exit 2."""

from __future__ import annotations

import json
import math

import pytest

from softjump.cli import main


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_jump_json_is_si(capsys):
    out = _json(capsys, ["jump", "--pressure", "40", "--json"])
    assert out["pressure_pa"] == pytest.approx(40e3)
    assert out["jumped"] is True
    assert 0.0 < out["launch_angle_rad"] < math.pi / 2
    assert out["energy"]["total_energy_j"] == pytest.approx(
        out["energy"]["snap_energy_j"] + out["energy"]["ejection_energy_j"]
    )
    # The trajectory of C (every 1 ms) reaches the reported apex and landing point.
    trajectory = out["trajectory"]
    z = [c[2] for c in trajectory["centroid_m"]]
    assert max(z) == pytest.approx(out["apex_height_m"], abs=2e-3)
    assert len(trajectory["time_s"]) == len(z) == len(trajectory["in_contact"])


def test_quasi_static_reports_the_syringe_time(capsys):
    out = _json(capsys, ["jump", "--quasi-static", "--json"])
    assert out["mode"] == "quasi_static"
    # Eq. 3: (V_1 + p_c/p_0 V_system) / 0.1 mL/s with the seed calibration, and V_system from
    # the seed's own 28 -> 22 kPa drop over the 0.7 mL jump: 0.7 mL * p_0 / 6 kPa.
    v_system_ml = 0.7 * 101.325 / 6.0
    assert out["inflation_time_s"] == pytest.approx((1.7 + 28 / 101.325 * v_system_ml) / 0.1, rel=1e-3)


@pytest.mark.parametrize(
    "argv, message",
    [
        (["jump", "--pressure", "-5"], "got -5.0"),
        (["jump", "--pressure", "nan"], "finite"),
        (["jump", "--pressure", "1e6"], "got 1000000.0"),
        (["jump", "--pressure", "20"], "20 kPa is below the snapping pressure p_c = 28 kPa"),
        (["design", "pillar", "--distance", "80", "--height", "900"], "--height"),
        (["design", "pillar", "--distance", "80", "--height", "450"], "out of reach"),
    ],
)
def test_bad_input_exits_2_naming_the_value(capsys, argv, message):
    assert main(argv) == 2
    assert message in capsys.readouterr().err
