"""BH-SBA bistable spine domain: swing, crawl (per variant), swim and grasp (seed 002)."""

from __future__ import annotations

import collections
import math

import mujoco as mujoco_lib
import numpy as np
from dm_control import mujoco
from dm_control.rl import control
from dm_control.suite import base
from dm_control.utils import containers

from softjump import actions, rewards, validation
from softjump.bhsba import driver as spine_driver
from softjump.bhsba import model as model_lib
from softjump.bhsba import policies, swimmer_model
from softjump.bhsba.crawl import DirectionalFeet
from softjump.bhsba.gripper_model import GRIPPER_LIFT_RANGE_M
from softjump.bhsba.params import (
    CRAWLER_PRETENSION_M,
    GRIPPER_PRETENSION_M,
    SEED_PRETENSION_M,
    VARIANTS,
    BhsbaParams,
    gripper_params,
)

SUITE = containers.TaggedTasks()

_CONTROL_TIMESTEP = 0.002  # s
_CRAWL_TIME_LIMIT = 4.0  # s
_SWIM_TIME_LIMIT = 4.0  # s
_GRASP_TIME_LIMIT = 2.0  # s
_SWING_TIME_LIMIT = 1.5  # s
_SWING_TOLERANCE = 0.05  # rad: within this of a stop counts as arrived
_CRAWL_SPEED = 0.1  # m/s: full reward at or above (seed Movie S4 speeds are 37-174 mm/s)
_SWIM_SPEED = 0.1  # m/s
_LIFT_HEIGHT = 0.03  # m: object raised this far counts as held
_MAX_SLOPE = 0.5  # rad: the crawler's floor tilt, as `crawl.crawl` takes it
# Initial state: each spine joint starts this far at most (uniform, `self.random`) from its
# home angle (the negative rest state, or straight): ASSUMPTION, a mounting tolerance.
_START_ANGLE_SPREAD = 0.01  # rad


def get_model_and_assets(kind: str, p: BhsbaParams | None = None, slope_rad: float = 0.0):
    """The scene XML string and the files it includes."""
    return model_lib.model_and_assets(kind, p, slope_rad)


def _params(task: str, variant: str, pretension_m: float) -> BhsbaParams:
    """The variant's parameters; InputError naming the bad keyword and value."""
    if variant not in VARIANTS:
        raise validation.InputError(
            f"bhsba/{task}: variant must be one of {VARIANTS}, got {variant!r}"
        )
    validation.non_negative("pretension_m", pretension_m, "m")
    return BhsbaParams(variant=variant, pretension_m=pretension_m)


def _action_map(task: str, physics: Physics, joints: tuple[str, ...]) -> actions.ActionMap:
    """Both faces of every spine (0 Pa to the supply maximum), then the grasp's lift stage."""
    names = [f"{j}_{face}_face_pa" for j in joints for face in ("positive", "negative")]
    high = [physics.max_pressure_pa()] * len(names)
    if task == "grasp":
        names, high = [*names, "lift_m"], [*high, GRIPPER_LIFT_RANGE_M]
    return actions.ActionMap(f"bhsba/{task}", tuple(names), np.zeros(len(names)), high)


def _env(physics, task, time_limit, environment_kwargs):
    validation.positive("time_limit", time_limit, "s")
    return control.Environment(
        physics, task, time_limit=time_limit, control_timestep=_CONTROL_TIMESTEP,
        **(environment_kwargs or {}),
    )


