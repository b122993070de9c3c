"""Directional jumper domain: onto a pillar, out of and into a bottle, hop, escape sand (seed 000)."""

from __future__ import annotations

import collections
import math

import mujoco as mujoco_lib
import numpy as np
from dm_control import mujoco
from dm_control.rl import control
from dm_control.suite import base
from dm_control.utils import containers

from softjump import actions, rewards, state_cache, validation
from softjump.jumper import JumperParams, SnapModel, episodes, policies
from softjump.jumper import bottle as bottle_lib
from softjump.jumper import hop as hop_lib
from softjump.jumper import model as model_lib
from softjump.jumper import snap as snap_lib
from softjump.jumper import terrain as terrain_lib
from softjump.jumper.params import DEFAULT_PARAMS

SUITE = containers.TaggedTasks()

_CONTROL_TIMESTEP = 0.002  # s
_TIME_LIMIT = 1.5  # s
_TARGETS = {
    "pillar": "pillar",
    "bottle": "bottle_escape",
    "bottle_enter": "bottle_enter",
    "hop": "hop",
    "escape_sand": "escape_sand",
}
_HOP_TARGETS = ("hop", "escape_sand")  # continuous jumping: the action is the next preset
_HOP_TIME_LIMIT = 2.0  # s: a 40 kPa cycle on flat lasts 0.45 s (models/jumper/README.md)
_SAND_TIME_LIMIT = 1.0  # s: the policy's 150 kPa cycle is out at its 2nd snap, at rest by 0.7 s
_FREE_MARGIN = 0.02  # m: the escape reward rises over this beyond the sand layer's edge
_REST_SPEED = 0.01  # m/s: at rest below this
_REST_MARGIN = 0.1  # m/s
_TOP_MARGIN = 0.02  # m: reward falls off over this distance beyond the pillar's top face
_SURFACE_BAND = 0.003  # m: C within this of its upright rest height on the top counts fully
_OUTSIDE_MARGIN = 0.03  # m: reward falls off over this distance inside the bottle's outline


def get_model_and_assets(scene: str = "pillar") -> tuple[str, dict[str, bytes]]:
    """The scene XML string and the assets it includes."""
    xml = {
        "pillar": model_lib.pillar_scene_xml,
        "bottle": model_lib.bottle_scene_xml,
        "stones": lambda: terrain_lib.scene_xml("stones", 0),
        "buried": lambda: terrain_lib.scene_xml("buried", 0),
    }[scene]()
    return xml, model_lib.assets()


@SUITE.add("benchmarking")
def pillar(
    time_limit=_TIME_LIMIT, random=None, environment_kwargs=None, distance_m=None, height_m=None
):
    """Jump onto the top of a pillar drawn per episode (or fixed by distance_m, height_m, in m)."""
    fixed = episodes.fixed_pillar(distance_m, height_m)
    physics = Physics.from_xml_string(*get_model_and_assets("pillar"))
    task = Jumper(target="pillar", random=random, fixed_pillar=fixed)
    return _environment(physics, task, time_limit, environment_kwargs)


@SUITE.add("benchmarking")
def bottle_escape(time_limit=_TIME_LIMIT, random=None, environment_kwargs=None):
    """Start on the floor of the 130 mm bottle; come to rest outside it."""
    physics = Physics.from_xml_string(*get_model_and_assets("bottle"))
    task = Jumper(target="bottle", random=random)
    return _environment(physics, task, time_limit, environment_kwargs)


@SUITE.add("benchmarking")
def bottle_enter(time_limit=_TIME_LIMIT, random=None, environment_kwargs=None):
    """Start on the floor outside the 130 mm bottle; come to rest inside it (seed Fig. 5A)."""
    physics = Physics.from_xml_string(*get_model_and_assets("bottle"))
    task = Jumper(target="bottle_enter", random=random)
    return _environment(physics, task, time_limit, environment_kwargs)


@SUITE.add("benchmarking")
def hop(time_limit=_HOP_TIME_LIMIT, random=None, environment_kwargs=None):
    """Jump after jump across a bed of stones drawn per episode to a goal 0.1-0.3 m ahead."""
    physics = Physics.from_xml_string(*get_model_and_assets("stones"))
    task = Jumper(target="hop", random=random)
    return _environment(physics, task, time_limit, environment_kwargs)


@SUITE.add("benchmarking")
def escape_sand(time_limit=_SAND_TIME_LIMIT, random=None, environment_kwargs=None):
    """Start buried under 5 mm of sand; jump until clear of the layer (seed Fig. 5D)."""
    physics = Physics.from_xml_string(*get_model_and_assets("buried"))
    task = Jumper(target="escape_sand", random=random)
    return _environment(physics, task, time_limit, environment_kwargs)


