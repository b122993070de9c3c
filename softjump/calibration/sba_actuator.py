"""The BH-SBA soft bending actuator's calibration from softjump.fem (plane-strain section).

Model: the longitudinal section of one SBA (x along the 70 mm length, y through the 14 mm
thickness) in plane strain across the width, Ecoflex-50 Yeoh (seed 002 Table S1:
C10 = 0.019, C20 = 0.0009, C30 = -4.75e-6 MPa), chambers as `sba_analytic.INPUTS` lays them
out (2 mm along the length, 6 mm deep, 2 mm walls, one row per face, centred in each half),
base clamped. Per-unit-depth results are multiplied by the section width b (ASSUMPTION: the
2 mm side walls are left out, i.e. the chambers span the width).
- free_bending: tip rotation against the pressure in one face's chambers (Riks path; it ends
  at max_pressure_pa or at the first limit point, the roof's ballooning instability).
- blocked_torque: the moment that holds the tip face straight (its x displacements held).
- bending_stiffness_n_m2: homogenised EI = M_blocked / kappa_free at small pressure (linear
  range), kappa_free = theta_tip / L; axial_stiffness_n: EA from a small axial stretch.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from softjump.calibration import files, sba_analytic
from softjump.fem import SOLVER_VERSION, material, shapes
from softjump.fem.material import DEFAULT_BULK_RATIO
from softjump.fem.solver import ConvergenceError, Solver

GENERATOR = "softjump.calibration.sba_actuator"
REQUIRED = sba_analytic.REQUIRED
SHIPPED_REFINEMENT = 2
CHECK_REFINEMENT = 1
YEOH_PA = (0.019e6, 0.0009e6, -4.75e-6 * 1e6)  # seed 002 Table S1, Ecoflex-50, MPa -> Pa
GEOMETRY = {
    k: sba_analytic.INPUTS[k]
    for k in (
        "length_m",
        "section_width_m",
        "section_thickness_m",
        "channel_gap_m",
        "channel_depth_m",
        "chamber_wall_m",
        "channel_offset_m",
        "density_kg_per_m3",
        "max_pressure_pa",
    )
}
CURVE_POINTS = 11
SMALL_PRESSURE_PA = 200.0  # linear range for EI
# The map ends where the chambers have ballooned to this many times their volume (the thin roofs
# then bulge into each other; the FEM has no contact).
BALLOON_LIMIT = 3.0


def inputs(refinement: int) -> dict[str, Any]:
    return {
        "geometry": GEOMETRY,
        "yeoh_pa": list(YEOH_PA),
        "bulk_ratio": DEFAULT_BULK_RATIO,
        "element": "Q9/P0 mixed u-p, plane strain",
        "elements_per_mm": 0.5 * refinement,
        "curve_points": CURVE_POINTS,
    }


def _layout():
    g = GEOMETRY
    wall, gap = g["chamber_wall_m"], g["channel_gap_m"]
    n = int((g["length_m"] - wall) // (gap + wall))
    columns = [wall] + [gap, wall] * n
    columns[-1] += g["length_m"] - sum(columns)
    h, depth, e = g["section_thickness_m"], g["channel_depth_m"], g["channel_offset_m"]
    mid = 2 * (e - depth / 2)
    roof = h / 2 - e - depth / 2
    rows = [roof, depth, mid, depth, roof]

    def pattern(inside: str) -> str:
        return "".join(inside if i % 2 else "s" for i in range(len(columns)))

    cells = ["s" * len(columns), pattern("v"), "s" * len(columns), pattern("c"), "s" * len(columns)]
    return columns, rows, cells


def beam(refinement: int) -> shapes.PatternedBeam:
    columns, rows, cells = _layout()
    mat = material.yeoh(*YEOH_PA)
    h = GEOMETRY["section_thickness_m"]
    return shapes.patterned_beam(columns, rows, cells, mat, 0.5 * refinement, neutral_y_m=h / 2)


@dataclasses.dataclass
class Result:
    values: dict[str, float]
    curves: dict[str, dict[str, list[float]]]


def compute(refinement: int = SHIPPED_REFINEMENT) -> Result:
    g = GEOMETRY
    b, L, p_max = g["section_width_m"], g["length_m"], g["max_pressure_pa"]
    # Free bending by Riks until p_max or a pressure limit point.
    free = beam(refinement)
    mu = 2 * YEOH_PA[0]
    s = Solver(free.model, g["section_thickness_m"], mu / 10)

    def stop(path):
        p = path.pressure_pa
        ballooned = path.volume_m3[-1] > BALLOON_LIMIT * s.V0
        return p[-1] >= p_max or (len(p) > 2 and p[-1] < p[-2]) or ballooned

    try:
        path = s.continuation(0.05, stop, ds_max=0.3, max_steps=300)
    except ConvergenceError as err:  # keep the converged part (reported as the map's range)
        if err.path is None or len(err.path.points) < 5:
            raise
        path = err.path
    p_path = path.pressure_pa
    ang = np.array([abs(shapes.tip_rotation_rad(free, q.u)) for q in path.points])
    last = int(np.argmax(p_path))
    p_top = min(float(p_path[last]), p_max)
    pressures = np.linspace(0.0, p_top, CURVE_POINTS)
    angle = np.interp(pressures, p_path[: last + 1], ang[: last + 1])
    small = s.at_pressure(s.initial(), SMALL_PRESSURE_PA, "small-pressure free bending")
    theta_small = abs(shapes.tip_rotation_rad(free, small.u))
    # Blocked: the tip face's x displacements held too.
    blocked = beam(refinement)
    blocked.model.fix(blocked.tip_nodes, (0,))
    sb = Solver(blocked.model, g["section_thickness_m"], mu / 10)
    states = sb.pressure_states(pressures, what="blocked actuator")
    torque = [abs(shapes.blocked_moment(blocked, sb, q)) * b for q in states]
    small_b = sb.at_pressure(sb.initial(), SMALL_PRESSURE_PA, "small-pressure blocked")
    m_small = abs(shapes.blocked_moment(blocked, sb, small_b)) * b
    ei = m_small / (theta_small / L)
    # Axial stiffness: the unpressurised beam stretched by 0.1 % at the tip.
    axial = beam(refinement)
    ea = _axial_stiffness(axial, refinement) * b
    if 20.0e3 > p_top:
        raise files.CalibrationError(
            f"SBA free bending ends at {p_top:.6g} Pa, before 20 kPa: the chambers balloon "
            f"(volume > {BALLOON_LIMIT:g} x) or reach a pressure limit point (tip at "
            f"{np.degrees(angle[-1]):.0f} deg; FEM EI = {ei:.3g} N m^2, EA = {ea:.3g} N)"
        )
    values = {
        "bending_stiffness_n_m2": ei,
        "axial_stiffness_n": ea,
        "length_m": L,
        "section_width_m": b,
        "section_thickness_m": g["section_thickness_m"],
        "mass_per_length_kg_per_m": g["density_kg_per_m3"]
        * _solid_area_fraction()
        * b
        * g["section_thickness_m"],
        "channel_volume_m3": s.V0 * b,
        "free_angle_at_20kpa_rad": float(np.interp(20.0e3, p_path[: last + 1], ang[: last + 1])),
        "max_pressure_pa": p_top,
        "torque_per_pressure_nm_per_pa": m_small / SMALL_PRESSURE_PA,
        "limit_pressure_pa": float(p_path[last]) if p_path[last] < p_max else math.inf,
    }
    if not math.isfinite(values["limit_pressure_pa"]):
        del values["limit_pressure_pa"]
    curves = {
        "free_bending": {"pressure_pa": pressures.tolist(), "angle_rad": angle.tolist()},
        "blocked_torque": {"pressure_pa": pressures.tolist(), "torque_nm": torque},
    }
    return Result(values, curves)


def _solid_area_fraction() -> float:
    columns, rows, cells = _layout()
    total = sum(columns) * sum(rows)
    solid = sum(
        c * r for j, r in enumerate(rows) for i, c in enumerate(columns) if cells[j][i] == "s"
    )
    return solid / total


def _axial_stiffness(axial: shapes.PatternedBeam, refinement: int) -> float:
    """EA per unit depth (N/m) from a 0.1 % tip stretch (reaction / strain)."""
    m = axial.model
    m.fix(axial.tip_nodes, (0,))
    strain = 1e-3
    u = np.zeros(m.n_dof)
    u[2 * axial.tip_nodes] = strain * axial.length_m
    # Linear response: K_ff u_f = -K_fc u_c.
    import scipy.sparse.linalg as spla

    _, K = m.internal(np.zeros(m.n_dof))
    free = m.free
    u[free] = spla.spsolve(K[free][:, free].tocsc(), -(K[free][:, ~free] @ u[~free]))
    force = (K @ u)[2 * axial.tip_nodes].sum()
    return float(force / strain)


def write(
    result: Result | None = None, refinement: int = SHIPPED_REFINEMENT, path=None
) -> files.Calibration:
    result = result or compute(refinement)
    return files.write(
        sba_analytic.ROBOT,
        sba_analytic.NAME,
        source="fem",
        generator=GENERATOR,
        solver_version=SOLVER_VERSION,
        inputs=inputs(refinement),
        values=result.values,
        curves=result.curves,
        notes=__doc__.strip(),
        path=path,
    )


__all__ = ["ConvergenceError", "compute", "inputs", "write"]
