"""Headless mp4 rendering: decodable video, exact frame count, a camera that follows the robot.

Uses the test-only domain `tests/_media_domain.py` (a yellow ball falling freely while pushed
along x) where the image position of the ball has a known direction of motion.
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import imageio
import numpy as np
import pytest
from numpy.testing import assert_allclose

from softjump import render, suite
from softjump.cli import main
from softjump.validation import InputError

_HERE = Path(__file__).parent


def _load_media_domain():
    spec = importlib.util.spec_from_file_location("media_domain", _HERE / "_media_domain.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


MEDIA = _load_media_domain()
WIDTH, HEIGHT = 160, 120  # px
DURATION_S = 0.4  # s: the ball falls 0.78 m of its 0.95 m to the floor, no contact yet
FPS = 30.0  # Hz


@pytest.fixture
def media(monkeypatch):
    monkeypatch.setitem(suite._DOMAINS, "media", MEDIA)
    return MEDIA


def _frames(path: Path) -> list[np.ndarray]:
    with imageio.get_reader(path, format="FFMPEG") as reader:
        return list(reader.iter_data())  # len(reader) is inf for ffmpeg streams


def _ball_pixels(frame: np.ndarray) -> np.ndarray:
    """(row, column) of the yellow ball's pixels (rgba .9 .7 .1 in the model)."""
    r, g, b = (frame[..., i].astype(int) for i in range(3))
    return np.argwhere((r > 120) & (g > 80) & (b < 60) & (r > b + 80))


def test_video_decodes_with_the_expected_frames(media, tmp_path):
    out = tmp_path / "push.mp4"
    result = render.record_video(
        "media", "push", out, duration_s=DURATION_S, width=WIDTH, height=HEIGHT, fps=FPS
    )
    frames = _frames(out)
    n_frames = round(DURATION_S * FPS)
    assert result["frames"] == len(frames) == n_frames
    assert result["duration_s"] == pytest.approx(DURATION_S)
    assert all(frame.shape == (HEIGHT, WIDTH, 3) for frame in frames)
    with imageio.get_reader(out, format="FFMPEG") as reader:
        assert reader.get_meta_data()["fps"] == pytest.approx(FPS)
    # The tracking camera keeps the ball near the image centre...
    for frame in (frames[0], frames[-1]):
        rows, cols = _ball_pixels(frame).mean(axis=0)
        assert abs(rows - HEIGHT / 2) < 0.15 * HEIGHT and abs(cols - WIDTH / 2) < 0.15 * WIDTH
    # ...so the world moves behind it: late frames differ from the first one.
    change = np.abs(frames[-1].astype(float) - frames[0].astype(float)).mean()
    assert change > 5.0  # grey levels of 255
    # The robot fell by g t^2 / 2 at the last state's time (Euler: error 1/n, n >= 100).
    t_s = result["sim_time_s"]
    assert_allclose(
        result["robot_start_m"][2] - result["robot_end_m"][2],
        0.5 * MEDIA.GRAVITY_M_PER_S2 * t_s**2,
        rtol=0.011,
    )
    assert list(tmp_path.iterdir()) == [out]  # no temporary file left beside it


def test_robot_moves_down_and_right_in_a_fixed_camera(media, tmp_path):
    """Through the model's fixed `side` camera the ball falls (rows grow) and drifts in +x."""
    out = tmp_path / "side.mp4"
    height = 2 * HEIGHT  # the ball spans ~10 px
    render.record_video(
        "media",
        "push",
        out,
        duration_s=DURATION_S,
        width=2 * WIDTH,
        height=height,
        fps=FPS,
        camera="side",
    )
    frames = _frames(out)
    rows = np.array([_ball_pixels(f)[:, 0].mean() for f in frames])
    assert np.all(np.diff(rows) >= -0.5)  # never rises (half a pixel of codec noise)
    # Side camera 3 m away, 45 deg vertical field of view: HEIGHT / (2 * 3 * tan 22.5 deg)
    # pixels per metre; the drop is 0.5 g t^2 at the last frame's state.
    px_per_m = height / (2 * 3.0 * np.tan(np.radians(22.5)))
    drop_m = 0.5 * MEDIA.GRAVITY_M_PER_S2 * (round(DURATION_S * FPS) - 1) ** 2 / FPS**2
    assert rows[-1] - rows[0] == pytest.approx(drop_m * px_per_m, rel=0.15)


