"""MJCF of the BH-SBA rigs, generated from `BhsbaParams`: swing rig, crawler, swimmer, gripper.

Every rig uses the same pseudo-rigid-body reading of the seed's model (seed 002 S-2): two rigid
links of L/2 on a revolute centre joint (`*_hinge`), each carrying half of the actuators' and the
spine's mass. With the spine (H-SBA, BH-SBA) the joint has stops at +-theta_s, critically damped
so they do not bounce (the seed's FEM put damping on its stops, section 5). The BH-SBA's spring
is a spatial tendon between anchor sites on the spine axis L_1/2 from the joint, stiffness k and
rest length L_1 - Delta x_I, which gives exactly S-2's extension Delta x_I - L_1 (1 - cos(theta/2)).
The actuators' elasticity (S-2's bending and stretching energy, nonlinear in theta) and the
pressure torque act through `softjump.bhsba.simulate.SpineDriver`, which writes the joint torque
each physics step; the `*_bend` motor carries the pressure torque (ctrl in N m) so it can be
plotted. Without the spine (SBA) the hinge has no stops, only a self-contact range.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import mujoco

from softjump import mjcf, paths, validation
from softjump.bhsba import analytic
from softjump.bhsba.params import BhsbaParams, gripper_params
from softjump.constants import GRAVITY_M_PER_S2

_SPINE_BAR_M = 3.0e-3  # ASSUMPTION: PLA spine bar half-width (visual, inertia)
_GAP_M = 1.0e-3  # ASSUMPTION: clearance between spine and actuators
_SELF_CONTACT_RAD = math.pi - 0.2  # SBA: the two halves touch beyond this bend

# Crawler, ASSUMPTIONS (the seed's legs, Fig. 4 of the main paper, are not in the supplement).
CRAWLER_MASS_KG = 45.0e-3  # seed 002 Movie S4: 45 g
CRAWLER_WIDTH_M = 60.0e-3  # seed 002 Movie S4: 6 cm wide (feet at the outer edge)
LEG_LENGTH_M = 25.0e-3  # ASSUMPTION: feet below the belly in both rest states
LEG_RAKE_RAD = math.radians(20.0)  # ASSUMPTION: legs raked backward
FOOT_FRICTION = 0.5  # ASSUMPTION: PLA / rubber foot on a bench (rigid feet; belly)
# Ratchet (pawl) feet, ASSUMPTIONS: a stated mechanism standing in for the seed's legs.
TOE_LENGTH_M = 6.0e-3  # pawl toe, hinge to tip
TOE_ANGLE_RAD = math.radians(20.0)  # raked back from the leg; < atan(TOE_FRICTION): self-locks
TOE_RADIUS_M = 1.0e-3
TOE_MASS_KG = 0.3e-3
TOE_FRICTION = 0.8  # ASSUMPTION: silicone rubber toe tip on a bench
HEEL_FRICTION = 0.2  # ASSUMPTION: smooth PLA heel (leg tip) on a bench; also the floor's value
TOE_FOLD_RAD = 1.2  # rad: the toe folds back until the heel takes the load (~60 deg)
TOE_PRELOAD_RAD = 3.0  # rad: spring wound this far past the stop: nearly constant torque
TOE_DAMPING = 1.0e-6  # N m s / rad, ASSUMPTION: light hinge damping (numerics)
# Swimmer, seed 002 Movie S8: ~150 mm, 51 g, actuator 45 mm long, 0.25 mm plastic fin.
SWIMMER_LENGTH_M = 150.0e-3
SWIMMER_MASS_KG = 51.0e-3
SWIMMER_ACTUATOR_M = 45.0e-3
FIN_THICKNESS_M = 0.25e-3
FIN_HEIGHT_M = 40.0e-3  # ASSUMPTION: caudal fin height (span)
FIN_DENSITY_KG_M3 = 1.38e3  # ASSUMPTION: PET film
FIN_MODULUS_PA = 3.0e9  # ASSUMPTION: PET film, E ~ 2.8-4 GPa (Mylar datasheets); "stiff plastic"
FIN_SEGMENTS = 4  # pseudo-rigid-body chain: tip deflection within 4 % of F l^3 / (3 EI)
FIN_LOSS_FACTOR = 0.01  # ASSUMPTION: tan(delta) of PET at a few Hz (hinge damping)
_SWIMMER_HEAD_M = 60.0e-3  # ASSUMPTION: head 60 mm, so head + actuator + fin = 150 mm
_SWIM_REFERENCE_HZ = 2.0  # tail-beat frequency for the fin's loss factor (simulate.SWIM_FREQUENCY_HZ)
WATER_DENSITY_KG_M3 = 1.0e3  # water at 20 C
WATER_VISCOSITY_PA_S = 1.0e-3  # water at 20 C
# Gripper, ASSUMPTIONS on the rig (seed 002 Movie S9 gives k, stop angle and 90 kPa).
GRIPPER_FINGER_GAP_M = 80.0e-3  # ASSUMPTION: palm width between the finger roots
GRIPPER_FRICTION = 0.8  # ASSUMPTION: silicone finger on the object
GRIPPER_LIFT_RANGE_M = 0.1  # ASSUMPTION: stroke of the lifting stage
GRIPPER_LIFT_KP_N_PER_M = 500.0  # ASSUMPTION: stiff position servo of the stage

ROBOT_FILES = {
    "swing": "swing_rig.xml",
    "crawler": "crawler.xml",
    "swimmer": "swimmer.xml",
    "gripper": "gripper.xml",
}


def _r(x: float) -> str:
    return f"{mjcf.significant(float(x)):g}"


def _v(*xs: float) -> str:
    return " ".join(_r(x) for x in xs)


def _hinge_class(p: BhsbaParams, axis: str) -> str:
    if p.has_spine:
        rng = p.stop_angle_rad
        limit = f'solreflimit="{_r(p.stop_timeconst_s)} 1" solimplimit="0.95 0.99 0.001"'
    else:
        rng = _SELF_CONTACT_RAD
        limit = f'solreflimit="{_r(p.stop_timeconst_s)} 1"'
    return (
        f'      <default class="spine_hinge">\n'
        f'        <joint type="hinge" axis="{axis}" range="{_r(-rng)} {_r(rng)}" {limit}/>\n'
        f"      </default>\n"
    )


def _defaults(p: BhsbaParams, axis: str, friction: float = FOOT_FRICTION) -> str:
    torque = p.n_actuators * p.actuator.max_torque_nm()
    return f"""  <default>
    <default class="bhsba">
      <geom friction="{_r(friction)} 0.005 0.0001" solref="0.002 1" condim="3"/>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2" mass="0"/>
      </default>
      <default class="collision">
        <geom group="3" mass="0"/>
      </default>
{_hinge_class(p, axis)}      <default class="bend">
        <motor ctrlrange="{_r(-torque)} {_r(torque)}"/>
      </default>
    </default>
  </default>
