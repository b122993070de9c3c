"""Cost of `softjump fit`: wall time and simulations of the fit of every robot with a problem.

Fits each robot in `softjump.robots.FIT_PROBLEMS` (jumper, fourchamber, bhsba) to its own
calibration records with its default settings and unknowns (nothing is written) and, with
`--synthetic`, the closed-form projectile of `softjump.fit.synthetic`.
Wall times vary 10-40 % between runs on the shared machines; the simulation counts do not.
"""

from __future__ import annotations

import argparse
import time


def _row(name: str, result, wall_s: float) -> str:
    return (
        f"{name:<12} {wall_s:8.2f} s {result.n_simulations:8d} simulations "
        f"{result.cost:12.4g} cost  {len(result.warnings)} warnings"
    )


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--synthetic", action="store_true", help="also fit the projectile")
    parser.add_argument("--robot", action="append", default=[], help="only this robot")
    parser.add_argument("--global-points", type=int, default=None, help="global-stage starts")
    args = parser.parse_args(argv)

    from softjump.fit import engine, synthetic
    from softjump.records import robot_records
    from softjump.robots import FIT_PROBLEMS

    todo = [
        (r, FIT_PROBLEMS[r], lambda r=r: robot_records(r))
        for r in sorted(FIT_PROBLEMS)
        if not args.robot or r in args.robot
    ]
    if args.synthetic:
        todo.append((synthetic.ROBOT, synthetic.ProjectileProblem, synthetic.synthetic_records))
    if not todo:
        print("no robot has a fit problem (softjump.robots.FIT_PROBLEMS); try --synthetic")
    for name, factory, records in todo:
        start = time.perf_counter()
        result = engine.fit(factory(), records(), progress=False, global_points=args.global_points)
        print(_row(name, result, time.perf_counter() - start))


if __name__ == "__main__":
    main()
