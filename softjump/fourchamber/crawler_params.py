"""Parameters of the inchworm crawler of seed 001 §5.2 beyond the actuator's (SI units).

`CrawlerParams` holds the crawler's geometry, suction, bellows, gait and numerics, each with its
seed section or stated assumption; its declared unknowns default to the fitted file's values
(`softjump fit fourchamber`), `crawler_params(fitted=False)` gives their assumptions
(`UNFITTED`). The MJCF built from them is `crawler_model`.
"""

from __future__ import annotations

import dataclasses
import math

from softjump import validation
from softjump.fourchamber import finger_model, fitted
from softjump.fourchamber.params import DEFAULT

# The crawler's declared unknowns at their assumptions (models/fourchamber/README.md "Crawler
# parameters"); the shipped defaults are the fitted file's (`fitted.values()`, `softjump fit
# fourchamber`), these are `crawler_params(fitted=False)`. Keys: the fit's unknown names.
UNFITTED = {
    # ASSUMPTION: the seed's characterised maximum (§4.2); the seed gives no arch pressure.
    "arch_pressure_pa": DEFAULT.max_pressure_pa,
    # ASSUMPTION: silicone cup on a rigid floor, the finger model's silicone friction.
    "friction_ratio": finger_model.FINGER_FRICTION[0],
    # ASSUMPTION: a vented cup lets go completely (no vacuum left in it).
    "vented_cup_residual_fraction": 0.0,
    # ASSUMPTION: a vented cup slides on its pad with the held cup's silicone friction (it stays
    # flat on the floor under its share of the weight); low values read a released cup that
    # lifts its pad and rides on its lip (README "Crawler", "the released cup").
    "vented_cup_friction_ratio": finger_model.FINGER_FRICTION[0],
    # ASSUMPTION: the bellows are free to pitch (the cup lies flat while the tip tilts).
    "bellows_pitch_stiffness_nm_per_rad": 1.0e-4,
}
# fit key -> CrawlerParams field where they differ
_FIELD_OF_KEY = {"friction_ratio": "friction", "vented_cup_friction_ratio": "vented_cup_friction"}


def _default(key: str) -> float:
    return float(fitted.values().get(key, UNFITTED[key]))


