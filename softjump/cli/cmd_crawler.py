"""`softjump crawler gait`: the four-chamber inchworm crawler's gait, simulated and measured."""

from __future__ import annotations

import argparse

from softjump import units, validation
from softjump.cli.output import add_json_flag


def register(subparsers: argparse._SubParsersAction) -> None:
    crawler = subparsers.add_parser("crawler", help="the four-chamber inchworm crawler")
    commands = crawler.add_subparsers(dest="crawler_command", metavar="COMMAND", required=True)
    gait = commands.add_parser(
        "gait", help="simulate the seed's crawling sequence; speed, step length, heading change"
    )
    gait.add_argument("--cycles", type=int, default=10, help="gait cycles of ~1 s (default 10)")
    gait.add_argument(
        "--steer",
        choices=("left", "right"),
        default=None,
        help="steering cycles: inflate chambers 1+4 (left) or 2+3 (right) in step 2",
    )
    gait.add_argument(
        "--pressure",
        type=float,
        default=None,
        metavar="KPA",
        help="chamber pressure of step 2 (kPa, default 100)",
    )
    gait.add_argument(
        "--steer-fraction",
        type=float,
        default=None,
        metavar="S",
        help="share of the side pair when steering, 0-1 (default 1: side pair only)",
    )
    gait.add_argument("--no-hysteresis", action="store_true", help="switch chamber hysteresis off")
    gait.add_argument(
        "--no-dynamics", action="store_true", help="pressures follow commands instantly"
    )
    add_json_flag(gait)
    gait.set_defaults(func=_gait)


def _gait(args: argparse.Namespace) -> dict:
    from softjump.fourchamber import crawler_gait
    from softjump.fourchamber.params import DEFAULT

    if args.steer_fraction is not None and args.steer is None:
        raise validation.InputError(
            f"--steer-fraction {args.steer_fraction!r} needs --steer left|right"
        )
    pressure = None
    if args.pressure is not None:  # checked here in the user's kPa
        max_kpa = units.pa_to_kpa(DEFAULT.max_pressure_pa)
        pressure_kpa = validation.in_range("--pressure", args.pressure, 0.0, max_kpa, "kPa")
        pressure = units.kpa_to_pa(pressure_kpa)
    result = crawler_gait.run_gait(
        cycles=args.cycles,
        steer=args.steer,
        arch_pressure_pa=pressure,
        steer_fraction=args.steer_fraction,
        dynamics=not args.no_dynamics,
        hysteresis=not args.no_hysteresis,
    )
    return result.to_dict()
