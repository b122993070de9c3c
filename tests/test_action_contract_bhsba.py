"""The `bhsba` domain's action contract (softjump.actions): [-1, 1] per named physical element,
ActionError on a wrong shape or a non-finite element, clipping recorded, and task keyword
arguments checked with the keyword and the value in the message."""

from __future__ import annotations

import numpy as np
import pytest

from softjump import suite
from softjump.actions import ActionError
from softjump.tasks import bhsba as bhsba_tasks
from softjump.validation import InputError

TASKS = ("swing", "crawl", "swim", "grasp")
_N = {"swing": 2, "crawl": 2, "swim": 2, "grasp": 5}


@pytest.fixture(scope="module", params=TASKS)
def env(request):
    env = suite.load("bhsba", request.param, task_kwargs={"random": 0})
    env.reset()
    return env


def _task(env) -> str:
    return env.task.action_map.task.split("/")[1]


def test_the_spec_is_normalised_and_names_unit_suffixed_elements(env):
    spec = env.action_spec()
    n = _N[_task(env)]
    assert spec.shape == (n,)
    np.testing.assert_array_equal(spec.minimum, -np.ones(n))
    np.testing.assert_array_equal(spec.maximum, np.ones(n))
    names = env.task.action_map.names
    assert len(names) == n and all(name.endswith(("_pa", "_m")) for name in names)
    top = env.physics.max_pressure_pa()
    faces = 4 if _task(env) == "grasp" else 2
    np.testing.assert_array_equal(env.task.action_map.low, np.zeros(n))
    np.testing.assert_array_equal(env.task.action_map.high[:faces], np.full(faces, top))


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_a_non_finite_element_names_the_task_and_the_element(env, bad):
    action = np.zeros(_N[_task(env)])
    action[-1] = bad
    name = env.task.action_map.names[-1]
    with pytest.raises(ActionError, match=rf"bhsba/{_task(env)}: .*{name}"):
        env.step(action)


def test_a_wrong_length_or_shape_is_refused_not_cut_or_stretched(env):
    n = _N[_task(env)]
    for action in (np.zeros(n - 1), np.zeros(n + 1), np.zeros((1, n)), 0.0, "up"):
        with pytest.raises(ActionError, match=rf"bhsba/{_task(env)}: action must be {n} numbers"):
            env.step(action)


def test_out_of_range_is_clipped_to_the_bounds_and_recorded(env):
    n = _N[_task(env)]
    action = np.zeros(n)
    action[0], action[1] = 3.0, -7.5
    env.step(action)
    expected = np.zeros(n, dtype=bool)
    expected[:2] = True
    np.testing.assert_array_equal(env.task.last_action_clipped, expected)
    command = env.physics.commanded_pressures()
    assert command[0] == env.physics.max_pressure_pa()
    assert command[1] == 0.0
    env.step(np.zeros(n))
    assert not env.task.last_action_clipped.any()
    if _task(env) == "grasp":
        action = np.zeros(n)
        action[-1] = 1.5
        env.step(action)
        assert env.task.last_action_clipped[-1]
        assert env.physics.named.data.ctrl["lift"] == pytest.approx(
            bhsba_tasks.GRIPPER_LIFT_RANGE_M, abs=0.0
        )


def test_the_scripted_policies_command_within_the_bounds(env):
    policy = bhsba_tasks.POLICIES[_task(env)](env)
    time_step = env.reset()
    for _ in range(40):
        action = policy(time_step)
        assert np.all(np.abs(action) <= 1.0)
        time_step = env.step(action)
        assert not env.task.last_action_clipped.any()


@pytest.mark.parametrize(
    "task, kwargs, match",
    [
        ("swing", {"variant": "nope"}, r"variant .*'nope'"),
        ("crawl", {"variant": 3}, r"variant .*3"),
        ("swim", {"pretension_m": float("nan")}, r"pretension_m .*nan"),
        ("grasp", {"pretension_m": -1e-3}, r"pretension_m .*-0.001"),
        ("crawl", {"slope_rad": 2.0}, r"slope_rad .*2.0"),
        ("swing", {"time_limit": 0.0}, r"time_limit .*0.0"),
    ],
)
def test_a_bad_task_keyword_names_itself_and_its_value(task, kwargs, match):
    with pytest.raises(InputError, match=match):
        suite.load("bhsba", task, task_kwargs=kwargs)
