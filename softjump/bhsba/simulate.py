"""Simulate the BH-SBA rigs: the seed's swing (Movie S2), blocking force (Fig. S6), crawler,
swimmer and gripper payload, each driven by `softjump.bhsba.driver.SpineDriver`.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from softjump import validation
from softjump.bhsba import analytic, model
from softjump.bhsba.driver import SpineDriver
from softjump.bhsba.params import (
    GRIPPER_PRETENSION_M,
    SEED_FREQUENCY_HZ,
    SEED_PRESSURE_PA,
    SEED_PRETENSION_M,
    SWIM_FREQUENCY_HZ,
    BhsbaParams,
    gripper_params,
)
from softjump.constants import GRAVITY_M_PER_S2

SWING_TARGET_RAD = math.radians(60.0)  # seed 002 Movie S2: every variant swings -60 -> 60 deg
_HOLD_S = 0.4  # s: settle under the first face's pressure before the switch
_SWING_WINDOW_S = 0.8  # s: longest swing recorded after the switch
_REACHED_TOL_RAD = math.radians(0.5)  # within 0.5 deg of the target counts as arrived


@dataclasses.dataclass(frozen=True)
class SwingResult:
    """One swing: switch the pressure from the negative face to the positive one at t = 0."""

    variant: str
    pretension_m: float
    pressure_pa: float
    start_angle_rad: float
    end_angle_rad: float
    peak_angle_rad: float
    reached_target: bool
    snapped: bool  # crossed the planar state theta = 0
    time_before_snap_s: float | None  # switch -> theta crosses 0 (state I)
    time_after_snap_s: float | None  # crossing -> arrival at the target (or the peak angle)
    swing_time_s: float | None
    peak_angular_speed_rad_per_s: float
    energy_input_j: float  # mechanical work of the pressure torque over the swing
    time_s: np.ndarray
    angle_rad: np.ndarray

    def summary(self) -> dict:
        return {
            k: v for k, v in dataclasses.asdict(self).items() if k not in ("time_s", "angle_rad")
        }


def check_pressure(pressure_pa: float, p: BhsbaParams) -> float:
    """A supply pressure within the actuator calibration's range (InputError otherwise)."""
    return validation.pressure_pa(pressure_pa, p.actuator.max_pressure_pa)


def swing(
    variant: str = "bh-sba",
    pretension_m: float = SEED_PRETENSION_M,
    pressure_pa: float = SEED_PRESSURE_PA,
    params: BhsbaParams | None = None,
    target_rad: float = SWING_TARGET_RAD,
    start: str | None = None,
    instantaneous: bool = False,
) -> SwingResult:
    """The seed's swing (Movie S2): held at -theta by one face at `pressure_pa`, then switched.

    Start states (Table S2's timing is lost; ASSUMPTION read from Fig. S2's caption "at all
    other times, channels are not actuated"): `start="rest"` (BH-SBA default) vents the negative
    face for _HOLD_S before the switch, so the bistable spine sits at its own rest state
    -theta_rest; `start="held"` (SBA and H-SBA, which hold no angle without pressure) keeps the
    negative face at the pressure until the switch. At t = 0 the positive face's command rises
    to the pressure. For the spine variants the target is the stop theta_s. `instantaneous`
    replaces the flow-limited supply by a pressure step (the seed's FEM, Fig. S7 / Table S4).
    """
    p = params or BhsbaParams(variant=variant, pretension_m=pretension_m)
    if instantaneous:
        p = dataclasses.replace(p, supply_time_constant_s=0.0, supply_flow_m3_per_s=math.inf)
    target = min(target_rad, p.stop_angle_rad) if p.has_spine else target_rad
    m, d, driver = _rig_at_start(p, pressure_pa, start)
    dt = m.opt.timestep
    start_angle = float(d.qpos[0])
    n = round(_SWING_WINDOW_S / dt)
    time_s = np.empty(n)
    angle = np.empty(n)
    speed = np.empty(n)
    work = 0.0
    command = np.array([pressure_pa, 0.0])
    t_cross = t_end = None
    last = n
    for k in range(n):
        omega0 = float(d.qvel[0])
        driver.step(m, d, command)
        torque = float(d.ctrl[0])
        work += torque * 0.5 * (omega0 + float(d.qvel[0])) * dt
        time_s[k] = (k + 1) * dt
        angle[k] = d.qpos[0]
        speed[k] = d.qvel[0]
        if t_cross is None and angle[k] >= 0.0:
            t_cross = time_s[k]
        if t_cross is not None and angle[k] >= target - _REACHED_TOL_RAD:
            t_end = time_s[k]
            last = k + 1
            break
    time_s, angle, speed = time_s[:last], angle[:last], speed[:last]
    end = float(angle[-1])
    reached = end >= target - _REACHED_TOL_RAD
    if t_cross is not None and t_end is None:
        # Snapped but never arrived within the window: "after the snap" runs to the peak angle.
        t_end = float(time_s[int(np.argmax(angle))])
    return SwingResult(
        variant=p.variant,
        pretension_m=p.pretension_m if p.has_spring else 0.0,
        pressure_pa=pressure_pa,
        start_angle_rad=start_angle,
        end_angle_rad=end,
        peak_angle_rad=float(angle.max()),
        reached_target=bool(reached),
        snapped=t_cross is not None,
        time_before_snap_s=None if t_cross is None else float(t_cross),
        time_after_snap_s=None if (t_cross is None or t_end is None) else float(t_end - t_cross),
        swing_time_s=float(t_end) if (reached and t_end is not None) else None,
        peak_angular_speed_rad_per_s=float(np.abs(speed).max()),
        energy_input_j=work,
        time_s=time_s,
        angle_rad=angle,
    )


