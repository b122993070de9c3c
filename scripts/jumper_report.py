"""Print every number models/jumper/README.md quotes for the shipped (fitted) jumper.

Sections: `jumps` (apex / range / launch / tilt at the README's inflations), `designs` (the seed's
three pillars and the bottle), `reach` (the pillar grid the `pillar` task draws from), `unfitted`
(the same jumps on the FEM shell with the assumed damping, for the README's comparison).
"""

from __future__ import annotations

import argparse
import math

from softjump import units
from softjump.jumper import SnapModel, design_bottle, design_pillar, simulate_jump
from softjump.jumper import fit as jumper_fit
from softjump.validation import InputError

_INFLATIONS = (None, 30e3, 40e3, 50e3, 80e3)  # None: quasi-static
_GRID_DISTANCES_M = (0.04, 0.05, 0.06, 0.07, 0.08)
_GRID_HEIGHTS_M = (0.04, 0.06, 0.08, 0.10, 0.12, 0.14)


def _row(label: str, result) -> str:
    return (
        f"| {label} | {units.m_to_mm(result.apex_height_m):.0f} mm | "
        f"{units.m_to_mm(result.landing_range_m):.0f} mm | "
        f"{math.degrees(result.launch_angle_rad):.0f} deg | "
        f"{math.degrees(result.tilt_before_takeoff_rad):.1f} deg | "
        f"{units.m_to_mm(1.0) * result.takeoff_time_s:.1f} ms | "
        f"{result.energy.total_energy_j * 1e3:.2f} mJ |"
    )


def jumps(snap=None, params=None) -> None:
    snap = snap or SnapModel.load()
    kwargs = {"snap": snap} if params is None else {"snap": snap, "params": params}
    print("| inflation | apex of C | landing range | launch angle | tilt | snap to take-off | U_t |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for pressure in _INFLATIONS:
        mode = "quasi_static" if pressure is None else "preset"
        result = simulate_jump(pressure, mode=mode, **kwargs)
        label = (
            f"quasi-static (p_c {units.pa_to_kpa(snap.snap_pressure_pa):.2f} kPa)"
            if pressure is None
            else f"{units.pa_to_kpa(pressure):g} kPa"
        )
        print(_row(label, result))


def designs() -> None:
    for distance, height in ((0.05, 0.05), (0.07, 0.09), (0.08, 0.13)):
        try:
            d = design_pillar(distance, height)
            print(f"pillar ({distance * 1e3:g}, {height * 1e3:g}) mm: {d.mode} "
                  f"{units.pa_to_kpa(d.pressure_pa):.1f} kPa, verified {d.verified}")
        except InputError as err:
            print(f"pillar ({distance * 1e3:g}, {height * 1e3:g}) mm: {err}")
    d = design_bottle()
    print(f"bottle: {d.mode} {units.pa_to_kpa(d.pressure_pa):.1f} kPa from "
          f"{units.m_to_mm(d.start_x_m):.1f} mm, verified {d.verified}")


def reach() -> None:
    heights = " | ".join(f"{h * 1e3:g} mm" for h in _GRID_HEIGHTS_M)
    print(f"| l_p \\ h_p | {heights} |")
    print("| --- |" + " --- |" * len(_GRID_HEIGHTS_M))
    for distance in _GRID_DISTANCES_M:
        cells = []
        for height in _GRID_HEIGHTS_M:
            try:
                d = design_pillar(distance, height)
                cells.append("QS" if d.mode == "quasi_static" else f"{d.pressure_pa / 1e3:.0f}")
            except InputError as err:
                cells.append("OUT" if "out of reach" in str(err) else "NO REST")
        print(f"| {distance * 1e3:g} mm | " + " | ".join(cells) + " |")


def unfitted() -> None:
    values = {u.name: u.default for u in jumper_fit.unknowns()}
    jumps(jumper_fit.shell(values), jumper_fit.params(values))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", default="jumps,designs,reach,unfitted",
                        help="comma-separated sections: jumps, designs, reach, unfitted")
    sections = parser.parse_args().only.split(",")
    for name in sections:
        print(f"## {name}")
        {"jumps": jumps, "designs": designs, "reach": reach, "unfitted": unfitted}[name]()


if __name__ == "__main__":
    main()
