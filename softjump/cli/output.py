"""Print a command's result: one JSON object (SI units) or a short table in display units."""

from __future__ import annotations

import argparse
import math
from typing import Any

from softjump import jsonio, units


def add_json_flag(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--json", action="store_true", help="print one JSON object in SI units on stdout"
    )


def table(result: dict[str, Any], prefix: str = "") -> list[str]:
    """Rows `label  value unit` for the scalar entries of `result` (nested dicts indented)."""
    rows = []
    for key, value in result.items():
        if isinstance(value, dict):
            rows.append(f"{prefix}{key}:")
            rows.extend(table(value, prefix + "  "))
        elif isinstance(value, (bool, str)):
            rows.append(f"{prefix}{key:<34} {value}")
        elif isinstance(value, (int, float)):
            label, shown, unit = units.display(key, value)
            text = "n/a" if not math.isfinite(shown) else f"{shown:.4g}"
            rows.append(f"{prefix}{label:<34} {text} {unit}".rstrip())
        elif value is None:
            rows.append(f"{prefix}{key:<34} -")
        # Arrays (trajectories) are for --json only.
    return rows


def emit(result: dict[str, Any], as_json: bool) -> None:
    if as_json:
        print(jsonio.dumps(result))
    else:
        print("\n".join(table(result)))
