"""Closed-form solutions and benchmark problems the FEM is verified against.

- Thick incompressible neo-Hookean sphere / cylinder (plane strain) under internal pressure:
  p = int_{lambda_b}^{lambda_a} W'(lambda) / (lambda^3 - 1) dlambda (sphere) and
  / (lambda^2 - 1) (cylinder) (Ogden, Non-linear Elastic Deformations, 1984, sections 5.3);
  closed forms below.
- Thin neo-Hookean sphere: p = 2 mu (h0/r0)(lambda^-1 - lambda^-7), maximum
  1.2395 mu h0/r0 at lambda = 7^(1/6).
- Classical buckling pressure of a complete spherical shell (Zoelly 1915):
  p_cl = 2 E (t/R)^2 / sqrt(3 (1 - nu^2)).
- Clamped shallow spherical cap under pressure on its convex side: limit-point pressure
  p_cr / p_cl against the geometric parameter lambda = (12 (1 - nu^2))^(1/4) alpha sqrt(R/t)
  (Budiansky 1959; Huang 1964): no limit point for lambda below about 3.2.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import scipy.sparse.linalg as spla

from softjump.fem import material, mesh
from softjump.fem import model as model_lib
from softjump.fem.model import Model
from softjump.fem.solver import ConvergenceError, Solver
from softjump.validation import InputError, in_range, positive


# ---- closed forms ----------------------------------------------------------------------
def thick_sphere_pressure(mu_pa: float, inner_m: float, outer_m: float, lam_a: float) -> float:
    """Internal pressure (Pa) of an incompressible neo-Hookean sphere at inner stretch lam_a."""
    a = lam_a * inner_m
    b = (outer_m**3 - inner_m**3 + a**3) ** (1 / 3)
    lam_b = b / outer_m
    return 2 * mu_pa * ((1 / lam_b - 1 / lam_a) + (lam_b**-4 - lam_a**-4) / 4)


def thick_cylinder_pressure(mu_pa: float, inner_m: float, outer_m: float, lam_a: float) -> float:
    """Internal pressure (Pa) of an incompressible neo-Hookean tube in plane strain."""
    a = lam_a * inner_m
    b = math.sqrt(outer_m**2 - inner_m**2 + a**2)
    lam_b = b / outer_m
    return mu_pa * (math.log(lam_a / lam_b) + (lam_b**-2 - lam_a**-2) / 2)


def thin_sphere_pressure(mu_pa: float, h0_m: float, r0_m: float, lam: float) -> float:
    """Membrane pressure (Pa) of a thin neo-Hookean sphere at stretch lam."""
    return 2 * mu_pa * h0_m / r0_m * (1 / lam - lam**-7)


def thin_sphere_pmax(mu_pa: float, h0_m: float, r0_m: float) -> tuple[float, float]:
    """(p_max in Pa, stretch at p_max) of the thin neo-Hookean sphere: 1.2395 mu h0/r0, 7^(1/6)."""
    lam = 7 ** (1 / 6)
    return thin_sphere_pressure(mu_pa, h0_m, r0_m, lam), lam


def classical_buckling_pressure(
    young_pa: float, poisson: float, thickness_m: float, radius_m: float
) -> float:
    """Zoelly's p_cl = 2 E (t/R)^2 / sqrt(3 (1 - nu^2)) (Pa)."""
    return 2 * young_pa * (thickness_m / radius_m) ** 2 / math.sqrt(3 * (1 - poisson**2))


def cap_lambda(radius_m: float, thickness_m: float, half_angle_rad: float, poisson: float) -> float:
    """Shallow-cap geometric parameter lambda = (12(1-nu^2))^(1/4) alpha sqrt(R/t)."""
    return (12 * (1 - poisson**2)) ** 0.25 * half_angle_rad * math.sqrt(radius_m / thickness_m)


# ---- FEM problems ----------------------------------------------------------------------
def sphere_model(
    inner_m: float, outer_m: float, mat: material.Material, n_arc: int, n_thick: int
) -> Model:
    """Hemisphere (r, z >= 0) of a spherical shell, axisymmetric, cavity on the inner face."""
    msh = _quarter_annulus("sphere", "shell", inner_m, outer_m, n_arc, n_thick)
    m = Model(msh, mat, "axisymmetric")
    m.fix_axis()
    m.fix(m.nodes_where(lambda x, y: np.abs(y) < 1e-12 * outer_m), (1,))
    return m


