"""Speed of the jumper: softjump's paths against raw `mujoco.mj_step` on the same model, same run.

Prints steps per second for (1) one bare `mj_step(nstep=N)` call over the same jump (the
baseline), (2) a Python loop of single `mj_step` calls, (3) `simulate_jump` (chunked stepping
plus contact and trajectory sampling every 0.1 ms), (4) the dm_control `pillar` task
(against the jump's raw rate, a different trajectory; and against raw over its own trajectory,
`replay_raw.py`), (5) the pillar task at 20 kPa, below
p_c, against raw `mj_step` over that same trajectory: (1)-(4) and (5) with its raw each
each between two raw runs (raw P raw, `interleave.py`), the median of seven repeats' ratios; and the wall time of one `design pillar` (80 mm, 130 mm) on 2
threads and on 1 (`SOFTJUMP_THREADS`; best of two, uncached). Ratios, not absolute figures, compare.
"""

from __future__ import annotations

import argparse
import math
import os
import time

import interleave
import mujoco
import replay_raw

from softjump import suite
from softjump.jumper import JumperParams, SnapModel, design_pillar, simulate_jump
from softjump.jumper import model as model_lib
from softjump.jumper.simulate import scene_model


def raw_jump(n_steps: int, python_loop: bool):
    """A timed run of the same jump (80 kPa snap, same model and state) by bare mj_step."""
    model = scene_model()
    data = mujoco.MjData(model)
    snap = SnapModel.load()
    budget = snap.energy("preset", 80e3, JumperParams())

    def run() -> float:
        mujoco.mj_resetDataKeyframe(model, data, 0)
        model_lib.reset_latch(model, data)
        model_lib.release_latch(model, data, budget.total_energy_j, snap)
        if python_loop:
            return interleave.timed(lambda: [mujoco.mj_step(model, data) for _ in range(n_steps)])
        return interleave.timed(lambda: mujoco.mj_step(model, data, nstep=n_steps))

    return run


def simulate_run():
    """(timed `simulate_jump(80e3)`, its physics steps); the scene compiled and cached once."""
    result = simulate_jump(80e3)
    return (
        lambda: interleave.timed(lambda: simulate_jump(80e3)),
        round(result.time_s[-1] / result.timestep_s),
    )


def task_run(n_control: int = 200):
    """(timed pillar task episode at 80 kPa, its physics steps, a timed raw replay of that
    episode's own trajectory, its steps: `replay_raw.py`, the snap's spring and latch too)."""
    env = suite.load("jumper", "pillar", task_kwargs={"random": 0})
    action = [80e3]

    def episode():
        for _ in range(n_control):
            env.step(action)

    def run() -> float:
        env.reset()
        return interleave.timed(episode)

    own_raw, own_steps = replay_raw.recorded(episode, ("jnt_stiffness",), prepare=env.reset)
    return run, n_control * env._n_sub_steps, own_raw, own_steps


def task_and_raw_below_snap(n_control: int = 100, pressure_pa: float = 20e3):
    """(task, raw, steps): timed runs of the pillar task at a supply below p_c (it never snaps)
    and of raw `mj_step(m, d, n)` over the same control steps of the same episode with the same
    control: the same trajectory (checked)."""
    env = suite.load("jumper", "pillar", task_kwargs={"random": 0})
    action = env.task.action_map.to_normalised([pressure_pa])
    n_sub = env._n_sub_steps
    env.reset()
    for _ in range(n_control):
        env.step(action)
    qpos = env.physics.data.qpos.copy()
    m, d = env.physics.model.ptr, env.physics.data.ptr

    def task() -> float:
        env.reset()
        seconds = interleave.timed(lambda: [env.step(action) for _ in range(n_control)])
        assert (d.qpos == qpos).all(), "the task left its trajectory"
        return seconds

    def replay():
        for _ in range(n_control):
            d.ctrl[0] = pressure_pa
            mujoco.mj_step(m, d, n_sub)

    def raw() -> float:
        env.reset()
        seconds = interleave.timed(replay)
        assert (d.qpos == qpos).all(), "the task's trajectory differs from the raw replay"
        return seconds

    return task, raw, n_control * n_sub


def design_s(threads: int, repeats: int = 2) -> tuple[float, float]:
    """Best wall time of one `design pillar` (80, 130) mm on `threads` threads (uncached: the
    design and the scenes' shared latched phase, `jumper.presnap`), and the CPU time that run
    took (what a busy machine's share does not change)."""
    from softjump.jumper import design as design_lib
    from softjump.jumper import presnap

    os.environ["SOFTJUMP_THREADS"] = str(threads)
    best, cpu = math.inf, math.nan
    try:
        for _ in range(repeats):
            design_lib._design_pillar.cache_clear()
            presnap._shared.clear()
            start, start_cpu = time.perf_counter(), time.process_time()
            design_pillar(0.08, 0.13)
            wall = time.perf_counter() - start
            if wall < best:
                best, cpu = wall, time.process_time() - start_cpu
    finally:
        del os.environ["SOFTJUMP_THREADS"]
    return best, cpu


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--repeats", type=int, default=7, help="interleaved repeats, median ratio (7)"
    )
    args = parser.parse_args(argv)
    sim, n_steps = simulate_run()
    task, task_steps, own_raw, own_steps = task_run()
    rows = interleave.interleaved(
        raw_jump(n_steps, python_loop=False),
        {"loop": raw_jump(n_steps, python_loop=True), "simulate": sim, "task": task},
        {"raw": n_steps, "loop": n_steps, "simulate": n_steps, "task": task_steps},
        args.repeats,
    )
    own = interleave.interleaved(
        own_raw, {"task": task}, {"raw": own_steps, "task": task_steps}, args.repeats
    )["task"]
    below_task, below_raw, below_steps = task_and_raw_below_snap()
    below = interleave.interleaved(below_raw, {"task": below_task}, below_steps, args.repeats)
    serial, threaded = design_s(1), design_s(2)
    print(f"load average          {os.getloadavg()[0]:10.2f}")
    print(f"raw mj_step(nstep)    {rows['loop']['raw_steps_per_s']:10.0f} steps/s   1.00")
    for label, key in (
        ("python mj_step loop", "loop"),
        ("simulate_jump", "simulate"),
        ("dm_control pillar", "task"),
    ):
        print(f"{label:<21} {rows[key]['steps_per_s']:10.0f} steps/s   {rows[key]['over_raw']:.2f}")
    print(
        f"pillar, own raw       {own['steps_per_s']:10.0f} steps/s   {own['over_raw']:.2f}"
        f" (raw over the task's own trajectory: {own['raw_steps_per_s']:.0f} steps/s)"
    )
    print(
        f"pillar below p_c      {below['task']['steps_per_s']:10.0f} steps/s   "
        f"{below['task']['over_raw']:.2f}"
        f" (raw over the task's own trajectory: {below['task']['raw_steps_per_s']:.0f} steps/s)"
    )
    print(
        f"design pillar 80/130  {threaded[0]:10.2f} s on 2 threads ({threaded[1]:.2f} CPU s), "
        f"{serial[0]:.2f} s on 1 ({serial[1]:.2f} CPU s)"
    )


if __name__ == "__main__":
    main()
