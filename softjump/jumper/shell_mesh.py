"""FEM mesh of the jumper's axisymmetric body (tube, cap, film, inward shell) and its bar angle.

Coordinates in metres; z up. `jumper_model` returns a `softjump.fem` Model with its boundary
conditions and cavity set, plus the node indices the post-processing needs.
"""

from __future__ import annotations

import dataclasses
import math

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
