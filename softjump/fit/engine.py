"""Fit a robot's unknowns to its calibration records (writing and checking the fitted file:
`softjump.fit.fitfile`).

The residual of a record is `(model - value) / tolerance_abs`; `fit` minimises half their sum
of squares over the chosen unknowns in the unit box (log-scaled where `scale="log"`): first at
a deterministic centred Latin hypercube of starts (the default point first), then
`scipy.optimize.least_squares` ("trf", bounded) from the best few. Nothing is random but for a
fixed-seed permutation, so the same machine gives the same fit bit for bit. The global points
and every finite-difference Jacobian's points are simulated side by side on the sweep's engine
(`softjump.parallel`: threads, results in input order), so the fit is the serial one.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import threading
import time
from typing import Any

import numpy as np
from scipy.optimize import least_squares

from softjump import parallel
from softjump.fit.problem import FitProblem, check_record, select_unknowns
from softjump.fit.stats import informed_by, jacobian, latin_hypercube, uncertainties
from softjump.records import Record, records_sha256
from softjump.validation import InputError

ENGINE_VERSION = "1"
DEFAULT_STARTS = 3  # local least-squares runs, from the best global points
DEFAULT_DIFF_STEP = 1e-4  # finite-difference step in the unit box
DEFAULT_MAX_NFEV = 100  # residual evaluations per local run (Jacobian ones not counted)
_PENALTY = 1.0e3  # normalised residual of a non-finite model value


@dataclasses.dataclass
class FitResult:
    """A fit's values (every unknown; held ones at their default), 1-sigma and residuals."""

    robot: str
    fitted: tuple[str, ...]
    values: dict[str, float]
    uncertainties: dict[str, float | None]  # per fitted unknown, SI; None: not estimable
    uncertainty_kind: dict[str, str]  # "jacobian", "one-sided" (on a bound) or "none"
    residuals: list[dict[str, Any]]  # one per calibration record used
    warnings: list[str]
    n_simulations: int
    wall_time_s: float
    cost: float  # 0.5 * sum of squared normalised residuals
    informed_by: dict[str, list[str]]  # per fitted unknown, the records that determine it
    settings: dict[str, Any]
    records_sha256: str
    record_ids: tuple[str, ...]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict (SI; sigmas as `<name>_sigma`)."""
        out = dataclasses.asdict(self)
        out["uncertainties"] = {f"{k}_sigma": v for k, v in self.uncertainties.items()}
        return out


def used_records(problem: FitProblem, records: list[Record]) -> list[Record]:
    """The calibration records the problem computes (its conditions checked)."""
    used = [r for r in records if r.role == "calibration" and problem.supports(r)]
    for record in used:
        check_record(problem, record)
    return used


class _Progress:
    def __init__(self, enabled: bool, robot: str):
        self.enabled, self.robot, self.shown = enabled, robot, False
        self.last = ("", -math.inf)

    def show(self, stage: str, n_sim: int, best: float) -> None:
        now = time.monotonic()
        if self.enabled and (stage != self.last[0] or now - self.last[1] > 0.2):
            self.last = (stage, now)
            sys.stderr.write(
                f"\rfit {self.robot}: {stage:<16} {n_sim:>6} simulations, best cost {best:.4g}   "
            )
            sys.stderr.flush()
            self.shown = True

    def close(self) -> None:
        if self.shown:
            sys.stderr.write("\n")
            sys.stderr.flush()


class _Objective:
    """Normalised residuals at a unit-box point; each point is simulated once."""

    def __init__(self, problem: FitProblem, unknowns, records: list[Record], progress):
        self.problem, self.unknowns, self.records = problem, unknowns, records
        self.progress, self.stage = progress, "global"
        self.base = {u.name: u.default for u in problem.unknowns}
        self.cache = parallel.OnceCache()  # a point asked by two threads is simulated once
        self.best = math.inf
        # Simulations so far: the problem's own count where one predict is not one per record.
        self._counter = getattr(problem, "simulation_count", None)
        self._count_at_start = self._counter() if self._counter else 0
        self._predicts, self._lock = 0, threading.Lock()

    @property
    def n_simulations(self) -> int:
        if self._counter:
            return self._counter() - self._count_at_start
        return self._predicts * len(self.records)

    def values(self, x) -> dict[str, float]:
        out = dict(self.base)
        out.update({u.name: u.from_unit(xi) for u, xi in zip(self.unknowns, x, strict=True)})
        return out

    def model(self, x) -> dict[str, float]:
        key = tuple(float(v) for v in x)

        def simulate() -> dict[str, float]:
            out = self.problem.predict(self.values(key), self.records)
            missing = [r.id for r in self.records if r.id not in out]
            if missing:
                raise ValueError(f"{self.problem.robot} predict gave no value for {missing}")
            with self._lock:
                self._predicts += 1
            return {r.id: float(out[r.id]) for r in self.records}

        return self.cache.get(key, simulate)

    def __call__(self, x) -> np.ndarray:
        model = self.model(x)
        r = np.array([(model[rec.id] - rec.value) / rec.tolerance_abs() for rec in self.records])
        r[~np.isfinite(r)] = _PENALTY
        self.best = min(self.best, 0.5 * float(r @ r))
        self.progress.show(self.stage, self.n_simulations, self.best)
        return r


def fit(
    problem: FitProblem,
    records: list[Record],
    names: list[str] | None = None,
    progress: bool = True,
    global_points: int | None = None,
    starts: int | None = None,
    diff_step: float | None = None,
    max_nfev: int | None = None,
) -> FitResult:
    """Fit `names` to the calibration records (None: the problem's `default_fitted` if it has
    one, else all unknowns; the others at default).

    Each setting left None is the problem's attribute of that name if it has one, else:
    Args:
        global_points: starts of the global stage, the default point first (4 k + 4 for k
            unknowns).
        starts: local least-squares runs from the best global points (3).
        diff_step: finite-difference step in the unit box of the bounds (1e-4).
        max_nfev: residual evaluations per local run, Jacobian ones not counted (100).
    """
    t0 = time.perf_counter()
    if names is None:  # the problem's default set (`default_fitted`), else every unknown
        names = getattr(problem, "default_fitted", None)
        names = None if names is None else list(names)
    unknowns = select_unknowns(problem, names)
    if not unknowns:
        raise InputError("no parameter to fit (--params names none)")
    used = used_records(problem, records)
    if not used:
        raise InputError(
            f"no calibration record that {problem.robot} can compute among {len(records)} records"
        )
    k = len(unknowns)
    given = {
        "global_points": global_points,
        "starts": starts,
        "diff_step": diff_step,
        "max_nfev": max_nfev,
    }
    fallback = {
        "global_points": 4 * k + 4,
        "starts": DEFAULT_STARTS,
        "diff_step": DEFAULT_DIFF_STEP,
        "max_nfev": DEFAULT_MAX_NFEV,
    }
    chosen = {
        key: given[key] if given[key] is not None else getattr(problem, key, fallback[key])
        for key in given
    }
    n_global, starts, max_nfev = (
        int(chosen[key]) for key in ("global_points", "starts", "max_nfev")
    )
    step = float(chosen["diff_step"])
    if n_global < 1 or starts < 1 or not 0 < step < 0.5 or max_nfev < 1:
        raise InputError(
            f"bad fit settings: global_points {n_global}, starts {starts}, "
            f"diff_step {step}, max_nfev {max_nfev}"
        )
    settings = {
        "fitted": [u.name for u in unknowns],
        "global_points": n_global,
        "starts": starts,
        "diff_step": step,
        "max_nfev": max_nfev,
        "method": "trf",
        "engine_version": ENGINE_VERSION,
    }
    bar = _Progress(progress, problem.robot)
    objective = _Objective(problem, unknowns, used, bar)
    try:
        x, cost, jac = _minimise(objective, unknowns, n_global, starts, step, max_nfev)
    finally:
        bar.close()
    warnings = [
        f"calibration record {r.id!r} not used: {problem.robot} cannot compute it"
        for r in records
        if r.role == "calibration" and r not in used
    ]
    sigmas, kinds = uncertainties(unknowns, x, jac, cost, len(used), warnings)
    model = objective.model(x)
    warnings += [
        f"record {r.id!r}: model value {model[r.id]!r} at the fit (not finite)"
        for r in used
        if not math.isfinite(model[r.id])
    ]
    return FitResult(
        robot=problem.robot,
        fitted=tuple(settings["fitted"]),
        values=objective.values(x),
        uncertainties=sigmas,
        uncertainty_kind=kinds,
        residuals=[residual_row(r, model[r.id]) for r in used],
        warnings=warnings,
        n_simulations=objective.n_simulations,
        wall_time_s=time.perf_counter() - t0,
        cost=cost,
        informed_by=informed_by(jac, list(settings["fitted"]), [r.id for r in used]),
        settings=settings,
        records_sha256=records_sha256(used),
        record_ids=tuple(r.id for r in used),
    )


def _minimise(objective, unknowns, n_global, starts, step, max_nfev):
    """(x, cost, Jacobian at x) of the best local run from the best global points."""
    default = np.array([u.to_unit(u.default) for u in unknowns])
    points = np.vstack([default, latin_hypercube(n_global - 1, len(unknowns))])
    objective.stage = f"global ({len(points)} points)"
    costs = [0.5 * float(r @ r) for r in parallel.map_ordered(objective, points)]
    order = sorted(range(len(points)), key=lambda i: (costs[i], i))[:starts]
    best = None
    for j, i in enumerate(order):
        objective.stage = f"local {j + 1}/{len(order)}"
        res = least_squares(
            objective,
            points[i],
            bounds=(0.0, 1.0),
            method="trf",
            diff_step=step,
            x_scale=1.0,
            xtol=1e-10,
            ftol=1e-10,
            gtol=1e-10,
            max_nfev=max_nfev,
            workers=_map,  # the Jacobian's points side by side, in order
        )
        x = np.clip(res.x, 0.0, 1.0)
        r = objective(x)
        cost = 0.5 * float(r @ r)
        if best is None or cost < best[1]:
            best = (x, cost)
    x, cost = best
    objective.stage = "jacobian"
    return x, cost, jacobian(objective, x, step, _map)


def _map(fn, items) -> list:
    """map(fn, items) on the sweep engine's threads (serial inside a sweep's worker)."""
    return parallel.map_ordered(fn, items)


def residual_row(record: Record, model_value: float | None) -> dict[str, Any]:
    """A record against its model value (SI, in the record's unit `unit`)."""
    tol = record.tolerance_abs()
    row: dict[str, Any] = {
        "id": record.id,
        "role": record.role,
        "quantity": record.quantity,
        "unit": record.unit,
        "conditions": record.conditions,
        "seed_value": record.value,
        "model_value": model_value,
        "relative_error": None,
        "normalised_residual": None,
        "tolerance": tol,
        "pass": None,
    }
    if model_value is not None and math.isfinite(model_value):
        if record.value != 0:
            row["relative_error"] = (model_value - record.value) / abs(record.value)
        row["normalised_residual"] = (model_value - record.value) / tol
        row["pass"] = bool(abs(model_value - record.value) <= tol)
    elif model_value is not None:
        row["model_value"], row["pass"] = None, False
    return row
