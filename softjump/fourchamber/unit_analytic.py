"""The four-chamber PneuNet unit's Yeoh moment balance (seed 001 §3.1-3.2) and its calibration
file `unit.json`, which the finger loads: the one source of truth for the actuator's
cross-section and material (`PneuNetSection`; the robot's `ActuatorParams` and the FEM generator
take it), since nothing below the robot may import `softjump.fourchamber`. Derivation:
models/fourchamber/README.md, "Calibration: unit.json".
"""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy import optimize

from softjump.calibration import files

GENERATOR = "softjump.fourchamber.unit_analytic"
SOLVER_VERSION = "pneunet-yeoh-moment-v1"
# The file's notes: a fixed pointer to the derivation (prose there is not data here).
NOTES = "See models/fourchamber/README.md, 'Calibration: unit.json'"

# Keys every `fourchamber/unit` calibration carries (the FEM one too).
REFERENCE_PRESSURE_PA = 100.0e3  # seed 001 §2.2: the FEM bend angles are quoted at 100 kPa
REQUIRED = ("influence_k", "bend_angle_single_100kpa_rad", "bend_angle_dual_100kpa_rad")
CURVE_COLUMNS = ("pressure_pa", "unit_angle_rad", "blocked_moment_nm")
# What FingerMechanics.load reads: name -> (columns, least points) (interpolated tables).
REQUIRED_CURVES = {name: (CURVE_COLUMNS, 2) for name in ("single_chamber", "dual_chamber")}

_STRIPS = 24  # strips per wall across the bending direction (quadrature of the section integral)


@dataclasses.dataclass(frozen=True)
class PneuNetSection:
    """Cross-section, pitch and material of one unit of the four-chamber actuator (SI).

    The section is a square of side `outer_width_m`, split by a cruciform constraint layer of
    thickness `constraint_thickness_m` into four square chambers, each closed on its two outer
    sides by walls of thickness `wall_thickness_m`. Along the axis a unit of pitch
    `unit_length_m` is a chamber of length `chamber_length_m` between two end walls of
    `end_wall_thickness_m`, then a gap (the PneuNet inter-chamber gap) of `gap_m`, in which only
    a centred cross of the two constraint arms, each `gap_cruciform_span_m` long, joins the units.
    """

    unit_length_m: float = 6.5e-3  # l, seed 001 §3.1 (after Eq. 5)
    n_units: int = 7  # n effective units, seed 001 §3 assumption (4)
    c10_pa: float = 0.16e6  # Yeoh C10, seed 001 §2.2
    c20_pa: float = 0.02e6  # Yeoh C20, seed 001 §2.2
    influence_k: float = 0.6  # seed 001 §4.2 (dual-chamber least squares), reused for single
    # ASSUMPTION (Table 2 lost): a 16 mm square section, typical of PneuNet fingers; a 1 mm
    # cruciform (seed 001 §4.1 casts the constraint layer in 1 mm cavities).
    outer_width_m: float = 16.0e-3  # ASSUMPTION
    # Our reading of seed 001 §4.1's 1 mm boss / cavity (ASSUMPTION): each cast half of the
    # transverse layer is 1 mm, so the joined layer could also be read as 2 mm (README).
    constraint_thickness_m: float = 1.0e-3
    # ASSUMPTION: outer wall thickness. With this section the balance at k = 0.6 gives 63.3 deg
    # (two chambers) and 52.1 deg (one chamber) at 100 kPa, within 5% of the seed's FEM points
    # 66 / 50 deg (§2.2). The model's single/dual ratio is 0.82-0.85 for any square section
    # (the FEM's is 0.76), so no wall thickness meets both exactly; see README "Geometry".
    wall_thickness_m: float = 1.5e-3  # ASSUMPTION
    end_wall_thickness_m: float = 1.0e-3  # ASSUMPTION (front/back walls of a unit)
    gap_m: float = 1.5e-3  # ASSUMPTION: inter-chamber gap along the axis (PneuNet gap)
    # Span of each cruciform arm that remains in the inter-unit gaps (a centred cross of the
    # two 1 mm arms; the gaps cut everything outside it). The balance takes the constraint as
    # rigid and never reads it; the shipped section keeps the full arms (ASSUMPTION). The FEM
    # reading (`unit_fem.SECTION`) cuts it back (README "FEM reading of the unit").
    gap_cruciform_span_m: float = 16.0e-3
    max_pressure_pa: float = 100.0e3  # seed 001 §2.2/§4.2: tests and FEM up to 100 kPa

    @property
    def chamber_width_m(self) -> float:
        """Inner side of one (square) chamber."""
        return 0.5 * (self.outer_width_m - self.constraint_thickness_m) - self.wall_thickness_m

    @property
    def chamber_length_m(self) -> float:
        """Inner length of a chamber along the axis."""
        return self.unit_length_m - self.gap_m - 2.0 * self.end_wall_thickness_m

    def check(self) -> None:
        if self.chamber_width_m <= 0.0 or self.chamber_length_m <= 0.0:
            raise files.CalibrationError(
                f"section leaves no chamber: width {self.chamber_width_m!r} m, length "
                f"{self.chamber_length_m!r} m"
            )
        if not self.constraint_thickness_m < self.gap_cruciform_span_m <= self.outer_width_m:
            raise files.CalibrationError(
                f"gap cruciform span must be in ({self.constraint_thickness_m!r}, "
                f"{self.outer_width_m!r}] m, got {self.gap_cruciform_span_m!r} m"
            )


