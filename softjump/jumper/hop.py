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
- shell return: at re-arm the latch equality holds the bar and its target moves linearly to
  theta_1 over `SHELL_RETURN_S`; the supply stays closed until then and until the bar is back
  (the seed: "promptly");
- refill: from vented to p_c along the line's lag, t = -tau ln(1 - p_c / p_i) (closed form,
  6.1 ms at 40 kPa), not an assumption beyond the line's tau.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable

import mujoco
import numpy as np

from softjump import mjcf, mujoco_warnings, units, validation
from softjump.jumper import hop_result
from softjump.jumper import model as model_lib
from softjump.jumper import snap as snap_lib
from softjump.jumper import terrain as terrain_lib
from softjump.jumper.analytic import SnapModel
from softjump.jumper.hop_result import HopResult, Jump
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
MIN_RISE_M = 0.005  # ASSUMPTION: a snap is a jump if C also rises this far above its start (m)
_AIRBORNE_MIN_S = 0.003  # no robot contact for this long counts as flight (simulate.py's value)
_NO_FLIGHT_S = 0.2  # no flight within this of the snap: the snap did not lift the robot (s)
_FLIGHT_MAX_S = 2.0  # a flight longer than this is not a hop (s)
_INFLATE_MAX_S = 0.2  # the line reaches p_c within this at any supported pressure (s)
# A flight's chunks step MuJoCo directly (snapped: what `snap.advance` does, one call); False
# sends them through `snap.advance` (the reference, the same steps bit for bit).
FAST_FLIGHT = True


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
        self.geoms = (model.geom("frame_collision").id, model.geom("bar_collision").id)
        self.site = model.site("centroid").id
        self.frame = model.body("frame").id

    def in_contact(self) -> bool:
        n = self.data.ncon  # np.isin's answer, on a list: a few contacts cost less than numpy's
        if n == 0:
            return False
        geoms = self.data.contact.geom[:n].ravel().tolist()
        return self.geoms[0] in geoms or self.geoms[1] in geoms

    def centroid(self) -> np.ndarray:
        return self.data.site_xpos[self.site].copy()

    def tilt(self) -> float:
        axis_z = float(self.data.xmat[self.frame][8])
        return math.acos(max(-1.0, min(1.0, axis_z)))

    def speed(self) -> float:
        v = self.data.qvel[:3]  # np.linalg.norm's sqrt(v . v), without its wrapper
        return math.sqrt(float(v.dot(v)))


