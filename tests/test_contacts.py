"""The contact constants the model READMEs state are the ones MuJoCo applies.

MuJoCo mixes a contact's solref / solimp from its two geoms (solmix-weighted mean) and takes
the larger friction, unless one geom has the higher priority. A prop left at MuJoCo's default
(20 ms) would average its 20 ms into the robot's stated time constant, so every prop, floor and
object the robot touches must carry the robot's values, or the robot's geom must outrank it.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from softjump.bhsba import model as bhsba_model
from softjump.bhsba import rig_parts
from softjump.fourchamber import crawler_model as crawler
from softjump.fourchamber import finger_model, gripper_model
from softjump.fourchamber.crawler_params import DEFAULT_CRAWLER
from softjump.jumper import JumperParams
from softjump.jumper import bottle as bottle_lib
from softjump.jumper import model as jumper_model
from softjump.jumper.simulate import scene_model


def _effective(m: mujoco.MjModel, a: str, b: str) -> tuple[np.ndarray, np.ndarray, float]:
    """(solref, solimp, sliding friction) MuJoCo uses for a contact between geoms a and b."""
    ga, gb = m.geom(a), m.geom(b)
    if ga.priority[0] != gb.priority[0]:
        top = ga if ga.priority[0] > gb.priority[0] else gb
        return top.solref.copy(), top.solimp.copy(), float(top.friction[0])
    wa, wb = float(ga.solmix[0]), float(gb.solmix[0])
    w = 0.5 if wa + wb == 0.0 else wa / (wa + wb)
    solref = w * ga.solref + (1 - w) * gb.solref
    solimp = w * ga.solimp + (1 - w) * gb.solimp
    return solref, solimp, max(float(ga.friction[0]), float(gb.friction[0]))


def _robot_geom(m: mujoco.MjModel, body: str) -> str:
    """A colliding geom of `body`."""
    for g in range(m.ngeom):
        if m.geom_bodyid[g] == m.body(body).id and m.geom_contype[g] + m.geom_conaffinity[g]:
            return m.geom(g).name
    raise AssertionError(f"no colliding geom on {body}")


@pytest.mark.parametrize("scene", ["pillar", "bottle"])
def test_jumper_props_take_the_robots_contact(scene):
    """README: friction 0.8 and a 2e-4 s time constant for robot, floor, pillar and bottle."""
    p = JumperParams()
    if scene == "pillar":
        m, props = scene_model(p, pillar=jumper_model.DEFAULT_PILLAR), ["floor", "pillar"]
    else:
        m = scene_model(p, bottle=bottle_lib.Bottle())
        props = ["floor"] + [m.geom(g).name for g in range(m.ngeom)
                             if m.geom(g).name.startswith("bottle_wall_")]  # fmt: skip
    robot = _robot_geom(m, "frame")
    for prop in props:
        solref, _, mu = _effective(m, robot, prop)
        assert solref[0] == pytest.approx(p.contact_timeconst_s) and mu == pytest.approx(0.8)


def test_crawler_cups_meet_the_floor_at_their_2_ms():
    m = crawler.compile_scene()
    pads = [m.geom(g).name for g in range(m.ngeom) if m.geom(g).name.endswith("cup_pad")]
    assert pads
    for pad in pads:
        solref, _, _ = _effective(m, pad, "floor")
        assert solref[0] == pytest.approx(DEFAULT_CRAWLER.cup_contact_timeconst_s)


def test_gripper_tips_meet_every_object_with_their_own_compliance():
    """README: tip pad solref 0.01 s, solimp (0.7, 0.95, 4 mm), whatever the object's."""
    m = mujoco.MjModel.from_xml_string(gripper_model.scene_xml("grasp"), finger_model.assets())
    tips = [m.geom(g).name for g in range(m.ngeom) if m.geom(g).name.endswith("tip_pad")]
    objects = ["ball_geom", "bulb_cap", "bulb_globe", "disk_geom", "glass_geom"]
    assert tips and objects
    for tip in tips:
        for obj in objects:
            solref, solimp, _ = _effective(m, tip, obj)
            np.testing.assert_allclose(solref, finger_model.TIP_SOLREF)
            np.testing.assert_allclose(solimp[:3], finger_model.TIP_SOLIMP[:3])


def test_bhsba_ball_meets_the_fingers_at_the_rigs_contact():
    m = bhsba_model.compile_model("gripper")
    solref, _, _ = _effective(m, "left_pad", "object")
    assert solref[0] == pytest.approx(rig_parts.CONTACT_TIMECONST_S)
