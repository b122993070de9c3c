"""Cavity pressure as a follower load: the potential -p V(u), V the deformed cavity volume.

V = -(1/3) int (X + u) . cof(F) N dA over the cavity's walls, N the body's outward reference
normal (it points into the cavity, hence the sign), F = I + grad_s u on the surface (the
tangential gradient is all cof(F) N needs). Faces of the cavity that lie on a symmetry plane
through the origin add nothing (x . n = 0 there), so half and quarter models need no closing
faces: the origin must lie on every symmetry plane the cavity is cut by. The variation of
-p V is the follower pressure p cof(F) N (exact, with its load stiffness).
"""

from __future__ import annotations


def volume_density(u, dims: tuple[int, ...] = (0, 1, 2)):
    """Integrand of V over the cavity's walls (m^3 per m^2 of reference surface).

    `dims` are the coordinates the divergence theorem uses: (0, 1) for a plane-strain slice,
    whose cavity ends on the planes z = const (held in z) then add nothing.
    """
    import ngsolve as ng

    n = ng.specialcf.normal(3)
    F = ng.Id(3) + ng.Grad(u).Trace()
    xs = [ng.x, ng.y, ng.z]
    x = ng.CoefficientFunction(tuple((xs[i] + u[i]) if i in dims else 0.0 for i in range(3)))
    return -1.0 / len(dims) * ng.InnerProduct(x, ng.Cof(F) * n)
