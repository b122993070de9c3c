"""Movie S2's three swings against one homogenised section (closed forms, `swing_order`)."""

import math

import numpy as np
import pytest

from softjump.bhsba import actuator_analytic, analytic, swing_order
from softjump.bhsba.params import BhsbaParams

DEG = math.pi / 180.0


def test_the_lock_bounds_the_section_stiffness():
    """Fig. S7: 7.2 mm rests at the 60 deg stop only up to sigma_D ~ 1.016 x the shipped EI."""
    sigma = swing_order.lock_stiffness_scale()
    assert 1.0 < sigma < 1.05
    p = BhsbaParams(pretension_m=swing_order.LOCK_PRETENSION_M)
    assert analytic.equilibrium_angle_rad(p) >= 60.0 * DEG  # sigma = 1: the lock holds


@pytest.mark.parametrize("pretension_m", [6.0e-3, swing_order.LOCK_PRETENSION_M])
def test_no_single_section_meets_movie_s2(pretension_m):
    """Any A_c, e, beta that snap the BH-SBA at 20 kPa and take the H-SBA to 60 deg at 80 kPa
    bend the free SBA (same section, S-2's E) to 60 deg below 10 kPa, not the seed's 38 kPa;
    softer sections (sigma < sigma_D) are worse, stiffer ones lose Fig. S7's lock."""
    sigma_d = swing_order.lock_stiffness_scale()
    windows = [swing_order.window(s, pretension_m) for s in (0.25, 0.5, 1.0, sigma_d)]
    p60 = [w.free_60_pressure_pa for w in windows]
    assert np.all(np.diff(p60) > 0.0)  # the best case is the stiffest the lock allows
    best = windows[-1]
    assert not best.compatible
    assert best.free_60_pressure_pa < 10.0e3
    assert best.lever_min_m3 > 4.0 * best.lever_sba_m3  # the lever the spine needs / the SBA's


def test_the_shipped_section_meets_the_spine_statements():
    """The shipped A_c e lies above the spine statements' least lever at 6 mm (the coupling
    window is not empty), and its free SBA reaches 60 deg at 8.3 kPa, the finding."""
    w = swing_order.window(1.0, 6.0e-3)
    assert swing_order.shipped_lever_m3() > w.lever_min_m3
    free_60 = actuator_analytic.bending_stiffness_n_m2() * 60.0 * DEG
    free_60 /= actuator_analytic.INPUTS["length_m"] * swing_order.shipped_lever_m3()
    assert free_60 == pytest.approx(8.3e3, rel=0.01)


def test_the_free_sba_bends_on_its_fem_section():
    """The free SBA's own calibration (sba_fem.json): 60 deg near 29 kPa, stiffer than S-2's
    homogenised section on the spine, which the spine variants keep."""
    sba = BhsbaParams(variant="sba")
    a = sba.actuator
    assert a.max_pressure_pa == pytest.approx(60.0e3)
    p60 = np.interp(60.0 * DEG, a.free_angle_rad, a.free_pressure_pa)
    assert p60 == pytest.approx(29.0e3, rel=0.03)
    assert a.bending_stiffness_n_m2 > 2.0 * BhsbaParams(variant="h-sba").bending_stiffness_n_m2
    assert BhsbaParams(variant="sba", free_actuator_calibration=None).actuator.max_pressure_pa == (
        pytest.approx(160.0e3)
    )
    assert sba.scaled(45.0e-3).actuator.max_pressure_pa == pytest.approx(160.0e3)  # swimmer
