"""The jumper's declared unknowns and its model of every seed 000 record (`softjump fit jumper`).

Unknowns are the quantities seed 000 does not fix for our body (models/jumper/README.md "Fit"):
the snap's released energy U_s, the volume at the snap V_1 and the bar angles theta_1 / theta_2
(our axisymmetric FEM has no incision, so its shell is bistable and its U_s is the intact
shell's), and the bar damping c_s (printed "0.3 kg/s", a unit a torsional damper does not have).
Everything else keeps its seed value or stated assumption.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np

from softjump import parallel
from softjump.fit.problem import Unknown
from softjump.jumper import fitted
from softjump.jumper.analytic import SnapModel
from softjump.jumper.bottle import Bottle
from softjump.jumper.design import design_bottle, design_pillar, on_pillar_top
from softjump.jumper.model import Pillar
from softjump.jumper.params import UNFITTED_BAR_DAMPING_NMS_PER_RAD, JumperParams
from softjump.jumper.simulate import JumpResult, simulate_jump
from softjump.validation import InputError

SOLVER_VERSION = "jumper-fit-v1"
JUMP_RISE_M = 0.005  # ours: a jump is a flight whose C rises more than 5 mm above its start


@functools.lru_cache(maxsize=1)
def _fem_shell() -> SnapModel:
    return SnapModel.load(fitted=False)


def unknowns() -> tuple[Unknown, ...]:
    """The jumper's free parameters, with the FEM's (or the assumed) values as defaults."""
    fem = _fem_shell()
    return (
        Unknown(
            "snap_energy_j",
            low=1.0e-5,
            high=fem.snap_energy_j,
            default=fem.snap_energy_j,
            scale="log",
            why_bounds="> 0; at most our intact (uncut, bistable) shell's 16.2 mJ: the incision "
            "only releases constraints",
            why_unknown="Eq. 1's value is printed as 0.54 J (inconsistent with a 2 g robot); "
            "our axisymmetric FEM cannot carry the incision",
        ),
        Unknown(
            "snap_volume_change_m3",
            low=1.0e-6,
            high=2.0e-6,
            default=fem.snap_volume_change_m3,
            why_bounds="1-2 mL: between our FEM's 1.36 mL and the seed's syringe reading plus "
            "its lag",
            why_unknown="our FEM's 1.36 mL is the uncut shell's; the seed measured 1.7 mL",
        ),
        Unknown(
            "theta_1_rad",
            low=math.radians(60.0),
            high=math.radians(90.0),
            default=fem.theta_1_rad,
            why_bounds="the bar (part B) points below the rim plane and above the tube axis",
            why_unknown="a FEM result of the incised shell (seed 000 §3.2); ours has no incision",
        ),
        Unknown(
            "theta_2_rad",
            low=math.radians(95.0),
            high=math.radians(125.0),
            default=fem.theta_2_rad,
            why_bounds="past the tube axis, short of folding onto the frame",
            why_unknown="a FEM result of the incised shell (seed 000 §3.2); ours has no incision",
        ),
        Unknown(
            "bar_damping_nms_per_rad",
            low=1.0e-6,
            high=1.0e-3,
            default=UNFITTED_BAR_DAMPING_NMS_PER_RAD,
            scale="log",
            why_bounds="spans both readings of '0.3 kg/s': a 0.3 N s/m dashpot at the 6 mm bar "
            "tip (1.1e-5) and 0.3 N mm s/rad (3e-4), a decade beyond each",
            why_unknown="fitted by the seed to its lost Fig. 3B; its unit is not a torsional one",
        ),
    )


def shell(values: dict[str, float]) -> SnapModel:
    """The FEM shell with the fitted unknowns (any missing one at its default)."""
    fem = _fem_shell()
    return dataclasses.replace(
        fem, **{k: float(values[k]) for k in fitted.SHELL_KEYS if k in values}, source="fem+fit"
    )


def params(values: dict[str, float], **changes) -> JumperParams:
    """JumperParams with the fitted damping (and any other `changes`)."""
    damping = values.get("bar_damping_nms_per_rad", UNFITTED_BAR_DAMPING_NMS_PER_RAD)
    return JumperParams(bar_damping_nms_per_rad=float(damping), **changes)


def target_miss_m(result: JumpResult, x_m: float, z_m: float) -> float:
    """Signed distance of C's flight from the point (x_m, z_m): + passes above, - below or short.

    Continuous through zero, so a fit can use it (the seed's search, §3.3: the trajectory that
    contains (l_p + r_o, h_p + r_o)).
    """
    _, c = result.flight()
    if not result.jumped or len(c) < 2:
        return -math.hypot(x_m - result.start_point_m[0], z_m - result.start_point_m[2])
    x, z = c[:, 0], c[:, 2]
    seg = np.diff(c[:, [0, 2]], axis=0)
    rel = np.array([x_m, z_m]) - c[:-1][:, [0, 2]]
    t = np.clip(np.sum(rel * seg, axis=1) / np.maximum(np.sum(seg * seg, axis=1), 1e-30), 0, 1)
    distance = float(np.min(np.hypot(*(rel - t[:, None] * seg).T)))
    crossings = np.flatnonzero((x[:-1] - x_m) * (x[1:] - x_m) <= 0.0)
    above = False
    if crossings.size:  # C's height where the flight passes x_m, against z_m
        i = int(crossings[0])
        dx = x[i + 1] - x[i]
        z_at = z[i] if dx == 0.0 else z[i] + (x_m - x[i]) / dx * (z[i + 1] - z[i])
        above = bool(z_at > z_m)
    return distance if above else -distance


def jumped(result: JumpResult) -> bool:
    """A flight whose C rises more than JUMP_RISE_M above its start."""
    return bool(result.jumped and result.apex_height_m - result.start_point_m[2] > JUMP_RISE_M)


class JumperFit:
    """seed 000's jumper as a fit problem (softjump.fit.problem.FitProblem)."""

    robot = "jumper"
    fitted_name = fitted.NAME
    solver_version = SOLVER_VERSION
    # Fit settings (softjump.fit.engine): the residuals are smooth in the unknowns, so a small
    # global stage and one least-squares run suffice.
    global_points = 8
    starts = 1
    max_nfev = 100
    _QUANTITIES = (
        "snap_pressure_pa",
        "post_snap_pressure_pa",
        "snap_volume_change_m3",
        "post_snap_volume_change_m3",
        "theta_1_rad",
        "theta_2_rad",
        "ejection_to_snap_energy_ratio",
        "target_miss_m",
        "rests_on_pillar_bool",
        "design_verified_bool",
        "jumped_bool",
        "monotonic_bool",
        "snap_energy_j",
    )

    def __init__(self):
        self.unknowns = unknowns()

    def supports(self, record) -> bool:
        return record.quantity in self._QUANTITIES

    def check_conditions(self, record) -> None:
        pressure = record.conditions.get("pressure_pa")
        if pressure is not None and not 0.0 <= float(pressure) <= JumperParams().max_pressure_pa:
            raise InputError(
                f"record {record.id}: conditions.pressure_pa {pressure!r} is outside the "
                f"supported 0-{JumperParams().max_pressure_pa:g} Pa"
            )

    def predict(self, values: dict[str, float], records) -> dict[str, float]:
        """Model value of each record (its SI unit), sharing simulations between records."""
        snap, p = shell(values), params(values)
        fem = _fem_shell()
        jumps = {}

        def jump(pressure_pa, mode="preset", pillar=None, until="landing", **changes):
            key = (pressure_pa, mode, pillar, until, tuple(sorted(changes.items())))
            if key not in jumps:
                q = params(values, **changes)
                jumps[key] = simulate_jump(
                    pressure_pa, mode=mode, params=q, snap=snap, pillar=pillar, until=until
                )
            return jumps[key]

        # Every record's simulations first, side by side on the cores (softjump.parallel); the
        # records below then read them from `jumps`.
        wanted = list(dict.fromkeys(k for record in records for k in _jump_keys(record)))
        done = parallel.map_ordered(lambda key: jump(*key[:4], **dict(key[4])), wanted)
        jumps.update(zip(wanted, done, strict=True))
        out = {}
        for record in records:
            c, q = record.conditions, record.quantity
            if q == "snap_pressure_pa":
                syringe = c.get("mode") == "quasi_static"
                out[record.id] = _fem_value("syringe_snap_pressure_pa") if syringe else (
                    fem.snap_pressure_pa
                )
            elif q == "post_snap_pressure_pa":
                out[record.id] = _fem_value("syringe_post_snap_pressure_pa")
            elif q == "post_snap_volume_change_m3":
                out[record.id] = _fem_value("syringe_post_snap_volume_change_m3")
            elif q in ("snap_volume_change_m3", "theta_1_rad", "theta_2_rad", "snap_energy_j"):
                out[record.id] = float(getattr(snap, q))
            elif q == "ejection_to_snap_energy_ratio":
                budget = snap.energy("quasi_static", None, p)
                out[record.id] = budget.ejection_energy_j / budget.snap_energy_j
            elif q == "target_miss_m":
                pillar = Pillar(c["pillar_distance_m"], c["pillar_height_m"])
                out[record.id] = target_miss_m(jump(c["pressure_pa"]), *pillar.target_point_m)
            elif q == "rests_on_pillar_bool":
                pillar = Pillar(c["pillar_distance_m"], c["pillar_height_m"])
                result = jump(c["pressure_pa"], pillar=pillar, until="rest")
                out[record.id] = float(on_pillar_top(result, pillar, p))
            elif q == "design_verified_bool":
                out[record.id] = float(_design_verified(c, p, snap))
            elif q == "jumped_bool":
                if c.get("incision") == "none":  # U_t = U_s: no air ejection
                    result = jump(None, "quasi_static", ejection_coefficient_quasi_static=0.0)
                else:
                    result = jump(c["pressure_pa"], c.get("mode", "preset"))
                out[record.id] = float(jumped(result))
            elif q == "monotonic_bool":
                pressures = [float(x) for x in str(c["pressures_pa"]).split()]
                results = [jump(x) for x in pressures]
                apex = [r.apex_height_m for r in results]
                reach = [r.landing_range_m for r in results]
                out[record.id] = float(
                    bool(np.all(np.diff(apex) > 0.0) and np.all(np.diff(reach) > 0.0))
                )
        return out

    def findings(self) -> list[str]:
        """What the validation page says beside the table: gaps, and the withheld predictions."""
        values = fitted.values() or {u.name: u.default for u in self.unknowns}
        p = self.predictions(values)
        deg = math.degrees
        pillar_50 = p["pillar_50_50_pressure_pa"]
        return [
            ("The (50, 50) mm pillar (seed: reached, inflation withheld) falls between the "
            "quasi-static jump (C passes below (60.6, 60.6) mm) and the lowest preset one, at "
            "p_c (above it): no inflation lands there. c = 0.07 / 0.12 are the ends of what "
            "is physically a dependence on the filling rate; a model of the pulse line's flow "
            "would close the gap (models/jumper/README.md, Findings)."),
            ("The volume after the syringe snap, 2.0 mL against 2.4, is our axisymmetric FEM's: "
            "the shell without the incision, which is bistable (README, 'Why our shell is "
            "bistable'); the jump does not use it."),
            ("U_s = 0.54 J as printed is inconsistent with a 2 g robot jumping 0.1 m (seeds "
            "README); the fit takes U_s from the energy split instead (0.79 mJ)."),
            "Predictions of withheld results (quasi-static inflation): tilt before take-off "
            f"{deg(p['quasi_static_tilt_before_takeoff_rad']):.1f} deg, launch "
            f"{deg(p['quasi_static_launch_angle_rad']):.1f} deg from the ground, "
            f"{p['quasi_static_snap_to_takeoff_s'] * 1e3:.1f} ms from the snap to the launch; "
            "pillar (80, 130) mm at "
            f"{p['pillar_80_130_pressure_pa'] / 1e3:.1f} kPa; pillar (50, 50) mm: "
            + ("none" if math.isnan(pillar_50) else f"{pillar_50 / 1e3:.1f} kPa")
            + ".",
        ]

    def predictions(self, values: dict[str, float]) -> dict[str, float]:
        """The seed's [withheld] jumper results as our model predicts them (no record)."""
        snap, p = shell(values), params(values)
        result = simulate_jump(snap.snap_pressure_pa, mode="quasi_static", params=p, snap=snap)
        out = {
            "quasi_static_tilt_before_takeoff_rad": result.tilt_before_takeoff_rad,
            "quasi_static_launch_angle_rad": result.launch_angle_rad,
            "quasi_static_snap_to_takeoff_s": result.takeoff_time_s,
        }
        for name, (distance, height) in (("50_50", (0.05, 0.05)), ("80_130", (0.08, 0.13))):
            try:
                out[f"pillar_{name}_pressure_pa"] = design_pillar(
                    distance, height, params=p, snap=snap
                ).pressure_pa
            except InputError:
                out[f"pillar_{name}_pressure_pa"] = math.nan
        return out


