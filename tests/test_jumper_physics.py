"""The jumper's physics: energy model, latch release, timestep, pressure trends (seed 000)."""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from softjump.jumper import BelowSnapPressure, JumperParams, SnapModel, geometry, simulate_jump
from softjump.jumper import model as model_lib
from softjump.jumper.simulate import scene_model
from softjump.validation import InputError

P = JumperParams()


@pytest.fixture(scope="module")
def snap() -> SnapModel:
    return SnapModel.load()


def test_spring_holds_all_of_u_t_at_theta_1(snap):
    """Eq. 5: the MJCF hinge, latched at theta_1 and released, gets the analytic k_s =
    2 U_t / (theta_1 - theta_2)^2 of the calibration's angles (to the MJCF's rounding of its
    keyframe and spring reference; that it then releases U_t is the energy test below); and
    U_a = c p_i V_1 (Eq. 4)."""
    budget = snap.energy("preset", 40e3, P)
    model = scene_model(P)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    model_lib.reset_latch(model, data)
    model_lib.release_latch(model, data, budget.total_energy_j, snap)
    stiffness = model.jnt_stiffness[model.joint("bar_hinge").id]
    k = snap.spring_stiffness_nm_per_rad(budget.total_energy_j)
    # The MJCF keeps theta_1 and theta_2 to 4 digits: up to 2 x 5e-4 rad on the stroke, squared.
    stroke = abs(snap.theta_1_rad - snap.theta_2_rad)
    np.testing.assert_allclose(stiffness, k, rtol=2.0 * 1.0e-3 / stroke)
    np.testing.assert_allclose(budget.ejection_energy_j, 0.12 * 40e3 * snap.snap_volume_change_m3)
    quasi = snap.energy("quasi_static", None, P)
    np.testing.assert_allclose(
        quasi.ejection_energy_j, 0.07 * snap.snap_pressure_pa * snap.snap_volume_change_m3
    )


def test_masses_match_closed_form_volumes():
    """trimesh solids against pi r^2 h and the spherical zone 2 pi R^2 (1 - cos theta) t."""
    tube = math.pi * (P.tube_outer_radius_m**2 - P.tube_inner_radius_m**2) * P.tube_height_m
    cap = math.pi * P.tube_outer_radius_m**2 * P.cap_thickness_m
    film = math.pi * (P.tube_inner_radius_m**2 - P.shell_base_radius_m**2) * P.film_thickness_m
    r_o, r_i = P.shell_radius_m + 0.5e-3, P.shell_radius_m - 0.5e-3
    shell = 2.0 / 3.0 * math.pi * (r_o**3 - r_i**3) * (1.0 - math.cos(P.shell_polar_angle_rad))
    expected_kg = P.density_kg_m3 * (tube + cap + film + shell)
    np.testing.assert_allclose(geometry.total_mass_kg(P), expected_kg, rtol=0.01)
    # Seed 000 (seeds README): "a robot of about two grams".
    assert 1.5e-3 < geometry.total_mass_kg(P) < 2.5e-3


def test_latch_release_conserves_energy_without_damping(snap):
    """Damping, gravity and contact off: after the snap, kinetic + spring energy stays U_t."""
    model = scene_model(P)
    model.opt.gravity[:] = 0.0
    model.opt.integrator = mujoco.mjtIntegrator.mjINT_RK4
    model.opt.timestep = 2e-6
    model.dof_damping[:] = 0.0
    model.geom_contype[:] = 0
    model.geom_conaffinity[:] = 0
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    model_lib.reset_latch(model, data)
    budget = snap.energy("preset", 50e3, P)
    model_lib.release_latch(model, data, budget.total_energy_j, snap)
    totals, swing = [], []
    for _ in range(50):
        mujoco.mj_step(model, data, nstep=50)
        mujoco.mj_energyVel(model, data)
        totals.append(data.energy[1] + model_lib.spring_energy_j(model, data))
        swing.append(data.qpos[7])
    assert max(swing) > snap.theta_1_rad + 0.2  # the bar really swung
    np.testing.assert_allclose(totals, budget.total_energy_j, rtol=2e-3)


def test_halving_the_timestep_changes_apex_and_range_under_two_percent():
    coarse = simulate_jump(60e3)
    fine = simulate_jump(60e3, timestep_s=0.5 * P.timestep_s)
    np.testing.assert_allclose(fine.apex_height_m, coarse.apex_height_m, rtol=0.02)
    np.testing.assert_allclose(fine.landing_range_m, coarse.landing_range_m, rtol=0.02)