"""


def _assets() -> str:
    return """  <asset>
    <material name="bhsba_actuator" rgba=".85 .85 .8 1"/>
    <material name="bhsba_spine" rgba=".3 .45 .75 1"/>
    <material name="bhsba_spring" rgba=".8 .2 .2 1"/>
  </asset>
"""


def _link_geoms(
    p: BhsbaParams, prefix: str, sign: float, bend_axis: str, mass: bool, collide: bool = False
) -> str:
    """Spine bar and actuator halves of one link, from the joint toward sign * x.

    `bend_axis` "z": actuators stacked along z (bending in the x-y plane); "y": side by side
    along y (bending in the x-z plane).
    """
    a = p.actuator
    half = 0.25 * p.length_m
    cx = sign * half
    m_act = 0.5 * p.actuator_mass_kg if mass else 0.0
    m_spine = 0.5 * p.spine_mass_kg if (mass and p.has_spine) else 0.0
    off = 0.5 * a.section_width_m + _SPINE_BAR_M + _GAP_M
    lines = []
    if p.has_spine:
        size = _v(half, _SPINE_BAR_M, _SPINE_BAR_M)
        lines.append(
            f'      <geom name="{prefix}_spine" class="visual" type="box" size="{size}" '
            f'pos="{_r(cx)} 0 0" material="bhsba_spine" mass="{_r(m_spine)}"/>'
        )
    for i, s in enumerate((-1.0, 1.0) if p.n_actuators == 2 else (0.0,)):
        if bend_axis == "z":
            size = _v(half, 0.5 * a.section_thickness_m, 0.5 * a.section_width_m)
            pos = _v(cx, 0, s * off)
        else:
            size = _v(half, 0.5 * a.section_width_m, 0.5 * a.section_thickness_m)
            pos = _v(cx, s * off, 0)
        lines.append(
            f'      <geom name="{prefix}_actuator_{i}" class="visual" type="box" size="{size}" '
            f'pos="{pos}" material="bhsba_actuator" mass="{_r(m_act)}"/>'
        )
        if collide:
            lines.append(
                f'      <geom name="{prefix}_actuator_{i}_collision" class="collision" type="box" '
                f'size="{size}" pos="{pos}"/>'
            )
    return "\n".join(lines) + "\n"


def _spring_tendon(p: BhsbaParams, base: str, tip: str) -> str:
    if not p.has_spring:
        return ""
    rest = p.anchor_distance_m - p.pretension_m
    return f"""  <tendon>
    <spatial name="spring" stiffness="{_r(p.spring_stiffness_n_per_m)}" springlength="{_r(rest)}"
             width="0.001" material="bhsba_spring">
      <site site="{base}"/>
      <site site="{tip}"/>
    </spatial>
  </tendon>
