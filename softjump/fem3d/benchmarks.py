"""3D benchmark models with closed forms: thick sphere, thick tube (plane strain), block.

Closed forms are `softjump.fem.benchmarks`' (incompressible neo-Hookean). Each benchmark reads
the inner stretch off the FEM's own cavity volume (lambda_a = (V / V0)^(1/3) for the sphere,
(V / V0)^(1/2) for the tube, V0 the meshed volume), so the comparison measures the mechanics,
not the faceting of the initial surface.
"""

from __future__ import annotations

import dataclasses

from softjump.fem import benchmarks as closed
from softjump.fem3d import geometry, materials, solver


@dataclasses.dataclass
class PressureCheck:
    """FEM pressures beside the closed form at the FEM's own inner stretches."""

    pressures_pa: list[float]
    stretches: list[float]
    exact_pa: list[float]
    n_dof: int

    @property
    def relative_errors(self) -> list[float]:
        """p_FEM / p_exact - 1 at each point."""
        return [p / e - 1.0 for p, e in zip(self.pressures_pa, self.exact_pa, strict=True)]


def sphere_octant(inner_m: float, outer_m: float, maxh_m: float, mu_pa: float) -> solver.Model:
    """One octant of a thick sphere (three symmetry planes), cavity = inner face."""
    o = geometry.occ()
    outer = geometry.name_faces(o.Sphere(o.Pnt(0, 0, 0), outer_m), "outer")
    inner = geometry.name_faces(o.Sphere(o.Pnt(0, 0, 0), inner_m), "inner")
    shape = geometry.cut_symmetry(outer - inner, "xyz")
    shape.solids.name = "rubber"
    mesh = geometry.mesh(shape, maxh_m)
    fixed = {"x": "sym_x", "y": "sym_y", "z": "sym_z"}
    return solver.Model(mesh, {"rubber": materials.neo_hookean(mu_pa)}, fixed, "inner")


def tube_quarter(
    inner_m: float, outer_m: float, height_m: float, maxh_m: float, mu_pa: float
) -> solver.Model:
    """A quarter of a thick tube slice, both end planes held in z (plane strain)."""
    o = geometry.occ()
    outer = geometry.name_faces(o.Cylinder(o.Pnt(0, 0, 0), o.Z, outer_m, height_m), "outer")
    outer.faces.Min(o.Z).name = "ends"
    outer.faces.Max(o.Z).name = "ends"
    hole = geometry.name_faces(o.Cylinder(o.Pnt(0, 0, 0), o.Z, inner_m, height_m), "inner")
    cyl = outer - hole
    shape = geometry.cut_symmetry(cyl, "xy")
    shape.solids.name = "rubber"
    mesh = geometry.mesh(shape, maxh_m)
    fixed = {"x": "sym_x", "y": "sym_y", "z": "ends"}
    return solver.Model(
        mesh, {"rubber": materials.neo_hookean(mu_pa)}, fixed, "inner", cavity_dims=(0, 1)
    )


def inflate(model: solver.Model, pressures_pa, kind: str, inner_m: float, outer_m: float, mu_pa):
    """Pressure-controlled inflation; closed-form pressure at each FEM stretch."""
    dims = 3 if kind == "sphere" else 2
    v0 = model.volume()
    exact_fn = closed.thick_sphere_pressure if kind == "sphere" else closed.thick_cylinder_pressure
    ps, ls, ex = [], [], []
    for state in model.march("pressure", pressures_pa):
        lam = (state.volume_m3 / v0) ** (1.0 / dims)
        ps.append(state.pressure_pa)
        ls.append(lam)
        ex.append(exact_fn(mu_pa, inner_m, outer_m, lam))
    return PressureCheck(ps, ls, ex, model.n_dof)


def block_uniaxial(
    nominal_stress_pa: float, mu_pa: float, side_m: float = 1e-3, maxh_m: float = 0.5e-3
) -> tuple[float, float, solver.Model]:
    """An eighth of a cube under a dead nominal stress on its x face: (lambda_x, lambda_y)."""
    ng = solver.require()
    o = geometry.occ()
    box = o.Box(o.Pnt(0, 0, 0), o.Pnt(side_m, side_m, side_m))
    box.faces.name = "free"
    for axis in "xyz":
        box.faces.Min(getattr(o, axis.upper())).name = f"sym_{axis}"
    box.faces.Max(o.X).name = "loaded"
    box.solids.name = "rubber"
    mesh = geometry.mesh(box, maxh_m, curve_order=1)
    model = solver.Model(
        mesh,
        {"rubber": materials.neo_hookean(mu_pa)},
        {"x": "sym_x", "y": "sym_y", "z": "sym_z"},
        None,
    )
    load = ng.Parameter(0.0)
    model.add_energy(lambda m: -load * m.u[0], ng.ds(definedon=mesh.Boundaries("loaded")))
    n = 8
    for k in range(1, n + 1):
        load.Set(nominal_stress_pa * k / n)
        model.newton("pressure")
    u = model.displacement()
    ux = ng.Integrate(u[0], mesh, ng.BND, definedon=mesh.Boundaries("loaded")) / side_m**2
    return 1.0 + ux / side_m, _face_mean_stretch(model, side_m), model


def _face_mean_stretch(model: solver.Model, side_m: float) -> float:
    ng = model.ng
    u = model.displacement()
    # the point (side, side, side)/2 on the face y = side lies in "free"; sample there
    mip = model.mesh(side_m / 2, side_m, side_m / 2, ng.BND)
    return 1.0 + u(mip)[1] / side_m
