"""softjump.fem3d.stress: Cauchy and von Mises stress against NGSolve's derivative of the
energy and against closed forms (Lame's thick sphere, its large-strain neo-Hookean form, a
block under uniaxial stress); coarse meshes, a few seconds."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("ngsolve")

from softjump.fem3d import benchmarks as bm
from softjump.fem3d import materials, stress

MU = 1.0e6  # Pa
A, B = 1.0e-3, 2.0e-3  # m: thick sphere, B / A = 2
MAXH = 0.3e-3  # m: 3171 unknowns


def test_cauchy_stress_is_the_symbolic_piola_stress_pushed_forward():
    """sigma = P F^T / J with P = dW/dF by NGSolve's symbolic derivative of the mixed Yeoh
    energy the solver differentiates (a general F, J != 1, q != 0)."""
    mat = materials.Yeoh(0.16e6, 0.02e6, 0.005e6)
    F = np.array([[1.2, 0.1, 0.0], [0.05, 0.9, 0.2], [0.0, -0.1, 1.05]])
    q = 3.0e4
    P = stress.piola_symbolic(mat, F, q)
    sigma = stress.cauchy_at(mat, F, q)
    np.testing.assert_allclose(P @ F.T / np.linalg.det(F), sigma, atol=1e-9 * abs(sigma).max())
    assert np.allclose(sigma, sigma.T)


@pytest.fixture(scope="module")
def sphere():
    return bm.sphere_octant(A, B, MAXH, MU)


def test_thick_sphere_von_mises_is_lame_at_small_strain(sphere):
    """p = 1e-3 mu: Lame's sigma_theta - sigma_r = 3 p A^3 B^3 / (2 (B^3 - A^3) r^3) at the
    inner and the outer wall (mean within 3 %, vertex-averaged maximum within 5 %)."""
    p = 1.0e3
    sphere.solve("pressure", p)
    vm = stress.von_mises(sphere)
    for face, r in (("inner", A), ("outer", B)):
        lame = 3.0 * p * A**3 * B**3 / (2.0 * (B**3 - A**3) * r**3)
        s = stress.surface(sphere, face, vm)
        assert s.mean_pa == pytest.approx(lame, rel=0.03), face
        assert s.max_pa == pytest.approx(lame, rel=0.05), face
    assert stress.surface(sphere, "inner").area_m2 == pytest.approx(np.pi / 2 * A**2, rel=1e-2)


def test_thick_sphere_von_mises_at_large_strain(sphere):
    """p = 0.4 mu (inner stretch 1.15): mu (l^2 - l^-4) at the inner wall of the incompressible
    neo-Hookean sphere, l the FEM's own inner stretch (mean within 2 %)."""
    v0 = sphere.volume()
    sphere.march("pressure", [0.2e6, 0.4e6])
    lam = (sphere.volume() / v0) ** (1.0 / 3.0)
    exact = MU * (lam**2 - lam**-4)
    assert lam > 1.1
    assert stress.surface(sphere, "inner").mean_pa == pytest.approx(exact, rel=0.02)


def test_block_volume_mean_is_the_uniaxial_cauchy_stress():
    """Dead nominal stress P along x: sigma_xx = P lambda_x, the rest zero, so the von Mises
    stress is P lambda_x everywhere (0.1 %)."""
    nominal = 0.5e6
    lx, _, model = bm.block_uniaxial(nominal, MU)
    vm = stress.von_mises(model)
    one = model.ng.CoefficientFunction(1.0)
    assert stress.volume_mean(model, vm, one) == pytest.approx(nominal * lx, rel=1e-3)
