"""Designing the BH-SBA's pretension: inverses of S-3 and of the snap pressure, checked in MuJoCo."""

from __future__ import annotations

import json
import math

import pytest

from softjump import cli, validation
from softjump.bhsba import analytic, crawl, design
from softjump.bhsba.params import BhsbaParams

DEG = math.pi / 180.0


def test_the_lock_pretension_is_where_fig_s7_starts():
    """Seed 002 Fig. S7: BH-SBAs with Delta x_I = 7.2, 8 and 8.4 mm "all possess the same lock
    angle 60 deg", so the smallest pretension that rests the spine on its stop is at most
    7.2 mm; S-3 puts it at 7.14 mm (and the 7 mm of the caption's other list rests at 59.4 deg)."""
    lock = design.pretension_for_rest_angle_m(60.0 * DEG)
    assert 7.0e-3 < lock <= 7.2e-3
    result = design.design_rest_angle(60.0 * DEG)
    assert result.verified
    assert result.simulated_rest_angle_rad == pytest.approx(60.0 * DEG, abs=0.5 * DEG)


def test_rest_angle_design_inverts_s3():
    p = BhsbaParams(pretension_m=6e-3)
    theta = analytic.equilibrium_angle_rad(p)
    assert design.pretension_for_rest_angle_m(theta) == pytest.approx(6e-3, rel=1e-6)


def test_snap_pressure_design_snaps_just_above_and_not_below_in_mujoco():
    """The pretension whose quasi-static snap is Movie S2's 20 kPa: the flow-limited swing snaps
    at +5 % and not at -5 % (the verification the design reports); standing, the crawler's
    weight asks for a weaker spring to snap at the same pressure, and its gait confirms it."""
    rig = design.design_snap_pressure(20e3)
    assert rig.snap_pressure_pa == pytest.approx(20e3, rel=1e-3)
    assert rig.snaps_above and not rig.snaps_below and rig.verified
    crawler = design.design_snap_pressure(20e3, crawler=True)
    assert crawler.crawler_snap_pressure_pa == pytest.approx(20e3, rel=1e-3)
    # In its 2.63 Hz gait (Movie S6) it passes the planar state at 1.2x, not at 0.95x.
    assert crawler.snaps_above and not crawler.snaps_below and crawler.verified
    assert crawler.pretension_m < rig.pretension_m
    assert crawler.snap_pressure_pa < 20e3
    again = crawl.crawler_snap_pressure_pa(BhsbaParams(pretension_m=crawler.pretension_m))
    assert again == pytest.approx(20e3, rel=1e-3)


def test_impossible_targets_say_why(capsys):
    with pytest.raises(validation.InputError, match="rest angle"):
        design.pretension_for_rest_angle_m(70.0 * DEG)
    with pytest.raises(validation.InputError, match="5 kPa"):
        design.pretension_for_snap_pressure_m(5e3, crawler=True)
    assert cli.main(["bhsba", "design", "--rest-angle", "75", "--json"]) == 2
    assert "75" in capsys.readouterr().err
    assert cli.main(["bhsba", "design", "--snap-pressure", "nan", "--json"]) == 2
    assert "nan" in capsys.readouterr().err
    assert cli.main(["bhsba", "design", "--rest-angle", "45", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["rest_angle_rad"] == pytest.approx(45.0 * DEG, rel=1e-6) and out["verified"]
