"""Small MJCF helpers shared by the robots' generators."""

from __future__ import annotations

import math
import re

from softjump import paths

_NUMBER = re.compile(
    r"(?<![\w.])-?\d+\.\d+(?:e[-+]?\d+)?(?![\w.])|(?<![\w.])-?\d+e[-+]?\d+(?![\w.])"
)
_ATTRIBUTE = re.compile(r'(\w+)="([^"]*)"')


# Torsional and rolling friction of every contact: MuJoCo's defaults (they act only at condim
# 4 / 6; the robots' sliding coefficients are their own, each cited where it is set).
SPIN_ROLL_FRICTION = (0.005, 0.0001)


def friction(sliding: float) -> list[float]:
    """A geom's friction triple: `sliding` and the shared torsional / rolling terms."""
    return [float(sliding), *SPIN_ROLL_FRICTION]


def friction_xml(sliding: float) -> str:
    """The MJCF friction attribute value: `sliding` and the shared torsional / rolling terms."""
    return " ".join(f"{x:g}" for x in friction(sliding))


def significant(x: float, digits: int = 4) -> float:
    """`x` rounded to `digits` significant digits."""
    if x == 0.0 or not math.isfinite(x):
        return float(x)
    return float(f"{x:.{digits}g}")


# The shared includes every scene opens with (dm_control suite/common style), indented 2.
COMMON_INCLUDES = """  <include file="../common/visual.xml"/>
  <include file="../common/skybox.xml"/>
  <include file="../common/materials.xml"/>"""


def add_role_defaults(spec, main):
    """`visual` (no contacts, group 2) and `collision` (group 3) classes under `main`, massless:
    the house-style role classes; inertia comes from explicit body inertials."""
    visual = spec.add_default("visual", main)
    visual.geom.contype = 0
    visual.geom.conaffinity = 0
    visual.geom.group = 2
    visual.geom.mass = 0.0
    collision = spec.add_default("collision", main)
    collision.geom.group = 3
    collision.geom.mass = 0.0
    return visual, collision


def significant_all(values, digits: int = 4) -> list[float]:
    """Each of `values` rounded to `digits` significant digits."""
    return [significant(float(v), digits) for v in values]


def common_assets() -> dict[str, bytes]:
    """`../common/*.xml` keyed as scenes include them, for compiling scene strings from memory."""
    common = paths.models_dir() / "common"
    return {f"../common/{p.name}": p.read_bytes() for p in sorted(common.glob("*.xml"))}


def scene_assets(robot: str, files: dict[str, str | bytes] | None = None) -> dict[str, bytes]:
    """Every file a scene string of `robot` includes when compiled from memory (dm_control style).

    `../common/*.xml`, the robot's `models/<robot>/assets/*` keyed `assets/<name>`, and `files`
    (robot files by name, committed bytes or generated text).
    """
    out = common_assets()
    for mesh in sorted((paths.robot_dir(robot) / "assets").glob("*")):
        out[f"assets/{mesh.name}"] = mesh.read_bytes()
    for name, content in (files or {}).items():
        out[name] = content.encode() if isinstance(content, str) else content
    return out


def scene_xml(
    title: str,
    robot_file: str,
    worldbody: str,
    *,
    center: str = "0 0 0.05",
    extent: float = 0.3,
    assets: str = "",
) -> str:
    """A scene: the robot file, the shared `../common/*.xml`, and `worldbody` (indented 4)."""
    asset_block = f"\n{assets.rstrip()}" if assets else ""
    return f"""<mujoco model="{title}">
  <include file="{robot_file}"/>
{COMMON_INCLUDES}

  <statistic center="{center}" extent="{extent:g}"/>{asset_block}

  <worldbody>
{worldbody.rstrip()}
  </worldbody>
</mujoco>
"""


def tidy_xml(text: str, digits: int = 4) -> str:
    """Round every decimal number inside attribute values to `digits` significant digits.

    `MjSpec.to_xml()` writes derived values (quaternions from axes, normalised) with six digits;
    the house style asks for at most four.
    """

    def attribute(match: re.Match) -> str:
        name, value = match.group(1), match.group(2)
        value = _NUMBER.sub(lambda m: f"{float(m.group(0)):.{digits}g}", value)
        return f'{name}="{value}"'

    return _ATTRIBUTE.sub(attribute, text)
