"""MJCF of the BH-SBA crawler: the actuator as its body, on four legs (three kinds of feet)."""

from __future__ import annotations

import math

import mujoco

from softjump import mjcf, validation
from softjump.bhsba import compliant_legs
from softjump.bhsba.params import BhsbaParams
from softjump.bhsba.rig_parts import (
    CONTACT_TIMECONST_S,
    GEOM,
    SITE_SIZE_M,
    add_anchor,
    add_bend_motor,
    add_defaults,
    add_link_geoms,
    add_sensor,
    add_spring,
    geom_friction,
    home_angle,
    new_spec,
)
from softjump.constants import GRAVITY_M_PER_S2
from softjump.mjcf import significant as sig
from softjump.mjcf import significant_all as sig_all

# Crawler, ASSUMPTIONS (the seed's legs, Fig. 4 of the main paper, are not in the supplement).
CRAWLER_MASS_KG = 45.0e-3  # seed 002 Movie S4: 45 g
CRAWLER_WIDTH_M = 60.0e-3  # seed 002 Movie S4: 6 cm wide (feet at the outer edge)
CRAWLER_LEG_RADIUS_M = 2.0e-3  # ASSUMPTION: leg capsule radius (rounded tip)
LEG_RAKE_RAD = math.radians(20.0)  # ASSUMPTION: legs raked backward (feet="rigid" only)
# Directional feet (default), ASSUMPTION: each leg ends in a pad that grips when loaded backward
# and slides when dragged forward (the ratchet a raked leg or a scaled pad makes), as a Coulomb
# friction coefficient chosen by the direction of the pad's tangential load
# (`crawl.DirectionalFeet`). The leg length and the pads' two frictions are FITTED
# (`BhsbaParams.crawler_leg_length_m`, `foot_grip_friction`, `foot_slide_friction`; their
# unfitted values, the ratchet option's silicone toe and smooth heel, in `params.UNFITTED`).
FEET = ("directional", "rigid", "ratchet", *compliant_legs.KINDS)
# Feet that carry the directional pads (`crawl.DirectionalFeet`): the default and the compliant
# legs (`compliant_legs`, issue 13), whose pad geoms keep the legs' names.
PADDED_FEET = ("directional", *compliant_legs.KINDS)
CRAWLER_LEGS = ("rear_leg_left", "rear_leg_right", "front_leg_left", "front_leg_right")
# Ratchet (pawl) feet, ASSUMPTIONS: a stated mechanism standing in for the seed's legs.
TOE_LENGTH_M = 6.0e-3  # pawl toe, hinge to tip
TOE_ANGLE_RAD = math.radians(20.0)  # raked back from the leg; < atan(TOE_FRICTION): self-locks
TOE_RADIUS_M = 1.0e-3
TOE_MASS_KG = 0.3e-3
TOE_FRICTION = 0.8  # ASSUMPTION: silicone rubber toe tip on a bench
HEEL_FRICTION = 0.2  # ASSUMPTION: smooth PLA heel (leg tip) on a bench; also the floor's value
TOE_FOLD_RAD = 1.2  # rad: the toe folds back until the heel takes the load (~60 deg)
TOE_PRELOAD_RAD = 3.0  # rad: spring wound this far past the stop: nearly constant torque
TOE_DAMPING = 1.0e-6  # N m s / rad, ASSUMPTION: light hinge damping (numerics)


def crawler_leg_mass_kg(p: BhsbaParams) -> float:
    """Mass of one leg: 45 g (Movie S4) less the actuators and spine, shared by four legs."""
    spine = p.spine_mass_kg if p.has_spine else 0.0
    return max(CRAWLER_MASS_KG - p.n_actuators * p.actuator_mass_kg - spine, 1.0e-3) / 4.0


