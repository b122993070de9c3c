"""The four-chamber PneuNet unit's calibration from softjump.fem (`unit_fem.json`, registered
in `softjump calibrate`): a 2.5D plane-strain section of one unit, with the keys of
`unit_analytic`, kept beside the analytic file the finger loads to show what a FEM reading of
the lost geometry gives (6.7x softer against external moments than the seed's robots need).
Model, sizing and checks: models/fourchamber/README.md, "Calibration: unit_fem.json".
"""

from __future__ import annotations

import dataclasses
import math
import sys
from typing import Any

import numpy as np
from scipy import optimize

from softjump.calibration import files
from softjump.fem import (
    SOLVER_VERSION,  # noqa: F401 (the generator interface: calibration.run reads it)
    beams,
    material,
)
from softjump.fem.material import DEFAULT_BULK_RATIO
from softjump.fem.solver import Solver
from softjump.fourchamber import unit_analytic

GENERATOR = "softjump.fourchamber.unit_fem"
REQUIRED = unit_analytic.REQUIRED
NAME = "unit_fem"  # beside the shipped analytic unit.json (models/fourchamber/README.md)
# The file's notes: a fixed pointer to the derivation (prose there is not data here).
NOTES = "See models/fourchamber/README.md, 'Calibration: unit_fem.json'"
# The FEM reading of the lost section (ASSUMPTIONS, models/fourchamber/README.md): uniform walls
# (seed 001 §3.1 "uniform wall thickness") of the one surviving wall dimension, the 1 mm
# constraint (§4.1); the cross left in the gaps SIZED so the two-chamber bend at 100 kPa is the
# seed's FEM 66 deg (`size_gap_span`; full 16 mm arms give 11 deg). The shipped analytic section
# keeps 1.5 mm walls: in this FEM it reaches at most 55 deg with any cross.
SECTION = dataclasses.replace(
    unit_analytic.DEFAULT_SECTION, wall_thickness_m=1.0e-3, gap_cruciform_span_m=6.91e-3
)
SHIPPED_REFINEMENT = 2  # elements per mm
CHECK_REFINEMENT = 1
CURVE_POINTS = 11
SEED_DUAL_100KPA_RAD = math.radians(66.0)  # seed 001 §2.2 FEM, two chambers, 100 kPa


def inputs(refinement: int) -> dict[str, Any]:
    """What the calibration is computed from (hashed into the file)."""
    return {
        "section": dataclasses.asdict(SECTION),
        "bulk_ratio": DEFAULT_BULK_RATIO,
        "element": "Q9/P0 mixed u-p, plane strain, layered depths, plane-stress webs",
        "elements_per_mm": 1.0 * refinement,
        "curve_points": CURVE_POINTS,
        "single_chamber": "dual FEM curve at p / sqrt(2) (load superposition)",
    }


@dataclasses.dataclass(frozen=True)
class Layout:
    """The unit's longitudinal section as `beams.layered_beam` takes it (SI)."""

    columns_m: list[float]
    rows_m: list[float]
    depth_m: list[list[float]]
    chambers: list[tuple[int, int]]
    cavity_depth_m: float
    thin: list[tuple[int, int]]
    neutral_y_m: float


