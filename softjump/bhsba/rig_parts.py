"""The MJCF building blocks every BH-SBA rig shares, built with MjSpec from `BhsbaParams`.

Every rig uses the same pseudo-rigid-body reading of the seed's model (seed 002 S-2): two rigid
links of L/2 on a revolute centre joint (`*_hinge`), each carrying half of the actuators' and the
spine's mass. With the spine (H-SBA, BH-SBA) the joint has stops at +-theta_s, critically damped
so they do not bounce (the seed's FEM put damping on its stops, section 5). The BH-SBA's spring
is a spatial tendon between anchor sites on the spine axis L_1/2 from the joint, stiffness k and
rest length L_1 - Delta x_I, which gives exactly S-2's extension Delta x_I - L_1 (1 - cos(theta/2)).
The actuators' elasticity (S-2's bending and stretching energy, nonlinear in theta) and the
pressure torque act through `softjump.bhsba.driver.SpineDriver`, which writes the joint torque
each physics step; the `*_bend` motor carries the pressure torque (ctrl in N m) so it can be
plotted. Without the spine (SBA) the hinge has no stops, only a self-contact range.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco

from softjump import mjcf
from softjump.bhsba import analytic
from softjump.bhsba.params import BhsbaParams
from softjump.mjcf import significant as sig
from softjump.mjcf import significant_all as sig_all

_SPINE_BAR_M = 3.0e-3  # ASSUMPTION: PLA spine bar half-width (visual, inertia)
_GAP_M = 1.0e-3  # ASSUMPTION: clearance between spine and actuators
SELF_CONTACT_RAD = math.pi - 0.2  # ASSUMPTION: SBA: the two halves touch beyond this bend
CONTACT_TIMECONST_S = 2.0e-3  # ASSUMPTION: every contact's solref (robot, floor, plate, object)
FOOT_FRICTION = 0.5  # ASSUMPTION: PLA / rubber foot on a bench (rigid feet; belly)

GEOM = mujoco.mjtGeom
SITE_SIZE_M = [0.001, 0.005, 0.005]  # sphere sites: only the radius matters


def geom_friction(mu: float) -> list[float]:
    """A geom's friction triple, the sliding coefficient `mu` rounded (house style)."""
    return mjcf.friction(sig(mu))


def new_spec(name: str, p: BhsbaParams) -> mujoco.MjSpec:
    """An empty spec with the house compiler and options (radians, SI, implicitfast)."""
    spec = mujoco.MjSpec()
    spec.modelname = name
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    spec.option.timestep = sig(p.timestep_s)
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    for material, rgba in (
        ("bhsba_actuator", [0.85, 0.85, 0.8, 1.0]),
        ("bhsba_spine", [0.3, 0.45, 0.75, 1.0]),
        ("bhsba_spring", [0.8, 0.2, 0.2, 1.0]),
    ):
        spec.add_material(name=material, rgba=rgba)
    return spec


@dataclasses.dataclass(frozen=True)
class Classes:
    main: mujoco.MjsDefault
    visual: mujoco.MjsDefault
    collision: mujoco.MjsDefault
    hinge: mujoco.MjsDefault
    bend: mujoco.MjsDefault


def add_defaults(
    spec: mujoco.MjSpec, p: BhsbaParams, axis: list[float], friction: float = FOOT_FRICTION
) -> Classes:
    """Class `bhsba` (contacts), `visual`, `collision`, `spine_hinge` (stops) and `bend` (motor)."""
    main = spec.add_default("bhsba", spec.default)
    main.geom.friction = geom_friction(friction)
    main.geom.solref = [sig(CONTACT_TIMECONST_S), 1.0]
    main.geom.condim = 3
    visual, collision = mjcf.add_role_defaults(spec, main)
    hinge = spec.add_default("spine_hinge", main)
    hinge.joint.type = mujoco.mjtJoint.mjJNT_HINGE
    hinge.joint.axis = axis
    rng = p.stop_angle_rad if p.has_spine else SELF_CONTACT_RAD
    hinge.joint.range = sig_all((-rng, rng))
    hinge.joint.solref_limit = [sig(p.stop_timeconst_s), 1.0]
    if p.has_spine:
        hinge.joint.solimp_limit[:3] = [0.95, 0.99, 0.001]
    if p.has_spine and p.spine_friction_torque_nm > 0.0:  # the pin's Coulomb friction
        hinge.joint.frictionloss = sig(p.spine_friction_torque_nm)
        hinge.joint.solref_friction = [sig(p.stop_timeconst_s), 1.0]
        hinge.joint.solimp_friction[:3] = [0.95, 0.99, 0.001]
    torque = p.n_actuators * p.actuator.max_torque_nm()
    bend = spec.add_default("bend", main)
    bend.actuator.set_to_motor()
    bend.actuator.ctrlrange = sig_all((-torque, torque))
    return Classes(main, visual, collision, hinge, bend)


