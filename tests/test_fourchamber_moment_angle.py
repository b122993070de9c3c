"""The finger on the 3D unit file resists external moments as its moment-angle curves say."""

import json

import numpy as np
import pytest
from numpy.testing import assert_allclose

from softjump import calibration, paths
from softjump.fourchamber import finger_rig, unit_analytic, unit_moment_angle
from softjump.fourchamber.finger import FingerMechanics
from softjump.fourchamber.params import DEFAULT as P

KPA = 1.0e3
# Tolerance on the unit angle under a moment, as a fraction of the free unit angle at that
# pressure: the linear hinge's worst error against the file's points is 0.91 % (100 kPa, at
# 1.25 theta_free) and 0.10 % (50 kPa); the MuJoCo chain adds < 0.01 %.
ANGLE_TOL_OF_FREE = 0.015


def _load(name):
    return calibration.load(
        "fourchamber", name, required=unit_analytic.REQUIRED,
        required_curves=unit_analytic.REQUIRED_CURVES,
    )  # fmt: skip


@pytest.fixture(scope="module")
def cal3d():
    return _load("unit_fem3d")


@pytest.fixture(scope="module")
def rig(cal3d):
    return finger_rig.Finger(P, cal3d)


def _raw_curve(pressure_kpa):
    """The file's curve read directly from the JSON (not through the loader under test)."""
    path = paths.calibration_file("fourchamber", "unit_fem3d")
    table = json.loads(path.read_text())["curves"][f"moment_angle_dual_{pressure_kpa}kpa"]
    return np.array(table["unit_angle_rad"]), np.array(table["moment_nm"])


def test_3d_mechanics_take_the_hinge_stiffness_from_the_moment_angle_curves(cal3d):
    mech = FingerMechanics.load(P, cal3d)
    assert mech.stiffness_source == "moment_angle"
    assert [c.pressure_pa for c in mech.moment_angle] == [50 * KPA, 100 * KPA]
    grid = np.array(mech.curves.pressure_pa)
    stiff = {}
    for p_kpa in (50, 100):
        angle, moment = _raw_curve(p_kpa)
        free = angle[np.argmin(np.abs(moment))]  # M = 0: the free angle
        lever = free - angle
        stiff[p_kpa] = np.sum(lever * moment) / np.sum(lever**2)
        k = np.interp(p_kpa * KPA, grid, mech.secant_dual_nm_per_rad)
        assert_allclose(k, stiff[p_kpa], rtol=1e-9)
    assert_allclose(mech.stiffness_nm_per_rad, stiff[100], rtol=1e-9)
    # beside the file's two scalars: chord 0.0865, tangent at the free angle 0.0901 N m/rad
    assert_allclose(stiff[100], cal3d.value("hinge_stiffness_dual_100kpa_nm_per_rad"), rtol=0.01)
    tangent = cal3d.value("tangent_stiffness_at_free_dual_100kpa_nm_per_rad")
    assert_allclose(stiff[100], tangent, rtol=0.05)
    # between the curves: linear in p; below 50 kPa: the secant times the 50 kPa curve's ratio
    k75 = np.interp(75 * KPA, grid, mech.secant_dual_nm_per_rad)
    assert_allclose(k75, 0.5 * (stiff[50] + stiff[100]), rtol=1e-9)
    dual = cal3d.curves["dual_chamber"]
    secant = np.array(dual["blocked_moment_nm"][1:]) / np.array(dual["unit_angle_rad"][1:])
    ratio50 = stiff[50] / secant[1]
    assert_allclose(mech.secant_dual_nm_per_rad[1], secant[0] * ratio50, rtol=1e-9)
    # one chamber (no curve of its own): its secant times the dual curve's ratio
    single = cal3d.curves["single_chamber"]
    single_secant = single["blocked_moment_nm"][-1] / single["unit_angle_rad"][-1]
    expected = single_secant * stiff[100] / secant[-1]
    assert_allclose(mech.secant_single_nm_per_rad[-1], expected, rtol=1e-9)


@pytest.mark.parametrize("name", ["unit", "unit_fem"])
def test_files_without_moment_angle_curves_keep_the_secant(name):
    """The analytic default and the 2.5D file: K = blocked moment / free angle, as before."""
    cal = _load(name)
    mech = FingerMechanics.load(P, cal)
    assert mech.stiffness_source == "secant" and mech.moment_angle == ()
    dual = cal.curves["dual_chamber"]
    assert_allclose(
        mech.stiffness_nm_per_rad, dual["blocked_moment_nm"][-1] / dual["unit_angle_rad"][-1],
        rtol=1e-12,
    )  # fmt: skip


@pytest.mark.parametrize(("pressure_kpa", "worst"), [(100, 0.0095), (50, 0.0015)])
def test_linear_hinge_against_the_file_curve(cal3d, pressure_kpa, worst):
    """The spring about the free angle misses the file's points by < 1 % of theta_free."""
    mech = FingerMechanics.load(P, cal3d)
    curve = next(c for c in mech.moment_angle if c.pressure_pa == pressure_kpa * KPA)
    free = mech.curves.angle_rad("dual", curve.pressure_pa) / P.n_units
    k = np.interp(curve.pressure_pa, mech.curves.pressure_pa, mech.secant_dual_nm_per_rad)
    errors = unit_moment_angle.hinge_angle_errors_rad(curve, k, free)
    assert np.max(np.abs(errors)) < worst * free