DEFAULT_SECTION = PneuNetSection()

# Chamber i (1..4) sits in the section quadrant at angle 225 + 90 (i - 1) deg, so inflating it
# bends the tip the opposite way, phi_i = 45 + 90 (i - 1) deg (seed 001 §2.2: chamber 1 alone
# bends at 45 deg, chambers 1 and 2 at 90 deg).
_QUADRANT_SIGNS = ((-1, -1), (1, -1), (1, 1), (-1, 1))


def yeoh_nominal_stress_pa(stretch: np.ndarray, c10_pa: float, c20_pa: float) -> np.ndarray:
    """Nominal (first Piola) stress of plane-strain incompressible Yeoh rubber (seed Eqs. 1-2)."""
    lam = np.asarray(stretch, dtype=float)
    i1_minus_3 = lam**2 + lam**-2 - 2.0
    return 2.0 * (lam - lam**-3) * (c10_pa + 2.0 * c20_pa * i1_minus_3)


def _rectangles(section: PneuNetSection, chamber: int) -> tuple[list, list]:
    """(chamber face, resisting walls) of chamber 1..4 as (x0, x1, y0, y1) rectangles, m."""
    sx, sy = _QUADRANT_SIGNS[chamber - 1]
    h = 0.5 * section.constraint_thickness_m
    half = 0.5 * section.outer_width_m
    inner = half - section.wall_thickness_m

    def box(a0, a1, b0, b1):
        xs = sorted((sx * a0, sx * a1))
        ys = sorted((sy * b0, sy * b1))
        return (xs[0], xs[1], ys[0], ys[1])

    face = [box(h, inner, h, inner)]
    walls = [
        box(0.0, half, inner, half),  # outer wall parallel to x (with the corner)
        box(inner, half, 0.0, inner),  # outer wall parallel to y
        box(0.0, h, h, inner),  # half of the cruciform arm along y
        box(h, inner, 0.0, h),  # half of the cruciform arm along x
        box(0.0, h, 0.0, h),  # quarter of the cruciform centre
    ]
    return face, walls


def _first_moment(rects: list, direction: np.ndarray, weight=None) -> float:
    """integral over rects of w(d) d dA, d = distance along `direction` (tension side only)."""
    total = 0.0
    for x0, x1, y0, y1 in rects:
        # Midpoint rule on a grid of strips; fine enough for walls 1-2 mm thick.
        xs = x0 + (np.arange(_STRIPS) + 0.5) * (x1 - x0) / _STRIPS
        ys = y0 + (np.arange(_STRIPS) + 0.5) * (y1 - y0) / _STRIPS
        gx, gy = np.meshgrid(xs, ys)
        d = direction[0] * gx + direction[1] * gy
        d = np.where(d > 0.0, d, 0.0)
        w = 1.0 if weight is None else weight(d)
        total += float(np.sum(w * d)) * (x1 - x0) * (y1 - y0) / _STRIPS**2
    return total


def _active(mode: str) -> tuple[tuple[int, ...], np.ndarray]:
    """Active chambers and the unit vector toward them (tension side) for 'single' / 'dual'."""
    if mode == "single":
        chambers = (1,)
    elif mode == "dual":
        chambers = (1, 2)
    else:
        raise ValueError(f"mode must be 'single' or 'dual', got {mode!r}")
    centre = np.sum([_QUADRANT_SIGNS[c - 1] for c in chambers], axis=0).astype(float)
    return chambers, centre / np.linalg.norm(centre)


def driving_moment_per_pa(section: PneuNetSection, mode: str) -> float:
    """S in M_p = p S: first moment of the pressurised chamber faces about the neutral axis, m^3."""
    chambers, u = _active(mode)
    return sum(_first_moment(_rectangles(section, c)[0], u) for c in chambers)


def resisting_moment_nm(section: PneuNetSection, mode: str, unit_angle_rad: float) -> float:
    """Yeoh wall moment of one unit bent by `unit_angle_rad` (before the influence coefficient).

    Only the walls of the inflated chamber(s) resist: seed 001 §3 assumption (1) neglects the
    reaction of the non-inflated chambers, which the inter-chamber gaps decouple (§2.2: their
    stress is an order of magnitude below the active chambers').
    """
    chambers, u = _active(mode)

    def stress(d):
        lam = 1.0 + d * unit_angle_rad / section.unit_length_m
        return yeoh_nominal_stress_pa(lam, section.c10_pa, section.c20_pa)

    return sum(_first_moment(_rectangles(section, c)[1], u, stress) for c in chambers)


def unit_angle_rad(section: PneuNetSection, mode: str, pressure_pa: float) -> float:
    """theta_u solving p S = k M_res(theta_u) (seed Eqs. 11 and 18)."""
    if pressure_pa <= 0.0:
        return 0.0
    target = pressure_pa * driving_moment_per_pa(section, mode)

    def residual(theta):
        return section.influence_k * resisting_moment_nm(section, mode, theta) - target

    return float(optimize.brentq(residual, 0.0, 2.0, xtol=1e-12))


