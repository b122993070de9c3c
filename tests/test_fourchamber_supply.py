"""Chamber pneumatics of the four-chamber actuator against seed 001 §4.3 (response, hysteresis)."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from softjump.fourchamber import finger_rig
from softjump.fourchamber.supply import ChamberSupply
from softjump.validation import InputError


@pytest.mark.parametrize("pressure_pa", [40e3, 70e3, 100e3])
def test_response_time_is_195_ms_over_40_to_100_kpa(pressure_pa):
    """Seed §4.3: 0 -> setpoint in 195 ms on average, little change over 40-100 kPa.

    A calibration round trip, not a prediction: the line's time constant is set from the seed's
    195 ms (`ActuatorParams.response_time_s`); this checks the simulated step response (supply
    discretisation, hysteresis off) returns it at every pressure, as a linear lag must."""
    assert_allclose(finger_rig.response_time_s(pressure_pa), 0.195, atol=0.002)


@pytest.mark.parametrize("mode, width", [("single", 0.03), ("dual", 0.05)])
def test_hysteresis_loop_width_in_simulation(mode, width):
    """Seed §4.3 protocol (20 kPa steps every 0.5 s, up then down), simulated finger: the
    deflation angle exceeds the inflation angle by ~3 % (one chamber) / ~5 % (two) of full scale."""
    loop = finger_rig.hysteresis_loop(mode)
    inner = loop["width"][1:-1]  # 20-80 kPa: both branches measured at a held pressure
    assert np.all(inner > 0.0)  # deflation above inflation, as the seed observed
    assert_allclose(inner.mean(), width, atol=0.005)


def test_switches_off():
    supply = ChamberSupply(dynamics=False, hysteresis=False)
    assert_allclose(supply.step([50e3, 0, 10e3, 0], 0.001), [50e3, 0, 10e3, 0])
    supply = ChamberSupply(dynamics=False, hysteresis=True)
    supply.step([60e3, 0, 0, 0], 0.001)
    down = supply.step([40e3, 0, 0, 0], 0.001)
    assert down[0] == pytest.approx(40e3 + 1.5e3)  # single-chamber play half-width 1.5 kPa


def test_bad_command_raises():
    with pytest.raises(InputError, match="chamber 2"):
        ChamberSupply().step([0, -1.0, 0, 0], 0.01)


def test_bend_follows_the_pressure_response():
    """With the 195 ms line the finger's bend lags the command like the pressure does; with the
    line switched off only the (fast) mechanics remain."""
    p = [100e3, 100e3, 0, 0]

    def time_to_90_percent(make_supply):
        final = finger_rig.Finger().run(p, 1.5, supply=make_supply()).angle_rad
        finger, supply = finger_rig.Finger(), make_supply()
        t, dt = 0.0, 0.005
        bend = finger.run(p, dt, supply=supply)
        while bend.angle_rad < 0.9 * final:
            t += dt
            assert t < 1.5, "the bend never reached 90 % of its 1.5 s value"
            bend = finger.run(p, dt, supply=supply, reset=False)
        return t + dt

    slow = time_to_90_percent(lambda: ChamberSupply(hysteresis=False))
    fast = time_to_90_percent(lambda: None)
    # 90 % of a first-order line with tau = 195 ms / ln 20 is 150 ms; the mechanics add a little.
    assert 0.14 < slow < 0.22
    assert fast < 0.06
