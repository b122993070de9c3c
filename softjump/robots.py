"""The robots softjump ships and the registries that span them (above the robot packages).

`CALIBRATIONS` is what `softjump calibrate [--check]` runs: (generator module, robot, file name);
each module computes one `models/<robot>/calibration/<name>.json` from our FEM.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from softjump.bhsba import actuator_fem, actuator_fem3d
from softjump.bhsba import fit as bhsba_fit
from softjump.fourchamber import fit as fourchamber_fit
from softjump.fourchamber import unit_fem, unit_fem3d, unit_stress_fem3d
from softjump.jumper import fit as jumper_fit
from softjump.jumper import shell_calibration, shell_fem3d
from softjump.validation import InputError

if TYPE_CHECKING:
    from softjump.fit.problem import FitProblem

ROBOTS = ("jumper", "fourchamber", "bhsba")

CALIBRATIONS = (
    (shell_calibration, "jumper", "shell"),  # the robot's default; seed values: shell_seed
    (actuator_fem, "bhsba", "sba_fem"),  # the robot loads sba.json (analytic)
    (unit_fem, "fourchamber", "unit_fem"),  # the robot loads unit.json (analytic)
    # 3D FEM (softjump.fem3d on NGSolve, extra softjump[fem3d]); no robot loads them by default
    (unit_fem3d, "fourchamber", "unit_fem3d"),
    (unit_stress_fem3d, "fourchamber", "unit_stress_fem3d"),  # Fig. 5 stresses: fit.py reads it
    (shell_fem3d, "jumper", "shell_fem3d"),
    (actuator_fem3d, "bhsba", "sba_fem3d"),
)

# `softjump fit ROBOT` / `softjump validate`: robot -> factory of its softjump.fit.FitProblem
# (its unknowns and a model of each record in models/<robot>/data/).
FIT_PROBLEMS: dict[str, Callable[[], FitProblem]] = {
    "jumper": jumper_fit.JumperFit,
    "bhsba": bhsba_fit.BhsbaFit,
    "fourchamber": fourchamber_fit.FourChamberFit,
}


def fit_problem(robot: str) -> FitProblem:
    """The registered fit problem of `robot`; InputError naming the robots that have one."""
    if robot not in FIT_PROBLEMS:
        raise InputError(
            f"no fit problem for robot {robot!r}; robots with one: {sorted(FIT_PROBLEMS)}"
        )
    return FIT_PROBLEMS[robot]()
