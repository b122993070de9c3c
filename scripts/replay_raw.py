"""Raw `mujoco.mj_step` over a softjump run's own trajectory, for the bench scripts.

One untimed run is recorded call by call: every `mj_step(m, d, n)` it makes (from the
`skip`-th on) with what the run had written into MuJoCo at that call (the controls, the
equality constraints' activity, the model fields named: the jumper's spring and latch target).
Calls with the same writes are merged into one `mj_step(m, d, sum n)`; the replay restores the
integration state of the first recorded call and steps the merged calls with bare mj_step, the
writes set between them, and is checked to end in the run's state (the same physics).
"""

from __future__ import annotations

from collections.abc import Callable

import interleave
import mujoco
import numpy as np

_STATE = mujoco.mjtState.mjSTATE_INTEGRATION


def recorded(
    run: Callable[[], object],
    model_fields: tuple[str, ...],
    skip: int = 0,
    prepare: Callable[[], object] | None = None,
) -> tuple[Callable[[], float], int]:
    """(timed raw replay returning CPU seconds, its physics steps) of one run of `run`, after
    `prepare()` (not recorded: an episode's reset)."""
    if prepare is not None:
        prepare()
    original, seen = mujoco.mj_step, [0]
    blocks: list[list] = []
    start: dict = {}

    def spy(m, d, nstep=1):
        if seen[0] >= skip:
            writes = (
                d.ctrl.copy(),
                d.eq_active.copy(),
                [getattr(m, f).copy() for f in model_fields],
            )
            if "m" not in start:
                start["m"], start["state"] = m, _state(m, d)
            same = blocks and all(
                (a == b).all() for a, b in zip(_flat(blocks[-1][1]), _flat(writes), strict=True)
            )
            if same:
                blocks[-1][0] += nstep
            else:
                blocks.append([nstep, writes])
        seen[0] += 1
        original(m, d, nstep)
        start["end"] = d.qpos.copy()

    mujoco.mj_step = spy
    try:
        run()
    finally:
        mujoco.mj_step = original
    m = start["m"]
    d = mujoco.MjData(m)
    fields = [getattr(m, f) for f in model_fields]

    def replay():
        for n, (ctrl, eq_active, values) in blocks:
            d.ctrl[:] = ctrl
            d.eq_active[:] = eq_active
            for field, value in zip(fields, values):
                field[:] = value
            mujoco.mj_step(m, d, n)

    def timed() -> float:
        mujoco.mj_setState(m, d, start["state"], _STATE)
        seconds = interleave.timed(replay)
        assert (d.qpos == start["end"]).all(), "the raw replay left the run's trajectory"
        return seconds

    return timed, sum(n for n, _ in blocks)


def _state(m, d) -> np.ndarray:
    out = np.empty(mujoco.mj_stateSize(m, _STATE))
    mujoco.mj_getState(m, d, out, _STATE)
    return out


def _flat(writes):
    ctrl, eq_active, values = writes
    return [ctrl, eq_active, *values]
