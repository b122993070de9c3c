"""Every record of a robot against its fitted model (`softjump validate`; the page that shows
them: `softjump.validate_page`).

A row is SI with the unit beside it: `seed_value`, `model_value` and `tolerance` are in the SI
unit named by `unit` (the quantity's suffix without its underscore: "pa", "m", "ratio");
`relative_error` is (model - seed) / |seed|; `pass` is |model - seed| <= tolerance. A record
the robot's model cannot compute has `model_value`, `pass` None and a `reason`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from softjump import paths
from softjump.calibration import files
from softjump.fit.engine import residual_row
from softjump.fit.problem import FitProblem, check_record
from softjump.records import Record, RecordError, records_sha256, robot_records
from softjump.validation import InputError


def _problem(robot: str) -> FitProblem | None:
    from softjump.robots import FIT_PROBLEMS  # the registry sits above the robots

    return FIT_PROBLEMS[robot]() if robot in FIT_PROBLEMS else None


def _fit_file(problem: FitProblem, fit_path: str | Path | None) -> Path | None:
    if fit_path is not None:
        return Path(fit_path)
    try:
        return paths.calibration_file(problem.robot, problem.fitted_name)
    except ValueError:  # a robot with no models/<robot>/ folder (a user's or a test problem)
        return None


def _own_records(robot: str) -> list[Record]:
    try:
        return robot_records(robot)
    except RecordError:
        raise
    except ValueError as err:  # no models/<robot>/ folder
        raise InputError(f"{err}; pass its records with --data FILE") from None


def fitted_values(
    problem: FitProblem, fit_path: str | Path | None = None
) -> tuple[dict[str, float], files.Calibration | None]:
    """The unknowns from the fitted file (defaults where it lacks one, or if it is missing)."""
    values = {u.name: u.default for u in problem.unknowns}
    file = _fit_file(problem, fit_path)
    if fit_path is not None and not file.exists():
        raise InputError(f"fit file {str(file)!r} does not exist")
    if file is None or not file.exists():
        return values, None
    calibration = files.load(problem.robot, problem.fitted_name, path=file)
    values.update({k: v for k, v in calibration.values.items() if k in values})
    return values, calibration


def validate(
    robot: str,
    records: list[Record] | None = None,
    *,
    problem: FitProblem | None = None,
    fit_path: str | Path | None = None,
) -> list[dict[str, Any]]:
    """One row per record (calibration and check) of `robot` (its own records if None)."""
    records = _own_records(robot) if records is None else records
    problem = problem or _problem(robot)
    reasons: dict[str, str] = {}
    supported = []
    for record in records:
        if problem is None:
            reasons[record.id] = f"no fit problem for {robot} (softjump.robots.FIT_PROBLEMS)"
        elif not problem.supports(record):
            reasons[record.id] = f"{robot}'s model does not compute {record.quantity}"
        else:
            try:
                check_record(problem, record)
            except RecordError as err:
                reasons[record.id] = f"conditions outside the model's range: {err}"
                continue
            supported.append(record)
    model: dict[str, float] = {}
    if supported:
        values, _ = fitted_values(problem, fit_path)
        model = problem.predict(values, supported)
    rows = []
    for record in records:
        row = {"robot": robot, **residual_row(record, model.get(record.id))}
        row["reason"] = reasons.get(record.id)
        if row["reason"] is None and row["model_value"] is None:
            got = model.get(record.id)
            row["reason"] = f"the model gave {'no value' if got is None else repr(got)}"
        row["tolerance_by"] = record.tolerance.get("by")
        row["source"] = record.source
        rows.append(row)
    return rows


def summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Records passed / total per role, and how many were not computed."""
    out: dict[str, Any] = {}
    for role in ("calibration", "check"):
        mine = [r for r in rows if r["role"] == role]
        out[f"{role}_passed_count"] = sum(1 for r in mine if r["pass"] is True)
        out[f"{role}_total_count"] = len(mine)
    out["not_computed_count"] = sum(1 for r in rows if r["pass"] is None)
    return out


def report(robot, records=None, fit_path=None) -> dict[str, Any]:
    """Rows, summary, fitted parameters and findings of one robot (what the page shows)."""
    problem = _problem(robot)
    records = _own_records(robot) if records is None else records
    rows = validate(robot, records, problem=problem, fit_path=fit_path)
    fitted = None
    if problem is not None:
        values, calibration = fitted_values(problem, fit_path)
        label = stale = None
        if calibration is not None:
            own = _fit_file(problem, None)
            label = (
                f"models/{robot}/calibration/{own.name}"
                if calibration.path == own
                else (str(calibration.path))
            )
            used = [r for r in records if r.role == "calibration" and problem.supports(r)]
            stale = calibration.inputs.get("records_sha256") != records_sha256(used)
        fitted = {
            "unknowns": problem.unknowns,
            "values": values,
            "calibration": calibration,
            "label": label,
            "stale": stale,
        }
    findings = list(getattr(problem, "findings", list)()) if problem is not None else []
    return {"rows": rows, "summary": summary(rows), "fitted": fitted, "findings": findings}
