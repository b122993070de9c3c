"""The four-chamber drives' control step in C (`_native/drive.c`): gripper and crawler.

`GripperDrive.apply` (12 chamber supplies with their mode hysteresis, the superposition, the
hinge angles' Newton solve, the secant stiffness) and `CrawlerDrive.step` (4 lines, 2 vacuums,
two actuators' superposition) cost 0.1-0.3 ms of Python per 10 ms control step while the lines
move. The kernel does the same operations in the same order on IEEE doubles, so a rollout is
bit-identical to the Python reference (tests/test_fourchamber_native.py). The drive's state
stays in its Python objects (copied in and out around each call), so `native` can be switched
per call. Built on first use by `softjump.native.build`; None (the Python path) where it cannot
be, or with `SOFTJUMP_NATIVE=0`.
"""

from __future__ import annotations

import ctypes
import math
import pathlib

import mujoco
import numpy as np

from softjump import native
from softjump.fourchamber import analytic, finger

_SOURCE = pathlib.Path(__file__).with_name("_native") / "drive.c"
_I, _D = ctypes.POINTER(ctypes.c_int), ctypes.POINTER(ctypes.c_double)


class _Curves(ctypes.Structure):
    _fields_ = [
        ("n_grid", ctypes.c_int),
        ("grid", _D), ("single", _D), ("dual", _D), ("sec_single", _D), ("sec_dual", _D),
        ("n_units", ctypes.c_double), ("dir_cos", _D), ("dir_sin", _D),
        ("stiffness", ctypes.c_double), ("max_pressure", ctypes.c_double),
    ]  # fmt: skip


class _Line(ctypes.Structure):
    _fields_ = [
        ("tau", ctypes.c_double), ("max_rate", ctypes.c_double), ("half_width", ctypes.c_double),
        ("pressure", _D), ("felt", _D), ("decay_dt", _D), ("decay", _D),
    ]  # fmt: skip


class _Gripper(ctypes.Structure):
    _fields_ = [
        ("c", _Curves),
        ("n_fingers", ctypes.c_int), ("hysteresis", ctypes.c_int),
        ("variable_stiffness", ctypes.c_int), ("n_joints", ctypes.c_int),
        ("settled_pa", ctypes.c_double), ("single_w", ctypes.c_double),
        ("dual_w", ctypes.c_double),
        ("line", _Line), ("felt", _D), ("settled", _I), ("settled_on", _D), ("last", _D),
        ("act", _I), ("jnt", _I),
    ]  # fmt: skip


class _Crawler(ctypes.Structure):
    _fields_ = [
        ("c", _Curves), ("max_vacuum", ctypes.c_double), ("lines", _Line), ("vacuum", _Line),
        ("rear_of_line", _I), ("bend_act", _I), ("suction_act", _I),
    ]  # fmt: skip


def library() -> ctypes.CDLL | None:
    """The compiled kernel, built on first use; None where it cannot be (no C compiler)."""
    lib = native.build(_SOURCE)
    if lib is not None and lib.softjump_gripper_apply.argtypes is None:
        for fn, struct in ((lib.softjump_gripper_apply, _Gripper),
                           (lib.softjump_crawler_step, _Crawler)):  # fmt: skip
            fn.restype = ctypes.c_int
            fn.argtypes = [
                ctypes.POINTER(struct),
                ctypes.c_void_p,
                ctypes.c_void_p,
                _D,
                ctypes.c_double,
            ]
    return lib


class _Arrays:
    """Arrays a kernel struct points into, kept alive with it."""

    def __init__(self):
        self.keep: list[np.ndarray] = []

    def d(self, values) -> tuple[np.ndarray, ctypes._Pointer]:
        a = native.doubles(np.array(values, dtype=float))
        self.keep.append(a)
        return a, a.ctypes.data_as(_D)

    def i(self, values) -> ctypes._Pointer:
        a = native.ints(np.array(values))
        self.keep.append(a)
        return a.ctypes.data_as(_I)


