"""A sweep's grid: `--param NAME=START:STOP:N` axes (cartesian product) and/or the rows of a CSV.

Names are the robot command's flags (`pressure`, `distance`, `slope`, ...) and values are in
that flag's display unit (kPa, mm, deg, Hz), converted to SI by `softjump.units`, exactly as
the command converts them; string inputs (`mode`, `variant`) take their choices.
"""

from __future__ import annotations

import csv
import itertools
import math
import os
from typing import Any

import numpy as np

from softjump import units, validation
from softjump.experiments import Experiment, Param
from softjump.validation import InputError

MAX_RUNS = 10_000  # larger grids need --yes


def by_flag(exp: Experiment) -> dict[str, tuple[str, Param]]:
    """{flag name: (SI name, Param)} of an experiment's inputs."""
    return {p.flag: (name, p) for name, p in exp.params.items()}


def describe(exp: Experiment) -> str:
    """`flag (unit, default D)` for every input, for help and error messages."""
    parts = []
    for p in exp.params.values():
        if p.choices is not None:
            parts.append(f"{p.flag} (one of {', '.join(p.choices)}; default {p.default})")
        else:
            shown = units.from_si(p.default, p.flag_unit)
            parts.append(f"{p.flag} ({p.flag_unit}, default {shown:g})")
    return "; ".join(parts)


def _param(exp: Experiment, flag: str) -> tuple[str, Param]:
    known = by_flag(exp)
    if flag not in known:
        raise InputError(f"unknown parameter {flag!r} for {exp.command!r}; known: {describe(exp)}")
    return known[flag]


def value_si(flag: str, text: Any, p: Param) -> Any:
    """One value given on the command line (display unit) as the SI value the robot takes."""
    if p.choices is not None:
        value = str(text).strip()
        if value not in p.choices:
            raise InputError(f"{flag} must be one of {list(p.choices)}, got {text!r}")
        return value
    shown = validation.finite(flag, text, p.flag_unit)
    si = units.to_si(shown, p.flag_unit)
    bounds = p.si_bounds()
    if bounds is not None and not bounds[0] <= si <= bounds[1]:
        low, high = (units.from_si(b, p.flag_unit) for b in bounds)
        raise InputError(f"{flag} must be in [{low:g}, {high:g}] {p.flag_unit}, got {text!r}")
    return si


def parse_axis(exp: Experiment, spec: str) -> tuple[str, list[Any]]:
    """`NAME=START:STOP:N` (N evenly spaced values, ends included), `NAME=V1,V2,...` or
    `NAME=V` -> (SI name, SI values)."""
    flag, sep, values = spec.partition("=")
    if not sep or not flag.strip() or not values.strip():
        raise InputError(f"--param must be NAME=START:STOP:N or NAME=V1,V2,..., got {spec!r}")
    name, p = _param(exp, flag.strip())
    flag = p.flag
    if ":" in values:
        parts = values.split(":")
        if len(parts) != 3 or p.choices is not None:
            raise InputError(
                f"--param {spec!r}: START:STOP:N needs three numbers"
                + (f" ({flag} takes a list of choices instead)" if p.choices else "")
            )
        start = validation.finite(f"{flag} START", parts[0], p.flag_unit)
        stop = validation.finite(f"{flag} STOP", parts[1], p.flag_unit)
        try:
            n = int(parts[2])
        except ValueError:
            raise InputError(f"--param {spec!r}: N must be an integer >= 1, got {parts[2]!r}")
        if n < 1:
            raise InputError(f"--param {spec!r}: N must be an integer >= 1, got {parts[2]!r}")
        if n > MAX_RUNS * 100:
            raise InputError(f"--param {spec!r}: N {n} is far above the limit of {MAX_RUNS} runs")
        shown = np.linspace(start, stop, n).tolist()
    else:
        shown = [v for v in values.split(",")]
        if any(not v.strip() for v in shown):
            raise InputError(f"--param {spec!r}: an empty value in the list")
    return name, [value_si(flag, v, p) for v in shown]


def read_list(exp: Experiment, path: str | os.PathLike) -> list[dict[str, Any]]:
    """The rows of a CSV list file (header: flag names, values in display units) in SI."""
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            header = reader.fieldnames or []
            columns = [(h, *_param(exp, h.strip())) for h in header]
            rows = []
            for line, record in enumerate(reader, start=2):
                if None in record or any(v is None for v in record.values()):
                    raise InputError(f"--list {str(path)!r} line {line}: wrong number of values")
                rows.append(
                    {
                        name: value_si(f"{p.flag} (line {line})", record[h], p)
                        for h, name, p in columns
                    }
                )
    except OSError as err:
        raise InputError(f"--list {str(path)!r}: cannot read it ({err.strerror})") from None
    except UnicodeDecodeError:
        raise InputError(f"--list {str(path)!r} is not a text CSV file") from None
    return rows


def build(
    exp: Experiment,
    param_specs: list[str] | None = None,
    list_file: str | os.PathLike | None = None,
    allow_large: bool = False,
) -> list[dict[str, Any]]:
    """The grid's points in order: each a full dict of SI inputs (defaults for the rest).

    The list file's rows (if any) vary slowest, then the --param axes in the order given.
    """
    axes = [parse_axis(exp, spec) for spec in param_specs or []]
    names = [name for name, _ in axes]
    duplicated = sorted({exp.params[n].flag for n in names if names.count(n) > 1})
    if duplicated:
        raise InputError(f"--param {duplicated[0]!r} is given more than once")
    rows = read_list(exp, list_file) if list_file is not None else None
    if rows is not None:
        in_list = {exp.params[n].flag for r in rows[:1] for n in r}
        both = sorted(in_list & {exp.params[n].flag for n in names})
        if both:
            raise InputError(f"parameter {both[0]!r} is in both --list and --param")
    if not axes and rows is None:
        raise InputError("the grid is empty: give at least one --param NAME=... or --list FILE")
    if rows is not None and not rows:
        raise InputError(f"the grid is empty: --list {str(list_file)!r} has no rows")
    count = math.prod(len(values) for _, values in axes) * (len(rows) if rows else 1)
    if count > MAX_RUNS and not allow_large:
        raise InputError(f"the grid has {count} runs, above the limit of {MAX_RUNS}: add --yes")
    defaults = exp.defaults()
    points = []
    for row in rows or [{}]:
        for combo in itertools.product(*(values for _, values in axes)):
            points.append({**defaults, **row, **dict(zip(names, combo))})
    return points
