"""The BH-SBA's declared unknowns and its model of every seed 002 record (`softjump fit bhsba`).

One fit for every rig (models/bhsba/README.md "Fit"): one spine (its coupling beta), one supply
line (tube length and flow limit), one actuator (its loss factor) for the swing rig, the
crawler, the swimmer and the gripper; the crawler's legs and pads, and Movie S4's pretension,
which the seed does not state. Every other value keeps its seed value or stated assumption.
"""

from __future__ import annotations

import math
import threading

import numpy as np
from scipy import optimize

from softjump import parallel
from softjump.bhsba import actuator_analytic, analytic, crawl, fitted, rig_parts, swing, swing_order
from softjump.bhsba.fit_findings import FINDINGS
from softjump.bhsba.params import (
    SEED_FREQUENCY_HZ,
    SEED_PRESSURE_PA,
    UNFITTED,
    BhsbaParams,
    file_spine_coupling,
)
from softjump.fit.problem import Unknown
from softjump.validation import InputError

SOLVER_VERSION = "bhsba-fit-v1"
CRAWL_DURATION_S = 2.0  # s: the README's crawl speeds are 2 s runs
CRAWL_OFFSETS_RAD = (0.0,)  # one run per crawler: the fit's cost (the tests take two starts)
# Which unknowns each kind of run depends on (the rest are not read by it): the cache keys.
_SUPPLY = ("tube_length_m", "supply_flow_m3_per_s", "loss_factor_ratio")
_CRAWLER = ("crawler_leg_length_m", "foot_grip_friction_ratio", "foot_slide_friction_ratio")


def coupling_window() -> tuple[float, float]:
    """The spine couplings beta that meet seed 002's spine statements quasi-statically.

    Closed form (T_p is linear in beta): lower bound, Fig. S7 caption, the 8 mm BH-SBA swings at
    30 kPa (one face beats S-2's dU/dtheta all along the climb from its rest state); upper
    bound, Movie S2, the H-SBA reaches the 60 deg stop at 80 kPa (one face beats the actuators'
    elasticity from straight to the stop). models/bhsba/README.md "Spine coupling".
    """
    unsqueezed = dict(actuator_analytic.INPUTS, spine_coupling=0.0)
    area, length = actuator_analytic.chamber_area_m2(), unsqueezed["length_m"]
    bh = BhsbaParams(pretension_m=8.0e-3)
    climb = np.linspace(-analytic.rest_angle_rad(bh), -1e-4, 4001)
    need = analytic.joint_torque_nm(bh, climb) / (bh.n_actuators * area * 30e3)
    squeeze = -length * actuator_analytic.spine_strain_rate(climb)
    low = float(np.max((need - actuator_analytic.spine_lever_m(climb, unsqueezed)) / squeeze))
    hs = BhsbaParams(variant="h-sba")
    bend = np.linspace(1e-4, hs.stop_angle_rad, 4001)
    need = analytic.actuator_torque_nm(hs, bend) / (hs.n_actuators * area * 80e3)
    squeeze = length * actuator_analytic.spine_strain_rate(bend)
    high = float(np.min((actuator_analytic.spine_lever_m(bend, unsqueezed) - need) / squeeze))
    return low, high


