"""The robots softjump ships and the registries that span them (above the robot packages).

`CALIBRATIONS` is what `softjump calibrate [--check]` runs: (generator module, robot, file name);
each module computes one `models/<robot>/calibration/<name>.json` from our FEM.
"""

from __future__ import annotations

from softjump.bhsba import actuator_fem
from softjump.fourchamber import unit_fem
from softjump.jumper import shell_calibration

ROBOTS = ("jumper", "fourchamber", "bhsba")

CALIBRATIONS = (
    (shell_calibration, "jumper", "shell"),  # the robot's default; seed values: shell_seed
    (actuator_fem, "bhsba", "sba_fem"),  # the robot loads sba.json (analytic)
    (unit_fem, "fourchamber", "unit_fem"),  # the robot loads unit.json (analytic)
)
