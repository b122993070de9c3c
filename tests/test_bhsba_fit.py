"""The BH-SBA through `softjump fit` / `softjump validate` (issue 13): the records of seed 002,
the declared unknowns and their bounds, the shipped fit as the robots' default, a synthetic
recovery, and the shipped file's reproduction."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from softjump import pneumatics, records, robots
from softjump.bhsba import fit as bhsba_fit
from softjump.bhsba import fitted, swing
from softjump.bhsba.params import UNFITTED, BhsbaParams, file_spine_coupling, unfitted_params
from softjump.cli import main
from softjump.validation import InputError


def test_every_seed_002_record_is_computed_and_its_conditions_are_supported():
    problem = robots.fit_problem("bhsba")
    recs = records.robot_records("bhsba")
    assert len(recs) >= 20
    for record in recs:
        assert problem.supports(record), record.id
        problem.check_conditions(record)
    roles = {r.id: r.role for r in recs}
    # Movie S2's three swing times and Movie S4's three crawler speeds are fitted to.
    for name in ("bh_sba", "sba", "h_sba"):
        assert roles[f"bhsba/movie_s2_{name}_swing_time"] == "calibration"
        assert roles[f"bhsba/movie_s4_{name}_crawler_speed"] == "calibration"


def test_the_coupling_window_bounds_beta_and_the_defaults_are_the_assumptions():
    """The closed-form window of Fig. S7 (8 mm at 30 kPa) and Movie S2 (H-SBA at 80 kPa) is
    0.119-0.160 (models/bhsba/README.md "Spine coupling"); every unknown's default is the stated
    assumption it replaces, inside its bounds."""
    low, high = bhsba_fit.coupling_window()
    assert low == pytest.approx(0.119, abs=0.001) and high == pytest.approx(0.160, abs=0.001)
    problem = bhsba_fit.BhsbaFit()
    by_name = {u.name: u for u in problem.unknowns}
    assert set(by_name) == set(fitted.KEYS)
    beta = by_name["spine_coupling_fraction"]
    assert low <= beta.low < beta.high <= high
    assert beta.default == file_spine_coupling()
    for name, value in UNFITTED.items():
        assert by_name[name].default == value, name
    for unknown in problem.unknowns:
        assert unknown.why_bounds and unknown.why_unknown, unknown.name


def test_the_shipped_fit_is_the_default_and_unfitted_params_ignore_it():
    values = fitted.values()
    assert set(values) == set(fitted.KEYS)
    problem = robots.fit_problem("bhsba")
    for unknown in problem.unknowns:
        assert unknown.low <= values[unknown.name] <= unknown.high, unknown.name
    p = BhsbaParams()
    assert p.tube_length_m == values["tube_length_m"]
    assert p.loss_factor == values["loss_factor_ratio"]
    assert p.crawler_leg_length_m == values["crawler_leg_length_m"]
    assert p.effective_spine_coupling == values["spine_coupling_fraction"]
    q = unfitted_params()
    assert q.tube_length_m == UNFITTED["tube_length_m"]
    assert q.loss_factor == UNFITTED["loss_factor_ratio"]
    assert q.effective_spine_coupling == file_spine_coupling()
    # The fit's own params() at the fitted values are the robot's defaults (one source of
    # truth; it names beta explicitly, the default reads it from fit.json).
    assert bhsba_fit.params(values) == dataclasses.replace(
        p, spine_coupling=values["spine_coupling_fraction"]
    )


def test_bad_supply_and_pad_values_are_refused_naming_them():
    with pytest.raises(InputError, match="supply model"):
        BhsbaParams(supply_model="valve")
    with pytest.raises(InputError, match="foot_grip_friction"):
        BhsbaParams(foot_grip_friction=0.1, foot_slide_friction=0.2)
    with pytest.raises(InputError, match="tube_length_m"):
        BhsbaParams(tube_length_m=0.0)


def test_a_flow_limit_per_volume_caps_each_volume_by_its_own():
    """`isothermal_fill_step` with one limit per volume (the orifice's): each fills at p0 Q_i / V
    (the constant-volume closed form)."""
    volume = np.array([10e-6, 10e-6])
    limit = np.array([1e-5, 3e-5])
    p = pneumatics.isothermal_fill_step(np.zeros(2), np.full(2, 50e3), volume, volume, limit, 1e-3)
    np.testing.assert_allclose(p, pneumatics.ATMOSPHERIC_PRESSURE_PA * limit * 1e-3 / volume)


def test_the_orifice_supply_slows_the_fill_near_the_supply_pressure():
    """The orifice passes Q at a 30 kPa drop and less below it, so the 20 kPa BH-SBA swing, which
    waits for the fill to approach 20 kPa, is slower than under the flat limit Q."""
    base = unfitted_params(pretension_m=6e-3)
    limit = swing.swing(params=base, pressure_pa=20e3)
    orifice = swing.swing(
        params=dataclasses.replace(base, supply_model="orifice"), pressure_pa=20e3
    )
    assert limit.swing_time_s is not None and orifice.swing_time_s is not None
    assert orifice.swing_time_s > 1.1 * limit.swing_time_s


@pytest.mark.slow
def test_a_fit_to_swings_the_model_made_recovers_tube_and_loss():
    """Synthetic records from the swing rig at a known tube length and loss factor (BH-SBA at 20
    and 30 kPa, SBA at 38 kPa, 2 % tolerance): the fit of those two recovers them within 3 sigma
    or 5 %."""
    from softjump.fit import engine

    problem = bhsba_fit.BhsbaFit()
    truth = {u.name: u.default for u in problem.unknowns}
    truth.update(tube_length_m=0.6, loss_factor_ratio=0.08)
    source = {"user": "generated by the BH-SBA swing rig at known parameters"}
    made = []
    for variant, pressure in (("bh-sba", 20e3), ("bh-sba", 30e3), ("sba", 38e3)):
        result = problem.swing(truth, variant, pressure)
        made.append(
            records.parse_record(
                {
                    "id": f"synthetic/{variant}_{pressure:g}",
                    "quantity": "swing_time_s",
                    "value": result.swing_time_s,
                    "tolerance": {"relative": 0.02, "by": "ours"},
                    "conditions": {"variant": variant, "pressure_pa": pressure},
                    "source": source,
                    "role": "calibration",
                },
                robot="bhsba",
            )
        )
    result = engine.fit(
        bhsba_fit.BhsbaFit(),
        made,
        names=["tube_length_m", "loss_factor_ratio"],
        progress=False,
        global_points=8,
        max_nfev=30,
        diff_step=0.02,  # swing times step with the 0.1 ms timestep: a wide difference
    )
    assert result.cost < 0.5, (result.cost, result.values)
    for name in ("tube_length_m", "loss_factor_ratio"):
        sigma = result.uncertainties[name]
        assert sigma is not None and sigma < 0.5 * truth[name], (name, sigma)  # determined
        error = abs(result.values[name] - truth[name])
        assert error <= max(3.0 * (result.uncertainties[name] or 0.0), 0.05 * truth[name]), name


@pytest.mark.slow
def test_validate_lists_every_bhsba_record(capsys):
    assert main(["validate", "bhsba", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["records"]
    ids = {r.id for r in records.robot_records("bhsba")}
    assert {row["id"] for row in rows} == ids
    for row in rows:
        assert row["model_value"] is not None and math.isfinite(row["model_value"]), row["id"]


@pytest.mark.slow
def test_fit_bhsba_check_reproduces_the_shipped_file(capsys):
    """The whole fit again (354 simulations: 183 s at low load, ~5 min on the shared cores)."""
    assert main(["fit", "bhsba", "--check", "--quiet", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["ok"] is True