def cylinder_model(
    inner_m: float, outer_m: float, mat: material.Material, n_arc: int, n_thick: int
) -> Model:
    """Quarter of a thick tube in plane strain, cavity on the inner face."""
    msh = _quarter_annulus("tube", "tube", inner_m, outer_m, n_arc, n_thick)
    m = Model(msh, mat, "plane_strain")
    m.fix(m.nodes_where(lambda x, y: np.abs(x) < 1e-12 * outer_m), (0,))
    m.fix(m.nodes_where(lambda x, y: np.abs(y) < 1e-12 * outer_m), (1,))
    return m


def _quarter_annulus(
    what: str, region: str, inner_m: float, outer_m: float, n_arc: int, n_thick: int
) -> mesh.Mesh:
    """Quarter annulus 0 <= angle <= pi/2 between the radii, sides `inner` and `outer`."""
    if not 0 < inner_m < outer_m:
        raise InputError(f"{what} needs 0 < inner < outer radius, got {inner_m!r}, {outer_m!r}")
    b = mesh.MeshBuilder(2)
    b.block(
        region,
        mesh.polar((0.0, 0.0), inner_m, outer_m, 0.0, math.pi / 2),
        n_arc,
        n_thick,
        sides={"t0": "inner", "t1": "outer"},
    )
    return b.build()


def inflate(
    model: Model, inner_node: int, inner_m: float, stretches: list[float], pressure_scale_pa: float
):
    """Volume-controlled inflation to given inner stretches; returns [(stretch_fem, p_pa)]."""
    model.set_cavity(model.mesh.chain("-inner"))
    solver = Solver(model, inner_m, pressure_scale_pa)
    state = solver.initial()
    out = []
    dim = 3 if model.kind == "axisymmetric" else 2
    for lam in stretches:
        state = solver.at_volume(state, solver.V0 * lam**dim, f"inflation to stretch {lam:g}")
        x = model.mesh.nodes[inner_node] + state.u.reshape(-1, 2)[inner_node]
        out.append((float(np.hypot(*x) / inner_m), float(state.pressure_pa)))
    return out


def sphere_buckling_pressure(
    young_pa: float,
    poisson: float,
    thickness_m: float,
    radius_m: float,
    n_arc: int = 60,
    n_thick: int = 2,
) -> float:
    """External pressure (Pa) at which the hemisphere model's tangent stiffness turns singular.

    Pressure-controlled prebuckling path; the eigenvalues of K nearest zero (load stiffness
    included) are tracked and the first pressure with a negative one is bracketed and bisected.
    The half model keeps the modes symmetric about the equator.
    """
    mat = material.compressible_neo_hookean(young_pa, poisson)
    m = sphere_model(radius_m - thickness_m / 2, radius_m + thickness_m / 2, mat, n_arc, n_thick)
    m.set_cavity(m.mesh.chain("outer"))  # fluid outside: the outer face walked clockwise
    p_cl = classical_buckling_pressure(young_pa, poisson, thickness_m, radius_m)
    solver = Solver(m, thickness_m, p_cl)
    state = solver.initial()

    def lowest(p):
        nonlocal state
        state = solver.at_pressure(state, p, f"external pressure {p:.6g} Pa")
        _, K, _, _ = solver._residual(state.u, state.pe, p, True)
        vals = spla.eigsh(K.tocsc(), k=3, sigma=0.0, which="LM", return_eigenvectors=False)
        return float(np.min(vals))

    # March up in 5 % steps until K has a negative eigenvalue, then bisect the bracket.
    lo, hi, below = 0.0, None, state
    for f in np.arange(0.70, 1.60, 0.05):
        if lowest(f * p_cl) < 0:
            hi = f * p_cl
            break
        lo, below = f * p_cl, state
    if hi is None:
        raise ConvergenceError(f"no buckling of the sphere below {1.6 * p_cl:.6g} Pa")
    for _ in range(7):
        mid = 0.5 * (lo + hi)
        state = below
        if lowest(mid) < 0:
            hi = mid
        else:
            lo, below = mid, state
    return 0.5 * (lo + hi)


