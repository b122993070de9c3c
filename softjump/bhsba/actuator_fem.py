"""The BH-SBA soft bending actuator's calibration from softjump.fem (`sba_fem.json`): a 2.5D
longitudinal section gives the free bending curve, the spine-held torque map and the
stiffnesses (it ends at 60 kPa and is 2.4x stiffer than the seed's E). The free 70 mm SBA loads
it (`BhsbaParams.free_actuator_calibration`); the spine variants and the 45 mm swimmer load the
analytic `sba.json`. Model: models/bhsba/README.md, "Calibration: sba_fem.json".
"""

from __future__ import annotations

import dataclasses
import math
import sys
from typing import Any

import numpy as np
import scipy.sparse.linalg as spla

from softjump.bhsba import actuator_analytic
from softjump.calibration import files
from softjump.fem import (
    SOLVER_VERSION,  # noqa: F401 (the generator interface: calibration.run reads it)
    beams,
    material,
)
from softjump.fem.material import DEFAULT_BULK_RATIO
from softjump.fem.solver import ConvergenceError, Solver, State

GENERATOR = "softjump.bhsba.actuator_fem"
REQUIRED = actuator_analytic.REQUIRED
# Written beside the shipped analytic sba.json (models/bhsba/README.md "FEM map"): this
# reading's map ends at 60 kPa (its 1 mm roofs balloon) and its section is 2.4x stiffer than the
# seed's homogenised E = 35 kPa, both against the seed's operation (80, 90, 160 kPa; +-60 deg).
NAME = "sba_fem"
# The file's notes: a fixed pointer to the derivation (prose there is not data here).
NOTES = "See models/bhsba/README.md, 'Calibration: sba_fem.json'"
SHIPPED_REFINEMENT = 2
CHECK_REFINEMENT = 1
YEOH_PA = (0.019e6, 0.0009e6, -4.75e-6 * 1e6)  # seed 002 section 5, Ecoflex-50, MPa -> Pa
GEOMETRY = {
    k: actuator_analytic.INPUTS[k]
    for k in (*actuator_analytic.SECTION_KEYS, "density_kg_per_m3", "max_pressure_pa")
}
# Map grids (numerics): the spine holds the actuators within the stops, +-60 deg (Table S1).
MAP_ANGLES_RAD = tuple(np.radians(np.arange(-60.0, 61.0, 15.0)).tolist())
MAP_PRESSURE_STEP_PA = 10.0e3
ANGLE_STEP_RAD = math.radians(5.0)  # continuation step of the spine's bend
CURVE_POINTS = 17
SMALL_PRESSURE_PA = 200.0  # linear range for EI
FREE_ANGLE_LIMIT_RAD = math.pi  # the free tip curls past this: self-contact, no contact in FEM
# The map ends below the first pressure where a sweep fails to converge (the chambers' roofs
# approach their ballooning limit point there, dp/dV -> 0): a 10 % margin, so the shipped
# and the coarse check mesh (whose limit lies ~10 % higher) end at the same grid pressure.
BALLOON_MARGIN = 0.9
SWEEP_ITERATIONS = 12  # Newton iterations per map state before the increment is halved


def inputs(refinement: int) -> dict[str, Any]:
    return {
        "geometry": GEOMETRY,
        "yeoh_pa": list(YEOH_PA),
        "bulk_ratio": DEFAULT_BULK_RATIO,
        "element": "Q9, plane stress (incompressible), layered depths",
        "elements_per_mm": 0.5 * refinement,
        "map_angles_rad": list(MAP_ANGLES_RAD),
        "map_pressure_step_pa": MAP_PRESSURE_STEP_PA,
        "balloon_margin": BALLOON_MARGIN,
        "curve_points": CURVE_POINTS,
    }


