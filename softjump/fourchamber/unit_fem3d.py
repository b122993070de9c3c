"""The four-chamber PneuNet unit in 3D (softjump.fem3d): bends, moment-angle map, k. Writes
`models/fourchamber/calibration/unit_fem3d.json` (source "fem"; `softjump calibrate`); model and
mesh: models/fourchamber/README.md, "Calibration: unit_fem3d.json".
"""

from __future__ import annotations

import dataclasses
import math
import sys
from typing import Any

import numpy as np

from softjump.calibration import files
from softjump.fem3d import (
    SOLVER_VERSION,  # noqa: F401 (the generator interface: calibration.run reads it)
    constraints,
    geometry,
    materials,
    solver,
)
from softjump.fem3d.progress import Progress
from softjump.fourchamber import unit_analytic

REQUIRES = "ngsolve"  # softjump.calibration.run skips this file without the fem3d extra
GENERATOR = "softjump.fourchamber.unit_fem3d"
NAME = "unit_fem3d"
# The file's notes: a fixed pointer to its README section (prose there is not data).
NOTES = "See models/fourchamber/README.md, 'Calibration: unit_fem3d.json'"
REQUIRED = unit_analytic.REQUIRED
# Our reading of the lost Table 2 (ASSUMPTIONS, none sized to a result; models/fourchamber/
# README.md "3D FEM reading"): the analytic section's 16 mm square and 1 mm cruciform (seed
# §4.1's 1 mm cavities); uniform 1 mm outer and end walls (seed §3.1 "uniform wall thickness",
# the constraint's 1 mm); pitch l = 6.5 mm (§3.1) = 1 mm end wall + 3 mm chamber + 1 mm end
# wall + 1.5 mm gap; the constraint layer continuous through the gaps (full 16 mm arms: §2
# puts the gaps in the strain layer, "the outer walls", and the cruciform "embedded at the
# centroid" partitions the whole prism).
SECTION = dataclasses.replace(
    unit_analytic.DEFAULT_SECTION, wall_thickness_m=1.0e-3, gap_cruciform_span_m=16.0e-3
)
SHIPPED_REFINEMENT = 1.5  # elements per mm (maxh = 1 mm / refinement); 1 -> 1.5: +0.5 % bend
CHECK_REFINEMENT = 1
CURVE_PRESSURES_PA = tuple(np.linspace(0.0, 100.0e3, 5))  # 25 kPa steps to 100 kPa (§2.2)
SEED_DUAL_100KPA_RAD = math.radians(66.0)  # seed 001 §2.2 FEM, chambers 1 + 2, 100 kPa
SEED_SINGLE_100KPA_RAD = math.radians(50.0)  # seed 001 §2.2 FEM, chamber 1, 100 kPa
MOMENT_FRACTIONS = (0.0, 0.5, 1.0, 1.25)  # held angle / free angle, moment map

# chamber i (1..4) in the quadrant with these signs (unit_analytic._QUADRANT_SIGNS)
_QUADRANTS = ((-1, -1), (1, -1), (1, 1), (-1, 1))
_D, _SX, _SY, _MX, _MY, _TW = range(6)  # the model's global scalars


def inputs(refinement: float = SHIPPED_REFINEMENT) -> dict[str, Any]:
    """Everything the file is computed from (hashed into inputs_sha256)."""
    return {
        "section": dataclasses.asdict(SECTION),
        "bulk_ratio": materials.DEFAULT_BULK_RATIO,
        "element": "P2/P1 mixed u-p tetrahedra (NGSolve), half unit, mid-gap mirror plane",
        "elements_per_mm": refinement,
        "curve_pressures_pa": list(CURVE_PRESSURES_PA),
        "moment_fractions": list(MOMENT_FRACTIONS),
        "plane_penalty_ratio": constraints.PLANE_PENALTY_RATIO,
        "contact_penalty_ratio": constraints.CONTACT_PENALTY_RATIO,
    }


