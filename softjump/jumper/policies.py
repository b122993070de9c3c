"""Scripted policies of the jumper's dm_control tasks (`tasks/jumper.py` POLICIES): the seed's
strategy, design the inflation, then command it (seed 000 §3.3-3.4)."""

from __future__ import annotations

import numpy as np

from softjump.jumper.design import design_bottle_into, design_pillar, escape_table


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
