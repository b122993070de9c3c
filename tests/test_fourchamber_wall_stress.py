"""Seed 001 Fig. 5's wall stresses from the shipped 3D FEM file (unit_stress_fem3d.json): the
file's stresses are ordered as physics demands, its states are unit_fem3d.json's, and the
four-chamber fit problem answers the five records from it, or names why not."""

from __future__ import annotations

import dataclasses

import pytest

from softjump import records
from softjump.calibration import files
from softjump.fourchamber import fit as fc_fit
from softjump.fourchamber import unit_fem3d, unit_stress_fem3d, wall_stress
from softjump.records import RecordError


def _values() -> dict[str, float]:
    return files.load(
        "fourchamber", "unit_stress_fem3d", required=unit_stress_fem3d.REQUIRED
    ).values


def _stress_records():
    return [r for r in records.robot_records("fourchamber") if r.quantity == wall_stress.QUANTITY]


@pytest.mark.parametrize("case", ["single", "dual"])
@pytest.mark.parametrize("reading", ["", "cavity_", "quadrant_"])
def test_active_walls_carry_more_than_passive_and_max_is_above_mean(case, reading):
    """Each reading: the pressurised chambers' walls above the vented ones' (the seed's
    "order-of-magnitude difference": at least 3x here), every stress positive, max >= mean."""
    v = _values()
    active = v[f"von_mises_{reading}mean_active_{case}_100kpa_pa"]
    passive = v[f"von_mises_{reading}mean_passive_{case}_100kpa_pa"]
    assert 0.0 < passive < active / 3.0
    if reading != "quadrant_":
        for role in ("active", "passive"):
            mean = v[f"von_mises_{reading}mean_{role}_{case}_100kpa_pa"]
            assert v[f"von_mises_{reading}max_{role}_{case}_100kpa_pa"] >= mean


def test_passive_neighbours_beside_the_chamber_carry_more_than_the_opposite_one():
    """One chamber: chambers 2 and 4 (mirror images about the diagonal through 1) share their
    stress within 5 %, and chamber 3, across the cruciform, carries the least."""
    v = _values()
    two, three, four = (v[f"von_mises_mean_chamber_{c}_single_100kpa_pa"] for c in (2, 3, 4))
    assert two == pytest.approx(four, rel=0.05)
    assert three < min(two, four)
    assert v["von_mises_mean_passive_single_100kpa_pa"] == pytest.approx(
        (two + three + four) / 3.0, rel=0.02
    )  # equal face areas: the mean of the three


def test_the_stress_states_are_unit_fem3d_s_free_states():
    """Same model, mesh and pressure steps: the bends equal unit_fem3d.json's (1e-6)."""
    v = _values()
    bends = files.load("fourchamber", "unit_fem3d").values
    for case in ("single", "dual"):
        key = f"bend_angle_{case}_100kpa_rad"
        assert v[key] == pytest.approx(bends[key], rel=1e-6), key
    cal = files.load("fourchamber", "unit_stress_fem3d")
    assert cal.inputs["section"] == dataclasses.asdict(unit_fem3d.SECTION)
    assert cal.inputs["elements_per_mm"] == unit_fem3d.SHIPPED_REFINEMENT


def test_the_fit_problem_answers_the_five_records_from_the_file():
    recs = _stress_records()
    assert len(recs) == 5
    problem = fc_fit.FourChamberFit()
    for r in recs:
        assert problem.supports(r)
        problem.check_conditions(r)
    v = _values()
    values = {u.name: u.default for u in problem.unknowns}
    model = problem.predict(values, recs)
    for r in recs:
        case = {"1": "single", "1+2": "dual"}[r.conditions["chambers"]]
        assert model[r.id] == v[f"von_mises_{r.conditions['statistic']}_{case}_100kpa_pa"]
    # no fitted value enters: another wall thickness gives the same FEM prediction
    other = problem.predict(values | {"wall_thickness_m": 1.2e-3}, recs)
    assert other == model


@pytest.mark.parametrize(
    "change, field",
    [
        ({"pressure_pa": 50.0e3}, "pressure_pa"),
        ({"chambers": "1+4"}, "chambers"),
        ({"statistic": "median_active"}, "statistic"),
    ],
)
def test_a_record_the_file_does_not_hold_gets_a_reason(change, field):
    r = _stress_records()[0]
    other = dataclasses.replace(r, conditions={**r.conditions, **change})
    with pytest.raises(RecordError, match=field):
        fc_fit.FourChamberFit().check_conditions(other)


def test_a_file_for_another_section_gets_a_reason(monkeypatch):
    thick = dataclasses.replace(unit_fem3d.SECTION, wall_thickness_m=1.5e-3)
    monkeypatch.setattr(unit_fem3d, "SECTION", thick)
    with pytest.raises(RecordError, match="another section"):
        wall_stress.check(_stress_records()[0])
