"""Choose the inflation that lands the jumper on a pillar top or gets it out of the bottle.

Seed 000 §3.3: search the kinematic model for a jump whose centroid C passes through
(l_p + r_o, h_p + r_o), then inflate at that pressure. Quasi-static inflation is the cheaper
option (a syringe, no regulator), so it is tried first; otherwise the lowest preset pressure
whose trajectory passes the target. Every answer is verified by simulating the jump in the
scene with the obstacle, to rest.
"""

from __future__ import annotations

import dataclasses
import functools

import numpy as np

from softjump import parallel, units, validation
from softjump.jumper.analytic import SnapModel
from softjump.jumper.bottle import Bottle
from softjump.jumper.model import Pillar
from softjump.jumper.params import DEFAULT_PARAMS, JumperParams
from softjump.jumper.search import _BISECTION_STEPS, _bisect, _first_reaching  # noqa: F401
from softjump.jumper.simulate import JumpResult, simulate_jump

_GRID_STEP_PA = 5.0e3  # coarse pressure scan (Pa)
_VERIFY_STEP_PA = 1.0e3  # nudge upward when the verified landing fails (Pa)
_VERIFY_TRIES = 6
_MIN_DISTANCE_M, _MAX_DISTANCE_M = 0.0, 0.5
_MIN_HEIGHT_M, _MAX_HEIGHT_M = 0.005, 0.5
_NECK_MARGIN_M = 0.002  # clearance kept between the robot and the neck (m)
# At rest on the top: C higher than a quarter of the tube height above the top face (upright C
# sits h_o/2 above it, a tilted robot lower; on the floor beside the pillar it is far below).
_ON_TOP_CENTROID_FRACTION = 0.25
_OUTSIDE_MAX_HEIGHT_M = 0.05  # at rest outside the bottle means on the floor: C below this (m)


@dataclasses.dataclass(frozen=True)
class Design:
    """A designed inflation and its verification."""

    target: str
    mode: str
    pressure_pa: float
    verified: bool
    jump: JumpResult
    start_x_m: float = 0.0

    def summary(self) -> dict:
        rest = self.jump.rest_point_m
        return {
            "target": self.target,
            "mode": self.mode,
            "pressure_pa": self.pressure_pa,
            "start_x_m": self.start_x_m,
            "verified": self.verified,
            "landing_x_m": float(self.jump.landing_point_m[0]),
            "landing_z_m": float(self.jump.landing_point_m[2]),
            "rest_x_m": None if rest is None else float(rest[0]),
            "rest_z_m": None if rest is None else float(rest[2]),
            "launch_angle_rad": self.jump.launch_angle_rad,
            "apex_height_m": self.jump.apex_height_m,
        }


def _height_at(result: JumpResult, x_m: float, ascending: bool | None = None) -> float:
    """Height of C when its flight passes x_m (-inf if it never gets there)."""
    _, c = result.flight()
    x, z = c[:, 0], c[:, 2]
    if not result.jumped or x.max() < x_m:
        return -np.inf
    apex = int(np.argmax(z))
    xs, zs = (x[: apex + 1], z[: apex + 1]) if ascending else (x, z)
    if ascending is False:
        xs, zs = x[apex:], z[apex:]
    if xs.size < 2 or xs.max() < x_m or xs.min() > x_m:
        return -np.inf
    order = np.argsort(xs)
    return float(np.interp(x_m, xs[order], zs[order]))


def on_pillar_top(result: JumpResult, pillar: Pillar, p: JumperParams) -> bool:
    """At rest with C above the top face, within its extent."""
    rest = result.rest_point_m
    if rest is None:
        return False
    above = rest[2] > pillar.height_m + _ON_TOP_CENTROID_FRACTION * p.tube_height_m
    within = pillar.distance_m <= rest[0] <= pillar.distance_m + pillar.width_m
    return bool(above and within)


def _mm(length_m: float) -> str:
    return f"{units.m_to_mm(length_m):.4g} mm"


def _kpa(pressure_pa: float) -> str:
    return f"{units.pa_to_kpa(pressure_pa):.4g} kPa"