def layout(pressurised: str = "lower"):
    """Cells of the section: (columns, rows, depths, chamber cells, chamber span, thin cells).

    Rows bottom up: roof, lower chambers, upper chambers, roof. Columns base out: end wall,
    then (lower chamber, wall, upper chamber, wall) repeated, the last wall an end wall.
    `pressurised` names the face whose chambers form the cavity ("lower": bends to +y).
    """
    g = GEOMETRY
    gap, wall, end = g["channel_gap_m"], g["chamber_wall_m"], g["end_wall_m"]
    n = actuator_analytic.chambers_per_face(actuator_analytic.INPUTS)
    columns = [end] + [gap, wall, gap, wall] * n
    columns[-1] = end
    h, depth, roof = g["section_thickness_m"], g["channel_depth_m"], g["roof_m"]
    if abs(2 * (roof + depth) - h) > 1e-9:
        raise files.CalibrationError(
            f"interleaved layout needs 2 (roof + depth) = h, got {2 * (roof + depth)!r} m "
            f"against {h!r} m"
        )
    rows = [roof, depth, depth, roof]
    b, side = g["section_width_m"], g["side_wall_m"]
    table = [[b] * len(columns) for _ in rows]
    chambers = []
    for i in range(len(columns)):
        k = (i - 1) % 4
        if i == 0 or i == len(columns) - 1 or k not in (0, 2):
            continue
        row = 1 if k == 0 else 2  # lower chambers first
        table[row][i] = 2 * side
        if (row == 1) == (pressurised == "lower"):
            chambers.append((i, row))
    thin = [(i, j) for j in range(len(rows)) for i in range(len(columns))]
    return columns, rows, table, chambers, b - 2 * side, thin


def beam(refinement: int, pressurised: str = "lower") -> beams.PatternedBeam:
    columns, rows, table, chambers, span, thin = layout(pressurised)
    mat = material.yeoh(*YEOH_PA)
    return beams.layered_beam(
        columns,
        rows,
        table,
        chambers,
        span,
        mat,
        0.5 * refinement,
        neutral_y_m=GEOMETRY["section_thickness_m"] / 2,
        thin=thin,
    )


def _solver(b: beams.PatternedBeam, max_iterations: int = 25) -> Solver:
    return Solver(
        b.model,
        GEOMETRY["section_thickness_m"],
        2 * YEOH_PA[0] / 10,
        max_iterations=max_iterations,
    )


@dataclasses.dataclass
class Result:
    values: dict[str, float]
    curves: dict[str, dict[str, list[float]]]
    ended: str = ""  # why the map and the free-bending curve end


def free_bending(refinement: int) -> tuple[np.ndarray, np.ndarray, str]:
    """(pressures, tip angles, why the path ended) of the free actuator (Riks)."""
    free = beam(refinement)
    s = _solver(free)
    p_max = GEOMETRY["max_pressure_pa"]

    def stop(path):
        p = path.pressure_pa
        curled = abs(beams.tip_rotation_rad(free, path.points[-1].u)) > FREE_ANGLE_LIMIT_RAD
        return p[-1] >= p_max or (len(p) > 2 and p[-1] < p[-2]) or curled

    why = "max pressure"
    try:
        path = s.continuation(0.05, stop, ds_max=0.3, max_steps=300)
    except ConvergenceError as err:  # keep the converged part (reported as the curve's range)
        if err.path is None or len(err.path.points) < 5:
            raise
        path, why = err.path, f"no convergence beyond ({err})"
    p = path.pressure_pa
    angle = np.array([beams.tip_rotation_rad(free, q.u) for q in path.points])
    if len(p) > 2 and p[-1] < p[-2]:
        why = "pressure limit point"
    elif abs(angle[-1]) > FREE_ANGLE_LIMIT_RAD:
        why = "tip curled past 180 deg (self-contact)"
    # Up to the pressure maximum and the largest bend (past it the ballooned chambers' last
    # unconverged steps can turn the tip back).
    last = min(int(np.argmax(p)), int(np.argmax(np.abs(angle))))
    return p[: last + 1], angle[: last + 1], why


