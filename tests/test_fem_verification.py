"""softjump.fem against exact solutions, closed forms and published benchmarks."""

from __future__ import annotations

import math

import numpy as np
import pytest

from softjump.fem import benchmarks as bm
from softjump.fem import material, mesh
from softjump.fem.model import Model
from softjump.fem.solver import ConvergenceError, Solver
from softjump.validation import InputError

MU = 1.0e5  # Pa, any modulus: the closed forms scale with it


def _ring(kind, order=2, bulk_ratio=200.0, plane_stress=False):
    b = mesh.MeshBuilder(order)
    b.block("a", mesh.polar((0, 0), 1.0, 1.3, 0, math.pi / 2), 3, 2, sides={"t0": "inner"})
    msh = b.build()
    mask = np.ones(len(msh.elements), bool) if plane_stress else None
    mat = material.yeoh(1.0, 0.2, -0.01, bulk_ratio=bulk_ratio)
    return msh, Model(msh, mat, kind, plane_stress=mask)


# The three volumetric branches: mixed Q2/P0 (bulk 200 mu), pointwise J (bulk 10 mu, under the
# mixed threshold of 50 mu) and exactly incompressible plane stress; near the reference and at
# a 30 % radial stretch (large strain, the Yeoh terms' curvature active).
@pytest.mark.parametrize(
    "kind, bulk_ratio, plane_stress, stretch",
    [
        ("axisymmetric", 200.0, False, 0.0),
        ("plane_strain", 200.0, False, 0.0),
        ("axisymmetric", 10.0, False, 0.3),
        ("plane_strain", 10.0, False, 0.3),
        ("plane_strain", 200.0, True, 0.3),
    ],
)
def test_tangent_and_volume_derivatives_match_finite_differences(
    kind, bulk_ratio, plane_stress, stretch
):
    msh, m = _ring(kind, bulk_ratio=bulk_ratio, plane_stress=plane_stress)
    m.set_cavity(msh.chain("-inner"))
    rng = np.random.default_rng(0)
    u = 0.005 * rng.standard_normal(m.n_dof) + stretch * msh.nodes.reshape(-1)
    u.reshape(-1, 2)[:, 0] *= msh.nodes[:, 0] / 1.3  # u_r = 0 on the axis
    d = rng.standard_normal(m.n_dof)
    d.reshape(-1, 2)[:, 0] *= msh.nodes[:, 0] / 1.3
    h = 1e-6
    f, K = m.internal(u)
    dE = (m.energy(u + h * d) - m.energy(u - h * d)) / (2 * h)
    np.testing.assert_allclose(f @ d, dE, rtol=1e-6)
    df = (m.internal(u + h * d, False)[0] - m.internal(u - h * d, False)[0]) / (2 * h)
    np.testing.assert_allclose(K @ d, df, rtol=1e-6, atol=1e-8 * np.abs(df).max())
    _, g, H = m.volume(u, True)
    dg = (m.volume(u + h * d, True)[1] - m.volume(u - h * d, True)[1]) / (2 * h)
    np.testing.assert_allclose(H @ d, dg, rtol=1e-6, atol=1e-9 * np.abs(dg).max())
    np.testing.assert_allclose(
        g @ d, (m.volume(u + h * d) - m.volume(u - h * d)) / (2 * h), rtol=1e-7
    )


def test_cavity_volume_of_the_undeformed_hemisphere_and_quarter_disc():
    # Closed forms: 2 pi a^3 / 3 (axisymmetric hemisphere), pi a^2 / 4 (quarter disc).
    for kind, exact in (("axisymmetric", 2 * math.pi / 3), ("plane_strain", math.pi / 4)):
        msh, m = _ring(kind)
        m.set_cavity(msh.chain("-inner"))
        # 3 quadratic edges over 90 deg approximate the arc to ~2e-4 in volume.
        np.testing.assert_allclose(m.volume(np.zeros(m.n_dof)), exact, rtol=5e-4)


