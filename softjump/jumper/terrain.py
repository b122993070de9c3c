"""Terrains for the jumper (seed 000 §3.4, Fig. 5C-D): scenes generated from parameters and a seed.

Seed 000 §3.4 names the terrains (sand, stones "frictional and uneven", cobblestones "slippery",
trenches; buried in sand) and gives no size, friction or depth: every number here is an
ASSUMPTION with its unit, listed in `models/jumper/README.md` ("Terrains"). Rigid surfaces carry
the robot's contact values (`model.surface_contact_xml()`); a terrain that is slipperier or
softer than that gives its geoms `priority="1"`, so MuJoCo uses the terrain's friction and
solref/solimp for the pair instead of the max / mix with the robot's.

Every terrain starts the robot at x = 0 with the goal along +x (the jumper launches toward +x).
The ground is an infinite plane (MuJoCo planes collide without bound); stones and domes cover a
strip 1.6 m long and 0.2 m wide from 50 mm behind the start.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from softjump import mjcf, validation
from softjump.jumper import model as model_lib

NAMES = ("flat", "stones", "cobblestones", "trench", "sand", "buried")

_r = mjcf.significant
_STRIP_LENGTH_M = 1.6  # terrain strip along +x (5 jumps at 40 kPa make ~0.9 m), ASSUMPTION
_STRIP_WIDTH_M = 0.2  # across (y), ASSUMPTION
_STRIP_START_M = -0.05  # the strip begins this far behind the start (m)
_FAR_BANK_END_M = 20.0  # the trench's far bank runs on past any run (m)
_START_CLEAR_M = (
    0.025  # no stone or dome centre within this of the start: the robot sits on the floor
)


@dataclasses.dataclass(frozen=True)
class Stones:
    """Fixed convex pieces (ellipsoids) half sunk in the floor, uniform sizes. ASSUMPTIONS."""

    radius_range_m: tuple[float, float] = (0.004, 0.012)  # semi-axes, gravel around robot size
    height_fraction: float = 0.5  # vertical semi-axis / horizontal one (flattish pebbles)
    sink_fraction: float = 0.5  # fraction of the vertical semi-axis below z = 0
    cover_fraction: float = 0.4  # plan area covered by stones (dense bed, gaps between)
    friction: float = 0.8  # "frictional" (§3.4): the robot's own 0.8


@dataclasses.dataclass(frozen=True)
class Cobblestones:
    """Smooth domes (sphere caps) on a jittered grid, slippery. ASSUMPTIONS."""

    radius_m: float = 0.03  # dome sphere radius
    rise_m: float = 0.01  # dome height above the floor
    spacing_m: float = 0.04  # grid pitch
    jitter_m: float = 0.005  # uniform jitter of each dome's centre, +-
    friction: float = 0.3  # "slippery" (§3.4): wet, polished stone against silicone


@dataclasses.dataclass(frozen=True)
class Trench:
    """A gap in the floor across the path. ASSUMPTIONS (the seed sizes no trench)."""

    near_edge_m: float = 0.04  # x of the near edge, from the start
    width_m: float = 0.08  # gap along x (a 40 kPa jump ranges 186 mm: README)
    depth_m: float = 0.05  # floor of the trench below the ground


@dataclasses.dataclass(frozen=True)
class Sand:
    """Flowable ground as a soft, highly damped, low-friction contact. ASSUMPTIONS.

    Captures: the robot sinks (mm), the ground yields and absorbs the impact and the push-off
    (damping ratio above 1, so the ground gives back little). Does not capture: grains that
    flow, are thrown, pile up or bury; a yield stress (the contact is a spring-damper); a
    bearing capacity that grows with depth.
    """

    timeconst_s: float = 0.02  # solref time constant: soft (rigid floor: 2e-4 s)
    dampratio: float = 3.0  # solref damping ratio: overdamped, dissipative
    solimp: tuple[float, float, float] = (0.3, 0.95, 0.01)  # impedance rises over 10 mm
    friction: float = 0.4  # dry sand on silicone, lower than on rigid ground
    burial_depth_m: float = 0.005  # `buried`: sand above the robot's cap
    density_kg_m3: float = 1600.0  # bulk density of dry sand
    cover_half_width_m: float = 0.02  # `buried`: the covering layer spans +-20 mm
    clods_per_side: int = 3  # `buried`: the layer is n x n loose clods


STONES, COBBLESTONES, TRENCH, SAND = Stones(), Cobblestones(), Trench(), Sand()


def check_name(name: str, label: str = "terrain") -> str:
    """`name` if it is a terrain, else InputError naming it and the terrains."""
    if name not in NAMES:
        raise validation.InputError(f"{label} must be one of {', '.join(NAMES)}, got {name!r}")
    return name


def _plane(contact: str, z_m: float = 0.0, name: str = "floor") -> str:
    """The ground: an infinite plane (MuJoCo collides planes without bound) with top at z_m."""
    return (
        f'    <geom name="{name}" type="plane" size="0 0 0.05" material="grid" pos="0 0 {_r(z_m)}"\n'
        f"          {contact}/>\n"
    )


def _bank(contact: str, x0: float, x1: float, name: str) -> str:
    """A box of ground with its top at z = 0 spanning x0..x1 (over a lower plane)."""
    half = (0.5 * (x1 - x0), 0.5 * _STRIP_WIDTH_M, 0.5 * TRENCH.depth_m)
    return (
        f'    <geom name="{name}" type="box" material="grid" {contact}\n'
        f'          size="{_r(half[0])} {_r(half[1])} {_r(half[2])}" '
        f'pos="{_r(0.5 * (x0 + x1))} 0 {_r(-half[2])}"/>\n'
    )


def _priority_contact(
    friction: float,
    timeconst_s: float,
    dampratio: float,
    solimp: tuple[float, float, float] | None = None,
) -> str:
    text = (
        f'priority="1" friction="{mjcf.friction_xml(_r(friction))}" '
        f'solref="{_r(timeconst_s)} {_r(dampratio)}"'
    )
    if solimp is not None:
        text += f' solimp="{" ".join(str(_r(v)) for v in solimp)}"'
    return text


def _stones_xml(rng: np.random.Generator, s: Stones) -> str:
    contact = model_lib.surface_contact_xml()
    mean_area = math.pi * float(np.mean(s.radius_range_m)) ** 2  # E[pi a b], a, b independent
    count = int(s.cover_fraction * _STRIP_LENGTH_M * _STRIP_WIDTH_M / mean_area)
    lines = []
    for i in range(count):
        a, b = rng.uniform(*s.radius_range_m, size=2)
        c = s.height_fraction * min(a, b)
        x = rng.uniform(_STRIP_START_M, _STRIP_START_M + _STRIP_LENGTH_M)
        y = rng.uniform(-0.5 * _STRIP_WIDTH_M, 0.5 * _STRIP_WIDTH_M)
        yaw = rng.uniform(0.0, math.pi)
        if math.hypot(x, y) < _START_CLEAR_M + max(a, b):
            continue
        z = (0.5 - s.sink_fraction) * 2.0 * c
        lines.append(
            f'    <geom name="stone_{i}" type="ellipsoid" material="prop" {contact}\n'
            f'          size="{_r(a)} {_r(b)} {_r(c)}" pos="{_r(x)} {_r(y)} {_r(z)}" '
            f'euler="0 0 {_r(yaw)}"/>\n'
        )
    return _plane(contact) + "".join(lines)


def _cobblestones_xml(rng: np.random.Generator, c: Cobblestones) -> str:
    contact = _priority_contact(c.friction, *_rigid_solref())
    lines = []
    nx = int(_STRIP_LENGTH_M / c.spacing_m)
    ny = int(_STRIP_WIDTH_M / c.spacing_m)
    k = 0
    for i in range(nx):
        for j in range(ny):
            x = _STRIP_START_M + (i + 0.5) * c.spacing_m + rng.uniform(-c.jitter_m, c.jitter_m)
            y = -0.5 * _STRIP_WIDTH_M + (j + 0.5) * c.spacing_m
            y += rng.uniform(-c.jitter_m, c.jitter_m)
            z = c.rise_m - c.radius_m
            if math.hypot(x, y) < _START_CLEAR_M + c.spacing_m / 2:
                continue
            lines.append(
                f'    <geom name="cobble_{k}" type="sphere" material="prop" {contact}\n'
                f'          size="{_r(c.radius_m)}" pos="{_r(x)} {_r(y)} {_r(z)}"/>\n'
            )
            k += 1
    return _plane(contact) + "".join(lines)


def _rigid_solref() -> tuple[float, float]:
    from softjump.jumper.params import DEFAULT_PARAMS as p

    return p.contact_timeconst_s, p.contact_dampratio


def _trench_xml(t: Trench) -> str:
    contact = model_lib.surface_contact_xml()
    return (
        _plane(contact, -t.depth_m, name="trench_bottom")
        + _bank(contact, _STRIP_START_M, t.near_edge_m, "near_bank")
        + _bank(contact, t.near_edge_m + t.width_m, _FAR_BANK_END_M, "far_bank")
    )


def _sand_contact(s: Sand) -> str:
    return _priority_contact(s.friction, s.timeconst_s, s.dampratio, s.solimp)


def _buried_xml(s: Sand, top_m: float) -> str:
    """Sand floor and the covering layer as loose clods (free boxes) lying on the robot's cap.

    The clods collide with the robot and the ground but not with each other (contype 2,
    conaffinity 1): a grain-by-grain layer of 2 mm spheres cost ~48 CPU s per simulated second,
    the clods keep the layer's mass and thickness at a small fraction of that.
    """
    lines = [_plane(_sand_contact(s))]
    n = s.clods_per_side
    side = 2.0 * s.cover_half_width_m / n
    half = (0.5 * side * 0.98, 0.5 * side * 0.98, 0.5 * s.burial_depth_m)
    z = top_m + half[2] * 1.01
    for i in range(n):
        for j in range(n):
            k = i * n + j
            x = -s.cover_half_width_m + (i + 0.5) * side
            y = -s.cover_half_width_m + (j + 0.5) * side
            lines.append(
                f'    <body name="clod_{k}" pos="{_r(x)} {_r(y)} {_r(z)}">\n'
                f'      <freejoint name="clod_{k}_root"/>\n'
                f'      <geom name="clod_{k}_geom" type="box" '
                f'size="{_r(half[0])} {_r(half[1])} {_r(half[2])}" '
                f'density="{_r(s.density_kg_m3)}" material="prop" condim="3" contype="2" '
                f'conaffinity="1" {_sand_contact(s)}/>\n'
                "    </body>\n"
            )
    return "".join(lines)


def worldbody_xml(name: str, seed: int = 0) -> str:
    """The terrain's worldbody (light, cameras, ground) for `name`, drawn from `seed`."""
    check_name(name)
    rng = np.random.default_rng(seed)
    head = (
        '    <light name="top" pos="0 0 1.5" dir="0 0 -1" directional="true"/>\n'
        '    <camera name="side" pos="0.3 -0.9 0.15" xyaxes="1 0 0 0 0.1 1"/>\n'
    )
    if name == "flat":
        body = _plane(model_lib.surface_contact_xml())
    elif name == "stones":
        body = _stones_xml(rng, STONES)
    elif name == "cobblestones":
        body = _cobblestones_xml(rng, COBBLESTONES)
    elif name == "trench":
        body = _trench_xml(TRENCH)
    elif name == "sand":
        body = _plane(_sand_contact(SAND))
    else:
        from softjump.jumper.params import DEFAULT_PARAMS as p

        body = _buried_xml(SAND, p.tube_height_m + p.cap_thickness_m)
    return head + body


