"""The action contract of the four-chamber tasks (softjump.actions): [-1, 1] per line, one
ActionError naming the task and the element for a bad action, clipping recorded, and task
keyword arguments refused by name."""

from __future__ import annotations

import math

import numpy as np
import pytest

from softjump import suite
from softjump.actions import ActionError
from softjump.fourchamber.params import DEFAULT
from softjump.validation import InputError

TASKS = [("crawler", "crawl"), ("crawler", "crawl_to"), ("gripper", "grasp"),
         ("gripper", "screw_bulb")]  # fmt: skip
MAX_VACUUM_PA = 40.0e3  # crawler_params.DEFAULT_CRAWLER.max_vacuum_pa


@pytest.fixture(scope="module", params=TASKS, ids=lambda t: "/".join(t))
def env(request):
    domain, task = request.param
    return suite.load(domain, task, task_kwargs={"random": 0})


def _capture(env) -> list:
    """Record the physical command each step hands the pneumatics (Pa)."""
    seen = []
    if env.task.action_map.task.startswith("crawler"):
        drive = env.physics.drive
        step = drive.step
        drive.step = lambda command, dt, data: (seen.append(np.array(command)),
                                                step(command, dt, data))  # fmt: skip
    else:
        set_command = env.physics.set_command
        env.physics.set_command = lambda command: (seen.append(np.array(command)),
                                                   set_command(command))  # fmt: skip
    return seen


def test_spec_is_normalised_and_named_in_si(env):
    spec = env.action_spec()
    np.testing.assert_array_equal(spec.minimum, -1.0)
    np.testing.assert_array_equal(spec.maximum, 1.0)
    names = env.task.action_map.names
    assert len(names) == spec.shape[0] and all(n.endswith("_pa") for n in names)
    np.testing.assert_array_equal(env.task.action_map.low, 0.0)
    if env.task.action_map.task.startswith("crawler"):
        expected = [DEFAULT.max_pressure_pa] * 4 + [MAX_VACUUM_PA] * 2
    else:
        expected = [DEFAULT.max_pressure_pa] * 12
    np.testing.assert_array_equal(env.task.action_map.high, expected)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_action_names_task_and_element(env, bad):
    env.reset()
    action = np.zeros(env.action_spec().shape)
    action[2] = bad
    name = env.task.action_map.names[2]
    with pytest.raises(ActionError, match=rf"{env.task.action_map.task}: .*element 2 \({name}\)"):
        env.step(action)


@pytest.mark.parametrize("delta", [-1, 1])
def test_wrong_length_action_is_refused(env, delta):
    env.reset()
    n = env.action_spec().shape[0]
    with pytest.raises(ActionError, match=rf"{env.task.action_map.task}: action must be {n}"):
        env.step(np.zeros(n + delta))


def test_out_of_range_action_is_clipped_and_recorded(env):
    env.reset()
    seen = _capture(env)
    n = env.action_spec().shape[0]
    action = np.zeros(n)
    action[0], action[1] = 3.0, -2.5
    env.step(action)
    clipped = env.task.last_action_clipped
    assert clipped.dtype == bool and clipped.shape == (n,)
    assert clipped[0] and clipped[1] and not clipped[2:].any()
    command = seen[-1]
    assert command[0] == env.task.action_map.high[0]  # the upper bound, exactly
    assert command[1] == env.task.action_map.low[1] == 0.0
    np.testing.assert_allclose(command[2:], 0.5 * env.task.action_map.high[2:])
    env.step(np.zeros(n))  # an in-range action clears the record
    assert not env.task.last_action_clipped.any()


def test_scripted_policy_commands_through_the_normalised_map(env):
    """The scripted policies speak [-1, 1]; their physical commands are the ones before."""
    domain = env.task.action_map.task.split("/")[0]
    task = env.task.action_map.task.split("/")[1]
    ts = env.reset()
    seen = _capture(env)
    policy = suite.policies(domain)[task](env)
    for _ in range(3):
        action = policy(ts)
        assert np.all(np.abs(action) <= 1.0)
        ts = env.step(action)
    assert not env.task.last_action_clipped.any()
    assert np.all(seen[-1] >= 0.0) and np.all(seen[-1] <= env.task.action_map.high)


@pytest.mark.parametrize("domain, task", TASKS)
@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"time_limit": -1.0}, "time_limit must be > 0"),
        ({"time_limit": math.nan}, "time_limit must be finite"),
        ({"time_limit": "10"}, "time_limit must be a number"),
        ({"random": "seed"}, "random must be None, an integer seed"),
        ({"random": -3}, r"random seed must be in \[0, 2\*\*32\), got -3"),
        ({"environment_kwargs": 5}, "environment_kwargs must be a dict"),
    ],
)
def test_bad_task_kwarg_is_named(domain, task, kwargs, message):
    with pytest.raises(InputError, match=rf"{domain}/{task}: {message}"):
        suite.load(domain, task, task_kwargs=kwargs)


@pytest.mark.parametrize(
    "task, kwargs, message",
    [
        ("grasp", {"objects": ("teapot",)}, "'teapot'"),
        ("grasp", {"objects": "ball"}, "objects must be a non-empty list"),
        ("grasp", {"objects": ()}, "objects must be a non-empty list"),
        ("grasp", {"objects": (3,)}, "3 is not a name"),
        ("grasp", {"dynamics": "no"}, "dynamics must be True or False, got 'no'"),
        ("screw_bulb", {"hysteresis": 0}, "hysteresis must be True or False, got 0"),
    ],
)
def test_bad_gripper_kwarg_is_named(task, kwargs, message):
    with pytest.raises(InputError, match=message):
        suite.load("gripper", task, task_kwargs=kwargs)
