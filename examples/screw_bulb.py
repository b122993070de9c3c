"""Screw a light bulb into its E27 socket with the scripted twist gait (seed 001 Fig. 18).

Runs the `gripper/screw_bulb` task with `POLICIES["screw_bulb"]` (the `ScrewGait` of
`softjump.fourchamber.gripper`: grip, twist, release, return, 0.25 s per phase) and prints the
bulb's turn and seated depth once per gait cycle, then one JSON line. Usage:

    python examples/screw_bulb.py [--cycles N]
"""

from __future__ import annotations

import argparse
import math
import sys

from softjump import jsonio, suite
from softjump.fourchamber import gripper, gripper_model


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cycles", type=int, default=25, help="gait cycles to run (1 s each)")
    args = parser.parse_args(argv)
    gait = gripper.ScrewGait()
    env = suite.load(
        "gripper",
        "screw_bulb",
        task_kwargs={"random": 0, "time_limit": args.cycles * gait.cycle_s()},
    )
    policy = suite.domain_module("gripper").POLICIES["screw_bulb"](env)
    time_step = env.reset()
    per_cycle = round(gait.cycle_s() / env.control_timestep())
    step = 0
    seated_at = None
    while not time_step.last():
        time_step = env.step(policy(time_step))
        step += 1
        depth = env.physics.seated_depth()
        if seated_at is None and time_step.reward > 0.99:
            seated_at = env.physics.data.time
        if step % per_cycle == 0:
            print(
                f"t {env.physics.data.time:5.1f} s  turn {math.degrees(env.physics.bulb_turn()):7.1f} deg"
                f"  depth {depth * 1e3:5.2f} mm  reward {time_step.reward:.3f}"
            )
    print(jsonio.dumps({
        "turn_rad": env.physics.bulb_turn(),
        "seated_depth_m": env.physics.seated_depth(),
        "seated_at_s": seated_at,
        "thread_pitch_m": gripper_model.DEFAULT_GRIPPER.thread_pitch_m,
        "reward": time_step.reward,
    }))  # fmt: skip
    return 0 if seated_at is not None else 1


if __name__ == "__main__":
    sys.exit(main())
