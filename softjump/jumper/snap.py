"""The jumper's one snap path: inflation -> snap at p_c -> latch release with U_t (seed 000 §2.2).

Every run of the jumper (`simulate_jump`, the designs, the dm_control tasks, videos, recordings)
steps MuJoCo through `advance`, which checks the chamber pressure every `CHECK_S` and releases
the latch the first time it reaches p_c, loading the bar's spring with U_t = U_s + c p_i V_1
(Eq. 4) for the supply pressure commanded at that moment. `settle` is the common start: the
robot latched at zero pressure, resting on its support.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco

from softjump.jumper import model as model_lib
from softjump.jumper.analytic import EnergyBudget, SnapModel
from softjump.jumper.params import JumperParams

CHECK_S = 1.0e-4  # s: the chamber pressure is compared with p_c this often (0.1 ms)
SETTLE_S = 0.01  # s: latched, unpressurised settling on the support before inflation
# The chamber counts as at p_c within this fraction of it: the first-order line approaches a
# preset p_i = p_c only asymptotically (1e-4 is reached after 9.2 time constants, 46 ms).
SNAP_RTOL = 1.0e-4
# `advance` steps the rest of a call in one mj_step(m, d, n) where every check left is a no-op
# (snapped, or `Latch.cannot_fire`): the same steps. False: a check every CHECK_S (reference).
FAST_FORWARD = True


@dataclasses.dataclass
class Latch:
    """The shell's state: latched until the chamber reaches p_c, then snapped with a budget."""

    snap: SnapModel
    params: JumperParams
    mode: str = "preset"  # "preset" (pulse system) or "quasi_static" (syringe)
    budget: EnergyBudget | None = None  # set when the shell snaps
    snap_time_s: float | None = None  # data.time of the snap
    snap_chamber_pa: float | None = None  # chamber pressure (the line's activation) at the snap
    snap_bar_angle_rad: float | None = None  # the bar's angle at the snap (latched: theta_1)

    @property
    def snapped(self) -> bool:
        return self.budget is not None

    def reset(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Re-arm: the energy sits in the shell, the spring is unloaded, the bar latched."""
        model_lib.reset_latch(model, data)
        self.budget = None
        self.snap_time_s = self.snap_chamber_pa = self.snap_bar_angle_rad = None

    def cannot_fire(self, model: mujoco.MjModel, data: mujoco.MjData) -> bool:
        """True where no later check under the present command can snap the shell: the
        line's activation (MuJoCo's exact first-order filter, a convex step toward the command
        each step) and the command are both below the threshold, with a 1e-6 margin for
        rounding (the commanded supply is held between calls: the tasks set it before each)."""
        if self.snapped or int(model.actuator_dyntype[0]) != mujoco.mjtDyn.mjDYN_FILTEREXACT:
            return False
        below = self.snap.snap_pressure_pa * (1.0 - SNAP_RTOL) * (1.0 - 1.0e-6)
        return float(data.act[0]) < below and float(data.ctrl[0]) < below

    def fire_if_ready(self, model: mujoco.MjModel, data: mujoco.MjData) -> bool:
        """Snap now if the chamber has reached p_c; True if it snapped on this call."""
        if self.snapped or float(data.act[0]) < self.snap.snap_pressure_pa * (1.0 - SNAP_RTOL):
            return False
        if self.mode == "quasi_static":
            budget = self.snap.energy("quasi_static", None, self.params)
        else:  # U_a from the supply's preset pressure (seed 000 §3.2), never below p_c
            supply_pa = max(float(data.ctrl[0]), self.snap.snap_pressure_pa)
            budget = self.snap.energy("preset", supply_pa, self.params)
        self.snap_chamber_pa = float(data.act[0])
        self.snap_bar_angle_rad = float(data.qpos[model.joint("bar_hinge").qposadr[0]])
        model_lib.release_latch(model, data, budget.total_energy_j, self.snap)
        self.budget = budget
        self.snap_time_s = float(data.time)
        return True


def check_steps(model: mujoco.MjModel) -> int:
    """Physics steps between two pressure checks."""
    return max(1, round(CHECK_S / model.opt.timestep))


def advance(model: mujoco.MjModel, data: mujoco.MjData, latch: Latch, nstep: int) -> None:
    """Step `nstep` physics steps, releasing the latch at the first check where p >= p_c.

    Checks fall on multiples of `check_steps` counted from data.time = 0, so the snap happens at
    the same instant however a run splits its steps (a task's control steps, a jump's chunks).
    """
    every = check_steps(model)
    done = 0
    while done < nstep:
        if not latch.snapped:
            latch.fire_if_ready(model, data)
        if FAST_FORWARD and (latch.snapped or latch.cannot_fire(model, data)):
            # Every check left would be a no-op: step the rest in one call (the same steps).
            mujoco.mj_step(model, data, nstep=nstep - done)
            return
        phase = round(data.time / model.opt.timestep) % every
        n = min(every - phase, nstep - done)
        mujoco.mj_step(model, data, nstep=n)
        done += n
    if not latch.snapped:
        latch.fire_if_ready(model, data)


def settle(model: mujoco.MjModel, data: mujoco.MjData, latch: Latch) -> None:
    """Latched and unpressurised, let the robot come to rest on its support for SETTLE_S."""
    latch.reset(model, data)
    data.ctrl[0] = 0.0
    data.act[0] = 0.0
    mujoco.mj_step(model, data, nstep=max(1, math.ceil(SETTLE_S / model.opt.timestep)))
    data.qvel[:] = 0.0
    mujoco.mj_forward(model, data)
