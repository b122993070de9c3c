"""The BH-SBA energy model against the seed's statements (seed 002 S-2 ... S-11) and closed forms."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from softjump import calibration, validation
from softjump.bhsba import actuator_analytic, analytic, experiment, grip
from softjump.bhsba import fit as bhsba_fit
from softjump.bhsba.params import BhsbaParams, SbaActuator, gripper_params, unfitted_params

DEG = math.pi / 180.0


def _p(dx_mm: float, **kw) -> BhsbaParams:
    return BhsbaParams(pretension_m=dx_mm * 1e-3, **kw)


@pytest.mark.parametrize("theta_deg", [15.0, 30.0, 45.0])
def test_blocking_force_is_linear_in_pretension(theta_deg):
    """Seed S-4 text: at a fixed angle f_b is linear in Delta x_I, slope k L_1 sin(t/2)/(L cos t)."""
    theta = theta_deg * DEG
    dx = np.array([4.0, 5.5, 7.0, 8.5])
    force = np.array([float(analytic.blocking_force_n(_p(x), theta)) for x in dx])
    slope = np.diff(force) / np.diff(dx * 1e-3)
    p = _p(6.0)
    closed = p.spring_stiffness_n_per_m * p.anchor_distance_m * math.sin(theta / 2) / (
        p.length_m * math.cos(theta)
    )
    np.testing.assert_allclose(slope, closed, rtol=1e-9)


@pytest.mark.parametrize("dx_mm", [3.1, 5.0, 6.0, 7.0, 8.0])
def test_blocking_force_peaks_strictly_between_zero_and_stop(dx_mm):
    """Seed S-4 text, Fig. S4C: the maximum static force is at neither 0 nor theta_s."""
    p = _p(dx_mm)
    theta = np.linspace(0.0, p.stop_angle_rad, 3001)
    force = analytic.blocking_force_n(p, theta)
    i = int(np.argmax(force))
    assert 0.1 * p.stop_angle_rad < theta[i] < 0.9 * p.stop_angle_rad
    assert force[i] > force[0] + 1e-3 and force[i] > force[-1] + 1e-3


def test_indentation_force_s8_max_at_rest_zero_at_planar():
    """S-8 with L = 70 mm, L_1 = 23.33 mm, theta_s = 60 deg, Delta x_I = 5 mm (Fig. S5B)."""
    p = _p(5.0)
    assert p.length_m == 70e-3 and p.anchor_distance_m == 23.33e-3
    planar = 0.5 * p.length_m * math.sin(p.stop_angle_rad)  # ~30 mm, Fig. S5A's snap point
    assert planar == pytest.approx(30.3e-3, abs=0.1e-3)
    delta = np.linspace(0.0, planar, 501)
    force = analytic.indentation_force_n(p, delta)
    assert np.argmax(force) == 0
    assert np.all(np.diff(force) < 0.0)
    assert force[-1] == pytest.approx(0.0, abs=1e-9)
    dx2 = p.pretension_m - p.anchor_distance_m * (1 - math.cos(p.stop_angle_rad / 2))
    closed = (
        p.spring_stiffness_n_per_m * dx2 * p.anchor_distance_m * math.sin(p.stop_angle_rad / 2)
    ) / (p.length_m * math.cos(p.stop_angle_rad))
    assert force[0] == pytest.approx(closed, rel=1e-12)


@pytest.mark.parametrize("dx_mm", [2.0, 5.0, 6.0, 8.4])
def test_equilibrium_angle_is_a_minimum_of_u_total(dx_mm):
    """S-3: dU/dtheta = 0 at theta_eq, a minimum; S-4 equals U(0) - U(theta_rest) directly."""
    p = _p(dx_mm)
    t = analytic.equilibrium_angle_rad(p)
    assert abs(float(analytic.joint_torque_nm(p, t))) < 1e-10
    h = 1e-4
    assert analytic.total_energy_j(p, t) < analytic.total_energy_j(p, t - h)
    assert analytic.total_energy_j(p, t) < analytic.total_energy_j(p, t + h)
    rest = analytic.rest_angle_rad(p)
    direct = float(analytic.total_energy_j(p, 0.0) - analytic.total_energy_j(p, rest))
    assert analytic.energy_barrier_j(p) == pytest.approx(direct, rel=1e-9)
    assert analytic.energy_barrier_j(p) > 0.0


# With the shipped analytic EI (seed E = 35 kPa): 60.3 / 63.6 / 65.2 deg. (The FEM file's EI,
# 2.4x larger, would give 45.3 / 48.2 / 49.6 deg: README "FEM map".)
def test_fig_s7_pretensions_rest_on_the_stop():
    """Fig. S7 / Movie S3 pick 7.2, 8 and 8.4 mm with the 60 deg lock: theta_eq >= theta_s there."""
    for dx in (7.2, 8.0, 8.4):
        assert analytic.rest_angle_rad(_p(dx)) == pytest.approx(60.0 * DEG)
    assert analytic.rest_angle_rad(_p(6.0)) < 60.0 * DEG


def test_critical_pretension_separates_mono_from_bistable():
    """Delta x_crit = 4 n EI / (k L_1 L): U''(0) changes sign there."""
    p = _p(6.0)
    crit = analytic.critical_pretension_m(p)
    h = 1e-3
    for factor, sign in ((0.9, 1.0), (1.1, -1.0)):
        q = dataclasses.replace(p, pretension_m=crit * factor)
        curvature = (
            analytic.total_energy_j(q, h) - 2 * analytic.total_energy_j(q, 0.0)
            + analytic.total_energy_j(q, -h)
        ) / h**2
        assert math.copysign(1.0, float(curvature)) == sign
    with pytest.raises(validation.InputError, match="no bistability"):
        analytic.require_bistable(dataclasses.replace(p, pretension_m=0.9 * crit))


def test_s11_is_s10_without_the_actuators():
    """S-11 equals S-10's spring term at the stop with extension Delta x_II + Delta x."""
    p = gripper_params()
    for stretch in (5e-3, 8e-3):
        q = dataclasses.replace(p, pretension_m=p.pretension_m + stretch)
        spring_only = -float(analytic.spring_torque_nm(q, p.stop_angle_rad)) / (
            0.5 * p.length_m * math.cos(p.stop_angle_rad)
        )
        assert float(analytic.gripper_blocking_force_n(p, stretch)) == pytest.approx(
            spring_only, rel=1e-12
        )
    with pytest.raises(validation.InputError, match="slack"):
        grip.payload(1e-3)


