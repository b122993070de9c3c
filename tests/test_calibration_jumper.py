"""The jumper shell's FEM calibration (seed 000 section 2.2) and the `softjump fem` CLI."""

from __future__ import annotations

import json
import math

import pytest

from softjump import jsonio, paths
from softjump.calibration import files, jumper_seed, jumper_shell
from softjump.cli import main
from softjump.fem import benchmarks, shapes


@pytest.fixture(scope="module")
def coarse():
    return jumper_shell.compute(jumper_shell.CHECK_REFINEMENT)


def test_result_has_every_required_value(coarse):
    assert set(jumper_seed.REQUIRED) <= set(coarse.values)
    pv = coarse.curves["pv"]
    assert len(pv["pressure_pa"]) == len(pv["volume_change_m3"]) > 20


def test_snap_energy_is_the_area_between_path_and_p_c(coarse):
    # int_Gamma p dV = E_2 - E_1 on an equilibrium path, so p_c dV - dE (exact end states)
    # equals the trapezoid area on the traced path up to its discretisation (< 5 %).
    v = coarse.values
    assert v["snap_energy_j"] > 0
    assert v["snap_energy_trapezoid_j"] == pytest.approx(v["snap_energy_j"], rel=0.05)


def test_snap_inverts_the_shell_and_matches_the_seed_volumes(coarse):
    v, seed = coarse.values, jumper_shell.SEED
    # Bar angles: below 90 deg (shell still inward) at the limit point, past 90 after the snap.
    assert v["theta_1_rad"] < math.pi / 2 < v["theta_2_rad"]
    # Seed 000 §3.2: 78 / 105 deg (their FEM); ours within 10 deg.
    assert abs(v["theta_1_rad"] - seed["theta_1_rad"]) < math.radians(10)
    assert abs(v["theta_2_rad"] - seed["theta_2_rad"]) < math.radians(12)
    # Seed 000 §3.1: the volume jumps 1.7 -> 2.4 mL: the jump within 15 %, ends within 25 %.
    jump = v["post_snap_volume_change_m3"] - v["snap_volume_change_m3"]
    seed_jump = seed["post_snap_volume_change_m3"] - seed["snap_volume_change_m3"]
    assert jump == pytest.approx(seed_jump, rel=0.15)
    assert v["snap_volume_change_m3"] == pytest.approx(seed["snap_volume_change_m3"], rel=0.25)
    assert v["post_snap_volume_change_m3"] == pytest.approx(
        seed["post_snap_volume_change_m3"], rel=0.25
    )


def test_snap_pressure_lies_below_the_clamped_shell_bound(coarse):
    # The film and tube hinge the shell's rim: it must snap below the same shell fully clamped
    # (Budiansky cap, E = 3 mu, nu -> 0.5), and the volume limit comes after the pressure limit.
    b = jumper_shell.BODY
    clamped = benchmarks.clamped_cap(
        b.shell_radius_m,
        b.shell_thickness_m,
        b.shell_polar_angle_rad,
        3 * jumper_shell.SHELL_SHEAR_MODULUS_PA,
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
    # (V_system -> 0) and the pressure limit (V_system -> infinity) and tends to each.
    v, p0 = coarse.values, jumper_shell.AMBIENT_PRESSURE_PA
    assert v["volume_limit_pressure_pa"] < v["syringe_snap_pressure_pa"] <= v["snap_pressure_pa"]
    jump = v["syringe_post_snap_volume_change_m3"] - v["syringe_snap_volume_change_m3"]
    drop = v["syringe_snap_pressure_pa"] - v["syringe_post_snap_pressure_pa"]
    assert jump == pytest.approx(drop * jumper_shell.SYRINGE_SYSTEM_VOLUME_M3 / p0, rel=1e-6)
    assert drop > 0
    # Pure volume control: first_volume_maximum is a parabola on the coarse Riks points, the
    # syringe snap is resolved with short steps; they agree within 5 %.
    stiff = shapes.syringe_snap(coarse.snap, 1e-12, p0)
    assert stiff.snap_pressure_pa == pytest.approx(v["volume_limit_pressure_pa"], rel=0.05)
    assert stiff.post_snap_volume_change_m3 == pytest.approx(stiff.snap_volume_change_m3, 1e-6)
    soft = shapes.syringe_snap(coarse.snap, 1e-3, p0)  # 1 L of air: pressure control
    assert soft.snap_pressure_pa == pytest.approx(v["snap_pressure_pa"], rel=0.01)


def _fem_file():
    for name in ("shell", "shell_fem"):
        path = paths.calibration_file("jumper", name)
        if path.exists():
            cal = files.load("jumper", name, path=path)
            if cal.source == "fem":
                return cal
    pytest.skip("no FEM jumper calibration shipped yet")


def test_shipped_fem_file_is_current_and_matches_a_coarse_recompute(coarse):
    cal = _fem_file()
    expected = files.inputs_hash(
        jsonio.to_jsonable(jumper_shell.inputs(jumper_shell.SHIPPED_REFINEMENT)),
        jumper_shell.SOLVER_VERSION,
    )
    assert cal.inputs_sha256 == expected, "shipped file is stale: run softjump calibrate"
    for key in jumper_seed.REQUIRED:
        assert coarse.values[key] == pytest.approx(cal.values[key], rel=0.05), key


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
