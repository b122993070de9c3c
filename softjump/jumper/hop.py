"""Continuous jumping: the semi-open cycle of seed 000 §2.2 / §3.4 as a model, jump after jump.

One cycle: the supply fills the chamber toward the preset pressure (the pulse line's first-order
lag, `JumperParams.pulse_time_constant_s`); at p_c the shell snaps through `snap.advance`, the
one snap path; the incision opens and the air escapes (the supply valve closes and the chamber
vents); the shell "promptly regain[s] its initial inward state" (§2.2) and the latch re-arms
(`snap.Latch.reset`) once the robot has landed and is near rest (or after a dwell); the supply
then refills and the next snap fires. Nothing here changes the jump's physics: the robot,
its snap energy U_t and its contacts are the fitted jumper's.

Cycle times (ASSUMPTIONS with units, `models/jumper/README.md` "Continuous jumping"):
- vent: the chamber empties through the open incision with the line's own 5 ms time constant
  (the model has one first-order pressure state; the seed gives no vent time);
- shell return: at re-arm the latch equality pulls the bar back to theta_1; the supply stays
  closed for `SHELL_RETURN_S` and until the bar is back (the seed: "promptly");
- refill: from vented to p_c along the line's lag, t = -tau ln(1 - p_c / p_i) (closed form,
  6.1 ms at 40 kPa), not an assumption beyond the line's tau.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import mujoco
import numpy as np

from softjump import mujoco_warnings, units, validation
from softjump.jumper import model as model_lib
from softjump.jumper import snap as snap_lib
from softjump.jumper import terrain as terrain_lib
from softjump.jumper.analytic import SnapModel
from softjump.jumper.params import DEFAULT_PARAMS, JumperParams

DEFAULT_PRESSURE_PA = 40.0e3  # inside seed 000 §3.2's 30-50 kPa preset range
# The lowest preset is p_c (1 + this): the line then passes p_c in 6.9 tau = 35 ms, not only
# asymptotically (snap.SNAP_RTOL).
PRESSURE_MARGIN = 1.0e-3
MAX_JUMPS = 20  # a run's limit (each jump is ~0.5 s simulated, ~5 s of CPU)
SHELL_RETURN_S = 0.02  # ASSUMPTION: the shell's return after re-arming ("promptly", §2.2), s
RETURN_TOL_RAD = 0.01  # the bar counts as back at theta_1 within this (rad)
_RETURN_MAX_S = 0.2  # the latch equality (0.2 ms time constant) returns the bar well within (s)
VENTED_FRACTION = 1.0e-3  # ASSUMPTION: re-arm only once the chamber is below this x p_c
REST_SPEED_M_PER_S = 0.01  # ASSUMPTION: near rest below this frame speed ...
REST_HOLD_S = 0.02  # ... held this long (s)
DWELL_S = 0.5  # ASSUMPTION: re-arm anyway this long after landing (s): sand creeps, stones rock
STUCK_TILT_RAD = math.radians(60.0)  # ASSUMPTION: beyond this the bar cannot push off ground
UPRIGHT_TILT_RAD = math.radians(30.0)  # attitude labels: upright below, "side" up to 120 deg
_UPSIDE_DOWN_TILT_RAD = math.radians(120.0)
MIN_RISE_M = 0.005  # ASSUMPTION: a snap is a jump if C also rises this far above its start (m)
_AIRBORNE_MIN_S = 0.003  # no robot contact for this long counts as flight (simulate.py's value)
_NO_FLIGHT_S = 0.2  # no flight within this of the snap: the snap did not lift the robot (s)
_FLIGHT_MAX_S = 2.0  # a flight longer than this is not a hop (s)
_INFLATE_MAX_S = 0.2  # the line reaches p_c within this at any supported pressure (s)


@dataclasses.dataclass(frozen=True)
class Jump:
    """One jump of the cycle; positions are the tube centroid C (m), times data.time (s)."""

    index: int
    command_time_s: float  # the supply opened toward the preset pressure
    snap_time_s: float
    supply_pressure_pa: float  # the latch budget's pressure: the preset of this snap
    total_energy_j: float  # U_t of this snap
    start_m: np.ndarray  # C at the snap
    jumped: bool
    apex_z_m: float
    landing_m: np.ndarray | None  # C at the first touch-down after the flight
    rearm_time_s: float
    rest_m: np.ndarray  # C when the latch re-armed
    rest_tilt_rad: float  # tube axis from vertical at re-arm
    at_rest: bool  # re-armed at rest (False: after the dwell)

    @property
    def attitude(self) -> str:
        if self.rest_tilt_rad < UPRIGHT_TILT_RAD:
            return "upright"
        return "side" if self.rest_tilt_rad < _UPSIDE_DOWN_TILT_RAD else "upside_down"

    def summary(self) -> dict:
        return {
            "index": self.index,
            "snap_time_s": self.snap_time_s,
            "supply_pressure_pa": self.supply_pressure_pa,
            "total_energy_j": self.total_energy_j,
            "start_m": self.start_m,
            "jumped": self.jumped,
            "apex_z_m": self.apex_z_m,
            "landing_m": self.landing_m,
            "rest_m": self.rest_m,
            "rest_tilt_rad": self.rest_tilt_rad,
            "attitude": self.attitude,
            "rearm_time_s": self.rearm_time_s,
            "rearmed_at_rest": self.at_rest,
        }


@dataclasses.dataclass(frozen=True)
class HopResult:
    terrain: str
    seed: int
    pressure_pa: float
    jumps: tuple[Jump, ...]
    start_m: np.ndarray  # C before the first inflation
    end_m: np.ndarray
    end_time_s: float
    refill_time_s: float  # closed form, the line's lag from vented to p_c
    stuck_from: int | None  # first jump of the tilted run that lasts to the end, or None

    @property
    def distance_m(self) -> float:
        """Distance made good along +x (toward the goal), m."""
        return float(self.end_m[0] - self.start_m[0])

    @property
    def mean_speed_m_per_s(self) -> float:
        return self.distance_m / self.end_time_s if self.end_time_s > 0 else 0.0

    def snap_intervals_s(self) -> np.ndarray:
        return np.diff([j.snap_time_s for j in self.jumps])

    def summary(self) -> dict:
        return {
            "terrain": self.terrain,
            "seed": self.seed,
            "pressure_pa": self.pressure_pa,
            "jumps": [j.summary() for j in self.jumps],
            "time_between_snaps_s": self.snap_intervals_s(),
            "refill_time_s": self.refill_time_s,
            "shell_return_s": SHELL_RETURN_S,
            "distance_made_good_m": self.distance_m,
            "mean_speed_m_per_s": self.mean_speed_m_per_s,
            "stuck": self.stuck_from is not None,
            "stuck_from_jump": self.stuck_from,
            "stuck_tilt_rad": STUCK_TILT_RAD,
        }


def refill_time_s(pressure_pa: float, snap: SnapModel, p: JumperParams = DEFAULT_PARAMS) -> float:
    """Line lag from an empty chamber to p_c under preset p_i: -tau ln(1 - p_c/p_i) (s)."""
    return -p.pulse_time_constant_s * math.log(1.0 - snap.snap_pressure_pa / pressure_pa)


@functools.lru_cache(maxsize=16)
def _compiled(name: str, seed: int, params: JumperParams, snap: SnapModel) -> mujoco.MjModel:
    files = model_lib.assets()
    files[model_lib.ROBOT_FILE] = model_lib.robot_xml(params, snap).encode()
    return mujoco.MjModel.from_xml_string(terrain_lib.scene_xml(name, seed), files)


def terrain_model(
    name: str, seed: int = 0, params: JumperParams = DEFAULT_PARAMS, snap: SnapModel | None = None
) -> mujoco.MjModel:
    """The compiled scene of the jumper on terrain `name` (a fresh copy)."""
    terrain_lib.check_name(name)
    return _compiled(name, int(seed), params, snap or SnapModel.load()).__copy__()


def check_inputs(
    pressure_pa: float,
    jumps: int,
    terrain: str,
    seed: int,
    snap: SnapModel,
    p: JumperParams = DEFAULT_PARAMS,
) -> None:
    """InputError naming the first bad value (SI: Pa)."""
    terrain_lib.check_name(terrain)
    if isinstance(jumps, bool) or not isinstance(jumps, (int, np.integer)):
        raise validation.InputError(f"jumps must be an integer, got {jumps!r}")
    if not 1 <= jumps <= MAX_JUMPS:
        raise validation.InputError(f"jumps must be in [1, {MAX_JUMPS}], got {jumps!r}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed < 2**32:
        raise validation.InputError(f"seed must be an integer in [0, 2**32), got {seed!r}")
    low = snap.snap_pressure_pa * (1.0 + PRESSURE_MARGIN)
    validation.in_range("pressure", pressure_pa, low, p.max_pressure_pa, "Pa")


class _Robot:
    """Per-step readings of one run: robot contacts, C, tilt, frame speed."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData):
        self.model, self.data = model, data
        self.geoms = np.array([model.geom("frame_collision").id, model.geom("bar_collision").id])
        self.site = model.site("centroid").id
        self.frame = model.body("frame").id

    def in_contact(self) -> bool:
        n = self.data.ncon
        return n > 0 and bool(np.isin(self.data.contact.geom[:n], self.geoms).any())

    def centroid(self) -> np.ndarray:
        return self.data.site_xpos[self.site].copy()

    def tilt(self) -> float:
        axis_z = float(self.data.xmat[self.frame][8])
        return math.acos(max(-1.0, min(1.0, axis_z)))

    def speed(self) -> float:
        return float(np.linalg.norm(self.data.qvel[:3]))


