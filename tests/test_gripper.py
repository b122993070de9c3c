"""The three-finger gripper (seed 001 §5.1): holding objects, the bulb on its thread, the tasks."""

import dataclasses
import math

import mujoco
import numpy as np
import pytest
from numpy.testing import assert_allclose

from softjump import paths, suite
from softjump.fourchamber import analytic, finger_model, gripper, gripper_model
from softjump.fourchamber.params import DEFAULT as P
from softjump.validation import InputError

KPA = 1.0e3


# Each seed object (§5.1: "reliable grasping for all tested items") is lifted 50 mm and held for
# gripper.HOLD_S (2 s) at 100 kPa, slipping < 5 mm, at its stated mass and at 1.1 times it
# (so the payload exceeds the object's mass). Grasps: ball and bulb globe enveloped below their
# equator, the glass squeezed by friction on its wall, the disk on edge pinched by fingers
# bending toward its plane (flange at the 32 mm circle).
@pytest.mark.parametrize("name", ["bulb", "disk", "glass", "ball"])
def test_holds_each_seed_object_at_100_kpa(name):
    obj = gripper_model.OBJECTS[name]
    for factor in (1.0, 1.1):
        result = gripper.run_grasp(name, 100 * KPA, factor * obj.mass_kg)
        assert result.held, (factor, result)
        assert result.slip_m < gripper.SLIP_TOLERANCE_M
        if factor == 1.0:  # risen with the palm (50 mm), less sag and slip in the lift (< 10 mm)
            assert result.lift_m == pytest.approx(gripper.LIFT_M, abs=0.01)


def test_glass_payload_is_below_the_friction_limit():
    """The glass hangs on friction alone: the payload is at most mu N / g with N the fingers'
    total squeeze (finger friction 1.0 governs: MuJoCo takes the larger), and not far below
    it: the bent fingers unbend a little under the load, so N falls as the load grows."""
    obj = gripper_model.OBJECTS["glass"]
    own = gripper.run_grasp("glass", 100 * KPA)
    mu = max(finger_model.FINGER_FRICTION[0], obj.friction)
    limit_kg = mu * own.squeeze_n / 9.81
    payload, _ = gripper.payload_kg("glass", 100 * KPA, tolerance_kg=0.004)
    assert obj.mass_kg < payload < limit_kg + 0.004
    assert payload > 0.5 * limit_kg


def test_disk_needs_the_inner_finger_circle():
    """On edge, every finger is 0.75 R from the disk's best plane: at R = 44 mm (33 mm) a pad
    reaching 35 mm sideways at 100 kPa barely touches it and the disk stays in its cradle; on
    the 32 mm circle (24 mm) the fingers press it at part bend and lift it."""
    reach = analytic.reachable_angle_rad(math.pi / 2, P)  # the pads' sideways reach
    # The reach is the dual-chamber bend at the 100 kPa maximum: the seed's FEM 66 deg, within 5%.
    assert math.degrees(reach) == pytest.approx(66.0, rel=0.05)
    params = gripper_model.DEFAULT_GRIPPER
    outer = dataclasses.replace(params, disk_finger_circle_radius_m=params.finger_circle_radius_m)
    assert not gripper.run_grasp("disk", 100 * KPA, params=outer).held
    inner = gripper.run_grasp("disk", 100 * KPA, params=params)
    assert inner.held and inner.squeeze_n > 0.1


def test_grip_needs_pressure():
    """At 20 kPa the fingers bend ~12 deg and barely touch: the ball stays on the table."""
    result = gripper.run_grasp("ball", 20 * KPA)
    assert not result.held
    assert result.lift_m < 0.01


def test_thread_couples_turn_and_advance():
    """Driven by the scripted gait, the bulb advances one pitch (3.63 mm, E27) per turn."""
    env = suite.load("gripper", "screw_bulb", task_kwargs={"random": 0, "time_limit": 6.0})
    policy = suite.policies("gripper")["screw_bulb"](env)
    ts = env.reset()
    while not ts.last():
        ts = env.step(policy(ts))
    turn, depth = env.physics.bulb_turn(), env.physics.seated_depth()
    assert turn < -math.radians(60)  # clockwise seen from above: screwing in
    pitch = gripper_model.DEFAULT_GRIPPER.thread_pitch_m
    assert_allclose(depth, -turn / (2 * math.pi) * pitch, rtol=0.01)


def test_scripted_gait_seats_the_bulb():
    """The scripted policy (seed Fig. 18's twist gait) seats the bulb within the time limit
    (30 s) and it stays seated for the next gait cycle; the run stops one cycle after seating."""
    env = suite.load("gripper", "screw_bulb", task_kwargs={"random": 0})
    policy = suite.policies("gripper")["screw_bulb"](env)
    cycle = gripper.ScrewGait().cycle_s()
    ts = env.reset()
    seated_at = None
    while not ts.last():
        ts = env.step(policy(ts))
        if seated_at is None and ts.reward > 0.99:
            seated_at = env.physics.data.time
        if seated_at is not None and env.physics.data.time >= seated_at + cycle:
            break
    assert seated_at is not None and seated_at < env.physics.data.time <= 30.0
    assert ts.reward > 0.99
    assert env.physics.seated_depth() == pytest.approx(
        gripper_model.DEFAULT_GRIPPER.seated_depth_m, abs=2e-4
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


@pytest.mark.parametrize("name", ["bulb", "disk", "glass", "ball"])
def test_grasp_policy_lifts_each_object(name):
    """The scripted `grasp` policy through the task (flange setting per drawn object)."""
    env = suite.load("gripper", "grasp", task_kwargs={"random": 0, "objects": (name,)})
    policy = suite.policies("gripper")["grasp"](env)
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
