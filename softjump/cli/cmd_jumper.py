"""`softjump jumper jump|design pillar|design bottle` (also as top-level `softjump jump|design`,
the README's demo names) and `softjump demo`: the directional jumper."""

from __future__ import annotations

import argparse

from softjump import units, validation
from softjump.cli.output import add_json_flag

_TRAJECTORY_STRIDE = 10  # samples of 0.1 ms: the JSON trajectory of C every 1 ms
_DEMO_DURATION_S = 0.6  # s of simulated time: snap, flight and landing on the pillar
_DEMO_SLOWDOWN = 8.0  # the flight lasts ~0.2 s: 8x slow motion shows it


def register(subparsers: argparse._SubParsersAction) -> None:
    group = subparsers.add_parser("jumper", help="the directional jumper (seed 000)")
    verbs = group.add_subparsers(dest="verb", metavar="VERB", required=True)
    _add_jump_and_design(verbs)
    _add_jump_and_design(subparsers, alias=True)

    demo = subparsers.add_parser(
        "demo", help="design the jump onto the 130 mm pillar and film it (mp4)"
    )
    demo.add_argument("--out", default="pillar.mp4", help="video file to write (.mp4)")
    add_json_flag(demo)
    demo.set_defaults(func=_demo)


def _add_jump_and_design(subparsers: argparse._SubParsersAction, alias: bool = False) -> None:
    """`jump` and `design` under `subparsers` (the `jumper` group, or top level as aliases)."""
    suffix = " (= softjump jumper ...)" if alias else ""
    jump = subparsers.add_parser(
        "jump", help="one jump of the directional jumper on flat ground" + suffix
    )
    how = jump.add_mutually_exclusive_group(required=True)
    how.add_argument("--pressure", type=float, metavar="KPA", help="preset pressure (kPa)")
    how.add_argument(
        "--quasi-static", action="store_true", help="slow syringe inflation (0.1 mL/s) to p_c"
    )
    jump.add_argument(
        "--full-trajectory",
        action="store_true",
        help="C's trajectory at every 0.1 ms sample in --json (default: every 1 ms)",
    )
    add_json_flag(jump)
    jump.set_defaults(func=_jump)

    design = subparsers.add_parser("design", help="inflation that reaches a target" + suffix)
    targets = design.add_subparsers(dest="target", metavar="TARGET", required=True)
    pillar = targets.add_parser("pillar", help="land on a pillar top")
    pillar.add_argument("--distance", type=float, required=True, metavar="MM", help="l_p (mm)")
    pillar.add_argument("--height", type=float, required=True, metavar="MM", help="h_p (mm)")
    add_json_flag(pillar)
    pillar.set_defaults(func=_design_pillar)
    bottle = targets.add_parser("bottle", help="jump out of the 130 mm bottle")
    add_json_flag(bottle)
    bottle.set_defaults(func=_design_bottle)


def _jump(args: argparse.Namespace) -> dict:
    from softjump.jumper import BelowSnapPressure, JumperParams, SnapModel, simulate_jump

    snap = SnapModel.load()
    if args.quasi_static:
        result = simulate_jump(mode="quasi_static", snap=snap)
    else:
        max_kpa = units.pa_to_kpa(JumperParams().max_pressure_pa)
        pressure_kpa = validation.in_range("--pressure", args.pressure, 0.0, max_kpa, "kPa")
        try:
            result = simulate_jump(units.kpa_to_pa(pressure_kpa), mode="preset", snap=snap)
        except BelowSnapPressure as err:
            raise validation.InputError(
                f"--pressure {pressure_kpa:g} kPa is below the snapping pressure p_c = "
                f"{units.pa_to_kpa(err.snap_pressure_pa):.8g} kPa: the shell never snaps and "
                "the robot does not jump"
            ) from None
    summary = result.summary()
    summary["calibration_source"] = snap.source
    if args.quasi_static:
        summary["inflation_time_s"] = snap.syringe_time_to_snap_s(JumperParams())
    every = 1 if args.full_trajectory else _TRAJECTORY_STRIDE
    summary["trajectory"] = {
        "time_s": result.time_s[::every],
        "centroid_m": result.centroid_m[::every],
        "in_contact": result.in_contact[::every],
    }
    return summary


def _design_pillar(args: argparse.Namespace) -> dict:
    from softjump.jumper import design_pillar

    distance_mm = validation.in_range("--distance", args.distance, 0.0, 500.0, "mm")
    height_mm = validation.in_range("--height", args.height, 5.0, 500.0, "mm")
    design = design_pillar(units.mm_to_m(distance_mm), units.mm_to_m(height_mm))
    return design.summary()


def _design_bottle(args: argparse.Namespace) -> dict:
    from softjump.jumper import design_bottle

    return design_bottle().summary()


def _demo(args: argparse.Namespace) -> dict:
    from softjump import render
    from softjump.jumper import design_pillar
    from softjump.jumper.model import DEFAULT_PILLAR

    design = design_pillar(DEFAULT_PILLAR.distance_m, DEFAULT_PILLAR.height_m)
    video = render.record_video(
        "jumper",
        "pillar",
        args.out,
        task_kwargs={
            "distance_m": DEFAULT_PILLAR.distance_m,
            "height_m": DEFAULT_PILLAR.height_m,
        },
        duration_s=_DEMO_DURATION_S,
        slowdown=_DEMO_SLOWDOWN,
    )
    return {"design": design.summary(), "video": video}
