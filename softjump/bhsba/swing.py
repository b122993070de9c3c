"""The swing rig's experiments: the seed's swing (Movie S2), the dynamic blocking force (Fig. S6),
and the unpressurised settle, each driven by `softjump.bhsba.driver.SpineDriver`.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from softjump import validation
from softjump.bhsba import analytic, model
from softjump.bhsba.driver import SpineDriver
from softjump.bhsba.experiment import check_pressure
from softjump.bhsba.params import SEED_PRESSURE_PA, SEED_PRETENSION_M, BhsbaParams
from softjump.bhsba.swing_model import BLOCK_PLATE_TIMECONST_S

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
    plate_timeconst_s: float = BLOCK_PLATE_TIMECONST_S,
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


def swing_report(p: BhsbaParams, pressure_pa: float, **swing_options) -> dict:
    """`softjump bhsba swing --json`: the swing's summary, the energy model and the supply."""
    analytic_part = analytic.summary(p)
    result = swing(params=p, pressure_pa=pressure_pa, **swing_options)
    out = result.summary()
    out["angle_swept_rad"] = result.end_angle_rad - result.start_angle_rad
    out["analytic"] = analytic_part
    out["spine_coupling"] = p.effective_spine_coupling
    out["supply"] = {
        "flow_m3_per_s": p.supply_flow_m3_per_s,
        "tube_volume_m3": p.dead_volume_m3,
        "chamber_volume_m3": p.chamber_volume_m3,
        "straight_face_volume_rate_m3_per_rad": p.face_volume_rate_m3_per_rad,
    }
    return out
