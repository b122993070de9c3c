"""The snap of the jumper's FEM body: its p-V path through the limit point (seed 000 §2.2, Fig.
1B), the snap under pressure control and under the seed's syringe (Eq. 3), and U_s."""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from softjump.jumper.shell_mesh import JumperModel, bar_angle_rad
from softjump.validation import InputError, positive


@dataclasses.dataclass
class SnapResult:
    """The jumper body's snap under pressure control, read off its p-V equilibrium path."""

    snap_pressure_pa: float  # first pressure maximum p_c
    snap_volume_change_m3: float  # V_1 - V_0 at that limit point
    post_snap_volume_change_m3: float  # V_2 - V_0, stable state at p_c after the snap
    # U_s = int (p_c - p) dV from the limit point to the post-snap state along the path,
    # evaluated exactly as p_c (V_2 - V_1) - (E_2 - E_1) (E: stored energy; int p dV = dE on an
    # equilibrium path), and by trapezoids on the traced path as a check.
    snap_energy_j: float
    snap_energy_trapezoid_j: float
    theta_1_rad: float  # bar angle at the limit point
    theta_2_rad: float  # bar angle in the post-snap state
    volume_limit_pressure_pa: float | None  # first volume maximum (snap under volume control)
    volume_limit_volume_change_m3: float | None
    initial_volume_m3: float
    pressure_pa: np.ndarray  # the path
    volume_change_m3: np.ndarray
    bar_angle_rad: np.ndarray
    u_limit: np.ndarray
    u_post: np.ndarray
    n_dof: int
    n_steps: int
    newton_iterations: int
    wall_time_s: float
    path: object = None  # the traced solver.Path (for syringe_snap)
    solver: object = None  # the solver.Solver that traced it


@dataclasses.dataclass
class SyringeSnap:
    """The snap when a syringe pushes air into the cavity (seed 000 section 3.1, Eq. 3).

    The syringe fixes the air mass; with the seed's linearised isothermal gas law its stroke is
    dV_syringe = dV + (p / p0) V_system (p gauge, dV the cavity's volume change), so the
    structure snaps at the first maximum of dV_syringe along its path (where dp/dV = -p0/V_system,
    after the pressure maximum) and jumps, stroke fixed, to the stable state with the same value.
    """

    system_volume_m3: float
    ambient_pressure_pa: float
    snap_pressure_pa: float
    snap_volume_change_m3: float
    post_snap_pressure_pa: float
    post_snap_volume_change_m3: float
    # Energy the structure releases in the snap at fixed stroke: the area between the air's
    # line p = p_1 - (p0 / V_system)(V - V_1) and the equilibrium path, = int p_line dV - (E_2 - E_1).
    snap_energy_j: float = float("nan")


def syringe_snap(
    snap: SnapResult, system_volume_m3: float, ambient_pressure_pa: float
) -> SyringeSnap:
    """Snap under syringe (air-mass) control with the system compliance V_system / p0."""
    positive("system volume", system_volume_m3, "m^3")
    positive("ambient pressure", ambient_pressure_pa, "Pa")
    solver, path = snap.solver, snap.path
    if solver is None or path is None:
        raise InputError("syringe_snap needs the SnapResult of jumper_snap (with its path)")
    c = system_volume_m3 / ambient_pressure_pa  # m^3/Pa
    v0 = snap.initial_volume_m3

    def stroke(q) -> float:
        return q.volume_m3 - v0 + c * q.pressure_pa

    s = np.array([stroke(q) for q in path.points])
    peaks = [i for i in range(1, len(s) - 1) if s[i] >= s[i - 1] and s[i] > s[i + 1]]
    if not peaks:
        raise InputError(f"no syringe limit point with V_system = {system_volume_m3!r} m^3")
    i = peaks[0]
    # Resolve the maximum with short arc-length steps from the point before it.
    gap = float(np.linalg.norm(solver._y(path.points[i + 1]) - solver._y(path.points[i - 1])))
    fine = solver.continuation(
        gap / 16,
        lambda q: len(q.points) > 2 and stroke(q.points[-1]) < stroke(q.points[-2]),
        ds_max=gap / 16,
        max_steps=64,
        start=path.points[i - 1],
        direction=1.0 if path.points[i].pressure_pa >= path.points[i - 1].pressure_pa else -1.0,
    )
    sf = np.array([stroke(q) for q in fine.points])
    k = int(np.argmax(sf))
    k = min(max(k, 1), len(sf) - 2)
    # Parabola through the three points around the maximum, in the step index.
    a, b, _ = np.polyfit([-1.0, 0.0, 1.0], sf[k - 1 : k + 2], 2)
    x = float(np.clip(-b / (2 * a), -1.0, 1.0)) if a < 0 else 0.0
    w = np.array([x * (x - 1) / 2, 1 - x * x, x * (x + 1) / 2])
    pts = fine.points[k - 1 : k + 2]
    p1 = float(w @ [q.pressure_pa for q in pts])
    v1 = float(w @ [q.volume_m3 for q in pts]) - v0
    s1 = v1 + c * p1
    # Post-snap: the last upward crossing of the stroke s1 on the traced path (the stable,
    # rising inverted branch), polished with the stroke held at s1.
    cross = [j for j in range(i + 1, len(s)) if s[j - 1] < s1 <= s[j]]
    if not cross:
        raise InputError("the traced path does not reach the syringe snap's stroke again")
    j = cross[-1]
    f = (s1 - s[j - 1]) / (s[j] - s[j - 1])
    qa, qb = path.points[j - 1], path.points[j]
    guess = dataclasses.replace(
        qb,
        pressure_pa=qa.pressure_pa + f * (qb.pressure_pa - qa.pressure_pa),
        u=qa.u + f * (qb.u - qa.u),
        pe=qa.pe + f * (qb.pe - qa.pe),
    )
    scale = max(abs(v0), 1e-30)

    def held(uf, p, vol, g):
        return (vol - v0 + c * p - s1) / scale, g / scale, c / scale

    post = solver.newton(guess, held, "post-snap state at the syringe stroke")
    u1 = sum(wk * q.u for wk, q in zip(w, pts, strict=True))
    v2 = float(post.volume_m3 - v0)
    e1, e2 = solver.model.energy(u1), solver.model.energy(post.u)
    released = 0.5 * (p1 + float(post.pressure_pa)) * (v2 - v1) - (e2 - e1)
    return SyringeSnap(
        system_volume_m3=float(system_volume_m3),
        ambient_pressure_pa=float(ambient_pressure_pa),
        snap_pressure_pa=p1,
        snap_volume_change_m3=v1,
        post_snap_pressure_pa=float(post.pressure_pa),
        post_snap_volume_change_m3=v2,
        snap_energy_j=float(released),
    )


