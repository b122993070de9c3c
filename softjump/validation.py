"""Checks on user input that raise one error type naming the bad value (the CLI exits 2 on it)."""

from __future__ import annotations

import math


class InputError(ValueError):
    """Bad input from a user: the message names the value and what was expected."""


def finite(name: str, value: float, unit: str = "") -> float:
    """`value` as a float, or InputError if it is not a finite number."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number{_in(unit)}, got {value!r}") from None
    if not math.isfinite(number):
        raise InputError(f"{name} must be finite{_in(unit)}, got {value!r}")
    return number


def in_range(name: str, value: float, low: float, high: float, unit: str = "") -> float:
    """`value` if low <= value <= high, else InputError quoting the value and the range."""
    number = finite(name, value, unit)
    if not low <= number <= high:
        raise InputError(f"{name} must be in [{low:g}, {high:g}]{_in(unit)}, got {value!r}")
    return number


def non_negative(name: str, value: float, unit: str = "") -> float:
    number = finite(name, value, unit)
    if number < 0.0:
        raise InputError(f"{name} must be >= 0{_in(unit)}, got {value!r}")
    return number


def positive(name: str, value: float, unit: str = "") -> float:
    number = finite(name, value, unit)
    if number <= 0.0:
        raise InputError(f"{name} must be > 0{_in(unit)}, got {value!r}")
    return number


def pressure_pa(value: float, max_pa: float, name: str = "pressure") -> float:
    """A gauge pressure in Pa: finite, >= 0 and <= max_pa (the supported supply range)."""
    number = non_negative(name, value, "Pa")
    if number > max_pa:
        raise InputError(f"{name} must be <= {max_pa:g} Pa (supported supply range), got {value!r}")
    return number


def _in(unit: str) -> str:
    return f" (in {unit})" if unit else ""
