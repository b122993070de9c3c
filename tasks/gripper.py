"""Three-finger four-chamber gripper domain: grasp a seed object, screw a bulb in (seed 001 §5.1)."""

from __future__ import annotations

import mujoco as mujoco_lib
import numpy as np
from dm_control import mujoco
from dm_control.rl import control
from dm_control.suite import base
from dm_control.utils import containers

from softjump import actions, paths, rewards, validation
from softjump.fourchamber import finger as finger_lib
from softjump.fourchamber import gripper as gripper_lib
from softjump.fourchamber import gripper_model
from softjump.fourchamber.params import DEFAULT

SUITE = containers.TaggedTasks()

_CONTROL_TIMESTEP = gripper_lib.CONTROL_DT_S  # s (10 physics steps of 1 ms)
_GRASP_TIME_LIMIT = 5.0  # s: close 1 s, lift 0.5 s, hold
_SCREW_TIME_LIMIT = 30.0  # s: ~20 twist cycles of ~1 s (pneumatic response 195 ms, seed §4.3)
_LIFT_HEIGHT = gripper_lib.LIFT_M  # m: object raised this far (with the palm) counts as held
_SEATED_DEPTH = gripper_model.DEFAULT_GRIPPER.seated_depth_m  # m: bulb travel to seated
_GRASP_PRESSURE = 100.0e3  # Pa: the seed's supply pressure (§5.1)
_SCENES = {"grasp": "gripper_scene.xml", "screw": "screw_scene.xml"}
_TASKS = {"grasp": "gripper/grasp", "screw": "gripper/screw_bulb"}
# The bulb's start angle on its thread, drawn per episode in +- this (rad; a quarter of the
# scripted gait's ~0.38 rad per cycle), with the advance the thread couples to it.
_START_TURN = 0.1


def get_model_and_assets(scene: str, mechanics=None):
    """The scene XML string (generated whole by `fourchamber.gripper_model`) and no assets.

    With `mechanics` (a `FingerMechanics`) the scene is generated in memory on it."""
    if mechanics is not None:
        return gripper_model.scene_xml(scene, DEFAULT, mechanics), {}
    return paths.model_file("fourchamber", _SCENES[scene]).read_text(), {}


def _env(physics, task, time_limit, environment_kwargs):
    return control.Environment(
        physics, task, time_limit=time_limit, control_timestep=_CONTROL_TIMESTEP,
        **(environment_kwargs or {}),
    )  # fmt: skip


@SUITE.add("benchmarking")
def grasp(
    time_limit=_GRASP_TIME_LIMIT, random=None, environment_kwargs=None, objects=None,
    dynamics=True, hysteresis=True, unit=None,
):  # fmt: skip
    """Close on the object drawn for the episode (bulb, disk, glass, ball), lift and hold it.

    The arm lifts the palm on a fixed schedule (close 1 s, lift 50 mm, hold); the actions are
    the 12 chamber pressures, each in [-1, 1] for 0-100 kPa (`Gripper`). `dynamics` /
    `hysteresis` switch the pneumatics parts off;
    `objects` (names) restricts the draw; `unit` names the fingers' unit calibration
    (`fourchamber` "unit_fem3d", ...; None: the default `unit.json`).
    """
    validation.task_kwargs(
        _TASKS["grasp"], time_limit, random, environment_kwargs, dynamics=dynamics,
        hysteresis=hysteresis,
    )  # fmt: skip
    if objects is not None and (
        isinstance(objects, str) or not isinstance(objects, (list, tuple)) or not objects
    ):
        raise validation.InputError(
            f"{_TASKS['grasp']}: objects must be a non-empty list of names of "
            f"{sorted(gripper_model.OBJECTS)}, got {objects!r}"
        )
    names = tuple(objects or gripper_model.OBJECTS)
    for name in names:
        if not isinstance(name, str):
            raise validation.InputError(f"{_TASKS['grasp']}: objects: {name!r} is not a name")
        gripper_model.object_named(name)
    mech = None if unit is None else finger_lib.mechanics_for(unit)
    physics = Physics.from_xml_string(*get_model_and_assets("grasp", mech))
    physics.configure(scene="grasp", dynamics=dynamics, hysteresis=hysteresis, mechanics=mech)
    return _env(physics, Gripper("grasp", names, random=random), time_limit, environment_kwargs)


@SUITE.add("benchmarking")
def screw_bulb(
    time_limit=_SCREW_TIME_LIMIT, random=None, environment_kwargs=None, dynamics=True,
    hysteresis=True, unit=None,
):  # fmt: skip
    """Turn the bulb into its E27 socket (thread pitch 3.63 mm); reward for seated depth.

    `unit` names the fingers' unit calibration (None: the default `unit.json`)."""
    validation.task_kwargs(
        _TASKS["screw"], time_limit, random, environment_kwargs, dynamics=dynamics,
        hysteresis=hysteresis,
    )  # fmt: skip
    mech = None if unit is None else finger_lib.mechanics_for(unit)
    physics = Physics.from_xml_string(*get_model_and_assets("screw", mech))
    physics.configure(scene="screw", dynamics=dynamics, hysteresis=hysteresis, mechanics=mech)
    return _env(physics, Gripper("screw", (), random=random), time_limit, environment_kwargs)


