"""The BH-SBA actuator's FEM calibration (seed 002): closed forms, mesh convergence, the map."""

from __future__ import annotations

import math

import numpy as np
import pytest

from softjump import calibration, jsonio
from softjump.bhsba import actuator_analytic, actuator_fem
from softjump.fem import beams

DEG = math.pi / 180.0
G = actuator_analytic.INPUTS
YOUNG_PA = 6.0 * actuator_fem.YEOH_PA[0]  # small-strain E = 6 C10 of the Yeoh rubber


def _section(bands):
    """[(y0, y1, width)] -> area, second moment about its own centroid, centroid (m)."""
    area = sum((y1 - y0) * w for y0, y1, w in bands)
    yc = sum((y1 * y1 - y0 * y0) / 2 * w for y0, y1, w in bands) / area
    inertia = sum(w * ((y1 - yc) ** 3 - (y0 - yc) ** 3) / 3 for y0, y1, w in bands)
    return area, inertia, yc


def _euler_bernoulli(pressure_pa):
    """Plane sections through the interleaved section (actuator_analytic's layout), E = 6 C10.

    Cut through a pressurised chamber, the solid carries p A_c at the chamber's centroid, i.e.
    the moment p A_c (y_c - y_chamber) about that zone's own centroid; elsewhere (free tip) no
    moment. Free tip angle theta = sum over chambers of that moment x gap / (E I_chamber);
    blocked moment M = theta / int dx / (E I(x)); EI = L / int dx / I(x) times E.
    """
    b, h, s = G["section_width_m"], G["section_thickness_m"], G["side_wall_m"]
    roof, depth, gap, length = G["roof_m"], G["channel_depth_m"], G["channel_gap_m"], G["length_m"]
    n = actuator_analytic.chambers_per_face()
    _, i_solid, _ = _section([(0, h, b)])
    _, i_low, yc_low = _section([(0, roof, b), (roof, roof + depth, 2 * s), (roof + depth, h, b)])
    top = h - roof
    _, i_up, _ = _section([(0, top - depth, b), (top - depth, top, 2 * s), (top, h, b)])
    area_c = (b - 2 * s) * depth
    theta = n * pressure_pa * area_c * (yc_low - (roof + depth / 2)) * gap / (YOUNG_PA * i_low)
    compliance = ((length - 2 * n * gap) / i_solid + n * gap / i_low + n * gap / i_up) / YOUNG_PA
    return theta, theta / compliance, length / compliance


def test_small_pressure_bending_is_euler_bernoulli_of_the_chambered_section():
    """FEM at 200 Pa against plane sections: tip angle within 6 %, and EI at most the
    Euler-Bernoulli value (plane sections constrain the section, so they can only stiffen it;
    the 2 mm zones in a 14 mm deep beam relax them by Saint-Venant) but within 15 % of it."""
    p = 200.0
    theta_eb, moment_eb, ei_eb = _euler_bernoulli(p)
    free = actuator_fem.beam(2)
    sf = actuator_fem._solver(free)
    theta = beams.tip_rotation_rad(free, sf.at_pressure(sf.initial(), p).u)
    assert theta > 0.0  # the lower chambers bend it toward +y
    np.testing.assert_allclose(theta, theta_eb, rtol=0.06)
    blocked = actuator_fem.beam(2)
    blocked.model.fix(blocked.tip_nodes, (0,))
    sb = actuator_fem._solver(blocked)
    moment = abs(beams.blocked_moment(blocked, sb, sb.at_pressure(sb.initial(), p)))
    ei = moment / (theta / G["length_m"])
    assert 0.85 * ei_eb < ei <= ei_eb
    assert 0.85 * moment_eb < moment <= moment_eb


