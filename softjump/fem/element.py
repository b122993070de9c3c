"""Reference-element operators of the 2D model, built once per mesh.

Lagrange shape functions on the quadrilateral, Gauss quadrature weights (x 2 pi R or the
element depth), the B matrices that map element dofs to the deformation-gradient components
(F11, F12, F21, F22, F33), and the stiffness matrix's fixed sparsity (a COO -> CSR map, so
assembly is one bincount).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import scipy.sparse as sp

from softjump.fem.mesh import Mesh
from softjump.validation import InputError


def lagrange_1d(order: int, xi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lagrange shape functions and derivatives on [-1, 1] at points xi (equispaced nodes)."""
    pts = np.linspace(-1.0, 1.0, order + 1)
    n = np.ones((len(xi), order + 1))
    dn = np.zeros((len(xi), order + 1))
    for a in range(order + 1):
        others = [b for b in range(order + 1) if b != a]
        for b in others:
            n[:, a] *= (xi - pts[b]) / (pts[a] - pts[b])
        for c in others:
            term = np.ones(len(xi)) / (pts[a] - pts[c])
            for b in others:
                if b != c:
                    term *= (xi - pts[b]) / (pts[a] - pts[b])
            dn[:, a] += term
    return n, dn


@dataclasses.dataclass(frozen=True)
class Pattern:
    """Fixed sparsity of the assembled stiffness: element-matrix entries -> CSR slots."""

    coo_to_csr: np.ndarray  # CSR slot of each element-matrix entry, in (E, D, D) order
    rows: np.ndarray
    cols: np.ndarray
    indptr: np.ndarray
    n_dof: int

    def csr(self, element_matrices: np.ndarray) -> sp.csr_matrix:
        """Sum the (E, D, D) element matrices into the global CSR matrix."""
        data = np.bincount(
            self.coo_to_csr, weights=element_matrices.ravel(), minlength=len(self.rows)
        )
        return sp.csr_matrix((data, self.cols, self.indptr), shape=(self.n_dof, self.n_dof))


@dataclasses.dataclass(frozen=True)
class Elements:
    """Per-element quadrature data: B (E, Q, 5, D), weights (E, Q), dofs (E, D)."""

    B: np.ndarray  # element dofs (a, component) -> F components (F11, F12, F21, F22, F33)
    weight: np.ndarray  # quadrature weight x 2 pi R or the element depth (m^3)
    volume: np.ndarray  # reference volume of each element (m^3), the weights' sum
    dofs: np.ndarray  # global dofs of each element (E, D)
    pattern: Pattern


def build(mesh: Mesh, kind: str, depth_m: np.ndarray | None) -> Elements:
    """The elements' operators; refuses inverted elements and (axisymmetric) nodes at r < 0."""
    k = mesh.order
    g, w = np.polynomial.legendre.leggauss(k + 1)
    n1, d1 = lagrange_1d(k, g)
    # Tensor-product shape functions at (xi_q, eta_r): index [q*nq + r, a*(k+1) + b].
    nn = np.einsum("qa,rb->qrab", n1, n1).reshape(len(g) ** 2, -1)
    dxi = np.einsum("qa,rb->qrab", d1, n1).reshape(len(g) ** 2, -1)
    deta = np.einsum("qa,rb->qrab", n1, d1).reshape(len(g) ** 2, -1)
    wq = np.outer(w, w).ravel()
    X = mesh.nodes[mesh.elements]  # (E, nen, 2)
    jac = np.stack(
        [np.einsum("qa,eai->eqi", dxi, X), np.einsum("qa,eai->eqi", deta, X)], axis=-1
    )  # (E, Q, i=x/y, j=xi/eta): dX_i/dxi_j
    det = jac[..., 0, 0] * jac[..., 1, 1] - jac[..., 0, 1] * jac[..., 1, 0]
    if np.any(det <= 0):
        bad = np.unique(np.nonzero(det <= 0)[0])
        raise InputError(f"mesh has inverted or degenerate elements {bad[:10].tolist()}")
    inv = np.empty_like(jac)
    inv[..., 0, 0] = jac[..., 1, 1] / det
    inv[..., 1, 1] = jac[..., 0, 0] / det
    inv[..., 0, 1] = -jac[..., 0, 1] / det
    inv[..., 1, 0] = -jac[..., 1, 0] / det
    # dN/dX_j = dN/dxi_m * dxi_m/dX_j, inv[m, j] = dxi_m/dX_j.
    dN = np.stack([dxi, deta], axis=-1)  # (Q, a, m)
    dNdX = np.einsum("qam,eqmj->eqaj", dN, inv)  # (E, Q, a, j)
    E, Q, A = dNdX.shape[:3]
    R = np.einsum("qa,ea->eq", nn, X[..., 0])
    if kind == "axisymmetric":
        if np.any(mesh.nodes[:, 0] < -1e-12):
            raise InputError("axisymmetric mesh has nodes at r < 0")
        weight = 2.0 * np.pi * R * det * wq
    else:
        weight = det * wq
        if depth_m is not None:
            weight = weight * depth_m[:, None]
    B = np.zeros((E, Q, 5, A, 2))
    B[:, :, 0, :, 0] = dNdX[..., 0]  # du_x/dX
    B[:, :, 1, :, 0] = dNdX[..., 1]  # du_x/dY
    B[:, :, 2, :, 1] = dNdX[..., 0]  # du_y/dX
    B[:, :, 3, :, 1] = dNdX[..., 1]  # du_y/dY
    if kind == "axisymmetric":
        B[:, :, 4, :, 0] = nn[None] / R[..., None]  # u_r / R
    dofs = np.stack([2 * mesh.elements, 2 * mesh.elements + 1], axis=-1).reshape(E, 2 * A)
    return Elements(
        B.reshape(E, Q, 5, 2 * A),
        weight,
        weight.sum(axis=1),
        dofs,
        _pattern(dofs, 2 * mesh.n_nodes),
    )


def _pattern(dofs: np.ndarray, n_dof: int) -> Pattern:
    d = dofs.shape[1]
    rows = np.repeat(dofs, d, axis=1).ravel()
    cols = np.tile(dofs, (1, d)).ravel()
    key = rows.astype(np.int64) * n_dof + cols
    uniq, coo_to_csr = np.unique(key, return_inverse=True)
    csr_rows = (uniq // n_dof).astype(np.int32)
    csr_cols = (uniq % n_dof).astype(np.int32)
    indptr = np.zeros(n_dof + 1, dtype=np.int64)
    np.add.at(indptr, csr_rows + 1, 1)
    return Pattern(coo_to_csr, csr_rows, csr_cols, np.cumsum(indptr), n_dof)