def _curves(arrays: _Arrays, mech: finger.FingerMechanics, actuator) -> _Curves:
    c = _Curves()
    curves = mech.curves
    c.n_grid = len(curves.pressure_pa)
    _, c.grid = arrays.d(curves.pressure_pa)
    _, c.single = arrays.d(curves.single_unit_angle_rad)
    _, c.dual = arrays.d(curves.dual_unit_angle_rad)
    _, c.sec_single = arrays.d(mech.secant_single_nm_per_rad or [0.0])
    _, c.sec_dual = arrays.d(mech.secant_dual_nm_per_rad or [0.0])
    c.n_units = float(curves.n_units)
    # The terms' directions as Python computes them: chambers 1-4 alone, then the pairs
    # (1, 2), (2, 3), (3, 4), (4, 1), indexed by their first chamber.
    directions = [analytic.single_direction_rad(ch) for ch in range(1, 5)]
    directions += [analytic.dual_direction_rad(i % 4 + 1, (i + 1) % 4 + 1) for i in range(4)]
    _, c.dir_cos = arrays.d([math.cos(a) for a in directions])
    _, c.dir_sin = arrays.d([math.sin(a) for a in directions])
    c.stiffness = float(mech.stiffness_nm_per_rad)
    c.max_pressure = float(actuator.max_pressure_pa)
    return c


def _line(arrays: _Arrays, params, n: int, n_decay: int):
    line = _Line()
    line.tau, line.max_rate = params.time_constant_s, params.max_rate_pa_per_s
    line.half_width = params.hysteresis_pa
    pressure, line.pressure = arrays.d(np.zeros(n))
    felt, line.felt = arrays.d(np.zeros(n))
    decay_dt, line.decay_dt = arrays.d(np.zeros(n_decay))
    decay, line.decay = arrays.d(np.zeros(n_decay))
    return line, (pressure, felt, decay_dt, decay)


class GripperKernel:
    """`GripperDrive.apply` past its settled check, for one (model, data) pair."""

    def __init__(self, lib: ctypes.CDLL, drive, m: mujoco.MjModel, d: mujoco.MjData):
        self._fn = lib.softjump_gripper_apply
        self.m, self.d, self.drive = m, d, drive
        self._m_ptr, self._d_ptr = ctypes.c_void_p(m._address), ctypes.c_void_p(d._address)
        arrays = _Arrays()
        n = len(drive.fingers)
        supply, first = drive.supplies[0], drive.fingers[0]
        k = _Gripper()
        k.c = _curves(arrays, drive.mechanics, drive.actuator)
        k.n_fingers, k.hysteresis = n, int(supply.hysteresis)
        k.variable_stiffness = int(first.variable_stiffness)
        k.n_joints = len(first._joints)
        k.settled_pa = _settled_pa()
        k.single_w, k.dual_w = supply._single_pa, supply._dual_pa
        k.line, self._line = _line(arrays, supply.line.params, 4 * n, n)
        self._felt, k.felt = arrays.d(np.zeros(4 * n))
        self._settled = native.ints(np.zeros(n))
        arrays.keep.append(self._settled)
        k.settled = self._settled.ctypes.data_as(_I)
        self._settled_on, k.settled_on = arrays.d(np.zeros(4 * n))
        self._last, k.last = arrays.d(np.zeros(4 * n))
        k.act = arrays.i([a for f in drive.fingers for a in f._actuators])
        k.jnt = arrays.i([j for f in drive.fingers for j in f._joints])
        self._command, self._command_ptr = arrays.d(np.zeros(4 * n))
        self._keep, self._k = arrays.keep, k
        self._kp = ctypes.byref(k)

    def apply(self, command: np.ndarray, dt_s: float) -> bool:
        """One control step (command (n_fingers, 4) Pa); False, with nothing changed, where a
        command is out of range (the Python path then raises)."""
        pressure, line_felt, decay_dt, decay = self._line
        for f, (supply, drive) in enumerate(zip(self.drive.supplies, self.drive.fingers)):
            s = slice(4 * f, 4 * f + 4)
            pressure[s] = supply.line.pressure_pa
            line_felt[s] = supply.line.felt_pressure_pa
            decay_dt[f], decay[f] = supply.line._decay_dt_s, supply.line._decay
            self._felt[s] = supply.felt_pressure_pa
            on = supply.settled_on
            self._settled[f] = on is not None
            if on is not None:
                self._settled_on[s] = on
            self._last[s] = drive._last
        self._command[:] = command.ravel()
        if self._fn(self._kp, self._m_ptr, self._d_ptr, self._command_ptr, dt_s) < 0:
            return False
        for f, (supply, drive) in enumerate(zip(self.drive.supplies, self.drive.fingers)):
            s = slice(4 * f, 4 * f + 4)
            supply.line.pressure_pa = pressure[s].copy()
            supply.line.felt_pressure_pa = line_felt[s].copy()
            supply.line._decay_dt_s, supply.line._decay = float(decay_dt[f]), float(decay[f])
            supply.felt_pressure_pa = self._felt[s].copy()
            supply.settled_on = self._settled_on[s].copy() if self._settled[f] else None
            drive._last = self._last[s].copy()
        return True