def _solve_prescribed(m: Model, fixed: np.ndarray, u_fixed: np.ndarray) -> np.ndarray:
    """Newton with prescribed displacements on the `fixed` dofs (no load), in 5 increments."""
    import scipy.sparse.linalg as spla

    u = np.zeros(m.n_dof)
    free = np.setdiff1d(np.arange(m.n_dof), fixed)
    pe = m.pressure_from(u)
    for step in range(1, 6):
        u[fixed] = u_fixed * step / 5
        for _ in range(30):
            f, K = m.internal(u, True, pe)
            du = np.zeros(m.n_dof)
            du[free] = spla.spsolve(K[free][:, free].tocsc(), -f[free])
            pe = m.pressure_update(pe, du)
            u += du
            if np.linalg.norm(du) < 1e-13:
                break
        pe = m.pressure_update(pe, np.zeros(m.n_dof))
    return u


@pytest.mark.parametrize("kind", ["axisymmetric", "plane_strain"])
@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("incompressible", [False, True])
def test_patch_test_reproduces_a_homogeneous_finite_deformation(kind, order, incompressible):
    # Distorted elements; boundary nodes follow an affine map; interior nodes must follow it
    # exactly and the stress must be uniform (any material, any strain size).
    b = mesh.MeshBuilder(order)
    b.block("a", mesh.bilinear((0.2, 0.0), (1.0, 0.1), (1.2, 0.9), (0.3, 1.1)), 2, 2)
    b.block("a", mesh.bilinear((1.0, 0.1), (2.0, 0.0), (2.1, 1.0), (1.2, 0.9)), 2, 2)
    msh = b.build()
    # Shift interior nodes off their mapped positions to distort the elements further.
    x, y = msh.nodes.T
    on_edge = (
        (np.abs(y - np.interp(x, [0.2, 1.0, 2.0], [0.0, 0.1, 0.0])) < 1e-9)
        | (x < 0.31)
        | (x > 1.99)
    )
    on_edge |= np.abs(y - np.interp(x, [0.3, 1.2, 2.1], [1.1, 0.9, 1.0])) < 1e-9
    msh.nodes[~on_edge] += 0.03 * np.sin(7 * msh.nodes[~on_edge])
    mat = (
        material.yeoh(1.0, 0.1, 0.0)
        if incompressible
        else material.compressible_neo_hookean(3.0, 0.3)
    )
    m = Model(msh, mat, kind)
    if kind == "axisymmetric":
        # u_r = a R, u_z = c Z: F = diag(1+a, 1+c, 1+a); isochoric when incompressible.
        a = 0.2
        c = 1 / (1 + a) ** 2 - 1 if incompressible else -0.1
        F = np.array([[1 + a, 0.0], [0.0, 1 + c]])
    else:
        F = np.array([[1.25, 0.3], [0.1, 0.0]])
        F[1, 1] = (1 + F[0, 1] * F[1, 0]) / F[0, 0] if incompressible else 0.9
    exact = (msh.nodes @ F.T - msh.nodes).ravel()
    boundary = np.nonzero(on_edge)[0]
    fixed = np.sort(np.concatenate([2 * boundary, 2 * boundary + 1]))
    u = _solve_prescribed(m, fixed, exact[fixed])
    np.testing.assert_allclose(u, exact, atol=1e-9)
    sig = m.cauchy_stress(u)
    np.testing.assert_allclose(sig, np.broadcast_to(sig[0, 0], sig.shape), atol=1e-7)