"""


def _anchor_sites(p: BhsbaParams, sign: float, name: str) -> str:
    return (
        f'      <site name="{name}" pos="{_r(sign * 0.5 * p.anchor_distance_m)} 0 0" '
        f'size="0.001" group="4"/>\n'
    )


def _header(name: str, p: BhsbaParams, extra_option: str = "") -> str:
    return f"""<mujoco model="{name}">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{_r(p.timestep_s)}" integrator="implicitfast"{extra_option}/>
"""


def _home_angle(p: BhsbaParams) -> float:
    """Start at the negative rest state of a bistable BH-SBA, straight otherwise."""
    if analytic.is_bistable(p):
        return -analytic.rest_angle_rad(p)
    return 0.0


def swing_rig_xml(p: BhsbaParams | None = None) -> str:
    """The seed's swing test: lower link clamped, upper link swings in the horizontal plane."""
    p = p or BhsbaParams()
    return (
        _header(f"bhsba swing rig ({p.variant})", p)
        + _defaults(p, "0 0 1")
        + _assets()
        + f"""  <worldbody>
    <body name="base_link" pos="0 0 0.05" childclass="bhsba">
{_link_geoms(p, "base", -1.0, "z", mass=False)}{_anchor_sites(p, -1.0, "anchor_base")}\
      <camera name="top" pos="0 0 0.25" xyaxes="1 0 0 0 1 0"/>
      <body name="swing_link">
        <joint name="spine_hinge" class="spine_hinge"/>
{_link_geoms(p, "swing", 1.0, "z", mass=True)}{_anchor_sites(p, 1.0, "anchor_swing")}\
        <site name="swing_tip" pos="{_r(0.5 * p.length_m)} 0 0" size="0.001" group="4"/>
        <camera name="tracking" mode="targetbody" target="swing_link" pos="0.05 -0.2 0.2"/>
      </body>
    </body>
  </worldbody>
"""
        + _spring_tendon(p, "anchor_base", "anchor_swing")
        + """  <actuator>
    <motor name="spine_bend" class="bend" joint="spine_hinge"/>
  </actuator>
  <sensor>
    <jointpos name="jointpos_spine_hinge" joint="spine_hinge"/>
    <jointvel name="jointvel_spine_hinge" joint="spine_hinge"/>
  </sensor>
"""
        + f"""  <keyframe>
    <key name="home" qpos="{_r(_home_angle(p))}"/>
  </keyframe>
</mujoco>
"""
    )


def _crawler_leg_mass_kg(p: BhsbaParams) -> float:
    spine = p.spine_mass_kg if p.has_spine else 0.0
    return max(CRAWLER_MASS_KG - p.n_actuators * p.actuator_mass_kg - spine, 1.0e-3) / 4.0