@dataclasses.dataclass
class CapResult:
    snap_pressure_pa: float | None
    p_cl_pa: float
    lambda_geometric: float
    apex_deflection_at_snap_m: float | None
    path_pressure_pa: list[float]
    path_apex_deflection_m: list[float]
    n_dof: int
    newton_iterations: int


def clamped_cap(
    radius_m: float,
    thickness_m: float,
    half_angle_rad: float,
    young_pa: float,
    poisson: float,
    n_arc: int = 40,
    n_thick: int | None = None,
    max_deflection_ratio: float = 3.0,
) -> CapResult:
    """Clamped spherical cap, pressure on its convex side: limit-point pressure by Riks.

    Mid-surface radius R, thickness T, half-angle alpha; the edge face is fully fixed; the path
    is followed until the apex has moved `max_deflection_ratio` times the cap rise or the
    pressure falls after a maximum (snap_pressure_pa is then that maximum). `n_thick` None:
    2 elements through the thickness for a compressible material (pointwise J), 6 for a nearly
    incompressible one (mixed Q2/P0, whose constant pressure per element softens a thin wall's
    bending at 2: README "Locking").
    """
    R = positive("cap radius", radius_m, "m")
    T = positive("cap thickness", thickness_m, "m")
    if T >= R:
        raise InputError(
            f"cap thickness must be < radius, got thickness {thickness_m!r} m >= radius "
            f"{radius_m!r} m"
        )
    alpha = in_range("cap half-angle", half_angle_rad, 1e-3, math.pi / 2, "rad")
    mat = material.compressible_neo_hookean(young_pa, poisson)
    if n_thick is None:
        n_thick = 6 if mat.kappa_pa > model_lib.MIXED_BULK_RATIO * 2.0 * mat.c10_pa else 2
    b = mesh.MeshBuilder(2)
    b.block(
        "cap",
        mesh.polar((0.0, 0.0), R - T / 2, R + T / 2, 0.0, alpha),
        n_arc,
        n_thick,
        sides={"t1": "outer", "s1": "edge"},
        s_dist=mesh.grading(0.5),
    )
    m = Model(b.build(), mat, "axisymmetric")
    m.fix_axis()
    m.fix(m.mesh.chains["edge"])
    m.set_cavity(m.mesh.chain("outer"))  # apex -> edge: the fluid above is on the left
    p_cl = classical_buckling_pressure(young_pa, poisson, T, R)
    rise = R * (1 - math.cos(alpha))
    apex = int(m.mesh.chains["outer"][0])
    solver = Solver(m, T, p_cl)

    def stop(path):
        ps = path.pressure_pa
        dz = -path.points[-1].u.reshape(-1, 2)[apex, 1]
        return (
            len(ps) > 2 and ps[-1] < ps[-2] and ps[-2] >= ps.max()
        ) or dz > max_deflection_ratio * rise

    # Small steps: a coarse path can hop over the limit point onto the far branch.
    path = solver.continuation(ds=0.01, stop=stop, ds_max=0.03, max_steps=800)
    ps = path.pressure_pa
    defl = -path.node_track(apex)[:, 1]
    snap = defl_snap = None
    i = int(np.argmax(ps))
    if 0 < i < len(ps) - 1:
        # Parabola through the three points around the maximum.
        c = np.polyfit(defl[i - 1 : i + 2], ps[i - 1 : i + 2], 2)
        defl_snap = float(-c[1] / (2 * c[0])) if c[0] < 0 else float(defl[i])
        snap = float(np.polyval(c, defl_snap)) if c[0] < 0 else float(ps[i])
    return CapResult(
        snap,
        p_cl,
        cap_lambda(R, T, alpha, poisson),
        defl_snap,
        ps.tolist(),
        defl.tolist(),
        int(m.free.sum()),
        path.newton_iterations,
    )


__all__ = [
    "CapResult",
    "ConvergenceError",
    "cap_lambda",
    "clamped_cap",
    "classical_buckling_pressure",
    "cylinder_model",
    "inflate",
    "sphere_buckling_pressure",
    "sphere_model",
    "thick_cylinder_pressure",
    "thick_sphere_pressure",
    "thin_sphere_pmax",
    "thin_sphere_pressure",
]
