"""MjSpec builder of the four-chamber finger: a chain of n units with two bending hinges each.

Mechanics (seed 001 §3 assumption 4: every unit bends by the same central angle):
- A unit is a rigid segment with two orthogonal hinges at its centre (`bend_x_i`, `bend_y_i`),
  a piecewise-constant-curvature discretisation of the bent actuator; a linear hinge spring of
  stiffness K per unit. The chamber pressures enter as one bending moment per unit, applied to
  every unit through two fixed tendons (`bend_x`, `bend_y`, coefficient 1 on each unit's hinge)
  driven by motors whose control is that moment in N m.
- `chamber_controls(pressures_pa, mechanics)` maps (p1..p4) to the two motor controls through
  the seed's superposition (`analytic.bend_from_pressures`, on the calibrated unit curves):
  tau = K (a, b) with (a, b) the hinge angles whose 7-fold chain puts the tip axis at the
  model's (phi, theta_t) (`hinge_angles_for_bend` corrects the two-hinge twist, second order in
  theta_u), so a free, weightless finger settles exactly there.
- K is the dual-chamber secant at maximum pressure, K = p_max S_dual / theta_u,dual(p_max): the
  held-straight (blocked) moment at p_max is then the balance's p_max S_dual (seed §3.1).

The finger grows along its base frame's +z; phi is measured in that frame's x-y plane from +x
(chamber 1 alone bends toward +x+y, chambers 1 and 2 toward +y).
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from softjump import calibration as calibration_files
from softjump import mjcf, paths
from softjump.calibration import pneunet_analytic
from softjump.fourchamber import analytic
from softjump.fourchamber.params import DEFAULT, ActuatorParams

ROBOT = "fourchamber"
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


@dataclasses.dataclass(frozen=True)
class FingerMechanics:
    """What the MuJoCo finger needs from the calibration: curves and the unit hinge stiffness."""

    curves: analytic.UnitCurves
    stiffness_nm_per_rad: float
    max_moment_nm: float
    source: str
    # Secant stiffness tables K(p) = blocked moment / unit angle per mode (N m/rad), on
    # `curves.pressure_pa`; used by `FingerDrive` (pressure-dependent hinge stiffness).
    secant_single_nm_per_rad: tuple[float, ...] = ()
    secant_dual_nm_per_rad: tuple[float, ...] = ()

    def secant_stiffness_nm_per_rad(self, pressures_pa: np.ndarray) -> float:
        """Hinge stiffness for chamber pressures: each superposition term's secant K(p) =
        p S / theta_u(p), weighted by the term's bend; the dual limit at zero pressure."""
        grid = self.curves.pressure_pa
        total_k, total_w = 0.0, 0.0
        for term in analytic._peel(pressures_pa):
            dual = len(term.chambers) == 2
            table = self.secant_dual_nm_per_rad if dual else self.secant_single_nm_per_rad
            weight = self.curves.angle_rad("dual" if dual else "single", term.pressure_pa)
            total_k += weight * float(np.interp(term.pressure_pa, grid, table))
            total_w += weight
        return total_k / total_w if total_w > 0.0 else self.secant_dual_nm_per_rad[0]

    @classmethod
    def load(cls, params: ActuatorParams = DEFAULT, calibration=None) -> FingerMechanics:
        """From a `fourchamber/unit` calibration (default: the committed file)."""
        cal = calibration or calibration_files.load(
            ROBOT, "unit", required=pneunet_analytic.REQUIRED
        )
        # An analytic file for another section than this finger's is recomputed for this one
        # (the moment balance is closed form), so every ActuatorParams section field acts.
        if cal.source == "analytic" and not pneunet_analytic.same_section(
            cal.inputs, params.section()
        ):
            cal = pneunet_analytic.in_memory(params.section())
        # The file's curves are one unit's; they hold for this finger only if it was computed
        # for the same unit count and covers the finger's pressure range.
        if cal.values.get("n_units", params.n_units) != params.n_units:
            raise calibration_files.CalibrationError(
                f"{cal.path or cal.name}: computed for n_units = {cal.values['n_units']!r}, the "
                f"finger has {params.n_units!r}"
            )
        if cal.values.get("max_pressure_pa", params.max_pressure_pa) < params.max_pressure_pa:
            raise calibration_files.CalibrationError(
                f"{cal.path or cal.name}: max_pressure_pa {cal.values['max_pressure_pa']!r} is "
                f"below the finger's {params.max_pressure_pa!r} Pa"
            )
        curves = analytic.UnitCurves.from_calibration(cal, params.n_units)
        dual = cal.curves["dual_chamber"]
        blocked = float(
            np.interp(params.max_pressure_pa, dual["pressure_pa"], dual["blocked_moment_nm"])
        )
        theta_u = float(
            np.interp(params.max_pressure_pa, dual["pressure_pa"], dual["unit_angle_rad"])
        )
        stiffness = blocked / theta_u
        secants = []
        for name in ("single_chamber", "dual_chamber"):
            table = cal.curves[name]
            p = np.asarray(table["pressure_pa"])
            ratio = np.divide(
                np.asarray(table["blocked_moment_nm"]), np.asarray(table["unit_angle_rad"]),
                out=np.full(p.shape, np.nan), where=p > 0,
            )  # fmt: skip
            ratio[~np.isfinite(ratio)] = ratio[np.isfinite(ratio)][0]  # p = 0: first point's
            secants.append(tuple(np.interp(curves.pressure_pa, p, ratio)))
        return cls(
            curves=curves,
            stiffness_nm_per_rad=stiffness,
            # The largest unit moment, p_max S_dual (with the secant K it is also the held-straight
            # moment at p_max, the largest of any pressures).
            max_moment_nm=stiffness * curves.max_angle_rad("dual") / params.n_units,
            source=cal.source,
            secant_single_nm_per_rad=secants[0],
            secant_dual_nm_per_rad=secants[1],
        )


