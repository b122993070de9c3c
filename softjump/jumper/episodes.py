"""Per-episode set-up of the jumper's dm_control tasks (`tasks/jumper.py`): the pillar drawn or
fixed, the start spots beside and behind the bottle, and the hop's goal and start jitter."""

from __future__ import annotations

import numpy as np

from softjump import validation
from softjump.jumper import model as model_lib

# A fixed pillar (the distance_m / height_m kwargs) may lie anywhere in these ranges (m); the
# seed's 50, 70, 80 mm and 50, 90, 130 mm pillars (seed 000 §3.3) are inside.
PILLAR_DISTANCE_RANGE = (0.04, 0.09)  # m
PILLAR_HEIGHT_RANGE = (0.04, 0.14)  # m
# The per-episode draw covers the box the fitted jumper's design lands on, verified cell by cell
# (models/jumper/README.md "Reach": l_p 60-80 mm by h_p 60-120 mm; lower pillars are overshot
# even at p_c, nearer taller ones slide off; the seed's (70, 90) mm is inside).
DRAW_DISTANCE_RANGE = (0.06, 0.08)  # m
DRAW_HEIGHT_RANGE = (0.06, 0.12)  # m
# m from the bottle axis, on the floor: the starts from which some preset pressure of the
# fitted jumper threads the neck (78 kPa from -46.4 mm to 198 kPa from -43.3 mm, escape_table).
BOTTLE_START_RANGE = (-0.046, -0.0435)
# m on the floor outside, behind the bottle: the into design's start (design_bottle_into:
# 53.25 kPa from -222.5 mm; tests/test_jumper_hop.py checks it) +- 1 mm.
ENTER_START_RANGE = (-0.2235, -0.2215)
GOAL_RANGE = (0.1, 0.3)  # m ahead of the start, ASSUMPTION: one or two jumps at 30-60 kPa
START_JITTER = 0.001  # m: the hop robots' start along x, +- (randomised initial state)


def draw_pillar(random: np.random.RandomState) -> model_lib.Pillar:
    """A pillar uniform over the box the design reaches (README "Reach")."""
    distance_m = float(random.uniform(*DRAW_DISTANCE_RANGE))
    height_m = float(random.uniform(*DRAW_HEIGHT_RANGE))
    return model_lib.Pillar(distance_m, height_m)


def fixed_pillar(distance_m, height_m) -> model_lib.Pillar | None:
    """The pillar the `distance_m` / `height_m` kwargs fix (m), inside the task's ranges."""
    if distance_m is None and height_m is None:
        return None
    default = model_lib.DEFAULT_PILLAR
    distance = default.distance_m if distance_m is None else distance_m
    height = default.height_m if height_m is None else height_m
    distance = validation.in_range("distance_m", distance, *PILLAR_DISTANCE_RANGE, "m")
    height = validation.in_range("height_m", height, *PILLAR_HEIGHT_RANGE, "m")
    return model_lib.Pillar(distance, height)


def place_pillar(physics, pillar: model_lib.Pillar) -> None:
    """Resize and move the pillar geom of a dm_control `physics` in place (size, position and
    bounding volumes)."""
    model = physics.model
    gid = model.name2id("pillar", "geom")
    half = np.array([0.5 * pillar.width_m, 0.5 * pillar.width_m, 0.5 * pillar.height_m])
    model.geom_size[gid] = half
    model.geom_pos[gid] = [pillar.distance_m + half[0], 0.0, half[2]]
    model.geom_rbound[gid] = float(np.linalg.norm(half))
    model.geom_aabb[gid] = np.r_[np.zeros(3), half]
    physics.forward()


def start_x_m(target: str, random: np.random.RandomState) -> float:
    """The robot's start along x (m) for a task `target`: jittered about 0 for the hop tasks,
    drawn from the bottle's start ranges for the escape and the entry."""
    if target in ("hop", "escape_sand"):
        return float(random.uniform(-1, 1) * START_JITTER)
    return float(random.uniform(*(BOTTLE_START_RANGE if target == "bottle" else ENTER_START_RANGE)))
