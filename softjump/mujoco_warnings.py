"""MuJoCo's runtime warnings captured instead of printed (and logged to MUJOCO_LOG.TXT in the
working directory), so a run that goes unstable ends in one clear softjump error."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

import mujoco


@contextlib.contextmanager
def captured() -> Iterator[list[str]]:
    """Collect MuJoCo's warning texts into the yielded list while the block runs; the previous
    handler (usually none: print and log) comes back afterwards."""
    messages: list[str] = []
    previous = mujoco.get_mju_user_warning()
    mujoco.set_mju_user_warning(messages.append)
    try:
        yield messages
    finally:
        mujoco.set_mju_user_warning(previous)
