"""A converged 3D equilibrium and the error raised when Newton does not reach one."""

from __future__ import annotations

import dataclasses

from softjump.validation import InputError


class ConvergenceError(InputError):
    """Newton did not converge; carries the control and its value."""


@dataclasses.dataclass
class State:
    """One converged equilibrium."""

    pressure_pa: float
    volume_m3: float
    control: float
    iterations: int
    scalars: tuple[float, ...] = ()
