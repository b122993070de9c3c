"""The four-chamber PneuNet unit's calibration from softjump.fem (seed 001): NOT shipped yet.

Not registered in `softjump calibrate` (`calibration/run.py`): on the section of
`pneunet_analytic.DEFAULT_SECTION` it gives 5.5 deg at 100 kPa (two chambers, 7 units) against
the seed's FEM 66 deg, because that section's full-height cruciform web in the inter-unit gaps
dominates the bending (softjump/fem/README.md "Four-chamber unit"). Run it by hand to study
the section; `write()` would replace `models/fourchamber/calibration/unit.json`.

FEM model ("2.5D" plane strain, our reading of the 3D unit): the longitudinal section of one
unit in the dual-chamber bending plane (phi = 90 deg). From the bending side up: the outer wall
of chambers 3/4, chambers 3/4 (vented), the cruciform's horizontal arm, chambers 1/2
(pressurised), their outer wall; along the axis half a gap, an end wall, the chamber, an end
wall, half a gap. Each cell carries the out-of-plane depth of the material the 3D section has
there: walls, end walls and the horizontal arm span the whole width W; beside the chambers
only the cruciform's vertical arm and the two side walls remain (t_c + 2 t_w); in the gaps
the cruciform alone joins the units (its vertical arm, t_c deep, and its horizontal arm, W
deep). The pressurised cavity is two chambers wide. Every slice is in plane strain (the
seed's own "no deformation across the width", §3). Geometry and Yeoh material (C10 = 0.16,
C20 = 0.02 MPa, seed 001 §2.2) come from `pneunet_analytic.DEFAULT_SECTION`, the actuator's
one source of truth. One end of the unit is clamped; the unit angle is the other end's
rotation; the blocked moment holds that face's axial displacements.
The influence coefficient the FEM implies is the least-squares k of the seed's balance
p S = k M_res(theta_u) (`pneunet_analytic`, dual chamber) over the FEM points, as the seed
fitted k on dual-chamber data (§4.2). The single-chamber (phi = 45 deg) bend is 3D and outside
this 2D model: its curve is the balance with that k (the seed's own procedure) and its blocked
moment p S_single scaled by the FEM's dual-chamber blocked-moment efficiency.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from softjump.calibration import files, pneunet_analytic
from softjump.fem import SOLVER_VERSION, material, shapes
from softjump.fem.material import DEFAULT_BULK_RATIO
from softjump.fem.solver import Solver

GENERATOR = "softjump.calibration.pneunet_unit"
REQUIRED = pneunet_analytic.REQUIRED
SECTION = pneunet_analytic.DEFAULT_SECTION
SHIPPED_REFINEMENT = 2
CHECK_REFINEMENT = 1
CURVE_POINTS = 11


def inputs(refinement: int) -> dict[str, Any]:
    return {
        "section": dataclasses.asdict(SECTION),
        "bulk_ratio": DEFAULT_BULK_RATIO,
        "element": "Q9/P0 mixed u-p, plane strain, layered depths",
        "elements_per_mm": 1.0 * refinement,
        "curve_points": CURVE_POINTS,
    }


def _layout():
    s = SECTION
    W, tc, tw = s.outer_width_m, s.constraint_thickness_m, s.wall_thickness_m
    half_gap = s.gap_m / 2
    columns = [
        half_gap,
        s.end_wall_thickness_m,
        s.chamber_length_m,
        s.end_wall_thickness_m,
        half_gap,
    ]
    rows = [tw, s.chamber_width_m, tc, s.chamber_width_m, tw]
    beside = tc + 2 * tw  # vertical arm and side walls beside the chambers
    depth = [
        [tc, W, W, W, tc],
        [tc, W, beside, W, tc],
        [W, W, W, W, W],
        [tc, W, beside, W, tc],
        [tc, W, W, W, tc],
    ]
    # Thin plates (plane stress): the web and side walls beside the chambers, the web in the gaps.
    thin = [(2, 1), (2, 3)] + [(i, j) for i in (0, 4) for j in (0, 1, 3, 4)]
    return columns, rows, depth, [(2, 3)], 2 * s.chamber_width_m, thin


def beam(refinement: int) -> shapes.PatternedBeam:
    columns, rows, depth, chambers, cavity_depth, thin = _layout()
    mat = material.yeoh(SECTION.c10_pa, SECTION.c20_pa)
    neutral = rows[0] + rows[1] + rows[2] / 2
    return shapes.layered_beam(
        columns,
        rows,
        depth,
        chambers,
        cavity_depth,
        mat,
        1.0 * refinement,
        neutral_y_m=neutral,
        thin=thin,
    )


@dataclasses.dataclass
class Result:
    values: dict[str, float]
    curves: dict[str, dict[str, list[float]]]


def compute(refinement: int = SHIPPED_REFINEMENT) -> Result:
    """FEM free bending and blocked moment of one unit, dual chamber, 0 to 100 kPa."""
    SECTION.check()
    pressures = np.linspace(0.0, SECTION.max_pressure_pa, CURVE_POINTS)
    scale = 2 * SECTION.c10_pa / 10
    free = beam(refinement)
    s = Solver(free.model, SECTION.unit_length_m, scale)
    states = s.pressure_states(pressures, what="free unit")
    angles = np.array([abs(shapes.tip_rotation_rad(free, q.u)) for q in states])
    blocked = beam(refinement)
    blocked.model.fix(blocked.tip_nodes, (0,))
    sb = Solver(blocked.model, SECTION.unit_length_m, scale)
    states = sb.pressure_states(pressures, what="blocked unit")
    moments = np.array([abs(shapes.blocked_moment(blocked, sb, q)) for q in states])
    s_dual = pneunet_analytic.driving_moment_per_pa(SECTION, "dual")
    s_single = pneunet_analytic.driving_moment_per_pa(SECTION, "single")
    m_res = np.array([pneunet_analytic.resisting_moment_nm(SECTION, "dual", a) for a in angles])
    k = float(np.sum(pressures * s_dual * m_res) / np.sum(m_res**2))
    fitted = dataclasses.replace(SECTION, influence_k=k)
    single = np.array(
        [pneunet_analytic.unit_angle_rad(fitted, "single", float(p)) for p in pressures]
    )
    efficiency = moments[1:] / (pressures[1:] * s_dual)
    single_moment = pressures * s_single * np.concatenate([[efficiency[0]], efficiency])
    n = SECTION.n_units
    values = {
        "influence_k": k,
        "n_units": float(n),
        "bend_angle_single_100kpa_rad": n * float(np.interp(100e3, pressures, single)),
        "bend_angle_dual_100kpa_rad": n * float(np.interp(100e3, pressures, angles)),
        "driving_moment_single_m3": s_single,
        "driving_moment_dual_m3": s_dual,
        "blocked_efficiency_dual": float(efficiency[-1]),
        "max_pressure_pa": SECTION.max_pressure_pa,
    }
    curves = {
        "single_chamber": {
            "pressure_pa": pressures.tolist(),
            "unit_angle_rad": single.tolist(),
            "blocked_moment_nm": single_moment.tolist(),
        },
        "dual_chamber": {
            "pressure_pa": pressures.tolist(),
            "unit_angle_rad": angles.tolist(),
            "blocked_moment_nm": moments.tolist(),
        },
    }
    return Result(values, curves)


def write(
    result: Result | None = None, refinement: int = SHIPPED_REFINEMENT, path=None
) -> files.Calibration:
    result = result or compute(refinement)
    return files.write(
        "fourchamber",
        "unit",
        source="fem",
        generator=GENERATOR,
        solver_version=SOLVER_VERSION,
        inputs=inputs(refinement),
        values=result.values,
        curves=result.curves,
        notes=__doc__.strip(),
        path=path,
    )
