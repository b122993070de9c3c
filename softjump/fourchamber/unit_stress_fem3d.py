"""The four-chamber unit's von Mises wall stresses at 100 kPa in 3D (softjump.fem3d, seed 001
Fig. 5) on unit_fem3d's free states, one chamber and two. Writes
`models/fourchamber/calibration/unit_stress_fem3d.json` (source "fem"; `softjump calibrate`);
definitions and meshes: models/fourchamber/README.md, "Calibration: unit_stress_fem3d.json".
"""

from __future__ import annotations

import math
import sys
import time
from typing import Any

import numpy as np

from softjump.calibration import files
from softjump.fem3d import SOLVER_VERSION as FEM3D_VERSION
from softjump.fem3d import stress
from softjump.fem3d.progress import Progress
from softjump.fourchamber import unit_fem3d

REQUIRES = "ngsolve"  # softjump.calibration.run skips this file without the fem3d extra
GENERATOR = "softjump.fourchamber.unit_stress_fem3d"
NAME = "unit_stress_fem3d"
SOLVER_VERSION = f"{FEM3D_VERSION}+stress-1"
# The file's notes: a fixed pointer to its README section (prose there is not data).
NOTES = "See models/fourchamber/README.md, 'Calibration: unit_stress_fem3d.json'"
SHIPPED_REFINEMENT = unit_fem3d.SHIPPED_REFINEMENT  # elements per mm, as unit_fem3d.json
CHECK_REFINEMENT = unit_fem3d.CHECK_REFINEMENT
PRESSURE_PA = 100.0e3  # seed 001 §2.2: "under a supply pressure of 100 kPa"
# The seed's five Fig. 5 numbers (models/fourchamber/data/seed001.json)
REQUIRED = (
    "von_mises_max_active_single_100kpa_pa",
    "von_mises_mean_active_single_100kpa_pa",
    "von_mises_mean_passive_single_100kpa_pa",
    "von_mises_mean_active_dual_100kpa_pa",
    "von_mises_mean_passive_dual_100kpa_pa",
)
# model chambers of each case: (active, passive) as present in the (half) model
CASES = {
    "single": ((1,), (2, 3, 4)),
    "dual": ((2,), (3,)),  # x >= 0 half: chamber 2 mirrors 1, chamber 3 mirrors 4
}
_PRESSURISED = {"single": (1,), "dual": (1, 2)}


def inputs(refinement: float = SHIPPED_REFINEMENT) -> dict[str, Any]:
    """Everything the file is computed from (hashed into inputs_sha256)."""
    base = unit_fem3d.inputs(refinement)
    return {
        "section": base["section"],
        "bulk_ratio": base["bulk_ratio"],
        "element": base["element"],
        "elements_per_mm": refinement,
        "pressure_steps_pa": list(unit_fem3d.CURVE_PRESSURES_PA),
        "plane_penalty_ratio": base["plane_penalty_ratio"],
        "contact_penalty_ratio": base["contact_penalty_ratio"],
        "surfaces": "outer faces of the chambers' quadrants (the keys without a qualifier); "
        "the chambers' cavity faces (cavity_); the quadrants' volume (quadrant_)",
        "surface_mean": "area-weighted over the reference faces, element values",
        "surface_max": "largest vertex value of the P1 vertex-averaged field on those faces",
    }


def _faces(chambers: tuple[int, ...]) -> str:
    return "|".join(f"chamber_{c}" for c in chambers)


def _quadrants(ng, chambers: tuple[int, ...]):
    """0/1 CF of the quadrants of `chambers` (unit_fem3d._QUADRANTS) and its vertex mask."""
    signs = [unit_fem3d._QUADRANTS[c - 1] for c in chambers]
    cf = sum(ng.IfPos(sx * ng.x, 1.0, 0.0) * ng.IfPos(sy * ng.y, 1.0, 0.0) for sx, sy in signs)

    def mask(xyz):
        x, y = xyz[:, 0], xyz[:, 1]
        return np.any([(sx * x >= -1e-9) & (sy * y >= -1e-9) for sx, sy in signs], axis=0)

    return cf, mask


def case_values(m, case: str) -> dict[str, float]:
    """The stress readings of one solved free state (`case` "single" or "dual"), SI."""
    ng = m.ng
    active, passive = CASES[case]
    vm = stress.von_mises(m)
    vm_nodal = stress.nodal(m, vm)
    out: dict[str, float] = {}
    roles = {"active": active, "passive": passive}
    if case == "single":  # the vented chambers one by one: 2 and 4 beside 1, 3 opposite
        roles.update({f"chamber_{c}": (c,) for c in passive})
    for role, chambers in roles.items():
        cf, mask = _quadrants(ng, chambers)
        outer = stress.surface(m, "outer", vm, vm_nodal, cf, mask)
        cavity = stress.surface(m, _faces(chambers), vm, vm_nodal)
        out[f"von_mises_mean_{role}_{case}_100kpa_pa"] = outer.mean_pa
        out[f"von_mises_cavity_mean_{role}_{case}_100kpa_pa"] = cavity.mean_pa
        if role in ("active", "passive"):
            out[f"von_mises_max_{role}_{case}_100kpa_pa"] = outer.max_pa
            out[f"von_mises_cavity_max_{role}_{case}_100kpa_pa"] = cavity.max_pa
            out[f"von_mises_quadrant_mean_{role}_{case}_100kpa_pa"] = stress.volume_mean(m, vm, cf)
    angle = unit_fem3d.unit_angle_rad(m)
    out[f"bend_angle_{case}_100kpa_rad"] = unit_fem3d.SECTION.n_units * angle
    return out


def compute(refinement: float = SHIPPED_REFINEMENT, progress: bool = True) -> unit_fem3d.Result:
    """The two free states at 100 kPa (unit_fem3d's) and their wall stresses."""
    unit_fem3d.SECTION.check()
    if not math.isclose(unit_fem3d.CURVE_PRESSURES_PA[-1], PRESSURE_PA):
        raise ValueError(f"unit_fem3d's last step must be {PRESSURE_PA!r} Pa")
    bar = Progress(2 * (len(unit_fem3d.CURVE_PRESSURES_PA) - 1), "four-chamber stress", progress)
    values: dict[str, float] = {"pressure_pa": PRESSURE_PA}
    n_dof: dict[str, int] = {}
    times: dict[str, float] = {}
    for case in ("single", "dual"):
        t0 = time.perf_counter()
        _, _, m = unit_fem3d.pressure_curve(refinement, _PRESSURISED[case], False, bar)
        values.update(case_values(m, case))
        n_dof[case] = m.n_dof
        times[case] = time.perf_counter() - t0
    bar.close()
    result = unit_fem3d.Result(dict(sorted(values.items())), {}, n_dof)
    result.wall_time_s = times  # reported, not written (not reproducible)
    return result


def write(
    result: unit_fem3d.Result | None = None, refinement: float = SHIPPED_REFINEMENT, path=None
):
    """Write unit_stress_fem3d.json (atomically, via softjump.calibration.write)."""
    result = result or compute(refinement)
    return files.write_generated(sys.modules[__name__], "fourchamber", result, refinement, path)
