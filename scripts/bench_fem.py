"""Benchmark softjump.fem on the jumper shell: unknowns, Newton iterations and wall time of the
whole p-V path on three meshes, and how the time grows with the number of unknowns.

    .venv/bin/python scripts/bench_fem.py [--levels 2 3 4] [--json]

Single process (numpy/scipy may use their own threads; set OMP_NUM_THREADS=1 for one core).
"""

from __future__ import annotations

import argparse
import math
import time

from softjump import jsonio
from softjump.jumper import shell_calibration, shell_fem


def run(levels: list[int]) -> dict:
    rows = []
    for level in levels:
        jm = shell_calibration.model(level)
        t0 = time.perf_counter()
        snap = shell_fem.jumper_snap(jm)
        wall = time.perf_counter() - t0
        rows.append(
            {
                "mesh_refinement": level,
                "shipped": level == shell_calibration.SHIPPED_REFINEMENT,
                "elements": len(jm.model.mesh.elements),
                "unknowns": int(snap.n_dof),
                "path_steps": int(snap.n_steps),
                "newton_iterations": int(snap.newton_iterations),
                "wall_time_s": wall,
                "time_per_iteration_s": wall / max(snap.newton_iterations, 1),
                "snap_pressure_pa": snap.snap_pressure_pa,
                "snap_energy_j": snap.snap_energy_j,
            }
        )
    slope = None
    if len(rows) >= 2:
        a, b = rows[0], rows[-1]
        slope = math.log(b["time_per_iteration_s"] / a["time_per_iteration_s"]) / math.log(
            b["unknowns"] / a["unknowns"]
        )
    return {"meshes": rows, "time_per_iteration_exponent_in_unknowns": slope}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--levels", type=int, nargs="+", default=[2, 3, 4])
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    result = run(args.levels)
    if args.json:
        print(jsonio.dumps(result))
        return
    print(
        f"{'level':>5} {'unknowns':>8} {'steps':>5} {'newton':>6} {'wall s':>7} {'s/iter':>7} "
        f"{'p_c kPa':>8} {'U_s mJ':>7}"
    )
    for r in result["meshes"]:
        mark = "*" if r["shipped"] else " "
        print(
            f"{r['mesh_refinement']:>4}{mark} {r['unknowns']:>8} {r['path_steps']:>5} "
            f"{r['newton_iterations']:>6} {r['wall_time_s']:>7.1f} "
            f"{r['time_per_iteration_s']:>7.3f} "
            f"{r['snap_pressure_pa'] / 1e3:>8.2f} {r['snap_energy_j'] * 1e3:>7.3f}"
        )
    exponent = result["time_per_iteration_exponent_in_unknowns"]
    print(f"time per Newton iteration ~ unknowns^{exponent:.2f} (* = mesh of the shipped file)")


if __name__ == "__main__":
    main()
