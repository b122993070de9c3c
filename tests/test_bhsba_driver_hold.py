"""The BH-SBA driver's held torques against its per-step reference (softjump/bhsba/driver.py).

By default `SpineDriver` linearises the elastic, damping and pressure torques once per supply
step (1 ms) about the angle halfway through it and hands them to MuJoCo as a joint spring,
damper and constant torques; `per_step=True` evaluates them in Python before every physics
step, as before. Measured (20 kPa BH-SBA swing): swing time 0.1728 vs 0.1729 s, peak speed
-0.23 %, angle at the stop -0.26 %, energy input -0.13 %; with the fitted parameters
(models/bhsba/calibration/fit.json) the SBA at 20 kPa, which bends fast and far past its
threshold, has energy input +1.4 % and angle -0.4 % (swing time identical). The bounds below
are a few times the BH-SBA's, 2 % for that energy, all well inside the seed comparisons' tolerances (swing times within 30 %).
"""

from __future__ import annotations

import numpy as np
import pytest

from softjump.bhsba import driver, hinge_maps, swing
from softjump.bhsba.params import BhsbaParams


def _report(monkeypatch, per_step: bool, variant: str, pressure_pa: float) -> dict:
    monkeypatch.setattr(driver.SpineDriver, "PER_STEP", per_step)
    return swing.swing_report(BhsbaParams(variant=variant), pressure_pa)


@pytest.mark.parametrize(
    "variant, pressure_pa", [("bh-sba", 20e3), ("bh-sba", 40e3), ("sba", 20e3)]
)
def test_held_torques_swing_as_the_per_step_ones(monkeypatch, variant, pressure_pa):
    ref = _report(monkeypatch, True, variant, pressure_pa)
    held = _report(monkeypatch, False, variant, pressure_pa)
    assert held["snapped"] == ref["snapped"] and held["reached_target"] == ref["reached_target"]
    assert held["swing_time_s"] == pytest.approx(ref["swing_time_s"], rel=5e-3)
    assert held["peak_angular_speed_rad_per_s"] == pytest.approx(
        ref["peak_angular_speed_rad_per_s"], rel=1e-2
    )
    assert held["angle_swept_rad"] == pytest.approx(ref["angle_swept_rad"], rel=1e-2)
    assert held["energy_input_j"] == pytest.approx(ref["energy_input_j"], rel=2e-2)


def test_held_torques_are_the_per_step_ones_at_the_start_of_a_hold():
    """Right after a supply step the held spring + constant torques equal the per-step
    driver's torques at the hold's linearisation angle, for a joint at rest."""
    import mujoco

    from softjump.bhsba import model

    p = BhsbaParams()
    m = model.compile_model("swing", p)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    held = driver.SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    held.reset()
    held.step(m, d, np.array([20e3, 0.0]), 1)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    d.qvel[:] = 0.0
    held._hold(m, d)  # at rest: linearised about the angle itself
    ref = driver.SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"}, per_step=True)
    ref.pressure_pa[:] = held.pressure_pa
    theta = float(d.qpos[0])
    bend = ref.face_torque[0](held.pressure_pa[0], theta) - ref.face_torque[0](0.0, -theta)
    assert d.ctrl[0] == pytest.approx(bend, rel=1e-12)
    assert -d.qfrc_applied[0] == pytest.approx(ref.elastic_torque_nm(0, theta, 0.0), rel=1e-12)
    assert m.qpos_spring[0] == pytest.approx(theta, abs=1e-12)  # (k0 ref0 + k theta) / (k0 + k)


def test_face_torque_slope_is_the_maps_theta_derivative():
    face = hinge_maps.FaceTorque(BhsbaParams())
    assert face.angles  # the shipped map depends on the angle
    h = 1e-7
    for p in (5e3, 20e3, 40e3):
        for theta in np.linspace(face.angles[0], face.angles[-1], 13)[1:-1] + 1e-4:
            value, slope = face.value_and_slope(p, theta)
            assert value == face(p, theta)
            fd = (face(p, theta + h) - face(p, theta - h)) / (2 * h)
            assert slope == pytest.approx(fd, rel=1e-5, abs=1e-9)
