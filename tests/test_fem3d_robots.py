"""The 3D robot models (softjump.fem3d): four-chamber unit, jumper shell, SBA; coarse meshes."""

from __future__ import annotations

import io
import math

import numpy as np
import pytest

from softjump import jsonio, paths
from softjump.calibration import files
from softjump.cli import main

ngsolve = pytest.importorskip("ngsolve")

from softjump.bhsba import actuator_fem3d
from softjump.fem3d import materials
from softjump.fem3d.progress import Progress
from softjump.fourchamber import unit_fem3d, unit_stress_fem3d
from softjump.jumper import shell_fem3d

WEDGE_REFINEMENT = 0.5  # 5948 unknowns, ~80 s on one core
SHIPPED_3D = [
    (unit_fem3d, "fourchamber"),
    (unit_stress_fem3d, "fourchamber"),
    (shell_fem3d, "jumper"),
    (actuator_fem3d, "bhsba"),
]


def test_progress_bar_reaches_the_end_on_its_stream():
    stream = io.StringIO()
    bar = Progress(4, "job", stream=stream)
    bar.step("a")
    bar.close()
    text = stream.getvalue()
    assert "25.0%" in text and "100.0%" in text and text.endswith("\n")


def test_bad_refinement_exits_2_naming_the_value(capsys):
    assert main(["fem", "unit", "--refinement", "0.25", "--json"]) == 2
    err = capsys.readouterr().err
    assert "0.25" in err and "--refinement" in err and len(err.strip().splitlines()) == 1


def test_3d_calibrations_are_registered():
    from softjump import robots

    names = {
        (robot, name)
        for module, robot, name in robots.CALIBRATIONS
        if "fem3d" in module.__name__
    }
    assert names == {
        ("fourchamber", "unit_fem3d"),
        ("fourchamber", "unit_stress_fem3d"),
        ("jumper", "shell_fem3d"),
        ("bhsba", "sba_fem3d"),
    }


@pytest.mark.parametrize("mod, robot", SHIPPED_3D, ids=lambda x: getattr(x, "NAME", x))
def test_shipped_3d_file_is_current(mod, robot):
    """The committed file is from this FEM and these inputs (what `calibrate --check` checks
    first), with every required value."""
    path = paths.calibration_file(robot, mod.NAME)
    if not path.exists():
        pytest.skip(f"{path.name} not computed in this branch (softjump/fem/README.md)")
    cal = files.load(robot, mod.NAME, required=mod.REQUIRED)
    assert cal.source == "fem"
    expected = files.inputs_hash(
        jsonio.to_jsonable(mod.inputs(mod.SHIPPED_REFINEMENT)), mod.SOLVER_VERSION
    )
    assert cal.inputs_sha256 == expected


@pytest.mark.slow
def test_unit_dual_bend_converges_and_sits_below_the_seed_fem():
    """Chambers 1 + 2 at 100 kPa, n = 7, no fitted factor: the coarse mesh (1 element per mm)
    within 2 % of the shipped 1.5 per mm, and 10-20 % below the seed FEM's 66 deg (the gap
    softjump/fem/README.md "3D FEM" attributes to the lost Table 2)."""
    m = unit_fem3d.model(unit_fem3d.CHECK_REFINEMENT, (1, 2))
    m.march("pressure", [25e3, 50e3, 75e3, 100e3], held_scalars=unit_fem3d._held(m, False))
    bend = unit_fem3d.SECTION.n_units * unit_fem3d.unit_angle_rad(m)
    assert 0.8 * unit_fem3d.SEED_DUAL_100KPA_RAD < bend < 0.9 * unit_fem3d.SEED_DUAL_100KPA_RAD
    path = paths.calibration_file("fourchamber", unit_fem3d.NAME)
    if path.exists():
        shipped = files.load("fourchamber", unit_fem3d.NAME).value("bend_angle_dual_100kpa_rad")
        assert math.isclose(bend, shipped, rel_tol=0.02)


@pytest.mark.slow
def test_sba_small_pressure_bend_is_mesh_converged_and_softer_than_the_solid_beam():
    """1 kPa on face A: refinement 1 vs 1.5 within 3 %; softer than Euler-Bernoulli of the
    solid b x h section with E = 6 C10 and the linear pressure torque A_c e p (a chambered
    section can only be softer)."""
    bends = []
    for r in (1.0, 1.5):
        m = actuator_fem3d.model(r)
        m.march("pressure", [1.0e3], held_scalars=(actuator_fem3d._SX,))
        bends.append(actuator_fem3d.bend_angle_rad(m))
    assert math.isclose(bends[0], bends[1], rel_tol=0.03)
    g = actuator_fem3d.geometry_inputs()
    b, h = g["section_width_m"], g["section_thickness_m"]
    area = g["channel_depth_m"] * (b - 2 * g["side_wall_m"])
    e = 0.5 * h - g["roof_m"] - 0.5 * g["channel_depth_m"]
    length = actuator_fem3d.half_pitches() * 0.5 * (g["channel_gap_m"] + g["chamber_wall_m"])
    young = 6.0 * actuator_fem3d.MATERIAL.c10_pa
    theta_solid = area * e * 1.0e3 * length / (young * b * h**3 / 12.0)
    assert abs(bends[1]) > theta_solid


