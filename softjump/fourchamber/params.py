"""Physical parameters of the four-chamber omnidirectional PneuNet actuator: one frozen dataclass.

Seed: `../shared/seeds/001_32330e2d4f7554c5.txt` (cited "seed 001 §x"). The section geometry and
material are defined once, in `softjump.fourchamber.unit_analytic.PneuNetSection` (the
calibration layer needs them and may not import this package); the fields below take their
defaults from it, so there is one source of truth. `models/fourchamber/README.md` lists every
value with unit and source.
"""

from __future__ import annotations

import dataclasses

from softjump import pneumatics
from softjump.fourchamber import fitted
from softjump.fourchamber.unit_analytic import DEFAULT_SECTION as _S
from softjump.fourchamber.unit_analytic import PneuNetSection


@dataclasses.dataclass(frozen=True)
class ActuatorParams:
    # Section, pitch and material: see PneuNetSection for each source.
    n_units: int = _S.n_units  # seed 001 §3 assumption (4): n = 7 effective units
    unit_length_m: float = _S.unit_length_m  # seed 001 §3.1: l = 6.5 mm
    c10_pa: float = _S.c10_pa  # seed 001 §2.2
    c20_pa: float = _S.c20_pa  # seed 001 §2.2
    influence_k: float = _S.influence_k  # seed 001 §4.2
    outer_width_m: float = _S.outer_width_m  # ASSUMPTION (Table 2 lost)
    constraint_thickness_m: float = _S.constraint_thickness_m  # seed 001 §4.1 (1 mm casting)
    # ASSUMPTION 1.5 mm (PneuNetSection); a declared unknown of `softjump fit fourchamber`
    # (held there by default): the fitted file's value when it has one.
    wall_thickness_m: float = fitted.values().get("wall_thickness_m", _S.wall_thickness_m)
    end_wall_thickness_m: float = _S.end_wall_thickness_m  # ASSUMPTION
    gap_m: float = _S.gap_m  # ASSUMPTION
    max_pressure_pa: float = _S.max_pressure_pa  # seed 001 §2.2/§4.2: range tested, 0-100 kPa
    # Body.
    # ASSUMPTION: cured silicone (Ecoflex/Dragon Skin class), not given by the seed.
    density_kg_m3: float = 1.07e3
    # ASSUMPTION: the connector unit at the base (seed 001 §3: "owing to the connector in the first
    # unit, n = 7") is a rigid cap of one unit pitch; it does not bend.
    connector_length_m: float = 6.5e-3
    # ASSUMPTION: a silicone fingertip cap (seed 001 §5.1 "fully compliant fingertip").
    tip_length_m: float = 6.0e-3
    # Dynamics of the finger in MuJoCo.
    # ASSUMPTION: viscous loss of one unit's bending, as a damping ratio of its first mode;
    # silicone actuators settle without visible ringing (seed 001 Fig. 15 step tests).
    damping_ratio: float = 0.7
    # Pneumatics, seed 001 §4.3: 0 -> setpoint in 195 ms on average over 40-100 kPa (read as
    # 95 % settling of a first-order lag); hysteresis ~3 % single-chamber, 5 % dual-chamber of the
    # full-scale bend over a 0-100-0 kPa loop.
    response_time_s: float = 0.195
    hysteresis_single: float = 0.03
    hysteresis_dual: float = 0.05

    def __post_init__(self) -> None:
        self.section().check()

    def section(self) -> PneuNetSection:
        """The calibration layer's section object for these parameters."""
        names = {f.name for f in dataclasses.fields(PneuNetSection)}
        return PneuNetSection(**{k: v for k, v in dataclasses.asdict(self).items() if k in names})

    @property
    def chamber_width_m(self) -> float:
        return self.section().chamber_width_m

    @property
    def bending_length_m(self) -> float:
        """Length of the n bending units, m."""
        return self.n_units * self.unit_length_m

    @property
    def total_length_m(self) -> float:
        """Connector + bending units + tip, m."""
        return self.connector_length_m + self.bending_length_m + self.tip_length_m

    def solid_area_m2(self) -> float:
        """Area of silicone in a section through a chamber (walls + cruciform), m^2."""
        a = self.chamber_width_m
        return self.outer_width_m**2 - 4.0 * a * a

    def unit_mass_kg(self) -> float:
        """Mass of one unit: the section's walls over the chamber, two end walls, m solid."""
        wall_length = self.unit_length_m - self.gap_m
        face = self.outer_width_m**2
        solid = self.solid_area_m2() * (wall_length - 2 * self.end_wall_thickness_m)
        solid += face * 2 * self.end_wall_thickness_m
        # The gap keeps the cruciform only (it joins the units).
        t = self.constraint_thickness_m
        solid += (2 * self.outer_width_m * t - t * t) * self.gap_m
        return self.density_kg_m3 * solid

    def supply(self, hysteresis: bool = True, dynamics: bool = True) -> pneumatics.SupplyParams:
        """The line's dynamics (95 % in 195 ms, or ideal); its `hysteresis_pa` is always 0.

        Hysteresis depends on the chamber mode (3 % / 5 %), so `supply.ChamberSupply` applies it
        after the line (`hysteresis_half_width_pa`); `hysteresis` is accepted for symmetry.
        """
        tau = pneumatics.time_constant_for_response(self.response_time_s) if dynamics else 0.0
        return pneumatics.SupplyParams(time_constant_s=tau)

    def hysteresis_half_width_pa(self, mode: str) -> float:
        """Play-operator half-width giving the seed's loop width for 'single' or 'dual' (Pa).

        A play of half-width h shifts the felt pressure by -h on inflation and +h on deflation,
        so the loop is about 2 h / p_max of full scale wide: h = fraction * p_max / 2.
        """
        fraction = {"single": self.hysteresis_single, "dual": self.hysteresis_dual}[mode]
        return 0.5 * fraction * self.max_pressure_pa


DEFAULT = ActuatorParams()
