"""dm_control's `rewards.tolerance` for one number, without its array operations.

The tasks score one float per term each control step; dm_control's version builds 0-d arrays
and `np.where`s for it (~10 us a call). This one takes the same steps on the same doubles
(the bounds test, the distance over the margin, the sigmoid's scale from numpy's own `log` and
`sqrt`, its `exp`), so every value is dm_control's bit for bit
(`tests/test_rewards.py`); sigmoids other than gaussian and linear go to dm_control's.
"""

from __future__ import annotations

import functools

import numpy as np
from dm_control.utils import rewards as dm_rewards

_DEFAULT_VALUE_AT_MARGIN = 0.1  # dm_control's default


@functools.lru_cache(maxsize=64)
def _gaussian_scale(value_at_margin: float) -> float:
    """dm_control's gaussian scale, sqrt(-2 ln v), as numpy computes it."""
    if not 0 < value_at_margin < 1:
        raise ValueError(
            f"`value_at_margin` must be strictly between 0 and 1, got {value_at_margin}"
        )
    return np.sqrt(-2 * np.log(value_at_margin))


def tolerance(
    x: float,
    bounds: tuple[float, float] = (0.0, 0.0),
    margin: float = 0.0,
    sigmoid: str = "gaussian",
    value_at_margin: float = _DEFAULT_VALUE_AT_MARGIN,
) -> float:
    """1 inside `bounds`, else the sigmoid of the distance to the nearest bound over `margin`."""
    lower, upper = bounds
    if lower > upper:
        raise ValueError("Lower bound must be <= upper bound.")
    if margin < 0:
        raise ValueError("`margin` must be non-negative.")
    if margin > 0:  # dm_control checks the sigmoid's settings for every x, inside too
        if sigmoid == "gaussian":
            scale = _gaussian_scale(value_at_margin)
        elif sigmoid == "linear":
            if not 0 <= value_at_margin < 1:
                raise ValueError(f"`value_at_margin` must be in [0, 1), got {value_at_margin}")
        else:
            return float(dm_rewards.tolerance(x, bounds, margin, sigmoid, value_at_margin))
    if lower <= x <= upper:
        return 1.0
    if margin == 0:
        return 0.0
    distance = (lower - x if x < lower else x - upper) / margin
    if sigmoid == "linear":
        scaled = distance * (1 - value_at_margin)
        return float(1 - scaled) if abs(scaled) < 1 else 0.0
    scaled = distance * scale
    return float(np.exp(-0.5 * scaled**2))  # numpy's power, as dm_control's (not x * x)
