"""Shared mechanics: units, pneumatic supply, calibration files, atomic output."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from softjump import calibration, jsonio, pneumatics, units
from softjump.validation import InputError


def test_unit_round_trips():
    assert units.pa_to_kpa(units.kpa_to_pa(40.0)) == pytest.approx(40.0)
    assert units.m_to_mm(units.mm_to_m(130.0)) == pytest.approx(130.0)
    assert units.display("apex_height_m", 0.13) == ("apex_height", pytest.approx(130.0), "mm")
    assert units.display("launch_angle_rad", math.pi / 2)[1:] == (pytest.approx(90.0), "deg")
    # Compound suffixes win over their tails (3 L/min = 50 mL/s, not "m3_per" in ms).
    assert units.display("flow_m3_per_s", 5e-5) == ("flow", pytest.approx(50.0), "mL/s")
    assert units.display("rate_m3_per_rad", 3.3e-5) == ("rate", pytest.approx(33.0), "mL/rad")


def test_first_order_supply_reaches_95_percent_in_its_response_time():
    tau = pneumatics.time_constant_for_response(0.195)  # seed 001: ~195 ms response
    supply = pneumatics.PneumaticSupply(pneumatics.SupplyParams(time_constant_s=tau))
    dt, t = 1e-3, 0.0
    while supply.step(100e3, dt)[0] < 95e3:
        t += dt
        assert t < 1.0, "no 95 % within 1 s"
    assert t == pytest.approx(0.195, abs=2e-3)


def test_flow_limit_caps_the_pressure_rate():
    supply = pneumatics.PneumaticSupply(
        pneumatics.SupplyParams(time_constant_s=1e-3, max_rate_pa_per_s=1e5)
    )
    p = supply.step(50e3, 0.1)
    assert p[0] == pytest.approx(1e4)  # 1e5 Pa/s for 0.1 s


def test_play_operator_hysteresis_loop_width():
    supply = pneumatics.PneumaticSupply(pneumatics.SupplyParams(hysteresis_pa=3e3))
    up = supply.step(60e3, 1e-3)[0]
    down = supply.step(40e3, 1e-3)[0]
    assert up == pytest.approx(57e3) and down == pytest.approx(43e3)


def test_supply_rejects_negative_and_nan_commands():
    supply = pneumatics.PneumaticSupply(pneumatics.SupplyParams())
    for bad in (-1.0, float("nan")):
        with pytest.raises(InputError):
            supply.step(bad, 1e-3)


def _write(tmp_path, **values):
    return calibration.write(
        "jumper",
        "shell",
        source="seed",
        generator="test",
        solver_version="t1",
        inputs={"a": 1},
        values=values or {"x_pa": 1.0},
        path=tmp_path / "cal.json",
    )


def test_calibration_round_trip(tmp_path):
    written = _write(tmp_path, snap_pressure_pa=28e3)
    loaded = calibration.load("jumper", "shell", path=written.path, required=("snap_pressure_pa",))
    assert loaded.value("snap_pressure_pa") == 28e3


@pytest.mark.parametrize(
    "corrupt, message",
    [
        ("{not json", "not valid JSON"),
        ('{"format": "other"}', "not a softjump calibration"),
    ],
)
def test_corrupt_calibration_file_names_the_file(tmp_path, corrupt, message):
    path = tmp_path / "cal.json"
    path.write_text(corrupt)
    with pytest.raises(calibration.CalibrationError, match=message) as err:
        calibration.load("jumper", "shell", path=path)
    assert str(path) in str(err.value)


def test_hand_edited_calibration_is_caught(tmp_path):
    written = _write(tmp_path)
    raw = json.loads(written.path.read_text())
    raw["inputs"]["a"] = 2
    written.path.write_text(json.dumps(raw))
    with pytest.raises(calibration.CalibrationError, match="inputs_sha256"):
        calibration.load("jumper", "shell", path=written.path)


@pytest.mark.parametrize(
    "curves, message",
    [
        (5, "'curves' is int"),
        ({"path": 3}, "curve 'path' is not an object"),
        ({"path": {"p_pa": 1.0}}, "column 'p_pa' is not a non-empty list"),
        ({"path": {"p_pa": ["1"]}}, "column 'p_pa'"),
        ({"path": {"p_pa": []}}, "column 'p_pa'"),
        ({"path": {"p_pa": [float("nan")]}}, "finite numbers"),
        ({"path": {"p_pa": [1.0, 2.0], "v_m3": [1.0]}}, "ragged"),
    ],
)
def test_corrupt_calibration_curves_are_named(tmp_path, curves, message):
    written = _write(tmp_path)
    raw = json.loads(written.path.read_text())
    raw["curves"] = curves
    written.path.write_text(json.dumps(raw))
    with pytest.raises(calibration.CalibrationError, match=message) as err:
        calibration.load("jumper", "shell", path=written.path)
    assert str(written.path) in str(err.value)


def test_failed_write_keeps_the_old_file(tmp_path):
    written = _write(tmp_path)
    before = written.path.read_text()
    with pytest.raises(calibration.CalibrationError):
        _write(tmp_path, x_pa=float("nan"))
    assert written.path.read_text() == before
    assert [p.name for p in tmp_path.iterdir()] == ["cal.json"]


def test_atomic_path_leaves_nothing_on_error(tmp_path):
    target = tmp_path / "out.txt"
    with pytest.raises(RuntimeError), jsonio.atomic_path(target) as tmp:
        tmp.write_text("half")
        raise RuntimeError("boom")
    assert list(tmp_path.iterdir()) == []


def test_json_output_is_strict():
    assert json.loads(jsonio.dumps({"a": np.float64(1.5), "b": np.arange(2)})) == {
        "a": 1.5,
        "b": [0, 1],
    }


def test_atomic_output_gets_the_usual_file_mode(tmp_path):
    import os

    target = jsonio.write_text_atomic(tmp_path / "out.txt", "x")
    mask = os.umask(0)
    os.umask(mask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~mask


def test_cli_table_shows_display_units_also_for_nested_values():
    """`calibrate --check` nests `shipped` / `coarse` under a suffixed key: they take its unit
    (kPa, deg), while the relative difference stays a plain ratio."""
    from softjump.cli import output

    report = {
        "snap_pressure_pa": {"shipped": 28250.0, "relative_difference": 0.002},
        "theta_1_rad": {"coarse": math.pi / 2},
    }
    rows = output.table(report)
    assert any(r.split() == ["shipped", "28.25", "kPa"] for r in rows)
    assert any(r.split() == ["relative_difference", "0.002"] for r in rows)
    assert any(r.split() == ["coarse", "90", "deg"] for r in rows)
