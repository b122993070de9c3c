"""`softjump jumper jump|hop|design pillar|design bottle [--into]` (`jump` and `design` also as
top-level `softjump jump|design`, the README's demo names) and `softjump demo`: the directional
jumper."""

from __future__ import annotations

import argparse

from softjump import units, validation
from softjump.cli.cmd_media import add_video_flags, video_options
from softjump.cli.output import add_json_flag

_TRAJECTORY_STRIDE = 10  # samples of 0.1 ms: the JSON trajectory of C every 1 ms
_DEMO_DURATION_S = 0.6  # s of simulated time: snap, flight and landing on the pillar
_DEMO_SLOWDOWN = 8.0  # the flight lasts ~0.2 s: 8x slow motion shows it


def register(subparsers: argparse._SubParsersAction) -> None:
    group = subparsers.add_parser("jumper", help="the directional jumper (seed 000)")
    verbs = group.add_subparsers(dest="verb", metavar="VERB", required=True)
    _add_jump_and_design(verbs)
    _add_hop(verbs)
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
    bottle = targets.add_parser("bottle", help="jump out of (or --into) the 130 mm bottle")
    bottle.add_argument(
        "--into",
        action="store_true",
        help="jump from the floor outside into the bottle (default: out of it)",
    )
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

    if args.into:
        from softjump.jumper.design import design_bottle_into

        return design_bottle_into().summary()
    return design_bottle().summary()


def _add_hop(verbs: argparse._SubParsersAction) -> None:
    from softjump.jumper import hop, terrain

    hop_parser = verbs.add_parser(
        "hop", help="continuous jumping over a terrain: N snaps of the semi-open cycle"
    )
    hop_parser.add_argument(
        "--pressure",
        default=str(units.pa_to_kpa(hop.DEFAULT_PRESSURE_PA)),
        metavar="KPA",
        help=f"preset pressure of every snap (kPa, default {units.pa_to_kpa(hop.DEFAULT_PRESSURE_PA):g})",
    )
    hop_parser.add_argument(
        "--jumps", default="5", metavar="N", help=f"number of snaps, 1-{hop.MAX_JUMPS} (default 5)"
    )
    hop_parser.add_argument(
        "--terrain", default="flat", metavar="NAME", help=f"one of {', '.join(terrain.NAMES)}"
    )
    hop_parser.add_argument(
        "--seed", default="0", metavar="S", help="terrain draw, an integer in [0, 2**32)"
    )
    hop_parser.add_argument(
        "--video", metavar="F.mp4", help="also film the run headless (tracking camera) to F.mp4"
    )
    add_video_flags(hop_parser, width=480, height=360)
    add_json_flag(hop_parser)
    hop_parser.set_defaults(func=_hop)


def _integer(name: str, text: str) -> int:
    try:
        return int(text)
    except (TypeError, ValueError):
        raise validation.InputError(f"{name} must be an integer, got {text!r}") from None


def _hop(args: argparse.Namespace) -> dict:
    from softjump.jumper import JumperParams, SnapModel, hop, terrain

    terrain.check_name(args.terrain, "--terrain")
    jumps = _integer("--jumps", args.jumps)
    if not 1 <= jumps <= hop.MAX_JUMPS:
        raise validation.InputError(f"--jumps must be in [1, {hop.MAX_JUMPS}], got {jumps!r}")
    pressure_kpa = validation.finite("--pressure", args.pressure, "kPa")
    snap = SnapModel.load()
    low_kpa = units.pa_to_kpa(snap.snap_pressure_pa) * (1.0 + hop.PRESSURE_MARGIN)
    high_kpa = units.pa_to_kpa(JumperParams().max_pressure_pa)
    validation.in_range("--pressure", pressure_kpa, round(low_kpa, 2), high_kpa, "kPa")
    seed = _integer("--seed", args.seed)
    if not 0 <= seed < 2**32:
        raise validation.InputError(f"--seed must be in [0, 2**32), got {seed!r}")
    pressure_pa = units.kpa_to_pa(pressure_kpa)
    video = None
    if args.video is None:
        result = hop.hop(pressure_pa, jumps, args.terrain, seed, snap=snap)
    else:
        from softjump import render

        video, result = render.record_simulation(
            lambda on_step: hop.hop(
                pressure_pa, jumps, args.terrain, seed, snap=snap, on_step=on_step
            ),
            args.video,
            **video_options(args),
        )
    out = result.summary()
    rows = out.pop("jumps")
    intervals = out.pop("time_between_snaps_s")
    for k, row in enumerate(rows):
        landing = row["landing_m"]
        out[f"jump_{k + 1}"] = {
            "snap_time_s": row["snap_time_s"],
            "time_since_last_snap_s": None if k == 0 else float(intervals[k - 1]),
            "supply_pressure_pa": row["supply_pressure_pa"],
            "snap_chamber_pressure_pa": row["snap_chamber_pressure_pa"],
            "snap_bar_angle_rad": row["snap_bar_angle_rad"],
            "start_x_m": float(row["start_m"][0]),
            "start_z_m": float(row["start_m"][2]),
            "jumped": row["jumped"],
            "apex_z_m": row["apex_z_m"],
            "landing_x_m": None if landing is None else float(landing[0]),
            "landing_z_m": None if landing is None else float(landing[2]),
            "rest_x_m": float(row["rest_m"][0]),
            "rest_tilt_rad": row["rest_tilt_rad"],
            "attitude": row["attitude"],
        }
    if video is not None:
        out["video"] = video
    return out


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