class CrawlerKernel:
    """`CrawlerDrive.step` for one (model, data) pair."""

    def __init__(self, lib: ctypes.CDLL, drive, m: mujoco.MjModel, d: mujoco.MjData):
        from softjump.fourchamber.crawler_model import REAR_CHAMBER_OF_LINE, SIDES

        self._fn = lib.softjump_crawler_step
        self.m, self.d, self.drive = m, d, drive
        self._m_ptr, self._d_ptr = ctypes.c_void_p(m._address), ctypes.c_void_p(d._address)
        arrays = _Arrays()
        k = _Crawler()
        k.c = _curves(arrays, drive.mechanics, drive.actuator)
        k.max_vacuum = float(drive.params.max_vacuum_pa)
        k.lines, self._lines = _line(arrays, drive.lines.params, 4, 1)
        k.vacuum, self._vacuum = _line(arrays, drive.vacuum.params, 2, 1)
        k.rear_of_line = arrays.i(REAR_CHAMBER_OF_LINE)
        k.bend_act = arrays.i([a for side in SIDES for a in drive._bend_ids[side]])
        k.suction_act = arrays.i(drive._suction_ids)
        self._action, self._action_ptr = arrays.d(np.zeros(6))
        self._keep, self._k = arrays.keep, k
        self._kp = ctypes.byref(k)

    def step(self, action: np.ndarray, dt_s: float) -> bool:
        """One control step; False, with nothing changed, where the action is out of range."""
        pairs = ((self.drive.lines, self._lines), (self.drive.vacuum, self._vacuum))
        for supply, (pressure, felt, decay_dt, decay) in pairs:
            pressure[:] = supply.pressure_pa
            felt[:] = supply.felt_pressure_pa
            decay_dt[0], decay[0] = supply._decay_dt_s, supply._decay
        self._action[:] = action
        if self._fn(self._kp, self._m_ptr, self._d_ptr, self._action_ptr, dt_s) < 0:
            return False
        for supply, (pressure, felt, decay_dt, decay) in pairs:
            supply.pressure_pa = pressure.copy()
            supply.felt_pressure_pa = felt.copy()
            supply._decay_dt_s, supply._decay = float(decay_dt[0]), float(decay[0])
        return True


def _settled_pa() -> float:
    from softjump.fourchamber.supply import SETTLED_PA

    return SETTLED_PA


def gripper_kernel(drive, m: mujoco.MjModel, d: mujoco.MjData) -> GripperKernel | None:
    lib = library()
    return None if lib is None else GripperKernel(lib, drive, m, d)


def crawler_kernel(drive, m: mujoco.MjModel, d: mujoco.MjData) -> CrawlerKernel | None:
    lib = library()
    return None if lib is None else CrawlerKernel(lib, drive, m, d)


__all__ = ["CrawlerKernel", "GripperKernel", "crawler_kernel", "gripper_kernel", "library"]
