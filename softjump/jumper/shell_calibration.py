"""The jumper shell's FEM calibration (`shell.json`, the jumper's default): the axisymmetric
body's p-V path under internal pressure, traced by Riks, gives the snap the jumper's spring
stores (p_c, V_1, U_s, theta_1 / theta_2), with one fitted effective modulus that puts the snap
under the seed's syringe at its 28 kPa. Derivation, assumptions and the meaning of each value:
models/jumper/README.md, "Calibration: shell.json".
"""

from __future__ import annotations

import dataclasses
import sys
from typing import Any

import numpy as np

from softjump.calibration import files
from softjump.constants import ATMOSPHERIC_PRESSURE_PA
from softjump.fem import (
    SOLVER_VERSION,  # noqa: F401 (the generator interface: calibration.run reads it)
    material,
)
from softjump.fem.material import DEFAULT_BULK_RATIO
from softjump.jumper import shell_fem, shell_mesh, shell_seed
from softjump.jumper.body import BODY, CAP_SHEAR_MODULUS_PA, SHELL_SHEAR_MODULUS_PA
from softjump.jumper.shell_seed import REQUIRED
from softjump.validation import positive

GENERATOR = "softjump.jumper.shell_calibration"
SHIPPED_REFINEMENT = 3  # mesh of the shipped file (scripts/bench_fem.py times it)
CHECK_REFINEMENT = 2  # coarse mesh of `softjump calibrate --check`

# Seed values for comparison (the fit uses only FIT_TARGET_PRESSURE_PA): seed 000 §3.1, §3.2.
SEED = {key: value for key, value in shell_seed.values().items() if key != "snap_energy_j"}
NAME = "shell"  # the jumper loads models/jumper/calibration/shell.json by default

# Syringe-controlled snap (seed 000 section 3.1): the seed inflates with a syringe pump and
# converts stroke to cavity volume with its Eq. 3, dV = dV_syringe - (p/p0) V_system. p0: the
# "initial air pressure", ASSUMPTION standard atmosphere (the seed gives no value; the same
# p_0 as softjump.jumper.params).
AMBIENT_PRESSURE_PA = ATMOSPHERIC_PRESSURE_PA
# V_system is not printed; Eq. 3 with the stroke fixed during the fast snap ties it to the
# seed's own numbers (section 3.1): the 28 -> 22 kPa drop comes with the 1.7 -> 2.4 mL jump, so
# V_system = 0.7 mL * p0 / 6 kPa = 11.8 mL. Derived, not fitted; it sets the seed's loading
# for the fit below and makes the post-snap pressure an independent prediction (the volume
# jump is not: Eq. 3 ties it to the pressure drop).
_SEED = shell_seed.MEASURED
SYRINGE_SYSTEM_VOLUME_M3 = (
    (_SEED["post_snap_volume_change_m3"] - _SEED["snap_volume_change_m3"])
    * AMBIENT_PRESSURE_PA
    / (_SEED["snap_pressure_pa"] - _SEED["post_snap_dip_pressure_pa"])
)

# The one fitted quantity (softjump/fem/README.md, "Jumper shell"): mu_eff / mu for every region.
# Target: seed 000 section 3.1's measured snap, 28 kPa, under its syringe control (V_system
# above). Fitted by `fit_pressure_scale()` at SHIPPED_REFINEMENT (unscaled body: syringe snap
# 13.96 kPa; fit 1.9682, `scripts/jumper_junction.py --fit --refinement 3`), rounded to 4
# digits; tests/test_calibration_jumper.py checks it still gives 28 kPa.
FIT_TARGET_PRESSURE_PA = _SEED["snap_pressure_pa"]  # 28 kPa, seed 000 §3.1, published
PRESSURE_SCALE = 1.968


def inputs(refinement: int) -> dict[str, Any]:
    """Everything the result depends on (recorded in the file and hashed)."""
    return {
        "body": dataclasses.asdict(BODY),
        "shell_shear_modulus_pa": SHELL_SHEAR_MODULUS_PA,
        "cap_shear_modulus_pa": CAP_SHEAR_MODULUS_PA,
        "pressure_scale": PRESSURE_SCALE,
        "fit_target_pressure_pa": FIT_TARGET_PRESSURE_PA,
        "material_model": "nearly incompressible neo-Hookean",
        "bulk_ratio": DEFAULT_BULK_RATIO,
        "element": "Q9/P0 mixed u-p, axisymmetric",
        "mesh_refinement": int(refinement),
        "syringe_system_volume_m3": SYRINGE_SYSTEM_VOLUME_M3,
        "ambient_pressure_pa": AMBIENT_PRESSURE_PA,
    }


def model(
    refinement: int, body: shell_mesh.JumperBody = BODY, scale: float = PRESSURE_SCALE
) -> shell_mesh.JumperModel:
    """The FEM body with every shear modulus times `scale` (1: the seed's moduli)."""
    positive("pressure scale", scale)
    return shell_mesh.jumper_model(
        body,
        material.neo_hookean(scale * SHELL_SHEAR_MODULUS_PA),
        material.neo_hookean(scale * CAP_SHEAR_MODULUS_PA),
        refinement=refinement,
    )


