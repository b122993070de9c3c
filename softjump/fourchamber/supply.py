"""Chamber pressures of one actuator: the line's response (seed 001 §4.3) and mode hysteresis.

Each chamber's line pressure follows its command through `softjump.pneumatics` (first-order lag
reaching 95 % in the measured 195 ms). The pressure the structure "feels" then passes a play
operator whose half-width depends on how the chamber is loaded: a chamber inflated alone shows
the seed's ~3 % single-chamber loop, one inflated with its neighbour the ~5 % dual-chamber loop
(seed §4.3, Fig. 15). The half-width of chamber i blends the two by the share of its pressure
that the superposition (`analytic.decompose`) assigns to dual terms. Either part switches off.
"""

from __future__ import annotations

import numpy as np

from softjump import pneumatics, validation
from softjump.fourchamber import analytic
from softjump.fourchamber.params import DEFAULT, ActuatorParams

# A line this close to its command is at it (1e-6 of the 100 kPa supply; not a physical
# constant): it is set to the command, and from then on, while the command stays, the felt
# pressures are a fixed point of `step`, which returns them without recomputing.
SETTLED_PA = 0.1


class ChamberSupply:
    """Four chamber lines of one actuator: `step(command_pa, dt_s)` returns the felt pressures."""

    def __init__(
        self, params: ActuatorParams = DEFAULT, dynamics: bool = True, hysteresis: bool = True
    ):
        self.params = params
        self.hysteresis = hysteresis
        self.line = pneumatics.PneumaticSupply(params.supply(dynamics=dynamics), n_chambers=4)
        self.felt_pressure_pa = np.zeros(4)
        self._single_pa = params.hysteresis_half_width_pa("single")
        self._dual_pa = params.hysteresis_half_width_pa("dual")
        self.settled_on: np.ndarray | None = None  # the command the lines have settled at

    def reset(self, pressure_pa: float | np.ndarray = 0.0) -> None:
        self.line.reset(pressure_pa)
        self.felt_pressure_pa[:] = self.line.pressure_pa
        self.settled_on = None

    @property
    def line_pressure_pa(self) -> np.ndarray:
        return self.line.pressure_pa

    def half_widths_pa(self, pressure_pa: np.ndarray) -> np.ndarray:
        """Play half-width of each chamber for the current line pressures (Pa)."""
        dual_share = np.zeros(4)
        for term in analytic._peel(np.clip(pressure_pa, 0.0, self.params.max_pressure_pa)):
            if len(term.chambers) == 2:
                for c in term.chambers:
                    dual_share[c - 1] += term.pressure_pa
        share = np.divide(dual_share, pressure_pa, out=np.zeros(4), where=pressure_pa > 0)
        return self._single_pa + np.clip(share, 0.0, 1.0) * (self._dual_pa - self._single_pa)

    def step(self, command_pa, dt_s: float) -> np.ndarray:
        """Advance by dt_s toward `command_pa` (4 gauge pressures, Pa); return felt pressures."""
        command = analytic.check_pressures(command_pa, self.params.max_pressure_pa)
        validation.positive("dt_s", dt_s, "s")
        if self.settled_on is not None and np.array_equal(command, self.settled_on):
            return self.felt_pressure_pa.copy()
        self.settled_on = None
        line = self.line.step(command, dt_s)  # hysteresis_pa = 0: the line pressure itself
        if np.max(np.abs(line - command)) <= SETTLED_PA:
            self.line.pressure_pa = line = command.copy()
            self.settled_on = command.copy()
        if not self.hysteresis:
            self.felt_pressure_pa = np.array(line)
            return self.felt_pressure_pa.copy()
        widths = self.half_widths_pa(line)
        # pneumatics.play_operator with a half-width per chamber (the same clip, vectorised).
        felt = np.clip(self.felt_pressure_pa, line - widths, line + widths)
        self.felt_pressure_pa = np.clip(felt, 0.0, None)
        return self.felt_pressure_pa.copy()
