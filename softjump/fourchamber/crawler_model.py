"""MjSpec builder of the inchworm crawler of seed 001 §5.2: two actuators, a joint, two suckers.

Build (`crawler_spec`): a rigid central connector (the seed's "central joint") on a free joint;
one actuator (`finger_model.add_finger`) on each side, growing forward and backward; under each
tip a rigid stem and a suction cup on its bellows (free pitch, compliant roll, rigid yaw) whose vacuum
drives a MuJoCo adhesion actuator: force = vacuum (Pa) x the cup's inner area (m^2), pressing
the cup on the floor and so raising the friction it can hold.

Pneumatic lines. The crawler's four lines are numbered by place in the robot frame, seen from
behind: 1 top-left, 2 top-right, 3 bottom-right, 4 bottom-left. Each feeds the chamber at that
place in both actuators, so 1+2 (top) arches the body up (seed §5.2 step 2) and 1+4 (left side)
curves it to the right. The front actuator's chambers sit in these places with their own
numbers; the rear actuator, turned 180 deg about the vertical, has its chambers 2, 1, 4, 3 there
(`REAR_CHAMBER_OF_LINE`).

The parameters live in `crawler_params`, the pneumatics in `crawler_drive`, the gait and its
measurement in `crawler_gait`.
"""

from __future__ import annotations

import functools
import math

import mujoco
import numpy as np

from softjump import mjcf
from softjump.fourchamber import analytic, finger_model
from softjump.fourchamber.crawler_params import DEFAULT_CRAWLER, CrawlerParams
from softjump.fourchamber.finger import ROBOT, FingerMechanics
from softjump.fourchamber.params import DEFAULT, ActuatorParams
from softjump.mjcf import significant as _r
from softjump.mjcf import significant_all as _rv

ROBOT_FILE = "crawler.xml"
SCENE_FILE = "crawler_scene.xml"
SIDES = ("front", "rear")
LINES = 4
# Line i (0-based) feeds this chamber (0-based) of the rear actuator (module docstring).
REAR_CHAMBER_OF_LINE = (1, 0, 3, 2)
STEER_CHOICES = ("left", "right")

# Contact bits: robot geoms touch the floor (and props) but never each other.
_ROBOT_CONTYPE, _ROBOT_CONAFFINITY = finger_model.FINGER_CONTYPE, finger_model.FINGER_CONAFFINITY
FLOOR_CONTYPE, FLOOR_CONAFFINITY = 1, 2


def _mat_quat(columns: np.ndarray) -> list[float]:
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(columns, dtype=float).ravel())
    return _rv(quat)


# Base frames of the two actuators in the hub frame (columns: x_b, y_b, z_b). The actuator grows
# along z_b; its bend direction 90 deg (chambers 1+2) is y_b = down for both.
_BASE_AXES = {
    "front": np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]]),
    "rear": np.array([[0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0]]),
}


