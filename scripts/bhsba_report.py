"""Print the BH-SBA numbers that models/bhsba/README.md quotes, measured on the shipped map.

Run it after changing the actuator calibration, the supply or the robots, and copy what moved
into the README (a few minutes on one core). Sections: `--only swing,crawl,swim,grip`.
"""

from __future__ import annotations

import argparse
import math
import sys

from softjump.bhsba import analytic, crawl, crawler_model, model, swim, swimmer_model, swing
from softjump.bhsba.params import BhsbaParams
from softjump.tasks import bhsba as bhsba_tasks

DEG = 180.0 / math.pi
THREE = (-1.0e-5, 0.0, 1.0e-5)  # 3-run ensembles (README tables)
TEST_FIVE = (-1.0e-4, -1.0e-5, 1.0e-6, 1.0e-5, 1.0e-4)  # tests/test_bhsba_locomotion.py


def _ms(t: float | None) -> str:
    return "-" if t is None else f"{t * 1e3:.1f} ms"


def swing_section() -> None:
    print("## quasi-static (rig / standing crawler), rest angle, barrier")
    for dx in (3.1, 5.0, 6.0, 7.0, 7.2, 8.0, 8.4):
        p = BhsbaParams(pretension_m=dx * 1e-3)
        crawler = crawl.crawler_snap_pressure_pa(p) if dx <= 8.0 else math.nan
        print(
            f"{dx} mm: rest {analytic.rest_angle_rad(p) * DEG:.1f} deg, barrier "
            f"{analytic.energy_barrier_j(p) * 1e3:.2f} mJ, snap {analytic.snap_pressure_pa(p) / 1e3:.1f}"
            f" kPa, crawler snap {crawler / 1e3:.1f} kPa"
        )
    print("## swings (flow-limited supply; before / after the planar state)")
    cases = [("bh-sba", 6.0, p) for p in (20e3, 27e3, 30e3)]
    cases += [("bh-sba", dx, 30e3) for dx in (3.1, 7.0, 8.0)]
    cases += [("sba", 0.0, 38e3), ("h-sba", 0.0, 80e3), ("sba", 0.0, 30e3), ("h-sba", 0.0, 30e3)]
    for variant, dx, pressure in cases:
        r = swing.swing(variant=variant, pretension_m=(dx or 6.0) * 1e-3, pressure_pa=pressure)
        print(
            f"{variant} {dx} mm {pressure / 1e3:g} kPa: {_ms(r.swing_time_s)} "
            f"({_ms(r.time_before_snap_s)} / {_ms(r.time_after_snap_s)}), "
            f"{r.start_angle_rad * DEG:.1f} -> {r.end_angle_rad * DEG:.1f} deg "
            f"(peak {r.peak_angle_rad * DEG:.1f}), work {r.energy_input_j * 1e3:.2f} mJ"
        )
    print("## Fig. S6: dynamic blocking force at 28 deg (6 mm)")
    for pressure in (20e3, 30e3, 40e3, 60e3, 80e3):
        r = swing.blocking_force(pressure_pa=pressure)
        print(
            f"{pressure / 1e3:g} kPa: static {r.static_force_n:.3f} N, settled "
            f"{r.settled_force_n:.3f} N, contact after {_ms(r.time_to_contact_s)} at "
            f"{r.impact_speed_rad_per_s * DEG:.0f} deg/s, impulse {r.impact_impulse_n_s * 1e3:.2f}"
            f" mN s (momentum {r.impact_momentum_n_s * 1e3:.2f}), peak {r.peak_force_n:.1f} N"
        )
    print("## Table S4 / Movie S3: 40 kPa step")
    for dx in (7.2, 8.0, 8.4):
        r = swing.swing(pretension_m=dx * 1e-3, pressure_pa=40e3, instantaneous=True)
        print(
            f"{dx} mm: snapped {r.snapped}, {_ms(r.time_before_snap_s)} / "
            f"{_ms(r.time_after_snap_s)}, end {r.end_angle_rad * DEG:.1f} deg"
        )


def _ensemble(offsets, **kw) -> str:
    e = crawl.crawl_ensemble(offsets_rad=offsets, duration_s=2.0, **kw)
    lo, hi = min(e.speeds_m_per_s), max(e.speeds_m_per_s)
    return (
        f"{e.mean_m_per_s * 1e3:.1f} +- {e.std_m_per_s * 1e3:.1f} mm/s ({lo * 1e3:.0f}-"
        f"{hi * 1e3:.0f}; stroke {e.stroke_rad * DEG:.0f} deg, airborne "
        f"{e.lift_off_fraction * 100:.0f} %)"
    )