def hop(
    pressure_pa: float = DEFAULT_PRESSURE_PA,
    jumps: int = 5,
    terrain: str = "flat",
    seed: int = 0,
    *,
    params: JumperParams = DEFAULT_PARAMS,
    snap: SnapModel | None = None,
) -> HopResult:
    """`jumps` snaps of the semi-open cycle at preset `pressure_pa` (Pa) on `terrain`."""
    snap = snap or SnapModel.load()
    check_inputs(pressure_pa, jumps, terrain, seed, snap, params)
    snap.require_matches(params)
    model = terrain_model(terrain, seed, params, snap)
    model.opt.timestep = params.timestep_s
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    latch = snap_lib.Latch(snap, params, "preset")
    snap_lib.settle(model, data, latch)
    robot = _Robot(model, data)
    start = robot.centroid()
    t_start = data.time
    records = []
    with mujoco_warnings.captured() as warnings:
        for k in range(jumps):
            records.append(_one_cycle(k, pressure_pa, model, data, latch, robot, snap))
            if warnings:
                raise validation.InputError(
                    f"the hop went unstable on {terrain!r} at "
                    f"{units.pa_to_kpa(pressure_pa):g} kPa, jump {k}: MuJoCo: {warnings[0]}"
                )
    stuck_from = None
    for j in reversed(records):
        if j.rest_tilt_rad <= STUCK_TILT_RAD:
            break
        stuck_from = j.index
    return HopResult(
        terrain=terrain,
        seed=int(seed),
        pressure_pa=float(pressure_pa),
        jumps=tuple(records),
        start_m=start,
        end_m=robot.centroid(),
        end_time_s=float(data.time - t_start),
        refill_time_s=refill_time_s(pressure_pa, snap, params),
        stuck_from=stuck_from,
    )


