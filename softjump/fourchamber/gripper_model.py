"""MjSpec builder of the three-finger gripper of seed 001 §5.1, its objects and the screw socket.

Three four-chamber actuators hang from a palm at 120 deg, each oriented so that its chambers 1+2
(phi = 90 deg) bend it toward the palm axis (closing) and chambers 4+1 / 2+3 (phi = 0 / 180 deg)
bend it tangentially (twisting, seed Fig. 18). The palm rides on a vertical slide driven by a
position servo (the arm). Objects (seed §5.1: bulb, optical disk, glass, tennis ball) are free
bodies parked beside the table; a task moves the one drawn for the episode under the palm and
sets the flange's finger circle for it (44 mm; 32 mm for the optical disk, held on edge). A
screw socket holds a second bulb on a thread joint (hinge + slide coupled by the pitch).
The pressure drive, the grasp protocol and the screwing gait are in `gripper`.
"""

from __future__ import annotations

import dataclasses
import math
import xml.etree.ElementTree as ET

import mujoco
import numpy as np

from softjump import mjcf, paths, validation
from softjump.fourchamber import finger_model
from softjump.fourchamber.finger import ROBOT, FingerHandles, FingerMechanics
from softjump.fourchamber.params import DEFAULT, ActuatorParams
from softjump.mjcf import significant as _r

N_FINGERS = 3
SOCKET_TOP_M = 0.024  # socket rim height over the table (m)
_THREAD_TIMECONST_S = 0.002  # constraint time constant of the thread coupling (2 timesteps)
# ASSUMPTION (numerical): MuJoCo's noslip post-solver iterations. Its soft friction lets an
# object held below its friction limit creep (a 30 g glass slid 25 mm in the 2 s hold at 12 % of
# mu N); static friction does not creep, and 5 iterations stop it (< 0.3 mm in the hold).
NOSLIP_ITERATIONS = 5
FINGER_PREFIXES = tuple(f"finger{i}_" for i in range(N_FINGERS))


@dataclasses.dataclass(frozen=True)
class GraspObject:
    """A seed object as primitives: `kind` sphere / cylinder / bulb; sizes in m, mass in kg."""

    name: str
    kind: str
    radius_m: float
    height_m: float
    mass_kg: float
    friction: float
    note: str


# ASSUMPTION (seed 001 §5.1 names the objects, not their sizes): standard items.
OBJECTS = {
    "ball": GraspObject("ball", "sphere", 0.0335, 0.067, 0.058, 0.9,
                        "ITF tennis ball: 65.4-68.6 mm, 56.0-59.4 g"),
    "bulb": GraspObject("bulb", "bulb", 0.030, 0.105, 0.030, 0.6,
                        "A60 E27 incandescent bulb: 60 mm globe, 105 mm long, ~30 g"),
    "disk": GraspObject("disk", "disk", 0.060, 0.0012, 0.016, 0.5,
                        "ECMA-130 optical disk: 120 mm, 1.2 mm thick, ~16 g"),
    "glass": GraspObject("glass", "cylinder", 0.0325, 0.090, 0.100, 0.6,
                         "small thin-walled drinking glass: 65 mm x 90 mm, 100 g"),
}  # fmt: skip


@dataclasses.dataclass(frozen=True)
class GripperParams:
    """Palm, arm and socket of the gripper scene (SI)."""

    # ASSUMPTION (seed Fig. 16 gives no dimensions): finger axes on a 44 mm circle, so the open
    # fingers (16 mm wide) clear the 67 mm tennis ball by 2.5 mm.
    finger_circle_radius_m: float = 0.044
    palm_mass_kg: float = 0.060  # ASSUMPTION: printed flange and screws (seed Fig. 16, parts 1-2)
    # ASSUMPTION: the arm holding the palm, a stiff position servo (stiffness, damping ratio).
    arm_stiffness_n_per_m: float = 3000.0
    arm_damping_ratio: float = 1.0
    # E27 Edison screw, IEC 60061-1: 7 threads per inch.
    thread_pitch_m: float = 0.0254 / 7.0
    seated_depth_m: float = 0.004  # ASSUMPTION: travel from the start pose to seated (~1.1 turns)
    # ASSUMPTION: thread friction torque of a bulb in a sprung socket contact.
    thread_friction_nm: float = 0.002
    table_friction: float = 0.8  # ASSUMPTION: table/object
    # ASSUMPTION (seed Fig. 16: fingers screwed to a flange; radial slots assumed): the fingers
    # are set on a 32 mm circle for the optical disk. Pinching a sheet on edge needs fingers on
    # both sides of its plane; the best plane (y = R/4) leaves every finger 0.75 R from it, and
    # a finger's pad reaches 35 mm sideways at 100 kPa (63 deg). At R = 44 mm (33 mm away) it
    # only touches at full bend (2 mN); at 32 mm (24 mm away) they press it at 37-42 deg of bend
    # (free: 46-60 deg), 0.45 N in all.
    disk_finger_circle_radius_m: float = 0.032


