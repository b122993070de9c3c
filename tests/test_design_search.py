"""The parallel design search gives the serial search's answer (softjump/jumper/design.py).

The serial search (at 0fc763a): scan the pressure grid for the first jump through the target,
bisect the bracket _BISECTION_STEPS times, verify at the bracket's high end. The parallel one
runs the scan in batches, guesses the bisection's path and runs it (and the verification)
side by side, and stops each flat flight at its first sample past the target's x.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from softjump import parallel
from softjump.jumper import design, simulate_jump
from softjump.jumper.model import Pillar


def _serial_bisect(miss, low, high, steps=design._BISECTION_STEPS):
    for _ in range(steps):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if miss(mid) < 0.0 else (low, mid)
    return low, high


def _serial_scan(miss, grid):
    previous = None
    for pressure in grid:
        if miss(pressure) >= 0.0:
            return previous, float(pressure)
        previous = float(pressure)
    return None, None


MISSES = {
    "smooth": lambda p: math.sqrt(p - 20e3) - math.sqrt(19.3e3),  # concave, root 39.3 kPa
    # Root within 1e-6 Pa of a bisection midpoint: the guessed path fails at the last step.
    "on a midpoint": lambda p: 1e-9 * (p - (38246.923307665085 + 976.5625 + 1e-6)),
    "kinked": lambda p: (p - 41e3) * (3.0 if p < 41e3 else 0.1),
    "not monotone": lambda p: math.sin(p / 1500.0) - 0.2 + 0.05 * math.sin(p / 40.0),
}


@pytest.mark.parametrize("name", list(MISSES))
def test_parallel_bisection_matches_the_serial_one(name):
    miss = MISSES[name]
    grid = np.arange(28246.923307665085, 200e3 + 1.0, design._GRID_STEP_PA)
    low, high, misses = design._first_reaching(miss, grid)
    assert (low, high) == _serial_scan(miss, grid)
    if low is None:
        return
    verified_at = []
    got = design._bisect(miss, low, high, dict(misses), lambda p: verified_at.append(p) or p)
    assert got[:2] == _serial_bisect(miss, low, high)  # bit for bit
    # The verification handed back, if any, is the one at the answer.
    assert got[2] is None or got[2] == got[1]


def test_flight_stopped_past_the_target_gives_the_same_height_there():
    x_t, _ = Pillar(0.08, 0.13).target_point_m
    for pressure in (38e3, 45e3):
        full = simulate_jump(pressure)
        short = simulate_jump(pressure, until="x", until_x_m=x_t)
        assert design._height_at(short, x_t) == design._height_at(full, x_t)
        assert short.time_s[-1] < 0.6 * full.time_s[-1]  # about half the flight is skipped
    with pytest.raises(ValueError):
        simulate_jump(40e3, until="x")


def test_map_ordered_keeps_order_and_runs_serially_inside_a_worker():
    assert parallel.map_ordered(lambda x: x * x, range(7), workers=2) == [x * x for x in range(7)]
    inner = parallel.map_ordered(lambda _: parallel.default_workers(), range(2), workers=2)
    assert inner == [1, 1]
    future = parallel.submit(lambda: 1 / 0)
    with pytest.raises(ZeroDivisionError):
        future.result()


def test_flight_stopped_past_its_apex_has_the_whole_flights_apex_and_rise():
    from softjump.jumper import JumperParams
    from softjump.jumper.bottle import Bottle
    from softjump.jumper.simulate import _centroid_com_bound_m, scene_model

    bound = _centroid_com_bound_m(scene_model())  # inf (no early stop) for another body tree
    assert 0.0 < bound < 0.01 or math.isinf(bound)  # C sits on the frame, near its COM
    for pressure in (60e3, 120e3):
        full = simulate_jump(pressure)
        short = simulate_jump(pressure, until="apex")
        assert short.jumped and short.apex_height_m == full.apex_height_m
        if math.isfinite(bound):
            assert short.time_s[-1] < 0.7 * full.time_s[-1]
        start = design.escape_start_x(full, Bottle(), JumperParams())
        assert design.escape_start_x(short, Bottle(), JumperParams()) == start


def test_first_in_order_is_the_serial_scan():
    def slow_square(x):
        if x == 9:
            raise ValueError("nine")
        return x * x

    for workers in (1, 2, 3):
        first, results = parallel.first_in_order(slow_square, range(12), lambda r: r > 20, workers)
        assert first == 5 and all(results[i] == i * i for i in range(6))
        with pytest.raises(ValueError):  # met before any accepted result
            parallel.first_in_order(slow_square, range(12), lambda r: r > 100, workers)
        assert parallel.first_in_order(slow_square, range(9), lambda r: r > 100, workers)[0] is None


def test_a_scan_cancels_the_runs_past_its_answer():
    """Items still running when the answer is found stop at their next `check_cancelled` (the
    cores go to what follows the scan), and the answer is the serial one."""
    import threading
    import time

    stopped = threading.Event()

    def run(item):
        if item == 0:
            time.sleep(0.05)
            return item
        for _ in range(5000):  # about 5 s unless cancelled
            try:
                parallel.check_cancelled()
            except parallel.Cancelled:
                stopped.set()
                raise
            time.sleep(0.001)
        return item

    first, results = parallel.first_in_order(run, range(4), lambda r: r == 0, workers=2)
    assert (first, results) == (0, {0: 0})
    assert stopped.wait(5.0)
    parallel.check_cancelled()  # the caller's own thread is never cancelled


def test_deferred_work_runs_once_when_started_or_asked_for():
    calls = []
    work = parallel.Deferred(lambda: calls.append(1) or len(calls), background=True)
    assert calls == []
    assert work.start() is work.start()
    assert work.result() == 1 and calls == [1]
    assert parallel.Deferred(lambda: 7).result() == 7


@pytest.mark.parametrize("name", list(MISSES))
def test_a_speculative_run_that_fails_off_the_serial_path_is_not_raised(name):
    """Midpoints and verifications the serial search never visits may fail (an unstable
    simulation): the parallel bisection gives the serial answer without raising them."""
    base = MISSES[name]
    grid = np.arange(28246.923307665085, 200e3 + 1.0, design._GRID_STEP_PA)
    low, high, misses = design._first_reaching(base, grid)
    if low is None:
        return
    visited = []
    answer = _serial_bisect(lambda p: visited.append(p) or base(p), low, high)

    def miss(p):
        if p not in visited and p not in misses:
            raise RuntimeError(f"off the serial path: {p}")
        return base(p)

    def verify_at(p):
        if p != answer[1]:
            raise RuntimeError(f"verified off the answer: {p}")
        return p

    got = design._bisect(miss, low, high, dict(misses), verify_at)
    assert got[:2] == answer
