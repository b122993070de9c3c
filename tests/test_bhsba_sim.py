"""The BH-SBA in MuJoCo against its energy model (seed 002 S-2, S-3, S-4) and the seed's swings."""

from __future__ import annotations

import dataclasses
import json
import math

import mujoco
import numpy as np
import pytest

from softjump import cli, constants, pneumatics, validation
from softjump.bhsba import analytic, fitted, hinge_maps, model, swing
from softjump.bhsba import driver as spine_driver
from softjump.bhsba import fit as bhsba_fit
from softjump.bhsba.params import BhsbaParams, unfitted_params
from softjump.tasks import bhsba as bhsba_tasks

DEG = math.pi / 180.0
# MJCF numbers carry 4 significant digits (house style): L_1/2 = 11.665 mm is written 11.67 mm.
_ROUNDING_M = 2e-5


def test_spring_tendon_is_the_seed_spring():
    """The tendon length is L_1 cos(theta/2), so its extension is S-2's term."""
    p = BhsbaParams()
    m = model.compile_model("swing", p)
    d = mujoco.MjData(m)
    for theta in np.linspace(-p.stop_angle_rad, p.stop_angle_rad, 7):
        d.qpos[0] = theta
        mujoco.mj_forward(m, d)
        assert d.ten_length[0] == pytest.approx(
            p.anchor_distance_m * math.cos(theta / 2), abs=_ROUNDING_M
        )
    assert m.tendon_lengthspring[0, 0] == pytest.approx(p.anchor_distance_m - p.pretension_m)
    assert m.tendon_stiffness[0] == pytest.approx(p.spring_stiffness_n_per_m)


@pytest.mark.parametrize("dx_mm", [3.1, 5.0])
def test_simulated_rest_angle_matches_s3(dx_mm):
    """Released near the planar state, the rig comes to rest at S-3's theta_eq (< theta_s)."""
    p = BhsbaParams(pretension_m=dx_mm * 1e-3)
    theta = swing.settle(p, 0.02, duration_s=1.0)
    assert theta == pytest.approx(analytic.equilibrium_angle_rad(p), abs=0.2 * DEG)


def test_snap_pressure_matches_the_barrier_of_the_energy_model():
    """A pressure 5 % under the quasi-static snap pressure (the face's T_p(p, theta) beats
    dU/dtheta all along the climb) does not snap the spine; 10 % over does (the flow-limited
    supply loads it nearly quasi-statically)."""
    p = BhsbaParams()
    snap = analytic.snap_pressure_pa(p)
    assert not swing.swing(params=p, pressure_pa=0.95 * snap).snapped
    above = swing.swing(params=p, pressure_pa=1.10 * snap)
    # It snaps through and lands in the far rest state (S-3's theta_eq, or the stop).
    assert above.snapped
    assert above.peak_angle_rad >= analytic.rest_angle_rad(p) - 1.0 * DEG
    # The pressure's work covers at least the barrier it had to climb (S-5, E_input > Delta E).
    assert above.energy_input_j > analytic.energy_barrier_j(p)


def test_driver_elastic_torque_and_stiffness_are_s2s():
    """The driver's per-step actuator torque is S-2's dU_actuator/dtheta (`analytic`), and the
    stiffness its Kelvin-Voigt damping uses is that torque's derivative (closed form against a
    central difference), for every variant, through the series branch near 0."""
    for variant in ("bh-sba", "sba", "h-sba"):
        p = BhsbaParams(variant=variant)
        fast = hinge_maps.ScalarTorque(p)
        for theta in (-2.5, -1.0, -0.3, -2e-4, 0.0, 5e-4, 0.5, 1.047, 2.9):
            torque, stiffness = fast.torque_and_stiffness(theta)
            assert torque == pytest.approx(float(analytic.actuator_torque_nm(p, theta)), abs=1e-12)
            h = 1e-6
            numeric = (
                analytic.actuator_torque_nm(p, theta + h) - analytic.actuator_torque_nm(p, theta - h)
            ) / (2 * h)
            assert stiffness == pytest.approx(float(numeric), rel=1e-6)