@pytest.mark.slow
def test_jumper_wedge_follows_the_axisymmetric_path_through_the_snap():
    """The uncut body on a 90 deg wedge (two symmetry planes), coarse mesh (5948 unknowns),
    against the 2D axisymmetric solver's shipped path (shell.json, refinement 3): to the snap
    p_c within 3 %, V_1 within 5 %, theta_1 within 3 deg, the initial cavity volume within
    0.5 % (closed form 2.3487 mL, softjump/fem/README.md audit check 1); through it (the snap
    at fixed p_c by descent, U_s by Eq. 1 from the two end states) V_2 and U_s within 5 %,
    theta_2 within 3 deg; and, as the 2D inverted branch (it reaches -5.7 kPa), the snapped
    body stays inverted when unloaded to p = 0 (bistable)."""
    res = shell_fem3d.compute(WEDGE_REFINEMENT, incision=False, progress=False)
    snap = res.values
    two_d = files.load("jumper", "shell").values
    assert math.isclose(snap["snap_pressure_pa"], two_d["snap_pressure_pa"], rel_tol=0.03)
    assert math.isclose(snap["snap_volume_change_m3"], two_d["snap_volume_change_m3"], rel_tol=0.05)
    assert math.isclose(snap["initial_cavity_volume_m3"], 2.3487e-6, rel_tol=5e-3)
    np.testing.assert_allclose(snap["theta_1_rad"], two_d["theta_1_rad"], atol=math.radians(3))
    assert math.isclose(
        snap["post_snap_volume_change_m3"], two_d["post_snap_volume_change_m3"], rel_tol=0.05
    )
    assert math.isclose(snap["snap_energy_j"], two_d["snap_energy_j"], rel_tol=0.05)
    np.testing.assert_allclose(snap["theta_2_rad"], two_d["theta_2_rad"], atol=math.radians(3))
    assert snap["monostable_at_zero_pressure"] == 0.0
    assert snap["volume_change_at_zero_pressure_m3"] > snap["snap_volume_change_m3"]


def test_mixed_material_energy_is_the_decoupled_form_at_equilibrium():
    """W(F, q) at q = kappa (J - 1) equals the decoupled energy with kappa/2 (J - 1)^2."""
    mat = materials.Yeoh(0.16e6, 0.02e6, bulk_ratio=50.0)
    F = ngsolve.CoefficientFunction((1.2, 0.1, 0, 0, 0.9, 0, 0, 0, 0.95), dims=(3, 3))
    J = 1.2 * 0.9 * 0.95
    q = mat.bulk_modulus_pa * (J - 1.0)
    mesh = ngsolve.Mesh(ngsolve.unit_cube.GenerateMesh(maxh=1.0))
    w = ngsolve.Integrate(materials.energy_density(mat, F, q), mesh)
    i1 = 1.2**2 + 0.1**2 + 0.9**2 + 0.95**2
    d = J ** (-2 / 3) * i1 - 3
    exact = 0.16e6 * d + 0.02e6 * d * d + 0.5 * mat.bulk_modulus_pa * (J - 1) ** 2
    assert math.isclose(w, exact, rel_tol=1e-10)


def test_softjump_and_the_3d_modules_import_without_ngsolve():
    """`import softjump`, the CLI and the 3D calibration modules never import ngsolve (lazy)."""
    import subprocess
    import sys

    code = (
        "import sys, softjump, softjump.cli, softjump.calibration.run\n"
        "from softjump.fourchamber import unit_fem3d, unit_stress_fem3d, fit\n"
        "from softjump.fem3d import stress\n"
        "from softjump.jumper import shell_fem3d\n"
        "from softjump.bhsba import actuator_fem3d\n"
        "assert 'ngsolve' not in sys.modules and 'netgen' not in sys.modules\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_shipped_jumper_file_answers_the_post_snap_questions():
    """shell_fem3d.json carries the post-snap state and it is physical: V_2 > V_1, U_s > 0
    and below the rectangle p_c (V_2 - V_1) (the path lies below p_c between V_1 and V_2),
    theta_2 past the tube axis (> 90 deg) and theta_1 short of it, the monostability verdict
    consistent with the unloaded volume, and the validation page's 3D comparison shows it."""
    from softjump import validate_page

    v = files.load("jumper", shell_fem3d.NAME, required=shell_fem3d.REQUIRED).values
    v1, v2, p_c = v["snap_volume_change_m3"], v["post_snap_volume_change_m3"], v["snap_pressure_pa"]
    assert v2 > v1
    assert 0.0 < v["snap_energy_j"] < p_c * (v2 - v1)
    assert v["theta_1_rad"] < math.pi / 2 < v["theta_2_rad"]
    monostable = v["volume_change_at_zero_pressure_m3"] < 0.5 * v1
    assert v["monostable_at_zero_pressure"] == float(monostable)
    page = "\n".join(validate_page.fem3d_section(["jumper"]))
    assert f"{v['snap_energy_j'] * 1e3:.4g} mJ (`shell_fem3d.json`)" in page