def _rig_at_start(
    p: BhsbaParams, pressure_pa: float, start: str | None, **design
) -> tuple[mujoco.MjModel, mujoco.MjData, SpineDriver]:
    """The swing rig (with `design` options) settled in its start state (`swing`'s `start`)."""
    check_pressure(pressure_pa, p)
    if p.has_spring:
        analytic.require_bistable(p)
    m = model.compile_model("swing", p, **design)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    driver = SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    start = start or ("rest" if p.has_spring else "held")
    if start not in ("rest", "held"):
        raise validation.InputError(f"start must be 'rest' or 'held', got {start!r}")
    if start == "rest" and not p.has_spring:
        raise validation.InputError(f"variant {p.variant!r} has no rest state off zero to start at")
    hold = np.array([0.0, pressure_pa if start == "held" else 0.0])
    driver.reset(hold)
    driver.step(m, d, hold, round(_HOLD_S / m.opt.timestep))
    return m, d, driver


BLOCK_ANGLE_RAD = math.radians(28.0)  # seed 002 Fig. S6: "at the bending angle of ~28 deg"
_BLOCK_WINDOW_S = 0.8  # s: switch -> end of the record
_BLOCK_SETTLE_S = 0.05  # s: the settled force is the mean over the record's last 50 ms
_BLOCK_SETTLED_SPREAD = 0.02  # settled only if the force varies < 2 % over that window
_BLOCK_STOPPED = 0.01  # the impact ends when the joint speed falls below 1 % of its value


@dataclasses.dataclass(frozen=True)
class BlockResult:
    """Fig. S6's dynamic blocking force: the swing stopped by a force plate at one angle.

    Forces are the plate's normal force on the tip probe (N). None where the swing never
    reaches the plate, or the face cannot hold the tip on it (static force <= 0), or the force
    has not settled by the end of the record.
    """

    variant: str
    pretension_m: float
    pressure_pa: float
    block_angle_rad: float
    plate_timeconst_s: float  # the plate's assumed contact time constant (MuJoCo solref)
    reached_plate: bool
    static_force_n: float | None  # (T_p(p, theta_b) - dU/dtheta) / ((L/2) cos theta_b)
    settled_force_n: float | None  # simulated, pressed on the plate (mean, last 50 ms)
    time_to_contact_s: float | None  # switch -> first touch
    impact_speed_rad_per_s: float | None  # joint speed at the first touch
    impact_momentum_n_s: float | None  # closed form I_hinge omega / ((L/2) cos theta_b)
    impact_impulse_n_s: float | None  # simulated: plate impulse beyond the other torques' share
    # while the link stops (the integral of F - tau_other / arm)
    peak_force_n: float | None  # simulated largest force: ~ 1 / plate_timeconst_s (not physics)


def max_block_angle_rad(p: BhsbaParams) -> float:
    """Largest plate angle: just short of the stop (the spine variants have one)."""
    return p.stop_angle_rad - 1e-3


def static_blocking_force_n(p: BhsbaParams, pressure_pa: float, theta_rad: float) -> float:
    """Force on a plate across the clamped link's normal at the tip, one face at `pressure_pa`
    (S-9/S-10 with the face's torque: (T_p(p, theta) - dU_total/dtheta) / ((L/2) cos theta))."""
    pressure_part = float(p.face_torque_nm(pressure_pa, theta_rad)) / _tip_lever_m(p, theta_rad)
    return float(analytic.blocking_force_n(p, theta_rad)) + pressure_part


