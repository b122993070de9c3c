"""The inchworm crawler (seed 001 §5.2): suction, the gait's step against the analytic bend,
forward motion and steering, the tasks' scripted policies, bad input and the CLI."""

from __future__ import annotations

import contextlib
import io
import json
import math

import mujoco
import numpy as np
import pytest

from softjump import suite
from softjump.cli import main as cli_main
from softjump.fourchamber import analytic, crawler_drive, crawler_gait
from softjump.fourchamber import crawler_model as crawler
from softjump.fourchamber.crawler_params import DEFAULT_CRAWLER, crawler_params
from softjump.fourchamber.params import DEFAULT as ACTUATOR
from softjump.validation import InputError

PARAMS = DEFAULT_CRAWLER
# The released cup dragged flat with the held cup's friction (the assumption before the fit;
# the fitted released cup skims the floor, models/fourchamber/README.md "Fit").
DRAGGED = crawler_params(vented_cup_friction=PARAMS.friction)
# The tests below that measure the robot arch it at the actuator's full 100 kPa (the tasks'
# scripted policies do too); the default gait's pressure is fitted to the seed's 1.2 mm step
# (~15 kPa, tests/test_fourchamber_fit.py).
FULL_PA = ACTUATOR.max_pressure_pa


def test_gait_follows_the_seed_sequence():
    """Steps 1-4 of seed §5.2: which cup holds, which chambers are inflated."""
    gait = crawler_gait.Gait()
    p, vac = PARAMS.arch_pressure_pa, PARAMS.max_vacuum_pa
    expected = {
        0.05: ([0, 0, 0, 0], [vac, 0]),  # (1) vent rear, vacuum front
        0.3: ([p, p, 0, 0], [vac, 0]),  # (2) inflate chambers 1 and 2
        0.55: ([p, p, 0, 0], [0, vac]),  # (3) vacuum rear, vent front
        0.8: ([0, 0, 0, 0], [0, vac]),  # (4) deflate
        1.3: ([p, p, 0, 0], [vac, 0]),  # (5) repeat
    }
    for time_s, (lines, cups) in expected.items():
        np.testing.assert_allclose(gait.action(time_s), lines + cups)
    # (6) steering: chambers 1 and 4 turn left, 2 and 3 right.
    np.testing.assert_allclose(crawler_drive.line_pressures_pa(p, "left", 1.0), [p, 0, 0, p])
    np.testing.assert_allclose(crawler_drive.line_pressures_pa(p, "right", 1.0), [0, p, p, 0])


def test_lines_bend_both_actuators_the_same_way_in_the_robot_frame():
    """Lines 1+2 bend both tips down (arch); lines 1+4 bend both tips to the robot's right."""
    m = crawler.compile_scene()
    drive = crawler_drive.CrawlerDrive(m, dynamics=False, hysteresis=False)
    d = mujoco.MjData(m)
    for lines, direction in (([1e5, 1e5, 0, 0], [0, 0, -1]), ([1e5, 0, 0, 1e5], [0, -1, 0])):
        drive.lines.reset(0.0)
        drive.lines.step(np.array(lines), 1.0)
        for side, pressures in drive.chamber_pressures_pa().items():
            bend = analytic.bend_from_pressures(pressures, ACTUATOR)
            base_axes = crawler._BASE_AXES[side]
            tip_motion = base_axes @ [math.cos(bend.direction_rad), math.sin(bend.direction_rad), 0]
            np.testing.assert_allclose(tip_motion, direction, atol=1e-9, err_msg=side)
    assert d.ctrl.shape == (6,)


def test_cup_pull_off_force_is_vacuum_times_area():
    """A held cup lets go when the pull exceeds vacuum x inner area (weight removed), 10 %."""
    m = crawler.compile_scene()
    m.opt.gravity[:] = 0.0
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, m.key("home").id)
    cup = m.body("front_cup").id
    d.ctrl[m.actuator("front_suction").id] = PARAMS.max_vacuum_pa
    mujoco.mj_step(m, d, nstep=200)
    expected = PARAMS.max_vacuum_pa * PARAMS.suction_area_m2
    pull_off = None
    for force in np.linspace(0.0, 2.0 * expected, 201):
        d.xfrc_applied[cup, 2] = force
        mujoco.mj_step(m, d, nstep=20)
        if d.site("front_cup_center").xpos[2] > 1.5e-3:
            pull_off = force
            break
    assert pull_off is not None
    np.testing.assert_allclose(pull_off, expected, rtol=0.10)