DEFAULT_GRIPPER = GripperParams()


@dataclasses.dataclass(frozen=True)
class GripperHandles:
    fingers: tuple[FingerHandles, ...]
    palm_body: str
    lift_joint: str
    lift_actuator: str
    objects: tuple[str, ...]
    screw_bulb_body: str
    screw_hinge: str
    screw_slide: str


def finger_circle_for(obj: GraspObject, params: GripperParams = DEFAULT_GRIPPER) -> float:
    """Finger circle radius (m) the flange is set to for object `obj` (disk: the inner circle)."""
    if obj.kind == "disk":
        return params.disk_finger_circle_radius_m
    return params.finger_circle_radius_m


def disk_plane_y_m(params: GripperParams = DEFAULT_GRIPPER) -> float:
    """The on-edge disk's plane (world y, m): R/4, equidistant (0.75 R) from all three fingers."""
    return 0.25 * params.disk_finger_circle_radius_m


def finger_base_pos(finger: int, radius_m: float) -> np.ndarray:
    """Base position of finger `finger` under the palm on a circle of `radius_m` (finger 0 on +y)."""
    alpha = math.pi / 2 + 2 * math.pi * finger / N_FINGERS
    return radius_m * np.array([math.cos(alpha), math.sin(alpha), 0.0])


def set_finger_circle(mjmodel: mujoco.MjModel, handles: GripperHandles, radius_m: float) -> None:
    """Move the finger bases onto a circle of `radius_m` (the flange's slot setting), in place."""
    for i, finger in enumerate(handles.fingers):
        mjmodel.body_pos[mjmodel.body(finger.base_body).id] = finger_base_pos(i, radius_m)


def palm_height_for(obj: GraspObject, actuator: ActuatorParams = DEFAULT) -> float:
    """Palm height (m) over the table that puts the finger's mid-length at the object's middle."""
    if obj.kind == "disk":  # on edge, 120 mm tall: the fingers pinch its upper part
        return 2.0 * obj.radius_m + 0.006
    mid = 0.5 * obj.height_m if obj.kind != "bulb" else obj.height_m - obj.radius_m
    return max(obj.height_m + 0.003, mid + 0.55 * actuator.total_length_m)


def screw_palm_height(actuator: ActuatorParams = DEFAULT, params=None) -> float:
    """Palm height (m) over the bulb standing in its socket at the first thread catch."""
    params = params or DEFAULT_GRIPPER
    bulb = OBJECTS["bulb"]
    base = SOCKET_TOP_M + params.seated_depth_m
    return base + max(
        bulb.height_m + 0.003, bulb.height_m - bulb.radius_m + 0.55 * actuator.total_length_m
    )


