"""Physical parameters of the BH-SBA spine (and its SBA / H-SBA counterparts): one source of truth.

Seed: `../shared/seeds/002_ff9d69c7e7fbcbc5.txt` ("seed 002", the supplement). Its Tables S1 and
S2 did not survive the text extraction; Table S1 values are those quoted in issue 5, Table S2's
timing is replaced by a stated ASSUMPTION (`tasks/bhsba.py`). The soft bending actuator's
mechanics (EI, EA, mass, pressure torque) are not here: they come from
`models/bhsba/calibration/sba.json` (analytic, `softjump.bhsba.actuator_analytic`, with its
spine-held torque map; the FEM file `sba_fem.json` has the same keys, README "FEM map")
through `SbaActuator.load`.
`models/bhsba/README.md` lists every value with unit and source.
"""

from __future__ import annotations

import bisect
import dataclasses
import functools
import math

import numpy as np

from softjump import calibration, pneumatics, validation
from softjump.bhsba import actuator_analytic, fitted
from softjump.constants import ATMOSPHERIC_PRESSURE_PA

VARIANTS = ("sba", "h-sba", "bh-sba")
SUPPLY_MODELS = ("limit", "orifice")
ORIFICE_REFERENCE_DROP_PA = 30.0e3  # seed 002 Fig. S7 caption: ~3 L/min at 30 kPa
# The seed's operating point, one place for every default that uses it.
SEED_PRETENSION_M = 6.0e-3  # Delta x_I, seed 002 Fig. S6 caption (6 mm); issue 5's example
SEED_PRESSURE_PA = 20.0e3  # seed 002 Movie S1 / S2 / S4: the BH-SBA's 20 kPa
SEED_FREQUENCY_HZ = 3.2  # seed 002 Movie S1 / S4: 3.2 Hz average actuation frequency
SWIM_FREQUENCY_HZ = 2.0  # ASSUMPTION: Table S2's swimmer timing is lost
# The free SBA (no spine) bends on the FEM of its section (seed 002 section 5's Yeoh Ecoflex-50;
# `sba_fem.json`, 60 deg at 29 kPa), the spine variants on S-2's homogenised E = 35 kPa (Table
# S1), which no one section can reconcile with Movie S2 (`swing_order`, README "Swing ordering").
FREE_ACTUATOR_CALIBRATION = "sba_fem"
# The stated assumptions the fit starts from (`softjump fit bhsba`, models/bhsba/README.md "Fit"):
# every robot runs on the fitted values of models/bhsba/calibration/fit.json by default, on these
# without it or through `unfitted_params()`. The spine coupling's unfitted value is sba.json's.
UNFITTED = {
    "tube_length_m": 1.0,  # ASSUMPTION: one 1 m bench run, valve manifold to actuator
    "supply_flow_m3_per_s": 3.0e-3 / 60.0,  # seed 002 Fig. S7 caption: ~3 L/min (standard)
    "loss_factor_ratio": 0.2,  # ASSUMPTION: tan(delta) of Ecoflex near 3 Hz (Kelvin-Voigt)
    "crawler_leg_length_m": 25.0e-3,  # ASSUMPTION: feet below the belly in both rest states
    "foot_grip_friction_ratio": 0.8,  # ASSUMPTION: silicone pad, loaded backward
    "foot_slide_friction_ratio": 0.2,  # ASSUMPTION: smooth PLA dragged forward (= the floor's)
    "crawler_pretension_m": SEED_PRETENSION_M,  # Movie S4 states none: Fig. S6's 6 mm
}


def _fit(key: str) -> float:
    """The fitted value of `key` (fit.json), else its stated assumption (`UNFITTED`)."""
    return float(fitted.values().get(key, UNFITTED[key]))


# Movie S4's crawler pretension (not stated by the seed): FITTED.
CRAWLER_PRETENSION_M = _fit("crawler_pretension_m")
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
        return _load_actuator(name)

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
def _load_actuator(name: str) -> SbaActuator:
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


def _free_actuator(name: str, length_m: float) -> SbaActuator:
    """The free SBA's calibration `name` (a FEM file's free bending curve and EI), refused at a
    length other than the one it was computed at."""
    a = _load_actuator(name)
    if not math.isclose(a.length_m, length_m, rel_tol=1e-9):
        raise validation.InputError(
            f"free actuator calibration {name!r} is of a {a.length_m * 1e3:g} mm actuator, got "
            f"{length_m * 1e3:g} mm (set free_actuator_calibration=None)"
        )
    return a


