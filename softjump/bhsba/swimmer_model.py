"""MJCF of the BH-SBA swimmer (seed 002 Movie S8): head, the BH-SBA as the tail joint, a fin."""

from __future__ import annotations

import math

import mujoco

from softjump import mjcf
from softjump.bhsba.params import SWIM_FREQUENCY_HZ, BhsbaParams
from softjump.bhsba.rig_parts import (
    GEOM,
    SITE_SIZE_M,
    Classes,
    add_anchor,
    add_bend_motor,
    add_defaults,
    add_link_geoms,
    add_sensor,
    add_spring,
    home_angle,
    new_spec,
)
from softjump.mjcf import significant as sig
from softjump.mjcf import significant_all as sig_all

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
WATER_DENSITY_KG_M3 = 1.0e3  # water at 20 C
WATER_VISCOSITY_PA_S = 1.0e-3  # water at 20 C
SWIMMER_ACTUATOR_DIAMETER_M = 25.0e-3  # seed 002 Movie S8: the actuator is 25 mm across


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


def _add_actuator_fluid(
    body: mujoco.MjsBody, sp: BhsbaParams, cls: Classes, name: str, sign: float
) -> None:
    """The wetted actuator half of a link as a 25 mm ellipsoid (Movie S8), fluid forces only."""
    r = 0.5 * SWIMMER_ACTUATOR_DIAMETER_M
    body.add_geom(
        name=name,
        default=cls.visual,
        type=GEOM.mjGEOM_ELLIPSOID,
        size=sig_all((0.25 * sp.length_m, r, r)),
        pos=sig_all((sign * 0.25 * sp.length_m, 0, 0)),
        group=3,
        rgba=[0.5, 0.7, 0.9, 0.2],
        fluid_ellipsoid=1,
    )


def zero_fin_virtual_mass(m: mujoco.MjModel) -> None:
    """Drop MuJoCo's ellipsoid added-mass terms on the fin plates (compiled model).

    MuJoCo computes each plate's virtual mass and inertia from its own ellipsoid: for a plate
    whose chord c / n is short against its height, the normal virtual mass goes as (c / n)^2,
    so the chain's sum falls as 1 / n and vanishes in the continuum limit of the plate chain.
    Setting it to zero is that limit (the speed then converges in the plate count, README);
    the drag, angular drag and Kutta / Magnus lift terms stay. MJCF cannot express it, so the
    library applies it after compiling (`compile_model`, `tasks/bhsba.py`).
    """
    for g in range(m.ngeom):
        if m.geom(g).name.startswith("fin_") and m.geom_fluid[g, 0] > 0.0:
            m.geom_fluid[g, 6:12] = 0.0


def _add_fin_chain(tail: mujoco.MjsBody, sp: BhsbaParams, cls: Classes) -> None:
    """The fin as hinged PET plates (passive, flexible), rooted at the tail link's end."""
    length = fin_length_m(sp)
    seg = length / FIN_SEGMENTS
    mass = FIN_DENSITY_KG_M3 * seg * FIN_HEIGHT_M * FIN_THICKNESS_M
    # Kelvin-Voigt hinge damping c = k tan(delta) / omega at the tail-beat frequency.
    omega = 2.0 * math.pi * SWIM_FREQUENCY_HZ  # the fin's loss factor at the tail beat
    parent = tail
    for i, k in enumerate(fin_hinge_stiffnesses_nm_per_rad(length)):
        pos = 0.5 * sp.length_m if i == 0 else seg
        plate = parent.add_body(name=f"fin_{i}", pos=sig_all((pos, 0, 0)))
        plate.add_joint(
            name=f"fin_hinge_{i}",
            type=mujoco.mjtJoint.mjJNT_HINGE,
            axis=[0, 0, 1],
            stiffness=[sig(k), 0.0, 0.0],
            damping=[sig(k * FIN_LOSS_FACTOR / omega), 0.0, 0.0],
        )
        plate.add_geom(
            name=f"fin_{i}",
            default=cls.main,
            type=GEOM.mjGEOM_BOX,
            size=sig_all((0.5 * seg, 0.5 * FIN_THICKNESS_M, 0.5 * FIN_HEIGHT_M)),
            pos=sig_all((0.5 * seg, 0, 0)),
            mass=sig(mass),
            contype=0,
            conaffinity=0,
            rgba=[0.9, 0.9, 0.95, 0.6],
            fluid_ellipsoid=1,
        )
        parent = plate


def swimmer_spec(p: BhsbaParams | None = None) -> mujoco.MjSpec:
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

    spec = new_spec(f"bhsba swimmer ({p.variant})", sp)
    spec.option.gravity = [0.0, 0.0, 0.0]
    spec.option.density = sig(WATER_DENSITY_KG_M3)
    spec.option.viscosity = sig(WATER_VISCOSITY_PA_S)
    cls = add_defaults(spec, sp, [0, 0, 1])
    head = spec.worldbody.add_body(name="head", pos=[0, 0, 0.1], childclass="bhsba")
    head.add_freejoint(name="root")
    head.add_geom(
        name="head_shell",
        default=cls.main,
        type=GEOM.mjGEOM_ELLIPSOID,
        size=sig_all((0.5 * head_len, head_r, head_r)),
        pos=sig_all((-0.5 * sp.length_m - 0.5 * head_len, 0, 0)),
        mass=sig(head_mass),
        material="bhsba_spine",
        contype=0,
        conaffinity=0,
        fluid_ellipsoid=1,
    )
    add_link_geoms(head, sp, cls, "head", -1.0, "z", mass=True)
    _add_actuator_fluid(head, sp, cls, "head_actuator_fluid", -1.0)
    add_anchor(head, sp, -1.0, "anchor_head")
    head.add_site(name="centroid", size=SITE_SIZE_M, group=4)
    head.add_camera(
        name="tracking",
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
        pos=[0, 0, 0.45],
        xyaxes=[1, 0, 0, 0, 1, 0],
    )
    tail = head.add_body(name="tail_link")
    tail.add_joint(name="spine_hinge", default=cls.hinge)
    add_link_geoms(tail, sp, cls, "tail", 1.0, "z", mass=True)
    _add_actuator_fluid(tail, sp, cls, "tail_actuator_fluid", 1.0)
    add_anchor(tail, sp, 1.0, "anchor_tail")
    _add_fin_chain(tail, sp, cls)
    if sp.has_spring:
        add_spring(spec, sp, "spring", "anchor_head", "anchor_tail")
    add_bend_motor(spec, cls, "spine_bend", "spine_hinge")
    add_sensor(spec, "framepos", "site", "centroid")
    add_sensor(spec, "framelinvel", "site", "centroid")
    add_sensor(spec, "jointpos", "joint", "spine_hinge")
    spec.add_key(name="home", qpos=[0, 0, 0.1, 1, 0, 0, 0, sig(home_angle(sp))])
    return spec


def swimmer_xml(p: BhsbaParams | None = None) -> str:
    """`models/bhsba/swimmer.xml` for parameters `p` (the actuator scaled by `swimmer_params`)."""
    return mjcf.tidy_xml(swimmer_spec(p).to_xml())
