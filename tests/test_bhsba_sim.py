"""The BH-SBA in MuJoCo against its energy model (seed 002 S-2, S-3, S-4) and the seed's swings."""

from __future__ import annotations

import dataclasses
import json
import math

import mujoco
import numpy as np
import pytest

from softjump import cli, constants, pneumatics, validation
from softjump.bhsba import analytic, model, simulate
from softjump.bhsba.params import BhsbaParams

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
    theta = simulate.settle(p, 0.02, duration_s=1.0)
    assert theta == pytest.approx(analytic.equilibrium_angle_rad(p), abs=0.2 * DEG)


def test_snap_pressure_matches_the_barrier_of_the_energy_model():
    """A pressure 5 % under the quasi-static snap pressure (max dU/dtheta on the climb) does not
    snap the spine; 10 % over does (the flow-limited supply loads it nearly quasi-statically)."""
    p = BhsbaParams()
    snap = analytic.snap_pressure_pa(p)
    assert not simulate.swing(params=p, pressure_pa=0.95 * snap).snapped
    above = simulate.swing(params=p, pressure_pa=1.10 * snap)
    assert above.snapped and above.reached_target
    # The pressure's work covers at least the barrier it had to climb (S-5, E_input > Delta E).
    assert above.energy_input_j > analytic.energy_barrier_j(p)


def test_stops_hold_without_bounce():
    """Delta x_I = 8 mm rests on the 60 deg stop (theta_eq 63.6 deg); it lands and stays."""
    p = BhsbaParams(pretension_m=8e-3)
    m = model.compile_model("swing", p)
    d = mujoco.MjData(m)
    d.qpos[0] = 0.02
    driver = simulate.SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    angles = []
    for _ in range(round(0.6 / m.opt.timestep)):
        driver.step(m, d, np.zeros(2))
        angles.append(d.qpos[0])
    angles = np.array(angles)
    arrived = int(np.argmax(angles >= p.stop_angle_rad - 0.5 * DEG))
    assert arrived > 0
    after = angles[arrived:]
    assert after.min() > p.stop_angle_rad - 0.5 * DEG  # no rebound off the stop
    assert after.max() < p.stop_angle_rad + 2.0 * DEG  # soft-stop penetration on impact
    assert after[-1] == pytest.approx(p.stop_angle_rad, abs=0.1 * DEG)  # the stop holds


def test_swing_time_converges_in_timestep():
    p = BhsbaParams()
    coarse = simulate.swing(params=p, pressure_pa=30e3)
    fine = simulate.swing(params=dataclasses.replace(p, timestep_s=5e-5), pressure_pa=30e3)
    assert fine.swing_time_s == pytest.approx(coarse.swing_time_s, rel=0.01)


def test_isothermal_fill_is_boyle_and_the_flow_limited_fill_time():
    """The air-mass supply: a constant volume filled through Q reaches p after V p / (p0 Q)
    (isothermal); a sealed volume (no net flow) compressed from V to V / 2 obeys Boyle's law."""
    p0 = constants.ATMOSPHERIC_PRESSURE_PA
    volume, flow, target, dt = 19.3e-6, 5.0e-5, 38.0e3, 1e-4
    pressure, t = np.zeros(1), 0.0
    while pressure[0] < target - 1.0:
        pressure = pneumatics.isothermal_fill_step(pressure, [target], volume, volume, flow, dt)
        t += dt
    assert t == pytest.approx(volume * target / (p0 * flow), rel=0.01)
    squeezed = pneumatics.isothermal_fill_step(np.zeros(1), [0.0], volume, 0.5 * volume, 1e-30, dt)
    assert squeezed[0] + p0 == pytest.approx(2.0 * p0, rel=1e-9)
    with pytest.raises(validation.InputError, match="-1"):
        pneumatics.isothermal_fill_step(np.zeros(1), [0.0], -1.0, volume, flow, dt)