def toe_preload_nm(p: BhsbaParams) -> float:
    """Spring torque holding a ratchet toe on its stop: twice the static weight's folding torque.

    Each toe carries a quarter of the weight N = m g / 4 at its tip, a = s sin(alpha) behind the
    hinge, which folds it with N a; the preload 2 N a keeps it standing at rest, and it folds
    when dragged forward once mu N s cos(alpha) + N a > 2 N a, i.e. under friction alone
    (mu s cos(alpha) = 4.5 mm > a = 2.1 mm at N = m g / 4).
    """
    del p
    weight = CRAWLER_MASS_KG * GRAVITY_M_PER_S2 / 4.0
    return 2.0 * weight * TOE_LENGTH_M * math.sin(TOE_ANGLE_RAD)


def _ratchet_foot(p: BhsbaParams, name: str, pos: str) -> str:
    """A pawl foot: toe hinged at the leg tip, raked back, stop at 0, folds back when dragged."""
    s, alpha = TOE_LENGTH_M, TOE_ANGLE_RAD
    k = toe_preload_nm(p) / TOE_PRELOAD_RAD
    return (
        f'      <body name="{name}_foot" pos="{pos}">\n'
        f'        <joint name="{name}_toe" type="hinge" axis="0 1 0" range="0 {_r(TOE_FOLD_RAD)}" '
        f'stiffness="{_r(k)}" springref="{_r(-TOE_PRELOAD_RAD)}" damping="{_r(TOE_DAMPING)}" '
        f'solreflimit="0.002 1"/>\n'
        f'        <geom name="{name}_toe" type="capsule" size="{_r(TOE_RADIUS_M)}" '
        f'fromto="0 0 0 {_v(-s * math.sin(alpha), 0, -s * math.cos(alpha))}" '
        f'mass="{_r(TOE_MASS_KG)}" friction="{_r(TOE_FRICTION)} 0.005 0.0001" '
        f'material="bhsba_spring"/>\n'
        f"      </body>\n"
    )


