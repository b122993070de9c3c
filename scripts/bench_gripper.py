"""Steps per second of the gripper scene through softjump and through raw `mujoco.mj_step`.

Same compiled model (the grasp scene with the tennis ball under the palm, fingers closing at
100 kPa), same run: `softjump` is the `GripperDrive` (three chamber supplies + superposition +
motor controls) every 10 physics steps as in the task, `raw` a bare `mj_step` loop that replays
the controls and hinge stiffnesses the drive wrote (recorded once), so both step the same
physics; each between two raw runs (raw P raw, `interleave.py`), the median of five repeats'
ratios. `grasp_3_5_s` is the protocol's first 3.5 s alone (the
lines still filling), and `dm_control` the `gripper/grasp` task's `env.step` over one 5 s
episode against raw `mj_step` over that episode's own trajectory (`task_against_raw.py`). Ratios are the figures
to compare between machines (../shared/NOTES.md).
"""

from __future__ import annotations

import argparse
import sys

import interleave
import mujoco
import task_against_raw

from softjump import jsonio, suite
from softjump.fourchamber import gripper, gripper_model


def bench(steps: int, repeats: int = 5) -> dict[str, float]:
    spec, handles, mech = gripper_model.gripper_spec()
    m = spec.compile()
    d = mujoco.MjData(m)
    drive = gripper.GripperDrive(m, handles, mech)
    n_sub = round(gripper.CONTROL_DT_S / m.opt.timestep)
    n_control = max(steps // n_sub, 1)
    command = gripper.grasp_pressures(gripper_model.OBJECTS["ball"], 100.0e3)
    stiffness0 = m.jnt_stiffness.copy()

    def start():
        m.jnt_stiffness[:] = stiffness0
        mujoco.mj_resetDataKeyframe(m, d, 0)
        drive.reset()
        gripper.place_object(m, d, "ball")

    # What the drive writes each control step (controls, hinge stiffness), recorded once: the
    # raw loop replays it, so both loops step the same physics (the fingers closing on the ball).
    start()
    record = []
    for _ in range(n_control):
        drive.apply(d, command, gripper.CONTROL_DT_S)
        record.append((d.ctrl.copy(), m.jnt_stiffness.copy()))
        mujoco.mj_step(m, d, n_sub)

    def raw(record=record):
        start()
        return interleave.timed(lambda: _replay(m, d, record, n_sub))

    def through(n=n_control):
        start()
        return interleave.timed(lambda: _drive(drive, d, m, command, n, n_sub))

    # The same protocol's first 3.5 s only (the grasp: close, lift, hold): lines still filling.
    grasp_control = min(round(3.5 / gripper.CONTROL_DT_S), n_control)
    drive_rows = interleave.interleaved(raw, {"drive": through}, n_control * n_sub, repeats)
    grasp_rows = interleave.interleaved(
        lambda: raw(record[:grasp_control]),
        {"grasp": lambda: through(grasp_control)},
        grasp_control * n_sub,
        repeats,
    )

    def grasp_env():
        return suite.load("gripper", "grasp", task_kwargs={"random": 0, "objects": ("ball",)})

    def policy(env):
        action = env.task.action_map.to_normalised(command)  # the task's [-1, 1] actions
        return lambda time_step: action

    # One 5 s episode (the task's time limit) against raw over its own trajectory.
    n_env = min(max(steps // n_sub, 1), round(5.0 / gripper.CONTROL_DT_S))
    task = task_against_raw.task_over_raw(grasp_env, policy, n_env, repeats, ("jnt_stiffness",))
    return {
        "nv": int(m.nv),
        "raw_steps_per_s": drive_rows["drive"]["raw_steps_per_s"],
        "softjump_steps_per_s": drive_rows["drive"]["steps_per_s"],
        "dm_control_steps_per_s": task["task_steps_per_s"],
        "dm_control_raw_steps_per_s": task["raw_steps_per_s"],
        "softjump_over_raw": drive_rows["drive"]["over_raw"],
        "grasp_3_5_s_softjump_over_raw": grasp_rows["grasp"]["over_raw"],
        "dm_control_over_raw": task["task_over_raw"],
    }


def _replay(m, d, record, n_sub):
    for ctrl, stiffness in record:
        d.ctrl[:] = ctrl
        m.jnt_stiffness[:] = stiffness
        mujoco.mj_step(m, d, n_sub)


def _drive(drive, d, m, command, n_control, n_sub):
    for _ in range(n_control):
        drive.apply(d, command, gripper.CONTROL_DT_S)
        mujoco.mj_step(m, d, n_sub)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000, help="physics steps per measurement")
    parser.add_argument(
        "--repeats", type=int, default=5, help="interleaved repeats, median ratio (5)"
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args(argv)
    result = bench(args.steps, args.repeats)
    if args.json:
        print(jsonio.dumps(result))
    else:
        for key, value in result.items():
            print(f"{key:<26} {value:.4g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
