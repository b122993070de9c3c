"""The four-chamber drives in C (softjump/fourchamber/native.py: the gripper's supplies and
fingers, the crawler's lines and superposition) against the Python reference (`native =
False`): the same operations in the same order on doubles, so the tolerance is zero: every
control, stiffness and pressure bit for bit. Skipped where there is no C compiler (the drives
then run the Python path); with one, the kernel must build."""

from __future__ import annotations

import shutil

import mujoco
import numpy as np
import pytest

from softjump.fourchamber import crawler_drive, crawler_gait, finger, gripper, gripper_model, native
from softjump.fourchamber import crawler_model as crawler
from softjump.fourchamber.crawler_params import DEFAULT_CRAWLER
from softjump.validation import InputError

pytestmark = pytest.mark.skipif(
    not (shutil.which("cc") or shutil.which("gcc")), reason="no C compiler for the kernel"
)
MAX_PA = 100e3


def test_the_kernel_builds_where_there_is_a_compiler():
    assert native.library() is not None


def test_solve_2x2_is_numpys_solve_bit_for_bit():
    rng = np.random.default_rng(1)
    for k in range(2000):
        a = rng.normal(size=(2, 2)) if k % 2 else np.eye(2) * 5 + 0.2 * rng.normal(size=(2, 2))
        b = rng.normal(size=2) * 10.0 ** rng.integers(-12, 2)
        assert np.array_equal(finger.solve_2x2(a, b), np.linalg.solve(a, b))


def _commands(rng, n: int):
    """The screw gait, then random sets, ties (p, p, p, 0) and held commands."""
    gait, command = gripper.ScrewGait(), np.zeros(12)
    for k in range(n):
        r = rng.random()
        if k < n // 3:
            command = gait.pressures_pa(k * 0.01)
        elif r < 0.1:
            command = rng.uniform(0, MAX_PA, 12) * (rng.random(12) < 0.6)
        elif r < 0.15:
            command = np.tile(rng.choice([0.0, 0.5 * MAX_PA, MAX_PA], 4), 3)
        elif r < 0.17:
            command = np.tile([1.0, 1.0, 1.0, 0.0], 3) * rng.uniform(0, MAX_PA)
        yield command


@pytest.mark.parametrize(
    "kwargs", [{}, {"hysteresis": False}, {"dynamics": False}, {"variable_stiffness": False}]
)
def test_gripper_drive_native_is_the_python_reference_bit_for_bit(kwargs):
    spec, handles, mech = gripper_model.gripper_spec()
    models = [spec.compile(), spec.compile()]
    datas = [mujoco.MjData(m) for m in models]
    drives = [gripper.GripperDrive(m, handles, mech, **kwargs) for m in models]
    drives[0].native = False
    for command in _commands(np.random.default_rng(0), 1500):
        felt = [drive.apply(d, command, 0.01) for drive, d in zip(drives, datas)]
        assert np.array_equal(felt[0], felt[1])
        assert np.array_equal(datas[0].ctrl, datas[1].ctrl)
        assert np.array_equal(models[0].jnt_stiffness, models[1].jnt_stiffness)
    assert drives[1]._kernel_for[2] is not None  # the C path ran


@pytest.mark.parametrize("name, pressure_pa", [("ball", 100e3), ("disk", 37e3)])
def test_grasp_native_is_the_python_reference_bit_for_bit(monkeypatch, name, pressure_pa):
    monkeypatch.setattr(gripper.GripperDrive, "NATIVE", False)
    ref = gripper.run_grasp(name, pressure_pa)
    monkeypatch.setattr(gripper.GripperDrive, "NATIVE", True)
    assert gripper.run_grasp(name, pressure_pa) == ref


def test_a_bad_command_is_refused_as_in_python():
    spec, handles, mech = gripper_model.gripper_spec()
    m = spec.compile()
    drive = gripper.GripperDrive(m, handles, mech)
    with pytest.raises(InputError, match="chamber 2"):
        drive.apply(mujoco.MjData(m), [0.0, -1.0, 0.0, 0.0] * 3, 0.01)


@pytest.mark.parametrize("kwargs", [{}, {"hysteresis": False}, {"dynamics": False}])
def test_crawler_drive_native_is_the_python_reference_bit_for_bit(kwargs):
    params = DEFAULT_CRAWLER
    m = crawler.compile_scene(params)
    datas = [mujoco.MjData(m), mujoco.MjData(m)]
    drives = [crawler_drive.CrawlerDrive(m, params, **kwargs) for _ in datas]
    drives[0].native = False
    rng, action = np.random.default_rng(0), np.zeros(6)
    for _ in range(1500):
        if rng.random() < 0.2:
            lines = rng.uniform(0, MAX_PA, 4) * (rng.random(4) < 0.6)
            if rng.random() < 0.3:
                lines = rng.choice([0.0, MAX_PA], 4)
            action = np.concatenate([lines, rng.uniform(0, params.max_vacuum_pa, 2)])
        for drive, d in zip(drives, datas):
            drive.step(action, 0.01, d)
        assert np.array_equal(datas[0].ctrl, datas[1].ctrl)
        for a, b in ((drives[0].lines, drives[1].lines), (drives[0].vacuum, drives[1].vacuum)):
            assert np.array_equal(a.pressure_pa, b.pressure_pa)
            assert np.array_equal(a.felt_pressure_pa, b.felt_pressure_pa)
    assert drives[1]._kernel_for[1] is not None


@pytest.mark.parametrize("kwargs", [{"cycles": 2}, {"cycles": 2, "steer": "left"}])
def test_gait_native_is_the_python_reference_bit_for_bit(monkeypatch, kwargs):
    monkeypatch.setattr(crawler_drive.CrawlerDrive, "NATIVE", False)
    ref = crawler_gait.run_gait(**kwargs)
    monkeypatch.setattr(crawler_drive.CrawlerDrive, "NATIVE", True)
    assert crawler_gait.run_gait(**kwargs) == ref


@pytest.mark.parametrize("domain, task", [("gripper", "grasp"), ("crawler", "crawl")])
def test_tasks_native_are_the_python_reference_bit_for_bit(
    monkeypatch, scripted_episode, domain, task
):
    for cls in (gripper.GripperDrive, crawler_drive.CrawlerDrive):
        monkeypatch.setattr(cls, "NATIVE", False)
    ref = scripted_episode(domain, task, 120, 3)
    for cls in (gripper.GripperDrive, crawler_drive.CrawlerDrive):
        monkeypatch.setattr(cls, "NATIVE", True)
    for (r0, o0), (r1, o1) in zip(ref, scripted_episode(domain, task, 120, 3), strict=True):
        assert r0 == r1
        assert o0.keys() == o1.keys() and all(np.array_equal(o0[k], o1[k]) for k in o0)
