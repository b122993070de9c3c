"""The BH-SBA crawler (seed 002 Movies S4-S7) and swimmer (Movie S8) against closed forms."""

from __future__ import annotations

import functools
import json
import math

import mujoco
import numpy as np
import pytest

from softjump import cli, validation
from softjump.bhsba import (
    analytic,
    compliant_legs,
    crawl,
    crawler_model,
    model,
    swim,
    swimmer_model,
)
from softjump.bhsba import driver as spine_driver
from softjump.bhsba.params import CRAWLER_PRETENSION_M, BhsbaParams, unfitted_params

DEG = math.pi / 180.0
_G = 9.81


def _slide_on_incline(slope_rad: float, duration_s: float = 0.3) -> float:
    """Unpressurised BH-SBA crawler (resting on its stop) standing on its pads, gravity tilted
    by slope_rad (an incline rising along +x): its displacement along x (m) over duration_s,
    after a 0.1 s transient. Only the pads touch the floor."""
    p = BhsbaParams()
    m = model.compile_model("crawler", p)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    driver = spine_driver.SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    pads = crawl.DirectionalFeet(m)
    driver.before_physics_step = pads.update
    driver.step(m, d, np.zeros(2), round(0.3 / m.opt.timestep))  # stand
    assert set(d.contact.geom.flatten().tolist()) == {m.geom("floor").id, *pads.pad_ids}
    m.opt.gravity = [-_G * math.sin(slope_rad), 0.0, -_G * math.cos(slope_rad)]
    driver.step(m, d, np.zeros(2), round(0.1 / m.opt.timestep))
    x0 = float(d.site_xpos[m.site("centroid").id][0])
    driver.step(m, d, np.zeros(2), round(duration_s / m.opt.timestep))
    return float(d.site_xpos[m.site("centroid").id][0]) - x0


def test_directional_pads_hold_on_an_incline_up_to_their_friction_angle():
    """Static friction on an incline: a body holds while tan(slope) < mu. The pads slide
    forward (mu 0.2) and grip backward (mu 0.8): facing downhill the crawler holds at
    tan = 0.75 mu_slide and slides at 1.3 mu_slide; facing uphill (downhill is backward) it
    holds at 0.85 mu_grip and slides at 1.15 mu_grip. Holding: < 0.5 mm in 0.3 s (MuJoCo's soft
    contacts creep ~1 mm/s); sliding: > 3 mm."""
    slide, grip = BhsbaParams().foot_slide_friction, BhsbaParams().foot_grip_friction
    assert abs(_slide_on_incline(-math.atan(0.75 * slide))) < 5e-4  # faces downhill, holds
    assert _slide_on_incline(-math.atan(1.3 * slide)) > 3e-3  # slides forward, downhill
    assert abs(_slide_on_incline(math.atan(0.85 * grip))) < 5e-4  # faces uphill, grips
    assert _slide_on_incline(math.atan(1.15 * grip)) < -3e-3  # slides backward, downhill


@pytest.mark.parametrize("amplitude_deg", [30.0, 60.0])
def test_quasi_static_stroke_moves_the_anchored_gait_closed_form(amplitude_deg):
    """A slow (1 Hz) servoed stroke +-A: the pads anchor the rear feet while the feet spread and
    the front ones while they close, so the body advances f (4 l sin(A/2) + 2 r A) (closed form,
    `anchored_gait_speed_m_per_s`, rolling tips included); within 3 %, on pads whose grip is
    4x their slide (the unfitted 0.8 / 0.2; the fitted 0.63 / 0.34 slip 3.7 % at 30 deg, 3.2 %
    at 60 deg, against 0.8 % for the unfitted)."""
    amplitude = amplitude_deg * DEG
    p = unfitted_params(variant="h-sba")
    result = crawl.crawl(
        params=p, frequency_hz=1.0, duration_s=2.0, prescribed_amplitude_rad=amplitude
    )
    expected = crawl.anchored_gait_speed_m_per_s(amplitude, 1.0, p.crawler_leg_length_m)
    assert result.speed_m_per_s == pytest.approx(expected, rel=0.03)
    assert result.stroke_rad == pytest.approx(2.0 * amplitude, rel=0.02)


