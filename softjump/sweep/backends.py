"""Where a sweep's runs execute: local threads (default) or processes, Ray, or (refused) Warp.

Each run builds its own MjModel copy and MjData (the robots' public functions do), and MuJoCo
releases the GIL inside `mj_step`, so threads run the C physics in parallel. Rows come back
keyed by grid index: the table does not depend on the number of workers or their timing.
"""

from __future__ import annotations

import concurrent.futures
import multiprocessing
import os
import signal
import socket
from collections.abc import Callable
from typing import Any

from softjump import experiments, parallel
from softjump.validation import InputError

Progress = Callable[[int], None]


class Interrupted(Exception):
    """Ctrl-C during a sweep: `rows` are the runs that had finished (grid order)."""

    def __init__(self, rows: list[dict[str, Any]]):
        super().__init__(f"interrupted after {len(rows)} runs")
        self.rows = rows


def check_workers(workers: int) -> int:
    top = os.cpu_count() or 1
    if not isinstance(workers, int) or not 1 <= workers <= top:
        raise InputError(f"--workers must be in [1, {top}] (os.cpu_count()), got {workers!r}")
    return workers


def _ignore_sigint() -> None:
    """In a worker process: Ctrl-C is the parent's to handle (it keeps the finished rows); its
    runs' own batches (a design's candidates) run serially: the sweep fills the cores."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    parallel.mark_worker()


def run_local(
    robot: str,
    experiment: str,
    points: list[dict],
    workers: int,
    progress: Progress,
    processes: bool = False,
) -> list[dict]:
    """Every point on a pool of `workers` threads (or spawned processes, for experiments whose
    Python control loop holds the GIL); rows in grid order."""
    check_workers(workers)
    rows: list[dict | None] = [None] * len(points)
    if processes:
        pool = concurrent.futures.ProcessPoolExecutor(
            workers, mp_context=multiprocessing.get_context("spawn"), initializer=_ignore_sigint
        )
    else:
        pool = concurrent.futures.ThreadPoolExecutor(
            workers,
            thread_name_prefix="softjump-sweep",
            # A run's own batches (a design's candidates) run serially: with several workers
            # the sweep fills the cores, and with one it runs everything on one core.
            initializer=parallel.mark_worker,
        )
    futures = {
        pool.submit(experiments.run_point, robot, experiment, i, p): i for i, p in enumerate(points)
    }
    try:
        for future in concurrent.futures.as_completed(futures):
            rows[futures[future]] = future.result()
            progress(1)
    except KeyboardInterrupt:
        pool.shutdown(wait=False, cancel_futures=True)  # runs in flight finish, none start
        raise Interrupted([r for r in rows if r is not None]) from None
    except BaseException:
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown()
    return rows  # type: ignore[return-value]


def _check_reachable(address: str, timeout_s: float = 3.0) -> None:
    """InputError unless `host:port` (or `ray://host:port`) accepts a TCP connection."""
    hostport = address.removeprefix("ray://")
    host, sep, port = hostport.rpartition(":")
    if not sep or not host or not port.isdigit():
        raise InputError(
            f"--ray address must be HOST:PORT, ray://HOST:PORT or auto, got {address!r}"
        )
    try:
        with socket.create_connection((host, int(port)), timeout=timeout_s):
            pass
    except OSError as err:
        raise InputError(f"--ray {address!r} is unreachable: {err.strerror or err}") from None


def check_ray(address: str | None) -> None:
    """InputError, before any run, if Ray is missing or a given address does not answer."""
    try:
        import ray  # noqa: F401
    except ImportError:
        raise InputError("--ray needs Ray: pip install 'softjump[ray]'") from None
    if address not in (None, "auto"):
        _check_reachable(address)


def _run_point_as_worker(robot: str, experiment: str, index: int, point: dict) -> dict:
    """One sweep run inside a Ray task: the task holds one CPU, so the run's own batches (a
    design's candidates) run serially, as in a local sweep's worker."""
    parallel.mark_worker()
    return experiments.run_point(robot, experiment, index, point)


def run_ray(
    robot: str,
    experiment: str,
    points: list[dict],
    address: str | None,
    workers: int,
    progress: Progress,
) -> list[dict]:
    """Every point as a Ray task (1 CPU each) on the cluster at `address`.

    With `address` None: the Ray already initialised in this process, else a local one with
    `workers` CPUs, shut down afterwards. Rows in grid order.
    """
    try:
        import ray
    except ImportError:
        raise InputError("--ray needs Ray: pip install 'softjump[ray]'") from None
    started = False
    if not ray.is_initialized():
        kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
        if address is None:
            kwargs["num_cpus"] = check_workers(workers)
        elif address != "auto":
            _check_reachable(address)
        try:
            # "local": a new Ray of our own, never another user's `ray start` on this machine
            ray.init(address=address or "local", **kwargs)
        except (ConnectionError, RuntimeError, TimeoutError, ValueError) as err:
            first = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
            raise InputError(f"--ray {address!r}: cannot connect: {first}") from None
        started = True
    try:
        task = ray.remote(num_cpus=1)(_run_point_as_worker)
        pending = {task.remote(robot, experiment, i, p): i for i, p in enumerate(points)}
        rows: list[dict | None] = [None] * len(points)
        try:
            while pending:
                done, _ = ray.wait(list(pending), num_returns=1)
                for ref in done:
                    rows[pending.pop(ref)] = ray.get(ref)
                    progress(1)
        except KeyboardInterrupt:
            for ref in pending:
                ray.cancel(ref, force=True)
            raise Interrupted([r for r in rows if r is not None]) from None
        return rows  # type: ignore[return-value]
    finally:
        if started:
            ray.shutdown()


def check_warp(exp: experiments.Experiment) -> None:
    """Refuse `--backend warp` in one line: no CUDA device or mujoco_warp here, or (with both)
    the experiment's Python-side control that Warp cannot run (README "GPU path")."""
    try:
        import mujoco_warp  # noqa: F401
        import warp
    except ImportError:
        raise InputError(
            "--backend warp needs mujoco_warp and a CUDA device: mujoco_warp is not installed"
        ) from None
    try:
        warp.init()
        cuda = warp.get_cuda_device_count()
    except Exception as err:  # noqa: BLE001 (any failure of the driver means no device)
        raise InputError(f"--backend warp needs a CUDA device: warp found none ({err})") from None
    if cuda < 1:
        raise InputError("--backend warp needs a CUDA device: warp found none")
    raise InputError(
        f"--backend warp cannot run {exp.command!r} yet: {exp.warp_blocker} (README 'GPU path')"
    )