class Physics(mujoco.Physics):
    """Gripper physics whose step runs the chamber lines (195 ms, hysteresis) into the fingers."""

    def configure(
        self, scene: str, dynamics: bool = True, hysteresis: bool = True, mechanics=None
    ) -> None:
        _, handles, mech = gripper_model.gripper_spec(scene=scene, mechanics=mechanics)
        self._handles, self._scene = handles, scene
        self._drive = gripper_lib.GripperDrive(
            self.model.ptr, handles, mech, dynamics=dynamics, hysteresis=hysteresis
        )
        self._command = np.zeros(4 * gripper_model.N_FINGERS)
        m = self.model.ptr
        self._lift = m.actuator(handles.lift_actuator).id
        joints = [m.joint(j) for f in handles.fingers for j in f.joints]
        self._finger_qpos = np.array([j.qposadr[0] for j in joints])
        self._finger_dof = np.array([j.dofadr[0] for j in joints])
        self.lift_offset_m = 0.0
        self.object_name = ""
        self._palm = m.body(handles.palm_body).id
        self._body_ids: dict[str, int] = {}  # the objects' body ids, looked up once by name

    def _object_id(self) -> int:
        bid = self._body_ids.get(self.object_name)
        if bid is None:
            bid = self._body_ids[self.object_name] = self.model.ptr.body(self.object_name).id
        return bid

    @property
    def handles(self) -> gripper_model.GripperHandles:
        return self._handles

    def set_command(self, command_pa: np.ndarray) -> None:
        self._command = np.asarray(command_pa, dtype=float)

    def reset_supply(self) -> None:
        self._drive.reset()
        self._command = np.zeros_like(self._command)

    def step(self, nstep: int = 1) -> None:
        m, d = self.model.ptr, self.data.ptr
        if self._scene == "grasp":
            d.ctrl[self._lift] = self.lift_offset_m + gripper_lib.lift_target_m(d.time)
        self._drive.apply(d, self._command, nstep * m.opt.timestep)
        mujoco_lib.mj_step(m, d, nstep)

    def chamber_pressures(self) -> np.ndarray:
        """Felt chamber pressures of the three fingers (12, Pa)."""
        return self._drive.felt_pressures_pa()

    def finger_angles(self) -> np.ndarray:
        """Hinge angles of every finger unit (rad)."""
        return self.data.qpos[self._finger_qpos].copy()  # indices from configure()

    def finger_velocities(self) -> np.ndarray:
        """Hinge angular velocities (rad/s)."""
        return self.data.qvel[self._finger_dof].copy()

    def object_to_palm(self) -> np.ndarray:
        """Drawn object's position relative to the palm (m); zeros before an episode."""
        if not self.object_name:
            return np.zeros(3)
        xpos = self.data.ptr.xpos
        return xpos[self._object_id()] - xpos[self._palm]

    def object_lift(self) -> float:
        """Height the drawn object has risen above its resting height on the table (m)."""
        if not self.object_name:
            return 0.0
        obj = gripper_model.OBJECTS[self.object_name]
        rest = 0.5 * obj.height_m if obj.kind != "disk" else obj.radius_m
        return float(self.data.ptr.xpos[self._object_id(), 2] - rest)

    def bulb_turn(self) -> float:
        """Bulb rotation about the socket axis (rad, negative = screwing in)."""
        return float(self.named.data.qpos[self._handles.screw_hinge][0])

    def seated_depth(self) -> float:
        """How far the bulb has advanced into the socket along the thread (m)."""
        return float(-self.named.data.qpos[self._handles.screw_slide][0])

    def scalar_channels(self) -> dict[str, float]:
        out = {f"pressure_{i}_pa": float(p) for i, p in enumerate(self.chamber_pressures())}
        if self._scene == "grasp":
            out["object_lift_m"] = self.object_lift()
        else:
            out["bulb_turn_rad"] = self.bulb_turn()
            out["seated_depth_m"] = self.seated_depth()
        return out