@functools.lru_cache(maxsize=16)
def _actuator_on_spine_of(
    name: str, length_m: float, spine_coupling: float | None = None
) -> SbaActuator:
    """The calibration's actuator on a spine of another length (the 45 mm swimmer), or with
    another spine coupling beta (a sensitivity study; None: the file's).

    An analytic file's spine map is regenerated from the inputs it records, since S-2's
    squeeze lever beta L scales with the actuator's length; a FEM map is borrowed as computed
    and has no beta to change.
    """
    a = _load_actuator(name)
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


@dataclasses.dataclass(frozen=True)
class BhsbaParams:
    """The spine, its spring and stops, the actuators' damping, supply and numerics."""

    variant: str = "bh-sba"  # "sba": actuators alone; "h-sba": on the spine; "bh-sba": + spring
    # Geometry, seed 002 Table S1 (issue 5) and S-8 text.
    length_m: float = actuator_analytic.INPUTS["length_m"]  # L, spine = actuator length (70 mm)
    anchor_distance_m: float = 23.33e-3  # L_1, S-8 text (Table S1: 23.3 mm)
    spring_stiffness_n_per_m: float = 1.29e3  # k, Table S1, Fig. S4/S5 captions
    stop_angle_rad: float = math.radians(60.0)  # theta_s, Table S1, S-8 text
    pretension_m: float = SEED_PRETENSION_M  # Delta x_I; a user input
    n_actuators: int = 2  # seed 002 S-2 (factor 2), Fig. S1A: two pneumatic actuators
    # Masses and damping, ASSUMPTIONS.
    spine_mass_kg: float = 4.0e-3  # ASSUMPTION: two PLA links, pin, spring (Fig. S1C)
    loss_factor: float = _fit("loss_factor_ratio")  # FITTED (UNFITTED: 0.2, Ecoflex near 3 Hz)
    loss_reference_hz: float = SEED_FREQUENCY_HZ  # the frequency tan(delta) is quoted at
    stop_timeconst_s: float = 2.0e-3  # ASSUMPTION: MuJoCo limit solref, critically damped stop
    # Pneumatic supply: first-order line with a flow limit on the air mass (isothermal).
    supply_time_constant_s: float = 5.0e-3  # ASSUMPTION: solenoid valve and line lag
    # FITTED within Fig. S7's "~3 L/min" (standard air; UNFITTED: 3 L/min).
    supply_flow_m3_per_s: float = _fit("supply_flow_m3_per_s")
    # "limit": the line passes at most Q whatever the pressure drop (the shipped model);
    # "orifice": a turbulent restriction passing Q at Fig. S7's 30 kPa drop, Q sqrt(dp / 30 kPa)
    # (the caption's flow at its pressure; README "Fit", the better supply model tried).
    supply_model: str = "limit"
    tube_inner_diameter_m: float = 4.0e-3  # ASSUMPTION: 6 x 4 mm push-in PU tube (catalogue)
    tube_length_m: float = _fit("tube_length_m")  # FITTED (UNFITTED: a 1 m bench run)
    # The crawler's legs and pads (Movie S4; the legs are in the main paper, not the seed): FITTED.
    crawler_leg_length_m: float = _fit("crawler_leg_length_m")  # hip to tip, normal to the link
    foot_grip_friction: float = _fit("foot_grip_friction_ratio")  # pad loaded backward
    foot_slide_friction: float = _fit("foot_slide_friction_ratio")  # pad dragged forward
    atmospheric_pressure_pa: float = ATMOSPHERIC_PRESSURE_PA  # standard atmosphere
    # Numerics.
    timestep_s: float = 1.0e-4  # halving it changes the swing time < 1 % (tests)
    # Which actuator calibration to load: "sba" (shipped, analytic) or "sba_fem" (README).
    actuator_calibration: str = "sba"
    # The free SBA's own calibration (no spine): the FEM of the section (README "Swing
    # ordering"); None: `actuator_calibration`. The spine variants never read it.
    free_actuator_calibration: str | None = FREE_ACTUATOR_CALIBRATION
    # The analytic map's spine coupling beta; None: fit.json's (FITTED), else sba.json's (0.14).
    spine_coupling: float | None = None

    def __post_init__(self) -> None:
        if self.variant not in VARIANTS:
            raise validation.InputError(f"unknown variant {self.variant!r}; known: {VARIANTS}")
        validation.positive("length_m", self.length_m, "m")
        validation.positive("anchor_distance_m", self.anchor_distance_m, "m")
        validation.non_negative("spring_stiffness_n_per_m", self.spring_stiffness_n_per_m, "N/m")
        validation.in_range("stop_angle_rad", self.stop_angle_rad, 1e-3, math.pi - 1e-3, "rad")
        validation.finite("pretension_m", self.pretension_m, "m")
        if self.spine_coupling is not None:
            validation.in_range("spine coupling", self.spine_coupling, 0.0, 1.0, "")
            if not self.has_spine:
                raise validation.InputError(
                    f"a spine coupling ({self.spine_coupling!r}) needs a spine: the free SBA "
                    "bends without S-2's squeeze"
                )
            # Build the map now, so a FEM file (which has no beta) is refused here.
            _actuator_on_spine_of(self.actuator_calibration, self.length_m, self.spine_coupling)
        validation.positive("tube_length_m", self.tube_length_m, "m")
        if self.supply_model not in SUPPLY_MODELS:
            raise validation.InputError(
                f"unknown supply model {self.supply_model!r}; known: {SUPPLY_MODELS}"
            )
        if not self.supply_flow_m3_per_s > 0.0:  # inf: an instantaneous supply (`swing`)
            raise validation.InputError(
                f"supply_flow_m3_per_s must be > 0 m^3/s, got {self.supply_flow_m3_per_s!r}"
            )
        validation.non_negative("loss_factor", self.loss_factor, "")
        validation.positive("crawler_leg_length_m", self.crawler_leg_length_m, "m")
        validation.positive("foot_slide_friction", self.foot_slide_friction, "")
        validation.in_range(
            "foot_grip_friction", self.foot_grip_friction, self.foot_slide_friction, 10.0, ""
        )
        if self.has_spring and not 0.0 <= self.pretension_m < self.anchor_distance_m:
            raise validation.InputError(
                f"pretension must be in [0, L_1 = {self.anchor_distance_m * 1e3:g} mm) so the "
                f"spring's rest length L_1 - pretension stays positive, got "
                f"{self.pretension_m * 1e3:g} mm"
            )

    @property
    def has_spine(self) -> bool:
        return self.variant != "sba"

    @property
    def has_spring(self) -> bool:
        return self.variant == "bh-sba"

    @property
    def _coupling(self) -> float | None:
        """beta to build the map with: the override, else the fitted one (analytic map only)."""
        if self.spine_coupling is not None:
            return self.spine_coupling
        if self.actuator_calibration == "sba":
            return fitted.values().get("spine_coupling_fraction")
        return None

    @property
    def actuator(self) -> SbaActuator:
        """The calibrated actuator, its spine-held map at this spine's length (the free SBA:
        `free_actuator_calibration` where set)."""
        if not self.has_spine and self.free_actuator_calibration is not None:
            return _free_actuator(self.free_actuator_calibration, self.length_m)
        return _actuator_on_spine_of(self.actuator_calibration, self.length_m, self._coupling)

    @property
    def effective_spine_coupling(self) -> float | None:
        """beta in use: the override, else the fitted, else the analytic file's (None: FEM)."""
        if self._coupling is not None:
            return self._coupling
        cal = calibration.load("bhsba", self.actuator_calibration, required=REQUIRED)
        return cal.inputs.get("spine_coupling")

    @property
    def bending_stiffness_n_m2(self) -> float:
        return self.actuator.bending_stiffness_n_m2

    @property
    def actuator_volume_m3(self) -> float:
        """Homogenised solid volume of one actuator, b h L (S-2's V)."""
        a = self.actuator
        return a.section_width_m * a.section_thickness_m * self.length_m

    @property
    def actuator_mass_kg(self) -> float:
        return self.actuator.mass_per_length_kg_per_m * self.length_m

    @property
    def retardation_time_s(self) -> float:
        """Kelvin-Voigt retardation time tan(delta) / omega_ref (s)."""
        return self.loss_factor / (2.0 * math.pi * self.loss_reference_hz)

    @property
    def dead_volume_m3(self) -> float:
        """Air in one line's tube, pi d^2 / 4 x length (m^3), filled and vented with the face."""
        return 0.25 * math.pi * self.tube_inner_diameter_m**2 * self.tube_length_m

    @property
    def chamber_volume_m3(self) -> float:
        """Air in one face's chambers of all actuators, straight (m^3)."""
        a = self.actuator
        return self.n_actuators * a.channel_volume_m3 * self.length_m / a.length_m

    @property
    def face_volume_rate_m3_per_rad(self) -> float:
        """dV/dtheta of one face (all actuators) held straight, T_b(p_max) / p_max (virtual
        work, dV/dtheta = dT_p/dp); at other angles `face_volume_change_m3`."""
        a = self.actuator
        return self.n_actuators * a.straight_torque_nm() / a.max_pressure_pa

    def face_volume_change_m3(self, theta_rad: float | np.ndarray) -> np.ndarray:
        """Change of one face's air volume (all actuators) at joint angle theta, positive
        toward the face's own bend (m^3): the spine-held map's, or the free bend's (SBA)."""
        a = self.actuator
        if not self.has_spine:
            return (
                self.n_actuators
                * a.straight_torque_nm()
                / a.max_pressure_pa
                * np.asarray(theta_rad)
            )
        return self.n_actuators * a.volume_change_m3(theta_rad)

    def face_torque_nm(self, pressure_pa: float | np.ndarray, theta_rad: float) -> np.ndarray:
        """Pressure torque of one face of all actuators at joint angle theta (N m, positive
        toward the face's own bend): the spine-held map, or the free actuator's (SBA)."""
        a = self.actuator
        if not self.has_spine:
            return self.n_actuators * a.free_torque_nm(pressure_pa)
        return self.n_actuators * a.pressure_torque_nm(pressure_pa, theta_rad)

    def supply(self) -> pneumatics.SupplyParams:
        """One line feeding the same face of all actuators: flow limit as a pressure rate at the
        straight volume (the constant-volume reading; `driver.SpineDriver` uses the air mass)."""
        volume = self.chamber_volume_m3
        rate = (
            self.atmospheric_pressure_pa
            * self.supply_flow_m3_per_s
            / (volume + self.dead_volume_m3)
        )
        return pneumatics.SupplyParams(
            time_constant_s=self.supply_time_constant_s, max_rate_pa_per_s=rate
        )

    def scaled(self, length_m: float) -> BhsbaParams:
        """The same design at another length, L_1 / L kept (used for the 45 mm swimmer).

        The free SBA's FEM calibration is of the 70 mm actuator only: at another length the
        free SBA uses `actuator_calibration` (the analytic map rebuilt at that length)."""
        ratio = length_m / self.length_m
        return dataclasses.replace(
            self,
            length_m=length_m,
            anchor_distance_m=self.anchor_distance_m * ratio,
            free_actuator_calibration=None,
        )


