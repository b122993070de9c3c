"""The tasks' per-step Python cut for speed gives the same episodes bit for bit: every reward
and observation of each task's scripted episode equals the one computed with dm_control's
`rewards.tolerance`, `np.prod` and named indexing (the reference paths, patched back in), and
the jumper's state accessors by id equal dm_control's named ones. Tolerance zero: the same
operations on the same doubles."""

from __future__ import annotations

import types

import numpy as np
import pytest
from dm_control.utils import rewards as dm_rewards

from softjump import suite

EPISODES = [
    ("jumper", "pillar", 150),
    ("crawler", "crawl", 80),
    ("bhsba", "crawl", 150),
    ("bhsba", "swing", 150),
    ("gripper", "grasp", 80),
]


def _dm_reference(monkeypatch, domain: str) -> None:
    """dm_control's tolerance and numpy's product back into the domain's task module."""
    module = suite.domain_module(domain)
    shim = types.SimpleNamespace(tolerance=lambda *a, **k: float(dm_rewards.tolerance(*a, **k)))
    monkeypatch.setattr(module, "rewards", shim)
    if hasattr(module, "math"):
        fake_math = types.SimpleNamespace(**vars(module.math))
        fake_math.prod = lambda values: np.prod(list(values))
        monkeypatch.setattr(module, "math", fake_math)


@pytest.mark.parametrize(("domain", "task", "steps"), EPISODES)
def test_episode_equals_the_dm_control_reference(
    monkeypatch, scripted_episode, domain, task, steps
):
    fast = scripted_episode(domain, task, steps, 2)
    _dm_reference(monkeypatch, domain)
    reference = scripted_episode(domain, task, steps, 2)
    assert any(r for r, _ in reference), "an episode that never scores tests nothing"
    for (r0, o0), (r1, o1) in zip(reference, fast, strict=True):
        assert r0 == r1
        assert o0.keys() == o1.keys() and all(np.array_equal(o0[k], o1[k]) for k in o0)


def test_jumper_accessors_by_id_equal_the_named_ones():
    env = suite.load("jumper", "pillar", task_kwargs={"random": 1})
    policy = suite.policies("jumper")["pillar"](env)
    time_step, physics = env.reset(), env.physics
    for _ in range(120):
        time_step = env.step(policy(time_step))
        named = physics.named.data
        assert np.array_equal(physics.centroid_position(), named.site_xpos["centroid"])
        assert physics.bar_angle() == float(named.qpos["bar_hinge"][0])
        axis = named.xmat["frame"].reshape(3, 3)[:, 2]
        assert physics.tilt() == float(np.arctan2(axis[0], axis[2]))