def design_pillar(
    distance_m: float,
    height_m: float,
    *,
    params: JumperParams = DEFAULT_PARAMS,
    snap: SnapModel | None = None,
) -> Design:
    """The cheapest inflation that lands the jumper on the pillar (l_p, h_p); InputError if none.

    Deterministic, so results are cached: the demo and the pillar policy ask the same question.
    """
    validation.in_range("pillar distance", distance_m, _MIN_DISTANCE_M, _MAX_DISTANCE_M, "m")
    validation.in_range("pillar height", height_m, _MIN_HEIGHT_M, _MAX_HEIGHT_M, "m")
    return _design_pillar(float(distance_m), float(height_m), params, snap or SnapModel.load())


@functools.lru_cache(maxsize=64)
def _design_pillar(
    distance_m: float, height_m: float, params: JumperParams, snap: SnapModel
) -> Design:
    pillar = Pillar(distance_m, height_m)
    x_t, z_t = pillar.target_point_m

    def verify(mode: str, pressure_pa: float | None) -> JumpResult:
        return simulate_jump(
            pressure_pa, mode=mode, params=params, snap=snap, pillar=pillar, until="rest"
        )

    # The quasi-static verification at low priority, started with the bisection's verifying
    # round: the scan and the bisection keep both cores, and it fills the one that the midpoints
    # leave idle while the (longer) verification runs.
    quasi_run = parallel.Deferred(lambda: verify("quasi_static", None), background=True)

    def miss(pressure_pa: float) -> float:
        # The flight only up to its first sample past x_t: the same height at x_t as the whole
        # flight's (C's x grows through a flight), for about half the physics.
        flat = simulate_jump(pressure_pa, params=params, snap=snap, until="x", until_x_m=x_t)
        return _height_at(flat, x_t) - z_t

    def quasi_lands() -> Design | None:
        """The serial search's first answer: the quasi-static jump, where it lands on the top."""
        quasi = quasi_run.result()
        if on_pillar_top(quasi, pillar, params):
            return Design("pillar", "quasi_static", snap.snap_pressure_pa, True, quasi)
        return None

    grid = np.arange(snap.snap_pressure_pa, params.max_pressure_pa + 1.0, _GRID_STEP_PA)
    grid[-1] = min(grid[-1], params.max_pressure_pa)
    try:
        low, high, misses = _first_reaching(miss, grid)
    except Exception:  # the quasi-static answer first, as in the serial search
        if (design := quasi_lands()) is None:
            raise
        return design
    if high is None:
        if (design := quasi_lands()) is not None:
            return design
        raise validation.InputError(
            f"pillar at distance {_mm(distance_m)}, height {_mm(height_m)} is out of reach: no "
            f"pressure up to {_kpa(params.max_pressure_pa)} lifts C through "
            f"({_mm(x_t)}, {_mm(z_t)})"
        )

    # The serial search verified the quasi-static jump first: its answer, if it lands, is
    # taken at the end, whatever the preset search found beside it.
    # The jump through the target lies between low and high, where the scan's misses cross
    # zero: guess its pressure, run the seven bisection midpoints that lead there and the
    # verification at the bisection's answer side by side, keep what the signs confirm.
    def verify_at(pressure_pa: float) -> JumpResult:
        return verify("preset", min(pressure_pa, params.max_pressure_pa))

    verified = None
    try:
        if low is None:  # the first grid pressure reaches the target: no bisection
            quasi_run.start()  # beside the verification at that pressure
            verified = verify_at(high)
        else:
            low, high, verified = _bisect(miss, low, high, misses, verify_at, quasi_run.start)
    except Exception:  # the quasi-static answer first, as in the serial search
        if quasi_lands() is None:
            raise
    if (design := quasi_lands()) is not None:
        return design
    for k in range(_VERIFY_TRIES):
        pressure = min(high + k * _VERIFY_STEP_PA, params.max_pressure_pa)
        result = verified if k == 0 and verified is not None else verify("preset", pressure)
        if on_pillar_top(result, pillar, params):
            return Design("pillar", "preset", pressure, True, result)
    rest = result.rest_point_m
    where = "never rests" if rest is None else f"rests at x {_mm(rest[0])}, z {_mm(rest[2])}"
    raise validation.InputError(
        f"pillar at distance {_mm(distance_m)}, height {_mm(height_m)}: the jump through the "
        f"target at {_kpa(high)} does not come to rest on the {_mm(pillar.width_m)} top in "
        f"simulation (it {where}); no pressure in the supported range lands there"
    )


