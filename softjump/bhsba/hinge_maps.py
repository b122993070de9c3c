"""The spine driver's per-joint maps as plain-float lookups (`softjump.bhsba.driver`): the
actuators' elastic torque and stiffness, each face's pressure torque and its volume change.
The same formulas and tables as `analytic` and `BhsbaParams`, in scalar Python: they run once
or twice per physics step where the C kernel is not built."""

from __future__ import annotations

import bisect
import math

import numpy as np

from softjump.bhsba.params import BhsbaParams


class ScalarTorque:
    """Fast scalar dU_actuator/dtheta and its theta-derivative for one joint (the formulas of
    `analytic`, differentiated once more in closed form for the Kelvin-Voigt damping)."""

    def __init__(self, p: BhsbaParams):
        a = p.actuator
        self.n = p.n_actuators
        self.spine = p.has_spine
        self.ei = a.bending_stiffness_n_m2
        self.ea_l = a.axial_stiffness_n * p.length_m
        self.length = p.length_m

    def __call__(self, theta: float) -> float:
        return self.torque_and_stiffness(theta)[0]

    def torque_and_stiffness(self, theta: float) -> tuple[float, float]:
        """(dU/dtheta, d^2U/dtheta^2) in N m and N m/rad."""
        if not self.spine:
            k = self.n * self.ei / self.length
            return k * theta, k
        t = math.tan(0.5 * theta)
        t2 = t * t
        bend = self.ei * 2.0 * t * (1.0 + t2) / self.length
        dbend = self.ei * (1.0 + 3.0 * t2) * (1.0 + t2) / self.length
        a = abs(theta)
        if a < 1e-3:
            eps, deps, ddeps = a * a / 12.0, a / 6.0, 1.0 / 6.0
        else:
            u = 0.5 * a
            cot = 1.0 / math.tan(u)
            csc2 = 1.0 + cot * cot
            eps = 1.0 - u * cot
            deps = 0.5 * (u * csc2 - cot)  # d eps / d|theta|
            ddeps = 0.5 * csc2 * eps  # d^2 eps / dtheta^2 = csc^2(u) (1 - u cot u) / 2
        stretch = self.ea_l * eps * math.copysign(deps, theta)
        dstretch = self.ea_l * (deps * deps + eps * ddeps)
        return self.n * (bend + stretch), self.n * (dbend + dstretch)


class FaceTorque:
    """Fast scalar BhsbaParams.face_torque_nm (same tables, bilinear): one face of all actuators
    at pressure p and joint angle theta (N m). Pure Python on short lists: it runs twice per
    physics step."""

    def __init__(self, p: BhsbaParams):
        a = p.actuator
        n = p.n_actuators
        self.angles: list[float] = []
        if not p.has_spine:
            grid = list(a.free_pressure_pa or a.pressure_grid_pa)
            self.rows = [[float(v) for v in p.face_torque_nm(np.asarray(grid), 0.0)]]
        elif a.map_angles_rad:
            grid = list(a.pressure_grid_pa)
            self.angles = list(a.map_angles_rad)
            self.rows = [[n * v for v in row] for row in a.map_torque_nm]
        else:
            grid = list(a.pressure_grid_pa)
            self.rows = [[n * v for v in a.torque_grid_nm]]
        self.grid = grid
        # Rows linear in p (the analytic map: T = p A_c lever(theta)) need no pressure lookup.
        top = grid[-1]
        self.slopes: list[float] | None = [row[-1] / top for row in self.rows]
        for row, slope in zip(self.rows, self.slopes, strict=True):
            scale = max(abs(v) for v in row) or 1.0
            if grid[0] != 0.0 or any(abs(v - slope * g) > 1e-12 * scale for v, g in zip(row, grid)):
                self.slopes = None
                break

    @staticmethod
    def _interp(xs: list[float], ys: list[float], x: float) -> float:
        if x <= xs[0]:
            return ys[0]
        if x >= xs[-1]:
            return ys[-1]
        k = bisect.bisect_right(xs, x) - 1
        f = (x - xs[k]) / (xs[k + 1] - xs[k])
        return ys[k] + f * (ys[k + 1] - ys[k])

    def value_and_slope(self, pressure_pa: float, theta_rad: float) -> tuple[float, float]:
        """(torque, d torque / d theta) at (p, theta): the bilinear map is linear in theta
        inside a cell (slope 0 where theta is clamped to the table's ends)."""
        value = self(pressure_pa, theta_rad)
        if pressure_pa <= 0.0 or not self.angles:
            return value, 0.0
        if not self.angles[0] < theta_rad < self.angles[-1]:
            return value, 0.0
        j = min(max(bisect.bisect_right(self.angles, theta_rad) - 1, 0), len(self.angles) - 2)
        span = self.angles[j + 1] - self.angles[j]
        if self.slopes is not None and pressure_pa <= self.grid[-1]:
            return value, pressure_pa * (self.slopes[j + 1] - self.slopes[j]) / span
        lo = self._interp(self.grid, self.rows[j], pressure_pa)
        hi = self._interp(self.grid, self.rows[j + 1], pressure_pa)
        return value, (hi - lo) / span

    def __call__(self, pressure_pa: float, theta_rad: float) -> float:
        if pressure_pa <= 0.0:
            return 0.0
        if not self.angles:
            return self._interp(self.grid, self.rows[0], pressure_pa)
        th = min(max(theta_rad, self.angles[0]), self.angles[-1])
        j = min(max(bisect.bisect_right(self.angles, th) - 1, 0), len(self.angles) - 2)
        w = (th - self.angles[j]) / (self.angles[j + 1] - self.angles[j])
        if self.slopes is not None and pressure_pa <= self.grid[-1]:
            return pressure_pa * (self.slopes[j] + w * (self.slopes[j + 1] - self.slopes[j]))
        lo = self._interp(self.grid, self.rows[j], pressure_pa)
        hi = self._interp(self.grid, self.rows[j + 1], pressure_pa)
        return lo + w * (hi - lo)


class FaceVolume:
    """Fast scalar BhsbaParams.face_volume_change_m3: one face of all actuators (m^3), the
    actuator's `volume_curve` (the free SBA: its straight slope). Runs every supply step."""

    def __init__(self, p: BhsbaParams):
        a = p.actuator
        self.n = p.n_actuators
        self.curve = a.volume_curve if p.has_spine else None
        self.slope = a.straight_torque_nm() / a.max_pressure_pa

    def __call__(self, theta_rad: float) -> float:
        if self.curve is None:
            return self.n * self.slope * theta_rad
        return self.n * self.curve(theta_rad)
