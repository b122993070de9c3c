"""The jumper shell's calibration read off seed 000 (`shell_seed.json`), kept for comparison.

The jumper loads the FEM calibration (`shell.json`, `softjump.jumper.shell_calibration`) by
default; `SnapModel.load(name=NAME)` loads this one.

Values and their sections (`../shared/seeds/000_1f52223c87bac0ff.txt`):
- p_c = 28 kPa: section 3.1, snapping pressure under 0.1 mL/s syringe inflation.
- volume change 1.7 mL at the limit point, 2.4 mL after snapping: section 3.1.
- theta_1 = 78 deg, theta_2 = 105 deg: section 3.2, bar angles before/after snapping (FEM).
- U_s: the printed 0.54 J is inconsistent (seeds README). ASSUMPTION: the equilibrium path
  between the limit point (1.7 mL, 28 kPa) and the post-snap state (2.4 mL, 28 kPa) is a
  parabola whose minimum is the 22 kPa the pressure dropped to in the experiment (section 3.1);
  the area between it and p = p_c is U_s = (2/3) * 6 kPa * 0.7 mL = 2.8 mJ.
"""

from __future__ import annotations

import math

from softjump.calibration import files

GENERATOR = "softjump.jumper.shell_seed"
NAME = "shell_seed"
SOLVER_VERSION = "seed-000-v1"

# Keys every jumper shell calibration carries (the FEM one too).
REQUIRED = (
    "snap_pressure_pa",
    "snap_volume_change_m3",
    "post_snap_volume_change_m3",
    "snap_energy_j",
    "theta_1_rad",
    "theta_2_rad",
)

_INPUTS = {
    "snap_pressure_pa": 28.0e3,  # seed 000 §3.1
    "snap_volume_change_m3": 1.7e-6,  # seed 000 §3.1
    "post_snap_volume_change_m3": 2.4e-6,  # seed 000 §3.1
    "post_snap_dip_pressure_pa": 22.0e3,  # seed 000 §3.1, pressure drop after snapping
    "theta_1_rad": math.radians(78.0),  # seed 000 §3.2 prints 78 deg
    "theta_2_rad": math.radians(105.0),  # seed 000 §3.2 prints 105 deg
}
MEASURED = _INPUTS  # the seed's numbers, for the FEM calibration to derive from and compare with


def values() -> dict[str, float]:
    p_c = _INPUTS["snap_pressure_pa"]
    dv = _INPUTS["post_snap_volume_change_m3"] - _INPUTS["snap_volume_change_m3"]
    snap_energy_j = (2.0 / 3.0) * (p_c - _INPUTS["post_snap_dip_pressure_pa"]) * dv
    return {
        "snap_pressure_pa": p_c,
        "snap_volume_change_m3": _INPUTS["snap_volume_change_m3"],
        "post_snap_volume_change_m3": _INPUTS["post_snap_volume_change_m3"],
        "snap_energy_j": snap_energy_j,
        "theta_1_rad": _INPUTS["theta_1_rad"],
        "theta_2_rad": _INPUTS["theta_2_rad"],
    }


def write(path=None) -> files.Calibration:
    """Write `models/jumper/calibration/shell_seed.json` from the seed values."""
    return files.write(
        "jumper",
        NAME,
        source="seed",
        generator=GENERATOR,
        solver_version=SOLVER_VERSION,
        inputs=_INPUTS,
        values=values(),
        notes=__doc__.strip(),
        path=path,
    )


if __name__ == "__main__":
    print(write().path)