def _tip_lever_m(p: BhsbaParams, theta_rad: float) -> float:
    """S-10's lever arm of a force across the clamped link at the tip, (L/2) cos(theta)."""
    return 0.5 * p.length_m * math.cos(theta_rad)


def _hinge_inertia_kg_m2(m: mujoco.MjModel, body: str) -> float:
    """The swinging body's moment of inertia about its hinge (z) axis (parallel axis)."""
    b = m.body(body)
    inertia = np.asarray(m.body_inertia[b.id])
    quat = np.asarray(m.body_iquat[b.id])
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, quat)
    axis_in_inertia_frame = rot.reshape(3, 3).T @ np.array([0.0, 0.0, 1.0])
    offset = np.asarray(m.body_ipos[b.id])[:2]
    return float(inertia @ axis_in_inertia_frame**2 + m.body_mass[b.id] * offset @ offset)


def blocking_force(
    variant: str = "bh-sba",
    pretension_m: float = SEED_PRETENSION_M,
    pressure_pa: float = SEED_PRESSURE_PA,
    block_angle_rad: float = BLOCK_ANGLE_RAD,
    params: BhsbaParams | None = None,
    plate_timeconst_s: float = model.BLOCK_PLATE_TIMECONST_S,
) -> BlockResult:
    """Seed 002 Fig. S6 (BH-SBA; H-SBA too): swing as in `swing` (from the rest state, or held
    by the other face) into a force plate the tip meets at `block_angle_rad`.

    What does not depend on the plate's assumed stiffness: the settled force (the static one),
    the impact speed, and the impulse that stops the link (its momentum at the lever arm).
    The peak force does (~ 1 / plate_timeconst_s).
    """
    p = params or BhsbaParams(variant=variant, pretension_m=pretension_m)
    if not p.has_spine:
        raise validation.InputError(
            "the blocking-force rig needs a spine (h-sba, bh-sba): the free SBA has no hinge "
            f"for the plate's lever arm, got variant {p.variant!r}"
        )
    validation.in_range("block angle", block_angle_rad, 0.0, max_block_angle_rad(p), "rad")
    validation.in_range("plate time constant", plate_timeconst_s, 1e-4, 0.1, "s")
    m, d, driver = _rig_at_start(
        p, pressure_pa, None, block_angle_rad=block_angle_rad, plate_timeconst_s=plate_timeconst_s
    )
    probe, plate = m.geom("swing_probe").id, m.geom("force_plate").id
    dt = m.opt.timestep
    n = round(_BLOCK_WINDOW_S / dt)
    force, speed, other = np.zeros(n), np.zeros(n), np.zeros(n)
    wrench = np.zeros(6)
    command = np.array([pressure_pa, 0.0])
    k_contact = None
    for k in range(n):
        omega = float(d.qvel[0])
        driver.step(m, d, command)
        speed[k] = float(d.qvel[0])
        # Every joint torque but the plate's in that step: pressure, elasticity and damping, spring.
        other[k] = float(d.qfrc_actuator[0] + d.qfrc_applied[0] + d.qfrc_passive[0])
        for i in range(d.ncon):
            c = d.contact[i]
            if {int(c.geom1), int(c.geom2)} == {probe, plate}:
                mujoco.mj_contactForce(m, d, i, wrench)
                force[k] += wrench[0]
        if k_contact is None and force[k] > 0.0:
            k_contact, impact = k, omega
    static = static_blocking_force_n(p, pressure_pa, block_angle_rad)
    none = dict.fromkeys(
        (
            "time_to_contact_s",
            "impact_speed_rad_per_s",
            "impact_momentum_n_s",
            "impact_impulse_n_s",
            "peak_force_n",
            "settled_force_n",
        ),
    )
    out = {}
    if k_contact is not None:
        arm = _tip_lever_m(p, block_angle_rad)
        after = speed[k_contact:]
        stopped = np.flatnonzero(np.abs(after) <= _BLOCK_STOPPED * abs(impact))
        end = k_contact + (int(stopped[0]) + 1 if stopped.size else after.size)
        tail = force[-round(_BLOCK_SETTLE_S / dt) :]
        settled = static > 0.0 and float(tail.std()) <= _BLOCK_SETTLED_SPREAD * float(tail.mean())
        out = {
            "time_to_contact_s": (k_contact + 1) * dt,
            "impact_speed_rad_per_s": impact,
            "impact_momentum_n_s": _hinge_inertia_kg_m2(m, "swing_link") * impact / arm,
            "impact_impulse_n_s": float(
                np.sum(force[k_contact:end] - other[k_contact:end] / arm) * dt
            ),
            "peak_force_n": float(force.max()),
            "settled_force_n": float(tail.mean()) if settled else None,
        }
    return BlockResult(
        variant=p.variant,
        pretension_m=p.pretension_m if p.has_spring else 0.0,
        pressure_pa=pressure_pa,
        block_angle_rad=block_angle_rad,
        plate_timeconst_s=plate_timeconst_s,
        reached_plate=k_contact is not None,
        static_force_n=static if static > 0.0 else None,
        **{**none, **out},
    )