def test_unknown_camera_names_the_choices(media, tmp_path):
    with pytest.raises(InputError, match="'overhead'.*'side'"):
        render.record_video("media", "push", tmp_path / "a.mp4", duration_s=0.1, camera="overhead")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    ("domain", "task", "out", "kwargs", "fragment"),
    [
        ("nope", "push", "a.mp4", {}, "'nope'"),
        ("media", "nope", "a.mp4", {}, "'nope'"),
        ("media", "push", "a.rrd", {}, r"a\.rrd'"),
        ("media", "push", "a.mp4", {"width": 161}, "161"),
        ("media", "push", "a.mp4", {"height": 0}, "height"),
        ("media", "push", "a.mp4", {"fps": float("nan")}, "nan"),
        ("media", "push", "a.mp4", {"duration_s": -1.0}, "-1.0"),
        ("media", "push", "a.mp4", {"seed": -3}, "-3"),
    ],
)
def test_bad_input_raises_and_writes_nothing(media, tmp_path, domain, task, out, kwargs, fragment):
    kwargs = {"duration_s": 0.1, **kwargs}
    with pytest.raises(InputError, match=fragment):
        render.record_video(domain, task, tmp_path / out, **kwargs)
    assert list(tmp_path.iterdir()) == []


def test_interrupt_mid_episode_leaves_no_file(media, tmp_path, monkeypatch):
    """Ctrl-C while frames are being written: neither the mp4 nor its temporary remains."""
    calls = []

    def interrupting_factory(env):
        def policy(time_step):
            calls.append(1)
            if len(calls) == 5:
                raise KeyboardInterrupt
            return np.zeros(1)

        return policy

    monkeypatch.setitem(MEDIA.POLICIES, "push", interrupting_factory)
    with pytest.raises(KeyboardInterrupt):
        render.record_video(
            "media", "push", tmp_path / "a.mp4", duration_s=0.5, width=32, height=32
        )
    assert len(calls) == 5 and list(tmp_path.iterdir()) == []


def test_cli_video_json_and_exit_code(media, tmp_path, capsys):
    out = tmp_path / "push.mp4"
    argv = [
        "video",
        "media",
        "push",
        "--out",
        str(out),
        "--duration",
        "0.2",
        "--width",
        "64",
        "--height",
        "48",
        "--fps",
        "20",
        "--json",
    ]
    assert main(argv) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed["frames"] == 4 and printed["width_px"] == 64 and printed["path"] == str(out)
    assert len(_frames(out)) == 4
    missing = tmp_path / "missing.mp4"
    assert main(["video", "media", "nope", "--out", str(missing)]) == 2
    assert "'nope'" in capsys.readouterr().err and not missing.exists()


def test_package_selects_egl_without_a_display():
    env = {
        k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "MUJOCO_GL")
    }
    code = "import os, softjump, mujoco; print(os.environ['MUJOCO_GL'])"
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True
    ).stdout
    assert out.strip() == "egl"
    env["MUJOCO_GL"] = "osmesa"  # a user's choice is kept
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True
    ).stdout
    assert out.strip() == "osmesa"


