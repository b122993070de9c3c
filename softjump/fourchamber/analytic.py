"""The seed's empirical bending model: unit curves from the Yeoh moment balance, vector superposition.

Seed 001 §3.3 (Eq. 20, lost): the bend of the actuator under any (p1, p2, p3, p4) is the vector
sum of dual-chamber and single-chamber bends. Each term is a vector of length theta_t (the
actuator's central angle, n units) pointing in its bending direction phi. The decomposition
peels adjacent pairs: take the pair of neighbouring chambers with the smallest non-zero common
pressure, make it a dual term at that pressure, subtract, repeat; what remains are single
terms. It reproduces the seed's worked example, (100, 60, 0, 20) kPa = chambers 4+1 at 20 kPa
+ chambers 1+2 at 60 kPa + chamber 1 at 20 kPa, and puts the seed's Fig. 6 cases (P1 = 100,
P4 = 0, P2 = 60-90, P3 = 40-10 kPa) between 45 and 90 deg as its FEM shows. Equal pressures
in opposite chambers alone cancel (pure elongation, no bend); where pairs tie, the tie orders
are averaged (mirror-symmetric pressures bend mirror-symmetrically). The inverse (one step, seed §3):
a direction lies between one dual and one single direction; split the bend vector onto those
two, invert each curve.

Bending direction phi (seed Fig. 7): the direction the tip moves, in the base section plane;
chamber i alone bends at 45 + 90 (i - 1) deg, chambers i and i+1 at 90 i deg (chambers 1 and 2:
90 deg; 4 and 1: 0 deg), matching seed §2.2 (chamber 1: 45 deg; chambers 1+2: 90 deg).
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np

from softjump import validation
from softjump.calibration import CalibrationError
from softjump.fourchamber import unit_analytic
from softjump.fourchamber.params import DEFAULT, ActuatorParams

N_CHAMBERS = 4
_QUARTER = 0.5 * math.pi


@dataclasses.dataclass(frozen=True)
class Bend:
    """Bending direction phi in (-pi, pi] and central angle theta_t >= 0 of the actuator."""

    direction_rad: float
    angle_rad: float

    def vector(self) -> np.ndarray:
        return self.angle_rad * np.array(
            [math.cos(self.direction_rad), math.sin(self.direction_rad)]
        )


@dataclasses.dataclass(frozen=True)
class Component:
    """One term of the superposition: chambers (1-based) inflated together at one pressure."""

    chambers: tuple[int, ...]
    pressure_pa: float

    @property
    def direction_rad(self) -> float:
        return (
            single_direction_rad(self.chambers[0])
            if len(self.chambers) == 1
            else (dual_direction_rad(*self.chambers))
        )


@dataclasses.dataclass(frozen=True)
class UnitCurves:
    """Pressure -> unit bending angle for one and for two adjacent chambers (monotone tables)."""

    pressure_pa: tuple[float, ...]
    single_unit_angle_rad: tuple[float, ...]
    dual_unit_angle_rad: tuple[float, ...]
    n_units: int

    @classmethod
    def from_calibration(cls, calibration, n_units: int) -> UnitCurves:
        """From a `fourchamber/unit` calibration (analytic or FEM): its two curves."""
        single = calibration.curves["single_chamber"]
        dual = calibration.curves["dual_chamber"]
        p_single = np.asarray(single["pressure_pa"])
        p_dual = np.asarray(dual["pressure_pa"])
        for name, table in (("single_chamber", single), ("dual_chamber", dual)):
            if np.any(np.diff(table["pressure_pa"]) <= 0) or np.any(
                np.diff(table["unit_angle_rad"]) <= 0
            ):
                raise CalibrationError(
                    f"{calibration.path or calibration.name}: curve {name!r} must rise strictly "
                    f"with pressure (angles {table['unit_angle_rad']!r})"
                )
        grid = np.union1d(p_single, p_dual)
        return cls(
            pressure_pa=tuple(grid),
            single_unit_angle_rad=tuple(np.interp(grid, p_single, single["unit_angle_rad"])),
            dual_unit_angle_rad=tuple(np.interp(grid, p_dual, dual["unit_angle_rad"])),
            n_units=n_units,
        )

    def angle_rad(self, mode: str, pressure_pa: float) -> float:
        """Actuator angle theta_t = n theta_u for 'single' or 'dual' at `pressure_pa`."""
        return self.n_units * float(np.interp(pressure_pa, self.pressure_pa, self._table(mode)))

    def pressure_pa_for(self, mode: str, angle_rad: float) -> float:
        """Inverse of `angle_rad` (the tables are strictly increasing)."""
        return float(np.interp(angle_rad / self.n_units, self._table(mode), self.pressure_pa))

    def max_angle_rad(self, mode: str) -> float:
        return self.n_units * self._table(mode)[-1]

    def _table(self, mode: str) -> tuple[float, ...]:
        return {"single": self.single_unit_angle_rad, "dual": self.dual_unit_angle_rad}[mode]


@functools.lru_cache(maxsize=16)
def analytic_curves(params: ActuatorParams = DEFAULT, n_points: int = 41) -> UnitCurves:
    """The moment-balance curves for `params` (seed §3.1-3.2), up to max pressure."""
    section = params.section()
    single = unit_analytic.curve(section, "single", n_points)
    dual = unit_analytic.curve(section, "dual", n_points)
    return UnitCurves(
        pressure_pa=tuple(single["pressure_pa"]),
        single_unit_angle_rad=tuple(single["unit_angle_rad"]),
        dual_unit_angle_rad=tuple(dual["unit_angle_rad"]),
        n_units=params.n_units,
    )


def single_direction_rad(chamber: int) -> float:
    """Bending direction of chamber 1..4 inflated alone (45, 135, -135, -45 deg)."""
    return _wrap(math.radians(45.0) + _QUARTER * (chamber - 1))


def dual_direction_rad(first: int, second: int) -> float:
    """Bending direction of two adjacent chambers inflated together (1+2: 90 deg, 4+1: 0)."""
    pair = {frozenset((1, 2)): 1, frozenset((2, 3)): 2, frozenset((3, 4)): 3, frozenset((4, 1)): 0}
    key = frozenset((first, second))
    if key not in pair:
        raise validation.InputError(f"chambers {first} and {second} are not adjacent")
    return _wrap(_QUARTER * pair[key])


def check_pressures(pressures_pa, max_pressure_pa: float) -> np.ndarray:
    """Four finite gauge pressures in [0, max] Pa, else InputError naming the bad one."""
    values = np.asarray(pressures_pa, dtype=float).ravel() if _is_numeric(pressures_pa) else None
    if values is None or values.shape != (N_CHAMBERS,):
        raise validation.InputError(f"need 4 chamber pressures (Pa), got {pressures_pa!r}")
    if np.all(np.isfinite(values)) and values.min() >= 0.0 and values.max() <= max_pressure_pa:
        return values.copy()
    return np.array(
        [
            validation.pressure_pa(p, max_pressure_pa, name=f"pressure of chamber {i + 1}")
            for i, p in enumerate(values)
        ]
    )


def decompose(pressures_pa, params: ActuatorParams = DEFAULT) -> list[Component]:
    """The superposition terms of (p1..p4), by the greedy peel of the module docstring."""
    return _peel(check_pressures(pressures_pa, params.max_pressure_pa))


def _peel(pressures_pa: np.ndarray) -> list[Component]:
    """`decompose` of pressures already checked (finite, >= 0); ties: the lowest chamber first."""
    return _peel_branches(np.array(pressures_pa, dtype=float), first_only=True)[0]


def _peel_branches(residual: np.ndarray, first_only: bool = False) -> list[list[Component]]:
    """Every decomposition the peel can give when pairs tie (one list per tie order)."""
    return _peel_list([float(x) for x in residual], first_only)


def _peel_list(r: list[float], first_only: bool) -> list[list[Component]]:
    # On Python floats: the drives peel every control step, and numpy's per-call cost on four
    # elements is most of it. The same operations in the same order as the array form.
    n = len(r)
    shared = [min(r[i], r[(i + 1) % n]) for i in range(n)]
    live = [i for i in range(n) if shared[i] > 0.0]
    if not live:
        return [[Component((i + 1,), r[i]) for i in range(n) if r[i] > 0]]
    weakest = min(shared[i] for i in live)
    ties = [i for i in live if shared[i] <= weakest * (1.0 + 1e-12)]
    branches = []
    for i in ties[:1] if first_only else ties:
        j = (i + 1) % n
        rest = list(r)
        rest[i] -= weakest
        rest[j] -= weakest
        floor = 1e-9 * weakest
        rest = [0.0 if x < floor else x for x in rest]
        for tail in _peel_list(rest, first_only):
            branches.append([Component((i + 1, j + 1), weakest), *tail])
    return branches


def bend_from_pressures(
    pressures_pa, params: ActuatorParams = DEFAULT, curves: UnitCurves | None = None
) -> Bend:
    """Bending direction and angle of the actuator under chamber pressures (p1..p4) in Pa."""
    checked = check_pressures(pressures_pa, params.max_pressure_pa)
    return bend_of_checked(checked, curves or analytic_curves(params))


def bend_of_checked(pressures_pa: np.ndarray, curves: UnitCurves) -> Bend:
    """`bend_from_pressures` for pressures already checked (the per-step path of the drives).

    Where adjacent pairs tie (e.g. (p, p, p, 0)) the tie orders are averaged, so mirror-symmetric
    pressures give a mirror-symmetric bend.
    """
    branches = _peel_branches(pressures_pa)
    tx = ty = 0.0
    for terms in branches:
        for term in terms:
            mode = "single" if len(term.chambers) == 1 else "dual"
            angle = curves.angle_rad(mode, term.pressure_pa)
            direction = term.direction_rad
            tx += angle * math.cos(direction)
            ty += angle * math.sin(direction)
    tx /= len(branches)
    ty /= len(branches)
    angle = float(np.hypot(tx, ty))
    direction = float(math.atan2(ty, tx)) if angle > 1e-12 else 0.0
    return Bend(direction_rad=_wrap(direction), angle_rad=angle)


def pressures_for_bend(
    direction_rad: float,
    angle_rad: float,
    params: ActuatorParams = DEFAULT,
    curves: UnitCurves | None = None,
) -> np.ndarray:
    """The four chamber pressures (Pa) bending the actuator by angle_rad toward direction_rad.

    At most two adjacent chambers are inflated (one step, seed §3). InputError names the
    reachable range when the angle needs more than `params.max_pressure_pa` in a chamber.
    """
    curves = curves or analytic_curves(params)
    phi = validation.finite("bending direction", direction_rad, "rad")
    theta = validation.non_negative("bending angle", angle_rad, "rad")
    pressures = _split(phi, theta, curves)
    if pressures.max() > params.max_pressure_pa * (1.0 + 1e-9):
        limit = reachable_angle_rad(phi, params, curves)
        raise validation.InputError(
            f"bending angle {theta!r} rad ({math.degrees(theta):.4g} deg) toward "
            f"{math.degrees(phi):.4g} deg is not reachable: this direction reaches 0 to "
            f"{limit:.4f} rad ({math.degrees(limit):.1f} deg) at {params.max_pressure_pa:g} Pa per "
            "chamber"
        )
    return np.minimum(pressures, params.max_pressure_pa)


def reachable_angle_rad(
    direction_rad: float, params: ActuatorParams = DEFAULT, curves: UnitCurves | None = None
) -> float:
    """Largest bending angle toward `direction_rad` with every chamber at most max pressure."""
    curves = curves or analytic_curves(params)
    low, high = 0.0, curves.max_angle_rad("dual") * 1.01
    for _ in range(60):
        mid = 0.5 * (low + high)
        if _split(direction_rad, mid, curves).max() <= params.max_pressure_pa:
            low = mid
        else:
            high = mid
    return low


def _split(phi: float, theta: float, curves: UnitCurves) -> np.ndarray:
    """Pressures putting a dual and a single term along the sector's two edges (may exceed max)."""
    pressures = np.zeros(N_CHAMBERS)
    if theta == 0.0:
        return pressures
    eighth = 0.25 * math.pi
    phi = phi % (2.0 * math.pi)
    sector = min(int(phi // eighth), 7)
    # Sector [45 m, 45 (m+1)] deg: even edge is a dual direction, odd edge a single one.
    dual_edge = eighth * (sector if sector % 2 == 0 else sector + 1)
    single_edge = eighth * (sector + 1 if sector % 2 == 0 else sector)
    basis = np.array(
        [[math.cos(dual_edge), math.cos(single_edge)], [math.sin(dual_edge), math.sin(single_edge)]]
    )
    a_dual, a_single = np.linalg.solve(basis, theta * np.array([math.cos(phi), math.sin(phi)]))
    a_dual, a_single = max(a_dual, 0.0), max(a_single, 0.0)
    single_chamber = round((single_edge - eighth) / _QUARTER) % 4  # 0-based
    pair_index = round(dual_edge / _QUARTER) % 4  # 0: chambers 4+1, 1: 1+2, ...
    pair = ((pair_index - 1) % 4, pair_index % 4)
    partner = pair[0] if pair[1] == single_chamber else pair[1]
    p_dual = _inverse(curves, "dual", a_dual)
    p_single = _inverse(curves, "single", a_single)
    pressures[single_chamber] = p_dual + p_single
    pressures[partner] = p_dual
    return pressures


def _inverse(curves: UnitCurves, mode: str, angle_rad: float) -> float:
    """Pressure for a term angle; beyond the table, linear extrapolation (flags out-of-reach)."""
    if angle_rad <= 0.0:
        return 0.0
    top = curves.max_angle_rad(mode)
    if angle_rad <= top:
        return curves.pressure_pa_for(mode, angle_rad)
    return curves.pressure_pa[-1] * angle_rad / top


def _is_numeric(value) -> bool:
    try:
        np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        return False
    return True


def _wrap(angle_rad: float) -> float:
    """Angle in (-pi, pi]."""
    wrapped = math.atan2(math.sin(angle_rad), math.cos(angle_rad))
    return math.pi if wrapped == -math.pi else wrapped