def toe_preload_nm(p: BhsbaParams) -> float:
    """Spring torque holding a ratchet toe on its stop: twice the static weight's folding torque.

    Each toe carries a quarter of the weight N = m g / 4 at its tip, a = s sin(alpha) behind the
    hinge, which folds it with N a; the preload 2 N a keeps it standing at rest, and it folds
    when dragged forward once mu N s cos(alpha) + N a > 2 N a, i.e. under friction alone
    (mu s cos(alpha) = 4.5 mm > a = 2.1 mm at N = m g / 4).
    """
    del p
    weight = CRAWLER_MASS_KG * GRAVITY_M_PER_S2 / 4.0
    return 2.0 * weight * TOE_LENGTH_M * math.sin(TOE_ANGLE_RAD)


def _add_ratchet_foot(link: mujoco.MjsBody, p: BhsbaParams, name: str, pos: list[float]) -> None:
    """A pawl foot: toe hinged at the leg tip, raked back, stop at 0, folds back when dragged."""
    s, alpha = TOE_LENGTH_M, TOE_ANGLE_RAD
    k = toe_preload_nm(p) / TOE_PRELOAD_RAD
    foot = link.add_body(name=f"{name}_foot", pos=pos)
    foot.add_joint(
        name=f"{name}_toe",
        type=mujoco.mjtJoint.mjJNT_HINGE,
        axis=[0, 1, 0],
        range=[0.0, sig(TOE_FOLD_RAD)],
        stiffness=[sig(k), 0.0, 0.0],
        springref=sig(-TOE_PRELOAD_RAD),
        damping=[sig(TOE_DAMPING), 0.0, 0.0],
        solref_limit=[sig(CONTACT_TIMECONST_S), 1.0],
    )
    foot.add_geom(
        name=f"{name}_toe",
        type=GEOM.mjGEOM_CAPSULE,
        size=[sig(TOE_RADIUS_M), 0, 0],
        fromto=[0, 0, 0] + sig_all((-s * math.sin(alpha), 0, -s * math.cos(alpha))),
        mass=sig(TOE_MASS_KG),
        friction=geom_friction(TOE_FRICTION),
        material="bhsba_spring",
    )


