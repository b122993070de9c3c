"""Scratch (not in CI): the thick neo-Hookean sphere in NGSolve (softjump.fem3d) and in
scikit-fem, at similar unknowns, against Ogden's closed form (softjump/fem/README.md,
"Engine comparison").

    .venv/bin/pip install --target /tmp/engines --no-deps scikit-fem   # pure Python
    PYTHONPATH=/tmp/engines .venv/bin/python scripts/engine_compare.py [--n 2 --nr 2 --maxh 0.45e-3]

Both: an octant of the sphere A = 1 mm, B = 2 mm (three symmetry planes), incompressible
neo-Hookean mu = 1 MPa, kappa = 1000 mu, mixed P2 displacements / P1 pressure (Taylor-Hood).
NGSolve: curved (second-order) geometry, follower pressure, stretch read off the cavity
volume (`softjump.fem3d.benchmarks`). scikit-fem: the same formulation hand-written
(residual and exact tangent below; scikit-fem's autodiff needs jax, not installed), on a
structured cube-sphere octant of straight-sided tetrahedra; the inner face is displaced
radially (u = (lambda - 1) X, displacement control) and the pressure is the virtual work of
the inner face's reactions in d(lambda) over dV / d(lambda) = 3 lambda^2 V0 (exact for the
scaled polyhedron).
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

A, B, MU, KAPPA = 1.0e-3, 2.0e-3, 1.0e6, 1.0e9
STRETCHES = (1.06, 1.15, 1.29)


def closed_form(lam: float) -> float:
    from softjump.fem.benchmarks import thick_sphere_pressure

    return thick_sphere_pressure(MU, A, B, lam)


def octant_mesh(n: int, nr: int):
    """Cube-sphere octant: three patches (x, y or z the largest direction component)."""
    import skfem

    pts, tets = [], []
    r = np.linspace(A, B, nr + 1)
    s = np.linspace(0.0, 1.0, n + 1)
    base = skfem.MeshTet.init_tensor(r, s, s)
    for k in range(3):
        rr, uu, vv = base.p
        d = np.roll(np.vstack([np.ones_like(uu), uu, vv]), k, axis=0)
        d /= np.linalg.norm(d, axis=0)
        pts.append(rr * d)
        tets.append(base.t + k * base.p.shape[1])
    p = np.hstack(pts)
    t = np.hstack(tets)
    key = np.round(p / A * 1e9).astype(np.int64)
    _, first, inverse = np.unique(key, axis=1, return_index=True, return_inverse=True)
    return skfem.MeshTet(p[:, first], inverse.ravel()[t])


def skfem_sphere(n: int, nr: int) -> dict:
    import scipy.sparse as sp
    import scipy.sparse.linalg as spl
    import skfem
    from skfem.helpers import ddot, det, grad, inv, transpose

    t0 = time.perf_counter()
    mesh = octant_mesh(n, nr)
    eu = skfem.ElementVector(skfem.ElementTetP2())
    ep = skfem.ElementTetP1()
    bu = skfem.Basis(mesh, eu, intorder=4)
    bp = skfem.Basis(mesh, ep, intorder=4)
    nu, npp = bu.N, bp.N

    def kin(w):
        F = grad(w["u"]) + np.eye(3)[:, :, None, None]
        J = det(F)
        FiT = transpose(inv(F))
        return F, J, FiT, ddot(F, F)

    @skfem.LinearForm
    def res_u(v, w):
        F, J, FiT, i1 = kin(w)
        a = J ** (-2.0 / 3.0)
        P = MU * a * (F - i1 / 3.0 * FiT) + w["p"] * J * FiT
        return ddot(P, grad(v))

    @skfem.LinearForm
    def res_p(q, w):
        _, J, _, _ = kin(w)
        return (J - 1.0 - w["p"] / KAPPA) * q

    @skfem.BilinearForm
    def k_uu(du, v, w):
        F, J, FiT, i1 = kin(w)
        H = grad(du)
        a = J ** (-2.0 / 3.0)
        tr = ddot(FiT, H)
        dFiT = -np.einsum("ij...,kj...,kl...->il...", FiT, H, FiT)
        dP = MU * (
            -2.0 / 3.0 * a * tr * (F - i1 / 3.0 * FiT)
            + a * (H - 2.0 / 3.0 * ddot(F, H) * FiT - i1 / 3.0 * dFiT)
        ) + w["p"] * (J * tr * FiT + J * dFiT)
        return ddot(dP, grad(v))

    @skfem.BilinearForm
    def k_up(dp, v, w):  # d res_u / d p
        _, J, FiT, _ = kin(w)
        return dp * J * ddot(FiT, grad(v))

    @skfem.BilinearForm
    def k_pp(dp, q, w):
        return -dp * q / KAPPA

    x = np.zeros(nu + npp)
    X = bu.doflocs  # (3, nu): the coordinate each vector dof sits at
    comp = np.empty(nu, dtype=int)  # dof i is component comp[i]
    for dofs in (bu.nodal_dofs, bu.edge_dofs):
        for c in range(3):
            comp[dofs[c]] = c
    # the inner face's facets (their centroids lie on chords, inside r = A)
    fac = mesh.facets_satisfying(lambda y: np.linalg.norm(y, axis=0) < A + 0.1 * (B - A) / nr)
    inner = np.zeros(nu, dtype=bool)
    inner[bu.get_dofs(fac).all()] = True  # vertices and mid-edges of the inner face
    fixed = np.zeros(nu, dtype=bool)
    for c in range(3):
        fixed |= (comp == c) & np.isclose(X[c], 0.0, atol=1e-12 * A)  # symmetry planes
    fixed |= inner
    free = np.concatenate([~fixed, np.ones(npp, dtype=bool)])
    # volume of the (straight-faced) octant cavity: cones from the origin over the facets
    tri = mesh.p[:, mesh.facets[:, fac]]  # (3 coordinates, 3 nodes, nf)
    cav0 = np.abs(np.einsum("in,in->n", tri[:, 0], np.cross(tri[:, 1].T, tri[:, 2].T).T)).sum()
    cav0 /= 6.0
    rows = []
    iters = 0
    kpp = k_pp.assemble(bp)
    setup = time.perf_counter() - t0
    t1 = time.perf_counter()
    lam_prev = lam_now = 1.0
    for lam in STRETCHES:
        n_sub = max(1, math.ceil((lam - lam_prev) / 0.05))  # stretch substeps of <= 0.05
        for lam_k in np.linspace(lam_prev, lam, n_sub + 1)[1:]:
            if lam_now > 1.0:  # predictor: the last state scaled to the new stretch
                x[:nu] *= (lam_k - 1.0) / (lam_now - 1.0)
            lam_now = lam_k
            x[:nu][inner] = (lam_k - 1.0) * X[comp[inner], np.where(inner)[0]]
            for _ in range(20):
                w = {"u": bu.interpolate(x[:nu]), "p": bp.interpolate(x[nu:])}
                kuu = k_uu.assemble(bu, u=w["u"], p=w["p"])
                kup = k_up.assemble(bp, bu, u=w["u"], p=w["p"])
                K = sp.bmat([[kuu, kup], [kup.T, kpp]], format="csc")
                r = np.concatenate([res_u.assemble(bu, **w), res_p.assemble(bp, **w)])
                dx = spl.spsolve(K[free][:, free], -r[free])
                x[free] += dx
                iters += 1
                if np.max(np.abs(dx[: (~fixed).sum()])) < 1e-9 * A:
                    break
        lam_prev = lam
        w = {"u": bu.interpolate(x[:nu]), "p": bp.interpolate(x[nu:])}
        # virtual work of the inner face's reactions in the scaling dw = X d(lambda):
        # p dV = p 3 lambda^2 V0 d(lambda) (exact for the scaled polyhedron)
        res = res_u.assemble(bu, **w)
        idx = np.where(inner)[0]
        work = float(res[idx] @ X[comp[idx], idx])
        rows.append((lam, work / (3.0 * lam**2 * cav0), closed_form(lam)))
    return {
        "engine": "scikit-fem",
        "unknowns": nu + npp,
        "newton_iterations": iters,
        "setup_s": setup,
        "solve_s": time.perf_counter() - t1,
        "rows": rows,
    }


def ngsolve_sphere(maxh: float) -> dict:
    from softjump.fem3d import benchmarks as bm

    t0 = time.perf_counter()
    model = bm.sphere_octant(A, B, maxh, MU)
    setup = time.perf_counter() - t0
    t1 = time.perf_counter()
    pressures = [closed_form(lam) for lam in STRETCHES]
    check = bm.inflate(model, pressures, "sphere", A, B, MU)
    return {
        "engine": "NGSolve",
        "unknowns": check.n_dof,
        "newton_iterations": model.newton_iterations,
        "setup_s": setup,
        "solve_s": time.perf_counter() - t1,
        "rows": list(zip(check.stretches, check.pressures_pa, check.exact_pa, strict=True)),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=2, help="scikit-fem cells per patch side")
    ap.add_argument("--nr", type=int, default=2, help="scikit-fem cells through the wall")
    ap.add_argument("--maxh", type=float, default=0.45e-3, help="NGSolve maxh (m)")
    args = ap.parse_args()
    for res in (ngsolve_sphere(args.maxh), skfem_sphere(args.n, args.nr)):
        errs = ", ".join(f"{lam:.3f}: {100 * (p / e - 1):+.2f} %" for lam, p, e in res["rows"])
        print(
            f"{res['engine']:>10}: {res['unknowns']} unknowns, {res['newton_iterations']} Newton "
            f"iterations, setup {res['setup_s']:.2f} s, solve {res['solve_s']:.2f} s; "
            f"p / Ogden - 1 at stretch {errs}"
        )


if __name__ == "__main__":
    main()