def test_calibration_closed_form_and_file():
    """EI = E b h^3/12; theta_free = A_c e L p / EI with the interleaved chambers (e = 3 mm);
    sba.json holds exactly these values, and the FEM file the same geometry."""
    inputs = actuator_analytic.INPUTS
    ei = 35e3 * 0.020 * 0.014**3 / 12
    assert actuator_analytic.bending_stiffness_n_m2() == pytest.approx(ei, rel=1e-12)
    torque = 6e-3 * 16e-3 * 3.0e-3 * 20e3
    assert float(actuator_analytic.free_angle_rad(20e3)) == pytest.approx(
        torque * inputs["length_m"] / ei, rel=1e-12
    )
    assert actuator_analytic.chambers_per_face() == 8
    # The chamber offset is the layout's, h/2 - roof - depth/2 = 7 - 1 - 3 mm: a thicker roof
    # moves the chambers toward the mid-plane and cuts the torque per pressure.
    assert actuator_analytic.channel_offset_m() == pytest.approx(3.0e-3, rel=1e-12)
    thick_roof = dict(inputs, roof_m=2.0e-3)
    assert actuator_analytic.torque_per_pressure_nm_per_pa(thick_roof) == pytest.approx(
        6e-3 * 16e-3 * 2.0e-3, rel=1e-12
    )
    assert actuator_analytic.channel_volume_m3() == pytest.approx(8 * 2e-3 * 6e-3 * 16e-3, rel=1e-12)
    cal = calibration.load("bhsba", "sba", required=actuator_analytic.REQUIRED)
    assert cal.source == "analytic"
    closed = actuator_analytic.values()
    for key, value in closed.items():
        assert cal.value(key) == pytest.approx(value, rel=1e-12), key
    fem = calibration.load("bhsba", "sba_fem", required=actuator_analytic.REQUIRED)
    for key in ("length_m", "section_width_m", "section_thickness_m", "mass_per_length_kg_per_m",
                "channel_volume_m3"):
        assert fem.value(key) == pytest.approx(closed[key], rel=1e-9), key
    assert set(actuator_analytic.CURVES) <= set(cal.curves)
    # The committed file is the generator's (`python -m softjump.bhsba.actuator_analytic`).
    assert cal.solver_version == actuator_analytic.SOLVER_VERSION
    assert cal.inputs == actuator_analytic.INPUTS
    for name, curve in actuator_analytic.curves().items():
        for key, column in curve.items():
            np.testing.assert_allclose(cal.curves[name][key], column, rtol=1e-12, err_msg=name)


