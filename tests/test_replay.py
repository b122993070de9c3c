"""Rerun recordings: geometry, poses and channels survive the round trip through an .rrd.

Closed forms come from the test-only domain `tests/_media_domain.py` (a ball pushed by a
constant force while it falls freely) and from MuJoCo's own geom poses.
"""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest
from numpy.testing import assert_allclose

from softjump import geom_meshes, replay, suite
from softjump.cli import main
from softjump.validation import InputError

_HERE = Path(__file__).parent


def _load_media_domain():
    spec = importlib.util.spec_from_file_location("media_domain", _HERE / "_media_domain.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


MEDIA = _load_media_domain()
DURATION_S = 0.3  # s: the ball falls 0.44 m of its 0.95 m to the floor, no contact yet
FPS = 60.0  # Hz


@pytest.fixture
def media(monkeypatch):
    monkeypatch.setitem(suite._DOMAINS, "media", MEDIA)
    return MEDIA


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """One recording of `media push`, shared by the read-back tests."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setitem(suite._DOMAINS, "media", MEDIA)
        path = tmp_path_factory.mktemp("rrd") / "push.rrd"
        result = replay.record_rerun("media", "push", path, duration_s=DURATION_S, fps=FPS)
        env = suite.load("media", "push", task_kwargs={"random": 0})
        env.reset()
    return result, replay.read_rerun(path), env.physics


def test_frames_and_channels_are_in_the_file(recorded):
    result, data, _ = recorded
    n_frames = round(DURATION_S * FPS)
    assert result["frames"] == data["frames"] == n_frames
    assert data["poses"]["world/ball"]["frame"].tolist() == list(range(n_frames))
    expected = {
        "channels/reward",
        "channels/action/push",
        "channels/observation/position/0",
        "channels/observation/position/1",
        "channels/observation/time",
        "channels/physics/ball_height_m",
        "channels/physics/push_force_n",
    }
    assert set(data["channels"]) == expected == set(result["channels"])
    for name in expected - {"channels/reward"}:
        assert len(data["channels"][name]["value"]) == n_frames, name
    # dm_control gives no reward at the reset: one sample fewer, every one in [0, 1].
    reward = data["channels"]["channels/reward"]["value"]
    assert len(reward) == n_frames - 1 and np.all((reward >= 0) & (reward <= 1))
    # Each sample is stamped with its state's own time (the observation's clock).
    clock = data["channels"]["channels/observation/time"]
    assert_allclose(clock["time_s"], clock["value"], atol=1e-9)
    # Samples are no earlier than k/fps and lag it by less than one control step (0.01 s).
    lag_s = data["poses"]["world/ball"]["time_s"] - np.arange(n_frames) / FPS
    assert np.all(lag_s >= -1e-9) and np.all(lag_s < 0.01 + 1e-9)


def test_logged_motion_follows_the_closed_form(recorded):
    """x = F t^2 / (2 m) and z = z0 - g t^2 / 2 before contact.

    MuJoCo's semi-implicit Euler gives a * dt^2 * n (n + 1) / 2 after n steps: relative
    error 1/n against the continuous closed form, under 1.1 % once t >= 0.1 s (n >= 100).
    """
    _, data, _ = recorded
    pose = data["poses"]["world/ball"]
    t = pose["time_s"]
    late = t >= 0.1
    x_m, z_m = pose["translation_m"][:, 0], pose["translation_m"][:, 2]
    accel_m_per_s2 = MEDIA.PUSH_FORCE_N / MEDIA.BALL_MASS_KG
    assert_allclose(x_m[late], 0.5 * accel_m_per_s2 * t[late] ** 2, rtol=0.011)
    drop_m = MEDIA.START_HEIGHT_M - z_m
    assert_allclose(drop_m[late], 0.5 * MEDIA.GRAVITY_M_PER_S2 * t[late] ** 2, rtol=0.011)
    # The domain's own channel agrees with the logged pose (float32 storage).
    height = data["channels"]["channels/physics/ball_height_m"]["value"]
    assert_allclose(height, z_m, atol=1e-6)
    push = data["channels"]["channels/physics/push_force_n"]["value"]
    assert_allclose(push[1:], MEDIA.PUSH_FORCE_N, rtol=1e-6)  # the scripted policy's force
    action = data["channels"]["channels/action/push"]["value"]
    assert action[0] == 0.0 and np.all(action[1:] == MEDIA.PUSH_FORCE_N)


def test_geometry_round_trip_matches_mujoco_world_poses(recorded):
    """Mesh vertices placed by the logged body and geom transforms land where MuJoCo puts them."""
    _, data, physics = recorded
    model, mj_data = physics.model.ptr, physics.data.ptr
    mujoco.mj_forward(model, mj_data)
    drawn = geom_meshes.drawn_geoms(model)
    assert len(data["meshes"]) == len(drawn) == model.ngeom
    static = data["static_transforms"]
    for geom in drawn:
        body = model.geom_bodyid[geom]
        body_path = f"world/{model.body(body).name}"
        geom_path = f"{body_path}/{model.geom(geom).name}"
        vertices = data["meshes"][geom_path]["vertices"]
        if body_path in data["poses"]:
            body_t = data["poses"][body_path]["translation_m"][0]
            body_q = data["poses"][body_path]["quaternion_xyzw"][0]
        else:
            body_t, body_q = static[body_path]
        geom_t, geom_q = static[geom_path]
        world = _apply(body_t, body_q, _apply(geom_t, geom_q, vertices))
        local = vertices.astype(float)
        expected = mj_data.geom_xpos[geom] + local @ mj_data.geom_xmat[geom].reshape(3, 3).T
        assert_allclose(world, expected, atol=2e-6, err_msg=model.geom(geom).name)


def _apply(translation, quat_xyzw, points):
    x, y, z, w = quat_xyzw
    matrix = np.empty(9)
    mujoco.mju_quat2Mat(matrix, np.array([w, x, y, z], dtype=float))
    return np.asarray(points, dtype=float) @ matrix.reshape(3, 3).T + translation


def test_primitive_tessellation_has_mujoco_sizes():
    """Tessellated primitives span MuJoCo's half-sizes and radii (exactly, up to float32)."""
    model = MEDIA.Physics.from_xml_string(MEDIA._XML).model.ptr

    def mesh(name):
        return geom_meshes.geom_mesh(model, model.geom(name).id)[0].astype(float)

    size = {name: model.geom(name).size for name in ("post", "ball", "marker", "sign_pole")}
    box = mesh("post")
    assert_allclose(box.max(axis=0), size["post"], rtol=1e-6)
    assert_allclose(box.min(axis=0), -size["post"], rtol=1e-6)
    assert_allclose(np.linalg.norm(mesh("ball"), axis=1), size["ball"][0], rtol=1e-6)
    radius, half = size["marker"][:2]  # capsule: radius, half-length of the segment
    assert_allclose(np.abs(mesh("marker")[:, 2]).max(), half + radius, rtol=1e-6)
    radius, half = size["sign_pole"][:2]
    pole = mesh("sign_pole")
    assert_allclose(np.abs(pole[:, 2]).max(), half, rtol=1e-6)
    assert_allclose(np.linalg.norm(pole[:, :2], axis=1).max(), radius, rtol=1e-6)
    knob = mesh("sign_knob")  # ellipsoid semi-axes
    assert_allclose(np.abs(knob).max(axis=0), model.geom("sign_knob").size, rtol=1e-6)
    tetra = model.geom("sign_tetra").dataid[0]
    assert mesh("sign_tetra").shape == (model.mesh_vertnum[tetra], 3)
    bumps = mesh("bumps")  # height field normalised to [0, 1] times its top height
    sx, sy, sz, _ = model.hfield_size[0]
    assert_allclose(np.abs(bumps).max(axis=0), [sx, sy, sz], rtol=1e-6)


def test_quaternion_order():
    assert_allclose(geom_meshes.wxyz_to_xyzw(np.array([0.1, 0.2, 0.3, 0.4])), [0.2, 0.3, 0.4, 0.1])


def test_neutral_action_without_a_scripted_policy(media, tmp_path):
    """`drop` has no POLICIES entry: the neutral (zero) push leaves x at 0 while z falls."""
    replay.record_rerun("media", "drop", tmp_path / "drop.rrd", duration_s=0.2, fps=20)
    pose = replay.read_rerun(tmp_path / "drop.rrd")["poses"]["world/ball"]
    assert np.all(pose["translation_m"][:, 0] == 0.0)
    assert pose["translation_m"][-1, 2] < MEDIA.START_HEIGHT_M - 0.1


@pytest.mark.parametrize(
    ("domain", "task", "out", "fragment"),
    [
        ("nope", "push", "a.rrd", "'nope'"),
        ("media", "nope", "a.rrd", "'nope'"),
        ("media", "push", "a.mp4", "a.mp4'"),
    ],
)
def test_bad_input_raises_and_writes_nothing(media, tmp_path, domain, task, out, fragment):
    with pytest.raises(InputError, match=fragment.replace(".", r"\.")):
        replay.record_rerun(domain, task, tmp_path / out, duration_s=0.1)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("bad", [-1.0, 0.0, float("nan"), 1e6])
def test_bad_duration_or_fps_raises(media, tmp_path, bad):
    with pytest.raises(InputError, match="duration"):
        replay.record_rerun("media", "push", tmp_path / "a.rrd", duration_s=bad)
    with pytest.raises(InputError, match="fps"):
        replay.record_rerun("media", "push", tmp_path / "a.rrd", duration_s=0.1, fps=bad)
    assert list(tmp_path.iterdir()) == []


def test_failure_while_writing_leaves_no_file(media, tmp_path, monkeypatch):
    def broken(model, geom):
        raise KeyboardInterrupt

    monkeypatch.setattr(replay, "geom_mesh", broken)
    with pytest.raises(KeyboardInterrupt):
        replay.record_rerun("media", "push", tmp_path / "a.rrd", duration_s=0.1)
    assert list(tmp_path.iterdir()) == []


def test_reading_missing_or_foreign_files_raises(tmp_path):
    with pytest.raises(InputError, match="does not exist"):
        replay.read_rerun(tmp_path / "missing.rrd")
    (tmp_path / "fake.rrd").write_bytes(b"not a recording")
    with pytest.raises(InputError, match="not a readable .rrd"):
        replay.read_rerun(tmp_path / "fake.rrd")
    with pytest.raises(InputError, match=r"\.rrd file"):
        replay.read_rerun(tmp_path / "fake.txt")


def test_cli_record_json_and_replay(media, tmp_path, monkeypatch, capsys):
    out = tmp_path / "push.rrd"
    assert main(["record", "media", "push", "--out", str(out), "--duration", "0.1", "--json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed["frames"] == 6 and printed["path"] == str(out) and out.is_file()

    launched = []

    class FakePopen:
        pid = 12345

        def __init__(self, command):
            launched.append(command)

    monkeypatch.setattr(subprocess, "Popen", FakePopen)
    monkeypatch.setenv("DISPLAY", ":0")
    assert main(["replay", str(out)]) == 0
    assert launched == [[sys.executable, "-m", "rerun", str(out)]]
    assert main(["replay", str(tmp_path / "missing.rrd")]) == 2
    assert main(["replay", str(tmp_path)]) == 2
    # Headless: the viewer could not open its window, so nothing is spawned.
    monkeypatch.delenv("DISPLAY")
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    capsys.readouterr()
    assert main(["replay", str(out)]) == 2
    assert "no display" in capsys.readouterr().err
    assert len(launched) == 1


# --------------------------------------------------------------------------- the real domain
def test_jumper_pillar_recording_has_frames_channels_and_bounded_energy(tmp_path):
    """`jumper pillar` at the control rate (500 Hz) through the snap and take-off.

    Energy check (seed 000 §3.2): all of U_t = U_s + c p_i V_1 sits in the latched spring and
    nothing else feeds the robot, so kinetic + spring energy never exceeds U_t (damping and
    contact only take energy out; the rise in height only converts it).
    """
    from softjump.jumper import JumperParams, SnapModel

    path = tmp_path / "pillar.rrd"
    result = replay.record_rerun("jumper", "pillar", path, duration_s=0.1, fps=500)
    data = replay.read_rerun(path)
    n_frames = 50
    assert result["frames"] == data["frames"] == n_frames
    for body in ("world/frame", "world/active_bar"):
        assert data["poses"][body]["frame"].tolist() == list(range(n_frames))
    assert_allclose(
        data["poses"]["world/frame"]["translation_m"], result["robot_trajectory_m"], atol=1e-6
    )
    assert {"world/frame/tube", "world/active_bar/part_b", "world/world/pillar"} <= set(
        data["meshes"]
    )
    channels = data["channels"]
    for name in (
        "reward",
        "action/supply_pressure",
        "physics/chamber_pressure_pa",
        "physics/bar_angle_rad",
        "physics/spring_energy_j",
        "physics/kinetic_energy_j",
    ):
        assert len(channels[f"channels/{name}"]["value"]) >= n_frames - 1, name
    supply_pa = channels["channels/action/supply_pressure"]["value"][-1]
    snap = SnapModel.load()
    budget_j = snap.energy("preset", max(supply_pa, snap.snap_pressure_pa), JumperParams())
    total_j = budget_j.total_energy_j
    kinetic_j = channels["channels/physics/kinetic_energy_j"]["value"]
    spring_j = channels["channels/physics/spring_energy_j"]["value"]
    assert np.all(kinetic_j + spring_j <= total_j * (1 + 1e-3))
    assert kinetic_j.max() > 0.01 * total_j  # it did launch
    bar_rad = channels["channels/physics/bar_angle_rad"]["value"]
    assert np.ptp(bar_rad) > 0.1  # the bar swung from theta_1 toward theta_2


def test_a_recording_that_fails_midway_is_one_line_and_leaves_no_file(
    tmp_path, cli_under_file_limit
):
    """A file-size limit stops rerun's writer mid-file (as a full disk would): exit 2, one
    `softjump record: error` line naming the path, and no .rrd or partial file left."""
    out = tmp_path / "big.rrd"
    argv = ["record", "jumper", "pillar", "--out", str(out), "--duration", "1"]
    proc = cli_under_file_limit(argv, 8 * 1024)  # below the recording's meshes and poses
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("softjump record: error: writing")
    assert str(out) in lines[0] and "File too large" in lines[0]
    assert list(tmp_path.iterdir()) == []
