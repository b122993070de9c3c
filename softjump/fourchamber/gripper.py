"""The gripper's pressure drive, grasp protocol, payload search and screwing gait (seed 001 §5.1).

The scene and its objects are built in `gripper_model`; this module drives the 12 chamber lines
(3 fingers x 4) through the seed's pneumatics into the fingers and measures what they hold.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from softjump import validation
from softjump.fourchamber import analytic, finger, finger_model
from softjump.fourchamber.gripper_model import (
    DEFAULT_GRIPPER,
    N_FINGERS,
    OBJECTS,
    GraspObject,
    GripperHandles,
    GripperParams,
    disk_plane_y_m,
    finger_circle_for,
    gripper_spec,
    object_named,
    palm_height_for,
    set_finger_circle,
)
from softjump.fourchamber.params import DEFAULT, ActuatorParams
from softjump.fourchamber.supply import ChamberSupply


class GripperDrive:
    """Maps 12 chamber pressure commands (3 fingers x 4, Pa) to the fingers each control step.

    `native` (default `NATIVE`): the step in C where the kernel builds
    (`softjump.fourchamber.native`), bit for bit this Python reference (`native = False`).
    """

    NATIVE = True

    def __init__(
        self,
        mjmodel: mujoco.MjModel,
        handles: GripperHandles,
        mechanics: finger.FingerMechanics,
        actuator: ActuatorParams = DEFAULT,
        dynamics: bool = True,
        hysteresis: bool = True,
        variable_stiffness: bool = True,
    ):
        self.actuator = actuator
        self.mechanics = mechanics
        self.mjmodel = mjmodel
        self.supplies = [ChamberSupply(actuator, dynamics, hysteresis) for _ in handles.fingers]
        self.fingers = [
            finger.FingerDrive(mjmodel, hand, mechanics, actuator, variable_stiffness)
            for hand in handles.fingers
        ]
        self._held: np.ndarray | None = None  # the command all lines have settled at
        self._felt: np.ndarray | None = None  # felt_pressures_pa, while nothing moves
        self.native = self.NATIVE
        self._kernel_for: tuple | None = None  # (model, data, kernel or None)

    def reset(self) -> None:
        for supply, drive in zip(self.supplies, self.fingers, strict=True):
            supply.reset(0.0)
            drive.reset()
        self._held = None
        self._felt = None

    def felt_pressures_pa(self) -> np.ndarray:
        if self._felt is None:  # kept while the lines are settled
            self._felt = np.concatenate([s.felt_pressure_pa for s in self.supplies])
        return self._felt.copy()

    def apply(self, data: mujoco.MjData, command_pa, dt_s: float) -> np.ndarray:
        """Advance the lines by dt_s toward `command_pa` (12,) and set the finger controls."""
        command = np.asarray(command_pa, dtype=float).reshape(N_FINGERS, 4)
        if self._held is not None and (command == self._held).all():
            validation.positive("dt_s", dt_s, "s")
            return self.felt_pressures_pa()  # every line settled at this command: nothing moves
        self._felt = None
        if not (self.native and self._native_apply(data, command, dt_s)):
            for supply, drive, cmd in zip(self.supplies, self.fingers, command, strict=True):
                drive.apply(self.mjmodel, data, supply.step(cmd, dt_s))
        settled = all(supply.settled_on is not None for supply in self.supplies)
        self._held = command.copy() if settled else None
        return self.felt_pressures_pa()

    def _native_apply(self, data: mujoco.MjData, command: np.ndarray, dt_s: float) -> bool:
        """The supplies' and fingers' step in C; False where there is no kernel or a command
        is out of range (nothing changed: the Python path runs and raises)."""
        if self._kernel_for is None or self._kernel_for[1] is not data:
            from softjump.fourchamber import native

            self._kernel_for = (self.mjmodel, data, native.gripper_kernel(self, self.mjmodel, data))
        kernel = self._kernel_for[2]
        if kernel is None or not (math.isfinite(dt_s) and dt_s > 0.0):
            return False
        return kernel.apply(command, float(dt_s))


def place_object(
    mjmodel: mujoco.MjModel,
    data: mujoco.MjData,
    name: str,
    params: GripperParams = DEFAULT_GRIPPER,
) -> None:
    """Move object `name` under the palm, on the table (others stay parked); the disk on edge."""
    obj = object_named(name)
    joint = mjmodel.joint(f"{name}_free")
    adr = joint.qposadr[0]
    y = 0.0
    if obj.kind == "disk":  # on edge in the cradle's slot, its plane y = R/4
        y = disk_plane_y_m(params)
        data.mocap_pos[mjmodel.body("cradle").mocapid[0]] = [0.0, y, 0.0]
    z = 0.5 * obj.height_m if obj.kind != "disk" else obj.radius_m
    data.qpos[adr : adr + 3] = [0.0, y, z]
    data.qpos[adr + 3 : adr + 7] = [1.0, 0.0, 0.0, 0.0]
    data.qvel[joint.dofadr[0] : joint.dofadr[0] + 6] = 0.0


def finger_frame_direction_rad(index: int, world_direction_xy) -> float:
    """Bending direction phi in finger `index`'s base frame of a horizontal world direction."""
    alpha = math.pi / 2 + 2 * math.pi * index / N_FINGERS
    inward = -np.array([math.cos(alpha), math.sin(alpha)])
    x_axis = np.array([math.sin(alpha), -math.cos(alpha)])
    v = np.asarray(world_direction_xy, dtype=float)
    return math.atan2(float(v @ inward), float(v @ x_axis))


