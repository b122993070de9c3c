"""The crawler's experiments: the gait on a (tilted) floor with its directional feet, the
ensemble over start perturbations, and the closed forms beside it (anchored gait, weight torque,
snap pressure of the standing crawler).
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from softjump import validation
from softjump.bhsba import analytic, compliant_legs, crawler_model, model
from softjump.bhsba.driver import SpineDriver
from softjump.bhsba.experiment import alternating_command, check_pressure, require_cycles
from softjump.bhsba.params import (
    CRAWLER_PRETENSION_M,
    SEED_FREQUENCY_HZ,
    SEED_PRESSURE_PA,
    BhsbaParams,
)
from softjump.constants import GRAVITY_M_PER_S2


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
        legs: tuple[str, ...] = crawler_model.CRAWLER_LEGS,
        along: np.ndarray | None = None,
        grip: float | None = None,
        slide: float | None = None,
        params: BhsbaParams | None = None,
    ):
        self.ids = np.array([m.geom(name).id for name in legs])
        self.pad_ids = [int(g) for g in self.ids]
        self.floor = int(m.geom("floor").id)
        self.along = np.array([1.0, 0.0, 0.0]) if along is None else np.asarray(along, float)
        p = params or BhsbaParams()  # the pads' frictions: FITTED (`softjump fit bhsba`)
        self.grip = p.foot_grip_friction if grip is None else grip
        self.slide = p.foot_slide_friction if slide is None else slide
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
        (numpy's per-call overhead on 4-element arrays costs more than the arithmetic); the
        driver's C kernel (softjump.bhsba.native) does the same in `pads_update`.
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
    pretension_m: float = CRAWLER_PRETENSION_M,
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
    leg_compliance: compliant_legs.LegCompliance | None = None,
) -> CrawlResult:
    """Run the crawler on a floor tilted by `slope_rad` (uphill along +x) under the gait.

    `start_offset_rad` perturbs the initial spine angle (`crawl_ensemble`). With
    `prescribed_amplitude_rad` the actuator is replaced by a stiff servo that moves the spine
    between -A and +A with a half-cosine transition filling each half period (a kinematic
    probe of the feet: the quasi-static closed form is `anchored_gait_speed_m_per_s`).
    `pad_direction=-1` makes the directional pads grip forward instead: the crawler's mirror
    image (a symmetry check). `duty`: share of each half period a face is pressurised
    (`alternating_command`). `leg_compliance`: the spring of `feet="hinged"` / `"sprung"` legs
    (`compliant_legs`).
    """
    p = params or BhsbaParams(variant=variant, pretension_m=pretension_m)
    check_pressure(pressure_pa, p)
    validation.in_range("frequency", frequency_hz, 0.1, 20.0, "Hz")
    validation.in_range("slope", slope_rad, -0.5, 0.5, "rad")
    require_cycles(duration_s, frequency_hz)
    validation.in_range("start offset", start_offset_rad, -0.1, 0.1, "rad")
    validation.in_range("duty", duty, 0.05, 1.0, "")
    if prescribed_amplitude_rad is not None:
        validation.in_range("amplitude", prescribed_amplitude_rad, 0.0, p.stop_angle_rad, "rad")
    if p.has_spring:
        analytic.require_bistable(p)
    design = {"leg_compliance": leg_compliance} if leg_compliance is not None else {}
    m = model.compile_model("crawler", p, slope_rad, leg_rake_rad=leg_rake_rad, feet=feet, **design)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    hinge = m.joint("spine_hinge")
    qadr, dadr = int(hinge.qposadr[0]), int(hinge.dofadr[0])
    d.qpos[qadr] += start_offset_rad
    # Per step: the pads decide before every step anyway (in C with the torques where the
    # kernel builds, softjump.bhsba.native), and the gait's sensitivity makes the held torques'
    # O(dt) change visible (SBA ensemble 105 -> 110 mm/s, in its spread).
    driver = SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"}, per_step=True)
    along = np.array([math.cos(slope_rad), 0.0, math.sin(slope_rad)])
    if pad_direction not in (1, -1):
        raise validation.InputError(f"pad_direction must be 1 or -1, got {pad_direction!r}")
    pads = (
        DirectionalFeet(m, along=pad_direction * along, params=p)
        if feet in crawler_model.PADDED_FEET
        else None
    )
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
    leg_length_m: float | None = None,
    foot_radius_m: float = crawler_model.CRAWLER_LEG_RADIUS_M,
) -> float:
    """Quasi-static speed of the crawler whose feet anchor in turn (closed form).

    The spine swings between -A and +A; each link turns by A, so each unraked leg's tip moves
    2 l sin(A / 2) against its hip, and the rounded tip rolls r A more. Rear feet anchored while
    the feet spread, front feet while they close: the body advances by the change of the
    feet's span, 4 l sin(A / 2) + 2 r A, once per gait period.
    """
    if leg_length_m is None:
        leg_length_m = BhsbaParams().crawler_leg_length_m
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
    m_legs = 2.0 * crawler_model.crawler_leg_mass_kg(p)
    l, quarter = p.crawler_leg_length_m, 0.25 * p.length_m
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
