"""The pillar design's pressure search: the serial scan's and bisection's answers, in parallel.

`design._design_pillar` scans the pressure grid for the first jump through the target
(`first_reaching`, one candidate per core in flight) and bisects the bracket `BISECTION_STEPS`
times (`bisect`: the midpoints on a guessed path side by side, kept as far as the real signs
agree): the same (low, high) as the serial loops, bit for bit (tests/test_design_search.py).
"""

from __future__ import annotations

import functools

import numpy as np

from softjump import parallel

_BISECTION_STEPS = 7  # brings the bracket to ~40 Pa


def _first_reaching(
    miss, grid: np.ndarray
) -> tuple[float | None, float | None, dict[float, float]]:
    """(last grid pressure with miss < 0 before the first with miss >= 0, that one, the misses
    computed): the serial scan's answer, one candidate per core in flight."""
    pressures = [float(p) for p in grid]
    first, results = parallel.first_in_order(miss, pressures, lambda m: m >= 0.0)
    # Only the serial scan's own misses (to the answer): the runs past it that finished before
    # they were cancelled depend on timing, and the bisection's guess must not.
    misses = {pressures[i]: m for i, m in results.items() if first is None or i <= first}
    if first is None:
        return None, None, misses
    return (pressures[first - 1] if first else None), pressures[first], misses


def _guess_root(misses: dict[float, float], low: float, high: float) -> tuple[float, float]:
    """Where the misses computed so far put the root in [low, high], and how far that guess
    may be off: the parabola through the bracket and its nearest finite neighbour (the miss
    bends with pressure), off by about its distance from the chord; else the chord or the
    middle, off by up to the bracket."""
    if not (np.isfinite(misses[low]) and misses[high] > misses[low]):
        return 0.5 * (low + high), high - low
    chord = low + (high - low) * (-misses[low]) / (misses[high] - misses[low])
    outside = [(p, m) for p, m in misses.items() if np.isfinite(m) and not low <= p <= high]
    if not outside:
        return chord, high - low
    third = min(outside, key=lambda pm: min(abs(pm[0] - low), abs(pm[0] - high)))
    ps, ms = zip(*sorted([(low, misses[low]), (high, misses[high]), third]), strict=True)
    roots = [r.real for r in np.roots(np.polyfit(ps, ms, 2)) if abs(r.imag) < 1e-12]
    inside = [r for r in roots if low <= r <= high]
    if len(inside) != 1:
        return chord, high - low
    return inside[0], abs(inside[0] - chord)


def _bisection_path(low: float, high: float, guess: float, steps: int) -> list[tuple[float, bool]]:
    """The midpoints a bisection of [low, high] visits in `steps` if the root is at `guess`,
    each with the sign it would then see (True: miss < 0, the root lies above)."""
    path = []
    for _ in range(steps):
        mid = 0.5 * (low + high)
        below = mid < guess
        path.append((mid, below))
        low, high = (mid, high) if below else (low, mid)
    return path


def _bisect(miss, low, high, misses, verify_at, on_verify=None, steps=_BISECTION_STEPS):
    """The serial bisection's (low, high) after `steps` halvings, and the verification at that
    high if it was run (else None); `on_verify()` is called as a round with the verification
    starts (where a core will fall idle before it ends). The midpoints on the path to a guessed root run in
    parallel, up to the first that lies within twice the guess's error of it (its sign is in
    doubt), or all of them and the verification at the path's end if none does; the path is
    kept as far as the real signs agree with it, and bisected on from there with a new guess
    (each round adds misses next to the root): the serial answer, in a few rounds."""
    if steps == 0:
        return low, high, None
    guess, error = _guess_root(misses, low, high)
    path = _bisection_path(low, high, guess, steps)
    doubt = [k for k, (mid, _) in enumerate(path) if abs(mid - guess) <= 2.0 * error]
    # Verify at the path's end too when no sign is in doubt, or only the last one's (a good
    # bet then: the misses around the root are known; a lost bet costs one verification).
    speculate = not doubt or doubt[0] == steps - 1
    if doubt:
        path = path[: doubt[0] + 1]
    jobs = []
    if speculate:
        end = high
        for mid, below in path:
            end = end if below else mid
        jobs = [functools.partial(verify_at, end)]
        if on_verify is not None:
            on_verify()
    jobs += [functools.partial(miss, m) for m, _ in path]
    results = parallel.map_ordered(_outcome, jobs)
    seen = results[len(jobs) - len(path) :]
    for k, ((mid, below), (m, error)) in enumerate(zip(path, seen, strict=True)):
        if error is not None:  # a midpoint the serial bisection visits too
            raise error
        misses[mid] = m
        low, high = (mid, high) if m < 0.0 else (low, mid)
        if (m < 0.0) != below or (not speculate and k == len(path) - 1):
            return _bisect(miss, low, high, misses, verify_at, on_verify, steps - k - 1)
    if not speculate:
        return low, high, None
    verified, error = results[0]  # the path held: the serial search verifies here too
    if error is not None:
        raise error
    return low, high, verified


def _outcome(job) -> tuple:
    """(job(), None), or (None, the exception): a speculative run's error counts only where
    the serial search would have met it."""
    try:
        return job(), None
    except Exception as err:  # noqa: BLE001 (raised by the caller where the serial one would)
        return None, err
