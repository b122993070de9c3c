"""The four-chamber actuator's moment balance and vector superposition (seed 001 §3)."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from softjump.fourchamber import analytic
from softjump.fourchamber import unit_analytic as pa
from softjump.fourchamber.params import ActuatorParams
from softjump.validation import InputError

KPA = 1.0e3
P = ActuatorParams()


def test_fem_points_within_five_percent():
    """Seed 001 §2.2 FEM: 50 deg (one chamber) and 66 deg (two chambers) at 100 kPa."""
    single = analytic.bend_from_pressures([100 * KPA, 0, 0, 0])
    dual = analytic.bend_from_pressures([100 * KPA, 100 * KPA, 0, 0])
    assert_allclose(math.degrees(single.angle_rad), 50.0, rtol=0.05)
    assert_allclose(math.degrees(dual.angle_rad), 66.0, rtol=0.05)
    assert_allclose(math.degrees(single.direction_rad), 45.0, atol=1e-9)
    assert_allclose(math.degrees(dual.direction_rad), 90.0, atol=1e-9)


def test_yeoh_stress_small_strain_limit():
    """Plane-strain incompressible Yeoh: ds/dlambda at lambda = 1 is 8 C10 (E' = 4 mu, mu = 2 C10)."""
    eps = 1e-6
    slope = (pa.yeoh_nominal_stress_pa(1 + eps, P.c10_pa, P.c20_pa)) / eps
    assert_allclose(slope, 8.0 * P.c10_pa, rtol=1e-4)


def test_balance_holds_and_small_angle_is_linear():
    """p S = k M_res at the solved angle; at small p theta_u = p S / (k * linear stiffness)."""
    section = P.section()
    for mode in ("single", "dual"):
        theta = pa.unit_angle_rad(section, mode, 100 * KPA)
        lhs = 100 * KPA * pa.driving_moment_per_pa(section, mode)
        rhs = section.influence_k * pa.resisting_moment_nm(section, mode, theta)
        assert_allclose(lhs, rhs, rtol=1e-9)
        tiny = 1e-6
        k_lin = pa.resisting_moment_nm(section, mode, tiny) / tiny
        p_small = 1.0
        expected = p_small * pa.driving_moment_per_pa(section, mode) / (section.influence_k * k_lin)
        assert_allclose(pa.unit_angle_rad(section, mode, p_small), expected, rtol=1e-3)


def test_dual_driving_moment_closed_form():
    """Two square chambers of side a at offset t_c/2 + a/2 from the neutral axis: S = 2 a^2 y."""
    a = P.chamber_width_m
    y = 0.5 * P.constraint_thickness_m + 0.5 * a
    assert_allclose(pa.driving_moment_per_pa(P.section(), "dual"), 2 * a * a * y, rtol=1e-9)


def test_zero_pressure_is_straight():
    bend = analytic.bend_from_pressures([0, 0, 0, 0])
    assert bend.angle_rad == 0.0
    assert_allclose(analytic.pressures_for_bend(0.3, 0.0), np.zeros(4))


def test_worked_example_decomposition():
    """Seed 001 §3.3: (100, 60, 0, 20) kPa = 1+2 at 60, 4+1 at 20, 1 at 20."""
    terms = analytic.decompose([100 * KPA, 60 * KPA, 0, 20 * KPA])
    got = {(tuple(sorted(t.chambers)), round(t.pressure_pa)) for t in terms}
    assert got == {((1, 2), 60000), ((1, 4), 20000), ((1,), 20000)}
    # Its bend is the vector sum of the three terms' bends.
    c = analytic.analytic_curves(P)
    vec = (
        c.angle_rad("dual", 60 * KPA) * np.array([0, 1])
        + c.angle_rad("dual", 20 * KPA) * np.array([1, 0])
        + c.angle_rad("single", 20 * KPA) * np.array([1, 1]) / math.sqrt(2)
    )
    bend = analytic.bend_from_pressures([100 * KPA, 60 * KPA, 0, 20 * KPA])
    assert_allclose(bend.vector(), vec, rtol=1e-12)


def test_opposite_chambers_cancel_and_symmetry():
    assert analytic.bend_from_pressures([50 * KPA, 0, 50 * KPA, 0]).angle_rad == pytest.approx(0)
    base = analytic.bend_from_pressures([90 * KPA, 30 * KPA, 0, 10 * KPA])
    for shift in range(1, 4):
        p = np.roll([90 * KPA, 30 * KPA, 0, 10 * KPA], shift)
        bend = analytic.bend_from_pressures(p)
        assert_allclose(bend.angle_rad, base.angle_rad, rtol=1e-12)
        expected = math.remainder(base.direction_rad + shift * math.pi / 2, 2 * math.pi)
        assert_allclose(math.remainder(bend.direction_rad - expected, 2 * math.pi), 0, atol=1e-9)


@pytest.mark.parametrize("direction_deg", np.arange(-180, 180, 7.5))
def test_inverse_then_forward_gives_the_bend(direction_deg):
    phi = math.radians(direction_deg)
    theta = 0.8 * analytic.reachable_angle_rad(phi)
    pressures = analytic.pressures_for_bend(phi, theta)
    assert pressures.max() <= P.max_pressure_pa
    assert np.count_nonzero(pressures) <= 2
    bend = analytic.bend_from_pressures(pressures)
    assert_allclose(bend.angle_rad, theta, rtol=1e-9)
    assert_allclose(math.remainder(bend.direction_rad - phi, 2 * math.pi), 0, atol=1e-9)


@pytest.mark.parametrize(
    "pressures_kpa",
    [(100, 60, 0, 0), (0, 40, 90, 0), (20, 0, 0, 100), (75, 0, 0, 0), (0, 0, 55, 55)],
)
def test_forward_then_inverse_gives_the_pressures(pressures_kpa):
    """Pressures with at most two adjacent chambers inflated come back exactly."""
    p = np.array(pressures_kpa, dtype=float) * KPA
    bend = analytic.bend_from_pressures(p)
    assert_allclose(analytic.pressures_for_bend(bend.direction_rad, bend.angle_rad), p, atol=1e-6)


def test_reachable_range_edges():
    """Along a dual direction the reach is the two-chamber angle at max pressure, etc."""
    c = analytic.analytic_curves(P)
    assert_allclose(analytic.reachable_angle_rad(math.pi / 2), c.max_angle_rad("dual"), rtol=1e-9)
    assert_allclose(analytic.reachable_angle_rad(math.pi / 4), c.max_angle_rad("single"), rtol=1e-9)


def test_bad_input_names_the_value():
    with pytest.raises(InputError, match="-5"):
        analytic.bend_from_pressures([-5.0, 0, 0, 0])
    with pytest.raises(InputError, match="nan"):
        analytic.bend_from_pressures([0, float("nan"), 0, 0])
    with pytest.raises(InputError, match="4 chamber"):
        analytic.bend_from_pressures([1.0, 2.0])
    with pytest.raises(InputError, match=r"reaches 0 to [\d.]+ rad \([\d.]+ deg\)"):
        analytic.pressures_for_bend(math.pi / 2, math.radians(80))
    with pytest.raises(InputError):
        analytic.pressures_for_bend(0.0, -0.1)


def test_fig6_cases_bend_between_45_and_90_deg():
    """Seed 001 §2.2, Fig. 6: P1 = 100, P4 = 0, (P2, P3) = (60, 40) ... (90, 10) kPa bend
    continuously between phi = 45 and 90 deg; more P2 turns the bend toward 90 deg."""
    phis = []
    for p2 in (60, 70, 80, 90):
        bend = analytic.bend_from_pressures(np.array([100, p2, 100 - p2, 0]) * KPA)
        phis.append(math.degrees(bend.direction_rad))
    assert all(45.0 < phi < 90.0 for phi in phis)
    assert np.all(np.diff(phis) > 0)


def test_mirror_symmetric_pressures_bend_symmetrically():
    """(p, p, p, 0) is symmetric about chamber 2's direction (135 deg): so is its bend."""
    bend = analytic.bend_from_pressures([80 * KPA, 80 * KPA, 80 * KPA, 0])
    assert_allclose(math.degrees(bend.direction_rad), 135.0, atol=1e-9)
