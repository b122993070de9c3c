"""MJCF of the jumper, generated from `JumperParams` with MjSpec, and the scenes that include it.

The seed's kinematic model (seed 000 §3.2, Fig. 3A): a rigid frame (tube, cap, part F) on a free
joint and an active bar (part B) on a hinge whose torsional spring stores U_t at theta_1 and none
at theta_2. A `latch` equality holds the bar at theta_1 until the shell snaps; `release_latch`
loads the spring with the snap energy and frees the bar. The supply pressure is an actuator with
first-order dynamics (its activation is the chamber pressure) and no force: the pressure acts
through the snap, not through a torque.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import mujoco
import numpy as np

from softjump import mjcf
from softjump.jumper import geometry
from softjump.jumper.analytic import SnapModel
from softjump.jumper.params import DEFAULT_PARAMS, JumperParams

ROBOT_FILE = "jumper.xml"


_r = mjcf.significant  # 4 significant digits (house style: no exporter noise)
_rv = mjcf.significant_all


def _quat_y(angle_rad: float) -> list[float]:
    return _rv([math.cos(angle_rad / 2), 0.0, math.sin(angle_rad / 2), 0.0])


def _quat_x(angle_rad: float) -> list[float]:
    return _rv([math.cos(angle_rad / 2), math.sin(angle_rad / 2), 0.0, 0.0])


def robot_spec(p: JumperParams = DEFAULT_PARAMS, snap: SnapModel | None = None) -> mujoco.MjSpec:
    """The robot alone: frame, active bar, latch, supply-pressure input, sensors, cameras."""
    snap = snap or SnapModel.load()
    spec = mujoco.MjSpec()
    spec.modelname = "jumper"
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    spec.option.timestep = _r(p.timestep_s)
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC

    main = spec.add_default("jumper", spec.default)
    main.geom.friction = mjcf.friction(_r(p.friction))
    main.geom.solref = [_r(p.contact_timeconst_s), _r(p.contact_dampratio)]
    main.geom.condim = 3
    visual, collision = mjcf.add_role_defaults(spec, main)
    bar_class = spec.add_default("bar_hinge", main)
    bar_class.joint.range = _rv([snap.theta_1_rad - 0.05, snap.theta_2_rad + 0.55])
    bar_class.joint.damping = [_r(p.bar_damping_nms_per_rad), 0, 0]
    bar_class.joint.armature = _r(p.bar_armature_kg_m2)
    pressure_class = spec.add_default("supply_pressure", main)
    pressure_class.actuator.ctrlrange = [0.0, _r(p.max_pressure_pa)]

    for name, rgba in (
        ("jumper_silicone", [0.85, 0.85, 0.8, 1.0]),
        ("jumper_cap", [0.55, 0.6, 0.65, 1.0]),
        ("jumper_active", [0.9, 0.45, 0.2, 1.0]),
    ):
        spec.add_material(name=name, rgba=rgba)

    frame_mass = geometry.frame_properties(p)
    r_out = p.tube_outer_radius_m
    half_h = 0.5 * p.tube_height_m
    frame = spec.worldbody.add_body(name="frame", pos=[0.0, 0.0, _r(half_h)], childclass="jumper")
    frame.add_freejoint(name="root")
    frame.explicitinertial = True
    frame.mass = _r(frame_mass.mass_kg)
    frame.ipos = _rv(frame_mass.com_m)
    principal, axes = np.linalg.eigh(frame_mass.inertia_kg_m2)
    if np.linalg.det(axes) < 0:
        axes[:, 0] *= -1.0
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, axes.flatten())
    frame.inertia = _rv(principal)
    frame.iquat = _rv(quat)
    body_half = 0.5 * (p.tube_height_m + p.cap_thickness_m)
    frame.add_geom(
        name="frame_collision",
        default=collision,
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[_r(r_out), _r(body_half), 0],
        pos=[0, 0, _r(body_half - half_h)],
    )
    frame.add_geom(
        name="tube",
        default=visual,
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[_r(r_out), _r(half_h), 0],
        material="jumper_silicone",
    )
    frame.add_geom(
        name="cap",
        default=visual,
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[_r(r_out), _r(0.5 * p.cap_thickness_m), 0],
        pos=[0, 0, _r(half_h + 0.5 * p.cap_thickness_m)],
        material="jumper_cap",
    )
    frame.add_geom(
        name="part_f",
        default=visual,
        type=mujoco.mjtGeom.mjGEOM_ELLIPSOID,
        size=_rv([p.shell_base_radius_m, p.shell_base_radius_m, p.shell_rise_m]),
        pos=[0, 0, _r(-half_h)],
        material="jumper_cap",
    )
    frame.add_site(name="centroid", size=[0.001, 0, 0], group=4)
    frame.add_camera(
        name="tracking",
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
        pos=[0.0, -0.3, 0.08],
        quat=_quat_x(1.31),
        fovy=45,
    )

    # ASSUMPTION (models/jumper/README.md): theta is measured from a frame line tilted so that
    # the bar lies on the bottom plane at theta_1; the whole stroke theta_1 -> theta_2 then
    # pushes the ground ("stress-free after the impact", seed 000 §3.2).
    bar = frame.add_body(
        name="active_bar",
        pos=_rv(geometry.bar_hinge_position_m(p)),
        quat=_quat_y(geometry.bar_reference_angle_rad(snap.theta_1_rad)),
    )
    bar.explicitinertial = True
    bar.mass = _r(geometry.bar_mass_kg(p))
    bar.ipos = [0, 0, _r(0.5 * p.bar_length_m)]
    i_bar = geometry.bar_inertia_kg_m2(p)
    i_axial = 0.5 * bar.mass * (0.5 * p.shell_thickness_m) ** 2
    bar.inertia = _rv([i_bar, i_bar, i_axial])
    bar.add_joint(
        name="bar_hinge",
        default=bar_class,
        type=mujoco.mjtJoint.mjJNT_HINGE,
        axis=[0, 1, 0],
        stiffness=[0.0, 0.0, 0.0],  # loaded with U_t by release_latch() when the shell snaps
        springref=_r(snap.theta_2_rad),
    )
    bar.add_geom(
        name="bar_collision",
        default=collision,
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        size=[_r(0.5 * p.shell_thickness_m), _r(0.5 * p.bar_length_m), 0],
        pos=[0, 0, _r(0.5 * p.bar_length_m)],
    )
    bar.add_geom(
        name="part_b",
        default=visual,
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=_rv([0.5 * p.shell_thickness_m, 0.4 * p.shell_base_radius_m, 0.5 * p.bar_length_m]),
        pos=[0, 0, _r(0.5 * p.bar_length_m)],
        material="jumper_active",
    )
    bar.add_site(name="bar_tip", pos=[0, 0, _r(p.bar_length_m)], size=[0.0005, 0, 0], group=4)

    latch = spec.add_equality(
        name="latch",
        type=mujoco.mjtEq.mjEQ_JOINT,
        name1="bar_hinge",
        solref=[_r(20 * p.timestep_s), 1.0],
    )
    latch.data[:5] = [_r(snap.theta_1_rad), 0, 0, 0, 0]

    act = spec.add_actuator(
        name="supply_pressure",
        default=pressure_class,
        target="bar_hinge",
        trntype=mujoco.mjtTrn.mjTRN_JOINT,
    )
    act.dyntype = mujoco.mjtDyn.mjDYN_FILTEREXACT
    act.dynprm[0] = _r(p.pulse_time_constant_s)
    act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
    act.gainprm[0] = 0.0  # the pressure acts through the snap, not as a torque
    act.biastype = mujoco.mjtBias.mjBIAS_NONE

    spec.add_sensor(
        name="framepos_centroid",
        type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
        objtype=mujoco.mjtObj.mjOBJ_SITE,
        objname="centroid",
    )
    spec.add_sensor(
        name="framelinvel_centroid",
        type=mujoco.mjtSensor.mjSENS_FRAMELINVEL,
        objtype=mujoco.mjtObj.mjOBJ_SITE,
        objname="centroid",
    )
    spec.add_sensor(
        name="jointpos_bar_hinge",
        type=mujoco.mjtSensor.mjSENS_JOINTPOS,
        objtype=mujoco.mjtObj.mjOBJ_JOINT,
        objname="bar_hinge",
    )
    home = spec.add_key(name="home")
    home.qpos = [0, 0, _r(half_h), 1, 0, 0, 0, _r(snap.theta_1_rad)]
    home.act = [0.0]
    return spec


def surface_contact_xml() -> str:
    """Friction and solref of every rigid surface the robot meets (floor, pillar, bottle): the
    robot's own contact values (README: friction 0.8, 2e-4 s), so MuJoCo's mix of the two
    geoms is those values rather than an average with its 0.02 s default."""
    p = JumperParams()
    return (
        f'friction="{mjcf.friction_xml(_r(p.friction))}" '
        f'solref="{_r(p.contact_timeconst_s)} {_r(p.contact_dampratio)}"'
    )


def _scene_text(title: str, body: str, extra_assets: str = "") -> str:
    floor = (
        '    <light name="top" pos="0 0 1.5" dir="0 0 -1" directional="true"/>\n'
        '    <geom name="floor" type="plane" size="1 1 0.05" material="grid"\n'
        f"          {surface_contact_xml()}/>\n"
        '    <camera name="side" pos="0.06 -0.5 0.1" xyaxes="1 0 0 0 0.1 1"/>\n'
    )
    return mjcf.scene_xml(
        title, ROBOT_FILE, floor + body, center="0.05 0 0.05", extent=0.3, assets=extra_assets
    )


@dataclasses.dataclass(frozen=True)
class Pillar:
    """A square pillar: near face `distance_m` ahead of the robot's centroid, top at `height_m`."""

    distance_m: float
    height_m: float
    width_m: float = 0.05  # ASSUMPTION: 50 mm square top (the seed does not size the pillars)

    @property
    def target_point_m(self) -> tuple[float, float]:
        """Where the seed's search wants C: (l_p + r_o, h_p + r_o) (seed 000 §3.3)."""
        r_o = JumperParams().tube_inner_radius_m
        return self.distance_m + r_o, self.height_m + r_o


