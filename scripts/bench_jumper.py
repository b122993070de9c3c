"""Speed of the jumper: softjump's paths against raw `mujoco.mj_step` on the same model, same run.

Prints steps per second for (1) a raw Python `mj_step` loop, (2) `simulate_jump` (chunked
stepping plus trajectory sampling), (3) the dm_control `pillar` task, and the wall time of one
`design pillar` (80 mm, 130 mm). Ratios, not absolute figures, are what to compare.
"""

from __future__ import annotations

import time

import mujoco

from softjump import suite
from softjump.jumper import SnapModel, design_pillar, simulate_jump
from softjump.jumper import model as model_lib
from softjump.jumper.simulate import scene_model


def raw_steps_per_s(n_steps: int = 50_000) -> float:
    model = scene_model()
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    model_lib.reset_latch(model, data)
    model_lib.release_latch(model, data, 0.02, SnapModel.load())
    start = time.perf_counter()
    for _ in range(n_steps):
        mujoco.mj_step(model, data)
    return n_steps / (time.perf_counter() - start)


def simulate_steps_per_s() -> float:
    start = time.perf_counter()
    result = simulate_jump(80e3)
    elapsed = time.perf_counter() - start
    return (result.time_s[-1] / result.timestep_s) / elapsed


def task_steps_per_s(n_control: int = 200) -> float:
    env = suite.load("jumper", "pillar", task_kwargs={"random": 0})
    env.reset()
    action = [80e3]
    start = time.perf_counter()
    for _ in range(n_control):
        env.step(action)
    elapsed = time.perf_counter() - start
    return n_control * env._n_sub_steps / elapsed


def main() -> None:
    raw = raw_steps_per_s()
    sim = simulate_steps_per_s()
    task = task_steps_per_s()
    start = time.perf_counter()
    design_pillar(0.08, 0.13)
    design_s = time.perf_counter() - start
    print(f"raw mj_step loop      {raw:10.0f} steps/s   1.00")
    print(f"simulate_jump         {sim:10.0f} steps/s   {sim / raw:.2f}")
    print(f"dm_control pillar     {task:10.0f} steps/s   {task / raw:.2f}")
    print(f"design pillar 80/130  {design_s:10.2f} s")


if __name__ == "__main__":
    main()
