"""Closed-form calibration of the BH-SBA's soft bending actuator (SBA): EI, EA, pressure torque.

Writes `models/bhsba/calibration/sba.json` (source "analytic"); `softjump.fem` may later write the
same file (same keys) from a finite-element run. This module is the one source of truth for the
actuator's geometry and material: `softjump.bhsba` reads them only through the calibration file.

Seed: `../shared/seeds/002_ff9d69c7e7fbcbc5.txt` ("seed 002"). Its Table S1 did not survive the text
extraction; the values below are Table S1 as quoted in issue 5 (E, L, channel, section) and the
seeds README's reading (density 1e-9 t/mm^3 = 1000 kg/m^3).

Model (homogenised, linear elastic, as seed 002 S-2 "simplified through homogenization"):
- Section: a solid b x h rectangle (b = 20 mm wide, h = 14 mm thick in the bending direction;
  ASSUMPTION on which side is which: two 20 mm actuators beside a spine make the 60 mm wide
  crawler of Movie S4). EI = E b h^3 / 12, EA = E b h.
- Channels: Fig. S1B calls them "patterned": PneuNet-style chambers, 2 mm gap along the length
  and 6 mm deep (Table S1's "channel 2 x 6 mm"), spanning the width less two side walls
  (ASSUMPTION: 2 mm each, span w_c = 16 mm), centred in each half of the thickness (ASSUMPTION:
  e = h/4 = 3.5 mm: 6 mm chamber, 0.5 mm roof, 0.5 mm to the mid-plane), one set per face of
  the two-way actuator. Inter-chamber walls 2 mm (ASSUMPTION) set the chamber volume only.
- Pressure torque: cutting the beam through a pressurised chamber, the fluid pushes on the
  chamber's end wall with p A_c (A_c = w_c x depth) at its centroid; the solid must carry that
  as a tension p A_c and a moment p A_c e about the neutral axis (the driving moment of the
  pressure on the chamber's front and rear walls). Blocked torque T_b(p) = A_c e p; free
  curvature kappa = T_b / EI, so the free bending angle is theta_free(p) = A_c e L p / EI
  (uniform curvature, linear). Neglected: the axial strain p A_c / EA, wall ballooning and
  strain stiffening (the seed's Yeoh C20 > 0), so the free angle grows without bound with p and
  overestimates large bends; the map is meant for the constrained (spine) variants.
  (A straight 2 x 6 mm channel along the length would give A_c = 12 mm^2, 8x less torque:
  too little for the BH-SBA to cross its S-4 barrier at 20 kPa by the S-5 energy argument.)
"""

from __future__ import annotations

import numpy as np

from softjump.calibration import files

GENERATOR = "softjump.calibration.sba_analytic"
SOLVER_VERSION = "sba-analytic-v2"
ROBOT = "bhsba"
NAME = "sba"

# Keys every SBA calibration carries (the FEM one must write them too).
REQUIRED = (
    "bending_stiffness_n_m2",
    "axial_stiffness_n",
    "length_m",
    "mass_per_length_kg_per_m",
    "channel_volume_m3",
    "free_angle_at_20kpa_rad",
    "max_pressure_pa",
)
CURVES = ("free_bending", "blocked_torque")

INPUTS = {
    "youngs_modulus_pa": 35.0e3,  # seed 002 Table S1 (via issue 5): E of Ecoflex-50, homogenised
    "length_m": 70.0e-3,  # seed 002 Table S1 (issue 5), S-8 text: L = 70 mm
    "section_width_m": 20.0e-3,  # seed 002 Table S1 (issue 5): section 14 x 20 mm; b (ASSUMPTION)
    "section_thickness_m": 14.0e-3,  # seed 002 Table S1 (issue 5): h, bending direction
    "channel_gap_m": 2.0e-3,  # seed 002 Table S1 (issue 5): channel 2 x 6 mm; gap along L
    "channel_depth_m": 6.0e-3,  # seed 002 Table S1 (issue 5): depth through the thickness
    "side_wall_m": 2.0e-3,  # ASSUMPTION: chamber side walls, span = b - 2 x side wall
    "chamber_wall_m": 2.0e-3,  # ASSUMPTION: walls between chambers (volume only)
    "channel_offset_m": 3.5e-3,  # ASSUMPTION: chamber centred in its half, e = h / 4
    "density_kg_per_m3": 1.0e3,  # seed 002 Table S1 as read in seeds README (1e-9 t/mm^3)
    "max_pressure_pa": 200.0e3,  # ASSUMPTION: range of the map (seed uses up to 160 kPa)
    "curve_points": 21,
}


