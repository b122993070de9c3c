"""The jumper's fast paths against their references, bit for bit (zero tolerance).

`snap.advance` steps the rest of a call in one `mj_step(m, d, n)` where every check left is a
no-op (snapped, or the activation and the command both below p_c: `Latch.cannot_fire`);
`snap.FAST_FORWARD = False` checks every 0.1 ms as before. `simulate_jump` restores the latched
phase (settling, inflation) from the scene's shared trajectory (`presnap`);
`simulate.PRESNAP = False` steps it. The dm_control task computes its reward terms once per
step (the reward and the observation share them)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from softjump import suite
from softjump.jumper import SnapModel, presnap, simulate, simulate_jump, snap
from softjump.jumper.model import Pillar


def _pillar_rollout(monkeypatch, fast: bool):
    monkeypatch.setattr(snap, "FAST_FORWARD", fast)
    env = suite.load("jumper", "pillar", task_kwargs={"random": 3})
    ts = env.reset()
    rows = [tuple(np.asarray(v).copy() for v in ts.observation.values())]
    for k in range(70):  # rest, a fill below p_c, then the full supply: it snaps and flies
        action = [-1.0] if k < 10 else [-0.7] if k < 25 else [1.0]
        ts = env.step(action)
        rows.append((ts.reward, *(np.asarray(v).copy() for v in ts.observation.values())))
    assert env.task.snapped
    return rows


def test_pillar_task_fast_forward_is_the_reference_bit_for_bit(monkeypatch):
    fast, ref = _pillar_rollout(monkeypatch, True), _pillar_rollout(monkeypatch, False)
    for a, b in zip(fast, ref, strict=True):
        for x, y in zip(a, b, strict=True):
            np.testing.assert_array_equal(x, y)


@pytest.mark.parametrize("pressure_pa", [40e3, 80e3])
def test_simulate_jump_fast_forward_is_the_reference_bit_for_bit(monkeypatch, pressure_pa):
    monkeypatch.setattr(snap, "FAST_FORWARD", True)
    fast = simulate_jump(pressure_pa)
    monkeypatch.setattr(snap, "FAST_FORWARD", False)
    ref = simulate_jump(pressure_pa)
    for field in dataclasses.fields(ref):
        np.testing.assert_array_equal(
            np.asarray(getattr(fast, field.name)), np.asarray(getattr(ref, field.name))
        )


def _fields_equal(a, b) -> None:
    for field in dataclasses.fields(b):
        x, y = getattr(a, field.name), getattr(b, field.name)
        if x is None or y is None:
            assert x is y, field.name
        else:
            np.testing.assert_array_equal(np.asarray(x), np.asarray(y), err_msg=field.name)


PC_PA = SnapModel.load().snap_pressure_pa


@pytest.mark.parametrize(
    "kwargs",
    [
        {"pressure_pa": PC_PA},  # the longest fill (46 ms): the 1e-4 band of p_c
        {"pressure_pa": 39e3, "until": "x", "until_x_m": 0.05},
        {"pressure_pa": 160e3},
        {"mode": "quasi_static"},
        {"pressure_pa": 50e3, "start_x_m": 0.01},
        {"pressure_pa": 39e3, "pillar": Pillar(0.08, 0.13), "until": "rest"},
    ],
)
def test_simulate_jump_presnap_is_the_reference_bit_for_bit(monkeypatch, kwargs):
    # The latched phase restored from the scene's shared trajectory (softjump.jumper.presnap)
    # against stepping it; twice, so the second run restores from the trajectory the first built.
    monkeypatch.setattr(simulate, "PRESNAP", False)
    ref = simulate_jump(**kwargs)
    monkeypatch.setattr(simulate, "PRESNAP", True)
    presnap._shared.clear()
    for _ in range(2):
        _fields_equal(simulate_jump(**kwargs), ref)


def test_reward_terms_once_per_step_are_the_fresh_ones():
    env = suite.load("jumper", "pillar", task_kwargs={"random": 1})
    env.reset()
    task, physics = env.task, env.physics
    for k in range(30):
        ts = env.step([1.0] if k > 5 else [-1.0])
        fresh = task.reward_terms(physics)
        assert ts.reward == float(np.prod(list(fresh.values())))
        assert {k: float(ts.observation[f"reward_{k}"][0]) for k in fresh} == fresh
    physics.data.qpos[0] += 0.05  # a state changed by hand is never served stale
    physics.forward()
    assert (
        task.get_observation(physics)["reward_on_target"][0]
        == (task.reward_terms(physics)["on_target"])
    )
    assert task.get_reward(physics) == float(np.prod(list(task.reward_terms(physics).values())))


@pytest.mark.parametrize("terrain", ["flat", "stones"])
def test_hop_fast_flight_is_the_reference_bit_for_bit(monkeypatch, terrain):
    """`hop.FAST_FLIGHT` (a flight's chunks straight to MuJoCo, in one `Cycle.fly` call without
    `on_step`) against `snap.advance` chunk by chunk, and the
    robot's contact and speed readings against np.isin and np.linalg.norm at every chunk."""
    from softjump.jumper import hop

    robots = {}

    def check(model, data):
        robot = robots.setdefault(id(data), hop._Robot(model, data))
        geoms = data.contact.geom[: data.ncon]
        assert robot.in_contact() == bool(np.isin(geoms, robot.geoms).any())
        assert robot.speed() == float(np.linalg.norm(data.qvel[:3]))

    fast = hop.hop(hop.DEFAULT_PRESSURE_PA, 3, terrain, 0, on_step=check)
    assert _same(hop.hop(hop.DEFAULT_PRESSURE_PA, 3, terrain, 0).summary(), fast.summary())
    monkeypatch.setattr(hop, "FAST_FLIGHT", False)
    reference = hop.hop(hop.DEFAULT_PRESSURE_PA, 3, terrain, 0)
    assert fast.jumps[0].jumped  # a flight to compare
    assert _same(fast.summary(), reference.summary())


def _same(a, b) -> bool:
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return np.array_equal(a, b)
    return a == b
