"""Print a command's result: one JSON object (SI units) or a short table in display units."""

from __future__ import annotations

import argparse
import collections
import math
from typing import Any

from softjump import jsonio, units


def add_json_flag(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--json", action="store_true", help="print one JSON object in SI units on stdout"
    )


def table(result: dict[str, Any], prefix: str = "", parent: str = "") -> list[str]:
    """Rows `label  value unit` for the scalar entries of `result` (nested dicts indented).

    A label is the key without its SI suffix; where two keys would print the same label
    (`speed_m_per_s`, `speed_bl_per_s`) both keep their full key. Unsuffixed numbers nested
    under a suffixed key (`snap_pressure_pa: {shipped, coarse}`) take its unit, but for
    `relative_*` ones, which are ratios.
    """
    labels = {k: units.display(k, 0.0)[0] for k, v in result.items() if not isinstance(v, dict)}
    counts = collections.Counter(labels.values())
    rows = []
    for key, value in result.items():
        label = labels.get(key, key)
        if counts.get(label, 0) > 1:
            label = key
        if isinstance(value, dict):
            nested = table(value, prefix + "  ", parent=key)
            if nested:  # a dict of arrays only (a trajectory) is for --json
                rows.append(f"{prefix}{key}:")
                rows.extend(nested)
        elif isinstance(value, (bool, str)):
            rows.append(f"{prefix}{label:<34} {value}")
        elif isinstance(value, (int, float)):
            _, shown, unit = units.display(key, value)
            if not unit and parent and not key.startswith("relative"):
                _, shown, unit = units.display(parent, value)
            text = "n/a" if not math.isfinite(shown) else f"{shown:.4g}"
            rows.append(f"{prefix}{label:<34} {text} {unit}".rstrip())
        elif value is None:
            rows.append(f"{prefix}{label:<34} -")
        # Arrays (trajectories) are for --json only.
    return rows


def emit(result: dict[str, Any], as_json: bool) -> None:
    if as_json:
        print(jsonio.dumps(result))
    else:
        print("\n".join(table(result)))
