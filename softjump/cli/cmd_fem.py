"""`softjump fem cap|jumper|unit|sba` (FEM benchmarks, the robots' bodies) and `softjump calibrate`.

`fem jumper` is the 2D axisymmetric shell (softjump.fem); `fem jumper --incision`, `fem unit` and
`fem sba` are the 3D models (softjump.fem3d, the optional extra softjump[fem3d])."""

from __future__ import annotations

import argparse
import math

from softjump import units
from softjump.cli.output import add_json_flag
from softjump.validation import InputError, in_range


def register(subparsers: argparse._SubParsersAction) -> None:
    fem = subparsers.add_parser("fem", help="finite-element benchmarks and shells (softjump.fem)")
    jobs = fem.add_subparsers(dest="job", metavar="JOB", required=True)

    cap = jobs.add_parser("cap", help="snap-through of a clamped spherical cap (benchmark)")
    cap.add_argument("--radius", type=float, required=True, metavar="MM", help="mid-surface R (mm)")
    cap.add_argument("--thickness", type=float, required=True, metavar="MM", help="T (mm)")
    cap.add_argument("--half-angle", type=float, required=True, metavar="DEG", help="alpha (deg)")
    cap.add_argument("--young", type=float, required=True, metavar="KPA", help="E (kPa)")
    cap.add_argument("--poisson", type=float, required=True, metavar="NU", help="nu")
    cap.add_argument("--elements", type=int, default=40, help="elements along the meridian")
    add_json_flag(cap)
    cap.set_defaults(func=_cap)

    jumper = jobs.add_parser("jumper", help="p-V path and snap of the jumper shell (seed 000)")
    jumper.add_argument(
        "--refinement", type=float, default=None, help="mesh level (default: shipped)"
    )
    jumper.add_argument("--curve", action="store_true", help="include the p-V path in --json")
    jumper.add_argument(
        "--incision", action="store_true", help="3D half body with the T-incision (fem3d)"
    )
    add_json_flag(jumper)
    jumper.set_defaults(func=_jumper)

    unit = jobs.add_parser("unit", help="3D four-chamber PneuNet unit (seed 001, fem3d)")
    unit.add_argument("--refinement", type=float, default=None, help="elements per mm")
    unit.add_argument("--curve", action="store_true", help="include the curves in --json")
    add_json_flag(unit)
    unit.set_defaults(func=_unit)

    sba = jobs.add_parser("sba", help="3D BH-SBA actuator: pressure-angle map (seed 002, fem3d)")
    sba.add_argument("--refinement", type=float, default=None, help="mesh level")
    sba.add_argument("--curve", action="store_true", help="include the curves in --json")
    add_json_flag(sba)
    sba.set_defaults(func=_sba)

    calibrate = subparsers.add_parser(
        "calibrate", help="recompute the FEM calibration files next to the models"
    )
    calibrate.add_argument(
        "--check", action="store_true", help="recompute on coarse meshes; fail if files are stale"
    )
    calibrate.add_argument(
        "--robot", action="append", default=[], help="only this robot (repeatable)"
    )
    add_json_flag(calibrate)
    calibrate.set_defaults(func=_calibrate)


def _cap(args: argparse.Namespace) -> dict:
    from softjump.fem import benchmarks

    # Bounds keep the benchmark in the small-strain shell regime it is for (R/t <= 1e4) and in
    # sizes a laptop solves: 1 um to 10 m radii, moduli from 1 Pa to 1 TPa.
    radius = units.mm_to_m(in_range("--radius", args.radius, 1e-3, 1e4, "mm"))
    thickness = units.mm_to_m(in_range("--thickness", args.thickness, 1e-4, 1e4, "mm"))
    if thickness >= radius:
        raise InputError(
            f"thickness must be < radius, got --thickness {args.thickness!r} mm >= --radius "
            f"{args.radius!r} mm"
        )
    in_range("--half-angle", args.half_angle, units.rad_to_deg(1e-3), 90.0, "deg")
    if radius / thickness > 1e4:
        raise InputError(
            f"--radius / --thickness must be <= 1e4, got {args.radius!r} / {args.thickness!r}"
        )
    if not 4 <= args.elements <= 400:
        raise InputError(f"--elements must be in [4, 400], got {args.elements!r}")
    young = units.kpa_to_pa(in_range("--young", args.young, 1e-3, 1e9, "kPa"))
    in_range("--poisson", args.poisson, -0.99, 0.499, "")
    r = benchmarks.clamped_cap(
        radius,
        thickness,
        units.deg_to_rad(args.half_angle),
        young,
        args.poisson,
        n_arc=args.elements,
    )
    return {
        "snap_pressure_pa": r.snap_pressure_pa,
        "p_cl_pa": r.p_cl_pa,
        "snap_to_classical_ratio": None
        if r.snap_pressure_pa is None
        else r.snap_pressure_pa / r.p_cl_pa,
        "cap_lambda": r.lambda_geometric,
        "apex_deflection_at_snap_m": r.apex_deflection_at_snap_m,
        "has_limit_point": r.snap_pressure_pa is not None,
        "n_dof": r.n_dof,
        "newton_iterations": r.newton_iterations,
    }


