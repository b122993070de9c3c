"""Closed-form calibration of the BH-SBA's soft bending actuator (`sba.json`, the robots'
default): EI, EA and the pressure torque, on the spine with one fitted input (the spine coupling
beta); the one source of truth for the actuator's geometry and material, which `softjump.bhsba`
reads only through the file. Model and assumptions: models/bhsba/README.md, "Calibration:
sba.json".
"""

from __future__ import annotations

import numpy as np

from softjump.calibration import files

_SMALL_RAD = 1e-3  # below it the series of theta / (2 tan(theta/2)) is used

GENERATOR = "softjump.bhsba.actuator_analytic"
SOLVER_VERSION = "sba-analytic-v4"
ROBOT = "bhsba"
NAME = "sba"
# The file's notes: a fixed pointer to the derivation (prose there is not data here).
NOTES = "See models/bhsba/README.md, 'Calibration: sba.json'"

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
CURVES = ("free_bending", "blocked_torque")  # the analytic file adds "torque_map"
# What the robot's loader reads (softjump.bhsba.params): name -> (columns, least points). The
# torque map and (FEM files) the free bending curve are read when present; then they need these.
REQUIRED_CURVES = {"blocked_torque": (("pressure_pa", "torque_nm"), 2)}
OPTIONAL_CURVES = {
    "torque_map": (("angle_rad", "pressure_pa", "torque_nm"), 4),  # >= 2 angles x 2 pressures
    "free_bending": (("pressure_pa", "angle_rad"), 2),
}

INPUTS = {
    "youngs_modulus_pa": 35.0e3,  # seed 002 Table S1 (via issue 5): E of Ecoflex-50, homogenised
    "length_m": 70.0e-3,  # seed 002 Table S1 (issue 5), S-8 text: L = 70 mm
    "section_width_m": 20.0e-3,  # seed 002 Table S1 (issue 5): section 14 x 20 mm; b (ASSUMPTION)
    "section_thickness_m": 14.0e-3,  # seed 002 Table S1 (issue 5): h, bending direction
    "channel_gap_m": 2.0e-3,  # seed 002 Table S1 (issue 5): channel 2 x 6 mm; gap along L
    "channel_depth_m": 6.0e-3,  # seed 002 Table S1 (issue 5): depth through the thickness
    "side_wall_m": 2.0e-3,  # ASSUMPTION: chamber side walls, span = b - 2 x side wall
    "chamber_wall_m": 2.0e-3,  # ASSUMPTION: wall between neighbouring (interleaved) chambers
    "roof_m": 1.0e-3,  # ASSUMPTION: sealing layer over each face's chambers (cast Ecoflex)
    "end_wall_m": 4.0e-3,  # ASSUMPTION: solid ends (base and tip), 70 mm = 2 x 4 + 8 x 8 - 2
    "density_kg_per_m3": 1.0e3,  # seed 002 Table S1 as read in seeds README (1e-9 t/mm^3)
    "max_pressure_pa": 160.0e3,  # ASSUMPTION: range of the map, issue 5's swimmer pressure
    # FITTED (models/bhsba/README.md "Spine coupling"): share of S-2's axial squeeze taken by the
    # chambers; the middle of the window 0.119-0.160 that seed 002's three spine statements
    # leave (Fig. S7 caption: 8 mm snaps at 30 kPa; Movie S2: H-SBA reaches 60 deg at 80 kPa).
    "spine_coupling": 0.14,
    "curve_points": 21,
    "map_max_angle_rad": 1.5707963267948966,  # torque_map range +-90 deg: the gripper's 85 deg stop
    "map_angle_points": 73,  # 2.5 deg steps
}
# The section's dimensions among INPUTS (m), as the FEM calibrations read them.
SECTION_KEYS = (
    "length_m",
    "section_width_m",
    "section_thickness_m",
    "channel_gap_m",
    "channel_depth_m",
    "side_wall_m",
    "chamber_wall_m",
    "roof_m",
    "end_wall_m",
)


def bending_stiffness_n_m2(inputs: dict = INPUTS) -> float:
    """Homogenised EI = E b h^3 / 12 of one actuator (N m^2)."""
    b, h = inputs["section_width_m"], inputs["section_thickness_m"]
    return inputs["youngs_modulus_pa"] * b * h**3 / 12.0


