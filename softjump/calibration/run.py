"""`softjump calibrate`: run FEM calibrations and write (or `--check`) the shipped files.

The calibrations to run come from the caller (the registry is `softjump.robots.CALIBRATIONS`,
above the robots: nothing here imports a robot). Each calibration module exposes `inputs(refinement)`, `compute(refinement)` and
`write(result, refinement)`. A file is replaced only after its new result is complete.
`check()` recomputes every calibration on its coarse mesh and fails (CalibrationError) if a
shipped file is not from this FEM, was computed from other inputs or solver version
(inputs_sha256), or differs from the coarse recomputation by more than the stated tolerance.
"""

from __future__ import annotations

import importlib.util
import sys
import time
from typing import Any

from softjump import jsonio
from softjump.calibration import files
from softjump.validation import InputError

CHECK_RTOL = 0.05


def usable(module) -> bool:
    """False for a calibration whose optional engine (`module.REQUIRES`, e.g. the 3D FEM's
    "ngsolve", extra softjump[fem3d]) is not installed: it is skipped and reported."""
    need = getattr(module, "REQUIRES", None)
    return need is None or importlib.util.find_spec(need) is not None


def skipped(calibrations: tuple) -> list[str]:
    """robot/name of the calibrations `usable` leaves out."""
    return [f"{robot}/{name}" for module, robot, name in calibrations if not usable(module)]


def _progress(i: int, n: int, label: str, stream=sys.stderr) -> None:
    done = int(20 * i / n)
    stream.write(f"\r[{'#' * done}{'.' * (20 - done)}] {i}/{n} {label:<40}")
    stream.flush()
    if i == n:
        stream.write("\n")


def calibrate(
    calibrations: tuple, only: tuple[str, ...] = (), progress: bool = True
) -> dict[str, Any]:
    """Compute and write every `(module, robot, name)` calibration (or those of robots in `only`)."""
    todo = [c for c in calibrations if (not only or c[1] in only) and usable(c[0])]
    report: dict[str, Any] = {}
    failures = []
    for i, (mod, robot, name) in enumerate(todo):
        if progress:
            _progress(i, len(todo), f"{robot}/{name}: computing")
        t0 = time.perf_counter()
        try:
            result = mod.compute(mod.SHIPPED_REFINEMENT)
        except (files.CalibrationError, InputError) as err:  # the old file stays
            failures.append(f"{robot}/{name}: {err} (file not replaced)")
            continue
        cal = mod.write(result, mod.SHIPPED_REFINEMENT)
        report[f"{robot}/{name}"] = {
            "path": str(cal.path),
            "wall_time_s": time.perf_counter() - t0,
            **cal.values,
        }
    if progress:
        _progress(len(todo), len(todo), "done")
    if failures:
        raise files.CalibrationError("calibration failed:\n  " + "\n  ".join(failures))
    return report


def check(
    calibrations: tuple,
    only: tuple[str, ...] = (),
    progress: bool = True,
    rtol: float = CHECK_RTOL,
) -> dict[str, Any]:
    """Recompute on the coarse meshes; CalibrationError naming every stale file and value."""
    todo = [c for c in calibrations if (not only or c[1] in only) and usable(c[0])]
    report: dict[str, Any] = {}
    problems: list[str] = []
    for i, (mod, robot, name) in enumerate(todo):
        if progress:
            _progress(i, len(todo), f"{robot}/{name}: checking")
        try:
            shipped = files.load(robot, name, required=mod.REQUIRED)
        except files.CalibrationError as err:
            problems.append(str(err))
            continue
        entry: dict[str, Any] = {"source": shipped.source}
        if shipped.source != "fem":
            problems.append(
                f"{robot}/{name}: shipped file has source {shipped.source!r}, not 'fem'"
            )
        expected = files.inputs_hash(
            jsonio.to_jsonable(mod.inputs(mod.SHIPPED_REFINEMENT)), mod.SOLVER_VERSION
        )
        if shipped.inputs_sha256 != expected:
            problems.append(
                f"{robot}/{name}: inputs or solver version changed since the file was written "
                f"(inputs_sha256 {shipped.inputs_sha256[:12]} != {expected[:12]})"
            )
        try:
            coarse = mod.compute(mod.CHECK_REFINEMENT).values
        except (files.CalibrationError, InputError) as err:
            problems.append(f"{robot}/{name}: coarse recompute failed: {err}")
            continue
        for key in mod.REQUIRED:
            a, b = shipped.values[key], coarse[key]
            err = abs(a - b) / max(abs(a), 1e-30)
            entry[key] = {"shipped": a, "coarse": b, "relative_difference": err}
            if err > rtol:
                problems.append(f"{robot}/{name}: {key} shipped {a:.6g}, coarse recompute {b:.6g}")
        report[f"{robot}/{name}"] = entry
    if progress:
        _progress(len(todo), len(todo), "done")
    if problems:
        raise files.CalibrationError("stale calibration files:\n  " + "\n  ".join(problems))
    if skipped(calibrations):
        report["skipped_without_engine"] = ", ".join(skipped(calibrations))
    report["stale"] = False
    return report
