"""Simulate the BH-SBA rigs: the joint torque driver and the seed's swing test (Movie S2).

`SpineDriver` closes the loop MuJoCo cannot do natively: every physics step it writes the
actuators' elastic torque dU_actuator/dtheta (S-2's bending + stretching, nonlinear in theta),
a Kelvin-Voigt damping torque tau_r * d2U/dtheta2 * omega (tau_r from the loss factor), and the
pressure torque of the two faces from the calibrated blocked-torque curve, with each face's
pressure from its air mass (`softjump.pneumatics.isothermal_fill_step`: tube + chambers whose
volume follows the bend, fed through the supply's flow limit). The spring and the stops are
MuJoCo's own (tendon, joint limit).
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from softjump import pneumatics, validation
from softjump.bhsba import analytic, model
from softjump.bhsba.params import GRIPPER_PRETENSION_M, BhsbaParams, gripper_params
from softjump.constants import GRAVITY_M_PER_S2

SWING_TARGET_RAD = math.radians(60.0)  # seed 002 Movie S2: every variant swings -60 -> 60 deg
_HOLD_S = 0.4  # s: settle under the first face's pressure before the switch
_SWING_WINDOW_S = 0.8  # s: longest swing recorded after the switch
_REACHED_TOL_RAD = math.radians(0.5)  # within 0.5 deg of the target counts as arrived


class _ScalarTorque:
    """Fast scalar dU_actuator/dtheta for one joint (same formulas as `analytic`)."""

    def __init__(self, p: BhsbaParams):
        a = p.actuator
        self.n = p.n_actuators
        self.spine = p.has_spine
        self.ei = a.bending_stiffness_n_m2
        self.ea_l = a.axial_stiffness_n * p.length_m
        self.length = p.length_m

    def __call__(self, theta: float) -> float:
        if not self.spine:
            return self.n * self.ei * theta / self.length
        half = 0.5 * theta
        c = math.cos(half)
        t = math.tan(half)
        bend = self.ei * 2.0 * t / (self.length * c * c)
        a = abs(theta)
        if a < 1e-3:
            eps = a * a / 12.0
            deps = a / 6.0
        else:
            ta = math.tan(0.5 * a)
            eps = 1.0 - a / (2.0 * ta)
            deps = -(1.0 / (2.0 * ta) - a * (1.0 + ta * ta) / (4.0 * ta * ta))
        stretch = self.ea_l * eps * math.copysign(deps, theta)
        return self.n * (bend + stretch)


class SpineDriver:
    """Elastic, damping and pressure torques of every spine joint of a compiled rig.

    Each joint has two faces: face "pos" bends toward +theta, face "neg" toward -theta. Pressure
    commands are ordered (joint0_pos, joint0_neg, joint1_pos, ...). The supply is advanced every
    `SUPPLY_INTERVAL_S` (the first-order lag's target, reached through the capped air flow at
    the faces' volumes then), the elastic torque every physics step.
    """

    SUPPLY_INTERVAL_S = 1.0e-3  # s: 0.26 kPa steps of the 76 ms 20 kPa fill; 0.2 ms: < 0.6 %

    def __init__(self, m: mujoco.MjModel, joints: dict[str, BhsbaParams], motors: dict[str, str]):
        self.params = list(joints.values())
        self.dof = [int(m.joint(name).dofadr[0]) for name in joints]
        self.qpos = [int(m.joint(name).qposadr[0]) for name in joints]
        self.ctrl = [int(m.actuator(motors[name]).id) for name in joints]
        self.torque = [_ScalarTorque(p) for p in self.params]
        self.tau_r = [p.retardation_time_s for p in self.params]
        p0 = self.params[0]
        self.supply_params = p0.supply()
        self.flow_m3_per_s = p0.supply_flow_m3_per_s
        self.atmospheric_pressure_pa = p0.atmospheric_pressure_pa
        # Each face's air: tube + chambers, growing with theta on "pos", shrinking on "neg".
        self.base_volume_m3 = np.repeat(
            [p.dead_volume_m3 + p.chamber_volume_m3 for p in self.params], 2
        )
        self.volume_rate_m3_per_rad = np.repeat(
            [p.face_volume_rate_m3_per_rad for p in self.params], 2
        ) * np.tile([1.0, -1.0], len(self.params))
        self.pressure_pa = np.zeros(2 * len(self.params))
        self._volume_m3: np.ndarray | None = None
        self.max_pressure_pa = self.params[0].actuator.max_pressure_pa
        self.pressure_torque = [
            (np.asarray(p.actuator.pressure_grid_pa), p.n_actuators * np.asarray(
                p.actuator.torque_grid_nm)) for p in self.params
        ]
        self._bend = [0.0] * len(self.params)
        self._until_supply_s = 0.0

    def reset(self, pressure_pa: np.ndarray | float = 0.0) -> None:
        self.pressure_pa[:] = pressure_pa
        self._volume_m3 = None  # taken at the next supply step, at the joints' angles then
        self._until_supply_s = 0.0
        self._update_bend()

    def pressures_pa(self) -> np.ndarray:
        return self.pressure_pa.copy()

    def face_volumes_m3(self, d: mujoco.MjData) -> np.ndarray:
        """Air volume of every face at the joints' current angles (m^3)."""
        theta = np.repeat([float(d.qpos[adr]) for adr in self.qpos], 2)
        return self.base_volume_m3 + self.volume_rate_m3_per_rad * theta

    def _supply_step(self, d: mujoco.MjData, command: np.ndarray, dt_s: float) -> None:
        """Isothermal air mass in each face, fed toward the first-order lag's target."""
        volume = self.face_volumes_m3(d)
        old = volume if self._volume_m3 is None else self._volume_m3
        tau = self.supply_params.time_constant_s
        if tau == 0.0:
            target = command
        else:
            target = command + (self.pressure_pa - command) * math.exp(-dt_s / tau)
        self.pressure_pa = pneumatics.isothermal_fill_step(
            self.pressure_pa, target, old, volume, self.flow_m3_per_s, dt_s,
            self.atmospheric_pressure_pa,
        )
        self._volume_m3 = volume

    def check_command(self, command_pa: np.ndarray) -> np.ndarray:
        command = np.asarray(command_pa, dtype=float)
        if np.any(~np.isfinite(command)) or np.any(command < 0.0) or np.any(
            command > self.max_pressure_pa
        ):
            raise validation.InputError(
                f"pressure commands must be in [0, {self.max_pressure_pa:g}] Pa, got {command!r}"
            )
        return command

    def elastic_torque_nm(self, i: int, theta: float, omega: float) -> float:
        """Actuator elasticity plus Kelvin-Voigt damping at joint i (N m, resisting)."""
        f = self.torque[i]
        h = 1e-6
        stiffness = (f(theta + h) - f(theta - h)) / (2.0 * h)
        return f(theta) + self.tau_r[i] * stiffness * omega

    def bend_torque_nm(self, i: int) -> float:
        """Pressure torque at joint i from the two faces' felt pressures (N m)."""
        return self._bend[i]

    def _update_bend(self) -> None:
        felt = self.pressure_pa
        for i, (grid, torque) in enumerate(self.pressure_torque):
            p_pos, p_neg = felt[2 * i], felt[2 * i + 1]
            self._bend[i] = float(np.interp(p_pos, grid, torque) - np.interp(p_neg, grid, torque))

    def apply(self, d: mujoco.MjData) -> None:
        """Write the pressure torque to the bend motors and the elastic torque to qfrc_applied."""
        for i, (dof, adr, ctrl) in enumerate(zip(self.dof, self.qpos, self.ctrl, strict=True)):
            d.ctrl[ctrl] = self._bend[i]
            d.qfrc_applied[dof] = -self.elastic_torque_nm(i, float(d.qpos[adr]), float(d.qvel[dof]))

    def step(self, m: mujoco.MjModel, d: mujoco.MjData, command_pa: np.ndarray, n: int = 1) -> None:
        """n physics steps under constant pressure commands."""
        command = self.check_command(command_pa)
        dt = m.opt.timestep
        for _ in range(n):
            if self._until_supply_s <= 0.5 * dt:
                self._supply_step(d, command, self.SUPPLY_INTERVAL_S)
                self._update_bend()
                self._until_supply_s += self.SUPPLY_INTERVAL_S
            self._until_supply_s -= dt
            self.apply(d)
            mujoco.mj_step(m, d)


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
            k: v
            for k, v in dataclasses.asdict(self).items()
            if k not in ("time_s", "angle_rad")
        }


