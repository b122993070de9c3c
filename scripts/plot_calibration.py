"""Draw the calibration plots the README shows (docs/calibration/*.png).

    .venv/bin/python scripts/plot_calibration.py [--refinement N] [--out docs/calibration]

- jumper_pv.png: the jumper shell's p-V path (FEM), limit point, post-snap state, the snap
  energy U_s shaded, the seed's p_c and volumes beside ours.
- jumper_shapes.png: the deformed body before the snap (limit point) and after it.
- jumper_angle.png: bar angle against cavity volume with the seed's theta_1, theta_2.
- actuator_angles.png: pressure-angle curves of the shipped four-chamber and SBA calibration
  files (whatever their source) against the seed values.
- sba_map.png: the BH-SBA actuator's FEM free bending and spine-held torque map (sba.json).
Needs matplotlib (not a runtime dependency of softjump).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from softjump import calibration, jsonio, paths
from softjump.calibration import jumper_shell


def _save(fig, path) -> None:
    """Write a figure atomically (no half-written PNG on failure)."""
    with jsonio.atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120, format="png")


def _plt():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ModuleNotFoundError:  # pragma: no cover
        raise SystemExit("plot_calibration.py needs matplotlib: pip install matplotlib") from None
    return plt


def jumper(result: jumper_shell.Result, out: Path) -> list[Path]:
    plt = _plt()
    v = result.values
    s = result.snap
    seed = jumper_shell.SEED
    p_kpa, dv_ml = s.pressure_pa / 1e3, s.volume_change_m3 * 1e6
    pc, v1, v2 = (
        v["snap_pressure_pa"] / 1e3,
        v["snap_volume_change_m3"] * 1e6,
        v["post_snap_volume_change_m3"] * 1e6,
    )
    files = []
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(dv_ml, p_kpa, "-", color="tab:red", lw=1.5, label="FEM equilibrium path (softjump.fem)")
    # Shade the area between the path and p = p_c from the limit point to the post-snap state.
    i0 = int(np.argmin(np.abs(dv_ml - v1) + np.abs(p_kpa - pc)))
    j = i0 + 1
    while j < len(p_kpa) and not (p_kpa[j] >= pc and p_kpa[j - 1] < pc and dv_ml[j] > v1 + 0.05):
        j += 1
    poly_v = np.concatenate([[v1], dv_ml[i0 + 1 : j], [v2]])
    poly_p = np.concatenate([[pc], p_kpa[i0 + 1 : j], [pc]])
    ax.fill(
        poly_v,
        poly_p,
        color="tab:orange",
        alpha=0.35,
        label=f"U_s = {v['snap_energy_j'] * 1e3:.2f} mJ (FEM)",
    )
    ax.axhline(pc, color="tab:red", ls=":", lw=1)
    ax.plot([v1], [pc], "s", color="k", label=f"limit point: {pc:.1f} kPa, {v1:.2f} mL")
    ax.plot([v2], [pc], "o", color="k", mfc="w", label=f"post-snap state: {v2:.2f} mL")
    ax.plot(
        [seed["snap_volume_change_m3"] * 1e6],
        [seed["snap_pressure_pa"] / 1e3],
        "*",
        ms=12,
        color="tab:blue",
        label="seed 000 §3.1: 28 kPa at 1.7 mL",
    )
    ax.plot(
        [seed["post_snap_volume_change_m3"] * 1e6],
        [22.0],
        "o",
        color="tab:blue",
        label="seed: drop to 22 kPa, 2.4 mL",
    )
    # The seed's control: syringe snap at fixed stroke (Eq. 3), from the limit of the stroke to
    # the state with the same stroke on the inverted branch.
    if "syringe_snap_pressure_pa" in v:
        ps = np.array([v["syringe_snap_pressure_pa"], v["syringe_post_snap_pressure_pa"]]) / 1e3
        vs = np.array([v["syringe_snap_volume_change_m3"], v["syringe_post_snap_volume_change_m3"]])
        ax.plot(
            vs * 1e6,
            ps,
            "D--",
            color="tab:green",
            ms=5,
            label=f"syringe snap (Eq. 3): {ps[0]:.1f} → {ps[1]:.1f} kPa, "
            f"{vs[0] * 1e6:.2f} → {vs[1] * 1e6:.2f} mL",
        )
    k = v.get("pressure_scale", 1.0)
    if k != 1.0:
        ax.plot(
            dv_ml,
            p_kpa / k,
            "-",
            color="0.6",
            lw=0.8,
            label=f"unfitted: seed moduli (path / {k:.3f}, exact scaling)",
        )
    ax.set_xlabel("cavity volume change ΔV (mL)")
    ax.set_ylabel("pressure p (kPa)")
    ax.set_xlim(0, max(3.0, v2 + 0.6))
    ax.set_ylim(min(-6.0, p_kpa.min() - 1), max(35.0, 1.25 * pc))
    ax.set_title(f"Jumper shell, axisymmetric FEM (no incision), μ_eff = {k:.4g} μ")
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    files.append(out / "jumper_pv.png")
    _save(fig, files[-1])
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    m = result.jumper_model.model
    for u, color, label in (
        (np.zeros(m.n_dof), "0.6", "undeformed"),
        (s.u_limit, "tab:red", f"limit point ({pc:.1f} kPa)"),
        (s.u_post, "tab:blue", f"after the snap ({pc:.1f} kPa)"),
    ):
        x = (m.mesh.nodes + u.reshape(-1, 2)) * 1e3
        for k, loop in enumerate(m.mesh.outline()):
            for sign in (1, -1):
                ax.plot(
                    sign * x[loop, 0],
                    x[loop, 1],
                    "-",
                    color=color,
                    lw=0.8,
                    label=label if k == 0 and sign == 1 else None,
                )
    ax.set_aspect("equal")
    ax.set_xlabel("r (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_title(
        f"Deformed body; bar angle θ1 = {math.degrees(v['theta_1_rad']):.0f}°, "
        f"θ2 = {math.degrees(v['theta_2_rad']):.0f}° (seed 78°, 105°)"
    )
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    files.append(out / "jumper_shapes.png")
    _save(fig, files[-1])
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(dv_ml, np.degrees(s.bar_angle_rad), "-", color="tab:red", label="FEM bar angle")
    ax.plot([v1, v2], np.degrees([v["theta_1_rad"], v["theta_2_rad"]]), "ks", label="FEM θ1, θ2")
    ax.plot(
        [seed["snap_volume_change_m3"] * 1e6, seed["post_snap_volume_change_m3"] * 1e6],
        np.degrees([seed["theta_1_rad"], seed["theta_2_rad"]]),
        "*",
        ms=12,
        color="tab:blue",
        label="seed 000 §3.2: 78°, 105°",
    )
    ax.set_xlabel("cavity volume change ΔV (mL)")
    ax.set_ylabel("bar angle (deg)")
    ax.set_xlim(0, max(3.0, v2 + 0.6))
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    files.append(out / "jumper_angle.png")
    _save(fig, files[-1])
    plt.close(fig)
    return files


def actuators(out: Path) -> list[Path]:
    """actuator_angles.png: the shipped (solid) and FEM (dashed) curves of both soft actuators."""
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for name, style in (("unit", "-"), ("unit_fem", "--")):
        try:
            unit = calibration.load("fourchamber", name)
        except calibration.CalibrationError as err:
            axes[0].set_title(f"four-chamber: {err}")
            continue
        n = unit.value("n_units") if "n_units" in unit.values else 7
        for key, label in (("single_chamber", "one chamber"), ("dual_chamber", "two chambers")):
            c = unit.curves[key]
            axes[0].plot(
                np.array(c["pressure_pa"]) / 1e3,
                n * np.degrees(c["unit_angle_rad"]),
                style,
                label=f"{label} ({name}.json, {unit.source})",
            )
        axes[0].set_title(f"Four-chamber actuator, n = {n:.0f} units")
    axes[0].plot([100, 100], [50, 66], "*", ms=12, color="k", label="seed 001 §2.2 FEM: 50°, 66°")
    for name, style in (("sba", "-"), ("sba_fem", "--")):
        try:
            sba = calibration.load("bhsba", name)
        except calibration.CalibrationError as err:
            axes[1].set_title(f"SBA: {err}")
            continue
        c = sba.curves["free_bending"]
        axes[1].plot(
            np.array(c["pressure_pa"]) / 1e3,
            np.degrees(c["angle_rad"]),
            style,
            label=f"free bending ({name}.json, {sba.source})",
        )
        axes[1].set_title("BH-SBA bending actuator (seed 002)")
    axes[1].set_ylim(0, 200)
    for ax in axes:
        ax.set_xlabel("pressure (kPa)")
        ax.set_ylabel("bending angle (deg)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    path = out / "actuator_angles.png"
    _save(fig, path)
    plt.close(fig)
    return [path]


def sba(out: Path) -> list[Path]:
    """sba_map.png: the BH-SBA actuator's FEM free bending (seed 002 Movie S2's SBA point
    and the shipped analytic map beside it) and its spine-held pressure torque T_p(p, theta),
    from sba_fem.json."""
    plt = _plt()
    cal = calibration.load("bhsba", "sba_fem")
    shipped = calibration.load("bhsba", "sba")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    c = cal.curves["free_bending"]
    axes[0].plot(
        np.array(c["pressure_pa"]) / 1e3,
        np.degrees(c["angle_rad"]),
        "-",
        color="tab:red",
        label=f"free bending ({cal.source}, sba_fem.json)",
    )
    c = shipped.curves["free_bending"]
    axes[0].plot(
        np.array(c["pressure_pa"]) / 1e3,
        np.degrees(c["angle_rad"]),
        "--",
        color="tab:blue",
        label=f"free bending (shipped sba.json, {shipped.source})",
    )
    axes[0].set_ylim(0, 200)
    axes[0].plot([38], [60], "*", ms=12, color="k", label="seed 002 Movie S2: SBA 60° at 38 kPa")
    axes[0].axvline(
        cal.value("max_pressure_pa") / 1e3, ls=":", color="grey", label="end of the spine-held map"
    )
    axes[0].set_ylabel("tip angle (deg)")
    axes[0].set_title("free actuator")
    if "torque_map" in cal.curves:
        from softjump.calibration import sba_analytic

        angles, pressure, torque, _ = sba_analytic.torque_map_table(cal)
        pressure, torque = pressure / 1e3, torque * 1e3
        for a, row in zip(angles, torque, strict=True):
            line = axes[1].plot(pressure, row, "-o", ms=3, label=f"θ = {np.degrees(a):+.0f}°")
            shipped_row = sba_analytic.spine_torque_nm(pressure * 1e3, a) * 1e3
            axes[1].plot(pressure, shipped_row, "--", color=line[0].get_color())
        beta = sba_analytic.INPUTS["spine_coupling"]
        axes[1].plot([], [], "k-o", ms=3, label="solid: FEM (sba_fem.json)")
        axes[1].plot([], [], "k--", label=f"dashed: shipped sba.json (β = {beta:g})")
        axes[1].set_ylabel("pressure torque of one face, one actuator (mN m)")
        axes[1].set_title("on the spine (S-2 kinematics); θ > 0: bent its own way")
    for ax in axes:
        ax.set_xlabel("pressure (kPa)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    path = out / "sba_map.png"
    _save(fig, path)
    plt.close(fig)
    return [path]


def fourchamber(out: Path) -> list[Path]:
    """fourchamber_angles.png (FEM curves, the balance with the FEM's k and with the seed's
    k = 0.6, seed points) and fourchamber_unit.png (the unit's slice at 100 kPa, free)."""
    import dataclasses

    from softjump.calibration import pneunet_analytic, pneunet_unit
    from softjump.fem import shapes
    from softjump.fem.solver import Solver

    plt = _plt()
    unit = calibration.load("fourchamber", pneunet_unit.NAME, required=pneunet_unit.REQUIRED)
    n = unit.value("n_units")
    section = pneunet_unit.SECTION
    fig, ax = plt.subplots(figsize=(7, 4.5))
    colours = {"dual_chamber": "tab:blue", "single_chamber": "tab:orange"}
    for key, label in (("dual_chamber", "two chambers"), ("single_chamber", "one chamber")):
        c = unit.curves[key]
        how = "FEM" if key == "dual_chamber" else "FEM dual at p/sqrt 2"
        ax.plot(
            np.array(c["pressure_pa"]) / 1e3,
            n * np.degrees(c["unit_angle_rad"]),
            "o-",
            color=colours[key],
            label=f"{label}: {how} ({unit.source})",
        )
    for k, style in ((unit.value("influence_k"), "--"), (0.6, ":")):
        fitted = dataclasses.replace(section, influence_k=k)
        for mode, key in (("dual", "dual_chamber"), ("single", "single_chamber")):
            c = pneunet_analytic.curve(fitted, mode, 21)
            ax.plot(
                np.array(c["pressure_pa"]) / 1e3,
                n * np.degrees(c["unit_angle_rad"]),
                style,
                color=colours[key],
                label=f"{mode}: moment balance, k = {k:.2f}",
            )
    ax.plot([100, 100], [66, 50], "*", ms=13, color="k", label="seed 001 §2.2 FEM: 66°, 50°")
    ax.set_xlabel("chamber pressure (kPa)")
    ax.set_ylabel(f"bending angle, n = {n:.0f} units (deg)")
    ax.set_ylim(0, 120)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("Four-chamber unit (seed 001): FEM against the balance and the seed")
    fig.tight_layout()
    files = [out / "fourchamber_angles.png"]
    _save(fig, files[0])
    plt.close(fig)

    free = pneunet_unit.beam(pneunet_unit.SHIPPED_REFINEMENT)
    solver = Solver(free.model, section.unit_length_m, 0.2 * section.c10_pa)
    state = solver.at_pressure(solver.initial(), section.max_pressure_pa)
    fig, ax = plt.subplots(figsize=(6, 6))
    x0 = free.model.mesh.nodes * 1e3
    x1 = (free.model.mesh.nodes + state.u.reshape(-1, 2)) * 1e3
    ax.plot(x0[:, 0], x0[:, 1], ".", ms=1.5, color="0.7", label="unloaded")
    ax.plot(x1[:, 0], x1[:, 1], ".", ms=1.5, color="tab:red", label="100 kPa, chambers 1+2")
    theta = math.degrees(abs(shapes.tip_rotation_rad(free, state.u)))
    ax.set_title(f"One unit, mid-gap to mid-gap: {theta:.2f}° per unit ({n * theta:.1f}° for n)")
    ax.set_xlabel("x along the actuator (mm)")
    ax.set_ylabel("y across the section (mm)")
    ax.set_aspect("equal")
    ax.legend(fontsize=8, markerscale=6)
    fig.tight_layout()
    files.append(out / "fourchamber_unit.png")
    _save(fig, files[1])
    plt.close(fig)
    return files


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--refinement", type=int, default=jumper_shell.SHIPPED_REFINEMENT)
    parser.add_argument("--out", default=str(paths.models_dir().parent / "docs" / "calibration"))
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    written = jumper(jumper_shell.compute(args.refinement), out) + actuators(out)
    written += fourchamber(out)
    written += sba(out)
    for path in written:
        print(path)


if __name__ == "__main__":
    main()