def settle(p: BhsbaParams, start_rad: float, duration_s: float = 1.5) -> float:
    """Release the unpressurised swing rig at `start_rad`; the angle it comes to rest at."""
    m = model.compile_model("swing", p)
    d = mujoco.MjData(m)
    d.qpos[0] = start_rad
    driver = SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    driver.step(m, d, np.zeros(2), round(duration_s / m.opt.timestep))
    return float(d.qpos[0])


def alternating_command(
    time_s: float, pressure_pa: float, frequency_hz: float, duty: float = 1.0
) -> np.ndarray:
    """(pos, neg) face commands of the gait: each face on for `duty` of its half period.

    ASSUMPTION standing in for Table S2 (lost in the extraction): a square-wave alternation at
    the average frequency, positive face first; duty 1 (default) is the 50 % wave, duty < 1
    vents both faces for the rest of each half period (Fig. S2: "at all other times, channels
    are not actuated").
    """
    phase = (time_s * frequency_hz) % 1.0
    on = pressure_pa if (phase % 0.5) < 0.5 * duty else 0.0
    return np.array([on, 0.0]) if phase < 0.5 else np.array([0.0, on])


class DirectionalFeet:
    """Direction-dependent Coulomb friction of the crawler's feet (ASSUMPTION, README "Crawler").

    Each leg tip is a pad that grips when loaded backward and slides when dragged forward, the
    ratchet that raked legs or scaled pads make. Before every physics step the pad's friction
    coefficient is set from the direction of its tangential contact force of the step before:
    `grip` while the floor pushes the pad forward (along +`along`, the crawl direction), `slide`
    otherwise. MuJoCo takes the larger coefficient of a pair, so the floor carries `slide`.
    """

    UPDATE_INTERVAL_S = 1.0e-4  # s: every physics step (a 1 ms lag slows the gait ~10 %)

    def __init__(
        self,
        m: mujoco.MjModel,
        legs: tuple[str, ...] = model.CRAWLER_LEGS,
        along: np.ndarray | None = None,
        grip: float | None = None,
        slide: float | None = None,
    ):
        self.ids = np.array([m.geom(name).id for name in legs])
        self.pad_ids = [int(g) for g in self.ids]
        self.floor = int(m.geom("floor").id)
        self.along = np.array([1.0, 0.0, 0.0]) if along is None else np.asarray(along, float)
        self.grip = model.FOOT_GRIP_FRICTION if grip is None else grip
        self.slide = model.FOOT_SLIDE_FRICTION if slide is None else slide
        self._force = np.zeros(6)
        self._every = max(round(self.UPDATE_INTERVAL_S / m.opt.timestep), 1)
        self._calls = 0
        self._pad_index = [-1] * m.ngeom
        for i, g in enumerate(self.pad_ids):
            self._pad_index[g] = i
        self._along = [float(x) for x in self.along]
        m.geom_friction[self.ids, 0] = self.slide
        # MuJoCo takes the larger coefficient of a pair: a floor above `slide` would hide it.
        if m.geom_friction[self.floor, 0] > self.slide:
            raise validation.InputError(
                f"floor friction {m.geom_friction[self.floor, 0]!r} exceeds the pads' sliding "
                f"friction {self.slide!r}: the pads could not slide"
            )

    def forward_loads_n(self, m: mujoco.MjModel, d: mujoco.MjData) -> np.ndarray:
        """Tangential contact force on each pad along the crawl direction (N, + forward).

        Runs before every physics step, so it stays in plain Python over the few contacts
        (numpy's per-call overhead on 4-element arrays costs more than the arithmetic).
        """
        out = [0.0] * len(self.pad_ids)
        if d.ncon == 0:
            return np.array(out)
        contact, force = d.contact, self._force
        floor, index = self.floor, self._pad_index
        ax, ay, az = self._along
        frames = None
        for j, (g1, g2) in enumerate(contact.geom.tolist()):
            if g1 == floor and index[g2] >= 0:
                pad, sign = index[g2], 1.0  # the force is geom1's on geom2
            elif g2 == floor and index[g1] >= 0:
                pad, sign = index[g1], -1.0
            else:
                continue
            mujoco.mj_contactForce(m, d, j, force)  # contact frame: normal, tangent 1, 2
            if frames is None:
                frames = contact.frame.tolist()  # rows of each: normal, tangent 1, 2 (world)
            fr = frames[j]
            out[pad] += sign * (
                force[0] * (fr[0] * ax + fr[1] * ay + fr[2] * az)
                + force[1] * (fr[3] * ax + fr[4] * ay + fr[5] * az)
                + force[2] * (fr[6] * ax + fr[7] * ay + fr[8] * az)
            )
        return np.array(out)

    def update(self, m: mujoco.MjModel, d: mujoco.MjData) -> None:
        """Set every pad's friction from the direction of its last tangential load.

        Called before every physics step; re-decides every `UPDATE_INTERVAL_S` (default: each
        0.1 ms step; the decision lags the load by one step, README "Crawler").
        """
        self._calls = (self._calls + 1) % self._every
        if self._calls != 1 % self._every:
            return
        loads = self.forward_loads_n(m, d)
        for g, load in zip(self.pad_ids, loads.tolist(), strict=True):
            m.geom_friction[g, 0] = self.grip if load > 0.0 else self.slide


