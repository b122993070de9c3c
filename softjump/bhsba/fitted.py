"""The BH-SBA's fitted parameters: `models/bhsba/calibration/fit.json`, by `softjump fit bhsba`.

The fit (softjump/bhsba/fit.py) sets, jointly for every rig (one spine, one supply): the spine
coupling beta, the supply line (tube length, flow limit), the actuators' loss factor, the
crawler's legs and pads and Movie S4's pretension, from seed 002's printed numbers
(`models/bhsba/data/seed002.json`). Without a fit file the robots run on the stated
assumptions (`params.UNFITTED`); `params.unfitted_params()` selects them with a fit file too.
"""

from __future__ import annotations

import functools

from softjump import calibration

NAME = "fit"
KEYS = (
    "spine_coupling_fraction",
    "tube_length_m",
    "supply_flow_m3_per_s",
    "loss_factor_ratio",
    "crawler_leg_length_m",
    "foot_grip_friction_ratio",
    "foot_slide_friction_ratio",
    "crawler_pretension_m",
)


@functools.lru_cache(maxsize=1)
def values() -> dict[str, float]:
    """The fitted values by key, {} if no fit file is shipped; CalibrationError if corrupt."""
    return calibration.values_if_shipped("bhsba", NAME, KEYS)
