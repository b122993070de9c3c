"""Design round trips: the designed inflation lands on the pillar / escapes the bottle."""

from __future__ import annotations

import math

import numpy as np
import pytest

from softjump.jumper import JumperParams, SnapModel, design_bottle, design_pillar, simulate_jump
from softjump.jumper.bottle import Bottle
from softjump.jumper.design import on_pillar_top
from softjump.jumper.model import Pillar
from softjump.validation import InputError

P = JumperParams()


@pytest.mark.slow
@pytest.mark.parametrize("distance_m, height_m", [(0.07, 0.09), (0.08, 0.13)])  # seed 000 §3.3
def test_designed_pressure_lands_on_the_pillar(distance_m, height_m):
    design = design_pillar(distance_m, height_m)
    assert design.verified
    pillar = Pillar(distance_m, height_m)
    # Independent re-run at the designed inflation, in the pillar scene, to rest.
    pressure = None if design.mode == "quasi_static" else design.pressure_pa
    again = simulate_jump(pressure, mode=design.mode, pillar=pillar, until="rest")
    assert on_pillar_top(again, pillar, P)
    # At rest on the top: upright, C at h_p + h_o / 2, raised at most by the drop of the bar's
    # tip below the bottom plane, which stays at theta_2 after the snap (L sin(theta_2 - theta_1));
    # or on its side, C at h_p + the tube's outer radius (the landing attitude is not fitted).
    snap = SnapModel.load()
    tip_drop_m = P.bar_length_m * math.sin(snap.theta_2_rad - snap.theta_1_rad)
    flat_m = height_m + P.centroid_height_m
    side_m = height_m + P.tube_outer_radius_m
    z = again.rest_point_m[2]
    assert flat_m - 1e-3 < z < flat_m + tip_drop_m or abs(z - side_m) < 1e-3
    # The flat-ground trajectory of C passes (l_p + r_o, h_p + r_o) no lower than the target.
    if design.mode == "preset":
        _, c = simulate_jump(pressure).flight()
        x_t, z_t = pillar.target_point_m
        z_at = np.interp(x_t, c[: np.argmax(c[:, 2]) + 1, 0], c[: np.argmax(c[:, 2]) + 1, 2])
        assert z_at >= z_t - 0.002


def test_taller_pillar_needs_more_pressure():
    low = design_pillar(0.07, 0.09)
    high = design_pillar(0.08, 0.13)
    assert high.pressure_pa > low.pressure_pa
    # The (70, 90) mm pillar is the fit's calibration record: the seed's 31 kPa (§3.3, Fig. 4B).
    assert low.pressure_pa == pytest.approx(31e3, abs=1.0e3)


@pytest.mark.slow
def test_the_seed_50_mm_pillar_falls_in_the_gap_between_quasi_static_and_p_c():
    """A finding (README "Findings"): the quasi-static jump passes below (60.6, 60.6) mm and the
    lowest preset one (p_c) above it, so no inflation lands on the (50, 50) mm pillar."""
    from softjump.jumper.fit import target_miss_m

    x_t, z_t = Pillar(0.05, 0.05).target_point_m
    quasi = simulate_jump(mode="quasi_static")
    lowest = simulate_jump(SnapModel.load().snap_pressure_pa)
    assert target_miss_m(quasi, x_t, z_t) < -0.01 and target_miss_m(lowest, x_t, z_t) > 0.01
    with pytest.raises(InputError, match="does not come to rest"):
        design_pillar(0.05, 0.05)


def test_out_of_reach_pillar_says_so():
    with pytest.raises(InputError, match="out of reach"):
        design_pillar(0.08, 0.45)
    with pytest.raises(InputError, match="pillar height"):
        design_pillar(0.08, float("nan"))


@pytest.mark.slow
def test_bottle_escape_clears_the_neck():
    bottle = Bottle()
    design = design_bottle(bottle)
    assert design.verified
    jump = design.jump
    # Never touched the glass on the way out: the first contact after take-off is outside.
    assert np.hypot(*jump.landing_point_m[:2]) > bottle.body_radius_m + bottle.wall_thickness_m
    assert jump.apex_height_m > bottle.depth_m + P.tube_outer_radius_m
    # The start spot lies on the bottle's floor.
    assert abs(design.start_x_m) < bottle.body_radius_m - P.tube_outer_radius_m
