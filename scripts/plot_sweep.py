"""Plot apex height and landing range against pressure from a jump sweep's own table.

    python scripts/plot_sweep.py --run   # softjump sweep jumper jump --param pressure=40:160:16
                                         #   --out docs/sweep_jump.parquet, then the plot
    python scripts/plot_sweep.py         # the plot from the committed docs/sweep_jump.parquet

Needs matplotlib (the `plots` extra) and pyarrow (the `sweep` extra).
"""

from __future__ import annotations

import argparse
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SWEEP = ["pressure=40:160:16"]


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--table", type=Path, default=ROOT / "docs" / "sweep_jump.parquet")
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "sweep_jump.png")
    parser.add_argument(
        "--run", action="store_true", help="run the 16-run sweep into --table first"
    )
    parser.add_argument("--workers", type=int, default=2, help="threads for --run (2)")
    args = parser.parse_args(argv)
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise SystemExit("plot_sweep.py needs matplotlib: pip install 'softjump[plots]'") from None
    from softjump import jsonio, units
    from softjump.sweep import run, table

    if args.run:
        result = run("jumper", "jump", SWEEP, workers=args.workers, out=args.table, progress=True)
        print(f"{len(result.rows)} runs in {result.wall_s:.1f} s -> {args.table}")
    rows = [r for r in table.read(args.table) if r["error"] is None]
    kpa = [units.pa_to_kpa(r["pressure_pa"]) for r in rows]
    fig, ax = plt.subplots(figsize=(6.0, 3.6), dpi=120)
    ax.plot(kpa, [units.m_to_mm(r["apex_height_m"]) for r in rows], "o-", label="apex height")
    ax.plot(kpa, [units.m_to_mm(r["landing_range_m"]) for r in rows], "s-", label="landing range")
    ax.set_xlabel("preset pressure (kPa)")
    ax.set_ylabel("centroid C (mm)")
    ax.set_title(f"softjump sweep jumper jump --param {SWEEP[0]}  ({len(rows)} runs)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    with jsonio.atomic_path(args.out) as tmp:
        fig.savefig(tmp, format="png")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
