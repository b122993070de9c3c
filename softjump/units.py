"""Unit conversion at the user's edge: kPa, mm, mL, mJ and degrees outside, SI and radians inside.

This is the only module that knows the display units. CLI flags are converted here on the way
in, and result keys (named with their SI unit suffix, e.g. `apex_height_m`) on the way out.
"""

from __future__ import annotations

import math

PA_PER_KPA = 1.0e3
M_PER_MM = 1.0e-3
M3_PER_ML = 1.0e-6
J_PER_MJ = 1.0e-3


def kpa_to_pa(pressure_kpa: float) -> float:
    return float(pressure_kpa) * PA_PER_KPA


def pa_to_kpa(pressure_pa: float) -> float:
    return float(pressure_pa) / PA_PER_KPA


def mm_to_m(length_mm: float) -> float:
    return float(length_mm) * M_PER_MM


def m_to_mm(length_m: float) -> float:
    return float(length_m) / M_PER_MM


def deg_to_rad(angle_deg: float) -> float:
    return math.radians(float(angle_deg))


def rad_to_deg(angle_rad: float) -> float:
    return math.degrees(angle_rad)


# SI key suffix -> (display unit, factor to multiply the SI value by). Longest suffix wins.
_DISPLAY = {
    "_pa": ("kPa", 1.0e-3),
    "_m": ("mm", 1.0e3),
    "_m_per_s": ("mm/s", 1.0e3),
    "_m3": ("mL", 1.0e6),
    "_m3_per_s": ("mL/s", 1.0e6),
    "_m3_per_rad": ("mL/rad", 1.0e6),
    "_j": ("mJ", 1.0e3),
    "_j_per_kg": ("J/kg", 1.0),
    "_rad": ("deg", 180.0 / math.pi),
    "_rad_per_s": ("deg/s", 180.0 / math.pi),
    "_s": ("ms", 1.0e3),
    "_kg": ("g", 1.0e3),
    "_n": ("N", 1.0),
    "_n_s": ("mN s", 1.0e3),  # impulse
    "_nm": ("N·mm", 1.0e3),
    "_nms_per_rad": ("N·mm·s/rad", 1.0e3),  # torsional damping
    "_nm_per_rad": ("N·mm/rad", 1.0e3),  # torsional stiffness
    "_n_per_m": ("N/mm", 1.0e-3),
    "_hz": ("Hz", 1.0),
    "_bl_per_s": ("BL/s", 1.0),  # body lengths per second (bhsba crawler, swimmer)
    "_w": ("W", 1.0),
}


def display(key: str, value: float) -> tuple[str, float, str]:
    """(label, value, unit) for a human table, from an SI-suffixed key and its SI value."""
    for suffix in sorted(_DISPLAY, key=len, reverse=True):
        if key.endswith(suffix):
            unit, factor = _DISPLAY[suffix]
            return key[: -len(suffix)], float(value) * factor, unit
    return key, value, ""


def table_cell(unit: str, value: float | None) -> str:
    """A value in the SI unit `unit` (a key's suffix without its underscore: "pa", "m") as a
    table cell in display units, 4 significant digits; "-" for None or a non-finite value."""
    if value is None or not math.isfinite(value):
        return "-"
    _, shown, shown_unit = display(f"x_{unit}", value)
    return f"{shown:.4g} {shown_unit}".rstrip()


# Display unit of a CLI flag -> (display value -> SI, SI -> display value): the same
# conversions the flags use, so a sweep given in kPa runs exactly what `--pressure` runs.
_FLAG_UNITS = {
    "kPa": (kpa_to_pa, pa_to_kpa),
    "mm": (mm_to_m, m_to_mm),
    "deg": (deg_to_rad, rad_to_deg),
    "Hz": (float, float),
}


def to_si(value: float, display_unit: str) -> float:
    """SI value of `value` given in a CLI flag's display unit (kPa, mm, deg, Hz)."""
    return _FLAG_UNITS[display_unit][0](value)


def from_si(value: float, display_unit: str) -> float:
    """`value` (SI) in a CLI flag's display unit (kPa, mm, deg, Hz)."""
    return _FLAG_UNITS[display_unit][1](value)
