"""MJCF of the BH-SBA rigs, built with MjSpec from `BhsbaParams`: swing rig, crawler, swimmer,
gripper (`*_spec` builders; `*_xml` is `spec.to_xml()` through `mjcf.tidy_xml`). The scenes are
small text templates that include the robot file and ../common/*.xml.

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
import functools
import math

import mujoco

from softjump import mjcf, paths, validation
from softjump.bhsba import analytic
from softjump.bhsba.params import SWIM_FREQUENCY_HZ, BhsbaParams, gripper_params
from softjump.constants import GRAVITY_M_PER_S2

_SPINE_BAR_M = 3.0e-3  # ASSUMPTION: PLA spine bar half-width (visual, inertia)
_GAP_M = 1.0e-3  # ASSUMPTION: clearance between spine and actuators
_SELF_CONTACT_RAD = math.pi - 0.2  # ASSUMPTION: SBA: the two halves touch beyond this bend
CONTACT_TIMECONST_S = 2.0e-3  # ASSUMPTION: every contact's solref (robot, floor, plate, object)

# Crawler, ASSUMPTIONS (the seed's legs, Fig. 4 of the main paper, are not in the supplement).
CRAWLER_MASS_KG = 45.0e-3  # seed 002 Movie S4: 45 g
CRAWLER_WIDTH_M = 60.0e-3  # seed 002 Movie S4: 6 cm wide (feet at the outer edge)
LEG_LENGTH_M = 25.0e-3  # ASSUMPTION: feet below the belly in both rest states
CRAWLER_LEG_RADIUS_M = 2.0e-3  # ASSUMPTION: leg capsule radius (rounded tip)
LEG_RAKE_RAD = math.radians(20.0)  # ASSUMPTION: legs raked backward (feet="rigid" only)
FOOT_FRICTION = 0.5  # ASSUMPTION: PLA / rubber foot on a bench (rigid feet; belly)
# Directional feet (default), ASSUMPTION: each leg ends in a pad that grips when loaded backward
# and slides when dragged forward (the ratchet a raked leg or a scaled pad makes), as a Coulomb
# friction coefficient chosen by the direction of the pad's tangential load
# (`simulate.DirectionalFeet`). Values: the ratchet option's silicone toe and smooth heel.
FOOT_GRIP_FRICTION = 0.8  # ASSUMPTION: silicone pad, loaded backward
FOOT_SLIDE_FRICTION = 0.2  # ASSUMPTION: smooth PLA, dragged forward (= the floor's value)
FEET = ("directional", "rigid", "ratchet")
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
# Swimmer, seed 002 Movie S8: ~150 mm, 51 g, actuator 45 mm long, 0.25 mm plastic fin.
SWIMMER_LENGTH_M = 150.0e-3
SWIMMER_MASS_KG = 51.0e-3
SWIMMER_ACTUATOR_M = 45.0e-3
FIN_THICKNESS_M = 0.25e-3
FIN_HEIGHT_M = 40.0e-3  # ASSUMPTION: caudal fin height (span)
FIN_DENSITY_KG_M3 = 1.38e3  # ASSUMPTION: PET film
FIN_MODULUS_PA = 3.0e9  # ASSUMPTION: PET film, E ~ 2.8-4 GPa (Mylar datasheets); "stiff plastic"
FIN_SEGMENTS = 4  # pseudo-rigid-body chain: tip deflection within 4 % of F l^3 / (3 EI)
FIN_LOSS_FACTOR = 0.01  # ASSUMPTION: tan(delta) of PET at a few Hz (hinge damping)
_SWIMMER_HEAD_M = 60.0e-3  # ASSUMPTION: head 60 mm, so head + actuator + fin = 150 mm
WATER_DENSITY_KG_M3 = 1.0e3  # water at 20 C
WATER_VISCOSITY_PA_S = 1.0e-3  # water at 20 C
SWIMMER_ACTUATOR_DIAMETER_M = 25.0e-3  # seed 002 Movie S8: the actuator is 25 mm across
# Gripper, ASSUMPTIONS on the rig (seed 002 Movie S9 gives k, stop angle and 90 kPa).
GRIPPER_FINGER_GAP_M = 80.0e-3  # ASSUMPTION: palm width between the finger roots
GRIPPER_FRICTION = 0.8  # ASSUMPTION: silicone finger on the object
GRIPPER_LIFT_RANGE_M = 0.1  # ASSUMPTION: stroke of the lifting stage
GRIPPER_LIFT_KP_N_PER_M = 500.0  # ASSUMPTION: stiff position servo of the stage

ROBOT_FILES = {
    "swing": "swing_rig.xml",
    "crawler": "crawler.xml",
    "swimmer": "swimmer.xml",
    "gripper": "gripper.xml",
}


_r = mjcf.significant  # 4 significant digits (house style: no exporter noise)
_G = mujoco.mjtGeom
_SITE_SIZE_M = [0.001, 0.005, 0.005]  # sphere sites: only the radius matters


def _rv(*values: float) -> list[float]:
    return mjcf.significant_all(values)


def _fmt(*values: float) -> str:
    """Scene text: numbers rounded to 4 significant digits."""
    return " ".join(f"{_r(float(x)):g}" for x in values)


def _friction(mu: float) -> list[float]:
    return mjcf.friction(_r(mu))


def _new_spec(name: str, p: BhsbaParams) -> mujoco.MjSpec:
    """An empty spec with the house compiler and options (radians, SI, implicitfast)."""
    spec = mujoco.MjSpec()
    spec.modelname = name
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    spec.option.timestep = _r(p.timestep_s)
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    for material, rgba in (
        ("bhsba_actuator", [0.85, 0.85, 0.8, 1.0]),
        ("bhsba_spine", [0.3, 0.45, 0.75, 1.0]),
        ("bhsba_spring", [0.8, 0.2, 0.2, 1.0]),
    ):
        spec.add_material(name=material, rgba=rgba)
    return spec


@dataclasses.dataclass(frozen=True)
class _Classes:
    main: mujoco.MjsDefault
    visual: mujoco.MjsDefault
    collision: mujoco.MjsDefault
    hinge: mujoco.MjsDefault
    bend: mujoco.MjsDefault


def _add_defaults(
    spec: mujoco.MjSpec, p: BhsbaParams, axis: list[float], friction: float = FOOT_FRICTION
) -> _Classes:
    """Class `bhsba` (contacts), `visual`, `collision`, `spine_hinge` (stops) and `bend` (motor)."""
    main = spec.add_default("bhsba", spec.default)
    main.geom.friction = _friction(friction)
    main.geom.solref = [_r(CONTACT_TIMECONST_S), 1.0]
    main.geom.condim = 3
    visual, collision = mjcf.add_role_defaults(spec, main)
    hinge = spec.add_default("spine_hinge", main)
    hinge.joint.type = mujoco.mjtJoint.mjJNT_HINGE
    hinge.joint.axis = axis
    rng = p.stop_angle_rad if p.has_spine else _SELF_CONTACT_RAD
    hinge.joint.range = _rv(-rng, rng)
    hinge.joint.solref_limit = [_r(p.stop_timeconst_s), 1.0]
    if p.has_spine:
        hinge.joint.solimp_limit[:3] = [0.95, 0.99, 0.001]
    torque = p.n_actuators * p.actuator.max_torque_nm()
    bend = spec.add_default("bend", main)
    bend.actuator.set_to_motor()
    bend.actuator.ctrlrange = _rv(-torque, torque)
    return _Classes(main, visual, collision, hinge, bend)


def _add_link_geoms(
    body: mujoco.MjsBody,
    p: BhsbaParams,
    cls: _Classes,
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
            type=_G.mjGEOM_BOX,
            size=_rv(half, _SPINE_BAR_M, _SPINE_BAR_M),
            pos=_rv(cx, 0, 0),
            material="bhsba_spine",
            mass=_r(m_spine),
        )
    for i, s in enumerate((-1.0, 1.0) if p.n_actuators == 2 else (0.0,)):
        if bend_axis == "z":
            size = _rv(half, 0.5 * a.section_thickness_m, 0.5 * a.section_width_m)
            pos = _rv(cx, 0, s * off)
        else:
            size = _rv(half, 0.5 * a.section_width_m, 0.5 * a.section_thickness_m)
            pos = _rv(cx, s * off, 0)
        body.add_geom(
            name=f"{prefix}_actuator_{i}",
            default=cls.visual,
            type=_G.mjGEOM_BOX,
            size=size,
            pos=pos,
            material="bhsba_actuator",
            mass=_r(m_act),
        )
        if collide:
            body.add_geom(
                name=f"{prefix}_actuator_{i}_collision",
                default=cls.collision,
                type=_G.mjGEOM_BOX,
                size=size,
                pos=pos,
            )


def _add_spring(spec: mujoco.MjSpec, p: BhsbaParams, name: str, base: str, tip: str) -> None:
    """The BH-SBA's spring: a spatial tendon, stiffness k, rest length L_1 - Delta x_I."""
    rest = _r(p.anchor_distance_m - p.pretension_m)
    spring = spec.add_tendon(
        name=name,
        stiffness=[_r(p.spring_stiffness_n_per_m), 0.0, 0.0],
        springlength=[rest, rest],
        width=0.001,
        material="bhsba_spring",
    )
    spring.wrap_site(base)
    spring.wrap_site(tip)


