"""Parameter sweeps of any registered experiment (`softjump.experiments`), in parallel.

`run(robot, experiment, params=["pressure=40:160:16"], workers=2, out="jump.parquet")` builds
the grid (`grid`), runs it on threads or Ray (`backends`) and writes one row per run
(`table`). The table is the same on any number of workers: rows are ordered by grid index.
"""

from __future__ import annotations

import dataclasses
import os
import sys
import time
from pathlib import Path
from typing import Any

from softjump import experiments
from softjump.sweep import backends, grid, table
from softjump.sweep.backends import Interrupted
from softjump.validation import InputError

BACKENDS = ("local", "processes", "ray", "warp")

__all__ = ["BACKENDS", "Interrupted", "SweepResult", "partial_path", "run"]


@dataclasses.dataclass(frozen=True)
class SweepResult:
    rows: list[dict[str, Any]]
    wall_s: float
    out: Path | None

    @property
    def failed(self) -> int:
        return sum(row["error"] is not None for row in self.rows)


def partial_path(robot: str, experiment: str, out: str | os.PathLike | None) -> Path:
    """Where an interrupted sweep keeps its finished rows: `<out stem>.partial.csv` beside
    `out`, else `sweep_<robot>_<experiment>.partial.csv` in the current folder."""
    if out is None:
        return Path(f"sweep_{robot}_{experiment}.partial.csv")
    target = Path(out)
    return target.with_name(f"{target.stem}.partial.csv")


def _progress_bar(total: int, label: str, enabled: bool):
    """A tqdm bar on stderr (a dm_control dependency, so always installed), or a no-op."""
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, desc=label, unit="run", file=sys.stderr, mininterval=0.2)


def run(
    robot: str,
    experiment: str,
    params: list[str] | None = None,
    list_file: str | os.PathLike | None = None,
    *,
    workers: int = 1,
    backend: str = "local",
    ray_address: str | None = None,
    out: str | os.PathLike | None = None,
    allow_large: bool = False,
    progress: bool = False,
) -> SweepResult:
    """Run the grid and (with `out`) write its table atomically.

    Every input is checked before the first run (InputError naming the value). Ctrl-C raises
    Interrupted after writing the finished rows to `partial_path(...)`; `out` is not written.
    """
    exp = experiments.get(robot, experiment)
    if backend not in BACKENDS:
        raise InputError(f"--backend must be one of {list(BACKENDS)}, got {backend!r}")
    if backend in ("local", "processes"):
        backends.check_workers(workers)
    if out is not None:
        table.check_out(out)
    points = grid.build(exp, params, list_file, allow_large=allow_large)
    if backend == "warp":
        backends.check_warp(exp)
    if backend == "ray":
        backends.check_ray(ray_address)
    bar = _progress_bar(len(points), f"{robot} {experiment}", progress)
    advance = bar.update if bar is not None else (lambda n: None)
    start = time.perf_counter()
    try:
        if backend == "ray":
            rows = backends.run_ray(robot, experiment, points, ray_address, workers, advance)
        else:
            processes = backend == "processes"
            rows = backends.run_local(robot, experiment, points, workers, advance, processes)
    except Interrupted as stop:
        table.write(stop.rows, partial_path(robot, experiment, out))
        raise
    finally:
        if bar is not None:
            bar.close()
    wall_s = time.perf_counter() - start
    rows = table.normalized(rows)
    written = table.write(rows, out) if out is not None else None
    return SweepResult(rows=rows, wall_s=wall_s, out=written)
