"""`softjump bhsba swing|block|crawl|swim|design|payload`: the BH-SBA spine and its robots."""

from __future__ import annotations

import argparse
import dataclasses
from typing import Any

from softjump import units, validation
from softjump.bhsba import crawl as crawl_lib
from softjump.bhsba import crawler_model, experiment
from softjump.bhsba import design as bhsba_design
from softjump.bhsba import grip as grip_lib
from softjump.bhsba import swim as swim_lib
from softjump.bhsba import swing as swing_lib
from softjump.bhsba.params import (
    CRAWLER_PRETENSION_M,
    GRIPPER_PRETENSION_M,
    SEED_FREQUENCY_HZ,
    SEED_PRETENSION_M,
    VARIANTS,
    BhsbaParams,
)
from softjump.cli import output


def register(subparsers) -> None:
    """Add `softjump bhsba` and its subcommands."""
    parser = subparsers.add_parser("bhsba", help="bistable spine actuator (seed 002)")
    sub = parser.add_subparsers(dest="bhsba_command", metavar="SUBCOMMAND", required=True)

    swing = sub.add_parser("swing", help="swing from -theta to +theta (seed Movie S2)")
    _common(swing, pressure_kpa=20.0)
    swing.add_argument(
        "--start",
        choices=("rest", "held"),
        default=None,
        help="rest: bistable rest state, other face vented (BH-SBA default); held: other face "
        "pressurised until the switch (SBA, H-SBA)",
    )
    swing.add_argument(
        "--instantaneous",
        action="store_true",
        help="pressure step instead of the flow-limited supply (the seed's FEM, Table S4)",
    )
    swing.add_argument(
        "--tube-length",
        type=float,
        default=None,
        metavar="MM",
        help="supply tube (4 mm bore) per face, mm (ASSUMPTION: 1000)",
    )
    swing.set_defaults(func=_swing)

    block = sub.add_parser(
        "block", help="dynamic blocking force: the swing stopped by a force plate (seed Fig. S6)"
    )
    _common(block, pressure_kpa=20.0)
    block.add_argument(
        "--angle",
        type=float,
        default=units.rad_to_deg(swing_lib.BLOCK_ANGLE_RAD),
        metavar="DEG",
        help="joint angle where the tip meets the plate, deg (seed Fig. S6: ~28)",
    )
    block.set_defaults(func=_block)

    crawl = sub.add_parser("crawl", help="crawler speed on a (tilted) floor (seed Movie S4, S7)")
    _common(crawl, pressure_kpa=20.0)
    crawl.add_argument(
        "--frequency", type=float, default=SEED_FREQUENCY_HZ, metavar="HZ", help="gait, Hz"
    )
    crawl.add_argument("--slope", type=float, default=0.0, metavar="DEG", help="floor tilt, deg")
    crawl.add_argument(
        "--duration",
        type=float,
        default=2.0,
        metavar="S",
        help="simulated s (2, as the README's speeds)",
    )
    crawl.add_argument(
        "--feet",
        choices=crawler_model.FEET,
        default="directional",
        help="directional pads (default), raked rigid legs, pawl toes, or pads on compliant "
        "legs at their default spring (hinged, sprung; README Crawler)",
    )
    crawl.add_argument(
        "--ensemble",
        action="store_true",
        help="also run the start perturbed by +-1e-6..1e-4 rad: mean and spread (chaotic gaits)",
    )
    crawl.set_defaults(func=_crawl)

    swim = sub.add_parser("swim", help="fish-like swimmer in water (seed Movie S8)")
    _common(swim, pressure_kpa=None)
    swim.add_argument(
        "--frequency",
        type=float,
        default=swim_lib.SWIM_FREQUENCY_HZ,
        metavar="HZ",
        help="tail beat, Hz (ASSUMPTION: the seed's is lost)",
    )
    swim.add_argument("--duration", type=float, default=3.0, metavar="S", help="simulated s")
    swim.set_defaults(func=_swim)

    design = sub.add_parser(
        "design", help="spring pretension for a rest angle or a snap pressure, checked in MuJoCo"
    )
    goal = design.add_mutually_exclusive_group(required=True)
    goal.add_argument("--rest-angle", type=float, metavar="DEG", help="rest state, deg")
    goal.add_argument(
        "--snap-pressure", type=float, metavar="KPA", help="quasi-static snap pressure, kPa"
    )
    design.add_argument(
        "--crawler",
        action="store_true",
        help="with --snap-pressure: the standing crawler's snap (its weight added)",
    )
    _spine_coupling_flag(design)
    output.add_json_flag(design)
    design.set_defaults(func=_design)

    payload = sub.add_parser(
        "payload", help="largest payload of the motor-stretched gripper (S-11)"
    )
    payload.add_argument(
        "--stretch", type=float, required=True, metavar="MM", help="spring pulled by the motor, mm"
    )
    payload.add_argument(
        "--pretension",
        type=float,
        default=GRIPPER_PRETENSION_M * 1e3,
        metavar="MM",
        help="gripper spring pretension Delta x_I before the motor pulls, mm (ASSUMPTION: 2)",
    )
    output.add_json_flag(payload)
    payload.set_defaults(func=_payload)