def _add_anchor(body: mujoco.MjsBody, p: BhsbaParams, sign: float, name: str) -> None:
    body.add_site(
        name=name, pos=_rv(sign * 0.5 * p.anchor_distance_m, 0, 0), size=_SITE_SIZE_M, group=4
    )


def _add_bend_motor(spec: mujoco.MjSpec, cls: _Classes, name: str, joint: str) -> None:
    spec.add_actuator(name=name, default=cls.bend, target=joint, trntype=mujoco.mjtTrn.mjTRN_JOINT)


def _add_sensor(spec: mujoco.MjSpec, kind: str, objtype: str, objname: str) -> None:
    spec.add_sensor(
        name=f"{kind}_{objname}",
        type=getattr(mujoco.mjtSensor, f"mjSENS_{kind.upper()}"),
        objtype=getattr(mujoco.mjtObj, f"mjOBJ_{objtype.upper()}"),
        objname=objname,
    )


def _home_angle(p: BhsbaParams) -> float:
    """Start at the negative rest state of a bistable BH-SBA, straight otherwise."""
    if analytic.is_bistable(p):
        return -analytic.rest_angle_rad(p)
    return 0.0


BLOCK_PROBE_RADIUS_M = 2.0e-3  # ASSUMPTION: rounded tip that presses on the force plate
BLOCK_PLATE_HALF_M = (0.02, 2.0e-3, 0.02)  # ASSUMPTION: force plate (its size does not matter)
BLOCK_PLATE_TIMECONST_S = CONTACT_TIMECONST_S  # plate contact solref (the rig's default)