def crawler_spec(
    params: CrawlerParams = DEFAULT_CRAWLER,
    actuator: ActuatorParams = DEFAULT,
    mechanics: FingerMechanics | None = None,
) -> mujoco.MjSpec:
    """The crawler alone (no floor): hub, two actuators, two suckers, actuators and sensors."""
    mech = mechanics or FingerMechanics.load(actuator)
    spec = finger_model.new_spec("crawler")
    spec.option.timestep = _r(params.timestep_s)
    # Elliptic cones and a high impratio keep a held cup from creeping under sub-limit loads.
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.option.impratio = 10.0
    for name, rgba in (("hub", (0.35, 0.4, 0.45, 1.0)), ("cup", (0.25, 0.5, 0.8, 1.0))):
        spec.add_material(name=f"crawler_{name}", rgba=list(rgba))

    half_w = 0.5 * actuator.outer_width_m
    hub = spec.worldbody.add_body(name="hub", pos=[0.0, 0.0, _r(params.ride_height_m)])
    hub.add_freejoint(name="root")
    hub.add_geom(
        name="hub",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=_rv([0.5 * params.hub_length_m, half_w, half_w]),
        mass=_r(params.hub_mass_kg),
        material="crawler_hub",
    )
    hub.add_site(name="centroid", size=[0.002, 0, 0], group=4)
    hub.add_camera(
        name="tracking",
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
        pos=[0.0, -0.35, 0.15],
        xyaxes=[1, 0, 0, 0, 0.394, 0.919],
        fovy=45,
    )
    hub.add_camera(
        name="top",
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
        pos=[0.0, 0.0, 0.45],
        xyaxes=[1, 0, 0, 0, 1, 0],
        fovy=45,
    )
    handles = {}
    for side, sign in (("front", 1.0), ("rear", -1.0)):
        axes = _BASE_AXES[side]
        h = finger_model.add_finger(
            hub,
            actuator,
            prefix=f"{side}_",
            pos=(sign * 0.5 * params.hub_length_m, 0.0, 0.0),
            quat=tuple(_mat_quat(axes)),
            mechanics=mech,
        )
        handles[side] = h
        tip = _find_body(spec, h.tip_body)
        _add_cup(tip, side, axes, actuator, params)
    _adapt_finger_geoms(spec)
    for side in SIDES:
        finger_model.add_finger_actuation(spec, handles[side], mech)
    for side in SIDES:
        act = spec.add_actuator(
            name=f"{side}_suction",
            trntype=mujoco.mjtTrn.mjTRN_BODY,
            target=f"{side}_cup",
        )
        act.set_to_adhesion(gain=_r(params.suction_area_m2))
        act.ctrlrange = [0.0, _r(params.max_vacuum_pa)]
        act.ctrllimited = 1
    for name, kind, obj, objtype in (
        ("framepos_centroid", mujoco.mjtSensor.mjSENS_FRAMEPOS, "centroid", "site"),
        ("framequat_centroid", mujoco.mjtSensor.mjSENS_FRAMEQUAT, "centroid", "site"),
        ("framepos_front_cup", mujoco.mjtSensor.mjSENS_FRAMEPOS, "front_cup_center", "site"),
        ("framepos_rear_cup", mujoco.mjtSensor.mjSENS_FRAMEPOS, "rear_cup_center", "site"),
    ):
        spec.add_sensor(
            name=name,
            type=kind,
            objname=obj,
            objtype={"site": mujoco.mjtObj.mjOBJ_SITE}[objtype],
        )
    home = spec.add_key(name="home")
    nq = 7 + 4 * actuator.n_units + 4
    home.qpos = [0.0, 0.0, _r(params.ride_height_m), 1.0, 0.0, 0.0, 0.0] + [0.0] * (nq - 7)
    return spec


def _find_body(spec: mujoco.MjSpec, name: str) -> mujoco.MjsBody:
    body = spec.body(name)
    if body is None:
        raise KeyError(f"body {name!r} not in the crawler spec")
    return body


def _add_cup(
    tip: mujoco.MjsBody,
    side: str,
    base_axes: np.ndarray,
    actuator: ActuatorParams,
    params: CrawlerParams,
) -> None:
    """A sucker under the end of the tip cap: a rigid stem, then the cup on its bellows.

    The stem points along the tip frame's y (down when straight); the bellows (pitch, roll
    hinges) sit on top of the cup pad, so a dragged cup stays flat (friction x pivot height <
    cup radius). The cup frame is level with the hub's when the body is straight.
    """
    stem_radius = 0.25 * params.cup_inner_radius_m
    tip.add_geom(
        name=f"{side}_stem",
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        fromto=_rv([0, 0, actuator.tip_length_m, 0, params.stem_length_m, actuator.tip_length_m]),
        size=[_r(stem_radius), 0, 0],
        mass=_r(0.25 * params.cup_mass_kg),
        contype=_ROBOT_CONTYPE,
        conaffinity=_ROBOT_CONAFFINITY,
        material="crawler_cup",
    )
    cup = tip.add_body(
        name=f"{side}_cup",
        pos=_rv([0.0, params.stem_length_m, actuator.tip_length_m]),
        quat=_mat_quat(base_axes.T),
    )
    for axis, dof, stiffness in (
        ((0, 1, 0), "pitch", params.bellows_pitch_stiffness_nm_per_rad),
        ((1, 0, 0), "roll", params.bellows_roll_stiffness_nm_per_rad),
    ):
        joint = cup.add_joint(
            name=f"{side}_bellows_{dof}",
            type=mujoco.mjtJoint.mjJNT_HINGE,
            axis=list(axis),
            range=[-1.6, 1.6],
        )
        joint.stiffness = [_r(stiffness), 0.0, 0.0]
        joint.damping = [_r(params.bellows_damping_nm_s_per_rad), 0.0, 0.0]
    cup.add_geom(
        name=f"{side}_cup_pad",
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[_r(params.cup_outer_radius_m), _r(0.5 * params.cup_thickness_m), 0],
        pos=[0, 0, _r(-0.5 * params.cup_thickness_m)],
        mass=_r(0.75 * params.cup_mass_kg),
        friction=mjcf.friction(_r(params.friction)),
        solref=[_r(params.cup_contact_timeconst_s), 1.0],
        contype=_ROBOT_CONTYPE,
        conaffinity=_ROBOT_CONAFFINITY,
        # Adhesion acts on contacts inside the margin; the gap keeps them from pushing there.
        margin=0.001,
        gap=0.001,
        material="crawler_cup",
    )
    cup.add_site(
        name=f"{side}_cup_center",
        pos=[0, 0, _r(-params.cup_thickness_m)],
        size=[0.001, 0, 0],
        group=4,
    )


