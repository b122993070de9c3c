"""Headless mp4 of one task episode, filmed by a camera that follows the robot.

Works for any domain of `softjump.suite`: it plays the domain's scripted policy
(`POLICIES[task](env)` in `tasks/<domain>.py`, else a neutral action) and samples frames at a
fixed rate of *simulated* time. The episode loop is `softjump.episode`, shared with `softjump.replay`.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np

import softjump  # noqa: F401  (sets MUJOCO_GL=egl without a display, before mujoco loads)
from softjump import episode, jsonio
from softjump.validation import InputError, in_range

# Camera and episode defaults (presentation, not physics).
_MAX_IMAGE_SIDE = 4096  # px
_FREE_CAMERA_DISTANCE_PER_SIZE = 20.0  # camera distance / robot bounding radius
_FREE_CAMERA_MIN_DISTANCE_M = 0.1  # m
_FREE_CAMERA_AZIMUTH_DEG = 90.0  # deg: looks along +y, so motion in x runs across the image
_FREE_CAMERA_ELEVATION_DEG = -15.0  # deg


# --------------------------------------------------------------------------- rendering
def _named_camera(model, camera: str) -> int:
    """Id of the model's camera `camera`; InputError naming the choices if there is none."""
    import mujoco

    cam_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
    if cam_id < 0:
        names = [model.camera(i).name for i in range(model.ncam)]
        raise InputError(f"unknown camera {camera!r}; the model has {names} and 'tracking'")
    return cam_id


def _camera(model, data, camera: str):
    """An MjvCamera: the model's `tracking` camera, a named one, or a free tracking camera."""
    import mujoco

    cam = mujoco.MjvCamera()
    if camera != "tracking":
        cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        cam.fixedcamid = _named_camera(model, camera)
        return cam
    cam_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, "tracking")
    if cam_id < 0:  # else the model's first camera that follows a body (e.g. named `track`)
        fixed = int(mujoco.mjtCamLight.mjCAMLIGHT_FIXED)
        following = [i for i in range(model.ncam) if model.cam_mode[i] != fixed]
        cam_id = following[0] if following else -1
    if cam_id >= 0:
        cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        cam.fixedcamid = cam_id
        return cam
    body = episode.robot_body(model)
    subtree = model.body_rootid == body
    geoms = np.flatnonzero(subtree[model.geom_bodyid])
    size_m = 0.0
    for geom in geoms:
        offset = np.linalg.norm(data.geom_xpos[geom] - data.subtree_com[body])
        size_m = max(size_m, offset + model.geom_rbound[geom])
    cam.type = mujoco.mjtCamera.mjCAMERA_TRACKING
    cam.trackbodyid = body
    cam.distance = max(_FREE_CAMERA_DISTANCE_PER_SIZE * size_m, _FREE_CAMERA_MIN_DISTANCE_M)
    cam.azimuth = _FREE_CAMERA_AZIMUTH_DEG
    cam.elevation = _FREE_CAMERA_ELEVATION_DEG
    return cam


@contextlib.contextmanager
def _renderer(model, width: int, height: int) -> Iterator[Any]:
    """A mujoco.Renderer without MSAA (and room for the frame size); the model is restored."""
    import mujoco
    from mujoco.rendering.classic import gl_context

    saved = (model.vis.quality.offsamples, model.vis.global_.offwidth, model.vis.global_.offheight)
    model.vis.quality.offsamples = 0
    model.vis.global_.offwidth = max(width, saved[1])
    model.vis.global_.offheight = max(height, saved[2])
    # mujoco picked its GL backend at import; if that happened before softjump set MUJOCO_GL
    # and there is no display, fall back to EGL for this renderer.
    headless = not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
    swap = headless and getattr(gl_context, "_MUJOCO_GL", "egl") not in ("egl", "osmesa")
    original = getattr(gl_context, "GLContext", None)
    renderer = None
    try:
        if swap:
            from mujoco.egl import GLContext as EglContext

            gl_context.GLContext = EglContext
        renderer = mujoco.Renderer(model, height=height, width=width)
    except Exception as err:  # noqa: BLE001 (OpenGL, EGL and MuJoCo each raise their own)
        backend = os.environ.get("MUJOCO_GL")
        setting = f"MUJOCO_GL={backend!r}" if backend is not None else "MUJOCO_GL unset"
        reason = " ".join(str(err).split()) or type(err).__name__
        raise InputError(
            f"cannot render with {setting}: {type(err).__name__}: {reason}; use MUJOCO_GL=egl "
            "(headless) or glfw (a display)"
        ) from None
    finally:
        if swap:
            gl_context.GLContext = original
        (
            model.vis.quality.offsamples,
            model.vis.global_.offwidth,
            model.vis.global_.offheight,
        ) = saved
    try:
        yield renderer
    finally:
        renderer.close()


