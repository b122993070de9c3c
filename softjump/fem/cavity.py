"""Cavity volume of the 2D model from its deformed boundary, with dV/du and d2V/du2.

The pressure load is the follower load of the potential -p V(u) (`softjump.fem.model`), so
its load stiffness is -p d2V/du2. Axisymmetric: V = pi int r^2 dz; plane strain:
V = depth int r dz (x, y read as r, z), along chains with the fluid on their left.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from softjump.fem.element import lagrange_1d
from softjump.fem.mesh import Mesh


class Cavity:
    """Pressurised boundary: node chain(s) with the fluid on their left (counter-clockwise)."""

    def __init__(self, mesh: Mesh, chain, kind: str, depth_m: float | None = None):
        """Several chains (a list) are several chambers at one pressure; V is their total.

        `depth_m` (plane strain): the chambers' out-of-plane depth (default: per unit depth).
        """
        chains = chain if isinstance(chain, list) else [chain]
        self.mesh, self.kind = mesh, kind
        self.edges = np.concatenate([mesh.edges(np.asarray(c)) for c in chains])
        self.depth_m = 1.0 if depth_m is None else float(depth_m)
        k = mesh.order
        g, w = np.polynomial.legendre.leggauss(k + 1)
        self._n, self._dn = lagrange_1d(k, g)
        self._w = w
        ed = self.edges
        self._dofs = np.stack([2 * ed, 2 * ed + 1], axis=-1).reshape(len(ed), -1)

    def volume(self, u: np.ndarray, derivatives: bool = False):
        """Cavity volume (m^3; m^2 per unit depth in plane strain), and dV/du, d2V/du2."""
        x = self.mesh.nodes + u.reshape(-1, 2)
        xe = x[self.edges]  # (n, k+1, 2)
        N, dN, w = self._n, self._dn, self._w
        r = np.einsum("qa,ea->eq", N, xe[..., 0])
        dz = np.einsum("qa,ea->eq", dN, xe[..., 1])
        if self.kind == "axisymmetric":
            vol = np.pi * np.einsum("eq,eq,q->", r**2, dz, w)
        else:
            vol = self.depth_m * np.einsum("eq,eq,q->", r, dz, w)
        if not derivatives:
            return vol
        ne, nen = self.edges.shape
        grad_e = np.zeros((ne, nen, 2))
        hess_e = np.zeros((ne, nen, 2, nen, 2))
        if self.kind == "axisymmetric":
            grad_e[..., 0] = 2 * np.pi * np.einsum("eq,qa,eq,q->ea", r, N, dz, w)
            grad_e[..., 1] = np.pi * np.einsum("eq,qa,q->ea", r**2, dN, w)
            hess_e[:, :, 0, :, 0] = 2 * np.pi * np.einsum("qa,qb,eq,q->eab", N, N, dz, w)
            hrz = 2 * np.pi * np.einsum("eq,qa,qb,q->eab", r, N, dN, w)
        else:
            c = self.depth_m
            grad_e[..., 0] = c * np.einsum("qa,eq,q->ea", N, dz, w)
            grad_e[..., 1] = c * np.einsum("eq,qa,q->ea", r, dN, w)
            hrz = np.broadcast_to(c * np.einsum("qa,qb,q->ab", N, dN, w), (ne, nen, nen))
        hess_e[:, :, 0, :, 1] = hrz
        hess_e[:, :, 1, :, 0] = np.swapaxes(hrz, 1, 2)
        d = self._dofs
        n_dof = 2 * self.mesh.n_nodes
        grad = np.zeros(n_dof)
        np.add.at(grad, d.ravel(), grad_e.reshape(ne, -1).ravel())
        m = d.shape[1]
        hess = sp.coo_matrix(
            (
                hess_e.reshape(ne, m, m).ravel(),
                (np.repeat(d, m, axis=1).ravel(), np.tile(d, (1, m)).ravel()),
            ),
            shape=(n_dof, n_dof),
        ).tocsr()
        return vol, grad, hess
