"""Inchworm crawler domain: crawl forward, or reach a target heading and distance (seed 001 §5.2)."""

from __future__ import annotations

import collections
import functools
import math

import numpy as np
from dm_control import mujoco
from dm_control.rl import control
from dm_control.suite import base
from dm_control.utils import containers

from softjump import actions, rewards, state_cache, validation
from softjump.fourchamber import crawler_drive as drive_lib
from softjump.fourchamber import crawler_gait as gait_lib
from softjump.fourchamber import crawler_model as crawler_lib
from softjump.fourchamber.params import DEFAULT as _ACTUATOR

SUITE = containers.TaggedTasks()

_PARAMS = crawler_lib.DEFAULT_CRAWLER
_CONTROL_TIMESTEP = _PARAMS.control_timestep_s  # s
_CRAWL_TIME_LIMIT = 10.0  # s, ten gait cycles
_CRAWL_TO_TIME_LIMIT = 25.0  # s
_TARGET_DISTANCE_RANGE = (0.08, 0.20)  # m from the start position
_TARGET_RADIUS = 0.02  # m: inside it the position term is 1
_TARGET_MARGIN = 0.10  # m
_HEADING_TOLERANCE = math.radians(15.0)  # rad
_HEADING_MARGIN = math.radians(45.0)  # rad
# rad from the start heading, either side: at least _HEADING_TOLERANCE off, so that facing the
# target is part of every episode (inside the tolerance the facing term would start at 1).
_TARGET_HEADING_RANGE = (_HEADING_TOLERANCE, math.pi / 3.0)
# Scripted crawl_to policy (a controller, not physics).
_AIM_DEADBAND = math.radians(10.0)  # rad: forward cycles inside it
# Side-pair share of its steering cycles: at 100 kPa, 19 deg and 20 mm forward per cycle (the
# fitted released cup; s = 0.9 would turn 106 deg, past the deadband both ways).
_STEER_FRACTION = 0.25
# The scripted policies arch at the actuator's full 100 kPa (a controller choice): the seed's
# own gait pressure, fitted to its 1.2 mm step (~15 kPa, `_PARAMS.arch_pressure_pa`), steers
# (15 deg per cycle) but steps 1.2 mm per cycle, too slow for 8-20 cm in 25 s
# (models/fourchamber/README.md "Fit").
_POLICY_ARCH_PRESSURE_PA = _ACTUATOR.max_pressure_pa
_AIM_AT_HEADING = 0.05  # m: nearer than this, aim at the target heading, not the bearing
# `crawl` starts from the home pose turned and shifted a little, drawn per episode: heading in
# +- this (rad), hub position in +- _START_OFFSET (m) in x and y.
_START_HEADING = math.radians(5.0)
_START_OFFSET = 0.005
_TASKS = {False: "crawler/crawl", True: "crawler/crawl_to"}
_TARGET_MARKER = (
    '    <site name="target" type="cylinder" size="0.02 0.0005" pos="0.1 0 0.0005" '
    'material="target"/>\n'
)


def get_model_and_assets(target: bool = False) -> tuple[str, dict[str, bytes]]:
    """The scene XML string (with a target marker for `crawl_to`) and the assets it includes."""
    extra = _TARGET_MARKER if target else ""
    return crawler_lib.scene_xml(_PARAMS, extra), crawler_lib.assets(_PARAMS)


@SUITE.add("benchmarking")
def crawl(time_limit=_CRAWL_TIME_LIMIT, random=None, environment_kwargs=None):
    """Crawl forward (+x) as fast as the gait allows."""
    validation.task_kwargs(_TASKS[False], time_limit, random, environment_kwargs)
    physics = Physics.from_xml_string(*get_model_and_assets())
    task = Crawler(target=False, random=random)
    return control.Environment(
        physics,
        task,
        time_limit=time_limit,
        control_timestep=_CONTROL_TIMESTEP,
        **(environment_kwargs or {}),
    )


@SUITE.add("benchmarking")
def crawl_to(time_limit=_CRAWL_TO_TIME_LIMIT, random=None, environment_kwargs=None):
    """Reach a point at a heading and distance drawn per episode, facing along that heading."""
    validation.task_kwargs(_TASKS[True], time_limit, random, environment_kwargs)
    physics = Physics.from_xml_string(*get_model_and_assets(target=True))
    task = Crawler(target=True, random=random)
    return control.Environment(
        physics,
        task,
        time_limit=time_limit,
        control_timestep=_CONTROL_TIMESTEP,
        **(environment_kwargs or {}),
    )


