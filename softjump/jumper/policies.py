"""Scripted policies of the jumper's dm_control tasks (`tasks/jumper.py` POLICIES): the seed's
strategy, design the inflation, then command it (seed 000 §3.3-3.4)."""

from __future__ import annotations

import functools

import numpy as np

from softjump.jumper.design import design_bottle_into, design_pillar, escape_table
from softjump.jumper.simulate import simulate_jump


def pillar(env):
    """Command the designed pressure for the episode's pillar (seed 000 §3.3 strategy)."""
    state = {}

    def policy(time_step):
        task = env.task
        key = (task.pillar.distance_m, task.pillar.height_m)
        if state.get("key") != key:
            state["key"] = key
            state["pressure"] = design_pillar(*key).pressure_pa
        return task.action_map.to_normalised([state["pressure"]])

    return policy


def bottle_escape(env):
    """The pressure whose jump threads the neck from the episode's start spot."""
    state = {}

    def policy(time_step):
        start = float(env.physics.named.data.qpos["root"][0])
        if not env.task.snapped and state.get("start") != start:
            state["start"] = start
            pressures, starts = escape_table()
            state["pressure"] = float(np.interp(start, starts[::-1], pressures[::-1]))
        return env.task.action_map.to_normalised([state.get("pressure", 0.0)])

    return policy


def bottle_enter(env):
    """The into design's pressure (its start is the episode's, within 1 mm)."""
    pressure = design_bottle_into().pressure_pa
    return lambda time_step: env.task.action_map.to_normalised([pressure])


_HOP_GRID_PA = (30e3, 35e3, 40e3, 45e3, 50e3, 60e3, 70e3)  # presets the hop policy chooses from
_SETTLE_BACK_M = 0.02  # C rests up to ~6 mm behind its touch-down (README); 20 mm kept in hand


@functools.lru_cache(maxsize=1)
def _landing_ranges() -> tuple[tuple[float, float], ...]:
    return tuple((p, simulate_jump(p).landing_range_m) for p in _HOP_GRID_PA)


def hop(env):
    """The lowest preset whose single flat jump lands beyond the episode's goal."""

    def policy(time_step):
        goal = env.task.goal_m + _SETTLE_BACK_M
        ranges = _landing_ranges()
        pressure = next((p for p, r in ranges if r >= goal), ranges[-1][0])
        return env.task.action_map.to_normalised([pressure])

    return policy


# The first snap under the clods never flies (C rises 4 mm at 40-150 kPa); the second, at
# 150 kPa, rises 93 mm and rests upright 77 mm out, clear of the layer; at 40 and 60 kPa it
# tips over inside it (models/jumper/README.md, "Continuous jumping").
ESCAPE_PRESSURE_PA = 150.0e3


def escape_sand(env):
    """150 kPa, snap after snap (the cycle re-arms), until the robot is out of the layer."""
    return lambda time_step: env.task.action_map.to_normalised([ESCAPE_PRESSURE_PA])
