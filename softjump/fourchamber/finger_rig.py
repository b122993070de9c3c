"""The finger rig: one free finger's settled bend, step response and hysteresis loop, simulated."""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from softjump.constants import GRAVITY_M_PER_S2
from softjump.fourchamber import analytic, finger, finger_model
from softjump.fourchamber.params import DEFAULT, ActuatorParams
from softjump.fourchamber.supply import ChamberSupply
from softjump.validation import InputError

CONTROL_DT_S = 0.005  # s: pneumatic update period (the line's time constant is 65 ms)


@dataclasses.dataclass
class Finger:
    """A compiled hanging finger (models/fourchamber/finger.xml's spec) with its handles."""

    params: ActuatorParams = DEFAULT
    calibration: object = None

    def __post_init__(self) -> None:
        spec, self.handles, self.mechanics = finger_model.finger_spec(self.params, self.calibration)
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        self.drive = finger.FingerDrive(self.model, self.handles, self.mechanics, self.params)

    def run(
        self,
        command_pa,
        seconds: float,
        gravity: bool = False,
        supply: ChamberSupply | None = None,
        reset: bool = True,
        tip_moment_nm=None,
    ) -> analytic.Bend:
        """Drive the chambers with `command_pa` for `seconds`; the bend at the end.

        Without `supply` the pressures act at once (static check); with one they follow it.
        `tip_moment_nm` (3,) is an external couple on the tip body, N m, in the finger's base
        frame (a pure moment: every unit carries it).
        """
        m, d = self.model, self.data
        m.opt.gravity[:] = (0.0, 0.0, -GRAVITY_M_PER_S2) if gravity else (0.0, 0.0, 0.0)
        if reset:
            mujoco.mj_resetData(m, d)
            self.drive.reset()
        tip = m.body(self.handles.tip_body).id
        d.xfrc_applied[tip] = 0.0
        if tip_moment_nm is not None:
            mujoco.mj_kinematics(m, d)
            base = d.xmat[m.body(self.handles.base_body).id].reshape(3, 3)
            d.xfrc_applied[tip, 3:] = base @ np.asarray(tip_moment_nm, dtype=float)
        n_sub = max(1, round(CONTROL_DT_S / m.opt.timestep))
        felt = analytic.check_pressures(command_pa, self.params.max_pressure_pa)
        for _ in range(max(1, round(seconds / CONTROL_DT_S))):
            if supply is not None:
                felt = supply.step(command_pa, CONTROL_DT_S)
            self.drive.apply(m, d, felt)
            mujoco.mj_step(m, d, n_sub)
        return finger.bend_of(m, d, self.handles)


def settled_bend(
    pressures_pa, params: ActuatorParams = DEFAULT, gravity: bool = False, seconds: float = 1.5
) -> analytic.Bend:
    """The free finger's bend after settling under constant pressures (weightless by default,
    seed §3 assumption 2; with gravity it hangs from its mount)."""
    return Finger(params).run(pressures_pa, seconds, gravity=gravity)


def hysteresis_loop(
    mode: str,
    params: ActuatorParams = DEFAULT,
    step_pa: float = 20.0e3,
    dwell_s: float = 0.5,
    calibration=None,
) -> dict[str, np.ndarray]:
    """Seed §4.3 protocol in simulation: 0 -> 100 -> 0 kPa in 20 kPa steps every 0.5 s.

    Returns pressures and the simulated bend angles on inflation and deflation, and the loop
    width (deflation - inflation) / max angle at each pressure.
    """
    rig = Finger(params, calibration)
    supply = ChamberSupply(params)
    levels = np.arange(0.0, params.max_pressure_pa + 1.0, step_pa)
    chambers = [1, 1, 0, 0] if mode == "dual" else [1, 0, 0, 0]
    angles = []
    sequence = list(levels) + list(levels[-2::-1])
    for i, level in enumerate(sequence):
        bend = rig.run(np.array(chambers) * level, dwell_s, supply=supply, reset=i == 0)
        angles.append(bend.angle_rad)
    up = np.array(angles[: len(levels)])
    down = np.array(angles[len(levels) - 1 :][::-1])
    return {
        "pressure_pa": levels,
        "inflation_angle_rad": up,
        "deflation_angle_rad": down,
        "width": (down - up) / up.max(),
    }


def response_time_s(pressure_pa: float, params: ActuatorParams = DEFAULT, fraction: float = 0.95):
    """Time for a chamber line to reach `fraction` of a step to `pressure_pa` (seed §4.3)."""
    supply = ChamberSupply(params, hysteresis=False)
    dt, t = 1.0e-4, 0.0
    while supply.step([pressure_pa, 0, 0, 0], dt)[0] < fraction * pressure_pa:
        t += dt
        if t > 60.0:
            raise InputError(f"the line never reaches {fraction!r} of {pressure_pa!r} Pa in 60 s")
    return t + dt


def bend_report(pressures_pa, simulate: bool = True, params: ActuatorParams = DEFAULT) -> dict:
    """`softjump fourchamber bend --json`: the superposition model's bend and its terms, the
    moment balance where the unit curves are the FEM's, and the simulated bend (free, hanging)."""
    from softjump.fourchamber.finger import FingerMechanics

    p = [float(x) for x in pressures_pa]
    mech = FingerMechanics.load(params)
    ref = analytic.bend_from_pressures(p, params, mech.curves)
    result: dict = {
        "pressures_pa": p,
        "curves_source": mech.source,
        "model": {"direction_rad": ref.direction_rad, "angle_rad": ref.angle_rad},
        "terms": [
            {
                "chambers": list(t.chambers),
                "pressure_pa": t.pressure_pa,
                "direction_rad": t.direction_rad,
            }
            for t in analytic.decompose(p)
        ],
    }
    if mech.source != "analytic":  # the unit curves came from the FEM: show the balance too
        balance = analytic.bend_from_pressures(p)
        result["moment_balance"] = {
            "direction_rad": balance.direction_rad, "angle_rad": balance.angle_rad,
        }  # fmt: skip
    if simulate:
        free = settled_bend(p, params)
        hanging = settled_bend(p, params, gravity=True)
        result["simulation"] = {"direction_rad": free.direction_rad, "angle_rad": free.angle_rad}
        result["simulation_hanging"] = {
            "direction_rad": hanging.direction_rad, "angle_rad": hanging.angle_rad,
        }  # fmt: skip
        result["angle_error_rel"] = (
            (free.angle_rad - ref.angle_rad) / ref.angle_rad if ref.angle_rad else 0.0
        )
    return result