def escape_start_x(result: JumpResult, bottle: Bottle, p: JumperParams) -> float | None:
    """Start offset from the bottle axis that threads the neck, or None if this jump cannot."""
    if not result.jumped:
        return None
    clearance = p.tube_outer_radius_m + _NECK_MARGIN_M
    if result.apex_height_m < bottle.depth_m + clearance:
        return None
    _, c = result.flight()
    apex = int(np.argmax(c[:, 2]))
    rise = c[: apex + 1]
    x_rel = rise[:, 0] - result.start_point_m[0]
    band = (rise[:, 2] >= bottle.neck_bottom_m) & (rise[:, 2] <= bottle.depth_m + clearance)
    if not band.any():
        return None
    x_lo, x_hi = x_rel[band].min(), x_rel[band].max()
    half_gap = bottle.neck_radius_m - clearance
    if x_hi - x_lo > 2.0 * half_gap:
        return None  # drifts sideways too much to pass the neck
    start = -0.5 * (x_lo + x_hi)
    if abs(start) > bottle.body_radius_m - clearance:
        return None  # would have to start outside the bottle's floor
    # The shoulder leans in: check the rise through it stays inside the cone.
    for r_z in zip(x_rel + start, rise[:, 2]):
        x, z = r_z
        if bottle.shoulder_bottom_m <= z <= bottle.neck_bottom_m:
            frac = (z - bottle.shoulder_bottom_m) / bottle.shoulder_height_m
            radius = bottle.body_radius_m + frac * (bottle.neck_radius_m - bottle.body_radius_m)
            if abs(x) > radius - clearance:
                return None
    return float(start)


def escaped(result: JumpResult, bottle: Bottle, p: JumperParams) -> bool:
    """At rest outside the bottle wall."""
    rest = result.rest_point_m
    if rest is None:
        return False
    outside = bottle.body_radius_m + bottle.wall_thickness_m + p.tube_outer_radius_m
    return bool(np.hypot(rest[0], rest[1]) > outside and rest[2] < _OUTSIDE_MAX_HEIGHT_M)


def design_bottle(
    bottle: Bottle | None = None,
    *,
    params: JumperParams = DEFAULT_PARAMS,
    snap: SnapModel | None = None,
) -> Design:
    """The cheapest inflation (and start spot on the floor) that jumps out through the neck."""
    bottle = bottle or Bottle()
    snap = snap or SnapModel.load()
    candidates = [("quasi_static", None)] + [
        ("preset", float(p))
        for p in np.arange(snap.snap_pressure_pa, params.max_pressure_pa + 1.0, _GRID_STEP_PA)
    ]

    def flat(candidate):  # the flight up to past its apex: all `escape_start_x` reads
        return simulate_jump(
            candidate[1], mode=candidate[0], params=params, snap=snap, until="apex"
        )

    for mode, pressure, start in _starts_in_order(flat, candidates, bottle, params):
        result = simulate_jump(
            pressure,
            mode=mode,
            params=params,
            snap=snap,
            bottle=bottle,
            start_x_m=start,
            until="rest",
        )
        if escaped(result, bottle, params):
            used = snap.snap_pressure_pa if pressure is None else pressure
            return Design("bottle", mode, used, True, result, start_x_m=start)
    raise validation.InputError(
        f"no inflation up to {params.max_pressure_pa:g} Pa gets the jumper out of the bottle "
        f"(depth {bottle.depth_m:g} m, opening {bottle.opening_diameter_m:g} m)"
    )


def _starts_in_order(flat, candidates, bottle: Bottle, p: JumperParams):
    """(mode, pressure, start) of each candidate whose flat jump threads the neck, in order;
    the flat jumps run in batches of one per core, a batch only when the last is used up."""
    batch = parallel.default_workers()
    for first in range(0, len(candidates), batch):
        chunk = candidates[first : first + batch]
        for (mode, pressure), result in zip(chunk, parallel.map_ordered(flat, chunk)):
            start = escape_start_x(result, bottle, p)
            if start is not None:
                yield mode, pressure, start