def grasp_pressures(obj: GraspObject, pressure_pa: float, actuator: ActuatorParams = DEFAULT):
    """Closing pressures (12,) with no chamber above `pressure_pa`: chambers 1+2 (inward) for
    the ball, bulb and glass; for the disk on edge (plane y = R/4), finger 0 bends toward -y
    (1+2) and fingers 1-2 toward +y (phi = 30 / 150 deg in their frames: omnidirectional)."""
    p = validation.pressure_pa(pressure_pa, actuator.max_pressure_pa, "grasp pressure")
    if obj.kind != "disk":
        return np.tile([p, p, 0.0, 0.0], N_FINGERS)
    limited = dataclasses.replace(actuator, max_pressure_pa=max(p, 1.0))
    out = []
    for i in range(N_FINGERS):
        alpha = math.pi / 2 + 2 * math.pi * i / N_FINGERS
        below = math.sin(alpha) < 0.25  # finger base on the -y side of the plane y = R/4
        toward = np.array([0.0, 1.0 if below else -1.0])
        phi = finger_frame_direction_rad(i, toward)
        theta = analytic.reachable_angle_rad(phi, limited) if p > 0 else 0.0
        out.append(analytic.pressures_for_bend(phi, theta, limited) if p > 0 else np.zeros(4))
    return np.concatenate(out)


@dataclasses.dataclass(frozen=True)
class GraspResult:
    object_name: str
    mass_kg: float
    pressure_pa: float
    held: bool
    lift_m: float
    slip_m: float
    squeeze_n: float = 0.0  # sum of the finger contacts' normal forces at the end of the hold


def finger_contact_normal_n(mjmodel: mujoco.MjModel, data: mujoco.MjData, body: int) -> float:
    """Sum of the normal forces (N) of the finger geoms' contacts on body `body`."""
    total = 0.0
    force = np.zeros(6)
    for i in range(data.ncon):
        c = data.contact[i]
        g1, g2 = c.geom1, c.geom2
        if body not in (mjmodel.geom_bodyid[g1], mjmodel.geom_bodyid[g2]):
            continue
        other = g2 if mjmodel.geom_bodyid[g1] == body else g1
        if mjmodel.geom_contype[other] == finger_model.FINGER_CONTYPE:
            mujoco.mj_contactForce(mjmodel, data, i, force)
            total += float(force[0])
    return total


# Grasp protocol (ASSUMPTION: a slow pick): close for 1.0 s, lift 50 mm at 0.1 m/s, hold 2.0 s.
CLOSE_S = 1.0
LIFT_M = 0.05
LIFT_SPEED_M_PER_S = 0.1
HOLD_S = 2.0
SLIP_TOLERANCE_M = 0.005  # held: the object moved < 5 mm relative to the palm during the hold
CONTROL_DT_S = 0.01


def lift_target_m(t_s: float) -> float:
    """Arm (palm) lift command of the grasp protocol at time t_s, m."""
    return min(LIFT_M, max(0.0, t_s - CLOSE_S) * LIFT_SPEED_M_PER_S)