class Gripper(base.Task):
    """One task class; `kind` "grasp" (object drawn from `objects`) or "screw".

    Actions are normalised to [-1, 1] per chamber line (`softjump.actions`): `action_map` maps
    element 4 f + c - 1 onto finger f's chamber c, 0 Pa to the maximum pressure. A finite action
    outside [-1, 1] is clipped; `last_action_clipped` (bool, one per element) says which
    elements of the last action were.
    """

    def __init__(self, kind: str, objects: tuple[str, ...], random=None):
        self._kind, self._objects = kind, objects
        self.object_name = ""
        n = 4 * gripper_model.N_FINGERS
        self.action_map = actions.ActionMap(
            task=_TASKS[kind],
            names=tuple(
                f"finger_{f}_chamber_{c}_pa" for f in range(gripper_model.N_FINGERS)
                for c in range(1, 5)
            ),
            low=np.zeros(n),
            high=np.full(n, DEFAULT.max_pressure_pa),
        )  # fmt: skip
        self.last_action_clipped = np.zeros(n, dtype=bool)
        super().__init__(random=random)

    def initialize_episode(self, physics):
        m, d = physics.model.ptr, physics.data.ptr
        mujoco_lib.mj_resetDataKeyframe(m, d, m.key("home").id)
        physics.reset_supply()
        if self._kind == "grasp":
            self.object_name = str(self.random.choice(self._objects))
            physics.object_name = self.object_name
            obj = gripper_model.OBJECTS[self.object_name]
            # The flange setting for this object (disk: the inner circle), before placing it.
            gripper_model.set_finger_circle(
                m, physics.handles, gripper_model.finger_circle_for(obj)
            )
            gripper_lib.place_object(m, d, self.object_name)
            offset = gripper_model.palm_height_for(obj) - gripper_model.palm_height_for(
                gripper_model.OBJECTS["ball"]
            )
            physics.lift_offset_m = offset
            d.qpos[m.joint("palm_lift").qposadr[0]] = offset
            d.ctrl[m.actuator("palm_lift").id] = offset
        else:  # the bulb starts a little up or down its thread (turn and advance coupled)
            turn = self.random.uniform(-_START_TURN, _START_TURN)
            pitch = gripper_model.DEFAULT_GRIPPER.thread_pitch_m
            d.qpos[m.joint(physics.handles.screw_hinge).qposadr[0]] = turn
            d.qpos[m.joint(physics.handles.screw_slide).qposadr[0]] = turn * pitch / (2 * np.pi)
        self.last_action_clipped = np.zeros_like(self.last_action_clipped)
        self._term_cache = None
        mujoco_lib.mj_forward(m, d)
        super().initialize_episode(physics)

    def action_spec(self, physics):
        return self.action_map.spec()

    def before_step(self, action, physics):
        physics.set_command(self.action_map.to_physical(action))
        self.last_action_clipped = self.action_map.last_clipped.copy()

    def get_observation(self, physics):
        obs = {
            "finger_angles": physics.finger_angles(),
            "finger_velocities": physics.finger_velocities(),
            "chamber_pressures": physics.chamber_pressures() / DEFAULT.max_pressure_pa,
        }
        if self._kind == "grasp":
            obs["object_to_palm"] = physics.object_to_palm()
            obs["lift_reward"] = np.array([self._term(physics)])
        else:
            obs["bulb"] = np.array([physics.bulb_turn(), physics.seated_depth()])
            obs["depth_reward"] = np.array([self._term(physics)])
        return obs

    def _term(self, physics) -> float:
        """The reward term, computed once per physics state: dm_control asks for the reward and
        then the observation of the same step (keyed on the time and the state's bytes)."""
        d = physics.data.ptr
        key = (d.time, d.qpos.tobytes(), self.object_name)
        cached = getattr(self, "_term_cache", None)
        if cached is not None and cached[0] == key:
            return cached[1]
        term = self._lift_term(physics) if self._kind == "grasp" else self._depth_term(physics)
        self._term_cache = (key, term)
        return term

    def _lift_term(self, physics) -> float:
        return float(rewards.tolerance(
            physics.object_lift(), bounds=(0.8 * _LIFT_HEIGHT, np.inf), margin=0.8 * _LIFT_HEIGHT,
            sigmoid="linear",
        ))  # fmt: skip

    def _depth_term(self, physics) -> float:
        return float(rewards.tolerance(
            physics.seated_depth(), bounds=(_SEATED_DEPTH, np.inf), margin=_SEATED_DEPTH,
            sigmoid="linear",
        ))  # fmt: skip

    def get_reward(self, physics):
        return self._term(physics)


def _grasp_policy(env):
    """Close every finger at 100 kPa on the drawn object: chambers 1+2 (inward) on the ball,
    bulb and glass; on the disk (on edge, fingers on the inner circle) each finger bends toward
    its plane, off its own chamber axes (the omnidirectional bend)."""

    def policy(time_step):
        obj = gripper_model.OBJECTS[env.task.object_name]
        return env.task.action_map.to_normalised(gripper_lib.grasp_pressures(obj, _GRASP_PRESSURE))

    return policy


def _screw_policy(env):
    """The scripted twist gait (seed Fig. 18): grip, twist, release, return."""
    gait = gripper_lib.ScrewGait()

    def policy(time_step):
        return env.task.action_map.to_normalised(gait.pressures_pa(env.physics.data.time))

    return policy


POLICIES = {"grasp": _grasp_policy, "screw_bulb": _screw_policy}
