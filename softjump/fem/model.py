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

from softjump.fem import element
from softjump.fem.cavity import Cavity
from softjump.fem.material import Material, iso_derivatives
from softjump.fem.mesh import Mesh
from softjump.validation import InputError

KINDS = ("axisymmetric", "plane_strain")
MIXED_BULK_RATIO = 50.0  # kappa/mu above which an element uses the mixed u-p formulation
# Active components of the 3x3 deformation gradient: F11, F12, F21, F22, F33.
_I = np.array([0, 0, 1, 1, 2])
_J = np.array([0, 1, 0, 1, 2])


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
        self.cavity: Cavity | None = None
        if depth_m is not None and kind != "plane_strain":
            raise InputError("element depths apply to plane-strain models only")
        depth = None if depth_m is None else np.asarray(depth_m, dtype=float)
        n_el = len(mesh.elements)
        self._pstress = (
            np.zeros(n_el, bool) if plane_stress is None else np.asarray(plane_stress, bool)
        )
        if self._pstress.any() and kind != "plane_strain":
            raise InputError("plane-stress elements need a plane (plane_strain kind) model")
        self._kappa = np.where(self._pstress, 0.0, self._kappa)
        self._mixed = self._mixed & ~self._pstress
        el = element.build(mesh, kind, depth)
        self._B, self._w, self._vol = el.B, el.weight, el.volume
        self._edofs, self._pattern = el.dofs, el.pattern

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
        """Pressurise the boundary `chain` (a node chain or a list of them; see `Cavity`)."""
        self.cavity = Cavity(self.mesh, chain, self.kind, depth_m)

    @property
    def free(self) -> np.ndarray:
        return ~self._fixed

    def volume(self, u: np.ndarray, derivatives: bool = False):
        """Cavity volume (m^3; m^2 per unit depth in plane strain), and dV/du, d2V/du2."""
        if self.cavity is None:
            raise InputError("model has no cavity (call set_cavity)")
        return self.cavity.volume(u, derivatives)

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
        return fint, self._pattern.csr(BA)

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