def test_face_volume_is_the_work_conjugate_of_the_pressure_torque():
    """dV/dtheta of a face = its torque per pressure (virtual work), and the tube is pi d^2 L / 4."""
    p = BhsbaParams()
    a = p.actuator
    assert p.face_volume_rate_m3_per_rad == pytest.approx(
        p.n_actuators * float(a.pressure_torque_nm(20e3)) / 20e3, rel=1e-9
    )
    assert p.dead_volume_m3 == pytest.approx(math.pi * 0.002**2 * 1.0, rel=1e-9)


# Seed 002 Movie S2: BH-SBA 0.13 s at 20 kPa, SBA 0.16 s at 38 kPa, H-SBA 0.27 s at 80 kPa.
# Tolerance +-30 %. Measured with the air-mass supply (3 L/min, 1 m of 4 mm tube + chambers
# that grow with the bend; README "Swing"): SBA 0.142 s, H-SBA 0.285 s. The BH-SBA at 20 kPa
# stays a strict xfail: the pressure map's quasi-static snap needs 22.2 kPa, which no supply
# changes (the steady state is the map's); a calibration that reaches it flags the xfail.
_SEED_SWINGS = [("bh-sba", 20e3, 0.13), ("sba", 38e3, 0.16), ("h-sba", 80e3, 0.27)]
_BH_SBA_20KPA = (
    "does not snap at 20 kPa with the air-mass supply either (stalls at -37.7 deg; quasi-static "
    "snap needs 22.2 kPa); 0.185 s at 25 kPa"
)


@pytest.mark.parametrize(
    "variant, pressure_pa, seed_s",
    [
        pytest.param(*_SEED_SWINGS[0], marks=pytest.mark.xfail(strict=True, reason=_BH_SBA_20KPA)),
        *_SEED_SWINGS[1:],
    ],
)
def test_seed_swing_times(variant, pressure_pa, seed_s):
    result = simulate.swing(variant=variant, pretension_m=6e-3, pressure_pa=pressure_pa)
    assert result.swing_time_s is not None
    assert result.swing_time_s == pytest.approx(seed_s, rel=0.3)


def test_flow_limited_swing_times_grow_with_the_supplied_air():
    """The supply sets the soft variants' swings: the H-SBA (80 kPa) takes longer than the SBA
    (38 kPa), and twice the tube's volume lengthens both (more air to move through 3 L/min)."""
    base = {v: simulate.swing(variant=v, pressure_pa=s).swing_time_s for v, s, _ in _SEED_SWINGS[1:]}
    assert base["h-sba"] > base["sba"]
    for variant, pressure_pa, _ in _SEED_SWINGS[1:]:
        long_tube = BhsbaParams(variant=variant, tube_length_m=2.0)
        slower = simulate.swing(params=long_tube, pressure_pa=pressure_pa).swing_time_s
        assert slower > 1.2 * base[variant]


@pytest.mark.xfail(strict=True, reason="BH-SBA does not snap at 20 kPa (SBA 0.142 s, H-SBA 0.285 s)")
def test_bh_sba_is_the_fastest_swing():
    times = {
        v: simulate.swing(variant=v, pretension_m=6e-3, pressure_pa=s).swing_time_s
        for v, s, _ in _SEED_SWINGS
    }
    assert times["bh-sba"] is not None and times["bh-sba"] < min(times["sba"], times["h-sba"])


def test_snapping_crawler_lifts_off():
    """Movie S5: the snapping BH-SBA crawler lifts its legs off; one that cannot snap does not."""
    # 40 kPa: with 1 m of tube the 3.2 Hz half period leaves 30 kPa barely time to snap.
    snapping = simulate.crawl("bh-sba", 6e-3, 40e3, 3.2, duration_s=1.5)
    stuck = simulate.crawl("bh-sba", 6e-3, 15e3, 3.2, duration_s=1.5)
    assert snapping.lift_off_fraction > 0.1
    assert stuck.lift_off_fraction < 0.05
    assert snapping.lift_off_fraction > 3.0 * stuck.lift_off_fraction


