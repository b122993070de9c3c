"""Equilibrium at a fixed pressure by descent (how a body snaps at that pressure), and the
stored elastic energy, for `solver.Model`."""

from __future__ import annotations

from softjump.fem3d.state import ConvergenceError, State


class Relaxation:
    """Mixin of `solver.Model`: pseudo-transient descent to a stable state, stored energy."""

    def elastic_energy(self) -> float:
        """Stored energy of the current state (J): materials, contact and penalty terms, and
        the multiplier terms (zero at equilibrium); without the pressure's potential."""
        ng = self.ng
        if "energy" not in self._forms:
            a = ng.BilinearForm(self.fes, symmetric=True)
            a += ng.Variation(self._internal())
            self._forms["energy"] = a
        damping = getattr(self, "_damping", None)
        c = damping[0].Get() if damping else 0.0
        if damping:
            damping[0].Set(0.0)
        e = float(self._forms["energy"].Energy(self.gf.vec))
        if damping:
            damping[0].Set(c)
        return e

    def relax(
        self,
        pressure_pa: float,
        held_scalars=(),
        c0: float | None = None,
        max_steps: int = 150,
        tol_m: float | None = None,
        progress=None,
    ) -> State:
        """Equilibrium at a prescribed pressure reached by descent from the current state:
        pseudo-transient continuation (an implicit gradient flow). Each step minimises
        Pi(u) + c/2 int |u - u_n|^2 dX (Pi the potential at this pressure, u_n the last step),
        c in Pa/m^2 (default mu / L^2, L the body's size) shrinking by 3x (1.5x) after steps of
        <= 4 (<= 6) Newton iterations, growing 2x after > 8 and 4x after a failed one. The path
        passes limit points the way the body snaps at fixed pressure and ends at a stable
        equilibrium (a local minimum of Pi, within the model's symmetry). Done when a step
        moves no point by more than `tol_m` (1e-6 L) and a last undamped Newton converges.
        """
        ng = self.ng
        if getattr(self, "_damping", None) is None:
            c_par = ng.Parameter(0.0)
            u_prev = ng.GridFunction(self.fes)
            self._damping = (c_par, u_prev)
            up = u_prev.components[0]
            self.add_energy(lambda mm: 0.5 * c_par * ng.InnerProduct(mm.u - up, mm.u - up), ng.dx)
        c_par, u_prev = self._damping
        mu = max(m.shear_modulus_pa for m in self.regions.values())
        c = c0 if c0 is not None else mu / self.length_scale**2
        c_min = 1.0e-8 * mu / self.length_scale**2
        tol = tol_m if tol_m is not None else 1.0e-6 * self.length_scale
        n_u = self.fes.components[0].ndof
        self.gf.vec[self.dofs_lam] = pressure_pa
        saved = self.gf.vec.CreateVector()
        for step in range(max_steps):
            u_prev.vec.data = self.gf.vec
            saved.data = self.gf.vec
            c_par.Set(c)
            try:
                its = self.newton("pressure", held_scalars, maxit=12)
            except ConvergenceError:
                self.gf.vec.data = saved
                c *= 4.0
                continue
            moved = float(abs(self.gf.vec.FV().NumPy()[:n_u] - u_prev.vec.FV().NumPy()[:n_u]).max())
            if progress is not None:
                progress(self, step, c, moved)
            if moved < tol or c <= c_min:
                saved.data = self.gf.vec
                c_par.Set(0.0)
                try:
                    its = self.newton("pressure", held_scalars, maxit=12)
                    return self.state(pressure_pa, its)
                except ConvergenceError:
                    self.gf.vec.data = saved
                    c_par.Set(c)
            if its <= 4:
                c /= 3.0
            elif its <= 6:
                c /= 1.5
            elif its > 8:
                c *= 2.0
        c_par.Set(0.0)
        raise ConvergenceError(
            f"relaxation at {pressure_pa:.6g} Pa did not settle in {max_steps} steps"
        )
