"""Measurement records a robot is fitted to or checked against (`docs/records.md`).

A records file is `{"format": "softjump-records", "format_version": 1, "robot": ..., "records":
[...]}`; each record is one measured number in SI with its tolerance, conditions and source.
The robot's own files are `models/<robot>/data/*.json`; a user's file in the same format is
accepted everywhere one of those is. Every problem is a `RecordError` naming file, record, field.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from softjump import paths, units
from softjump.validation import InputError

FORMAT = "softjump-records"
FORMAT_VERSION = 1
ROLES = ("calibration", "check")
TOLERANCE_BY = ("seed", "ours")
# Suffixes a quantity or numeric condition may end with: the SI units softjump.units displays,
# and dimensionless ones. Longest match wins (`_m_per_s` before `_s`).
SI_SUFFIXES = tuple(units._DISPLAY)
DIMENSIONLESS_SUFFIXES = ("_ratio", "_fraction", "_count", "_bool")
SUFFIXES = SI_SUFFIXES + DIMENSIONLESS_SUFFIXES

_REQUIRED = ("id", "quantity", "value", "tolerance", "conditions", "source", "role")
_OPTIONAL = ("uncertainty", "note")


class RecordError(InputError):
    """A records file or record is malformed; the message names the file, record id and field.

    `RecordError(file, record_id, field, problem)`, `RecordError.at(record, field, problem)`,
    or `RecordError(message)` for a message already naming them.
    """

    def __init__(
        self,
        file: Any,
        record_id: str | None = None,
        field: str | None = None,
        problem: str | None = None,
    ):
        if problem is None and record_id is None and field is None:  # a finished message
            self.file, self.record_id, self.field = None, None, None
            super().__init__(str(file))
            return
        self.file, self.record_id, self.field = str(file), record_id, field
        where = [self.file]
        if record_id is not None:
            where.append(f"record {record_id!r}")
        if field is not None:
            where.append(f"field {field!r}")
        super().__init__(f"{': '.join(where)}: {problem or 'invalid'}")

    @classmethod
    def at(cls, record: Record, field: str, problem: str) -> RecordError:
        """The error for `field` of `record` (its file, or `<memory>`)."""
        return cls(record.path or "<memory>", record.id, field, problem)


def unit_suffix(key: str) -> str | None:
    """The known unit suffix `key` ends with (`"_pa"`, `"_ratio"`), or None."""
    for suffix in sorted(SUFFIXES, key=len, reverse=True):
        if key.endswith(suffix) and len(key) > len(suffix):
            return suffix
    return None


@dataclasses.dataclass(frozen=True)
class Record:
    """One measured quantity in SI: `value` at `conditions`, within `tolerance`."""

    id: str
    quantity: str
    value: float
    tolerance: dict[str, Any]  # {"relative": r} or {"absolute": a}, "by", optional "why"
    conditions: dict[str, Any]
    source: dict[str, str]
    role: str  # "calibration" or "check"
    uncertainty: dict[str, Any] | None = None
    note: str = ""
    robot: str = ""
    path: str | None = None  # the file it came from

    def __hash__(self) -> int:  # the dict fields are not hashable; id and file identify one
        return hash((self.id, self.robot, self.path, self.value))

    @property
    def unit(self) -> str:
        """The quantity's SI suffix without its underscore (`"pa"`, `"ratio"`)."""
        return (unit_suffix(self.quantity) or "_")[1:]

    def tolerance_abs(self) -> float:
        """The tolerance in the quantity's SI unit."""
        return _absolute(self.tolerance, self.value)

    def uncertainty_abs(self) -> float | None:
        """The measurement's uncertainty in the quantity's SI unit, if stated."""
        return None if self.uncertainty is None else _absolute(self.uncertainty, self.value)

    def to_dict(self) -> dict[str, Any]:
        """The record as it is written in a file (no `robot` or `path`)."""
        raw: dict[str, Any] = {k: getattr(self, k) for k in _REQUIRED}
        if self.uncertainty is not None:
            raw["uncertainty"] = self.uncertainty
        if self.note:
            raw["note"] = self.note
        return raw


def _absolute(spec: dict[str, Any], value: float) -> float:
    if "absolute" in spec:
        return float(spec["absolute"])
    return float(spec["relative"]) * abs(value)


