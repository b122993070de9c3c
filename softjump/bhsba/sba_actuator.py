"""The soft bending actuator's calibrated mechanics: EI, EA, mass, the pressure torque and its
spine-held map, the chambers' volume curve, loaded from `models/bhsba/calibration/sba*.json`
(`SbaActuator.load`; the free SBA's and the spine-held actuator's loads are cached by name)."""

from __future__ import annotations

import bisect
import dataclasses
import functools
import math

import numpy as np

from softjump import calibration, validation
from softjump.bhsba import actuator_analytic

REQUIRED = (
    "bending_stiffness_n_m2",
    "axial_stiffness_n",
    "length_m",
    "section_width_m",
    "section_thickness_m",
    "mass_per_length_kg_per_m",
    "channel_volume_m3",
    "max_pressure_pa",
)


@dataclasses.dataclass(frozen=True)
class SbaActuator:
    """One soft bending actuator as the calibration file describes it (SI).

    The pressure torque of one face is T_p(p, theta) at the spine's joint angle theta (positive
    theta: bent the way that face drives), from the file's spine-held `torque_map` (analytic
    v4 or FEM) when it has one, else the straight `blocked_torque` curve at every angle. The free actuator (SBA,
    no spine) uses, for a FEM file, the torque that holds its FEM free-bending angle against its
    own EI, EI theta_free(p) / L (`free_torque_nm`); for the analytic file the blocked torque.
    """

    bending_stiffness_n_m2: float  # EI, homogenised
    axial_stiffness_n: float  # EA, homogenised (S-2's stretching term)
    length_m: float  # calibrated length L_cal
    section_width_m: float
    section_thickness_m: float
    mass_per_length_kg_per_m: float
    channel_volume_m3: float  # one face's channel over L_cal
    max_pressure_pa: float
    pressure_grid_pa: tuple[float, ...]
    torque_grid_nm: tuple[float, ...]  # blocked torque of one face, held straight
    map_angles_rad: tuple[float, ...] = ()  # torque_map grid (empty: no angle dependence)
    map_torque_nm: tuple[tuple[float, ...], ...] = ()  # [angle][pressure], pressure_grid_pa
    free_pressure_pa: tuple[float, ...] = ()  # free_bending curve
    free_angle_rad: tuple[float, ...] = ()

    @classmethod
    def load(cls, name: str = "sba") -> SbaActuator:
        """From `models/bhsba/calibration/<name>.json` (default: the shipped analytic map)."""
        return load_actuator(name)

    def pressure_torque_nm(
        self, pressure_pa: float | np.ndarray, theta_rad: float = 0.0
    ) -> np.ndarray:
        """Pressure torque of one face at joint angle theta (N m), interpolated in the map
        (bilinear; theta clamped to the map's range, the stops)."""
        if not self.map_angles_rad:
            return np.interp(pressure_pa, self.pressure_grid_pa, self.torque_grid_nm)
        return self._map(pressure_pa, theta_rad)

    def free_torque_nm(self, pressure_pa: float | np.ndarray) -> np.ndarray:
        """EI theta_free(p) / L (N m): the torque that holds the free FEM bend (SBA)."""
        if not self.free_pressure_pa:
            return self.pressure_torque_nm(pressure_pa)
        angle = np.interp(pressure_pa, self.free_pressure_pa, self.free_angle_rad)
        return self.bending_stiffness_n_m2 * angle / self.length_m

    def max_torque_nm(self) -> float:
        """Largest pressure torque of one face anywhere in the map (N m)."""
        peaks = [float(np.max(np.abs(self.torque_grid_nm)))]
        if self.map_torque_nm:
            peaks.append(float(np.max(np.abs(self.map_torque_nm))))
        if self.free_pressure_pa:
            peaks.append(float(np.max(np.abs(self.free_torque_nm(self.free_pressure_pa)))))
        return max(peaks)

    @functools.cached_property
    def _map(self) -> _MapInterpolator:
        """The bilinear table, built once per actuator (the instance's own attribute)."""
        return _MapInterpolator(self)

    def straight_torque_nm(self) -> float:
        """Blocked torque of one face at max_pressure_pa, held straight (N m)."""
        return float(np.interp(self.max_pressure_pa, self.pressure_grid_pa, self.torque_grid_nm))

    def volume_change_m3(self, theta_rad: float | np.ndarray) -> np.ndarray:
        """Change of one face's chamber volume with the spine-held angle (m^3, 0 straight).

        Virtual work (Maxwell): dV/dtheta = dT_p/dp, taken as the secant T_p(p_max, theta) /
        p_max (exact for a map linear in p, as the analytic one is; the FEM map's recorded
        volumes are not read) and integrated exactly over the map's piecewise-linear angle
        rows, so p dV/dtheta is the interpolated torque at every angle; beyond the map's angles
        the end rates continue. Without a map: the straight slope times theta.
        """
        curve = self.volume_curve
        theta = np.asarray(theta_rad, dtype=float)
        return np.reshape([curve(float(t)) for t in theta.ravel()], theta.shape)

    @functools.cached_property
    def volume_curve(self) -> _VolumeCurve:
        """`volume_change_m3` as a fast scalar function (the driver's, every supply step)."""
        slope = self.straight_torque_nm() / self.max_pressure_pa
        if not self.map_angles_rad:
            return _VolumeCurve([-1.0, 1.0], [slope, slope])
        rate = [
            float(self._map(self.max_pressure_pa, t)) / self.max_pressure_pa
            for t in self.map_angles_rad
        ]
        return _VolumeCurve(list(self.map_angles_rad), rate)