class Cycle:
    """The semi-open cycle as a state machine over 0.1 ms chunks: fill -> fly -> return -> fill.

    `step(preset_pa, nstep)` advances `nstep` physics steps (whole chunks of `snap.check_steps`)
    under the supply preset `preset_pa` (Pa; read when a fill starts, so a task's action sets the
    next jump's preset). `hop` and the dm_control hop tasks both step through it.
    """

    def __init__(self, model, data, latch: snap_lib.Latch, snap: SnapModel):
        self.model, self.data, self.latch, self.snap = model, data, latch, snap
        self.robot = _Robot(model, data)
        self.chunk = snap_lib.check_steps(model)
        self.hinge = model.joint("bar_hinge").qposadr[0]
        # The latch equality's target: theta_1 as the MJCF writes it (4 digits, model.py); the
        # return ramps it from the bar's rest angle, so a fresh cycle restores it.
        self.latch_eq = model.equality("latch").id
        self.theta_1_mjcf = mjcf.significant(snap.theta_1_rad)
        model.eq_data[self.latch_eq][0] = self.theta_1_mjcf
        self._theta_rest = self.theta_1_mjcf
        self.jumps: list[Jump] = []
        self.phase = "fill"
        self.preset_pa = 0.0
        self._phase_start = float(data.time)
        self._fill_start = float(data.time)
        self._flight: dict = {}

    def step(self, preset_pa: float, nstep: int) -> None:
        done, chunk, model, data = 0, self.chunk, self.model, self.data
        while done < nstep:
            n = min(chunk, nstep - done)
            if FAST_FLIGHT and self.phase == "fly":  # snapped: advance's one mj_step(m, d, n)
                mujoco.mj_step(model, data, n)
                self._fly()
            else:
                self._chunk(preset_pa, n)
            done += n

    def fly(self, limit_s: float, warnings: list) -> None:
        """Whole chunks while the robot flies and lands, up to data.time `limit_s` or a MuJoCo
        warning: `step(preset, chunk)` per chunk, as `hop` loops it, in one call."""
        model, data, chunk = self.model, self.data, self.chunk
        while self.phase == "fly" and data.time < limit_s and not warnings:
            mujoco.mj_step(model, data, chunk)  # snapped: snap.advance's one call
            self._fly()

    def _chunk(self, preset_pa: float, n: int) -> None:
        data, model = self.data, self.model
        if self.phase == "fill":
            data.ctrl[0] = self.preset_pa = preset_pa  # the supply opens toward the preset
            snap_lib.advance(model, data, self.latch, n)
            if self.latch.snapped:
                data.ctrl[0] = 0.0  # the incision is open: the supply closes, the chamber vents
                self.phase = "fly"
                start = self.robot.centroid()
                self._flight = {
                    "start": start,
                    "apex": float(start[2]),
                    "takeoff": None,
                    "landing": None,
                    "landing_t": None,
                    "airborne": None,
                    "still": None,
                }
            return
        snap_lib.advance(model, data, self.latch, n)
        if self.phase == "fly":
            self._fly()
        else:  # "return": the latch's target ramps the bar back to theta_1 over SHELL_RETURN_S
            frac = min(1.0, (data.time - self._phase_start) / SHELL_RETURN_S)
            target = self._theta_rest + frac * (self.theta_1_mjcf - self._theta_rest)
            model.eq_data[self.latch_eq][0] = target
            back = abs(float(data.qpos[self.hinge]) - self.snap.theta_1_rad) < RETURN_TOL_RAD
            if back and frac >= 1.0:
                model.eq_data[self.latch_eq][0] = self.theta_1_mjcf
                self.phase, self._fill_start = "fill", float(data.time)

    def _fly(self) -> None:
        f, robot, t = self._flight, self.robot, float(self.data.time)
        t_snap = self.latch.snap_time_s
        touching = robot.in_contact()
        if f["takeoff"] is None:
            if touching:
                f["airborne"] = None
            elif f["airborne"] is None:
                f["airborne"] = t
            elif t - f["airborne"] >= _AIRBORNE_MIN_S:
                f["takeoff"] = f["airborne"]
        elif f["landing"] is None:
            f["apex"] = max(f["apex"], float(robot.centroid()[2]))
            if touching:
                f["landing"], f["landing_t"] = robot.centroid(), t
        settled_since = f["landing_t"]
        if f["takeoff"] is None and t - t_snap > _NO_FLIGHT_S:
            settled_since = t_snap + _NO_FLIGHT_S  # it did not fly: wait where it is
        if f["takeoff"] is not None and f["landing"] is None and t - t_snap > _FLIGHT_MAX_S:
            settled_since = t_snap + _FLIGHT_MAX_S
        if settled_since is None:
            return
        if robot.speed() < REST_SPEED_M_PER_S:
            f["still"] = t if f["still"] is None else f["still"]
        else:
            f["still"] = None
        at_rest = f["still"] is not None and t - f["still"] >= REST_HOLD_S
        vented = float(self.data.act[0]) <= VENTED_FRACTION * self.snap.snap_pressure_pa
        if vented and (at_rest or t - settled_since >= DWELL_S):
            self._rearm(at_rest)

    def _rearm(self, at_rest: bool) -> None:
        f, budget = self._flight, self.latch.budget
        self.jumps.append(
            Jump(
                index=len(self.jumps),
                command_time_s=self._fill_start,
                snap_time_s=float(self.latch.snap_time_s),
                supply_pressure_pa=float(budget.pressure_pa),
                snap_chamber_pa=float(self.latch.snap_chamber_pa),
                snap_bar_angle_rad=float(self.latch.snap_bar_angle_rad),
                total_energy_j=float(budget.total_energy_j),
                start_m=f["start"],
                jumped=f["landing"] is not None and f["apex"] - f["start"][2] >= MIN_RISE_M,
                apex_z_m=f["apex"],
                landing_m=f["landing"],
                rearm_time_s=float(self.data.time),
                rest_m=self.robot.centroid(),
                rest_tilt_rad=self.robot.tilt(),
                at_rest=at_rest,
            )
        )
        # The shell turns back inward: the latch holds the bar where it rests, and its target
        # moves to theta_1 over SHELL_RETURN_S (a step to theta_1 would swing the bar back in
        # ~1 ms through the 0.2 ms latch constraint and kick the robot off sand).
        self._theta_rest = float(self.data.qpos[self.hinge])
        self.model.eq_data[self.latch_eq][0] = self._theta_rest
        self.latch.reset(self.model, self.data)
        self.phase, self._phase_start = "return", float(self.data.time)


