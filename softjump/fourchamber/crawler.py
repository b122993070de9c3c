"""The inchworm crawler of seed 001 §5.2: two four-chamber actuators, a central joint, two suckers.

Build (`crawler_spec`): a rigid central connector (the seed's "central joint") on a free joint;
one actuator (`model.add_finger`) on each side, growing forward and backward; at each tip a
suction cup on a compliant neck (free pitch, stiff roll, no yaw) whose vacuum drives a MuJoCo
adhesion actuator: force = vacuum (Pa) x the cup's inner area (m^2), pressing the cup on the
floor and so raising the friction it can hold.

Pneumatic lines. The crawler's four lines are numbered by place in the robot frame, seen from
behind: 1 top-left, 2 top-right, 3 bottom-right, 4 bottom-left. Each feeds the chamber at that
place in both actuators, so 1+2 (top) arches the body up (seed §5.2 step 2) and 1+4 (left side)
curves it to the right. The front actuator's chambers sit in these places with their own
numbers; the rear actuator, turned 180 deg about the vertical, has its chambers 2, 1, 4, 3 there
(`REAR_CHAMBER_OF_LINE`).

Gait (seed §5.2, steps 1-6, a cycle of about 1 s): (1) vent the rear cup, vacuum the front;
(2) inflate 1+2: the body arches and the rear foot slides forward; (3) vacuum the rear, vent the
front; (4) deflate: the body extends and pushes the front foot forward; (5) repeat. (6) Steering
adds the side pair to step 2: (p, p (1 - s), 0, p s) for left (chambers 1 and 4), (p (1 - s), p,
p s, 0) for right (2 and 3), i.e. the seed's superposition of pair 1+2 at p (1 - s) and pair 1+4
at p s. With the front foot anchored the curved body swings the rear foot sideways; anchoring it
and straightening turns the heading toward the inflated side.

Closed form (`arch_step_length_m`): with the front foot anchored, arching both actuators by
theta_t (the analytic model's dual-chamber bend at p) brings the two cup pivots closer by twice
one actuator's horizontal shortening, which the gait turns into one step per cycle.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import mujoco
import numpy as np

from softjump import mjcf, pneumatics, validation
from softjump.fourchamber import analytic, model
from softjump.fourchamber.params import DEFAULT, ActuatorParams

ROBOT_FILE = "crawler.xml"
SCENE_FILE = "crawler_scene.xml"
SIDES = ("front", "rear")
LINES = 4
# Line i (0-based) feeds this chamber (0-based) of the rear actuator (module docstring).
REAR_CHAMBER_OF_LINE = (1, 0, 3, 2)
STEER_CHOICES = ("left", "right")
# Action layout of the crawler: four line pressures (Pa), then front and rear vacuum (Pa).
ACTION_NAMES = ("line_1", "line_2", "line_3", "line_4", "front_vacuum", "rear_vacuum")

# Contact bits: robot geoms touch the floor (and props) but never each other.
_ROBOT_CONTYPE, _ROBOT_CONAFFINITY = model.FINGER_CONTYPE, model.FINGER_CONAFFINITY
FLOOR_CONTYPE, FLOOR_CONAFFINITY = 1, 2


@dataclasses.dataclass(frozen=True)
class CrawlerParams:
    """Parameters of the crawler beyond the actuator's (ActuatorParams); SI units."""

    # ASSUMPTION (seed 001 §5.2 shows but does not size it): the central joint is a rigid
    # printed connector holding both actuators' inlets, 20 mm long, the actuator's 16 mm section,
    # 6 g with its two barbed fittings.
    hub_length_m: float = 0.020
    hub_mass_kg: float = 0.006
    # ASSUMPTION: suction cups of 15 mm outer diameter, vacuum acting on a 10 mm inner diameter,
    # 4 mm thick, on a neck 8 mm long; cup + neck 2 g. The cup pivot sits at the end of the
    # actuator's tip cap.
    cup_outer_radius_m: float = 0.0075
    cup_inner_radius_m: float = 0.005
    cup_thickness_m: float = 0.004
    neck_length_m: float = 0.008
    cup_mass_kg: float = 0.002
    # ASSUMPTION: the cup's rubber bellows: free to pitch (the cup lies flat on the floor while
    # the actuator tip tilts by theta_t), stiff-ish in roll, rigid in yaw (it carries the turn).
    neck_pitch_stiffness_nm_per_rad: float = 1.0e-4
    neck_roll_stiffness_nm_per_rad: float = 0.02
    neck_damping_nm_s_per_rad: float = 2.0e-4
    # ASSUMPTION: a small diaphragm vacuum pump, -40 kPa gauge at the cup.
    max_vacuum_pa: float = 40.0e3
    # ASSUMPTION: the vacuum line responds like the seed's pressure line (seed 001 §4.3,
    # 195 ms to setpoint, read as 95 % settling of a first-order lag).
    vacuum_response_time_s: float = 0.195
    # ASSUMPTION: silicone cup on a rigid floor, the finger model's silicone friction.
    friction: float = model.FINGER_FRICTION[0]
    # ASSUMPTION (numerical): cup contact time constant, stiff enough that the pressed cup sinks
    # < 0.5 mm under full vacuum, and >= 2 time steps.
    cup_contact_timeconst_s: float = 0.002
    # Gait, seed 001 §5.2: one cycle ~1 s. ASSUMPTION: 0.1 s for each cup switch (steps 1, 3),
    # 0.4 s for each pressure step (2, 4), > 2x the 195 ms line response.
    cycle_s: float = 1.0
    switch_fraction: float = 0.1
    # ASSUMPTION: the arch pressure; the seed's actuator is characterised up to 100 kPa (§4.2).
    arch_pressure_pa: float = 100.0e3
    # Steering share s of the side pair (module docstring). 1: the seed's step 6 literally,
    # only chambers 1 and 4 (or 2 and 3) in step 2. A gait choice, not a physical constant.
    steer_fraction: float = 1.0
    # Numerics: 0.5 ms (half the finger's step): the adhesive cup contacts with impratio 10 go
    # unstable at 1 ms; 0.25 ms changes step length and turn per cycle by < 2 %.
    timestep_s: float = 0.0005
    control_timestep_s: float = 0.005

    def __post_init__(self) -> None:
        for name in (
            "hub_length_m",
            "hub_mass_kg",
            "cup_outer_radius_m",
            "cup_inner_radius_m",
            "cup_thickness_m",
            "neck_length_m",
            "cup_mass_kg",
            "max_vacuum_pa",
            "cycle_s",
            "timestep_s",
            "control_timestep_s",
            "cup_contact_timeconst_s",
        ):
            validation.positive(name, getattr(self, name))
        validation.in_range("switch_fraction", self.switch_fraction, 0.0, 0.25)
        validation.in_range("steer_fraction", self.steer_fraction, 0.0, 1.0)
        if self.cup_inner_radius_m > self.cup_outer_radius_m:
            raise validation.InputError(
                f"cup_inner_radius_m must be <= cup_outer_radius_m, got {self.cup_inner_radius_m!r}"
            )

    @property
    def suction_area_m2(self) -> float:
        """Area the vacuum pulls on: the cup's inner disc (m^2)."""
        return math.pi * self.cup_inner_radius_m**2

    @property
    def ride_height_m(self) -> float:
        """Height of the actuators' axis above the floor when the body lies straight (m)."""
        return self.neck_length_m + self.cup_thickness_m