def test_spine_map_is_the_virtual_work_of_s2_kinematics():
    """sba-analytic-v4: on the spine a face's chambers change volume by A_c (2 e tan(theta/2)
    - beta L eps) (S-2's kappa and eps), and its torque is p dV/dtheta (virtual work); straight it
    is the blocked torque A_c e p, and without the squeeze (beta = 0) the lever is e sec^2."""
    theta = np.linspace(-1.4, 1.4, 57)
    h = 1e-6
    rate = (
        actuator_analytic.spine_volume_change_m3(theta + h) - actuator_analytic.spine_volume_change_m3(theta - h)
    ) / (2 * h)
    torque = actuator_analytic.spine_torque_nm(50e3, theta)
    np.testing.assert_allclose(torque, 50e3 * rate, rtol=1e-6, atol=1e-12)
    assert float(actuator_analytic.spine_torque_nm(20e3, 0.0)) == pytest.approx(
        float(actuator_analytic.blocked_torque_nm(20e3)), rel=1e-12
    )
    plain = dict(actuator_analytic.INPUTS, spine_coupling=0.0)
    e = actuator_analytic.channel_offset_m(plain)
    np.testing.assert_allclose(actuator_analytic.spine_lever_m(theta, plain), e / np.cos(theta / 2) ** 2)
    # The loaded file: the driver's volume (the map's T / p integrated over the angles) and the
    # bilinear map are the closed form's to the 2.5 deg grid's interpolation error (2e-3).
    a = unfitted_params().actuator  # the file's own beta (the robots default to fit.json's)
    grid = np.asarray(a.map_angles_rad)
    np.testing.assert_allclose(
        a.volume_change_m3(grid), actuator_analytic.spine_volume_change_m3(grid), rtol=2e-3, atol=1e-10
    )
    for t in (-1.0, -0.3, 0.4, 1.0):
        assert float(a.pressure_torque_nm(80e3, t)) == pytest.approx(
            float(actuator_analytic.spine_torque_nm(80e3, t)), rel=2e-3
        )


def test_a_shorter_spine_regenerates_the_squeeze_of_its_own_length():
    """The swimmer's 45 mm actuator (Movie S8) borrows the 70 mm file, but S-2's squeeze lever
    beta L is its own length's: the map is regenerated from the file's inputs (closed form at
    L = 45 mm), straight it is the same blocked torque, and the 70 mm spine keeps the file."""
    short = unfitted_params().scaled(45e-3)  # the file's beta (fit.json's: the swimmer's default)
    inputs = dict(actuator_analytic.INPUTS, length_m=45e-3)
    for theta in (-1.0, -0.4, 0.5, 1.0):
        assert float(short.actuator.pressure_torque_nm(80e3, theta)) == pytest.approx(
            float(actuator_analytic.spine_torque_nm(80e3, theta, inputs)), rel=2e-3
        )
    assert float(short.actuator.pressure_torque_nm(50e3, 0.0)) == pytest.approx(
        float(actuator_analytic.blocked_torque_nm(50e3)), rel=1e-12
    )
    assert unfitted_params().actuator is SbaActuator.load("sba")


