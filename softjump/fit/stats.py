"""The fit's numerics: fixed-seed Latin-hypercube starts, a finite-difference Jacobian and
1-sigma uncertainties from it (`(J^T J)^-1`, the tolerances as one sigma)."""

from __future__ import annotations

import math

import numpy as np

BOUND_TOL = 1.0e-6  # unit-box distance from a bound that counts as on it
RANK_RTOL = 1.0e-6  # singular values below this times the largest count as zero (the
# central differences carry ~1e-8 relative error)


def latin_hypercube(n: int, k: int, seed: int = 0) -> np.ndarray:
    """n centred Latin-hypercube points in [0, 1]^k from a fixed-seed permutation."""
    rng = np.random.default_rng(seed)
    return np.column_stack([(rng.permutation(n) + 0.5) / n for _ in range(k)])


def jacobian(objective, x: np.ndarray, step: float, map_fn=map) -> np.ndarray:
    """Central differences in the unit box, one-sided at a bound; the 2 k points through
    `map_fn` (map-like, results in order: a parallel one gives the same columns)."""
    his, los = [], []
    for i in range(len(x)):
        hi, lo = x.copy(), x.copy()
        hi[i] = min(x[i] + step, 1.0)
        lo[i] = max(x[i] - step, 0.0)
        his.append(hi)
        los.append(lo)
    values = list(map_fn(objective, his + los))
    k = len(x)
    columns = [(values[i] - values[k + i]) / (his[i][i] - los[i][i]) for i in range(k)]
    return np.column_stack(columns)


def uncertainties(unknowns, x, jac, cost, m, warnings):
    """1-sigma per unknown from (J^T J)^-1; warns as it goes.

    Residuals are normalised by each record's tolerance, taken as its one sigma: the covariance
    is (J^T J)^-1, inflated by the reduced chi-square when the records scatter more than their
    tolerances (never shrunk below them: a fit that meets its records exactly is not exact).
    """
    k = len(unknowns)
    names = [u.name for u in unknowns]
    s2 = max(1.0, 2.0 * cost / (m - k)) if m > k else 1.0
    singular = np.linalg.svd(jac, compute_uv=False) if jac.size else np.zeros(0)
    tol = RANK_RTOL * (singular.max() if singular.size else 0.0)
    norms = np.linalg.norm(jac, axis=0)
    lost = {i for i in range(k) if norms[i] <= tol or norms[i] == 0.0}
    for i in sorted(lost):
        warnings.append(
            f"{names[i]} is not identifiable from the data: no calibration record "
            "depends on it (zero Jacobian column)"
        )
    keep = [i for i in range(k) if i not in lost]
    if keep:
        _, s, vt = np.linalg.svd(jac[:, keep], full_matrices=True)
        rank = int(np.sum(s > tol))
        if rank < len(keep):
            tied = sorted({keep[j] for v in vt[rank:] for j in np.flatnonzero(np.abs(v) > 0.1)})
            warnings.append(
                f"{', '.join(names[i] for i in tied)} are not separately "
                f"identifiable from the data (Jacobian rank {rank} < {len(keep)})"
            )
            lost |= set(tied)
            keep = [i for i in keep if i not in lost]
    sigmas: dict[str, float | None] = {n: None for n in names}
    kinds = {n: "none" for n in names}
    if keep:
        cov = s2 * np.linalg.inv(jac[:, keep].T @ jac[:, keep])
        for j, i in enumerate(keep):
            sigmas[names[i]] = float(math.sqrt(max(cov[j, j], 0.0)) * unknowns[i].derivative(x[i]))
            kinds[names[i]] = "jacobian"
    for i, u in enumerate(unknowns):
        side = "lower" if x[i] <= BOUND_TOL else "upper" if x[i] >= 1 - BOUND_TOL else None
        if side:
            bound = u.low if side == "lower" else u.high
            why = u.why_bounds or "no reason given"
            warnings.append(
                f"{u.name} is on its {side} bound {bound:g} ({why}): the data want "
                f"a value outside [{u.low:g}, {u.high:g}]; its sigma is one-sided"
            )
            if sigmas[u.name] is not None:
                kinds[u.name] = "one-sided"
    return sigmas, kinds


def informed_by(jac: np.ndarray, names: list[str], ids: list[str], share: float = 0.1):
    """Per unknown, the records whose normalised residual moves with it by at least `share` of
    the most sensitive record's (|J_ij| >= share * max_j |J_ij|), most sensitive first."""
    out: dict[str, list[str]] = {}
    for i, name in enumerate(names):
        column = np.abs(jac[:, i])
        top = column.max() if column.size else 0.0
        order = sorted(range(len(ids)), key=lambda j: (-column[j], j))
        out[name] = [ids[j] for j in order if top > 0 and column[j] >= share * top]
    return out
