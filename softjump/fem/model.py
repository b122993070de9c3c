"""Total-Lagrangian 2D hyperelastic model: axisymmetric (r, z) or plane strain (x, y).

Element: Lagrange quadrilateral (Q9 default) with a piecewise-constant pressure/dilatation
field (Q2/P0 mixed u-p, statically condensed; identical to the mean-dilatation method). Q2/P0
satisfies the inf-sup condition, so nearly incompressible rubber does not lock, and the
quadratic displacement field bends thin walls without shear locking at 2-3 elements through
the thickness. The energy of one element is

    Pi_e = int W_iso(F) dV + V_e U(theta_e),   theta_e = (1/V_e) int J dV,

so the stiffness is symmetric and exact (Newton converges quadratically). F is linear in the
nodal displacements (total Lagrangian), F = I + B u; the B matrices are built once.
Pressure on a cavity boundary is a follower load derived from the potential -p V(u), where V
is the cavity volume from the deformed boundary, which gives its load stiffness -p d2V/du2.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from softjump.fem.material import Material, iso_derivatives
from softjump.fem.mesh import Mesh
from softjump.validation import InputError

KINDS = ("axisymmetric", "plane_strain")
MIXED_BULK_RATIO = 50.0  # kappa/mu above which an element uses the mixed u-p formulation
# Active components of the 3x3 deformation gradient: F11, F12, F21, F22, F33.
_I = np.array([0, 0, 1, 1, 2])
_J = np.array([0, 1, 0, 1, 2])


def _lagrange_1d(order: int, xi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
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


class Model:
    """A meshed body with materials per region, fixed dofs and an optional pressurised cavity."""

    def __init__(
        self,
        mesh: Mesh,
        materials: dict[str, Material] | Material,
        kind: str = "axisymmetric",
        depth_m: np.ndarray | None = None,
        plane_stress: np.ndarray | None = None,
    ):
        """`depth_m` (plane strain only): out-of-plane depth per element, so forces and energies
        are totals rather than per unit depth; default 1 (per unit depth). `plane_stress`: a
        mask of elements that are thin plates in the plane (sigma_33 = 0), exactly
        incompressible (F33 = 1 / det F_2D, no pressure unknown, no bulk term)."""
        if kind not in KINDS:
            raise InputError(f"model kind must be one of {KINDS}, got {kind!r}")
        self.mesh, self.kind = mesh, kind
        if isinstance(materials, Material):
            materials = {name: materials for name in mesh.region_names}
        missing = [r for r in mesh.region_names if r not in materials]
        if missing:
            raise InputError(f"no material for regions {missing}")
        self.materials = materials
        mats = [materials[name] for name in mesh.region_names]
        reg = mesh.regions
        self._c10 = np.array([m.c10_pa for m in mats])[reg]
        self._c20 = np.array([m.c20_pa for m in mats])[reg]
        self._c30 = np.array([m.c30_pa for m in mats])[reg]
        self._kappa = np.array([m.kappa_pa for m in mats])[reg]
        # Mixed (Q2/P0) only where the material is nearly incompressible; a compressible
        # material keeps its pointwise dilatation, so bending keeps its full volumetric
        # stiffness (P0 would average the through-thickness dilatation away).
        self._mixed = self._kappa > MIXED_BULK_RATIO * 2.0 * self._c10
        self.n_dof = 2 * mesh.n_nodes
        self._fixed = np.zeros(self.n_dof, dtype=bool)
        self._cavity_edges: np.ndarray | None = None
        if depth_m is not None and kind != "plane_strain":
            raise InputError("element depths apply to plane-strain models only")
        self._depth = None if depth_m is None else np.asarray(depth_m, dtype=float)
        n_el = len(mesh.elements)
        self._pstress = (
            np.zeros(n_el, bool) if plane_stress is None else np.asarray(plane_stress, bool)
        )
        if self._pstress.any() and kind != "plane_strain":
            raise InputError("plane-stress elements need a plane (plane_strain kind) model")
        self._kappa = np.where(self._pstress, 0.0, self._kappa)
        self._mixed = self._mixed & ~self._pstress
        self._setup_elements()

    # ---- setup -------------------------------------------------------------------------
    def _setup_elements(self) -> None:
        k = self.mesh.order
        g, w = np.polynomial.legendre.leggauss(k + 1)
        n1, d1 = _lagrange_1d(k, g)
        # Tensor-product shape functions at (xi_q, eta_r): index [q*nq + r, a*(k+1) + b].
        nn = np.einsum("qa,rb->qrab", n1, n1).reshape(len(g) ** 2, -1)
        dxi = np.einsum("qa,rb->qrab", d1, n1).reshape(len(g) ** 2, -1)
        deta = np.einsum("qa,rb->qrab", n1, d1).reshape(len(g) ** 2, -1)
        wq = np.outer(w, w).ravel()
        X = self.mesh.nodes[self.mesh.elements]  # (E, nen, 2)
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
        if self.kind == "axisymmetric":
            if np.any(self.mesh.nodes[:, 0] < -1e-12):
                raise InputError("axisymmetric mesh has nodes at r < 0")
            weight = 2.0 * np.pi * R * det * wq
        else:
            weight = det * wq
            if self._depth is not None:
                weight = weight * self._depth[:, None]
        # B maps element dofs (a, component) -> F components (F11, F12, F21, F22, F33).
        B = np.zeros((E, Q, 5, A, 2))
        B[:, :, 0, :, 0] = dNdX[..., 0]  # du_x/dX
        B[:, :, 1, :, 0] = dNdX[..., 1]  # du_x/dY
        B[:, :, 2, :, 1] = dNdX[..., 0]  # du_y/dX
        B[:, :, 3, :, 1] = dNdX[..., 1]  # du_y/dY
        if self.kind == "axisymmetric":
            B[:, :, 4, :, 0] = nn[None] / R[..., None]  # u_r / R
        self._B = B.reshape(E, Q, 5, 2 * A)
        self._w = weight
        self._vol = weight.sum(axis=1)
        self._N = nn
        dofs = np.stack([2 * self.mesh.elements, 2 * self.mesh.elements + 1], axis=-1)
        self._edofs = dofs.reshape(E, 2 * A)
        rows = np.repeat(self._edofs, 2 * A, axis=1).ravel()
        cols = np.tile(self._edofs, (1, 2 * A)).ravel()
        # Fixed COO -> CSR map so assembly is one bincount.
        key = rows.astype(np.int64) * self.n_dof + cols
        uniq, self._coo_to_csr = np.unique(key, return_inverse=True)
        self._csr_rows = (uniq // self.n_dof).astype(np.int32)
        self._csr_cols = (uniq % self.n_dof).astype(np.int32)
        indptr = np.zeros(self.n_dof + 1, dtype=np.int64)
        np.add.at(indptr, self._csr_rows + 1, 1)
        self._indptr = np.cumsum(indptr)

    def fix(self, nodes: np.ndarray, components: tuple[int, ...] = (0, 1)) -> None:
        """Fix components (0 = r/x, 1 = z/y) of the given nodes at their reference position."""
        for c in components:
            self._fixed[2 * np.asarray(nodes, dtype=int) + c] = True

    def nodes_where(self, predicate) -> np.ndarray:
        """Indices of nodes whose reference coordinates (x, y) satisfy `predicate(x, y)`."""
        x, y = self.mesh.nodes[:, 0], self.mesh.nodes[:, 1]
        return np.nonzero(predicate(x, y))[0]

    def fix_axis(self, tol: float = 1e-12) -> None:
        """u_r = 0 on the symmetry axis (axisymmetric)."""
        self.fix(self.nodes_where(lambda x, y: np.abs(x) < tol), (0,))

    def set_cavity(self, chain, depth_m: float | None = None) -> None:
        """Pressurised boundary: node chain(s) with the fluid on their left (counter-clockwise).

        Several chains (a list) are several chambers at one pressure; V is their total volume.
        `depth_m` (plane strain): the chambers' out-of-plane depth (default: per unit depth).
        """
        chains = chain if isinstance(chain, list) else [chain]
        self._cavity_edges = np.concatenate([self.mesh.edges(np.asarray(c)) for c in chains])
        self._cavity_depth = 1.0 if depth_m is None else float(depth_m)
        k = self.mesh.order
        g, w = np.polynomial.legendre.leggauss(k + 1)
        self._en, self._edn = _lagrange_1d(k, g)
        self._ew = w
        ed = self._cavity_edges
        self._cav_dofs = np.stack([2 * ed, 2 * ed + 1], axis=-1).reshape(len(ed), -1)

    @property
    def free(self) -> np.ndarray:
        return ~self._fixed

    # ---- cavity volume ----------------------------------------------------------------
    def volume(self, u: np.ndarray, derivatives: bool = False):
        """Cavity volume (m^3; m^2 per unit depth in plane strain), and dV/du, d2V/du2."""
        if self._cavity_edges is None:
            raise InputError("model has no cavity (call set_cavity)")
        x = self.mesh.nodes + u.reshape(-1, 2)
        xe = x[self._cavity_edges]  # (n, k+1, 2)
        N, dN, w = self._en, self._edn, self._ew
        r = np.einsum("qa,ea->eq", N, xe[..., 0])
        dz = np.einsum("qa,ea->eq", dN, xe[..., 1])
        if self.kind == "axisymmetric":
            vol = np.pi * np.einsum("eq,eq,q->", r**2, dz, w)
        else:
            vol = self._cavity_depth * np.einsum("eq,eq,q->", r, dz, w)
        if not derivatives:
            return vol
        ne, nen = self._cavity_edges.shape
        grad_e = np.zeros((ne, nen, 2))
        hess_e = np.zeros((ne, nen, 2, nen, 2))
        if self.kind == "axisymmetric":
            grad_e[..., 0] = 2 * np.pi * np.einsum("eq,qa,eq,q->ea", r, N, dz, w)
            grad_e[..., 1] = np.pi * np.einsum("eq,qa,q->ea", r**2, dN, w)
            hess_e[:, :, 0, :, 0] = 2 * np.pi * np.einsum("qa,qb,eq,q->eab", N, N, dz, w)
            hrz = 2 * np.pi * np.einsum("eq,qa,qb,q->eab", r, N, dN, w)
        else:
            c = self._cavity_depth
            grad_e[..., 0] = c * np.einsum("qa,eq,q->ea", N, dz, w)
            grad_e[..., 1] = c * np.einsum("eq,qa,q->ea", r, dN, w)
            hrz = np.broadcast_to(c * np.einsum("qa,qb,q->ab", N, dN, w), (ne, nen, nen))
        hess_e[:, :, 0, :, 1] = hrz
        hess_e[:, :, 1, :, 0] = np.swapaxes(hrz, 1, 2)
        d = self._cav_dofs
        grad = np.zeros(self.n_dof)
        np.add.at(grad, d.ravel(), grad_e.reshape(ne, -1).ravel())
        m = d.shape[1]
        hess = sp.coo_matrix(
            (
                hess_e.reshape(ne, m, m).ravel(),
                (np.repeat(d, m, axis=1).ravel(), np.tile(d, (1, m)).ravel()),
            ),
            shape=(self.n_dof, self.n_dof),
        ).tocsr()
        return vol, grad, hess

    # ---- internal energy, forces, stiffness -------------------------------------------
    def _kinematics(self, u: np.ndarray):
        ue = u[self._edofs]  # (E, D)
        f5 = np.einsum("eqcd,ed->eqc", self._B, ue)
        f5[..., 0] += 1.0
        f5[..., 3] += 1.0
        f5[..., 4] += 1.0
        if self._pstress.any():
            ps = self._pstress
            det2 = f5[ps, :, 0] * f5[ps, :, 3] - f5[ps, :, 1] * f5[ps, :, 2]
            with np.errstate(divide="ignore"):
                f5[ps, :, 4] = np.where(det2 > 0, 1.0 / det2, 0.0)  # 0: inverted
        return f5

    def energy(self, u: np.ndarray) -> float:
        """Stored elastic energy (J; J per unit depth in plane strain)."""
        f5 = self._kinematics(u)
        det2 = f5[..., 0] * f5[..., 3] - f5[..., 1] * f5[..., 2]
        jac = det2 * f5[..., 4]
        if np.any(jac <= 0):
            return np.inf
        i1b = np.sum(f5**2, axis=-1) * jac ** (-2.0 / 3.0)  # plane stress: jac = 1 exactly
        w, _, _ = iso_derivatives(i1b, self._c10[:, None], self._c20[:, None], self._c30[:, None])
        theta = np.sum(self._w * jac, axis=1) / self._vol
        theta_q = np.where(self._mixed[:, None], theta[:, None], jac)
        vol = self._w * 0.5 * self._kappa[:, None] * (theta_q - 1) ** 2
        return float(np.sum(self._w * w) + np.sum(vol))

    def pressure_from(self, u: np.ndarray) -> np.ndarray:
        """Element pressures consistent with u, kappa (theta_e - 1); 0 where not mixed."""
        return np.where(self._mixed, self._kappa * (self.element_jacobian(u) - 1.0), 0.0)

    def internal(self, u: np.ndarray, tangent: bool = True, pe: np.ndarray | None = None):
        """Internal force (N) and tangent stiffness (CSR, N/m) of the mixed u-p element.

        `pe` are the independent element pressures of the mixed elements (default: their
        consistent value kappa (theta_e - 1)). The returned force is the condensed residual
        f(u, pe) + sum_e kappa r_e b_e, with r_e = theta_e - 1 - pe/kappa the element's volume
        constraint residual and b_e = d(int J dV)/du; after a Newton step du the pressures
        update as pe += kappa (b_e . du_e / V_e + r_e) (`pressure_update`). Keeping pe as an
        unknown stops the kappa-amplified second-order volume error of a linearised step from
        entering the residual, which keeps Newton's convergence radius independent of kappa.
        """
        f5 = self._kinematics(u)
        E, Q = f5.shape[:2]
        F = np.zeros((E, Q, 3, 3))
        F[..., _I, _J] = f5
        det2 = F[..., 0, 0] * F[..., 1, 1] - F[..., 0, 1] * F[..., 1, 0]
        jac = det2 * F[..., 2, 2]
        if np.any(jac <= 0):
            raise _Inverted()
        FiT = np.zeros_like(F)  # F^-T
        FiT[..., 0, 0] = F[..., 1, 1] / det2
        FiT[..., 1, 1] = F[..., 0, 0] / det2
        FiT[..., 0, 1] = -F[..., 1, 0] / det2
        FiT[..., 1, 0] = -F[..., 0, 1] / det2
        FiT[..., 2, 2] = 1.0 / F[..., 2, 2]
        i1 = np.sum(f5**2, axis=-1)
        a = jac ** (-2.0 / 3.0)
        i1b = a * i1
        _, w1, w11 = iso_derivatives(
            i1b, self._c10[:, None], self._c20[:, None], self._c30[:, None]
        )
        fit5 = FiT[..., _I, _J]
        di1b = a[..., None] * (2.0 * f5 - (2.0 / 3.0) * i1[..., None] * fit5)  # dI1b/dF
        theta = np.sum(self._w * jac, axis=1) / self._vol
        if pe is None:
            pe = self._kappa * (theta - 1.0)
        press = np.where(self._mixed[:, None], pe[:, None], self._kappa[:, None] * (jac - 1.0))
        safe_kappa = np.where(self._mixed, self._kappa, 1.0)
        rp = np.where(self._mixed, theta - 1.0 - pe / safe_kappa, 0.0)
        cof5 = jac[..., None] * fit5
        P5 = w1[..., None] * di1b + press[..., None] * cof5
        ps = self._pstress
        if ps.any():
            # I1 = F2:F2 + d^-2, J = 1: dI1/dF2 = 2 F2 - 2 d^-2 F2^-T.
            d = det2[ps]
            f4, fit4 = f5[ps][..., :4], fit5[ps][..., :4]
            di1 = 2.0 * f4 - 2.0 * d[..., None] ** -2 * fit4
            _, p1, p11 = iso_derivatives(
                np.sum(f4**2, -1) + d**-2,
                self._c10[ps, None],
                self._c20[ps, None],
                self._c30[ps, None],
            )
            P5[ps] = 0.0
            P5[ps, :, :4] = p1[..., None] * di1
        fe = np.einsum("eq,eqcd,eqc->ed", self._w, self._B, P5)
        bvec = np.einsum("eq,eqcd,eqc->ed", self._w, self._B, cof5)
        fc = (self._kappa * rp)[:, None] * bvec
        self._last_b, self._last_rp = bvec, rp
        fint = np.zeros(self.n_dof)
        np.add.at(fint, self._edofs.ravel(), (fe + fc).ravel())
        self._last_constraint_force = np.zeros(self.n_dof)
        np.add.at(self._last_constraint_force, self._edofs.ravel(), fc.ravel())
        if not tangent:
            return fint, None
        # Crossed term T[a, b] = FiT[i_a, l_b] FiT[k_b, j_a].
        cross = FiT[..., _I[:, None], _J[None, :]] * FiT[..., _I[None, :], _J[:, None]]
        outer = fit5[..., :, None] * fit5[..., None, :]
        eye = np.eye(5)
        d2i1b = a[..., None, None] * (
            2.0 * eye
            - (4.0 / 3.0)
            * (f5[..., :, None] * fit5[..., None, :] + fit5[..., :, None] * f5[..., None, :])
            + (4.0 / 9.0) * i1[..., None, None] * outer
            + (2.0 / 3.0) * i1[..., None, None] * cross
        )
        A = (
            w11[..., None, None] * di1b[..., :, None] * di1b[..., None, :]
            + w1[..., None, None] * d2i1b
        )
        A += (press * jac)[..., None, None] * (outer - cross)
        pointwise = (~self._mixed[:, None] * self._kappa[:, None]) * jac**2
        A += pointwise[..., None, None] * outer
        if ps.any():
            # d2I1/dF2 dF2 = 2 II + 4 d^-2 F2^-T (x) F2^-T + 2 d^-2 (crossed F2^-T F2^-T).
            d2 = d[..., None, None] ** -2
            o4 = fit4[..., :, None] * fit4[..., None, :]
            c4 = cross[ps][..., :4, :4]
            dd = 2.0 * np.eye(4) + 4.0 * d2 * o4 + 2.0 * d2 * c4
            A[ps] = 0.0
            A[ps, :, :4, :4] = (
                p11[..., None, None] * di1[..., :, None] * di1[..., None, :]
                + p1[..., None, None] * dd
            )
        BA = np.einsum(
            "eq,eqcd,eqcf->edf", self._w, self._B, np.einsum("eqcg,eqgf->eqcf", A, self._B)
        )
        kv = np.where(self._mixed, self._kappa / self._vol, 0.0)
        BA += kv[:, None, None] * bvec[:, :, None] * bvec[:, None, :]
        data = np.bincount(self._coo_to_csr, weights=BA.ravel(), minlength=len(self._csr_rows))
        K = sp.csr_matrix((data, self._csr_cols, self._indptr), shape=(self.n_dof, self.n_dof))
        return fint, K

    def pressure_update(self, pe: np.ndarray, du: np.ndarray) -> np.ndarray:
        """New element pressures after a step du from the state of the last `internal` call."""
        dtheta = np.einsum("ed,ed->e", self._last_b, du[self._edofs]) / self._vol
        return np.where(self._mixed, pe + self._kappa * (dtheta + self._last_rp), 0.0)

    # ---- post-processing --------------------------------------------------------------
    @property
    def quadrature_weights(self) -> np.ndarray:
        """(element, point) weights x the reference depth or 2 pi R (m^3): sum = body volume."""
        return self._w

    def element_jacobian(self, u: np.ndarray) -> np.ndarray:
        """theta_e = deformed / reference volume of each element."""
        f5 = self._kinematics(u)
        jac = (f5[..., 0] * f5[..., 3] - f5[..., 1] * f5[..., 2]) * f5[..., 4]
        return np.sum(self._w * jac, axis=1) / self._vol

    def element_pressure(self, u: np.ndarray) -> np.ndarray:
        """Mean hydrostatic stress U'(theta) per element (Pa, tension positive)."""
        return self._kappa * (self.element_jacobian(u) - 1.0)

    def cauchy_stress(self, u: np.ndarray) -> np.ndarray:
        """Cauchy stress (E, Q, 5) components (11, 12, 21, 22, 33) at quadrature points, Pa."""
        f5 = self._kinematics(u)
        F = np.zeros(f5.shape[:2] + (3, 3))
        F[..., _I, _J] = f5
        jac = np.linalg.det(F)
        i1 = np.sum(f5**2, axis=-1)
        a = jac ** (-2.0 / 3.0)
        _, w1, _ = iso_derivatives(
            a * i1, self._c10[:, None], self._c20[:, None], self._c30[:, None]
        )
        b = F @ np.swapaxes(F, -1, -2)
        dev = b - (i1 / 3.0)[..., None, None] * np.eye(3)
        theta_q = np.where(self._mixed[:, None], self.element_jacobian(u)[:, None], jac)
        press = self._kappa[:, None] * (theta_q - 1.0)
        shear = 2.0 * w1 * a / jac
        # Plane-stress elements are exactly incompressible with sigma_33 = 0: their pressure is
        # the reaction that cancels the deviatoric 33 part (kappa is 0 there).
        press = np.where(self._pstress[:, None], -shear * dev[..., 2, 2], press)
        sig = shear[..., None, None] * dev + press[..., None, None] * np.eye(3)
        return sig[..., _I, _J]


class _Inverted(Exception):
    """An element turned inside out during a trial step (the line search backs off)."""