def crawl_section() -> None:
    table_section()
    pads_section()


def table_section() -> None:
    print("## crawler, 7-run ensembles (README table)")
    for pressure, freq in ((20e3, 3.2), (30e3, 2.63)):
        for variant in ("bh-sba", "sba", "h-sba"):
            kw = {"variant": variant, "pressure_pa": pressure, "frequency_hz": freq}
            print(
                f"{variant} {pressure / 1e3:g} kPa {freq} Hz: {_ensemble(crawl.CRAWL_OFFSETS_RAD, **kw)}"
            )
    print("## the tests' 5-run ensembles, 20 kPa 3.2 Hz")
    for variant in ("sba", "h-sba"):
        print(f"{variant}: {_ensemble(TEST_FIVE, variant=variant)}")
    print("## Movie S6: BH-SBA at 30 kPa, 2.63 Hz, 3-run")
    for dx in (3.1, 5.0, 6.0, 7.0, 8.0):
        print(
            f"{dx} mm: {_ensemble(THREE, pretension_m=dx * 1e-3, pressure_pa=30e3, frequency_hz=2.63)}"
        )
    print("## BH-SBA 6 mm at 3.2 Hz against pressure, 3-run")
    snap = crawl.crawler_snap_pressure_pa(BhsbaParams())
    for pressure in (1.2 * snap, 30e3, 40e3, 45e3, 50e3, 60e3):
        print(f"{pressure / 1e3:.1f} kPa: {_ensemble(THREE, pressure_pa=pressure)}")


def pads_section() -> None:
    print("## pads' frictions, 20 kPa 3.2 Hz, 3-run (grip / slide / floor)")
    saved = crawler_model.HEEL_FRICTION
    try:
        for grip, slide, floor in (
            (0.8, 0.2, 0.2),
            (0.6, 0.2, 0.2),
            (1.0, 0.2, 0.2),
            (0.8, 0.3, 0.2),
            (0.8, 0.1, 0.1),
        ):
            crawler_model.HEEL_FRICTION = floor
            row = [
                _ensemble(
                    THREE,
                    params=BhsbaParams(variant=v, foot_grip_friction=grip, foot_slide_friction=slide),
                )
                for v in ("sba", "h-sba")
            ]
            print(f"{grip} / {slide} ({floor}): SBA {row[0]}; H-SBA {row[1]}")
    finally:
        crawler_model.HEEL_FRICTION = saved
    print("## slope (20 kPa, 3.2 Hz, 3-run)")
    for slope in (5.0, 10.0):
        for variant in ("bh-sba", "sba", "h-sba"):
            print(
                f"{slope} deg {variant}: {_ensemble(THREE, variant=variant, slope_rad=slope / DEG)}"
            )
    print("## timing duty (3.2 Hz, 3-run)")
    for duty in (0.6, 0.3):
        print(
            f"duty {duty} BH-SBA 5 mm 30 kPa: {_ensemble(THREE, pretension_m=5e-3, pressure_pa=30e3, duty=duty)}"
        )
        print(f"duty {duty} H-SBA 20 kPa: {_ensemble(THREE, variant='h-sba', duty=duty)}")
        print(f"duty {duty} SBA 20 kPa: {_ensemble(THREE, variant='sba', duty=duty)}")
    print(f"BH-SBA 5 mm 30 kPa duty 1: {_ensemble(THREE, pretension_m=5e-3, pressure_pa=30e3)}")
    print("## rigid raked legs, 7-run")
    for variant in ("h-sba", "sba"):
        print(f"{variant}: {_ensemble(crawl.CRAWL_OFFSETS_RAD, variant=variant, feet='rigid')}")