def _check_image_side(name: str, value: int) -> int:
    """An even frame side in px (libx264 with yuv420p needs even sizes); InputError otherwise."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise InputError(f"{name} must be an integer number of pixels, got {value!r}")
    if not 16 <= value <= _MAX_IMAGE_SIDE or value % 2:
        raise InputError(
            f"{name} must be an even number in [16, {_MAX_IMAGE_SIDE}] px, got {value!r}"
        )
    return int(value)


def _check_written_video(path: Path, frames: int, target: Path) -> None:
    """OSError unless `path` decodes to `frames` frames (imageio does not report an ffmpeg
    that died mid-write, e.g. on a full disk), so a broken video never replaces `target`."""
    import imageio

    try:
        with imageio.get_reader(path, format="FFMPEG") as reader:
            written = reader.count_frames()
    except (OSError, RuntimeError, ValueError) as err:
        raise OSError(
            f"writing {str(target)!r} failed: ffmpeg stopped before finishing the file (full "
            "disk or file size limit?); the previous file, if any, is kept"
        ) from err
    if written != frames:
        raise OSError(
            f"writing {str(target)!r} failed: {written} of {frames} frames reached the file"
        )


class _Mp4:
    """Frames appended to an imageio writer, counted (the check after the write)."""

    def __init__(self, writer):
        self.writer, self.frames = writer, 0

    def append(self, image: np.ndarray) -> None:
        self.writer.append_data(image)
        self.frames += 1


@contextlib.contextmanager
def _mp4_writer(target: Path, fps: float) -> Iterator[_Mp4]:
    """An H.264 mp4 writer into a temporary beside `target`, renamed onto it only once the
    file decodes to every frame appended (no partial file on error or Ctrl-C)."""
    import imageio

    with contextlib.ExitStack() as stack:
        tmp = stack.enter_context(jsonio.atomic_path(target))
        writer = imageio.get_writer(
            tmp,
            format="FFMPEG",
            mode="I",
            fps=fps,
            codec="libx264",
            pixelformat="yuv420p",
            macro_block_size=2,
            ffmpeg_log_level="error",
        )
        # imageio's own __exit__ skips close() on an exception, leaving ffmpeg to write the
        # temporary after atomic_path removed it: close it on every exit, before that removal.
        stack.callback(writer.close)
        mp4 = _Mp4(writer)
        yield mp4
        writer.close()  # flush ffmpeg, then check what it wrote before the rename
        _check_written_video(tmp, mp4.frames, target)


def _frame(renderer, data, cam) -> np.ndarray:
    """One rendered image of `data` from `cam`, without shadows (llvmpipe: 4x faster)."""
    import mujoco

    renderer.update_scene(data, cam)
    renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
    return renderer.render()


def record_simulation(
    run: Callable[[Callable[[Any, Any], None]], Any],
    out_path: str | os.PathLike,
    *,
    width: int = 640,
    height: int = 480,
    fps: float = 30,
    camera: str = "tracking",
    slowdown: float = 1.0,
) -> tuple[dict[str, Any], Any]:
    """Film a simulation that is not a task episode (e.g. `softjump.jumper.hop.hop`).

    Args:
        run: called as `run(on_step)`; it simulates, calling `on_step(model, data)` (raw
            mujoco objects) after each stretch of steps it takes; frames are taken whenever
            data.time has passed the next multiple of 1 / (fps * slowdown) s, so the stretches
            must be shorter than that.
        out_path: the .mp4 to write (atomically).
        width, height, fps, camera, slowdown: as `record_video`.

    Returns:
        (the video's figures, whatever `run` returned).
    """
    target = episode.check_suffix(out_path, ".mp4", "video output")
    fps = episode.check_fps(fps)
    slowdown = in_range("slowdown", slowdown, 1.0, 100.0, "")
    sample_hz = episode.check_fps(fps * slowdown)
    width = _check_image_side("width", width)
    height = _check_image_side("height", height)
    view: dict[str, Any] = {}
    with _mp4_writer(target, fps) as mp4, contextlib.ExitStack() as stack:

        def on_step(model, data) -> None:
            if "renderer" not in view:
                view["camera"] = _camera(model, data, camera)
                view["renderer"] = stack.enter_context(_renderer(model, width, height))
                view["t0"] = float(data.time)
            if data.time - view["t0"] < mp4.frames / sample_hz:
                return
            mp4.append(_frame(view["renderer"], data, view["camera"]))
            body = episode.robot_body(model)
            view.setdefault("path", []).append(data.xpos[body].copy())

        result = run(on_step)
        if not mp4.frames:
            raise InputError("the simulation took no step: nothing to film")
    return {
        "path": str(target),
        "width_px": width,
        "height_px": height,
        "camera": camera,
        "frame_rate_hz": float(fps),
        "slowdown": slowdown,
        "frames": mp4.frames,
        "duration_s": mp4.frames / fps,
        "sample_rate_hz": sample_hz,
        "robot_trajectory_m": np.array(view["path"]),
    }, result


def record_video(
    domain: str,
    task: str,
    out_path: str | os.PathLike,
    *,
    seed: int = 0,
    duration_s: float | None = None,
    width: int = 640,
    height: int = 480,
    fps: float = 30,
    camera: str = "tracking",
    task_kwargs: dict[str, Any] | None = None,
    slowdown: float = 1.0,
) -> dict[str, Any]:
    """Render one scripted episode of `domain`/`task` headless and write it as an mp4.

    Args:
        domain, task: a pair of `softjump.suite.ALL_TASKS`.
        out_path: the .mp4 to write (atomically: no partial file on error or Ctrl-C).
        seed: episode seed (the task's `random`).
        duration_s: simulated seconds to film (s); None: the task's time limit.
        width, height: frame size (px, even).
        fps: playback rate of the mp4 (Hz); with `slowdown` s the frames sample simulated time at
            fps * s.
        camera: "tracking" (the model's camera named `tracking`, else its first camera that
            follows a body, else a free camera tracking the robot) or a camera name.
        task_kwargs: extra keyword arguments of the task's factory.
        slowdown: slow motion factor: frames are taken at fps * slowdown per simulated second
            and play at fps (a 1 ms snap needs it).

    Returns:
        frames, duration_s, path, frame size, episode figures and the robot body's position
        in each frame (`robot_trajectory_m`, frames x 3).
    """
    target = episode.check_suffix(out_path, ".mp4", "video output")
    duration_s = episode.check_duration_s(duration_s)
    fps = episode.check_fps(fps)
    slowdown = in_range("slowdown", slowdown, 1.0, 100.0, "")
    episode.check_fps(fps * slowdown)
    width = _check_image_side("width", width)
    height = _check_image_side("height", height)
    env = episode.load_env(domain, task, seed, task_kwargs)
    if camera != "tracking":
        _named_camera(env.physics.model.ptr, camera)  # fail before any file is opened
    policy = episode.scripted_policy(domain, task, env)
    clip_s = episode.episode_duration_s(env, duration_s)

    with _mp4_writer(target, fps) as mp4, contextlib.ExitStack() as stack:
        view = {}

        def on_frame(physics, time_step, t_s):
            model, data = physics.model.ptr, physics.data.ptr
            if "renderer" not in view:  # after the reset: a task may rebuild its model there
                view["camera"] = _camera(model, data, camera)
                view["renderer"] = stack.enter_context(_renderer(model, width, height))
            mp4.append(_frame(view["renderer"], data, view["camera"]))

        result = episode.run_episode(env, policy, clip_s, fps * slowdown, on_frame)
    # run_episode's rate and duration are the sampling's, in simulated time; the file's differ
    # by the slowdown.
    sample_rate_hz, clip_s = result.pop("frame_rate_hz"), result.pop("duration_s")
    return {
        "slowdown": slowdown,
        "path": str(target),
        "domain": domain,
        "task": task,
        "seed": seed,
        "width_px": width,
        "height_px": height,
        "camera": camera,
        "frame_rate_hz": float(fps),  # playback rate of the mp4
        "duration_s": result["frames"] / fps,  # playback length of the mp4
        "sample_rate_hz": sample_rate_hz,  # frames per simulated second
        "clip_sim_s": clip_s,
        **result,
    }
