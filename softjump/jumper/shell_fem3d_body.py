"""The jumper's body in 3D for `shell_fem3d`: the OCC solid with the T-incision (a half model;
uncut, a 90 deg wedge), its mesh, materials, supports, slit contact and deflection control."""

from __future__ import annotations

import math

from softjump.fem3d import constraints, geometry, materials, solver
from softjump.jumper import body as jumper_body
from softjump.jumper import shell_calibration

SLIT_WIDTH_M = 0.1e-3  # ASSUMPTION: kerf of the horizontal branch's cut
BULK_RATIO = materials.DEFAULT_BULK_RATIO


def _maxh(refinement: float) -> tuple[float, float, float]:
    """(global, shell, film) maximum element sizes, m."""
    b = jumper_body.BODY
    film = refinement - 0.5 if refinement >= 1.5 else min(refinement, 1.0)
    return (
        2.0e-3 / refinement,
        b.shell_thickness_m / refinement,
        b.film_thickness_m / film,
    )


def shape(incision: bool, refinement: float):
    """OCC solid: the body revolved by 180 deg (cut) or 90 deg (uncut), faces named."""
    o = geometry.occ()
    b = jumper_body.BODY
    R, th, ti = b.shell_radius_m, b.shell_polar_angle_rad, b.shell_thickness_m
    tf, ro, to = b.film_thickness_m, b.tube_inner_radius_m, b.tube_thickness_m
    ho, tc = b.tube_height_m, b.cap_thickness_m
    zc = tf - (R + ti / 2) * math.cos(th)  # as softjump.fem.shell_fem.jumper_model

    def pt(r, phi):
        return (r * math.sin(phi), zc + r * math.cos(phi))

    def plane():
        return o.WorkPlane(o.Axes((0, 0, 0), n=-o.Y, h=o.X))

    centre = o.Pnt(0.0, 0.0, zc)

    def cone(phi):
        h = 2.0 * R
        c = o.Cone(o.gp_Ax2(centre, o.Z), 0.0, h * math.tan(phi), h, 2.0 * math.pi)
        c.faces.name = "cone"
        return c

    def sphere_shell():
        outer = geometry.name_faces(o.Sphere(centre, R + ti / 2), "shell_outer")
        inner = geometry.name_faces(o.Sphere(centre, R - ti / 2), "shell_inner")
        return outer - inner

    # ASSUMPTION as the 2D model: the shell's rim face is the radial cone at polar angle theta;
    # the vertical branch ends at polar angle l_1 / r_i (arc length on the mid-surface).
    phi1 = jumper_body.INCISION_L1_M / R
    inner_piece = sphere_shell() * cone(phi1)
    outer_piece = sphere_shell() * cone(th) - cone(phi1)
    ai, ao = pt(R - ti / 2, th), pt(R + ti / 2, th)
    wp = plane()
    wp.MoveTo(*ai).LineTo(ro, 0.0, name="film_bottom").LineTo(ro, tf, name="film_tube")
    wp.LineTo(*ao, name="film_top").LineTo(*ai, name="rim")
    axis = o.Axis((0, 0, 0), o.Z)
    film = wp.Face().Revolve(axis, 360.0)
    wp = plane()
    wp.MoveTo(ro, 0.0).LineTo(ro + to, 0.0, name="foot").LineTo(ro + to, ho, name="tube_outer")
    wp.LineTo(ro, ho, name="cap_tube").LineTo(ro, tf, name="tube_inner")
    wp.LineTo(ro, 0.0, name="film_tube")
    tube = wp.Face().Revolve(axis, 360.0)
    cap = geometry.name_faces(o.Cylinder(o.Pnt(0, 0, ho), o.Z, ro + to, tc), "cap_outer")
    cap.faces.Min(o.Z).name = "cap_bottom"
    cap.faces.Max(o.Z).name = "cap_top"
    for solid, name in ((inner_piece, "shell"), (outer_piece, "shell"), (film, "shell")):
        solid.solids.name = name
    tube.solids.name = "shell"
    cap.solids.name = "cap"
    parts = [inner_piece, outer_piece, film, tube, cap]
    axes = "y" if incision else "xy"
    parts = [geometry.cut_symmetry(part, axes) for part in parts]
    if incision:
        for f in parts[0].faces:
            if f.name == "sym_y" and f.center.x > 0.0:
                f.name = "branch"  # the vertical branch's slit face, y = 0, x > 0
        # horizontal branch: a slot through the shell near the pole, |x| < w/2, y < y_end
        y_end = (R + ti) * math.sin(0.5 * jumper_body.INCISION_L2_M / R)
        w = 0.5 * SLIT_WIDTH_M
        slot = o.Box(o.Pnt(-w, -1e-3, zc + R - 2 * ti), o.Pnt(w, y_end, zc + R + 2 * ti))
        slot.faces.name = "slot"
        parts[0] = parts[0] - slot
        for f in parts[0].faces:
            if f.name == "slot":
                if abs(abs(f.center.x) - w) < 1e-3 * w:
                    f.name = "slit_minus" if f.center.x < 0.0 else "slit_plus"
                else:
                    f.name = "slot_end"
        parts[0].solids.name = "shell"
    body = o.Glue(parts)
    for f in body.faces:
        if f.name == "cap_bottom" and math.hypot(f.center.x, f.center.y) > 0.9 * ro:
            f.name = "cap_tube"
    gmax, hshell, hfilm = _maxh(refinement)
    for f in body.faces:
        if f.name in ("shell_outer", "shell_inner"):
            f.maxh = hshell
        if f.name in ("film_top", "film_bottom"):
            f.maxh = hfilm
        if f.name in ("slit_minus", "slit_plus", "slot_end"):
            f.maxh = min(hshell, 4.0 * SLIT_WIDTH_M / min(refinement, 1.0))
    return body, gmax


def model(refinement: float, incision: bool) -> solver.Model:
    """The cut half body (or the uncut 90 deg wedge) with its supports, contact and control."""
    body, gmax = shape(incision, refinement)
    mesh = geometry.mesh(body, gmax)
    scale = shell_calibration.PRESSURE_SCALE
    shell = materials.neo_hookean(jumper_body.SHELL_SHEAR_MODULUS_PA * scale, BULK_RATIO)
    cap = materials.neo_hookean(jumper_body.CAP_SHEAR_MODULUS_PA * scale, BULK_RATIO)
    fixed = {"y": "sym_y"}
    if not incision:
        fixed["x"] = "sym_x"
    walls = "shell_outer|film_top|tube_inner|cap_bottom"
    m = solver.Model(mesh, {"shell": shell, "cap": cap}, fixed, walls, n_scalars=3)
    mu, length = shell.shear_modulus_pa, jumper_body.BODY.shell_radius_m
    constraints.mean_zero(m, "foot", 2, 0)
    if incision:
        constraints.mean_zero(m, "foot", 0, 1)
        ng = m.ng
        m.add_energy(
            lambda mm: mm.scalars[2] * (ng.z * mm.u[0] - ng.x * mm.u[2]),
            ng.ds(definedon=mesh.Boundaries("foot")),
        )
        constraints.half_space_contact(m, "branch", 1, 1.0, mu, length)
        constraints.half_space_contact(m, "slit_plus", 0, 1.0, mu, length)
        constraints.half_space_contact(m, "slit_minus", 0, -1.0, mu, length)
    m.held_scalars = () if incision else (1, 2)
    m.set_displacement_control(2, "shell_inner", sign=-1.0)
    m.incision = incision
    return m