def gripper_spec(
    actuator: ActuatorParams = DEFAULT,
    params: GripperParams = DEFAULT_GRIPPER,
    mechanics: FingerMechanics | None = None,
    scene: str = "grasp",
) -> tuple[mujoco.MjSpec, GripperHandles, FingerMechanics]:
    """The gripper over a table: `scene` "grasp" (the four objects, parked) or "screw" (socket).

    In "screw" the bulb stands in its socket under the palm, on the thread joint.
    """
    if scene not in ("grasp", "screw"):
        raise validation.InputError(f"unknown gripper scene {scene!r}; known: grasp, screw")
    mech = mechanics or FingerMechanics.load(actuator)
    spec = finger_model.new_spec("fourchamber gripper")
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.option.noslip_iterations = NOSLIP_ITERATIONS
    for name, rgba in (
        ("table", (0.3, 0.35, 0.4, 1)),
        ("prop", (0.8, 0.75, 0.3, 1)),
        ("glass", (0.6, 0.8, 0.9, 0.5)),
        ("metal", (0.7, 0.7, 0.72, 1)),
    ):
        spec.add_material(name=f"{ROBOT}_{name}", rgba=list(rgba))
    _add_reward_materials(spec)
    world = spec.worldbody
    world.add_geom(
        name="table", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0.5, 0.5, 0.01],
        material=f"{ROBOT}_table", friction=mjcf.friction(params.table_friction),
    )  # fmt: skip
    world.add_light(
        name="top", pos=[0, 0, 1.0], dir=[0, 0, -1], type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL
    )

    # Palm on the arm's vertical slide; the servo target is set by the task.
    home_z = (
        palm_height_for(OBJECTS["ball"], actuator)
        if scene == "grasp"
        else screw_palm_height(actuator, params)
    )
    palm = world.add_body(name="palm", pos=[0, 0, _r(home_z)])
    lift = palm.add_joint(name="palm_lift", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1],
                          range=[-0.05, 0.15])  # fmt: skip
    moving = params.palm_mass_kg + N_FINGERS * finger_model.finger_mass_kg(actuator)
    arm_damping = 2 * params.arm_damping_ratio * math.sqrt(params.arm_stiffness_n_per_m * moving)
    lift.damping = [_r(arm_damping), 0, 0]
    palm.add_geom(
        name="palm_plate", type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[_r(params.finger_circle_radius_m + 0.012), 0.004, 0], pos=[0, 0, 0.004],
        mass=params.palm_mass_kg, material="self",
        contype=finger_model.FINGER_CONTYPE, conaffinity=finger_model.FINGER_CONAFFINITY,
    )  # fmt: skip
    fingers = []
    for i, prefix in enumerate(FINGER_PREFIXES):
        alpha = math.pi / 2 + 2 * math.pi * i / N_FINGERS  # finger 0 on +y
        pos = finger_base_pos(i, params.finger_circle_radius_m)
        # Base frame: z down (finger hangs), y toward the palm axis (phi = 90 deg closes).
        inward = -np.array([math.cos(alpha), math.sin(alpha), 0.0])
        z = np.array([0.0, 0.0, -1.0])
        x = np.cross(inward, z)
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, np.column_stack([x, inward, z]).ravel())
        fingers.append(
            finger_model.add_finger(
                palm, actuator, prefix, pos=tuple(pos), quat=tuple(quat), mechanics=mech
            )
        )
    for handles in fingers:
        finger_model.add_finger_actuation(spec, handles, mech)
    servo = spec.add_actuator(name="palm_lift", target="palm_lift")
    servo.trntype = mujoco.mjtTrn.mjTRN_JOINT
    servo.set_to_position(kp=params.arm_stiffness_n_per_m)
    servo.ctrlrange = [-0.05, 0.15]

    names = []
    if scene == "grasp":
        for k, obj in enumerate(OBJECTS.values()):
            body = world.add_body(
                name=obj.name, pos=[0.3, _r(-0.3 + 0.2 * k), _r(0.5 * obj.height_m)]
            )
            body.add_freejoint(name=f"{obj.name}_free")
            _add_object_geoms(body, obj, obj.name)
            names.append(obj.name)
        # A cradle (two low blocks) keeps the optical disk on edge until the fingers hold it.
        cradle = world.add_body(name="cradle", pos=[0.0, 0.6, 0.0], mocap=True)
        for sign in (-1, 1):
            cradle.add_geom(
                name=f"cradle_{'ab'[sign > 0]}", type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[0.02, 0.003, 0.004], pos=[0, _r(sign * 0.0036), 0.004],
                material=f"{ROBOT}_prop",
            )  # fmt: skip
    else:
        _add_socket(spec, world, params)
    world.add_camera(name="side", pos=[0, -0.35, 0.12], xyaxes=[1, 0, 0, 0, 0.3, 1])
    cam = world.add_camera(name="tracking", pos=[0.18, -0.18, 0.2])
    cam.mode = mujoco.mjtCamLight.mjCAMLIGHT_TARGETBODYCOM
    cam.targetbody = "palm"
    # home: everything at its body position (fingers straight, objects parked, bulb at first catch).
    spec.add_key(name="home", qpos=[_r(q) for q in spec.compile().qpos0])
    handles = GripperHandles(
        fingers=tuple(fingers), palm_body="palm", lift_joint="palm_lift", lift_actuator="palm_lift",
        objects=tuple(names), screw_bulb_body="screw_bulb", screw_hinge="screw_turn",
        screw_slide="screw_advance",
    )  # fmt: skip
    return spec, handles, mech


def _add_reward_materials(spec: mujoco.MjSpec) -> None:
    """dm_control's reward colours (`self`, `effector`, `target`, each with `_default` and
    `_highlight`), as `models/common/materials.xml` defines them: the scene is generated whole,
    not through the common includes. The palm wears `self` (tinted by reward)."""
    root = ET.parse(paths.models_dir() / "common" / "materials.xml").getroot()
    for material in root.iter("material"):
        name = material.get("name")
        if name.split("_")[0] in ("self", "effector", "target"):
            spec.add_material(name=name, rgba=[float(x) for x in material.get("rgba").split()])