def crawler_spec(
    p: BhsbaParams | None = None,
    leg_rake_rad: float | None = None,
    feet: str = "directional",
    leg_compliance: compliant_legs.LegCompliance | None = None,
) -> mujoco.MjSpec:
    """The crawler: the actuator as the body, bending in the sagittal plane, four legs.

    `feet="directional"` (default): legs normal to the links, their tips carrying the slide
    friction `p.foot_slide_friction`; `crawl.DirectionalFeet` raises a tip to
    `p.foot_grip_friction` while its load points backward (anchoring pads, README "Crawler").
    `feet="rigid"`: rigid legs raked back by `leg_rake_rad` (tips behind the hips), one
    friction everywhere; by fore-aft symmetry unraked rigid legs cannot travel.
    `feet="ratchet"` (evaluated, not adopted: README): legs normal to the links, each ending in
    a pawl toe (`_add_ratchet_foot`) that jams on its stop when pushed back (alpha < atan mu)
    and folds onto a smooth heel when dragged forward.
    `feet="hinged"` / `"sprung"`: directional pads on compliant legs (`compliant_legs`; the
    spring and damper from `leg_compliance`, default `compliant_legs.default_compliance`).
    """
    p = p or BhsbaParams()
    if feet not in FEET:
        raise validation.InputError(f"feet must be one of {FEET}, got {feet!r}")
    compliant = feet in compliant_legs.KINDS
    if compliant:
        leg_compliance = leg_compliance or compliant_legs.default_compliance(feet)
        if leg_compliance.kind != feet:
            raise validation.InputError(
                f"feet {feet!r} need a {feet!r} leg compliance, got {leg_compliance.kind!r}"
            )
    if leg_rake_rad is None:
        leg_rake_rad = LEG_RAKE_RAD if feet == "rigid" else 0.0
    ratchet = feet == "ratchet"
    leg_m = crawler_leg_mass_kg(p) - (TOE_MASS_KG if ratchet else 0.0)
    half_w = 0.5 * CRAWLER_WIDTH_M - 2.0e-3
    leg_l = p.crawler_leg_length_m
    z0 = leg_l * math.cos(leg_rake_rad) + 0.002
    if ratchet:
        z0 += TOE_LENGTH_M * math.cos(TOE_ANGLE_RAD) + TOE_RADIUS_M - 0.002
    theta0 = home_angle(p)
    quat_rear = sig_all((math.cos(-theta0 / 4), 0, math.sin(-theta0 / 4), 0))
    height = sig(z0 + 0.5 * 0.5 * p.length_m * abs(math.sin(theta0 / 2)))

    spec = new_spec(f"bhsba crawler ({p.variant})", p)
    cls = add_defaults(spec, p, [0, 1, 0])

    def legs(body: mujoco.MjsBody, link: str, sign: float) -> None:
        x = sign * 0.5 * p.length_m
        tip_x = x - leg_l * math.sin(leg_rake_rad)
        tip_z = -leg_l * math.cos(leg_rake_rad)
        for side, y in (("left", half_w), ("right", -half_w)):
            if compliant:
                compliant_legs.add_leg(
                    body,
                    cls,
                    f"{link}_leg_{side}",
                    (x, y, 0.0),
                    leg_l,
                    CRAWLER_LEG_RADIUS_M,
                    leg_m,
                    geom_friction(p.foot_slide_friction),
                    leg_compliance,
                    CRAWLER_MASS_KG,
                )
                continue
            leg = body.add_geom(
                name=f"{link}_leg_{side}",
                default=cls.main,
                type=GEOM.mjGEOM_CAPSULE,
                size=[CRAWLER_LEG_RADIUS_M, 0, 0],
                fromto=sig_all((x, y, 0, tip_x, y, tip_z)),
                mass=sig(leg_m),
                material="bhsba_spine",
            )
            if ratchet:
                leg.friction = geom_friction(HEEL_FRICTION)
                _add_ratchet_foot(body, p, f"{link}_{side}", sig_all((tip_x, y, tip_z)))
            elif feet == "directional":
                leg.friction = geom_friction(p.foot_slide_friction)
        body.add_geom(
            name=f"{link}_bar",
            default=cls.visual,
            type=GEOM.mjGEOM_CAPSULE,
            size=[0.002, 0, 0],
            fromto=sig_all((x, -half_w, 0, x, half_w, 0)),
            material="bhsba_spine",
        )

    rear = spec.worldbody.add_body(
        name="rear_link", pos=[0, 0, height], quat=quat_rear, childclass="bhsba"
    )
    rear.add_freejoint(name="root")
    add_link_geoms(rear, p, cls, "rear", -1.0, "y", mass=True, collide=True)
    legs(rear, "rear", -1.0)
    add_anchor(rear, p, -1.0, "anchor_rear")
    rear.add_site(name="centroid", size=SITE_SIZE_M, group=4)
    rear.add_camera(
        name="tracking",
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
        pos=[0.05, -0.35, 0.12],
        xyaxes=[1, 0, 0, 0, 0.33, 1],
    )
    front = rear.add_body(name="front_link")
    front.add_joint(name="spine_hinge", default=cls.hinge)
    add_link_geoms(front, p, cls, "front", 1.0, "y", mass=True, collide=True)
    legs(front, "front", 1.0)
    add_anchor(front, p, 1.0, "anchor_front")
    if p.has_spring:
        add_spring(spec, p, "spring", "anchor_rear", "anchor_front")
    add_bend_motor(spec, cls, "spine_bend", "spine_hinge")
    add_sensor(spec, "framepos", "site", "centroid")
    add_sensor(spec, "framelinvel", "site", "centroid")
    add_sensor(spec, "jointpos", "joint", "spine_hinge")
    toes = [0.0, 0.0] if (ratchet or compliant) else []
    spec.add_key(name="home", qpos=[0, 0, height, *quat_rear, *toes, sig(theta0), *toes])
    return spec


def crawler_xml(
    p: BhsbaParams | None = None,
    leg_rake_rad: float | None = None,
    feet: str = "directional",
    leg_compliance: compliant_legs.LegCompliance | None = None,
) -> str:
    """`models/bhsba/crawler.xml` for parameters `p` (options as `crawler_spec`)."""
    return mjcf.tidy_xml(crawler_spec(p, leg_rake_rad, feet, leg_compliance).to_xml())
