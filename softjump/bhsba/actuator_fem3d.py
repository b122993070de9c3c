"""The BH-SBA's soft bending actuator in 3D (softjump.fem3d): pressure-angle map, chord squeeze.
Writes `models/bhsba/calibration/sba_fem3d.json` (source "fem"; `softjump calibrate`); model and
mesh: models/bhsba/README.md, "Calibration: sba_fem3d.json".
"""

from __future__ import annotations

import dataclasses
import math
import sys
from typing import Any

import numpy as np

from softjump.bhsba import actuator_analytic
from softjump.calibration import files
from softjump.fem3d import (
    SOLVER_VERSION,  # noqa: F401 (the generator interface: calibration.run reads it)
    constraints,
    geometry,
    materials,
    solver,
)
from softjump.fem3d.progress import Progress

REQUIRES = "ngsolve"  # softjump.calibration.run skips this file without the fem3d extra
GENERATOR = "softjump.bhsba.actuator_fem3d"
NAME = "sba_fem3d"
# The file's notes: a fixed pointer to its README section (prose there is not data).
NOTES = "See models/bhsba/README.md, 'Calibration: sba_fem3d.json'"
MATERIAL = materials.Yeoh(0.019e6, 0.0009e6, -4.75e-6 * 1e6)  # Ecoflex-50, seed 002 §5 (Pa)
SHIPPED_REFINEMENT = 1.0  # elements per mm (maxh = 1 mm / refinement)
CHECK_REFINEMENT = 0.75
# 4 kPa steps toward the swimmer's 160 kPa; the sweep stops at the first failure (the chambers
# balloon near 20 kPa in this reading, softjump/fem/README.md "3D FEM")
FREE_PRESSURES_PA = tuple(np.arange(0.0, 160.0e3 + 1.0, 4.0e3))
MAP_PRESSURES_PA = (4.0e3, 8.0e3, 12.0e3)
MAP_ANGLES_RAD = tuple(math.radians(a) for a in (-60.0, -30.0, 0.0, 30.0, 60.0))
SEED_PRESSURES_PA = (80.0e3, 90.0e3, 160.0e3)  # H-SBA swing, gripper, swimmer (seed 002)
REQUIRED = ("free_angle_at_8kpa_rad", "free_angle_at_16kpa_rad", "blocked_torque_at_8kpa_nm")
_D, _SX, _SY, _MY = range(4)


def geometry_inputs() -> dict[str, float]:
    """The section dimensions used (m), from actuator_analytic.INPUTS."""
    return {k: actuator_analytic.INPUTS[k] for k in actuator_analytic.SECTION_KEYS}


def inputs(refinement: float = SHIPPED_REFINEMENT) -> dict[str, Any]:
    """Everything the file is computed from (hashed into inputs_sha256)."""
    return {
        "section": geometry_inputs(),
        "material": dataclasses.asdict(MATERIAL),
        "element": "P2/P1 mixed u-p tetrahedra (NGSolve), half pitch x half width, mirror planes",
        "elements_per_mm": refinement,
        "free_pressures_pa": list(FREE_PRESSURES_PA),
        "map_pressures_pa": list(MAP_PRESSURES_PA),
        "map_angles_rad": list(MAP_ANGLES_RAD),
        "plane_penalty_ratio": constraints.PLANE_PENALTY_RATIO,
    }


def half_pitches() -> float:
    """N: half pitches along the chambered length (62 mm / 4 mm)."""
    g = geometry_inputs()
    pitch = 2.0 * (g["channel_gap_m"] + g["chamber_wall_m"])
    return (g["length_m"] - 2.0 * g["end_wall_m"] - g["chamber_wall_m"] + g["channel_gap_m"]) / (
        0.5 * pitch
    )