@dataclasses.dataclass(frozen=True)
class CrawlResult:
    variant: str
    pressure_pa: float
    frequency_hz: float
    slope_rad: float
    speed_m_per_s: float  # mean forward speed along the (tilted) floor, after the first period
    speed_bl_per_s: float
    body_length_m: float
    lift_off_fraction: float  # share of time with no foot on the floor
    duration_s: float
    stroke_rad: float  # peak-to-peak spine angle after the first period
    peak_angle_rad: float  # largest spine angle after the first period (> 0: it snapped)


def crawl(
    variant: str = "bh-sba",
    pretension_m: float = SEED_PRETENSION_M,
    pressure_pa: float = SEED_PRESSURE_PA,
    frequency_hz: float = SEED_FREQUENCY_HZ,
    slope_rad: float = 0.0,
    duration_s: float = 2.0,  # the README's crawl speeds are 2 s runs
    params: BhsbaParams | None = None,
    leg_rake_rad: float | None = None,
    feet: str = "directional",
    start_offset_rad: float = 0.0,
    prescribed_amplitude_rad: float | None = None,
    pad_direction: int = 1,
    duty: float = 1.0,
) -> CrawlResult:
    """Run the crawler on a floor tilted by `slope_rad` (uphill along +x) under the gait.

    `start_offset_rad` perturbs the initial spine angle (`crawl_ensemble`). With
    `prescribed_amplitude_rad` the actuator is replaced by a stiff servo that moves the spine
    between -A and +A with a half-cosine transition filling each half period (a kinematic
    probe of the feet: the quasi-static closed form is `anchored_gait_speed_m_per_s`).
    `pad_direction=-1` makes the directional pads grip forward instead: the crawler's mirror
    image (a symmetry check). `duty`: share of each half period a face is pressurised
    (`alternating_command`).
    """
    p = params or BhsbaParams(variant=variant, pretension_m=pretension_m)
    check_pressure(pressure_pa, p)
    validation.in_range("frequency", frequency_hz, 0.1, 20.0, "Hz")
    validation.in_range("slope", slope_rad, -0.5, 0.5, "rad")
    _require_cycles(duration_s, frequency_hz)
    validation.in_range("start offset", start_offset_rad, -0.1, 0.1, "rad")
    validation.in_range("duty", duty, 0.05, 1.0, "")
    if prescribed_amplitude_rad is not None:
        validation.in_range("amplitude", prescribed_amplitude_rad, 0.0, p.stop_angle_rad, "rad")
    if p.has_spring:
        analytic.require_bistable(p)
    m = model.compile_model("crawler", p, slope_rad, leg_rake_rad=leg_rake_rad, feet=feet)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    hinge = m.joint("spine_hinge")
    qadr, dadr = int(hinge.qposadr[0]), int(hinge.dofadr[0])
    d.qpos[qadr] += start_offset_rad
    driver = SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    along = np.array([math.cos(slope_rad), 0.0, math.sin(slope_rad)])
    if pad_direction not in (1, -1):
        raise validation.InputError(f"pad_direction must be 1 or -1, got {pad_direction!r}")
    pads = DirectionalFeet(m, along=pad_direction * along) if feet == "directional" else None
    dt = m.opt.timestep
    if pads is not None:
        driver.before_physics_step = pads.update
    # The supply reads the command once per SUPPLY_INTERVAL_S: step in blocks of that length.
    block = max(round(SpineDriver.SUPPLY_INTERVAL_S / dt), 1)

    def advance(k: int, steps: int) -> None:
        command = alternating_command(k * dt, pressure_pa, frequency_hz, duty) if k >= 0 else None
        if prescribed_amplitude_rad is None:
            driver.step(m, d, np.zeros(2) if command is None else command, steps)
            return
        for i in range(steps):
            time_s = -1.0 if k < 0 else (k + i) * dt
            target = _servo_target_rad(time_s, prescribed_amplitude_rad, frequency_hz)
            d.qfrc_applied[dadr] = _SERVO_KP * (target - d.qpos[qadr]) - _SERVO_KD * d.qvel[dadr]
            if pads is not None:
                pads.update(m, d)
            mujoco.mj_step(m, d)

    # Settle on the floor unpressurised for 0.2 s, then start the gait.
    advance(-1, round(0.2 / dt))
    site = m.site("centroid").id
    floor = m.geom("floor").id
    n = round(duration_s / dt)
    t0_index = round(1.0 / frequency_hz / dt)
    x0 = float(d.site_xpos[site] @ along)
    airborne = samples = 0
    lo, hi = math.inf, -math.inf
    for k in range(0, n, block):
        if k <= t0_index < k + block:
            advance(k, t0_index - k)
            x0 = float(d.site_xpos[site] @ along)
            advance(t0_index, k + block - t0_index)
        else:
            advance(k, min(block, n - k))
        if k >= t0_index:  # sampled once per block (1 ms)
            samples += 1
            airborne += not (d.ncon > 0 and bool((d.contact.geom == floor).any()))
            lo, hi = min(lo, float(d.qpos[qadr])), max(hi, float(d.qpos[qadr]))
    x1 = float(d.site_xpos[site] @ along)
    span = (n - t0_index) * dt
    speed = (x1 - x0) / span
    return CrawlResult(
        variant=p.variant,
        pressure_pa=pressure_pa,
        frequency_hz=frequency_hz,
        slope_rad=slope_rad,
        speed_m_per_s=speed,
        speed_bl_per_s=speed / p.length_m,
        body_length_m=p.length_m,
        lift_off_fraction=airborne / max(samples, 1),
        duration_s=duration_s,
        stroke_rad=hi - lo,
        peak_angle_rad=hi,
    )