def layout(section: unit_analytic.PneuNetSection = SECTION) -> Layout:
    """Cells, depths and plane-stress webs of one unit in the dual-chamber bending plane."""
    section.check()
    s = section
    w, tc, tw, cw = s.outer_width_m, s.constraint_thickness_m, s.wall_thickness_m, s.chamber_width_m
    half_gap = 0.5 * s.gap_m
    columns = [
        half_gap,
        s.end_wall_thickness_m,
        s.chamber_length_m,
        s.end_wall_thickness_m,
        half_gap,
    ]
    half_span = 0.5 * s.gap_cruciform_span_m
    beside = tc + 2.0 * tw  # longitudinal arm and side walls beside the chambers
    if half_span <= 0.5 * tc + cw:  # the arm in the gap ends beside the chambers
        inner = half_span - 0.5 * tc
        rows = [tw, cw - inner, inner, tc, inner, cw - inner, tw]
        gap_col = [0.0, 0.0, tc, s.gap_cruciform_span_m, tc, 0.0, 0.0]
        chamber_rows, web_rows = (4, 5), (1, 2, 4, 5)
        gap_web_rows = (2, 4)
    else:  # ... or in the outer walls
        inner = half_span - 0.5 * tc - cw
        rows = [tw - inner, inner, cw, tc, cw, inner, tw - inner]
        gap_col = [0.0, tc, tc, s.gap_cruciform_span_m, tc, tc, 0.0]
        chamber_rows, web_rows = (4,), (2, 4)
        gap_web_rows = (1, 2, 4, 5)
    depth = [
        [gap_col[j], w, beside if j in web_rows else w, w, gap_col[j]] for j in range(len(rows))
    ]
    thin = [(2, j) for j in web_rows] + [(i, j) for j in gap_web_rows for i in (0, 4)]
    chambers = [(2, j) for j in chamber_rows]
    if rows[0] <= 1e-12:  # arms over the full width: no wall-only rows in the gap
        rows, depth = rows[1:-1], depth[1:-1]
        thin = [(i, j - 1) for i, j in thin]
        chambers = [(i, j - 1) for i, j in chambers]
    neutral = 0.5 * sum(rows)
    return Layout(
        columns_m=columns,
        rows_m=rows,
        depth_m=depth,
        chambers=chambers,
        cavity_depth_m=2.0 * cw,
        thin=thin,
        neutral_y_m=neutral,
    )


def beam(refinement: float, section: unit_analytic.PneuNetSection = SECTION):
    """The unit as a `beams.PatternedBeam` (base mid-gap face clamped)."""
    lay = layout(section)
    return beams.layered_beam(
        lay.columns_m,
        lay.rows_m,
        lay.depth_m,
        lay.chambers,
        lay.cavity_depth_m,
        material.yeoh(section.c10_pa, section.c20_pa),
        float(refinement),
        neutral_y_m=lay.neutral_y_m,
        thin=lay.thin,
    )


def chain_beam(refinement: float, n_units: int, section: unit_analytic.PneuNetSection = SECTION):
    """`n_units` units in a row (mid-gap to mid-gap, full gaps between them), all chambers 1+2
    at one pressure: checks that one unit with a clamped and a free mid-gap face bends as a
    unit inside the chain does (seed §3 assumption 4, every unit bends alike)."""
    lay = layout(section)
    c = lay.columns_m
    columns = [c[0]] + (c[1:4] + [c[4] + c[0]]) * (n_units - 1) + c[1:4] + [c[4]]
    depth = [[r[0]] + (r[1:4] + [r[4]]) * (n_units - 1) + r[1:4] + [r[4]] for r in lay.depth_m]
    chambers = [(i + 4 * k, j) for k in range(n_units) for i, j in lay.chambers]
    thin = []
    for i, j in lay.thin:
        if i == 2:  # beside the chambers
            thin += [(2 + 4 * k, j) for k in range(n_units)]
        else:  # in the gaps
            thin += [(4 * k, j) for k in range(n_units + 1)]
    return beams.layered_beam(
        columns,
        lay.rows_m,
        depth,
        chambers,
        lay.cavity_depth_m,
        material.yeoh(section.c10_pa, section.c20_pa),
        float(refinement),
        neutral_y_m=lay.neutral_y_m,
        thin=thin,
    )


def dual_curve(
    refinement: float,
    pressures_pa: np.ndarray,
    section: unit_analytic.PneuNetSection = SECTION,
) -> tuple[np.ndarray, np.ndarray]:
    """FEM unit angle (rad) and blocked moment (N m) of one unit, chambers 1+2 at each pressure."""
    scale = 0.2 * section.c10_pa
    free = beam(refinement, section)
    solver = Solver(free.model, section.unit_length_m, scale)
    states = solver.pressure_states(pressures_pa, what="free four-chamber unit")
    angles = np.array([abs(beams.tip_rotation_rad(free, q.u)) for q in states])
    held = beam(refinement, section)
    held.model.fix(held.tip_nodes, (0,))
    solver = Solver(held.model, section.unit_length_m, scale)
    states = solver.pressure_states(pressures_pa, what="blocked four-chamber unit")
    moments = np.array([abs(beams.blocked_moment(held, solver, q)) for q in states])
    return angles, moments


