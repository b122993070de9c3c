"""Design the BH-SBA's spring pretension for a rest angle or a snap pressure, verified in MuJoCo.

The forward models are the seed's energy model (S-2, S-3: the rest angle grows with Delta x_I)
and the quasi-static snap through the calibrated map (`analytic.snap_pressure_pa`, or the
standing crawler's `simulate.crawler_snap_pressure_pa`); both rise monotonically with the
pretension, so each inverse is one bracketed root. The design is then checked in simulation:
the swing rig settles at the designed rest angle, and the flow-limited swing snaps just above
the designed pressure and not just below it.
"""

from __future__ import annotations

import dataclasses
import math

from scipy import optimize

from softjump import validation
from softjump.bhsba import analytic, simulate
from softjump.bhsba.params import BhsbaParams

SNAP_MARGIN = 0.05  # the verification swings at (1 -+ 5 %) of the designed snap pressure
REST_TOLERANCE_RAD = math.radians(0.5)  # the rig must settle this close to S-3's rest angle
# The standing crawler is checked in its gait at Movie S6's 2.63 Hz, at 0.95x and 1.2x of the
# designed pressure: the fill's dynamics need a wider margin above (tests/test_bhsba_locomotion).
CRAWLER_BELOW, CRAWLER_ABOVE, _CRAWLER_HZ, _CRAWLER_S = 0.95, 1.2, 2.63, 1.2
_SCAN = 40  # pretensions scanned to find the rising branch of the snap pressure


@dataclasses.dataclass(frozen=True)
class PretensionDesign:
    """A designed Delta x_I and what the models say about it."""

    target: str  # "rest_angle" or "snap_pressure" (or "crawler_snap_pressure")
    pretension_m: float
    rest_angle_rad: float  # S-3's theta_eq, capped at the stop
    energy_barrier_j: float  # S-4
    snap_pressure_pa: float  # quasi-static, swing rig
    crawler_snap_pressure_pa: float  # quasi-static, standing crawler (its weight added)
    simulated_rest_angle_rad: float  # the swing rig released near the planar state
    snaps_above: bool | None  # rig: the swing at 1.05x the target pressure snaps; crawler: the
    # 2.63 Hz gait at 1.2x passes the planar state
    snaps_below: bool | None  # ... at 0.95x
    verified: bool


def _with(p: BhsbaParams, pretension_m: float) -> BhsbaParams:
    return dataclasses.replace(p, pretension_m=pretension_m)


def _bracket(p: BhsbaParams) -> tuple[float, float]:
    low = analytic.critical_pretension_m(p) * (1.0 + 1e-6)
    return low, p.anchor_distance_m * (1.0 - 1e-6)


def pretension_for_rest_angle_m(theta_rad: float, p: BhsbaParams | None = None) -> float:
    """Delta x_I whose rest state sits at `theta_rad` (S-3); at the stop angle, the smallest
    pretension that locks the spine there (seed 002 Fig. S7's "same lock angle")."""
    p = p or BhsbaParams()
    validation.in_range("rest angle", theta_rad, 1e-3, p.stop_angle_rad, "rad")
    low, high = _bracket(p)

    def residual(dx: float) -> float:
        return analytic.equilibrium_angle_rad(_with(p, dx)) - theta_rad

    if residual(high) < 0.0:
        raise validation.InputError(
            f"no pretension below L_1 = {p.anchor_distance_m * 1e3:g} mm rests the spine at "
            f"{math.degrees(theta_rad):g} deg"
        )
    return float(optimize.brentq(residual, low, high, xtol=1e-10))