_SERVO_KP = 1.0  # N m / rad: prescribed-stroke servo (link inertia ~7e-6 kg m^2: ~60 Hz)
_SERVO_KD = 5.0e-3  # N m s / rad: about critical for that inertia


def _servo_target_rad(time_s: float, amplitude_rad: float, frequency_hz: float) -> float:
    """-A before the gait; then each half period a half-cosine from -+A to +-A."""
    if time_s < 0.0:
        return -amplitude_rad
    phase = (time_s * frequency_hz) % 1.0
    sign = 1.0 if phase < 0.5 else -1.0
    u = (phase % 0.5) / 0.5
    return -sign * amplitude_rad * math.cos(math.pi * u)


def anchored_gait_speed_m_per_s(
    amplitude_rad: float,
    frequency_hz: float,
    leg_length_m: float = model.LEG_LENGTH_M,
    foot_radius_m: float = model.CRAWLER_LEG_RADIUS_M,
) -> float:
    """Quasi-static speed of the crawler whose feet anchor in turn (closed form).

    The spine swings between -A and +A; each link turns by A, so each unraked leg's tip moves
    2 l sin(A / 2) against its hip, and the rounded tip rolls r A more. Rear feet anchored while
    the feet spread, front feet while they close: the body advances by the change of the
    feet's span, 4 l sin(A / 2) + 2 r A, once per gait period.
    """
    return frequency_hz * (
        4.0 * leg_length_m * math.sin(0.5 * amplitude_rad) + 2.0 * foot_radius_m * amplitude_rad
    )


def crawler_weight_torque_nm(p: BhsbaParams, theta_rad: float | np.ndarray) -> np.ndarray:
    """dU_g/dtheta of the crawler standing on its four feet (N m; closed form, no pitch).

    With legs l normal to the links at their ends and tip radius r, the hinge stands
    H = (L/2) sin(theta/2) + l cos(theta/2) + r above the floor (theta > 0 arches the body);
    each link's body half (mass m_b) sits L/4 from the hinge, its two legs (m_l) at the end.
    U_g = 2 g [m_b ((L/4) sin phi + l cos phi + r) + m_l ((l/2) cos phi + r)], phi = theta/2.
    Positive where the weight resists arching: the climb out of the sagging rest state.
    """
    phi = 0.5 * np.asarray(theta_rad, dtype=float)
    spine = p.spine_mass_kg if p.has_spine else 0.0
    m_body = 0.5 * (p.n_actuators * p.actuator_mass_kg + spine)
    m_legs = 2.0 * model.crawler_leg_mass_kg(p)
    l, quarter = model.LEG_LENGTH_M, 0.25 * p.length_m
    du_dphi = m_body * (quarter * np.cos(phi) - l * np.sin(phi)) - m_legs * 0.5 * l * np.sin(phi)
    return GRAVITY_M_PER_S2 * du_dphi  # 2 g (...) d/dphi, times dphi/dtheta = 1/2


