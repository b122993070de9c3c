"""Seed 001 Fig. 5's von Mises wall stresses from the 3D FEM file unit_stress_fem3d.json.

A FEM prediction: the file is computed from the 3D unit (`unit_stress_fem3d`) with nothing
fitted, so no fitted value enters. A record is answered only where the file holds its case:
chambers "1" or "1+2" at the file's pressure (100 kPa), a statistic the file has, and a file
computed for the section `unit_fem3d.SECTION` describes; anything else is a RecordError that
`softjump validate` shows as the row's reason.
"""

from __future__ import annotations

import dataclasses
import functools
import math

from softjump.calibration import files
from softjump.records import Record, RecordError

QUANTITY = "von_mises_stress_pa"
NAME = "unit_stress_fem3d"
CASES = {"1": "single", "1+2": "dual"}  # record chambers -> the file's case
STATISTICS = ("max_active", "mean_active", "mean_passive", "max_passive")
ROLES = ("active", "passive")


@functools.lru_cache(maxsize=1)
def calibration() -> files.Calibration:
    """The shipped unit_stress_fem3d.json (loaded once)."""
    from softjump.fourchamber import unit_stress_fem3d

    return files.load("fourchamber", NAME, required=unit_stress_fem3d.REQUIRED)


def key(record: Record) -> str:
    """The file's value key for a record, e.g. von_mises_mean_active_dual_100kpa_pa."""
    c = record.conditions
    return f"von_mises_{c['statistic']}_{CASES[c['chambers']]}_100kpa_pa"


def check(record: Record) -> None:
    """RecordError (the row's reason) unless the file answers `record` as it stands."""
    from softjump.fourchamber import unit_fem3d

    c = record.conditions
    if c.get("chambers") not in CASES:
        raise RecordError.at(
            record, "conditions.chambers", f"{c.get('chambers')!r}: the file has {sorted(CASES)}"
        )
    if c.get("statistic") not in STATISTICS:
        raise RecordError.at(
            record, "conditions.statistic", f"{c.get('statistic')!r}: the file has {STATISTICS}"
        )
    cal = calibration()
    p_file = cal.value("pressure_pa")
    p = float(c.get("pressure_pa", math.nan))
    if not math.isclose(p, p_file, rel_tol=1e-9):
        raise RecordError.at(
            record, "conditions.pressure_pa", f"{p!r} Pa: {NAME}.json holds {p_file:g} Pa only"
        )
    if cal.inputs.get("section") != dataclasses.asdict(unit_fem3d.SECTION):
        raise RecordError.at(
            record,
            "conditions",
            f"{NAME}.json was computed for another section than unit_fem3d.SECTION: "
            "regenerate it (softjump calibrate --robot fourchamber)",
        )
    if key(record) not in cal.values:
        raise RecordError.at(record, "conditions", f"{NAME}.json has no {key(record)!r}")


def predict(record: Record) -> float:
    """The file's von Mises stress (Pa) for `record` (after `check`)."""
    return calibration().value(key(record))


def finding() -> str:
    """One line for the validation page: the 3D stresses beside the seed's, both readings."""
    v = calibration().values
    # seed 001 §2.2's means (the records' values), for the ratio the page states
    seed = {("single", "active"): 175e3, ("single", "passive"): 14.5e3}
    seed |= {("dual", "active"): 169e3, ("dual", "passive"): 34e3}
    ratios = [v[f"von_mises_cavity_mean_{r}_{c}_100kpa_pa"] / s for (c, r), s in seed.items()]

    def kpa(reading: str, case: str) -> str:
        a, p = (v[f"von_mises_{reading}mean_{role}_{case}_100kpa_pa"] for role in ROLES)
        return f"{a / 1e3:.0f} / {p / 1e3:.1f}"

    return (
        "Wall stresses (Fig. 5) come from the 3D FEM unit (calibration/unit_stress_fem3d.json, "
        "nothing fitted; 1 mm walls, our reading of the lost Table 2), read on the chambers' "
        "outer faces, what a nephogram shows: mean active / passive "
        f"{kpa('', 'single')} kPa with one chamber (seed ~175 / ~14.5), {kpa('', 'dual')} kPa "
        "with two (seed ~169 / ~34); peak on the active outer wall "
        f"{v['von_mises_max_active_single_100kpa_pa'] / 1e3:.0f} kPa (seed ~250 kPa at the "
        "air channel's junction, which our unit lacks). On the cavity faces the same field "
        f"averages {kpa('cavity_', 'single')} and {kpa('cavity_', 'dual')} kPa, "
        f"{min(ratios):.1f}-{max(ratios):.1f}x the seed's (models/fourchamber/README.md, 'Calibration: unit_stress_fem3d.json')."
    )