def _arc_positions(b: beams.PatternedBeam, theta_rad: float) -> np.ndarray:
    """S-2's arc field at joint angle theta: where every node of the section goes (N, 2).

    The neutral axis y_n = h/2 becomes the arc of curvature kappa = 2 tan(theta/2) / L,
    uniformly shortened by eps = 1 - theta / (2 tan(theta/2)): the point (x, y) lands at arc
    length x (1 - eps), offset y - y_n along the normal. On the tip face this is exactly the
    rigid rotation of a link of L/2 about the joint at (L/2, y_n).
    """
    x0 = b.model.mesh.nodes
    if abs(theta_rad) < 1e-12:
        return x0.copy()
    L, yn = b.length_m, b.neutral_y_m
    eta = x0[:, 1] - yn
    r = L / (2.0 * math.tan(theta_rad / 2.0))
    alpha = (x0[:, 0] / L) * theta_rad
    return np.stack([(r - eta) * np.sin(alpha), yn + r - (r - eta) * np.cos(alpha)], axis=1)


def spine_displacement(b: beams.PatternedBeam, theta_rad: float) -> tuple[np.ndarray, np.ndarray]:
    """Displacement of every node on S-2's arc at theta (N, 2) and its theta-derivative."""
    h = 1e-6
    u = _arc_positions(b, theta_rad) - b.model.mesh.nodes
    du = (_arc_positions(b, theta_rad + h) - _arc_positions(b, theta_rad - h)) / (2.0 * h)
    return u, du


def spine_nodes(b: beams.PatternedBeam) -> np.ndarray:
    """Nodes held on S-2's arc: the tip face (tied to the link) and the neutral axis y = h/2
    (the seed's uniform curvature; without it a spine-held actuator pushed by its chambers
    buckles between its tied ends, at ~33 kPa on the straight spine)."""
    y = b.model.mesh.nodes[:, 1]
    axis = np.nonzero(np.abs(y - b.neutral_y_m) < 1e-9)[0]
    return np.union1d(b.tip_nodes, axis)


def _reaction(b: beams.PatternedBeam, state: State) -> np.ndarray:
    m = b.model
    fint, _ = m.internal(state.u, False, state.pe)
    _, g, _ = m.volume(state.u, True)
    return (fint - state.pressure_pa * g).reshape(-1, 2)


def joint_torque_nm(
    b: beams.PatternedBeam, held: np.ndarray, state: State, theta_rad: float
) -> float:
    """dPi/dtheta of one actuator on the spine (N m): sum over held nodes of r . du/dtheta."""
    _, du = spine_displacement(b, theta_rad)
    return float(np.sum(_reaction(b, state)[held] * du[held]))


@dataclasses.dataclass
class Sweep:
    """One spine angle's pressure sweep: (pressure, joint torque, volume) rows, why it ended
    and the pressure it failed at (None if it reached the grid's top)."""

    rows: list[tuple[float, float, float]]
    why: str = "max pressure"
    failed_pa: float | None = None


def _sweep(s: Solver, start: State, pressures, what: str) -> tuple[list[State], float | None, str]:
    """Equilibria at increasing pressures from `start` until one fails (its pressure, why)."""
    out, cur, prev = [], start, None
    for target in map(float, pressures):
        if target == cur.pressure_pa:
            out.append(cur)
            continue
        trial, tries = target, 0
        while True:
            guess = cur
            if prev is not None:
                r = (trial - cur.pressure_pa) / (cur.pressure_pa - prev.pressure_pa)
                guess = dataclasses.replace(
                    cur, u=cur.u + r * (cur.u - prev.u), pe=cur.pe + r * (cur.pe - prev.pe)
                )
            try:
                new = s.at_pressure(guess, trial, f"{what} at {trial:.6g} Pa")
            except ConvergenceError as err:
                tries += 1
                if tries > 3:
                    return out, trial, f"no convergence at {trial:.6g} Pa ({err})"
                trial = cur.pressure_pa + 0.5 * (trial - cur.pressure_pa)
                continue
            prev, cur = cur, new
            if trial == target:
                break
            trial, tries = target, 0
        out.append(cur)
    return out, None, "max pressure"


