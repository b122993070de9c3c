"""The latched phase every jump of one scene shares: settling and inflation, stepped once.

Before the snap the supply pressure does not act on the bodies: the supply actuator has zero
gain and bias and only carries the line's activation (`act`, MuJoCo's exact first-order
filter). So the bodies follow the same trajectory under every supply pressure until the snap,
and only `act` and `ctrl` differ. `PreSnap` steps that trajectory once per scene (latched,
ctrl = act = 0) and keeps its integration state (`mj_getState(mjSTATE_INTEGRATION)`) at every
0.1 ms check, extended on demand; the activation under a command comes from a one-actuator
model stepping the same filter. A jump then restores the state at its snap check, with its
own activation and command, instead of stepping there: the same numbers
(tests/test_jumper_fast_forward.py; `simulate.PRESNAP = False` steps through, the reference).
"""

from __future__ import annotations

import collections
import threading

import mujoco
import numpy as np

from softjump.jumper import snap as snap_lib

_STATE = mujoco.mjtState.mjSTATE_INTEGRATION
_lock = threading.Lock()


def usable(model: mujoco.MjModel) -> bool:
    """True where the supply actuator cannot act on the bodies (zero gain and bias, a fixed
    gain, no bias law) and its activation is MuJoCo's exact filter: the shared phase holds."""
    return bool(
        model.nu == 1
        and model.na == 1
        and model.actuator_dyntype[0] == mujoco.mjtDyn.mjDYN_FILTEREXACT
        and model.actuator_gaintype[0] == mujoco.mjtGain.mjGAIN_FIXED
        and model.actuator_biastype[0] == mujoco.mjtBias.mjBIAS_NONE
        and not np.any(model.actuator_gainprm[0])
        and not np.any(model.actuator_biasprm[0])
        and model.opt.integrator != mujoco.mjtIntegrator.mjINT_RK4
    )


class PreSnap:
    """The settled, latched trajectory of one scene at one start, shared by its jumps."""

    def __init__(self, model: mujoco.MjModel, start_x_m: float, latch: snap_lib.Latch):
        self.model = model  # a copy of its own, timestep set as the jumps set theirs
        self.data = mujoco.MjData(model)
        mujoco.mj_resetDataKeyframe(model, self.data, model.key("home").id)
        self.data.qpos[0] = start_x_m
        snap_lib.settle(model, self.data, latch)
        self.chunk = snap_lib.check_steps(model)
        self._states = [self._state()]
        self._extend = threading.Lock()
        self._line = _line_model(model)

    def _state(self) -> np.ndarray:
        state = np.empty(mujoco.mj_stateSize(self.model, _STATE))
        mujoco.mj_getState(self.model, self.data, state, _STATE)
        return state

    def restore(self, model: mujoco.MjModel, data: mujoco.MjData, check: int) -> None:
        """Put `data` in the shared trajectory's state at check `check` (0: just settled)."""
        while True:  # one check at a time: a run needing an earlier check waits for one only
            with self._extend:
                if check < len(self._states):
                    state = self._states[check]
                    break
                mujoco.mj_step(self.model, self.data, self.chunk)
                self._states.append(self._state())
        mujoco.mj_setState(model, data, state, _STATE)

    def snap_check(self, command_pa: float, threshold_pa: float, checks: int):
        """(first check whose activation under `command_pa` reaches `threshold_pa`, that
        activation), or None within `checks` checks after the first."""
        line = mujoco.MjData(self._line)
        line.ctrl[0] = command_pa
        for check in range(checks + 1):
            if not float(line.act[0]) < threshold_pa:
                return check, float(line.act[0])
            mujoco.mj_step(self._line, line, self.chunk)
        return None


def _line_model(model: mujoco.MjModel) -> mujoco.MjModel:
    """One body on a slide joint driven by a copy of the supply actuator: its `act` is the
    jump's line activation, step for step (MuJoCo's own filter code)."""
    lo, hi = (float(v) for v in model.actuator_ctrlrange[0])
    alo, ahi = (float(v) for v in model.actuator_actrange[0])
    integrator = {
        mujoco.mjtIntegrator.mjINT_EULER: "Euler",
        mujoco.mjtIntegrator.mjINT_IMPLICIT: "implicit",
        mujoco.mjtIntegrator.mjINT_IMPLICITFAST: "implicitfast",
    }[mujoco.mjtIntegrator(model.opt.integrator)]
    xml = f"""<mujoco>
  <option timestep="{float(model.opt.timestep)!r}" integrator="{integrator}" gravity="0 0 0"/>
  <worldbody><body><joint name="j" type="slide"/><geom size="0.01" mass="1"/></body></worldbody>
  <actuator>
    <general joint="j" dyntype="filterexact" dynprm="{float(model.actuator_dynprm[0][0])!r}"
      gainprm="0" biasprm="0 0 0" ctrllimited="{str(bool(model.actuator_ctrllimited[0])).lower()}"
      ctrlrange="{lo!r} {hi!r}" actlimited="{str(bool(model.actuator_actlimited[0])).lower()}"
      actrange="{alo!r} {ahi!r}" actearly="{str(bool(model.actuator_actearly[0])).lower()}"/>
  </actuator>
</mujoco>"""
    return mujoco.MjModel.from_xml_string(xml)


_shared: collections.OrderedDict[tuple, PreSnap] = collections.OrderedDict()
_KEEP = 4  # scenes kept: each holds a model copy (~12 MB with the meshes)


def shared(key: tuple, model: mujoco.MjModel, start_x_m: float, snap, params) -> PreSnap:
    """The PreSnap of `key` (scene, parameters, timestep, start), built once: a copy of
    `model` (fresh, timestep set, not yet stepped), settled latched at `start_x_m`."""
    with _lock:
        found = _shared.get(key)
        if found is None:
            found = _shared[key] = PreSnap(
                model.__copy__(), start_x_m, snap_lib.Latch(snap, params)
            )
            while len(_shared) > _KEEP:
                _shared.popitem(last=False)
        _shared.move_to_end(key)
        return found