class Physics(mujoco.Physics):
    """Physics of the crawler with named quantities; `drive` holds the pneumatic state."""

    drive: drive_lib.CrawlerDrive | None = None

    def _ids(self) -> tuple[int, int, list[int]]:
        """(centroid site, hub body, cup centre sites), looked up by name once."""
        ids = getattr(self, "_id_cache", None)
        if ids is None:
            m = self.model.ptr
            cups = [m.site(f"{side}_cup_center").id for side in crawler_lib.SIDES]
            ids = self._id_cache = (m.site("centroid").id, m.body("hub").id, cups)
        return ids

    def hub_position(self) -> np.ndarray:
        """Position of the central joint (m)."""
        return self.data.ptr.site_xpos[self._ids()[0]].copy()

    def hub_velocity(self) -> np.ndarray:
        """Linear velocity of the central joint (m/s)."""
        return self.data.qvel[:3].copy()

    def heading(self) -> float:
        """Yaw of the central joint's forward axis (rad, + = left of +x)."""
        return gait_lib.hub_heading_rad(self.data.ptr, self._ids()[1])

    def cup_heights(self) -> np.ndarray:
        """Heights of the front and rear cup faces above the floor (m)."""
        return self.data.ptr.site_xpos[self._ids()[2], 2]

    def line_pressures(self) -> np.ndarray:
        """Pressures the chambers feel on lines 1-4 (Pa)."""
        return self.drive.lines.felt_pressure_pa.copy() if self.drive else np.zeros(4)

    def vacuums(self) -> np.ndarray:
        """Front and rear cup vacuum (Pa)."""
        return self.drive.vacuum.felt_pressure_pa.copy() if self.drive else np.zeros(2)

    def bend_angles(self) -> np.ndarray:
        """Every unit hinge angle of both actuators (rad)."""
        adr = getattr(self, "_bend_qpos", None)
        if adr is None:  # the joints' qpos addresses, looked up by name once
            m = self.model.ptr
            self._bend_qpos = adr = np.array(
                [
                    m.joint(f"{s}_bend_{a}_{i}").qposadr[0]
                    for s in crawler_lib.SIDES
                    for a in "xy"
                    for i in range(_ACTUATOR.n_units)
                ]
            )
        return self.data.qpos[adr].copy()

    def scalar_channels(self) -> dict[str, float]:
        """Channels for replays, SI-suffixed."""
        channels = {f"line_{i + 1}_pressure_pa": p for i, p in enumerate(self.line_pressures())}
        channels.update(
            {f"{s}_vacuum_pa": v for s, v in zip(crawler_lib.SIDES, self.vacuums(), strict=True)}
        )
        channels["heading_rad"] = self.heading()
        channels["hub_height_m"] = float(self.hub_position()[2])
        return channels


class Crawler(base.Task):
    """Actions: line pressures 1-4 and the two cup vacuums, through the pneumatics.

    Each element is normalised to [-1, 1] (`softjump.actions`): `action_map` maps it onto its
    line's 0 Pa to maximum pressure (lines) or maximum vacuum (cups). A finite action outside
    [-1, 1] is clipped; `last_action_clipped` (bool, one per element) says which elements of
    the last action were. The observations keep the felt pressures in Pa.
    """

    def __init__(self, target: bool, random=None, dynamics: bool = True, hysteresis: bool = True):
        self._target = target
        self._dynamics, self._hysteresis = dynamics, hysteresis
        self.target_heading = 0.0
        self.target_distance = float(np.mean(_TARGET_DISTANCE_RANGE))
        lines = crawler_lib.LINES
        self.action_map = actions.ActionMap(
            task=_TASKS[target],
            names=drive_lib.ACTION_NAMES,
            low=np.zeros(lines + 2),
            high=[_ACTUATOR.max_pressure_pa] * lines + [_PARAMS.max_vacuum_pa] * 2,
        )
        self.last_action_clipped = np.zeros(lines + 2, dtype=bool)
        super().__init__(random=random)

    @property
    def target_point(self) -> np.ndarray:
        return self.target_distance * np.array(
            [math.cos(self.target_heading), math.sin(self.target_heading)]
        )

    def action_spec(self, physics):
        return self.action_map.spec()

    def initialize_episode(self, physics):
        physics.reset(keyframe_id=0)
        physics.drive = drive_lib.CrawlerDrive(
            physics.model.ptr,
            _PARAMS,
            _ACTUATOR,
            dynamics=self._dynamics,
            hysteresis=self._hysteresis,
        )
        if self._target:
            u = self.random.uniform(-1.0, 1.0)  # one draw: side and size of the heading
            low, high = _TARGET_HEADING_RANGE
            self.target_heading = float(math.copysign(low + abs(u) * (high - low), u))
            self.target_distance = float(self.random.uniform(*_TARGET_DISTANCE_RANGE))
            sid = physics.model.name2id("target", "site")
            physics.model.site_pos[sid][:2] = self.target_point
        else:
            yaw = self.random.uniform(-_START_HEADING, _START_HEADING)
            physics.data.qpos[:2] = self.random.uniform(-_START_OFFSET, _START_OFFSET, 2)
            physics.data.qpos[3:7] = [math.cos(0.5 * yaw), 0.0, 0.0, math.sin(0.5 * yaw)]
            physics.forward()
        self.last_action_clipped = np.zeros_like(self.last_action_clipped)
        state_cache.clear(self)
        super().initialize_episode(physics)

    def before_step(self, action, physics):
        command = self.action_map.to_physical(action)
        self.last_action_clipped = self.action_map.last_clipped.copy()
        physics.drive.step(command, _CONTROL_TIMESTEP, physics.data.ptr)

    def get_observation(self, physics):
        obs = collections.OrderedDict()
        heading = physics.heading()
        obs["hub_position"] = physics.hub_position()
        obs["heading"] = np.array([math.cos(heading), math.sin(heading)])
        obs["hub_velocity"] = physics.hub_velocity()
        obs["bend_angles"] = physics.bend_angles()
        obs["cup_heights"] = physics.cup_heights()
        obs["line_pressures"] = physics.line_pressures()
        obs["vacuums"] = physics.vacuums()
        if self._target:
            offset = self.target_point - obs["hub_position"][:2]
            cos, sin = math.cos(heading), math.sin(heading)
            obs["target_in_hub_frame"] = np.array(
                [cos * offset[0] + sin * offset[1], -sin * offset[0] + cos * offset[1]]
            )
            obs["heading_error"] = np.array([_wrap(self.target_heading - heading)])
        obs.update({f"reward_{k}": np.array([v]) for k, v in self._cached_terms(physics).items()})
        return obs

    def _cached_terms(self, physics) -> dict[str, float]:
        """`reward_terms`, once per physics state (the reward and the observation share it)."""
        return state_cache.once_per_state(self, physics, self.reward_terms)

    def reward_terms(self, physics) -> dict[str, float]:
        if not self._target:
            forward = float(physics.hub_velocity()[0])
            speed = rewards.tolerance(
                forward,
                bounds=(_crawl_speed(), math.inf),
                margin=_crawl_speed(),
                sigmoid="linear",
                value_at_margin=0.0,
            )
            return {"speed": float(speed)}
        distance = float(np.linalg.norm(self.target_point - physics.hub_position()[:2]))
        near = rewards.tolerance(distance, bounds=(0.0, _TARGET_RADIUS), margin=_TARGET_MARGIN)
        error = abs(_wrap(self.target_heading - physics.heading()))
        facing = rewards.tolerance(error, bounds=(0.0, _HEADING_TOLERANCE), margin=_HEADING_MARGIN)
        return {"near_target": float(near), "facing": float(facing)}

    def get_reward(self, physics):
        return float(math.prod(self._cached_terms(physics).values()))  # np.prod's product