def _add_force_plate(
    base: mujoco.MjsBody, p: BhsbaParams, cls: _Classes, angle_rad: float, timeconst_s: float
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
        type=_G.mjGEOM_BOX,
        size=_rv(*BLOCK_PLATE_HALF_M),
        pos=_rv(tip_x, plate_y, 0.0),
        rgba=[0.6, 0.6, 0.65, 1.0],
        group=0,
        solref=[_r(timeconst_s), 1.0],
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
    spec = _new_spec(f"bhsba swing rig ({p.variant})", p)
    cls = _add_defaults(spec, p, [0, 0, 1])
    base = spec.worldbody.add_body(name="base_link", pos=[0, 0, 0.05], childclass="bhsba")
    _add_link_geoms(base, p, cls, "base", -1.0, "z", mass=False)
    _add_anchor(base, p, -1.0, "anchor_base")
    base.add_camera(name="top", pos=[0, 0, 0.25], xyaxes=[1, 0, 0, 0, 1, 0])
    swing = base.add_body(name="swing_link")
    swing.add_joint(name="spine_hinge", default=cls.hinge)
    _add_link_geoms(swing, p, cls, "swing", 1.0, "z", mass=True)
    _add_anchor(swing, p, 1.0, "anchor_swing")
    swing.add_site(name="swing_tip", pos=_rv(0.5 * p.length_m, 0, 0), size=_SITE_SIZE_M, group=4)
    if block_angle_rad is not None:
        swing.add_geom(
            name="swing_probe",
            default=cls.collision,
            type=_G.mjGEOM_SPHERE,
            size=_rv(BLOCK_PROBE_RADIUS_M, 0, 0),
            pos=_rv(0.5 * p.length_m, 0, 0),
            mass=0.0,
            solref=[_r(plate_timeconst_s), 1.0],  # MuJoCo mixes the pair's: the same on both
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
        _add_spring(spec, p, "spring", "anchor_base", "anchor_swing")
    _add_bend_motor(spec, cls, "spine_bend", "spine_hinge")
    _add_sensor(spec, "jointpos", "joint", "spine_hinge")
    _add_sensor(spec, "jointvel", "joint", "spine_hinge")
    spec.add_key(name="home", qpos=[_r(_home_angle(p))])
    return spec


def swing_rig_xml(p: BhsbaParams | None = None) -> str:
    """`models/bhsba/swing_rig.xml` for parameters `p`."""
    return mjcf.tidy_xml(swing_rig_spec(p).to_xml())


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
        range=[0.0, _r(TOE_FOLD_RAD)],
        stiffness=[_r(k), 0.0, 0.0],
        springref=_r(-TOE_PRELOAD_RAD),
        damping=[_r(TOE_DAMPING), 0.0, 0.0],
        solref_limit=[_r(CONTACT_TIMECONST_S), 1.0],
    )
    foot.add_geom(
        name=f"{name}_toe",
        type=_G.mjGEOM_CAPSULE,
        size=[_r(TOE_RADIUS_M), 0, 0],
        fromto=[0, 0, 0] + _rv(-s * math.sin(alpha), 0, -s * math.cos(alpha)),
        mass=_r(TOE_MASS_KG),
        friction=_friction(TOE_FRICTION),
        material="bhsba_spring",
    )


def crawler_spec(
    p: BhsbaParams | None = None, leg_rake_rad: float | None = None, feet: str = "directional"
) -> mujoco.MjSpec:
    """The crawler: the actuator as the body, bending in the sagittal plane, four legs.

    `feet="directional"` (default): legs normal to the links, their tips carrying the slide
    friction `FOOT_SLIDE_FRICTION`; `simulate.DirectionalFeet` raises a tip to
    `FOOT_GRIP_FRICTION` while its load points backward (anchoring pads, README "Crawler").
    `feet="rigid"`: rigid legs raked back by `leg_rake_rad` (tips behind the hips), one
    friction everywhere; by fore-aft symmetry unraked rigid legs cannot travel.
    `feet="ratchet"` (evaluated, not adopted: README): legs normal to the links, each ending in
    a pawl toe (`_add_ratchet_foot`) that jams on its stop when pushed back (alpha < atan mu)
    and folds onto a smooth heel when dragged forward.
    """
    p = p or BhsbaParams()
    if feet not in FEET:
        raise validation.InputError(f"feet must be one of {FEET}, got {feet!r}")
    if leg_rake_rad is None:
        leg_rake_rad = LEG_RAKE_RAD if feet == "rigid" else 0.0
    ratchet = feet == "ratchet"
    leg_m = crawler_leg_mass_kg(p) - (TOE_MASS_KG if ratchet else 0.0)
    half_w = 0.5 * CRAWLER_WIDTH_M - 2.0e-3
    z0 = LEG_LENGTH_M * math.cos(leg_rake_rad) + 0.002
    if ratchet:
        z0 += TOE_LENGTH_M * math.cos(TOE_ANGLE_RAD) + TOE_RADIUS_M - 0.002
    theta0 = _home_angle(p)
    quat_rear = _rv(math.cos(-theta0 / 4), 0, math.sin(-theta0 / 4), 0)
    height = _r(z0 + 0.5 * 0.5 * p.length_m * abs(math.sin(theta0 / 2)))

    spec = _new_spec(f"bhsba crawler ({p.variant})", p)
    cls = _add_defaults(spec, p, [0, 1, 0])

    def legs(body: mujoco.MjsBody, link: str, sign: float) -> None:
        x = sign * 0.5 * p.length_m
        tip_x = x - LEG_LENGTH_M * math.sin(leg_rake_rad)
        tip_z = -LEG_LENGTH_M * math.cos(leg_rake_rad)
        for side, y in (("left", half_w), ("right", -half_w)):
            leg = body.add_geom(
                name=f"{link}_leg_{side}",
                default=cls.main,
                type=_G.mjGEOM_CAPSULE,
                size=[CRAWLER_LEG_RADIUS_M, 0, 0],
                fromto=_rv(x, y, 0, tip_x, y, tip_z),
                mass=_r(leg_m),
                material="bhsba_spine",
            )
            if ratchet:
                leg.friction = _friction(HEEL_FRICTION)
                _add_ratchet_foot(body, p, f"{link}_{side}", _rv(tip_x, y, tip_z))
            elif feet == "directional":
                leg.friction = _friction(FOOT_SLIDE_FRICTION)
        body.add_geom(
            name=f"{link}_bar",
            default=cls.visual,
            type=_G.mjGEOM_CAPSULE,
            size=[0.002, 0, 0],
            fromto=_rv(x, -half_w, 0, x, half_w, 0),
            material="bhsba_spine",
        )

    rear = spec.worldbody.add_body(
        name="rear_link", pos=[0, 0, height], quat=quat_rear, childclass="bhsba"
    )
    rear.add_freejoint(name="root")
    _add_link_geoms(rear, p, cls, "rear", -1.0, "y", mass=True, collide=True)
    legs(rear, "rear", -1.0)
    _add_anchor(rear, p, -1.0, "anchor_rear")
    rear.add_site(name="centroid", size=_SITE_SIZE_M, group=4)
    rear.add_camera(
        name="tracking",
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
        pos=[0.05, -0.35, 0.12],
        xyaxes=[1, 0, 0, 0, 0.33, 1],
    )
    front = rear.add_body(name="front_link")
    front.add_joint(name="spine_hinge", default=cls.hinge)
    _add_link_geoms(front, p, cls, "front", 1.0, "y", mass=True, collide=True)
    legs(front, "front", 1.0)
    _add_anchor(front, p, 1.0, "anchor_front")
    if p.has_spring:
        _add_spring(spec, p, "spring", "anchor_rear", "anchor_front")
    _add_bend_motor(spec, cls, "spine_bend", "spine_hinge")
    _add_sensor(spec, "framepos", "site", "centroid")
    _add_sensor(spec, "framelinvel", "site", "centroid")
    _add_sensor(spec, "jointpos", "joint", "spine_hinge")
    toes = [0.0, 0.0] if ratchet else []
    spec.add_key(name="home", qpos=[0, 0, height, *quat_rear, *toes, _r(theta0), *toes])
    return spec


def crawler_xml(
    p: BhsbaParams | None = None, leg_rake_rad: float | None = None, feet: str = "directional"
) -> str:
    """`models/bhsba/crawler.xml` for parameters `p` (options as `crawler_spec`)."""
    return mjcf.tidy_xml(crawler_spec(p, leg_rake_rad, feet).to_xml())


def swimmer_params(p: BhsbaParams | None = None) -> BhsbaParams:
    """The swimmer's actuator: the same design shortened to 45 mm (seed 002 Movie S8)."""
    return (p or BhsbaParams()).scaled(SWIMMER_ACTUATOR_M)


def fin_bending_stiffness_n_m2() -> float:
    """Flexural rigidity of the fin film across its height: E H t^3 / 12 (N m^2)."""
    return FIN_MODULUS_PA * FIN_HEIGHT_M * FIN_THICKNESS_M**3 / 12.0


def fin_hinge_stiffnesses_nm_per_rad(fin_length_m: float) -> list[float]:
    """Torsional stiffness of each hinge of the fin's plate chain (N m / rad).

    The film, a cantilever of flexural rigidity EI, is cut into n equal plates of length l;
    each plate's compliance l / EI is lumped at hinges: the root hinge carries the first half
    plate (2 EI / l), each interior hinge one plate (EI / l). Tip deflection under a tip load:
    F l^3 (n^2 / 2 + sum_{j<n} j^2) / EI, within 4 % of the beam's F L^3 / (3 EI) for n = 4.
    """
    ei = fin_bending_stiffness_n_m2()
    seg = fin_length_m / FIN_SEGMENTS
    return [2.0 * ei / seg] + [ei / seg] * (FIN_SEGMENTS - 1)


def fin_length_m(sp: BhsbaParams) -> float:
    """Fin chord: 150 mm overall less the 45 mm actuator and the 60 mm head (ASSUMPTION)."""
    return SWIMMER_LENGTH_M - sp.length_m - _SWIMMER_HEAD_M


def _add_actuator_fluid(
    body: mujoco.MjsBody, sp: BhsbaParams, cls: _Classes, name: str, sign: float
) -> None:
    """The wetted actuator half of a link as a 25 mm ellipsoid (Movie S8), fluid forces only."""
    r = 0.5 * SWIMMER_ACTUATOR_DIAMETER_M
    body.add_geom(
        name=name,
        default=cls.visual,
        type=_G.mjGEOM_ELLIPSOID,
        size=_rv(0.25 * sp.length_m, r, r),
        pos=_rv(sign * 0.25 * sp.length_m, 0, 0),
        group=3,
        rgba=[0.5, 0.7, 0.9, 0.2],
        fluid_ellipsoid=1,
    )


def zero_fin_virtual_mass(m: mujoco.MjModel) -> None:
    """Drop MuJoCo's ellipsoid added-mass terms on the fin plates (compiled model).

    MuJoCo computes each plate's virtual mass and inertia from its own ellipsoid: for a plate
    whose chord c / n is short against its height, the normal virtual mass goes as (c / n)^2,
    so the chain's sum falls as 1 / n and vanishes in the continuum limit of the plate chain.
    Setting it to zero is that limit (the speed then converges in the plate count, README);
    the drag, angular drag and Kutta / Magnus lift terms stay. MJCF cannot express it, so the
    library applies it after compiling (`compile_model`, `tasks/bhsba.py`).
    """
    for g in range(m.ngeom):
        if m.geom(g).name.startswith("fin_") and m.geom_fluid[g, 0] > 0.0:
            m.geom_fluid[g, 6:12] = 0.0


def _add_fin_chain(tail: mujoco.MjsBody, sp: BhsbaParams, cls: _Classes) -> None:
    """The fin as hinged PET plates (passive, flexible), rooted at the tail link's end."""
    length = fin_length_m(sp)
    seg = length / FIN_SEGMENTS
    mass = FIN_DENSITY_KG_M3 * seg * FIN_HEIGHT_M * FIN_THICKNESS_M
    # Kelvin-Voigt hinge damping c = k tan(delta) / omega at the tail-beat frequency.
    omega = 2.0 * math.pi * SWIM_FREQUENCY_HZ  # the fin's loss factor at the tail beat
    parent = tail
    for i, k in enumerate(fin_hinge_stiffnesses_nm_per_rad(length)):
        pos = 0.5 * sp.length_m if i == 0 else seg
        plate = parent.add_body(name=f"fin_{i}", pos=_rv(pos, 0, 0))
        plate.add_joint(
            name=f"fin_hinge_{i}",
            type=mujoco.mjtJoint.mjJNT_HINGE,
            axis=[0, 0, 1],
            stiffness=[_r(k), 0.0, 0.0],
            damping=[_r(k * FIN_LOSS_FACTOR / omega), 0.0, 0.0],
        )
        plate.add_geom(
            name=f"fin_{i}",
            default=cls.main,
            type=_G.mjGEOM_BOX,
            size=_rv(0.5 * seg, 0.5 * FIN_THICKNESS_M, 0.5 * FIN_HEIGHT_M),
            pos=_rv(0.5 * seg, 0, 0),
            mass=_r(mass),
            contype=0,
            conaffinity=0,
            rgba=[0.9, 0.9, 0.95, 0.6],
            fluid_ellipsoid=1,
        )
        parent = plate


def swimmer_spec(p: BhsbaParams | None = None) -> mujoco.MjSpec:
    """Fish-like swimmer: head, the BH-SBA as the tail joint, a stiff fin; MuJoCo fluid model."""
    p = p or BhsbaParams()
    sp = swimmer_params(p)
    fin_len = fin_length_m(sp)
    head_len = _SWIMMER_HEAD_M
    fin_mass = FIN_DENSITY_KG_M3 * fin_len * FIN_HEIGHT_M * FIN_THICKNESS_M
    spine = sp.spine_mass_kg if sp.has_spine else 0.0
    head_mass = SWIMMER_MASS_KG - sp.n_actuators * sp.actuator_mass_kg - spine - fin_mass
    a = sp.actuator
    head_r = 0.5 * math.hypot(a.section_width_m, a.section_thickness_m)

    spec = _new_spec(f"bhsba swimmer ({p.variant})", sp)
    spec.option.gravity = [0.0, 0.0, 0.0]
    spec.option.density = _r(WATER_DENSITY_KG_M3)
    spec.option.viscosity = _r(WATER_VISCOSITY_PA_S)
    cls = _add_defaults(spec, sp, [0, 0, 1])
    head = spec.worldbody.add_body(name="head", pos=[0, 0, 0.1], childclass="bhsba")
    head.add_freejoint(name="root")
    head.add_geom(
        name="head_shell",
        default=cls.main,
        type=_G.mjGEOM_ELLIPSOID,
        size=_rv(0.5 * head_len, head_r, head_r),
        pos=_rv(-0.5 * sp.length_m - 0.5 * head_len, 0, 0),
        mass=_r(head_mass),
        material="bhsba_spine",
        contype=0,
        conaffinity=0,
        fluid_ellipsoid=1,
    )
    _add_link_geoms(head, sp, cls, "head", -1.0, "z", mass=True)
    _add_actuator_fluid(head, sp, cls, "head_actuator_fluid", -1.0)
    _add_anchor(head, sp, -1.0, "anchor_head")
    head.add_site(name="centroid", size=_SITE_SIZE_M, group=4)
    head.add_camera(
        name="tracking",
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
        pos=[0, 0, 0.45],
        xyaxes=[1, 0, 0, 0, 1, 0],
    )
    tail = head.add_body(name="tail_link")
    tail.add_joint(name="spine_hinge", default=cls.hinge)
    _add_link_geoms(tail, sp, cls, "tail", 1.0, "z", mass=True)
    _add_actuator_fluid(tail, sp, cls, "tail_actuator_fluid", 1.0)
    _add_anchor(tail, sp, 1.0, "anchor_tail")
    _add_fin_chain(tail, sp, cls)
    if sp.has_spring:
        _add_spring(spec, sp, "spring", "anchor_head", "anchor_tail")
    _add_bend_motor(spec, cls, "spine_bend", "spine_hinge")
    _add_sensor(spec, "framepos", "site", "centroid")
    _add_sensor(spec, "framelinvel", "site", "centroid")
    _add_sensor(spec, "jointpos", "joint", "spine_hinge")
    spec.add_key(name="home", qpos=[0, 0, 0.1, 1, 0, 0, 0, _r(_home_angle(sp))])
    return spec


def swimmer_xml(p: BhsbaParams | None = None) -> str:
    """`models/bhsba/swimmer.xml` for parameters `p` (the actuator scaled by `swimmer_params`)."""
    return mjcf.tidy_xml(swimmer_spec(p).to_xml())


@dataclasses.dataclass(frozen=True)
class GraspObject:
    """A light object for the pneumatic grasp (ASSUMPTION: an egg-sized ball, seed Movie S9)."""

    radius_m: float = 22.0e-3
    mass_kg: float = 57.0e-3  # a fresh egg, about 57 g


def gripper_spec(p: BhsbaParams | None = None, obj: GraspObject = GraspObject()) -> mujoco.MjSpec:
    """Two BH-SBA fingers hanging from a palm on a vertical slide; an object on the floor."""
    p = p or gripper_params()
    spec = _new_spec("bhsba gripper", p)
    cls = _add_defaults(spec, p, [0, 1, 0], friction=GRIPPER_FRICTION)
    lift = spec.add_default("lift", cls.main)
    lift.actuator.set_to_position(kp=_r(GRIPPER_LIFT_KP_N_PER_M))
    lift.actuator.ctrlrange = [0.0, _r(GRIPPER_LIFT_RANGE_M)]

    palm_z = p.length_m + 0.3 * obj.radius_m  # fingertips below the object's equator
    palm = spec.worldbody.add_body(name="palm", pos=[0, 0, _r(palm_z)], childclass="bhsba")
    palm.add_joint(
        name="lift", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1], damping=[20.0, 0.0, 0.0]
    )
    palm.add_geom(
        name="palm_plate",
        default=cls.main,
        type=_G.mjGEOM_BOX,
        size=_rv(0.5 * GRIPPER_FINGER_GAP_M + 0.01, 0.02, 0.004),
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
            pos=_rv(sign * 0.5 * GRIPPER_FINGER_GAP_M, 0, -0.5 * p.length_m),
            quat=_rv(math.sqrt(0.5), 0, math.sqrt(0.5), 0),  # x -> -z
        )
        _add_link_geoms(root, p, cls, f"{name}_base", -1.0, "y", mass=True)
        _add_anchor(root, p, -1.0, f"anchor_{name}_base")
        finger = root.add_body(name=f"{name}_finger")
        finger.add_joint(name=f"{name}_hinge", default=cls.hinge, axis=[0, sign, 0])
        _add_link_geoms(finger, p, cls, f"{name}_tip", 1.0, "y", mass=True)
        _add_anchor(finger, p, 1.0, f"anchor_{name}_tip")
        finger.add_geom(
            name=f"{name}_pad",
            default=cls.main,
            type=_G.mjGEOM_CAPSULE,
            size=[0.006, 0, 0],
            fromto=_rv(0.05 * p.length_m, 0, 0, 0.5 * p.length_m, 0, 0),
            mass=0.001,
        )
    ball = spec.worldbody.add_body(name="object", pos=[0, 0, _r(obj.radius_m)])
    ball.add_freejoint(name="object_root")
    ball.add_geom(
        name="object",
        type=_G.mjGEOM_SPHERE,
        size=[_r(obj.radius_m), 0, 0],
        mass=_r(obj.mass_kg),
        friction=_friction(GRIPPER_FRICTION),
        solref=[_r(CONTACT_TIMECONST_S), 1.0],  # as the fingers': MuJoCo mixes a pair's
        material="bhsba_actuator",
    )
    if p.has_spring:
        for name in ("left", "right"):
            _add_spring(spec, p, f"{name}_spring", f"anchor_{name}_base", f"anchor_{name}_tip")
    _add_bend_motor(spec, cls, "left_bend", "left_hinge")
    _add_bend_motor(spec, cls, "right_bend", "right_hinge")
    spec.add_actuator(name="lift", default=lift, target="lift", trntype=mujoco.mjtTrn.mjTRN_JOINT)
    _add_sensor(spec, "framepos", "body", "object")
    _add_sensor(spec, "jointpos", "joint", "left_hinge")
    _add_sensor(spec, "jointpos", "joint", "right_hinge")
    theta0 = _r(_home_angle(p))
    spec.add_key(name="home", qpos=[0, theta0, theta0, 0, 0, _r(obj.radius_m), 1, 0, 0, 0])
    return spec


