"""OCC geometry and meshing helpers (Netgen): named faces, symmetry cuts, curved P2 meshes."""

from __future__ import annotations

from softjump.fem3d import require

BIG = 1.0  # m: a box edge far larger than any body here


def occ():
    """The netgen.occ module (lazy)."""
    require()
    import netgen.occ as occ_module

    return occ_module


def name_faces(shape, name: str):
    """Give every face of `shape` the boundary name `name`; returns the shape."""
    shape.faces.name = name
    return shape


def half_space(axis: str, keep_positive: bool = True, name: str | None = None):
    """A big box holding one side of the plane axis = 0; its cut face is named `name`."""
    o = occ()
    lo = [-BIG, -BIG, -BIG]
    hi = [BIG, BIG, BIG]
    i = "xyz".index(axis)
    if keep_positive:
        lo[i] = 0.0
    else:
        hi[i] = 0.0
    box = o.Box(o.Pnt(*lo), o.Pnt(*hi))
    if name is not None:
        face = (
            box.faces.Min(getattr(o, axis.upper()))
            if keep_positive
            else box.faces.Max(getattr(o, axis.upper()))
        )
        face.name = name
    return box


def cut_symmetry(shape, axes: str, names: dict[str, str] | None = None):
    """Keep the part of `shape` with coordinate >= 0 along each axis in `axes`.

    The new faces on the plane axis = 0 are named `names[axis]` (default "sym_<axis>").
    """
    names = names or {}
    for axis in axes:
        shape = shape * half_space(axis, True, names.get(axis, f"sym_{axis}"))
    return shape


def mesh(shape, maxh: float, curve_order: int = 2, local: list | None = None):
    """Tetrahedral mesh of `shape` as an ngsolve.Mesh, curved to `curve_order`.

    `local` is a list of (shape_part, maxh) pairs: faces or solids meshed finer.
    """
    ng = require()
    o = occ()
    for part, h in local or []:
        part.maxh = h
    geo = o.OCCGeometry(shape)
    m = ng.Mesh(geo.GenerateMesh(maxh=maxh))
    if curve_order > 1:
        m.Curve(curve_order)
    return m
