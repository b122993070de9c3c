"""The jumper shell's calibration read off seed 000 (`shell_seed.json`), kept beside the FEM
file for comparison (`SnapModel.load(name=NAME)` loads it). Values, their seed sections and the
U_s assumption: models/jumper/README.md, "Calibration: shell_seed.json".
"""

from __future__ import annotations

import math

from softjump.calibration import files

GENERATOR = "softjump.jumper.shell_seed"
NAME = "shell_seed"
SOLVER_VERSION = "seed-000-v1"
# The file's notes: a fixed pointer to the derivation (prose there is not data here).
NOTES = "See models/jumper/README.md, 'Calibration: shell_seed.json'"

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
        notes=NOTES,
        path=path,
    )


if __name__ == "__main__":
    print(write().path)