def crawler_xml(
    p: BhsbaParams | None = None, leg_rake_rad: float | None = None, feet: str = "rigid"
) -> str:
    """The crawler: the actuator as the body, bending in the sagittal plane, four legs.

    `feet="rigid"` (default): rigid legs raked back by `leg_rake_rad` (tips behind the hips;
    rake 20 deg < atan(0.5) = 26.6 deg, so a leg pushed back jams and one dragged forward
    slides), one friction everywhere; by fore-aft symmetry unraked rigid legs cannot travel.
    `feet="ratchet"` (evaluated, not adopted: README): legs normal to the links, each ending in
    a pawl toe (`_ratchet_foot`) that jams on its stop when pushed back (alpha < atan mu) and
    folds onto a smooth heel when dragged forward.
    """
    p = p or BhsbaParams()
    if feet not in ("ratchet", "rigid"):
        raise validation.InputError(f"feet must be 'ratchet' or 'rigid', got {feet!r}")
    if leg_rake_rad is None:
        leg_rake_rad = 0.0 if feet == "ratchet" else LEG_RAKE_RAD
    leg_m = _crawler_leg_mass_kg(p) - (TOE_MASS_KG if feet == "ratchet" else 0.0)
    heel = f' friction="{_r(HEEL_FRICTION)} 0.005 0.0001"' if feet == "ratchet" else ""
    half_w = 0.5 * CRAWLER_WIDTH_M - 2.0e-3
    legs = {}
    for link, sign in (("rear", -1.0), ("front", 1.0)):
        x = sign * 0.5 * p.length_m
        tip_x = x - LEG_LENGTH_M * math.sin(leg_rake_rad)
        tip_z = -LEG_LENGTH_M * math.cos(leg_rake_rad)
        lines = []
        for side, y in (("left", half_w), ("right", -half_w)):
            lines.append(
                f'      <geom name="{link}_leg_{side}" type="capsule" size="0.002" '
                f'fromto="{_v(x, y, 0, tip_x, y, tip_z)}" mass="{_r(leg_m)}" '
                f'material="bhsba_spine"{heel}/>'
            )
            if feet == "ratchet":
                lines.append(_ratchet_foot(p, f"{link}_{side}", _v(tip_x, y, tip_z)).rstrip())
        lines.append(
            f'      <geom name="{link}_bar" class="visual" type="capsule" size="0.002" '
            f'fromto="{_v(x, -half_w, 0, x, half_w, 0)}" material="bhsba_spine"/>'
        )
        legs[link] = "\n".join(lines) + "\n"
    z0 = LEG_LENGTH_M * math.cos(leg_rake_rad) + 0.002
    if feet == "ratchet":
        z0 += TOE_LENGTH_M * math.cos(TOE_ANGLE_RAD) + TOE_RADIUS_M - 0.002
    toes = " 0 0 0 0" if feet == "ratchet" else ""
    theta0 = _home_angle(p)
    quat_rear = _v(math.cos(-theta0 / 4), 0, math.sin(-theta0 / 4), 0)
    height = z0 + 0.5 * 0.5 * p.length_m * abs(math.sin(theta0 / 2))
    return (
        _header(f"bhsba crawler ({p.variant})", p)
        + _defaults(p, "0 1 0")
        + _assets()
        + f"""  <worldbody>
    <body name="rear_link" pos="0 0 {_r(height)}" quat="{quat_rear}" childclass="bhsba">
      <freejoint name="root"/>
{_link_geoms(p, "rear", -1.0, "y", mass=True, collide=True)}{legs["rear"]}{_anchor_sites(p, -1.0, "anchor_rear")}\
      <site name="centroid" size="0.001" group="4"/>
      <camera name="tracking" mode="trackcom" pos="0.05 -0.35 0.12" xyaxes="1 0 0 0 0.33 1"/>
      <body name="front_link">
        <joint name="spine_hinge" class="spine_hinge"/>
{_link_geoms(p, "front", 1.0, "y", mass=True, collide=True)}{legs["front"]}{_anchor_sites(p, 1.0, "anchor_front")}\
      </body>
    </body>
  </worldbody>
"""
        + _spring_tendon(p, "anchor_rear", "anchor_front")
        + """  <actuator>
    <motor name="spine_bend" class="bend" joint="spine_hinge"/>
  </actuator>
  <sensor>
    <framepos name="framepos_centroid" objtype="site" objname="centroid"/>
    <framelinvel name="framelinvel_centroid" objtype="site" objname="centroid"/>
    <jointpos name="jointpos_spine_hinge" joint="spine_hinge"/>
  </sensor>
"""
        + f"""  <keyframe>
    <key name="home" qpos="0 0 {_r(height)} {quat_rear}{toes[:4]} {_r(theta0)}{toes[4:]}"/>
  </keyframe>
</mujoco>
"""
    )


def swimmer_params(p: BhsbaParams | None = None) -> BhsbaParams:
    """The swimmer's actuator: the same design shortened to 45 mm (seed 002 Movie S8)."""
    return (p or BhsbaParams()).scaled(SWIMMER_ACTUATOR_M)


def fin_bending_stiffness_n_m2() -> float:
    """Flexural rigidity of the fin film across its height: E H t^3 / 12 (N m^2)."""
    return FIN_MODULUS_PA * FIN_HEIGHT_M * FIN_THICKNESS_M**3 / 12.0


def fin_hinge_stiffnesses_nm_per_rad(fin_length_m: float) -> list[float]:
    """Torsional stiffness of each hinge of the fin's plate chain (N m / rad).

    The film, a cantilever of flexural rigidity EI, is cut into n equal plates of length l;
    each plate's compliance l / EI is lumped at hinges: the root hinge carries the first half
    plate (2 EI / l), each interior hinge one plate (EI / l). Tip deflection under a tip load:
    F l^3 (n^2 / 2 + sum_{j<n} j^2) / EI, within 4 % of the beam's F L^3 / (3 EI) for n = 4.
    """
    ei = fin_bending_stiffness_n_m2()
    seg = fin_length_m / FIN_SEGMENTS
    return [2.0 * ei / seg] + [ei / seg] * (FIN_SEGMENTS - 1)