def test_spine_coupling_override_regenerates_the_analytic_map_only():
    """`BhsbaParams(spine_coupling=...)` (sensitivity studies, CLI --spine-coupling) rebuilds the
    analytic map from the file's inputs with that beta (beta = 0: the bend lever e sec^2 alone);
    a FEM map has no beta to change, and beta outside [0, 1] is refused, naming the value."""
    for beta in (0.0, 0.2):
        a = BhsbaParams(spine_coupling=beta).actuator
        inputs = dict(actuator_analytic.INPUTS, spine_coupling=beta)
        for theta in (-0.9, 0.6):
            assert float(a.pressure_torque_nm(40e3, theta)) == pytest.approx(
                float(actuator_analytic.spine_torque_nm(40e3, theta, inputs)), rel=2e-3
            )
    assert BhsbaParams(spine_coupling=0.2).effective_spine_coupling == 0.2
    assert unfitted_params().effective_spine_coupling == actuator_analytic.INPUTS["spine_coupling"]
    fitted_beta = bhsba_fit.fitted.values()["spine_coupling_fraction"]
    assert BhsbaParams().effective_spine_coupling == fitted_beta  # fit.json's, the default
    with pytest.raises(validation.InputError, match="0.3"):
        BhsbaParams(actuator_calibration="sba_fem", spine_coupling=0.3)
    with pytest.raises(validation.InputError, match="-0.1"):
        BhsbaParams(spine_coupling=-0.1)
    with pytest.raises(validation.InputError, match="SBA"):
        BhsbaParams(variant="sba", spine_coupling=0.3)
    # The file's own beta gives the file's actuator; the 45 mm swimmer takes both changes.
    shipped = actuator_analytic.INPUTS["spine_coupling"]
    assert BhsbaParams(spine_coupling=shipped).actuator is SbaActuator.load("sba")
    swimmer = BhsbaParams(spine_coupling=0.3).scaled(45e-3).actuator
    both = dict(actuator_analytic.INPUTS, spine_coupling=0.3, length_m=45e-3)
    assert float(swimmer.pressure_torque_nm(60e3, 0.8)) == pytest.approx(
        float(actuator_analytic.spine_torque_nm(60e3, 0.8, both)), rel=2e-3
    )


def test_spine_coupling_is_the_middle_of_the_seed_window():
    """The one fitted input of sba.json (models/bhsba/README.md "Spine coupling"): the window
    that Fig. S7 (8 mm at 30 kPa) and Movie S2 (H-SBA at 80 kPa) leave is 0.119-0.160; the shipped
    beta is its middle (rounded to 0.01). Movie S2's BH-SBA at 20 kPa (6 mm) needs only
    beta >= 0.109, inside it, so it is a check, not a second fit."""
    low, high = bhsba_fit.coupling_window()
    assert 0.10 < low < high < 0.2
    beta = actuator_analytic.INPUTS["spine_coupling"]
    assert beta == pytest.approx(0.5 * (low + high), abs=0.005)
    unfitted = {"spine_coupling": beta}  # the map's own beta, not the joint fit's
    assert analytic.snap_pressure_pa(_p(6.0, **unfitted)) < 20e3
    assert analytic.snap_pressure_pa(_p(8.0, **unfitted)) < 30e3


def test_bad_inputs_say_why():
    with pytest.raises(validation.InputError, match="rest length"):
        _p(30.0)
    with pytest.raises(validation.InputError, match="variant"):
        BhsbaParams(variant="spine")
    with pytest.raises(validation.InputError, match="-1000"):
        experiment.check_pressure(-1000.0, _p(6.0))
    with pytest.raises(validation.InputError, match="nan"):
        experiment.check_pressure(float("nan"), _p(6.0))
