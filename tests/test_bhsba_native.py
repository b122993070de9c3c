"""The BH-SBA driver in C (softjump/bhsba/native.py: the per-step mode with the crawler's
directional pads, and the held mode's supply step and hold) against the Python reference
(`SpineDriver.native = False`): the same operations in the same order on doubles, so the
tolerance is zero: every result bit for bit. Skipped where there is no C
compiler (the driver then runs the Python path); with one, the kernel must build."""

from __future__ import annotations

import shutil

import mujoco
import numpy as np
import pytest

from softjump import suite
from softjump.bhsba import crawl, driver, model, native, swim, swing
from softjump.bhsba.params import BhsbaParams

pytestmark = pytest.mark.skipif(
    not (shutil.which("cc") or shutil.which("gcc")), reason="no C compiler for the kernel"
)


def test_the_kernel_builds_where_there_is_a_compiler():
    assert native.library() is not None


@pytest.mark.parametrize(
    "kwargs",
    [
        {"variant": "bh-sba", "duration_s": 1.0},
        {"variant": "sba", "duration_s": 1.0, "slope_rad": 0.1},
        {"variant": "h-sba", "duration_s": 1.0, "pad_direction": -1, "duty": 0.6},
        {"variant": "bh-sba", "duration_s": 1.0, "feet": "ratchet"},
    ],
)
def test_crawl_native_is_the_python_reference_bit_for_bit(monkeypatch, kwargs):
    monkeypatch.setattr(driver.SpineDriver, "NATIVE", False)
    ref = crawl.crawl(**kwargs)
    monkeypatch.setattr(driver.SpineDriver, "NATIVE", True)
    assert crawl.crawl(**kwargs) == ref


@pytest.mark.parametrize(
    "variant, pressure_pa", [("bh-sba", 20e3), ("bh-sba", 40e3), ("sba", 20e3)]
)
def test_swing_held_native_is_the_python_reference_bit_for_bit(monkeypatch, variant, pressure_pa):
    monkeypatch.setattr(driver.SpineDriver, "NATIVE", False)
    ref = swing.swing_report(BhsbaParams(variant=variant), pressure_pa)
    monkeypatch.setattr(driver.SpineDriver, "NATIVE", True)
    assert swing.swing_report(BhsbaParams(variant=variant), pressure_pa) == ref


def test_swim_held_native_is_the_python_reference_bit_for_bit(monkeypatch):
    monkeypatch.setattr(driver.SpineDriver, "NATIVE", False)
    ref = swim.swim(duration_s=1.0)
    monkeypatch.setattr(driver.SpineDriver, "NATIVE", True)
    assert swim.swim(duration_s=1.0) == ref


def _rollout(use_native: bool, steps: tuple[int, ...], per_step: bool = True, pads: bool = True):
    p = BhsbaParams()
    m = model.compile_model("crawler", p)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    drv = driver.SpineDriver(
        m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"}, per_step=per_step
    )
    drv.native = use_native
    feet = crawl.DirectionalFeet(m, params=p)
    drv.before_physics_step = feet.update if pads else None
    out = []
    for i, n in enumerate(steps):  # odd block lengths: the supply countdown crosses calls
        drv.step(m, d, np.array([20e3, 0.0]) if i % 2 == 0 else np.array([0.0, 30e3]), n)
        out.append(
            (d.qpos.copy(), d.qvel.copy(), d.ctrl.copy(), d.qfrc_applied.copy(),
             m.geom_friction[feet.ids, 0].copy(), drv.pressures_pa(), list(drv._bend),
             drv._until_supply_s, feet._calls, m.jnt_stiffness.copy(), m.qpos_spring.copy(),
             m.dof_damping.copy(), drv._volume_m3)
        )  # fmt: skip
    assert (drv._kernel_for is not None and drv._kernel_for[3] is not None) == use_native
    return out


@pytest.mark.parametrize("per_step, pads", [(True, True), (True, False), (False, False)])
def test_driver_state_native_is_the_python_reference_bit_for_bit(per_step, pads):
    steps = (1, 7, 13, 250, 3, 1999, 10, 11)
    native_run = _rollout(True, steps, per_step, pads)
    for a, b in zip(native_run, _rollout(False, steps, per_step, pads), strict=True):
        for x, y in zip(a, b, strict=True):
            np.testing.assert_array_equal(np.asarray(x), np.asarray(y))


def test_crawl_task_native_is_the_python_reference_bit_for_bit(monkeypatch):
    def run(use_native):
        monkeypatch.setattr(driver.SpineDriver, "NATIVE", use_native)
        env = suite.load("bhsba", "crawl", task_kwargs={"random": 0})
        ts = env.reset()
        action = env.task.action_map.to_normalised([20e3, 0.0])
        rows = []
        for k in range(60):
            ts = env.step(action if k < 30 else -action)
            rows.append((ts.reward, *(np.asarray(v).copy() for v in ts.observation.values())))
        return rows

    for a, b in zip(run(True), run(False), strict=True):
        for x, y in zip(a, b, strict=True):
            np.testing.assert_array_equal(x, y)


def test_another_hook_keeps_the_python_path():
    p = BhsbaParams()
    m = model.compile_model("crawler", p)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    drv = driver.SpineDriver(m, {"spine_hinge": p}, {"spine_hinge": "spine_bend"}, per_step=True)
    calls = []
    drv.before_physics_step = lambda m_, d_: calls.append(d_.time)
    drv.step(m, d, np.array([20e3, 0.0]), 25)
    assert len(calls) == 25 and drv._kernel_for[3] is None
