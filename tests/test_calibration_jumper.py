"""The jumper shell's FEM calibration (seed 000 section 2.2) and the `softjump fem` CLI."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from softjump import jsonio, paths
from softjump.calibration import files
from softjump.cli import main
from softjump.fem import benchmarks
from softjump.jumper import shell_calibration, shell_fem, shell_seed


@pytest.fixture(scope="module")
def coarse():
    return shell_calibration.compute(shell_calibration.CHECK_REFINEMENT)


def test_result_has_every_required_value(coarse):
    assert set(shell_seed.REQUIRED) <= set(coarse.values)
    pv = coarse.curves["pv"]
    assert len(pv["pressure_pa"]) == len(pv["volume_change_m3"]) > 20


def test_snap_energy_is_the_area_between_path_and_p_c(coarse):
    # int_Gamma p dV = E_2 - E_1 on an equilibrium path, so p_c dV - dE (exact end states)
    # equals the trapezoid area on the traced path up to its discretisation (< 5 %).
    v = coarse.values
    assert v["snap_energy_j"] > 0
    assert v["snap_energy_trapezoid_j"] == pytest.approx(v["snap_energy_j"], rel=0.05)


def test_snap_inverts_the_shell_and_matches_the_seed_volumes(coarse):
    v, seed = coarse.values, shell_calibration.SEED
    # Bar angles: below 90 deg (shell still inward) at the limit point, past 90 after the snap.
    assert v["theta_1_rad"] < math.pi / 2 < v["theta_2_rad"]
    # Seed 000 §3.2: 78 / 105 deg (their FEM). Not fitted: predicted on our reading of the lost
    # film junction. Acceptance band 12 deg for both (ASSUMED; the shipped file predicts 71.6 /
    # 114.4 deg, -6.4 / +9.4 deg, models/jumper/README.md).
    assert abs(v["theta_1_rad"] - seed["theta_1_rad"]) < math.radians(12)
    assert abs(v["theta_2_rad"] - seed["theta_2_rad"]) < math.radians(12)
    # Seed 000 §3.1: the volume jumps 1.7 -> 2.4 mL: the jump within 15 %, ends within 25 %
    # (ASSUMED bands for predictions; the shipped file: V_1 -20 %, V_2 -13 %, the jump +3 %).
    jump = v["post_snap_volume_change_m3"] - v["snap_volume_change_m3"]
    seed_jump = seed["post_snap_volume_change_m3"] - seed["snap_volume_change_m3"]
    assert jump == pytest.approx(seed_jump, rel=0.15)
    assert v["snap_volume_change_m3"] == pytest.approx(seed["snap_volume_change_m3"], rel=0.25)
    assert v["post_snap_volume_change_m3"] == pytest.approx(
        seed["post_snap_volume_change_m3"], rel=0.25
    )


def test_snap_pressure_lies_below_the_clamped_shell_bound(coarse):
    # The film and tube hinge the shell's rim: it must snap below the same shell fully clamped
    # (Budiansky cap, E = 3 mu_eff, nu -> 0.5), and the volume limit comes after the pressure
    # limit.
    b = shell_calibration.BODY
    clamped = benchmarks.clamped_cap(
        b.shell_radius_m,
        b.shell_thickness_m,
        b.shell_polar_angle_rad,
        3 * shell_calibration.PRESSURE_SCALE * shell_calibration.SHELL_SHEAR_MODULUS_PA,
        0.49,
        n_arc=24,
    )
    v = coarse.values
    assert clamped.snap_pressure_pa is not None
    assert 0 < v["snap_pressure_pa"] < clamped.snap_pressure_pa
    assert v["volume_limit_pressure_pa"] < v["snap_pressure_pa"]
    assert v["volume_limit_volume_change_m3"] > v["snap_volume_change_m3"]


def test_syringe_snap_lies_between_the_volume_and_pressure_limits(coarse):
    # Seed 000 Eq. 3: the stroke dV + (p/p0) V_system is fixed through the snap, so the volume
    # jump equals the pressure drop times V_system/p0; the snap lies between the volume limit
    # (V_system -> 0) and the pressure limit (V_system -> infinity) and tends to each. The
    # stroke is the post-snap solve's constraint: the jump check shows the written state met it.
    v, p0 = coarse.values, shell_calibration.AMBIENT_PRESSURE_PA
    assert v["volume_limit_pressure_pa"] < v["syringe_snap_pressure_pa"] <= v["snap_pressure_pa"]
    jump = v["syringe_post_snap_volume_change_m3"] - v["syringe_snap_volume_change_m3"]
    drop = v["syringe_snap_pressure_pa"] - v["syringe_post_snap_pressure_pa"]
    assert jump == pytest.approx(drop * shell_calibration.SYRINGE_SYSTEM_VOLUME_M3 / p0, rel=1e-6)
    assert drop > 0
    # Pure volume control: first_volume_maximum is a parabola on the coarse Riks points, the
    # syringe snap is resolved with short steps; they agree within 5 %.
    stiff = shell_fem.syringe_snap(coarse.snap, 1e-12, p0)
    assert stiff.snap_pressure_pa == pytest.approx(v["volume_limit_pressure_pa"], rel=0.05)
    assert stiff.post_snap_volume_change_m3 == pytest.approx(stiff.snap_volume_change_m3, 1e-6)
    soft = shell_fem.syringe_snap(coarse.snap, 1e-3, p0)  # 1 L of air: pressure control
    assert soft.snap_pressure_pa == pytest.approx(v["snap_pressure_pa"], rel=0.01)
    # Released energy: the air's line flattens to p = p_c as V_system grows, so the syringe's
    # area tends to U_s (within 3 % at 1 L); a stiffer air column releases less.
    assert soft.snap_energy_j == pytest.approx(v["snap_energy_j"], rel=0.03)
    assert 0.0 < v["syringe_snap_energy_j"] < v["snap_energy_j"]


def test_the_fitted_scale_reproduces_the_seeds_syringe_snap(coarse):
    # The one fitted quantity (shell_calibration.PRESSURE_SCALE, fitted at refinement 3): the snap
    # under the seed's syringe control at 28 kPa (seed 000 §3.1). The coarse mesh is 1.6 %
    # softer than the shipped one (softjump/fem/README.md, mesh convergence): within 3 %.
    v = coarse.values
    assert v["pressure_scale"] == shell_calibration.PRESSURE_SCALE
    assert v["syringe_snap_pressure_pa"] == pytest.approx(
        shell_calibration.FIT_TARGET_PRESSURE_PA, rel=0.03
    )


def test_syringe_pressure_drop_predicts_the_seeds_6_kpa(coarse):
    # Not fitted: at fixed stroke the snap drops the pressure from 28 to 22 kPa (seed 000 §3.1).
    # With the snap fitted to 28 kPa the drop (equivalently the volume jump, Eq. 3) is what the
    # FEM predicts: 5.0 kPa against 6 kPa, within 20 % (the seed reads both off its Fig. 1C).
    v = coarse.values
    drop = v["syringe_snap_pressure_pa"] - v["syringe_post_snap_pressure_pa"]
    assert drop == pytest.approx(28e3 - 22e3, rel=0.20)


def test_the_path_scales_exactly_with_the_moduli(coarse):
    # Incompressible (here kappa = 5000 mu in every region) hyperelastic body under pressure:
    # a state (u, p_e, p) of the body with moduli k mu is a state (u, p_e / k, p / k) of the
    # body with mu, so the pressure scale changes no volume or angle. Residual of the unscaled
    # model at every 5th point of the scaled path, relative to the pressure load: < 1e-6.
    k = shell_calibration.PRESSURE_SCALE
    m1 = shell_calibration.model(shell_calibration.CHECK_REFINEMENT, scale=1.0).model
    free = m1.free
    for q in coarse.snap.path.points[5::5]:
        fint, _ = m1.internal(q.u, tangent=False, pe=q.pe / k)
        _, g, _ = m1.volume(q.u, derivatives=True)
        load = (q.pressure_pa / k) * g[free]
        assert np.linalg.norm(fint[free] - load) < 1e-6 * np.linalg.norm(load)


def test_shipped_file_is_the_fem_and_current(coarse):
    cal = files.load("jumper", shell_calibration.NAME, required=shell_seed.REQUIRED)
    assert cal.source == "fem"
    assert "pv" in cal.curves and len(cal.curves["pv"]["pressure_pa"]) > 20
    expected = files.inputs_hash(
        jsonio.to_jsonable(shell_calibration.inputs(shell_calibration.SHIPPED_REFINEMENT)),
        shell_calibration.SOLVER_VERSION,
    )
    assert cal.inputs_sha256 == expected, "shipped file is stale: run softjump calibrate"
    for key in shell_seed.REQUIRED:
        assert coarse.values[key] == pytest.approx(cal.values[key], rel=0.05), key
    assert not paths.calibration_file("jumper", "shell_fem").exists()


def test_fem_cap_cli_prints_the_limit_pressure(capsys):
    argv = [
        "fem",
        "cap",
        "--radius",
        "1000",
        "--thickness",
        "10",
        "--half-angle",
        "15",
        "--young",
        "1000",
        "--poisson",
        "0.3",
        "--elements",
        "24",
        "--json",
    ]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["p_cl_pa"] == pytest.approx(
        benchmarks.classical_buckling_pressure(1e6, 0.3, 0.01, 1.0)
    )
    assert 0.5 < out["snap_pressure_pa"] / out["p_cl_pa"] < 0.8


@pytest.mark.parametrize(
    "argv, needle",
    [
        (
            [
                "fem",
                "cap",
                "--radius",
                "10",
                "--thickness",
                "12",
                "--half-angle",
                "15",
                "--young",
                "1000",
                "--poisson",
                "0.3",
            ],
            "12",
        ),
        (
            [
                "fem",
                "cap",
                "--radius",
                "10",
                "--thickness",
                "1",
                "--half-angle",
                "120",
                "--young",
                "1000",
                "--poisson",
                "0.3",
            ],
            "120",
        ),
        (
            [
                "fem",
                "cap",
                "--radius",
                "10",
                "--thickness",
                "1",
                "--half-angle",
                "15",
                "--young",
                "-3",
                "--poisson",
                "0.3",
            ],
            "-3",
        ),
        (["fem", "jumper", "--refinement", "0"], "0"),
        (["calibrate", "--robot", "walker"], "walker"),
    ],
)
def test_bad_input_exits_2_naming_the_value(argv, needle, capsys):
    assert main(argv) == 2
    assert needle in capsys.readouterr().err


def _pappus_volume_m3(polygon: np.ndarray) -> float:
    """Volume swept by a closed (r, z) polygon about the axis: 2 pi r_centroid A (Pappus)."""
    r, z = polygon[:, 0], polygon[:, 1]
    r1, z1 = np.roll(r, -1), np.roll(z, -1)
    cross = r * z1 - r1 * z
    area = 0.5 * cross.sum()
    r_c = ((r + r1) * cross).sum() / (6 * area)
    return abs(2 * math.pi * r_c * area)


def test_junction_fillets_remove_their_revolved_area_from_the_cavity():
    # The fillet readings (softjump/fem/README.md, junction table) are straight chamfers of
    # leg s: the cavity loses the revolved triangle at the foot and, at the rim, the region
    # between the film top, the chamfer and the shell's outer arc (Pappus; arc as a polygon).
    b = shell_calibration.BODY
    sr, sf = 0.5e-3, 0.6e-3
    sharp = shell_calibration.model(1, b, 1.0).model
    filleted = shell_calibration.model(
        1, dataclasses.replace(b, rim_fillet_m=sr, foot_fillet_m=sf), 1.0
    ).model
    v_sharp = sharp.volume(np.zeros(sharp.n_dof))
    v_fillet = filleted.volume(np.zeros(filleted.n_dof))
    ro, tf = b.tube_inner_radius_m, b.film_thickness_m
    foot = np.array([[ro - sf, tf], [ro, tf], [ro, tf + sf]])
    rho, th = b.shell_radius_m + b.shell_thickness_m / 2, b.shell_polar_angle_rad
    zc = tf - rho * math.cos(th)
    phi = np.linspace(th - sr / rho, th, 400)
    arc = np.stack([rho * np.sin(phi), zc + rho * np.cos(phi)], axis=1)  # S -> rim corner
    rim = np.vstack([arc, [[arc[-1, 0] + sr, tf]]])
    expected = _pappus_volume_m3(foot) + _pappus_volume_m3(rim)
    assert v_sharp - v_fillet == pytest.approx(expected, rel=1e-4)