def test_spine_held_torque_converges_with_the_mesh():
    """Pressure torque at 40 kPa, straight and bent to -60 deg: refinement 1 vs 2 within 3 %."""
    angles, pressures = (0.0, -60.0 * DEG), [0.0, 20e3, 40e3]
    coarse = actuator_fem.spine_states(1, angles, pressures)
    fine = actuator_fem.spine_states(2, angles, pressures)
    for a in angles:
        tc = coarse[a].rows[0][1] - coarse[a].rows[-1][1]
        tf = fine[a].rows[0][1] - fine[a].rows[-1][1]
        assert tf > 0.0
        np.testing.assert_allclose(tc, tf, rtol=0.03)


def test_spine_elastic_torque_is_odd_and_near_s2():
    """Unpressurised, the spine-held actuator's torque T(0, theta) is odd in theta and within
    30 % of S-2's EI and EA terms (the FEM's EI, EA; S-2 homogenises what the FEM resolves)."""
    from softjump.bhsba import analytic
    from softjump.bhsba.params import BhsbaParams

    cal = calibration.load("bhsba", actuator_fem.NAME)
    curve = cal.curves["spine_elastic_torque"]
    angle, torque = np.array(curve["angle_rad"]), np.array(curve["torque_nm"])
    np.testing.assert_allclose(torque, -torque[::-1], atol=1e-9)
    p = BhsbaParams(variant="h-sba")
    ei, ea = cal.value("bending_stiffness_n_m2"), cal.value("axial_stiffness_n")
    s2 = p.length_m * (  # S-2's terms for one actuator with the FEM's EI, EA
        ei * analytic.curvature_per_m(p, angle) * analytic._dcurvature(p, angle)
        + ea * analytic.strain(p, angle) * analytic._dstrain(p, angle)
    )
    bent = np.abs(angle) > 1e-9
    np.testing.assert_allclose(torque[bent], s2[bent], rtol=0.3)


def _map():
    cal = calibration.load("bhsba", actuator_fem.NAME)
    return (cal, *actuator_analytic.torque_map_table(cal))


def test_fem_map_is_from_the_fem_and_monotonic():
    """The map: the straight blocked torque and the free angle grow with pressure; at every
    pressure the face's torque falls as the spine bends it its own way (the spine's chord
    L cos(theta/2) squeezes the chambers' axial push: S-2's eps); p = 0 gives no torque."""
    cal, angles, pressure, torque, _ = _map()
    assert cal.source == "fem" and cal.generator == actuator_fem.GENERATOR
    assert np.all(np.diff(cal.curves["blocked_torque"]["torque_nm"]) > 0.0)
    assert np.all(np.diff(cal.curves["free_bending"]["angle_rad"]) > 0.0)
    np.testing.assert_allclose(torque[:, 0], 0.0, atol=1e-12)
    assert np.all(np.diff(torque[:, 1:], axis=0) < 0.0)
    concave = angles <= 0.0
    assert np.all(np.diff(torque[concave], axis=1) > 0.0)
    assert pressure[-1] == cal.value("max_pressure_pa")


def test_map_obeys_maxwell_reciprocity():
    """T_p = -dPi/dtheta + T(0), V = -dPi/dp, so dV/dtheta = dT_p/dp: the FEM's chamber
    volumes and torques are one energy's derivatives (central differences, within 10 %)."""
    _, angles, pressure, torque, volume = _map()
    i = int(np.argmin(np.abs(angles)))
    for k in (1, 2, 3):
        dv_dtheta = (volume[i + 1, k] - volume[i - 1, k]) / (angles[i + 1] - angles[i - 1])
        dt_dp = (torque[i, k + 1] - torque[i, k - 1]) / (pressure[k + 1] - pressure[k - 1])
        np.testing.assert_allclose(dv_dtheta, dt_dp, rtol=0.1)