def unknowns() -> tuple[Unknown, ...]:
    """The BH-SBA's free parameters, with the stated assumptions (`params.UNFITTED`) as defaults."""
    low, high = coupling_window()
    return (
        Unknown(
            "spine_coupling_fraction",
            low=math.ceil(low * 1e3) / 1e3,
            high=math.floor(high * 1e3) / 1e3,
            default=file_spine_coupling(),
            why_bounds="the closed-form window Fig. S7 (8 mm swings at 30 kPa) and Movie S2 "
            "(H-SBA reaches 60 deg at 80 kPa) leave (`coupling_window`)",
            why_unknown="the share of S-2's axial squeeze that shortens the chambers: not in "
            "the seed, and the lost Table S1 section cannot settle it",
        ),
        Unknown(
            "tube_length_m",
            low=0.3,
            high=3.0,
            default=UNFITTED["tube_length_m"],
            scale="log",
            why_bounds="one bench run from the valve manifold through Fig. S3's flow meter and "
            "pressure sensor to the actuator: at least 0.3 m, at most 3 m",
            why_unknown="the seed shows the set-up (Fig. S3) but gives no line; its air fills "
            "and vents with the face",
        ),
        Unknown(
            "supply_flow_m3_per_s",
            low=0.8 * UNFITTED["supply_flow_m3_per_s"],
            high=1.2 * UNFITTED["supply_flow_m3_per_s"],
            default=UNFITTED["supply_flow_m3_per_s"],
            why_bounds="Fig. S7's '~3 L/min' at 30 kPa, +-20 % (the record's tolerance)",
            why_unknown="the caption rounds it ('~'); the line's flow limit, filling and venting",
        ),
        Unknown(
            "loss_factor_ratio",
            low=0.02,
            high=0.4,
            default=UNFITTED["loss_factor_ratio"],
            scale="log",
            why_bounds="tan(delta) of platinum silicones (Ecoflex) at a few Hz: a few hundredths "
            "to a few tenths",
            why_unknown="the seed's FEM damps the stops only (0.1) and gives no material loss",
        ),
        Unknown(
            "crawler_leg_length_m",
            low=26.0e-3,
            high=35.0e-3,
            default=UNFITTED["crawler_leg_length_m"],
            why_bounds="the feet alone carry the standing crawler in both rest states, the 60 deg "
            "stop included (measured in MuJoCo: at the stop the actuators rest on the floor up "
            "to 24.5 mm legs, clear it by 0.1 mm at 25 mm and by 1 mm from 26 mm); at most half "
            "the 70 mm body (Movie S4), beyond which the crawler would stand taller than half "
            "its length",
            why_unknown="the crawler's legs are in the main paper's figures, not the supplement",
        ),
        Unknown(
            "foot_grip_friction_ratio",
            low=0.5,
            high=1.2,
            default=UNFITTED["foot_grip_friction_ratio"],
            why_bounds="silicone rubber on a bench, loaded backward",
            why_unknown="the pads are not described by the seed",
        ),
        Unknown(
            "foot_slide_friction_ratio",
            low=UNFITTED["foot_slide_friction_ratio"],
            high=0.4,
            default=UNFITTED["foot_slide_friction_ratio"],
            why_bounds="at least the floor's 0.2 (MuJoCo takes a pair's larger coefficient, so "
            "a pad below it could not slide); smooth PLA on a bench up to 0.4",
            why_unknown="the pads are not described by the seed",
        ),
        Unknown(
            "crawler_pretension_m",
            low=3.1e-3,
            high=8.4e-3,
            default=UNFITTED["crawler_pretension_m"],
            why_bounds="the pretensions the seed builds (Fig. S7: 3.1-8 mm; Movie S3: up to "
            "8.4 mm)",
            why_unknown="Movie S4 does not state the crawler's spring (Movie S6 compares three, "
            "speeds withheld)",
        ),
    )


def params(values: dict[str, float], variant: str = "bh-sba", **changes) -> BhsbaParams:
    """BhsbaParams at the unknowns `values` (any missing one at its stated assumption)."""
    v = {u: values.get(u, UNFITTED.get(u)) for u in (*_SUPPLY, *_CRAWLER)}
    kw = {
        "variant": variant,
        "tube_length_m": float(v["tube_length_m"]),
        "supply_flow_m3_per_s": float(v["supply_flow_m3_per_s"]),
        "loss_factor": float(v["loss_factor_ratio"]),
        "crawler_leg_length_m": float(v["crawler_leg_length_m"]),
        "foot_grip_friction": float(v["foot_grip_friction_ratio"]),
        "foot_slide_friction": float(v["foot_slide_friction_ratio"]),
    }
    if variant != "sba":
        kw["spine_coupling"] = float(values.get("spine_coupling_fraction", file_spine_coupling()))
    kw.update(changes)
    return BhsbaParams(**kw)