def _refinement_3d(args: argparse.Namespace, shipped: float, high: float = 4.0) -> float:
    if args.refinement is None:
        return shipped
    value = args.refinement
    if not (math.isfinite(value) and 0.5 <= value <= high):
        raise InputError(f"--refinement must be in [0.5, {high:g}] for the 3D FEM, got {value!r}")
    return value


def _fem3d(args: argparse.Namespace, generator, extra) -> dict:
    """A 3D generator's values at --refinement (or its shipped one), `extra(result)`, the
    refinement, and with --curve its curves."""
    level = _refinement_3d(args, generator.SHIPPED_REFINEMENT)
    result = generator.compute(level)
    out = {**result.values, **extra(result), "mesh_refinement": level}
    if args.curve:
        out.update(result.curves)
    return out


def _jumper_3d(args: argparse.Namespace) -> dict:
    from softjump.jumper import shell_fem3d

    return _fem3d(
        args,
        shell_fem3d,
        lambda result: {
            "seed_snap_pressure_pa": shell_fem3d.SEED_SNAP_PRESSURE_PA,
            "seed_snap_volume_change_m3": shell_fem3d.SEED_V1_M3,
            "seed_post_snap_volume_change_m3": shell_fem3d.SEED_V2_M3,
            "n_dof": result.n_dof,
            "newton_iterations": result.newton_iterations,
            "wall_time_s": result.wall_time_s,
        },
    )


def _unit(args: argparse.Namespace) -> dict:
    from softjump.fourchamber import unit_fem3d

    return _fem3d(
        args,
        unit_fem3d,
        lambda result: {
            "seed_fem_bend_single_100kpa_rad": unit_fem3d.SEED_SINGLE_100KPA_RAD,
            "seed_fem_bend_dual_100kpa_rad": unit_fem3d.SEED_DUAL_100KPA_RAD,
            "n_dof_dual": result.n_dof["dual"],
            "n_dof_single": result.n_dof["single"],
        },
    )


def _sba(args: argparse.Namespace) -> dict:
    from softjump.bhsba import actuator_fem3d

    return _fem3d(args, actuator_fem3d, lambda result: {"n_dof": result.n_dof})


def _jumper(args: argparse.Namespace) -> dict:
    from softjump.jumper import shell_calibration

    if args.incision:
        return _jumper_3d(args)

    level = shell_calibration.SHIPPED_REFINEMENT if args.refinement is None else args.refinement
    if level != int(level) or level < 1 or level > 6:
        raise InputError(f"--refinement must be in [1, 6], got {args.refinement!r}")
    level = int(level)
    result = shell_calibration.compute(level)
    s = result.snap
    out = {k: v for k, v in result.values.items()}
    out.update(
        {
            "seed_snap_pressure_pa": shell_calibration.SEED["snap_pressure_pa"],
            "seed_snap_volume_change_m3": shell_calibration.SEED["snap_volume_change_m3"],
            "seed_post_snap_volume_change_m3": shell_calibration.SEED["post_snap_volume_change_m3"],
            "seed_theta_1_rad": shell_calibration.SEED["theta_1_rad"],
            "seed_theta_2_rad": shell_calibration.SEED["theta_2_rad"],
            "n_dof": s.n_dof,
            "n_steps": s.n_steps,
            "newton_iterations": s.newton_iterations,
            "wall_time_s": s.wall_time_s,
            "mesh_refinement": level,
        }
    )
    if args.curve:
        out["pv"] = result.curves["pv"]
    return out


def _calibrate(args: argparse.Namespace) -> dict:
    from softjump import robots as registry
    from softjump.calibration import run

    robots = tuple(args.robot)
    known = {robot for _, robot, _ in registry.CALIBRATIONS}
    bad = [r for r in robots if r not in known]
    if bad:
        raise InputError(f"unknown robot {bad[0]!r} for calibrate; known: {sorted(known)}")
    if args.check:
        report = run.check(registry.CALIBRATIONS, robots)
    else:
        report = run.calibrate(registry.CALIBRATIONS, robots)
    return _flatten(report)


def _flatten(report: dict) -> dict:
    return {
        k: (v if not isinstance(v, float) or math.isfinite(v) else None) for k, v in report.items()
    }
