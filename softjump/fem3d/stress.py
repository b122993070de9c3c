"""Cauchy and von Mises stress of a solved fem3d model, and their statistics over surfaces.

sigma = J^-1 P F^T with P = dW/dF of the mixed energy `materials.energy_density` (the energy
the solver's `Variation` differentiates); `materials.cauchy_stress` is its closed form and
`piola_symbolic` NGSolve's own derivative, which the tests compare. The von Mises stress
sqrt(3/2 s:s) of the deviator s does not see the pressure field q (q I has no deviator).

On a surface two readings, both from the volume element beside each boundary face:
- `SurfaceStress.mean_pa`: the area-weighted mean over the reference surface, the integral of
  the element's own (unaveraged) stress (`ngsolve.BoundaryFromVolumeCF`);
- `SurfaceStress.max_pa`: the largest nodal value of the stress averaged at the vertices (P1
  `Set` of the volume field), what a FEM package's "averaged" nephogram shows. At a re-entrant
  edge of the body (a box cavity's edges) the exact field is singular, so this maximum grows
  with refinement; the mean converges.
"""

from __future__ import annotations

import dataclasses
import re

import numpy as np

from softjump.fem3d import materials, require


@dataclasses.dataclass(frozen=True)
class SurfaceStress:
    """Von Mises stress over a set of reference faces (Pa) and their area (m^2)."""

    mean_pa: float
    max_pa: float
    area_m2: float


def _region_cf(model, per_material):
    """A CF built per material region by `per_material(mat)`, on the whole mesh."""
    require()
    cfs = {r: per_material(m) for r, m in model.regions.items()}
    if len(cfs) == 1:
        return next(iter(cfs.values()))
    return model.mesh.MaterialCF(cfs)


def cauchy(model):
    """Cauchy stress CF (Pa) of the model's current state (u, q)."""
    F = materials.deformation_gradient(model.displacement())
    q = model.gf.components[1]
    return _region_cf(model, lambda mat: materials.cauchy_stress(mat, F, q))


def von_mises_of(sigma):
    """sqrt(3/2 s:s), s the deviator of the 3x3 CF `sigma` (Pa)."""
    ng = require()
    s = sigma - (ng.Trace(sigma) / 3.0) * ng.Id(3)
    return ng.sqrt(1.5 * ng.InnerProduct(s, s))


def von_mises(model):
    """Von Mises stress CF (Pa) of the model's current state."""
    return von_mises_of(cauchy(model))


def piola_symbolic(mat: materials.Yeoh, F_values, q_value: float) -> np.ndarray:
    """P = dW/dF (Pa) by NGSolve's symbolic derivative of `materials.energy_density` at the
    constant deformation gradient `F_values` (3x3) and pressure field q: 3x3 array."""
    ng = require()
    params = [[ng.Parameter(float(F_values[i][j])) for j in range(3)] for i in range(3)]
    F = ng.CoefficientFunction(tuple(p for row in params for p in row), dims=(3, 3))
    w = materials.energy_density(mat, F, ng.Parameter(q_value))
    mesh = ng.Mesh(ng.unit_cube.GenerateMesh(maxh=1.0))
    mip = mesh(0.5, 0.5, 0.5)
    return np.array([[w.Diff(params[i][j])(mip) for j in range(3)] for i in range(3)])


def cauchy_at(mat: materials.Yeoh, F_values, q_value: float) -> np.ndarray:
    """`materials.cauchy_stress` (Pa) at a constant F and q: 3x3 array."""
    ng = require()
    F = ng.CoefficientFunction(tuple(float(x) for row in F_values for x in row), dims=(3, 3))
    sigma = materials.cauchy_stress(mat, F, ng.CoefficientFunction(q_value))
    mesh = ng.Mesh(ng.unit_cube.GenerateMesh(maxh=1.0))
    return np.array(sigma(mesh(0.5, 0.5, 0.5))).reshape(3, 3)


def nodal(model, cf, order: int = 1):
    """P`order` H1 GridFunction of `cf`, averaged at shared vertices (NGSolve's `Set`)."""
    ng = require()
    gf = ng.GridFunction(ng.H1(model.mesh, order=order))
    gf.Set(cf)
    return gf


def boundary_vertices(mesh, boundaries: str) -> np.ndarray:
    """Vertex numbers of the boundary faces whose name fully matches the regex `boundaries`."""
    ng = require()
    pattern = re.compile(boundaries)
    out = set()
    for el in mesh.Elements(ng.BND):
        if pattern.fullmatch(el.mat):
            out.update(v.nr for v in el.vertices)
    return np.array(sorted(out), dtype=int)


def surface(
    model, boundaries: str, vm=None, vm_nodal=None, weight=None, vertex_mask=None
) -> SurfaceStress:
    """Area-weighted mean and vertex-averaged maximum of the von Mises stress over the
    reference faces named by the regex `boundaries`.

    Args:
        vm, vm_nodal: the von Mises CF and its `nodal` field, to reuse (Pa).
        weight: a 0/1 CF restricting the faces (e.g. one quadrant); None: all of them.
        vertex_mask: the same restriction for the maximum, a function of the (n, 3) vertex
            coordinates (m) returning booleans.
    """
    ng = require()
    mesh = model.mesh
    vm = von_mises(model) if vm is None else vm
    region = mesh.Boundaries(boundaries)
    w = ng.CoefficientFunction(1.0) if weight is None else weight
    area = float(ng.Integrate(w, mesh, ng.BND, definedon=region))
    if area <= 0.0:
        raise ValueError(f"no faces match {boundaries!r}: area {area!r} m^2")
    total = float(ng.Integrate(ng.BoundaryFromVolumeCF(vm) * w, mesh, ng.BND, definedon=region))
    gf = nodal(model, vm) if vm_nodal is None else vm_nodal
    verts = boundary_vertices(mesh, boundaries)
    if vertex_mask is not None:
        xyz = np.array([mesh.vertices[int(i)].point for i in verts])
        verts = verts[np.asarray(vertex_mask(xyz), dtype=bool)]
    values = gf.vec.FV().NumPy()[verts]
    return SurfaceStress(total / area, float(values.max()), area)


def volume_mean(model, vm, indicator) -> float:
    """Volume-weighted mean of `vm` over the reference material where `indicator` (a 0/1 CF)
    is 1 (Pa)."""
    ng = require()
    vol = float(ng.Integrate(indicator, model.mesh))
    if vol <= 0.0:
        raise ValueError(f"empty volume: {vol!r} m^3")
    return float(ng.Integrate(vm * indicator, model.mesh)) / vol