def scene_xml(name: str, seed: int = 0) -> str:
    """A complete scene of the jumper on terrain `name` (seed `seed`)."""
    return mjcf.scene_xml(
        f"jumper {name} scene",
        model_lib.ROBOT_FILE,
        worldbody_xml(name, seed),
        center="0.4 0 0.05",
        extent=1.0,
    )


def ground_height_m(name: str) -> float:
    """Height of the nominal ground surface under the start (m): 0 on every terrain."""
    check_name(name)
    return 0.0


def redraw_stones(model, random: np.random.RandomState, s: Stones = STONES) -> None:
    """Draw the compiled stones scene's `stone_*` geoms anew in place (a per-episode terrain):
    sizes, positions and yaw from `random`, the same distribution as `worldbody_xml`."""
    import mujoco

    for gid in range(model.ngeom):
        if not (mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, gid) or "").startswith("stone_"):
            continue
        while True:
            a, b = random.uniform(*s.radius_range_m, size=2)
            x = random.uniform(_STRIP_START_M, _STRIP_START_M + _STRIP_LENGTH_M)
            y = random.uniform(-0.5 * _STRIP_WIDTH_M, 0.5 * _STRIP_WIDTH_M)
            if math.hypot(x, y) >= _START_CLEAR_M + max(a, b):
                break
        c = s.height_fraction * min(a, b)
        yaw = random.uniform(0.0, math.pi)
        model.geom_size[gid] = [a, b, c]
        model.geom_pos[gid] = [x, y, (0.5 - s.sink_fraction) * 2.0 * c]
        model.geom_quat[gid] = [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]
        model.geom_rbound[gid] = max(a, b, c)
        model.geom_aabb[gid] = [0.0, 0.0, 0.0, a, b, c]
