"""What a robot declares to be fitted: its unknowns and a model of each record (`FitProblem`).

The registry is `softjump.robots.FIT_PROBLEMS` (robot name -> factory; `robots.fit_problem`).
A problem may also define `check_conditions(record)` (RecordError for conditions its model does
not cover), `findings() -> list[str]` (for the validation page), `default_fitted` (the unknowns
a plain `softjump fit ROBOT` fits, default all: declared unknowns no record can tell apart stay
held), `simulation_count() -> int` (cumulative simulations, if one predict call is not one
simulation per record) and the fit settings it wants by default (`global_points`, `starts`,
`diff_step`, `max_nfev`: `softjump.fit.engine.fit`).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Protocol, runtime_checkable

from softjump.records import Record, unit_suffix
from softjump.validation import InputError

SCALES = ("linear", "log")


@dataclasses.dataclass(frozen=True)
class Unknown:
    """One fitted parameter: SI-suffixed name, bounds, default and why they are what they are."""

    name: str
    low: float
    high: float
    default: float
    scale: str = "linear"
    why_bounds: str = ""
    why_unknown: str = ""

    def __post_init__(self) -> None:
        if unit_suffix(self.name) is None:
            raise ValueError(f"unknown {self.name!r}: name needs a unit suffix")
        if self.scale not in SCALES:
            raise ValueError(
                f"unknown {self.name!r}: scale must be in {SCALES}, got {self.scale!r}"
            )
        if not (math.isfinite(self.low) and math.isfinite(self.high) and self.low < self.high):
            raise ValueError(
                f"unknown {self.name!r}: need finite low < high, got [{self.low!r}, {self.high!r}]"
            )
        if not self.low <= self.default <= self.high:
            raise ValueError(f"unknown {self.name!r}: default {self.default!r} outside bounds")
        if self.scale == "log" and self.low <= 0:
            raise ValueError(f"unknown {self.name!r}: log scale needs low > 0, got {self.low!r}")

    def to_unit(self, value: float) -> float:
        """The value's position in [0, 1] between the bounds (in log for `scale="log"`)."""
        if self.scale == "log":
            return math.log(value / self.low) / math.log(self.high / self.low)
        return (value - self.low) / (self.high - self.low)

    def from_unit(self, x: float) -> float:
        """The value at position `x` in [0, 1] (the inverse of `to_unit`)."""
        x = min(max(float(x), 0.0), 1.0)
        if self.scale == "log":
            return self.low * (self.high / self.low) ** x
        return self.low + x * (self.high - self.low)

    def derivative(self, x: float) -> float:
        """d value / d x at position `x` (converts unit-box sigmas to SI)."""
        if self.scale == "log":
            return self.from_unit(x) * math.log(self.high / self.low)
        return self.high - self.low

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "low": self.low,
            "high": self.high,
            "default": self.default,
            "scale": self.scale,
        }


@runtime_checkable
class FitProblem(Protocol):
    """A robot's fit: unknowns and a model value for each record it can compute."""

    robot: str
    unknowns: tuple[Unknown, ...]
    fitted_name: str  # calibration file the fit writes: models/<robot>/calibration/<name>.json
    solver_version: str

    def supports(self, record: Record) -> bool:
        """Whether the robot's model computes this record's quantity at its conditions."""
        ...

    def predict(self, values: dict[str, float], records: list[Record]) -> dict[str, float]:
        """Record id -> model value (the record's SI unit) with the unknowns at `values`."""
        ...


def select_unknowns(problem: FitProblem, names: list[str] | None) -> tuple[Unknown, ...]:
    """The unknowns named (all if None); InputError naming an unknown parameter."""
    known = {u.name: u for u in problem.unknowns}
    if names is None:
        return tuple(problem.unknowns)
    for name in names:
        if name not in known:
            raise InputError(
                f"unknown parameter {name!r} for {problem.robot}; known: {sorted(known)}"
            )
    if len(set(names)) != len(names):
        raise InputError(f"parameter named twice in {names!r}")
    return tuple(u for u in problem.unknowns if u.name in names)  # the problem's order


def check_record(problem: FitProblem, record: Record) -> None:
    """The problem's `check_conditions(record)`, if it has one."""
    check = getattr(problem, "check_conditions", None)
    if check is not None:
        check(record)
