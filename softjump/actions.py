"""One action contract for every softjump task: normalised actions in [-1, 1] per physical line.

dm_control's benchmark convention: a task's action spec is bounded to [-1, 1] and each element is
mapped linearly onto its line's physical range (-1 -> low, +1 -> high: a pressure line's 0 Pa to
its supply maximum, a lift stage's stroke). An action of the wrong shape, or with a non-finite
element, raises `ActionError` naming the task and the element; finite actions outside [-1, 1]
are clipped to it (dm_control's rule for bounded specs) and the clip is recorded
(`ActionMap.last_clipped`), so a task can report it.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from dm_env import specs

from softjump.validation import InputError

LOW, HIGH = -1.0, 1.0  # the normalised action range (dm_control's benchmark contract)


class ActionError(InputError):
    """An action a task cannot take: wrong shape or a non-finite element."""


@dataclasses.dataclass
class ActionMap:
    """Names and physical ranges (SI) of a task's action elements, and the last clip."""

    task: str  # "domain/task", for messages
    names: tuple[str, ...]  # one per element, unit-suffixed (`line_1_pa`, `lift_m`)
    low: np.ndarray  # physical value at -1
    high: np.ndarray  # physical value at +1
    last_clipped: np.ndarray = dataclasses.field(init=False)

    def __post_init__(self):
        self.low = np.asarray(self.low, dtype=float).reshape(-1)
        self.high = np.asarray(self.high, dtype=float).reshape(-1)
        n = len(self.names)
        if self.low.shape != (n,) or self.high.shape != (n,):
            raise ValueError(f"{self.task}: {n} names but ranges of shape {self.low.shape}")
        if not np.all(self.high > self.low):
            raise ValueError(f"{self.task}: every range must have high > low")
        self.last_clipped = np.zeros(n, dtype=bool)
        self._span = self.high - self.low

    def spec(self) -> specs.BoundedArray:
        """The task's action spec: [-1, 1] per element, named by the elements' names."""
        n = len(self.names)
        return specs.BoundedArray(
            (n,), np.float64, np.full(n, LOW), np.full(n, HIGH), name="\t".join(self.names)
        )

    def to_physical(self, action) -> np.ndarray:
        """Check, clip and map a normalised action to SI values (records the clip)."""
        try:
            a = np.asarray(action, dtype=float)
        except (TypeError, ValueError):
            a = None
        n = len(self.names)
        if a is None or a.shape != (n,):
            got = f"shape {a.shape}" if a is not None else f"{action!r}"
            raise ActionError(
                f"{self.task}: action must be {n} numbers ({', '.join(self.names)}), got {got}"
            )
        if not np.isfinite(a).all():
            i = int(np.flatnonzero(~np.isfinite(a))[0])
            raise ActionError(
                f"{self.task}: action element {i} ({self.names[i]}) must be finite, got {float(a[i])!r}"
            )
        clipped = np.minimum(np.maximum(a, LOW), HIGH)  # np.clip's values, without its wrapper
        self.last_clipped = clipped != a
        return self.low + (clipped - LOW) * self._span / (HIGH - LOW)

    def rest(self) -> np.ndarray:
        """The action that commands zero on every line (within its range): doing nothing."""
        return self.to_normalised(np.zeros(len(self.names)))

    def to_normalised(self, physical) -> np.ndarray:
        """The normalised action that commands `physical` (SI; clipped to the ranges)."""
        p = np.clip(np.asarray(physical, dtype=float), self.low, self.high)
        return LOW + (p - self.low) * (HIGH - LOW) / (self.high - self.low)