def wall_stress_pa(
    refinement: float,
    pressure_pa: float = unit_analytic.REFERENCE_PRESSURE_PA,
    section: unit_analytic.PneuNetSection = SECTION,
) -> tuple[float, float]:
    """Mean von Mises stress (Pa) of the free unit's material on the pressurised (chambers 1/2)
    and on the vented side of the transverse arm, end walls included, gaps excluded (the seed's
    §2.2 "average wall stress" of active and passive chambers)."""
    free = beam(refinement, section)
    solver = Solver(free.model, section.unit_length_m, 0.2 * section.c10_pa)
    state = solver.at_pressure(solver.initial(), pressure_pa, what="four-chamber wall stress")
    m = free.model
    s11, s12, _, s22, s33 = np.moveaxis(m.cauchy_stress(state.u), -1, 0)
    vm = np.sqrt(0.5 * ((s11 - s22) ** 2 + (s22 - s33) ** 2 + (s33 - s11) ** 2) + 3.0 * s12**2)
    centre = m.mesh.nodes[m.mesh.elements].mean(axis=1)
    half_gap, arm = 0.5 * section.gap_m, 0.5 * section.constraint_thickness_m
    unit = (centre[:, 0] > half_gap) & (centre[:, 0] < free.length_m - half_gap)
    weight = m.quadrature_weights  # quadrature weights x depth (m^3)

    def mean(mask):
        return float(np.sum(weight[mask] * vm[mask]) / np.sum(weight[mask]))

    y = centre[:, 1] - free.neutral_y_m
    return mean(unit & (y > arm)), mean(unit & (y < -arm))


@dataclasses.dataclass
class Result:
    values: dict[str, float]
    curves: dict[str, dict[str, list[float]]]


def compute(refinement: int = SHIPPED_REFINEMENT) -> Result:
    """FEM free bend and blocked moment of one unit (dual), single by superposition, k."""
    section = SECTION
    section.check()
    pressures = np.linspace(0.0, section.max_pressure_pa, CURVE_POINTS)
    angles, moments = dual_curve(refinement, pressures, section)
    if np.any(np.diff(angles) <= 0.0) or np.any(np.diff(moments) <= 0.0):
        raise files.CalibrationError(
            f"FEM unit curve does not rise strictly with pressure: angles {angles.tolist()!r} rad"
        )
    k = unit_analytic.implied_k(pressures, angles, section)
    p_ref = unit_analytic.REFERENCE_PRESSURE_PA
    active, passive = wall_stress_pa(refinement, p_ref, section)
    # One chamber: the dual curve at p / sqrt(2) (models/fourchamber/README.md, "Calibration:
    # unit_fem.json").
    single = np.interp(pressures / math.sqrt(2.0), pressures, angles)
    single_moment = moments / math.sqrt(2.0)
    s_dual = unit_analytic.driving_moment_per_pa(section, "dual")
    values = {
        **unit_analytic.fem_bend_values(section, k, pressures, single, angles),
        "driving_moment_single_m3": unit_analytic.driving_moment_per_pa(section, "single"),
        "driving_moment_dual_m3": s_dual,
        "blocked_efficiency_dual": float(moments[-1] / (pressures[-1] * s_dual)),
        "active_wall_stress_100kpa_pa": active,
        "passive_wall_stress_100kpa_pa": passive,
        "max_pressure_pa": section.max_pressure_pa,
    }
    curves = unit_analytic.chamber_curves(pressures, (single, single_moment), (angles, moments))
    return Result(values, curves)


def size_gap_span(
    target_rad: float = SEED_DUAL_100KPA_RAD,
    refinement: float = SHIPPED_REFINEMENT,
    bracket_m: tuple[float, float] = (5.0e-3, 10.0e-3),
    xtol_m: float = 1.0e-5,
) -> float:
    """The gap cruciform span at which the FEM's dual bend (n units, 100 kPa) is `target_rad`.

    How `SECTION.gap_cruciform_span_m` was chosen (not run by `calibrate`).
    """
    p = np.array([0.0, 50.0e3, 100.0e3])

    def miss(span):
        section = dataclasses.replace(SECTION, gap_cruciform_span_m=float(span))
        angles, _ = dual_curve(refinement, p, section)
        return section.n_units * angles[-1] - target_rad

    return float(optimize.brentq(miss, *bracket_m, xtol=xtol_m))


def write(
    result: Result | None = None, refinement: int = SHIPPED_REFINEMENT, path=None
) -> files.Calibration:
    """Write `models/fourchamber/calibration/unit_fem.json` (only once the result is complete)."""
    result = result or compute(refinement)
    return files.write_generated(sys.modules[__name__], "fourchamber", result, refinement, path)
