"""Newton with line search, and continuation along an equilibrium path in (u, p).

Every solve is a bordered Newton iteration on [R(u, p) = f_int(u) - p dV/du = 0, N(u, p) = 0]
where N picks the control: prescribed pressure, prescribed cavity volume, a prescribed nodal
displacement, or the Riks (pseudo-arc-length) constraint t . (y - y0) = ds in scaled
variables y = (u/L, p/P), which passes pressure and volume limit points alike. The augmented
system is solved with SuperLU, which stays regular at a limit point where K alone is
singular. The element pressures of the mixed elements are carried as unknowns (see
`Model.internal`).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from softjump.fem.model import Model, _Inverted
from softjump.validation import InputError


class ConvergenceError(InputError):
    """Newton or the continuation failed; the message names the step, pressure and volume."""

    path: Path | None = None


@dataclasses.dataclass
class State:
    """One converged equilibrium state: displacements u (m), element pressures pe (Pa)."""

    pressure_pa: float
    volume_m3: float
    u: np.ndarray
    pe: np.ndarray
    iterations: int = 0


@dataclasses.dataclass
class Path:
    """An equilibrium path: pressure, cavity volume and displacements per converged step."""

    points: list[State]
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


Constraint = Callable[[np.ndarray, float, float, np.ndarray], tuple[float, np.ndarray, float]]


class Solver:
    """Equilibrium solves on one model; fixed dofs stay at zero displacement.

    length_scale_m and pressure_scale_pa scale the arc-length and the convergence test
    (residual <= rtol * pressure_scale * |dV/du|).
    """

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
        self.has_cavity = model.cavity is not None
        u0 = np.zeros(model.n_dof)
        if self.has_cavity:
            self.V0, g, _ = model.volume(u0, derivatives=True)
            self.R_ref = self.P * np.linalg.norm(g[self.free])
        else:
            self.V0 = 0.0
            self.R_ref = self.P * self.L * self.L
        self._rms = self.L * np.sqrt(len(self.free))
        self.last_history: list[tuple[float, float]] = []

    def initial(self) -> State:
        n = len(self.model.mesh.elements)
        return State(0.0, self.V0, np.zeros(self.model.n_dof), np.zeros(n))

    # ---- residual -----------------------------------------------------------------------
    def _residual(self, u, pe, p, tangent):
        fint, K = self.model.internal(u, tangent, pe)
        if self.has_cavity:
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
        self, state: State, constraint: Constraint, what: str, line_search: bool = True
    ) -> State:
        """Solve R = 0, N = 0 from `state`; `constraint(uf, p, V, gf)` -> (N, dN/du_f, dN/dp).

        With line_search the step is halved while it blows up the equilibrium residual; without
        it (the arc-length corrector, which starts from a close predictor) only steps that
        invert an element are cut back.
        """
        u, pe, p = state.u.copy(), state.pe.copy(), state.pressure_pa
        f = self.free
        history = []
        res = np.inf
        for it in range(1, self.max_iterations + 1):
            try:
                R, K, V, g = self._residual(u, pe, p, True)
            except _Inverted:
                raise ConvergenceError(
                    f"{what}: elements inverted at Newton iteration {it}"
                ) from None
            rp = self.model._last_rp.copy()
            N, Nu, Np = constraint(u[f], p, V, g)
            aug = sp.bmat(
                [
                    [K, sp.csr_matrix(-g[:, None])],
                    [sp.csr_matrix(Nu[None, :]), sp.csr_matrix([[Np]])],
                ],
                format="csc",
            )
            rhs = -np.concatenate([R, [N]])
            try:
                dx = spla.splu(aug, permc_spec="COLAMD").solve(rhs)
            except RuntimeError as err:
                raise ConvergenceError(
                    f"{what}: singular system at iteration {it} ({err})"
                ) from None
            self.factorizations += 1
            if not np.all(np.isfinite(dx)):
                raise ConvergenceError(f"{what}: non-finite Newton step at iteration {it}")
            du = np.zeros_like(u)
            du[f] = dx[:-1]
            dp = dx[-1]
            dpe = self.model.pressure_update(pe, du) - pe
            u, pe, p, R, N, alpha = self._line_search(
                u, pe, p, du, dpe, dp, R, constraint, what, it, line_search
            )
            self.iterations += 1
            res = np.linalg.norm(R) / self.R_ref
            history.append((res, alpha))
            step = alpha * np.linalg.norm(du) / self._rms
            vol_res = float(np.max(np.abs(rp))) if rp.size else 0.0
            stalled = step < 1e-10 and res < 1e3 * self.rtol  # round-off floor of stiff rubber
            if (res <= self.rtol and step < 1e-5 or stalled) and abs(N) < 1e-8 and vol_res < 1e-6:
                self.last_history = history
                V = self.model.volume(u) if self.has_cavity else 0.0
                pe_c = self.model.pressure_from(u)
                return State(float(p), float(V), u, np.where(self.model._mixed, pe, pe_c), it)
            if it > 4 and res > 1e3 * history[0][0] and not line_search:
                break  # diverging: let the caller cut the step
        self.last_history = history
        raise ConvergenceError(
            f"{what}: Newton did not converge in {len(history)} iterations "
            f"(residual {res:.2e} of reference, p = {p:.6g} Pa)"
        )

    def _line_search(self, u, pe, p, du, dpe, dp, R0, constraint, what, it, search=True):
        """Safeguarded Newton step: alpha = 1 unless the step inverts an element or (with
        `search`) blows the equilibrium residual up; then alpha is halved (up to 10 times).

        The test uses the uncondensed force residual (element pressures as unknowns): the
        condensed one carries kappa times the second-order volume error of a linear step and
        would reject good Newton steps in nearly incompressible rubber.
        """
        f = self.free
        r0 = np.linalg.norm(R0 - self.model._last_constraint_force[f]) if search else np.inf
        alpha = 1.0
        for _ in range(11):
            ut, pet, pt = u + alpha * du, pe + alpha * dpe, p + alpha * dp
            try:
                Rt, _, Vt, gt = self._residual(ut, pet, pt, False)
            except _Inverted:
                alpha *= 0.5
                continue
            ru = np.linalg.norm(Rt - self.model._last_constraint_force[f])
            if not np.isfinite(ru) or (search and ru > 100.0 * max(r0, self.R_ref)):
                alpha *= 0.5
                continue
            Nt = constraint(ut[f], pt, Vt, gt)[0]
            return ut, pet, pt, Rt, Nt, alpha
        raise ConvergenceError(f"{what}: no acceptable Newton step at iteration {it}")

    # ---- controls ---------------------------------------------------------------------
    def at_pressure(self, state: State, p_target: float, what: str = "pressure step") -> State:
        """Equilibrium at prescribed pressure p_target (Pa), starting from `state`."""

        def c(uf, p, V, g):
            return p - p_target, np.zeros_like(uf), 1.0

        start = dataclasses.replace(state, pressure_pa=float(p_target))
        return self.newton(start, c, what)

    def pressure_states(self, pressures, start: State | None = None, what: str = "") -> list[State]:
        """Equilibria at the given increasing pressures (Pa): each increment is halved until
        Newton converges; the predictor extrapolates the last two states."""
        cur, prev, out = start or self.initial(), None, []
        for target in map(float, pressures):
            while abs(cur.pressure_pa - target) > 1e-9 * max(1.0, abs(target)):
                trial = target
                while True:
                    guess = cur
                    if prev is not None and cur.pressure_pa != prev.pressure_pa:
                        r = (trial - cur.pressure_pa) / (cur.pressure_pa - prev.pressure_pa)
                        guess = State(
                            trial,
                            cur.volume_m3,
                            cur.u + r * (cur.u - prev.u),
                            cur.pe + r * (cur.pe - prev.pe),
                        )
                    try:
                        new = self.at_pressure(guess, trial, f"{what} at {trial:.6g} Pa")
                        break
                    except ConvergenceError:
                        if abs(trial - cur.pressure_pa) < 1e-3 * max(abs(target), self.P):
                            raise
                        trial = cur.pressure_pa + 0.5 * (trial - cur.pressure_pa)
                prev, cur = cur, new
            out.append(cur)
        return out

    def at_volume(self, state: State, v_target: float, what: str = "volume step") -> State:
        """Equilibrium at prescribed cavity volume v_target (m^3), pressure unknown."""
        scale = max(abs(self.V0), 1e-30)

        def c(uf, p, V, g):
            return (V - v_target) / scale, g / scale, 0.0

        return self.newton(state, c, what)

    def at_displacement(self, state: State, dof: int, value_m: float, what: str = "") -> State:
        """Equilibrium with one free dof held at value_m (m), pressure unknown."""
        k = int(np.searchsorted(self.free, dof))
        if k >= len(self.free) or self.free[k] != dof:
            raise InputError(f"dof {dof} is fixed; cannot control it")

        def c(uf, p, V, g):
            e = np.zeros_like(uf)
            e[k] = 1.0 / self.L
            return (uf[k] - value_m) / self.L, e, 0.0

        return self.newton(state, c, what or f"displacement control at {value_m:.6g} m")

    def _y(self, s: State) -> np.ndarray:
        return np.concatenate([s.u[self.free] / self._rms, [s.pressure_pa / self.P]])

    def tangent0(self, s: State, sign: float = 1.0) -> np.ndarray:
        """Unit tangent in scaled variables along increasing (sign=1) pressure at `s`."""
        _, K, _, g = self._residual(s.u, s.pe, s.pressure_pa, True)
        b = spla.splu(K.tocsc()).solve(g)
        self.factorizations += 1
        t = sign * np.concatenate([b * self.P / self._rms, [1.0]])
        return t / np.linalg.norm(t)

    def continuation(
        self,
        ds: float,
        stop: Callable[[Path], bool],
        max_steps: int = 400,
        ds_max: float | None = None,
        ds_min: float | None = None,
        target_iterations: int = 5,
        start: State | None = None,
        direction: float = 1.0,
    ) -> Path:
        """Riks path from `start` (default: unloaded) until `stop(path)`; ds in scaled units.

        `direction` +1 starts toward increasing pressure, -1 toward decreasing.
        """
        t_start = time.perf_counter()
        ds_max = ds_max or 8 * ds
        ds_min = ds_min or ds / 256
        cur = start or self.initial()
        path = Path([cur])
        t = self.tangent0(cur, direction)
        dpe = np.zeros_like(cur.pe)  # pressure secant per unit ds (predictor)
        f = self.free
        step, it0, ds_ok = 0, self.iterations, ds
        while not stop(path):
            step += 1
            if step > max_steps:
                err = ConvergenceError(
                    f"continuation: no end after {max_steps} steps (p = {cur.pressure_pa:.6g} Pa)"
                )
                err.path = path
                raise err
            jumps = [2.0 * ds_ok, 4.0 * ds_ok, 8.0 * ds_ok]
            y0 = self._y(cur)
            while True:
                yp = y0 + ds * t
                up = cur.u.copy()
                up[f] = yp[:-1] * self._rms
                guess = State(yp[-1] * self.P, cur.volume_m3, up, cur.pe + ds * dpe)

                def c(uf, pr, Vv, g, y0=y0, t=t, ds=ds):
                    y = np.concatenate([uf / self._rms, [pr / self.P]])
                    return float(t @ (y - y0) - ds), t[:-1] / self._rms, t[-1] / self.P

                what = (
                    f"arc-length step {step} from p = {cur.pressure_pa:.6g} Pa, "
                    f"V = {cur.volume_m3:.6g} m^3"
                )
                try:
                    new = self.newton(guess, c, what, line_search=False)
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
            dy = self._y(new) - y0
            dist = float(np.linalg.norm(dy))
            t = dy / dist
            dpe = (new.pe - cur.pe) / dist
            cur = new
            ds_ok = ds
            path.points.append(cur)
            ds = float(
                np.clip(ds * np.sqrt(target_iterations / max(cur.iterations, 1)), ds_min, ds_max)
            )
        path.newton_iterations = self.iterations - it0
        path.wall_time_s = time.perf_counter() - t_start
        path.factorizations = self.factorizations
        return path
