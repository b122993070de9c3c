"""The four-chamber robots through `softjump fit` / `softjump validate` (issue 13): seed 001's
records load, the shipped fit is the default and reproduces, a fit to records the crawler made
at a known arch pressure recovers it, and every calibration record passes within tolerance."""

from __future__ import annotations

import json
import math

import pytest

from softjump import records, robots
from softjump.cli import main
from softjump.fit import engine
from softjump.fourchamber import crawler_gait, fitted
from softjump.fourchamber import crawler_model as crawler
from softjump.fourchamber import fit as fc_fit
from softjump.fourchamber.crawler_params import DEFAULT_CRAWLER, crawler_params
from softjump.fourchamber.params import DEFAULT as ACTUATOR


def _records():
    return records.robot_records("fourchamber")


def test_seed_001_records_load_and_the_withheld_payload_is_not_one():
    recs = _records()
    ids = {r.id for r in recs}
    assert len(ids) == len(recs)
    assert {r.id for r in recs if r.role == "calibration"} == {
        "fourchamber/single_chamber_bend_100kpa",
        "fourchamber/dual_chamber_bend_100kpa",
        "fourchamber/crawler_step",
        "fourchamber/crawler_turns_left",
        "fourchamber/crawler_turns_right",
    }
    by_id = {r.id: r for r in recs}
    assert by_id["fourchamber/crawler_step"].value == pytest.approx(1.2e-3)  # seed 001 §5.2
    assert by_id["fourchamber/dual_chamber_bend_100kpa"].value == pytest.approx(math.radians(66))
    assert not [r for r in recs if "payload" in r.quantity]  # [withheld]: a prediction only


def test_the_shipped_fit_is_the_default_and_inside_its_bounds():
    problem = robots.fit_problem("fourchamber")
    values = fitted.values()
    for unknown in problem.unknowns:
        assert unknown.low <= values[unknown.name] <= unknown.high, unknown.name
    low, high = next(u for u in problem.unknowns if u.name == "arch_pressure_pa").low, 1e5
    assert low < values["arch_pressure_pa"] < high  # fitted, not on a bound
    assert DEFAULT_CRAWLER.arch_pressure_pa == values["arch_pressure_pa"]
    assert ACTUATOR.wall_thickness_m == values["wall_thickness_m"]
    unfitted = crawler_params(fitted=False)
    assert unfitted.arch_pressure_pa == ACTUATOR.max_pressure_pa  # the old assumption
    assert unfitted.vented_cup_residual_fraction == 0.0
    assert unfitted.vented_cup_friction == unfitted.friction  # dragged flat, the old assumption
    assert DEFAULT_CRAWLER.vented_cup_friction == values["vented_cup_friction_ratio"]


def test_each_calibration_record_is_met_within_its_tolerance_at_the_fit():
    """The two FEM bends (seed 001 §2.2, 5 %), the crawler's 1.2 mm step (§5.2, 10 %) and its
    turns both ways (Fig. 19d, > 1 deg per steering cycle)."""
    problem = fc_fit.FourChamberFit()
    used = engine.used_records(problem, _records())
    values = {u.name: u.default for u in problem.unknowns} | fitted.values()
    model = problem.predict(values, used)
    for record in used:
        assert abs(model[record.id] - record.value) <= record.tolerance_abs(), record.id


def test_the_fitted_arch_is_what_shortens_the_step():
    """At the unfitted 100 kPa the crawler steps > 20 times the seed's 1.2 mm; the fitted
    pressure's arch is a fraction of the full one, and the vented cup lets go completely."""
    full = crawler_gait.run_gait(3, arch_pressure_pa=ACTUATOR.max_pressure_pa)
    assert full.mean_step_length_m > 20 * 1.2e-3
    fitted_gait = crawler_gait.run_gait(3)
    assert fitted_gait.predicted_bend_rad < 0.3 * full.predicted_bend_rad
    assert fitted_gait.arch_pressure_pa == DEFAULT_CRAWLER.arch_pressure_pa


