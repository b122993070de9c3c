"""A task's value computed once per physics state.

dm_control asks a task for the reward and then for the observation of the same step; both need
the same reward terms. The cache is keyed on the time and the state's bytes (positions,
velocities, actuator activations), so a changed state is never served stale, and a task clears
it at each episode's start.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any


def once_per_state(owner: Any, physics, compute: Callable[[Any], Any]) -> Any:
    """`compute(physics)`, or the value it gave for this same state (kept on `owner`)."""
    d = physics.data.ptr
    key = (d.time, d.qpos.tobytes(), d.qvel.tobytes(), d.act.tobytes())
    cached = getattr(owner, "_state_cache", None)
    if cached is not None and cached[0] == key:
        return cached[1]
    value = compute(physics)
    owner._state_cache = (key, value)
    return value


def clear(owner: Any) -> None:
    """Forget the cached value (an episode's start: its draws change what the value means)."""
    owner._state_cache = None