def check_pressure(pressure_pa: float, p: BhsbaParams) -> float:
    return validation.pressure_pa(pressure_pa, p.actuator.max_pressure_pa)


def swing(
    variant: str = "bh-sba",
    pretension_m: float = 6.0e-3,
    pressure_pa: float = 20.0e3,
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
    check_pressure(pressure_pa, p)
    if p.has_spring:
        analytic.require_bistable(p)
    if instantaneous:
        p = dataclasses.replace(p, supply_time_constant_s=0.0, supply_flow_m3_per_s=math.inf)
    target = min(target_rad, p.stop_angle_rad) if p.has_spine else target_rad
    m = model.compile_model("swing", p)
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
    dt = m.opt.timestep
    driver.step(m, d, hold, round(_HOLD_S / dt))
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


def settle(p: BhsbaParams, start_rad: float, duration_s: float = 1.5) -> float:
    """Release the unpressurised swing rig at `start_rad`; the angle it comes to rest at."""
    m = model.compile_model("swing", p)
    d = mujoco.MjData(m)
    d.qpos[0] = start_rad
    driver = SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    driver.step(m, d, np.zeros(2), round(duration_s / m.opt.timestep))
    return float(d.qpos[0])


def alternating_command(time_s: float, pressure_pa: float, frequency_hz: float) -> np.ndarray:
    """(pos, neg) face commands of the gait: each face on for half of every period.

    ASSUMPTION standing in for Table S2 (lost in the extraction): a 50 % square-wave
    alternation at the average frequency, positive face first.
    """
    phase = (time_s * frequency_hz) % 1.0
    return np.array([pressure_pa, 0.0]) if phase < 0.5 else np.array([0.0, pressure_pa])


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


def crawl(
    variant: str = "bh-sba",
    pretension_m: float = 6.0e-3,
    pressure_pa: float = 20.0e3,
    frequency_hz: float = 3.2,
    slope_rad: float = 0.0,
    duration_s: float = 2.5,
    params: BhsbaParams | None = None,
    leg_rake_rad: float | None = None,
    feet: str = "rigid",
) -> CrawlResult:
    """Run the crawler on a floor tilted by `slope_rad` (uphill along +x) under the gait."""
    p = params or BhsbaParams(variant=variant, pretension_m=pretension_m)
    check_pressure(pressure_pa, p)
    validation.in_range("frequency", frequency_hz, 0.1, 20.0, "Hz")
    validation.in_range("slope", slope_rad, -0.5, 0.5, "rad")
    validation.in_range("duration", duration_s, 0.5, 30.0, "s")
    if p.has_spring:
        analytic.require_bistable(p)
    m = model.compile_model("crawler", p, slope_rad, leg_rake_rad=leg_rake_rad, feet=feet)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    driver = SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    dt = m.opt.timestep
    # Settle on the floor unpressurised for 0.2 s, then start the gait.
    driver.step(m, d, np.zeros(2), round(0.2 / dt))
    site = m.site("centroid").id
    along = np.array([math.cos(slope_rad), 0.0, math.sin(slope_rad)])
    floor = m.geom("floor").id
    n = round(duration_s / dt)
    t0_index = round(1.0 / frequency_hz / dt)
    _require_cycles(duration_s, frequency_hz)
    x0 = None
    airborne = 0
    for k in range(n):
        if k == t0_index:
            x0 = float(d.site_xpos[site] @ along)
        driver.step(m, d, alternating_command(k * dt, pressure_pa, frequency_hz))
        if k >= t0_index:
            touching = any(
                d.contact[j].geom1 == floor or d.contact[j].geom2 == floor for j in range(d.ncon)
            )
            airborne += not touching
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
        lift_off_fraction=airborne / max(n - t0_index, 1),
        duration_s=duration_s,
    )