@pytest.mark.parametrize("shape", ["sphere", "cylinder"])
def test_thick_neo_hookean_vessel_matches_the_exact_solution(shape):
    # Ogden (1984) sections 5.3: closed forms in softjump.fem.benchmarks. Tolerance 0.5 %.
    a, b = 1.0e-2, 2.0e-2
    make = bm.sphere_model if shape == "sphere" else bm.cylinder_model
    exact = bm.thick_sphere_pressure if shape == "sphere" else bm.thick_cylinder_pressure
    m = make(a, b, material.neo_hookean(MU), 4, 4)
    node = int(m.mesh.chains["inner"][0])
    for lam, p in bm.inflate(m, node, a, [1.2, 1.5, 2.0, 3.0], MU):
        np.testing.assert_allclose(p, exact(MU, a, b, lam), rtol=5e-3)


def test_mesh_convergence_of_the_thick_sphere():
    a, b = 1.0e-2, 2.0e-2
    errors = []
    for n in (1, 2, 4):
        m = bm.sphere_model(a, b, material.neo_hookean(MU, bulk_ratio=1e5), n, n)
        node = int(m.mesh.chains["inner"][0])
        ((lam, p),) = bm.inflate(m, node, a, [2.0], MU)
        errors.append(abs(p / bm.thick_sphere_pressure(MU, a, b, lam) - 1))
    # Observed order of convergence >= 1.5 (error ratio > 2^1.5 per halving of h; Q9/P0
    # gives ~2: 2.2 %, 0.69 %, 0.18 %).
    assert errors[1] < errors[0] / 2.83 and errors[2] < errors[1] / 2.83, errors
    assert errors[2] < 2.5e-3


def test_incompressibility_is_kept_without_locking():
    # A locking element would be too stiff as kappa grows: at kappa = 1e5 mu (20x the default)
    # the inflation pressure still matches the incompressible exact one as at 5000 mu (same
    # mesh: -0.2 % at stretch 2), and the element volume ratios stay at 1 within p/kappa.
    stiff = material.neo_hookean(MU, bulk_ratio=1.0e5)
    m = bm.sphere_model(1e-2, 2e-2, stiff, 4, 4)
    node = int(m.mesh.chains["inner"][0])
    ((lam, p),) = bm.inflate(m, node, 1e-2, [2.0], MU)
    exact = bm.thick_sphere_pressure(MU, 1e-2, 2e-2, lam)
    np.testing.assert_allclose(p, exact, rtol=5e-3)
    m = bm.sphere_model(1e-2, 2e-2, material.neo_hookean(MU), 4, 4)
    m.set_cavity(m.mesh.chain("-inner"))
    s = Solver(m, 1e-2, MU)
    st = s.at_volume(s.initial(), s.V0 * 8.0)
    theta = m.element_jacobian(st.u)
    np.testing.assert_allclose(theta, 1.0, atol=5 * MU / (5e3 * MU))


def test_thin_neo_hookean_sphere_pressure_maximum():
    # p_max = 1.2395 mu h0/r0 at stretch 7^(1/6) (membrane theory); h0/r0 = 0.01.
    h, r = 0.01, 1.0
    m = bm.sphere_model(r - h / 2, r + h / 2, material.neo_hookean(MU), 16, 2)
    m.set_cavity(m.mesh.chain("-inner"))
    s = Solver(m, r, MU * h / r)
    path = s.continuation(0.05, lambda q: q.pressure_pa[-1] < 0.9 * q.pressure_pa.max(), ds_max=0.1)
    from softjump.fem import analysis

    lim = analysis.first_pressure_maximum(path)
    p_max, lam_max = bm.thin_sphere_pmax(MU, h, r)
    assert abs(p_max / (MU * h / r) - 1.2395) < 5e-5
    np.testing.assert_allclose(lim.pressure_pa, p_max, rtol=5e-3)
    lam = (lim.volume_m3 / s.V0) ** (1 / 3)
    np.testing.assert_allclose(lam, lam_max, rtol=2e-2)


def test_spherical_shell_buckles_at_the_classical_pressure():
    # Zoelly: p_cl = 2 E (t/R)^2 / sqrt(3 (1 - nu^2)); R/t = 50; axisymmetric modes.
    E, nu, t, R = 1.0e6, 0.3, 0.02, 1.0
    p = bm.sphere_buckling_pressure(E, nu, t, R, n_arc=60, n_thick=2)
    np.testing.assert_allclose(p, bm.classical_buckling_pressure(E, nu, t, R), rtol=0.05)