@pytest.mark.parametrize("pressure_kpa", [100, 50])
@pytest.mark.parametrize("fraction", [1.0, 0.75, 0.5, 0.0, -0.25])
def test_mujoco_finger_under_a_tip_moment_deflects_as_the_file_says(rig, pressure_kpa, fraction):
    """Chambers 1+2 at p, a pure couple at the tip of `fraction` of the blocked moment (positive
    holds the finger back; -0.25 overbends it to ~1.25 theta_free): the weightless MuJoCo finger's
    unit angle is the file's moment-angle curve's at that moment, within 1.5 % of theta_free."""
    angle, moment = _raw_curve(pressure_kpa)
    free = angle[np.argmin(np.abs(moment))]
    m_ext = fraction * moment[0]
    expected = float(np.interp(m_ext, moment[::-1], angle[::-1]))
    p = pressure_kpa * KPA
    curve = next(c for c in rig.mechanics.moment_angle if c.pressure_pa == p)
    assert_allclose(curve.angle_rad_at(m_ext), expected, rtol=1e-12, atol=1e-15)
    bend = rig.run([p, p, 0.0, 0.0], 1.5, tip_moment_nm=[m_ext, 0.0, 0.0])
    assert abs(bend.angle_rad / P.n_units - expected) < ANGLE_TOL_OF_FREE * free
    assert_allclose(bend.direction_rad, np.pi / 2, atol=1e-6)


def test_curve_refuses_a_moment_outside_it(rig):
    curve = rig.mechanics.moment_angle[-1]
    with pytest.raises(ValueError, match="outside the curve"):
        curve.angle_rad_at(2.0 * curve.moment_nm[0])


def test_tip_moment_is_cleared_between_runs(rig):
    p = 100 * KPA
    rig.run([p, p, 0.0, 0.0], 0.5, tip_moment_nm=[0.01, 0.0, 0.0])
    bend = rig.run([p, p, 0.0, 0.0], 1.5)
    assert_allclose(bend.angle_rad, rig.mechanics.curves.angle_rad("dual", p), rtol=3e-3)


def test_seed_records_on_the_3d_map_use_its_curves():
    """`FourChamberFit(unit=...)` computes the records on that file's map (the README's table):
    the 3D bends are the file's, outside the seed's 5 % (56.3 vs 66, 45.0 vs 50 deg)."""
    from softjump import records, validate
    from softjump.fourchamber.fit import FourChamberFit

    cal = _load("unit_fem3d")
    bends = [r for r in records.robot_records("fourchamber") if r.quantity == "bend_angle_rad"]
    rows = validate.validate("fourchamber", bends, problem=FourChamberFit("unit_fem3d"))
    by_id = {r["id"].split("/")[1]: r for r in rows}
    dual, single = by_id["dual_chamber_bend_100kpa"], by_id["single_chamber_bend_100kpa"]
    assert_allclose(dual["model_value"], cal.value("bend_angle_dual_100kpa_rad"), rtol=1e-9)
    assert_allclose(single["model_value"], cal.value("bend_angle_single_100kpa_rad"), rtol=1e-9)
    assert dual["pass"] is False and single["pass"] is False
    default = validate.validate("fourchamber", bends, problem=FourChamberFit())
    assert all(r["pass"] for r in default)


def test_gripper_on_the_3d_map_holds_the_ball_not_the_glass():
    """Seed grasps at 100 kPa on the 3D map (README table): the ball is lifted; the 100 g glass
    is not, its squeeze (~0.64 N) below what friction needs, m g / mu = 0.98 N (mu 1.0)."""
    from softjump.constants import GRAVITY_M_PER_S2
    from softjump.fourchamber import finger, finger_model, gripper, gripper_model

    mech = finger.mechanics_for("unit_fem3d")
    spec, hands, _ = gripper_model.gripper_spec(mechanics=mech)
    compiled = (spec.compile(), hands, mech)
    assert gripper.run_grasp("ball", 100 * KPA, compiled=compiled).held
    glass = gripper.run_grasp("glass", 100 * KPA, compiled=compiled)
    # MuJoCo takes the larger friction of the two geoms (README)
    mu = max(gripper_model.OBJECTS["glass"].friction, finger_model.FINGER_FRICTION[0])
    assert not glass.held
    assert 0.3 < glass.squeeze_n * mu < glass.mass_kg * GRAVITY_M_PER_S2


def test_gripper_task_takes_a_unit_calibration():
    from softjump import suite

    env = suite.load("gripper", "grasp", task_kwargs={"random": 0, "unit": "unit_fem3d"})
    m = env.physics.model.ptr
    joint = env.physics.handles.fingers[0].joints[0]
    mech = FingerMechanics.load(P, _load("unit_fem3d"))
    assert_allclose(m.jnt_stiffness[m.joint(joint).id], mech.stiffness_nm_per_rad, rtol=1e-3)
    with pytest.raises(calibration.CalibrationError, match="no_such_unit"):
        suite.load("gripper", "grasp", task_kwargs={"unit": "no_such_unit"})