@pytest.mark.parametrize("calibration_name", ["sba", "sba_fem"])
def test_driver_reads_the_calibrated_map(calibration_name):
    """The driver's per-step pressure torque is the calibration's T_p(p, theta) (all variants;
    the shipped analytic map and the FEM file's angle-dependent one), and the "neg" face is the
    mirror image of the "pos" one."""
    rng = np.random.default_rng(1)
    for variant in ("bh-sba", "sba", "h-sba"):
        p = BhsbaParams(variant=variant, actuator_calibration=calibration_name)
        face = hinge_maps.FaceTorque(p)
        top = p.actuator.max_pressure_pa
        for pressure, theta in zip(rng.uniform(0.0, top, 50), rng.uniform(-1.2, 1.2, 50)):
            assert face(pressure, theta) == pytest.approx(
                float(p.face_torque_nm(pressure, theta)), rel=1e-9, abs=1e-15
            )
    p = BhsbaParams(actuator_calibration=calibration_name)
    m = model.compile_model("swing", p)
    d = mujoco.MjData(m)
    driver = spine_driver.SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    d.qpos[0] = 0.3
    driver.reset(np.array([0.0, 30e3]))
    driver.apply(d)
    assert d.ctrl[0] == pytest.approx(-float(p.face_torque_nm(30e3, -0.3)), rel=1e-9)


def test_fem_map_snaps_the_bh_sba_at_the_seeds_20_kpa_but_short_of_the_stop():
    """Seed 002 Movie S1: the BH-SBA (6 mm) swings at 20 kPa. Through the FEM file
    (`sba_fem.json`, README "FEM map") the quasi-static snap lies below it (13.8 kPa) and the
    simulated swing crosses the planar state, but comes to rest at S-3's theta_eq with the FEM's
    EI (40.4 deg), short of the 60 deg stop the seed reaches. On the unfitted supply and loss
    factor: the fit (fit.json) is of the analytic map, not of this one."""
    p = unfitted_params(actuator_calibration="sba_fem")
    assert analytic.snap_pressure_pa(p) < 20e3
    result = swing.swing(params=p, pressure_pa=20e3)
    assert result.snapped and not result.reached_target
    assert result.peak_angle_rad == pytest.approx(analytic.rest_angle_rad(p), abs=2.0 * DEG)


def test_stops_hold_without_bounce():
    """A pretension whose S-3 rest angle lies beyond the 60 deg stop (8 mm: theta_eq
    63.6 deg) rests on the stop: it lands and stays (penetration on impact 2.06 deg with the
    fitted loss factor 0.104, 1.6 deg with the unfitted 0.2; bound 2.5 deg)."""
    p = BhsbaParams(pretension_m=8e-3)
    assert analytic.equilibrium_angle_rad(p) > p.stop_angle_rad
    m = model.compile_model("swing", p)
    d = mujoco.MjData(m)
    d.qpos[0] = 0.02
    driver = spine_driver.SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    angles = []
    for _ in range(round(0.6 / m.opt.timestep)):
        driver.step(m, d, np.zeros(2))
        angles.append(d.qpos[0])
    angles = np.array(angles)
    arrived = int(np.argmax(angles >= p.stop_angle_rad - 0.5 * DEG))
    assert arrived > 0
    after = angles[arrived:]
    assert after.min() > p.stop_angle_rad - 0.5 * DEG  # no rebound off the stop
    assert after.max() < p.stop_angle_rad + 2.5 * DEG  # soft-stop penetration on impact
    assert after[-1] == pytest.approx(p.stop_angle_rad, abs=0.1 * DEG)  # the stop holds


def test_swing_time_converges_in_timestep():
    """Halving the timestep moves the SBA's swing time and the BH-SBA's snap time < 1 %."""
    for p, pressure, key in (
        (BhsbaParams(variant="sba"), 38e3, "swing_time_s"),
        (BhsbaParams(), 30e3, "time_before_snap_s"),
    ):
        coarse = swing.swing(params=p, pressure_pa=pressure)
        fine = swing.swing(params=dataclasses.replace(p, timestep_s=5e-5), pressure_pa=pressure)
        assert getattr(fine, key) == pytest.approx(getattr(coarse, key), rel=0.01)