def test_step_length_equals_the_analytic_arch_when_the_body_is_light():
    """With the weight cut tenfold the gait's step is the closed form of the analytic bend, 5 %
    (the released cup dragged flat: its friction keeps it from sliding on by its momentum, which
    the fitted skimming cup does, +7.5 % at g / 10)."""
    result = crawler_gait.run_gait(3, gravity_scale=0.1, arch_pressure_pa=FULL_PA, params=DRAGGED)
    np.testing.assert_allclose(result.mean_step_length_m, result.predicted_step_length_m, rtol=0.05)


def test_full_weight_step_matches_the_loaded_quasi_static_arch():
    """At 1 g the sliding cup's friction (mu_v W/2 at the floor, below the hinges) and the weight
    unbend the arch: the gait's step is the quasi-static chain's under those loads. Dragged flat
    (mu_v 1): within 12 % (measured +4 % at 100 kPa, +11 % at 60 kPa; the chain ignores the cups'
    dynamics), the arch unbent by > 15 %; the fitted skimming cup: within 5 % (-1 % at both)."""
    for pressure_pa in (60.0e3, 100.0e3):
        result = crawler_gait.run_gait(3, arch_pressure_pa=pressure_pa, params=DRAGGED)
        assert result.mean_step_length_m < 0.85 * result.predicted_step_length_m
        np.testing.assert_allclose(
            result.mean_step_length_m, result.loaded_step_length_m, rtol=0.12
        )
        fitted = crawler_gait.run_gait(3, arch_pressure_pa=pressure_pa)
        np.testing.assert_allclose(
            fitted.mean_step_length_m, fitted.loaded_step_length_m, rtol=0.05
        )


def test_quasi_static_chain_reduces_to_the_closed_form_without_load():
    m = crawler.compile_scene()
    for bend in (0.3, 1.0):
        chain = 2.0 * (
            crawler_gait.loaded_reach_m(0.0, m, 0.0) - crawler_gait.loaded_reach_m(bend, m, 0.0)
        )
        np.testing.assert_allclose(chain, crawler_gait.arch_step_length_m(bend), rtol=1e-9)


