"""MJCF of the BH-SBA gripper (seed 002 Movie S9): two fingers on a lifting palm, an object."""

from __future__ import annotations

import dataclasses
import math

import mujoco

from softjump import mjcf
from softjump.bhsba.params import BhsbaParams, gripper_params
from softjump.bhsba.rig_parts import (
    CONTACT_TIMECONST_S,
    GEOM,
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
from softjump.mjcf import significant as sig
from softjump.mjcf import significant_all as sig_all

# Gripper, ASSUMPTIONS on the rig (seed 002 Movie S9 gives k, stop angle and 90 kPa).
GRIPPER_FINGER_GAP_M = 80.0e-3  # ASSUMPTION: palm width between the finger roots
GRIPPER_FRICTION = 0.8  # ASSUMPTION: silicone finger on the object
GRIPPER_LIFT_RANGE_M = 0.1  # ASSUMPTION: stroke of the lifting stage
GRIPPER_LIFT_KP_N_PER_M = 500.0  # ASSUMPTION: stiff position servo of the stage


@dataclasses.dataclass(frozen=True)
class GraspObject:
    """A light object for the pneumatic grasp (ASSUMPTION: an egg-sized ball, seed Movie S9)."""

    radius_m: float = 22.0e-3
    mass_kg: float = 57.0e-3  # a fresh egg, about 57 g


def gripper_spec(p: BhsbaParams | None = None, obj: GraspObject = GraspObject()) -> mujoco.MjSpec:
    """Two BH-SBA fingers hanging from a palm on a vertical slide; an object on the floor."""
    p = p or gripper_params()
    spec = new_spec("bhsba gripper", p)
    cls = add_defaults(spec, p, [0, 1, 0], friction=GRIPPER_FRICTION)
    lift = spec.add_default("lift", cls.main)
    lift.actuator.set_to_position(kp=sig(GRIPPER_LIFT_KP_N_PER_M))
    lift.actuator.ctrlrange = [0.0, sig(GRIPPER_LIFT_RANGE_M)]

    palm_z = p.length_m + 0.3 * obj.radius_m  # fingertips below the object's equator
    palm = spec.worldbody.add_body(name="palm", pos=[0, 0, sig(palm_z)], childclass="bhsba")
    palm.add_joint(
        name="lift", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1], damping=[20.0, 0.0, 0.0]
    )
    palm.add_geom(
        name="palm_plate",
        default=cls.main,
        type=GEOM.mjGEOM_BOX,
        size=sig_all((0.5 * GRIPPER_FINGER_GAP_M + 0.01, 0.02, 0.004)),
        mass=0.05,
        material="bhsba_spine",
    )
    palm.add_camera(
        name="tracking",
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
        pos=[0, -0.35, 0],
        xyaxes=[1, 0, 0, 0, 0, 1],
    )
    for name, sign in (("left", 1.0), ("right", -1.0)):
        # Finger frame: x down the finger (toward -z world), hinge axis so +theta closes.
        root = palm.add_body(
            name=f"{name}_root",
            pos=sig_all((sign * 0.5 * GRIPPER_FINGER_GAP_M, 0, -0.5 * p.length_m)),
            quat=sig_all((math.sqrt(0.5), 0, math.sqrt(0.5), 0)),  # x -> -z
        )
        add_link_geoms(root, p, cls, f"{name}_base", -1.0, "y", mass=True)
        add_anchor(root, p, -1.0, f"anchor_{name}_base")
        finger = root.add_body(name=f"{name}_finger")
        finger.add_joint(name=f"{name}_hinge", default=cls.hinge, axis=[0, sign, 0])
        add_link_geoms(finger, p, cls, f"{name}_tip", 1.0, "y", mass=True)
        add_anchor(finger, p, 1.0, f"anchor_{name}_tip")
        finger.add_geom(
            name=f"{name}_pad",
            default=cls.main,
            type=GEOM.mjGEOM_CAPSULE,
            size=[0.006, 0, 0],
            fromto=sig_all((0.05 * p.length_m, 0, 0, 0.5 * p.length_m, 0, 0)),
            mass=0.001,
        )
    ball = spec.worldbody.add_body(name="object", pos=[0, 0, sig(obj.radius_m)])
    ball.add_freejoint(name="object_root")
    ball.add_geom(
        name="object",
        type=GEOM.mjGEOM_SPHERE,
        size=[sig(obj.radius_m), 0, 0],
        mass=sig(obj.mass_kg),
        friction=geom_friction(GRIPPER_FRICTION),
        solref=[sig(CONTACT_TIMECONST_S), 1.0],  # as the fingers': MuJoCo mixes a pair's
        material="bhsba_actuator",
    )
    if p.has_spring:
        for name in ("left", "right"):
            add_spring(spec, p, f"{name}_spring", f"anchor_{name}_base", f"anchor_{name}_tip")
    add_bend_motor(spec, cls, "left_bend", "left_hinge")
    add_bend_motor(spec, cls, "right_bend", "right_hinge")
    spec.add_actuator(name="lift", default=lift, target="lift", trntype=mujoco.mjtTrn.mjTRN_JOINT)
    add_sensor(spec, "framepos", "body", "object")
    add_sensor(spec, "jointpos", "joint", "left_hinge")
    add_sensor(spec, "jointpos", "joint", "right_hinge")
    theta0 = sig(home_angle(p))
    spec.add_key(name="home", qpos=[0, theta0, theta0, 0, 0, sig(obj.radius_m), 1, 0, 0, 0])
    return spec


def gripper_xml(p: BhsbaParams | None = None, obj: GraspObject = GraspObject()) -> str:
    """`models/bhsba/gripper.xml` for parameters `p` (gripper fingers if None)."""
    return mjcf.tidy_xml(gripper_spec(p, obj).to_xml())
