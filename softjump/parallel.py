"""Independent simulations on local threads, results in input order (the sweep's local engine).

MuJoCo releases the GIL inside `mj_step`, and every softjump run builds its own MjModel copy
and MjData, so threads run the C physics of several runs at once. `map_ordered` is what the
design searches and the fits use for batches of candidate runs: the results are the same list
the serial loop would give, whatever the number of workers. Inside a worker (a sweep's run, a
batch's item) it runs serially, so nested batches never oversubscribe the cores.
"""

from __future__ import annotations

import concurrent.futures
import os
import threading
from collections.abc import Callable, Iterable
from typing import TypeVar

T = TypeVar("T")
R = TypeVar("R")

_local = threading.local()


def default_workers() -> int:
    """Threads for a batch: $SOFTJUMP_THREADS if set, else the cores this process may use; 1
    inside a worker."""
    if getattr(_local, "worker", False):
        return 1
    if os.environ.get("SOFTJUMP_THREADS"):
        from softjump.validation import InputError

        value = os.environ["SOFTJUMP_THREADS"]
        if not value.isdigit() or int(value) < 1:
            raise InputError(f"SOFTJUMP_THREADS must be a whole number >= 1, got {value!r}")
        return int(value)
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def _as_worker(fn: Callable[[T], R], item: T) -> R:
    _local.worker = True
    try:
        return fn(item)
    finally:
        _local.worker = False


def mark_worker() -> None:
    """Declare the calling thread a worker of an outer pool (a sweep's thread)."""
    _local.worker = True


def map_ordered(fn: Callable[[T], R], items: Iterable[T], workers: int | None = None) -> list[R]:
    """[fn(x) for x in items] on up to `workers` threads (default: `default_workers()`)."""
    items = list(items)
    n = min(len(items), workers or default_workers())
    if n <= 1:
        return [fn(x) for x in items]
    with concurrent.futures.ThreadPoolExecutor(n, thread_name_prefix="softjump-batch") as pool:
        return list(pool.map(lambda x: _as_worker(fn, x), items))


def submit(fn: Callable[[], R], background: bool = False) -> concurrent.futures.Future:
    """Run fn() on a thread of its own now (serially, already done, inside a worker).

    `background`: the thread runs at a lower scheduling priority (nice + `BACKGROUND_NICE`,
    Linux), so the caller's batches keep the cores and it fills what they leave idle."""
    future: concurrent.futures.Future = concurrent.futures.Future()
    if default_workers() <= 1:
        try:
            future.set_result(fn())
        except BaseException as err:  # noqa: BLE001 (handed to the caller by result())
            future.set_exception(err)
        return future

    def run() -> None:
        _local.worker = True
        if background:
            _lower_priority()
        try:
            future.set_result(fn())
        except BaseException as err:  # noqa: BLE001
            future.set_exception(err)

    # Not a daemon: the interpreter waits for it at exit (a daemon thread still inside
    # mj_step while the interpreter finalises crashes it).
    threading.Thread(target=run, name="softjump-background").start()
    return future


class Deferred:
    """fn() on a thread of its own (as `submit`) once `start` is called, or at the latest when
    its result is asked for: work whose answer is needed last, started where cores fall idle."""

    def __init__(self, fn: Callable[[], R], background: bool = False):
        self._fn, self._background = fn, background
        self._future: concurrent.futures.Future | None = None
        self._lock = threading.Lock()

    def start(self) -> concurrent.futures.Future:
        with self._lock:
            if self._future is None:
                self._future = submit(self._fn, self._background)
            return self._future

    def result(self):
        return self.start().result()


class OnceCache:
    """Results by key, each computed once however many threads ask for it at the same time
    (the others wait for the first): a shared cache whose computations may be counted."""

    def __init__(self):
        self._done: dict = {}
        self._pending: dict = {}
        self._lock = threading.Lock()

    def get(self, key, compute: Callable[[], R]) -> R:
        with self._lock:
            if key in self._done:
                return self._done[key]
            future = self._pending.get(key)
            owner = future is None
            if owner:
                future = self._pending[key] = concurrent.futures.Future()
        if not owner:
            return future.result()
        try:
            value = compute()
        except BaseException as err:
            with self._lock:
                del self._pending[key]
            future.set_exception(err)
            raise
        with self._lock:
            self._done[key] = value
            del self._pending[key]
        future.set_result(value)
        return value


BACKGROUND_NICE = 10


def _lower_priority() -> None:
    """Raise the calling thread's nice value (on Linux a thread is its own task); nothing
    where the platform has no per-thread priority."""
    try:
        tid = threading.get_native_id()
        os.setpriority(os.PRIO_PROCESS, tid, os.getpriority(os.PRIO_PROCESS, tid) + BACKGROUND_NICE)
    except (AttributeError, OSError):
        pass


class Cancelled(Exception):
    """Raised inside a run that `first_in_order` no longer needs (see `check_cancelled`)."""


def check_cancelled() -> None:
    """Cancelled, if the calling thread runs a `first_in_order` item past the answer already
    found. Long runs call it now and then, so a finished scan frees its cores at once."""
    token = getattr(_local, "cancel", None)
    if token is not None and token.is_set():
        raise Cancelled


def _cancellable(fn: Callable[[T], R], item: T, token: threading.Event) -> R:
    _local.cancel = token
    try:
        return _as_worker(fn, item)
    finally:
        _local.cancel = None


def first_in_order(
    fn: Callable[[T], R],
    items: Iterable[T],
    accept: Callable[[R], bool],
    workers: int | None = None,
) -> tuple[int | None, dict[int, R]]:
    """(index of the first item whose fn(item) is accepted, or None; every result computed, by
    index): the serial scan's answer, with up to `workers` items in flight at once (no batch
    barrier). Items past the answer may have run too (their results are included); those
    still running when it is found are cancelled (`check_cancelled`). An error is raised only
    where the serial scan would have met it."""
    items = list(items)
    results: dict[int, R] = {}
    n = min(len(items), workers or default_workers())
    if n <= 1:
        for i, x in enumerate(items):
            results[i] = fn(x)
            if accept(results[i]):
                return i, results
        return None, results
    pool = concurrent.futures.ThreadPoolExecutor(n, thread_name_prefix="softjump-scan")
    token = threading.Event()
    pending: dict[concurrent.futures.Future, int] = {}
    errors: dict[int, BaseException] = {}
    submitted = checked = 0
    try:
        while checked < len(items):
            while submitted < len(items) and len(pending) < n:
                pending[pool.submit(_cancellable, fn, items[submitted], token)] = submitted
                submitted += 1
            done, _ = concurrent.futures.wait(pending, return_when="FIRST_COMPLETED")
            for future in done:
                i = pending.pop(future)
                if future.exception() is not None:
                    errors[i] = future.exception()
                else:
                    results[i] = future.result()
            while checked in results or checked in errors:
                if checked in errors:  # raised where the serial scan would have met it
                    raise errors[checked]
                if accept(results[checked]):
                    return checked, results
                checked += 1
        return None, results
    finally:
        token.set()  # runs past the answer stop at their next check, unread
        pool.shutdown(wait=False, cancel_futures=True)