@dataclasses.dataclass(frozen=True)
class CrawlerParams:
    """Parameters of the crawler beyond the actuator's (ActuatorParams); SI units."""

    # ASSUMPTION (seed 001 §5.2 shows but does not size it): the central joint is a rigid
    # printed connector holding both actuators' inlets, 20 mm long, the actuator's 16 mm section,
    # 6 g with its two barbed fittings.
    hub_length_m: float = 0.020
    hub_mass_kg: float = 0.006
    # ASSUMPTION: suction cups of 15 mm outer diameter, vacuum acting on a 10 mm inner diameter,
    # 4 mm thick, on a rigid stem 8 mm long down from the end of the tip cap; cup + stem 2 g.
    cup_outer_radius_m: float = 0.0075
    cup_inner_radius_m: float = 0.005
    cup_thickness_m: float = 0.004
    stem_length_m: float = 0.008
    cup_mass_kg: float = 0.002
    # ASSUMPTION: the cup's rubber bellows: free to pitch (the cup lies flat on the floor while
    # the actuator tip tilts by theta_t), stiff-ish in roll, rigid in yaw (it carries the turn).
    # Fitted default (`_default`), the assumption in UNFITTED.
    bellows_pitch_stiffness_nm_per_rad: float = _default("bellows_pitch_stiffness_nm_per_rad")
    bellows_roll_stiffness_nm_per_rad: float = 0.02
    bellows_damping_nm_s_per_rad: float = 2.0e-4
    # ASSUMPTION: a small diaphragm vacuum pump, -40 kPa gauge at the cup.
    max_vacuum_pa: float = 40.0e3
    # ASSUMPTION: the vacuum line responds like the seed's pressure line (seed 001 §4.3,
    # 195 ms to setpoint, read as 95 % settling of a first-order lag).
    vacuum_response_time_s: float = DEFAULT.response_time_s
    # Cup-floor friction (UNFITTED: the finger's silicone friction 1.0; fitted default).
    friction: float = _default("friction_ratio")
    # Partial release: the vacuum fraction a vented cup keeps (suction still pressing it on the
    # floor while it slides). UNFITTED: 0, a vented cup lets go; fitted default.
    vented_cup_residual_fraction: float = _default("vented_cup_residual_fraction")
    # Friction of a released cup on the floor (UNFITTED: the held cup's; fitted default). The
    # drive blends each cup's friction from this value (vented) to `friction` (full vacuum) by
    # the vacuum it feels (`crawler_drive.CrawlerDrive`).
    vented_cup_friction: float = _default("vented_cup_friction_ratio")
    # ASSUMPTION (numerical): cup contact time constant, stiff enough that the pressed cup sinks
    # < 0.5 mm under full vacuum, and >= 2 time steps.
    cup_contact_timeconst_s: float = 0.002
    # Gait, seed 001 §5.2: one cycle ~1 s. ASSUMPTION: 0.1 s for each cup switch (steps 1, 3),
    # 0.4 s for each pressure step (2, 4), > 2x the 195 ms line response.
    cycle_s: float = 1.0
    switch_fraction: float = 0.1
    # The gait's arch pressure (seed 001 §5.2 states none): FITTED to the seed's 1.2 mm step
    # (`softjump fit fourchamber`); UNFITTED the actuator's 100 kPa maximum.
    arch_pressure_pa: float = _default("arch_pressure_pa")
    # Steering share s of the side pair (module docstring). 1: the seed's step 6 literally,
    # only chambers 1 and 4 (or 2 and 3) in step 2. A gait choice, not a physical constant.
    steer_fraction: float = 1.0
    # Numerics: 0.5 ms (half the finger's step): the adhesive cup contacts with impratio 10 go
    # unstable at 1 ms; 0.25 ms changes step length and turn per cycle by < 2 %.
    timestep_s: float = 0.0005
    # Pneumatic state and controls update every 10 ms (exact first-order step, tau = 65 ms);
    # 5 ms changes step length and turn per cycle by < 2 %.
    control_timestep_s: float = 0.01

    def __post_init__(self) -> None:
        for name in (
            "hub_length_m",
            "hub_mass_kg",
            "cup_outer_radius_m",
            "cup_inner_radius_m",
            "cup_thickness_m",
            "stem_length_m",
            "cup_mass_kg",
            "max_vacuum_pa",
            "cycle_s",
            "timestep_s",
            "control_timestep_s",
            "cup_contact_timeconst_s",
        ):
            validation.positive(name, getattr(self, name))
        validation.positive("friction", self.friction)
        validation.positive("vented_cup_friction", self.vented_cup_friction)
        validation.in_range("switch_fraction", self.switch_fraction, 0.0, 0.25)
        validation.in_range("steer_fraction", self.steer_fraction, 0.0, 1.0)
        validation.in_range(
            "vented_cup_residual_fraction", self.vented_cup_residual_fraction, 0.0, 1.0
        )
        if self.cup_inner_radius_m > self.cup_outer_radius_m:
            raise validation.InputError(
                f"cup_inner_radius_m must be <= cup_outer_radius_m, got {self.cup_inner_radius_m!r}"
            )

    @property
    def suction_area_m2(self) -> float:
        """Area the vacuum pulls on: the cup's inner disc (m^2)."""
        return math.pi * self.cup_inner_radius_m**2

    @property
    def ride_height_m(self) -> float:
        """Height of the actuators' axis above the floor when the body lies straight (m)."""
        return self.stem_length_m + self.cup_thickness_m


DEFAULT_CRAWLER = CrawlerParams()


def crawler_params(fitted: bool = True, **changes) -> CrawlerParams:
    """The crawler's parameters: fitted defaults, or (`fitted=False`) the assumptions UNFITTED."""
    base = {} if fitted else {_FIELD_OF_KEY.get(k, k): v for k, v in UNFITTED.items()}
    return CrawlerParams(**{**base, **changes})


def with_values(values: dict[str, float], params: CrawlerParams = DEFAULT_CRAWLER) -> CrawlerParams:
    """`params` with the crawler unknowns in `values` (fit keys) set."""
    return dataclasses.replace(
        params, **{_FIELD_OF_KEY.get(k, k): float(v) for k, v in values.items() if k in UNFITTED}
    )
