"""Steps per second of the four-chamber crawler through softjump and through raw `mujoco.mj_step`.

Same compiled model, same run, the same gait trajectory: `softjump` is `crawler_gait.run_gait`'s
loop (`CrawlerDrive` every control step of 10 ms, then `mj_step(nstep=20)`); `raw` replays the
controls and the cups' friction (which the drive sets from the felt vacuum) it recorded through
the same `mj_step(nstep=20)` blocks (no pneumatics, no superposition); each between two
raw runs (raw P raw, `interleave.py`), the median of five repeats' ratios; and
`dm_control` is the `crawl` task's `env.step` with the scripted gait over one 10 s episode
against raw `mj_step` over that episode's own trajectory (`task_against_raw.py`). Ratios are the figures to compare between machines (../shared/NOTES.md).
"""

from __future__ import annotations

import argparse
import sys

import interleave
import mujoco
import task_against_raw

from softjump import jsonio, suite
from softjump.fourchamber import crawler_drive, crawler_gait
from softjump.fourchamber import crawler_model as crawler
from softjump.fourchamber.params import DEFAULT as ACTUATOR

FULL_PA = ACTUATOR.max_pressure_pa  # 100 kPa


def bench(steps: int, repeats: int = 5) -> dict[str, float]:
    params = crawler.DEFAULT_CRAWLER
    m = crawler.compile_scene(params)
    d = mujoco.MjData(m)
    n_sub = round(params.control_timestep_s / m.opt.timestep)
    dt = params.control_timestep_s
    # At 100 kPa, as the README's figures were measured (the default gait is the fitted one).
    gait = crawler_gait.Gait(params=params, arch_pressure_pa=FULL_PA)
    controls = []
    pads = [m.geom(f"{side}_cup_pad").id for side in crawler.SIDES]

    def through(n):
        drive = crawler_drive.CrawlerDrive(m, params)
        for k in range(n // n_sub):
            drive.step(gait.action(k * dt), dt, d)
            mujoco.mj_step(m, d, nstep=n_sub)

    def record(n):
        drive = crawler_drive.CrawlerDrive(m, params)
        for k in range(n // n_sub):
            drive.step(gait.action(k * dt), dt, d)
            controls.append((d.ctrl.copy(), m.geom_friction[pads, 0].copy()))
            mujoco.mj_step(m, d, nstep=n_sub)

    def raw(n):
        for k in range(n // n_sub):
            d.ctrl[:], m.geom_friction[pads, 0] = controls[k]
            mujoco.mj_step(m, d, nstep=n_sub)

    home = m.key("home").id
    mujoco.mj_resetDataKeyframe(m, d, home)
    record(steps)

    def timed(fn):
        mujoco.mj_resetDataKeyframe(m, d, home)
        return interleave.timed(lambda: fn(steps))

    row = interleave.interleaved(
        lambda: timed(raw), {"gait": lambda: timed(through)}, steps, repeats
    )["gait"]
    return {
        "nv": m.nv,
        "timestep_s": m.opt.timestep,
        "raw_steps_per_s": row["raw_steps_per_s"],
        "softjump_steps_per_s": row["steps_per_s"],
        "softjump_over_raw": row["over_raw"],
    }


def bench_task(steps: int, repeats: int = 5) -> dict[str, float]:
    """The `crawl` task's `env.step` with the scripted gait at 100 kPa against raw over the
    episode's own trajectory (`task_against_raw.py`)."""
    gait = crawler_gait.Gait(arch_pressure_pa=FULL_PA)

    def policy(env):
        return lambda time_step: env.task.action_map.to_normalised(
            gait.action(env.physics.data.time)
        )

    def crawl_env():
        return suite.load("crawler", "crawl", task_kwargs={"random": 0})

    n_sub = round(crawler.DEFAULT_CRAWLER.control_timestep_s / crawl_env().physics.timestep())
    n_control = min(
        max(steps // n_sub, 1), round(10.0 / crawler.DEFAULT_CRAWLER.control_timestep_s)
    )
    return task_against_raw.task_over_raw(
        crawl_env, policy, n_control, repeats, lagged_fields=("geom_friction",)
    )


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000, help="physics steps per measurement")
    parser.add_argument(
        "--repeats", type=int, default=5, help="interleaved repeats, median ratio (5)"
    )
    args = parser.parse_args(argv)
    out = bench(args.steps, args.repeats)
    task = bench_task(args.steps, args.repeats)
    out["dm_control_task_steps_per_s"] = task["task_steps_per_s"]
    out["dm_control_raw_steps_per_s"] = task["raw_steps_per_s"]
    out["dm_control_over_raw"] = task["task_over_raw"]
    print(jsonio.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
