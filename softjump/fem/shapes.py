"""Mesh generators for the bodies the calibrations need (axisymmetric jumper body, ...).

Coordinates in metres; z up. Each generator returns a Model with its boundary conditions and
its cavity set, plus the node indices the post-processing needs.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from softjump.fem import material, mesh
from softjump.fem.model import Model
from softjump.validation import InputError, positive


@dataclasses.dataclass(frozen=True)
class JumperBody:
    """Axisymmetric jumper actuator: tube, top cap, film and the inward spherical shell (m, rad).

    Layout (our reading of seed 000 section 2.2, README "Jumper"): the tube wall spans
    r in [r_o, r_o + t_o], z in [0, h_o]; the cap, thickness t, sits on top of it (z in
    [h_o, h_o + t]); the shell's mid-surface is a sphere of radius r_i cut at polar angle theta,
    bulging upward into the cavity; the film, thickness t_f, is the flat annulus z in [0, t_f]
    joining the shell's rim face to the tube's foot.
    """

    tube_thickness_m: float
    tube_inner_radius_m: float
    tube_height_m: float
    cap_thickness_m: float
    shell_radius_m: float
    shell_polar_angle_rad: float
    shell_thickness_m: float
    film_thickness_m: float

    def check(self) -> None:
        for f in dataclasses.fields(self):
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


@dataclasses.dataclass
class JumperModel:
    model: Model
    hinge_node: int  # shell rim, mid-surface
    pole_node: int  # shell pole, mid-surface
    body: JumperBody


def jumper_model(
    body: JumperBody,
    shell: material.Material,
    cap: material.Material,
    refinement: int = 2,
) -> JumperModel:
    """Q9 mesh of the jumper body; `refinement` scales every element count (1 = coarse).

    Elements through every wall: 2 * refinement; along the shell's meridian 12 * refinement
    (graded 3:1 toward the rim, where the hinge bends most).
    """
    body.check()
    if refinement < 1:
        raise InputError(f"mesh refinement must be >= 1, got {refinement!r}")
    n = int(refinement)
    nt = 2 * n  # through the thickness of shell, film and tube
    R, th, ti = body.shell_radius_m, body.shell_polar_angle_rad, body.shell_thickness_m
    tf, ro, to = body.film_thickness_m, body.tube_inner_radius_m, body.tube_thickness_m
    ho, tc = body.tube_height_m, body.cap_thickness_m
    # The rim face's inner corner sits at z = 0 and the film's mid-plane... the rim face is the
    # radial segment at polar angle theta; place the sphere so its outer corner is at z = t_f.
    zc = tf - (R + ti / 2) * math.cos(th)
    a_in = (R - ti / 2) * np.array([math.sin(th), math.cos(th)]) + [0.0, zc]
    a_out = (R + ti / 2) * np.array([math.sin(th), math.cos(th)]) + [0.0, zc]
    b = mesh.MeshBuilder(2)
    b.block("shell", mesh.polar((0.0, zc), R - ti / 2, R + ti / 2, 0.0, th), 12 * n, nt,
            sides={"t1": "shell_outer", "s0": "shell_pole", "s1": "shell_rim"},
            s_dist=mesh.grading(1 / 3))
    foot_lo = (a_in[0], a_in[1])
    b.block("shell", mesh.bilinear(foot_lo, (ro, foot_lo[1]), (ro, tf), tuple(a_out)),
            2 * n, nt, sides={"t1": "film_top"})
    b.block("shell", mesh.bilinear((ro, foot_lo[1]), (ro + to, foot_lo[1]), (ro + to, tf), (ro, tf)),
            nt, nt)
    nz = max(6 * n, int(round((ho - tf) / to * nt / 1.5)))
    b.block("shell", mesh.bilinear((ro, tf), (ro + to, tf), (ro + to, ho), (ro, ho)), nt, nz,
            sides={"s0": "tube_inner"}, t_dist=_both_ends(2.0))
    ncap_t = max(2, int(round(nt * tc / to / 1.5)))
    b.block("cap", mesh.bilinear((ro, ho), (ro + to, ho), (ro + to, ho + tc), (ro, ho + tc)), nt, ncap_t)
    b.block("cap", mesh.bilinear((0.0, ho), (ro, ho), (ro, ho + tc), (0.0, ho + tc)), 8 * n, ncap_t,
            sides={"t0": "cap_bottom"}, s_dist=mesh.grading(1 / 3))
    msh = b.build()
    model = Model(msh, {"shell": shell, "cap": cap}, "axisymmetric")
    model.fix_axis(1e-12 * ro)
    # One z dof against rigid translation (the pressure load is self-equilibrated).
    foot = model.nodes_where(lambda x, y: (np.abs(x - ro - to) < 1e-9) & (np.abs(y - foot_lo[1]) < 1e-9))
    model.fix(foot[:1], (1,))
    model.set_cavity(msh.chain("shell_outer", "film_top", "tube_inner", "-cap_bottom"))
    rim = msh.chains["shell_rim"]
    pole = msh.chains["shell_pole"]
    return JumperModel(model, int(rim[len(rim) // 2]), int(pole[len(pole) // 2]), body)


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
    bar = x[jm.pole_node] - x[jm.hinge_node]
    return float(math.atan2(-bar[0], bar[1]) if bar[0] < 0 else math.pi - math.atan2(bar[0], bar[1]))