def curve(section: PneuNetSection, mode: str, n_points: int = 21) -> dict[str, list[float]]:
    """Pressure-angle-moment table from 0 to max pressure: columns `CURVE_COLUMNS`."""
    pressures = np.linspace(0.0, section.max_pressure_pa, n_points)
    s = driving_moment_per_pa(section, mode)
    return {
        "pressure_pa": pressures.tolist(),
        "unit_angle_rad": [unit_angle_rad(section, mode, p) for p in pressures],
        "blocked_moment_nm": (pressures * s).tolist(),
    }


def values(section: PneuNetSection = DEFAULT_SECTION) -> dict[str, float]:
    """Scalar calibration values: k and the actuator angles theta_t = n theta_u at 100 kPa."""
    p = REFERENCE_PRESSURE_PA
    return {
        "influence_k": section.influence_k,
        "n_units": float(section.n_units),
        "bend_angle_single_100kpa_rad": section.n_units * unit_angle_rad(section, "single", p),
        "bend_angle_dual_100kpa_rad": section.n_units * unit_angle_rad(section, "dual", p),
        "driving_moment_single_m3": driving_moment_per_pa(section, "single"),
        "driving_moment_dual_m3": driving_moment_per_pa(section, "dual"),
        "max_pressure_pa": section.max_pressure_pa,
    }


def implied_k(
    pressures_pa: np.ndarray, unit_angles_rad: np.ndarray, section: PneuNetSection
) -> float:
    """Least-squares k of the seed's balance p S = k M_res(theta_u) over FEM dual points."""
    s_dual = driving_moment_per_pa(section, "dual")
    m_res = np.array([resisting_moment_nm(section, "dual", a) for a in unit_angles_rad])
    return float(np.sum(pressures_pa * s_dual * m_res) / np.sum(m_res**2))


def fem_bend_values(
    section: PneuNetSection,
    influence_k: float,
    pressure_pa: np.ndarray,
    single_rad: np.ndarray,
    dual_rad: np.ndarray,
) -> dict[str, float]:
    """The FEM files' shared values: k, n x the FEM's unit bends at 100 kPa (interpolated on
    its curves), and n x the balance's bends with that k."""
    fitted = dataclasses.replace(section, influence_k=influence_k)
    n, p = section.n_units, REFERENCE_PRESSURE_PA
    return {
        "influence_k": influence_k,
        "n_units": float(n),
        "bend_angle_single_100kpa_rad": n * float(np.interp(p, pressure_pa, single_rad)),
        "bend_angle_dual_100kpa_rad": n * float(np.interp(p, pressure_pa, dual_rad)),
        "bend_angle_single_balance_100kpa_rad": n * unit_angle_rad(fitted, "single", p),
        "bend_angle_dual_balance_100kpa_rad": n * unit_angle_rad(fitted, "dual", p),
    }


def chamber_curves(
    pressure_pa: np.ndarray,
    single: tuple[np.ndarray, np.ndarray],
    dual: tuple[np.ndarray, np.ndarray],
) -> dict[str, dict[str, list[float]]]:
    """The `single_chamber` and `dual_chamber` tables (`CURVE_COLUMNS`) from (angle, moment)."""
    return {
        name: dict(zip(CURVE_COLUMNS, (pressure_pa.tolist(), angle.tolist(), moment.tolist())))
        for name, (angle, moment) in (("single_chamber", single), ("dual_chamber", dual))
    }


def _contents(section: PneuNetSection) -> dict:
    section.check()
    return {
        "source": "analytic",
        "generator": GENERATOR,
        "solver_version": SOLVER_VERSION,
        "inputs": dataclasses.asdict(section),
        "values": values(section),
        "curves": {
            "single_chamber": curve(section, "single"),
            "dual_chamber": curve(section, "dual"),
        },
        "notes": NOTES,
    }


def write(section: PneuNetSection = DEFAULT_SECTION, path=None) -> files.Calibration:
    """Write `models/fourchamber/calibration/unit.json` from the moment balance."""
    return files.write("fourchamber", "unit", **_contents(section), path=path)


def in_memory(section: PneuNetSection) -> files.Calibration:
    """The calibration `write` would write for `section`, not written (a finger whose section
    differs from the committed file's: about 0.1 s)."""
    c = _contents(section)
    return files.Calibration(
        robot="fourchamber",
        name="unit",
        inputs_sha256=files.inputs_hash(c["inputs"], SOLVER_VERSION),
        **c,
    )


def same_section(inputs: dict, section: PneuNetSection) -> bool:
    """Whether a calibration's recorded inputs are this section's (to 1e-12)."""
    mine = dataclasses.asdict(section)
    if set(inputs) != set(mine):
        return False
    return all(
        abs(float(inputs[k]) - float(mine[k])) <= 1e-12 * max(1.0, abs(mine[k])) for k in mine
    )


if __name__ == "__main__":
    print(write().path)
