"""MjSpec builder of the four-chamber finger (`models/fourchamber/finger.xml`, `scene.xml`).

One unit is a rigid box with two orthogonal hinges at its centre (`bend_x_i`, `bend_y_i`) on a
linear spring K, the connector unit at the base and a compliant tip pad; two fixed tendons
(`bend_x`, `bend_y`, coefficient 1 on every unit's hinge) and their motors carry the chamber
pressures' moment (`finger.chamber_controls` / `finger.FingerDrive` set it). The gripper and the
crawler build on `add_finger`, `add_finger_actuation` and `new_spec`.
"""

from __future__ import annotations

import math

import mujoco

from softjump import mjcf, paths
from softjump.fourchamber.finger import ROBOT, FingerHandles, FingerMechanics
from softjump.fourchamber.params import DEFAULT, ActuatorParams
from softjump.mjcf import significant as _r
from softjump.mjcf import significant_all as _rv

ROBOT_FILE = "finger.xml"
# ASSUMPTION (numerical): hinge armature that puts one unit's mode at this frequency, far above the
# pneumatic bandwidth (1/195 ms) but slow enough for a 1 ms step; the real unit mode is ~500 Hz.
_UNIT_MODE_HZ = 60.0
# ASSUMPTION: silicone-on-object friction (sliding, torsional, rolling), typical of cured
# silicone on glass/plastic; models/fourchamber/README.md.
FINGER_FRICTION = (1.0, *mjcf.SPIN_ROLL_FRICTION)
# ASSUMPTION: compliant fingertip (seed 001 §5.1): contact time constant and impedance giving a
# few mm of indentation under grasp loads; the unit bodies use MuJoCo's default (stiff) contact.
TIP_SOLREF = (0.01, 1.0)
TIP_SOLIMP = (0.7, 0.95, 0.004, 0.5, 2.0)
TIMESTEP_S = 0.001
# Collision bits: a finger's geoms never touch each other (the real body is one continuous part),
# but touch the floor and props (contype 1, conaffinity 1 by default).
FINGER_CONTYPE = 2
FINGER_CONAFFINITY = 1


def _tip_mass_kg(params: ActuatorParams) -> float:
    """Silicone tip pad: a rounded cap filling ~60 % of its bounding box (ASSUMPTION)."""
    return params.density_kg_m3 * params.outer_width_m**2 * params.tip_length_m * 0.6


def finger_mass_kg(params: ActuatorParams = DEFAULT) -> float:
    """Connector + n units + tip pad, kg."""
    connector = params.density_kg_m3 * params.outer_width_m**2 * params.connector_length_m
    return connector + params.n_units * params.unit_mass_kg() + _tip_mass_kg(params)


def add_finger(
    parent_body: mujoco.MjsBody,
    params: ActuatorParams = DEFAULT,
    prefix: str = "finger_",
    calibration=None,
    pos=(0.0, 0.0, 0.0),
    quat=(1.0, 0.0, 0.0, 0.0),
    mechanics: FingerMechanics | None = None,
) -> FingerHandles:
    """Add one finger under `parent_body` (its base at `pos`/`quat`, growing along +z)."""
    mech = mechanics or FingerMechanics.load(params, calibration)
    half_w = 0.5 * params.outer_width_m
    l_u = params.unit_length_m
    solid = l_u - params.gap_m
    unit_mass = params.unit_mass_kg()
    stiffness = mech.stiffness_nm_per_rad
    armature = stiffness / (2.0 * math.pi * _UNIT_MODE_HZ) ** 2
    tip_mass = _tip_mass_kg(params)

    base = parent_body.add_body(name=f"{prefix}base", pos=_rv(pos), quat=_rv(quat))
    base.add_geom(
        name=f"{prefix}connector",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=_rv([half_w, half_w, 0.5 * params.connector_length_m]),
        pos=[0, 0, _r(0.5 * params.connector_length_m)],
        material=f"{ROBOT}_silicone_dark",
        contype=FINGER_CONTYPE,
        conaffinity=FINGER_CONAFFINITY,
        mass=_r(
            params.density_kg_m3 * params.outer_width_m**2 * params.connector_length_m
        ),  # solid
    )
    names_x, names_y, bodies = [], [], []
    body = base
    for i in range(params.n_units):
        z = params.connector_length_m + 0.5 * l_u if i == 0 else l_u
        body = body.add_body(name=f"{prefix}unit_{i}", pos=[0, 0, _r(z)])
        bodies.append(body.name)
        # Distal inertia about this hinge (point masses at unit centres, plus the tip).
        arms = [(j - i) * l_u for j in range(i, params.n_units)]
        distal = sum(unit_mass * a * a for a in arms)
        distal += tip_mass * ((params.n_units - i - 0.5) * l_u + 0.5 * params.tip_length_m) ** 2
        damping = 2.0 * params.damping_ratio * math.sqrt(stiffness * (distal + armature))
        for axis, names in (((1, 0, 0), names_x), ((0, 1, 0), names_y)):
            joint = body.add_joint(
                name=f"{prefix}bend_{'xy'[axis.index(1)]}_{i}",
                type=mujoco.mjtJoint.mjJNT_HINGE,
                axis=list(axis),
                range=[-0.5, 0.5],
            )
            joint.stiffness = [_r(stiffness), 0.0, 0.0]
            joint.damping = [_r(damping), 0.0, 0.0]
            joint.armature = _r(armature)
            names.append(joint.name)
        body.add_geom(
            name=f"{prefix}unit_geom_{i}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=_rv([half_w, half_w, 0.5 * solid]),
            material=f"{ROBOT}_silicone",
            mass=_r(unit_mass),
            friction=list(FINGER_FRICTION),
            contype=FINGER_CONTYPE,
            conaffinity=FINGER_CONAFFINITY,
        )
    tip = body.add_body(name=f"{prefix}tip", pos=[0, 0, _r(0.5 * l_u)])
    tip.add_site(name=f"{prefix}tip_site", pos=[0, 0, 0], size=[_r(0.2 * half_w), 0, 0])
    tip_geom = tip.add_geom(
        name=f"{prefix}tip_pad",
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        size=[_r(0.9 * half_w), _r(0.5 * params.tip_length_m), 0],
        pos=[0, 0, _r(0.5 * params.tip_length_m)],
        material=f"{ROBOT}_tip",
        mass=_r(tip_mass),
        friction=list(FINGER_FRICTION),
        contype=FINGER_CONTYPE,
        conaffinity=FINGER_CONAFFINITY,
        solref=list(TIP_SOLREF),
        solimp=list(TIP_SOLIMP),
        condim=4,
        priority=1,  # the tip's own contact values govern (not a mix with the object's default)
    )
    return FingerHandles(
        prefix=prefix,
        base_body=base.name,
        unit_bodies=tuple(bodies),
        tip_body=tip.name,
        joints_x=tuple(names_x),
        joints_y=tuple(names_y),
        tendons=(f"{prefix}bend_x", f"{prefix}bend_y"),
        actuators=(f"{prefix}bend_x", f"{prefix}bend_y"),
        tip_site=f"{prefix}tip_site",
        tip_geom=tip_geom.name,
    )