def shape():
    """Half pitch, half width: faces mid (z = 0), end (z = pitch / 2), sym_x, chamber_a/b."""
    o = geometry.occ()
    g = geometry_inputs()
    w, h = 0.5 * g["section_width_m"], 0.5 * g["section_thickness_m"]
    half = 0.5 * (g["channel_gap_m"] + g["chamber_wall_m"])
    gap, depth, roof, side = g["channel_gap_m"], g["channel_depth_m"], g["roof_m"], g["side_wall_m"]
    body = o.Box(o.Pnt(-w, -h, 0.0), o.Pnt(w, h, half))
    body.faces.name = "outer"
    body.faces.Min(o.Z).name = "mid"
    body.faces.Max(o.Z).name = "end"
    a = o.Box(o.Pnt(-(w - side), h - roof - depth, -1.0), o.Pnt(w - side, h - roof, 0.5 * gap))
    a.faces.name = "chamber_a"
    b = o.Box(
        o.Pnt(-(w - side), -(h - roof), half - 0.5 * gap),
        o.Pnt(w - side, -(h - roof - depth), half + 1.0),
    )
    b.faces.name = "chamber_b"
    solid = geometry.cut_symmetry(body - a - b, "x")
    solid.solids.name = "rubber"
    return solid


def model(refinement: float) -> solver.Model:
    """Face A pressurised; mid held in z, end held plane, x = 0 mirror, mean u_y held."""
    mesh = geometry.mesh(shape(), 1.0e-3 / refinement, curve_order=1)
    m = solver.Model(mesh, {"rubber": MATERIAL}, {"z": "mid", "x": "sym_x"}, "chamber_a", 4)
    g = geometry_inputs()
    constraints.plane_face(m, "end", _D, _SX, _SY, MATERIAL.shear_modulus_pa, g["length_m"])
    constraints.mean_zero(m, "mid", 1, _MY)
    m.half_length = 0.5 * (g["channel_gap_m"] + g["chamber_wall_m"])
    m.set_scalar(_D, m.half_length)
    return m


def bend_angle_rad(m: solver.Model) -> float:
    """Actuator bend theta = -N atan(s_y) (rad). Sign convention of this file: face A's
    pressure bends the actuator to negative theta, and the map's angles use the same axis."""
    return -half_pitches() * math.atan(m.scalar(_SY))


def torque_nm(m: solver.Model) -> float:
    """T = dPi / d theta per actuator (N m) at a held tilt, the moment holding it there
    (same axis as `bend_angle_rad`: negative where face A's pressure drives the bend)."""
    s = m.scalar(_SY)
    return 2.0 * m.reaction("pressure", _SY) * (1.0 + s * s)


def free_curve(refinement: float, bar: Progress | None = None):
    """(pressures reached Pa, angles rad, first failure Pa or nan, model)."""
    m = model(refinement)
    m.reference_volume = m.volume()
    ps, th = [0.0], [0.0]
    failure = math.nan
    for p in FREE_PRESSURES_PA[1:]:
        try:
            m.march("pressure", [p], held_scalars=(_SX,), min_fraction=1.0 / 8.0)
        except solver.ConvergenceError:
            failure = p
            break
        ps.append(p)
        th.append(bend_angle_rad(m))
        if bar is not None:
            bar.step(f"free {p / 1e3:.0f} kPa")
    return np.array(ps), np.array(th), failure, m


def held_torque(refinement: float, squeeze: bool, bar: Progress | None = None):
    """T(p, theta) (N m) on MAP_ANGLES_RAD x MAP_PRESSURES_PA (nan where it fails)."""
    out = np.full((len(MAP_ANGLES_RAD), len(MAP_PRESSURES_PA) + 1), math.nan)
    n = half_pitches()
    for i, theta in enumerate(MAP_ANGLES_RAD):
        m = model(refinement)
        held = (_SX, _SY, _D)
        eps = float(actuator_analytic.spine_strain(theta)) if squeeze else 0.0
        steps = 6
        try:
            for j in range(1, steps + 1):
                m.set_scalar(_SY, -math.tan(theta / n * j / steps))
                m.set_scalar(_D, m.half_length * (1.0 - eps * j / steps))
                m.newton("pressure", held)
        except solver.ConvergenceError:  # held there, the unpressurised actuator buckles
            if bar is not None:
                bar.step(f"held {math.degrees(theta):.0f} deg failed")
            continue
        out[i, 0] = torque_nm(m)
        for k, p in enumerate(MAP_PRESSURES_PA):
            try:
                m.march("pressure", [p], held_scalars=held, min_fraction=1.0 / 8.0)
            except solver.ConvergenceError:
                break
            out[i, k + 1] = torque_nm(m)
        if bar is not None:
            bar.step(f"held {math.degrees(theta):.0f} deg")
    return out