def shape(section: unit_analytic.PneuNetSection = SECTION, half_section: bool = False):
    """OCC solid of the half unit; faces mid, gapface, end, outer, cross_side, chamber_1..4."""
    o = geometry.occ()
    w = 0.5 * section.outer_width_m
    tc = 0.5 * section.constraint_thickness_m
    tw = section.wall_thickness_m
    lc = 0.5 * section.chamber_length_m
    te = section.end_wall_thickness_m
    half = 0.5 * section.unit_length_m
    s = 0.5 * section.gap_cruciform_span_m
    body = o.Box(o.Pnt(-w, -w, 0.0), o.Pnt(w, w, lc + te))
    body.faces.name = "outer"
    body.faces.Min(o.Z).name = "mid"
    body.faces.Max(o.Z).name = "gapface"
    for i, (sx, sy) in enumerate(_QUADRANTS):
        xs = sorted((sx * tc, sx * (w - tw)))
        ys = sorted((sy * tc, sy * (w - tw)))
        chamber = o.Box(o.Pnt(xs[0], ys[0], -1.0), o.Pnt(xs[1], ys[1], lc))
        chamber.faces.name = f"chamber_{i + 1}"
        body = body - chamber
    cross = o.Box(o.Pnt(-s, -tc, lc + te), o.Pnt(s, tc, half)) + o.Box(
        o.Pnt(-tc, -s, lc + te), o.Pnt(tc, s, half)
    )
    cross.faces.name = "cross_side"
    cross.faces.Max(o.Z).name = "end"
    solid = o.Glue([body, cross])
    if half_section:
        solid = geometry.cut_symmetry(solid, "x")
    solid.solids.name = "rubber"
    return solid


def model(
    refinement: float,
    chambers: tuple[int, ...],
    section: unit_analytic.PneuNetSection = SECTION,
) -> solver.Model:
    """The half-unit model with `chambers` pressurised (dual 1+2 uses the x = 0 mirror)."""
    dual = tuple(sorted(chambers)) == (1, 2)
    mesh = geometry.mesh(shape(section, dual), 1.0e-3 / refinement, curve_order=1)
    mat = materials.Yeoh(section.c10_pa, section.c20_pa)
    fixed = {"z": "mid"}
    if dual:
        fixed["x"] = "sym_x"
    walls = "|".join(f"chamber_{c}" for c in chambers)
    m = solver.Model(mesh, {"rubber": mat}, fixed, walls, n_scalars=6)
    mu, length = mat.shear_modulus_pa, section.unit_length_m
    constraints.plane_face(m, "end", _D, _SX, _SY, mu, length)
    constraints.mirror_contact(m, "gapface", _D, _SX, _SY, mu, length)
    constraints.mean_zero(m, "mid", 1, _MY)
    if not dual:
        constraints.mean_zero(m, "mid", 0, _MX)
        constraints.mean_twist_zero(m, "mid", _TW)
    m.set_scalar(_D, 0.5 * section.unit_length_m)
    m.dual = dual
    return m


def _held(m: solver.Model, tilt_held: bool) -> tuple[int, ...]:
    held = [_SX, _MX, _TW] if m.dual else []
    if tilt_held:
        held += [_SX, _SY]
    return tuple(sorted(set(held)))


def unit_angle_rad(m: solver.Model) -> float:
    """theta_u = 2 atan |s| of the current state."""
    return 2.0 * math.atan(math.hypot(m.scalar(_SX), m.scalar(_SY)))


def unit_moment_nm(m: solver.Model) -> float:
    """Moment (N m) the held mid-gap plane carries per unit, whole section.

    Two chambers: the signed moment about x, positive where it holds the bend back (the
    x = 0 half model's s_x is not a freedom and its residual is not a moment). One chamber:
    the magnitude of the moment vector.
    """
    s2 = m.scalar(_SX) ** 2 + m.scalar(_SY) ** 2
    ry = m.reaction("pressure", _SY)
    if m.dual:
        # chambers 1 + 2 (y < 0) tilt the mid-gap plane to s_y < 0, so dPi/ds_y > 0 below the
        # free angle: the moment needed to hold the unit back (negative past the free angle)
        return 2.0 * ry * (1.0 + s2)
    rx = m.reaction("pressure", _SX)
    return math.hypot(rx, ry) * (1.0 + s2)


def pressure_curve(
    refinement: float, chambers: tuple[int, ...], blocked: bool, progress: Progress | None = None
) -> tuple[np.ndarray, np.ndarray, solver.Model]:
    """(unit angle rad or blocked moment N m, pressures Pa, model) along CURVE_PRESSURES_PA."""
    m = model(refinement, chambers)
    held = _held(m, blocked)
    out = [0.0]
    for k, p in enumerate(CURVE_PRESSURES_PA[1:]):
        m.march("pressure", [p], held_scalars=held)
        out.append(unit_moment_nm(m) if blocked else unit_angle_rad(m))
        if progress is not None:
            progress.step(f"{p / 1e3:.1f} kPa")
    return np.array(out), np.array(CURVE_PRESSURES_PA), m