def _jump_keys(record) -> list[tuple]:
    """The `predict` jump keys (pressure, mode, pillar, until, changes) a record reads."""
    c, q = record.conditions, record.quantity
    if q == "target_miss_m":
        return [(c["pressure_pa"], "preset", None, "landing", ())]
    if q == "rests_on_pillar_bool":
        pillar = Pillar(c["pillar_distance_m"], c["pillar_height_m"])
        return [(c["pressure_pa"], "preset", pillar, "rest", ())]
    if q == "jumped_bool":
        if c.get("incision") == "none":
            no_ejection = (("ejection_coefficient_quasi_static", 0.0),)
            return [(None, "quasi_static", None, "landing", no_ejection)]
        return [(c["pressure_pa"], c.get("mode", "preset"), None, "landing", ())]
    if q == "monotonic_bool":
        return [(float(x), "preset", None, "landing", ()) for x in str(c["pressures_pa"]).split()]
    return []


def _fem_value(key: str) -> float:
    from softjump import calibration

    return calibration.load("jumper", "shell").value(key)


def _design_verified(conditions: dict, p: JumperParams, snap: SnapModel) -> bool:
    try:
        if "pillar_distance_m" in conditions:
            distance, height = conditions["pillar_distance_m"], conditions["pillar_height_m"]
            return design_pillar(distance, height, params=p, snap=snap).verified
        return design_bottle(Bottle(), params=p, snap=snap).verified
    except InputError:
        return False
