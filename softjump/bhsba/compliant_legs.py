"""Compliant crawler legs that store and return the snap's energy (issue 13; README "Crawler").

Two stated mechanisms, each a spring and a damper from parameters (`LegCompliance`):
- `feet="hinged"`: each leg on a hinge at its hip about the pitch axis, a torsional spring
  holding it normal to its link (a flexible silicone or thin PLA leg bending fore and aft,
  lumped at its root: k = EI / l).
- `feet="sprung"`: each leg rigid, its tip a foot pad on a slide along the leg, an axial
  spring under it (a compliant silicone foot pad).
The contact geom keeps the leg's name (`crawler_model.CRAWLER_LEGS`), so the directional pads
(`crawl.DirectionalFeet`) act on it as on the rigid legs.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco

from softjump import validation
from softjump.constants import GRAVITY_M_PER_S2
from softjump.mjcf import significant as sig
from softjump.mjcf import significant_all as sig_all

KINDS = ("hinged", "sprung")
FOOT_PAD_MASS_KG = 0.3e-3  # ASSUMPTION: the sprung foot pad (silicone, ~0.3 cm^3)
HINGE_RANGE_RAD = math.radians(80.0)  # ASSUMPTION: the leg folds at most 80 deg (no flip)
# Bounds of the declared unknowns (reasoning in `stiffness_bounds`).
HINGE_STIFFNESS_BOUNDS_NM_PER_RAD = (2.0e-3, 0.2)
SLIDE_STIFFNESS_BOUNDS_N_PER_M = (25.0, 1000.0)
DAMPING_RATIO_BOUNDS = (0.02, 1.0)


@dataclasses.dataclass(frozen=True)
class LegCompliance:
    """One leg's spring (N m/rad hinged, N/m sprung) and its damping ratio (-).

    The damping ratio is that of the leg's own mode (hinged: the leg's inertia about its hip;
    sprung: a quarter of the crawler's mass on the pad), c = 2 zeta sqrt(k m_eff).
    """

    kind: str = "hinged"
    stiffness: float = 0.02
    damping_ratio: float = 0.1
    travel_m: float = 4.0e-3  # sprung: the pad's compression range (ASSUMPTION)

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise validation.InputError(
                f"leg compliance kind must be one of {KINDS}, got {self.kind!r}"
            )
        validation.positive("leg stiffness", self.stiffness, "N m/rad or N/m")
        validation.in_range("leg damping ratio", self.damping_ratio, 0.0, 5.0, "")
        validation.positive("pad travel", self.travel_m, "m")


def stiffness_bounds(kind: str) -> tuple[float, float]:
    """Physical bounds of a leg's stiffness (SI), from the crawler's own loads.

    Hinged: a quarter of the 45 g weight gripping with mu ~0.6 at the 15-35 mm leg tip loads
    the hip with ~1-3 mN m; 2e-3 N m/rad lets the leg fold ~1 rad under it (a soft silicone
    leg, E ~ 0.1-0.5 MPa at 4 mm diameter: EI / l ~ 1e-4-1e-3, which could not stand), 0.2 N m/rad
    folds it ~0.01 rad (a 4 mm PLA leg, EI / l ~ 1.3 N m/rad, is rigid beyond that).
    Sprung: a quarter of the weight, 0.11 N, compresses the pad 4.4 mm at 25 N/m (the pad's
    travel) and 0.11 mm at 1000 N/m (a stiff pad, nearly the rigid leg).
    """
    return HINGE_STIFFNESS_BOUNDS_NM_PER_RAD if kind == "hinged" else SLIDE_STIFFNESS_BOUNDS_N_PER_M


def add_leg(
    link: mujoco.MjsBody,
    cls,
    name: str,
    hip: tuple[float, float, float],
    length_m: float,
    radius_m: float,
    mass_kg: float,
    friction: list[float],
    c: LegCompliance,
    crawler_mass_kg: float,
) -> None:
    """Add one compliant leg `name` (the pad geom) to `link` at `hip`, normal to the link."""
    x, y, z = hip
    if c.kind == "hinged":
        leg = link.add_body(name=f"{name}_body", pos=sig_all((x, y, z)))
        inertia = mass_kg * length_m**2 / 3.0  # about the hip
        _sprung_joint(
            leg,
            f"{name}_hinge",
            mujoco.mjtJoint.mjJNT_HINGE,
            [0, 1, 0],
            (-HINGE_RANGE_RAD, HINGE_RANGE_RAD),
            c,
            inertia,
        )
        leg.add_geom(
            name=name,
            default=cls.main,
            type=mujoco.mjtGeom.mjGEOM_CAPSULE,
            size=[radius_m, 0, 0],
            fromto=sig_all((0, 0, 0, 0, 0, -length_m)),
            mass=sig(mass_kg),
            friction=friction,
            material="bhsba_spine",
        )
        return
    # Sprung: a rigid (visual) leg, a pad on a slide at its tip.
    link.add_geom(
        name=f"{name}_shank",
        default=cls.visual,
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        size=[radius_m, 0, 0],
        fromto=sig_all((x, y, z, x, y, z - length_m)),
        mass=sig(max(mass_kg - FOOT_PAD_MASS_KG, 1e-5)),
        material="bhsba_spine",
    )
    foot = link.add_body(name=f"{name}_body", pos=sig_all((x, y, z - length_m)))
    _sprung_joint(
        foot,
        f"{name}_slide",
        mujoco.mjtJoint.mjJNT_SLIDE,
        [0, 0, 1],
        (-0.5 * c.travel_m, c.travel_m),
        c,
        0.25 * crawler_mass_kg,
    )  # a quarter carried
    foot.add_geom(
        name=name,
        default=cls.main,
        type=mujoco.mjtGeom.mjGEOM_SPHERE,
        size=[radius_m, 0, 0],
        mass=sig(FOOT_PAD_MASS_KG),
        friction=friction,
        material="bhsba_spring",
    )


def _sprung_joint(body, name: str, kind, axis, range_, c: LegCompliance, inertia: float) -> None:
    """A joint with the compliance's spring and a damper at its damping ratio about `inertia`
    (kg m^2 for the hinge, kg for the slide): c = 2 zeta sqrt(k I)."""
    damping = 2.0 * c.damping_ratio * math.sqrt(c.stiffness * inertia)
    body.add_joint(
        name=name,
        type=kind,
        axis=axis,
        range=sig_all(range_),
        stiffness=[sig(c.stiffness), 0.0, 0.0],
        damping=[sig(damping), 0.0, 0.0],
    )


def static_sag(c: LegCompliance, crawler_mass_kg: float, leg_length_m: float) -> float:
    """Sprung: the pad's static compression under a quarter of the weight (m); hinged: the hip
    torque of a quarter weight gripping at mu = 1 over the stiffness (rad)."""
    weight = 0.25 * crawler_mass_kg * GRAVITY_M_PER_S2
    if c.kind == "sprung":
        return weight / c.stiffness
    return weight * leg_length_m / c.stiffness


def default_compliance(kind: str) -> LegCompliance:
    """The compliance a `feet=kind` crawler gets when none is given (mid-range, log)."""
    low, high = stiffness_bounds(kind)
    return LegCompliance(kind=kind, stiffness=sig(math.sqrt(low * high)), damping_ratio=0.1)