def add_link_geoms(
    body: mujoco.MjsBody,
    p: BhsbaParams,
    cls: Classes,
    prefix: str,
    sign: float,
    bend_axis: str,
    mass: bool,
    collide: bool = False,
) -> None:
    """Spine bar and actuator halves of one link, from the joint toward sign * x.

    `bend_axis` "z": actuators stacked along z (bending in the x-y plane); "y": side by side
    along y (bending in the x-z plane). The boxes have no fluid forces (the swimmer's water
    acts on its head shell, the actuator ellipsoids of `_add_actuator_fluid` and the fin).
    """
    a = p.actuator
    half = 0.25 * p.length_m
    cx = sign * half
    m_act = 0.5 * p.actuator_mass_kg if mass else 0.0
    m_spine = 0.5 * p.spine_mass_kg if (mass and p.has_spine) else 0.0
    off = 0.5 * a.section_width_m + _SPINE_BAR_M + _GAP_M
    if p.has_spine:
        body.add_geom(
            name=f"{prefix}_spine",
            default=cls.visual,
            type=GEOM.mjGEOM_BOX,
            size=sig_all((half, _SPINE_BAR_M, _SPINE_BAR_M)),
            pos=sig_all((cx, 0, 0)),
            material="bhsba_spine",
            mass=sig(m_spine),
        )
    for i, s in enumerate((-1.0, 1.0) if p.n_actuators == 2 else (0.0,)):
        if bend_axis == "z":
            size = sig_all((half, 0.5 * a.section_thickness_m, 0.5 * a.section_width_m))
            pos = sig_all((cx, 0, s * off))
        else:
            size = sig_all((half, 0.5 * a.section_width_m, 0.5 * a.section_thickness_m))
            pos = sig_all((cx, s * off, 0))
        body.add_geom(
            name=f"{prefix}_actuator_{i}",
            default=cls.visual,
            type=GEOM.mjGEOM_BOX,
            size=size,
            pos=pos,
            material="bhsba_actuator",
            mass=sig(m_act),
        )
        if collide:
            body.add_geom(
                name=f"{prefix}_actuator_{i}_collision",
                default=cls.collision,
                type=GEOM.mjGEOM_BOX,
                size=size,
                pos=pos,
            )


def add_spring(spec: mujoco.MjSpec, p: BhsbaParams, name: str, base: str, tip: str) -> None:
    """The BH-SBA's spring: a spatial tendon, stiffness k, rest length L_1 - Delta x_I."""
    rest = sig(p.anchor_distance_m - p.pretension_m)
    spring = spec.add_tendon(
        name=name,
        stiffness=[sig(p.spring_stiffness_n_per_m), 0.0, 0.0],
        springlength=[rest, rest],
        width=0.001,
        material="bhsba_spring",
    )
    spring.wrap_site(base)
    spring.wrap_site(tip)


def add_anchor(body: mujoco.MjsBody, p: BhsbaParams, sign: float, name: str) -> None:
    body.add_site(
        name=name, pos=sig_all((sign * 0.5 * p.anchor_distance_m, 0, 0)), size=SITE_SIZE_M, group=4
    )


def add_bend_motor(spec: mujoco.MjSpec, cls: Classes, name: str, joint: str) -> None:
    spec.add_actuator(name=name, default=cls.bend, target=joint, trntype=mujoco.mjtTrn.mjTRN_JOINT)


def add_sensor(spec: mujoco.MjSpec, kind: str, objtype: str, objname: str) -> None:
    spec.add_sensor(
        name=f"{kind}_{objname}",
        type=getattr(mujoco.mjtSensor, f"mjSENS_{kind.upper()}"),
        objtype=getattr(mujoco.mjtObj, f"mjOBJ_{objtype.upper()}"),
        objname=objname,
    )


def home_angle(p: BhsbaParams) -> float:
    """Start at the negative rest state of a bistable BH-SBA, straight otherwise."""
    if analytic.is_bistable(p):
        return -analytic.rest_angle_rad(p)
    return 0.0
