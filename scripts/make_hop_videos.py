"""Film the jumper's continuous jumping for the docs: five snaps on stones, the sand escape.

Writes, through the path of `softjump jumper hop --video` (`render.record_simulation` around
`hop.hop`), headless (EGL), tracking camera, 480 x 360 px, 30 fps, 2x slow motion:
- docs/jumper_hop_stones.mp4: `softjump jumper hop --terrain stones --jumps 5` (40 kPa, seed 0);
- docs/jumper_escape_sand.mp4: `softjump jumper hop --terrain buried --pressure 150 --jumps 2`,
  the `jumper/escape_sand` policy's preset;
and beside each a PNG still: four frames side by side (the start, the highest point of the
robot, half way from there to the end, the end). Prints one line per video.
"""

from __future__ import annotations

import argparse
import os
import sys

os.environ.setdefault("MUJOCO_GL", "egl")  # before mujoco is imported: headless rendering

import imageio.v2 as imageio
import numpy as np

from softjump import jsonio, paths, render
from softjump.jumper import hop, policies

DOCS = paths.models_dir().parent / "docs"  # run from a source checkout
_SIZE_PX = (480, 360)
_SLOWDOWN = 2.0
RUNS = {
    "jumper_hop_stones": {"pressure_pa": hop.DEFAULT_PRESSURE_PA, "jumps": 5, "terrain": "stones"},
    "jumper_escape_sand": {
        "pressure_pa": policies.ESCAPE_PRESSURE_PA,
        "jumps": 2,
        "terrain": "buried",
    },
}


def _still(video: dict, png) -> None:
    """Four frames of the mp4 side by side: start, highest robot, half way on, end."""
    z = video["robot_trajectory_m"][:, 2]
    top = int(np.argmax(z))
    last = video["frames"] - 1
    picks = [0, top, (top + last) // 2, last]
    with imageio.get_reader(video["path"], format="FFMPEG") as reader:
        frames = [reader.get_data(i) for i in picks]
    with jsonio.atomic_path(png) as tmp:
        imageio.imwrite(tmp, np.concatenate(frames, axis=1), format="png")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", choices=sorted(RUNS), help="one of the two videos")
    args = parser.parse_args(argv)
    for name, kwargs in RUNS.items():
        if args.only and name != args.only:
            continue
        width, height = _SIZE_PX
        video, result = render.record_simulation(
            lambda on_step, kw=kwargs: hop.hop(seed=0, on_step=on_step, **kw),
            DOCS / f"{name}.mp4",
            width=width,
            height=height,
            slowdown=_SLOWDOWN,
        )
        _still(video, DOCS / f"{name}.png")
        size_kb = os.path.getsize(video["path"]) / 1024
        print(
            f"{video['path']}: {video['frames']} frames, {size_kb:.0f} kB; distance made good "
            f"{1e3 * result.distance_m:.1f} mm, stuck {result.stuck_from is not None}, "
            f"end at x {1e3 * result.end_m[0]:.1f} mm, tilt "
            f"{np.degrees(result.jumps[-1].rest_tilt_rad):.0f} deg"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
