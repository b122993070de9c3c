"""Pneumatic supply dynamics shared by every robot: first-order response, flow limit, hysteresis.

A chamber's gauge pressure p follows its command u as dp/dt = clip((u - p)/tau, -r, r): a
first-order lag with time constant tau (valve and line) whose rate is capped at r (the supply's
flow limit). Hysteresis is a play operator of half-width h*u_max on the pressure the structure
sees, the usual rate-independent model of elastomer loading/unloading loops.
`isothermal_fill_step` is the air-mass form of the flow limit for a volume that changes (a
chamber that bends): the line's standard-air flow is capped, not the pressure rate.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from softjump import validation
from softjump.constants import ATMOSPHERIC_PRESSURE_PA


@dataclasses.dataclass(frozen=True)
class SupplyParams:
    """Dynamics of one pressure line.

    Attributes:
      time_constant_s: first-order time constant of the line (s); 0 means ideal (p = u).
      max_rate_pa_per_s: flow limit as a pressure rate (Pa/s); inf means none.
      hysteresis_pa: half-width of the play operator (Pa); 0 switches hysteresis off.
    """

    time_constant_s: float = 0.0
    max_rate_pa_per_s: float = math.inf
    hysteresis_pa: float = 0.0

    def __post_init__(self) -> None:
        validation.non_negative("time_constant_s", self.time_constant_s, "s")
        if not self.max_rate_pa_per_s > 0.0:
            raise validation.InputError(
                f"max_rate_pa_per_s must be > 0 Pa/s, got {self.max_rate_pa_per_s!r}"
            )
        validation.non_negative("hysteresis_pa", self.hysteresis_pa, "Pa")


def time_constant_for_response(response_time_s: float, settle_fraction: float = 0.95) -> float:
    """Time constant of a first-order lag that reaches `settle_fraction` in `response_time_s`."""
    return response_time_s / -math.log(1.0 - settle_fraction)


class PneumaticSupply:
    """Pressures of n chambers driven by commands through `SupplyParams` (vectorised)."""

    def __init__(self, params: SupplyParams, n_chambers: int = 1):
        self.params = params
        self.pressure_pa = np.zeros(n_chambers)
        self.felt_pressure_pa = np.zeros(n_chambers)
        self._decay_dt_s, self._decay = math.nan, math.nan  # exp(-dt / tau) of the last dt

    def reset(self, pressure_pa: float | np.ndarray = 0.0) -> None:
        self.pressure_pa[:] = pressure_pa
        self.felt_pressure_pa[:] = pressure_pa

    def step(self, command_pa: np.ndarray | float, dt_s: float) -> np.ndarray:
        """Advance by dt_s toward `command_pa`; return the pressure the structure feels (Pa)."""
        command = np.asarray(command_pa, dtype=float)
        if command.shape != self.pressure_pa.shape:
            command = np.broadcast_to(command, self.pressure_pa.shape)
        # min >= 0 fails for a NaN as for a negative command, max for an infinite one.
        if not (command.min() >= 0.0 and math.isfinite(command.max())):
            raise validation.InputError(
                f"pressure commands must be finite and >= 0 Pa, got {command!r}"
            )
        p = self.params
        if p.time_constant_s == 0.0:
            rate = (command - self.pressure_pa) / dt_s
        else:
            # Exact first-order step, then the flow cap on the resulting rate.
            if dt_s != self._decay_dt_s:
                self._decay_dt_s, self._decay = dt_s, math.exp(-dt_s / p.time_constant_s)
            target = command + (self.pressure_pa - command) * self._decay
            rate = (target - self.pressure_pa) / dt_s
        if not math.isinf(p.max_rate_pa_per_s):  # clipping to +-inf changes no finite rate
            rate = np.clip(rate, -p.max_rate_pa_per_s, p.max_rate_pa_per_s)
        self.pressure_pa = self.pressure_pa + rate * dt_s
        self.felt_pressure_pa = play_operator(
            self.felt_pressure_pa, self.pressure_pa, p.hysteresis_pa
        )
        return self.felt_pressure_pa


def play_operator(previous: np.ndarray, value: np.ndarray, half_width: float) -> np.ndarray:
    """Backlash (play) hysteresis: the output moves only once `value` leaves a band around it."""
    if half_width == 0.0:
        return np.array(value, dtype=float)
    return np.clip(previous, value - half_width, value + half_width)


def isothermal_fill_step(
    pressure_pa: np.ndarray,
    target_pa: np.ndarray,
    volume_m3: np.ndarray,
    new_volume_m3: np.ndarray,
    max_flow_m3_per_s: float | np.ndarray,
    dt_s: float,
    atmospheric_pressure_pa: float = ATMOSPHERIC_PRESSURE_PA,
) -> np.ndarray:
    """Gauge pressure of a gas volume after dt_s, fed through a flow limit (isothermal, ideal gas).

    `max_flow_m3_per_s` may be one limit or one per volume (an orifice's, set by its drop).

    The air held, as a standard-air volume N = (p + p0) V / p0, changes only by the line's flow q
    (standard m^3/s): N' = N + q dt, so a volume changing from V to V' (a chamber that bends or
    balloons) compresses or expands its air. The line delivers the flow that would bring the
    pressure to `target_pa` at V', capped at |q| <= max_flow (filling and venting alike).
    With V' = V this is dp/dt = clip(., +-p0 Q / V), the constant-volume flow limit.
    """
    validation.positive("dt_s", dt_s, "s")
    limit = np.asarray(max_flow_m3_per_s, dtype=float)
    if not np.all(limit > 0.0):
        raise validation.InputError(f"max_flow_m3_per_s must be > 0, got {max_flow_m3_per_s!r}")
    p0 = atmospheric_pressure_pa
    volume = np.asarray(volume_m3, dtype=float)
    new_volume = np.asarray(new_volume_m3, dtype=float)
    if np.any(~(volume > 0.0)) or np.any(~(new_volume > 0.0)):
        raise validation.InputError(
            f"gas volumes must be > 0 m^3, got {volume!r} -> {new_volume!r}"
        )
    held = (np.asarray(pressure_pa, dtype=float) + p0) * volume / p0
    wanted = (np.asarray(target_pa, dtype=float) + p0) * new_volume / p0
    if np.all(np.isinf(limit)):
        return np.broadcast_to(np.asarray(target_pa, dtype=float), held.shape).copy()
    flow = np.clip((wanted - held) / dt_s, -limit, limit)
    return (held + flow * dt_s) * p0 / new_volume - p0
