"""Rerun recordings (.rrd) of one task episode: geometry, body poses and scalar channels.

Layout of a recording (timelines `sim_time`, a duration in s, and `frame`, a sequence):
- `world`: static z-up view coordinates.
- `world/<body>`: the body's pose in the world frame (one transform per frame; static bodies
  once, as static data).
- `world/<body>/<geom>`: a static mesh in the body frame (MuJoCo mesh data, or the primitive
  tessellated with trimesh) with its static body-frame transform.
- `channels/reward`, `channels/action/<actuator>`, `channels/observation/<key>[/<i>]`,
  `channels/physics/<name>`: scalars (the last from `Physics.scalar_channels()` when the
  domain defines it).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np

from softjump import episode, jsonio
from softjump.geom_meshes import drawn_geoms, geom_mesh, geom_rgba, wxyz_to_xyzw
from softjump.validation import InputError

_APPLICATION_ID = "softjump"
_TIMELINE = "sim_time"
_FRAME_TIMELINE = "frame"
_MAX_OBSERVATION_ELEMENTS = 64  # elements per observation key logged as scalar channels


def _name(model, kind: str, index: int) -> str:
    import rerun as rr

    name = getattr(model, kind)(index).name or f"{kind}_{index}"
    return rr.escape_entity_path_part(name)


# --------------------------------------------------------------------------- recording
def _observation_scalars(observation) -> dict[str, float]:
    scalars = {}
    for key, value in observation.items():
        flat = np.asarray(value, dtype=float).ravel()
        if flat.size == 1:
            scalars[f"observation/{key}"] = float(flat[0])
        else:
            for i, element in enumerate(flat[:_MAX_OBSERVATION_ELEMENTS]):
                scalars[f"observation/{key}/{i}"] = float(element)
    return scalars


def _log_recording(recording, model, geoms, times, xpos, xquat, channels) -> tuple[int, int]:
    """Log the static geometry, the body poses and the channels; (meshes, moving bodies)."""
    import rerun as rr
    import trimesh

    recording.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    meshes = 0
    for geom in geoms:
        mesh = geom_mesh(model, geom)
        if mesh is None:
            continue
        vertices, triangles = mesh
        normals = trimesh.Trimesh(vertices, triangles, process=False).vertex_normals
        body_path = _name(model, "body", model.geom_bodyid[geom])
        path = f"world/{body_path}/{_name(model, 'geom', geom)}"
        recording.log(
            path,
            rr.Transform3D(
                translation=model.geom_pos[geom],
                quaternion=rr.Quaternion(xyzw=wxyz_to_xyzw(model.geom_quat[geom])),
            ),
            rr.Mesh3D(
                vertex_positions=vertices,
                triangle_indices=triangles,
                vertex_normals=np.asarray(normals, dtype=np.float32),
                albedo_factor=geom_rgba(model, geom),
            ),
            static=True,
        )
        meshes += 1
    indexes = [
        rr.TimeColumn(_TIMELINE, duration=times),
        rr.TimeColumn(_FRAME_TIMELINE, sequence=np.arange(times.size)),
    ]
    moving = 0
    for body in range(model.nbody):
        path = f"world/{_name(model, 'body', body)}"
        if model.body_weldid[body] == 0 and model.body_mocapid[body] < 0:
            recording.log(
                path,
                rr.Transform3D(
                    translation=xpos[0, body],
                    quaternion=rr.Quaternion(xyzw=wxyz_to_xyzw(xquat[0, body])),
                ),
                static=True,
            )
            continue
        recording.send_columns(
            path,
            indexes=indexes,
            columns=rr.Transform3D.columns(
                translation=xpos[:, body], quaternion=wxyz_to_xyzw(xquat[:, body])
            ),
        )
        moving += 1
    for key, samples in channels.items():
        t, value = np.asarray(samples).T
        recording.send_columns(
            f"channels/{key}",
            indexes=[rr.TimeColumn(_TIMELINE, duration=t)],
            columns=rr.Scalars.columns(scalars=value),
        )
    return meshes, moving


def record_rerun(
    domain: str,
    task: str,
    out_path: str | os.PathLike,
    *,
    seed: int = 0,
    duration_s: float | None = None,
    fps: float = 60,
    task_kwargs: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """Run one scripted episode of `domain`/`task` and write a rerun .rrd of it.

    Args:
        domain, task: a pair of `softjump.suite.ALL_TASKS`.
        out_path: the .rrd to write (atomically: no partial file on error or Ctrl-C).
        seed: episode seed (the task's `random`).
        duration_s: simulated seconds to record (s); None: the task's time limit.
        fps: samples per second of simulated time (Hz) for poses and channels, at most the
            task's control rate.
        task_kwargs: extra keyword arguments of the task's factory.

    Returns:
        frames, duration_s, path, the channel names and counts of bodies and meshes.
    """
    import rerun as rr

    target = episode.check_suffix(out_path, ".rrd", "recording output")
    duration_s = episode.check_duration_s(duration_s)
    fps = episode.check_fps(fps, episode.MAX_SAMPLE_RATE_HZ)
    env = episode.load_env(domain, task, seed, task_kwargs)
    control_hz = 1.0 / env.control_timestep()
    if fps > control_hz * (1 + 1e-9):
        raise InputError(
            f"fps must be <= {control_hz:g} Hz (the task's control rate: no new state between "
            f"control steps), got {fps!r}"
        )
    policy = episode.scripted_policy(domain, task, env)
    clip_s = episode.episode_duration_s(env, duration_s)

    times_s: list[float] = []
    poses: list[tuple[np.ndarray, np.ndarray]] = []
    channels: dict[str, list[tuple[float, float]]] = {}
    state: dict[str, Any] = {}

    def on_frame(physics, time_step, t_s):
        if not times_s:
            state["model"] = physics.model.ptr
        data = physics.data
        times_s.append(t_s)
        poses.append((np.array(data.xpos), np.array(data.xquat)))
        values = _observation_scalars(time_step.observation)
        if time_step.reward is not None:
            values["reward"] = float(time_step.reward)
        for actuator in range(physics.model.nu):  # the action applied to reach this state
            name = physics.model.id2name(actuator, "actuator") or str(actuator)
            values[f"action/{name}"] = float(data.ctrl[actuator])
        if hasattr(physics, "scalar_channels"):
            for key, value in physics.scalar_channels().items():
                values[f"physics/{key}"] = float(value)
        for key, value in values.items():
            channels.setdefault(key, []).append((t_s, value))

    result = episode.run_episode(env, policy, clip_s, fps, on_frame)
    model = state["model"]
    times = np.asarray(times_s)
    xpos = np.stack([p for p, _ in poses])  # (frames, nbody, 3)
    xquat = np.stack([q for _, q in poses])  # (frames, nbody, 4), wxyz
    geoms = drawn_geoms(model)

    # Logged into memory, then written by Python through atomic_path: a failing disk is then an
    # OSError here (rerun's own file sink can hang when its writer dies).
    recording = rr.RecordingStream(_APPLICATION_ID)
    memory = recording.memory_recording()
    try:
        recording.send_recording_name(f"{domain} {task} seed {seed}")
        meshes, moving = _log_recording(recording, model, geoms, times, xpos, xquat, channels)
        recording.flush()
        data = memory.drain_as_bytes()
    finally:
        recording.disconnect()
    with jsonio.atomic_path(target) as tmp:
        try:
            tmp.write_bytes(data)
        except OSError as err:
            raise OSError(f"writing {str(target)!r} failed: {err.strerror or err}") from err
    return {
        "path": str(target),
        "domain": domain,
        "task": task,
        "seed": seed,
        **result,
        "bodies": int(model.nbody),
        "moving_bodies": moving,
        "meshes": meshes,
        "channels": sorted(f"channels/{key}" for key in channels),
    }


# --------------------------------------------------------------------------- reading back
def check_rrd(path: str | os.PathLike) -> Path:
    """`path` as a Path if it is an existing .rrd holding a recording; InputError otherwise."""
    from rerun.chunk import RrdReader

    target = episode.check_suffix(path, ".rrd", "recording")
    if not target.is_file():
        raise InputError(f"recording {str(path)!r} does not exist")
    try:
        recordings = RrdReader(target).recordings()
    except RuntimeError as err:  # rerun's error for a damaged or foreign file
        raise InputError(f"recording {str(path)!r} is not a readable .rrd: {err}") from None
    if not recordings:
        raise InputError(f"recording {str(path)!r} holds no rerun recording")
    return target


def read_rerun(path: str | os.PathLike) -> dict[str, Any]:
    """What a .rrd holds, per entity: static meshes, pose samples and scalar channels.

    Returns:
        `meshes`: {entity: {"vertices": (n, 3), "triangles": (m, 3)}} (static),
        `static_transforms`: {entity: (translation_m, quaternion_xyzw)},
        `poses`: {entity: {"time_s", "frame", "translation_m", "quaternion_xyzw"}},
        `channels`: {entity: {"time_s", "value"}}, `frames`: the most pose samples of an
        entity.
    """
    from rerun.chunk import RrdReader

    target = check_rrd(path)
    try:
        chunks = list(RrdReader(target).stream())
    except RuntimeError as err:  # rerun's error for a damaged or foreign file
        raise InputError(f"recording {str(path)!r} is not a readable .rrd: {err}") from None
    meshes: dict[str, dict[str, np.ndarray]] = {}
    poses: dict[str, dict[str, list]] = {}
    channels: dict[str, dict[str, list]] = {}
    static_transforms: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    for chunk in chunks:
        batch = chunk.to_record_batch()
        columns = {name: batch.column(name) for name in batch.schema.names}
        entity = chunk.entity_path.lstrip("/")
        if "Mesh3D:vertex_positions" in columns:
            meshes[entity] = {
                "vertices": _rows(columns["Mesh3D:vertex_positions"])[0],
                "triangles": _rows(columns["Mesh3D:triangle_indices"])[0],
            }
        if "Transform3D:translation" in columns and chunk.is_static:
            static_transforms[entity] = (
                _rows(columns["Transform3D:translation"])[-1][0],
                _rows(columns["Transform3D:quaternion"])[-1][0],
            )
        if "Transform3D:translation" in columns and _TIMELINE in columns:
            entry = poses.setdefault(
                entity, {"time_s": [], "frame": [], "translation_m": [], "quaternion_xyzw": []}
            )
            entry["time_s"].extend(_seconds(columns[_TIMELINE]))
            frame = columns.get(_FRAME_TIMELINE)  # absent in files not written here: -1
            entry["frame"].extend(frame.to_pylist() if frame else [-1] * batch.num_rows)
            entry["translation_m"].extend(r[0] for r in _rows(columns["Transform3D:translation"]))
            entry["quaternion_xyzw"].extend(r[0] for r in _rows(columns["Transform3D:quaternion"]))
        if "Scalars:scalars" in columns and _TIMELINE in columns:
            entry = channels.setdefault(entity, {"time_s": [], "value": []})
            entry["time_s"].extend(_seconds(columns[_TIMELINE]))
            entry["value"].extend(float(r[0]) for r in _rows(columns["Scalars:scalars"]))
    pose_arrays = {e: _sorted_arrays(v) for e, v in poses.items()}
    channel_arrays = {e: _sorted_arrays(v) for e, v in channels.items()}
    frames = max((len(v["time_s"]) for v in pose_arrays.values()), default=0)
    return {
        "meshes": meshes,
        "static_transforms": static_transforms,
        "poses": pose_arrays,
        "channels": channel_arrays,
        "frames": frames,
    }


def _rows(column) -> list[np.ndarray]:
    """Each row of an arrow list column (the instances logged in one sample) as an array."""
    return [np.asarray(row, dtype=float) for row in column.to_pylist()]


def _seconds(column) -> list[float]:
    """A duration/timestamp arrow column as seconds."""
    import pyarrow as pa

    if pa.types.is_duration(column.type) or pa.types.is_timestamp(column.type):
        nanoseconds = column.cast(pa.int64()).to_numpy(zero_copy_only=False)
        return (np.asarray(nanoseconds) * 1e-9).tolist()
    return [float(v) for v in column.to_pylist()]


def _sorted_arrays(entry: dict[str, list]) -> dict[str, np.ndarray]:
    order = np.argsort(entry["time_s"], kind="stable")
    return {key: np.asarray(values)[order] for key, values in entry.items()}


# --------------------------------------------------------------------------- viewer
def open_viewer(path: str | os.PathLike) -> subprocess.Popen:
    """Spawn the rerun viewer on an existing .rrd (the viewer runs on after this returns).

    The viewer is a desktop window: without a display (DISPLAY / WAYLAND_DISPLAY, as on a
    headless machine) it could not open, so that is an error here rather than a viewer that
    dies after softjump reported it open.
    """
    target = check_rrd(path)
    if sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        raise InputError(
            f"no display to open the rerun viewer on (DISPLAY and WAYLAND_DISPLAY are unset); "
            f"copy {str(target)!r} to a desktop and run `rerun {target.name}` there"
        )
    return subprocess.Popen([sys.executable, "-m", "rerun", str(target)])
