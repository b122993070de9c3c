"""The jumper's dm_control tasks: the snap happens at p_c through the one snap path that
`simulate_jump` uses, scripted policies solve both tasks, actions and kwargs follow the contract."""

from __future__ import annotations

import numpy as np
import pytest

from softjump import suite
from softjump.actions import ActionError
from softjump.jumper import SnapModel, episodes, model, simulate_jump
from softjump.validation import InputError

_POLICIES = suite.policies("jumper")


def _run(env, policy):
    time_step = env.reset()
    while not time_step.last():
        time_step = env.step(policy(time_step))
    return time_step


def test_supply_below_snap_pressure_never_snaps():
    snap = SnapModel.load()
    env = suite.load("jumper", "pillar", task_kwargs={"random": 0, "time_limit": 0.3})
    below = env.task.action_map.to_normalised([0.9 * snap.snap_pressure_pa])
    last = _run(env, lambda ts: below)
    assert not env.task.snapped
    np.testing.assert_allclose(last.observation["bar_angle"][0], snap.theta_1_rad, atol=2e-3)
    # The chamber settles at the supply pressure (first-order line, 5 ms time constant).
    np.testing.assert_allclose(
        last.observation["chamber_pressure"][0], 0.9 * snap.snap_pressure_pa, rtol=1e-3
    )


def test_snap_fires_when_the_chamber_reaches_p_c():
    snap = SnapModel.load()
    env = suite.load("jumper", "pillar", task_kwargs={"random": 0, "time_limit": 0.05})
    time_step = env.reset()
    action = env.task.action_map.to_normalised([60e3])
    for _ in range(round(0.05 / env.control_timestep())):  # the episode's steps
        before = env.physics.chamber_pressure()
        time_step = env.step(action)
        if env.task.snapped:
            break
    assert env.task.snapped, "no snap within the 50 ms episode at 60 kPa"
    assert before < snap.snap_pressure_pa <= env.physics.chamber_pressure()
    for _ in range(5):
        time_step = env.step(action)
    assert time_step.observation["bar_angle"][0] > snap.theta_1_rad + 0.1


@pytest.mark.slow
def test_scripted_pillar_policy_comes_to_rest_on_the_seed_pillar():
    env = suite.load(
        "jumper", "pillar", task_kwargs={"random": 0, "distance_m": 0.07, "height_m": 0.09}
    )
    last = _run(env, _POLICIES["pillar"](env))
    assert last.reward > 0.95
    assert last.observation["centroid_position"][2] > 0.09


@pytest.mark.slow
def test_scripted_bottle_policy_gets_out():
    env = suite.load("jumper", "bottle_escape", task_kwargs={"random": 1})
    last = _run(env, _POLICIES["bottle_escape"](env))
    assert last.reward > 0.95
    assert np.hypot(*last.observation["centroid_position"][:2]) > 0.06


@pytest.mark.slow
def test_pillar_draws_stay_in_the_reachable_region():
    """The task draws l_p 60-80 mm by h_p 60-120 mm (models/jumper/README.md "Reach"), and the
    design lands the robot on the box's corners and on the first drawn pillars."""
    from softjump.jumper import design_pillar

    random = np.random.RandomState(0)
    pillars = [episodes.draw_pillar(random) for _ in range(2000)]
    for pillar in pillars:
        assert 0.06 <= pillar.distance_m <= 0.08 and 0.06 <= pillar.height_m <= 0.12
    corners = [(0.06, 0.06), (0.06, 0.12), (0.08, 0.06), (0.08, 0.12)]
    for distance_m, height_m in corners + [(p.distance_m, p.height_m) for p in pillars[:2]]:
        assert design_pillar(distance_m, height_m).verified


def test_the_task_and_simulate_jump_share_one_snap_path():
    """Same pillar, same preset pressure: the task's episode and `simulate_jump` give the same
    trajectory of C (one inflation -> snap -> latch path, softjump.jumper.snap)."""
    pressure_pa = 60e3
    pillar = model.Pillar(0.07, 0.09)
    jump = simulate_jump(pressure_pa, pillar=pillar, max_time_s=0.1, until="rest")
    env = suite.load(
        "jumper",
        "pillar",
        task_kwargs={"random": 0, "distance_m": 0.07, "height_m": 0.09, "time_limit": 0.1},
    )
    env.reset()
    action = env.task.action_map.to_normalised([pressure_pa])
    times, points = [], []
    while not env.task.snapped or len(times) < 40:
        env.step(action)
        if env.task.snapped:
            times.append(env.physics.data.time - env.physics.latch.snap_time_s)
            points.append(env.physics.centroid_position())
    assert env.physics.latch.budget == jump.energy
    expected = np.array([np.interp(times, jump.time_s, jump.centroid_m[:, k]) for k in range(3)])
    np.testing.assert_allclose(np.array(points), expected.T, atol=1e-9)


@pytest.mark.parametrize("task", ["pillar", "bottle_escape"])
def test_actions_follow_the_contract(task):
    env = suite.load("jumper", task, task_kwargs={"random": 0})
    env.reset()
    for bad, what in (([np.nan], "finite"), ([np.inf], "finite"), ([0.0, 0.0], "1 numbers")):
        with pytest.raises(ActionError, match=f"jumper/{task}.*{what}"):
            env.step(np.array(bad))
    env.step(np.array([3.0]))  # beyond +1: clipped to the supply maximum, and reported
    assert env.task.last_action_clipped.tolist() == [True]
    assert env.physics.data.ctrl[0] == env.task.params.max_pressure_pa
    env.step(np.array([0.5]))
    assert env.task.last_action_clipped.tolist() == [False]
    spec = env.action_spec()
    assert spec.minimum.tolist() == [-1.0] and spec.maximum.tolist() == [1.0]


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"distance_m": float("nan")}, "distance_m"),
        ({"distance_m": 80}, "distance_m"),
        ({"height_m": -0.1}, "height_m"),
        ({"time_limit": float("nan")}, "time_limit"),
        ({"time_limit": 0}, "time_limit"),
    ],
)
def test_bad_task_kwargs_are_refused_by_name(kwargs, message):
    with pytest.raises(InputError, match=message):
        suite.load("jumper", "pillar", task_kwargs=kwargs)
