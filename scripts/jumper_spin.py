"""Why the fitted jumper tumbles: its launch spin and how much it hangs on the push line.

One preset snap on the flat floor (the shipped, fitted jumper; dt 1e-5 s), read 4 ms after the
snap (the bar has left the ground by 1.3 ms; the flight is free from there): the launch angle
of the COM, the frame's spin about y (+: the top leans toward the jump), the free flight's
duration 2 v_z / g and the rotation over it, and the arm of the push: the distance by which the
line of the total ground impulse misses the COM, L_com / |p|. Then the same with the bar's
hinge moved along x (+: toward the axis), the frame's COM moved along z, and the friction
changed, each by amounts inside what the seed leaves open (Fig. 3A is lost). Also the timeline
of the push: when the frame's own collision leaves the ground and at what bar angle the bar
does. `models/jumper/README.md` ("Why it gets stuck") quotes the table.
"""

from __future__ import annotations

import argparse
import math
import sys

import mujoco
import numpy as np

from softjump import units
from softjump.constants import GRAVITY_M_PER_S2
from softjump.jumper import SnapModel, hop
from softjump.jumper import snap as snap_lib
from softjump.jumper.params import DEFAULT_PARAMS

_READ_S = 4.0e-3  # s after the snap: the bar is off the ground, the flight free


def launch(pressure_pa: float, hinge_dx_m: float = 0.0, com_dz_m: float = 0.0, friction=None):
    """Launch state of one snap on `flat` with the stated perturbation (SI)."""
    snap = SnapModel.load()
    model = hop.terrain_model("flat", 0)
    model.opt.timestep = DEFAULT_PARAMS.timestep_s
    model.body_pos[model.body("active_bar").id][0] += hinge_dx_m
    model.body_ipos[model.body("frame").id][2] += com_dz_m
    if friction is not None:
        model.geom_friction[:, 0] = friction
    data = mujoco.MjData(model)
    cycle = hop.start(model, data, snap)
    data.ctrl[0] = pressure_pa
    while not cycle.latch.snapped:
        snap_lib.advance(model, data, cycle.latch, cycle.chunk)
    t_snap = float(data.time)
    frame_geom, bar_geom = model.geom("frame_collision").id, model.geom("bar_collision").id
    frame_off = bar_off = None
    hinge = model.joint("bar_hinge").qposadr[0]
    frame = model.body("frame").id
    peak = (0.0, 0.0)  # (angular momentum about y, N m s; time after the snap, s)
    push_angles = []  # (|F| in N, direction from the ground in rad) of the ground's force on the bar
    force = np.zeros(6)
    while data.time - t_snap < _READ_S:
        mujoco.mj_step(model, data)
        geoms = data.contact.geom[: data.ncon]
        if frame_off is None and not np.isin(frame_geom, geoms).any():
            frame_off = data.time - t_snap
        if bar_off is None:
            if not np.isin(bar_geom, geoms).any():
                bar_off = (data.time - t_snap, float(data.qpos[hinge]))
            mujoco.mj_subtreeVel(model, data)
            if data.subtree_angmom[frame][1] > peak[0]:
                peak = (float(data.subtree_angmom[frame][1]), data.time - t_snap)
            total = np.zeros(3)
            for k in np.flatnonzero(np.any(geoms == bar_geom, axis=1)):
                mujoco.mj_contactForce(model, data, int(k), force)
                total += data.contact.frame[k].reshape(3, 3).T @ force[:3]
            if total[2] > 0:
                push_angles.append((np.linalg.norm(total), math.atan2(total[2], total[0])))
    mujoco.mj_subtreeVel(model, data)
    v = data.subtree_linvel[frame].copy()
    momentum = float(np.linalg.norm(v)) * float(model.body_subtreemass[frame])
    arm = float(data.subtree_angmom[frame][1]) / momentum
    spin = float(data.qvel[4])
    flight = 2.0 * v[2] / GRAVITY_M_PER_S2
    return {
        "launch_rad": math.atan2(v[2], v[0]),
        "spin_rad_s": spin,
        "flight_s": flight,
        "turn_rad": spin * flight,
        "arm_m": arm,
        "momentum": momentum,
        "frame_off_s": frame_off,
        "bar_off": bar_off,
        "peak_angmom": peak,
        # the force's direction where it is largest, and at the last contact
        "push_angles_rad": (max(push_angles)[1], push_angles[-1][1]),
    }


def data_l(r: dict) -> float:
    """Angular momentum about y at the reading (N m s): the arm times the momentum."""
    return r["arm_m"] * r["momentum"]


def _row(label: str, r: dict) -> str:
    return (
        f"| {label} | {math.degrees(r['launch_rad']):.1f} | {r['spin_rad_s']:.1f} | "
        f"{units.m_to_mm(r['arm_m']):.2f} | {r['flight_s']:.3f} | "
        f"{math.degrees(r['turn_rad']):.0f} |"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pressure-kpa", type=float, default=40.0)
    args = parser.parse_args(argv)
    p = units.kpa_to_pa(args.pressure_kpa)
    base = launch(p)
    t_bar, theta_bar = base["bar_off"]
    print(
        f"frame collision off the ground {1e3 * base['frame_off_s']:.2f} ms after the snap; "
        f"bar off at {1e3 * t_bar:.2f} ms, bar angle {math.degrees(theta_bar):.1f} deg; "
        f"angular momentum about y peaks at {base['peak_angmom'][0]:.3g} N m s "
        f"({1e3 * base['peak_angmom'][1]:.2f} ms), ends at {data_l(base):.3g}; the ground's "
        f"force on the bar points {math.degrees(base['push_angles_rad'][0]):.1f} deg from the "
        f"ground where largest and "
        f"{math.degrees(base['push_angles_rad'][1]):.1f} deg at the last contact"
    )
    print(
        "| case | launch angle (deg) | spin about y (rad/s) | arm of the push (mm) | "
        "flight (s) | turn in flight (deg) |"
    )
    print("| --- | --- | --- | --- | --- | --- |")
    print(_row(f"shipped, {args.pressure_kpa:g} kPa", base))
    for dx in (-1.0e-3, -0.5e-3, 0.5e-3, 1.0e-3):
        print(_row(f"hinge {units.m_to_mm(dx):+.1f} mm along x", launch(p, hinge_dx_m=dx)))
    for dz in (-1.0e-3, 1.0e-3):
        print(_row(f"frame COM {units.m_to_mm(dz):+.1f} mm along z", launch(p, com_dz_m=dz)))
    for mu in (0.4, 1.2):
        print(_row(f"friction {mu:g}", launch(p, friction=mu)))
    for kpa in (30.0, 50.0, 80.0):
        print(_row(f"shipped, {kpa:g} kPa", launch(units.kpa_to_pa(kpa))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