def test_mirrored_pads_mirror_the_gait():
    """Fore-aft mirror symmetry: the crawler is its own mirror image but for the pads, so pads
    that grip forward instead carry the same (dynamic, 3.2 Hz, partly airborne) servoed gait
    backward at the same speed (1e-6): all the travel comes from the pads."""
    kwargs = {"frequency_hz": 3.2, "duration_s": 1.0, "prescribed_amplitude_rad": 45.0 * DEG}
    forward = crawl.crawl("h-sba", **kwargs)
    backward = crawl.crawl("h-sba", pad_direction=-1, **kwargs)
    assert forward.speed_m_per_s > 0.05 and forward.lift_off_fraction > 0.0
    assert backward.speed_m_per_s == pytest.approx(-forward.speed_m_per_s, rel=1e-6)


def test_fore_aft_symmetric_crawler_goes_nowhere():
    """Unraked rigid legs with one friction: fore-aft symmetric, so its mean speed is 0."""
    result = crawl.crawl("bh-sba", 6e-3, 30e3, 3.2, duration_s=1.5, leg_rake_rad=0.0, feet="rigid")
    assert result.lift_off_fraction > 0.05  # it does snap and hop
    assert abs(result.speed_m_per_s) < 1e-3


def test_weight_loaded_arch_matches_the_closed_form(monkeypatch):
    """Standing arched on slippery feet (mu 0.01), the unpressurised BH-SBA crawler settles where
    S-2's torque balances the weight's, dU_total/dtheta + dU_g/dtheta = 0 on the arched side
    (`crawler_weight_torque_nm`), within 0.15 deg, below the unloaded rest angle (the weight
    moves it: with the unfitted 25 mm legs it lowered it 0.39 deg at 6 mm; with the fitted
    33.2 mm legs, whose tips swing out under the arch, the weight raises it 0.18 deg: the sign
    of dU_g/dtheta at the rest angle)."""
    from scipy import optimize

    monkeypatch.setattr(crawler_model, "HEEL_FRICTION", 0.01)  # the floor's
    p = BhsbaParams(pretension_m=6e-3, foot_grip_friction=0.01, foot_slide_friction=0.01)
    rest = analytic.rest_angle_rad(p)

    def net(theta):
        return float(analytic.joint_torque_nm(p, theta) + crawl.crawler_weight_torque_nm(p, theta))

    loaded = optimize.brentq(net, 0.5 * rest, p.stop_angle_rad)
    m = model.compile_model("crawler", p)
    d = mujoco.MjData(m)
    phi = 0.5 * rest  # stand arched at the unloaded rest angle, feet on the floor
    hinge_z = 0.5 * p.length_m * math.sin(phi) + p.crawler_leg_length_m * math.cos(phi)
    d.qpos[:8] = [
        0,
        0,
        hinge_z + crawler_model.CRAWLER_LEG_RADIUS_M + 1e-4,
        math.cos(-0.5 * phi),
        0,
        math.sin(-0.5 * phi),
        0,
        rest,
    ]
    driver = spine_driver.SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    driver.step(m, d, np.zeros(2), round(1.0 / m.opt.timestep))
    assert float(d.qpos[7]) == pytest.approx(loaded, abs=0.15 * DEG)
    weight = float(crawl.crawler_weight_torque_nm(p, rest))
    assert abs(loaded - rest) > 0.1 * DEG and math.copysign(1.0, rest - loaded) == math.copysign(
        1.0, weight
    )


