"""The swimmer's experiment (seed 002 Movie S8): still water, MuJoCo's ellipsoid fluid model."""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from softjump import validation
from softjump.bhsba import analytic, model, swimmer_model
from softjump.bhsba.driver import SpineDriver
from softjump.bhsba.experiment import alternating_command, check_pressure, require_cycles
from softjump.bhsba.params import SEED_PRETENSION_M, SWIM_FREQUENCY_HZ, BhsbaParams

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
    p = swimmer_model.swimmer_params(base)
    if pressure_pa is None:
        pressure_pa = swim_pressure_pa(p)
    check_pressure(pressure_pa, p)
    validation.in_range("frequency", frequency_hz, 0.1, 20.0, "Hz")
    require_cycles(duration_s, frequency_hz)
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
        speed_bl_per_s=speed / swimmer_model.SWIMMER_LENGTH_M,
        body_length_m=swimmer_model.SWIMMER_LENGTH_M,
        tail_amplitude_rad=0.5 * (max(angles) - min(angles)),
        duration_s=duration_s,
    )
