"""What every BH-SBA experiment checks and drives: the supply range, run length, the gait."""

from __future__ import annotations

import numpy as np

from softjump import validation
from softjump.bhsba.params import BhsbaParams


def check_pressure(pressure_pa: float, p: BhsbaParams) -> float:
    """A supply pressure within the actuator calibration's range (InputError otherwise)."""
    return validation.pressure_pa(pressure_pa, p.actuator.max_pressure_pa)


def require_cycles(duration_s: float, frequency_hz: float) -> None:
    """Speeds are measured after the first gait period: the run must last at least two (and at
    least 0.5 s), and at most 30 s."""
    shortest_s = max(0.5, 2.0 / frequency_hz)
    validation.finite("duration", duration_s, "s")
    if not shortest_s <= duration_s <= 30.0:
        raise validation.InputError(
            f"duration must be in [{shortest_s:g}, 30] s (at least two gait periods at "
            f"{frequency_hz:g} Hz and 0.5 s), got {duration_s!r} s"
        )


def alternating_command(
    time_s: float, pressure_pa: float, frequency_hz: float, duty: float = 1.0
) -> np.ndarray:
    """(pos, neg) face commands of the gait: each face on for `duty` of its half period.

    ASSUMPTION standing in for Table S2 (lost in the extraction): a square-wave alternation at
    the average frequency, positive face first; duty 1 (default) is the 50 % wave, duty < 1
    vents both faces for the rest of each half period (Fig. S2: "at all other times, channels
    are not actuated").
    """
    phase = (time_s * frequency_hz) % 1.0
    on = pressure_pa if (phase % 0.5) < 0.5 * duty else 0.0
    return np.array([on, 0.0]) if phase < 0.5 else np.array([0.0, on])
