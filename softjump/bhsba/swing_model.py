"""MJCF of the BH-SBA swing rig (seed 002 Movie S2), with Fig. S6's force plate as an option."""

from __future__ import annotations

import math

import mujoco

from softjump import mjcf
from softjump.bhsba.params import BhsbaParams
from softjump.bhsba.rig_parts import (
    CONTACT_TIMECONST_S,
    GEOM,
    SITE_SIZE_M,
    Classes,
    add_anchor,
    add_bend_motor,
    add_defaults,
    add_link_geoms,
    add_sensor,
    add_spring,
    home_angle,
    new_spec,
)
from softjump.mjcf import significant as sig
from softjump.mjcf import significant_all as sig_all

BLOCK_PROBE_RADIUS_M = 2.0e-3  # ASSUMPTION: rounded tip that presses on the force plate
BLOCK_PLATE_HALF_M = (0.02, 2.0e-3, 0.02)  # ASSUMPTION: force plate (its size does not matter)
BLOCK_PLATE_TIMECONST_S = CONTACT_TIMECONST_S  # plate contact solref (the rig's default)


def _add_force_plate(
    base: mujoco.MjsBody, p: BhsbaParams, cls: Classes, angle_rad: float, timeconst_s: float
) -> None:
    """Fig. S6's force sensor: a rigid plate parallel to the clamped link (its normal across
    it), that the swinging tip's probe meets at joint angle `angle_rad`: the force acts along
    that normal, at the lever arm (L/2) cos(angle) of seed 002 S-10. Only the probe touches it
    (the actuator boxes do not collide)."""
    tip_x = 0.5 * p.length_m * math.cos(angle_rad)
    tip_y = 0.5 * p.length_m * math.sin(angle_rad)
    plate_y = tip_y + BLOCK_PROBE_RADIUS_M + BLOCK_PLATE_HALF_M[1]
    base.add_geom(
        name="force_plate",
        default=cls.collision,
        type=GEOM.mjGEOM_BOX,
        size=sig_all(BLOCK_PLATE_HALF_M),
        pos=sig_all((tip_x, plate_y, 0.0)),
        rgba=[0.6, 0.6, 0.65, 1.0],
        group=0,
        solref=[sig(timeconst_s), 1.0],
        condim=1,  # ASSUMPTION: frictionless, a sensor of the normal force
    )


def swing_rig_spec(
    p: BhsbaParams | None = None,
    block_angle_rad: float | None = None,
    plate_timeconst_s: float = BLOCK_PLATE_TIMECONST_S,
) -> mujoco.MjSpec:
    """The seed's swing test: lower link clamped, upper link swings in the horizontal plane.

    `block_angle_rad`: Fig. S6's dynamic blocking-force test, a force plate the tip meets there
    (contact time constant `plate_timeconst_s`).
    """
    p = p or BhsbaParams()
    spec = new_spec(f"bhsba swing rig ({p.variant})", p)
    cls = add_defaults(spec, p, [0, 0, 1])
    base = spec.worldbody.add_body(name="base_link", pos=[0, 0, 0.05], childclass="bhsba")
    add_link_geoms(base, p, cls, "base", -1.0, "z", mass=False)
    add_anchor(base, p, -1.0, "anchor_base")
    base.add_camera(name="top", pos=[0, 0, 0.25], xyaxes=[1, 0, 0, 0, 1, 0])
    swing = base.add_body(name="swing_link")
    swing.add_joint(name="spine_hinge", default=cls.hinge)
    add_link_geoms(swing, p, cls, "swing", 1.0, "z", mass=True)
    add_anchor(swing, p, 1.0, "anchor_swing")
    swing.add_site(
        name="swing_tip", pos=sig_all((0.5 * p.length_m, 0, 0)), size=SITE_SIZE_M, group=4
    )
    if block_angle_rad is not None:
        swing.add_geom(
            name="swing_probe",
            default=cls.collision,
            type=GEOM.mjGEOM_SPHERE,
            size=sig_all((BLOCK_PROBE_RADIUS_M, 0, 0)),
            pos=sig_all((0.5 * p.length_m, 0, 0)),
            mass=0.0,
            solref=[sig(plate_timeconst_s), 1.0],  # MuJoCo mixes the pair's: the same on both
            condim=1,
        )
        _add_force_plate(base, p, cls, block_angle_rad, plate_timeconst_s)
    swing.add_camera(
        name="tracking",
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TARGETBODY,
        targetbody="swing_link",
        pos=[0.05, -0.2, 0.2],
    )
    if p.has_spring:
        add_spring(spec, p, "spring", "anchor_base", "anchor_swing")
    add_bend_motor(spec, cls, "spine_bend", "spine_hinge")
    add_sensor(spec, "jointpos", "joint", "spine_hinge")
    add_sensor(spec, "jointvel", "joint", "spine_hinge")
    spec.add_key(name="home", qpos=[sig(home_angle(p))])
    return spec


def swing_rig_xml(p: BhsbaParams | None = None) -> str:
    """`models/bhsba/swing_rig.xml` for parameters `p`."""
    return mjcf.tidy_xml(swing_rig_spec(p).to_xml())