@pytest.mark.parametrize("pretension_mm", [5.0, 6.0])
def test_crawler_snaps_above_the_weight_loaded_barrier_and_lifts_off(pretension_mm):
    """The standing crawler must lift its body over the spring's barrier: its quasi-static snap
    pressure is S-2's plus the weight's torque (`crawler_snap_pressure_pa`, > 3 kPa above the
    swing rig's). At 2.63 Hz (Movie S6) 0.95x of it does not snap (the spine stays below the
    planar state); 1.2x snaps past it, the body lifts off (Movie S5: fore and hind legs leave
    the floor; airborne 3x as often as the unsnapped rocking gait, measured 0.32 against 0.07
    at 5 mm) and it crawls at least twice as fast."""
    p = BhsbaParams(pretension_m=pretension_mm * 1e-3)
    snap = crawl.crawler_snap_pressure_pa(p)
    assert snap > analytic.snap_pressure_pa(p) + 3e3
    below = crawl.crawl(params=p, pressure_pa=0.95 * snap, frequency_hz=2.63, duration_s=1.2)
    above = crawl.crawl(params=p, pressure_pa=1.2 * snap, frequency_hz=2.63, duration_s=1.2)
    assert below.peak_angle_rad < 0.0
    assert above.peak_angle_rad > 15.0 * DEG and above.lift_off_fraction > 0.1
    assert above.lift_off_fraction > 3.0 * below.lift_off_fraction
    assert above.speed_m_per_s > 2.0 * below.speed_m_per_s > 0.0


# Seed 002 Movie S4 at 20 kPa, 3.2 Hz: SBA 83.3 mm/s, H-SBA 37.1 mm/s (BH-SBA 174.4, below).
_SEED_SOFT_CRAWL = {"sba": 83.3e-3, "h-sba": 37.1e-3}


@functools.cache  # deterministic: each ensemble once per test process
def _soft_ensemble(variant):
    return crawl.crawl_ensemble(
        offsets_rad=(-1e-4, -1e-5, 1e-6, 1e-5, 1e-4), variant=variant, duration_s=2.0
    )


def test_sba_crawl_speed_matches_the_seed_over_perturbations():
    """The SBA crawler at 20 kPa, 3.2 Hz against Movie S4's 83.3 mm/s, within 30 %, on the
    ensemble over start perturbations of 1e-6..1e-4 rad (its gait is sensitive to them: assert
    on the mean, and bound the spread). Measured with the shipped fit: 87.5 +- 0.6 mm/s, stroke
    135 deg on the free SBA's FEM section (README "Swing ordering"; on the analytic section it
    was 87.3 +- 20.7, a chaotic 343 deg stroke to the self-contact range)."""
    ens = _soft_ensemble("sba")
    assert ens.mean_m_per_s == pytest.approx(_SEED_SOFT_CRAWL["sba"], rel=0.3)
    assert ens.std_m_per_s < 0.3 * ens.mean_m_per_s


# Measured with the shipped fit (README "Fit"): SBA / H-SBA 1.77 (issue 13's fit 2.33;
# unfitted: 1.19, a strict xfail until the fit).
def test_h_sba_crawls_slower_than_the_sba_as_in_the_seed():
    """Movie S4: SBA / H-SBA = 83.3 / 37.1 = 2.25 within 30 %."""
    sba, h_sba = _soft_ensemble("sba").mean_m_per_s, _soft_ensemble("h-sba").mean_m_per_s
    ratio = _SEED_SOFT_CRAWL["sba"] / _SEED_SOFT_CRAWL["h-sba"]
    assert sba / h_sba == pytest.approx(ratio, rel=0.3)


# Measured with the shipped fit: H-SBA 49.4 +- 1.3 mm/s, +33 % (issue 13's fit, whose leg bound
# let the crawler stand on its actuators: 38.6 +- 2.5). The joint fit trades it for Movie S4's
# ordering (BH-SBA 88.5 > SBA 87.5 > H-SBA 49.4): the H-SBA's 20 kPa stroke again (README
# "Fit", the finding on docs/validation.md). Strict xfail.
@pytest.mark.xfail(
    strict=True,
    raises=AssertionError,
    reason="H-SBA crawler 49.4 mm/s, +33 % of Movie S4's 37.1 (the fit keeps the ordering)",
)
def test_h_sba_crawler_is_at_the_seed_speed():
    """Movie S4: H-SBA 37.1 mm/s within 30 %."""
    h_sba = _soft_ensemble("h-sba").mean_m_per_s
    assert h_sba == pytest.approx(_SEED_SOFT_CRAWL["h-sba"], rel=0.3)