def bending_stiffness_n_m2(inputs: dict = INPUTS) -> float:
    """Homogenised EI = E b h^3 / 12 of one actuator (N m^2)."""
    b, h = inputs["section_width_m"], inputs["section_thickness_m"]
    return inputs["youngs_modulus_pa"] * b * h**3 / 12.0


def axial_stiffness_n(inputs: dict = INPUTS) -> float:
    """Homogenised EA = E b h of one actuator (N), the stiffness of S-2's stretching term."""
    return inputs["youngs_modulus_pa"] * inputs["section_width_m"] * inputs["section_thickness_m"]


def torque_per_pressure_nm_per_pa(inputs: dict = INPUTS) -> float:
    """Blocked torque per unit pressure, A_c e (m^3 = N m / Pa)."""
    return chamber_area_m2(inputs) * inputs["channel_offset_m"]


def chamber_area_m2(inputs: dict = INPUTS) -> float:
    """A_c: a chamber's end wall, depth x span (m^2)."""
    span = inputs["section_width_m"] - 2.0 * inputs["side_wall_m"]
    return inputs["channel_depth_m"] * span


def channel_volume_m3(inputs: dict = INPUTS) -> float:
    """Air volume of one face's chambers over the length (m^3): A_c L x gap / pitch."""
    gap = inputs["channel_gap_m"]
    fraction = gap / (gap + inputs["chamber_wall_m"])
    return chamber_area_m2(inputs) * inputs["length_m"] * fraction


def blocked_torque_nm(pressure_pa: float | np.ndarray, inputs: dict = INPUTS) -> np.ndarray:
    """T_b(p) = A_c e p: torque of one pressurised face held straight (N m)."""
    return torque_per_pressure_nm_per_pa(inputs) * np.asarray(pressure_pa, dtype=float)


def free_angle_rad(pressure_pa: float | np.ndarray, inputs: dict = INPUTS) -> np.ndarray:
    """Unloaded bending angle, T_b L / EI (uniform curvature over the length L)."""
    return blocked_torque_nm(pressure_pa, inputs) * inputs["length_m"] / bending_stiffness_n_m2(
        inputs
    )


def values(inputs: dict = INPUTS) -> dict[str, float]:
    b, h = inputs["section_width_m"], inputs["section_thickness_m"]
    return {
        "bending_stiffness_n_m2": bending_stiffness_n_m2(inputs),
        "axial_stiffness_n": axial_stiffness_n(inputs),
        "length_m": inputs["length_m"],
        "section_width_m": b,
        "section_thickness_m": h,
        "mass_per_length_kg_per_m": inputs["density_kg_per_m3"] * b * h,
        "channel_volume_m3": channel_volume_m3(inputs),
        "torque_per_pressure_nm_per_pa": torque_per_pressure_nm_per_pa(inputs),
        "free_angle_at_20kpa_rad": float(free_angle_rad(20.0e3, inputs)),
        "max_pressure_pa": inputs["max_pressure_pa"],
    }


def curves(inputs: dict = INPUTS) -> dict[str, dict[str, list[float]]]:
    pressure = np.linspace(0.0, inputs["max_pressure_pa"], int(inputs["curve_points"]))
    return {
        "free_bending": {
            "pressure_pa": pressure.tolist(),
            "angle_rad": free_angle_rad(pressure, inputs).tolist(),
        },
        "blocked_torque": {
            "pressure_pa": pressure.tolist(),
            "torque_nm": blocked_torque_nm(pressure, inputs).tolist(),
        },
    }


def write(path=None) -> files.Calibration:
    """Write `models/bhsba/calibration/sba.json` from the closed-form model."""
    return files.write(
        ROBOT,
        NAME,
        source="analytic",
        generator=GENERATOR,
        solver_version=SOLVER_VERSION,
        inputs=INPUTS,
        values=values(),
        curves=curves(),
        notes=__doc__.strip(),
        path=path,
    )


if __name__ == "__main__":
    print(write().path)