def fin_length_m(sp: BhsbaParams) -> float:
    """Fin chord: 150 mm overall less the 45 mm actuator and the 60 mm head (ASSUMPTION)."""
    return SWIMMER_LENGTH_M - sp.length_m - _SWIMMER_HEAD_M


def _fin_chain(sp: BhsbaParams, fluid: str) -> str:
    """The fin as hinged PET plates (passive, flexible), rooted at the tail link's end."""
    length = fin_length_m(sp)
    seg = length / FIN_SEGMENTS
    mass = FIN_DENSITY_KG_M3 * seg * FIN_HEIGHT_M * FIN_THICKNESS_M
    size = _v(0.5 * seg, 0.5 * FIN_THICKNESS_M, 0.5 * FIN_HEIGHT_M)
    # Kelvin-Voigt hinge damping c = k tan(delta) / omega at the tail-beat frequency.
    omega = 2.0 * math.pi * _SWIM_REFERENCE_HZ
    out, close = "", ""
    for i, k in enumerate(fin_hinge_stiffnesses_nm_per_rad(length)):
        pos = 0.5 * sp.length_m if i == 0 else seg
        indent = "        " + "  " * i
        out += (
            f'{indent}<body name="fin_{i}" pos="{_r(pos)} 0 0">\n'
            f'{indent}  <joint name="fin_hinge_{i}" type="hinge" axis="0 0 1" '
            f'stiffness="{_r(k)}" damping="{_r(k * FIN_LOSS_FACTOR / omega)}"/>\n'
            f'{indent}  <geom name="fin_{i}" type="box" size="{size}" pos="{_r(0.5 * seg)} 0 0" '
            f'mass="{_r(mass)}" contype="0" conaffinity="0" rgba=".9 .9 .95 .6" {fluid}/>\n'
        )
        close = f"{indent}</body>\n" + close
    return out + close


def swimmer_xml(p: BhsbaParams | None = None) -> str:
    """Fish-like swimmer: head, the BH-SBA as the tail joint, a stiff fin; MuJoCo fluid model."""
    p = p or BhsbaParams()
    sp = swimmer_params(p)
    fin_len = fin_length_m(sp)
    head_len = _SWIMMER_HEAD_M
    fin_mass = FIN_DENSITY_KG_M3 * fin_len * FIN_HEIGHT_M * FIN_THICKNESS_M
    spine = sp.spine_mass_kg if sp.has_spine else 0.0
    head_mass = SWIMMER_MASS_KG - sp.n_actuators * sp.actuator_mass_kg - spine - fin_mass
    a = sp.actuator
    head_r = 0.5 * math.hypot(a.section_width_m, a.section_thickness_m)
    fluid = 'fluidshape="ellipsoid"'
    geoms = {}
    for link, sign in (("head", -1.0), ("tail", 1.0)):
        g = _link_geoms(sp, link, sign, "z", mass=True)
        geoms[link] = g
    return (
        _header(
            f"bhsba swimmer ({p.variant})",
            sp,
            f' gravity="0 0 0" density="{_r(WATER_DENSITY_KG_M3)}"'
            f' viscosity="{_r(WATER_VISCOSITY_PA_S)}"',
        )
        + _defaults(sp, "0 0 1")
        + _assets()
        + f"""  <worldbody>
    <body name="head" pos="0 0 0.1" childclass="bhsba">
      <freejoint name="root"/>
      <geom name="head_shell" type="ellipsoid" size="{_v(0.5 * head_len, head_r, head_r)}"
            pos="{_r(-0.5 * sp.length_m - 0.5 * head_len)} 0 0" mass="{_r(head_mass)}"
            material="bhsba_spine" contype="0" conaffinity="0" {fluid}/>
{geoms["head"]}{_anchor_sites(sp, -1.0, "anchor_head")}\
      <site name="centroid" size="0.001" group="4"/>
      <camera name="tracking" mode="trackcom" pos="0 0 0.45" xyaxes="1 0 0 0 1 0"/>
      <body name="tail_link">
        <joint name="spine_hinge" class="spine_hinge"/>
{geoms["tail"]}{_anchor_sites(sp, 1.0, "anchor_tail")}\
{_fin_chain(sp, fluid)}      </body>
    </body>
  </worldbody>
"""
        + _spring_tendon(sp, "anchor_head", "anchor_tail")
        + """  <actuator>
    <motor name="spine_bend" class="bend" joint="spine_hinge"/>
  </actuator>
  <sensor>
    <framepos name="framepos_centroid" objtype="site" objname="centroid"/>
    <framelinvel name="framelinvel_centroid" objtype="site" objname="centroid"/>
    <jointpos name="jointpos_spine_hinge" joint="spine_hinge"/>
  </sensor>
"""
        + f"""  <keyframe>
    <key name="home" qpos="0 0 0.1 1 0 0 0 {_r(_home_angle(sp))}"/>
  </keyframe>
</mujoco>
""".replace('class="visual" type="box"', f'class="visual" {fluid} type="box"')
    )


