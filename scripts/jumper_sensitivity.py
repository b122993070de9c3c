"""How much the jumper's predictions hang on the two readings the seed leaves open.

Prints apex and range of C at quasi-static inflation and at 30 / 50 / 80 kPa for:
- the shipped model (FEM shell calibration `shell.json`, c_s read as 0.3 N mm s/rad);
- c_s read as a linear dashpot of 0.3 N s/m at the 6 mm bar tip (1.08e-5 N m s/rad);
- the seed's shell values (`models/jumper/calibration/shell_seed.json`).
`models/jumper/README.md` quotes the table; rerun it after changing either reading.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys

from softjump import units
from softjump.jumper import JumperParams, SnapModel, simulate_jump

_PRESSURES_PA = (None, 30e3, 50e3, 80e3)  # None: quasi-static inflation


def _row(label: str, params: JumperParams, snap: SnapModel) -> str:
    cells = []
    for pressure in _PRESSURES_PA:
        mode = "quasi_static" if pressure is None else "preset"
        if pressure is not None and pressure < snap.snap_pressure_pa:
            cells.append("no snap")
            continue
        jump = simulate_jump(pressure, mode=mode, params=params, snap=snap)
        apex = units.m_to_mm(jump.apex_height_m)
        reach = units.m_to_mm(jump.landing_range_m)
        cells.append(f"{apex:.0f} / {reach:.0f}")
    return f"| {label} | " + " | ".join(cells) + " |"


def main(argv: list[str] | None = None) -> int:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args(argv)
    shipped = JumperParams()
    dashpot = dataclasses.replace(shipped, bar_damping_nms_per_rad=0.3 * shipped.bar_length_m**2)
    fem = SnapModel.load()
    seed = SnapModel.load(name="shell_seed")
    print("| model | quasi-static | 30 kPa | 50 kPa | 80 kPa |  (apex / range of C, mm)")
    print("| --- | --- | --- | --- | --- |")
    label = (
        f"shipped (FEM shell: p_c {fem.snap_pressure_pa / 1e3:.1f} kPa, U_s "
        f"{fem.snap_energy_j * 1e3:.1f} mJ; c_s 3e-4 N m s/rad)"
    )
    print(_row(label, shipped, fem))
    print(_row("c_s as 0.3 N s/m dashpot at the bar tip", dashpot, fem))
    print(_row("seed shell values (28 kPa, U_s 2.8 mJ, 78 -> 105 deg)", shipped, seed))
    return 0


if __name__ == "__main__":
    sys.exit(main())
