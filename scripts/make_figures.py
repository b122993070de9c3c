"""Render the README picture: the designed jump onto the seed's 130 mm pillar, side view.

Writes docs/jumper_pillar.png: frames of the `jumper/pillar` episode (pillar at 80 mm, 130 mm)
at fixed simulated times, through the scene's `side` camera, side by side.
"""

from __future__ import annotations

import argparse
import os
import sys

os.environ.setdefault("MUJOCO_GL", "egl")  # before mujoco is imported: headless rendering

import imageio.v2 as imageio
import mujoco
import numpy as np

from softjump import jsonio, paths, suite

_TIMES_S = (0.0, 0.06, 0.12, 0.18, 0.3, 0.6)  # s after the start of the episode
OUT = paths.models_dir().parent / "docs" / "jumper_pillar.png"  # run from a source checkout


def main(argv: list[str] | None = None) -> int:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args(argv)
    env = suite.load("jumper", "pillar", task_kwargs={"distance_m": 0.08, "height_m": 0.13})
    policy = suite.policies("jumper")["pillar"](env)
    time_step = env.reset()
    renderer = mujoco.Renderer(env.physics.model.ptr, height=360, width=300)
    camera = env.physics.model.name2id("side", "camera")
    frames, pending = [], list(_TIMES_S)
    while pending and not time_step.last():
        if env.physics.data.time >= pending[0]:
            renderer.update_scene(env.physics.data.ptr, camera=camera)
            frames.append(renderer.render())
            pending.pop(0)
        time_step = env.step(policy(time_step))
    strip = np.concatenate(frames, axis=1)
    with jsonio.atomic_path(OUT) as tmp:
        imageio.imwrite(tmp, strip, format="png")
    print(OUT)
    return 0


if __name__ == "__main__":
    sys.exit(main())
