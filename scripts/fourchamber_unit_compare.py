"""Seed 001's four-chamber records and grasps on two unit calibrations, side by side.

`python scripts/fourchamber_unit_compare.py [--units unit unit_fem3d] [--payload]`: each record
of `softjump validate fourchamber` computed with the finger and gripper on each unit file
(`FourChamberFit(unit=...)`; the crawler keeps the default), then the four grasps at 100 kPa
(held, lift, slip, squeeze) and, with --payload, the payloads. Markdown on stdout.
"""

from __future__ import annotations

import argparse
import math

from softjump import validate
from softjump.fourchamber import finger, gripper
from softjump.fourchamber.fit import FourChamberFit

PRESSURE_PA = 100.0e3  # seed 001 §5.1 supply pressure
OBJECTS = ("ball", "bulb", "glass", "disk")


def _value(row) -> str:
    v = row["model_value"]
    if v is None:
        return "-"
    if row["unit"] == "rad":
        return f"{math.degrees(v):.2f} deg"
    if row["unit"] == "bool":
        return "yes" if v > 0.5 else "no"
    return f"{v:.4g}"


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--units", nargs="+", default=["unit", "unit_fem3d"])
    parser.add_argument("--payload", action="store_true")
    args = parser.parse_args(argv)
    tables = {u: validate.validate("fourchamber", problem=FourChamberFit(u)) for u in args.units}
    print("| record | role | seed | " + " | ".join(args.units) + " |")
    print("| --- | --- | --- | " + " | ".join("---" for _ in args.units) + " |")
    first = tables[args.units[0]]
    for i, row in enumerate(first):
        seed = dict(row, model_value=row["seed_value"])
        cells = []
        for u in args.units:
            r = tables[u][i]
            mark = {True: "pass", False: "FAIL", None: "n/c"}[r["pass"]]
            cells.append(f"{_value(r)} ({mark})")
        print(
            f"| {row['id'].split('/')[1]} | {row['role']} | {_value(seed)} | {' | '.join(cells)} |"
        )
    for u in args.units:
        s = validate.summary(tables[u])
        print(
            f"\n{u}: calibration {s['calibration_passed_count']}/{s['calibration_total_count']}, "
            f"check {s['check_passed_count']}/{s['check_total_count']}, "
            f"not computed {s['not_computed_count']}"
        )
    print("\n| unit | object | held | lift mm | slip mm | squeeze N |")
    print("| --- | --- | --- | --- | --- | --- |")
    for u in args.units:
        mech = finger.mechanics_for(u)
        spec, hands, _ = gripper.gripper_spec(mechanics=mech)
        compiled = (spec.compile(), hands, mech)
        for name in OBJECTS:
            r = gripper.run_grasp(name, PRESSURE_PA, compiled=compiled)
            print(
                f"| {u} ({mech.stiffness_source}, K {mech.stiffness_nm_per_rad:.4f} N m/rad) | "
                f"{name} | {r.held} | {r.lift_m * 1e3:.1f} | {r.slip_m * 1e3:.2f} | "
                f"{r.squeeze_n:.3f} |"
            )
    if args.payload:
        print("\n| unit | object | payload g (2 g bisection) |\n| --- | --- | --- |")
        for u in args.units:
            mech = finger.mechanics_for(u)
            for name in OBJECTS:
                kg, _ = gripper.payload_kg(name, PRESSURE_PA, mechanics=mech)
                print(f"| {u} | {name} | {kg * 1e3:.0f} |")


if __name__ == "__main__":
    main()