def _environment(physics, task, time_limit, environment_kwargs):
    validation.positive("time_limit", time_limit, "s")
    physics.latch = snap_lib.Latch(task.snap_model, task.params)
    return control.Environment(
        physics,
        task,
        time_limit=time_limit,
        control_timestep=_CONTROL_TIMESTEP,
        **(environment_kwargs or {}),
    )


class Physics(mujoco.Physics):
    """Physics of the jumper with named quantities; it steps through the one snap path."""

    latch: snap_lib.Latch | None = None
    cycle: hop_lib.Cycle | None = None  # the hop tasks step the semi-open cycle
    preset_pa: float = 0.0  # the hop tasks' next preset

    def step(self, nstep: int = 1) -> None:
        """Advance `nstep` physics steps, snapping the shell when the chamber reaches p_c."""
        if self.latch is None:
            return super().step(nstep)
        if self.cycle is not None:
            with self.check_invalid_state():
                return self.cycle.step(self.preset_pa, nstep)
        with self.check_invalid_state():
            snap_lib.advance(self.model.ptr, self.data.ptr, self.latch, nstep)

    def chamber_pressure(self) -> float:
        """Gauge pressure in the actuator's cavity (Pa): the supply actuator's activation."""
        return float(self.data.act[0])

    def _ids(self) -> tuple[int, int, int]:
        """(centroid site, bar hinge's qpos address, frame body), looked up by name once per
        model (a named index costs more than the step's arithmetic)."""
        cached = self.__dict__.get("_id_cache")
        m = self.model.ptr
        if cached is None or cached[0] is not m:
            ids = (m.site("centroid").id, int(m.joint("bar_hinge").qposadr[0]), m.body("frame").id)
            cached = self.__dict__["_id_cache"] = (m, ids)
        return cached[1]

    def centroid_position(self) -> np.ndarray:
        """Position of the tube centroid C (m)."""
        return self.data.ptr.site_xpos[self._ids()[0]].copy()

    def centroid_velocity(self) -> np.ndarray:
        """Linear velocity of the frame (m/s)."""
        return self.data.qvel[:3].copy()

    def bar_angle(self) -> float:
        """Angle between the active bar and the frame (rad)."""
        return float(self.data.ptr.qpos[self._ids()[1]])

    def tilt(self) -> float:
        """Tilt of the tube axis from vertical, + toward the jump (rad)."""
        xmat = self.data.ptr.xmat[self._ids()[2]]  # row-major: the axis is column 2
        return float(np.arctan2(xmat[2], xmat[8]))

    def spring_energy(self) -> float:
        """Energy in the bar's torsional spring (J)."""
        return model_lib.spring_energy_j(self.model.ptr, self.data.ptr)

    def kinetic_energy(self) -> float:
        """Kinetic energy of the robot (J)."""
        return float(0.5 * self.data.qvel @ self._mass_times(self.data.qvel))

    def _mass_times(self, v: np.ndarray) -> np.ndarray:
        out = np.zeros_like(v)
        mujoco_lib.mj_mulM(self.model.ptr, self.data.ptr, out, v)
        return out

    def scalar_channels(self) -> dict[str, float]:
        """Channels for replays, SI-suffixed."""
        return {
            "chamber_pressure_pa": self.chamber_pressure(),
            "bar_angle_rad": self.bar_angle(),
            "tilt_rad": self.tilt(),
            "spring_energy_j": self.spring_energy(),
            "kinetic_energy_j": self.kinetic_energy(),
        }