def test_isothermal_fill_is_boyle_and_the_flow_limited_fill_time():
    """The air-mass supply: a constant volume filled through Q reaches p after V p / (p0 Q)
    (isothermal); a sealed volume (no net flow) compressed from V to V / 2 obeys Boyle's law."""
    p0 = constants.ATMOSPHERIC_PRESSURE_PA
    volume, flow, target, dt = 19.3e-6, 5.0e-5, 38.0e3, 1e-4
    pressure, t = np.zeros(1), 0.0
    while pressure[0] < target - 1.0:
        pressure = pneumatics.isothermal_fill_step(pressure, [target], volume, volume, flow, dt)
        t += dt
        assert t < 1.0, "no fill within 1 s"
    assert t == pytest.approx(volume * target / (p0 * flow), rel=0.01)
    squeezed = pneumatics.isothermal_fill_step(np.zeros(1), [0.0], volume, 0.5 * volume, 1e-30, dt)
    assert squeezed[0] + p0 == pytest.approx(2.0 * p0, rel=1e-9)
    with pytest.raises(validation.InputError, match="-1"):
        pneumatics.isothermal_fill_step(np.zeros(1), [0.0], -1.0, volume, flow, dt)


@pytest.mark.parametrize("calibration_name", ["sba", "sba_fem"])
def test_face_volume_is_the_work_conjugate_of_the_pressure_torque(calibration_name):
    """Virtual work: each face's pressure times the rate of its air volume with the joint
    angle, p dV/dtheta as the driver computes the volume (`face_volumes_m3`), is the joint
    torque the driver applies for that face: +T_p(p, theta) for "pos", -T_p(p, -theta) for
    "neg" (finite difference of the
    volume against the map; exact for the analytic map, at the map's top pressure for the FEM
    one, whose secant the volume uses). The tube is pi d^2 L / 4."""
    p = BhsbaParams(actuator_calibration=calibration_name)
    m = model.compile_model("swing", p)
    d = mujoco.MjData(m)
    driver = spine_driver.SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    face = hinge_maps.FaceTorque(p)
    top = p.actuator.max_pressure_pa
    pressures = (0.3 * top, top) if calibration_name == "sba" else (top,)
    h = 1e-6
    for theta in (-1.0, -0.45, 0.0, 0.2, 0.7, 1.0):
        d.qpos[0] = theta + h
        plus = driver.face_volumes_m3(d)
        d.qpos[0] = theta - h
        minus = driver.face_volumes_m3(d)
        rate = (plus - minus) / (2 * h)
        # The driver's fast scalar volume is BhsbaParams.face_volume_change_m3.
        assert plus[0] - driver.base_volume_m3[0] == pytest.approx(
            float(p.face_volume_change_m3(theta + h)), rel=1e-12, abs=1e-18
        )
        for pressure in pressures:
            assert pressure * rate[0] == pytest.approx(face(pressure, theta), rel=1e-5)
            assert pressure * rate[1] == pytest.approx(-face(pressure, -theta), rel=1e-5)
    assert p.dead_volume_m3 == pytest.approx(math.pi * 0.002**2 * p.tube_length_m, rel=1e-9)


# Seed 002 Movie S2: BH-SBA 0.13 s at 20 kPa, SBA 0.16 s at 38 kPa, H-SBA 0.27 s at 80 kPa.
# Tolerance +-30 %. Measured with the shipped fit (models/bhsba/calibration/fit.json: beta
# 0.145, 1.36 m of tube, 3.43 L/min, loss factor 0.117; README "Fit"; the free SBA on its FEM
# section): BH-SBA 0.161 s, SBA 0.167 s, H-SBA 0.304 s. Unfitted (`unfitted_params`) the
# BH-SBA took 0.173 s, +33 %.
_SEED_SWINGS = [("bh-sba", 20e3, 0.13), ("sba", 38e3, 0.16), ("h-sba", 80e3, 0.27)]


@pytest.mark.parametrize("variant, pressure_pa, seed_s", _SEED_SWINGS)
def test_seed_swing_times(variant, pressure_pa, seed_s):
    result = swing.swing(variant=variant, pretension_m=6e-3, pressure_pa=pressure_pa)
    assert result.swing_time_s is not None
    assert result.swing_time_s == pytest.approx(seed_s, rel=0.3)


