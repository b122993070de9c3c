"""The MuJoCo finger against the model (seed 001 §3) and the seed's FEM points (§2.2)."""

import json
import math

import mujoco
import numpy as np
import pytest
from numpy.testing import assert_allclose

from softjump import calibration, paths
from softjump.fourchamber import analytic, finger_model, unit_analytic
from softjump.fourchamber import finger as finger_lib
from softjump.fourchamber.params import ActuatorParams

KPA = 1.0e3
P = ActuatorParams()


@pytest.fixture(scope="module")
def finger():
    spec, handles, mech = finger_model.finger_spec(P)
    m = spec.compile()
    return m, mujoco.MjData(m), handles, mech


def settle(finger, pressures_pa, gravity=False, seconds=1.5):
    m, d, handles, mech = finger
    m.opt.gravity[:] = (0, 0, -9.81) if gravity else (0, 0, 0)
    mujoco.mj_resetData(m, d)
    d.ctrl[:] = finger_lib.chamber_controls(pressures_pa, mech, P)
    for _ in range(int(seconds / m.opt.timestep)):
        mujoco.mj_step(m, d)
    return finger_lib.bend_of(m, d, handles)


@pytest.mark.parametrize(
    "pressures_kpa",
    [
        (100, 0, 0, 0),
        (100, 100, 0, 0),
        (100, 60, 0, 20),
        (0, 0, 60, 80),
        (0, 30, 90, 0),
        (20, 0, 0, 0),
    ],
)
def test_free_finger_reproduces_model(finger, pressures_kpa):
    """Weightless (seed assumption 2), settled: phi within 0.05 deg, theta_t within 0.2 %."""
    p = np.array(pressures_kpa) * KPA
    sim = settle(finger, p)
    ref = analytic.bend_from_pressures(p, P, finger[3].curves)  # the model on the finger's curves
    assert_allclose(sim.angle_rad, ref.angle_rad, rtol=2e-3)
    assert (
        abs(math.degrees(math.remainder(sim.direction_rad - ref.direction_rad, 2 * math.pi))) < 0.05
    )


def test_fem_points_in_simulation(finger):
    """Seed 001 §2.2: 50 deg (chamber 1, phi 45 deg) and 66 deg (1+2, phi 90 deg) within 5 %."""
    single = settle(finger, [100 * KPA, 0, 0, 0])
    dual = settle(finger, [100 * KPA, 100 * KPA, 0, 0])
    assert_allclose(math.degrees(single.angle_rad), 50.0, rtol=0.05)
    assert_allclose(math.degrees(dual.angle_rad), 66.0, rtol=0.05)
    assert_allclose(math.degrees(single.direction_rad), 45.0, atol=0.1)
    assert_allclose(math.degrees(dual.direction_rad), 90.0, atol=0.1)


def test_weight_sags_a_hanging_finger_a_little(finger):
    """With gravity a hanging finger bends less (its weight pulls it back to vertical)."""
    free = settle(finger, [100 * KPA, 100 * KPA, 0, 0])
    heavy = settle(finger, [100 * KPA, 100 * KPA, 0, 0], gravity=True)
    assert 0.0 < free.angle_rad - heavy.angle_rad < 0.05 * free.angle_rad


def test_blocked_moment_is_the_balance_at_max_pressure(finger):
    """Held straight at p_max with two chambers, each unit's hinge carries p_max S_dual."""
    mech = finger[3]
    tau = finger_lib.chamber_controls([P.max_pressure_pa, P.max_pressure_pa, 0, 0], mech, P)
    s_dual = unit_analytic.driving_moment_per_pa(P.section(), "dual")
    assert_allclose(np.hypot(*tau), P.max_pressure_pa * s_dual, rtol=2e-3)


def test_calibration_file_is_current():
    """The committed unit.json has the required form; if analytic, it is what the generator
    writes from DEFAULT_SECTION (a FEM file from `softjump calibrate` replaces it)."""
    cal = calibration.load("fourchamber", "unit", required=unit_analytic.REQUIRED)
    for name in ("single_chamber", "dual_chamber"):
        assert set(cal.curves[name]) >= set(unit_analytic.CURVE_COLUMNS)
    if cal.source == "analytic":
        expected = json.loads(json.dumps(unit_analytic.dataclasses.asdict(P.section())))
        assert cal.inputs == expected
        for key, value in unit_analytic.values(P.section()).items():
            assert_allclose(cal.value(key), value, rtol=1e-9)


def test_scene_compiles_and_steps_under_random_control():
    m = mujoco.MjModel.from_xml_path(str(paths.model_file("fourchamber", "scene.xml")))
    d = mujoco.MjData(m)
    rng = np.random.default_rng(0)
    lo, hi = m.actuator_ctrlrange.T
    for _ in range(500):
        d.ctrl[:] = rng.uniform(lo, hi)
        mujoco.mj_step(m, d)
    assert np.all(np.isfinite(d.qpos)) and d.warning[mujoco.mjtWarning.mjWARN_BADQACC].number == 0