def _common(parser: argparse.ArgumentParser, pressure_kpa: float | None) -> None:
    parser.add_argument("--variant", choices=VARIANTS, default="bh-sba", help="actuator variant")
    parser.add_argument(
        "--pretension", type=float, default=None, metavar="MM",
        help=f"spring Delta x_I, mm (bh-sba only; default {units.m_to_mm(SEED_PRETENSION_M):g}, "
        f"crawl: the fitted {units.m_to_mm(CRAWLER_PRETENSION_M):.2f})",
    )
    parser.add_argument(
        "--pressure",
        type=float,
        default=pressure_kpa,
        metavar="KPA",
        help="supply, kPa"
        + (
            ""
            if pressure_kpa is not None
            else " (default: the seed's 160, capped at the calibration's range)"
        ),
    )
    _spine_coupling_flag(parser)
    output.add_json_flag(parser)


def _spine_coupling_flag(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--spine-coupling",
        type=float,
        default=None,
        metavar="BETA",
        help="share of S-2's squeeze the chambers take, 0-1 (default: sba.json's fitted 0.14; "
        "for sensitivity studies)",
    )


def _refuse_flags_the_variant_lacks(args) -> None:
    """InputError for a flag that does not apply to `--variant` (it would be dropped)."""
    variant = args.variant
    if args.pretension is not None and variant != "bh-sba":
        raise validation.InputError(
            f"--pretension applies to --variant bh-sba only: {variant!r} has no spring"
        )
    if args.spine_coupling is not None and variant == "sba":
        raise validation.InputError(
            "--spine-coupling applies to --variant h-sba and bh-sba only: 'sba' has no spine"
        )
    if getattr(args, "start", None) == "rest" and variant != "bh-sba":
        raise validation.InputError(
            f"--start rest applies to --variant bh-sba only: {variant!r} has no rest state "
            "off zero (use --start held)"
        )


def _params(args, default_pretension_m: float = SEED_PRETENSION_M) -> BhsbaParams:
    _refuse_flags_the_variant_lacks(args)
    default_mm = units.m_to_mm(default_pretension_m)
    pretension_mm = default_mm if args.pretension is None else args.pretension
    pretension_m = units.mm_to_m(validation.finite("--pretension", pretension_mm, "mm"))
    return BhsbaParams(
        variant=args.variant, pretension_m=pretension_m, spine_coupling=args.spine_coupling
    )


def _pressure_pa(
    args, p: BhsbaParams, flag: str = "pressure", value_kpa: float | None = None
) -> float:
    """A supply pressure given in kPa (`--pressure` unless `value_kpa`), within the map, in Pa."""
    max_kpa = units.pa_to_kpa(p.actuator.max_pressure_pa)
    kpa = args.pressure if value_kpa is None else value_kpa
    pressure_kpa = validation.in_range(flag, kpa, 0.0, max_kpa, "kPa")
    return experiment.check_pressure(units.kpa_to_pa(pressure_kpa), p)


def _angle_rad(flag: str, value_deg: float, low_deg: float, top_rad: float) -> float:
    """An angle given in degrees, checked against a range whose top is in radians (compared at
    1e-6 deg, so a top of 60 deg accepts 60), in rad."""
    top_deg = round(units.rad_to_deg(top_rad), 6)
    angle_deg = validation.in_range(flag, value_deg, low_deg, top_deg, "deg")
    return min(units.deg_to_rad(angle_deg), top_rad)


def _swing(args) -> dict[str, Any]:
    p = _params(args)
    if args.tube_length is not None:
        tube_mm = validation.in_range("--tube-length", args.tube_length, 0.0, 1.0e4, "mm")
        p = dataclasses.replace(p, tube_length_m=units.mm_to_m(tube_mm))
    pressure_pa = _pressure_pa(args, p)
    return swing_lib.swing_report(
        p, pressure_pa, start=args.start, instantaneous=args.instantaneous
    )