@dataclasses.dataclass(frozen=True)
class GraspObject:
    """A light object for the pneumatic grasp (ASSUMPTION: an egg-sized ball, seed Movie S9)."""

    radius_m: float = 22.0e-3
    mass_kg: float = 57.0e-3  # a fresh egg, about 57 g


def gripper_xml(p: BhsbaParams | None = None, obj: GraspObject = GraspObject()) -> str:
    """Two BH-SBA fingers hanging from a palm on a vertical slide; an object on the floor."""
    p = p or gripper_params()
    fingers = []
    for name, sign in (("left", 1.0), ("right", -1.0)):
        # Finger frame: x down the finger (toward -z world), hinge axis so +theta closes.
        x0 = sign * 0.5 * GRIPPER_FINGER_GAP_M
        quat = _v(math.sqrt(0.5), 0, math.sqrt(0.5), 0)  # x -> -z
        axis = "0 1 0" if sign > 0 else "0 -1 0"
        fingers.append(
            f"""      <body name="{name}_root" pos="{_r(x0)} 0 {_r(-0.5 * p.length_m)}" quat="{quat}">
{_link_geoms(p, f"{name}_base", -1.0, "y", mass=True)}{_anchor_sites(p, -1.0, f"anchor_{name}_base")}\
        <body name="{name}_finger">
          <joint name="{name}_hinge" class="spine_hinge" axis="{axis}"/>
{_link_geoms(p, f"{name}_tip", 1.0, "y", mass=True)}{_anchor_sites(p, 1.0, f"anchor_{name}_tip")}\
          <geom name="{name}_pad" type="capsule" size="0.006"
                fromto="{_v(0.05 * p.length_m, 0, 0, 0.5 * p.length_m, 0, 0)}" mass="0.001"/>
        </body>
      </body>
"""
        )
    tendons = ""
    if p.has_spring:
        rest = p.anchor_distance_m - p.pretension_m
        tendons = "  <tendon>\n"
        for name in ("left", "right"):
            tendons += (
                f'    <spatial name="{name}_spring" stiffness="{_r(p.spring_stiffness_n_per_m)}" '
                f'springlength="{_r(rest)}" width="0.001" material="bhsba_spring">\n'
                f'      <site site="anchor_{name}_base"/>\n      <site site="anchor_{name}_tip"/>\n'
                f"    </spatial>\n"
            )
        tendons += "  </tendon>\n"
    theta0 = _home_angle(p)
    palm_z = p.length_m + 0.3 * obj.radius_m  # fingertips below the object's equator
    return (
        _header("bhsba gripper", p)
        + _defaults(p, "0 1 0", friction=GRIPPER_FRICTION).replace(
            "    </default>\n  </default>",
            f'      <default class="lift">\n        <position kp="{_r(GRIPPER_LIFT_KP_N_PER_M)}" ctrlrange="0 {_r(GRIPPER_LIFT_RANGE_M)}"/>\n'
            "      </default>\n    </default>\n  </default>",
        )
        + _assets()
        + f"""  <worldbody>
    <body name="palm" pos="0 0 {_r(palm_z)}" childclass="bhsba">
      <joint name="lift" type="slide" axis="0 0 1" damping="20"/>
      <geom name="palm_plate" type="box" size="{_v(0.5 * GRIPPER_FINGER_GAP_M + 0.01, 0.02, 0.004)}"
            mass="0.05" material="bhsba_spine"/>
      <camera name="tracking" mode="trackcom" pos="0 -0.35 0" xyaxes="1 0 0 0 0 1"/>
{"".join(fingers)}    </body>
    <body name="object" pos="0 0 {_r(obj.radius_m)}">
      <freejoint name="object_root"/>
      <geom name="object" type="sphere" size="{_r(obj.radius_m)}" mass="{_r(obj.mass_kg)}"
            friction="{_r(GRIPPER_FRICTION)} 0.005 0.0001" material="bhsba_actuator"/>
    </body>
  </worldbody>
"""
        + tendons
        + """  <actuator>
    <motor name="left_bend" class="bend" joint="left_hinge"/>
    <motor name="right_bend" class="bend" joint="right_hinge"/>
    <position name="lift" class="lift" joint="lift"/>
  </actuator>
  <sensor>
    <framepos name="framepos_object" objtype="body" objname="object"/>
    <jointpos name="jointpos_left_hinge" joint="left_hinge"/>
    <jointpos name="jointpos_right_hinge" joint="right_hinge"/>
  </sensor>
"""
        + f"""  <keyframe>
    <key name="home" qpos="0 {_r(theta0)} {_r(theta0)} 0 0 {_r(obj.radius_m)} 1 0 0 0"/>
  </keyframe>
</mujoco>
"""
    )


