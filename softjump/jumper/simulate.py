"""One jump in MuJoCo: settle, inflate, snap (latch release with U_t), push-off, flight, landing.

The inflation and the snap go through `softjump.jumper.snap`, the path the tasks use too.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import mujoco
import numpy as np

from softjump import mujoco_warnings, parallel, units, validation
from softjump.jumper import bottle as bottle_lib
from softjump.jumper import model as model_lib
from softjump.jumper import presnap
from softjump.jumper import snap as snap_lib
from softjump.jumper.analytic import EnergyBudget, SnapModel
from softjump.jumper.params import DEFAULT_PARAMS, JumperParams

_INFLATE_MAX_S = 0.2  # the line reaches p_c within this at any supported pressure (s)
_AIRBORNE_MIN_S = 0.003  # a contact-free interval at least this long counts as flight (s)
_REST_SPEED_M_PER_S = 0.005  # below this for _REST_HOLD_S the robot is at rest
_REST_HOLD_S = 0.05
_CANCEL_CHECK_SAMPLES = 50  # a cancelled scan's run stops within this many samples (5 ms)
_SAMPLE_S = snap_lib.CHECK_S  # resolution of contact and trajectory sampling (s)
# Restore the latched phase (settling, inflation) from the scene's shared trajectory
# (`presnap`) instead of stepping it: the same numbers. False: step it (the reference).
PRESNAP = True


@dataclasses.dataclass(frozen=True)
class JumpResult:
    """Everything one jump produced. Positions are of the tube centroid C unless named `com`."""

    energy: EnergyBudget
    time_s: np.ndarray  # from the snap
    centroid_m: np.ndarray  # (N, 3)
    in_contact: np.ndarray  # (N,) bool
    jumped: bool
    start_point_m: np.ndarray
    takeoff_time_s: float  # snap to take-off
    landing_time_s: float
    tilt_before_takeoff_rad: float  # frame axis from vertical at take-off, + leaning toward +x
    launch_angle_rad: float  # COM velocity at take-off, from the ground
    takeoff_speed_m_per_s: float
    kinetic_energy_takeoff_j: float
    apex_height_m: float  # highest C above the floor (z = 0)
    landing_point_m: np.ndarray  # C at first touch-down after the flight
    landing_range_m: float  # horizontal distance of C from start to touch-down
    rest_point_m: np.ndarray | None  # C when at rest (simulate(..., until="rest"))
    timestep_s: float

    def flight(self) -> tuple[np.ndarray, np.ndarray]:
        """(time_s, centroid_m) restricted to the flight, take-off to touch-down."""
        mask = (self.time_s >= self.takeoff_time_s) & (self.time_s <= self.landing_time_s)
        return self.time_s[mask], self.centroid_m[mask]

    def summary(self) -> dict:
        """The scalar results with SI-suffixed keys (for --json and tables)."""
        return {
            "mode": self.energy.mode,
            "pressure_pa": self.energy.pressure_pa,
            "jumped": self.jumped,
            "tilt_before_takeoff_rad": self.tilt_before_takeoff_rad,
            "snap_to_takeoff_s": self.takeoff_time_s,
            "launch_angle_rad": self.launch_angle_rad,
            "takeoff_speed_m_per_s": self.takeoff_speed_m_per_s,
            "apex_height_m": self.apex_height_m,
            "landing_range_m": self.landing_range_m,
            "landing_x_m": float(self.landing_point_m[0]),
            "landing_z_m": float(self.landing_point_m[2]),
            "energy": {
                "snap_energy_j": self.energy.snap_energy_j,
                "ejection_energy_j": self.energy.ejection_energy_j,
                "total_energy_j": self.energy.total_energy_j,
                "kinetic_energy_takeoff_j": self.kinetic_energy_takeoff_j,
            },
        }


@functools.lru_cache(maxsize=16)
def _compiled(scene_xml: str, params: JumperParams, snap: SnapModel) -> mujoco.MjModel:
    files = model_lib.assets()
    files[model_lib.ROBOT_FILE] = model_lib.robot_xml(params, snap).encode()
    model = mujoco.MjModel.from_xml_string(scene_xml, files)
    model.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_ENERGY
    return model


def scene_model(
    params: JumperParams = DEFAULT_PARAMS,
    pillar: model_lib.Pillar | None = None,
    bottle: bottle_lib.Bottle | None = None,
    snap: SnapModel | None = None,
) -> mujoco.MjModel:
    """A compiled scene: flat floor, or with a pillar, or with the bottle (a fresh copy).

    The robot is built for `snap` (latch angle, spring reference): the shipped calibration
    unless another is given.
    """
    return _compiled(_scene_xml(pillar, bottle), params, snap or SnapModel.load()).__copy__()


def _scene_xml(pillar: model_lib.Pillar | None, bottle: bottle_lib.Bottle | None) -> str:
    if pillar is not None and bottle is not None:
        raise ValueError("a scene has a pillar or a bottle, not both")
    if pillar is not None:
        return model_lib.pillar_scene_xml(pillar)
    if bottle is not None:
        return model_lib.bottle_scene_xml()
    return model_lib.scene_xml()


def simulate_jump(
    pressure_pa: float | None = None,
    *,
    mode: str = "preset",
    params: JumperParams = DEFAULT_PARAMS,
    snap: SnapModel | None = None,
    pillar: model_lib.Pillar | None = None,
    bottle: bottle_lib.Bottle | None = None,
    start_x_m: float = 0.0,
    timestep_s: float | None = None,
    until: str = "landing",
    max_time_s: float = 1.5,
    until_x_m: float | None = None,
) -> JumpResult:
    """Simulate one jump under a preset pressure (Pa) or quasi-static inflation.

    `until="x"` ends the flight at its first sample with C beyond `until_x_m` (the result's
    landing fields are then that sample's): all a search needs of a flight that passes a point.
    `until="apex"` ends it once C has fallen 2 D below its highest point, D bounding |C - COM|
    (`_centroid_com_bound_m`): the COM flies a parabola, so C never gets that high again, and
    the apex and the rise are the whole flight's.
    Raises BelowSnapPressure (an InputError) when a preset pressure is under p_c.
    """
    if until not in ("landing", "rest", "x", "apex"):
        raise ValueError(f"until must be 'landing', 'rest', 'x' or 'apex', got {until!r}")
    if (until == "x") != (until_x_m is not None):
        raise ValueError("until_x_m goes with until='x' (and only with it)")
    if timestep_s is not None:
        validation.positive("timestep_s", timestep_s, "s")
    validation.positive("max_time_s", max_time_s, "s")
    snap = snap or SnapModel.load()
    snap.require_matches(params)
    budget = snap.energy(mode, pressure_pa, params)
    model = scene_model(params, pillar, bottle, snap)
    model.opt.timestep = timestep_s or params.timestep_s
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    data.qpos[0] = start_x_m
    latch = snap_lib.Latch(snap, params, mode)
    pre = None
    if PRESNAP and presnap.usable(model):
        key = (_scene_xml(pillar, bottle), params, snap, model.opt.timestep, float(start_x_m))
        pre = presnap.shared(key, model, start_x_m, snap, params)
        latch.reset(model, data)  # the model's latched spring; the state comes from `pre`
        pre.restore(model, data, 0)
        mujoco.mj_forward(model, data)
    else:
        snap_lib.settle(model, data, latch)
    dt = model.opt.timestep
    chunk = snap_lib.check_steps(model)

    frame_id = model.body("frame").id
    site_id = model.site("centroid").id
    start = data.site_xpos[site_id].copy()
    if mode == "quasi_static":  # the syringe reaches p_c with the robot at rest
        data.ctrl[0] = data.act[0] = snap.snap_pressure_pa
    else:  # the pulse system's line fills toward the preset pressure
        data.ctrl[0] = budget.pressure_pa
    latch.fire_if_ready(model, data)
    checks = math.ceil(_INFLATE_MAX_S / (chunk * dt))
    found = None
    if pre is not None and not latch.snapped:
        threshold = snap.snap_pressure_pa * (1.0 - snap_lib.SNAP_RTOL)  # as fire_if_ready's
        found = pre.snap_check(float(data.ctrl[0]), threshold, checks)
    if found is not None:  # the state at the snap check, with this line's activation
        command = float(data.ctrl[0])
        pre.restore(model, data, found[0])
        data.ctrl[0], data.act[0] = command, found[1]
        latch.fire_if_ready(model, data)
    for _ in range(checks):
        if latch.snapped:
            break
        snap_lib.advance(model, data, latch, chunk)  # snaps, if at all, at the chunk's end
    if not latch.snapped:
        raise RuntimeError(f"no snap within {_INFLATE_MAX_S} s at {budget.pressure_pa:g} Pa")
    budget = latch.budget
    t0 = data.time

    times, points, contacts = [], [], []
    takeoff_index = landing_index = airborne_since = None
    rest_point = None
    still_since = None
    # Counted in steps, not data.time: MuJoCo resets an unstable simulation to time 0. Its
    # warnings are captured, so instability ends in one error (no print, no MUJOCO_LOG.TXT).
    fall_m = 2.0 * _centroid_com_bound_m(model) if until == "apex" else math.inf
    top_m = -math.inf
    aligned = False  # snapped, and data.time on a check: `advance` is then one mj_step call
    airborne_state = None  # (qpos, qvel) at airborne_since, the take-off candidate
    with mujoco_warnings.captured() as warnings:
        for _ in range(math.ceil(max_time_s / (chunk * dt))):
            if aligned:
                mujoco.mj_step(model, data, chunk)
            else:
                snap_lib.advance(model, data, latch, chunk)
                aligned = latch.snapped and round(data.time / dt) % chunk == 0
            if warnings:  # MuJoCo warns on any bad qpos / qvel / qacc (and resets the state)
                raise validation.InputError(
                    f"the jump's simulation went unstable at "
                    f"{units.pa_to_kpa(budget.pressure_pa):g} kPa (U_t {budget.total_energy_j:.4g} "
                    f"J from the {snap.source!r} shell calibration, timestep {dt:g} s): "
                    f"MuJoCo: {warnings[0]}"
                )
            if len(times) % _CANCEL_CHECK_SAMPLES == 0:
                parallel.check_cancelled()  # a scan past its answer stops this run here
            times.append(data.time - t0)
            points.append(data.site_xpos[site_id].copy())
            contacts.append(data.ncon > 0)
            i = len(times) - 1
            if takeoff_index is None:
                # The first contact-free run of at least _AIRBORNE_MIN_S is the flight.
                if contacts[-1]:
                    airborne_since = None
                elif airborne_since is None:
                    airborne_since = i
                    airborne_state = (data.qpos.copy(), data.qvel.copy())
                elif times[-1] - times[airborne_since] >= _AIRBORNE_MIN_S:
                    takeoff_index = airborne_since
            elif landing_index is None and contacts[-1]:
                landing_index = i
                if until != "rest":
                    break
            elif until == "x" and landing_index is None and points[-1][0] > until_x_m:
                landing_index = i
                break
            elif until == "apex" and landing_index is None:
                top_m = max(top_m, points[-1][2])
                if points[-1][2] < top_m - fall_m:
                    landing_index = i
                    break
            if landing_index is not None and until == "rest":
                speed = float(np.linalg.norm(data.qvel[:3]))
                if speed < _REST_SPEED_M_PER_S:
                    still_since = data.time if still_since is None else still_since
                    if data.time - still_since >= _REST_HOLD_S:
                        rest_point = points[-1]
                        break
                else:
                    still_since = None
            if takeoff_index is None and data.time - t0 > 0.2:
                break  # no flight within 0.2 s of the snap: it did not jump

    time = np.array(times)
    centroid = np.array(points)
    jumped = takeoff_index is not None and landing_index is not None
    if takeoff_index is None:
        takeoff_index = landing_index = len(times) - 1
        airborne_state = (data.qpos.copy(), data.qvel.copy())  # the last sample's state
    elif landing_index is None:
        landing_index = len(times) - 1
    v, kinetic_j, tilt_rad = _takeoff_state(model, frame_id, *airborne_state)
    flight = centroid[takeoff_index : landing_index + 1]
    return JumpResult(
        energy=budget,
        time_s=time,
        centroid_m=centroid,
        in_contact=np.array(contacts),
        jumped=jumped,
        start_point_m=start,
        takeoff_time_s=float(time[takeoff_index]),
        landing_time_s=float(time[landing_index]),
        tilt_before_takeoff_rad=tilt_rad,
        launch_angle_rad=float(math.atan2(v[2], v[0])),
        takeoff_speed_m_per_s=float(np.linalg.norm(v)),
        kinetic_energy_takeoff_j=kinetic_j,
        apex_height_m=float(flight[:, 2].max()),
        landing_point_m=centroid[landing_index],
        landing_range_m=float(centroid[landing_index, 0] - start[0]),
        rest_point_m=rest_point,
        timestep_s=dt,
    )


def _centroid_com_bound_m(model: mujoco.MjModel) -> float:
    """A bound on |C - COM| in any pose: C's distance from the frame's COM, plus each hinged
    child's mass share times its COM's farthest reach from the frame's COM (hinge anchor
    distance + COM-to-anchor distance). inf for any other tree (no early stop then)."""
    frame = model.site_bodyid[model.site("centroid").id]
    bodies = [b for b in range(1, model.nbody) if model.body_rootid[b] == frame]
    total = float(sum(model.body_mass[b] for b in bodies))
    bound = float(
        np.linalg.norm(model.site_pos[model.site("centroid").id] - model.body_ipos[frame])
    )
    for b in bodies:
        if b == frame:
            continue
        joints = [j for j in range(model.njnt) if model.jnt_bodyid[j] == b]
        if model.body_parentid[b] != frame or len(joints) != 1:
            return math.inf
        if model.jnt_type[joints[0]] != mujoco.mjtJoint.mjJNT_HINGE:
            return math.inf
        anchor = np.zeros(3)
        mujoco.mju_rotVecQuat(anchor, model.jnt_pos[joints[0]], model.body_quat[b])
        anchor += model.body_pos[b]
        reach = np.linalg.norm(anchor - model.body_ipos[frame])
        reach += np.linalg.norm(model.body_ipos[b] - model.jnt_pos[joints[0]])
        bound += float(model.body_mass[b]) / total * float(reach)
    return bound


def _takeoff_state(
    model: mujoco.MjModel, frame_id: int, qpos: np.ndarray, qvel: np.ndarray
) -> tuple[np.ndarray, float, float]:
    """COM velocity (m/s), kinetic energy (J) and tilt (rad) of a recorded state."""
    data = mujoco.MjData(model)
    data.qpos[:], data.qvel[:] = qpos, qvel
    mujoco.mj_forward(model, data)
    mujoco.mj_subtreeVel(model, data)
    mujoco.mj_energyVel(model, data)
    axis = data.xmat[frame_id].reshape(3, 3)[:, 2]
    tilt = math.atan2(axis[0], axis[2])
    return data.subtree_linvel[frame_id].copy(), float(data.energy[1]), tilt