def _add_socket(spec: mujoco.MjSpec, world, params: GripperParams) -> None:
    """An E27 socket at the origin with the bulb on its thread: hinge + slide, coupled."""
    bulb = OBJECTS["bulb"]
    socket = world.add_body(name="socket", pos=[0.0, 0.0, 0.0])
    socket.add_geom(name="socket_cup", type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                    size=[0.02, 0.012, 0], pos=[0, 0, 0.012], material=f"{ROBOT}_metal",
                    contype=0, conaffinity=0)  # fmt: skip
    screw = socket.add_body(name="screw_bulb", pos=[0, 0, _r(SOCKET_TOP_M + params.seated_depth_m)])
    # Seated: the turn stops at the depth's angle (a limit on the hinge, where finger torques act).
    seated_turn = params.seated_depth_m * 2 * math.pi / params.thread_pitch_m
    hinge = screw.add_joint(
        name="screw_turn", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1],
        range=[_r(-seated_turn), 0.5],
    )  # fmt: skip
    hinge.solref_limit = [_THREAD_TIMECONST_S, 1.0]
    hinge.frictionloss = _r(params.thread_friction_nm)
    hinge.damping = [1e-5, 0, 0]
    screw.add_joint(name="screw_advance", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1],
                            range=[_r(-params.seated_depth_m), 0.002])  # fmt: skip
    _add_object_geoms(screw, bulb, "screw_bulb", base_at_origin=True)
    eq = spec.add_equality(name="thread", type=mujoco.mjtEq.mjEQ_JOINT)
    eq.name1, eq.name2 = "screw_turn", "screw_advance"
    # turn = (2 pi / pitch) * advance: right-hand thread, a turn about -z (clockwise from above)
    # drives the bulb down. (Written this way round the soft constraint is well scaled; with
    # advance = (pitch / 2 pi) turn MuJoCo's regularisation lets the bulb slide through it.)
    eq.data = np.array([0, _r(2 * math.pi / params.thread_pitch_m), 0, 0, 0] + [0.0] * 7)
    eq.objtype = mujoco.mjtObj.mjOBJ_JOINT
    eq.solref = [_THREAD_TIMECONST_S, 1.0]  # a stiff thread: sags < 0.1 mm under the bulb


def _add_object_geoms(body, obj: GraspObject, prefix: str, base_at_origin: bool = False) -> None:
    friction = mjcf.friction(obj.friction)
    common = {"friction": friction, "condim": 4, "material": f"{ROBOT}_prop"}
    if obj.kind == "sphere":
        body.add_geom(name=f"{prefix}_geom", type=mujoco.mjtGeom.mjGEOM_SPHERE,
                      size=[obj.radius_m, 0, 0], mass=obj.mass_kg, **common)  # fmt: skip
    elif obj.kind == "cylinder":
        body.add_geom(name=f"{prefix}_geom", type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                      size=[obj.radius_m, 0.5 * obj.height_m, 0], mass=obj.mass_kg,
                      **{**common, "material": f"{ROBOT}_glass"})  # fmt: skip
    elif obj.kind == "disk":
        body.add_geom(name=f"{prefix}_geom", type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                      size=[obj.radius_m, 0.5 * obj.height_m, 0], mass=obj.mass_kg,
                      quat=[math.sqrt(0.5), math.sqrt(0.5), 0, 0], **common)  # fmt: skip
    elif obj.kind == "bulb":
        # E27 cap (27 mm, 25 mm long) under a glass globe; origin at the body's centre or base.
        base_z = 0.0 if base_at_origin else -0.5 * obj.height_m
        cap_half = 0.0125
        globe_z = obj.height_m - obj.radius_m
        body.add_geom(name=f"{prefix}_cap", type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                      size=[0.0135, cap_half, 0], pos=[0, 0, _r(base_z + cap_half)],
                      mass=_r(0.3 * obj.mass_kg), friction=friction, material=f"{ROBOT}_metal")  # fmt: skip
        body.add_geom(name=f"{prefix}_globe", type=mujoco.mjtGeom.mjGEOM_SPHERE,
                      size=[obj.radius_m, 0, 0], pos=[0, 0, _r(base_z + globe_z)],
                      mass=_r(0.7 * obj.mass_kg), **{**common, "material": f"{ROBOT}_glass"})  # fmt: skip
    else:
        raise ValueError(f"unknown object kind {obj.kind!r}")


def object_named(name: str) -> GraspObject:
    """The seed object `name`; InputError listing the known ones."""
    if name not in OBJECTS:
        raise validation.InputError(f"unknown object {name!r}; known objects: {sorted(OBJECTS)}")
    return OBJECTS[name]


def scene_xml(
    scene: str, actuator: ActuatorParams = DEFAULT, mechanics: FingerMechanics | None = None
) -> str:
    """The whole gripper scene XML ("grasp" or "screw"), generated from `gripper_spec`."""
    spec, _, _ = gripper_spec(actuator, scene=scene, mechanics=mechanics)
    return mjcf.tidy_xml(spec.to_xml())


def generated_files() -> dict[str, str]:
    """The gripper scenes under `models/fourchamber/`, whole and self-contained (path -> text)."""
    return {"gripper_scene.xml": scene_xml("grasp"), "screw_scene.xml": scene_xml("screw")}