@dataclasses.dataclass(frozen=True)
class FingerHandles:
    """Names of one finger's MuJoCo elements (all prefixed)."""

    prefix: str
    base_body: str
    unit_bodies: tuple[str, ...]
    tip_body: str
    joints_x: tuple[str, ...]
    joints_y: tuple[str, ...]
    tendons: tuple[str, str]
    actuators: tuple[str, str]
    tip_site: str
    tip_geom: str

    @property
    def joints(self) -> tuple[str, ...]:
        return tuple(j for pair in zip(self.joints_x, self.joints_y, strict=True) for j in pair)


def chamber_controls(
    pressures_pa, mechanics: FingerMechanics, params: ActuatorParams = DEFAULT
) -> np.ndarray:
    """Motor controls (tau_x, tau_y) in N m per unit for chamber pressures (p1..p4) in Pa.

    tau = K (a, b), where (a, b) are the hinge angles whose n-fold chain puts the tip axis at the
    model's (phi, theta_t) (`hinge_angles_for_bend`): a weightless free finger settles there.
    """
    bend = analytic.bend_from_pressures(pressures_pa, params, mechanics.curves)
    return mechanics.stiffness_nm_per_rad * hinge_angles_for_bend(bend, params.n_units)


class FingerDrive:
    """Writes one finger's pressures into MuJoCo: motor controls and the hinge stiffness.

    With `variable_stiffness` the hinge springs take the secant K(p) = p S / theta_u(p) of the
    current pressures (`FingerMechanics.secant_stiffness_nm_per_rad`) and the motors K (a, b):
    the free bend is the model's as before, and the held-straight moment is the balance's p S
    at every pressure and in both modes (a fixed K gives it only at 100 kPa, two chambers).
    Without it this is `chamber_controls` with the MJCF's fixed K.
    """

    def __init__(
        self,
        mjmodel: mujoco.MjModel,
        handles: FingerHandles,
        mechanics: FingerMechanics,
        params: ActuatorParams = DEFAULT,
        variable_stiffness: bool = True,
    ):
        self.mechanics, self.params = mechanics, params
        self.variable_stiffness = variable_stiffness
        self._actuators = [mjmodel.actuator(name).id for name in handles.actuators]
        self._joints = np.array([mjmodel.joint(j).id for j in handles.joints])
        self._last = np.full(4, np.nan)

    def reset(self) -> None:
        self._last = np.full(4, np.nan)

    def apply(self, mjmodel: mujoco.MjModel, data: mujoco.MjData, pressures_pa: np.ndarray) -> None:
        """Set this finger's controls (and stiffness) for checked chamber pressures (Pa)."""
        if np.array_equal(pressures_pa, self._last):  # settled lines: nothing changes
            return
        self._last = np.array(pressures_pa, dtype=float)
        bend = analytic.bend_of_checked(self._last, self.mechanics.curves)
        q = hinge_angles_for_bend(bend, self.params.n_units)
        k = self.mechanics.stiffness_nm_per_rad
        if self.variable_stiffness:
            k = self.mechanics.secant_stiffness_nm_per_rad(self._last)
            mjmodel.jnt_stiffness[self._joints] = k
        data.ctrl[self._actuators] = k * q


def tip_axis(hinge_angles_rad, n_units: int) -> np.ndarray:
    """Tip axis in the base frame of n units each turned by R_x(a) R_y(b) (MuJoCo joint order).

    One unit is the quaternion q = q_x(a) q_y(b); n units are q^n, the same axis turned n times.
    """
    a, b = float(hinge_angles_rad[0]), float(hinge_angles_rad[1])
    ca, sa, cb, sb = math.cos(a / 2), math.sin(a / 2), math.cos(b / 2), math.sin(b / 2)
    w, x, y, z = ca * cb, sa * cb, ca * sb, sa * sb  # q_x(a) * q_y(b)
    norm_v = math.sqrt(x * x + y * y + z * z)
    if norm_v < 1e-15:
        return np.array([0.0, 0.0, 1.0])
    half = n_units * math.atan2(norm_v, w)
    s = math.sin(half) / norm_v
    w, x, y, z = math.cos(half), x * s, y * s, z * s
    # Third column of the rotation matrix of (w, x, y, z).
    return np.array([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])