def test_clamped_cap_snap_threshold_and_limit_pressure():
    # Budiansky (1959): an axisymmetric clamped cap has no limit point below lambda ~ 3.2;
    # above it the limit pressure rises to the order of p_cl (0.5-1.1 p_cl for lambda 4-6).
    E, nu, R, t = 1.0e6, 0.3, 1.0, 0.01
    shallow = bm.clamped_cap(R, t, math.radians(9.0), E, nu, n_arc=24)
    assert shallow.lambda_geometric < 3.0 and shallow.snap_pressure_pa is None
    deep = bm.clamped_cap(R, t, math.radians(15.0), E, nu, n_arc=24)
    assert 4.5 < deep.lambda_geometric < 5.0
    assert deep.snap_pressure_pa is not None
    assert 0.5 < deep.snap_pressure_pa / deep.p_cl_pa < 0.8
    fine = bm.clamped_cap(R, t, math.radians(15.0), E, nu, n_arc=48, n_thick=3)
    np.testing.assert_allclose(fine.snap_pressure_pa, deep.snap_pressure_pa, rtol=0.02)


def test_nearly_incompressible_cap_agrees_across_the_two_volumetric_formulations(monkeypatch):
    """nu = 0.499 takes the mixed Q2/P0 element; its constant pressure per element softens a
    thin wall's bending at 2 elements through the thickness (0.61 p_cl here), so the cap
    benchmark uses 6 there. Then it agrees with the pointwise-J element (no locking at
    kappa / mu = 500 in bending) within 1.5 %: two formulations, one limit point."""
    from softjump.fem import model as fem_model

    R, t, alpha, E = 1.0, 0.01, math.radians(15.0), 1.0e3
    mixed = bm.clamped_cap(R, t, alpha, E, 0.499)
    monkeypatch.setattr(fem_model, "MIXED_BULK_RATIO", 1.0e9)  # pointwise J everywhere
    pointwise = bm.clamped_cap(R, t, alpha, E, 0.499, n_thick=2)
    np.testing.assert_allclose(mixed.snap_pressure_pa, pointwise.snap_pressure_pa, rtol=0.015)


def test_bad_geometry_and_moduli_raise_input_errors():
    with pytest.raises(InputError, match="thickness"):
        bm.clamped_cap(0.01, 0.02, 0.3, 1e6, 0.3)
    with pytest.raises(InputError, match="half-angle"):
        bm.clamped_cap(1.0, 0.01, 2.0, 1e6, 0.3)
    with pytest.raises(InputError, match="-5"):
        material.neo_hookean(-5.0)
    with pytest.raises(InputError, match="0.7"):
        material.compressible_neo_hookean(1e6, 0.7)


def test_non_convergence_names_the_step():
    m = bm.sphere_model(1e-2, 2e-2, material.neo_hookean(MU), 2, 2)
    m.set_cavity(m.mesh.chain("-inner"))
    s = Solver(m, 1e-2, MU, max_iterations=2)
    with pytest.raises(ConvergenceError, match="inflation to 5x"):
        s.at_volume(s.initial(), 125 * s.V0, "inflation to 5x")


