"""softjump.fem3d (NGSolve) against incompressible neo-Hookean closed forms, coarse meshes."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("ngsolve")

from softjump.fem import benchmarks as closed
from softjump.fem3d import benchmarks as bm
from softjump.fem3d import materials

MU = 1.0e6  # Pa; the closed forms scale with it
A, B = 1.0e-3, 2.0e-3  # m: thick sphere / tube, B / A = 2 (as the 2D verification)
PRESSURES = (0.2e6, 0.4e6, 0.6e6)  # Pa: inner stretch 1.06 -> 1.29 (sphere), 1.16 -> 2.17 (tube)


def test_thick_sphere_octant_matches_ogden_closed_form():
    """Three symmetry planes, P2/P1 at maxh 0.3 mm: pressure within 0.5 % of Ogden's."""
    check = bm.inflate(bm.sphere_octant(A, B, 0.3e-3, MU), PRESSURES, "sphere", A, B, MU)
    np.testing.assert_allclose(check.pressures_pa, check.exact_pa, rtol=5e-3)
    assert check.stretches[-1] > 1.25  # large strain reached


def test_thick_sphere_mesh_convergence():
    """Halving maxh cuts the pressure error at stretch ~1.29 by more than 2x."""
    errs = []
    for h in (0.6e-3, 0.3e-3):
        check = bm.inflate(bm.sphere_octant(A, B, h, MU), PRESSURES, "sphere", A, B, MU)
        errs.append(abs(check.relative_errors[-1]))
    assert errs[1] < errs[0] / 2.0, errs


def test_thick_tube_plane_strain_matches_closed_form():
    """Quarter slice, ends held in z: p = mu [ln(la/lb) + (lb^-2 - la^-2)/2] within 0.2 %."""
    model = bm.tube_quarter(A, B, 0.5e-3, 0.35e-3, MU)
    check = bm.inflate(model, PRESSURES, "tube", A, B, MU)
    np.testing.assert_allclose(check.pressures_pa, check.exact_pa, rtol=2e-3)
    assert check.stretches[-1] > 2.0


def test_block_uniaxial_stretch():
    """Dead nominal stress P on a block: P = mu (l - l^-2), lateral stretch l^-1/2 (0.1 %)."""
    lx, ly, _ = bm.block_uniaxial(0.5e6, MU)
    assert math.isclose(MU * (lx - lx**-2), 0.5e6, rel_tol=1e-3)
    assert math.isclose(ly, lx**-0.5, rel_tol=1e-3)


def test_no_volumetric_locking():
    """kappa = 1e5 mu gives the same sphere pressure as 1e3 mu (mixed P2/P1 does not lock)."""
    model = bm.sphere_octant(A, B, 0.5e-3, MU)
    model.regions = {"rubber": materials.neo_hookean(MU, bulk_ratio=1e5)}
    check = bm.inflate(model, PRESSURES, "sphere", A, B, MU)
    np.testing.assert_allclose(check.pressures_pa, check.exact_pa, rtol=1.5e-2)


def test_volume_and_syringe_control_reproduce_pressure_control():
    """The state at a prescribed volume (a = 0) and under a syringe has the closed-form p."""
    model = bm.sphere_octant(A, B, 0.5e-3, MU)
    v0 = model.volume()
    lam = 1.2
    target = v0 * lam**3
    for v in np.linspace(v0, target, 4)[1:]:
        st = model.solve("syringe", v)
    assert math.isclose(st.volume_m3, target, rel_tol=1e-5)
    exact = closed.thick_sphere_pressure(MU, A, B, lam)
    assert math.isclose(st.pressure_pa, exact, rel_tol=2e-2)
    # syringe with a = V_system / p0: V + a p = S at convergence (seed 000 Eq. 3)
    a = 2.0 * v0 / 1.0e5
    model.compliance.Set(a)
    st = model.solve("syringe", target + a * exact)
    assert math.isclose(st.volume_m3 + a * st.pressure_pa, target + a * exact, rel_tol=1e-5)
    assert math.isclose(st.volume_m3, target, rel_tol=2e-2)


def _sphere_energy_j(lam_a: float) -> float:
    """Closed-form stored energy of the incompressible neo-Hookean thick sphere at inner
    stretch lam_a: int 4 pi R^2 mu/2 (2 l^2 + l^-4 - 3) dR, l = r/R, r^3 = R^3 + a^3 - A^3."""
    r_ref = np.linspace(A, B, 2001)
    lam = (1.0 + ((lam_a * A) ** 3 - A**3) / r_ref**3) ** (1.0 / 3.0)
    w = 0.5 * MU * (2.0 * lam**2 + lam**-4 - 3.0)
    return float(np.trapezoid(4.0 * math.pi * r_ref**2 * w, r_ref))


def test_relaxation_reaches_the_pressure_state_and_its_energy():
    """`Model.relax` (descent at a fixed pressure, from the unloaded body in one go) ends at
    the closed-form pressure state (inner stretch from Ogden's p within 1 % at maxh 0.5 mm,
    as pressure-controlled Newton, `test_thick_sphere_mesh_convergence`), and
    `Model.elastic_energy` of the octant is 1/8 of the closed-form stored energy within 2 %."""
    from scipy.optimize import brentq

    model = bm.sphere_octant(A, B, 0.5e-3, MU)
    v0 = model.volume()
    p = 0.4 * MU
    st = model.relax(p)
    lam_fem = (st.volume_m3 / v0) ** (1.0 / 3.0)
    lam_exact = brentq(lambda x: closed.thick_sphere_pressure(MU, A, B, x) - p, 1.0, 1.5)
    assert math.isclose(lam_fem, lam_exact, rel_tol=1e-2)
    assert math.isclose(8.0 * model.elastic_energy(), _sphere_energy_j(lam_fem), rel_tol=2e-2)
