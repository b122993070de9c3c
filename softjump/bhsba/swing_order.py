"""Movie S2's three swings against S-2's homogenised actuator: a closed-form compatibility test.

The package's pressure torque of one face of one actuator is p (a lambda_b(theta) - s eps'(theta))
on the spine (a = A_c e, the bend term's lever e sec^2(theta/2); s = A_c beta L, S-2's squeeze
eps = 1 - theta / (2 tan(theta/2)), `actuator_analytic.spine_lever_m`) and p a free (the SBA,
uniform curvature, `actuator_analytic.free_angle_rad`). Three quasi-static statements of seed 002
then bound (a, s) for a section of stiffness sigma x the shipped EI and EA (S-2's E scaled):
- Movie S2, SBA: it "needs" 38 kPa for 60 deg: a = sigma EI (pi / 3) / (L p_sba);
- Movie S2, BH-SBA: one face at 20 kPa beats S-2's dU_total/dtheta all along the climb from
  its rest state (the 6 mm spring the tests swing, or the 60 deg lock's pretension);
- Movie S2, H-SBA: one face at 80 kPa beats dU_actuator/dtheta from straight to the 60 deg stop;
and Fig. S7's "same lock angle 60 deg" from 7.2 mm bounds sigma (a stiffer section rests short
of the stop). Both spine statements are linear in (a, s), so the smallest a they allow is a
linear programme; the free SBA then reaches 60 deg at p_60 = sigma EI (pi / 3) / (L a_min),
which the seed puts at 38 kPa. models/bhsba/README.md "Swing ordering".
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy import optimize

from softjump.bhsba import actuator_analytic, analytic
from softjump.bhsba.params import BhsbaParams

SBA_PRESSURE_PA = 38.0e3  # seed 002 Movie S2: the SBA needs 38 kPa for 60 deg
SNAP_PRESSURE_PA = 20.0e3  # seed 002 Movie S2: the BH-SBA swings -60 -> 60 deg at 20 kPa
H_SBA_PRESSURE_PA = 80.0e3  # seed 002 Movie S2: the H-SBA needs 80 kPa for 60 deg
LOCK_PRETENSION_M = 7.2e-3  # seed 002 Fig. S7: 7.2 mm already rests at the 60 deg lock
SWING_ANGLE_RAD = math.radians(60.0)  # seed 002 Movie S2: the same swing angle of 60 deg
_POINTS = 2001


@dataclasses.dataclass(frozen=True)
class SwingWindow:
    """The smallest bend lever the two spine statements allow, against the SBA's statement."""

    stiffness_scale: float  # sigma: EI and EA over the shipped (Table S1's E = 35 kPa) values
    pretension_m: float  # the BH-SBA's spring in the snap statement
    lever_min_m3: float  # a_min = (A_c e)_min per actuator (m^3) that B and C allow
    squeeze_m3: float  # s = A_c beta L at that a_min (m^3)
    lever_sba_m3: float  # a that the SBA's 60 deg at 38 kPa sets (m^3)
    free_60_pressure_pa: float  # p_60 of the free SBA with a = a_min (seed: 38 kPa)

    @property
    def compatible(self) -> bool:
        """True if one (a, s) meets all three Movie S2 statements (a_min <= a_sba)."""
        return self.lever_min_m3 <= self.lever_sba_m3


def lock_stiffness_scale(p: BhsbaParams | None = None) -> float:
    """Largest sigma for which Fig. S7's 7.2 mm still rests at (or beyond) the 60 deg stop."""
    p = dataclasses.replace(p or BhsbaParams(), pretension_m=LOCK_PRETENSION_M)
    theta = p.stop_angle_rad
    return float(-analytic.spring_torque_nm(p, theta) / analytic.actuator_torque_nm(p, theta))


def window(
    stiffness_scale: float = 1.0, pretension_m: float = 6.0e-3, p: BhsbaParams | None = None
) -> SwingWindow:
    """`SwingWindow` at sigma = `stiffness_scale` (closed form, scipy linprog on (a, s))."""
    base = p or BhsbaParams()
    bh = dataclasses.replace(base, variant="bh-sba", pretension_m=pretension_m)
    hs = dataclasses.replace(base, variant="h-sba")
    n, sigma = bh.n_actuators, stiffness_scale
    ei, length = base.bending_stiffness_n_m2, base.length_m

    # The rest state at this stiffness (S-3 with the scaled actuator, capped at the stop).
    def torque_bh(t):
        return sigma * analytic.actuator_torque_nm(bh, t) + analytic.spring_torque_nm(bh, t)

    rest = min(float(optimize.brentq(torque_bh, 1e-3, math.pi - 1e-3)), bh.stop_angle_rad)
    climb = np.linspace(-rest, -1e-4, _POINTS)
    bend = np.linspace(1e-4, SWING_ANGLE_RAD, _POINTS)
    sec2 = lambda t: 1.0 / np.cos(0.5 * t) ** 2
    rate = actuator_analytic.spine_strain_rate
    # a sec^2 - s eps' >= need / (n p): as -sec^2 a + eps' s <= -need / (n p).
    rows = [
        np.column_stack([-sec2(climb), rate(climb)]),
        np.column_stack([-sec2(bend), rate(bend)]),
    ]
    rhs = [
        -torque_bh(climb) / (n * SNAP_PRESSURE_PA),
        -sigma * analytic.actuator_torque_nm(hs, bend) / (n * H_SBA_PRESSURE_PA),
    ]
    res = optimize.linprog(
        c=[1.0, 0.0],
        A_ub=np.vstack(rows),
        b_ub=np.concatenate(rhs),
        bounds=[(0.0, None), (0.0, None)],
        method="highs",
    )
    if not res.success:
        raise RuntimeError(f"swing window: linprog failed ({res.message!r})")
    a_min, s = (float(x) for x in res.x)
    free = sigma * ei * SWING_ANGLE_RAD / length  # torque holding the free SBA at 60 deg
    return SwingWindow(
        stiffness_scale=sigma,
        pretension_m=pretension_m,
        lever_min_m3=a_min,
        squeeze_m3=s,
        lever_sba_m3=free / SBA_PRESSURE_PA,
        free_60_pressure_pa=free / a_min,
    )


def shipped_lever_m3() -> float:
    """The shipped section's a = A_c e per actuator (m^3): 16 x 6 mm^2 at 3 mm."""
    return actuator_analytic.torque_per_pressure_nm_per_pa()


def free_sba_60_pressure_pa(p: BhsbaParams | None = None) -> float:
    """Pressure at which the model's free SBA bends 60 deg quasi-statically (Pa): on its FEM
    free bending curve where it has one, else T_b L / EI (linear)."""
    a = (p or BhsbaParams(variant="sba")).actuator
    if a.free_pressure_pa:
        return float(np.interp(SWING_ANGLE_RAD, a.free_angle_rad, a.free_pressure_pa))
    slope = a.straight_torque_nm() / a.max_pressure_pa
    return SWING_ANGLE_RAD * a.bending_stiffness_n_m2 / (a.length_m * slope)
