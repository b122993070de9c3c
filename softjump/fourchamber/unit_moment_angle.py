"""The unit's moment-angle relation under an external load, read from a calibration file.

A 3D FEM file (`unit_fem3d.json`) carries curves `moment_angle_dual_<P>kpa`: the moment per
unit M (N m) that holds a two-chamber unit at angle theta_u (rad) at chamber pressure P. The
MuJoCo hinge is a linear spring about the free angle, M = K(p) (theta_free(p) - theta_u), so
each curve gives one stiffness: the least-squares slope through the curve's points about the free
angle of the file's pressure-angle curve (which keeps the free bend the file's). Between the
curves' pressures K is interpolated linearly in p; outside them (and for one chamber, which has
no curve) K is the pressure curves' secant (blocked moment / free angle) times the ratio
K / secant of the nearest curve, so the table is continuous and every number comes from the file.
"""

from __future__ import annotations

import dataclasses
import re

import numpy as np

from softjump import units

CURVE_PATTERN = re.compile(r"^moment_angle_dual_(\d+(?:\.\d+)?)kpa$")


@dataclasses.dataclass(frozen=True)
class MomentAngleCurve:
    """One file curve: unit angles (rad, ascending) and the holding moments (N m) at a pressure."""

    pressure_pa: float
    unit_angle_rad: tuple[float, ...]
    moment_nm: tuple[float, ...]

    def angle_rad_at(self, moment_nm: float) -> float:
        """Unit angle the file's curve gives under an external moment (linear between points).

        A positive moment holds the unit back toward straight (the file's sign)."""
        m, a = np.asarray(self.moment_nm)[::-1], np.asarray(self.unit_angle_rad)[::-1]
        if not m[0] <= moment_nm <= m[-1]:
            raise ValueError(
                f"moment {moment_nm!r} N m is outside the curve's {m[0]:.4g}..{m[-1]:.4g} N m"
            )
        return float(np.interp(moment_nm, m, a))


def curves_of(calibration) -> tuple[MomentAngleCurve, ...]:
    """The file's moment-angle curves, ascending in pressure (empty if it has none)."""
    out = []
    for name, table in calibration.curves.items():
        match = CURVE_PATTERN.match(name)
        if match is None:
            continue
        angle = np.asarray(table["unit_angle_rad"], dtype=float)
        moment = np.asarray(table["moment_nm"], dtype=float)
        order = np.argsort(angle)
        angle, moment = angle[order], moment[order]
        if len(angle) < 2 or np.any(np.diff(moment) >= 0.0):
            raise ValueError(f"curve {name!r}: the moment must fall as the angle rises")
        p = units.kpa_to_pa(float(match.group(1)))  # the curve names carry kPa
        out.append(MomentAngleCurve(p, tuple(angle.tolist()), tuple(moment.tolist())))
    return tuple(sorted(out, key=lambda c: c.pressure_pa))


def fitted_stiffness_nm_per_rad(curve: MomentAngleCurve, free_angle_rad: float) -> float:
    """Least-squares K of M = K (theta_free - theta_u) over the curve's points, N m/rad."""
    lever = free_angle_rad - np.asarray(curve.unit_angle_rad)
    return float(np.sum(lever * np.asarray(curve.moment_nm)) / np.sum(lever * lever))


def hinge_angle_errors_rad(curve: MomentAngleCurve, stiffness_nm_per_rad: float, free_angle_rad):
    """The linear hinge's unit angle minus the file's at each of the curve's moments, rad."""
    moment = np.asarray(curve.moment_nm)
    hinge = free_angle_rad - moment / stiffness_nm_per_rad
    return hinge - np.asarray(curve.unit_angle_rad)


def stiffness_table_nm_per_rad(
    pressure_pa: np.ndarray,
    secant_dual_nm_per_rad: np.ndarray,
    secant_single_nm_per_rad: np.ndarray,
    curves: tuple[MomentAngleCurve, ...],
    free_angle_rad,
) -> tuple[np.ndarray, np.ndarray]:
    """Hinge stiffness per mode on `pressure_pa` (dual, single), N m/rad, from the curves.

    `free_angle_rad(p)` is the dual free unit angle of the pressure-angle curve. Dual: the
    curves' fitted K interpolated linearly in p between their pressures; elsewhere, and for one
    chamber, the secant times K / secant of the nearest curve (np.interp holds the end ratios).
    """
    p = np.asarray(pressure_pa, dtype=float)
    sec_d = np.asarray(secant_dual_nm_per_rad, dtype=float)
    p_c = np.array([c.pressure_pa for c in curves])
    k_c = np.array([fitted_stiffness_nm_per_rad(c, free_angle_rad(c.pressure_pa)) for c in curves])
    ratio_c = k_c / np.interp(p_c, p, sec_d)
    inside = (p >= p_c[0]) & (p <= p_c[-1])
    dual = np.where(inside, np.interp(p, p_c, k_c), sec_d * np.interp(p, p_c, ratio_c))
    ratio = dual / sec_d
    return dual, np.asarray(secant_single_nm_per_rad, dtype=float) * ratio