def scene_xml(kind: str, slope_rad: float = 0.0) -> str:
    """A scene including the rig file and ../common/*.xml; the crawler gets a floor (tilted)."""
    robot = ROBOT_FILES[kind]
    floor = ""
    if kind in ("crawler", "gripper"):
        quat = _v(math.cos(slope_rad / 2), 0, -math.sin(slope_rad / 2), 0)
        # MuJoCo takes the larger friction of a pair: the crawler's floor is as smooth as the
        # heels, so each foot part brings its own coefficient.
        mu = HEEL_FRICTION if kind == "crawler" else FOOT_FRICTION
        floor = (
            f'    <geom name="floor" type="plane" size="2 2 0.05" material="grid" quat="{quat}"\n'
            f'          friction="{_r(mu)} 0.005 0.0001" solref="0.002 1"/>\n'
        )
    return f"""<mujoco model="bhsba {kind} scene">
  <include file="{robot}"/>
  <include file="../common/visual.xml"/>
  <include file="../common/skybox.xml"/>
  <include file="../common/materials.xml"/>

  <statistic center="0 0 0.05" extent="0.3"/>
  <worldbody>
    <light name="top" pos="0 0 1.5" dir="0 0 -1" directional="true"/>
{floor}    <camera name="side" pos="0 -0.4 0.1" xyaxes="1 0 0 0 0.2 1"/>
  </worldbody>
</mujoco>
"""


_BUILDERS = {
    "swing": swing_rig_xml,
    "crawler": crawler_xml,
    "swimmer": swimmer_xml,
    "gripper": gripper_xml,
}


def robot_xml(kind: str, p: BhsbaParams | None = None, **design) -> str:
    """The rig's MJCF text; `design` passes builder options (e.g. leg_rake_rad)."""
    return _BUILDERS[kind](p, **design)


@functools.lru_cache(maxsize=1)
def _common_assets() -> dict[str, bytes]:
    root = paths.models_dir() / "common"
    return {f"../common/{f.name}": f.read_bytes() for f in root.glob("*.xml")}


def compile_model(
    kind: str, p: BhsbaParams | None = None, slope_rad: float = 0.0, **design
) -> mujoco.MjModel:
    """Compile a scene from memory (the generated text, not the committed files)."""
    assets = dict(_common_assets())
    assets[ROBOT_FILES[kind]] = robot_xml(kind, p, **design).encode()
    return mujoco.MjModel.from_xml_string(scene_xml(kind, slope_rad), assets)


def generated_files() -> dict[str, str]:
    """Every generated file of `models/bhsba/`, path -> text (default BH-SBA, 6 mm)."""
    files = {}
    for kind, robot in ROBOT_FILES.items():
        files[robot] = robot_xml(kind)
        files[f"scene_{kind}.xml"] = scene_xml(kind)
    return files
