"""The BH-SBA per-step driver and the crawler's directional pads in C (`_native/perstep.c`).

`SpineDriver(per_step=True)` evaluates the actuators' torques, and `crawl.DirectionalFeet` the
pads' friction, before every 0.1 ms physics step: in Python that costs twice the physics. The C
kernel does the same operations in the same order on IEEE doubles (compiled without FMA
contraction), so a rollout is bit-identical to the Python reference
(tests/test_bhsba_native.py); Python keeps the supply step (once per 1 ms). The kernel is
compiled on first use (`softjump.native.build`: the system C compiler, the MuJoCo wheel's
headers and library, a cache folder); without a compiler, or with `SOFTJUMP_NATIVE=0`,
`kernel()` returns None and the driver stays on the Python path.
"""

from __future__ import annotations

import ctypes
import pathlib

import mujoco
import numpy as np

from softjump import native
from softjump.bhsba.params import ORIFICE_REFERENCE_DROP_PA

_SOURCE = pathlib.Path(__file__).with_name("_native") / "perstep.c"

_I, _D = ctypes.POINTER(ctypes.c_int), ctypes.POINTER(ctypes.c_double)


class _Kernel(ctypes.Structure):
    _fields_ = [
        ("njnt", ctypes.c_int),
        ("dof", _I), ("qadr", _I), ("ctrl", _I),
        ("n_act", _I), ("spine", _I),
        ("ei", _D), ("ea_l", _D), ("length", _D), ("tau_r", _D),
        ("angle_dependent", ctypes.c_int),
        ("n_angles", _I), ("angles_off", _I), ("n_grid", _I), ("grid_off", _I),
        ("rows_off", _I), ("has_slopes", _I), ("slopes_off", _I),
        ("angles", _D), ("grid", _D), ("rows", _D), ("slopes", _D),
        ("bend", _D), ("theta", _D),
        ("npads", ctypes.c_int),
        ("pad_geom", _I), ("pad_index", _I),
        ("floor", ctypes.c_int),
        ("ax", ctypes.c_double), ("ay", ctypes.c_double), ("az", ctypes.c_double),
        ("grip", ctypes.c_double), ("slide", ctypes.c_double),
        ("every", ctypes.c_int),
        ("calls", _I),
        ("loads", _D),
        ("dt", ctypes.c_double),
        ("until", _D),
        ("supply_interval", ctypes.c_double),
        ("command", _D), ("felt", _D), ("volume", _D), ("has_volume", _I),
        ("base_volume", _D),
        ("vol_kind", _I), ("vol_slope", _D), ("n_curve", _I), ("curve_off", _I),
        ("curve_angles", _D), ("curve_rate", _D), ("curve_volume", _D),
        ("tau", ctypes.c_double), ("flow_max", ctypes.c_double), ("p0", ctypes.c_double),
        ("orifice_drop", ctypes.c_double),
        ("orifice", ctypes.c_int),
        ("jnt", _I), ("k0", _D), ("ref0", _D), ("b0", _D),
    ]  # fmt: skip


def library() -> ctypes.CDLL | None:
    """The compiled kernel, built on first use; None where it cannot be (no C compiler)."""
    lib = native.build(_SOURCE)
    if lib is not None and lib.softjump_held.argtypes is None:
        for fn in (lib.softjump_held, lib.softjump_perstep_all):
            fn.restype = ctypes.c_int
            fn.argtypes = [ctypes.POINTER(_Kernel), ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int]
    return lib


_ints, _doubles = native.ints, native.doubles