@SUITE.add("easy")
def swing(
    time_limit=_SWING_TIME_LIMIT, random=None, environment_kwargs=None, variant="bh-sba",
    pretension_m=SEED_PRETENSION_M,
):
    """Swing the spine from stop to stop (Movie S1): reward 1 on each arrival at the far stop.

    The target is the stop opposite the start (+-theta_s; the SBA, which has no stops, the
    same +-60 deg, Movie S2's swing angle); reaching it (within _SWING_TOLERANCE, or past it)
    pays 1 for that control step and flips the target, so the return counts swings and resting
    on a stop, or near one at the rest angle, earns nothing. The signed angle from the spine
    to the target stop is observed (`target_offset`; its sign is the target's).
    """
    p = _params("swing", variant, pretension_m)
    physics = Physics.from_xml_string(*get_model_and_assets("swing", p))
    physics.configure({"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    task = Bhsba("swing", _action_map("swing", physics, ("spine",)), random=random,
                 stop_rad=p.stop_angle_rad, variant=variant)
    return _env(physics, task, time_limit, environment_kwargs)


@SUITE.add("benchmarking")
def crawl(
    time_limit=_CRAWL_TIME_LIMIT, random=None, environment_kwargs=None, variant="bh-sba",
    pretension_m=CRAWLER_PRETENSION_M, slope_rad=0.0,
):
    """Crawl forward (+x) on a floor tilted by slope_rad; `variant` sba, h-sba or bh-sba."""
    p = _params("crawl", variant, pretension_m)
    validation.in_range("slope_rad", slope_rad, -_MAX_SLOPE, _MAX_SLOPE, "rad")
    physics = Physics.from_xml_string(*get_model_and_assets("crawler", p, slope_rad))
    physics.configure({"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    physics.configure_feet(slope_rad)
    task = Bhsba("crawl", _action_map("crawl", physics, ("spine",)), random=random)
    return _env(physics, task, time_limit, environment_kwargs)


@SUITE.add("benchmarking")
def swim(
    time_limit=_SWIM_TIME_LIMIT, random=None, environment_kwargs=None, variant="bh-sba",
    pretension_m=SEED_PRETENSION_M,
):
    """Swim head first (-x) in still water (MuJoCo ellipsoid fluid model)."""
    p = _params("swim", variant, pretension_m)
    physics = Physics.from_xml_string(*get_model_and_assets("swimmer", p))
    swimmer_model.zero_fin_virtual_mass(physics.model.ptr)  # the plate chain's continuum limit
    sp = swimmer_model.swimmer_params(p)
    physics.configure({"spine_hinge": sp}, {"spine_hinge": "spine_bend"})
    task = Bhsba("swim", _action_map("swim", physics, ("spine",)), random=random)
    return _env(physics, task, time_limit, environment_kwargs)


@SUITE.add()
def grasp(
    time_limit=_GRASP_TIME_LIMIT, random=None, environment_kwargs=None,
    pretension_m=GRIPPER_PRETENSION_M,
):
    """Close two BH-SBA fingers on an egg-sized ball pneumatically and lift it."""
    validation.non_negative("pretension_m", pretension_m, "m")
    p = gripper_params(pretension_m)
    physics = Physics.from_xml_string(*get_model_and_assets("gripper", p))
    physics.configure(
        {"left_hinge": p, "right_hinge": p},
        {"left_hinge": "left_bend", "right_hinge": "right_bend"},
    )
    task = Bhsba("grasp", _action_map("grasp", physics, ("left", "right")), random=random)
    return _env(physics, task, time_limit, environment_kwargs)


class Physics(mujoco.Physics):
    """MuJoCo physics whose step adds the actuators' elastic and pressure torques."""

    def configure(self, joints: dict[str, BhsbaParams], motors: dict[str, str]) -> None:
        self._joints, self._motors = joints, motors
        self._driver = spine_driver.SpineDriver(self.model.ptr, joints, motors)
        self._command = np.zeros(2 * len(joints))

    def configure_feet(self, slope_rad: float) -> None:
        """The crawler's directional pads (`crawl.DirectionalFeet`), gripping up the floor."""
        along = np.array([math.cos(slope_rad), 0.0, math.sin(slope_rad)])
        pads = DirectionalFeet(self.model.ptr, along=along, params=self._joints["spine_hinge"])
        self._driver.before_physics_step = pads.update
        self._driver.per_step = True  # as `crawl.crawl`: the pads run every step anyway

    def set_command(self, command_pa: np.ndarray) -> None:
        self._command = np.asarray(command_pa, dtype=float)

    def reset_supply(self) -> None:
        self._driver.reset(0.0)
        self._command = np.zeros_like(self._command)

    def step(self, nstep: int = 1) -> None:
        m, d = self.model.ptr, self.data.ptr
        self._driver.step(m, d, self._command, nstep)

    def face_count(self) -> int:
        """How many faces the supply drives (two per spine joint)."""
        return 2 * len(self._joints)

    def max_pressure_pa(self) -> float:
        """The supply's largest command, every face (Pa)."""
        return float(self._driver.max_pressure_pa)

    def commanded_pressures(self) -> np.ndarray:
        """Command of every face, what the supply fills toward (Pa)."""
        return self._command.copy()

    def channel_pressures(self) -> np.ndarray:
        """Felt pressures of every face (Pa)."""
        return self._driver.pressures_pa()

    def spine_joints(self) -> tuple[str, ...]:
        """The spine joints' names, in the faces' order."""
        return tuple(self._joints)

    def spine_angles(self) -> np.ndarray:
        """Spine joint angles (rad)."""
        return self.data.qpos[self._spine_qpos()]  # fancy indexing: a copy

    def _spine_qpos(self) -> list[int]:
        """The spine joints' qpos addresses, looked up once (name lookups cost more than the
        step's arithmetic)."""
        cached = self.__dict__.get("_spine_qpos_cache")
        if cached is None or cached[0] is not self.model.ptr:
            m = self.model.ptr
            cached = (m, [int(m.joint(name).qposadr[0]) for name in self._joints])
            self.__dict__["_spine_qpos_cache"] = cached
        return cached[1]

    def centroid_velocity(self) -> np.ndarray:
        """Velocity of the body's centroid site (m/s)."""
        cached = self.__dict__.get("_velocity_adr_cache")
        if cached is None or cached[0] is not self.model.ptr:
            sensor = self.model.ptr.sensor("framelinvel_centroid")
            adr = int(sensor.adr[0])
            cached = (self.model.ptr, slice(adr, adr + int(sensor.dim[0])))
            self.__dict__["_velocity_adr_cache"] = cached
        return self.data.sensordata[cached[1]].copy()

    def object_height(self) -> float:
        """Height of the grasped object's centre (m)."""
        return float(self.named.data.xpos["object"][2])

    def scalar_channels(self) -> dict[str, float]:
        out = {f"pressure_{i}_pa": float(v) for i, v in enumerate(self.channel_pressures())}
        out.update({f"angle_{i}_rad": float(v) for i, v in enumerate(self.spine_angles())})
        return out


class Bhsba(base.Task):
    """One task class; `kind` selects swing, crawl, swim or grasp.

    Actions are normalised to [-1, 1] per element (`action_map`, `softjump.actions`): each
    face's command from 0 Pa to the supply maximum, the grasp's lift stage from 0 to its
    stroke. `last_action_clipped` (bool, one per element) marks the elements of the last
    action that lay outside [-1, 1] and were clipped to it.
    """

    def __init__(
        self, kind: str, action_map: actions.ActionMap, random=None,
        stop_rad: float = math.pi / 3, variant: str = "bh-sba",
    ):
        self._kind = kind
        self._stop_rad = stop_rad
        self.variant = variant
        self.action_map = action_map
        self.last_action_clipped = np.zeros(len(action_map.names), dtype=bool)
        self._start = np.zeros(1)
        self._target_sign = 1.0  # the start state lies on the negative side: +1 is the far stop
        self._arrived = 0.0
        super().__init__(random=random)

    def initialize_episode(self, physics):
        m, d = physics.model.ptr, physics.data.ptr
        mujoco_lib.mj_resetDataKeyframe(m, d, 0)
        for joint in physics.spine_joints():
            physics.named.data.qpos[joint] += self.random.uniform(
                -_START_ANGLE_SPREAD, _START_ANGLE_SPREAD
            )
        mujoco_lib.mj_forward(m, d)
        physics.reset_supply()
        self.last_action_clipped = np.zeros(len(self.action_map.names), dtype=bool)
        self._start = self._position(physics)
        self._target_sign, self._arrived = 1.0, 0.0
        super().initialize_episode(physics)

    def after_step(self, physics):
        if self._kind == "swing":
            short = self._stop_rad - self._target_sign * float(physics.spine_angles()[0])
            self._arrived = rewards.tolerance(short, (-math.inf, _SWING_TOLERANCE))
            if self._arrived > 0.0:
                self._target_sign = -self._target_sign
        super().after_step(physics)  # the reward colours (`visualize_reward`)

    def _position(self, physics) -> np.ndarray:
        if self._kind == "grasp":
            return np.array([physics.object_height()])
        return np.zeros(3)

    def action_spec(self, physics):
        return self.action_map.spec()

    def before_step(self, action, physics):
        command = self.action_map.to_physical(action)
        self.last_action_clipped = self.action_map.last_clipped.copy()
        n = physics.face_count()
        physics.set_command(command[:n])
        if self._kind == "grasp":
            physics.named.data.ctrl["lift"] = command[n]

    def get_observation(self, physics):
        obs = collections.OrderedDict()
        obs["spine_angles"] = physics.spine_angles()
        obs["pressures"] = physics.channel_pressures()
        if self._kind == "grasp":
            obs["object_height"] = np.array([physics.object_height()])
        elif self._kind == "swing":
            obs["angular_velocity"] = np.array([physics.named.data.qvel["spine_hinge"][0]])
            # Signed angle from the spine to the target stop (rad): its sign is the target's.
            angle = physics.spine_angles()[0]
            obs["target_offset"] = np.array([self._target_sign * self._stop_rad - angle])
        elif self._kind == "swim":
            obs["velocity"] = physics.centroid_velocity()[:2]  # in the water plane (no gravity)
        else:
            obs["velocity"] = physics.centroid_velocity()
        return obs

    def get_reward(self, physics):
        if self._kind == "grasp":
            lift = physics.object_height() - self._start[0]
            return rewards.tolerance(lift, (_LIFT_HEIGHT, math.inf), margin=_LIFT_HEIGHT)
        if self._kind == "swing":
            return self._arrived
        v = physics.centroid_velocity()
        # Linear from 0 at standstill (or backward) to 1 at the target speed (dm_control walker).
        forward, target = (v[0], _CRAWL_SPEED) if self._kind == "crawl" else (-v[0], _SWIM_SPEED)
        return rewards.tolerance(
            forward, (target, math.inf), margin=target, value_at_margin=0.0, sigmoid="linear"
        )


# The seed's gaits and the grasp's timing (softjump.bhsba.policies), as dm_control's scripts.
POLICIES = policies.POLICIES
SWING_GAITS = policies.SWING_GAITS
