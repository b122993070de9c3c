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
@pytest.mark.parametrize("distance_m, height_m", [(0.05, 0.05), (0.08, 0.13)])  # seed 000 §3.3
def test_designed_pressure_lands_on_the_pillar(distance_m, height_m):
    design = design_pillar(distance_m, height_m)
    assert design.verified
    pillar = Pillar(distance_m, height_m)
    # Independent re-run at the designed inflation, in the pillar scene, to rest.
    pressure = None if design.mode == "quasi_static" else design.pressure_pa
    again = simulate_jump(pressure, mode=design.mode, pillar=pillar, until="rest")
    assert on_pillar_top(again, pillar, P)
    # At rest on the top: C at h_p + h_o / 2 when flat, raised at most by the drop of the bar's
    # tip below the bottom plane, which stays at theta_2 after the snap (L sin(theta_2 - theta_1)).
    snap = SnapModel.load()
    tip_drop_m = P.bar_length_m * math.sin(snap.theta_2_rad - snap.theta_1_rad)
    flat_m = height_m + P.centroid_height_m
    assert flat_m - 1e-3 < again.rest_point_m[2] < flat_m + tip_drop_m
    # The flat-ground trajectory of C passes (l_p + r_o, h_p + r_o) no lower than the target.
    if design.mode == "preset":
        _, c = simulate_jump(pressure).flight()
        x_t, z_t = pillar.target_point_m
        z_at = np.interp(x_t, c[: np.argmax(c[:, 2]) + 1, 0], c[: np.argmax(c[:, 2]) + 1, 2])
        assert z_at >= z_t - 0.002


def test_taller_pillar_needs_more_pressure():
    low = design_pillar(0.05, 0.05)
    high = design_pillar(0.07, 0.09)
    assert high.pressure_pa > low.pressure_pa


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
