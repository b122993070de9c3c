"""FEM mesh and snap analysis of the jumper's axisymmetric body (tube, cap, film, inward shell).

Coordinates in metres; z up. `jumper_model` returns a `softjump.fem` Model with its boundary
conditions and cavity set, plus the node indices the post-processing needs; `jumper_snap` and
`syringe_snap` trace the p-V path through the snap (seed 000 §2.2, Fig. 1B).
"""

from __future__ import annotations

import dataclasses
import math
import time

import numpy as np

from softjump.fem import material, mesh
from softjump.fem.model import Model
from softjump.validation import InputError, non_negative, positive


@dataclasses.dataclass(frozen=True)
class JumperBody:
    """Axisymmetric jumper actuator: tube, top cap, film and the inward spherical shell (m, rad).

    Layout (our reading of seed 000 section 2.2, README "Jumper"): the tube wall spans
    r in [r_o, r_o + t_o], z in [0, h_o]; the cap, thickness t, sits on top of it (z in
    [h_o, h_o + t]); the shell's mid-surface is a sphere of radius r_i cut at polar angle theta,
    bulging upward into the cavity; the film, thickness t_f at the tube, is the annulus
    z in [0, t_f] joining the shell's rim face to the tube's foot.
    """

    tube_thickness_m: float
    tube_inner_radius_m: float
    tube_height_m: float
    cap_thickness_m: float
    shell_radius_m: float
    shell_polar_angle_rad: float
    shell_thickness_m: float
    film_thickness_m: float
    # Junction fillets (our reading of the moulded junction, seed 000 Fig. 1A lost): straight
    # fillets of equal legs (m) in the two re-entrant cavity corners of the film, where its top
    # meets the shell's outer face (rim) and where it meets the tube's inner wall (foot). 0: none.
    rim_fillet_m: float = 0.0
    foot_fillet_m: float = 0.0

    def check(self) -> None:
        fillets = ("rim_fillet_m", "foot_fillet_m")
        for f in dataclasses.fields(self):
            if f.name in fillets:
                non_negative(f.name, getattr(self, f.name), "m")
                continue
            positive(f.name, getattr(self, f.name), "rad" if f.name.endswith("rad") else "m")
        if not 0 < self.shell_polar_angle_rad < math.pi / 2:
            raise InputError(
                f"shell polar angle must be in (0, pi/2) rad, got {self.shell_polar_angle_rad!r}"
            )
        if self.shell_thickness_m >= self.shell_radius_m:
            raise InputError(
                f"shell thickness must be < shell radius, got {self.shell_thickness_m!r} m >= "
                f"{self.shell_radius_m!r} m"
            )
        rim_outer = (self.shell_radius_m + self.shell_thickness_m / 2) * math.sin(
            self.shell_polar_angle_rad
        )
        if rim_outer >= self.tube_inner_radius_m:
            raise InputError(
                f"shell rim (outer radius {rim_outer!r} m) must lie inside the tube "
                f"(inner radius {self.tube_inner_radius_m!r} m)"
            )
        rise = (self.shell_radius_m + self.shell_thickness_m / 2) * (
            1 - math.cos(self.shell_polar_angle_rad)
        )
        if rise + self.film_thickness_m >= self.tube_height_m:
            raise InputError(f"shell (rise {rise!r} m) does not fit under the cap")
        film_width = self.tube_inner_radius_m - rim_outer
        if self.rim_fillet_m + self.foot_fillet_m >= 0.9 * film_width:
            raise InputError(
                f"junction fillets {self.rim_fillet_m!r} m + {self.foot_fillet_m!r} m leave no "
                f"flat film (film top {film_width!r} m wide)"
            )
        arc = (self.shell_radius_m + self.shell_thickness_m / 2) * self.shell_polar_angle_rad
        if self.rim_fillet_m >= 0.5 * arc:
            raise InputError(f"rim fillet {self.rim_fillet_m!r} m exceeds half the shell")


@dataclasses.dataclass
class JumperModel:
    model: Model
    hinge_node: int  # shell rim, mid-surface (nearest node)
    pole_node: int  # shell pole, mid-surface
    body: JumperBody
    # The rim's mid-surface point as a weighted sum of nodes (exact where a node sits there).
    hinge_nodes: tuple[int, ...] = ()
    hinge_weights: tuple[float, ...] = ()


def _coons(bottom, top, left, right) -> mesh.Mapping:
    """Transfinite (Coons) map from four edge curves c(s) -> (x, y) arrays (corners shared)."""

    def mapping(s, t):
        b, tp, lf, rt = (
            np.asarray(c(u)) for c, u in ((bottom, s), (top, s), (left, t), (right, t))
        )
        c00, c10, c01, c11 = (
            np.asarray(c(np.array(v)))
            for c, v in ((bottom, 0.0), (bottom, 1.0), (top, 0.0), (top, 1.0))
        )
        xy = (
            (1 - t) * b
            + t * tp
            + (1 - s) * lf
            + s * rt
            - (
                (1 - s) * (1 - t) * c00[..., None, None]
                + s * (1 - t) * c10[..., None, None]
                + (1 - s) * t * c01[..., None, None]
                + s * t * c11[..., None, None]
            )
        )
        return xy[0], xy[1]

    return mapping


