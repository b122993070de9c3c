"""The jumper through `softjump fit` / `softjump validate` (issue 12): the shipped fit reproduces,
every calibration record passes within its tolerance, and the JSON lists every record."""

from __future__ import annotations

import json
import math

import pytest

from softjump import records, robots
from softjump.cli import main
from softjump.jumper import JumperParams, SnapModel, fitted


def test_the_shipped_fit_is_the_default_and_inside_its_bounds():
    problem = robots.fit_problem("jumper")
    values = fitted.values()
    for unknown in problem.unknowns:
        assert unknown.low < values[unknown.name] < unknown.high, unknown.name
    assert JumperParams().bar_damping_nms_per_rad == values["bar_damping_nms_per_rad"]
    snap = SnapModel.load()
    # U_a / U_s = 426.3 % under quasi-static inflation (seed 000 §3.2), within 1 %.
    budget = snap.energy("quasi_static", None, JumperParams())
    assert budget.ejection_energy_j / budget.snap_energy_j == pytest.approx(4.263, rel=0.01)
    # The seed FEM's bar angles (§3.2) and the syringe's V_1 (§3.1), within their tolerances.
    assert math.degrees(snap.theta_1_rad) == pytest.approx(78.0, abs=2.0)
    assert math.degrees(snap.theta_2_rad) == pytest.approx(105.0, abs=2.0)
    assert snap.snap_volume_change_m3 == pytest.approx(1.7e-6, rel=0.05)


@pytest.mark.slow
def test_validate_lists_every_jumper_record_and_the_calibration_ones_pass(capsys):
    assert main(["validate", "jumper", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["records"]
    ids = {r.id for r in records.robot_records("jumper")}
    assert {row["id"] for row in rows} == ids
    for row in rows:
        for key in ("id", "role", "seed_value", "model_value", "relative_error", "tolerance"):
            assert key in row
        if row["role"] == "calibration":
            assert row["pass"] is True, row["id"]
    by_id = {row["id"]: row for row in rows}
    assert by_id["jumper/unincised_cannot_jump"]["pass"] is True  # Movie S2, not fitted
    assert by_id["jumper/pillar_70_90_rests_on_top"]["pass"] is True


@pytest.mark.slow
def test_fit_jumper_check_reproduces_the_shipped_file(capsys):
    assert main(["fit", "jumper", "--check", "--quiet", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["ok"] is True