def crawler_snap_pressure_pa(p: BhsbaParams) -> float:
    """Quasi-static pressure that snaps the standing BH-SBA crawler out of its sagging state.

    One face's pressure torque T_p(p, theta) (the calibrated map, `BhsbaParams.face_torque_nm`)
    must exceed dU_total/dtheta (S-2) + dU_g/dtheta (`crawler_weight_torque_nm`) at every angle
    from the rest angle -theta_rest over the top of the loaded barrier (where that sum turns
    negative; up to the stop if it never does). Bisection on p; inf beyond the map. Feet
    sliding freely: the pads' friction adds to it.
    """
    analytic.require_bistable(p)
    theta = np.linspace(-analytic.rest_angle_rad(p), p.stop_angle_rad, 481)
    need = analytic.joint_torque_nm(p, theta) + crawler_weight_torque_nm(p, theta)
    over = np.flatnonzero((need < 0.0) & (theta > 0.0))
    if over.size:
        theta, need = theta[: over[0]], need[: over[0]]
    return analytic.lowest_climbing_pressure_pa(p, theta, need)


@dataclasses.dataclass(frozen=True)
class CrawlEnsemble:
    """Crawl speeds over small perturbations of the start (the gait can be chaotic)."""

    speeds_m_per_s: tuple[float, ...]
    offsets_rad: tuple[float, ...]
    mean_m_per_s: float
    std_m_per_s: float
    median_m_per_s: float
    stroke_rad: float  # mean peak-to-peak spine angle
    lift_off_fraction: float  # mean


CRAWL_OFFSETS_RAD = (-1.0e-4, -1.0e-5, -1.0e-6, 0.0, 1.0e-6, 1.0e-5, 1.0e-4)


def crawl_ensemble(
    offsets_rad: tuple[float, ...] = CRAWL_OFFSETS_RAD, **crawl_kwargs
) -> CrawlEnsemble:
    """`crawl` repeated with the initial spine angle perturbed by each offset; mean and spread."""
    runs = [crawl(start_offset_rad=off, **crawl_kwargs) for off in offsets_rad]
    speeds = np.array([r.speed_m_per_s for r in runs])
    return CrawlEnsemble(
        speeds_m_per_s=tuple(float(v) for v in speeds),
        offsets_rad=tuple(offsets_rad),
        mean_m_per_s=float(speeds.mean()),
        std_m_per_s=float(speeds.std(ddof=1)) if len(speeds) > 1 else 0.0,
        median_m_per_s=float(np.median(speeds)),
        stroke_rad=float(np.mean([r.stroke_rad for r in runs])),
        lift_off_fraction=float(np.mean([r.lift_off_fraction for r in runs])),
    )


SWIM_PRESSURE_PA = 160.0e3  # issue 5 ("160 kPa with Table S2's timing"); not in seed 002's text


def swim_pressure_pa(p: BhsbaParams | None = None) -> float:
    """The swimmer's supply: issue 5's 160 kPa (seed 002's Movie S8 states none), capped at the
    SBA calibration's range.

    The swimmer's own 45 mm x 25 mm actuator is not calibrated; it borrows the 70 mm SBA's
    map (the shipped analytic one reaches 160 kPa; the FEM one ends at 60 kPa). With 1 m of
    tube a 0.25 s half beat fills to about 87 kPa at constant volume (14.5 mL, 3 L/min), so a
    cap trims the top of each fill rather than a held pressure (README "Swimmer").
    """
    top = (p or BhsbaParams()).actuator.max_pressure_pa
    return min(SWIM_PRESSURE_PA, top)


@dataclasses.dataclass(frozen=True)
class SwimResult:
    variant: str
    pressure_pa: float
    frequency_hz: float
    speed_m_per_s: float  # mean speed along the initial heading (head first), after 1 period
    speed_bl_per_s: float
    body_length_m: float
    tail_amplitude_rad: float  # half the peak-to-peak spine angle
    duration_s: float


