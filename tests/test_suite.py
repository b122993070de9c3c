"""Contract over every task (dm_control suite_test.py): specs, finite observations, rewards in
[0, 1], determinism under a seed, and clear errors for unknown names."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from softjump import suite
from softjump.validation import InputError

_STEPS = 30


def _readme_tasks() -> set[tuple[str, str]]:
    """The (domain, task) rows of README's "Domains and tasks" table."""
    text = (Path(__file__).resolve().parents[1] / "README.md").read_text()
    return set(re.findall(r"^\| `(\w+)` \| `(\w+)` \|", text, flags=re.MULTILINE))


def test_every_task_the_readme_lists_is_registered():
    assert set(suite.ALL_TASKS) == _readme_tasks()
    assert len(suite.ALL_TASKS) == 13
    assert set(suite.BENCHMARKING) <= set(suite.ALL_TASKS)


def _episode_return(domain, task, scripted):
    env = suite.load(domain, task, task_kwargs={"random": 1})
    policy = suite.policies(domain)[task](env) if scripted else None
    zero = env.task.action_map.rest()  # every line at zero (softjump.actions)
    time_step, total = env.reset(), 0.0
    for _ in range(10_000):  # the longest episode has 3000 control steps
        time_step = env.step(policy(time_step) if scripted else zero)
        total += time_step.reward
        if time_step.last():
            return total
    raise AssertionError(f"{domain}/{task}: the episode did not end")


@pytest.mark.parametrize("domain, task", suite.ALL_TASKS)
def test_the_scripted_policy_earns_more_than_doing_nothing(domain, task):
    """Each reward pays for the task being done: doing nothing earns less than half of what
    the task's own scripted policy (the seed's gait, design or timing) earns."""
    assert 2.0 * _episode_return(domain, task, False) < _episode_return(domain, task, True)


def _rollout(domain, task, seed):
    env = suite.load(domain, task, task_kwargs={"random": seed})
    spec = env.action_spec()
    rng = np.random.default_rng(seed)
    time_step = env.reset()
    observations, rewards = [time_step.observation], []
    for _ in range(_STEPS):
        action = rng.uniform(spec.minimum, spec.maximum, spec.shape)
        time_step = env.step(action)
        observations.append(time_step.observation)
        rewards.append(time_step.reward)
    return env, observations, rewards


@pytest.mark.parametrize("domain, task", suite.ALL_TASKS)
def test_task_contract(domain, task):
    env, observations, rewards = _rollout(domain, task, seed=1)
    obs_spec = env.observation_spec()
    for observation in observations:
        assert set(observation) == set(obs_spec)
        for name, value in observation.items():
            value = np.asarray(value)
            assert value.shape == obs_spec[name].shape, name
            assert np.all(np.isfinite(value)), name
    assert all(0.0 <= r <= 1.0 for r in rewards)
    _, again, again_rewards = _rollout(domain, task, seed=1)
    for a, b in zip(observations, again):
        for name in a:
            np.testing.assert_array_equal(a[name], b[name])
    np.testing.assert_array_equal(rewards, again_rewards)


def test_unknown_names_are_named():
    with pytest.raises(InputError, match="'nope'"):
        suite.load("nope", "pillar")
    with pytest.raises(InputError, match="'nope'"):
        suite.load("jumper", "nope")