def _segment(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return lambda u: np.stack([a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])])


def _arc(center, rho, phi0, phi1):
    return lambda u: np.stack(
        [
            center[0] + rho * np.sin(phi0 + u * (phi1 - phi0)),
            center[1] + rho * np.cos(phi0 + u * (phi1 - phi0)),
        ]
    )


def jumper_model(
    body: JumperBody,
    shell: material.Material,
    cap: material.Material,
    refinement: int = 2,
) -> JumperModel:
    """Q9 mesh of the jumper body; `refinement` scales every element count (1 = coarse).

    Elements through every wall: 2 * refinement; along the shell's meridian 12 * refinement
    (graded 3:1 toward the rim, where the hinge bends most). Junction fillets (body.rim_fillet_m,
    body.foot_fillet_m) are straight, equal-legged, and meshed into the neighbouring blocks.
    """
    body.check()
    if refinement < 1:
        raise InputError(f"mesh refinement must be >= 1, got {refinement!r}")
    n = int(refinement)
    nt = 2 * n  # through the thickness of shell, film and tube
    R, th, ti = body.shell_radius_m, body.shell_polar_angle_rad, body.shell_thickness_m
    tf, ro, to = body.film_thickness_m, body.tube_inner_radius_m, body.tube_thickness_m
    ho, tc = body.tube_height_m, body.cap_thickness_m
    sr, sf = body.rim_fillet_m, body.foot_fillet_m
    # The shell's rim face is the radial segment at polar angle theta; the sphere is placed so
    # its outer corner is at z = t_f, level with the film's top (with the seed's values its
    # inner corner is then at z = 0: t_i cos(theta) = t_f).
    zc = tf - (R + ti / 2) * math.cos(th)
    a_in = (R - ti / 2) * np.array([math.sin(th), math.cos(th)]) + [0.0, zc]
    a_out = (R + ti / 2) * np.array([math.sin(th), math.cos(th)]) + [0.0, zc]
    mid = 0.5 * (a_in + a_out)  # rim, mid-surface
    b = mesh.MeshBuilder(2)
    cavity = ["shell_outer"]
    if sr <= 0.0:
        b.block(
            "shell",
            mesh.polar((0.0, zc), R - ti / 2, R + ti / 2, 0.0, th),
            12 * n,
            nt,
            sides={"t1": "shell_outer", "s0": "shell_pole", "s1": "shell_rim"},
            s_dist=mesh.grading(1 / 3),
        )
        film_left = (tuple(a_in), tuple(a_out))
        film_x0 = a_out[0]
    else:
        # Rim fillet: a straight chamfer from S on the shell's outer face (arc length sr above
        # the rim corner) to F on the film top (sr out from it). The rim strip of the shell
        # between polar angle phi_s and theta is extended radially to the chamfer (block A);
        # the film under the chamfer is block B; their common edge is the rim face's line
        # from a_in through a_out to X on the chamfer.
        phi_s = th - sr / (R + ti / 2)
        s_pt = (R + ti / 2) * np.array([math.sin(phi_s), math.cos(phi_s)]) + [0.0, zc]
        s_in = (R - ti / 2) * np.array([math.sin(phi_s), math.cos(phi_s)]) + [0.0, zc]
        f_pt = np.array([a_out[0] + sr, tf])
        d_rim = (a_out - a_in) / np.linalg.norm(a_out - a_in)
        d_ch = f_pt - s_pt
        # a_in + lam d_rim = s_pt + mu d_ch
        lam, _mu = np.linalg.solve(np.stack([d_rim, -d_ch], axis=1), s_pt - a_in)
        x_pt = a_in + lam * d_rim
        nrim = max(2, round(12 * n * 0.25))  # elements along the rim strip
        b.block(
            "shell",
            mesh.polar((0.0, zc), R - ti / 2, R + ti / 2, 0.0, phi_s),
            12 * n,
            nt,
            sides={"t1": "shell_outer", "s0": "shell_pole"},
            s_dist=mesh.grading(1 / 3),
        )
        b.block(
            "shell",
            _coons(
                _arc((0.0, zc), R - ti / 2, phi_s, th),
                _segment(s_pt, x_pt),
                _segment(s_in, s_pt),
                _segment(a_in, x_pt),
            ),
            nrim,
            nt,
            sides={"t1": "rim_fillet_shell", "s1": "shell_rim"},
        )
        f_bottom = np.array([f_pt[0], 0.0])
        b.block(
            "shell",
            mesh.bilinear(tuple(a_in), tuple(f_bottom), tuple(f_pt), tuple(x_pt)),
            n,
            nt,
            sides={"t1": "rim_fillet_film"},
        )
        cavity += ["rim_fillet_shell", "rim_fillet_film"]
        film_left = (tuple(f_bottom), tuple(f_pt))
        film_x0 = f_pt[0]
    # Film: from the shell's rim face (or the rim fillet) to the tube's inner wall (or the foot
    # fillet), spanning z in [0, t_f]; its top face continues the cavity wall.
    x2 = ro - sf
    nfilm = (
        2 * n
        if sr <= 0.0 and sf <= 0.0
        else max(n, round(2 * n * (x2 - film_x0) / (ro - a_out[0])))
    )
    b.block(
        "shell",
        mesh.bilinear(film_left[0], (x2, 0.0), (x2, tf), film_left[1]),
        nfilm,
        nt,
        sides={"t1": "film_top"},
    )
    cavity.append("film_top")
    zf = tf + sf  # top of the foot (the tube's inner wall starts here)
    if sf > 0.0:
        b.block(
            "shell",
            mesh.bilinear((x2, 0.0), (ro, 0.0), (ro, zf), (x2, tf)),
            n,
            nt,
            sides={"t1": "foot_fillet"},
        )
        cavity.append("foot_fillet")
    b.block(
        "shell",
        mesh.bilinear((ro, 0.0), (ro + to, 0.0), (ro + to, zf), (ro, zf)),
        nt,
        nt,
    )
    nz = max(6 * n, round((ho - zf) / to * nt / 1.5))
    b.block(
        "shell",
        mesh.bilinear((ro, zf), (ro + to, zf), (ro + to, ho), (ro, ho)),
        nt,
        nz,
        sides={"s0": "tube_inner"},
        t_dist=_both_ends(2.0),
    )
    cavity += ["tube_inner", "-cap_bottom"]
    ncap_t = max(2, round(nt * tc / to / 1.5))
    b.block(
        "cap", mesh.bilinear((ro, ho), (ro + to, ho), (ro + to, ho + tc), (ro, ho + tc)), nt, ncap_t
    )
    b.block(
        "cap",
        mesh.bilinear((0.0, ho), (ro, ho), (ro, ho + tc), (0.0, ho + tc)),
        8 * n,
        ncap_t,
        sides={"t0": "cap_bottom"},
        s_dist=mesh.grading(1 / 3),
    )
    msh = b.build()
    model = Model(msh, {"shell": shell, "cap": cap}, "axisymmetric")
    model.fix_axis(1e-12 * ro)
    # One z dof against rigid translation (the pressure load is self-equilibrated).
    foot = model.nodes_where(lambda x, y: (np.abs(x - ro - to) < 1e-9) & (np.abs(y) < 1e-9))
    model.fix(foot[:1], (1,))
    model.set_cavity(msh.chain(*cavity))
    rim = msh.chains["shell_rim"]
    pole = msh.chains["shell_pole"]
    # The rim's mid-surface point on the rim chain (a straight segment from a_in): linear
    # interpolation between the two chain nodes around it.
    xr = msh.nodes[rim]
    dist = np.linalg.norm(xr - a_in, axis=1)
    target = float(np.linalg.norm(mid - a_in))
    k = int(np.clip(np.searchsorted(dist, target), 1, len(rim) - 1))
    w = (target - dist[k - 1]) / (dist[k] - dist[k - 1])
    nearest = int(rim[k] if w > 0.5 else rim[k - 1])
    return JumperModel(
        model,
        nearest,
        int(pole[len(pole) // 2]),
        body,
        hinge_nodes=(int(rim[k - 1]), int(rim[k])),
        hinge_weights=(float(1 - w), float(w)),
    )


def _both_ends(ratio: float):
    """Distribution on [0, 1] refined toward both ends (middle elements `ratio` times larger)."""
    g = mesh.grading(ratio)

    def dist(s):
        s = np.asarray(s, dtype=float)
        return np.where(s <= 0.5, 0.5 * g(2 * s), 1.0 - 0.5 * g(2 * (1 - s)))

    return dist


def bar_angle_rad(jm: JumperModel, u: np.ndarray) -> float:
    """Angle between the bar (rim -> pole chord of the shell's mid-surface) and the +z axis.

    Our reading of seed 000 section 3.2's theta_1/theta_2: the frame's reference direction is
    the tube axis pointing to the cap; 60 deg undeformed, 90 deg flat, > 90 deg inverted.
    """
    x = jm.model.mesh.nodes + u.reshape(-1, 2)
    hinge = (
        sum(w * x[i] for i, w in zip(jm.hinge_nodes, jm.hinge_weights, strict=True))
        if jm.hinge_nodes
        else x[jm.hinge_node]
    )
    bar = x[jm.pole_node] - hinge
    return float(
        math.atan2(-bar[0], bar[1]) if bar[0] < 0 else math.pi - math.atan2(bar[0], bar[1])
    )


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