def add_finger_actuation(
    spec: mujoco.MjSpec, handles: FingerHandles, mechanics: FingerMechanics
) -> None:
    """The two fixed tendons and motors of a finger (spec-level elements, added after bodies)."""
    limit = _r(1.05 * mechanics.max_moment_nm)
    for tendon_name, joints in zip(
        handles.tendons, (handles.joints_x, handles.joints_y), strict=True
    ):
        tendon = spec.add_tendon(name=tendon_name)
        for joint in joints:
            tendon.wrap_joint(joint, 1.0)
        actuator = spec.add_actuator(name=tendon_name, target=tendon_name)
        actuator.trntype = mujoco.mjtTrn.mjTRN_TENDON
        actuator.set_to_motor()
        actuator.ctrlrange = [-limit, limit]
        actuator.ctrllimited = 1


def new_spec(model_name: str) -> mujoco.MjSpec:
    """An empty spec with the house compiler and options (radians, SI, implicitfast)."""
    spec = mujoco.MjSpec()
    spec.modelname = model_name
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    spec.option.timestep = TIMESTEP_S
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    for name, rgba in (
        ("silicone", (0.85, 0.85, 0.8, 1)),
        ("silicone_dark", (0.55, 0.6, 0.65, 1)),
        ("tip", (0.9, 0.45, 0.2, 1)),
    ):
        spec.add_material(name=f"{ROBOT}_{name}", rgba=list(rgba))
    return spec


def finger_spec(params: ActuatorParams = DEFAULT, calibration=None) -> tuple:
    """One finger hanging from a fixed mount (base frame x = world x, finger along world -z)."""
    mech = FingerMechanics.load(params, calibration)
    spec = new_spec("fourchamber finger")
    mount = spec.worldbody.add_body(name="mount", pos=[0, 0, _r(params.total_length_m + 0.03)])
    mount.add_geom(
        name="mount_plate",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[0.015, 0.015, 0.003],
        pos=[0, 0, 0.003],
        material=f"{ROBOT}_silicone_dark",
        contype=0,
        conaffinity=0,
    )
    handles = add_finger(mount, params, "finger_", quat=(0.0, 1.0, 0.0, 0.0), mechanics=mech)
    add_finger_actuation(spec, handles, mech)
    spec.worldbody.add_camera(name="front", pos=[0, -0.25, 0.04], xyaxes=[1, 0, 0, 0, 0, 1])
    cam = spec.worldbody.add_camera(name="tracking", pos=[0.15, -0.15, 0.08])
    cam.mode = mujoco.mjtCamLight.mjCAMLIGHT_TARGETBODYCOM
    cam.targetbody = handles.tip_body
    spec.add_key(name="home", qpos=[0.0] * (2 * params.n_units))
    return spec, handles, mech


def robot_xml(params: ActuatorParams = DEFAULT) -> str:
    """`models/fourchamber/finger.xml`: one finger on a fixed mount."""
    spec, _, _ = finger_spec(params)
    return mjcf.tidy_xml(spec.to_xml())


def scene_xml() -> str:
    """`models/fourchamber/scene.xml`: the finger with light, floor and the shared visuals."""
    worldbody = (
        '    <light name="top" pos="0 0 0.6" dir="0 0 -1" directional="true"/>\n'
        '    <geom name="floor" type="plane" size="0.3 0.3 0.01" material="grid"/>\n'
    )
    return mjcf.scene_xml(
        "fourchamber finger scene", ROBOT_FILE, worldbody, center="0 0 0.05", extent=0.15
    )


def generated_files() -> dict[str, str]:
    """The finger's generated files under `models/fourchamber/` (path -> text)."""
    return {ROBOT_FILE: robot_xml(), "scene.xml": scene_xml()}


def assets() -> dict[str, bytes]:
    """Files a finger scene string includes when compiled from memory (dm_control style)."""
    committed = (paths.robot_dir(ROBOT) / ROBOT_FILE).read_bytes()
    return mjcf.scene_assets(ROBOT, {ROBOT_FILE: committed})