def pillar_body(pillar: Pillar) -> str:
    half = 0.5 * pillar.width_m
    return (
        f'    <geom name="pillar" type="box" material="prop" {surface_contact_xml()}\n'
        f'          size="{_r(half)} {_r(half)} {_r(0.5 * pillar.height_m)}"\n'
        f'          pos="{_r(pillar.distance_m + half)} 0 {_r(0.5 * pillar.height_m)}"/>\n'
    )


DEFAULT_PILLAR = Pillar(distance_m=0.08, height_m=0.13)  # seed 000 §3.3, Fig. 4C


def scene_xml() -> str:
    return _scene_text("jumper scene", "")


def pillar_scene_xml(pillar: Pillar = DEFAULT_PILLAR) -> str:
    return _scene_text("jumper pillar scene", pillar_body(pillar))


def bottle_scene_xml() -> str:
    from softjump.jumper import bottle

    return _scene_text(
        "jumper bottle scene",
        bottle.worldbody_xml(bottle.Bottle(), surface_contact_xml()),
        extra_assets=bottle.asset_xml(),
    )


@functools.lru_cache(maxsize=4)
def robot_xml(p: JumperParams = DEFAULT_PARAMS, snap: SnapModel | None = None) -> str:
    """The robot's MJCF for parameters `p` and shell calibration `snap` (shipped if None)."""
    return mjcf.tidy_xml(robot_spec(p, snap or SnapModel.load()).to_xml())


