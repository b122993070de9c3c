"""Quantities read off an equilibrium path: limit points, the post-snap state, released energy."""

from __future__ import annotations

import dataclasses

import numpy as np

from softjump.fem.solver import ConvergenceError, Path


@dataclasses.dataclass
class LimitPoint:
    """A pressure (or volume) maximum along the path, refined by a parabola through 3 points."""

    index: int  # nearest path point
    pressure_pa: float
    volume_m3: float
    u: np.ndarray  # displacement interpolated to the refined point


def _arc(path: Path, p_scale: float, v_scale: float) -> np.ndarray:
    p, v = path.pressure_pa / p_scale, path.volume_m3 / v_scale
    return np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(p), np.diff(v)))])


def _refine(path: Path, i: int, key: str, p_scale: float, v_scale: float) -> LimitPoint:
    s = _arc(path, p_scale, v_scale)
    idx = [i - 1, i, i + 1]
    ss = s[idx]
    y = (path.pressure_pa if key == "p" else path.volume_m3)[idx]
    c = np.polyfit(ss, y, 2)
    s_star = -c[1] / (2 * c[0]) if c[0] < 0 else ss[1]
    s_star = float(np.clip(s_star, ss[0], ss[2]))
    # Quadratic Lagrange weights at s_star for p, V and u.
    w = np.array(
        [
            np.prod([(s_star - ss[m]) / (ss[k] - ss[m]) for m in range(3) if m != k])
            for k in range(3)
        ]
    )
    pts = [path.points[j] for j in idx]
    return LimitPoint(
        index=i,
        pressure_pa=float(w @ [q.pressure_pa for q in pts]),
        volume_m3=float(w @ [q.volume_m3 for q in pts]),
        u=sum(wk * q.u for wk, q in zip(w, pts)),
    )


def first_pressure_maximum(path: Path) -> LimitPoint:
    """The first local maximum of pressure along the path (the snap under pressure control)."""
    p = path.pressure_pa
    for i in range(1, len(p) - 1):
        if p[i] >= p[i - 1] and p[i] > p[i + 1]:
            return _refine(path, i, "p", max(abs(p).max(), 1e-30), _vscale(path))
    raise ConvergenceError(
        f"the path has no pressure maximum (p rises to {p.max():.6g} Pa in {len(p)} points)"
    )


def first_volume_maximum(path: Path, start: int = 0) -> LimitPoint | None:
    """The first local maximum of volume after `start` (snap under volume control), if any."""
    v = path.volume_m3
    for i in range(max(start, 1), len(v) - 1):
        if v[i] >= v[i - 1] and v[i] > v[i + 1]:
            return _refine(path, i, "v", max(abs(path.pressure_pa).max(), 1e-30), _vscale(path))
    return None


def _vscale(path: Path) -> float:
    v = path.volume_m3
    return max(float(np.ptp(v)), 1e-30)


@dataclasses.dataclass
class PostSnap:
    pressure_pa: float
    volume_m3: float
    u: np.ndarray
    energy_j: float  # int (p_c - p) dV from the limit point to here, along the path


def post_snap_state(path: Path, limit: LimitPoint) -> PostSnap:
    """Where the path, after falling below p_c, climbs back to p_c; and the energy released.

    The energy is the signed area int_Gamma (p_c - p) dV between the path Gamma and the line
    p = p_c from the limit point to that state (trapezoids; loops count with their sign), i.e.
    the drop of the enthalpy-like potential Pi - p_c V that a pressure-controlled snap releases.
    """
    p, v = path.pressure_pa, path.volume_m3
    pc = limit.pressure_pa
    i0 = limit.index
    below = False
    for j in range(i0 + 1, len(p)):
        below = below or p[j] < pc
        if below and p[j] >= pc and p[j - 1] < pc:
            f = (pc - p[j - 1]) / (p[j] - p[j - 1])
            v2 = v[j - 1] + f * (v[j] - v[j - 1])
            u2 = path.points[j - 1].u + f * (path.points[j].u - path.points[j - 1].u)
            # Path pieces: limit point -> point i0 or i0+1, ..., j-1 -> crossing.
            pp = [pc] + list(p[i0 + 1 : j]) + [pc]
            vv = [limit.volume_m3] + list(v[i0 + 1 : j]) + [v2]
            if limit.volume_m3 > v[i0 + 1]:  # refined point lies beyond point i0 + 1
                pp, vv = pp[:1] + pp[2:], vv[:1] + vv[2:]
            pp, vv = np.array(pp), np.array(vv)
            energy = float(np.sum(0.5 * ((pc - pp[1:]) + (pc - pp[:-1])) * np.diff(vv)))
            return PostSnap(pc, float(v2), u2, energy)
    raise ConvergenceError(
        f"the path does not return to p_c = {pc:.6g} Pa after the snap "
        f"(ends at p = {p[-1]:.6g} Pa, V = {v[-1]:.6g} m^3)"
    )