def test_renders_headless_when_mujoco_was_imported_before_softjump():
    """mujoco chose its GL backend (glfw) before softjump could set MUJOCO_GL: EGL is used."""
    env = {
        k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "MUJOCO_GL")
    }
    code = (
        "import mujoco\n"
        "from softjump import render\n"
        "m = mujoco.MjModel.from_xml_string("
        '\'<mujoco><worldbody><light pos="0 0 1"/><geom size=".1"/></worldbody></mujoco>\')\n'
        "d = mujoco.MjData(m); mujoco.mj_forward(m, d)\n"
        "with render._renderer(m, 64, 48) as r:\n"
        "    r.update_scene(d); print(r.render().max())\n"
    )
    run = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=False
    )
    assert run.returncode == 0, run.stderr
    assert int(run.stdout) > 0  # the lit sphere is drawn


# --------------------------------------------------------------------------- the real domain
JUMPER_DURATION_S = 0.4  # s: snap, flight and landing on the pillar (control step 2 ms)
JUMPER_W, JUMPER_H = 320, 240  # px


def _project(model, data, camera: str, point_m, width: int, height: int) -> np.ndarray:
    """Pixel (column, row) of a world point in a camera (pinhole, MuJoCo's fovy)."""
    cam = model.camera(camera).id
    offset = data.cam_xmat[cam].reshape(3, 3).T @ (np.asarray(point_m) - data.cam_xpos[cam])
    focal_px = 0.5 * height / np.tan(0.5 * np.radians(model.cam_fovy[cam]))
    depth = -offset[2]  # MuJoCo cameras look along their -z axis
    return np.array(
        [width / 2 + focal_px * offset[0] / depth, height / 2 - focal_px * offset[1] / depth]
    )


def _window(frame: np.ndarray, centre, half: int = 5) -> np.ndarray:
    col, row = np.round(centre).astype(int)
    return frame[row - half : row + half + 1, col - half : col + half + 1].astype(float)


@pytest.fixture(scope="module")
def jumper_start():
    """The `jumper pillar` episode of seed 0 after its reset (pillar drawn, cameras placed)."""
    env = suite.load("jumper", "pillar", task_kwargs={"random": 0})
    env.reset()
    return env


def test_jumper_pillar_side_video_shows_the_robot_where_the_physics_puts_it(tmp_path, jumper_start):
    """Through the scene's fixed `side` camera the robot is drawn at its projected position."""
    out = tmp_path / "pillar_side.mp4"
    result = render.record_video(
        "jumper",
        "pillar",
        out,
        duration_s=JUMPER_DURATION_S,
        width=JUMPER_W,
        height=JUMPER_H,
        camera="side",
    )
    frames = _frames(out)
    assert result["frames"] == len(frames) == round(JUMPER_DURATION_S * FPS)
    physics = jumper_start.physics
    pixels = np.array(
        [
            _project(physics.model.ptr, physics.data.ptr, "side", p, JUMPER_W, JUMPER_H)
            for p in result["robot_trajectory_m"]
        ]
    )
    # On screen the jump spans at least the pillar's distance (projected at the start's depth).
    start = np.asarray(result["robot_trajectory_m"][0])
    beyond = start + np.array([jumper_start.task.pillar.distance_m, 0.0, 0.0])
    cam = (physics.model.ptr, physics.data.ptr, "side")
    distance_px = abs(_project(*cam, beyond, JUMPER_W, JUMPER_H)[0] - pixels[0, 0])
    assert distance_px > 20 and np.ptp(pixels[:, 0]) > 0.9 * distance_px
    for k, frame in enumerate(frames):
        # Compare with the frame whose robot is farthest away: what is at the projected spot
        # now must differ from the background seen there then.
        ref = int(np.argmax(np.linalg.norm(pixels - pixels[k], axis=1)))
        change = np.abs(_window(frame, pixels[k]) - _window(frames[ref], pixels[k])).mean()
        assert change > 30.0, (k, change)
    # It jumped at least the pillar's distance (seed 000 §3.3 task: land on the top).
    assert result["robot_end_m"][0] > jumper_start.task.pillar.distance_m


