"""A dm_control task's `env.step` against raw `mujoco.mj_step` over the task's own trajectory.

Used by the bench scripts: one episode of the task (built anew with the same seed each time, so
the same episode) is timed through `env.step`, and raw `mj_step(m, d, n_sub)` from the same
initial state replays the controls (and the model fields a drive writes, such as the hinge
stiffness) that the episode's steps used, recorded once; the two are interleaved, best of
`repeats`, and the replay is checked to end in the episode's state (the same physics).

dm_control's legacy step (`Physics.legacy_step`) finds the contacts of a control step's first
substep at the end of the step before, so a field that shapes contacts (`lagged_fields`, e.g.
the crawler's cup friction) acts there with its previous value: the replay steps that substep
alone with the previous value, then the rest with the new one.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import mujoco


def task_over_raw(
    make_env: Callable[[], object],
    make_policy: Callable[[object], Callable],
    n_control: int,
    repeats: int = 3,
    model_fields: tuple[str, ...] = (),
    lagged_fields: tuple[str, ...] = (),
) -> dict[str, float]:
    """{task, raw steps/s, their ratio} over `n_control` control steps of one episode."""

    # The policy's actions and what each step handed MuJoCo, recorded once (untimed).
    env = make_env()
    policy = make_policy(env)
    time_step = env.reset()
    m, d = env.physics.model.ptr, env.physics.data.ptr
    actions, record = [], []
    for _ in range(n_control):
        actions.append(policy(time_step))
        time_step = env.step(actions[-1])
        record.append(
            (
                d.ctrl.copy(),
                [getattr(m, f).copy() for f in model_fields],
                [getattr(m, f).copy() for f in lagged_fields],
            )
        )
    n_sub = env._n_sub_steps
    task_s, raw_s = [], []
    for _ in range(repeats):
        env = make_env()
        env.reset()
        m, d = env.physics.model.ptr, env.physics.data.ptr
        start = mujoco.MjData(m)
        mujoco.mj_copyData(start, m, d)
        previous = [getattr(m, f).copy() for f in lagged_fields]  # as reset left them
        t0 = time.perf_counter()
        for action in actions:
            env.step(action)
        task_s.append(time.perf_counter() - t0)
        end_qpos = d.qpos.copy()
        t0 = time.perf_counter()
        for ctrl, fields, lagged in record:
            start.ctrl[:] = ctrl
            for name, value in zip(model_fields, fields):
                getattr(m, name)[:] = value
            if lagged_fields:
                for name, value in zip(lagged_fields, previous):
                    getattr(m, name)[:] = value
                mujoco.mj_step(m, start, 1)
                for name, value in zip(lagged_fields, lagged):
                    getattr(m, name)[:] = value
                mujoco.mj_step(m, start, n_sub - 1)
                previous = lagged
            else:
                mujoco.mj_step(m, start, n_sub)
        raw_s.append(time.perf_counter() - t0)
        assert (start.qpos == end_qpos).all(), "the raw replay left the task's trajectory"
    steps = n_control * n_sub
    task, raw = steps / min(task_s), steps / min(raw_s)
    return {"task_steps_per_s": task, "raw_steps_per_s": raw, "task_over_raw": task / raw}