def gripper_xml(p: BhsbaParams | None = None, obj: GraspObject = GraspObject()) -> str:
    """`models/bhsba/gripper.xml` for parameters `p` (gripper fingers if None)."""
    return mjcf.tidy_xml(gripper_spec(p, obj).to_xml())


def scene_xml(kind: str, slope_rad: float = 0.0) -> str:
    """A scene including the rig file and ../common/*.xml; the crawler gets a floor (tilted)."""
    robot = ROBOT_FILES[kind]
    floor = ""
    if kind in ("crawler", "gripper"):
        quat = _fmt(math.cos(slope_rad / 2), 0, -math.sin(slope_rad / 2), 0)
        # MuJoCo takes the larger friction of a pair: the crawler's floor is as smooth as the
        # heels, so each foot part brings its own coefficient.
        mu = HEEL_FRICTION if kind == "crawler" else FOOT_FRICTION
        floor = (
            f'    <geom name="floor" type="plane" size="2 2 0.05" material="grid" quat="{quat}"\n'
            f'          friction="{mjcf.friction_xml(_r(mu))}" '
            f'solref="{_fmt(CONTACT_TIMECONST_S)} 1"/>\n'
        )
    return f"""<mujoco model="bhsba {kind} scene">
  <include file="{robot}"/>
{mjcf.COMMON_INCLUDES}

  <statistic center="0 0 0.05" extent="0.3"/>
  <worldbody>
    <light name="top" pos="0 0 1.5" dir="0 0 -1" directional="true"/>
{floor}    <camera name="side" pos="0 -0.4 0.1" xyaxes="1 0 0 0 0.2 1"/>
  </worldbody>
</mujoco>
"""