def _shell_return(model, data, latch, snap) -> None:
    """Hold the supply closed while the shell (the bar) returns to theta_1: SHELL_RETURN_S at
    least, and until the bar is within RETURN_TOL_RAD of theta_1 (the refill must not snap a
    half-returned shell: the spring would take U_t over a shorter stroke)."""
    chunk = snap_lib.check_steps(model)
    hinge = model.joint("bar_hinge").qposadr[0]
    t0 = float(data.time)
    for _ in range(math.ceil(_RETURN_MAX_S / (chunk * model.opt.timestep))):
        back = abs(float(data.qpos[hinge]) - snap.theta_1_rad) < RETURN_TOL_RAD
        if back and data.time - t0 >= SHELL_RETURN_S:
            return
        snap_lib.advance(model, data, latch, chunk)


def _one_cycle(k, pressure_pa, model, data, latch, robot, snap) -> Jump:
    """Refill, snap, vent, fly, land, come to rest, re-arm."""
    chunk = snap_lib.check_steps(model)
    chunk_s = chunk * model.opt.timestep
    command_time = float(data.time)
    data.ctrl[0] = pressure_pa  # the supply opens toward the preset
    for _ in range(math.ceil(_INFLATE_MAX_S / chunk_s)):
        snap_lib.advance(model, data, latch, chunk)
        if latch.snapped:
            break
    if not latch.snapped:
        raise RuntimeError(f"no snap within {_INFLATE_MAX_S} s at {pressure_pa:g} Pa")
    budget, t_snap = latch.budget, latch.snap_time_s
    data.ctrl[0] = 0.0  # the incision is open: the supply closes and the chamber vents
    start = robot.centroid()
    takeoff = landing_t = landing = None
    airborne_since = still_since = None
    apex = float(start[2])
    vented = VENTED_FRACTION * snap.snap_pressure_pa
    steps = math.ceil((_FLIGHT_MAX_S + DWELL_S + _NO_FLIGHT_S) / chunk_s)
    at_rest = False
    for _ in range(steps):
        snap_lib.advance(model, data, latch, chunk)
        t = float(data.time)
        touching = robot.in_contact()
        if takeoff is None:
            if touching:
                airborne_since = None
            elif airborne_since is None:
                airborne_since = t
            elif t - airborne_since >= _AIRBORNE_MIN_S:
                takeoff = airborne_since
        elif landing is None:
            apex = max(apex, float(robot.centroid()[2]))
            if touching:
                landing, landing_t = robot.centroid(), t
        settled_since = landing_t if landing is not None else None
        if takeoff is None and t - t_snap > _NO_FLIGHT_S:
            settled_since = t_snap + _NO_FLIGHT_S  # it did not fly: wait where it is
        if settled_since is None:
            continue
        ready = float(data.act[0]) <= vented
        if robot.speed() < REST_SPEED_M_PER_S:
            still_since = t if still_since is None else still_since
        else:
            still_since = None
        at_rest = still_since is not None and t - still_since >= REST_HOLD_S
        if ready and (at_rest or t - settled_since >= DWELL_S):
            break
    rest, tilt = robot.centroid(), robot.tilt()
    rearm = float(data.time)
    latch.reset(model, data)  # the shell turns back inward: the latch holds theta_1 again
    _shell_return(model, data, latch, snap)
    return Jump(
        index=k,
        command_time_s=command_time,
        snap_time_s=float(t_snap),
        supply_pressure_pa=float(budget.pressure_pa),
        total_energy_j=float(budget.total_energy_j),
        start_m=start,
        jumped=landing is not None and apex - float(start[2]) >= MIN_RISE_M,
        apex_z_m=apex,
        landing_m=landing,
        rearm_time_s=rearm,
        rest_m=rest,
        rest_tilt_rad=tilt,
        at_rest=at_rest,
    )