def test_plane_stress_sheet_in_uniaxial_tension_matches_the_closed_form():
    # Incompressible neo-Hookean sheet: nominal stress mu (lambda - lambda^-2), lateral stretch
    # lambda^-1/2 (plane stress, sigma_33 = 0).
    import scipy.sparse.linalg as spla

    b = mesh.MeshBuilder(2)
    b.block("a", mesh.bilinear((0, 0), (1, 0), (1, 0.5), (0, 0.5)), 4, 2)
    msh = b.build()
    m = Model(
        msh, material.neo_hookean(MU), "plane_strain", plane_stress=np.ones(len(msh.elements), bool)
    )
    x, y = msh.nodes.T
    left, right = np.nonzero(x < 1e-12)[0], np.nonzero(x > 1 - 1e-12)[0]
    lam = 1.6
    fixed = np.concatenate([2 * left, 2 * right, [2 * left[0] + 1]])
    target = np.zeros(len(fixed))
    target[len(left) : len(left) + len(right)] = lam - 1
    u = np.zeros(m.n_dof)
    free = np.setdiff1d(np.arange(m.n_dof), fixed)
    for step in range(1, 11):
        u[fixed] = target * step / 10
        for _ in range(30):
            f, K = m.internal(u)
            du = np.zeros(m.n_dof)
            du[free] = spla.spsolve(K[free][:, free].tocsc(), -f[free])
            u += du
            if np.linalg.norm(du) < 1e-12:
                break
    f, _ = m.internal(u)
    np.testing.assert_allclose(f[2 * right].sum(), MU * (lam - lam**-2) * 0.5, rtol=1e-9)
    top, bottom = np.argmax(y), np.argmin(y)
    width = 0.5 + u.reshape(-1, 2)[top, 1] - u.reshape(-1, 2)[bottom, 1]
    np.testing.assert_allclose(width / 0.5, lam**-0.5, rtol=1e-9)
    # Cauchy stress: sigma_11 = mu (lambda^2 - 1/lambda), the others 0 (plane stress).
    sig = m.cauchy_stress(u)  # components 11, 12, 21, 22, 33
    np.testing.assert_allclose(sig[..., 0], MU * (lam**2 - 1 / lam), rtol=1e-8)
    np.testing.assert_allclose(sig[..., 1:], 0.0, atol=1e-8 * MU)


def test_plane_strain_beam_bends_as_euler_bernoulli_at_small_pressure():
    # A plane-strain strip with thin pressurised chambers near its top. Blocked, the moment M
    # is uniform along it; free, its tip turns by theta = M int dx / (E' I(x)) (plane sections,
    # E' = 4 mu for incompressible plane strain, I(x) per unit depth of the solid or holed
    # section about its own centroid), within 4 % (the holes' local fields).
    from softjump.fem import beams

    cols = [2e-3] + [1e-3, 1e-3] * 10 + [1e-3]
    rows = [4.8e-3, 0.1e-3, 0.1e-3]
    chamber = [0 < i < len(cols) - 1 and i % 2 == 1 for i in range(len(cols))]
    cells = ["s" * len(cols), "".join("c" if c else "s" for c in chamber), "s" * len(cols)]
    mat = material.neo_hookean(MU)
    free = beams.patterned_beam(cols, rows, cells, mat, 4.0, neutral_y_m=2.5e-3)
    blocked = beams.patterned_beam(cols, rows, cells, mat, 4.0, neutral_y_m=2.5e-3)
    blocked.model.fix(blocked.tip_nodes, (0,))
    p = 10.0
    sf = Solver(free.model, 1e-3, MU)
    sb = Solver(blocked.model, 1e-3, MU)
    theta = abs(beams.tip_rotation_rad(free, sf.at_pressure(sf.initial(), p).u))
    moment = abs(beams.blocked_moment(blocked, sb, sb.at_pressure(sb.initial(), p)))

    def inertia(parts):  # [(y0, y1)] solid bands -> I about their centroid
        area = sum(b - a for a, b in parts)
        yc = sum((b * b - a * a) / 2 for a, b in parts) / area
        return sum(((b - yc) ** 3 - (a - yc) ** 3) / 3 for a, b in parts)

    h = sum(rows)
    solid, holed = inertia([(0, h)]), inertia([(0, rows[0]), (rows[0] + rows[1], h)])
    compliance = sum(w / (holed if c else solid) for w, c in zip(cols, chamber)) / (4 * MU)
    np.testing.assert_allclose(theta, moment * compliance, rtol=0.04)