class _VolumeCurve:
    """V(theta) - V(0) whose derivative is the piecewise-linear rate through (angles, rate),
    continued linearly beyond the ends: the exact integral, pure Python for scalars."""

    def __init__(self, angles: list[float], rate: list[float]):
        self.angles, self.rate = angles, rate
        self.volume = [0.0]
        for j in range(len(angles) - 1):
            step = 0.5 * (rate[j] + rate[j + 1]) * (angles[j + 1] - angles[j])
            self.volume.append(self.volume[-1] + step)
        at_zero = self(0.0)
        self.volume = [v - at_zero for v in self.volume]

    def __call__(self, theta_rad: float) -> float:
        angles, rate, volume = self.angles, self.rate, self.volume
        if theta_rad <= angles[0]:
            return volume[0] + rate[0] * (theta_rad - angles[0])
        if theta_rad >= angles[-1]:
            return volume[-1] + rate[-1] * (theta_rad - angles[-1])
        j = min(bisect.bisect_right(angles, theta_rad) - 1, len(angles) - 2)
        x = theta_rad - angles[j]
        h = angles[j + 1] - angles[j]
        return volume[j] + rate[j] * x + 0.5 * (rate[j + 1] - rate[j]) * x * x / h


class _MapInterpolator:
    """Bilinear T_p(p, theta) on the calibrated grid, fast for scalars (one per actuator)."""

    def __init__(self, a: SbaActuator):
        self.angles = np.asarray(a.map_angles_rad)
        self.pressures = np.asarray(a.pressure_grid_pa)
        self.table = np.asarray(a.map_torque_nm)

    def __call__(self, pressure_pa, theta_rad: float):
        th = float(np.clip(theta_rad, self.angles[0], self.angles[-1]))
        j = int(np.clip(np.searchsorted(self.angles, th) - 1, 0, len(self.angles) - 2))
        w = (th - self.angles[j]) / (self.angles[j + 1] - self.angles[j])
        row = (1.0 - w) * self.table[j] + w * self.table[j + 1]
        return np.interp(pressure_pa, self.pressures, row)