@functools.lru_cache(maxsize=1)
def _bh_sba_crawl():
    return crawl.crawl_ensemble(offsets_rad=(-1e-5, 1e-5), variant="bh-sba", duration_s=2.0)


def test_the_fitted_bh_sba_crawler_snaps_standing_and_outruns_the_h_sba():
    """Movie S4's crawler at its fitted pretension (3.65 mm) snaps at 20 kPa standing on its
    feet (quasi-static 14.8 kPa, weight included; the unfitted 6 mm needed 24.7) and lifts off
    (Movie S5); it crawls faster than the H-SBA (measured 88.5 against 49.4 mm/s)."""
    p = BhsbaParams(pretension_m=CRAWLER_PRETENSION_M)
    assert crawl.crawler_snap_pressure_pa(p) < 20e3
    ens = _bh_sba_crawl()
    assert ens.lift_off_fraction > 0.1
    assert ens.mean_m_per_s > _soft_ensemble("h-sba").mean_m_per_s


# Seed 002 Movie S4 at 20 kPa, 3.2 Hz: 174.4 (BH-SBA) > 83.3 (SBA) > 37.1 mm/s (H-SBA).
# Measured with the shipped fit: BH-SBA 88.5 +- 2.9 mm/s (2 runs), SBA 87.5 +- 0.6 (5 runs),
# H-SBA 49.4 (single runs in the fit: 89.8 / 86.7 / 49.2): the ordering holds, the speed
# not. 174.4 needs legs and pads under which the H-SBA crawls 107-129 mm/s (seed 37.1), and no compliant leg or foot separates the
# two (README "Crawler", compliant legs): the H-SBA's 20 kPa stroke is the conflict. A fit
# with 100 global points keeps the order (95.6 > 78.3 > 55.0) but takes the H-SBA out of its
# band (+48 %, SBA / H-SBA 1.42): the joint fit keeps the bands (README "Fit"). Hinge friction
# (README "Hinge friction"): the seed's snaps allow the pin <= 1.0 mN m, too little to slow the
# H-SBA. Fits with it as a ninth unknown put the BH-SBA first (87-101 mm/s) only at 18 mm legs,
# where the standing BH-SBA rests on its actuators (the leg bound was too short; corrected to
# >= 26 mm and refitted, which gives the ordering above with the H-SBA out of band; README).
# The ordering holds by 1 % (88.5 against 87.5 mm/s), inside the BH-SBA ensemble's spread
# (+- 2.9): a marginal ordering, stated so on the page.
def test_bh_sba_crawler_is_the_fastest():
    """Movie S4's ordering: the BH-SBA crawler faster than the simulated SBA and H-SBA ones."""
    ens = _bh_sba_crawl()
    assert ens.mean_m_per_s > max(_soft_ensemble(v).mean_m_per_s for v in ("sba", "h-sba"))


# Strict xfail.
@pytest.mark.xfail(
    strict=True,
    raises=AssertionError,
    reason="BH-SBA crawler 88.5 mm/s, half the seed's 174.4 (the H-SBA's stroke)",
)
def test_bh_sba_crawler_is_at_the_seed_speed():
    """Movie S4: 174.4 mm/s within 30 %."""
    assert _bh_sba_crawl().mean_m_per_s == pytest.approx(174.4e-3, rel=0.3)


def test_feet_options_build_and_unknown_feet_are_refused():
    """The evaluated ratchet feet (README "Crawler") compile and step; unknown feet are refused."""
    m = model.compile_model("crawler", BhsbaParams(), feet="ratchet")
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    mujoco.mj_step(m, d, round(0.1 / m.opt.timestep))
    assert np.all(np.isfinite(d.qpos)) and m.njnt == 6  # root, spine, four toes
    with pytest.raises(validation.InputError, match="'claws'"):
        crawler_model.crawler_xml(BhsbaParams(), feet="claws")
    with pytest.raises(validation.InputError, match="0.3"):
        crawl.crawl(start_offset_rad=0.3)