def test_full_weight_step_is_the_closed_form_of_the_simulated_bend():
    """At 1 g the body's weight unbends the arch: the step shrinks (never grows) and still equals
    the arch closed form evaluated at the bends the simulation reaches, within 5 %."""
    m = crawler.compile_scene()
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, m.key("home").id)
    drive = crawler_drive.CrawlerDrive(m)
    gait = crawler_gait.Gait(arch_pressure_pa=FULL_PA)
    dt = PARAMS.control_timestep_s
    n_sub = round(dt / m.opt.timestep)
    bends = {"arched": [], "straight": []}
    hub = m.body("hub").id
    xs = []
    per_cycle = round(PARAMS.cycle_s / dt)
    for k in range(3 * per_cycle):
        drive.step(gait.action(k * dt), dt, d)
        mujoco.mj_step(m, d, nstep=n_sub)
        phase = (k + 1) % per_cycle
        if phase in (per_cycle // 2, 0):
            key = "arched" if phase else "straight"
            for side in crawler.SIDES:
                bend = crawler.actuator_bend(m, d, side)
                # Signed: + toward the floor (direction +90 deg in the base frame).
                bends[key].append(bend.angle_rad * math.sin(bend.direction_rad))
            if key == "straight":
                xs.append(d.xpos[hub][0])
    step_sim = float(np.mean(np.diff(xs)))
    arched, straight = np.mean(bends["arched"]), np.mean(bends["straight"])
    closed_form = crawler_gait.arch_step_length_m(arched) - crawler_gait.arch_step_length_m(
        straight
    )
    np.testing.assert_allclose(step_sim, closed_form, rtol=0.05)
    predicted, _ = crawler_gait.predicted_step_length_m(FULL_PA)
    assert 0.5 * predicted < step_sim < predicted


def test_crawler_moves_forward_without_turning():
    result = crawler_gait.run_gait(4, arch_pressure_pa=FULL_PA)
    assert result.mean_step_length_m > 0.01  # m per cycle, ~1/3 of the analytic 37 mm
    assert abs(math.degrees(result.mean_heading_change_rad)) < 0.5


def test_without_suction_the_inchworm_gets_nowhere():
    """Vented cups slide alike (symmetric body, equal friction): the arch pulls both feet in and
    the extension pushes both out, so the net step is ~0; suction is what rectifies it."""
    result = crawler_gait.run_gait(2, vacuum_pa=0.0, arch_pressure_pa=FULL_PA)
    assert abs(result.mean_step_length_m) < 1.0e-3


def test_crawler_turns_left_and_right_symmetrically():
    """Chambers 1+4 turn left (+), 2+3 right (-); mirror images within 5 %; with the released
    cup dragged flat each cycle turns less than the rigid-anchor bound 2 theta_t (cups that
    never slip, a fully straightened body). The fitted skimming cup turns the same way, more,
    at the fitted gait's 15 kPa too (seed 001 §5.2 step 6; tests/test_fourchamber_fit.py)."""
    side_bend = analytic.bend_from_pressures([1e5, 0, 0, 1e5], ACTUATOR).angle_rad
    turns = {}
    for name, params in (("dragged", DRAGGED), ("fitted", PARAMS)):
        left = crawler_gait.run_gait(3, steer="left", arch_pressure_pa=FULL_PA, params=params)
        right = crawler_gait.run_gait(3, steer="right", arch_pressure_pa=FULL_PA, params=params)
        assert math.degrees(left.mean_heading_change_rad) > 5.0
        np.testing.assert_allclose(
            -right.mean_heading_change_rad, left.mean_heading_change_rad, rtol=0.05
        )
        turns[name] = left.mean_heading_change_rad
        if name == "dragged":
            dragged_turns = left.heading_change_rad
    assert max(dragged_turns) < 2.0 * side_bend
    assert turns["fitted"] > turns["dragged"]


def test_bad_input_is_named():
    with pytest.raises(InputError, match="'up'"):
        crawler_gait.Gait(steer="up")
    with pytest.raises(InputError, match="-1"):
        crawler_gait.Gait(arch_pressure_pa=-1.0)
    with pytest.raises(InputError, match="cycles"):
        crawler_gait.run_gait(0)
    drive = crawler_drive.CrawlerDrive(crawler.compile_scene())
    d = mujoco.MjData(crawler.compile_scene())
    with pytest.raises(InputError, match="nan"):
        drive.step([np.nan, 0, 0, 0, 0, 0], 0.01, d)
    with pytest.raises(InputError, match="rear_vacuum"):
        drive.step([0, 0, 0, 0, 0, -5.0], 0.01, d)
    with pytest.raises(InputError, match="6 values"):
        drive.step([0, 0, 0], 0.01, d)


def test_cli_gait_json_and_exit_code():
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert cli_main(["fourchamber", "gait", "--cycles", "2", "--json"]) == 0
    result = json.loads(out.getvalue())
    assert result["cycles"] == 2
    assert len(result["step_length_per_cycle_m"]) == 2
    assert result["speed_m_per_s"] > 0.0
    with contextlib.redirect_stderr(io.StringIO()) as err:
        assert cli_main(["fourchamber", "gait", "--cycles", "2", "--pressure", "-5"]) == 2
    assert "got -5.0" in err.getvalue() and "kPa" in err.getvalue()  # in the user's units


def test_crawl_to_policy_reaches_the_target():
    """The scripted policy (steering + forward cycles) ends at the target, facing its heading."""
    from softjump.tasks import crawler as crawler_task

    env = suite.load("crawler", "crawl_to", task_kwargs={"random": 5})
    policy = crawler_task.POLICIES["crawl_to"](env)
    time_step = env.reset()
    assert abs(env.task.target_heading) > math.radians(20.0)  # this seed needs steering
    while not time_step.last():
        time_step = env.step(policy(time_step))
    terms = env.task.reward_terms(env.physics)
    assert terms["near_target"] == pytest.approx(1.0)
    assert terms["facing"] == pytest.approx(1.0)


def test_crawl_policy_earns_speed_reward():
    from softjump.tasks import crawler as crawler_task

    env = suite.load("crawler", "crawl", task_kwargs={"random": 0})
    policy = crawler_task.POLICIES["crawl"](env)
    time_step, total, steps = env.reset(), 0.0, 0
    for _ in range(round(3.0 / PARAMS.control_timestep_s)):
        time_step = env.step(policy(time_step))
        total += time_step.reward
        steps += 1
    assert 0.0 < total / steps <= 1.0
    assert env.physics.hub_position()[0] > 0.05  # m in 3 s