def test_bh_sba_snaps_to_its_stop_at_the_seeds_20_kpa():
    """Seed 002 Movie S1 / S2: the BH-SBA swings from one rest state to the other at 20 kPa,
    through the flow-limited supply (the quasi-static snap lies just below, 19.1 kPa); 0.9x of
    that does not snap it. Its pressure work covers the barrier (S-5, E_input > Delta E)."""
    p = BhsbaParams(pretension_m=6e-3)
    snap = analytic.snap_pressure_pa(p)
    assert snap < 20e3
    result = swing.swing(params=p, pressure_pa=20e3)
    assert result.snapped and result.reached_target
    assert result.energy_input_j > analytic.energy_barrier_j(p)
    assert not swing.swing(params=p, pressure_pa=0.9 * snap).snapped


@pytest.mark.parametrize("pretension_mm", [3.1, 6.0, 7.0, 8.0])
def test_fig_s7_pretensions_all_swing_at_30_kpa(pretension_mm):
    """Seed 002 Fig. S7 caption: BH-SBAs with Delta x_I = 3.1, 6, 7 and 8 mm all swing when
    pressurised at 30 kPa with ~3 L/min (the sba-analytic-v3 map needed 41.3 kPa at 8 mm)."""
    result = swing.swing(pretension_m=pretension_mm * 1e-3, pressure_pa=30e3)
    assert result.snapped and result.reached_target


@pytest.mark.parametrize("pretension_mm", [7.2, 8.0, 8.4])
def test_movie_s3_locked_at_the_stop_snaps_under_40_kpa_step(pretension_mm):
    """Seed 002 Movie S3 / Fig. S7: with Delta x_I = 7.2, 8 and 8.4 mm all BH-SBAs rest at the
    60 deg stop and are actuated by a 40 kPa instantaneous pressure (the seed's FEM): each
    starts at -60 deg and snaps to +60 deg."""
    result = swing.swing(pretension_m=pretension_mm * 1e-3, pressure_pa=40e3, instantaneous=True)
    assert result.start_angle_rad == pytest.approx(-60.0 * DEG, abs=0.5 * DEG)
    assert result.snapped and result.reached_target


def test_flow_limited_swing_times_grow_with_the_supplied_air():
    """The supply sets the soft variants' swings: the H-SBA (80 kPa) takes longer than the SBA
    (38 kPa), and twice the tube's volume lengthens both (more air to move through 3 L/min)."""
    base = {v: swing.swing(variant=v, pressure_pa=s).swing_time_s for v, s, _ in _SEED_SWINGS[1:]}
    assert base["h-sba"] > base["sba"]
    for variant, pressure_pa, _ in _SEED_SWINGS[1:]:
        long_tube = BhsbaParams(variant=variant, tube_length_m=2.0)
        slower = swing.swing(params=long_tube, pressure_pa=pressure_pa).swing_time_s
        # The flow-limited fill moves (p / p0)(V_tube + V_face) through Q: the 2 m tube takes
        # (25.1 + 3.1) / (12.6 + 3.1) = 1.8x the air; the motion's own time does not scale,
        # so 1.2x is a floor (README: SBA 0.122 -> 0.172 s, 1.41x).
        assert slower > 1.2 * base[variant]


# Movie S2's ordering (issue 13). No single section of S-2's homogenised model meets Movie S2
# (tests/test_bhsba_swing_order.py): the free SBA bends on the FEM of its section (sba_fem.json,
# 60 deg at 29 kPa), the spine variants on S-2's E = 35 kPa (README "Swing ordering"). Measured
# with the refitted values: BH-SBA 0.161 s at 20 kPa < SBA 0.167 s at 38 kPa < H-SBA 0.304 s.
def test_bh_sba_is_the_fastest_swing():
    times = {
        v: swing.swing(variant=v, pretension_m=6e-3, pressure_pa=s).swing_time_s
        for v, s, _ in _SEED_SWINGS
    }
    assert times["bh-sba"] is not None and times["bh-sba"] < min(times["sba"], times["h-sba"])


