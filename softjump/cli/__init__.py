"""The `softjump` command line: subcommands live in `softjump/cli/cmd_*.py`, one per robot or job.

Each `cmd_*` module defines `register(subparsers)`; its handlers return a dict of SI results
(printed as JSON with --json, else as a table in display units) or None.
"""

from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import signal
import sys

from softjump import __version__, interrupts
from softjump.calibration import CalibrationError
from softjump.cli import output
from softjump.validation import InputError

# Top-level command -> the cmd_* module that registers it, so that `softjump design ...` imports
# only what it runs (the robot packages pull in scipy and trimesh: ~1.5 CPU s for all of them).
# tests/test_cli_commands.py checks it against what the modules register.
COMMAND_MODULES = {
    "bhsba": "cmd_bhsba",
    "calibrate": "cmd_fem",
    "demo": "cmd_jumper",
    "design": "cmd_jumper",
    "fem": "cmd_fem",
    "fit": "cmd_fit",
    "fourchamber": "cmd_fourchamber",
    "jump": "cmd_jumper",
    "jumper": "cmd_jumper",
    "record": "cmd_media",
    "replay": "cmd_media",
    "sweep": "cmd_sweep",
    "validate": "cmd_fit",
    "video": "cmd_media",
}


def command_modules() -> list[str]:
    """Every `cmd_*` module of this package, by name."""
    package = importlib.import_module("softjump.cli")
    names = (info.name for info in pkgutil.iter_modules(package.__path__))
    return sorted(name for name in names if name.startswith("cmd_"))


def build_parser(argv: list[str] | None = None) -> argparse.ArgumentParser:
    """The parser; with `argv` naming a known command, only that command's module is loaded
    (help, a bad command or no argv load them all, so the usage lists every command)."""
    parser = argparse.ArgumentParser(
        prog="softjump", description="Pneumatic soft robots in MuJoCo."
    )
    parser.add_argument("--version", action="version", version=f"softjump {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    first = argv[0] if argv else None
    modules = [COMMAND_MODULES[first]] if first in COMMAND_MODULES else command_modules()
    for name in modules:
        importlib.import_module(f"softjump.cli.{name}").register(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run one command; exit status 0, 2 (bad input, a file or stdout that cannot be written),
    130 (SIGINT) or 143 (SIGTERM); every failure is one line on stderr, no traceback."""
    command = ["softjump"]  # the command's name for messages, once parsed
    with interrupts.raising((signal.SIGINT, signal.SIGTERM)):
        try:
            return _run(argv, command)
        except BaseException as err:
            signum = interrupts.received()
            if signum is None and isinstance(err, KeyboardInterrupt):
                signum = signal.SIGINT
            if signum is not None:  # whatever the cleanup raised on the way out
                name = interrupts.NAMES[signum]
                print(f"{' '.join(command)}: stopped by {name}", file=sys.stderr)
                return interrupts.exit_code(signum)
            if isinstance(err, (InputError, CalibrationError, OSError)):
                # OSError: an output path that cannot be written
                print(f"{' '.join(command)}: error: {_one_line(err)}", file=sys.stderr)
                return 2
            raise


def _run(argv: list[str] | None, command: list[str]) -> int:
    _check_mujoco_gl()
    argv = sys.argv[1:] if argv is None else list(argv)
    args = build_parser(argv).parse_args(argv)
    command.append(args.command)
    result = args.func(args)
    if result is not None:
        try:
            output.emit(result, as_json=getattr(args, "json", False))
            sys.stdout.flush()
        except BrokenPipeError:  # `softjump ... | head`: the reader left, nothing to report
            _stdout_to_devnull()
        except OSError as err:  # a full disk or /dev/full behind `>`
            _stdout_to_devnull()
            raise InputError(f"cannot write the result to stdout: {err}") from None
    return 0


def _stdout_to_devnull() -> None:
    """Point stdout at /dev/null, so the interpreter's own flush at exit fails no more."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):  # not a real file (a test's capture)
        sys.stdout = open(os.devnull, "w")  # noqa: SIM115 (interpreter closes it at exit)


def _one_line(err: BaseException) -> str:
    return " ".join(str(err).split("\n")).strip() or type(err).__name__


def _check_mujoco_gl() -> None:
    """InputError naming MUJOCO_GL if MuJoCo or dm_control refuses its value: both read it on
    import and raise RuntimeError, before any command could say what is wrong."""
    value = os.environ.get("MUJOCO_GL")
    if value is None:
        return
    try:
        import mujoco  # noqa: F401

        try:
            import dm_control._render  # noqa: F401
        except ImportError:  # a known backend whose library is missing: told where it renders
            pass
    except RuntimeError as err:
        raise InputError(
            f"environment variable MUJOCO_GL={value!r} is not a usable rendering backend "
            f"({_one_line(err)}); use egl (headless), osmesa or glfw, or unset it"
        ) from None
