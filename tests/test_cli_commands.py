"""The CLI's command table: each top-level command loads only its own module, and the table
names exactly what the `cmd_*` modules register."""

from __future__ import annotations

import argparse
import importlib
import subprocess
import sys

from softjump import cli


def _registered(module: str) -> set[str]:
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers()
    importlib.import_module(f"softjump.cli.{module}").register(sub)
    return set(sub.choices)


def test_command_table_matches_what_the_modules_register():
    expected = {cmd: mod for mod in cli.command_modules() for cmd in _registered(mod)}
    assert cli.COMMAND_MODULES == expected


def test_a_jumper_command_does_not_import_the_other_robots():
    code = (
        "import sys; from softjump import cli; cli.build_parser(['design', 'pillar']); "
        "print(sorted(m for m in sys.modules if m.startswith(('softjump.bhsba', "
        "'softjump.fourchamber', 'softjump.experiments'))))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_help_still_lists_every_command(capsys):
    try:
        cli.main(["--help"])
    except SystemExit as exit_:
        assert exit_.code == 0
    usage = capsys.readouterr().out
    for command in cli.COMMAND_MODULES:
        assert command in usage
