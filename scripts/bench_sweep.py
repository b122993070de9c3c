"""Throughput of `softjump sweep`: runs per second on 1 and 2 local workers, and Ray's overhead.

A 16-run jump-pressure sweep (40-160 kPa, `softjump sweep jumper jump --param
pressure=40:160:16`) on 1 and 2 threads (goal: ratio >= 1.8 on 2 cores), on 2 spawned
processes (`--backend processes`, start-up included), then on a local Ray
with 2 CPUs: its start-up and its sweep time against the 2-thread sweep. Each timing is the
best of --repeats; the load average is printed beside it (the cores are shared: compare ratios
within one run; "cores" is the CPU time the sweep got per wall second, which shows a starved
run). `--swing` adds a BH-SBA swing sweep, whose driver steps from Python.
"""

from __future__ import annotations

import argparse
import os
import resource
import time

_CORES = []  # CPU seconds per wall second of the best repeat of the last _best_wall_s


def _cpu_s() -> float:
    """CPU time of this process and its reaped children (the processes backend's workers)."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def _best_wall_s(robot: str, experiment: str, params: list[str], repeats: int, **kwargs) -> float:
    from softjump import sweep

    best, cores = float("inf"), 0.0
    for _ in range(repeats):
        cpu = _cpu_s()
        wall = sweep.run(robot, experiment, params, **kwargs).wall_s
        if wall < best:
            best, cores = wall, (_cpu_s() - cpu) / wall
    _CORES[:] = [cores]
    return best


def _line(label: str, runs: int, wall_s: float, note: str = "") -> None:
    cores = f"{_CORES[0]:.2f} cores" if _CORES else ""
    print(f"{label:<26} {runs / wall_s:7.2f} runs/s {wall_s:7.2f} s {cores:>10}  {note}")


def bench(robot: str, experiment: str, params: list[str], runs: int, repeats: int, ray: bool):
    from softjump import sweep

    sweep.run(robot, experiment, [params[0].split(":")[0]], workers=1)  # compile, cache: 1 run
    one = _best_wall_s(robot, experiment, params, repeats, workers=1)
    one_cores = list(_CORES)
    two = _best_wall_s(robot, experiment, params, repeats, workers=2)
    print(f"{robot} {experiment}, {runs} runs ({' '.join(params)}); load {os.getloadavg()[0]:.2f}")
    two_cores = list(_CORES)
    _CORES[:] = one_cores  # each line prints its own measurement's cores
    _line("  local, 1 worker", runs, one)
    _CORES[:] = two_cores
    _line("  local, 2 workers", runs, two, f"ratio 2/1 workers {one / two:.2f}")
    spawned = _best_wall_s(robot, experiment, params, repeats, workers=2, backend="processes")
    _line("  processes, 2 workers", runs, spawned, f"ratio to 1 thread {one / spawned:.2f}")
    if not ray:
        return
    import ray as ray_lib

    _CORES.clear()  # Ray's workers are not this process's children
    start = time.perf_counter()
    ray_lib.init(address="local", num_cpus=2, include_dashboard=False, log_to_driver=False)
    startup = time.perf_counter() - start
    try:
        sweep.run(robot, experiment, params, backend="ray")  # warm the workers
        on_ray = _best_wall_s(robot, experiment, params, repeats, backend="ray")
    finally:
        ray_lib.shutdown()
    _line(
        "  ray local, 2 CPUs",
        runs,
        on_ray,
        f"{on_ray / two:.2f}x the 2-thread time ({(on_ray - two) / runs * 1e3:+.0f} ms/run); "
        f"ray.init {startup:.1f} s",
    )


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=16, help="runs in the jump sweep (16)")
    parser.add_argument("--repeats", type=int, default=2, help="best of this many (2)")
    parser.add_argument("--no-ray", action="store_true", help="skip the Ray backend")
    parser.add_argument("--swing", action="store_true", help="also a BH-SBA swing sweep")
    args = parser.parse_args(argv)
    print(f"os.cpu_count() {os.cpu_count()}")
    bench(
        "jumper", "jump", [f"pressure=40:160:{args.runs}"], args.runs, args.repeats, not args.no_ray
    )
    if args.swing:
        bench("bhsba", "swing", [f"pressure=20:60:{args.runs}"], args.runs, args.repeats, False)


if __name__ == "__main__":
    main()
