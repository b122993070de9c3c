"""Total-Lagrangian Newton solver with pressure, volume, syringe and displacement control.

Unknowns: P2 displacements u, a P1 pressure field q (mixed u-p, `materials`), the cavity
pressure lam (one global dof) and any number of extra global scalars (e.g. the tilt of a
symmetry plane held plane). Controls:
- pressure: lam is prescribed (its dof is not free); the load is the potential -p V(u).
- syringe / volume: lam is free and the Lagrangian carries -lam (V(u) + a lam - S) + a lam^2 / 2,
  whose lam-equation is V + a lam = S, seed 000 Eq. 3 with a = V_system / p0 and S the stroke
  (a = 0: volume control). Passes the pressure maximum.
- displacement: lam is free and the extra equation is mean(w(u)) = delta over a boundary
  (e.g. the shell's mean deflection); passes limit points in both pressure and volume.
Every form is exact (NGSolve differentiates the energy symbolically), so Newton converges
quadratically; `ConvergenceError` (an InputError) names the control value where it failed.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

from softjump.fem3d import cavity, materials, require
from softjump.fem3d.continuation import ArcLengthSteps
from softjump.fem3d.relaxation import Relaxation
from softjump.fem3d.state import ConvergenceError, State
from softjump.validation import InputError


class Model(ArcLengthSteps, Relaxation):
    """A hyperelastic body meshed with NGSolve, its supports, cavity and extra energies.

    Args:
        mesh: ngsolve.Mesh (lengths in m).
        regions: {material region name: materials.Yeoh}; every region must be listed.
        fixed: {"x"|"y"|"z": boundary-name regex} held at zero displacement in that component.
        cavity_walls: boundary-name regex of the cavity walls (None: no pressure load).
        n_scalars: extra global unknowns available to `add_energy` callbacks.
        order: polynomial order of u (q is order - 1).
        cavity_dims: coordinates of the volume's divergence form (`cavity.volume_density`).
    """

    def __init__(
        self,
        mesh,
        regions: dict,
        fixed: dict[str, str],
        cavity_walls: str | None,
        n_scalars: int = 0,
        order: int = 2,
        cavity_dims: tuple[int, ...] = (0, 1, 2),
    ) -> None:
        ng = require()
        self.ng = ng
        self.mesh = mesh
        self.regions = regions
        missing = set(mesh.GetMaterials()) - set(regions)
        if missing:
            raise InputError(f"mesh regions without a material: {sorted(missing)}")
        kw = {f"dirichlet{c}": fixed[c] for c in ("x", "y", "z") if c in fixed}
        spaces = [ng.VectorH1(mesh, order=order, **kw), ng.H1(mesh, order=order - 1)]
        spaces += [ng.NumberSpace(mesh) for _ in range(1 + n_scalars)]
        self.fes = ng.FESpace(spaces)
        trial = self.fes.TrialFunction()
        self.u, self.q, self.lam = trial[0], trial[1], trial[2]
        self.scalars = trial[3:]
        self.gf = ng.GridFunction(self.fes)
        self.cavity_walls = cavity_walls
        self.cavity_dims = tuple(cavity_dims)
        self.energies: list = []  # (callable(model) -> CF, measure)
        self.residuals: list = []  # (callable(model, test) -> CF, measure)
        self.stroke = ng.Parameter(0.0)
        self.compliance = ng.Parameter(0.0)
        self.delta = ng.Parameter(0.0)
        self._forms: dict = {}
        self.dofs_lam = self._dof_range(2)
        self.dofs_scalars = [self._dof_range(3 + i) for i in range(n_scalars)]
        vol = sum(ng.Integrate(1.0, mesh, definedon=mesh.Materials(r)) for r in regions)
        mu = max(m.shear_modulus_pa for m in regions.values())
        self.energy_scale = mu * vol  # J: the stored energy at unit strain
        self.length_scale = vol ** (1.0 / 3.0)
        if cavity_walls is not None:
            self.cavity_area = ng.Integrate(1.0, mesh, definedon=mesh.Boundaries(cavity_walls))
        self.displacement_boundary = None
        self.newton_iterations = 0
        self.wall_time_s = 0.0

    # --- pieces ---
    def _dof_range(self, component: int) -> int:
        start = sum(self.fes.components[i].ndof for i in range(component))
        return start

    @property
    def n_dof(self) -> int:
        """Number of unknowns (free and fixed)."""
        return self.fes.ndof

    def displacement(self):
        """The displacement GridFunction component."""
        return self.gf.components[0]

    def scalar(self, i: int) -> float:
        """Value of extra global unknown i."""
        return float(self.gf.vec[self.dofs_scalars[i]])

    def set_scalar(self, i: int, value: float) -> None:
        """Set extra global unknown i (a prescribed value when it is held)."""
        self.gf.vec[self.dofs_scalars[i]] = value

    def add_energy(self, term: Callable, measure) -> None:
        """Add a stored-energy term `term(model)` (a CF of the trial functions) over `measure`."""
        self.energies.append((term, measure))
        self._forms.clear()

    def volume(self) -> float:
        """Current cavity volume (m^3)."""
        ng = self.ng
        return float(
            ng.Integrate(
                cavity.volume_density(self.displacement(), self.cavity_dims),
                self.mesh,
                ng.BND,
                definedon=self.mesh.Boundaries(self.cavity_walls),
            )
        )

    def pressure(self) -> float:
        """Current cavity pressure lam (Pa)."""
        return float(self.gf.vec[self.dofs_lam])

    def stored_energy(self) -> float:
        """Elastic energy of the current state (J), materials only (q at equilibrium)."""
        ng = self.ng
        F = materials.deformation_gradient(self.displacement())
        q = self.gf.components[1]
        return float(
            sum(
                ng.Integrate(
                    materials.energy_density(m, F, q), self.mesh, definedon=self.mesh.Materials(r)
                )
                for r, m in self.regions.items()
            )
        )

    def _internal(self):
        ng = self.ng
        F = materials.deformation_gradient(self.u)
        e = None
        for r, m in self.regions.items():
            term = materials.energy_density(m, F, self.q) * ng.dx(definedon=self.mesh.Materials(r))
            e = term if e is None else e + term
        for term, measure in self.energies:
            e = e + term(self) * measure
        return e

    def _form(self, control: str):
        if control in self._forms:
            return self._forms[control]
        ng = self.ng
        a = ng.BilinearForm(self.fes, symmetric=control != "displacement")
        e = self._internal()
        if self.cavity_walls is not None:
            ds = ng.ds(definedon=self.mesh.Boundaries(self.cavity_walls))
            vd = cavity.volume_density(self.u, self.cavity_dims)
            if control in ("pressure", "syringe"):
                per_area = 1.0 / self.cavity_area
                e = e - self.lam * (vd - self.stroke * per_area) * ds
                e = e - 0.5 * self.compliance * self.lam * self.lam * per_area * ds
                a += ng.Variation(e)
            elif control == "displacement":
                # bordered on the pressure-control form (symmetric): see `_newton_bordered`
                return self._form("pressure")
            else:
                raise InputError(f"unknown control {control!r}")
        else:
            a += ng.Variation(e)
        self._forms[control] = a
        return a

    def set_displacement_control(self, component: int, boundary: str, sign: float = 1.0) -> None:
        """Control mode 'displacement' drives sign * mean(u[component]) over `boundary`."""
        ng = self.ng
        area = ng.Integrate(1.0, self.mesh, definedon=self.mesh.Boundaries(boundary))
        comp = component if sign > 0 else -component - 1
        self.displacement_boundary = (comp, boundary, area)
        v = self.fes.TestFunction()[0]
        h = ng.LinearForm(self.fes)
        h += (
            (v[component] if sign > 0 else -v[component])
            / area
            * ng.ds(definedon=self.mesh.Boundaries(boundary))
        )
        h.Assemble()
        self._h = h.vec

    def mean_displacement(self) -> float:
        """sign * mean(u[component]) over the displacement-control boundary (m)."""
        ng = self.ng
        comp, bnd, area = self.displacement_boundary
        uu = self.displacement()
        w = uu[comp] if comp >= 0 else -uu[-comp - 1]
        return float(ng.Integrate(w, self.mesh, ng.BND, definedon=self.mesh.Boundaries(bnd)) / area)

    # --- Newton ---
    def newton(self, control: str, held_scalars=(), maxit: int = 25, rtol: float = 1e-8) -> int:
        """Newton iterations in place; returns the count; ConvergenceError on failure."""
        if control == "displacement":
            return self._newton_bordered(held_scalars, maxit, rtol)
        ng = self.ng
        a = self._form(control)
        free = ng.BitArray(self.fes.FreeDofs())
        if control == "pressure" or self.cavity_walls is None:
            free.Clear(self.dofs_lam)
        for i in held_scalars:
            free.Clear(self.dofs_scalars[i])
        res = self.gf.vec.CreateVector()
        du = self.gf.vec.CreateVector()
        tol = (rtol**2) * self.energy_scale
        t0 = time.perf_counter()
        for it in range(1, maxit + 1):
            a.AssembleLinearization(self.gf.vec)
            a.Apply(self.gf.vec, res)
            # Symmetric (variational) forms: NGSolve's sparse LDL^T, 10-15x faster here than
            # UMFPACK; the displacement control's bordered form is not symmetric.
            method = "umfpack" if control == "displacement" else "sparsecholesky"
            inv = a.mat.Inverse(free, inverse=method)
            du.data = inv * res
            err = abs(ng.InnerProduct(du, res))
            if not math.isfinite(err):
                break
            self.gf.vec.data -= du
            self.newton_iterations += 1
            if err < tol:
                self.wall_time_s += time.perf_counter() - t0
                return it
            if err > 1e6 * self.energy_scale:
                break
        self.wall_time_s += time.perf_counter() - t0
        raise ConvergenceError(f"Newton ({control} control) did not converge in {it} iterations")

    def reaction(self, control: str, scalar: int) -> float:
        """Residual of a held global scalar: the generalised force conjugate to it."""
        a = self._form(control)
        res = self.gf.vec.CreateVector()
        a.Apply(self.gf.vec, res)
        return float(res[self.dofs_scalars[scalar]])

    # --- controlled solves with step halving ---
    def solve(self, control: str, value: float, held_scalars=(), maxit: int = 25) -> State:
        """One equilibrium at the control value (Pa for pressure, m^3 stroke, m displacement)."""
        if control == "pressure":
            self.gf.vec[self.dofs_lam] = value
        elif control == "syringe":
            self.stroke.Set(value)
        elif control == "displacement":
            self.delta.Set(value)
        it = self.newton(control, held_scalars, maxit)
        return self.state(value, it)

    def state(self, control_value: float = math.nan, iterations: int = 0) -> State:
        """The current state as a State."""
        vol = self.volume() if self.cavity_walls is not None else math.nan
        return State(
            self.pressure(),
            vol,
            control_value,
            iterations,
            tuple(self.scalar(i) for i in range(len(self.dofs_scalars))),
        )

    def march(
        self,
        control: str,
        values,
        held_scalars=(),
        progress=None,
        min_fraction: float = 1.0 / 64.0,
        callback: Callable | None = None,
    ) -> list[State]:
        """Solve along `values`, halving a failed step (down to `min_fraction` of it)."""
        out = []
        current = self._control_value(control)
        saved = self.gf.vec.CreateVector()
        for k, target in enumerate(values):
            frac = 1.0
            while True:
                saved.data = self.gf.vec
                step_to = current + frac * (target - current)
                try:
                    st = self.solve(control, step_to, held_scalars)
                except ConvergenceError:
                    self.gf.vec.data = saved
                    frac *= 0.5
                    if frac < min_fraction:
                        raise ConvergenceError(
                            f"{control} control failed between {current:.6g} and {target:.6g} "
                            f"(step {k}, pressure {self.pressure():.6g} Pa)"
                        ) from None
                    continue
                current = step_to
                if frac == 1.0 or abs(step_to - target) <= 1e-12 * max(1.0, abs(target)):
                    break
                frac = min(1.0, 2.0 * frac)
            out.append(st)
            if callback is not None:
                callback(self, st)
            if progress is not None:
                progress.update(k + 1, f"p {st.pressure_pa / 1e3:.2f} kPa")
        return out

    def _control_value(self, control: str) -> float:
        if control == "pressure":
            return self.pressure()
        if control == "syringe":
            return self.stroke.Get()
        return self.delta.Get()