def test_cli_swing_json_and_errors(capsys):
    argv = ["bhsba", "swing", "--variant", "bh-sba", "--pretension", "6", "--pressure", "30"]
    assert cli.main([*argv, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["snapped"] and out["time_before_snap_s"] > 0 and out["time_after_snap_s"] > 0
    expected = analytic.equilibrium_angle_rad(BhsbaParams(variant="bh-sba", pretension_m=6e-3))
    assert out["analytic"]["rest_angle_rad"] == pytest.approx(expected, abs=0.01 * DEG)
    assert out["supply"]["tube_volume_m3"] == pytest.approx(math.pi * 0.002**2 * 1.0)
    assert cli.main([*argv, "--tube-length", "-5", "--json"]) == 2
    assert "-5" in capsys.readouterr().err
    assert cli.main(["bhsba", "swing", "--pretension", "0.4", "--json"]) == 2
    assert "no bistability" in capsys.readouterr().err
    assert cli.main(["bhsba", "crawl", "--pressure", "-3", "--json"]) == 2
    assert "-3" in capsys.readouterr().err
    assert cli.main(["bhsba", "payload", "--stretch", "6", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["payload_kg"] > 0


def test_undamped_snap_conserves_energy():
    """No damping, pressure step: kinetic energy = pressure work - (U(theta) - U(theta_0)) (S-2)."""
    p = dataclasses.replace(BhsbaParams(), loss_factor=0.0, supply_time_constant_s=0.0,
                            supply_flow_m3_per_s=math.inf)
    pressure = 40e3
    m = model.compile_model("swing", p)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    theta0 = float(d.qpos[0])
    driver = simulate.SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    while d.qpos[0] < p.stop_angle_rad - 2 * DEG:
        driver.step(m, d, np.array([pressure, 0.0]))
    theta = float(d.qpos[0])
    inertia = np.zeros((1, 1))
    mujoco.mj_fullM(m, d, inertia)
    kinetic = 0.5 * inertia[0, 0] * float(d.qvel[0]) ** 2
    torque = p.n_actuators * float(p.actuator.pressure_torque_nm(pressure))
    work = torque * (theta - theta0)
    du = float(analytic.total_energy_j(p, theta) - analytic.total_energy_j(p, theta0))
    assert kinetic == pytest.approx(work - du, rel=0.01)


def test_pneumatic_grasp_lifts_the_egg_only_when_pressurised():
    """Movie S9: at 90 kPa the fingers snap closed and hold a 57 g egg-sized ball while lifting."""
    import sys

    from softjump import suite

    env = suite.load("bhsba", "grasp")
    policy = sys.modules["softjump.tasks.bhsba"].POLICIES["grasp"](env)
    time_step = env.reset()
    start = env.physics.object_height()
    while not time_step.last():
        time_step = env.step(policy(time_step))
    assert np.all(env.physics.spine_angles() > 0.0)  # snapped past the planar state
    assert env.physics.object_height() - start > 0.03
    env.reset()
    for _ in range(600):
        time_step = env.step(np.array([0.0, 0.0, 0.0, 0.0, 0.05]))
    assert abs(env.physics.object_height() - start) < 0.005


def test_fore_aft_symmetric_crawler_goes_nowhere():
    """With unraked legs the crawler is fore-aft symmetric: by symmetry its mean speed is 0."""
    result = simulate.crawl("bh-sba", 6e-3, 30e3, 3.2, duration_s=1.5, leg_rake_rad=0.0)
    assert result.lift_off_fraction > 0.05  # it does snap and hop
    assert abs(result.speed_m_per_s) < 1e-3


def test_fin_plate_chain_matches_the_cantilever():
    """The fin's lumped hinges reproduce a cantilever's tip deflection F L^3 / (3 EI) to 4 %."""
    length = model.fin_length_m(model.swimmer_params())
    stiff = model.fin_hinge_stiffnesses_nm_per_rad(length)
    seg = length / len(stiff)
    force = 1e-3  # N at the tip, small-angle
    tip = sum(force * (length - i * seg) ** 2 / k for i, k in enumerate(stiff))
    beam = force * length**3 / (3.0 * model.fin_bending_stiffness_n_m2())
    assert tip == pytest.approx(beam, rel=0.04)


def test_flexible_fin_swims_head_first(monkeypatch):
    """Movie S8's 0.25 mm film fin, flexible (E t^3/12), swims head first by reactive thrust
    (> 0.3 BL/s); the same fin made 100x stiffer (a rigid plate) loses it (< 0.3x the speed)."""
    flexible = simulate.swim("bh-sba", duration_s=2.0)
    assert flexible.speed_m_per_s > 0.3 * model.SWIMMER_LENGTH_M
    monkeypatch.setattr(model, "FIN_MODULUS_PA", 100.0 * model.FIN_MODULUS_PA)
    rigid = simulate.swim("bh-sba", duration_s=2.0)
    assert rigid.speed_m_per_s < 0.3 * flexible.speed_m_per_s


# With the air-mass supply (1 m of tube, 3 L/min: the 160 kPa beat never fills) the speed moves
# 8 % from 4 to 8 plates (90.7 -> 98.0 mm/s, 16 plates 102). The cause is the fin model, not
# the supply: MuJoCo's ellipsoid fluid forces are per body and not additive over plates, so
# even a fin 1e4x stiffer (rigid) swims -61 mm/s as 4 plates and +29 mm/s as 8. Strict xfail.
@pytest.mark.xfail(strict=True, reason="4 -> 8 plates: 90.7 -> 98.0 mm/s (8 %); README Swimmer")
def test_swim_speed_converges_in_fin_segments(monkeypatch):
    """Doubling the fin's plates (4 -> 8) changes the swimming speed by < 5 %."""
    coarse = simulate.swim("bh-sba", duration_s=2.0).speed_m_per_s
    monkeypatch.setattr(model, "FIN_SEGMENTS", 2 * model.FIN_SEGMENTS)
    fine = simulate.swim("bh-sba", duration_s=2.0).speed_m_per_s
    assert fine == pytest.approx(coarse, rel=0.05)


# Seed 002 Movie S4 at 20 kPa, 3.2 Hz: 174.4 (BH-SBA) > 83.3 (SBA) > 37.1 mm/s (H-SBA).
# Measured with the analytic SBA map, raked rigid legs and the air-mass supply: 0.8 / -15.2 /
# -70.3 mm/s (the BH-SBA cannot snap in the crawler at 20 kPa: the quasi-static snap alone
# needs 22.2 kPa, and the body's weight adds to the climb from the sagging rest state). Strict
# xfail, README.
@pytest.mark.xfail(
    strict=True, reason="BH-SBA crawler 0.8 mm/s, SBA -15.2, H-SBA -70.3 (seed 174/83/37)"
)
def test_crawler_speed_order_matches_the_seed():
    speed = {
        v: simulate.crawl(v, 6e-3, 20e3, 3.2, duration_s=2.0).speed_m_per_s
        for v in ("bh-sba", "sba", "h-sba")
    }
    assert speed["bh-sba"] > speed["sba"] > speed["h-sba"] > 0.0
    assert speed["bh-sba"] == pytest.approx(174.4e-3, rel=0.3)


def test_ratchet_feet_option_builds_and_rejects_unknown_feet():
    """The evaluated ratchet feet (README "Crawler") compile and step; unknown feet are refused."""
    m = model.compile_model("crawler", BhsbaParams(), feet="ratchet")
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    mujoco.mj_step(m, d, round(0.1 / m.opt.timestep))
    assert np.all(np.isfinite(d.qpos)) and m.njnt == 6  # root, spine, four toes
    with pytest.raises(validation.InputError, match="'claws'"):
        model.crawler_xml(BhsbaParams(), feet="claws")