def jumper_snap(jm: JumperModel, ds: float = 0.1, ds_max: float = 0.4) -> SnapResult:
    """Trace the p-V path by Riks from the unloaded state through the snap and back to p_c."""
    from softjump.fem import analysis
    from softjump.fem.solver import ConvergenceError, Solver

    t0 = time.perf_counter()
    m = jm.model
    # Arc-length scaling (numerics only): 1.5 mu (t/R)^2, about the snap pressure's order.
    p_scale = 1.5 * 2.0 * m._c10.max() * (jm.body.shell_thickness_m / jm.body.shell_radius_m) ** 2
    solver = Solver(m, jm.body.shell_thickness_m, p_scale)
    v0 = solver.V0

    def stop(path):
        p = path.pressure_pa
        peaks = [i for i in range(1, len(p) - 1) if p[i] >= p[i - 1] and p[i] > p[i + 1]]
        return bool(peaks and p[-1] > 1.3 * p[peaks[0]] and p[-1] > p[-2])

    # Fine meshes can stall in the folded part of the path (near-coincident branches): retry
    # with other step limits; the end states and U_s do not depend on the route.
    tries = [(ds, ds_max), (ds, ds_max / 2), (0.7 * ds, 0.75 * ds_max), (ds / 2, ds_max / 3)]
    for k, (ds_k, ds_max_k) in enumerate(tries):
        try:
            path = solver.continuation(ds_k, stop, ds_max=ds_max_k, max_steps=1200)
            break
        except ConvergenceError:
            if k == len(tries) - 1:
                raise
    limit = analysis.first_pressure_maximum(path)
    post = analysis.post_snap_state(path, limit)
    # Resolve the limit point with short steps from the point before it.
    i = limit.index
    gap = float(np.linalg.norm(solver._y(path.points[i + 1]) - solver._y(path.points[i - 1])))
    fine = solver.continuation(
        gap / 16,
        lambda q: len(q.points) > 2 and q.points[-1].pressure_pa < q.points[-2].pressure_pa,
        ds_max=gap / 16,
        max_steps=64,
        start=path.points[i - 1],
    )
    limit = analysis.first_pressure_maximum(fine)
    # Polish the post-snap state at exactly p_c (it lies on a stable, rising branch).
    j = int(np.argmin(np.abs(path.volume_m3 - post.volume_m3)))
    guess = dataclasses.replace(path.points[j], u=post.u)
    state2 = solver.at_pressure(guess, limit.pressure_pa, "post-snap state at p_c")
    e1, e2 = m.energy(limit.u), m.energy(state2.u)
    u_pot = limit.pressure_pa * (state2.volume_m3 - limit.volume_m3) - (e2 - e1)
    vlim = analysis.first_volume_maximum(path, 1)
    return SnapResult(
        snap_pressure_pa=limit.pressure_pa,
        snap_volume_change_m3=limit.volume_m3 - v0,
        post_snap_volume_change_m3=state2.volume_m3 - v0,
        snap_energy_j=float(u_pot),
        snap_energy_trapezoid_j=post.energy_j,
        theta_1_rad=bar_angle_rad(jm, limit.u),
        theta_2_rad=bar_angle_rad(jm, state2.u),
        volume_limit_pressure_pa=None if vlim is None else vlim.pressure_pa,
        volume_limit_volume_change_m3=None if vlim is None else vlim.volume_m3 - v0,
        initial_volume_m3=v0,
        pressure_pa=path.pressure_pa,
        volume_change_m3=path.volume_m3 - v0,
        bar_angle_rad=np.array([bar_angle_rad(jm, q.u) for q in path.points]),
        u_limit=limit.u,
        u_post=state2.u,
        n_dof=len(solver.free),
        n_steps=len(path.points) - 1 + len(fine.points) - 1,
        newton_iterations=solver.iterations,
        wall_time_s=time.perf_counter() - t0,
        path=path,
        solver=solver,
    )