SWIM_PRESSURE_PA = 160.0e3  # seed 002 Movie S8
SWIM_FREQUENCY_HZ = 2.0  # ASSUMPTION: Table S2's swimmer timing is lost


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
    pretension_m: float = 6.0e-3,
    pressure_pa: float = SWIM_PRESSURE_PA,
    frequency_hz: float = SWIM_FREQUENCY_HZ,
    duration_s: float = 3.0,
) -> SwimResult:
    """The fish-like swimmer (Movie S8) in still water through MuJoCo's ellipsoid fluid model."""
    base = BhsbaParams(variant=variant, pretension_m=pretension_m)
    p = model.swimmer_params(base)
    check_pressure(pressure_pa, p)
    validation.in_range("frequency", frequency_hz, 0.1, 20.0, "Hz")
    validation.in_range("duration", duration_s, 0.5, 30.0, "s")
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
    _require_cycles(duration_s, frequency_hz)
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


def payload(stretch_m: float, pretension_m: float = GRIPPER_PRETENSION_M) -> dict[str, float]:
    """Largest payload the motor-stretched BH-SBA gripper holds (seed 002 S-11, Movie S9).

    Two fingers squeeze the object with the S-11 blocking force each; friction (ASSUMPTION
    mu = model.GRIPPER_FRICTION) holds m g <= 2 mu f_b. S-10 with the soft actuators' torque
    at the stop is given beside it (S-11 neglects them, valid for the stiff spring).
    """
    validation.in_range("stretch", stretch_m, 0.0, 20.0e-3, "m")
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
    """Speeds are measured after the first gait period: the run must last at least two."""
    if duration_s < 2.0 / frequency_hz:
        raise validation.InputError(
            f"duration must cover at least two gait periods (>= {2.0 / frequency_hz:g} s at "
            f"{frequency_hz:g} Hz), got {duration_s!r} s"
        )
