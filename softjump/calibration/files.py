"""Read and write calibration files `models/<robot>/calibration/<name>.json`.

Format (`format_version` 2):
  format: "softjump-calibration"
  format_version: 2
  robot, name: which file this is
  source: "seed" (read off a seed paper), "analytic" (a closed-form model) or "fem" (softjump.fem)
  generator: the module that wrote it; solver_version: that module's version string
  inputs: the parameters it came from; inputs_sha256: hash of (inputs, solver_version), what
    `softjump calibrate --check` compares with the generator's current inputs
  values: {key_with_si_unit: number}; curves: {name: {column: [numbers]}} (optional)
  notes: a short pointer to the model README section that derives the file
  content_sha256: hash of the canonical JSON of (inputs, solver_version, values, curves, notes)
  key_sha256: {"inputs" | "notes" | "solver_version" | "values/<key>" | "curves/<name>": hash},
    the same content one key at a time, so that a hand edit is reported by the key it changed

A file whose content no longer matches its hashes is refused (CalibrationError naming the file
and the first changed key in sorted order). Version-1 files (no content hashes) are refused with
a message to regenerate them; `scripts/calibration_v2.py` converts one without recomputing it.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from types import ModuleType
from typing import Any

from softjump import jsonio, paths

FORMAT = "softjump-calibration"
FORMAT_VERSION = 2
SOURCES = ("seed", "analytic", "fem", "fit")
HASHED = ("inputs", "solver_version", "values", "curves", "notes")  # what content_sha256 covers

# name -> (columns it must have, least number of points), e.g. {"pv": (("pressure_pa",), 2)}
CurveSpec = Mapping[str, tuple[Sequence[str], int]]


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
    content_sha256: str = ""

    def value(self, key: str) -> float:
        """One value by its SI-suffixed key; CalibrationError naming the file if absent."""
        try:
            return self.values[key]
        except KeyError:
            raise CalibrationError(
                f"{self.path or self.name}: no value {key!r}; has {sorted(self.values)}"
            ) from None


def _sha256(value: Any) -> str:
    blob = json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(blob.encode()).hexdigest()


def inputs_hash(inputs: dict[str, Any], solver_version: str) -> str:
    """sha256 of the canonical JSON of the inputs and the solver version."""
    blob = jsonio.dumps({"inputs": inputs, "solver_version": solver_version})
    return hashlib.sha256(blob.encode()).hexdigest()


def content_hash(raw: Mapping[str, Any]) -> str:
    """sha256 of the canonical JSON (sorted keys) of a file's inputs, solver version, values,
    curves and notes (`HASHED`)."""
    return _sha256({key: raw.get(key) for key in HASHED})


def key_hashes(raw: Mapping[str, Any]) -> dict[str, str]:
    """The per-key table `key_sha256`: one hash for the inputs, the solver version and the
    notes, and one for each value (`values/<key>`) and each curve (`curves/<name>`)."""
    table = {key: _sha256(raw.get(key)) for key in ("inputs", "notes", "solver_version")}
    table.update({f"values/{k}": _sha256(v) for k, v in raw["values"].items()})
    table.update({f"curves/{k}": _sha256(v) for k, v in raw.get("curves", {}).items()})
    return dict(sorted(table.items()))


def load(
    robot: str,
    name: str,
    required: tuple[str, ...] = (),
    path: str | Path | None = None,
    required_curves: CurveSpec | None = None,
) -> Calibration:
    """Load and validate a calibration file.

    Args:
        robot, name: the file `models/<robot>/calibration/<name>.json`.
        required: values that must be present.
        path: read this file instead (a copy, a test's file).
        required_curves: curves that must be present, name -> (columns, least points).
    """
    file = Path(path) if path is not None else paths.calibration_file(robot, name)
    try:
        raw = json.loads(file.read_text())
    except FileNotFoundError:
        raise CalibrationError(f"calibration file {file} does not exist") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        raise CalibrationError(f"calibration file {file} is not valid JSON: {err}") from None
    cal = _from_dict(raw, file, required)
    # Another robot's file (or, at the shipped path, another file's content): a copy given by
    # `path` may be renamed, but not moved to another robot.
    if cal.robot != robot or (path is None and cal.name != name):
        raise CalibrationError(
            f"{file}: is {cal.robot!r}'s calibration {cal.name!r}, not {robot!r}'s {name!r}"
        )
    require_curves(cal, required_curves or {})
    return cal


def require_curves(cal: Calibration, required_curves: CurveSpec) -> None:
    """CalibrationError naming the file, curve and column unless `cal` has every curve of
    `required_curves` with its columns, each at least that many points long."""
    where = cal.path or cal.name
    for curve_name, (columns, min_points) in required_curves.items():
        curve = cal.curves.get(curve_name)
        if curve is None:
            raise CalibrationError(
                f"{where}: required curve {curve_name!r} missing; has {sorted(cal.curves)}"
            )
        for column in columns:
            if column not in curve:
                raise CalibrationError(
                    f"{where}: curve {curve_name!r} has no column {column!r}; has {sorted(curve)}"
                )
            if len(curve[column]) < min_points:
                raise CalibrationError(
                    f"{where}: curve {curve_name!r} column {column!r} has "
                    f"{len(curve[column])} points, needs at least {min_points}"
                )


def _is_finite_number(x: Any) -> bool:
    return not isinstance(x, bool) and isinstance(x, (int, float)) and math.isfinite(x)


def _check_content(raw: dict, file: Path) -> None:
    """CalibrationError naming the first key (sorted) whose content differs from its hash."""
    stored = raw.get("key_sha256")
    if not isinstance(stored, dict) or not isinstance(raw.get("content_sha256"), str):
        raise CalibrationError(f"{file}: 'key_sha256' or 'content_sha256' missing")
    actual = key_hashes(raw)
    for key in sorted(set(stored) | set(actual)):
        if key not in actual:
            problem = "is missing (deleted by hand?)"
        elif key not in stored:
            problem = "is not in key_sha256 (added by hand?)"
        elif stored[key] != actual[key]:
            problem = "does not match its key_sha256 (edited by hand?)"
        else:
            continue
        raise CalibrationError(
            f"{file}: {key} {problem}; regenerate the file instead of editing it"
        )
    if content_hash(raw) != raw["content_sha256"]:
        raise CalibrationError(f"{file}: content_sha256 does not match the file's content")


def _check_curves(curves: Any, file: Path) -> None:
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
        first, *rest = columns
        for column in rest:
            if len(columns[column]) != len(columns[first]):
                raise CalibrationError(
                    f"{file}: curve {curve_name!r} has ragged columns: {column!r} has "
                    f"{len(columns[column])} points, {first!r} has {len(columns[first])}"
                )


def _from_dict(raw: Any, file: Path, required: tuple[str, ...]) -> Calibration:
    if not isinstance(raw, dict) or raw.get("format") != FORMAT:
        raise CalibrationError(f"{file}: not a softjump calibration file (format != {FORMAT!r})")
    if raw.get("format_version") != FORMAT_VERSION:
        raise CalibrationError(
            f"{file}: format_version {raw.get('format_version')!r}, this softjump reads "
            f"{FORMAT_VERSION} (files with content hashes); regenerate it: "
            "`python scripts/calibration_v2.py FILE` converts a version-1 file unchanged, "
            "`softjump calibrate` recomputes the FEM files"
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
    inputs = raw.get("inputs", {})
    if inputs_hash(inputs, raw["solver_version"]) != raw["inputs_sha256"]:
        raise CalibrationError(f"{file}: inputs_sha256 does not match its inputs (edited by hand?)")
    curves = raw.get("curves", {})
    _check_curves(curves, file)
    _check_content(raw, file)
    missing = [key for key in required if key not in values]
    if missing:
        raise CalibrationError(f"{file}: required values missing: {missing}")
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
        content_sha256=raw["content_sha256"],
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
    raw = json.loads(jsonio.dumps(raw))  # the numbers as the file will hold them
    raw["content_sha256"] = content_hash(raw)
    raw["key_sha256"] = key_hashes(raw)
    calibration = _from_dict(raw, file, ())  # validate before writing
    jsonio.write_json_atomic(file, raw, make_parents=True)
    return dataclasses.replace(calibration, path=file)


def values_if_shipped(robot: str, name: str, keys: tuple[str, ...]) -> dict[str, float]:
    """`keys` of `models/<robot>/calibration/<name>.json` by key; {} if the package ships no such
    file (a robot's optional fit); CalibrationError if it is there but corrupt or incomplete."""
    if not paths.calibration_file(robot, name).exists():
        return {}
    cal = load(robot, name, required=keys)
    return {key: cal.value(key) for key in keys}


def write_generated(
    generator: ModuleType, robot: str, result: Any, refinement: float, path=None, notes=None
) -> Calibration:
    """Write a FEM calibration generator's `result` (with `.values`, `.curves`) atomically: the
    module's NAME, GENERATOR, SOLVER_VERSION, `inputs(refinement)` and NOTES (or `notes`)."""
    return write(
        robot,
        generator.NAME,
        source="fem",
        generator=generator.GENERATOR,
        solver_version=generator.SOLVER_VERSION,
        inputs=generator.inputs(refinement),
        values=result.values,
        curves=result.curves,
        notes=generator.NOTES if notes is None else notes,
        path=path,
    )
