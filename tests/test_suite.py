"""Contract over every task (dm_control suite_test.py): specs, finite observations, rewards in
[0, 1], determinism under a seed, and clear errors for unknown names."""

from __future__ import annotations

import numpy as np
import pytest

from softjump import suite
from softjump.validation import InputError

_STEPS = 30


def test_every_domain_is_found():
    assert ("jumper", "pillar") in suite.ALL_TASKS
    assert ("jumper", "bottle_escape") in suite.ALL_TASKS
    assert set(suite.BENCHMARKING) <= set(suite.ALL_TASKS)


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
