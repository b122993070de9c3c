"""How much Coulomb friction the spine's hinge can carry, against Movie S4's slow H-SBA (closed form).

Movie S4's springless H-SBA crawls 37.1 mm/s against the BH-SBA's 174.4 at 20 kPa: by the
anchored stroke law (`crawl.anchored_gait_speed_m_per_s`) an H-SBA amplitude near 12 deg when
the BH-SBA swings +-60 deg. On the linear face one face bends the H-SBA much further. A friction
torque tau_f in the spine's pin (Fig. S1C; MuJoCo `frictionloss`, `BhsbaParams.
spine_friction_torque_nm`) would give the threshold that asks for: quasi-statically the H-SBA
stops where T_p(p, theta) - dU_actuator/dtheta = tau_f. But the same pin must let the BH-SBA's
face climb the spring's barrier (T_p - dU_total/dtheta >= tau_f all along the climb: Fig. S7's
8 mm at 30 kPa, Movie S2's 6 mm at 20 kPa) and the H-SBA reach its stop at 80 kPa (Movie S2).
Those margins bound tau_f; `bound` gives the largest over the spine couplings beta of the fit.
The same margin bounds any face law g(p) whose torque is lower at 20 kPa than the linear
face's (a pressure threshold): `least_face_scale`. models/bhsba/README.md "Hinge friction".
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from scipy import optimize

from softjump.bhsba import analytic, crawl
from softjump.bhsba.params import BhsbaParams

SNAP_RECORDS = (  # (pretension m, pressure Pa): the BH-SBA swings of seed 002
    (8.0e-3, 30.0e3),  # Fig. S7 caption: 8 mm, all pressurised at 30 kPa
    (6.0e-3, 20.0e3),  # Movie S2: 20 kPa (Fig. S6's 6 mm spring, the tests' swing)
)
H_SBA_STOP_PRESSURE_PA = 80.0e3  # Movie S2: the H-SBA reaches 60 deg at 80 kPa
CRAWL_PRESSURE_PA = 20.0e3  # Movie S4: all crawlers at 20 kPa
SEED_SPEED_RATIO = 37.1 / 174.4  # Movie S4: H-SBA / BH-SBA crawler speed
BH_SBA_AMPLITUDE_RAD = math.radians(60.0)  # the BH-SBA snaps stop to stop
_POINTS = 2001


def _face_nm(p: BhsbaParams, pressure_pa: float, theta: np.ndarray) -> np.ndarray:
    return np.array([float(p.face_torque_nm(pressure_pa, float(t))) for t in theta])


def snap_margin_nm(p: BhsbaParams, pressure_pa: float) -> float:
    """Least T_p(p, theta) - dU_total/dtheta on the climb from -theta_rest to straight (N m):
    the largest hinge friction with which one face still snaps the BH-SBA `p` quasi-statically
    (< 0: it does not snap even frictionless)."""
    climb = np.linspace(-analytic.rest_angle_rad(p), -1e-4, _POINTS)
    return float(np.min(_face_nm(p, pressure_pa, climb) - analytic.joint_torque_nm(p, climb)))


def stop_margin_nm(p: BhsbaParams, pressure_pa: float) -> float:
    """Least T_p - dU_actuator/dtheta from straight to the stop (N m): the largest hinge friction
    with which one face still takes the springless spine `p` to its stop quasi-statically."""
    bend = np.linspace(1e-4, p.stop_angle_rad, _POINTS)
    return float(np.min(_face_nm(p, pressure_pa, bend) - analytic.actuator_torque_nm(p, bend)))


def amplitude_rad(
    p: BhsbaParams, pressure_pa: float, friction_nm: float, face_scale: float = 1.0
) -> float:
    """Quasi-static bend of the springless spine `p` under one face (its torque x `face_scale`)
    against its elasticity and a hinge friction `friction_nm`: the first angle past straight
    where the face no longer beats them (rad; the stop if it never stalls, 0 if it cannot start)."""
    bend = np.linspace(1e-4, p.stop_angle_rad, _POINTS)
    excess = face_scale * _face_nm(p, pressure_pa, bend) - analytic.actuator_torque_nm(p, bend)
    stalled = np.flatnonzero(excess < friction_nm)
    return float(bend[stalled[0]]) if stalled.size else p.stop_angle_rad


def seed_amplitude_rad(leg_length_m: float | None = None) -> float:
    """H-SBA amplitude at which the stroke law gives Movie S4's H-SBA / BH-SBA speed ratio with
    the BH-SBA at +-60 deg (rad)."""
    speed = lambda a: crawl.anchored_gait_speed_m_per_s(a, 1.0, leg_length_m)
    target = SEED_SPEED_RATIO * speed(BH_SBA_AMPLITUDE_RAD)
    return float(optimize.brentq(lambda a: speed(a) - target, 1e-6, BH_SBA_AMPLITUDE_RAD))


def least_face_scale(p: BhsbaParams) -> float:
    """Smallest share of the linear face's 20 kPa torque with which Movie S2's 6 mm BH-SBA
    still snaps (any pressure law below the linear one at 20 kPa, a threshold included)."""
    bh = dataclasses.replace(p, variant="bh-sba", pretension_m=SNAP_RECORDS[1][0])
    climb = np.linspace(-analytic.rest_angle_rad(bh), -1e-4, _POINTS)
    drive = _face_nm(bh, SNAP_RECORDS[1][1], climb)
    return float(np.max(analytic.joint_torque_nm(bh, climb) / drive))


@dataclasses.dataclass(frozen=True)
class FrictionBound:
    """The largest hinge friction seed 002's spine statements allow, and what it leaves."""

    spine_coupling: float  # beta where the bound is largest
    friction_nm: float  # largest tau_f meeting every snap and the H-SBA's stop
    amplitude_rad: float  # H-SBA's quasi-static bend at 20 kPa with it (the seed asks ~12 deg)
    frictionless_amplitude_rad: float  # the same without friction
    needed_friction_nm: float  # tau_f that would stall the H-SBA at `seed_amplitude_rad`
    scaled_face_amplitude_rad: float  # H-SBA bend with the least face that keeps the snap