class Jumper(base.Task):
    """Command the supply pressure; the shell snaps at p_c; reward coming to rest at the target."""

    def __init__(
        self,
        target: str,
        random=None,
        params: JumperParams = DEFAULT_PARAMS,
        fixed_pillar: model_lib.Pillar | None = None,
    ):
        if target not in _TARGETS:
            raise ValueError(f"target must be one of {list(_TARGETS)}, got {target!r}")
        self._target = target
        self.params = params
        self.snap_model = SnapModel.load()
        self.snap_model.require_matches(params)
        self._fixed_pillar = fixed_pillar
        self.pillar = fixed_pillar or model_lib.DEFAULT_PILLAR
        self.bottle = bottle_lib.Bottle()
        self.goal_m = 0.5 * sum(episodes.GOAL_RANGE)  # the hop task draws it per episode
        name = "jumper/" + _TARGETS[target]
        self.action_map = actions.ActionMap(
            name, ("supply_pressure_pa",), [0.0], [params.max_pressure_pa]
        )
        self.last_action_clipped = self.action_map.last_clipped
        self._latch: snap_lib.Latch | None = None
        super().__init__(random=random)

    @property
    def snapped(self) -> bool:
        """Whether the shell has snapped in this episode."""
        return self._latch is not None and self._latch.snapped

    def initialize_episode(self, physics):
        state_cache.clear(self)  # the episode's target is drawn below
        physics.reset(keyframe_id=0)
        if self._target == "pillar":
            self.pillar = self._fixed_pillar or episodes.draw_pillar(self.random)
            episodes.place_pillar(physics, self.pillar)
        else:
            if self._target == "hop":
                terrain_lib.redraw_stones(physics.model.ptr, self.random)
                self.goal_m = float(self.random.uniform(*episodes.GOAL_RANGE))
            physics.named.data.qpos["root"][0] = episodes.start_x_m(self._target, self.random)
        snap_lib.settle(physics.model.ptr, physics.data.ptr, physics.latch)
        self._latch = physics.latch
        if self._target in _HOP_TARGETS:
            physics.preset_pa = 0.0
            physics.cycle = hop_lib.Cycle(
                physics.model.ptr, physics.data.ptr, physics.latch, self.snap_model
            )
        super().initialize_episode(physics)

    def action_spec(self, physics):
        """[-1, 1]: 0 Pa to the supply's maximum (softjump.actions)."""
        return self.action_map.spec()

    def before_step(self, action, physics):
        if self._target in _HOP_TARGETS:  # the preset of the next fill (hop.Cycle)
            physics.preset_pa = float(self.action_map.to_physical(action)[0])
        else:
            physics.data.ctrl[0] = self.action_map.to_physical(action)[0]
        self.last_action_clipped = self.action_map.last_clipped

    def get_observation(self, physics):
        obs = collections.OrderedDict()
        obs["centroid_position"] = physics.centroid_position()
        obs["centroid_velocity"] = physics.centroid_velocity()
        obs["tilt"] = np.array([physics.tilt()])
        obs["bar_angle"] = np.array([physics.bar_angle()])
        obs["chamber_pressure"] = np.array([physics.chamber_pressure()])
        obs["snapped"] = np.array([float(self.snapped)])
        if self._target == "pillar":
            obs["pillar"] = np.array([self.pillar.distance_m, self.pillar.height_m])
        if self._target == "hop":
            obs["goal"] = np.array([self.goal_m])
        terms = self._cached_terms(physics)
        obs.update({f"reward_{k}": np.array([v]) for k, v in terms.items()})
        return obs

    def _cached_terms(self, physics) -> dict[str, float]:
        """`reward_terms`, once per physics state (the reward and the observation share it)."""
        return state_cache.once_per_state(self, physics, self.reward_terms)

    def reward_terms(self, physics) -> dict[str, float]:
        c = physics.centroid_position()
        speed = float(np.linalg.norm(physics.centroid_velocity()))
        at_rest = rewards.tolerance(speed, bounds=(0.0, _REST_SPEED), margin=_REST_MARGIN)
        if self._target == "pillar":
            p = self.pillar
            over_top = rewards.tolerance(
                c[0], bounds=(p.distance_m, p.distance_m + p.width_m), margin=_TOP_MARGIN
            )
            rest_z = p.height_m + self.params.centroid_height_m
            on_surface = rewards.tolerance(
                c[2] - rest_z, bounds=(-_SURFACE_BAND, _SURFACE_BAND), margin=_TOP_MARGIN
            )
            return {"on_target": float(over_top * on_surface), "at_rest": float(at_rest)}
        if self._target == "hop":  # progress toward the goal, 0 at the start, 1 beyond it
            progress = rewards.tolerance(
                c[0], (self.goal_m, np.inf), self.goal_m, "linear", value_at_margin=0.0
            )
            return {"progress": float(progress)}
        if self._target == "escape_sand":  # clear of the layer's edge, rising over 20 mm
            edge = terrain_lib.SAND.cover_half_width_m + self.params.tube_outer_radius_m
            free = rewards.tolerance(
                float(np.hypot(c[0], c[1])), (edge, np.inf), _FREE_MARGIN, "linear", 0.0
            )
            return {"free": float(free)}
        if self._target == "bottle_enter":
            b = self.bottle
            inner_r = b.body_radius_m - self.params.tube_outer_radius_m
            within = rewards.tolerance(
                float(np.hypot(c[0], c[1])), bounds=(0.0, inner_r), margin=_OUTSIDE_MARGIN
            )
            low = rewards.tolerance(
                c[2], bounds=(-np.inf, b.shoulder_bottom_m), margin=_OUTSIDE_MARGIN
            )
            return {"on_target": float(within * low), "at_rest": float(at_rest)}
        outside_r = self.bottle.body_radius_m + self.bottle.wall_thickness_m
        outside_r += self.params.tube_outer_radius_m
        outside = rewards.tolerance(
            float(np.hypot(c[0], c[1])), bounds=(outside_r, np.inf), margin=_OUTSIDE_MARGIN
        )
        return {"on_target": float(outside), "at_rest": float(at_rest)}

    def get_reward(self, physics):
        return float(math.prod(self._cached_terms(physics).values()))  # np.prod's product


POLICIES = {
    "pillar": policies.pillar,
    "bottle_escape": policies.bottle_escape,
    "bottle_enter": policies.bottle_enter,
    "hop": policies.hop,
    "escape_sand": policies.escape_sand,
}