def test_a_cup_slides_with_the_friction_of_the_vacuum_it_feels():
    """The drive blends each cup's friction from the released cup's (no vacuum) to the held
    cup's (full vacuum), linear in the felt vacuum, and writes it into the model's pads."""
    from softjump.fourchamber import crawler_drive

    params = crawler_params(vented_cup_friction=0.05, friction=1.0)
    m = crawler.compile_scene(params)
    drive = crawler_drive.CrawlerDrive(m, params)
    vac = params.max_vacuum_pa
    assert drive.cup_friction([0.0, vac]) == pytest.approx([0.05, 1.0])
    assert drive.cup_friction([0.5 * vac, 2 * vac]) == pytest.approx([0.525, 1.0])
    assert m.geom_friction[m.geom("floor").id, 0] == pytest.approx(0.05)  # the pair's max: cup's
    with pytest.raises(Exception, match="vented_cup_friction"):
        crawler_params(vented_cup_friction=-0.1)


def test_a_partly_released_cup_keeps_part_of_the_vacuum():
    gait = crawler_gait.Gait(params=crawler_params(vented_cup_residual_fraction=0.25))
    front_anchored = gait.action(0.3)  # step 2: front held, rear vented
    assert front_anchored[4:] == pytest.approx([gait.vacuum_pa, 0.25 * gait.vacuum_pa])
    with pytest.raises(Exception, match="vented_cup_residual_fraction"):
        crawler_params(vented_cup_residual_fraction=1.5)


@pytest.mark.slow
def test_a_fit_to_steps_the_crawler_made_recovers_its_arch_pressure():
    """Synthetic record: the crawler's own mean step at 40 kPa (cycles 2-4; the other unknowns
    at the defaults the fit holds them at), 10 % tolerance: the fit of the arch pressure alone
    lands within its reported uncertainty (plus the step's
    stick-slip noise, ~0.5 kPa) of 40 kPa."""
    truth = 40.0e3
    held = crawler_params(fitted=False)  # the unknowns the fit holds, at their defaults
    step = crawler_gait.run_gait(
        fc_fit.GAIT_CYCLES, arch_pressure_pa=truth, params=held
    ).mean_step_length_m
    made = records.parse_record(
        {
            "id": "synthetic/step_40kpa",
            "quantity": "step_length_m",
            "value": step,
            "tolerance": {"relative": 0.1, "by": "ours"},
            "conditions": {"gait": "forward"},
            "source": {"user": "generated by the crawler at 40 kPa"},
            "role": "calibration",
        },
        robot="fourchamber",
    )
    problem = fc_fit.FourChamberFit()
    result = engine.fit(
        problem, [made], names=["arch_pressure_pa"], progress=False, global_points=3, max_nfev=12
    )
    assert result.fitted == ("arch_pressure_pa",)
    assert result.cost < 0.05
    error = abs(result.values["arch_pressure_pa"] - truth)
    assert error <= result.uncertainties["arch_pressure_pa"] + 0.5e3


@pytest.mark.slow
def test_fit_fourchamber_check_reproduces_the_shipped_file(capsys):
    assert main(["fit", "fourchamber", "--check", "--quiet", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["ok"] is True


@pytest.mark.slow
def test_validate_lists_every_fourchamber_record(capsys):
    assert main(["validate", "fourchamber", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    rows = out["records"]
    assert {row["id"] for row in rows} == {r.id for r in _records()}
    by_id = {row["id"]: row for row in rows}
    for row in rows:
        if row["role"] == "calibration":
            assert row["pass"] is True, row["id"]
    for obj in ("bulb", "disk", "glass", "ball"):  # seed §5.1: all four held
        assert by_id[f"fourchamber/grasp_{obj}"]["pass"] is True
    # The fitted released cup (it skims the floor) lets the 1.2 mm gait steer both ways.
    assert by_id["fourchamber/crawler_turns_left"]["pass"] is True
    # Fig. 5's stresses come from the 3D FEM file (unit_stress_fem3d.json): computed, with errors
    stress = [row for row in rows if row["quantity"] == "von_mises_stress_pa"]
    assert len(stress) == 5
    for row in stress:
        assert row["reason"] is None and row["model_value"] > 0.0, row["id"]
        assert row["relative_error"] is not None