def _number(x: Any) -> bool:
    return not isinstance(x, bool) and isinstance(x, (int, float))


def _spread(raw: Any, file, rid, field: str, value: float, need_by: bool) -> dict[str, Any]:
    """Validate a tolerance or uncertainty object."""
    if not isinstance(raw, dict):
        raise RecordError(file, rid, field, f"must be an object, got {raw!r}")
    kinds = [k for k in ("relative", "absolute") if k in raw]
    if len(kinds) != 1:
        raise RecordError(file, rid, field, f"needs exactly one of relative/absolute, got {raw!r}")
    extra = sorted(set(raw) - {kinds[0], "by", "why"})
    if extra:
        raise RecordError(file, rid, f"{field}.{extra[0]}", "unknown field")
    amount = raw[kinds[0]]
    name = f"{field}.{kinds[0]}"
    if not _number(amount) or not math.isfinite(amount):
        raise RecordError(file, rid, name, f"must be a finite number, got {amount!r}")
    if amount < 0:
        raise RecordError(file, rid, name, f"must be >= 0, got {amount!r}")
    if (need_by or "by" in raw) and raw.get("by") not in TOLERANCE_BY:
        by = raw.get("by")
        raise RecordError(file, rid, f"{field}.by", f"must be one of {TOLERANCE_BY}, got {by!r}")
    if not isinstance(raw.get("why", ""), str):
        raise RecordError(file, rid, f"{field}.why", "must be a string")
    if need_by and _absolute(raw, value) <= 0:
        raise RecordError(file, rid, name, f"gives a zero tolerance ({amount!r} of {value!r})")
    return dict(raw)


def _conditions(raw: Any, file, rid) -> dict[str, Any]:
    if not isinstance(raw, dict):
        raise RecordError(file, rid, "conditions", f"must be an object, got {raw!r}")
    for key, x in raw.items():
        field = f"conditions.{key}"
        if isinstance(x, str):
            continue
        if isinstance(x, bool):
            if not key.endswith("_bool"):
                raise RecordError(file, rid, field, "a true/false condition needs a _bool key")
            continue
        if not _number(x):
            raise RecordError(file, rid, field, f"must be a number or a string, got {x!r}")
        if not math.isfinite(x):
            raise RecordError(file, rid, field, f"must be finite, got {x!r}")
        if unit_suffix(key) is None:
            raise RecordError(file, rid, field, f"unknown unit suffix; known: {list(SUFFIXES)}")
    return dict(raw)


def _source(raw: Any, file, rid) -> dict[str, str]:
    if not isinstance(raw, dict) or not (
        isinstance(raw.get("seed"), str) or isinstance(raw.get("user"), str)
    ):
        raise RecordError(file, rid, "source", f'needs "seed" or "user" (a string), got {raw!r}')
    for key, x in raw.items():
        if not isinstance(x, str):
            raise RecordError(file, rid, f"source.{key}", f"must be a string, got {x!r}")
    return dict(raw)


def parse_record(raw: Any, file: Any = "<memory>", robot: str = "", index: int = 0) -> Record:
    """One validated Record from its JSON object."""
    if not isinstance(raw, dict):
        raise RecordError(file, f"records[{index}]", None, f"must be an object, got {raw!r}")
    rid = raw.get("id")
    if not isinstance(rid, str) or not rid:
        raise RecordError(
            file, f"records[{index}]", "id", f"must be a non-empty string, got {rid!r}"
        )
    for key in _REQUIRED:
        if key not in raw:
            raise RecordError(file, rid, key, "missing")
    extra = sorted(set(raw) - set(_REQUIRED) - set(_OPTIONAL))
    if extra:
        raise RecordError(
            file, rid, extra[0], f"unknown field; known: {list(_REQUIRED + _OPTIONAL)}"
        )
    quantity = raw["quantity"]
    if not isinstance(quantity, str) or unit_suffix(quantity) is None:
        raise RecordError(
            file, rid, "quantity", f"unknown unit suffix in {quantity!r}; known: {list(SUFFIXES)}"
        )
    value = raw["value"]
    if isinstance(value, bool) and quantity.endswith("_bool"):
        value = float(value)
    if not _number(value) or not math.isfinite(value):
        raise RecordError(file, rid, "value", f"must be a finite number, got {value!r}")
    if raw["role"] not in ROLES:
        raise RecordError(file, rid, "role", f"must be one of {ROLES}, got {raw['role']!r}")
    uncertainty = raw.get("uncertainty")
    if uncertainty is not None:
        uncertainty = _spread(uncertainty, file, rid, "uncertainty", value, need_by=False)
    if not isinstance(raw.get("note", ""), str):
        raise RecordError(file, rid, "note", "must be a string")
    return Record(
        id=rid,
        quantity=quantity,
        value=float(value),
        tolerance=_spread(raw["tolerance"], file, rid, "tolerance", value, need_by=True),
        conditions=_conditions(raw["conditions"], file, rid),
        source=_source(raw["source"], file, rid),
        role=raw["role"],
        uncertainty=uncertainty,
        note=raw.get("note", ""),
        robot=robot,
        path=None if file == "<memory>" else str(file),
    )


