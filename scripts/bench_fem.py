"""Benchmark softjump.fem on the jumper shell: unknowns, Newton iterations and wall time of the
whole p-V path on three meshes, and how the time grows with the number of unknowns; with
--fem3d, each 3D calibration (softjump.fem3d) at its shipped mesh: unknowns, wall time, peak
memory (each in its own process), and the 2D jumper path beside its 3D wedge counterpart.

    .venv/bin/python scripts/bench_fem.py [--levels 2 3 4] [--json]
    .venv/bin/python scripts/bench_fem.py --fem3d [--only unit stress jumper sba wedge] [--quick] [--json]

--quick runs the 3D jobs at their `calibrate --check` meshes (CHECK_REFINEMENT) instead.

Single process (numpy/scipy may use their own threads; set OMP_NUM_THREADS=1 for one core).
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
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


# One 3D job per process, so ru_maxrss is that job's peak memory.
_JOB = """
import json, resource, sys, time
job = sys.argv[1]
level = lambda mod: mod.CHECK_REFINEMENT if sys.argv[2] == "quick" else mod.SHIPPED_REFINEMENT
t0 = time.perf_counter()
if job == "unit":
    from softjump.fourchamber import unit_fem3d as mod
    r = mod.compute(level(mod), progress=False)
    out = {"unknowns": r.n_dof["dual"] + r.n_dof["single"], "unknowns_dual": r.n_dof["dual"],
           "unknowns_single": r.n_dof["single"], **r.values}
elif job == "jumper":
    from softjump.jumper import shell_fem3d as mod
    r = mod.compute(level(mod), progress=False)
    out = {"unknowns": r.n_dof, "newton_iterations": r.newton_iterations, **r.values}
elif job == "stress":
    from softjump.fourchamber import unit_stress_fem3d as mod
    r = mod.compute(level(mod), progress=False)
    out = {"unknowns": r.n_dof["dual"] + r.n_dof["single"], "unknowns_dual": r.n_dof["dual"],
           "unknowns_single": r.n_dof["single"], **r.values}
elif job == "wedge":
    from softjump.jumper import shell_fem3d as mod
    r = mod.compute(level(mod), incision=False, progress=False)
    out = {"unknowns": r.n_dof, "newton_iterations": r.newton_iterations, **r.values}
else:
    from softjump.bhsba import actuator_fem3d as mod
    r = mod.compute(level(mod), progress=False)
    out = {"unknowns": r.n_dof, **r.values}
out["mesh_refinement"] = level(mod)
out["wall_time_s"] = time.perf_counter() - t0
out["cpu_time_s"] = resource.getrusage(resource.RUSAGE_SELF).ru_utime
out["peak_memory_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
print(json.dumps(out))
"""


def run_3d(jobs: list[str], quick: bool = False) -> dict:
    """Each 3D job in a subprocess; the 2D jumper path (shell.json) beside the 3D wedge."""
    out = {}
    for job in jobs:
        proc = subprocess.run(
            [sys.executable, "-c", _JOB, job, "quick" if quick else "shipped"],
            capture_output=True,
            text=True,
            check=False,
        )
        if proc.returncode != 0:  # the job's last stderr line, or its exit status (killed: none)
            lines = proc.stderr.strip().splitlines()
            out[job] = {"error": lines[-1] if lines else f"exit status {proc.returncode}"}
            continue
        out[job] = json.loads(proc.stdout.strip().splitlines()[-1])
    if "wedge" in jobs or "jumper" in jobs:  # the 2D axisymmetric path, shipped mesh, timed
        t0 = time.perf_counter()
        out["jumper_2d"] = run([shell_calibration.SHIPPED_REFINEMENT])["meshes"][0]
        out["jumper_2d"]["wall_time_s"] = time.perf_counter() - t0
    if "wedge" in out and "error" not in out["wedge"]:
        from softjump.calibration import files

        two_d = files.load("jumper", "shell").values
        out["wedge_vs_2d"] = {
            key: {"2d": two_d[key], "3d": out["wedge"].get(key)}
            for key in (
                "snap_pressure_pa",
                "snap_volume_change_m3",
                "post_snap_volume_change_m3",
                "snap_energy_j",
                "theta_1_rad",
                "theta_2_rad",
            )
        }
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--levels", type=int, nargs="+", default=[2, 3, 4])
    parser.add_argument("--fem3d", action="store_true", help="the 3D calibrations instead")
    parser.add_argument(
        "--only",
        nargs="+",
        choices=["unit", "stress", "jumper", "sba", "wedge"],
        default=["unit", "stress", "jumper", "sba", "wedge"],
        help="3D jobs",
    )
    parser.add_argument("--quick", action="store_true", help="3D jobs at their coarse meshes")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    if args.fem3d:
        result = run_3d(args.only, args.quick)
        if args.json:
            print(jsonio.dumps(result))
            return
        print(
            f"{'3D job':>7} {'mesh':>5} {'unknowns':>9} {'wall s':>8} {'CPU s':>8} {'peak MB':>8}"
        )
        for job in args.only:
            r = result[job]
            if "error" in r:
                print(f"{job:>7} failed: {r['error']}")
                continue
            print(
                f"{job:>7} {r['mesh_refinement']:>5g} {r['unknowns']:>9} {r['wall_time_s']:>8.1f} "
                f"{r['cpu_time_s']:>8.1f} {r['peak_memory_mb']:>8.0f}"
            )
        if "jumper_2d" in result:
            r = result["jumper_2d"]
            print(
                f"{'2D':>7} {r['mesh_refinement']:>5g} {r['unknowns']:>9} "
                f"{r['wall_time_s']:>8.1f}  (axisymmetric jumper path, shell.json's mesh)"
            )
        for key, pair in result.get("wedge_vs_2d", {}).items():
            print(f"  {key:<28} 2D {pair['2d']:.5g}   3D wedge {pair['3d']}")
        return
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
