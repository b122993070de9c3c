"""`softjump fit ROBOT` (fit the unknowns to the calibration records) and `softjump validate`."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from softjump import units
from softjump.cli.output import add_json_flag
from softjump.validation import InputError


def register(subparsers: argparse._SubParsersAction) -> None:
    fit = subparsers.add_parser(
        "fit", help="fit a robot's unknowns to its calibration records (docs/records.md)"
    )
    fit.add_argument("robot", metavar="ROBOT", help="robot with a fit problem (e.g. jumper)")
    _add_data_flag(fit)
    fit.add_argument(
        "--params", nargs="+", metavar="NAME", help="fit only these unknowns (others at default)"
    )
    fit.add_argument("--out", metavar="FILE", help="fitted file (default: the robot's shipped one)")
    fit.add_argument(
        "--check", action="store_true", help="refit and compare with the file; exit 2 if stale"
    )
    fit.add_argument("--global-points", type=int, metavar="N", help="starts of the global stage")
    fit.add_argument("--quiet", action="store_true", help="no progress bar on stderr")
    add_json_flag(fit)
    fit.set_defaults(func=_fit)

    validate = subparsers.add_parser(
        "validate", help="every record (calibration and check) against the fitted model"
    )
    validate.add_argument("robots", nargs="*", metavar="ROBOT", help="robots (default: all)")
    _add_data_flag(validate)
    validate.add_argument(
        "--out", metavar="FILE", help="also write the page (e.g. docs/validation.md) and plots"
    )
    validate.add_argument(
        "--fit", metavar="FILE", help="fitted file to validate (one ROBOT; default: shipped)"
    )
    validate.add_argument("--no-plots", action="store_true", help="with --out: skip the plots")
    add_json_flag(validate)
    validate.set_defaults(func=_validate)


def _add_data_flag(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--data",
        action="append",
        default=[],
        metavar="FILE",
        help="records file replacing the robot's own (repeatable)",
    )


def _known_robots() -> list[str]:
    from softjump.robots import FIT_PROBLEMS, ROBOTS

    return [*ROBOTS, *sorted(set(FIT_PROBLEMS) - set(ROBOTS))]  # the page's order


def _check_robot(robot: str) -> str:
    if robot not in _known_robots():
        raise InputError(f"unknown robot {robot!r}; known: {_known_robots()}")
    return robot


def _records(robot: str, data: list[str]):
    from softjump.records import load_records, robot_records, select_robot

    if data:
        return select_robot(load_records(data), robot)
    try:
        return robot_records(robot)
    except ValueError as err:  # no models/<robot>/ folder: only --data can give its records
        if isinstance(err, InputError):
            raise
        raise InputError(f"{err}; pass its records with --data FILE") from None


def _fit(args: argparse.Namespace) -> dict | None:
    from softjump.fit import engine, fitfile
    from softjump.fit.problem import select_unknowns
    from softjump.robots import fit_problem

    problem = fit_problem(_check_robot(args.robot))
    select_unknowns(problem, args.params)  # unknown names fail before any simulation
    if args.global_points is not None and args.global_points < 1:
        raise InputError(f"--global-points must be >= 1, got {args.global_points!r}")
    records = _records(args.robot, args.data)
    if args.check:
        return fitfile.check_fit(problem, records, path=args.out, progress=not args.quiet)
    try:
        result = engine.fit(
            problem,
            records,
            names=args.params,
            progress=not args.quiet,
            global_points=args.global_points,
        )
    except KeyboardInterrupt:
        target = args.out or fitfile.default_path(problem)
        print(f"softjump fit: interrupted; {target} not written", file=sys.stderr)
        raise
    calibration = fitfile.write_fit(result, problem, records, path=args.out)
    out = {"path": str(calibration.path), **result.to_dict()}
    if args.json:
        return out
    _print_fit(out)
    return None


def _print_fit(out: dict[str, Any]) -> None:
    print(f"fitted {out['robot']}: {out['path']}")
    print(
        f"  {out['n_simulations']} simulations, {out['wall_time_s']:.1f} s, cost {out['cost']:.4g}"
    )
    for name, value in out["values"].items():
        label, shown, unit = units.display(name, value)
        sigma = out["uncertainties"].get(f"{name}_sigma")
        held = "" if name in out["fitted"] else "  (held at default)"
        spread = "" if sigma is None else f" +- {units.display(name, sigma)[1]:.3g}"
        print(f"  {label:<32} {shown:.5g}{spread} {unit}{held}")
        if name in out["informed_by"]:
            print(f"    set by: {', '.join(out['informed_by'][name]) or 'no record'}")
    _print_rows(out["residuals"])
    for warning in out["warnings"]:
        print(f"warning: {warning}")


def _print_rows(rows: list[dict[str, Any]]) -> None:
    print(f"  {'record':<40} {'role':<11} {'seed':>12} {'model':>12} {'error':>8}  pass")
    for r in rows:
        err = "-" if r["relative_error"] is None else f"{100 * r['relative_error']:+.1f}%"
        verdict = {True: "yes", False: "NO", None: "-"}[r["pass"]]
        print(
            f"  {r['id']:<40} {r['role']:<11} {units.table_cell(r['unit'], r['seed_value']):>12} "
            f"{units.table_cell(r['unit'], r['model_value']):>12} {err:>8}  {verdict}"
        )


def _fit_state(report: dict[str, Any]) -> dict[str, Any]:
    """Which fitted file the model ran with, and whether its records changed since."""
    fitted = report["fitted"] or {}
    return {"fit_file": fitted.get("label"), "fit_stale": fitted.get("stale")}


def _validate(args: argparse.Namespace) -> dict | None:
    from softjump import validate, validate_page
    from softjump.records import load_records

    robots = [_check_robot(r) for r in args.robots]
    records: dict[str, list] = {}
    if args.data:
        for record in load_records(args.data):
            records.setdefault(record.robot, []).append(record)
        robots = robots or sorted(records)
        for robot in robots:
            records.setdefault(robot, [])
        for robot in sorted(set(records) - set(robots)):
            raise InputError(f"--data holds records for {robot!r}, not among {robots}")
    robots = robots or _known_robots()
    if args.fit and len(robots) != 1:
        raise InputError(f"--fit needs exactly one ROBOT, got {robots}")
    if args.out:  # before the (long) reports: a folder that is not there, plots without matplotlib
        validate_page.check_page_destination(args.out, plots=not args.no_plots)
    reports = {r: validate.report(r, records.get(r), args.fit) for r in robots}
    if args.out:
        text = validate_page.render_page(robots, reports=reports)
        try:
            page = validate_page.write_page_text(args.out, text, reports, plots=not args.no_plots)
        except ImportError as err:
            raise InputError(
                f"plots need matplotlib (pip install softjump[plots]), or pass --no-plots: {err}"
            ) from None
    out = {
        "records": [row for r in robots for row in reports[r]["rows"]],
        "summary": {r: {**reports[r]["summary"], **_fit_state(reports[r])} for r in robots},
    }
    if args.out:
        out["page"] = str(page)
    if args.json:
        return out
    for robot in robots:
        s = reports[robot]["summary"]
        print(
            f"{robot}: calibration {s['calibration_passed_count']}/"
            f"{s['calibration_total_count']} passed, check {s['check_passed_count']}/"
            f"{s['check_total_count']} passed, {s['not_computed_count']} not computed"
        )
        if reports[robot]["rows"]:
            _print_rows(reports[robot]["rows"])
    if args.out:
        print(f"page: {page}")
    return None