_BUILDERS = {
    "swing": swing_rig_spec,
    "crawler": crawler_spec,
    "swimmer": swimmer_spec,
    "gripper": gripper_spec,
}


def robot_spec(kind: str, p: BhsbaParams | None = None, **design) -> mujoco.MjSpec:
    """The rig's MjSpec; `design` passes builder options (e.g. leg_rake_rad, feet)."""
    if kind not in _BUILDERS:
        raise validation.InputError(f"unknown BH-SBA rig {kind!r}; known: {sorted(_BUILDERS)}")
    return _BUILDERS[kind](p, **design)


def robot_xml(kind: str, p: BhsbaParams | None = None, **design) -> str:
    """The rig's MJCF text; `design` passes builder options (e.g. leg_rake_rad)."""
    return mjcf.tidy_xml(robot_spec(kind, p, **design).to_xml())


@functools.lru_cache(maxsize=1)
def _common_assets() -> dict[str, bytes]:
    root = paths.models_dir() / "common"
    return {f"../common/{f.name}": f.read_bytes() for f in root.glob("*.xml")}


def compile_model(
    kind: str, p: BhsbaParams | None = None, slope_rad: float = 0.0, **design
) -> mujoco.MjModel:
    """Compile a scene from memory (the generated text, not the committed files)."""
    assets = dict(_common_assets())
    assets[ROBOT_FILES[kind]] = robot_xml(kind, p, **design).encode()
    m = mujoco.MjModel.from_xml_string(scene_xml(kind, slope_rad), assets)
    if kind == "swimmer":
        zero_fin_virtual_mass(m)
    return m


def generated_files() -> dict[str, str]:
    """Every generated file of `models/bhsba/`, path -> text (default BH-SBA, 6 mm)."""
    files = {}
    for kind, robot in ROBOT_FILES.items():
        files[robot] = robot_xml(kind)
        files[f"scene_{kind}.xml"] = scene_xml(kind)
    return files
