"""Steps per second of the gripper scene through softjump and through raw `mujoco.mj_step`.

Same compiled model (the grasp scene with the tennis ball under the palm, fingers closing at
100 kPa), same run: `raw` is a bare `mj_step` loop with the controls frozen, `softjump` the
`GripperDrive` (three chamber supplies + superposition + motor controls) every 10 physics steps
as in the task, and `dm_control` the `gripper/grasp` task's `env.step`. Ratios are the figures
to compare between machines (../shared/NOTES.md).
"""

from __future__ import annotations

import argparse
import sys
import time

import mujoco

from softjump import jsonio, suite
from softjump.fourchamber import gripper, gripper_model


def _rate(fn, steps: int) -> float:
    start = time.perf_counter()
    fn(steps)
    return steps / (time.perf_counter() - start)


def bench(steps: int) -> dict[str, float]:
    spec, handles, mech = gripper_model.gripper_spec()
    m = spec.compile()
    d = mujoco.MjData(m)
    drive = gripper.GripperDrive(m, handles, mech)
    n_sub = round(gripper.CONTROL_DT_S / m.opt.timestep)
    command = gripper.grasp_pressures(gripper_model.OBJECTS["ball"], 100.0e3)

    def start():
        mujoco.mj_resetDataKeyframe(m, d, 0)
        drive.reset()
        gripper.place_object(m, d, "ball")
        drive.apply(d, command, gripper.CONTROL_DT_S)

    def raw(n):
        for _ in range(n):
            mujoco.mj_step(m, d)

    def through(n):
        for _ in range(max(n // n_sub, 1)):
            drive.apply(d, command, gripper.CONTROL_DT_S)
            mujoco.mj_step(m, d, n_sub)

    start()
    raw_sps = _rate(raw, steps)
    start()
    soft_sps = _rate(through, steps)
    env = suite.load("gripper", "grasp", task_kwargs={"random": 0, "objects": ("ball",)})
    env.reset()
    action = env.task.action_map.to_normalised(command)  # the task's [-1, 1] actions
    n_control = max(steps // env._n_sub_steps, 1)
    t0 = time.perf_counter()
    for _ in range(n_control):
        if env.step(action).last():
            env.reset()
    task_sps = n_control * env._n_sub_steps / (time.perf_counter() - t0)
    return {
        "nv": int(m.nv),
        "raw_steps_per_s": raw_sps,
        "softjump_steps_per_s": soft_sps,
        "dm_control_steps_per_s": task_sps,
        "softjump_over_raw": soft_sps / raw_sps,
        "dm_control_over_raw": task_sps / raw_sps,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000, help="physics steps per measurement")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args(argv)
    result = bench(args.steps)
    if args.json:
        print(jsonio.dumps(result))
    else:
        for key, value in result.items():
            print(f"{key:<26} {value:.4g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