def test_height_and_range_grow_with_pressure():
    """Seed 000 §3.2: "as the initial air pressure p_i increases, the soft jumper will jump
    higher and farther"; quasi-static inflation (c = 0.07, p_i = p_c) is the smallest jump."""
    jumps = [simulate_jump(mode="quasi_static")] + [simulate_jump(p) for p in (30e3, 50e3, 80e3)]
    apex = [j.apex_height_m for j in jumps]
    reach = [j.landing_range_m for j in jumps]
    assert all(j.jumped for j in jumps)
    assert np.all(np.diff(apex) > 0.0), apex
    assert np.all(np.diff(reach) > 0.0), reach


def test_jump_outputs_are_consistent(snap):
    jump = simulate_jump(50e3)
    # Launch: ballistic apex of the COM from the take-off velocity, within the robot's tilt.
    v = jump.takeoff_speed_m_per_s
    ballistic_rise = (v * math.sin(jump.launch_angle_rad)) ** 2 / (2 * 9.81)
    rise = jump.apex_height_m - jump.start_point_m[2]
    np.testing.assert_allclose(rise, ballistic_rise, rtol=0.1)
    # Energy budget: the take-off kinetic energy cannot exceed U_t.
    assert 0.0 < jump.kinetic_energy_takeoff_j < jump.energy.total_energy_j
    # The snap happens fast: the seed's take-off follows the snap within milliseconds.
    assert 0.0 < jump.takeoff_time_s < 0.02
    assert 0.0 < jump.launch_angle_rad < 0.5 * math.pi  # toward +x, the side away from part B


def test_pressure_below_snap_pressure_never_snaps(snap):
    with pytest.raises(BelowSnapPressure, match="never snaps"):
        simulate_jump(0.5 * snap.snap_pressure_pa)


@pytest.mark.parametrize("bad", [-1.0, float("nan"), float("inf"), 1e9])
def test_bad_pressures_are_rejected_naming_the_value(bad):
    with pytest.raises(ValueError, match="pressure"):
        simulate_jump(bad)


def test_a_given_calibration_sets_the_latch_and_spring_reference(snap):
    """The loader does not care which calibration: the robot is built for the one passed in."""
    other = dataclasses.replace(snap, theta_1_rad=1.25, theta_2_rad=2.0)
    model = scene_model(P, snap=other)
    latch = model.equality("latch")
    np.testing.assert_allclose(latch.data[0], 1.25, atol=1e-3)
    np.testing.assert_allclose(
        model.qpos_spring[model.joint("bar_hinge").qposadr[0]], 2.0, atol=1e-3
    )
    jump = simulate_jump(40e3, snap=other)
    assert jump.jumped


def test_an_unstable_jump_is_an_error_not_a_hang(snap, tmp_path, monkeypatch):
    """An absurd snap energy (1 MJ; a file holding it is refused at load) blows MuJoCo up;
    MuJoCo then resets its clock to 0, so the loop counts steps and the error names it."""
    monkeypatch.chdir(tmp_path)  # uncaptured, MuJoCo would log to MUJOCO_LOG.TXT here
    absurd = dataclasses.replace(snap, snap_energy_j=1e6)
    with pytest.raises(InputError, match="unstable at 40 kPa .* MuJoCo: Nan, Inf or huge"):
        simulate_jump(40e3, snap=absurd)
    assert list(tmp_path.iterdir()) == []
    with pytest.raises(InputError, match="timestep_s"):
        simulate_jump(40e3, timestep_s=0.0)


def test_a_body_change_the_shell_calibration_does_not_cover_is_refused(snap):
    """The FEM file's p_c, V_1 and U_s belong to the body it was computed for: a thicker shell
    must not jump on the old snap (the error names the field); non-shell inputs still vary."""
    thick = dataclasses.replace(P, shell_thickness_m=1.5e-3)
    with pytest.raises(InputError, match="shell_thickness_m = 0.0015"):
        simulate_jump(40e3, params=thick, snap=snap)
    lighter = dataclasses.replace(P, density_kg_m3=0.9e3)
    assert simulate_jump(40e3, params=lighter, snap=snap).jumped
