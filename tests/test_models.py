"""Every scene compiles and steps under random control with no MuJoCo warning (Menagerie style)."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from softjump import paths

SCENES = sorted(paths.models_dir().glob("*/*scene*.xml"))


def test_there_are_scenes():
    assert {p.parent.name for p in SCENES} >= {"jumper"}


@pytest.mark.parametrize("scene", SCENES, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_scene_compiles_and_steps_without_warnings(scene):
    model = mujoco.MjModel.from_xml_path(str(scene))
    data = mujoco.MjData(model)
    if model.nkey:
        mujoco.mj_resetDataKeyframe(model, data, 0)
    rng = np.random.default_rng(0)
    low, high = model.actuator_ctrlrange.T if model.nu else (np.zeros(0), np.zeros(0))
    for _ in range(200):
        data.ctrl[:] = rng.uniform(low, high)
        mujoco.mj_step(model, data)
    assert np.all(np.isfinite(data.qpos))
    warnings = {
        mujoco.mjtWarning(i).name: int(w.number) for i, w in enumerate(data.warning) if w.number
    }
    assert not warnings, warnings


@pytest.mark.parametrize("scene", SCENES, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_scene_has_two_cameras_and_a_home_keyframe(scene):
    model = mujoco.MjModel.from_xml_path(str(scene))
    assert model.ncam >= 2
    assert model.key("home") is not None