def test_compliant_legs_build_stand_and_carry_the_pads():
    """The evaluated compliant legs (README "Crawler"): one joint per leg, the directional pads
    on the leg tips; standing, each sprung pad compresses by its share of the weight along the
    leg, (W / 4) cos(theta / 2) / k (legs normal to links tilted by theta / 2; closed form,
    2 %); a compliance of the other kind is refused."""
    p = BhsbaParams()
    for kind in compliant_legs.KINDS:
        m = model.compile_model("crawler", p, feet=kind)
        assert m.njnt == 6  # root, spine, four leg joints
        crawl.DirectionalFeet(m, params=p)  # the pads are the legs' tips
    c = compliant_legs.LegCompliance(kind="sprung", stiffness=100.0, damping_ratio=1.0)
    m = model.compile_model("crawler", p, feet="sprung", leg_compliance=c)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    driver = spine_driver.SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"})
    driver.step(m, d, np.zeros(2), round(0.5 / m.opt.timestep))
    slides = [m.joint(f"{leg}_slide") for leg in crawler_model.CRAWLER_LEGS]
    sag = np.array([d.qpos[j.qposadr[0]] for j in slides])
    load = crawler_model.CRAWLER_MASS_KG - 4.0 * compliant_legs.FOOT_PAD_MASS_KG
    half_bend = 0.5 * d.qpos[m.joint("spine_hinge").qposadr[0]]
    expected = load * _G / 4.0 * math.cos(half_bend) / c.stiffness
    np.testing.assert_allclose(sag, expected, rtol=0.02)
    with pytest.raises(validation.InputError, match="'sprung'"):
        crawler_model.crawler_xml(p, feet="hinged", leg_compliance=c)
    r = crawl.crawl(feet="hinged", duration_s=0.7, frequency_hz=3.2)
    assert math.isfinite(r.speed_m_per_s)


def test_cli_crawl_json_on_a_slope(capsys):
    """`softjump bhsba crawl --slope DEG --json`: SI keys, speed in m/s and body lengths/s."""
    argv = ["bhsba", "crawl", "--variant", "h-sba", "--duration", "1", "--slope", "5", "--json"]
    assert cli.main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["slope_rad"] == pytest.approx(5.0 * DEG)
    assert out["speed_bl_per_s"] == pytest.approx(out["speed_m_per_s"] / 0.07)
    assert out["climbs"] == (out["speed_m_per_s"] > 0.0)
    assert out["feet"] == "directional" and out["crawler_snap_pressure_pa"] is None
    assert cli.main(["bhsba", "crawl", "--slope", "40", "--json"]) == 2
    assert "40" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_info:  # argparse refuses an unknown choice
        cli.main(["bhsba", "crawl", "--feet", "claws", "--json"])
    assert exit_info.value.code == 2 and "claws" in capsys.readouterr().err


def test_fin_plate_chain_matches_the_cantilever():
    """The fin's lumped hinges reproduce a cantilever's tip deflection F L^3 / (3 EI) to 4 %."""
    length = swimmer_model.fin_length_m(swimmer_model.swimmer_params())
    stiff = swimmer_model.fin_hinge_stiffnesses_nm_per_rad(length)
    seg = length / len(stiff)
    force = 1e-3  # N at the tip, small-angle
    tip = sum(force * (length - i * seg) ** 2 / k for i, k in enumerate(stiff))
    beam = force * length**3 / (3.0 * swimmer_model.fin_bending_stiffness_n_m2())
    assert tip == pytest.approx(beam, rel=0.04)


def _fin_virtual_masses_kg(segments: int, monkeypatch) -> list[float]:
    """MuJoCo's ellipsoid virtual mass of each fin plate normal to it (raw compiled MJCF)."""
    monkeypatch.setattr(swimmer_model, "FIN_SEGMENTS", segments)
    m = mujoco.MjModel.from_xml_string(*model.model_and_assets("swimmer"))
    fins = [g for g in range(m.ngeom) if m.geom(g).name.startswith("fin_")]
    return [float(m.opt.density * m.geom_fluid[g, 7]) for g in fins]  # stored per density


