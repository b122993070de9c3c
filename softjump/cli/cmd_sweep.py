"""`softjump sweep ROBOT EXPERIMENT --param NAME=START:STOP:N ...`: a grid of runs in parallel."""

from __future__ import annotations

import argparse
import os
import sys

from softjump import experiments, jsonio
from softjump.cli.output import add_json_flag

_EPILOG = """\
Parameters are named as the robot command's flags and given in that flag's unit (kPa, mm,
deg, Hz), not in SI: `--param pressure=40:160:16` runs `softjump jump --pressure 40` ...
`--pressure 160` (16 values, both ends included). `NAME=V1,V2,...` gives a list (the only form
for choices such as mode or variant). Several --param axes make their cartesian product; a
--list CSV (header: parameter names, values in the same units) gives rows instead, crossed
with any --param axes. Inputs left out take the command's default. The table has one row per
run, ordered by grid index: `index`, the inputs in SI (pressure_pa, distance_m, ...), every
scalar the command's --json prints (nested keys joined with `_`; a result named as an input
is `result_<name>`), and `error` (a run refused by the robot, e.g. a pressure below the snap).

experiments (robot experiment: parameters):
"""


def _epilog() -> str:
    from softjump.sweep import grid

    lines = [_EPILOG]
    for (robot, name), exp in experiments.EXPERIMENTS.items():
        lines.append(f"  {robot} {name} ({exp.command}): {grid.describe(exp)}")
    return "\n".join(lines)


def register(subparsers: argparse._SubParsersAction) -> None:
    sweep = subparsers.add_parser(
        "sweep",
        help="run a grid of one experiment's parameters in parallel into a parquet/csv table",
        description="Run a grid of one experiment's parameters in parallel; one row per run.",
        epilog=_epilog(),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sweep.add_argument("robot", metavar="ROBOT", help="jumper, bhsba or fourchamber")
    sweep.add_argument("experiment", metavar="EXPERIMENT", help="e.g. jump, design_pillar, crawl")
    sweep.add_argument(
        "--param", action="append", default=[], metavar="NAME=START:STOP:N",
        help="an axis of the grid, in the robot command's flag unit (kPa, mm, deg, Hz); "
        "or NAME=V1,V2,...; repeatable",
    )  # fmt: skip
    sweep.add_argument(
        "--list",
        dest="list_file",
        metavar="FILE.csv",
        help="grid rows from a CSV file (header: parameter names; same units as --param)",
    )
    sweep.add_argument(
        "--workers", type=int, default=None, metavar="N",
        help=f"local threads or processes, 1 to os.cpu_count() (here {os.cpu_count()}; "
        "default all)",
    )  # fmt: skip
    sweep.add_argument(
        "--backend", choices=("local", "processes", "ray", "warp"), default=None,
        help="local threads (default); processes: local spawned processes (for a Python "
        "control loop that holds the GIL); ray (as --ray); warp: MuJoCo Warp on a CUDA device "
        "(refused where there is none, and for robots with Python-side control)",
    )  # fmt: skip
    sweep.add_argument(
        "--ray", nargs="?", const="local", default=None, metavar="ADDRESS",
        help="run on Ray (pip install 'softjump[ray]'): at HOST:PORT, ray://HOST:PORT or auto; "
        "without ADDRESS a local Ray with --workers CPUs",
    )  # fmt: skip
    sweep.add_argument(
        "--out", metavar="FILE", help="table to write (.parquet or .csv; written atomically); "
        "default: CSV on stdout",
    )  # fmt: skip
    sweep.add_argument("--yes", action="store_true", help="allow grids above 10000 runs")
    sweep.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    add_json_flag(sweep)
    sweep.set_defaults(func=_sweep)


def _sweep(args: argparse.Namespace) -> dict | None:
    from softjump import sweep
    from softjump.sweep import table
    from softjump.validation import InputError

    backend = args.backend or ("ray" if args.ray is not None else "local")
    if args.ray is not None and backend != "ray":
        raise InputError(f"--ray and --backend {backend} exclude each other")
    address = None if args.ray in (None, "local") else args.ray
    workers = args.workers if args.workers is not None else (os.cpu_count() or 1)
    try:
        result = sweep.run(
            args.robot, args.experiment, args.param, args.list_file,
            workers=workers, backend=backend, ray_address=address, out=args.out,
            allow_large=args.yes, progress=not args.no_progress,
        )  # fmt: skip
    except sweep.Interrupted as stop:
        partial = sweep.partial_path(args.robot, args.experiment, args.out)
        print(
            f"softjump sweep: interrupted: {len(stop.rows)} finished runs kept in {partial}"
            + (f"; {args.out} not written" if args.out else ""),
            file=sys.stderr,
        )
        raise SystemExit(130) from None
    summary = {
        "robot": args.robot,
        "experiment": args.experiment,
        "backend": backend,
        "workers": workers if backend in ("local", "processes") else None,
        "runs": len(result.rows),
        "failed_runs": result.failed,
        "columns": len(table.columns(result.rows)),
        "wall_time_s": result.wall_s,
        "run_rate_hz": len(result.rows) / result.wall_s if result.wall_s > 0 else None,
        "out": None if result.out is None else str(result.out),
    }
    if result.out is not None:
        return summary
    if args.json:
        return {**summary, "rows": result.rows}
    sys.stdout.write(table.csv_text(result.rows))
    print(jsonio.dumps(summary), file=sys.stderr)
    return None
