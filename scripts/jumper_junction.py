"""Which reading of the jumper's lost film junction predicts the seed best (FEM, seed 000).

    OMP_NUM_THREADS=1 .venv/bin/python scripts/jumper_junction.py [--refinement 2] [--fit]

For each reading of the junction (sharp corners as shipped; straight fillets of a few leg
lengths where the film meets the shell rim, the tube foot, or both) the body is traced once
with the seed's moduli, then the one fitted quantity, the modulus scale that puts the syringe
snap at the seed's measured 28 kPa, is solved on that path (exact: the path scales with mu).
Printed beside the seed (section 3.1, 3.2): the unfitted syringe snap, the scale, and the
predictions V_1, V_2 (pressure control and syringe), theta_1, theta_2 and the syringe's
post-snap pressure. `--fit` prints the scale of the shipped reading at the shipped mesh.
`softjump/fem/README.md` quotes the table.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys

from softjump.jumper import shell_calibration, shell_seed
from softjump.jumper.body import BODY

_READINGS_MM = (  # (rim fillet leg, foot fillet leg), mm
    (0.0, 0.0),
    (0.3, 0.0),
    (0.8, 0.0),
    (0.0, 0.5),
    (0.0, 1.0),
    (0.5, 0.5),
)


def _row(rim_mm: float, foot_mm: float, refinement: int) -> str:
    body = dataclasses.replace(BODY, rim_fillet_m=rim_mm * 1e-3, foot_fillet_m=foot_mm * 1e-3)
    result = shell_calibration.compute(refinement, body=body, scale=1.0)
    snap = result.snap
    raw = shell_calibration.syringe_scaled(snap, 1.0)
    k = shell_calibration.fit_pressure_scale(snap)
    syr = shell_calibration.syringe_scaled(snap, k)
    cells = [
        f"{rim_mm:.1f} / {foot_mm:.1f}",
        f"{raw.snap_pressure_pa / 1e3:.2f}",
        f"{k:.3f}",
        f"{snap.snap_volume_change_m3 * 1e6:.3f} / {syr.snap_volume_change_m3 * 1e6:.3f}",
        f"{snap.post_snap_volume_change_m3 * 1e6:.3f} / {syr.post_snap_volume_change_m3 * 1e6:.3f}",
        f"{math.degrees(snap.theta_1_rad):.1f} / {math.degrees(snap.theta_2_rad):.1f}",
        f"{syr.post_snap_pressure_pa / 1e3:.1f}",
        f"{k * snap.snap_energy_j * 1e3:.2f}",
    ]
    return "| " + " | ".join(cells) + " |"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--refinement", type=int, default=shell_calibration.CHECK_REFINEMENT)
    parser.add_argument("--fit", action="store_true", help="fit the shipped reading only")
    args = parser.parse_args(argv)
    if args.fit:
        result = shell_calibration.compute(args.refinement, scale=1.0)
        k = shell_calibration.fit_pressure_scale(result.snap)
        print(f"pressure scale at refinement {args.refinement}: {k:.6f}")
        return 0
    seed = shell_seed.values()
    print(
        "| rim / foot fillet (mm) | syringe snap, unfitted (kPa) | scale mu_eff/mu |"
        " V_1 p-max / syringe (mL) | V_2 p-max / syringe (mL) | theta_1 / theta_2 (deg) |"
        " syringe post-snap p (kPa) | U_s (mJ) |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    print(
        f"| seed 000 | {seed['snap_pressure_pa'] / 1e3:.0f} | - |"
        f" {seed['snap_volume_change_m3'] * 1e6:.1f} |"
        f" {seed['post_snap_volume_change_m3'] * 1e6:.1f} | 78 / 105 | 22 | printed 0.54 J |"
    )
    for rim_mm, foot_mm in _READINGS_MM:
        print(_row(rim_mm, foot_mm, args.refinement), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
