"""Gymnasium environments for every softjump suite task: `import softjump.gym` registers them.

Ids are `softjump/<Domain><Task>-v0` in CamelCase (`softjump/JumperPillar-v0`,
`softjump/BhsbaSwing-v0`), one per `softjump.suite.ALL_TASKS`. Spaces come from the dm_control
specs of the environment at construction (the action bounds are the task's own, whatever they
are), observations are flattened into one Box unless `flatten_observations=False` (a Dict),
`reset(seed=...)` seeds the dm_control task's RandomState, and `render_mode="rgb_array"`
renders through MuJoCo (EGL on a headless machine, set by `softjump/__init__.py`).
Needs the `gym` extra: `pip install 'softjump[gym]'`.
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium
import numpy as np
from gymnasium import spaces

from softjump import suite

NAMESPACE = "softjump"
_RENDER_HEIGHT, _RENDER_WIDTH = 480, 640  # px; the scenes' offscreen buffer is 640 x 480


def env_id(domain: str, task: str) -> str:
    """`softjump/<Domain><Task>-v0` for a suite task (`bottle_escape` -> `BottleEscape`)."""

    def camel(name: str) -> str:
        return "".join(part.capitalize() for part in name.split("_"))

    return f"{NAMESPACE}/{camel(domain)}{camel(task)}-v0"


def _box(spec, dtype=np.float64) -> spaces.Box:
    """A Box for a dm_env spec: its bounds where it has them, else unbounded."""
    shape = tuple(spec.shape)
    if hasattr(spec, "minimum"):
        low = np.broadcast_to(np.asarray(spec.minimum, dtype), shape)
        high = np.broadcast_to(np.asarray(spec.maximum, dtype), shape)
        return spaces.Box(low=low.copy(), high=high.copy(), shape=shape, dtype=dtype)
    return spaces.Box(low=-np.inf, high=np.inf, shape=shape, dtype=dtype)


class SoftjumpEnv(gymnasium.Env):
    """One softjump dm_control task as a Gymnasium environment."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 50}

    def __init__(
        self,
        domain: str,
        task: str,
        task_kwargs: dict[str, Any] | None = None,
        environment_kwargs: dict[str, Any] | None = None,
        flatten_observations: bool = True,
        render_mode: str | None = None,
        render_height: int = _RENDER_HEIGHT,
        render_width: int = _RENDER_WIDTH,
        camera_id: int | str = 0,
    ):
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self.dm_env = suite.load(domain, task, task_kwargs, environment_kwargs)
        self.domain, self.task = domain, task
        self.render_mode = render_mode
        self._render_size = (int(render_height), int(render_width))
        self._camera_id = camera_id
        self._flatten = flatten_observations
        self.metadata = {**self.metadata, "render_fps": round(1.0 / self.dm_env.control_timestep())}
        self._action_spec = self.dm_env.action_spec()
        self.action_space = _box(self._action_spec, np.dtype(self._action_spec.dtype))
        # The last dm_env TimeStep (for suite.policies); some tasks set up what they observe
        # per episode, so the spec is read after a first reset.
        self.time_step = self.dm_env.reset()
        obs_spec = self.dm_env.observation_spec()
        self._obs_keys = list(obs_spec)
        if flatten_observations:
            size = sum(int(np.prod(s.shape)) for s in obs_spec.values())
            self.observation_space = spaces.Box(-np.inf, np.inf, (size,), np.float64)
        else:
            self.observation_space = spaces.Dict({k: _box(s) for k, s in obs_spec.items()})
        self._closed = False

    def _observation(self, observation) -> np.ndarray | dict[str, np.ndarray]:
        if self._flatten:
            return np.concatenate(
                [np.asarray(observation[k], np.float64).ravel() for k in self._obs_keys]
            )
        return {
            k: np.array(observation[k], np.float64).reshape(self.observation_space[k].shape)
            for k in self._obs_keys
        }

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """A new episode; with `seed`, the dm_control task draws it from RandomState(seed)."""
        super().reset(seed=seed)
        if seed is not None:
            self.dm_env.task._random = np.random.RandomState(seed)
        time_step = self.time_step = self.dm_env.reset()
        return self._observation(time_step.observation), {}

    def step(self, action):
        action = np.asarray(action, dtype=self._action_spec.dtype).reshape(self._action_spec.shape)
        time_step = self.time_step = self.dm_env.step(action)
        reward = float(time_step.reward or 0.0)
        last = time_step.last()
        terminated = bool(last and time_step.discount == 0.0)
        truncated = bool(last and not terminated)  # dm_control's time limit
        info = {"discount": float(time_step.discount)}
        return self._observation(time_step.observation), reward, terminated, truncated, info

    def render(self) -> np.ndarray | None:
        """An (H, W, 3) uint8 frame from `camera_id` (rgb_array mode), else None."""
        if self.render_mode != "rgb_array":
            return None
        height, width = self._render_size
        return self.dm_env.physics.render(height, width, camera_id=self._camera_id)

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            self.dm_env.close()


def register_all() -> tuple[str, ...]:
    """Register every suite task (idempotent); returns the ids."""
    ids = []
    for domain, task in suite.ALL_TASKS:
        name = env_id(domain, task)
        if name not in gymnasium.registry:
            gymnasium.register(
                id=name,
                entry_point="softjump.gym:SoftjumpEnv",
                kwargs={"domain": domain, "task": task},
            )
        ids.append(name)
    return tuple(ids)


ENV_IDS = register_all()