def parse_records(raw: Any, file: Any = "<memory>") -> list[Record]:
    """Every Record of one records document (the file's JSON object)."""
    if not isinstance(raw, dict) or raw.get("format") != FORMAT:
        raise RecordError(
            file, None, "format", f"not a softjump records file (format != {FORMAT!r})"
        )
    if raw.get("format_version") != FORMAT_VERSION:
        raise RecordError(
            file,
            None,
            "format_version",
            f"is {raw.get('format_version')!r}, this softjump reads {FORMAT_VERSION}",
        )
    robot = raw.get("robot")
    if not isinstance(robot, str) or not robot:
        raise RecordError(file, None, "robot", f"must be a non-empty string, got {robot!r}")
    extra = sorted(set(raw) - {"format", "format_version", "robot", "records", "notes"})
    if extra:
        raise RecordError(file, None, extra[0], "unknown field")
    items = raw.get("records")
    if not isinstance(items, list):
        raise RecordError(file, None, "records", "must be a list")
    return [parse_record(item, file, robot, i) for i, item in enumerate(items)]


def load_records(path_or_paths: str | Path | Iterable[str | Path]) -> list[Record]:
    """Load and validate one or more records files; ids must be unique across all of them."""
    if isinstance(path_or_paths, (str, Path)):
        path_or_paths = [path_or_paths]
    records: list[Record] = []
    seen: dict[str, str] = {}
    for path in path_or_paths:
        file = Path(path)
        try:
            raw = json.loads(file.read_text())
        except FileNotFoundError:
            raise RecordError(file, problem="does not exist") from None
        except IsADirectoryError:
            raise RecordError(file, problem="is a directory, not a records file") from None
        except (json.JSONDecodeError, UnicodeDecodeError) as err:
            raise RecordError(file, problem=f"is not valid JSON: {err}") from None
        for record in parse_records(raw, file):
            if record.id in seen:
                raise RecordError(file, record.id, "id", f"duplicate (also in {seen[record.id]})")
            seen[record.id] = str(file)
            records.append(record)
    return records


def robot_records(robot: str) -> list[Record]:
    """Every record in `models/<robot>/data/*.json` (none if that folder is missing)."""
    folder = paths.robot_dir(robot) / "data"
    files = sorted(folder.glob("*.json")) if folder.is_dir() else []
    records = load_records(files)
    for record in records:
        if record.robot != robot:
            raise RecordError(record.path, None, "robot", f"is {record.robot!r}, in {robot}'s data")
    return records


def select_robot(records: list[Record], robot: str) -> list[Record]:
    """The records for `robot`; RecordError naming the first file written for another robot."""
    for record in records:
        if record.robot != robot:
            raise RecordError(
                record.path or "<memory>", record.id, "robot", f"is {record.robot!r}, not {robot!r}"
            )
    return records


def records_document(robot: str, records: Iterable[Record]) -> dict[str, Any]:
    """The JSON document of a records file holding `records`."""
    return {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "robot": robot,
        "records": [r.to_dict() for r in records],
    }


def records_sha256(records: Iterable[Record]) -> str:
    """sha256 of the records' canonical JSON (robot and content, sorted by id; not the path)."""
    items = sorted(({"robot": r.robot, **r.to_dict()} for r in records), key=lambda d: d["id"])
    blob = json.dumps(items, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(blob.encode()).hexdigest()
