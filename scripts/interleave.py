"""Interleaved, alternating timing of softjump paths against their raw `mj_step` baseline.

Used by every bench script: each repeat times the raw baseline and every path once, back to
back in the same process on the same model, the order reversed on every other repeat, and
gives one ratio per path (the raw run's CPU time over the path's, over the same steps); a row's
ratio is the median of its repeats' ratios. A burst of the shared cores' load lands on one
pair and moves one ratio, not the row, and both sides of a pair see the same load. CPU time of
the process (`time.process_time`), not wall time: time the scheduler hands to other users'
processes is not counted on either side. Rates are the median of each side's repeats.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable


def timed(fn: Callable[[], object]) -> float:
    """CPU seconds of one call of `fn`."""
    start = time.process_time()
    fn()
    return time.process_time() - start


def interleaved(
    raw: Callable[[], float],
    paths: dict[str, Callable[[], float]],
    steps: int | dict[str, int],
    repeats: int = 5,
) -> dict[str, dict[str, float]]:
    """{path: {steps_per_s, raw_steps_per_s, over_raw}} from `repeats` interleaved rounds.

    `raw` and each path run one measurement and return its CPU seconds (their set-up outside
    the timing); `steps` is the physics steps a measurement takes (per path where a path's
    count differs from raw's: then the ratio is of rates)."""
    raw_steps = steps if isinstance(steps, int) else steps["raw"]
    order = ["raw", *paths]
    fns = {"raw": raw, **paths}
    seconds: dict[str, list[float]] = {name: [] for name in order}
    for k in range(repeats):
        for name in order if k % 2 == 0 else order[::-1]:
            seconds[name].append(fns[name]())
    out = {}
    raw_rate = [raw_steps / s for s in seconds["raw"]]
    for name in paths:
        n = steps if isinstance(steps, int) else steps[name]
        rate = [n / s for s in seconds[name]]
        out[name] = {
            "steps_per_s": statistics.median(rate),
            "raw_steps_per_s": statistics.median(raw_rate),
            "over_raw": statistics.median(r / b for r, b in zip(rate, raw_rate)),
        }
    return out
