"""The four-chamber robots' fitted parameters: `models/fourchamber/calibration/fit.json`.

Written by `softjump fit fourchamber` (softjump/fourchamber/fit.py): the crawler gait's arch
pressure and the released cup's friction from seed 001 §5.2's step and steering statements,
and the declared unknowns it holds at their assumptions (the actuator's wall thickness, the
cups' friction, release and bellows compliance). The robots
read their defaults from here (`CrawlerParams`, `ActuatorParams`); without the file, or with
`fitted=False` (`crawler_params.crawler_params`), they run on the assumptions (`UNFITTED`).
"""

from __future__ import annotations

import functools

from softjump import calibration

ROBOT = "fourchamber"
NAME = "fit"
ACTUATOR_KEYS = ("wall_thickness_m",)
CRAWLER_KEYS = (
    "arch_pressure_pa",
    "friction_ratio",
    "vented_cup_residual_fraction",
    "vented_cup_friction_ratio",
    "bellows_pitch_stiffness_nm_per_rad",
)
KEYS = (*ACTUATOR_KEYS, *CRAWLER_KEYS)


@functools.lru_cache(maxsize=1)
def values() -> dict[str, float]:
    """The fitted values by key, {} if no fit file is shipped; CalibrationError if corrupt."""
    return calibration.values_if_shipped(ROBOT, NAME, KEYS)