def axial_stiffness_n(inputs: dict = INPUTS) -> float:
    """Homogenised EA = E b h of one actuator (N), the stiffness of S-2's stretching term."""
    return inputs["youngs_modulus_pa"] * inputs["section_width_m"] * inputs["section_thickness_m"]


def channel_offset_m(inputs: dict = INPUTS) -> float:
    """e: a face's chamber centroid to the mid-plane, h/2 - roof - depth/2 (m)."""
    h, roof, depth = inputs["section_thickness_m"], inputs["roof_m"], inputs["channel_depth_m"]
    return 0.5 * h - roof - 0.5 * depth


def torque_per_pressure_nm_per_pa(inputs: dict = INPUTS) -> float:
    """Blocked torque per unit pressure, A_c e (m^3 = N m / Pa)."""
    return chamber_area_m2(inputs) * channel_offset_m(inputs)


def chamber_area_m2(inputs: dict = INPUTS) -> float:
    """A_c: a chamber's end wall, depth x span (m^2)."""
    span = inputs["section_width_m"] - 2.0 * inputs["side_wall_m"]
    return inputs["channel_depth_m"] * span


def chambers_per_face(inputs: dict = INPUTS) -> int:
    """Chambers of one face: the interleaved pitch 2 (gap + wall) between the end walls."""
    pitch = 2.0 * (inputs["channel_gap_m"] + inputs["chamber_wall_m"])
    inner = inputs["length_m"] - 2.0 * inputs["end_wall_m"] + inputs["chamber_wall_m"]
    return round(inner / pitch)


def channel_volume_m3(inputs: dict = INPUTS) -> float:
    """Air volume of one face's chambers (m^3): n_c x A_c x gap."""
    return chambers_per_face(inputs) * chamber_area_m2(inputs) * inputs["channel_gap_m"]


def mass_per_length_kg_per_m(inputs: dict = INPUTS) -> float:
    """Solid rubber per length: b h less both faces' chambers, times the density (kg/m)."""
    solid = inputs["section_width_m"] * inputs["section_thickness_m"] * inputs["length_m"]
    solid -= 2.0 * channel_volume_m3(inputs)
    return inputs["density_kg_per_m3"] * solid / inputs["length_m"]


def blocked_torque_nm(pressure_pa: float | np.ndarray, inputs: dict = INPUTS) -> np.ndarray:
    """T_b(p) = A_c e p: torque of one pressurised face held straight (N m)."""
    return torque_per_pressure_nm_per_pa(inputs) * np.asarray(pressure_pa, dtype=float)


def free_angle_rad(pressure_pa: float | np.ndarray, inputs: dict = INPUTS) -> np.ndarray:
    """Unloaded bending angle, T_b L / EI (uniform curvature over the length L)."""
    return (
        blocked_torque_nm(pressure_pa, inputs) * inputs["length_m"] / bending_stiffness_n_m2(inputs)
    )


def spine_strain(theta_rad: float | np.ndarray) -> np.ndarray:
    """S-2's axial (compressive) strain of an actuator on the spine, 1 - theta / (2 tan(theta/2))
    (even in theta; series below 1e-3 rad)."""
    theta = np.abs(np.asarray(theta_rad, dtype=float))
    safe = np.where(theta < _SMALL_RAD, 1.0, theta)
    exact = 1.0 - safe / (2.0 * np.tan(0.5 * safe))
    series = theta**2 / 12.0 + theta**4 / 720.0
    return np.where(theta < _SMALL_RAD, series, exact)


def spine_strain_rate(theta_rad: float | np.ndarray) -> np.ndarray:
    """d eps / d theta of `spine_strain` (odd in theta)."""
    theta = np.asarray(theta_rad, dtype=float)
    a = np.abs(theta)
    safe = np.where(a < _SMALL_RAD, 1.0, a)
    t = np.tan(0.5 * safe)
    exact = -(1.0 / (2.0 * t) - safe * (1.0 + t**2) / (4.0 * t**2))
    series = a / 6.0 + a**3 / 180.0
    return np.sign(theta) * np.where(a < _SMALL_RAD, series, exact)