def swim_section() -> None:
    print("## swimmer (3 s)")
    for variant in ("bh-sba", "sba", "h-sba"):
        r = swim.swim(variant=variant)
        print(
            f"{variant}: {r.speed_m_per_s * 1e3:.1f} mm/s, tail +-{r.tail_amplitude_rad * DEG:.0f} deg"
        )
    print("## fin plates and modulus (BH-SBA, 2 s)")
    saved = (swimmer_model.FIN_SEGMENTS, swimmer_model.FIN_MODULUS_PA)
    try:
        for n in (4, 8, 16):
            swimmer_model.FIN_SEGMENTS = n
            print(f"{n} plates: {swim.swim(duration_s=2.0).speed_m_per_s * 1e3:.1f} mm/s")
        swimmer_model.FIN_SEGMENTS = saved[0]
        for scale in (0.5, 2.0, 100.0):
            swimmer_model.FIN_MODULUS_PA = scale * saved[1]
            speed = swim.swim(duration_s=2.0).speed_m_per_s
            print(f"E x {scale}: {speed * 1e3:.1f} mm/s")
    finally:
        swimmer_model.FIN_SEGMENTS, swimmer_model.FIN_MODULUS_PA = saved
    print("## what the fin model's choices do (BH-SBA, 2 s)")
    zero, compile_model = swimmer_model.zero_fin_virtual_mass, model.compile_model
    try:
        swimmer_model.zero_fin_virtual_mass = lambda m: None  # keep MuJoCo's per-plate added mass
        for n in (4, 8):
            swimmer_model.FIN_SEGMENTS = n
            print(
                f"virtual mass kept, {n} plates: {swim.swim(duration_s=2.0).speed_m_per_s * 1e3:.1f} mm/s"
            )
        swimmer_model.FIN_SEGMENTS, swimmer_model.zero_fin_virtual_mass = saved[0], zero

        def no_kutta(kind, *args, **kwargs):
            m = compile_model(kind, *args, **kwargs)
            for g in range(m.ngeom):
                if m.geom(g).name.startswith("fin"):
                    m.geom_fluid[g, 4] = 0.0  # Kutta lift coefficient
            return m

        model.compile_model = no_kutta
        print(
            f"Kutta lift off on the plates: {swim.swim(duration_s=2.0).speed_m_per_s * 1e3:.1f} mm/s"
        )
    finally:
        swimmer_model.FIN_SEGMENTS, swimmer_model.zero_fin_virtual_mass = saved[0], zero
        model.compile_model = compile_model


def grip_section() -> None:
    import numpy as np

    from softjump import suite
    from softjump.bhsba.params import gripper_params

    print("## gripper")
    print(f"quasi-static snap at 2 mm: {analytic.snap_pressure_pa(gripper_params()) / 1e3:.1f} kPa")
    env = suite.load("bhsba", "grasp", task_kwargs={"random": 0})  # seeded start
    policy = bhsba_tasks.POLICIES["grasp"](env)
    step = env.reset()
    start = env.physics.object_height()
    while not step.last():
        step = env.step(policy(step))
    angles = np.asarray(env.physics.spine_angles()) * DEG
    print(
        f"spines {angles.round(1).tolist()} deg, lift {(env.physics.object_height() - start) * 1e3:.1f} mm"
    )


def coupling_section() -> None:
    print('## spine coupling beta (README "Spine coupling"), flow-limited supply')
    for beta in (0.0, 0.12, 0.14, 0.145, 0.15, 0.2, 1.0):
        bh = BhsbaParams(spine_coupling=beta)
        hs = BhsbaParams(variant="h-sba", spine_coupling=beta)
        r = swing.swing(params=bh, pressure_pa=20e3)
        h = swing.swing(params=hs, pressure_pa=80e3)
        print(
            f"beta {beta:g}: snap 6 mm {analytic.snap_pressure_pa(bh) / 1e3:.1f} kPa, 8 mm "
            f"{analytic.snap_pressure_pa(BhsbaParams(pretension_m=8e-3, spine_coupling=beta)) / 1e3:.1f}"
            f" kPa; BH-SBA 20 kPa {_ms(r.swing_time_s)}; H-SBA 80 kPa {_ms(h.swing_time_s)}"
            f" (peak {h.peak_angle_rad * DEG:.1f} deg)"
        )
    print("## damping and tube (BH-SBA 6 mm, 20 kPa)")
    for loss in (0.0, 0.05, 0.1, 0.2, 0.3):
        r = swing.swing(params=BhsbaParams(loss_factor=loss), pressure_pa=20e3)
        print(f"loss factor {loss:g}: {_ms(r.swing_time_s)}")
    for tube in (0.25, 0.5, 1.0, 2.0):
        r = swing.swing(params=BhsbaParams(tube_length_m=tube), pressure_pa=20e3)
        print(f"tube {tube:g} m: {_ms(r.swing_time_s)}")


SECTIONS = {
    "coupling": coupling_section,
    "swing": swing_section,
    "crawl": crawl_section,
    "crawl-table": table_section,
    "crawl-pads": pads_section,
    "swim": swim_section,
    "grip": grip_section,
}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--only", default=",".join(SECTIONS), help="comma-separated sections")
    args = parser.parse_args(argv)
    for name in args.only.split(","):
        SECTIONS[name]()
        sys.stdout.flush()


if __name__ == "__main__":
    main()
