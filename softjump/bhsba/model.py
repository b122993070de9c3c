"""The BH-SBA rigs' scenes and the one entry to them: swing rig, crawler, swimmer, gripper.

Each rig's builder lives in its own module (`swing_model`, `crawler_model`, `swimmer_model`,
`gripper_model`; shared parts in `rig_parts`); `robot_spec` / `robot_xml` dispatch to them by
kind (`*_xml` is `spec.to_xml()` through `mjcf.tidy_xml`). The scenes are small text templates
(`mjcf.scene_xml`) that include the robot file and ../common/*.xml.
"""

from __future__ import annotations

import math

import mujoco

from softjump import mjcf, validation
from softjump.bhsba import crawler_model, gripper_model, swimmer_model, swing_model
from softjump.bhsba.params import BhsbaParams
from softjump.bhsba.rig_parts import CONTACT_TIMECONST_S, FOOT_FRICTION
from softjump.mjcf import significant as sig
from softjump.mjcf import significant_all as sig_all

ROBOT_FILES = {
    "swing": "swing_rig.xml",
    "crawler": "crawler.xml",
    "swimmer": "swimmer.xml",
    "gripper": "gripper.xml",
}

_BUILDERS = {
    "swing": swing_model.swing_rig_spec,
    "crawler": crawler_model.crawler_spec,
    "swimmer": swimmer_model.swimmer_spec,
    "gripper": gripper_model.gripper_spec,
}


def _numbers(*values: float) -> str:
    """Scene text: numbers rounded to 4 significant digits."""
    return " ".join(f"{v:g}" for v in sig_all(values))


def scene_xml(kind: str, slope_rad: float = 0.0) -> str:
    """A scene including the rig file and ../common/*.xml; the crawler gets a floor (tilted)."""
    floor = ""
    if kind in ("crawler", "gripper"):
        quat = _numbers(math.cos(slope_rad / 2), 0, -math.sin(slope_rad / 2), 0)
        # MuJoCo takes the larger friction of a pair: the crawler's floor is as smooth as the
        # heels, so each foot part brings its own coefficient.
        mu = crawler_model.HEEL_FRICTION if kind == "crawler" else FOOT_FRICTION
        floor = (
            f'    <geom name="floor" type="plane" size="2 2 0.05" material="grid" quat="{quat}"\n'
            f'          friction="{mjcf.friction_xml(sig(mu))}" '
            f'solref="{_numbers(CONTACT_TIMECONST_S)} 1"/>\n'
        )
    worldbody = (
        '    <light name="top" pos="0 0 1.5" dir="0 0 -1" directional="true"/>\n'
        f'{floor}    <camera name="side" pos="0 -0.4 0.1" xyaxes="1 0 0 0 0.2 1"/>\n'
    )
    return mjcf.scene_xml(f"bhsba {kind} scene", ROBOT_FILES[kind], worldbody)


def robot_spec(kind: str, p: BhsbaParams | None = None, **design) -> mujoco.MjSpec:
    """The rig's MjSpec; `design` passes builder options (e.g. leg_rake_rad, feet)."""
    if kind not in _BUILDERS:
        raise validation.InputError(f"unknown BH-SBA rig {kind!r}; known: {sorted(_BUILDERS)}")
    return _BUILDERS[kind](p, **design)


def robot_xml(kind: str, p: BhsbaParams | None = None, **design) -> str:
    """The rig's MJCF text; `design` passes builder options (e.g. leg_rake_rad)."""
    return mjcf.tidy_xml(robot_spec(kind, p, **design).to_xml())


def model_and_assets(
    kind: str, p: BhsbaParams | None = None, slope_rad: float = 0.0, **design
) -> tuple[str, dict[str, bytes]]:
    """The scene XML string and every file it includes (generated from `p`, not committed)."""
    files = {ROBOT_FILES[kind]: robot_xml(kind, p, **design)}
    return scene_xml(kind, slope_rad), mjcf.scene_assets("bhsba", files)


def compile_model(
    kind: str, p: BhsbaParams | None = None, slope_rad: float = 0.0, **design
) -> mujoco.MjModel:
    """Compile a scene from memory (the generated text, not the committed files)."""
    m = mujoco.MjModel.from_xml_string(*model_and_assets(kind, p, slope_rad, **design))
    if kind == "swimmer":
        swimmer_model.zero_fin_virtual_mass(m)
    return m


def generated_files() -> dict[str, str]:
    """Every generated file of `models/bhsba/`, path -> text (default BH-SBA, 6 mm)."""
    files = {}
    for kind, robot in ROBOT_FILES.items():
        files[robot] = robot_xml(kind)
        files[f"scene_{kind}.xml"] = scene_xml(kind)
    return files
