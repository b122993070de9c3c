"""A one-line progress bar on stderr for long 3D solves (silent when disabled)."""

from __future__ import annotations

import sys
import time


class Progress:
    """`update(done, note)` redraws `[#####.....] done/total label note (elapsed s)`."""

    def __init__(self, total: float, label: str, enabled: bool = True, stream=None) -> None:
        self.total = max(float(total), 1e-30)
        self.label = label
        self.enabled = enabled
        self.stream = stream if stream is not None else sys.stderr
        self.t0 = time.perf_counter()
        self.done = 0.0

    def update(self, done: float, note: str = "") -> None:
        """Redraw the bar at `done` of `total`."""
        if not self.enabled:
            return
        frac = min(max(done / self.total, 0.0), 1.0)
        bar = "#" * int(20 * frac)
        elapsed = time.perf_counter() - self.t0
        self.stream.write(
            f"\r[{bar:<20}] {100 * frac:5.1f}% {self.label} {note:<30} {elapsed:6.1f} s"
        )
        self.stream.flush()

    def step(self, note: str = "") -> None:
        """One more unit of work done."""
        self.done += 1.0
        self.update(self.done, note)

    def close(self, note: str = "done") -> None:
        """Draw the full bar and end the line."""
        if self.enabled:
            self.update(self.total, note)
            self.stream.write("\n")
            self.stream.flush()