def _calibration_with(tmp_path, scale, source="fem"):
    """A unit calibration in the FEM file's form whose angles are `scale` x the analytic ones."""
    section = P.section()
    curves = {}
    for name, mode in (("single_chamber", "single"), ("dual_chamber", "dual")):
        c = unit_analytic.curve(section, mode, 11)
        c["unit_angle_rad"] = [scale(p) * a for p, a in zip(c["pressure_pa"], c["unit_angle_rad"])]
        curves[name] = c
    values = dict(unit_analytic.values(section))
    return calibration.write(
        "fourchamber", "unit", source=source, generator="test", solver_version="test",
        inputs={"scale": "test"}, values=values, curves=curves, path=tmp_path / "unit.json",
    )  # fmt: skip


def test_finger_follows_whatever_calibration_it_loads(tmp_path):
    """A FEM file in the same form replaces the analytic one: the finger bends by its curves."""
    cal = _calibration_with(tmp_path, lambda p: 0.8)
    mech = finger_lib.FingerMechanics.load(P, cal)
    assert mech.source == "fem"
    spec, handles, mech = finger_model.finger_spec(P, cal)
    m = spec.compile()
    fem_finger = (m, mujoco.MjData(m), handles, mech)
    sim = settle(fem_finger, [100 * KPA, 100 * KPA, 0, 0])
    expected = 0.8 * P.n_units * unit_analytic.unit_angle_rad(P.section(), "dual", 100 * KPA)
    assert_allclose(sim.angle_rad, expected, rtol=3e-3)


def test_the_finger_runs_on_the_shipped_3d_unit_file():
    """`unit_fem3d.json` (issue 14, not the default: README "which should become the default")
    is selectable: the finger loads it and bends by its curves, 56.3 deg at 100 kPa in two
    chambers (the file's own value), below the default's 63.3 deg and the seed FEM's 66 deg."""
    cal = calibration.load(
        "fourchamber", "unit_fem3d", required=unit_analytic.REQUIRED,
        required_curves=unit_analytic.REQUIRED_CURVES,
    )  # fmt: skip
    spec, handles, mech = finger_model.finger_spec(P, cal)
    assert mech.source == "fem"
    m = spec.compile()
    sim = settle((m, mujoco.MjData(m), handles, mech), [100 * KPA, 100 * KPA, 0, 0])
    assert_allclose(sim.angle_rad, cal.value("bend_angle_dual_100kpa_rad"), rtol=3e-3)
    assert sim.angle_rad < math.radians(60.0)


def test_non_monotonic_calibration_is_rejected(tmp_path):
    cal = _calibration_with(tmp_path, lambda p: 1.0 if p < 50e3 else 0.2)
    with pytest.raises(calibration.CalibrationError, match="rise strictly"):
        finger_lib.FingerMechanics.load(P, cal)


@pytest.mark.parametrize("mode", ["single", "dual"])
@pytest.mark.parametrize("pressure_kpa", [20, 60, 100])
def test_held_straight_moment_is_p_times_s(mode, pressure_kpa):
    """With the pressure-dependent secant stiffness, the moment a unit exerts when held straight
    (the motor torque at q = 0) is the balance's driving moment p S (seed §3.1-3.2)."""
    spec, handles, mech = finger_model.finger_spec(P)
    m = spec.compile()  # its own model: FingerDrive writes the hinge stiffness
    d = mujoco.MjData(m)
    drive = finger_lib.FingerDrive(m, handles, mech, P)
    p = pressure_kpa * KPA
    pressures = np.array([p, p, 0, 0] if mode == "dual" else [p, 0, 0, 0])
    drive.apply(m, d, pressures)
    torque = np.hypot(*d.ctrl[[m.actuator(a).id for a in handles.actuators]])
    s = unit_analytic.driving_moment_per_pa(P.section(), mode)
    assert_allclose(torque, p * s, rtol=5e-3)
    # ... and the free bend is still the model's: stiffness and torque move together.
    k = m.jnt_stiffness[m.joint(handles.joints_x[0]).id]
    assert_allclose(
        torque / k, analytic.analytic_curves(P).angle_rad(mode, p) / P.n_units, rtol=5e-3
    )


def test_a_finger_of_another_section_uses_its_own_moment_balance():
    """ActuatorParams' section fields act: with 2 mm walls (shipped 1.5 mm) the committed
    unit.json no longer fits, so the balance is recomputed for that section; the MuJoCo finger
    then bends to its own closed form (0.2 %), well short of the shipped finger's 63.3 deg."""
    import dataclasses

    thick = dataclasses.replace(P, wall_thickness_m=2.0e-3)
    spec, handles, mech = finger_model.finger_spec(thick)
    m = spec.compile()
    d = mujoco.MjData(m)
    m.opt.gravity[:] = 0.0
    d.ctrl[:] = finger_lib.chamber_controls(np.array([100e3, 100e3, 0.0, 0.0]), mech, thick)
    mujoco.mj_step(m, d, int(1.5 / m.opt.timestep))
    bend = finger_lib.bend_of(m, d, handles)
    closed = thick.n_units * unit_analytic.unit_angle_rad(thick.section(), "dual", 100e3)
    assert_allclose(bend.angle_rad, closed, rtol=2e-3)
    shipped = P.n_units * unit_analytic.unit_angle_rad(P.section(), "dual", 100e3)
    assert bend.angle_rad < 0.8 * shipped
