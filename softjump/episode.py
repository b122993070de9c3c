"""One task episode, played by its scripted policy and sampled at a rate of simulated time.

The runner `softjump.render` (mp4) and `softjump.replay` (rerun .rrd) share: the seeded suite
environment, the domain's scripted policy (`POLICIES[task](env)` in `tasks/<domain>.py`, else
doing nothing), the frames' times, and the checks on the user's episode arguments.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from softjump import suite
from softjump.validation import InputError, in_range

_DEFAULT_DURATION_S = 5.0  # s, used when the task has no finite time limit
_MAX_DURATION_S = 600.0  # s, longest episode a video or recording may cover
_MAX_FPS = 240.0  # Hz, video
MAX_SAMPLE_RATE_HZ = 10_000.0  # Hz, recordings (columns are cheap; 10x a 1 ms control step)

Policy = Callable[[Any], np.ndarray]
FrameCallback = Callable[[Any, Any, float], None]


def check_duration_s(duration_s: float | None) -> float | None:
    """None, or a duration in s within (0, _MAX_DURATION_S]; InputError otherwise."""
    if duration_s is None:
        return None
    value = in_range("duration", duration_s, 0.0, _MAX_DURATION_S, "s")
    if value <= 0.0:
        raise InputError(f"duration must be > 0 s, got {duration_s!r}")
    return value


def check_fps(fps: float, max_hz: float = _MAX_FPS) -> float:
    """A frame rate in Hz within [1, max_hz]; InputError otherwise."""
    return in_range("fps", fps, 1.0, max_hz, "Hz")


MAX_SEED = 2**32  # exclusive: numpy's RandomState, which the tasks' `random` builds, takes less


def check_seed(seed: int) -> int:
    """An integer seed in [0, 2**32); InputError otherwise."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not (
        0 <= seed < MAX_SEED
    ):
        raise InputError(f"seed must be an integer in [0, 2**32 = {MAX_SEED}), got {seed!r}")
    return int(seed)


def check_suffix(path: str | os.PathLike, suffix: str, what: str) -> Path:
    """`path` as a Path if it ends in `suffix` (case-insensitive); InputError otherwise."""
    target = Path(path)
    if target.suffix.lower() != suffix:
        raise InputError(f"{what} must be a {suffix} file, got {str(path)!r}")
    return target


def load_env(domain: str, task: str, seed: int, task_kwargs: dict[str, Any] | None = None):
    """The suite environment for (domain, task), seeded; unknown names raise InputError.

    `task_kwargs` go to the task's factory (e.g. a fixed pillar); `seed` is its `random`.
    """
    kwargs = {"random": check_seed(seed), **(task_kwargs or {})}
    return suite.load(domain, task, task_kwargs=kwargs)


def neutral_action(action_spec, action_map=None) -> np.ndarray:
    """Doing nothing: zero on every line of a task's `action_map` (softjump.actions), else the
    zero action clipped into the spec's bounds."""
    if action_map is not None:
        return action_map.rest().astype(action_spec.dtype)
    action = np.zeros(action_spec.shape, dtype=action_spec.dtype)
    if hasattr(action_spec, "minimum"):
        action = np.clip(action, action_spec.minimum, action_spec.maximum).astype(action_spec.dtype)
    return action


def scripted_policy(domain: str, task: str, env) -> Policy:
    """The domain's `POLICIES[task](env)`, or a policy returning the neutral action."""
    factories = suite.policies(domain)
    if task in factories:
        return factories[task](env)
    action = neutral_action(env.action_spec(), getattr(env.task, "action_map", None))
    return lambda time_step: action


def episode_duration_s(env, duration_s: float | None) -> float:
    """Seconds of simulated time to cover: the request, capped by the task's time limit."""
    # dm_control keeps the limit only as a step count (no public accessor).
    limit_s = float(getattr(env, "_step_limit", math.inf)) * env.control_timestep()
    if duration_s is None:
        duration_s = limit_s if math.isfinite(limit_s) else _DEFAULT_DURATION_S
    return min(float(duration_s), limit_s, _MAX_DURATION_S)


def frame_count(duration_s: float, fps: float) -> int:
    """Frames at t = k/fps, k = 0..n-1, for a clip of `duration_s` (at least one)."""
    return max(1, round(duration_s * fps))


def robot_body(model) -> int:
    """Id of the robot: the first child of the world whose subtree has degrees of freedom."""
    for body in range(1, model.nbody):
        if model.body_parentid[body] != 0:
            continue
        subtree = np.flatnonzero(model.body_rootid == body)
        if model.body_dofnum[subtree].sum() > 0 or model.body_mocapid[body] >= 0:
            return body
    return 1 if model.nbody > 1 else 0


def run_episode(
    env,
    policy: Policy,
    duration_s: float,
    fps: float,
    on_frame: FrameCallback,
) -> dict[str, Any]:
    """Reset `env`, step it with `policy` and call `on_frame(physics, time_step, t_s)`.

    Frame k shows the state of the first control step at or after t = k/fps of simulated
    time (within half a physics step); `t_s` is that state's own time since the reset, so
    it lags k/fps by less than one control step. Stops after the last frame or when the
    episode ends, whichever comes first.
    """
    n_frames = frame_count(duration_s, fps)
    time_step = env.reset()
    physics = env.physics
    start_s = physics.time()
    tolerance_s = 0.5 * physics.model.opt.timestep
    body = robot_body(physics.model)
    start_m = physics.data.xpos[body].copy()
    trajectory_m = []
    frames = 0
    episode_return = 0.0
    ended = False
    while True:
        elapsed_s = physics.time() - start_s
        while frames < n_frames and frames / fps <= elapsed_s + tolerance_s:
            on_frame(physics, time_step, elapsed_s)
            trajectory_m.append(physics.data.xpos[body].copy())
            frames += 1
        if frames >= n_frames:
            break
        if time_step.last():
            ended = True
            break
        time_step = env.step(policy(time_step))
        episode_return += float(time_step.reward or 0.0)
    end_m = physics.data.xpos[body].copy()
    return {
        "frames": frames,
        "duration_s": frames / fps,
        "frame_rate_hz": float(fps),
        "sim_time_s": physics.time() - start_s,
        "episode_ended": ended,
        "episode_return": episode_return,
        "robot_body": physics.model.body(body).name or f"body_{body}",
        "robot_start_m": start_m,
        "robot_end_m": end_m,
        "robot_displacement_m": float(np.linalg.norm(end_m - start_m)),
        "robot_trajectory_m": np.array(trajectory_m),  # (frames, 3): body origin per frame
    }