@functools.lru_cache(maxsize=1)
def _crawl_speed() -> float:
    """Forward speed for full `crawl` reward (m/s): the analytic model's step per cycle at the
    scripted policies' arch pressure (crawler_gait.predicted_step_length_m), the unloaded
    actuator's ideal."""
    return gait_lib.predicted_step_length_m(_POLICY_ARCH_PRESSURE_PA)[0] / _PARAMS.cycle_s


def _wrap(angle_rad: float) -> float:
    return math.remainder(angle_rad, 2.0 * math.pi)


def _crawl_policy(env):
    """The seed's gait (steps 1-5) at the policies' arch pressure (100 kPa)."""
    gait = gait_lib.Gait(params=_PARAMS, arch_pressure_pa=_POLICY_ARCH_PRESSURE_PA)
    return lambda time_step: env.task.action_map.to_normalised(gait.action(env.physics.data.time))


def _crawl_to_policy(env):
    """Per cycle: a steering cycle while the robot points off the target by more than
    _AIM_DEADBAND, else a forward cycle; inside the target radius, hold with both cups on.
    Far away it aims at the bearing to the target, near it at the target heading."""
    gaits = {
        side: gait_lib.Gait(
            params=_PARAMS,
            arch_pressure_pa=_POLICY_ARCH_PRESSURE_PA,
            steer=side,
            steer_fraction=_STEER_FRACTION,
        )
        for side in crawler_lib.STEER_CHOICES
    }
    gaits[None] = gait_lib.Gait(params=_PARAMS, arch_pressure_pa=_POLICY_ARCH_PRESSURE_PA)
    hold = np.array([0.0] * crawler_lib.LINES + [_PARAMS.max_vacuum_pa] * 2)
    state = {"cycle": -1, "mode": None}

    def policy(time_step):
        t = env.physics.data.time
        cycle = math.floor(t / _PARAMS.cycle_s + 1e-9)
        if cycle != state["cycle"]:
            state["cycle"] = cycle
            state["mode"] = _choose(env.task, env.physics)
        command = hold if state["mode"] == "hold" else gaits[state["mode"]].action(t)
        return env.task.action_map.to_normalised(command)

    return policy


def _choose(task: Crawler, physics: Physics):
    """The next cycle of the crawl_to policy: None (forward), 'left', 'right' or 'hold'."""
    offset = task.target_point - physics.hub_position()[:2]
    distance = float(np.linalg.norm(offset))
    if distance < _TARGET_RADIUS:
        return "hold"
    aim = math.atan2(offset[1], offset[0]) if distance > _AIM_AT_HEADING else task.target_heading
    error = _wrap(aim - physics.heading())
    if abs(error) <= _AIM_DEADBAND:
        return None
    return "left" if error > 0 else "right"


POLICIES = {"crawl": _crawl_policy, "crawl_to": _crawl_to_policy}
