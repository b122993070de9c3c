"""Newton with line search, and continuation along an equilibrium path in (u, p).

Every solve is a bordered Newton iteration on [R(u, p) = f_int(u) - p dV/du = 0, N(u, p) = 0]
where N picks the control: prescribed pressure, prescribed cavity volume, or the Riks
(pseudo-arc-length) constraint t . (y - y0) = ds in scaled variables y = (u/L, p/P), which
passes pressure and volume limit points alike. The augmented system is solved with SuperLU,
which stays regular at a limit point where K alone is singular.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from softjump.fem.model import Model, _Inverted
from softjump.validation import InputError


class ConvergenceError(InputError):
    """Newton or the continuation failed; the message names the step, pressure and volume."""


@dataclasses.dataclass
class Point:
    """One converged equilibrium state."""

    pressure_pa: float
    volume_m3: float
    u: np.ndarray
    iterations: int


@dataclasses.dataclass
class Path:
    """An equilibrium path: pressure, cavity volume and displacements per converged step."""

    points: list[Point]
    newton_iterations: int = 0
    wall_time_s: float = 0.0
    factorizations: int = 0

    @property
    def pressure_pa(self) -> np.ndarray:
        return np.array([p.pressure_pa for p in self.points])

    @property
    def volume_m3(self) -> np.ndarray:
        return np.array([p.volume_m3 for p in self.points])

    def node_track(self, node: int) -> np.ndarray:
        """(n_points, 2) displacement of one node along the path (m)."""
        return np.array([p.u.reshape(-1, 2)[node] for p in self.points])


class Solver:
    """Equilibrium solves on one model with fixed dofs held at zero displacement."""

    def __init__(
        self,
        model: Model,
        length_scale_m: float,
        pressure_scale_pa: float,
        rtol: float = 1e-8,
        max_iterations: int = 25,
    ):
        self.model = model
        self.free = np.nonzero(model.free)[0]
        self.L = float(length_scale_m)
        self.P = float(pressure_scale_pa)
        self.rtol = rtol
        self.max_iterations = max_iterations
        self.iterations = 0
        self.factorizations = 0
        has_cavity = model._cavity_edges is not None
        u0 = np.zeros(model.n_dof)
        self.V0 = model.volume(u0) if has_cavity else 0.0
        if has_cavity:
            _, g, _ = model.volume(u0, derivatives=True)
            self.R_ref = self.P * np.linalg.norm(g[self.free])
        else:
            self.R_ref = self.P * self.L * self.L
        self._rms = self.L * np.sqrt(len(self.free))

    # ---- residual -----------------------------------------------------------------------
    def _residual(self, u, p, tangent):
        fint, K = self.model.internal(u, tangent)
        if self.model._cavity_edges is not None:
            V, g, H = self.model.volume(u, derivatives=True)
        else:
            V, g, H = 0.0, np.zeros(self.model.n_dof), None
        R = (fint - p * g)[self.free]
        if tangent:
            if H is not None:
                K = K - p * H
            K = K[self.free][:, self.free]
        return R, K, V, g[self.free]

    def newton(
        self, u, p, constraint, what: str, line_search: bool = True
    ) -> tuple[np.ndarray, float, float, int]:
        """Solve R = 0, N = 0 from (u, p); `constraint(uf, p, V, gf)` -> (N, dN/du_f, dN/dp).

        With `line_search` False (arc-length corrector, started from a close predictor) only
        steps that invert an element are cut back.
        """
        u = u.copy()
        f = self.free
        history = []
        for it in range(1, self.max_iterations + 1):
            try:
                R, K, V, g = self._residual(u, p, True)
            except _Inverted:
                raise ConvergenceError(f"{what}: elements inverted at the start of Newton") from None
            N, Nu, Np = constraint(u[f], p, V, g)
            aug = sp.bmat(
                [[K, sp.csr_matrix(-g[:, None])], [sp.csr_matrix(Nu[None, :]), sp.csr_matrix([[Np]])]],
                format="csc",
            )
            rhs = -np.concatenate([R, [N]])
            try:
                dx = spla.splu(aug, permc_spec="COLAMD").solve(rhs)
            except RuntimeError as err:
                raise ConvergenceError(f"{what}: singular system at iteration {it} ({err})") from None
            self.factorizations += 1
            if not np.all(np.isfinite(dx)):
                raise ConvergenceError(f"{what}: non-finite Newton step at iteration {it}")
            du, dp = dx[:-1], dx[-1]
            u, p, R, N = self._line_search(u, p, du, dp, R, constraint, what, it, line_search)
            self.iterations += 1
            history.append((np.linalg.norm(R) / self.R_ref, self._last_alpha))
            if it > 4 and history[-1][0] > 1e3 * history[0][0] and not line_search:
                break  # diverging: let the caller cut the step
            step = self._last_alpha * np.linalg.norm(du) / self._rms
            res = np.linalg.norm(R) / self.R_ref
            stalled = step < 1e-10 and res < 1e3 * self.rtol  # round-off floor of stiff rubber
            if (res <= self.rtol and step < 1e-5 or stalled) and abs(N) < 1e-8:
                return u, p, self.model.volume(u) if self.model._cavity_edges is not None else 0.0, it
        self.last_history = history
        raise ConvergenceError(
            f"{what}: Newton did not converge in {self.max_iterations} iterations "
            f"(residual {np.linalg.norm(R) / self.R_ref:.2e} of reference, p = {p:.6g} Pa)"
        )

    def _line_search(self, u, p, du, dp, R0, constraint, what, it, search=True):
        """Crisfield's energy line search: accept alpha where du . R(u + alpha du) is small.

        A residual-norm search would stall: the linearised step violates near-incompressibility
        at second order and the residual norm rises at alpha = 1 although Newton converges.
        Steps that invert an element are halved.
        """
        f = self.free
        s0 = float(du @ R0)
        alpha, lo, s_lo = 1.0, 0.0, s0
        best = None
        for _ in range(12):
            ut = u.copy()
            ut[f] += alpha * du
            pt = p + alpha * dp
            try:
                Rt, _, Vt, gt = self._residual(ut, pt, False)
            except _Inverted:
                alpha *= 0.5
                continue
            Nt = constraint(ut[f], pt, Vt, gt)[0]
            st = float(du @ Rt)
            if best is None or abs(st) < abs(best[0]):
                best = (st, alpha, ut, pt, Rt, Nt)
            if not search or s0 >= 0 or abs(st) <= 0.8 * abs(s0) or st * s0 > 0 and alpha == 1.0:
                break
            # Secant on s(alpha) between the last point of the same sign as s0 and this one.
            new = alpha - st * (alpha - lo) / (st - s_lo)
            alpha = float(np.clip(new, 0.1 * alpha, 0.9 * alpha))
        if best is None:
            raise ConvergenceError(f"{what}: every trial step inverts elements (iteration {it})")
        _, self._last_alpha, u, p, R, N = best
        return u, p, R, N

    # ---- controls ---------------------------------------------------------------------
    def at_pressure(self, u, p_target, what="pressure step"):
        def c(uf, p, V, g):
            return p - p_target, np.zeros_like(uf), 1.0

        return self.newton(u, p_target, c, what)

    def at_volume(self, u, p, v_target, what="volume step"):
        def c(uf, pp, V, g):
            return (V - v_target) / self.V_scale, g / self.V_scale, 0.0

        return self.newton(u, p, c, what)

    @property
    def V_scale(self) -> float:
        return max(abs(self.V0), 1e-30) if self.V0 else 1.0

    def _y(self, u, p):
        return np.concatenate([u[self.free] / self._rms, [p / self.P]])

    def tangent0(self, u, p):
        """Unit tangent in scaled variables along increasing pressure at (u, p)."""
        R, K, V, g = self._residual(u, p, True)
        b = spla.splu(K.tocsc()).solve(g)
        self.factorizations += 1
        t = np.concatenate([b * self.P / self._rms, [1.0]])
        return t / np.linalg.norm(t)

    def continuation(
        self,
        ds: float,
        stop,
        max_steps: int = 400,
        ds_max: float | None = None,
        ds_min: float | None = None,
        target_iterations: int = 5,
        u0: np.ndarray | None = None,
    ) -> Path:
        """Riks path from (u0, p = 0) until `stop(path)` is true; ds in scaled units."""
        t_start = time.perf_counter()
        ds_max = ds_max or 8 * ds
        ds_min = ds_min or ds / 256
        u = np.zeros(self.model.n_dof) if u0 is None else u0.copy()
        p = 0.0
        V = self.model.volume(u) if self.model._cavity_edges is not None else 0.0
        path = Path([Point(p, V, u.copy(), 0)])
        t = self.tangent0(u, p)
        f = self.free
        step = 0
        it0 = self.iterations
        ds_ok = ds
        while not stop(path):
            step += 1
            if step > max_steps:
                raise ConvergenceError(f"continuation: no end after {max_steps} steps (p = {p:.6g} Pa)")
            jumps = [2.0 * ds_ok, 4.0 * ds_ok, 8.0 * ds_ok]
            while True:
                y0 = self._y(u, p)
                yp = y0 + ds * t
                up = u.copy()
                up[f] = yp[:-1] * self._rms
                pp = yp[-1] * self.P

                def c(uf, pr, Vv, g, y0=y0, t=t, ds=ds):
                    y = np.concatenate([uf / self._rms, [pr / self.P]])
                    return float(t @ (y - y0) - ds), t[:-1] / self._rms, t[-1] / self.P

                try:
                    un, pn, Vn, its = self.newton(
                        up, pp, c, f"arc-length step {step} from p = {p:.6g} Pa, V = {V:.6g} m^3",
                        line_search=False,
                    )
                except ConvergenceError as err:
                    ds *= 0.5
                    if ds < ds_min and jumps:
                        # Tiny steps keep landing on a (bifurcation) point where the bordered
                        # system is singular; a longer step along the secant steps over it.
                        ds = jumps.pop(0)
                    elif ds < ds_min:
                        failure = ConvergenceError(f"{err}; step size fell below {ds_min:.3g}")
                        failure.path = path
                        raise failure from None
                    continue
                break
            yn = self._y(un, pn)
            tn = yn - y0
            t = tn / np.linalg.norm(tn)
            u, p, V = un, pn, Vn
            ds_ok = ds
            path.points.append(Point(p, V, u.copy(), its))
            ds = float(np.clip(ds * np.sqrt(target_iterations / max(its, 1)), ds_min, ds_max))
        path.newton_iterations = self.iterations - it0
        path.wall_time_s = time.perf_counter() - t_start
        path.factorizations = self.factorizations
        return path
