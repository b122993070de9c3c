"""The `softjump` command line: subcommands live in `softjump/cli/cmd_*.py`, one per robot or job.

Each `cmd_*` module defines `register(subparsers)`; its handlers return a dict of SI results
(printed as JSON with --json, else as a table in display units) or None.
"""

from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import sys

from softjump import __version__
from softjump.calibration import CalibrationError
from softjump.cli import output
from softjump.validation import InputError


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="softjump", description="Pneumatic soft robots in MuJoCo."
    )
    parser.add_argument("--version", action="version", version=f"softjump {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    package = importlib.import_module("softjump.cli")
    for info in sorted(pkgutil.iter_modules(package.__path__), key=lambda m: m.name):
        if info.name.startswith("cmd_"):
            importlib.import_module(f"softjump.cli.{info.name}").register(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        result = args.func(args)
    except (InputError, CalibrationError) as err:
        print(f"softjump {args.command}: error: {err}", file=sys.stderr)
        return 2
    except OSError as err:  # an output path that cannot be written
        print(f"softjump {args.command}: error: {err}", file=sys.stderr)
        return 2
    if result is not None:
        try:
            output.emit(result, as_json=getattr(args, "json", False))
        except BrokenPipeError:  # `softjump ... | head`: the reader left, nothing to report
            sys.stdout = open(os.devnull, "w")  # noqa: SIM115 (interpreter closes it at exit)
    return 0