def _key(values: dict[str, float], variant: str, names: tuple[str, ...], *extra) -> tuple:
    used = list(names)
    if variant != "sba":
        used.append("spine_coupling_fraction")
    return (variant, *extra, *(round(float(values.get(n, math.nan)), 12) for n in used))


class BhsbaFit:
    """seed 002's BH-SBA, SBA and H-SBA rigs as one fit problem (softjump.fit.problem)."""

    robot = "bhsba"
    fitted_name = fitted.NAME
    solver_version = SOLVER_VERSION
    # Fit settings (softjump.fit.engine): the crawl speeds are chaotic in the unknowns (a
    # crawler's gait bifurcates) and fall off a cliff where the standing BH-SBA stops snapping
    # (pretension ~5 mm), which a local search cannot cross: a global stage of 5 points per
    # unknown, one short least-squares run from the best and a wide finite-difference step
    # (5 % of each range) keep the fit affordable (3-5 min on 2 shared cores) and robust.
    global_points = 40
    starts = 1
    diff_step = 0.05
    max_nfev = 4
    _QUANTITIES = (
        "swing_time_s",
        "fastest_bool",
        "free_bend_angle_rad",
        "reached_target_bool",
        "supply_flow_m3_per_s",
        "rest_angle_rad",
        "snapped_bool",
        "indentation_to_planar_m",
        "crawl_speed_m_per_s",
        "lift_off_bool",
        "lifted_bool",
    )

    def __init__(self):
        self.unknowns = unknowns()
        # Shared between records and fit points, each run once even when threads ask together.
        self._swings = parallel.OnceCache()
        self._crawls = parallel.OnceCache()
        self._runs, self._runs_lock = 0, threading.Lock()

    def supports(self, record) -> bool:
        return record.quantity in self._QUANTITIES

    def check_conditions(self, record) -> None:
        pressure = record.conditions.get("pressure_pa")
        top = BhsbaParams().actuator.max_pressure_pa
        if pressure is not None and not 0.0 <= float(pressure) <= top:
            raise InputError(
                f"record {record.id}: conditions.pressure_pa {pressure!r} is outside the "
                f"actuator map's 0-{top:g} Pa"
            )

    def simulation_count(self) -> int:
        return self._runs

    # Runs shared between records (and between fit points that differ only in what a run
    # does not read).
    def swing(self, values, variant, pressure_pa, pretension_m=6.0e-3, instantaneous=False):
        key = _key(values, variant, _SUPPLY, pressure_pa, pretension_m, instantaneous)

        def run() -> swing.SwingResult:
            self._count(1)
            changes = {"pretension_m": pretension_m} if variant == "bh-sba" else {}
            return swing.swing(
                params=params(values, variant, **changes),
                pressure_pa=pressure_pa,
                instantaneous=instantaneous,
            )

        return self._swings.get(key, run)

    def crawl(self, values, variant, pressure_pa=SEED_PRESSURE_PA, frequency_hz=SEED_FREQUENCY_HZ):
        pretension = values.get("crawler_pretension_m", UNFITTED["crawler_pretension_m"])
        extra = (pressure_pa, frequency_hz, round(pretension, 12) if variant == "bh-sba" else 0)
        key = _key(values, variant, (*_SUPPLY, *_CRAWLER), *extra)

        def run() -> crawl.CrawlEnsemble:
            self._count(len(CRAWL_OFFSETS_RAD))
            changes = {"pretension_m": pretension} if variant == "bh-sba" else {}
            return crawl.crawl_ensemble(
                offsets_rad=CRAWL_OFFSETS_RAD,
                params=params(values, variant, **changes),
                pressure_pa=pressure_pa,
                frequency_hz=frequency_hz,
                duration_s=CRAWL_DURATION_S,
            )

        return self._crawls.get(key, run)

    def _count(self, runs: int) -> None:
        with self._runs_lock:
            self._runs += runs

    def predict(self, values: dict[str, float], records) -> dict[str, float]:
        """Model value of each record (its SI unit), sharing simulations between records."""
        out = {}
        for record in records:
            c, q = record.conditions, record.quantity
            variant = c.get("variant", "bh-sba")
            pretension = float(c.get("pretension_m", 6.0e-3))
            if q == "swing_time_s":
                result = self.swing(values, variant, c["pressure_pa"], pretension)
                out[record.id] = math.nan if result.swing_time_s is None else result.swing_time_s
            elif q == "reached_target_bool":
                result = self.swing(values, variant, c["pressure_pa"], pretension)
                out[record.id] = float(result.reached_target)
            elif q == "snapped_bool":
                result = self.swing(
                    values, variant, c["pressure_pa"], pretension, c.get("mode") == "instantaneous"
                )
                out[record.id] = float(result.snapped and result.reached_target)
            elif q == "fastest_bool":
                out[record.id] = float(self._fastest(values, c["quantity_compared"]))
            elif q == "free_bend_angle_rad":
                p = params(values, "sba")
                a = p.actuator
                torque = float(a.free_torque_nm(c["pressure_pa"]))  # quasi-static, uniform bend
                angle = torque * a.length_m / a.bending_stiffness_n_m2
                out[record.id] = min(angle, rig_parts.SELF_CONTACT_RAD)
            elif q == "supply_flow_m3_per_s":
                out[record.id] = params(values).supply_flow_m3_per_s
            elif q == "rest_angle_rad":
                out[record.id] = analytic.rest_angle_rad(params(values, pretension_m=pretension))
            elif q == "indentation_to_planar_m":
                out[record.id] = _planar_indentation_m(params(values, pretension_m=pretension))
            elif q == "crawl_speed_m_per_s":
                out[record.id] = self.crawl(values, variant, c["pressure_pa"], c["frequency_hz"])
                out[record.id] = out[record.id].mean_m_per_s
            elif q == "lift_off_bool":
                ens = self.crawl(values, variant, c["pressure_pa"], c["frequency_hz"])
                out[record.id] = float(ens.lift_off_fraction > 0.0)
            elif q == "lifted_bool":
                out[record.id] = float(_grasp_lifts(values))
        return out

    def _fastest(self, values, compared: str) -> bool:
        if compared == "swing_time":
            times = {
                v: self.swing(values, v, pressure).swing_time_s
                for v, pressure in (("bh-sba", 20e3), ("sba", 38e3), ("h-sba", 80e3))
            }
            others = [times["sba"], times["h-sba"]]
            return times["bh-sba"] is not None and all(
                t is None or times["bh-sba"] < t for t in others
            )
        speeds = {v: self.crawl(values, v).mean_m_per_s for v in ("bh-sba", "sba", "h-sba")}
        return speeds["bh-sba"] > max(speeds["sba"], speeds["h-sba"])

    def findings(self) -> list[str]:
        """What the validation page says beside the table: the misses, and the predictions."""
        values = fitted.values() or {u.name: u.default for u in self.unknowns}
        free_60_pa = swing_order.free_sba_60_pressure_pa(params(values, "sba"))
        bh = params(values, pretension_m=values["crawler_pretension_m"])
        snap_standing = crawl.crawler_snap_pressure_pa(bh)
        snap_6mm = crawl.crawler_snap_pressure_pa(params(values, pretension_m=6.0e-3))
        p = self.predictions(values)
        ms = 1e3
        return [
            *FINDINGS,
            (
                f"The free SBA bends 60 deg at {free_60_pa / 1e3:.1f} kPa quasi-statically on its "
                "FEM section (seed Movie S2: it needs 38 kPa; on S-2's homogenised E = 35 kPa it "
                "bent 60 deg at 8.3 kPa and swung first, from its self-contact range)."
            ),
            (
                f"Movie S4's crawler pretension is fitted at "
                f"{values['crawler_pretension_m'] * 1e3:.2f} mm: standing on its feet the BH-SBA "
                f"crawler snaps quasi-statically at {snap_standing / 1e3:.1f} kPa (the body's "
                f"weight adds to S-2's barrier); the 6 mm of Fig. S6 would need "
                f"{snap_6mm / 1e3:.1f} kPa."
            ),
            "Predictions of withheld results (fitted model): Table S4 / Movie S3, 40 kPa step, "
            "time before / after the planar state: "
            + ", ".join(
                f"{dx:g} mm {p[f'table_s4_{dx:g}_before_s'] * ms:.1f} / "
                f"{p[f'table_s4_{dx:g}_after_s'] * ms:.1f} ms"
                for dx in (7.2, 8.0, 8.4)
            )
            + "; Fig. S7 (30 kPa, fitted supply), switch to the stop: "
            + ", ".join(
                f"BH-SBA {dx:g} mm " + _ms(p[f"fig_s7_bh_{dx:g}_s"]) for dx in (3.1, 6.0, 7.0, 8.0)
            )
            + f", SBA {_ms(p['fig_s7_sba_s'])}, H-SBA {_ms(p['fig_s7_h_sba_s'])}"
            + f" (peaks at {math.degrees(p['fig_s7_h_sba_peak_rad']):.1f} deg)"
            + "; Movie S6 (30 kPa, 2.63 Hz) BH-SBA crawler at the fitted pretension "
            + f"{p['movie_s6_speed_m_per_s'] * ms:.1f} mm/s.",
        ]

    def predictions(self, values: dict[str, float]) -> dict[str, float]:
        """The seed's [withheld] BH-SBA results as the fitted model predicts them (no record)."""
        out = {}
        for dx in (7.2, 8.0, 8.4):
            r = self.swing(values, "bh-sba", 40e3, dx * 1e-3, instantaneous=True)
            out[f"table_s4_{dx:g}_before_s"] = _or_nan(r.time_before_snap_s)
            out[f"table_s4_{dx:g}_after_s"] = _or_nan(r.time_after_snap_s)
        for dx in (3.1, 6.0, 7.0, 8.0):
            out[f"fig_s7_bh_{dx:g}_s"] = _or_nan(
                self.swing(values, "bh-sba", 30e3, dx * 1e-3).swing_time_s
            )
        out["fig_s7_sba_s"] = _or_nan(self.swing(values, "sba", 30e3).swing_time_s)
        h = self.swing(values, "h-sba", 30e3)
        out["fig_s7_h_sba_s"] = _or_nan(h.swing_time_s)
        out["fig_s7_h_sba_peak_rad"] = h.peak_angle_rad
        out["movie_s6_speed_m_per_s"] = self.crawl(values, "bh-sba", 30e3, 2.63).mean_m_per_s
        return out


