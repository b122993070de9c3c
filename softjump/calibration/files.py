"""Read and write calibration files `models/<robot>/calibration/<name>.json`.

Format (`format_version` 1):
  format: "softjump-calibration"
  format_version: 1
  robot, name: which file this is
  source: "seed" (read off a seed paper), "analytic" (a closed-form model) or "fem" (softjump.fem)
  generator: the module that wrote it; solver_version: that module's version string
  inputs: the parameters it came from; inputs_sha256: hash of (inputs, solver_version)
  values: {key_with_si_unit: number}; curves: {name: {column: [numbers]}} (optional)
  notes: free text (seed sections, assumptions)
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from pathlib import Path
from typing import Any

from softjump import jsonio, paths

FORMAT = "softjump-calibration"
FORMAT_VERSION = 1
SOURCES = ("seed", "analytic", "fem")


class CalibrationError(ValueError):
    """A calibration file is missing, corrupt, stale or lacks a required value."""


@dataclasses.dataclass(frozen=True)
class Calibration:
    robot: str
    name: str
    source: str
    generator: str
    solver_version: str
    inputs: dict[str, Any]
    inputs_sha256: str
    values: dict[str, float]
    curves: dict[str, dict[str, list[float]]]
    notes: str
    path: Path | None = None

    def value(self, key: str) -> float:
        """One value by its SI-suffixed key; CalibrationError naming the file if absent."""
        try:
            return self.values[key]
        except KeyError:
            raise CalibrationError(
                f"{self.path or self.name}: no value {key!r}; has {sorted(self.values)}"
            ) from None


def inputs_hash(inputs: dict[str, Any], solver_version: str) -> str:
    """sha256 of the canonical JSON of the inputs and the solver version."""
    blob = jsonio.dumps({"inputs": inputs, "solver_version": solver_version})
    return hashlib.sha256(blob.encode()).hexdigest()


def load(
    robot: str, name: str, required: tuple[str, ...] = (), path: str | Path | None = None
) -> Calibration:
    """Load and validate a calibration file; `required` lists values that must be present."""
    file = Path(path) if path is not None else paths.calibration_file(robot, name)
    try:
        raw = json.loads(file.read_text())
    except FileNotFoundError:
        raise CalibrationError(f"calibration file {file} does not exist") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        raise CalibrationError(f"calibration file {file} is not valid JSON: {err}") from None
    return _from_dict(raw, file, required)


def _is_finite_number(x: Any) -> bool:
    return not isinstance(x, bool) and isinstance(x, (int, float)) and math.isfinite(x)


def _from_dict(raw: Any, file: Path, required: tuple[str, ...]) -> Calibration:
    if not isinstance(raw, dict) or raw.get("format") != FORMAT:
        raise CalibrationError(f"{file}: not a softjump calibration file (format != {FORMAT!r})")
    if raw.get("format_version") != FORMAT_VERSION:
        raise CalibrationError(
            f"{file}: format_version {raw.get('format_version')!r}, this softjump reads "
            f"{FORMAT_VERSION}"
        )
    for key in ("robot", "name", "source", "generator", "solver_version", "inputs_sha256"):
        if not isinstance(raw.get(key), str):
            raise CalibrationError(f"{file}: field {key!r} missing or not a string")
    if raw["source"] not in SOURCES:
        raise CalibrationError(f"{file}: source {raw['source']!r} not in {SOURCES}")
    values = raw.get("values")
    if not isinstance(values, dict) or not values:
        raise CalibrationError(f"{file}: 'values' missing or empty")
    for key, number in values.items():
        if not _is_finite_number(number):
            raise CalibrationError(f"{file}: value {key!r} = {number!r} is not a finite number")
    missing = [key for key in required if key not in values]
    if missing:
        raise CalibrationError(f"{file}: required values missing: {missing}")
    inputs = raw.get("inputs", {})
    if inputs_hash(inputs, raw["solver_version"]) != raw["inputs_sha256"]:
        raise CalibrationError(f"{file}: inputs_sha256 does not match its inputs (edited by hand?)")
    curves = raw.get("curves", {})
    if not isinstance(curves, dict):
        raise CalibrationError(f"{file}: 'curves' is {type(curves).__name__}, not an object")
    for curve_name, columns in curves.items():
        if not isinstance(columns, dict) or not columns:
            raise CalibrationError(f"{file}: curve {curve_name!r} is not an object of columns")
        for column, numbers in columns.items():
            if (
                not isinstance(numbers, list)
                or not numbers
                or not all(_is_finite_number(x) for x in numbers)
            ):
                raise CalibrationError(
                    f"{file}: curve {curve_name!r} column {column!r} is not a non-empty list of "
                    "finite numbers"
                )
        if len({len(v) for v in columns.values()}) != 1:
            raise CalibrationError(f"{file}: curve {curve_name!r} has ragged columns")
    return Calibration(
        robot=raw["robot"],
        name=raw["name"],
        source=raw["source"],
        generator=raw["generator"],
        solver_version=raw["solver_version"],
        inputs=inputs,
        inputs_sha256=raw["inputs_sha256"],
        values={k: float(v) for k, v in values.items()},
        curves={
            k: {c: [float(x) for x in v] for c, v in cols.items()} for k, cols in curves.items()
        },
        notes=str(raw.get("notes", "")),
        path=file,
    )


def write(
    robot: str,
    name: str,
    *,
    source: str,
    generator: str,
    solver_version: str,
    inputs: dict[str, Any],
    values: dict[str, float],
    curves: dict[str, dict[str, list[float]]] | None = None,
    notes: str = "",
    path: str | Path | None = None,
) -> Calibration:
    """Validate, then atomically write a calibration file; the old file survives any failure."""
    file = Path(path) if path is not None else paths.calibration_file(robot, name)
    inputs = jsonio.to_jsonable(inputs)
    raw = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "robot": robot,
        "name": name,
        "source": source,
        "generator": generator,
        "solver_version": solver_version,
        "inputs": inputs,
        "inputs_sha256": inputs_hash(inputs, solver_version),
        "values": jsonio.to_jsonable(values),
        "curves": jsonio.to_jsonable(curves or {}),
        "notes": notes,
    }
    calibration = _from_dict(json.loads(jsonio.dumps(raw)), file, ())  # validate before writing
    jsonio.write_json_atomic(file, raw, make_parents=True)
    return dataclasses.replace(calibration, path=file)
