"""The jumper's body in 3D with the T-incision (softjump.fem3d): p-V path, snap, U_s, angles.
Writes `models/jumper/calibration/shell_fem3d.json` (source "fem"; `softjump calibrate`); model
and mesh: models/jumper/README.md, "Calibration: shell_fem3d.json".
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
    solver,
)
from softjump.fem3d.progress import Progress
from softjump.jumper import body as jumper_body
from softjump.jumper import shell_calibration
from softjump.jumper.shell_fem3d_body import BULK_RATIO, SLIT_WIDTH_M, model

REQUIRES = "ngsolve"  # softjump.calibration.run skips this file without the fem3d extra
GENERATOR = "softjump.jumper.shell_fem3d"
NAME = "shell_fem3d"
# The file's notes: a fixed pointer to its README section (prose there is not data).
NOTES = "See models/jumper/README.md, 'Calibration: shell_fem3d.json'"
REQUIRED = (
    "snap_pressure_pa",
    "snap_volume_change_m3",
    "theta_1_rad",
    "post_snap_volume_change_m3",
    "snap_energy_j",
    "theta_2_rad",
)
SHIPPED_REFINEMENT = 0.75  # shell maxh = t_i / refinement (one P2 element through the shell)
CHECK_REFINEMENT = 0.5
LIMIT_STEP_M3 = 0.04e-6  # volume step near p_c (solver choice; p_c by a parabola through 3)
UNLOAD_FRACTIONS = (0.75, 0.5, 0.25, 0.1, 0.0)  # of p_c: the snapped body's unloading steps
# Seed 000 §2.2 / §3.1 numbers this file is compared with (also in shell_seed)
SEED_SNAP_PRESSURE_PA = 28.0e3
SEED_V1_M3 = 1.7e-6
SEED_V2_M3 = 2.4e-6
SEED_ENERGY_RATIO = 4.263  # U_a / U_s under quasi-static inflation (seeds README, restored)
SEED_QUASI_STATIC_C = 0.07  # U_a = c p_c V_1, c under quasi-static inflation (seed 000 Eq. 4)


def inputs(refinement: int = SHIPPED_REFINEMENT, incision: bool = True) -> dict[str, Any]:
    """Everything the file is computed from (hashed into inputs_sha256)."""
    return {
        "body": dataclasses.asdict(jumper_body.BODY),
        "incision_l1_m": jumper_body.INCISION_L1_M,
        "incision_l2_m": jumper_body.INCISION_L2_M,
        "incision": incision,
        "slit_width_m": SLIT_WIDTH_M,
        "shell_shear_modulus_pa": jumper_body.SHELL_SHEAR_MODULUS_PA,
        "cap_shear_modulus_pa": jumper_body.CAP_SHEAR_MODULUS_PA,
        "pressure_scale": shell_calibration.PRESSURE_SCALE,
        "bulk_ratio": BULK_RATIO,
        "element": "P2/P1 mixed u-p tetrahedra (NGSolve), half model (90 deg wedge uncut)",
        "mesh_refinement": refinement,
        "contact_penalty_ratio": constraints.CONTACT_PENALTY_RATIO,
    }


@dataclasses.dataclass
class PathPoint:
    """One equilibrium on the traced path (half-model quantities scaled to the whole body)."""

    deflection_m: float  # control: mean downward displacement of the shell's concave face
    pressure_pa: float
    volume_change_m3: float
    energy_j: float
    theta_f_rad: float  # bar angle of the side x > 0 (the vertical branch's side)
    theta_b_rad: float  # bar angle of the side x < 0 (uncut wedge: same as theta_f)
    branch_opening_m: float  # largest opening of the vertical branch (0 uncut)
    slit_closure_m: float  # smallest width of the horizontal slot (its kerf uncut)


def _probe_points(incision: bool):
    b = jumper_body.BODY
    R, th, tf, ti = (
        b.shell_radius_m,
        b.shell_polar_angle_rad,
        b.film_thickness_m,
        b.shell_thickness_m,
    )
    zc = tf - (R + ti / 2) * math.cos(th)
    eps = 1.0e-7
    rim = (R * math.sin(th), eps, zc + R * math.cos(th))
    pole_off = 0.5 * SLIT_WIDTH_M + 0.15e-3 if incision else 0.0
    phi = pole_off / R
    pole_f = (R * math.sin(phi), eps, zc + R * math.cos(phi))
    return rim, pole_f, zc


def _point_u(m: solver.Model, p):
    mip = m.mesh(*p)
    return np.array(m.displacement()(mip))


def bar_angles(m: solver.Model) -> tuple[float, float]:
    """Bar angles (rad) from +z of the rim -> pole chords on the sides x > 0 and x < 0."""
    rim, pole, _ = _probe_points(m.incision)
    out = []
    sides = (1.0, -1.0) if m.incision else (1.0,)
    for sgn in sides:
        r0 = np.array([sgn * rim[0], rim[1], rim[2]])
        p0 = np.array([sgn * pole[0], pole[1], pole[2]])
        a = r0 + _point_u(m, r0)
        b = p0 + _point_u(m, p0)
        bar = b - a
        radial = sgn * bar[0]  # toward the axis is negative
        out.append(
            math.atan2(-radial, bar[2]) if radial < 0 else math.pi - math.atan2(radial, bar[2])
        )
    return (out[0], out[1]) if m.incision else (out[0], out[0])


def _openings(m: solver.Model) -> tuple[float, float]:
    if not m.incision:
        return 0.0, SLIT_WIDTH_M
    ng = m.ng
    u = m.displacement()
    mesh = m.mesh
    branch = ng.Integrate(
        ng.IfPos(u[1], u[1], 0.0) ** 4, mesh, ng.BND, definedon=mesh.Boundaries("branch")
    )
    area = ng.Integrate(1.0, mesh, ng.BND, definedon=mesh.Boundaries("branch"))
    opening = (branch / area) ** 0.25  # an L4 mean: near the largest opening
    xp = ng.Integrate(ng.x + u[0], mesh, ng.BND, definedon=mesh.Boundaries("slit_plus"))
    xm = ng.Integrate(ng.x + u[0], mesh, ng.BND, definedon=mesh.Boundaries("slit_minus"))
    ap = ng.Integrate(1.0, mesh, ng.BND, definedon=mesh.Boundaries("slit_plus"))
    return float(opening), float(xp / ap - xm / ap)


def _point(m: solver.Model, factor: float, v0: float) -> PathPoint:
    tf, tb = bar_angles(m)
    bo, sc = _openings(m)
    return PathPoint(
        m.mean_displacement(),
        m.pressure(),
        factor * (m.volume() - v0),
        factor * m.elastic_energy(),
        tf,
        tb,
        bo,
        sc,
    )


def trace_to_limit(
    refinement: float = SHIPPED_REFINEMENT,
    incision: bool = True,
    first_step_m3: float = 0.15e-6,
    min_step_m3: float = LIMIT_STEP_M3,
    progress: bool = True,
) -> tuple[list[PathPoint], solver.Model]:
    """Volume control (regular at the pressure maximum) until p has fallen 3 % below it;
    steps shrink (by 0.6) to `min_step_m3` (whole-body volume) as p nears its maximum."""
    m = model(refinement, incision)
    factor = 2.0 if incision else 4.0
    v0 = m.volume()
    bar = Progress(1.0, "jumper shell (3D)" + (" cut" if incision else "") + " to p_c", progress)
    path = [_point(m, factor, v0)]
    dv, p_max = first_step_m3, 0.0
    saved = m.gf.vec.CreateVector()
    while dv >= 0.99 * min_step_m3:
        saved.data = m.gf.vec
        target = v0 + (path[-1].volume_change_m3 + dv) / factor
        try:
            st = m.solve("syringe", target, held_scalars=m.held_scalars)
        except solver.ConvergenceError:
            m.gf.vec.data = saved
            dv *= 0.5
            continue
        path.append(_point(m, factor, v0))
        p_max = max(p_max, st.pressure_pa)
        bar.update(
            min(p_max / max(SEED_SNAP_PRESSURE_PA, 1.0), 1.0), f"p {st.pressure_pa / 1e3:.2f} kPa"
        )
        if st.pressure_pa < 0.97 * p_max:
            break
        if st.iterations > 5 or (
            len(path) > 2 and st.pressure_pa > 0.9 * p_max and path[-2].pressure_pa > 0.9 * p_max
        ):
            dv = max(min_step_m3, 0.6 * dv)
    bar.close()
    return path, m


def limit_point(path: list[PathPoint]) -> PathPoint:
    """The pressure maximum: a parabola p(V) through the largest sampled pressure and its two
    neighbours; the other fields interpolated with the same quadratic (Lagrange) weights."""
    p = [q.pressure_pa for q in path]
    i = int(np.argmax(p))
    if i == 0 or i == len(path) - 1:
        return path[i]
    v = np.array([path[k].volume_change_m3 for k in (i - 1, i, i + 1)])
    c2, c1, _ = np.polyfit(v, [p[k] for k in (i - 1, i, i + 1)], 2)
    vs = float(-c1 / (2.0 * c2)) if c2 < 0.0 else float(v[1])
    vs = min(max(vs, v[0]), v[2])
    w = [np.prod([(vs - v[b]) / (v[a] - v[b]) for b in range(3) if b != a]) for a in range(3)]
    vals = {
        f: float(sum(w[a] * getattr(path[k], f) for a, k in enumerate((i - 1, i, i + 1))))
        for f in PathPoint.__dataclass_fields__
    }
    vals["volume_change_m3"] = vs
    return PathPoint(**vals)


def snap_through(
    m: solver.Model,
    p_c: float,
    factor: float,
    v0: float,
    unload_fractions=UNLOAD_FRACTIONS,
    progress: bool = True,
) -> tuple[PathPoint, list[PathPoint]]:
    """From the traced path just past the pressure maximum: the snap at fixed p_c (descent,
    `solver.Model.relax`) to the post-snap state, then the snapped body unloaded in pressure
    steps p_c * `unload_fractions` (each again by descent from the previous state, so a state
    that has lost its stability falls to the one it returns to). Returns (post, unloading)."""
    bar = Progress(len(unload_fractions) + 1, "jumper snap and unload (3D)", progress)

    def log(mm, step, c, moved):
        bar.update(bar.done, f"p {mm.pressure() / 1e3:.1f} kPa, step {step}, moved {moved:.1e} m")

    bar.done = 0
    m.relax(p_c, m.held_scalars, progress=log)
    post = _point(m, factor, v0)
    bar.done = 1
    out = []
    for frac in unload_fractions:
        c0 = 1.0e-2 * max(r.shear_modulus_pa for r in m.regions.values()) / m.length_scale**2
        m.relax(frac * p_c, m.held_scalars, c0=c0, progress=log)
        out.append(_point(m, factor, v0))
        bar.done += 1
        bar.update(bar.done, f"p {frac * p_c / 1e3:.1f} kPa")
    bar.close()
    return post, out


@dataclasses.dataclass
class Result:
    values: dict[str, float]
    curves: dict[str, dict[str, list[float]]]
    n_dof: int
    newton_iterations: int
    wall_time_s: float


def compute(
    refinement: float = SHIPPED_REFINEMENT,
    incision: bool = True,
    progress: bool = True,
    post_snap: bool = True,
):
    """The path through the pressure maximum (volume control), the snap at p_c and the
    snapped body unloaded to p = 0.

    U_s (Eq. 1, the area between the path and p = p_c from the limit point to the post-snap
    state) is p_c (V_2 - V_1) - (E_2 - E_1), E the stored energy: exact for any continuous
    equilibrium path between the two states (int p dV = dE along it), so the folded middle of
    the path need not be traced. Monostable at zero pressure: the snapped body, unloaded to
    p = 0, returns to the inward state (its volume change falls below half of V_1).
    """
    path, m = trace_to_limit(refinement, incision, progress=progress)
    factor = 2.0 if incision else 4.0
    v0 = m.volume() - path[-1].volume_change_m3 / factor
    lim = limit_point(path)
    p_c = lim.pressure_pa
    values = {
        "snap_pressure_pa": p_c,
        "snap_volume_change_m3": lim.volume_change_m3,
        "theta_1_rad": lim.theta_f_rad,
        "theta_1_b_rad": lim.theta_b_rad,
        "branch_opening_at_snap_m": lim.branch_opening_m,
        "slit_width_at_snap_m": lim.slit_closure_m,
        "initial_cavity_volume_m3": factor * v0,
        "pressure_scale": shell_calibration.PRESSURE_SCALE,
        "air_energy_quasi_static_j": SEED_QUASI_STATIC_C * p_c * lim.volume_change_m3,
    }
    curves = {
        "pv": {
            "deflection_m": [q.deflection_m for q in path],
            "pressure_pa": [q.pressure_pa for q in path],
            "volume_change_m3": [q.volume_change_m3 for q in path],
            "theta_f_rad": [q.theta_f_rad for q in path],
            "theta_b_rad": [q.theta_b_rad for q in path],
        }
    }
    if post_snap:
        post, unload = snap_through(m, p_c, factor, v0, progress=progress)
        values["post_snap_volume_change_m3"] = post.volume_change_m3
        values["snap_energy_j"] = p_c * (post.volume_change_m3 - lim.volume_change_m3) - (
            post.energy_j - lim.energy_j
        )
        values["theta_2_rad"] = post.theta_f_rad
        values["theta_2_b_rad"] = post.theta_b_rad
        values["branch_opening_after_snap_m"] = post.branch_opening_m
        values["slit_width_after_snap_m"] = post.slit_closure_m
        values["energy_ratio_air_to_snap"] = (
            values["air_energy_quasi_static_j"] / values["snap_energy_j"]
        )
        zero = unload[-1]
        values["volume_change_at_zero_pressure_m3"] = zero.volume_change_m3
        values["theta_at_zero_pressure_rad"] = zero.theta_f_rad
        values["monostable_at_zero_pressure"] = float(
            zero.volume_change_m3 < 0.5 * lim.volume_change_m3
        )
        kept = [q for q in unload if q.volume_change_m3 >= 0.5 * lim.volume_change_m3]
        values["lowest_pressure_snapped_state_held_pa"] = (
            min(q.pressure_pa for q in kept) if kept else p_c
        )
        curves["unloading"] = {
            "pressure_pa": [post.pressure_pa] + [q.pressure_pa for q in unload],
            "volume_change_m3": [post.volume_change_m3] + [q.volume_change_m3 for q in unload],
            "theta_f_rad": [post.theta_f_rad] + [q.theta_f_rad for q in unload],
            "theta_b_rad": [post.theta_b_rad] + [q.theta_b_rad for q in unload],
            "branch_opening_m": [post.branch_opening_m] + [q.branch_opening_m for q in unload],
        }
    return Result(values, curves, m.n_dof, m.newton_iterations, m.wall_time_s)


def write(result: Result | None = None, refinement: float = SHIPPED_REFINEMENT, path=None):
    """Write shell_fem3d.json (atomically, via softjump.calibration.write)."""
    result = result or compute(refinement)
    return files.write_generated(sys.modules[__name__], "jumper", result, refinement, path)
