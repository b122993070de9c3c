"""Physical parameters of the BH-SBA spine (and its SBA / H-SBA counterparts): one source of truth.

Seed: `../shared/seeds/002_ff9d69c7e7fbcbc5.txt` ("seed 002", the supplement). Its Tables S1 and
S2 did not survive the text extraction; Table S1 values are those quoted in issue 5, Table S2's
timing is replaced by a stated ASSUMPTION (`tasks/bhsba.py`). The soft bending actuator's
mechanics (EI, EA, mass, pressure torque) are not here: they come from
`models/bhsba/calibration/sba.json` (analytic, `softjump.bhsba.actuator_analytic`, with its
spine-held torque map; the FEM file `sba_fem.json` has the same keys, README "FEM map")
through `SbaActuator.load` (`softjump.bhsba.sba_actuator`).
`models/bhsba/README.md` lists every value with unit and source.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from softjump import calibration, pneumatics, validation
from softjump.bhsba import actuator_analytic, fitted
from softjump.bhsba.sba_actuator import (
    REQUIRED,
    SbaActuator,
    actuator_on_spine_of,
    free_actuator,
)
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
    "crawler_leg_length_m": 26.0e-3,  # ASSUMPTION: the shortest legs whose feet alone carry the
    # standing crawler in both rest states (measured in MuJoCo, README "Hinge friction")
    "foot_grip_friction_ratio": 0.8,  # ASSUMPTION: silicone pad, loaded backward
    "foot_slide_friction_ratio": 0.2,  # ASSUMPTION: smooth PLA dragged forward (= the floor's)
    "crawler_pretension_m": SEED_PRETENSION_M,  # Movie S4 states none: Fig. S6's 6 mm
}


def _fit(key: str) -> float:
    """The fitted value of `key` (fit.json), else its stated assumption (`UNFITTED`)."""
    return float(fitted.values().get(key, UNFITTED[key]))


# Movie S4's crawler pretension (not stated by the seed): FITTED.
CRAWLER_PRETENSION_M = _fit("crawler_pretension_m")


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
    # Coulomb friction torque of the spine's pin joint and the linkages' sliding contacts
    # (Fig. S1C), spine variants only (MuJoCo `frictionloss`). Seed 002 S-2 assumes "free
    # rotation of the center joint": 0. Evaluated as the H-SBA crawler's missing threshold and
    # not adopted: the seed's snap statements leave at most ~1 mN m (README "Hinge friction").
    spine_friction_torque_nm: float = 0.0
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
        validation.non_negative("spine_friction_torque_nm", self.spine_friction_torque_nm, "N m")
        if self.spine_friction_torque_nm > 0.0 and not self.has_spine:
            raise validation.InputError(
                f"a spine friction ({self.spine_friction_torque_nm!r} N m) needs a spine: the "
                "free SBA has no pin joint"
            )
        if self.spine_coupling is not None:
            validation.in_range("spine coupling", self.spine_coupling, 0.0, 1.0, "")
            if not self.has_spine:
                raise validation.InputError(
                    f"a spine coupling ({self.spine_coupling!r}) needs a spine: the free SBA "
                    "bends without S-2's squeeze"
                )
            # Build the map now, so a FEM file (which has no beta) is refused here.
            actuator_on_spine_of(self.actuator_calibration, self.length_m, self.spine_coupling)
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
            return free_actuator(self.free_actuator_calibration, self.length_m)
        return actuator_on_spine_of(self.actuator_calibration, self.length_m, self._coupling)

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
