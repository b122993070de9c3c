"""Checks on user input that raise one error type naming the bad value (the CLI exits 2 on it)."""

from __future__ import annotations

import math

import numpy as np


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


def task_kwargs(task: str, time_limit, random, environment_kwargs, **flags) -> None:
    """Check a dm_control task factory's common keyword arguments (and its boolean `flags`).

    InputError naming the task, the argument and its value: `time_limit` a finite number > 0
    (s), `random` None, an integer seed in [0, 2**32) or a numpy RandomState,
    `environment_kwargs` None or a dict, each flag True or False.
    """
    if isinstance(time_limit, bool) or not isinstance(time_limit, (int, float, np.number)):
        raise InputError(f"{task}: time_limit must be a number (s), got {time_limit!r}")
    positive(f"{task}: time_limit", time_limit, "s")
    seed = isinstance(random, (int, np.integer)) and not isinstance(random, bool)
    if not (random is None or isinstance(random, np.random.RandomState) or seed):
        raise InputError(
            f"{task}: random must be None, an integer seed or a numpy RandomState, got {random!r}"
        )
    if seed and not 0 <= random < 2**32:
        raise InputError(f"{task}: random seed must be in [0, 2**32), got {random!r}")
    if environment_kwargs is not None and not isinstance(environment_kwargs, dict):
        raise InputError(
            f"{task}: environment_kwargs must be a dict or None, got {environment_kwargs!r}"
        )
    for name, value in flags.items():
        if not isinstance(value, (bool, np.bool_)):
            raise InputError(f"{task}: {name} must be True or False, got {value!r}")


def _in(unit: str) -> str:
    return f" (in {unit})" if unit else ""
