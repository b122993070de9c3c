"""`import softjump.gym`: every suite task as a Gymnasium env that passes gymnasium's checker."""

from __future__ import annotations

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env

import softjump.gym as sgym
from softjump import suite


def test_every_suite_task_is_registered_in_camel_case():
    assert len(sgym.ENV_IDS) == len(suite.ALL_TASKS)
    assert set(sgym.ENV_IDS) <= set(gymnasium.registry)
    for name in ("softjump/JumperPillar-v0", "softjump/BhsbaSwing-v0"):
        assert name in sgym.ENV_IDS
    assert sgym.env_id("jumper", "bottle_escape") == "softjump/JumperBottleEscape-v0"


@pytest.mark.parametrize("env_id", sgym.ENV_IDS)
def test_check_env_passes_and_renders(env_id):
    env = gymnasium.make(env_id, render_mode="rgb_array")
    check_env(env.unwrapped)  # spaces, seeding, determinism, render modes, close
    env.reset(seed=1)
    frame = env.render()
    assert frame.shape == (480, 640, 3) and frame.dtype == np.uint8
    assert frame.std() > 1.0  # a scene, not a blank buffer
    env.close()


@pytest.mark.parametrize("env_id", ["softjump/JumperPillar-v0", "softjump/GripperGrasp-v0"])
def test_spaces_are_the_dm_control_specs(env_id):
    env = gymnasium.make(env_id).unwrapped
    spec = env.dm_env.action_spec()
    np.testing.assert_array_equal(env.action_space.low, np.broadcast_to(spec.minimum, spec.shape))
    np.testing.assert_array_equal(env.action_space.high, np.broadcast_to(spec.maximum, spec.shape))
    obs_spec = env.dm_env.observation_spec()
    assert env.observation_space.shape == (sum(int(np.prod(s.shape)) for s in obs_spec.values()),)
    obs, _ = env.reset(seed=0)
    time_step_obs = env.dm_env.task.get_observation(env.dm_env.physics)
    np.testing.assert_array_equal(obs, np.concatenate([v.ravel() for v in time_step_obs.values()]))


def test_seeded_resets_repeat_and_different_seeds_draw_other_pillars():
    a = gymnasium.make("softjump/JumperPillar-v0").unwrapped
    b = gymnasium.make("softjump/JumperPillar-v0").unwrapped
    pillars = []
    for seed in (3, 3, 4):
        obs_a, _ = a.reset(seed=seed)
        obs_b, _ = b.reset(seed=seed)
        np.testing.assert_array_equal(obs_a, obs_b)
        pillars.append((a.dm_env.task.pillar.distance_m, a.dm_env.task.pillar.height_m))
        action = np.array([0.5 * (a.action_space.low[0] + a.action_space.high[0])])
        for _ in range(5):
            step_a, step_b = a.step(action), b.step(action)
            np.testing.assert_array_equal(step_a[0], step_b[0])
            assert step_a[1] == step_b[1]
    assert pillars[0] == pillars[1] != pillars[2]


def test_dict_observations():
    env = gymnasium.make("softjump/BhsbaSwing-v0", flatten_observations=False).unwrapped
    obs, _ = env.reset(seed=0)
    assert isinstance(env.observation_space, gymnasium.spaces.Dict)
    assert list(obs) == list(env.dm_env.observation_spec())
    assert env.observation_space.contains(obs)
    obs, reward, terminated, truncated, _ = env.step(env.action_space.sample())
    assert env.observation_space.contains(obs) and 0.0 <= reward <= 1.0
    assert (terminated, truncated) == (False, False)  # one step into a 2+ s episode


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_make_vec(mode):
    envs = gymnasium.make_vec("softjump/JumperPillar-v0", num_envs=2, vectorization_mode=mode)
    try:
        obs, _ = envs.reset(seed=[5, 6])
        single = gymnasium.make("softjump/JumperPillar-v0").unwrapped
        np.testing.assert_array_equal(obs[0], single.reset(seed=5)[0])
        np.testing.assert_array_equal(obs[1], single.reset(seed=6)[0])
        actions = envs.action_space.sample()
        obs, rewards, terminated, truncated, _ = envs.step(actions)
        assert obs.shape == (2, *single.observation_space.shape)
        assert rewards.shape == (2,) and np.all((rewards >= 0.0) & (rewards <= 1.0))
        assert not terminated.any() and not truncated.any()
    finally:
        envs.close()