def spine_lever_m(theta_rad: float | np.ndarray, inputs: dict = INPUTS) -> np.ndarray:
    """T_p / (p A_c) on the spine: e sec^2(theta/2) - beta L d eps/dtheta (m)."""
    theta = np.asarray(theta_rad, dtype=float)
    bend = channel_offset_m(inputs) / np.cos(0.5 * theta) ** 2
    return bend - inputs["spine_coupling"] * inputs["length_m"] * spine_strain_rate(theta)


def spine_torque_nm(
    pressure_pa: float | np.ndarray, theta_rad: float | np.ndarray, inputs: dict = INPUTS
) -> np.ndarray:
    """T_p(p, theta): one face of one actuator on the spine, toward that face's bend (N m)."""
    return (
        chamber_area_m2(inputs)
        * np.asarray(pressure_pa, dtype=float)
        * spine_lever_m(theta_rad, inputs)
    )


def spine_volume_change_m3(theta_rad: float | np.ndarray, inputs: dict = INPUTS) -> np.ndarray:
    """Change of one face's chamber volume on the spine, A_c (2 e tan(theta/2) - beta L eps)
    (m^3): its theta-derivative is T_p / p (virtual work)."""
    theta = np.asarray(theta_rad, dtype=float)
    bend = 2.0 * channel_offset_m(inputs) * np.tan(0.5 * theta)
    squeeze = inputs["spine_coupling"] * inputs["length_m"] * spine_strain(theta)
    return chamber_area_m2(inputs) * (bend - squeeze)


def values(inputs: dict = INPUTS) -> dict[str, float]:
    b, h = inputs["section_width_m"], inputs["section_thickness_m"]
    return {
        "bending_stiffness_n_m2": bending_stiffness_n_m2(inputs),
        "axial_stiffness_n": axial_stiffness_n(inputs),
        "length_m": inputs["length_m"],
        "section_width_m": b,
        "section_thickness_m": h,
        "mass_per_length_kg_per_m": mass_per_length_kg_per_m(inputs),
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
        "torque_map": torque_map(pressure, inputs),
    }


def torque_map(pressure_pa: np.ndarray, inputs: dict = INPUTS) -> dict[str, list[float]]:
    """The spine-held T_p(p, theta) on the FEM file's grid layout (rows: every angle at every
    pressure). No volume column: the robots take the face volume from the torque (virtual
    work, `SbaActuator.volume_change_m3`), its one source."""
    top = inputs["map_max_angle_rad"]
    angles = np.linspace(-top, top, int(inputs["map_angle_points"]))
    theta, p = np.repeat(angles, pressure_pa.size), np.tile(pressure_pa, angles.size)
    return {
        "angle_rad": theta.tolist(),
        "pressure_pa": p.tolist(),
        "torque_nm": spine_torque_nm(p, theta, inputs).tolist(),
    }


def torque_map_table(
    cal: files.Calibration,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None]:
    """(angles_rad, pressures_pa, torque_nm[angle, pressure], volume_m3 or None) of a file's
    `torque_map` curve (rows: every angle, rising, at every pressure); CalibrationError naming
    the file if it is not that grid."""
    m = cal.curves["torque_map"]
    column = np.asarray(m["angle_rad"])
    angles = np.unique(column)
    n = column.size // max(len(angles), 1)
    if n < 2 or column.size != len(angles) * n or not np.array_equal(column, np.repeat(angles, n)):
        raise files.CalibrationError(
            f"{cal.path}: torque_map must list every angle (rising) at the same pressures, got "
            f"{column.size} rows for {len(angles)} angles"
        )
    grid = np.asarray(m["pressure_pa"]).reshape(len(angles), n)
    if not np.allclose(grid, grid[0][None, :]) or np.any(np.diff(grid[0]) <= 0.0):
        raise files.CalibrationError(f"{cal.path}: torque_map pressures differ between angles")
    torque = np.asarray(m["torque_nm"]).reshape(len(angles), n)
    volume = np.asarray(m["volume_m3"]).reshape(len(angles), n) if "volume_m3" in m else None
    return angles, grid[0], torque, volume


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
        notes=NOTES,
        path=path,
    )


if __name__ == "__main__":
    print(write().path)