def test_jumper_pillar_tracking_video_keeps_the_robot_centred(tmp_path):
    """Default camera (the model's `tracking`, trackcom): the robot stays mid-image in flight."""
    out = tmp_path / "pillar.mp4"
    result = render.record_video(
        "jumper", "pillar", out, duration_s=JUMPER_DURATION_S, width=JUMPER_W, height=JUMPER_H
    )
    frames = _frames(out)
    assert result["frames"] == len(frames) == round(JUMPER_DURATION_S * FPS)
    centre = np.array([JUMPER_H / 2, JUMPER_W / 2])
    for frame in frames:
        bright = frame.min(axis=2) > 150  # the pale silicone body against a dark scene
        box = np.zeros_like(bright)
        box[JUMPER_H // 4 : 3 * JUMPER_H // 4, JUMPER_W // 4 : 3 * JUMPER_W // 4] = True
        robot = np.argwhere(bright & box)
        assert len(robot) > 50
        assert np.all(np.abs(np.median(robot, axis=0) - centre) < 0.05 * centre * 2)
    change = np.abs(frames[-1].astype(float) - frames[0].astype(float)).mean()
    assert change > 3.0  # the world moves behind the followed robot
    assert result["robot_displacement_m"] > 0.05


def test_duration_defaults_to_the_time_limit_set_through_task_kwargs(media, tmp_path):
    out = tmp_path / "short.mp4"
    result = render.record_video(
        "media", "push", out, width=32, height=32, task_kwargs={"time_limit": 0.2}
    )
    assert result["frames"] == len(_frames(out)) == round(0.2 * FPS)
    with pytest.raises(InputError, match="wind_speed"):
        render.record_video("media", "push", tmp_path / "b.mp4", task_kwargs={"wind_speed": 1})
    assert list(tmp_path.iterdir()) == [out]


@pytest.mark.parametrize(
    ("cameras", "expected"),
    [
        (
            '<camera name="tracking" mode="trackcom"/><camera name="follow" mode="track"/>',
            "tracking",
        ),
        (
            '<camera name="fixed_view"/><camera name="follow" mode="targetbodycom" target="robot"/>',
            "follow",
        ),
        ("", None),  # no camera: a free camera tracking the robot body
    ],
)
def test_tracking_camera_choice(cameras, expected):
    import mujoco

    xml = f"""<mujoco><worldbody><geom name="floor" type="plane" size="1 1 .1"/>
      <body name="prop" pos="1 0 0"><geom size=".1"/></body>
      <body name="robot" pos="0 0 .2"><freejoint/><geom size=".05"/>{cameras}</body>
    </worldbody></mujoco>"""
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    cam = render._camera(model, data, "tracking")
    if expected is None:
        assert cam.type == mujoco.mjtCamera.mjCAMERA_TRACKING
        assert cam.trackbodyid == model.body("robot").id  # the first world child that moves
        assert cam.distance == pytest.approx(max(20 * 0.05, 0.1))  # 20 robot radii
    else:
        assert cam.type == mujoco.mjtCamera.mjCAMERA_FIXED
        assert model.camera(cam.fixedcamid).name == expected


def test_a_video_write_that_fails_midway_keeps_the_old_file(tmp_path, cli_under_file_limit):
    """A file-size limit kills ffmpeg mid-write (as a full disk would): the command exits 2 with
    one line, the previous video survives and no partial file is left."""
    out = tmp_path / "keep.mp4"
    out.write_bytes(b"previous video")
    argv = ["video", "jumper", "pillar", "--out", str(out), "--duration", "1"]
    proc = cli_under_file_limit(argv, 4 * 1024)  # below the 1 s clip (12 kB), above all else
    assert proc.returncode == 2, proc.stderr
    assert "failed" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert out.read_bytes() == b"previous video"
    assert [p.name for p in tmp_path.iterdir()] == ["keep.mp4"]