def _outer_radius_m(bottle: Bottle, z_m: float) -> float:
    """Outer radius of the bottle's wall at height z_m (0 above the rim)."""
    if z_m > bottle.depth_m:
        return 0.0
    r, z = bottle.inner_profile().T
    return float(np.interp(z_m, z, r)) + bottle.wall_thickness_m


def enter_start_x(result: JumpResult, bottle: Bottle, p: JumperParams) -> float | None:
    """Start offset (negative: outside, behind the bottle) from which this flat jump's descent
    threads the neck while its rise clears the wall; None if it cannot."""
    if not result.jumped:
        return None
    clearance = p.tube_outer_radius_m + _NECK_MARGIN_M
    if result.apex_height_m < bottle.depth_m + clearance:
        return None
    _, c = result.flight()
    apex = int(np.argmax(c[:, 2]))
    x_rel = c[:, 0] - result.start_point_m[0]
    fall = slice(apex, None)
    z_fall, x_fall = c[fall, 2], x_rel[fall]
    band = (z_fall >= bottle.neck_bottom_m) & (z_fall <= bottle.depth_m + clearance)
    if not band.any() or z_fall[-1] > bottle.neck_bottom_m:
        return None
    x_lo, x_hi = x_fall[band].min(), x_fall[band].max()
    if x_hi - x_lo > 2.0 * (bottle.neck_radius_m - clearance):
        return None  # falls too slantwise to pass the neck
    start = -0.5 * (x_lo + x_hi)
    if start > -(bottle.body_radius_m + bottle.wall_thickness_m + clearance):
        return None  # the start would be inside the bottle's footprint
    for x, z in zip(x_rel[: apex + 1] + start, c[: apex + 1, 2]):  # the rise clears the wall
        if abs(x) < _outer_radius_m(bottle, z) + clearance:
            return None
    return float(start)


def inside(result: JumpResult, bottle: Bottle) -> bool:
    """At rest on the bottle's floor, inside its body."""
    rest = result.rest_point_m
    if rest is None:
        return False
    return bool(
        np.hypot(rest[0], rest[1]) < bottle.body_radius_m and rest[2] < _OUTSIDE_MAX_HEIGHT_M
    )


def design_bottle_into(
    bottle: Bottle | None = None,
    *,
    params: JumperParams = DEFAULT_PARAMS,
    snap: SnapModel | None = None,
) -> Design:
    """The cheapest preset pressure (and start spot outside) that lands the jumper inside."""
    return _design_bottle_into(bottle or Bottle(), params, snap or SnapModel.load())


@functools.lru_cache(maxsize=4)
def _design_bottle_into(bottle: Bottle, params: JumperParams, snap: SnapModel) -> Design:
    pressures = np.arange(snap.snap_pressure_pa, params.max_pressure_pa + 1.0, _GRID_STEP_PA)
    for pressure in pressures:
        flat = simulate_jump(float(pressure), params=params, snap=snap)
        start = enter_start_x(flat, bottle, params)
        if start is None:
            continue
        result = simulate_jump(
            float(pressure),
            params=params,
            snap=snap,
            bottle=bottle,
            start_x_m=start,
            until="rest",
            max_time_s=2.0,
        )
        if inside(result, bottle):
            return Design("bottle_into", "preset", float(pressure), True, result, start_x_m=start)
    raise validation.InputError(
        f"no preset pressure up to {_kpa(params.max_pressure_pa)} lands the jumper inside the "
        f"bottle (depth {_mm(bottle.depth_m)}, opening {_mm(bottle.opening_diameter_m)})"
    )


@functools.lru_cache(maxsize=1)
def escape_table() -> tuple[np.ndarray, np.ndarray]:
    """(pressure_pa, start_x_m) for the preset pressures whose flat jump can thread the neck."""
    params, bottle = JumperParams(), Bottle()
    snap = SnapModel.load()
    rows = []
    for pressure in np.arange(snap.snap_pressure_pa, params.max_pressure_pa + 1.0, 5.0e3):
        start = escape_start_x(simulate_jump(float(pressure), snap=snap), bottle, params)
        if start is not None:
            rows.append((float(pressure), start))
    if not rows:
        return np.array([params.max_pressure_pa]), np.array([0.0])
    table = np.array(rows)
    order = np.argsort(table[:, 1])[::-1]  # start offsets descending for np.interp on reversed
    return table[order, 0], table[order, 1]
