"""The fitted calibration file: `write_fit` writes a `FitResult` (source "fit"), `check_fit`
refits with the shipped file's settings and compares (`softjump fit ROBOT --check`)."""

from __future__ import annotations

from typing import Any

from softjump import jsonio, paths
from softjump.calibration import files
from softjump.calibration.files import CalibrationError
from softjump.fit.engine import FitResult, fit, used_records
from softjump.fit.problem import FitProblem
from softjump.records import Record, records_sha256

CHECK_RTOL = 0.01  # a refitted value within 1 % of the shipped one (or its sigma) passes


def fit_inputs(problem: FitProblem, used: list[Record], settings: dict) -> dict[str, Any]:
    """The calibration file's inputs: unknowns, records hash, solver version and settings."""
    return jsonio.to_jsonable(
        {
            "unknowns": [u.to_dict() for u in problem.unknowns],
            "fitted": list(settings["fitted"]),
            "records_sha256": records_sha256(used),
            "record_ids": [r.id for r in used],
            "solver_version": problem.solver_version,
            "settings": settings,
        }
    )


def default_path(problem: FitProblem):
    """`models/<robot>/calibration/<fitted_name>.json`."""
    return paths.calibration_file(problem.robot, problem.fitted_name)


def write_fit(result: FitResult, problem: FitProblem, records: list[Record], path=None):
    """Write the fit as calibration file `problem.fitted_name` (source "fit"); returns it."""
    used = used_records(problem, records)
    if records_sha256(used) != result.records_sha256:
        raise CalibrationError(f"{problem.robot}: the result was fitted to other records")
    values: dict[str, float] = dict(result.values)
    for name, sigma in result.uncertainties.items():
        if sigma is not None:
            values[f"{name}_sigma"] = sigma
    held = [u.name for u in problem.unknowns if u.name not in result.fitted]
    notes = "\n".join(
        [
            (
                f"Fitted {', '.join(result.fitted)} to the calibration records "
                f"{', '.join(result.record_ids)} (softjump fit {problem.robot})."
            ),
            (
                f"Held at default: {', '.join(held) or 'none'}. Cost {result.cost:.6g}, "
                f"{result.n_simulations} simulations."
            ),
            *(
                f"{name} is set by: {', '.join(ids) or 'no record'}."
                for name, ids in result.informed_by.items()
            ),
            *(f"Warning: {w}" for w in result.warnings),
        ]
    )
    return files.write(
        problem.robot,
        problem.fitted_name,
        source="fit",
        generator="softjump.fit.engine",
        solver_version=problem.solver_version,
        inputs=fit_inputs(problem, used, result.settings),
        values=values,
        notes=notes,
        path=path or default_path(problem),
    )


def check_fit(
    problem: FitProblem,
    records: list[Record],
    rtol: float = CHECK_RTOL,
    path=None,
    progress: bool = False,
) -> dict[str, Any]:
    """Refit with the shipped file's settings; CalibrationError naming every mismatch.

    A shipped file whose inputs (unknowns, records, solver version, settings) differ from
    these is stale without a refit; else each refitted value must be within `rtol` of the
    shipped one or within its shipped sigma.
    """
    shipped = files.load(problem.robot, problem.fitted_name, path=path or default_path(problem))
    where = shipped.path
    if shipped.source != "fit":
        raise CalibrationError(f"{where}: source {shipped.source!r}, not from softjump fit")
    settings = shipped.inputs.get("settings")
    if not isinstance(settings, dict) or "fitted" not in settings:
        raise CalibrationError(f"{where}: inputs carry no fit settings")
    used = used_records(problem, records)
    expected = fit_inputs(problem, used, settings)
    if files.inputs_hash(expected, problem.solver_version) != shipped.inputs_sha256:
        keys = sorted(
            k
            for k in set(expected) | set(shipped.inputs)
            if expected.get(k) != shipped.inputs.get(k)
        )
        if shipped.solver_version != problem.solver_version:
            keys.append("solver_version")
        raise CalibrationError(
            f"{where}: stale, its inputs differ in {keys}; rerun softjump fit {problem.robot}"
        )
    result = fit(
        problem,
        records,
        names=list(settings["fitted"]),
        progress=progress,
        global_points=settings["global_points"],
        starts=settings["starts"],
        diff_step=settings["diff_step"],
        max_nfev=settings["max_nfev"],
    )
    report: dict[str, Any] = {"path": str(where), "values": {}}
    mismatches = []
    for name in result.fitted:
        old, new = shipped.values.get(name), result.values[name]
        sigma = shipped.values.get(f"{name}_sigma")
        report["values"][name] = {"shipped": old, "refit": new, "sigma": sigma}
        if old is None:
            mismatches.append(f"{name}: missing from the file")
        elif not (abs(new - old) <= rtol * abs(old) or (sigma and abs(new - old) <= sigma)):
            mismatches.append(
                f"{name}: shipped {old:.6g}, refit {new:.6g} (rtol {rtol:g}, sigma {sigma})"
            )
    if mismatches:
        raise CalibrationError(f"{where}: refit differs: " + "; ".join(mismatches))
    report["ok"] = True
    return report
