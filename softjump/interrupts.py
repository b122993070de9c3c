"""SIGINT and SIGTERM as exceptions, so that `finally` blocks (temporary files) run on a signal.

Python turns SIGINT into KeyboardInterrupt; SIGTERM's default action ends the process at once,
leaving whatever a write had half done. Inside `raising()` SIGTERM raises `Terminated`, a
SystemExit with code 128 + 15 (so a program that does not catch it still exits 143, quietly),
and the first signal received is remembered (`received()`) so that the command line can report
it even if a cleanup raised something else on the way out. Handlers are only ever installed in
the main thread and only over the default action (a caller's own handler, or an inherited
SIG_IGN, is left alone).
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator

NAMES = {signal.SIGINT: "SIGINT", signal.SIGTERM: "SIGTERM"}
_received: list[int] = []  # signals caught since the outermost `raising()` block began
_depth = [0]  # `raising()` blocks open in the main thread


class Terminated(SystemExit):
    """SIGTERM arrived: exit status 128 + the signal number."""

    def __init__(self, signum: int):
        super().__init__(128 + signum)
        self.signum = signum


def received() -> int | None:
    """The first SIGINT / SIGTERM a `raising()` handler caught in this process, or None."""
    return _received[0] if _received else None


def exit_code(signum: int) -> int:
    """The shell's status for a command ended by `signum` (130 for SIGINT, 143 for SIGTERM)."""
    return 128 + signum


def _handler(signum, frame) -> None:
    if _received:  # already unwinding from the first one: let the cleanup finish
        return
    _received.append(signum)
    if signum == signal.SIGINT:
        raise KeyboardInterrupt
    raise Terminated(signum)


@contextlib.contextmanager
def raising(signals: tuple[int, ...] = (signal.SIGTERM,)) -> Iterator[None]:
    """Within the block, each of `signals` still at its default action raises (SIGINT:
    KeyboardInterrupt, SIGTERM: Terminated); the previous handlers come back afterwards."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    saved = {}
    for signum in signals:
        current = signal.getsignal(signum)
        if current in (signal.SIG_DFL, signal.default_int_handler):
            saved[signum] = signal.signal(signum, _handler)
    _depth[0] += 1
    try:
        yield
    finally:
        for signum, previous in saved.items():
            signal.signal(signum, previous)
        _depth[0] -= 1
        if not _depth[0]:
            _received.clear()