def _elliptic_disk_added_mass_kg(a_m: float, b_m: float) -> float:
    """Added mass of an elliptic disk (semi-axes a < b) moving normal to itself, potential flow:
    (4/3) pi rho a^2 b / E(e), e^2 = 1 - a^2/b^2 (Lamb, Hydrodynamics, section 373)."""
    from scipy.special import ellipe

    return (
        4.0
        / 3.0
        * math.pi
        * swimmer_model.WATER_DENSITY_KG_M3
        * a_m**2
        * b_m
        / ellipe(1.0 - (a_m / b_m) ** 2)
    )


def test_fin_virtual_mass_of_the_plate_chain_vanishes_as_one_over_n(monkeypatch):
    """Why the fin carries no ellipsoid added mass: MuJoCo gives each plate (chord c/n < height
    H) the added mass of an elliptic disk, ~ (c/n)^2 H (closed form within 3 %), so the chain's
    sum nearly halves from 4 to 8 plates and its continuum limit is zero; `compile_model`
    applies that limit, while the actuator ellipsoids (25 mm, Movie S8) and the head keep
    theirs."""
    chord = swimmer_model.fin_length_m(swimmer_model.swimmer_params())
    sums = {}
    for n in (4, 8):
        plates = _fin_virtual_masses_kg(n, monkeypatch)
        disk = _elliptic_disk_added_mass_kg(0.5 * chord / n, 0.5 * swimmer_model.FIN_HEIGHT_M)
        assert plates == pytest.approx([disk] * n, rel=0.03)
        sums[n] = sum(plates)
    assert sums[8] < 0.55 * sums[4]
    monkeypatch.setattr(swimmer_model, "FIN_SEGMENTS", 4)
    m = model.compile_model("swimmer")
    fluid = {m.geom(g).name: m.geom_fluid[g] for g in range(m.ngeom) if m.geom_fluid[g, 0] > 0}
    assert {"head_shell", "head_actuator_fluid", "tail_actuator_fluid"} <= set(fluid)
    assert all(np.all(v[6:] == 0.0) for k, v in fluid.items() if k.startswith("fin_"))
    assert np.all(fluid["tail_actuator_fluid"][6:9] > 0.0)


def test_flexible_fin_swims_head_first_and_faster_than_a_rigid_one(monkeypatch):
    """Movie S8's 0.25 mm film fin, flexible (E t^3/12), swims head first (> 0.1 BL/s); the
    same fin 100x stiffer (a rigid flapping plate) still swims by its Kutta lift, but slower
    (< 0.9x; measured 0.62x): the flexible fin's pitch lag tilts its lift forward."""
    flexible = swim.swim("bh-sba", duration_s=2.0)
    assert flexible.speed_m_per_s > 0.1 * swimmer_model.SWIMMER_LENGTH_M
    monkeypatch.setattr(swimmer_model, "FIN_MODULUS_PA", 100.0 * swimmer_model.FIN_MODULUS_PA)
    rigid = swim.swim("bh-sba", duration_s=2.0)
    assert 0.0 < rigid.speed_m_per_s < 0.9 * flexible.speed_m_per_s


def test_swim_speed_converges_in_fin_segments(monkeypatch):
    """Doubling the fin's plates (4 -> 8) changes the swimming speed by < 3 % (measured 0.9 %,
    89.7 -> 90.5 mm/s; with MuJoCo's per-plate virtual mass kept: 77.0 -> 84.2 mm/s)."""
    coarse = swim.swim("bh-sba", duration_s=2.0).speed_m_per_s
    monkeypatch.setattr(swimmer_model, "FIN_SEGMENTS", 2 * swimmer_model.FIN_SEGMENTS)
    fine = swim.swim("bh-sba", duration_s=2.0).speed_m_per_s
    assert fine == pytest.approx(coarse, rel=0.03)


def test_cli_swim_json(capsys):
    """`softjump bhsba swim --json`: SI keys; the BH-SBA swimmer moves head first."""
    assert cli.main(["bhsba", "swim", "--duration", "1", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["speed_m_per_s"] > 0.0
    assert out["speed_bl_per_s"] == pytest.approx(out["speed_m_per_s"] / 0.15)
    assert cli.main(["bhsba", "swim", "--frequency", "-1", "--json"]) == 2
    assert "-1" in capsys.readouterr().err