def spine_states(refinement: int, angles_rad, pressures_pa) -> dict[float, Sweep]:
    """Spine-held actuator: {angle: Sweep of (pressure, joint torque, volume) rows}.

    The bend is reached from the straight state in steps of ANGLE_STEP_RAD at p = 0 (each
    predicted by the arc field), then the pressure rises at that angle.
    """
    b = beam(refinement)
    held = spine_nodes(b)
    b.model.fix(held)
    s = _solver(b, SWEEP_ITERATIONS)
    dofs = np.concatenate([2 * held, 2 * held + 1])
    out: dict[float, Sweep] = {}
    for sign in (1.0, -1.0):
        cur, cur_theta = s.initial(), 0.0
        for target in sorted((a for a in angles_rad if sign * a >= 0.0), key=abs):
            while abs(target - cur_theta) > 1e-12:
                nxt = cur_theta + sign * min(ANGLE_STEP_RAD, abs(target - cur_theta))
                new_u = spine_displacement(b, nxt)[0].ravel()
                u = cur.u + new_u - spine_displacement(b, cur_theta)[0].ravel()
                u[dofs] = new_u[dofs]
                cur = s.at_pressure(
                    dataclasses.replace(cur, u=u), 0.0, f"spine bend to {math.degrees(nxt):.1f} deg"
                )
                cur_theta = nxt
            what = f"spine-held at {math.degrees(target):.0f} deg"
            states, failed, why = _sweep(s, cur, pressures_pa, what)
            rows = [
                (q.pressure_pa, joint_torque_nm(b, held, q, target), q.volume_m3) for q in states
            ]
            out[float(target)] = Sweep(rows, why, failed)
    return out


def map_end_pa(table: dict, pressures: np.ndarray) -> tuple[float, str]:
    """Where the map ends: the last grid pressure below BALLOON_MARGIN x the first pressure
    at which any angle's sweep failed (the chambers' ballooning limit point), or the grid's top.
    """
    failed = [(w.failed_pa, a) for a, w in table.items() if w.failed_pa is not None]
    if not failed:
        return float(pressures[-1]), "max pressure"
    first, angle = min(failed)
    end = float(pressures[pressures <= BALLOON_MARGIN * first + 1e-6][-1])
    return end, f"balloon limit near {first:.4g} Pa at {math.degrees(angle):.0f} deg"