def start(model, data, snap: SnapModel, params: JumperParams = DEFAULT_PARAMS) -> Cycle:
    """Home pose, settled latched and unpressurised on the ground: a fresh cycle."""
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    latch = snap_lib.Latch(snap, params, "preset")
    snap_lib.settle(model, data, latch)
    return Cycle(model, data, latch, snap)


def hop(
    pressure_pa: float = DEFAULT_PRESSURE_PA,
    jumps: int = 5,
    terrain: str = "flat",
    seed: int = 0,
    *,
    params: JumperParams = DEFAULT_PARAMS,
    snap: SnapModel | None = None,
    on_step: Callable[[mujoco.MjModel, mujoco.MjData], None] | None = None,
) -> HopResult:
    """`jumps` snaps of the semi-open cycle at preset `pressure_pa` (Pa) on `terrain`.

    `on_step(model, data)`, if given, is called after every 0.1 ms chunk (a video's frames).
    """
    snap = snap or SnapModel.load()
    check_inputs(pressure_pa, jumps, terrain, seed, snap, params)
    snap.require_matches(params)
    model = terrain_model(terrain, seed, params, snap)
    model.opt.timestep = params.timestep_s
    data = mujoco.MjData(model)
    cycle = start(model, data, snap, params)
    begin, t_start = cycle.robot.centroid(), float(data.time)
    per_jump = _INFLATE_MAX_S + _FLIGHT_MAX_S + DWELL_S + _RETURN_MAX_S
    limit = t_start + jumps * per_jump
    with mujoco_warnings.captured() as warnings:
        while len(cycle.jumps) < jumps and data.time < limit:
            if FAST_FLIGHT and on_step is None and cycle.phase == "fly":
                cycle.fly(limit, warnings)  # the same chunks, the loop's checks in one call
            else:
                cycle.step(pressure_pa, cycle.chunk)
            if on_step is not None:
                on_step(model, data)
            if warnings:
                raise validation.InputError(
                    f"the hop went unstable on {terrain!r} at "
                    f"{units.pa_to_kpa(pressure_pa):g} kPa, jump {len(cycle.jumps)}: MuJoCo: "
                    f"{warnings[0]}"
                )
    if len(cycle.jumps) < jumps:
        raise RuntimeError(f"{len(cycle.jumps)} of {jumps} cycles within {limit - t_start:g} s")
    return HopResult(
        terrain=terrain,
        seed=int(seed),
        pressure_pa=float(pressure_pa),
        jumps=tuple(cycle.jumps),
        start_m=begin,
        end_m=cycle.robot.centroid(),
        end_time_s=float(data.time - t_start),
        refill_time_s=refill_time_s(pressure_pa, snap, params),
        shell_return_s=SHELL_RETURN_S,
        stuck_from=hop_result.stuck_from(cycle.jumps),
    )
