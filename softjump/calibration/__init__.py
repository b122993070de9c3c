"""Versioned calibration files that carry mechanics (seed values or FEM results) into the models.

`files.load(robot, name)` is the only way a robot reads one; it does not care whether the file
came from a seed table or from `softjump.fem`.
"""

from softjump.calibration.files import (
    Calibration,
    CalibrationError,
    load,
    require_curves,
    values_if_shipped,
    write,
)

__all__ = [
    "Calibration",
    "CalibrationError",
    "load",
    "require_curves",
    "values_if_shipped",
    "write",
]