def swim(
    variant: str = "bh-sba",
    pretension_m: float = SEED_PRETENSION_M,
    pressure_pa: float | None = None,
    frequency_hz: float = SWIM_FREQUENCY_HZ,
    duration_s: float = 3.0,
    params: BhsbaParams | None = None,
) -> SwimResult:
    """The fish-like swimmer (Movie S8) in still water through MuJoCo's ellipsoid fluid model.

    `pressure_pa` None: `swim_pressure_pa` (160 kPa capped at the calibration's range).
    `params`: the 70 mm design to shorten (default: `variant` and `pretension_m`).
    """
    base = params or BhsbaParams(variant=variant, pretension_m=pretension_m)
    p = model.swimmer_params(base)
    if pressure_pa is None:
        pressure_pa = swim_pressure_pa(p)
    check_pressure(pressure_pa, p)
    validation.in_range("frequency", frequency_hz, 0.1, 20.0, "Hz")
    _require_cycles(duration_s, frequency_hz)
    if p.has_spring:
        analytic.require_bistable(p)
    m = model.compile_model("swimmer", base)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    driver = SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    dt = m.opt.timestep
    site = m.site("centroid").id
    heading = np.array([-1.0, 0.0, 0.0])  # the head points along -x
    n = round(duration_s / dt)
    k0 = round(1.0 / frequency_hz / dt)
    x0 = None
    angles = []
    for k in range(n):
        if k == k0:
            x0 = d.site_xpos[site].copy()
        driver.step(m, d, alternating_command(k * dt, pressure_pa, frequency_hz))
        if k >= k0:
            angles.append(float(d.qpos[7]))
    span = (n - k0) * dt
    speed = float((d.site_xpos[site] - x0) @ heading) / span
    return SwimResult(
        variant=p.variant,
        pressure_pa=pressure_pa,
        frequency_hz=frequency_hz,
        speed_m_per_s=speed,
        speed_bl_per_s=speed / model.SWIMMER_LENGTH_M,
        body_length_m=model.SWIMMER_LENGTH_M,
        tail_amplitude_rad=0.5 * (max(angles) - min(angles)),
        duration_s=duration_s,
    )


MAX_STRETCH_M = 20.0e-3  # ASSUMPTION: the motor's stroke on the gripper spring (README)


def payload(stretch_m: float, pretension_m: float = GRIPPER_PRETENSION_M) -> dict[str, float]:
    """Largest payload the motor-stretched BH-SBA gripper holds (seed 002 S-11, Movie S9).

    Two fingers squeeze the object with the S-11 blocking force each; friction (ASSUMPTION
    mu = model.GRIPPER_FRICTION) holds m g <= 2 mu f_b. S-10 with the soft actuators' torque
    at the stop is given beside it (S-11 neglects them, valid for the stiff spring).
    """
    validation.in_range("stretch", stretch_m, 0.0, MAX_STRETCH_M, "m")
    p = gripper_params(pretension_m)
    analytic.require_bistable(p)
    minimum = -analytic.rest_extension_m(p)
    if stretch_m <= minimum:
        raise validation.InputError(
            f"stretch {stretch_m * 1e3:g} mm leaves the spring slack at the stop (pretension "
            f"{pretension_m * 1e3:g} mm): S-11 needs stretch > {minimum * 1e3:.3g} mm"
        )
    force = float(analytic.gripper_blocking_force_n(p, stretch_m))
    stretched = dataclasses.replace(p, pretension_m=p.pretension_m + stretch_m)
    full = float(analytic.blocking_force_n(stretched, p.stop_angle_rad))
    mu = model.GRIPPER_FRICTION
    return {
        "stretch_m": stretch_m,
        "pretension_m": pretension_m,
        "spring_stiffness_n_per_m": p.spring_stiffness_n_per_m,
        "stop_angle_rad": p.stop_angle_rad,
        "rest_extension_m": analytic.rest_extension_m(p),
        "blocking_force_n": force,
        "blocking_force_with_actuators_n": full,
        "friction_coefficient": mu,
        "minimum_stretch_m": minimum,
        "payload_kg": 2.0 * mu * force / GRAVITY_M_PER_S2,
    }


def _require_cycles(duration_s: float, frequency_hz: float) -> None:
    """Speeds are measured after the first gait period: the run must last at least two (and at
    least 0.5 s), and at most 30 s."""
    shortest_s = max(0.5, 2.0 / frequency_hz)
    validation.finite("duration", duration_s, "s")
    if not shortest_s <= duration_s <= 30.0:
        raise validation.InputError(
            f"duration must be in [{shortest_s:g}, 30] s (at least two gait periods at "
            f"{frequency_hz:g} Hz and 0.5 s), got {duration_s!r} s"
        )