def _or_nan(x: float | None) -> float:
    return math.nan if x is None else float(x)


def _ms(x: float) -> str:
    return "does not reach it" if math.isnan(x) else f"{x * 1e3:.0f} ms"


def _planar_indentation_m(p: BhsbaParams) -> float:
    """Indentation where S-8's force falls to zero: the bare linkage's planar state."""
    reach = p.length_m * math.sin(p.stop_angle_rad) * (1.0 - 1e-9)
    return optimize.brentq(lambda x: float(analytic.indentation_force_n(p, x)), 0.0, reach)


def scripted_grasp_lift_m(env) -> float:
    """One episode of the `bhsba/grasp` task's scripted policy on `env`: the object's rise (m)."""
    from softjump.tasks import bhsba as bhsba_tasks

    policy = bhsba_tasks.POLICIES["grasp"](env)
    time_step = env.reset()
    start = env.physics.object_height()
    while not time_step.last():
        time_step = env.step(policy(time_step))
    return float(env.physics.object_height() - start)


def _grasp_lifts(values: dict[str, float]) -> bool:
    """Movie S9's pneumatic grasp (90 kPa, the task's scripted policy) lifts the ball > 30 mm."""
    from softjump import suite

    del values  # the gripper task runs on the robot's defaults: the shipped fit
    return scripted_grasp_lift_m(suite.load("bhsba", "grasp", task_kwargs={"random": 0})) > 0.03