def test_map_ends_at_the_chambers_ballooning():
    """The map stops short of 160 kPa because the 1 mm roofs balloon: near the end the chamber
    volume grows with pressure several times faster than at small pressure (dp/dV -> 0)."""
    cal, angles, pressure, _, volume = _map()
    assert cal.value("max_pressure_pa") < G["max_pressure_pa"]
    j = int(np.argmin(angles))  # -60 deg: the face most compressed, first to fail
    first = (volume[j, 1] - volume[j, 0]) / (pressure[1] - pressure[0])
    last = (volume[j, -1] - volume[j, -2]) / (pressure[-1] - pressure[-2])
    assert last > 3.0 * first
    # The map's end: the last 10 kPa grid point under 0.9 x the first failed sweep's pressure.
    top, first = cal.value("max_pressure_pa"), cal.value("first_failure_pressure_pa")
    assert top <= actuator_fem.BALLOON_MARGIN * first < top + actuator_fem.MAP_PRESSURE_STEP_PA


def test_free_sba_reaches_60_deg_below_the_seeds_38_kpa():
    """Movie S2: the SBA "needs to be pressurised at 38 kPa" to swing to 60 deg. Quasi-statically
    (no venting face, no inertia) the free FEM actuator must get there at or below 38 kPa, and
    within 30 % of it (the swing tests' tolerance)."""
    cal = calibration.load("bhsba", actuator_fem.NAME)
    c = cal.curves["free_bending"]
    p60 = float(np.interp(60.0 * DEG, c["angle_rad"], c["pressure_pa"]))
    assert 0.7 * 38e3 < p60 <= 38e3


def test_shipped_inputs_are_current():
    """The file's inputs hash is the one `softjump calibrate` would write now (cheap part of
    `--check`; the coarse recompute runs in `softjump calibrate --check`)."""
    cal = calibration.load("bhsba", actuator_fem.NAME)
    expected = calibration.files.inputs_hash(
        jsonio.to_jsonable(actuator_fem.inputs(actuator_fem.SHIPPED_REFINEMENT)),
        actuator_fem.SOLVER_VERSION,
    )
    assert cal.inputs_sha256 == expected


def test_models_refuse_pressures_beyond_the_shipped_map():
    from softjump import validation
    from softjump.bhsba import experiment
    from softjump.bhsba.params import BhsbaParams

    top = calibration.load("bhsba", "sba").value("max_pressure_pa")
    with pytest.raises(validation.InputError, match=f"<= {top:g} Pa.*got {top + 10e3!r}"):
        experiment.check_pressure(top + 10e3, BhsbaParams())


def test_a_ragged_torque_map_is_refused_naming_the_file(tmp_path, reseal_calibration):
    """A corrupt calibration (a torque_map missing its last row) is a CalibrationError that
    names the file, not a numpy reshape error."""
    import json

    shipped = calibration.load("bhsba", actuator_fem.NAME)
    raw = json.loads(shipped.path.read_text())
    for column in raw["curves"]["torque_map"].values():
        del column[-1]
    bad = reseal_calibration(raw, tmp_path / "ragged.json")
    with pytest.raises(calibration.CalibrationError, match="ragged.json.*every angle"):
        actuator_analytic.torque_map_table(calibration.load("bhsba", "ragged", path=bad))


@pytest.mark.parametrize("key", ["bending_stiffness_n_m2", "max_pressure_pa"])
def test_a_non_positive_calibration_value_is_refused(
    tmp_path, monkeypatch, reseal_calibration, key
):
    """A stiffness or pressure range written as 0 (with matching content hashes) would change
    every answer: the loader refuses a non-positive one, naming it."""
    import json

    from softjump import paths
    from softjump.bhsba import sba_actuator

    raw = json.loads(paths.calibration_file("bhsba", "sba").read_text())
    raw["values"][key] = 0.0
    bad = reseal_calibration(raw, tmp_path / "sba.json")
    monkeypatch.setattr(paths, "calibration_file", lambda robot, name: bad)
    with pytest.raises(calibration.CalibrationError, match=f"{key} = 0.0 must be > 0"):
        sba_actuator.load_actuator.__wrapped__("sba")