DEFAULT_CRAWLER = CrawlerParams()


# --------------------------------------------------------------------------- model
def _r(x: float) -> float:
    return float(f"{x:.4g}") if x != 0.0 else 0.0


def _rv(values) -> list[float]:
    return [_r(float(v)) for v in values]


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
    mechanics: model.FingerMechanics | None = None,
) -> mujoco.MjSpec:
    """The crawler alone (no floor): hub, two actuators, two suckers, actuators and sensors."""
    mech = mechanics or model.FingerMechanics.load(actuator)
    spec = model.new_spec("crawler")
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
        h = model.add_finger(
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
        model.add_finger_actuation(spec, handles[side], mech)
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
    neck_radius = 0.25 * params.cup_inner_radius_m
    tip.add_geom(
        name=f"{side}_stem",
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        fromto=_rv([0, 0, actuator.tip_length_m, 0, params.neck_length_m, actuator.tip_length_m]),
        size=[_r(neck_radius), 0, 0],
        mass=_r(0.25 * params.cup_mass_kg),
        contype=_ROBOT_CONTYPE,
        conaffinity=_ROBOT_CONAFFINITY,
        material="crawler_cup",
    )
    cup = tip.add_body(
        name=f"{side}_cup",
        pos=_rv([0.0, params.neck_length_m, actuator.tip_length_m]),
        quat=_mat_quat(base_axes.T),
    )
    for axis, dof, stiffness in (
        ((0, 1, 0), "pitch", params.neck_pitch_stiffness_nm_per_rad),
        ((1, 0, 0), "roll", params.neck_roll_stiffness_nm_per_rad),
    ):
        joint = cup.add_joint(
            name=f"{side}_neck_{dof}",
            type=mujoco.mjtJoint.mjJNT_HINGE,
            axis=list(axis),
            range=[-1.6, 1.6],
        )
        joint.stiffness = [_r(stiffness), 0.0, 0.0]
        joint.damping = [_r(params.neck_damping_nm_s_per_rad), 0.0, 0.0]
    cup.add_geom(
        name=f"{side}_cup_pad",
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[_r(params.cup_outer_radius_m), _r(0.5 * params.cup_thickness_m), 0],
        pos=[0, 0, _r(-0.5 * params.cup_thickness_m)],
        mass=_r(0.75 * params.cup_mass_kg),
        friction=[_r(params.friction), 0.005, 0.0001],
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
    return f"""<mujoco model="crawler scene">
  <include file="{ROBOT_FILE}"/>
  <include file="../common/visual.xml"/>
  <include file="../common/skybox.xml"/>
  <include file="../common/materials.xml"/>

  <statistic center="0 0 0.02" extent="0.25"/>

  <worldbody>
    <light name="top" pos="0 0 1.5" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.05" material="grid" contype="{FLOOR_CONTYPE}"
          conaffinity="{FLOOR_CONAFFINITY}" friction="{_r(params.friction)} 0.005 0.0001"/>
    <camera name="side" pos="0.1 -0.45 0.12" xyaxes="1 0 0 0 0.26 0.97"/>
{extra_worldbody}  </worldbody>
</mujoco>
"""


def crawler_generated_files() -> dict[str, str]:
    """Generated files of the crawler under `models/fourchamber/` (path -> text)."""
    return {ROBOT_FILE: robot_xml(), SCENE_FILE: scene_xml()}


def assets(params: CrawlerParams = DEFAULT_CRAWLER) -> dict[str, bytes]:
    """Files a crawler scene string includes, generated in memory (no file read needed)."""
    from softjump import paths

    files = {ROBOT_FILE: robot_xml(params).encode()}
    for name in ("visual.xml", "skybox.xml", "materials.xml"):
        files[f"../common/{name}"] = (paths.models_dir() / "common" / name).read_bytes()
    return files


def compile_scene(
    params: CrawlerParams = DEFAULT_CRAWLER, extra_worldbody: str = ""
) -> mujoco.MjModel:
    """Compile the crawler scene (optionally with extra world geoms, e.g. a target marker)."""
    return mujoco.MjModel.from_xml_string(scene_xml(params, extra_worldbody), assets(params))


# --------------------------------------------------------------------------- drive
class CrawlerDrive:
    """Line pressures and vacuums from commands through the pneumatics, then MuJoCo controls.

    Pressure lines follow the seed's dynamics (195 ms response, dual-chamber hysteresis of
    seed 001 §4.3: the lines feed chamber pairs); vacuum lines a first-order lag. Both switchable
    off (`dynamics=False`, `hysteresis=False`).
    """

    def __init__(
        self,
        mjmodel: mujoco.MjModel,
        params: CrawlerParams = DEFAULT_CRAWLER,
        actuator: ActuatorParams = DEFAULT,
        mechanics: model.FingerMechanics | None = None,
        dynamics: bool = True,
        hysteresis: bool = True,
    ):
        self.params = params
        self.actuator = actuator
        self.mechanics = mechanics or model.FingerMechanics.load(actuator)
        line = actuator.supply(hysteresis=hysteresis, dynamics=dynamics)
        half_width = actuator.hysteresis_half_width_pa("dual") if hysteresis else 0.0
        self.lines = pneumatics.PneumaticSupply(
            dataclasses.replace(line, hysteresis_pa=half_width), LINES
        )
        tau_vac = (
            pneumatics.time_constant_for_response(params.vacuum_response_time_s)
            if dynamics
            else 0.0
        )
        self.vacuum = pneumatics.PneumaticSupply(pneumatics.SupplyParams(tau_vac), 2)
        self._bend_ids = {
            side: [mjmodel.actuator(f"{side}_bend_{axis}").id for axis in "xy"] for side in SIDES
        }
        self._suction_ids = [mjmodel.actuator(f"{side}_suction").id for side in SIDES]

    def reset(self) -> None:
        self.lines.reset(0.0)
        self.vacuum.reset(0.0)

    def check_action(self, action) -> np.ndarray:
        """Six finite commands: 4 line pressures in [0, max] Pa, 2 vacuums in [0, max] Pa."""
        values = np.asarray(action, dtype=float).ravel()
        if values.shape != (len(ACTION_NAMES),):
            raise validation.InputError(
                f"crawler action needs {len(ACTION_NAMES)} values {ACTION_NAMES}, got {action!r}"
            )
        for name, value in zip(ACTION_NAMES, values, strict=True):
            limit = (
                self.actuator.max_pressure_pa
                if name.startswith("line")
                else (self.params.max_vacuum_pa)
            )
            validation.pressure_pa(value, limit, name=name)
        return values

    def chamber_pressures_pa(self) -> dict[str, np.ndarray]:
        """The pressures the two actuators' chambers 1-4 feel now (Pa)."""
        felt = self.lines.felt_pressure_pa
        rear = np.zeros(LINES)
        rear[list(REAR_CHAMBER_OF_LINE)] = felt
        return {"front": felt.copy(), "rear": rear}

    def step(self, action, dt_s: float, data: mujoco.MjData) -> None:
        """Advance the lines by dt_s toward `action` and write the controls into `data`."""
        values = self.check_action(action)
        self.lines.step(values[:LINES], dt_s)
        self.vacuum.step(values[LINES:], dt_s)
        for side, pressures in self.chamber_pressures_pa().items():
            pressures = np.minimum(pressures, self.actuator.max_pressure_pa)
            data.ctrl[self._bend_ids[side]] = model.chamber_controls(
                pressures, self.mechanics, self.actuator
            )
        data.ctrl[self._suction_ids] = self.vacuum.felt_pressure_pa


# --------------------------------------------------------------------------- gait
def line_pressures_pa(
    arch_pressure_pa: float, steer: str | None = None, steer_fraction: float = 0.5
) -> np.ndarray:
    """Step-2 line pressures: pair 1+2 at p, or with steering the seed's side pair added."""
    p = validation.pressure_pa(arch_pressure_pa, DEFAULT.max_pressure_pa, name="arch pressure")
    s = validation.in_range("steer fraction", steer_fraction, 0.0, 1.0)
    if steer is None:
        return np.array([p, p, 0.0, 0.0])
    if steer == "left":  # chambers 1 and 4 (seed 001 §5.2 step 6)
        return np.array([p, p * (1.0 - s), 0.0, p * s])
    if steer == "right":  # chambers 2 and 3
        return np.array([p * (1.0 - s), p, p * s, 0.0])
    raise validation.InputError(f"steer must be one of {STEER_CHOICES} or None, got {steer!r}")


@dataclasses.dataclass(frozen=True)
class Gait:
    """The seed's crawling sequence as a function of time: action = (4 lines, 2 vacuums)."""

    params: CrawlerParams = DEFAULT_CRAWLER
    arch_pressure_pa: float = DEFAULT_CRAWLER.arch_pressure_pa
    steer: str | None = None
    steer_fraction: float = DEFAULT_CRAWLER.steer_fraction
    vacuum_pa: float = DEFAULT_CRAWLER.max_vacuum_pa

    def __post_init__(self) -> None:
        line_pressures_pa(self.arch_pressure_pa, self.steer, self.steer_fraction)
        validation.pressure_pa(self.vacuum_pa, self.params.max_vacuum_pa, name="vacuum")

    def step_of(self, time_s: float) -> int:
        """Which of the seed's steps 1-4 is running at `time_s`."""
        phase = (time_s / self.params.cycle_s) % 1.0
        switch = self.params.switch_fraction
        if phase < switch:
            return 1
        if phase < 0.5:
            return 2
        if phase < 0.5 + switch:
            return 3
        return 4

    def action(self, time_s: float) -> np.ndarray:
        """Commands at `time_s` (Pa): lines 1-4, front vacuum, rear vacuum."""
        step = self.step_of(time_s)
        inflated = step in (2, 3)
        lines = (
            line_pressures_pa(self.arch_pressure_pa, self.steer, self.steer_fraction)
            if inflated
            else np.zeros(LINES)
        )
        front_anchored = step in (1, 2)
        vacuum = [self.vacuum_pa, 0.0] if front_anchored else [0.0, self.vacuum_pa]
        return np.concatenate([lines, vacuum])


def hub_heading_rad(data: mujoco.MjData, hub_id: int) -> float:
    """Yaw of the hub's forward axis in the floor plane (rad, counter-clockwise from +x)."""
    forward = data.xmat[hub_id].reshape(3, 3)[:, 0]
    return math.atan2(forward[1], forward[0])


@dataclasses.dataclass(frozen=True)
class GaitResult:
    """What `run_gait` measured, per cycle and on average (SI)."""

    cycles: int
    cycle_s: float
    arch_pressure_pa: float
    steer: str | None
    steer_fraction: float
    step_length_m: tuple[float, ...]  # hub advance per cycle along its heading
    heading_change_rad: tuple[float, ...]  # hub yaw change per cycle (+ = left)
    hub_xy_m: tuple[tuple[float, float], ...]  # hub position at each cycle boundary
    predicted_step_length_m: float  # closed form, `arch_step_length_m` (forward gait)
    predicted_bend_rad: float  # analytic dual-chamber bend at the felt arch pressure

    def _steady(self, values: tuple[float, ...]) -> float:
        """Mean over the cycles after the first (which starts from the unbent home pose)."""
        return float(np.mean(values[1:] if len(values) > 1 else values))

    @property
    def mean_step_length_m(self) -> float:
        return self._steady(self.step_length_m)

    @property
    def speed_m_per_s(self) -> float:
        return self.mean_step_length_m / self.cycle_s

    @property
    def mean_heading_change_rad(self) -> float:
        return self._steady(self.heading_change_rad)

    def to_dict(self) -> dict:
        """SI-suffixed summary for the CLI's JSON."""
        displacement = np.subtract(self.hub_xy_m[-1], self.hub_xy_m[0])
        return {
            "cycles": self.cycles,
            "cycle_s": self.cycle_s,
            "arch_pressure_pa": self.arch_pressure_pa,
            "steer": self.steer or "none",
            "steer_fraction": self.steer_fraction if self.steer else 0.0,
            "speed_m_per_s": self.speed_m_per_s,
            "mean_step_length_m": self.mean_step_length_m,
            "predicted_step_length_m": self.predicted_step_length_m,
            "predicted_bend_rad": self.predicted_bend_rad,
            "mean_heading_change_per_cycle_rad": self.mean_heading_change_rad,
            "total_heading_change_rad": float(np.sum(self.heading_change_rad)),
            "net_displacement_m": float(np.hypot(*displacement)),
            "step_length_per_cycle_m": list(self.step_length_m),
            "heading_change_per_cycle_rad": list(self.heading_change_rad),
            "hub_xy_per_cycle_m": [list(xy) for xy in self.hub_xy_m],
        }


def arch_step_length_m(
    bend_rad: float, actuator: ActuatorParams = DEFAULT, params: CrawlerParams = DEFAULT_CRAWLER
) -> float:
    """Closed form: how much closer the two cup pivots get when both actuators bend by bend_rad.

    The model's actuator is rigid from its base to the first hinge (connector + half a unit),
    then n hinges a pitch l apart, each turned by theta_t / n (seed 001 §3 assumption 4), then
    half a unit and the tip cap e, then the stem s (perpendicular, downward) to the cup pivot.
    The horizontal reach of one side is x(theta) = c + l/2 + l sum_{k=1}^{n-1} cos(k theta/n)
    + (l/2 + e) cos(theta) - s sin(theta); the step is 2 [x(0) - x(theta)]. theta > 0 bends
    the tips toward the floor; a sagging body (theta < 0) is allowed.
    """
    theta = validation.finite("bend angle", bend_rad, "rad")
    stem_m = params.neck_length_m
    n, pitch = actuator.n_units, actuator.unit_length_m
    unit = theta / n

    def reach(turn: float) -> float:
        inner = sum(math.cos(k * turn) for k in range(1, n))
        last = (0.5 * pitch + actuator.tip_length_m) * math.cos(n * turn)
        stem = stem_m * math.sin(n * turn)
        return actuator.connector_length_m + 0.5 * pitch + pitch * inner + last - stem

    return 2.0 * (reach(0.0) - reach(unit))


def predicted_step_length_m(
    arch_pressure_pa: float,
    actuator: ActuatorParams = DEFAULT,
    params: CrawlerParams = DEFAULT_CRAWLER,
    curves: analytic.UnitCurves | None = None,
    hysteresis: bool = True,
) -> tuple[float, float]:
    """(step length m, arch bend rad) the analytic model predicts for the forward gait.

    With hysteresis the chambers feel p - h at the end of inflation and h after deflation (the
    play operator of `softjump.pneumatics`), so the step is the difference of the two arches.
    """
    h = actuator.hysteresis_half_width_pa("dual") if hysteresis else 0.0
    high = max(arch_pressure_pa - h, 0.0)
    low = min(h, arch_pressure_pa)
    bend_high = analytic.bend_from_pressures([high, high, 0.0, 0.0], actuator, curves).angle_rad
    bend_low = analytic.bend_from_pressures([low, low, 0.0, 0.0], actuator, curves).angle_rad
    step = arch_step_length_m(bend_high, actuator, params) - arch_step_length_m(
        bend_low, actuator, params
    )
    return step, bend_high


def run_gait(
    cycles: int = 10,
    steer: str | None = None,
    arch_pressure_pa: float | None = None,
    steer_fraction: float | None = None,
    params: CrawlerParams = DEFAULT_CRAWLER,
    actuator: ActuatorParams = DEFAULT,
    dynamics: bool = True,
    hysteresis: bool = True,
) -> GaitResult:
    """Simulate the seed's gait for `cycles` cycles on a flat floor and measure it."""
    if (
        isinstance(cycles, bool)
        or not isinstance(cycles, (int, np.integer))
        or not (1 <= cycles <= 1000)
    ):
        raise validation.InputError(f"cycles must be an integer in [1, 1000], got {cycles!r}")
    gait = Gait(
        params=params,
        arch_pressure_pa=params.arch_pressure_pa if arch_pressure_pa is None else arch_pressure_pa,
        steer=steer,
        steer_fraction=params.steer_fraction if steer_fraction is None else steer_fraction,
    )
    mjmodel = compile_scene(params)
    data = mujoco.MjData(mjmodel)
    mujoco.mj_resetDataKeyframe(mjmodel, data, mjmodel.key("home").id)
    mujoco.mj_forward(mjmodel, data)
    drive = CrawlerDrive(mjmodel, params, actuator, dynamics=dynamics, hysteresis=hysteresis)
    hub = mjmodel.body("hub").id
    n_sub = max(1, round(params.control_timestep_s / mjmodel.opt.timestep))
    dt_control = n_sub * mjmodel.opt.timestep
    per_cycle = round(params.cycle_s / dt_control)
    xy = [tuple(float(v) for v in data.xpos[hub][:2])]
    headings = [hub_heading_rad(data, hub)]
    for k in range(cycles * per_cycle):
        drive.step(gait.action(k * dt_control), dt_control, data)
        mujoco.mj_step(mjmodel, data, nstep=n_sub)
        if (k + 1) % per_cycle == 0:
            xy.append(tuple(float(v) for v in data.xpos[hub][:2]))
            headings.append(hub_heading_rad(data, hub))
    steps, turns = [], []
    for i in range(cycles):
        turn = math.remainder(headings[i + 1] - headings[i], 2.0 * math.pi)
        mid = headings[i] + 0.5 * turn
        delta = np.subtract(xy[i + 1], xy[i])
        steps.append(float(delta[0] * math.cos(mid) + delta[1] * math.sin(mid)))
        turns.append(float(turn))
    predicted, bend = predicted_step_length_m(
        gait.arch_pressure_pa, actuator, params, hysteresis=hysteresis
    )
    return GaitResult(
        cycles=int(cycles),
        cycle_s=params.cycle_s,
        arch_pressure_pa=gait.arch_pressure_pa,
        steer=steer,
        steer_fraction=gait.steer_fraction,
        step_length_m=tuple(steps),
        heading_change_rad=tuple(turns),
        hub_xy_m=tuple(xy),
        predicted_step_length_m=predicted,
        predicted_bend_rad=bend,
    )