def _adapt_finger_geoms(spec: mujoco.MjSpec) -> None:
    """Crawler-local settings on the fingers' geoms: no self-contact, tip pad visual only.

    The fingertip pad of `add_finger` is the sucker mount here (ASSUMPTION).
    """
    for geom in spec.geoms:
        if geom.name.endswith("_tip_pad"):
            geom.contype, geom.conaffinity, geom.group = 0, 0, 2
        elif geom.contype != 0 or geom.conaffinity != 0:
            geom.contype, geom.conaffinity = _ROBOT_CONTYPE, _ROBOT_CONAFFINITY


@functools.lru_cache(maxsize=4)
def robot_xml(params: CrawlerParams = DEFAULT_CRAWLER) -> str:
    """The generated `models/fourchamber/crawler.xml`."""
    return mjcf.tidy_xml(crawler_spec(params).to_xml())


def scene_xml(params: CrawlerParams = DEFAULT_CRAWLER, extra_worldbody: str = "") -> str:
    """The crawler on a floor (`models/fourchamber/crawler_scene.xml` when no extras)."""
    # MuJoCo takes the larger friction of a pair: the floor carries the lowest a cup can have,
    # so each cup's own (set by the drive) is the one its contacts use.
    floor_friction = _r(min(params.friction, params.vented_cup_friction))
    floor = f"""    <light name="top" pos="0 0 1.5" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.05" material="grid" contype="{FLOOR_CONTYPE}"
          conaffinity="{FLOOR_CONAFFINITY}" friction="{mjcf.friction_xml(floor_friction)}"
          solref="{_r(params.cup_contact_timeconst_s)} 1"/>
    <camera name="side" pos="0.1 -0.45 0.12" xyaxes="1 0 0 0 0.26 0.97"/>
"""
    return mjcf.scene_xml(
        "crawler scene", ROBOT_FILE, floor + extra_worldbody, center="0 0 0.02", extent=0.25
    )


def generated_files() -> dict[str, str]:
    """The crawler's generated files under `models/fourchamber/` (path -> text)."""
    return {ROBOT_FILE: robot_xml(), SCENE_FILE: scene_xml()}


def assets(params: CrawlerParams = DEFAULT_CRAWLER) -> dict[str, bytes]:
    """Files a crawler scene string includes, the robot generated in memory (no file read)."""
    return mjcf.scene_assets(ROBOT, {ROBOT_FILE: robot_xml(params)})


def actuator_bend(mjmodel: mujoco.MjModel, data: mujoco.MjData, side: str) -> analytic.Bend:
    """(phi, theta_t) of one actuator now: its tip axis in its base frame (as `finger.bend_of`)."""
    base = data.xmat[mjmodel.body(f"{side}_base").id].reshape(3, 3)
    tip = data.site_xmat[mjmodel.site(f"{side}_tip_site").id].reshape(3, 3)
    axis = base.T @ tip[:, 2]
    angle = math.acos(max(-1.0, min(1.0, float(axis[2]))))
    direction = math.atan2(axis[1], axis[0]) if angle > 1e-9 else 0.0
    return analytic.Bend(direction_rad=direction, angle_rad=angle)


def compile_scene(
    params: CrawlerParams = DEFAULT_CRAWLER, extra_worldbody: str = ""
) -> mujoco.MjModel:
    """Compile the crawler scene (optionally with extra world geoms, e.g. a target marker)."""
    return mujoco.MjModel.from_xml_string(scene_xml(params, extra_worldbody), assets(params))