@dataclasses.dataclass
class Result:
    values: dict[str, float]
    curves: dict[str, dict[str, list[float]]]
    n_dof: int


def compute(refinement: float = SHIPPED_REFINEMENT, progress: bool = True) -> Result:
    """Free bending curve, the held torque map with and without the chord squeeze."""
    bar = Progress(len(FREE_PRESSURES_PA) - 1 + 2 * len(MAP_ANGLES_RAD), "SBA (3D)", progress)
    ps, th, failure, m = free_curve(refinement, bar)
    vol_ratio = m.volume() / m.reference_volume
    plain = held_torque(refinement, False, bar)
    squeezed = held_torque(refinement, True, bar)
    bar.close()
    i0 = MAP_ANGLES_RAD.index(0.0)
    i8 = 1 + MAP_PRESSURES_PA.index(8.0e3)
    values = {
        "free_angle_at_8kpa_rad": float(np.interp(8e3, ps, th)),
        "free_angle_at_16kpa_rad": float(np.interp(16e3, ps, th)) if ps[-1] >= 16e3 else math.nan,
        "free_angle_at_last_pressure_rad": float(th[-1]),
        "max_pressure_pa": float(ps[-1]),
        "first_failure_pressure_pa": failure if math.isfinite(failure) else -1.0,
        "blocked_torque_at_8kpa_nm": float(plain[i0, i8] - plain[i0, 0]),
        "chamber_volume_ratio_at_last_pressure": float(vol_ratio),
        "half_pitches": half_pitches(),
    }
    for k, theta in enumerate(MAP_ANGLES_RAD):
        deg = round(math.degrees(theta))
        tag = f"m{abs(deg)}" if deg < 0 else f"{deg}"
        values[f"pressure_torque_8kpa_at_{tag}deg_nm"] = float(plain[k, i8] - plain[k, 0])
        values[f"pressure_torque_8kpa_squeezed_at_{tag}deg_nm"] = float(
            squeezed[k, i8] - squeezed[k, 0]
        )
    for p in SEED_PRESSURES_PA:
        values[f"free_angle_at_{p / 1e3:.0f}kpa_rad"] = (
            float(np.interp(p, ps, th)) if ps[-1] >= p else -1.0
        )
    values = {k: v for k, v in values.items() if math.isfinite(v)}
    grid_a, grid_p = np.meshgrid(MAP_ANGLES_RAD, (0.0,) + MAP_PRESSURES_PA, indexing="ij")
    ok = np.isfinite(plain) & np.isfinite(squeezed)
    if not ok.any():
        raise files.CalibrationError("3D SBA: no point of the held map converged")
    curves = {
        "free_bending": {"pressure_pa": ps.tolist(), "angle_rad": th.tolist()},
        "torque_map": {
            "angle_rad": grid_a[ok].tolist(),
            "pressure_pa": grid_p[ok].tolist(),
            "torque_nm": plain[ok].tolist(),
            "torque_squeezed_nm": squeezed[ok].tolist(),
        },
    }
    return Result(values, curves, m.n_dof)


def write(result: Result | None = None, refinement: float = SHIPPED_REFINEMENT, path=None):
    """Write sba_fem3d.json (atomically, via softjump.calibration.write)."""
    result = result or compute(refinement)
    return files.write_generated(sys.modules[__name__], "bhsba", result, refinement, path)
