"""The jumper's fitted parameters: `models/jumper/calibration/fit.json`, by `softjump fit jumper`.

The fit (softjump/jumper/fit.py) sets U_s, V_1, theta_1, theta_2 and the bar damping c_s from
seed 000's printed numbers. The shell's other values stay the FEM's (`shell.json`). Without a
fit file the jumper runs unfitted, on the FEM shell and the assumed damping.
"""

from __future__ import annotations

import functools

from softjump import calibration

NAME = "fit"
SHELL_KEYS = ("snap_energy_j", "snap_volume_change_m3", "theta_1_rad", "theta_2_rad")
KEYS = (*SHELL_KEYS, "bar_damping_nms_per_rad")


@functools.lru_cache(maxsize=1)
def values() -> dict[str, float]:
    """The fitted values by key, {} if no fit file is shipped; CalibrationError if corrupt."""
    return calibration.values_if_shipped("jumper", NAME, KEYS)