def syringe_scaled(snap: shell_fem.SnapResult, scale: float) -> shell_fem.SyringeSnap:
    """The syringe snap of the body whose moduli are `scale` times those `snap` was traced with.

    The path scales exactly (p -> scale p at the same volumes), so the stroke
    dV + (p'/p0) V_system equals the unscaled path's with V_system * scale; pressures scale back.
    """
    y = shell_fem.syringe_snap(snap, SYRINGE_SYSTEM_VOLUME_M3 * scale, AMBIENT_PRESSURE_PA)
    return dataclasses.replace(
        y,
        system_volume_m3=SYRINGE_SYSTEM_VOLUME_M3,
        snap_pressure_pa=scale * y.snap_pressure_pa,
        post_snap_pressure_pa=scale * y.post_snap_pressure_pa,
        snap_energy_j=scale * y.snap_energy_j,
    )


def fit_pressure_scale(
    snap: shell_fem.SnapResult, target_pa: float = FIT_TARGET_PRESSURE_PA, tol: float = 1e-4
) -> float:
    """Scale of the moduli that puts the syringe snap of `snap`'s body at `target_pa` (secant)."""
    positive("target pressure", target_pa, "Pa")

    def miss(k: float) -> float:
        return syringe_scaled(snap, k).snap_pressure_pa / target_pa - 1.0

    k0 = target_pa / snap.snap_pressure_pa
    k1 = 1.02 * k0
    f0, f1 = miss(k0), miss(k1)
    for _ in range(20):
        if abs(f1) < tol:
            return float(k1)
        k0, k1, f0 = k1, k1 - f1 * (k1 - k0) / (f1 - f0), f1
        f1 = miss(k1)
    raise files.CalibrationError(f"pressure scale fit did not converge (last {k1!r})")


@dataclasses.dataclass
class Result:
    values: dict[str, float]
    curves: dict[str, dict[str, list[float]]]
    snap: shell_fem.SnapResult
    jumper_model: shell_mesh.JumperModel


def compute(
    refinement: int = SHIPPED_REFINEMENT,
    body: shell_mesh.JumperBody = BODY,
    scale: float = PRESSURE_SCALE,
) -> Result:
    """Run the FEM and collect the calibration values (SI)."""
    jm = model(refinement, body, scale)
    snap = shell_fem.jumper_snap(jm)
    values = {
        "snap_pressure_pa": snap.snap_pressure_pa,
        "snap_volume_change_m3": snap.snap_volume_change_m3,
        "post_snap_volume_change_m3": snap.post_snap_volume_change_m3,
        "snap_energy_j": snap.snap_energy_j,
        "theta_1_rad": snap.theta_1_rad,
        "theta_2_rad": snap.theta_2_rad,
        "snap_energy_trapezoid_j": snap.snap_energy_trapezoid_j,
        "initial_cavity_volume_m3": snap.initial_volume_m3,
        "pressure_scale": float(scale),
    }
    syringe = shell_fem.syringe_snap(snap, SYRINGE_SYSTEM_VOLUME_M3, AMBIENT_PRESSURE_PA)
    values["syringe_snap_pressure_pa"] = syringe.snap_pressure_pa
    values["syringe_snap_volume_change_m3"] = syringe.snap_volume_change_m3
    values["syringe_post_snap_pressure_pa"] = syringe.post_snap_pressure_pa
    values["syringe_post_snap_volume_change_m3"] = syringe.post_snap_volume_change_m3
    values["syringe_snap_energy_j"] = syringe.snap_energy_j
    if snap.volume_limit_pressure_pa is not None:
        values["volume_limit_pressure_pa"] = snap.volume_limit_pressure_pa
        values["volume_limit_volume_change_m3"] = snap.volume_limit_volume_change_m3
    missing = [k for k in REQUIRED if not np.isfinite(values.get(k, np.nan))]
    if missing:
        raise files.CalibrationError(f"jumper FEM result incomplete: {missing}")
    curves = {
        "pv": {
            "pressure_pa": snap.pressure_pa.tolist(),
            "volume_change_m3": snap.volume_change_m3.tolist(),
            "bar_angle_rad": snap.bar_angle_rad.tolist(),
        }
    }
    return Result(values, curves, snap, jm)


# The file's notes: a fixed pointer to the derivation (prose there is not data here).
NOTES = "See models/jumper/README.md, 'Calibration: shell.json'"


def write(
    result: Result | None = None, refinement: int = SHIPPED_REFINEMENT, path=None
) -> files.Calibration:
    """Compute (unless given) and atomically write models/jumper/calibration/shell.json."""
    result = result or compute(refinement)
    return files.write_generated(sys.modules[__name__], "jumper", result, refinement, path)