def generated_files() -> dict[str, str]:
    """Every generated file of `models/jumper/`, path -> text."""
    from softjump.jumper import bottle

    return {
        ROBOT_FILE: robot_xml(),
        "scene.xml": scene_xml(),
        "scene_pillar.xml": pillar_scene_xml(),
        "scene_bottle.xml": bottle_scene_xml(),
        bottle.VISUAL_MESH: bottle.visual_mesh_obj(bottle.Bottle()),
    }


def assets() -> dict[str, bytes]:
    """Files a scene XML string needs when compiled from memory (dm_control style)."""
    from softjump import paths

    committed = (paths.robot_dir("jumper") / ROBOT_FILE).read_bytes()
    return mjcf.scene_assets("jumper", {ROBOT_FILE: committed})


def compile_scene(xml: str) -> mujoco.MjModel:
    """Compile a scene XML string against the committed robot and assets."""
    return mujoco.MjModel.from_xml_string(xml, assets())


def release_latch(
    model: mujoco.MjModel, data: mujoco.MjData, total_energy_j: float, snap: SnapModel
) -> None:
    """The shell snaps: load the hinge spring with U_t (Eq. 5) and free the bar.

    The stiffness uses the bar's actual latched angle and the model's spring reference, so the
    spring holds exactly U_t whatever rounding the MJCF applied to theta_1 and theta_2.
    """
    joint = model.joint("bar_hinge")
    theta = float(data.qpos[joint.qposadr[0]])
    theta_2 = float(model.qpos_spring[joint.qposadr[0]])
    if abs(theta - theta_2) < 1e-3:
        theta = snap.theta_1_rad
    model.jnt_stiffness[joint.id] = 2.0 * total_energy_j / (theta - theta_2) ** 2
    data.eq_active[model.equality("latch").id] = 0


def reset_latch(model: mujoco.MjModel, data: mujoco.MjData) -> None:
    """Before the snap: the energy sits in the shell, the spring is unloaded, the bar latched."""
    model.jnt_stiffness[model.joint("bar_hinge").id] = 0.0
    data.eq_active[model.equality("latch").id] = 1


def spring_energy_j(model: mujoco.MjModel, data: mujoco.MjData) -> float:
    """Potential energy in the bar's torsional spring, k (theta - theta_2)^2 / 2."""
    joint = model.joint("bar_hinge")
    theta = data.qpos[joint.qposadr[0]]
    theta_2 = model.qpos_spring[joint.qposadr[0]]
    return 0.5 * float(joint.stiffness[0]) * float(theta - theta_2) ** 2