def pretension_for_snap_pressure_m(
    pressure_pa: float, p: BhsbaParams | None = None, crawler: bool = False
) -> float:
    """The largest Delta x_I whose quasi-static snap needs no more than `pressure_pa` (swing
    rig, or the standing crawler with `crawler`, whose weight makes weak springs need more too:
    the root on the branch that rises with the pretension); InputError if none does."""
    p = p or BhsbaParams()
    validation.pressure_pa(pressure_pa, p.actuator.max_pressure_pa)
    snap = simulate.crawler_snap_pressure_pa if crawler else analytic.snap_pressure_pa
    low, high = _bracket(p)
    grid = [low + (high - low) * i / _SCAN for i in range(_SCAN + 1)]
    need = [snap(_with(p, dx)) for dx in grid]
    best = min(range(len(grid)), key=lambda i: need[i])
    if need[best] > pressure_pa:
        raise validation.InputError(
            f"snap pressure {pressure_pa / 1e3:g} kPa is below the least any pretension needs, "
            f"{need[best] / 1e3:.3g} kPa"
        )
    above = [i for i in range(best, len(grid)) if need[i] > pressure_pa]
    if not above:
        raise validation.InputError(
            f"snap pressure {pressure_pa / 1e3:g} kPa: every pretension up to L_1 snaps below it"
        )
    lo, hi = grid[above[0] - 1], grid[above[0]]
    if not math.isfinite(need[above[0]]):  # beyond the map: pull the bracket's top inside it
        while not math.isfinite(snap(_with(p, hi))) and hi - lo > 1e-9:
            hi = 0.5 * (lo + hi)
    return float(optimize.brentq(lambda dx: snap(_with(p, dx)) - pressure_pa, lo, hi, xtol=1e-7))


def _verify(p: BhsbaParams, target: str, pressure_pa: float | None) -> PretensionDesign:
    rest = analytic.rest_angle_rad(p)
    settled = simulate.settle(p, 0.02, duration_s=1.0)
    above = below = None
    if pressure_pa is not None and target == "snap_pressure":
        above = simulate.swing(params=p, pressure_pa=(1.0 + SNAP_MARGIN) * pressure_pa).snapped
        below = simulate.swing(params=p, pressure_pa=(1.0 - SNAP_MARGIN) * pressure_pa).snapped
    elif pressure_pa is not None:

        def gait_snaps(factor: float) -> bool:
            top = p.actuator.max_pressure_pa
            run = simulate.crawl(
                params=p,
                pressure_pa=min(factor * pressure_pa, top),
                frequency_hz=_CRAWLER_HZ,
                duration_s=_CRAWLER_S,
            )
            return run.peak_angle_rad > 0.0

        above, below = gait_snaps(CRAWLER_ABOVE), gait_snaps(CRAWLER_BELOW)
    rest_ok = abs(settled - rest) < REST_TOLERANCE_RAD
    snap_ok = above is None or (above and not below)
    return PretensionDesign(
        target=target,
        pretension_m=p.pretension_m,
        rest_angle_rad=rest,
        energy_barrier_j=analytic.energy_barrier_j(p),
        snap_pressure_pa=analytic.snap_pressure_pa(p),
        crawler_snap_pressure_pa=simulate.crawler_snap_pressure_pa(p),
        simulated_rest_angle_rad=settled,
        snaps_above=above,
        snaps_below=below,
        verified=bool(rest_ok and snap_ok),
    )


def design_rest_angle(theta_rad: float, p: BhsbaParams | None = None) -> PretensionDesign:
    """The pretension for a rest angle, with its barrier and snap pressures, checked in MuJoCo."""
    p = p or BhsbaParams()
    return _verify(_with(p, pretension_for_rest_angle_m(theta_rad, p)), "rest_angle", None)


def design_snap_pressure(
    pressure_pa: float, p: BhsbaParams | None = None, crawler: bool = False
) -> PretensionDesign:
    """The pretension that snaps (swing rig, or standing crawler) at `pressure_pa`, checked in
    MuJoCo: the rig's swing at +-5 % of the pressure, the crawler's 2.63 Hz gait at 0.95x / 1.2x."""
    p = p or BhsbaParams()
    dx = pretension_for_snap_pressure_m(pressure_pa, p, crawler)
    target = "crawler_snap_pressure" if crawler else "snap_pressure"
    return _verify(_with(p, dx), target, pressure_pa)
