"""`softjump.rewards.tolerance` is dm_control's `rewards.tolerance`, bit for bit."""

import math

import numpy as np
import pytest
from dm_control.utils import rewards as dm_rewards

from softjump import rewards

# The tasks' calls: (bounds, margin, sigmoid, value_at_margin).
CASES = [
    ((0.0, 0.05), 0.05, "gaussian", 0.1),
    ((0.08, 0.11), 0.02, "gaussian", 0.1),
    ((-0.004, 0.004), 0.02, "gaussian", 0.1),
    ((0.3, math.inf), 0.3, "linear", 0.0),
    ((-math.inf, 0.2), 0.05, "gaussian", 0.1),
    ((0.04, math.inf), 0.04, "linear", 0.1),
    ((0.0, 0.01), 0.0, "gaussian", 0.1),
    ((0.0, 1.0), 0.5, "long_tail", 0.3),
]


@pytest.mark.parametrize(("bounds", "margin", "sigmoid", "value"), CASES)
def test_equals_dm_control_bit_for_bit(bounds, margin, sigmoid, value):
    rng = np.random.default_rng(7)
    finite = [b for b in bounds if math.isfinite(b)]
    centre, spread = float(np.mean(finite)), max(margin, 0.01) * 4
    xs = [*(centre + spread * rng.standard_normal(3000)), *finite, math.inf, -math.inf, math.nan]
    for x in xs:
        ours = rewards.tolerance(float(x), bounds, margin, sigmoid, value)
        theirs = float(dm_rewards.tolerance(float(x), bounds, margin, sigmoid, value))
        assert ours == theirs or (math.isnan(ours) and math.isnan(theirs)), (x, ours, theirs)
        assert isinstance(ours, float)


def test_rejects_what_dm_control_rejects():
    with pytest.raises(ValueError):
        rewards.tolerance(0.0, (1.0, 0.0))
    with pytest.raises(ValueError):
        rewards.tolerance(2.0, (0.0, 1.0), margin=-1.0)
    with pytest.raises(ValueError):
        rewards.tolerance(2.0, (0.0, 1.0), margin=1.0, value_at_margin=1.0)


@pytest.mark.parametrize("sigmoid", ["gaussian", "linear", "no_such_sigmoid"])
def test_a_bad_setting_is_rejected_inside_the_bounds_too(sigmoid):
    """dm_control evaluates the sigmoid for every x once margin > 0: a bad value_at_margin or
    sigmoid raises even where x is inside the bounds (a misconfigured term shows at once)."""
    for reference in (dm_rewards.tolerance, rewards.tolerance):
        with pytest.raises(ValueError):
            reference(0.5, (0.0, 1.0), margin=1.0, sigmoid=sigmoid, value_at_margin=1.5)