class PerStepKernel:
    """One driver's (and its pads') per-step work for one (model, data) pair."""

    def __init__(self, lib: ctypes.CDLL, driver, pads, m: mujoco.MjModel, d: mujoco.MjData):
        self._held, self._all = lib.softjump_held, lib.softjump_perstep_all
        self.m, self.d, self.driver = m, d, driver
        self._m_ptr, self._d_ptr = ctypes.c_void_p(m._address), ctypes.c_void_p(d._address)
        keep = []  # the arrays the struct points into

        def ip(values):
            a = _ints(values)
            keep.append(a)
            return a.ctypes.data_as(_I)

        def dp(values):
            a = _doubles(values)
            keep.append(a)
            return a.ctypes.data_as(_D)

        faces = driver.face_torque
        n_angles, angles, angles_off = [], [], []
        n_grid, grid, grid_off, rows, rows_off = [], [], [], [], []
        has_slopes, slopes, slopes_off = [], [], []
        for f in faces:
            angles_off.append(len(angles)), n_angles.append(len(f.angles)), angles.extend(f.angles)
            grid_off.append(len(grid)), n_grid.append(len(f.grid)), grid.extend(f.grid)
            rows_off.append(len(rows))
            for row in f.rows:
                rows.extend(row)
            slopes_off.append(len(slopes))
            has_slopes.append(f.slopes is not None)
            slopes.extend(f.slopes or [])
        k = _Kernel()
        k.njnt = len(faces)
        k.dof, k.qadr, k.ctrl = ip(driver.dof), ip(driver.qpos), ip(driver.ctrl)
        k.n_act = ip([t.n for t in driver.torque])
        k.spine = ip([t.spine for t in driver.torque])
        k.ei = dp([t.ei for t in driver.torque])
        k.ea_l = dp([t.ea_l for t in driver.torque])
        k.length = dp([t.length for t in driver.torque])
        k.tau_r = dp(driver.tau_r)
        k.angle_dependent = int(driver._angle_dependent)
        k.n_angles, k.angles_off, k.angles = ip(n_angles), ip(angles_off), dp(angles or [0.0])
        k.n_grid, k.grid_off, k.grid = ip(n_grid), ip(grid_off), dp(grid)
        k.rows_off, k.rows = ip(rows_off), dp(rows)
        k.has_slopes, k.slopes_off, k.slopes = ip(has_slopes), ip(slopes_off), dp(slopes or [0.0])
        self.bend = _doubles(np.zeros(len(faces)))
        self.theta = _doubles(np.zeros(len(faces)))
        self.calls = _ints([0])
        self.until = _doubles([0.0])
        keep += [self.bend, self.theta, self.calls, self.until]
        k.bend, k.theta = self.bend.ctypes.data_as(_D), self.theta.ctypes.data_as(_D)
        k.calls, k.until = self.calls.ctypes.data_as(_I), self.until.ctypes.data_as(_D)
        self.pads = pads
        if pads is not None:
            k.npads = len(pads.pad_ids)
            k.pad_geom, k.pad_index = ip(pads.pad_ids), ip(pads._pad_index)
            k.floor = pads.floor
            k.ax, k.ay, k.az = pads._along
            k.grip, k.slide, k.every = pads.grip, pads.slide, pads._every
            k.loads = dp([0.0] * len(pads.pad_ids))
        else:
            k.npads = 0
        k.dt = float(m.opt.timestep)
        # The held mode's supply step and hold.
        k.supply_interval = float(driver.SUPPLY_INTERVAL_S)
        nf = 2 * len(faces)
        self.command, self.felt, self.volume = (_doubles(np.zeros(nf)) for _ in range(3))
        self.has_volume = _ints([0])
        keep += [self.command, self.felt, self.volume, self.has_volume]
        k.command, k.felt = self.command.ctypes.data_as(_D), self.felt.ctypes.data_as(_D)
        k.volume, k.has_volume = self.volume.ctypes.data_as(_D), self.has_volume.ctypes.data_as(_I)
        k.base_volume = dp(driver._base_volume)
        kinds, vslope, n_curve, curve_off, ca, cr, cv = [], [], [], [], [], [], []
        for fv in driver.face_volume:
            kinds.append(0 if fv.curve is None else 1)
            vslope.append(fv.slope)
            curve_off.append(len(ca))
            c = fv.curve
            n_curve.append(0 if c is None else len(c.angles))
            if c is not None:
                ca.extend(c.angles), cr.extend(c.rate), cv.extend(c.volume)
        k.vol_kind, k.vol_slope, k.n_curve, k.curve_off = (
            ip(kinds),
            dp(vslope),
            ip(n_curve),
            ip(curve_off),
        )
        k.curve_angles, k.curve_rate, k.curve_volume = (
            dp(ca or [0.0]),
            dp(cr or [0.0]),
            dp(cv or [0.0]),
        )
        k.tau = float(driver.supply_params.time_constant_s)
        k.flow_max, k.p0 = float(driver.flow_m3_per_s), float(driver.atmospheric_pressure_pa)
        k.orifice_drop, k.orifice = float(ORIFICE_REFERENCE_DROP_PA), int(driver.orifice)
        k.jnt = ip(driver.jnt)
        k.k0, k.ref0, k.b0 = (dp([c[j] for c in driver._compiled]) for j in range(3))
        self._keep, self._k = keep, k
        self._kp = ctypes.byref(k)

    def _supply_in(self, command: np.ndarray) -> None:
        """The driver's supply state (felt pressures, gas volumes, bends, next supply step) and
        the command into the kernel's arrays."""
        drv = self.driver
        self.command[:] = command
        self.felt[:] = drv.pressure_pa
        if drv._volume_m3 is None:
            self.has_volume[0] = 0
        else:
            self.has_volume[0] = 1
            self.volume[:] = drv._volume_m3
        self.bend[:] = drv._bend
        self.until[0] = drv._until_supply_s

    def _supply_out(self) -> None:
        """The kernel's supply state back into the driver (the Python path's types)."""
        drv = self.driver
        drv.pressure_pa[:] = self.felt
        drv._volume_m3 = self.volume.tolist() if self.has_volume[0] else None
        drv._until_supply_s = float(self.until[0])
        drv._bend = self.bend.tolist()

    def run_held(self, command: np.ndarray, n: int) -> int:
        """Up to n physics steps of the held mode (no hook); fewer where a supply step meets a
        non-positive gas volume, stopping before it (the caller's Python step then raises)."""
        drv = self.driver
        self._supply_in(command)
        done = self._held(self._kp, self._m_ptr, self._d_ptr, n)
        self._supply_out()
        drv._held_on = self.m
        return done if done >= 0 else -1 - done

    def run_all(self, command: np.ndarray, n: int) -> int:
        """Up to n physics steps of the per-step mode, its supply steps included; fewer where a
        supply step meets a non-positive gas volume, stopping before it (Python then raises)."""
        drv, pads = self.driver, self.pads
        self._supply_in(command)
        self.theta[:] = drv._theta
        if pads is not None:
            self.calls[0] = pads._calls
        done = self._all(self._kp, self._m_ptr, self._d_ptr, n)
        self._supply_out()
        drv._theta = self.theta.tolist()
        if pads is not None:
            pads._calls = int(self.calls[0])
        return done if done >= 0 else -1 - done


def kernel(driver, hook, m: mujoco.MjModel, d: mujoco.MjData) -> PerStepKernel | None:
    """A kernel for the driver with this hook (None or a `DirectionalFeet.update`), or None
    where the hook is something else or no kernel can be built."""
    pads = None
    if hook is not None:
        from softjump.bhsba.crawl import DirectionalFeet

        pads = getattr(hook, "__self__", None)
        if not isinstance(pads, DirectionalFeet) or getattr(hook, "__func__", None) is not (
            DirectionalFeet.update
        ):
            return None
    lib = library()
    if lib is None:
        return None
    return PerStepKernel(lib, driver, pads, m, d)


__all__ = ["PerStepKernel", "kernel", "library"]