def bound(couplings: np.ndarray | None = None, p: BhsbaParams | None = None) -> FrictionBound:
    """`FrictionBound` over the spine couplings `couplings` (default: the fit's 0.12-0.16)."""
    base = p or BhsbaParams()
    couplings = np.linspace(0.12, 0.16, 9) if couplings is None else couplings

    def margin(beta: float) -> float:
        snaps = [
            snap_margin_nm(
                dataclasses.replace(base, variant="bh-sba", pretension_m=dx, spine_coupling=beta),
                pressure,
            )
            for dx, pressure in SNAP_RECORDS
        ]
        h = dataclasses.replace(base, variant="h-sba", spine_coupling=beta)
        return min(*snaps, stop_margin_nm(h, H_SBA_STOP_PRESSURE_PA))

    margins = [margin(float(b)) for b in couplings]
    best = int(np.argmax(margins))
    beta, friction = float(couplings[best]), max(margins[best], 0.0)
    h = dataclasses.replace(base, variant="h-sba", spine_coupling=beta)
    seed = seed_amplitude_rad(base.crawler_leg_length_m)
    needed = float(
        _face_nm(h, CRAWL_PRESSURE_PA, np.array([seed]))[0] - analytic.actuator_torque_nm(h, seed)
    )
    return FrictionBound(
        spine_coupling=beta,
        friction_nm=friction,
        amplitude_rad=amplitude_rad(h, CRAWL_PRESSURE_PA, friction),
        frictionless_amplitude_rad=amplitude_rad(h, CRAWL_PRESSURE_PA, 0.0),
        needed_friction_nm=needed,
        scaled_face_amplitude_rad=amplitude_rad(h, CRAWL_PRESSURE_PA, 0.0, least_face_scale(h)),
    )