def compute(refinement: int = SHIPPED_REFINEMENT) -> Result:
    g = GEOMETRY
    L, p_max = g["length_m"], g["max_pressure_pa"]
    # Homogenised stiffnesses from the small-pressure response.
    free = beam(refinement)
    sf = _solver(free)
    small_f = sf.at_pressure(sf.initial(), SMALL_PRESSURE_PA, "small-pressure free bending")
    theta_small = abs(beams.tip_rotation_rad(free, small_f.u))
    blocked = beam(refinement)
    blocked.model.fix(blocked.tip_nodes, (0,))
    sb = _solver(blocked)
    small_b = sb.at_pressure(sb.initial(), SMALL_PRESSURE_PA, "small-pressure blocked")
    m_small = abs(beams.blocked_moment(blocked, sb, small_b))
    ei = m_small / (theta_small / L)
    ea = axial_stiffness_n(refinement)
    # Free bending.
    p_free, ang_free, why_free = free_bending(refinement)
    # Spine-held torque map.
    pressures = np.arange(0.0, p_max + 0.5, MAP_PRESSURE_STEP_PA)
    table = spine_states(refinement, MAP_ANGLES_RAD, pressures)
    end, why_map = map_end_pa(table, pressures)
    end = min(end, float(pressures[pressures <= p_free[-1] + 1e-6][-1]))
    if end < 20.0e3:
        raise files.CalibrationError(
            f"SBA map ends at {end:.6g} Pa, before 20 kPa ({why_map}; free bending: {why_free})"
        )
    grid_p = pressures[pressures <= end + 1e-6]
    angles = sorted(table)
    torque = np.array([[r[1] for r in table[a].rows[: len(grid_p)]] for a in angles])  # (A, P)
    volume = np.array([[r[2] for r in table[a].rows[: len(grid_p)]] for a in angles])
    pressure_torque = torque[:, :1] - torque
    i0 = angles.index(0.0)
    solid_i = g["section_width_m"] * g["section_thickness_m"] ** 3 / 12.0
    young = 6.0 * YEOH_PA[0]  # small-strain E = 6 C10 (incompressible)
    values = {
        "bending_stiffness_n_m2": ei,
        "axial_stiffness_n": ea,
        "length_m": L,
        "section_width_m": g["section_width_m"],
        "section_thickness_m": g["section_thickness_m"],
        "mass_per_length_kg_per_m": actuator_analytic.mass_per_length_kg_per_m(
            actuator_analytic.INPUTS
        ),
        "channel_volume_m3": sf.V0,
        "free_angle_at_20kpa_rad": float(np.interp(20.0e3, p_free, np.abs(ang_free))),
        "max_pressure_pa": end,
        "first_failure_pressure_pa": _first_failure(table, p_max),
        "free_bending_end_pressure_pa": float(p_free[-1]),
        "torque_per_pressure_nm_per_pa": m_small / SMALL_PRESSURE_PA,
        "material_youngs_modulus_pa": young,
        "homogenised_modulus_pa": ei / solid_i,
        "bending_stiffness_ratio": ei / (young * solid_i),
        "axial_stiffness_ratio": ea / (young * g["section_width_m"] * g["section_thickness_m"]),
    }
    curves = {
        "free_bending": {"pressure_pa": p_free.tolist(), "angle_rad": np.abs(ang_free).tolist()},
        "blocked_torque": {
            "pressure_pa": grid_p.tolist(),
            "torque_nm": pressure_torque[i0].tolist(),
        },
        "torque_map": {
            "angle_rad": np.repeat(angles, len(grid_p)).tolist(),
            "pressure_pa": np.tile(grid_p, len(angles)).tolist(),
            "torque_nm": pressure_torque.ravel().tolist(),
            "volume_m3": volume.ravel().tolist(),
        },
        "spine_elastic_torque": {"angle_rad": list(angles), "torque_nm": torque[:, 0].tolist()},
    }
    return Result(values, curves, f"map: {why_map}; free bending: {why_free}")


def _first_failure(table: dict[float, Sweep], p_max: float) -> float:
    failed = [w.failed_pa for w in table.values() if w.failed_pa is not None]
    return min(failed) if failed else p_max


def axial_stiffness_n(refinement: int) -> float:
    """EA (N) from a 0.1 % tip stretch of the unpressurised actuator (linear: reaction/strain)."""
    axial = beam(refinement)
    m = axial.model
    m.fix(axial.tip_nodes, (0,))
    strain = 1e-3
    u = np.zeros(m.n_dof)
    u[2 * axial.tip_nodes] = strain * axial.length_m
    _, K = m.internal(np.zeros(m.n_dof))
    free = m.free
    u[free] = spla.spsolve(K[free][:, free].tocsc(), -(K[free][:, ~free] @ u[~free]))
    force = (K @ u)[2 * axial.tip_nodes].sum()
    return float(force / strain)


def write(
    result: Result | None = None, refinement: int = SHIPPED_REFINEMENT, path=None
) -> files.Calibration:
    result = result or compute(refinement)
    ended = "\nEnds: " + result.ended if result.ended else ""  # where the FEM stopped
    module = sys.modules[__name__]
    return files.write_generated(
        module, actuator_analytic.ROBOT, result, refinement, path, notes=NOTES + ended
    )


__all__ = ["ConvergenceError", "compute", "inputs", "write"]
