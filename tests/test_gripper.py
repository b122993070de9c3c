"""The three-finger gripper (seed 001 §5.1): holding objects, the bulb on its thread, the tasks."""

import math

import mujoco
import numpy as np
import pytest
from numpy.testing import assert_allclose

from softjump import paths, suite
from softjump.fourchamber import gripper
from softjump.validation import InputError

KPA = 1.0e3


def test_holds_the_tennis_ball_at_100_kpa():
    """A 58 g tennis ball is lifted 50 mm and held 2 s at the seed's 100 kPa supply."""
    result = gripper.run_grasp("ball", 100 * KPA)
    assert result.held
    assert result.lift_m == pytest.approx(gripper.LIFT_M, abs=0.005)
    assert result.slip_m < gripper.SLIP_TOLERANCE_M


def test_grip_needs_pressure():
    """At 20 kPa the fingers bend ~12 deg and barely touch: the ball stays on the table."""
    result = gripper.run_grasp("ball", 20 * KPA)
    assert not result.held
    assert result.lift_m < 0.01


def test_thread_couples_turn_and_advance():
    """Driven by the scripted gait, the bulb advances one pitch (3.63 mm, E27) per turn."""
    env = suite.load("gripper", "screw_bulb", task_kwargs={"random": 0, "time_limit": 6.0})
    policy = suite.domain_module("gripper").POLICIES["screw_bulb"](env)
    ts = env.reset()
    while not ts.last():
        ts = env.step(policy(ts))
    turn, depth = env.physics.bulb_turn(), env.physics.seated_depth()
    assert turn < -math.radians(60)  # clockwise seen from above: screwing in
    pitch = gripper.DEFAULT_GRIPPER.thread_pitch_m
    assert_allclose(depth, -turn / (2 * math.pi) * pitch, rtol=0.01)


def test_scripted_gait_seats_the_bulb():
    """The scripted policy (seed Fig. 18's twist gait) seats the bulb within the time limit."""
    env = suite.load("gripper", "screw_bulb", task_kwargs={"random": 0})
    policy = suite.domain_module("gripper").POLICIES["screw_bulb"](env)
    ts = env.reset()
    while not ts.last():
        ts = env.step(policy(ts))
    assert ts.reward > 0.99
    assert env.physics.seated_depth() == pytest.approx(
        gripper.DEFAULT_GRIPPER.seated_depth_m, abs=2e-4
    )


def test_grasp_task_contract():
    """Observations finite and as specified, rewards in [0, 1], same seed same trajectory."""
    runs = []
    for _ in range(2):
        env = suite.load("gripper", "grasp", task_kwargs={"random": 3, "time_limit": 0.3})
        spec = env.observation_spec()
        ts = env.reset()
        rng = np.random.default_rng(0)
        a = env.action_spec()
        trace = []
        while not ts.last():
            ts = env.step(rng.uniform(a.minimum, a.maximum))
            for key, value in ts.observation.items():
                assert value.shape == spec[key].shape and np.all(np.isfinite(value)), key
            assert 0.0 <= ts.reward <= 1.0
            trace.append(ts.observation["finger_angles"].copy())
        runs.append((env.task.object_name, np.array(trace)))
    assert runs[0][0] == runs[1][0]
    assert_allclose(runs[0][1], runs[1][1])


def test_grasp_policy_lifts_the_ball():
    env = suite.load("gripper", "grasp", task_kwargs={"random": 0, "objects": ("ball",)})
    policy = suite.domain_module("gripper").POLICIES["grasp"](env)
    ts = env.reset()
    while not ts.last():
        ts = env.step(policy(ts))
    assert ts.reward == pytest.approx(1.0)


@pytest.mark.parametrize("scene", ["gripper_scene.xml", "screw_scene.xml"])
def test_scenes_step_under_random_control(scene):
    m = mujoco.MjModel.from_xml_path(str(paths.model_file("fourchamber", scene)))
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, m.key("home").id)
    rng = np.random.default_rng(1)
    lo, hi = m.actuator_ctrlrange.T
    for _ in range(300):
        d.ctrl[:] = rng.uniform(lo, hi)
        mujoco.mj_step(m, d)
    assert np.all(np.isfinite(d.qpos))
    assert d.warning[mujoco.mjtWarning.mjWARN_BADQACC].number == 0


def test_unknown_object():
    with pytest.raises(InputError, match="teapot"):
        gripper.run_grasp("teapot", 100 * KPA)
    with pytest.raises(InputError, match="teapot"):
        suite.load("gripper", "grasp", task_kwargs={"objects": ("teapot",)})


def test_payload_grows_with_pressure():
    """The grip comes from the chamber pressure: the ball payload at 70 kPa is below 100 kPa's."""
    low, _ = gripper.payload_kg("ball", 70 * KPA, tolerance_kg=0.004)
    high, _ = gripper.payload_kg("ball", 100 * KPA, tolerance_kg=0.004)
    assert 0.0 < low < high
