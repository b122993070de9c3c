"""Speed of continuous jumping: `softjump.jumper.hop` against raw `mujoco.mj_step` on the same scene.

For each terrain: steps per second of one `hop` run (5 snaps at the default 40 kPa: chunked
stepping through `snap.advance`, robot-contact checks every 0.1 ms, the cycle's bookkeeping)
and of one bare `mj_step(nstep=N)` call on the same compiled scene from the same snapped state;
their ratio; and raw `mj_step` over the hop's own trajectory (its calls and writes replayed,
`replay_raw.py`) with that ratio: the three interleaved as raw hop raw snap-raw raw, the median
of three repeats (`interleave.py`; the bare run's ratio is each repeat's two ratios divided); and each terrain's CPU seconds per simulated second (sand's cost against flat's).
Also the distance made good, whether it got stuck, and each jump's landing and attitude, the
numbers in `models/jumper/README.md` ("Continuous jumping"). CPU time (process time) is used,
not wall time, so a run on shared cores reads the same; ratios, not absolute figures, compare.
"""

from __future__ import annotations

import argparse
import math
import statistics

import interleave
import replay_raw


def raw_run(name: str, n_steps: int):
    """A timed bare mj_step on the terrain's scene, from a 40 kPa snap (released latch) at home."""
    import mujoco

    from softjump.jumper import SnapModel, hop
    from softjump.jumper import model as model_lib
    from softjump.jumper.params import DEFAULT_PARAMS

    snap = SnapModel.load()
    model = hop.terrain_model(name, 0)
    model.opt.timestep = DEFAULT_PARAMS.timestep_s
    data = mujoco.MjData(model)
    budget = snap.energy("preset", hop.DEFAULT_PRESSURE_PA, DEFAULT_PARAMS)

    def run() -> float:
        mujoco.mj_resetDataKeyframe(model, data, 0)
        model_lib.release_latch(model, data, budget.total_energy_j, snap)
        return interleave.timed(lambda: mujoco.mj_step(model, data, nstep=n_steps))

    return run


def hop_run(name: str, jumps: int, seed: int):
    """(timed `hop` run, its result, its physics steps, simulated seconds)."""
    import interleave

    from softjump.jumper import hop, snap
    from softjump.jumper.params import DEFAULT_PARAMS

    hop.terrain_model(name, seed)  # compile once, outside the timing
    result = hop.hop(hop.DEFAULT_PRESSURE_PA, jumps, name, seed)
    simulated = result.end_time_s + snap.SETTLE_S
    steps = round(simulated / DEFAULT_PARAMS.timestep_s)

    def run() -> float:
        return interleave.timed(lambda: hop.hop(hop.DEFAULT_PRESSURE_PA, jumps, name, seed))

    # Raw over the run's own trajectory: its mj_step calls after the settle (the first call),
    # the controls, latch and spring as the run set them (scripts/replay_raw.py).
    own_raw, own_steps = replay_raw.recorded(
        lambda: hop.hop(hop.DEFAULT_PRESSURE_PA, jumps, name, seed),
        ("jnt_stiffness", "eq_data"),
        skip=1,
    )
    return run, result, steps, simulated, own_raw, own_steps


def main(argv: list[str] | None = None) -> None:
    from softjump.jumper import terrain

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--terrains", default=",".join(terrain.NAMES), help="comma-separated terrain names"
    )
    parser.add_argument("--jumps", type=int, default=5, help="snaps per run (default 5)")
    parser.add_argument("--seed", type=int, default=0, help="terrain seed (default 0)")
    parser.add_argument(
        "--raw-steps",
        type=int,
        default=0,
        help="steps of the bare mj_step baseline (default: as many as the hop run took)",
    )
    parser.add_argument(
        "--repeats", type=int, default=3, help="interleaved repeats, median ratio (3)"
    )
    args = parser.parse_args(argv)
    flat_cost = None
    for name in args.terrains.split(","):
        run, r, steps, simulated, own_raw, own_steps = hop_run(name, args.jumps, args.seed)
        raw_steps = args.raw_steps or steps
        rows = interleave.interleaved(
            own_raw,
            {"hop": run, "snapped": raw_run(name, raw_steps)},
            {"raw": own_steps, "hop": steps, "snapped": raw_steps},
            args.repeats,
        )
        own, snapped = rows["hop"], rows["snapped"]
        # Against the bare mj_step from a snap: the two ratios of each repeat divided.
        over_snapped = statistics.median(
            h / s for h, s in zip(own["ratios"], snapped["ratios"], strict=True)
        )
        hop_rate, raw_rate = own["steps_per_s"], snapped["steps_per_s"]
        cost = steps / hop_rate / simulated
        flat_cost = cost if name == "flat" else flat_cost
        relative = f" ({cost / flat_cost:.2f}x flat)" if flat_cost else ""
        stuck = "no" if r.stuck_from is None else f"from jump {r.stuck_from + 1}"
        print(
            f"{name}: distance made good {r.distance_m * 1e3:.1f} mm in {args.jumps} snaps, "
            f"{r.end_time_s:.3f} s, mean speed {r.mean_speed_m_per_s * 1e3:.1f} mm/s, "
            f"stuck {stuck}"
        )
        print(
            f"  hop {hop_rate:,.0f} steps/s, raw mj_step {raw_rate:,.0f} steps/s, ratio "
            f"{over_snapped:.2f}; against raw over the hop's own trajectory "
            f"{own['raw_steps_per_s']:,.0f} steps/s, ratio {own['over_raw']:.2f}; "
            f"{cost:.2f} CPU s per simulated s{relative}"
        )
        for j in r.jumps:
            landing = "-" if j.landing_m is None else f"{j.landing_m[0] * 1e3:.0f}"
            print(
                f"  jump {j.index + 1}: snap {j.snap_time_s:.3f} s, jumped {j.jumped}, apex "
                f"{j.apex_z_m * 1e3:.0f} mm, landing x {landing} mm, rest x "
                f"{j.rest_m[0] * 1e3:.0f} mm, tilt {math.degrees(j.rest_tilt_rad):.0f} deg "
                f"({j.attitude})"
            )


if __name__ == "__main__":
    main()
