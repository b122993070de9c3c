"""MuJoCo's runtime warnings captured instead of printed (and logged to MUJOCO_LOG.TXT in the
working directory), so a run that goes unstable ends in one clear softjump error.

MuJoCo has one process-wide warning handler, and MuJoCo calls it in the thread that warns. While
any block captures, a dispatcher is installed that hands each warning to the innermost capture
of the thread that raised it, so runs on parallel threads (`softjump sweep`) each see their own
warnings; when the last capture ends the previous handler comes back.
"""

from __future__ import annotations

import contextlib
import sys
import threading
from collections.abc import Callable, Iterator

import mujoco

_local = threading.local()
_lock = threading.Lock()
_active = 0  # captures open in all threads
_previous: Callable[[str], None] | None = None


def _dispatch(message: str) -> None:
    stack = getattr(_local, "stack", None)
    if stack:
        stack[-1].append(message)
    elif _previous is not None:
        _previous(message)
    else:  # a thread that captures nothing, while another does: MuJoCo would have printed it
        print(f"WARNING: {message}", file=sys.stderr)


@contextlib.contextmanager
def captured() -> Iterator[list[str]]:
    """Collect MuJoCo's warning texts raised in this thread into the yielded list while the
    block runs; the previous handler (usually none: print and log) comes back afterwards."""
    global _active, _previous
    messages: list[str] = []
    with _lock:
        if _active == 0:
            _previous = mujoco.get_mju_user_warning()
            mujoco.set_mju_user_warning(_dispatch)
        _active += 1
    stack = _local.__dict__.setdefault("stack", [])
    stack.append(messages)
    try:
        yield messages
    finally:
        stack.pop()
        with _lock:
            _active -= 1
            if _active == 0:
                mujoco.set_mju_user_warning(_previous)
                _previous = None
