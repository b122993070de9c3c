"""Solids of the jumper (trimesh) and the masses and inertias of the frame and the active bar.

Frame coordinates: origin at the tube centroid C, z up along the tube axis, x toward the jump
(part B, the active bar, sits on the -x side and pushes the ground there). The bottom rim of the
tube is at z = -h_o/2.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
import trimesh

from softjump.jumper.params import JumperParams

_SECTIONS = 96  # facets around the axis


@dataclasses.dataclass(frozen=True)
class MassProperties:
    mass_kg: float
    com_m: np.ndarray  # (3,) in frame coordinates
    inertia_kg_m2: np.ndarray  # (3, 3) about the COM


def _revolved(profile_rz: np.ndarray) -> trimesh.Trimesh:
    """A closed solid of revolution about z from a closed (r, z) polygon."""
    mesh = trimesh.creation.revolve(profile_rz, sections=_SECTIONS)
    if mesh.volume < 0:
        mesh.invert()
    return mesh


def _annulus_profile(r_in: float, r_out: float, z0: float, z1: float) -> np.ndarray:
    return np.array([[r_in, z0], [r_out, z0], [r_out, z1], [r_in, z1], [r_in, z0]])


def tube(p: JumperParams) -> trimesh.Trimesh:
    z0 = -p.centroid_height_m
    return _revolved(
        _annulus_profile(p.tube_inner_radius_m, p.tube_outer_radius_m, z0, z0 + p.tube_height_m)
    )


def cap(p: JumperParams) -> trimesh.Trimesh:
    z0 = p.centroid_height_m
    return _revolved(_annulus_profile(0.0, p.tube_outer_radius_m, z0, z0 + p.cap_thickness_m))


def film(p: JumperParams) -> trimesh.Trimesh:
    z0 = -p.centroid_height_m
    return _revolved(
        _annulus_profile(p.shell_base_radius_m, p.tube_inner_radius_m, z0, z0 + p.film_thickness_m)
    )


def _shell_profile(p: JumperParams) -> tuple[np.ndarray, np.ndarray]:
    """Outer and inner (r, z) curves of the inverted shell, pole first."""
    center_z = -p.centroid_height_m - (p.shell_radius_m - p.shell_rise_m)
    phi = np.linspace(0.0, p.shell_polar_angle_rad, 24)
    half_t = 0.5 * p.shell_thickness_m
    curves = []
    for radius in (p.shell_radius_m + half_t, p.shell_radius_m - half_t):
        curves.append(np.c_[radius * np.sin(phi), center_z + radius * np.cos(phi)])
    return curves[0], curves[1]


def shell(p: JumperParams) -> trimesh.Trimesh:
    """The inverted spherical shell: mid-surface radius r_i, rim on the tube's bottom plane."""
    outer, inner = _shell_profile(p)
    return _revolved(np.vstack([outer, inner[::-1], outer[:1]]))


def half_shell_properties(p: JumperParams) -> MassProperties:
    """Mass properties of part F, the +x half of the shell (split at the horizontal fissure).

    By symmetry the half has half the mass and, about the full shell's COM, half its inertia
    tensor; its COM sits off the axis at x = 2 (integral r^2 dr dz) / (pi integral r dr dz),
    both integrals over the (r, z) profile by Green's theorem.
    """
    full = shell(p)
    outer, inner = _shell_profile(p)
    ring = np.vstack([outer, inner[::-1], outer[:1]])
    r, z = ring[:, 0], ring[:, 1]
    dz = np.diff(z)
    r_mid = 0.5 * (r[1:] + r[:-1])
    area_r = abs(np.sum(0.5 * r_mid**2 * dz))  # integral r dr dz = contour of r^2/2 dz
    area_r2 = abs(
        np.sum((r[1:] ** 3 + r[1:] ** 2 * r[:-1] + r[1:] * r[:-1] ** 2 + r[:-1] ** 3) / 12.0 * dz)
    )
    mass = 0.5 * full.volume * p.density_kg_m3
    offset = np.array([2.0 * area_r2 / (math.pi * area_r), 0.0, 0.0])
    about_full_com = 0.5 * full.moment_inertia * p.density_kg_m3
    inertia = about_full_com - mass * (
        np.dot(offset, offset) * np.eye(3) - np.outer(offset, offset)
    )
    return MassProperties(float(mass), full.center_mass + offset, inertia)


def mesh_properties(mesh: trimesh.Trimesh, density: float) -> MassProperties:
    """Mass, COM and inertia about the COM of a closed mesh of uniform density (trimesh)."""
    return MassProperties(
        float(mesh.volume * density), np.array(mesh.center_mass), mesh.moment_inertia * density
    )


def combine(parts: list[MassProperties]) -> MassProperties:
    """Mass properties of rigidly joined parts (parallel-axis theorem)."""
    masses = np.array([part.mass_kg for part in parts])
    total = masses.sum()
    com = sum(part.mass_kg * part.com_m for part in parts) / total
    inertia = np.zeros((3, 3))
    for part in parts:
        d = part.com_m - com
        inertia += part.inertia_kg_m2 + part.mass_kg * (np.dot(d, d) * np.eye(3) - np.outer(d, d))
    return MassProperties(float(total), com, inertia)


@functools.lru_cache(maxsize=8)
def frame_properties(p: JumperParams) -> MassProperties:
    """Tube, cap, film and part F (the +x half of the shell): the seed's rigid frame."""
    solids = [mesh_properties(m(p), p.density_kg_m3) for m in (tube, cap, film)]
    return combine(solids + [half_shell_properties(p)])


@functools.lru_cache(maxsize=8)
def shell_mass_kg(p: JumperParams) -> float:
    return float(shell(p).volume * p.density_kg_m3)


def bar_mass_kg(p: JumperParams) -> float:
    """Active bar mass m_i/2, half the shell (seed 000 §3.2)."""
    return 0.5 * shell_mass_kg(p)


def bar_inertia_kg_m2(p: JumperParams) -> float:
    """A uniform bar about its centre, (m/12) L^2 (the seed's bar is one-dimensional)."""
    return bar_mass_kg(p) * p.bar_length_m**2 / 12.0


def total_mass_kg(p: JumperParams) -> float:
    return frame_properties(p).mass_kg + bar_mass_kg(p)


def bar_hinge_position_m(p: JumperParams) -> np.ndarray:
    """The hinge of part B: the shell's rim on the -x side, one bar radius above the bottom plane."""
    return np.array([-p.shell_base_radius_m, 0.0, -p.centroid_height_m + 0.5 * p.shell_thickness_m])


def bar_reference_angle_rad(theta_1_rad: float) -> float:
    """Tilt of the frame line theta is measured from, so that the bar is flush with the bottom
    plane at theta_1 (pi/2 - theta_1 from the tube axis, toward +x)."""
    return 0.5 * math.pi - theta_1_rad