def file_spine_coupling() -> float:
    """beta recorded in the shipped analytic `sba.json` (the unfitted value)."""
    return float(calibration.load("bhsba", "sba", required=REQUIRED).inputs["spine_coupling"])


def unfitted_params(**changes) -> BhsbaParams:
    """BhsbaParams on the stated assumptions (`UNFITTED`, sba.json's beta), ignoring fit.json."""
    base = {
        "tube_length_m": UNFITTED["tube_length_m"],
        "supply_flow_m3_per_s": UNFITTED["supply_flow_m3_per_s"],
        "loss_factor": UNFITTED["loss_factor_ratio"],
        "crawler_leg_length_m": UNFITTED["crawler_leg_length_m"],
        "foot_grip_friction": UNFITTED["foot_grip_friction_ratio"],
        "foot_slide_friction": UNFITTED["foot_slide_friction_ratio"],
    }
    base.update(changes)
    if base.get("variant", "bh-sba") != "sba" and base.get("actuator_calibration", "sba") == "sba":
        base.setdefault("spine_coupling", file_spine_coupling())
    return BhsbaParams(**base)


GRIPPER_PRETENSION_M = 2.0e-3  # ASSUMPTION: pneumatic mode, low enough for 90 kPa to snap it


def gripper_params(pretension_m: float = GRIPPER_PRETENSION_M) -> BhsbaParams:
    """A gripper finger: seed 002 Movie S9 (k = 9.7 N/mm, stop angle 85 deg)."""
    return BhsbaParams(
        variant="bh-sba",
        spring_stiffness_n_per_m=9.7e3,  # seed 002 Movie S9
        stop_angle_rad=math.radians(85.0),  # seed 002 Movie S9
        pretension_m=pretension_m,  # the seed's value is withheld
    )