def run_grasp(
    name: str,
    pressure_pa: float,
    mass_kg: float | None = None,
    actuator: ActuatorParams = DEFAULT,
    params: GripperParams = DEFAULT_GRIPPER,
    compiled=None,
) -> GraspResult:
    """Close on object `name` at `pressure_pa`, lift it 50 mm, hold it 2 s: held or slipped?"""
    obj = object_named(name)
    mass = obj.mass_kg if mass_kg is None else validation.positive("object mass", mass_kg, "kg")
    spec, handles, mech = compiled or gripper_spec(actuator, params)
    mjmodel = spec.compile() if isinstance(spec, mujoco.MjSpec) else spec
    body = mjmodel.body(name).id
    # Scale the object's mass and inertia together (same shape, denser material).
    scale = mass / mjmodel.body_mass[body]  # relative to the current value (models are reused)
    mjmodel.body_mass[body] *= scale
    mjmodel.body_inertia[body] *= scale
    set_finger_circle(mjmodel, handles, finger_circle_for(obj, params))
    data = mujoco.MjData(mjmodel)
    drive = GripperDrive(mjmodel, handles, mech, actuator)
    place_object(mjmodel, data, name, params)
    offset = palm_height_for(obj, actuator) - palm_height_for(OBJECTS["ball"], actuator)
    lift = mjmodel.joint(handles.lift_joint).qposadr[0]
    servo = mjmodel.actuator(handles.lift_actuator).id
    data.qpos[lift] = offset
    command = grasp_pressures(obj, pressure_pa, actuator)
    n_sub = max(1, round(CONTROL_DT_S / mjmodel.opt.timestep))
    total = CLOSE_S + LIFT_M / LIFT_SPEED_M_PER_S + HOLD_S
    palm = mjmodel.body(handles.palm_body).id
    rel_start = None
    for k in range(round(total / CONTROL_DT_S)):
        t = k * CONTROL_DT_S
        data.ctrl[servo] = offset + lift_target_m(t)
        drive.apply(data, command, CONTROL_DT_S)
        mujoco.mj_step(mjmodel, data, n_sub)
        if rel_start is None and t >= total - HOLD_S:
            rel_start = data.xpos[body] - data.xpos[palm]
    rel_end = data.xpos[body] - data.xpos[palm]
    slip = float(np.linalg.norm(rel_end - rel_start))
    height = float(
        data.xpos[body][2] - (0.5 * obj.height_m if obj.kind != "disk" else obj.radius_m)
    )
    return GraspResult(
        name,
        mass,
        float(pressure_pa),
        bool(slip < SLIP_TOLERANCE_M and height > 0.5 * LIFT_M),
        height,
        slip,
        finger_contact_normal_n(mjmodel, data, body),
    )


def payload_kg(
    name: str,
    pressure_pa: float,
    actuator: ActuatorParams = DEFAULT,
    params: GripperParams = DEFAULT_GRIPPER,
    tolerance_kg: float = 0.002,
    max_mass_kg: float = 2.0,
    mechanics: finger.FingerMechanics | None = None,
) -> tuple[float, list[GraspResult]]:
    """Largest mass of object `name` held through the protocol at `pressure_pa` (bisection);
    `mechanics`: the fingers' (default: the shipped unit calibration's)."""
    object_named(name)
    compiled = gripper_spec(actuator, params, mechanics)
    model_ = compiled[0].compile()
    trials = []

    def holds(m):
        result = run_grasp(
            name, pressure_pa, m, actuator, params, (model_, compiled[1], compiled[2])
        )
        trials.append(result)
        return result.held

    low, high = 0.0, 0.05
    while holds(high):
        low, high = high, 2.0 * high
        if high > max_mass_kg:
            return low, trials
    while high - low > tolerance_kg:
        mid = 0.5 * (low + high)
        low, high = (mid, high) if holds(mid) else (low, mid)
    return low, trials


@dataclasses.dataclass(frozen=True)
class ScrewGait:
    """The scripted screwing gait (seed 001 Fig. 18): a cycle of four chamber-pressure phases.

    Every finger, in its own frame: grip (bend toward the bulb), twist (add a tangential bend
    that drags the globe clockwise seen from above: the right-hand thread screws in), release
    (bend back to almost straight, keeping the twist), return (untwist while open). The thread
    friction holds the bulb while the fingers return. ASSUMPTION: angles and phase length
    (0.25 s, a little above the 195 ms pressure response of seed §4.3).
    """

    grip_angle_rad: float = math.radians(40.0)
    twist_angle_rad: float = math.radians(40.0)
    open_angle_rad: float = math.radians(8.0)
    phase_s: float = 0.25

    def bend(self, t_s: float) -> tuple[float, float]:
        """(inward, tangential) bend components of every finger at time t_s, rad."""
        phase = int(t_s // self.phase_s) % 4
        inward = self.grip_angle_rad if phase in (0, 1) else self.open_angle_rad
        tangential = self.twist_angle_rad if phase in (1, 2) else 0.0
        return inward, tangential

    def pressures_pa(self, t_s: float, actuator: ActuatorParams = DEFAULT) -> np.ndarray:
        """Chamber pressures (12,) at time t_s (at most max pressure per chamber)."""
        inward, tangential = self.bend(t_s)
        phi = math.atan2(inward, tangential)  # +y of a finger frame is inward, +x clockwise
        theta = min(math.hypot(inward, tangential), analytic.reachable_angle_rad(phi, actuator))
        return np.tile(analytic.pressures_for_bend(phi, theta, actuator), N_FINGERS)

    def cycle_s(self) -> float:
        return 4.0 * self.phase_s