def moment_angle(
    m: solver.Model, free_angle_rad: float, progress: Progress | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Hold the dual unit at fractions of its free angle (current pressure): (theta_u, M)."""
    s_free = m.scalar(_SY)
    held = _held(m, True)
    angles, moments = [], []
    above = sorted(f for f in MOMENT_FRACTIONS if f >= 1.0)
    below = sorted((f for f in MOMENT_FRACTIONS if f < 1.0), reverse=True)
    for f in above + below:
        target = math.tan(0.5 * f * free_angle_rad) * math.copysign(1.0, s_free)
        current = m.scalar(_SY)
        steps = max(1, math.ceil(abs(target - current) / (0.25 * abs(s_free) + 1e-12)))
        for j in range(1, steps + 1):
            m.set_scalar(_SY, current + (target - current) * j / steps)
            m.newton("pressure", held)
        angles.append(unit_angle_rad(m))
        moments.append(unit_moment_nm(m))
        if progress is not None:
            progress.step(f"held {f:.2f} theta_free")
    order = np.argsort(angles)
    return np.array(angles)[order], np.array(moments)[order]


@dataclasses.dataclass
class Result:
    values: dict[str, float]
    curves: dict[str, dict[str, list[float]]]
    n_dof: dict[str, int]


def compute(refinement: float = SHIPPED_REFINEMENT, progress: bool = True) -> Result:
    """Free and blocked curves (one and two chambers), the moment-angle map, k."""
    SECTION.check()
    n_steps = 4 * (len(CURVE_PRESSURES_PA) - 1) + 2 * len(MOMENT_FRACTIONS)
    bar = Progress(n_steps, "four-chamber unit (3D)", progress)
    dual_a, p, m_dual = pressure_curve(refinement, (1, 2), False, bar)
    # moment-angle map at 100 kPa from the free state, then at 50 kPa
    ma_100 = moment_angle(m_dual, float(dual_a[-1]), bar)
    dual_m, _, _ = pressure_curve(refinement, (1, 2), True, bar)
    m50 = model(refinement, (1, 2))
    i50 = int(np.argmin(np.abs(p - 50.0e3)))
    m50.march("pressure", list(p[1 : i50 + 1]), held_scalars=_held(m50, False))
    ma_50 = moment_angle(m50, float(dual_a[i50]), bar)
    single_a, _, m_single = pressure_curve(refinement, (1,), False, bar)
    phi = math.degrees(math.atan2(m_single.scalar(_SY), m_single.scalar(_SX)))
    single_m, _, _ = pressure_curve(refinement, (1,), True, bar)
    bar.close()
    k = unit_analytic.implied_k(p[1:], dual_a[1:], SECTION)
    p_ref = unit_analytic.REFERENCE_PRESSURE_PA
    s_dual = unit_analytic.driving_moment_per_pa(SECTION, "dual")
    k_free = ma_100[1]
    hinge = float(-(np.diff(ma_100[1])[-1]) / np.diff(ma_100[0])[-1]) if len(k_free) > 1 else 0.0
    values = {
        **unit_analytic.fem_bend_values(SECTION, k, p, single_a, dual_a),
        "single_bend_direction_rad": math.radians(abs(phi)),
        "driving_moment_single_m3": unit_analytic.driving_moment_per_pa(SECTION, "single"),
        "driving_moment_dual_m3": s_dual,
        "blocked_moment_dual_100kpa_nm": float(dual_m[-1]),
        "blocked_moment_single_100kpa_nm": float(single_m[-1]),
        "blocked_efficiency_dual": float(dual_m[-1] / (p_ref * s_dual)),
        "hinge_stiffness_dual_100kpa_nm_per_rad": float(dual_m[-1] / dual_a[-1]),
        "tangent_stiffness_at_free_dual_100kpa_nm_per_rad": hinge,
        "max_pressure_pa": SECTION.max_pressure_pa,
    }
    curves = {
        **unit_analytic.chamber_curves(p, (single_a, single_m), (dual_a, dual_m)),
        "moment_angle_dual_100kpa": {
            "unit_angle_rad": ma_100[0].tolist(),
            "moment_nm": ma_100[1].tolist(),
        },
        "moment_angle_dual_50kpa": {
            "unit_angle_rad": ma_50[0].tolist(),
            "moment_nm": ma_50[1].tolist(),
        },
    }
    return Result(values, curves, {"dual": m_dual.n_dof, "single": m_single.n_dof})


def write(result: Result | None = None, refinement: float = SHIPPED_REFINEMENT, path=None):
    """Write unit_fem3d.json (atomically, via softjump.calibration.write)."""
    result = result or compute(refinement)
    return files.write_generated(sys.modules[__name__], "fourchamber", result, refinement, path)
