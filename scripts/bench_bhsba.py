"""Steps per second of the BH-SBA rigs through softjump and through raw `mujoco.mj_step`.

Same compiled model, same run: `softjump` is `SpineDriver.step` (supply + elastic torque each
step, one Python call per step; the crawler's directional pads too), `raw` the bare `mj_step`
loop (no actuator elasticity), and
`dm_control` the crawl task's `env.step` (20 physics steps per control step). Ratios are the
figures to compare between machines (../shared/NOTES.md).
"""

from __future__ import annotations

import argparse
import sys
import time

import mujoco
import numpy as np

from softjump import jsonio, suite
from softjump.bhsba import crawl, model, swimmer_model
from softjump.bhsba import driver as spine_driver
from softjump.bhsba.params import BhsbaParams


def _rate(fn, steps: int) -> float:
    start = time.perf_counter()
    fn(steps)
    return steps / (time.perf_counter() - start)


def bench(kind: str, steps: int) -> dict[str, float]:
    p = BhsbaParams()
    m = model.compile_model(kind, p)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    joint = {"spine_hinge": p} if kind != "swimmer" else {"spine_hinge": swimmer_model.swimmer_params(p)}
    driver = spine_driver.SpineDriver(m, joint, {"spine_hinge": "spine_bend"})
    if kind == "crawler":  # the directional pads re-decide their friction every step
        driver.before_physics_step = crawl.DirectionalFeet(m).update
    command = np.array([20e3, 0.0])

    def raw(n):
        for _ in range(n):
            mujoco.mj_step(m, d)

    def through(n):
        driver.step(m, d, command, n)

    raw_sps = _rate(raw, steps)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    soft_sps = _rate(through, steps)
    out = {
        "raw_steps_per_s": raw_sps,
        "softjump_steps_per_s": soft_sps,
        "softjump_over_raw": soft_sps / raw_sps,
    }
    if kind == "crawler":  # the pads' share of the cost
        driver.before_physics_step = None
        mujoco.mj_resetDataKeyframe(m, d, 0)
        bare = _rate(through, steps)
        out["softjump_without_pads_steps_per_s"] = bare
        out["without_pads_over_raw"] = bare / raw_sps
    return out


def bench_task(steps: int) -> float:
    env = suite.load("bhsba", "crawl", task_kwargs={"random": 0})
    env.reset()
    action = env.task.action_map.to_normalised([20e3, 0.0])  # 20 kPa on the positive face
    n_control = max(steps // env._n_sub_steps, 1)
    start = time.perf_counter()
    for _ in range(n_control):
        env.step(action)
    return n_control * env._n_sub_steps / (time.perf_counter() - start)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000)
    args = parser.parse_args(argv)
    out = {kind: bench(kind, args.steps) for kind in ("swing", "crawler", "swimmer")}
    task_sps = bench_task(args.steps)
    out["crawler"]["dm_control_task_steps_per_s"] = task_sps
    out["crawler"]["dm_control_over_raw"] = task_sps / out["crawler"]["raw_steps_per_s"]
    print(jsonio.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