def hinge_angles_for_bend(bend: analytic.Bend, n_units: int) -> np.ndarray:
    """Per-unit hinge angles (a, b) whose chain bends the tip axis to (phi, theta_t).

    A bend toward phi is a rotation about (-sin phi, cos phi, 0); split evenly over n units that
    is (a, b) = theta_u (-sin phi, cos phi) to first order. Two hinges in series add a small
    twist (second order in theta_u), so a few Newton steps correct (a, b) on the tip axis.
    """
    phi, theta = bend.direction_rad, bend.angle_rad
    target = np.array([math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi)])
    q = theta / n_units * np.array([-math.sin(phi), math.cos(phi)])
    if theta == 0.0:
        return q
    # Newton on the tip axis' (x, y); the Jacobian is refreshed once, then reused (chord method).
    jac = None
    for _ in range(8):
        axis = tip_axis(q, n_units)[:2]
        residual = axis - target
        if np.max(np.abs(residual)) < 1e-10:
            break
        if jac is None:
            eps = 1e-7
            jac = np.column_stack(
                [(tip_axis(q + eps * e, n_units)[:2] - axis) / eps for e in np.eye(2)]
            )
        q = q - np.linalg.solve(jac, residual)
    return q
    for _ in range(6):
        residual = tip_axis(q, n_units)[:2] - target
        if np.max(np.abs(residual)) < 1e-10:
            break
        eps = 1e-7
        jac = np.column_stack(
            [
                (tip_axis(q + eps * e, n_units)[:2] - tip_axis(q, n_units)[:2]) / eps
                for e in np.eye(2)
            ]
        )
        q = q - np.linalg.solve(jac, residual)
    return q


def _r(x: float) -> float:
    """4 significant digits (house MJCF style)."""
    return float(f"{x:.4g}")


def _rv(v) -> list[float]:
    return [_r(x) for x in v]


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


def bend_of(model: mujoco.MjModel, data: mujoco.MjData, handles: FingerHandles) -> analytic.Bend:
    """The finger's (phi, theta_t) in simulation: the tip frame's axis in the base frame."""
    base = data.xmat[model.body(handles.base_body).id].reshape(3, 3)
    tip = data.site_xmat[model.site(handles.tip_site).id].reshape(3, 3)
    axis = base.T @ tip[:, 2]
    angle = math.acos(max(-1.0, min(1.0, axis[2])))
    direction = math.atan2(axis[1], axis[0]) if angle > 1e-9 else 0.0
    return analytic.Bend(direction_rad=direction, angle_rad=angle)


def robot_xml(params: ActuatorParams = DEFAULT) -> str:
    """`models/fourchamber/finger.xml`: one finger on a fixed mount."""
    spec, _, _ = finger_spec(params)
    return mjcf.tidy_xml(spec.to_xml())


def scene_xml() -> str:
    """`models/fourchamber/scene.xml`: the finger with light, floor and the shared visuals."""
    return f"""<mujoco model="fourchamber finger scene">
  <include file="finger.xml"/>
{mjcf.COMMON_INCLUDES}

  <statistic center="0 0 0.05" extent="0.15"/>

  <worldbody>
    <light name="top" pos="0 0 0.6" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0.3 0.3 0.01" material="grid"/>
  </worldbody>
</mujoco>
"""


def generated_files() -> dict[str, str]:
    """Every generated file of `models/fourchamber/` (the crawler's files come from crawler.py)."""
    return {ROBOT_FILE: robot_xml(), "scene.xml": scene_xml()}


def gripper_generated_files() -> dict[str, str]:
    """The gripper scenes (softjump.fourchamber.gripper), whole and self-contained."""
    from softjump.fourchamber import gripper

    return {
        "gripper_scene.xml": gripper.scene_xml("grasp"),
        "screw_scene.xml": gripper.scene_xml("screw"),
    }


def crawler_generated_files() -> dict[str, str]:
    """The crawler's files, from softjump.fourchamber.crawler (built on this module)."""
    from softjump.fourchamber import crawler

    return crawler.crawler_generated_files()


def assets() -> dict[str, bytes]:
    """Files a scene XML string needs when compiled from memory (dm_control style)."""
    root = paths.robot_dir(ROBOT)
    files = {p.name: p.read_bytes() for p in root.glob("*.xml")}
    for name in ("visual.xml", "skybox.xml", "materials.xml"):
        files[f"../common/{name}"] = (paths.models_dir() / "common" / name).read_bytes()
    return files
