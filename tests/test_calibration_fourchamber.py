"""The four-chamber unit's FEM calibration (issue 3, calibration 2; seed 001 §2.2, §3, §4.2)."""

import dataclasses
import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from softjump import calibration
from softjump.calibration import files, run
from softjump.fourchamber import unit_analytic, unit_fem

S = unit_fem.SECTION
P100 = np.array([0.0, 1.0e3, 50.0e3, 100.0e3])  # Pa


@pytest.fixture(scope="module")
def coarse():
    """The `--check` mesh (1 element per mm): the whole calibration, ~1 s."""
    return unit_fem.compute(unit_fem.CHECK_REFINEMENT)


def test_dual_chamber_bend_holds_its_sizing_target_on_the_check_mesh(coarse):
    """A fit check, not a validation: the gap cross's span is sized so the shipped mesh bends
    the seed FEM's 66 deg (§2.2, 100 kPa, chambers 1+2, n = 7); the coarse `--check` mesh lands
    within 2 % of it (discretisation)."""
    theta = coarse.values["bend_angle_dual_100kpa_rad"]
    assert_allclose(math.degrees(theta), 66.0, rtol=0.02)


def test_curve_rises_and_is_nearly_linear(coarse):
    """Seed §2.2: the angle grows monotonically with pressure. Ours is close to linear
    (slightly softening): theta(50 kPa) / theta(100 kPa) within 0.45-0.55."""
    dual = coarse.curves["dual_chamber"]
    angle = np.array(dual["unit_angle_rad"])
    assert np.all(np.diff(angle) > 0) and np.all(np.diff(dual["blocked_moment_nm"]) > 0)
    ratio = np.interp(50e3, dual["pressure_pa"], angle) / angle[-1]
    assert 0.45 < ratio < 0.55


def test_implied_k_is_physically_bounded(coarse):
    """k = p S / M_res(theta_FEM): the balance's walls, strained as plane sections over the
    pitch l, against the FEM unit. If the walls alone resisted and their stretch gathered over
    their own length l - g (the gaps carry none), k would be l / (l - g) = 1.3; if it spread
    over the pitch, 1. The FEM adds end-wall bulging and the gap cross (compliance) and the
    passive side (stiffness): k lands between 1/2 and 1.3. The seed fitted 0.6 on its own
    (lost) section and balance; ours is 0.93."""
    k = coarse.values["influence_k"]
    assert 0.5 < k < S.unit_length_m / (S.unit_length_m - S.gap_m)
    # The fit reproduces the FEM's bend within 5 % at 100 kPa (the curve shapes agree).
    balance = coarse.values["bend_angle_dual_balance_100kpa_rad"]
    assert_allclose(balance, coarse.values["bend_angle_dual_100kpa_rad"], rtol=0.05)


def test_single_chamber_against_the_seed(coarse):
    """Seed §2.2 FEM: 50 deg at 100 kPa, chamber 1 (phi = 45 deg). Load superposition of the
    FEM dual curve gives 46 deg (within 10 %); the seed's own route (balance with the FEM k)
    57 deg (within +15 %). The seed FEM's 50 lies between them."""
    superposed = math.degrees(coarse.values["bend_angle_single_100kpa_rad"])
    balance = math.degrees(coarse.values["bend_angle_single_balance_100kpa_rad"])
    assert_allclose(superposed, 50.0, rtol=0.10)
    assert superposed < 50.0 < balance < 1.15 * 50.0


def test_wall_stress_against_the_seed(coarse):
    """Seed §2.2 (dual, 100 kPa): active chambers' walls average ~169 kPa, passive ~34 kPa, "an
    order of magnitude" apart. Ours (not fitted): 150 kPa (within 20 %) and 5 kPa; the gaps
    decouple the passive side at least as well as the seed's."""
    active = coarse.values["active_wall_stress_100kpa_pa"]
    passive = coarse.values["passive_wall_stress_100kpa_pa"]
    assert_allclose(active, 169e3, rtol=0.20)
    assert passive < 34e3 and active > 10 * passive


