"""Rewrite calibration files in format 2 (content hashes) without recomputing them.

One-off conversion of the committed `models/<robot>/calibration/*.json` (issue #11): reads each
file (format 1 or 2), checks it is intact (its `inputs_sha256`; a format-2 file loads), and
writes it again through `softjump.calibration.write` with the same inputs, solver version,
values and curves, so `inputs_sha256` and every number stay bit-identical. The notes become the
generator module's `NOTES` when it defines one (a trailing `Ends: ...` line, a FEM run's own
report of where it stopped, is kept). Prints each file with the number of values and curve
points it compared.

    python scripts/calibration_v2.py [FILE.json ...]   # default: every committed file
"""

from __future__ import annotations

import argparse
import importlib
import json
import sys
from pathlib import Path

from softjump import calibration, paths
from softjump.calibration import files

_ENDS = "\nEnds: "


def new_notes(raw: dict) -> str:
    """The generator's NOTES (plus the old notes' `Ends:` line), else the old notes."""
    try:
        notes = getattr(importlib.import_module(raw["generator"]), "NOTES", None)
    except ImportError:
        notes = None
    if notes is None:
        return raw.get("notes", "")
    _, ends, report = raw.get("notes", "").partition(_ENDS)
    return notes + (ends + report if ends else "")


def read_intact(path: Path) -> dict:
    """The file's JSON, refused (CalibrationError) unless its hashes match its content."""
    raw = json.loads(path.read_text())
    if raw.get("format_version") == 1:
        if files.inputs_hash(raw.get("inputs", {}), raw["solver_version"]) != raw["inputs_sha256"]:
            raise files.CalibrationError(f"{path}: inputs_sha256 does not match its inputs")
    else:
        calibration.load(raw["robot"], raw["name"], path=path)
    return raw


def _text(value) -> str:
    """Canonical JSON: equal texts mean bit-identical numbers (repr round-trips a float)."""
    return json.dumps(value, sort_keys=True)


def convert(path: Path) -> tuple[int, int]:
    """Rewrite `path` in format 2; (values, curve points) checked equal after the rewrite."""
    raw = read_intact(path)
    written = calibration.write(
        raw["robot"],
        raw["name"],
        source=raw["source"],
        generator=raw["generator"],
        solver_version=raw["solver_version"],
        inputs=raw.get("inputs", {}),
        values=raw["values"],
        curves=raw.get("curves", {}),
        notes=new_notes(raw),
        path=path,
    )
    after = json.loads(path.read_text())
    for key in ("inputs", "inputs_sha256", "solver_version", "values", "curves"):
        if _text(after.get(key, {})) != _text(raw.get(key, {})):
            raise SystemExit(f"{path}: {key} changed in the conversion")
    assert written.inputs_sha256 == raw["inputs_sha256"]
    points = sum(len(col) for cols in after["curves"].values() for col in cols.values())
    return len(after["values"]), points


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="*", type=Path, help="default: every committed file")
    args = parser.parse_args(argv)
    targets = args.files or sorted(paths.models_dir().glob("*/calibration/*.json"))
    for path in targets:
        n_values, n_points = convert(path)
        print(f"{path}: format 2, {n_values} values and {n_points} curve points unchanged")
    return 0


if __name__ == "__main__":
    sys.exit(main())
