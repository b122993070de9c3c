"""Path following through limit points for `solver.Model`: Riks steps in the (mean
displacement, pressure) plane or on the whole weighted state, on one bordered Newton."""

from __future__ import annotations

import math
import time

from softjump.fem3d.state import ConvergenceError


class ArcLengthSteps:
    """Mixin of `solver.Model`: arc-length (Riks) and displacement-controlled Newton steps."""

    def newton_arclength(
        self,
        origin: tuple[float, float],
        tangent: tuple[float, float],
        ds: float,
        scales: tuple[float, float],
        held_scalars=(),
        maxit: int = 25,
        rtol: float = 1e-8,
    ) -> int:
        """Riks step in the (mean displacement w, pressure p) plane from `origin`.

        The constraint t_w (w - w0) / w_s + t_p (p - p0) / p_s = ds (the normal plane through
        the point ds along the unit tangent t) passes limit points in p and in w alike.
        """
        (w0, p0), (tw, tp), (ws, ps) = origin, tangent, scales

        def dp_of(hu_a: float, hb: float, p: float) -> float:
            rhs = ds - tw * (hu_a - w0) / ws - tp * (p - p0) / ps
            return rhs / (tw * hb / ws + tp / ps)

        return self._newton_bordered(held_scalars, maxit, rtol, dp_of)

    def arclength_weights(self, length_m: float, pressure_pa: float):
        """Diagonal weights of the Riks norm: 1/(n L^2) on the n displacement dofs (an RMS),
        1/P^2 on the pressure, 0 on the pressure field q and the global scalars."""
        w = self.gf.vec.CreateVector()
        arr = w.FV().NumPy()
        arr[:] = 0.0
        n_u = self.fes.components[0].ndof
        arr[:n_u] = 1.0 / (n_u * length_m**2)
        arr[self.dofs_lam] = 1.0 / pressure_pa**2
        return w

    def newton_riks(self, x_pred, tangent, weights, held_scalars=(), maxit: int = 25, rtol=1e-8):
        """Riks step on the whole state: the solution on the hyperplane through the predictor
        x_pred normal to `tangent` in the weighted norm (robust where a projection of the path
        onto a few variables has a cusp). Starts from the current state."""
        ng = self.ng
        wt = tangent.CreateVector()
        wt.FV().NumPy()[:] = tangent.FV().NumPy() * weights.FV().NumPy()
        lam = self.dofs_lam
        diff = tangent.CreateVector()

        def dp_of_state(da, db):
            diff.data = self.gf.vec + da - x_pred
            num = ng.InnerProduct(wt, diff)
            den = ng.InnerProduct(wt, db) + wt[lam]
            return -num / den

        return self._newton_bordered(held_scalars, maxit, rtol, None, dp_of_state)

    def _newton_bordered(
        self, held_scalars, maxit: int, rtol: float, dp_of=None, dp_of_state=None
    ) -> int:
        """Displacement control: u, p with mean(w(u)) = delta, bordered on K (two solves).

        R(u, p) = R_int(u) - p dV/du is linear in p, so dV/du = R(u, p) - R(u, p + 1) exactly.
        Newton: du = a + dp b with K a = -R, K b = dV/du, and dp from h . (u + du) = delta.
        K, the tangent at fixed pressure, is symmetric: NGSolve's sparse LDL^T factorises it;
        it is singular only exactly at a pressure maximum, which the steps never hit.
        """
        ng = self.ng
        a = self._form("pressure")
        free = ng.BitArray(self.fes.FreeDofs())
        free.Clear(self.dofs_lam)
        for i in held_scalars:
            free.Clear(self.dofs_scalars[i])
        res = self.gf.vec.CreateVector()
        res1 = self.gf.vec.CreateVector()
        dv = self.gf.vec.CreateVector()
        backup = self.gf.vec.CreateVector()
        da = self.gf.vec.CreateVector()
        db = self.gf.vec.CreateVector()
        tol = (rtol**2) * self.energy_scale
        target = self.delta.Get()
        t0 = time.perf_counter()
        p_scale = 1.0e3 * max(1.0, abs(self.pressure()))
        for it in range(1, maxit + 1):
            p = self.pressure()
            a.AssembleLinearization(self.gf.vec)
            a.Apply(self.gf.vec, res)
            self.gf.vec[self.dofs_lam] = p + p_scale
            a.Apply(self.gf.vec, res1)
            self.gf.vec[self.dofs_lam] = p
            dv.data = (1.0 / p_scale) * (res - res1)
            inv = a.mat.Inverse(free, inverse="sparsecholesky")
            da.data = -1.0 * (inv * res)
            db.data = inv * dv
            hb = ng.InnerProduct(self._h, db)
            hu_a = ng.InnerProduct(self._h, self.gf.vec) + ng.InnerProduct(self._h, da)
            if not math.isfinite(hb) or abs(hb) < 1e-300:
                break
            if dp_of_state is not None:
                dp = dp_of_state(da, db)
                gap = 0.0
            else:
                dp = (target - hu_a) / hb if dp_of is None else dp_of(hu_a, hb, p)
                gap = 0.0 if dp_of is not None else target - hu_a
            da.data += dp * db
            err = abs(ng.InnerProduct(da, res))
            if not math.isfinite(err):
                break
            # damping: halve a step whose residual is not finite or grows 100x (a far guess)
            r0 = res.Norm()
            backup.data = self.gf.vec
            for _ in range(6):
                self.gf.vec.data += da
                self.gf.vec[self.dofs_lam] = p + dp
                a.Apply(self.gf.vec, res1)
                r1 = res1.Norm()
                if math.isfinite(r1) and r1 < 100.0 * r0:
                    break
                self.gf.vec.data = backup
                da.data *= 0.5
                dp *= 0.5
            self.newton_iterations += 1
            if err < tol and abs(gap) < 1e-9 * self.length_scale:
                self.wall_time_s += time.perf_counter() - t0
                return it
            if err > 1e6 * self.energy_scale:
                break
        self.wall_time_s += time.perf_counter() - t0
        raise ConvergenceError(f"Newton (displacement control) did not converge in {it} iterations")