def test_cli_swing_json_and_errors(capsys):
    argv = ["bhsba", "swing", "--variant", "bh-sba", "--pretension", "6", "--pressure", "30"]
    assert cli.main([*argv, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["snapped"] and out["time_before_snap_s"] > 0 and out["time_after_snap_s"] > 0
    expected = analytic.equilibrium_angle_rad(BhsbaParams(variant="bh-sba", pretension_m=6e-3))
    assert out["analytic"]["rest_angle_rad"] == pytest.approx(expected, abs=0.01 * DEG)
    tube_m = BhsbaParams().tube_length_m  # fitted (fit.json)
    assert out["supply"]["tube_volume_m3"] == pytest.approx(math.pi * 0.002**2 * tube_m)
    assert cli.main([*argv, "--tube-length", "-5", "--json"]) == 2
    assert "-5" in capsys.readouterr().err
    assert cli.main(["bhsba", "swing", "--pretension", "0.4", "--json"]) == 2
    assert "no bistability" in capsys.readouterr().err
    assert cli.main(["bhsba", "crawl", "--pressure", "-3", "--json"]) == 2
    assert "-3" in capsys.readouterr().err
    assert cli.main(["bhsba", "payload", "--stretch", "6", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["payload_kg"] > 0
    assert cli.main([*argv, "--spine-coupling", "1.5", "--json"]) == 2
    assert "1.5" in capsys.readouterr().err


def test_above_the_fitted_window_the_h_sba_misses_its_stop(capsys):
    """The window's upper bound in MuJoCo (README "Spine coupling"): with the fitted beta
    (fit.json, inside the window) the H-SBA reaches its 60 deg stop at Movie S2's 80 kPa; with beta = 0.2, above the window's
    0.160, the squeeze holds it short of the stop (quasi-static 54.5 deg). Through the CLI's
    sensitivity flag, which reports the beta it used."""
    argv = ["bhsba", "swing", "--variant", "h-sba", "--pressure", "80", "--json"]
    assert cli.main(argv) == 0
    shipped = json.loads(capsys.readouterr().out)
    beta = fitted.values()["spine_coupling_fraction"]
    assert shipped["reached_target"] and shipped["spine_coupling"] == pytest.approx(beta)
    assert cli.main([*argv, "--spine-coupling", "0.2"]) == 0
    above = json.loads(capsys.readouterr().out)
    assert not above["reached_target"] and above["spine_coupling"] == pytest.approx(0.2)
    assert above["peak_angle_rad"] < 57.0 * DEG


def test_force_plate_reproduces_the_static_blocking_force_s10():
    """Seed 002 S-10 (Fig. S4): the unpressurised BH-SBA released past the planar state comes to
    rest on a force plate at 28 deg (Fig. S6's angle), pressing it with T / ((L/2) cos theta)."""
    p = BhsbaParams(pretension_m=6e-3)
    m = model.compile_model("swing", p, block_angle_rad=swing.BLOCK_ANGLE_RAD)
    d = mujoco.MjData(m)
    d.qpos[0] = 20.0 * DEG
    driver = spine_driver.SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    driver.step(m, d, np.zeros(2), round(0.5 / m.opt.timestep))
    wrench = np.zeros(6)
    assert d.ncon == 1
    mujoco.mj_contactForce(m, d, 0, wrench)
    theta = float(d.qpos[0])
    assert theta == pytest.approx(swing.BLOCK_ANGLE_RAD, abs=0.2 * DEG)
    assert wrench[0] == pytest.approx(float(analytic.blocking_force_n(p, theta)), rel=0.01)


def test_dynamic_blocking_force_what_the_plate_does_not_decide(capsys):
    """Seed 002 Fig. S6 (values not in the text): the BH-SBA (6 mm) swung into a plate at 28 deg.
    Independent of the plate's assumed contact time constant (1 vs 4 ms): pressed on it, the
    plate carries the static force (S-9/S-10 plus the face's torque) to 1 %, and the impulse that
    stops the link is its momentum at the lever arm, I omega / ((L/2) cos theta), to 5 %. The
    peak is the contact model's (it scales as 1 / time constant). Both the settled force and the
    impulse rise from 20 to 40 kPa; at 15 kPa, below the 19.1 kPa snap, the plate is never
    reached. CLI `bhsba block`."""
    runs = {
        (pressure, tc): swing.blocking_force(pressure_pa=pressure, plate_timeconst_s=tc)
        for pressure in (20e3, 40e3)
        for tc in (1e-3, 4e-3)
    }
    for r in runs.values():
        assert r.reached_plate
        assert r.settled_force_n == pytest.approx(r.static_force_n, rel=0.01)
        assert r.impact_impulse_n_s == pytest.approx(r.impact_momentum_n_s, rel=0.05)
    for pressure in (20e3, 40e3):
        ratio = runs[pressure, 1e-3].peak_force_n / runs[pressure, 4e-3].peak_force_n
        assert ratio == pytest.approx(4.0, rel=0.2)
    low, high = runs[20e3, 1e-3], runs[40e3, 1e-3]
    assert high.settled_force_n > low.settled_force_n
    assert high.impact_impulse_n_s > low.impact_impulse_n_s
    short = swing.blocking_force(pressure_pa=15e3)
    assert not short.reached_plate and short.settled_force_n is None
    assert cli.main(["bhsba", "block", "--pressure", "20", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["settled_force_n"] == pytest.approx(low.settled_force_n, rel=1e-3)
    assert cli.main(["bhsba", "block", "--angle", "70", "--json"]) == 2
    assert "70" in capsys.readouterr().err
    assert cli.main(["bhsba", "block", "--variant", "sba", "--pressure", "38", "--json"]) == 2
    assert "sba" in capsys.readouterr().err


def test_undamped_snap_conserves_energy():
    """No damping, pressure step: kinetic energy = pressure work - (U(theta) - U(theta_0)) (S-2)."""
    p = dataclasses.replace(BhsbaParams(), loss_factor=0.0, supply_time_constant_s=0.0,
                            supply_flow_m3_per_s=math.inf)
    pressure = 40e3
    m = model.compile_model("swing", p)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    theta0 = float(d.qpos[0])
    driver = spine_driver.SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    # Through the snap to 0.8 theta_rest on the far side (short of the stop: no contact work).
    target = 0.8 * analytic.rest_angle_rad(p)
    for _ in range(round(0.5 / m.opt.timestep)):
        driver.step(m, d, np.array([pressure, 0.0]))
        if d.qpos[0] >= target:
            break
    theta = float(d.qpos[0])
    assert theta >= target
    inertia = np.zeros((1, 1))
    mujoco.mj_fullM(m, d, inertia)
    kinetic = 0.5 * inertia[0, 0] * float(d.qvel[0]) ** 2
    # Pressure work: the map's T_p(p, theta) of the pressurised face integrated over the swing.
    path = np.linspace(theta0, theta, 4001)
    work = np.trapezoid([float(p.face_torque_nm(pressure, t)) for t in path], path)
    du = float(analytic.total_energy_j(p, theta) - analytic.total_energy_j(p, theta0))
    assert kinetic == pytest.approx(work - du, rel=0.01)


def test_pneumatic_grasp_lifts_the_egg_only_when_pressurised():
    """Movie S9: at 90 kPa the fingers snap closed and hold a 57 g egg-sized ball while lifting."""

    from softjump import suite

    env = suite.load("bhsba", "grasp", task_kwargs={"random": 0})
    assert bhsba_fit.scripted_grasp_lift_m(env) > 0.03
    assert np.all(env.physics.spine_angles() > 0.0)  # snapped past the planar state
    env.reset()
    start = env.physics.object_height()
    for _ in range(600):
        env.step(env.task.action_map.to_normalised([0.0, 0.0, 0.0, 0.0, 0.05]))
    assert abs(env.physics.object_height() - start) < 0.005


@pytest.mark.parametrize("variant", ["bh-sba", "sba", "h-sba"])
def test_the_swing_task_counts_one_arrival_per_half_period(variant):
    """`bhsba/swing` with each variant's seed gait (Movie S1 / S2 pressures): every half period
    of the square wave ends in an arrival at the far +-60 deg, so the 1.5 s episode pays
    floor(1.5 s x 2 f) arrivals, the first from the start state included."""

    from softjump import suite

    env = suite.load("bhsba", "swing", task_kwargs={"variant": variant, "random": 0})
    tasks = bhsba_tasks
    _, frequency_hz = tasks.SWING_GAITS[variant]
    policy = tasks.POLICIES["swing"](env)
    time_step, arrivals, targets = env.reset(), 0.0, []
    while not time_step.last():
        time_step = env.step(policy(time_step))
        arrivals += time_step.reward
        targets.append(math.copysign(1.0, time_step.observation["target_offset"][0]))
    assert arrivals == math.floor(1.5 * 2.0 * frequency_hz)
    assert targets[-1] == (-1.0) ** arrivals  # the observed target flips at each arrival
