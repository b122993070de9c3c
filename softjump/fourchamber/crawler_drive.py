"""The crawler's pneumatics: four pressure lines and two vacuum lines into MuJoCo controls.

Line i feeds the chamber at its place in both actuators (`crawler_model` module docstring):
front chambers 1-4, rear chambers 2, 1, 4, 3. Step 2 of the seed's gait inflates lines 1+2
(`line_pressures_pa`), with the side pair added when steering (seed 001 §5.2 step 6).
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from softjump import pneumatics, validation
from softjump.fourchamber import finger
from softjump.fourchamber.crawler_model import LINES, REAR_CHAMBER_OF_LINE, SIDES, STEER_CHOICES
from softjump.fourchamber.crawler_params import DEFAULT_CRAWLER, CrawlerParams
from softjump.fourchamber.params import DEFAULT, ActuatorParams

# Action layout of the crawler: four line pressures (Pa), then front and rear vacuum (Pa).
ACTION_NAMES = ("line_1_pa", "line_2_pa", "line_3_pa", "line_4_pa", "front_vacuum_pa",
                "rear_vacuum_pa")  # fmt: skip


class CrawlerDrive:
    """Line pressures and vacuums from commands through the pneumatics, then MuJoCo controls.

    Pressure lines follow the seed's dynamics (195 ms response, dual-chamber hysteresis of
    seed 001 §4.3: the lines feed chamber pairs); vacuum lines a first-order lag. Both switchable
    off (`dynamics=False`, `hysteresis=False`). `native` (default `NATIVE`): the step in C where
    the kernel builds (`softjump.fourchamber.native`), bit for bit this Python reference.
    """

    NATIVE = True

    def __init__(
        self,
        mjmodel: mujoco.MjModel,
        params: CrawlerParams = DEFAULT_CRAWLER,
        actuator: ActuatorParams = DEFAULT,
        mechanics: finger.FingerMechanics | None = None,
        dynamics: bool = True,
        hysteresis: bool = True,
    ):
        self.params = params
        self.actuator = actuator
        self.mechanics = mechanics or finger.FingerMechanics.load(actuator)
        line = actuator.supply(hysteresis=hysteresis, dynamics=dynamics)
        half_width = actuator.hysteresis_half_width_pa("dual") if hysteresis else 0.0
        self.lines = pneumatics.PneumaticSupply(
            dataclasses.replace(line, hysteresis_pa=half_width), LINES
        )
        tau_vac = (
            pneumatics.time_constant_for_response(params.vacuum_response_time_s)
            if dynamics
            else 0.0
        )
        self.vacuum = pneumatics.PneumaticSupply(pneumatics.SupplyParams(tau_vac), 2)
        self._bend_ids = {
            side: [mjmodel.actuator(f"{side}_bend_{axis}").id for axis in "xy"] for side in SIDES
        }
        self._suction_ids = [mjmodel.actuator(f"{side}_suction").id for side in SIDES]
        self.mjmodel = mjmodel
        self.native = self.NATIVE
        self._kernel_for: tuple | None = None  # (data, kernel or None)
        # Each cup's friction follows the vacuum it feels: the released cup's at none, the held
        # cup's at full vacuum (CrawlerParams.vented_cup_friction).
        self._pad_ids = [mjmodel.geom(f"{side}_cup_pad").id for side in SIDES]
        self._set_cup_friction(self.vacuum.felt_pressure_pa)

    def reset(self) -> None:
        self.lines.reset(0.0)
        self.vacuum.reset(0.0)
        self._set_cup_friction(self.vacuum.felt_pressure_pa)

    def check_action(self, action) -> np.ndarray:
        """Six finite commands: 4 line pressures in [0, max] Pa, 2 vacuums in [0, max] Pa."""
        values = np.asarray(action, dtype=float).ravel()
        if values.shape != (len(ACTION_NAMES),):
            raise validation.InputError(
                f"crawler action needs {len(ACTION_NAMES)} values {ACTION_NAMES}, got {action!r}"
            )
        for name, value in zip(ACTION_NAMES, values, strict=True):
            limit = (
                self.actuator.max_pressure_pa
                if name.startswith("line")
                else self.params.max_vacuum_pa
            )
            validation.pressure_pa(value, limit, name=name)
        return values

    def chamber_pressures_pa(self) -> dict[str, np.ndarray]:
        """The pressures the two actuators' chambers 1-4 feel now (Pa)."""
        felt = self.lines.felt_pressure_pa
        rear = np.zeros(LINES)
        rear[list(REAR_CHAMBER_OF_LINE)] = felt
        return {"front": felt.copy(), "rear": rear}

    def step(self, action, dt_s: float, data: mujoco.MjData) -> None:
        """Advance the lines by dt_s toward `action` and write the controls into `data`."""
        if not (self.native and self._native_step(action, dt_s, data)):
            values = self.check_action(action)
            self.lines.step(values[:LINES], dt_s)
            self.vacuum.step(values[LINES:], dt_s)
            for side, pressures in self.chamber_pressures_pa().items():
                pressures = np.minimum(pressures, self.actuator.max_pressure_pa)
                data.ctrl[self._bend_ids[side]] = finger.chamber_controls(
                    pressures, self.mechanics, self.actuator
                )
            data.ctrl[self._suction_ids] = self.vacuum.felt_pressure_pa
        self._set_cup_friction(data.ctrl[self._suction_ids])  # the felt vacuums, either path

    def _set_cup_friction(self, felt_vacuum_pa) -> None:
        self.mjmodel.geom_friction[self._pad_ids, 0] = self.cup_friction(felt_vacuum_pa)

    def cup_friction(self, felt_vacuum_pa) -> np.ndarray:
        """Sliding friction of each cup on the floor at the vacuum it feels (Pa)."""
        held = np.asarray(felt_vacuum_pa, dtype=float) / self.params.max_vacuum_pa
        held = np.minimum(np.maximum(held, 0.0), 1.0)  # np.clip's values, without its wrapper
        released = self.params.vented_cup_friction
        return released + (self.params.friction - released) * held

    def _native_step(self, action, dt_s: float, data: mujoco.MjData) -> bool:
        """`step` in C; False where there is no kernel or an input is out of range (nothing
        changed: the Python path runs and raises)."""
        if self._kernel_for is None or self._kernel_for[0] is not data:
            from softjump.fourchamber import native

            self._kernel_for = (data, native.crawler_kernel(self, self.mjmodel, data))
        kernel = self._kernel_for[1]
        values = np.asarray(action, dtype=float).ravel()
        if kernel is None or values.shape != (len(ACTION_NAMES),):
            return False
        if not (math.isfinite(dt_s) and dt_s > 0.0):
            return False
        return kernel.step(values, float(dt_s))


def line_pressures_pa(
    arch_pressure_pa: float, steer: str | None = None, steer_fraction: float = 0.5
) -> np.ndarray:
    """Step-2 line pressures: pair 1+2 at p, or with steering the seed's side pair added."""
    p = validation.pressure_pa(arch_pressure_pa, DEFAULT.max_pressure_pa, name="arch pressure")
    s = validation.in_range("steer fraction", steer_fraction, 0.0, 1.0)
    if steer is None:
        return np.array([p, p, 0.0, 0.0])
    if steer == "left":  # chambers 1 and 4 (seed 001 §5.2 step 6)
        return np.array([p, p * (1.0 - s), 0.0, p * s])
    if steer == "right":  # chambers 2 and 3
        return np.array([p * (1.0 - s), p, p * s, 0.0])
    raise validation.InputError(f"steer must be one of {STEER_CHOICES} or None, got {steer!r}")
