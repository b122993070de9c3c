"""Speed of the jumper: softjump's paths against raw `mujoco.mj_step` on the same model, same run.

Prints steps per second for (1) one bare `mj_step(nstep=N)` call over the same jump (the
baseline), (2) a Python loop of single `mj_step` calls, (3) `simulate_jump` (chunked stepping
plus contact and trajectory sampling every 0.1 ms), (4) the dm_control `pillar` task
(interleaved, best of three; against the jump's raw rate, a different trajectory), (5) the
pillar task at 20 kPa, below p_c, against raw `mj_step` over that same trajectory, and the wall time of one `design pillar` (80 mm, 130 mm) on 2
threads and on 1 (`SOFTJUMP_THREADS`; best of two, uncached). Ratios, not absolute figures, compare.
"""

from __future__ import annotations

import argparse
import math
import os
import time

import mujoco

from softjump import suite
from softjump.jumper import JumperParams, SnapModel, design_pillar, simulate_jump
from softjump.jumper import model as model_lib
from softjump.jumper.simulate import scene_model


def raw_steps_per_s(n_steps: int, python_loop: bool) -> float:
    """The same jump (80 kPa snap, same model and state) stepped by bare mj_step."""
    model = scene_model()
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    model_lib.reset_latch(model, data)
    snap = SnapModel.load()
    budget = snap.energy("preset", 80e3, JumperParams())
    model_lib.release_latch(model, data, budget.total_energy_j, snap)
    start = time.perf_counter()
    if python_loop:
        for _ in range(n_steps):
            mujoco.mj_step(model, data)
    else:
        mujoco.mj_step(model, data, nstep=n_steps)
    return n_steps / (time.perf_counter() - start)


def simulate_steps_per_s() -> tuple[float, int]:
    simulate_jump(80e3)  # warm: compile and cache the scene once
    start = time.perf_counter()
    result = simulate_jump(80e3)
    elapsed = time.perf_counter() - start
    n_steps = round(result.time_s[-1] / result.timestep_s)
    return n_steps / elapsed, n_steps


def task_steps_per_s(n_control: int = 200) -> float:
    env = suite.load("jumper", "pillar", task_kwargs={"random": 0})
    env.reset()
    action = [80e3]
    start = time.perf_counter()
    for _ in range(n_control):
        env.step(action)
    elapsed = time.perf_counter() - start
    return n_control * env._n_sub_steps / elapsed


def task_and_raw_below_snap(n_control: int = 100, pressure_pa: float = 20e3) -> tuple[float, float]:
    """The pillar task at a supply below p_c (it never snaps) and raw `mj_step(m, d, n)` over
    the same control steps of the same episode with the same control: the same trajectory."""
    env = suite.load("jumper", "pillar", task_kwargs={"random": 0})
    action = env.task.action_map.to_normalised([pressure_pa])
    n_sub = env._n_sub_steps
    env.reset()
    start = time.perf_counter()
    for _ in range(n_control):
        env.step(action)
    task = n_control * n_sub / (time.perf_counter() - start)
    qpos = env.physics.data.qpos.copy()
    env.reset()
    m, d = env.physics.model.ptr, env.physics.data.ptr
    start = time.perf_counter()
    for _ in range(n_control):
        d.ctrl[0] = pressure_pa
        mujoco.mj_step(m, d, n_sub)
    raw = n_control * n_sub / (time.perf_counter() - start)
    assert (d.qpos == qpos).all(), "the task's trajectory differs from the raw replay"
    return task, raw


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
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args(argv)
    sims, raws, loops = [], [], []
    for _ in range(3):  # interleaved, best of each: the machine's load varies
        sim, n_steps = simulate_steps_per_s()
        sims.append(sim)
        raws.append(raw_steps_per_s(n_steps, python_loop=False))
        loops.append(raw_steps_per_s(n_steps, python_loop=True))
    raw, loop, sim = max(raws), max(loops), max(sims)
    task = max(task_steps_per_s() for _ in range(2))
    below = [task_and_raw_below_snap() for _ in range(3)]  # interleaved, best of each
    below_task, below_raw = max(b[0] for b in below), max(b[1] for b in below)
    serial, threaded = design_s(1), design_s(2)
    print(f"load average          {os.getloadavg()[0]:10.2f}")
    print(f"raw mj_step(nstep)    {raw:10.0f} steps/s   1.00")
    print(f"python mj_step loop   {loop:10.0f} steps/s   {loop / raw:.2f}")
    print(f"simulate_jump         {sim:10.0f} steps/s   {sim / raw:.2f}")
    print(f"dm_control pillar     {task:10.0f} steps/s   {task / raw:.2f}")
    print(
        f"pillar below p_c      {below_task:10.0f} steps/s   {below_task / below_raw:.2f}"
        f" (raw over the task's own trajectory: {below_raw:.0f} steps/s)"
    )
    print(
        f"design pillar 80/130  {threaded[0]:10.2f} s on 2 threads ({threaded[1]:.2f} CPU s), "
        f"{serial[0]:.2f} s on 1 ({serial[1]:.2f} CPU s)"
    )


if __name__ == "__main__":
    main()
