"""`softjump calibrate`: run the FEM calibrations and write (or `--check`) the shipped files.

Each calibration module exposes `inputs(refinement)`, `compute(refinement)` and
`write(result, refinement)`. A file is replaced only after its new result is complete.
`check()` recomputes every calibration on its coarse mesh and fails (CalibrationError) if a
shipped file is not from this FEM, was computed from other inputs or solver version
(inputs_sha256), or differs from the coarse recomputation by more than the stated tolerance.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
import time
from typing import Any

from softjump import jsonio
from softjump.calibration import files
from softjump.validation import InputError

# module, robot, name.
CALIBRATIONS = (
    ("softjump.calibration.jumper_shell", "jumper", "shell"),  # the robot's; seed: shell_seed
    ("softjump.calibration.sba_actuator", "bhsba", "sba_fem"),  # sba.json: analytic
    ("softjump.calibration.pneunet_unit", "fourchamber", "unit_fem"),  # unit.json: analytic
    # 3D FEM (softjump.fem3d, extra softjump[fem3d]); no robot loads them by default
    ("softjump.fourchamber.unit_fem3d", "fourchamber", "unit_fem3d"),
    ("softjump.jumper.shell_fem3d", "jumper", "shell_fem3d"),
    ("softjump.bhsba.actuator_fem3d", "bhsba", "sba_fem3d"),
)
NEEDS_NGSOLVE = (
    "softjump.fourchamber.unit_fem3d",
    "softjump.jumper.shell_fem3d",
    "softjump.bhsba.actuator_fem3d",
)
CHECK_RTOL = 0.05


def skipped() -> list[str]:
    """robot/name of the 3D calibrations left out because NGSolve is not installed."""
    if importlib.util.find_spec("ngsolve") is not None:
        return []
    return [f"{robot}/{name}" for module, robot, name in CALIBRATIONS if module in NEEDS_NGSOLVE]


def _available() -> list[tuple[Any, str, str]]:
    out = []
    left_out = set(skipped())
    for module, robot, name in CALIBRATIONS:
        if f"{robot}/{name}" in left_out:
            continue
        try:
            out.append((importlib.import_module(module), robot, name))
        except ModuleNotFoundError as err:
            if err.name != module:
                raise
    return out


def _progress(i: int, n: int, label: str, stream=sys.stderr) -> None:
    done = int(20 * i / n)
    stream.write(f"\r[{'#' * done}{'.' * (20 - done)}] {i}/{n} {label:<40}")
    stream.flush()
    if i == n:
        stream.write("\n")


def calibrate(only: tuple[str, ...] = (), progress: bool = True) -> dict[str, Any]:
    """Compute and write every calibration (or those whose robot is in `only`)."""
    todo = [c for c in _available() if not only or c[1] in only]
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
    only: tuple[str, ...] = (), progress: bool = True, rtol: float = CHECK_RTOL
) -> dict[str, Any]:
    """Recompute on the coarse meshes; CalibrationError naming every stale file and value."""
    todo = [c for c in _available() if not only or c[1] in only]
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
    report["stale"] = False
    if skipped():
        report["skipped_without_ngsolve"] = ", ".join(skipped())
    return report