def _block(args) -> dict[str, Any]:
    p = _params(args)
    pressure_pa = _pressure_pa(args, p)
    angle_rad = _angle_rad("--angle", args.angle, 0.0, swing_lib.max_block_angle_rad(p))
    result = swing_lib.blocking_force(pressure_pa=pressure_pa, block_angle_rad=angle_rad, params=p)
    return {**dataclasses.asdict(result), "spine_coupling": p.effective_spine_coupling}


def _crawl(args) -> dict[str, Any]:
    p = _params(args, CRAWLER_PRETENSION_M)  # Movie S4's pretension: FITTED
    pressure_pa = _pressure_pa(args, p)
    # The model takes |slope| <= 0.5 rad (28.6 deg); say so in degrees here.
    slope_rad = units.deg_to_rad(validation.in_range("--slope", args.slope, -28.6, 28.6, "deg"))
    kwargs = {
        "params": p,
        "pressure_pa": pressure_pa,
        "frequency_hz": args.frequency,
        "slope_rad": slope_rad,
        "duration_s": args.duration,
        "feet": args.feet,
    }
    result = crawl_lib.crawl(**kwargs)
    out = dict(result.__dict__)
    out["spine_coupling"] = p.effective_spine_coupling
    out["feet"] = args.feet
    speed = result.speed_m_per_s
    if args.ensemble:
        ens = crawl_lib.crawl_ensemble(**kwargs)
        out["ensemble"] = dataclasses.asdict(ens)
        speed = ens.mean_m_per_s
    out["climbs"] = (speed > 0.0) if slope_rad > 0.0 else None
    # The standing crawler's quasi-static snap (S-2 plus the weight; BH-SBA only).
    out["crawler_snap_pressure_pa"] = (
        crawl_lib.crawler_snap_pressure_pa(p) if p.has_spring else None
    )
    return out


def _swim(args) -> dict[str, Any]:
    p = _params(args)
    if args.pressure is None:
        args.pressure = units.pa_to_kpa(swim_lib.swim_pressure_pa(p))
    pressure_pa = _pressure_pa(args, p)
    result = swim_lib.swim(
        pressure_pa=pressure_pa, frequency_hz=args.frequency, duration_s=args.duration, params=p
    )
    return {**result.__dict__, "spine_coupling": p.effective_spine_coupling}


def _design(args) -> dict[str, Any]:
    p = BhsbaParams(spine_coupling=args.spine_coupling)
    if args.rest_angle is not None:
        if args.crawler:
            raise validation.InputError(
                "--crawler applies to --snap-pressure only (the rest angle is the rig's, S-3)"
            )
        theta_rad = _angle_rad("--rest-angle", args.rest_angle, 0.06, p.stop_angle_rad)
        result = bhsba_design.design_rest_angle(theta_rad, p)
    else:
        pressure_pa = _pressure_pa(args, p, "--snap-pressure", args.snap_pressure)
        result = bhsba_design.design_snap_pressure(pressure_pa, p, crawler=args.crawler)
    if not result.verified:
        raise validation.InputError(_failed_check(result))
    return dataclasses.asdict(result)


def _failed_check(d: bhsba_design.PretensionDesign) -> str:
    """Why a design's MuJoCo check failed, in the edge's units."""
    head = (
        f"the design (--pretension {units.m_to_mm(d.pretension_m):.3f} mm) fails its MuJoCo check: "
    )
    if abs(d.simulated_rest_angle_rad - d.rest_angle_rad) >= bhsba_design.REST_TOLERANCE_RAD:
        return head + (
            f"the rig settles at {units.rad_to_deg(d.simulated_rest_angle_rad):.1f} deg, not S-3's "
            f"{units.rad_to_deg(d.rest_angle_rad):.1f} deg"
        )
    rig = d.target == "snap_pressure"
    below = 1.0 - bhsba_design.SNAP_MARGIN if rig else bhsba_design.CRAWLER_BELOW
    above = 1.0 + bhsba_design.SNAP_MARGIN if rig else bhsba_design.CRAWLER_ABOVE
    where = "in the swing rig" if rig else "in the standing crawler's gait"
    if d.snaps_below:
        return head + (
            f"it already snaps at {below:g}x of the target {where}: the flow-limited fill "
            "carries the spine over this weak a barrier dynamically, so the quasi-static design "
            "is not the dynamic one"
        )
    return head + f"it does not snap at {above:g}x of the target {where}"


def _payload(args) -> dict[str, Any]:
    top_mm = units.m_to_mm(grip_lib.MAX_STRETCH_M)
    stretch_m = units.mm_to_m(validation.in_range("--stretch", args.stretch, 0.0, top_mm, "mm"))
    pretension_m = units.mm_to_m(validation.finite("--pretension", args.pretension, "mm"))
    return grip_lib.payload(stretch_m, pretension_m)
