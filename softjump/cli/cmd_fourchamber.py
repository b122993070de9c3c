"""`softjump fourchamber bend|pressures|payload|gait`: the four-chamber actuator (seed 001).

`bend` and `pressures` are the finger's model (and its simulation), `payload` the three-finger
gripper's largest held mass, `gait` the inchworm crawler's gait, simulated and measured.
"""

from __future__ import annotations

import argparse
import math
from typing import Any

from softjump import units, validation
from softjump.cli import output
from softjump.fourchamber import analytic, crawler_gait, finger, finger_rig, gripper, gripper_model
from softjump.fourchamber.params import DEFAULT


def register(subparsers) -> None:
    """Add `softjump fourchamber` and its verbs."""
    parser = subparsers.add_parser(
        "fourchamber", help="four-chamber omnidirectional actuator: finger, gripper, crawler"
    )
    sub = parser.add_subparsers(dest="fourchamber_command", metavar="SUBCOMMAND", required=True)
    bend = sub.add_parser("bend", help="bending direction and angle for four chamber pressures")
    bend.add_argument(
        "--pressures", type=float, nargs=4, required=True, metavar="KPA",
        help="gauge pressures of chambers 1-4, kPa",
    )  # fmt: skip
    bend.add_argument("--no-sim", action="store_true", help="model only, skip the simulation")
    output.add_json_flag(bend)
    bend.set_defaults(func=_bend)
    pressures = sub.add_parser("pressures", help="chamber pressures for a direction and angle")
    pressures.add_argument("--direction", type=float, required=True, metavar="DEG", help="phi, deg")
    pressures.add_argument("--angle", type=float, required=True, metavar="DEG", help="theta_t, deg")
    output.add_json_flag(pressures)
    pressures.set_defaults(func=_pressures)

    payload = sub.add_parser(
        "payload", help="gripper: largest mass held 2 s without slipping (simulated)"
    )
    payload.add_argument("--pressure", type=float, default=100.0, metavar="KPA", help="supply, kPa")
    payload.add_argument(
        "--object", required=True, metavar="NAME", help=f"one of {sorted(gripper_model.OBJECTS)}"
    )
    output.add_json_flag(payload)
    payload.set_defaults(func=_payload)

    gait = sub.add_parser(
        "gait", help="crawler: simulate the seed's crawling sequence; speed, step, heading change"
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
        help="chamber pressure of step 2 (kPa; default the fitted gait's, ~22; 100 is the max)",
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
    output.add_json_flag(gait)
    gait.set_defaults(func=_gait)


def _pressures_pa(values_kpa) -> list[float]:
    max_kpa = units.pa_to_kpa(DEFAULT.max_pressure_pa)
    return [
        units.kpa_to_pa(validation.in_range(f"pressure of chamber {i + 1}", v, 0.0, max_kpa, "kPa"))
        for i, v in enumerate(values_kpa)
    ]


def _bend(args) -> dict[str, Any]:
    return finger_rig.bend_report(_pressures_pa(args.pressures), simulate=not args.no_sim)


def _pressures(args) -> dict[str, Any]:
    phi = units.deg_to_rad(validation.in_range("--direction", args.direction, -360.0, 360.0, "deg"))
    theta = units.deg_to_rad(validation.non_negative("--angle", args.angle, "deg"))
    curves = finger.FingerMechanics.load(DEFAULT).curves
    pressures = analytic.pressures_for_bend(phi, theta, DEFAULT, curves)
    back = analytic.bend_from_pressures(pressures, DEFAULT, curves)
    return {
        "direction_rad": math.remainder(phi, 2 * math.pi),
        "angle_rad": theta,
        "pressures_pa": pressures.tolist(),
        **{f"chamber_{i + 1}_pressure_pa": float(p) for i, p in enumerate(pressures)},
        "reachable_angle_rad": analytic.reachable_angle_rad(phi, DEFAULT, curves),
        "check": {"direction_rad": back.direction_rad, "angle_rad": back.angle_rad},
    }


def _payload(args) -> dict[str, Any]:
    obj = gripper_model.object_named(args.object)
    max_kpa = units.pa_to_kpa(DEFAULT.max_pressure_pa)
    pressure_pa = units.kpa_to_pa(
        validation.in_range("--pressure", args.pressure, 0.0, max_kpa, "kPa")
    )
    mass, trials = gripper.payload_kg(obj.name, pressure_pa)
    own = gripper.run_grasp(obj.name, pressure_pa)
    return {
        "object": obj.name,
        "pressure_pa": pressure_pa,
        "payload_kg": mass,
        "object_mass_kg": obj.mass_kg,
        "finger_circle_radius_m": gripper_model.finger_circle_for(obj),
        "holds_own_mass": own.held,
        "hold_s": gripper.HOLD_S,
        "lift_m": gripper.LIFT_M,
        "slip_tolerance_m": gripper.SLIP_TOLERANCE_M,
        "trials": [{"mass_kg": t.mass_kg, "held": t.held, "slip_m": t.slip_m} for t in trials],
    }


def _gait(args: argparse.Namespace) -> dict:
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
