"""A dm_control task's `env.step` against raw `mujoco.mj_step` over the task's own trajectory.

Used by the bench scripts: one episode of the task (built anew with the same seed each time, so
the same episode) is timed through `env.step`, and raw `mj_step(m, d, n_sub)` from the same
initial state replays the controls (and the model fields a drive writes, such as the hinge
stiffness) that the episode's steps used, recorded once; the task runs between two raw
runs (raw task raw), the median of the repeats' ratios kept (`interleave.py`), and every run is checked
to end in the recorded episode's state (the same physics).

dm_control's legacy step (`Physics.legacy_step`) finds the contacts of a control step's first
substep at the end of the step before, so a field that shapes contacts (`lagged_fields`, e.g.
the crawler's cup friction) acts there with its previous value: the replay steps that substep
alone with the previous value, then the rest with the new one.
"""

from __future__ import annotations

from collections.abc import Callable

import interleave
import mujoco


def task_and_raw(
    make_env: Callable[[], object],
    make_policy: Callable[[object], Callable],
    n_control: int,
    model_fields: tuple[str, ...] = (),
    lagged_fields: tuple[str, ...] = (),
) -> tuple[Callable[[], float], Callable[[], float], int]:
    """(task, raw, steps): one timed episode of `n_control` control steps each (CPU seconds)."""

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
    end_qpos = d.qpos.copy()
    n_sub = env._n_sub_steps

    def task() -> float:
        env = make_env()
        env.reset()
        seconds = interleave.timed(lambda: [env.step(a) for a in actions])
        assert (env.physics.data.qpos == end_qpos).all(), "the task left its own trajectory"
        return seconds

    def raw() -> float:
        env = make_env()
        env.reset()
        m, d = env.physics.model.ptr, env.physics.data.ptr
        start = mujoco.MjData(m)
        mujoco.mj_copyData(start, m, d)
        previous = [getattr(m, f).copy() for f in lagged_fields]  # as reset left them

        def replay():
            nonlocal previous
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

        seconds = interleave.timed(replay)
        assert (start.qpos == end_qpos).all(), "the raw replay left the task's trajectory"
        return seconds

    return task, raw, n_control * n_sub


def task_over_raw(
    make_env: Callable[[], object],
    make_policy: Callable[[object], Callable],
    n_control: int,
    repeats: int = 5,
    model_fields: tuple[str, ...] = (),
    lagged_fields: tuple[str, ...] = (),
) -> dict[str, float]:
    """{task, raw steps/s, their median ratio} over `n_control` control steps of one episode."""
    task, raw, steps = task_and_raw(make_env, make_policy, n_control, model_fields, lagged_fields)
    row = interleave.interleaved(raw, {"task": task}, steps, repeats)["task"]
    return {
        "task_steps_per_s": row["steps_per_s"],
        "raw_steps_per_s": row["raw_steps_per_s"],
        "task_over_raw": row["over_raw"],
    }