def test_mesh_convergence_of_the_unit_angle():
    """1, 2, 3 elements per mm: the 100 kPa angle changes by less each refinement and the
    shipped mesh (2) is within 1 % of the finer one."""
    theta = [unit_fem.dual_curve(r, P100[[0, 3]])[0][-1] for r in (1, 2, 3)]
    d12, d23 = abs(theta[0] - theta[1]), abs(theta[1] - theta[2])
    assert d23 < d12
    assert_allclose(theta[1], theta[2], rtol=0.01)


def test_one_unit_bends_as_a_unit_in_the_chain():
    """Seed §3 assumption 4 (every unit bends alike) and our boundary faces: three units in a
    row turn by 3x one unit's angle within 3 % at 100 kPa (measured: +1.6 %)."""
    from softjump.fem import beams
    from softjump.fem.solver import Solver

    one = unit_fem.dual_curve(1, P100[[0, 3]])[0][-1]
    chain = unit_fem.chain_beam(1, 3)
    solver = Solver(chain.model, S.unit_length_m, 0.2 * S.c10_pa)
    states = solver.pressure_states(P100[[0, 3]])
    assert_allclose(abs(beams.tip_rotation_rad(chain, states[-1].u)) / 3, one, rtol=0.03)


def test_small_pressure_stiffness_against_euler_bernoulli_of_the_gap_cross():
    """At small pressure the unit is linear: its rotational stiffness K = M_blocked / theta
    (held straight vs free, as the robot's hinge uses it) is the gap cross in series with the
    unit body, so K is below the Euler-Bernoulli stiffness of the cross alone over one gap,
    (3 mu I_web + 4 mu I_arm) / g (web: plane stress; transverse arm: plane strain), and
    above half of it (the cross dominates the compliance)."""
    angles, moments = unit_fem.dual_curve(2, P100[[0, 1]])
    k_fem = moments[-1] / angles[-1]
    mu = 2.0 * S.c10_pa
    t, span = S.constraint_thickness_m, S.gap_cruciform_span_m
    k_eb = (3 * mu * t * span**3 / 12 + 4 * mu * span * t**3 / 12) / S.gap_m
    assert 0.5 * k_eb < k_fem < k_eb


def test_shipped_file_is_this_fem_and_passes_check():
    """`softjump calibrate --check`: unit_fem.json is this FEM, current, coarse mesh within 5 %."""
    shipped = calibration.load("fourchamber", unit_fem.NAME, required=unit_fem.REQUIRED)
    assert shipped.source == "fem" and shipped.generator == unit_fem.GENERATOR
    for name in ("single_chamber", "dual_chamber"):
        assert set(shipped.curves[name]) >= set(unit_analytic.CURVE_COLUMNS)
    report = run.check(((unit_fem, "fourchamber", "unit_fem"),), progress=False)
    assert report["stale"] is False
    for key in unit_fem.REQUIRED:
        assert report["fourchamber/unit_fem"][key]["relative_difference"] < run.CHECK_RTOL


def test_bad_section_is_named():
    bad = dataclasses.replace(S, gap_cruciform_span_m=20e-3)
    with pytest.raises(files.CalibrationError, match="0.02"):
        unit_fem.layout(bad)


@pytest.mark.parametrize(
    "edit, message",
    [({"n_units": 6.0}, "n_units = 6.0"), ({"max_pressure_pa": 50e3}, "below the finger's")],
)
def test_a_unit_file_for_another_finger_is_refused(edit, message):
    """The curves are one unit's: a file computed for another unit count, or one that stops
    below the finger's 100 kPa, is refused by name (its values are not in the inputs hash)."""
    from softjump.fourchamber import finger

    shipped = files.load("fourchamber", "unit")
    other = dataclasses.replace(shipped, values={**shipped.values, **edit})
    with pytest.raises(calibration.CalibrationError, match=message):
        finger.FingerMechanics.load(calibration=other)