@functools.lru_cache(maxsize=4)
def load_actuator(name: str) -> SbaActuator:
    cal = calibration.load(
        "bhsba", name, required=REQUIRED, required_curves=actuator_analytic.REQUIRED_CURVES
    )
    present = {k: v for k, v in actuator_analytic.OPTIONAL_CURVES.items() if k in cal.curves}
    calibration.require_curves(cal, present)
    for key in REQUIRED:  # every one is a size, a stiffness, a mass or a pressure
        if not cal.value(key) > 0.0:
            raise calibration.CalibrationError(
                f"{cal.path}: {key} = {cal.value(key)!r} must be > 0"
            )
    curve = cal.curves.get("blocked_torque")
    if not curve or "pressure_pa" not in curve or "torque_nm" not in curve:
        raise calibration.CalibrationError(f"{cal.path}: curve 'blocked_torque' missing")
    pressure = np.asarray(curve["pressure_pa"])
    if np.any(np.diff(pressure) <= 0.0) or pressure[0] != 0.0:
        raise calibration.CalibrationError(
            f"{cal.path}: blocked_torque pressures must rise from 0 Pa, got {pressure.tolist()!r}"
        )
    extra: dict = {}
    tmap = cal.curves.get("torque_map")
    if tmap:
        angles, grid, table, _ = actuator_analytic.torque_map_table(cal)
        if grid.shape != pressure.shape or not np.allclose(grid, pressure):
            raise calibration.CalibrationError(
                f"{cal.path}: torque_map must be angles x the blocked_torque pressures"
            )
        extra["map_angles_rad"] = tuple(angles.tolist())
        extra["map_torque_nm"] = tuple(tuple(r) for r in table.tolist())
    free = cal.curves.get("free_bending")
    if free and cal.source == "fem":
        if np.any(np.diff(free["pressure_pa"]) <= 0.0) or np.any(np.diff(free["angle_rad"]) < 0.0):
            raise calibration.CalibrationError(
                f"{cal.path}: free_bending must rise in pressure and angle"
            )
        extra["free_pressure_pa"] = tuple(free["pressure_pa"])
        extra["free_angle_rad"] = tuple(free["angle_rad"])
    return SbaActuator(
        **{key: cal.value(key) for key in REQUIRED},
        pressure_grid_pa=tuple(curve["pressure_pa"]),
        torque_grid_nm=tuple(curve["torque_nm"]),
        **extra,
    )


def free_actuator(name: str, length_m: float) -> SbaActuator:
    """The free SBA's calibration `name` (a FEM file's free bending curve and EI), refused at a
    length other than the one it was computed at."""
    a = load_actuator(name)
    if not math.isclose(a.length_m, length_m, rel_tol=1e-9):
        raise validation.InputError(
            f"free actuator calibration {name!r} is of a {a.length_m * 1e3:g} mm actuator, got "
            f"{length_m * 1e3:g} mm (set free_actuator_calibration=None)"
        )
    return a


@functools.lru_cache(maxsize=16)
def actuator_on_spine_of(
    name: str, length_m: float, spine_coupling: float | None = None
) -> SbaActuator:
    """The calibration's actuator on a spine of another length (the 45 mm swimmer), or with
    another spine coupling beta (a sensitivity study; None: the file's).

    An analytic file's spine map is regenerated from the inputs it records, since S-2's
    squeeze lever beta L scales with the actuator's length; a FEM map is borrowed as computed
    and has no beta to change.
    """
    a = load_actuator(name)
    cal = calibration.load("bhsba", name, required=REQUIRED)
    if spine_coupling is not None and (cal.source != "analytic" or not a.map_angles_rad):
        raise validation.InputError(
            f"a spine coupling ({spine_coupling!r}) applies to the analytic map only; "
            f"{name!r} is a {cal.source!r} file without one"
        )
    inputs = dict(cal.inputs, length_m=length_m)
    if spine_coupling is not None:
        inputs["spine_coupling"] = spine_coupling
    if cal.source != "analytic" or not a.map_angles_rad or inputs == cal.inputs:
        return a
    # The file's own grid, rebuilt by the generator's closed form with the changed inputs.
    table = actuator_analytic.spine_torque_nm(
        np.asarray(a.pressure_grid_pa)[None, :], np.asarray(a.map_angles_rad)[:, None], inputs
    )
    return dataclasses.replace(a, map_torque_nm=tuple(tuple(r) for r in table.tolist()))
