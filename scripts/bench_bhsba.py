"""Steps per second of the BH-SBA rigs through softjump and through raw `mujoco.mj_step`.

Same compiled model, same run: `softjump` is `SpineDriver.step` over the whole run (the supply
every 1 ms, the torques held between as MuJoCo's joint spring, damper and constant torques),
`raw` a bare `mj_step(m, d, k)` loop over the same 1 ms blocks that replays what the driver
wrote (recorded once: the same physics); `with_pads` the crawler with its directional pads
deciding every step (the per-step driver, as `crawl` runs it), and `dm_control` the crawl
task's `env.step` (20 physics steps per control step, the pads on), both against the crawler's
raw replay. Each between two raw runs (raw P raw, `interleave.py`), the median of seven repeats'
ratios
(`interleave.py`). Ratios are the figures to compare between machines (../shared/NOTES.md).
"""

from __future__ import annotations

import argparse
import sys

import interleave
import mujoco
import numpy as np

from softjump import jsonio, suite
from softjump.bhsba import crawl, model, swimmer_model
from softjump.bhsba import driver as spine_driver
from softjump.bhsba.params import BhsbaParams


def bench(kind: str, steps: int, repeats: int = 7) -> dict[str, float]:
    p = BhsbaParams()
    m = model.compile_model(kind, p)
    d = mujoco.MjData(m)
    joint = (
        {"spine_hinge": p}
        if kind != "swimmer"
        else {"spine_hinge": swimmer_model.swimmer_params(p)}
    )
    driver = spine_driver.SpineDriver(m, joint, {"spine_hinge": "spine_bend"})
    command = np.array([20e3, 0.0])
    fields = (m.jnt_stiffness, m.qpos_spring, m.dof_damping)
    compiled = [f.copy() for f in fields]

    def start():
        for field, value in zip(fields, compiled):
            field[:] = value
        mujoco.mj_resetDataKeyframe(m, d, 0)
        driver.reset()

    # What the driver hands MuJoCo at each supply step, recorded once; `raw` replays it with
    # mj_step(m, d, k) over the same blocks: the same physics, no Python model.
    start()
    record, done = [], 0
    block = round(driver.SUPPLY_INTERVAL_S / m.opt.timestep)
    while done < steps:
        k = min(block, steps - done)
        driver.step(m, d, command, k)  # the hold is set at the block's start
        record.append((k, d.ctrl.copy(), d.qfrc_applied.copy(), [f.copy() for f in fields]))
        done += k
    start()
    # Replay the writes made at each block's start (the record holds them after the block).

    def raw():
        for k, ctrl, applied, values in record:
            d.ctrl[:] = ctrl
            d.qfrc_applied[:] = applied
            for field, value in zip(fields, values):
                field[:] = value
            mujoco.mj_step(m, d, k)

    def through():
        driver.step(m, d, command, steps)

    compiled_friction = m.geom_friction.copy()
    pads = crawl.DirectionalFeet(m) if kind == "crawler" else None  # sets the pads' friction
    pads_friction = m.geom_friction.copy()
    m.geom_friction[:] = compiled_friction

    def with_pads():  # the directional pads deciding every step, the per-step driver (C kernel)
        driver.before_physics_step, driver.per_step = pads.update, True
        m.geom_friction[:] = pads_friction
        pads._calls = 0
        try:
            driver.step(m, d, command, steps)
        finally:
            driver.before_physics_step, driver.per_step = None, False
            driver.release(m)
            m.geom_friction[:] = compiled_friction

    def timed(fn):
        start()
        return interleave.timed(fn)

    paths = {"softjump": lambda: timed(through)}
    counts = {"raw": steps, "softjump": steps}
    if pads is not None:
        paths["with_pads"] = lambda: timed(with_pads)
        counts["with_pads"] = steps
        paths["dm_control"], counts["dm_control"] = crawl_task(steps)
    rows = interleave.interleaved(lambda: timed(raw), paths, counts, repeats)
    out = {
        "raw_steps_per_s": rows["softjump"]["raw_steps_per_s"],
        "softjump_steps_per_s": rows["softjump"]["steps_per_s"],
        "softjump_over_raw": rows["softjump"]["over_raw"],
    }
    if pads is not None:
        out["with_pads_per_step_steps_per_s"] = rows["with_pads"]["steps_per_s"]
        out["with_pads_over_raw"] = rows["with_pads"]["over_raw"]
        out["dm_control_task_steps_per_s"] = rows["dm_control"]["steps_per_s"]
        out["dm_control_over_raw"] = rows["dm_control"]["over_raw"]
    return out


def crawl_task(steps: int):
    """(timed run, its physics steps): the crawl task's `env.step` over one episode at 20 kPa
    on the positive face (the same episode each time: reset with the same seed)."""
    env = suite.load("bhsba", "crawl", task_kwargs={"random": 0})
    action = env.task.action_map.to_normalised([20e3, 0.0])
    n_control = max(steps // env._n_sub_steps, 1)

    def run():
        env.reset()
        return interleave.timed(lambda: [env.step(action) for _ in range(n_control)])

    return run, n_control * env._n_sub_steps


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000)
    parser.add_argument(
        "--repeats", type=int, default=7, help="interleaved repeats, median ratio (7)"
    )
    args = parser.parse_args(argv)
    kinds = ("swing", "crawler", "swimmer")
    out = {kind: bench(kind, args.steps, args.repeats) for kind in kinds}
    print(jsonio.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
