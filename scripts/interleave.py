"""Interleaved timing of softjump paths against their raw `mj_step` baseline.

Used by every bench script. Each repeat runs raw, then each path followed by raw again (raw P1
raw P2 raw ...), in the same process on the same model, the paths' order reversed on every
other repeat; a path's ratio in that repeat is the mean CPU time of the two raw runs beside it
over its own (per physics step where the step counts differ), so a load that drifts linearly
over the three runs cancels, and a row's ratio is the median over the repeats: a burst of the
shared cores' load moves one repeat, not the row. CPU time of the process
(`time.process_time`), not wall time: time the scheduler hands to other users' processes is
not counted on either side. The rates printed are the median of each side's repeats.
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
    repeats: int = 7,
) -> dict[str, dict[str, float]]:
    """{path: {steps_per_s, raw_steps_per_s, over_raw, ratios}} from `repeats` rounds.

    `raw` and each path run one measurement and return its CPU seconds (their set-up outside
    the timing); `steps` is the physics steps a measurement takes (per path, with "raw", where
    a path's count differs from raw's: then the ratio is of rates)."""

    def count(name: str) -> int:
        return steps if isinstance(steps, int) else steps[name]

    names = list(paths)
    rates: dict[str, list[float]] = {name: [] for name in ["raw", *names]}
    ratios: dict[str, list[float]] = {name: [] for name in names}
    for k in range(repeats):
        before = raw()
        rates["raw"].append(count("raw") / before)
        for name in names if k % 2 == 0 else names[::-1]:
            seconds = paths[name]()
            after = raw()
            rates["raw"].append(count("raw") / after)
            rates[name].append(count(name) / seconds)
            raw_rate = count("raw") / (0.5 * (before + after))
            ratios[name].append(count(name) / seconds / raw_rate)
            before = after
    return {
        name: {
            "steps_per_s": statistics.median(rates[name]),
            "raw_steps_per_s": statistics.median(rates["raw"]),
            "over_raw": statistics.median(ratios[name]),
            "ratios": ratios[name],
        }
        for name in names
    }
