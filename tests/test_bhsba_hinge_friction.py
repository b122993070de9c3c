"""Coulomb friction in the spine's hinge (issue 13's better model for Movie S4's slow H-SBA).

The closed-form bound (`softjump.bhsba.hinge_friction`) and the MuJoCo friction behind it;
models/bhsba/README.md "Hinge friction".
"""

from __future__ import annotations

import math

import mujoco
import pytest

from softjump.bhsba import hinge_friction, model, swing
from softjump.bhsba.params import BhsbaParams
from softjump.validation import InputError

DEG = math.pi / 180.0


def test_hinge_friction_reaches_the_spine_joint_only():
    rig = model.compile_model("swing", BhsbaParams(variant="h-sba", spine_friction_torque_nm=2e-3))
    assert rig.dof_frictionloss[rig.joint("spine_hinge").dofadr[0]] == pytest.approx(2e-3)
    shipped = model.compile_model("swing", BhsbaParams(variant="h-sba"))
    assert shipped.dof_frictionloss[shipped.joint("spine_hinge").dofadr[0]] == 0.0
    with pytest.raises(InputError, match="needs a spine"):
        BhsbaParams(variant="sba", spine_friction_torque_nm=1e-3)
    with pytest.raises(InputError):
        BhsbaParams(spine_friction_torque_nm=-1e-3)


def _drift_rad(torque_nm: float, friction_nm: float) -> float:
    """Angle the springless swing rig turns in 0.3 s under a constant torque (no actuators)."""
    m = model.compile_model(
        "swing", BhsbaParams(variant="h-sba", spine_friction_torque_nm=friction_nm)
    )
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    d.qpos[0] = 0.3
    for _ in range(3000):
        d.qfrc_applied[0] = torque_nm
        mujoco.mj_step(m, d)
    return float(d.qpos[0] - 0.3)


def test_hinge_friction_holds_below_its_torque_and_slips_above():
    """Coulomb's law at the pin: half the friction torque creeps < 0.5 deg in 0.3 s (MuJoCo's
    soft friction), 1.2x it swings the link to its stop."""
    assert abs(_drift_rad(2.5e-3, 5e-3)) < 0.5 * DEG
    assert _drift_rad(6e-3, 5e-3) > 20.0 * DEG


def test_the_seed_snaps_leave_the_hinge_too_little_friction_for_the_slow_h_sba():
    """The BH-SBA's snaps (Fig. S7, Movie S2) bound the pin's friction far below what would
    stall the H-SBA near the amplitude Movie S4's speed ratio asks by the stroke law."""
    b = hinge_friction.bound()
    seed = hinge_friction.seed_amplitude_rad()
    assert 11.0 * DEG < seed < 13.5 * DEG  # README: "near 12 deg"
    face = float(BhsbaParams(variant="h-sba").face_torque_nm(20e3, 0.0))
    assert 0.0 < b.friction_nm < 0.15 * face  # ~1 mN m against 11.5 mN m
    assert b.needed_friction_nm > 5.0 * b.friction_nm
    assert b.amplitude_rad > 2.5 * seed
    assert b.amplitude_rad < b.frictionless_amplitude_rad
    # Any face law weaker than the linear one at 20 kPa (a threshold) that keeps the snap:
    assert b.scaled_face_amplitude_rad > 2.5 * seed


def test_the_friction_that_would_slow_the_h_sba_stops_the_snap():
    """At the quasi-static bound the 6 mm BH-SBA swings to its stop at 20 kPa (the simulated
    fill climbs with some momentum, so MuJoCo snaps a little beyond it); with the friction that
    would stall the H-SBA at Movie S4's amplitude (~9 mN m) it does not snap."""
    b = hinge_friction.bound()
    dx, pressure = hinge_friction.SNAP_RECORDS[1]

    def run(friction_nm: float) -> swing.SwingResult:
        p = BhsbaParams(
            pretension_m=dx, spine_coupling=b.spine_coupling, spine_friction_torque_nm=friction_nm
        )
        return swing.swing(params=p, pressure_pa=pressure)

    assert run(b.friction_nm).reached_target
    assert not run(b.needed_friction_nm).snapped
