"""The four-chamber robots' declared unknowns and their model of every seed 001 record.

`softjump fit fourchamber` (models/fourchamber/README.md "Fit"). One actuator serves the finger,
the gripper and the crawler; its one lost dimension that the records reach is the wall thickness
(Table 2 lost; the seed's k = 0.6 is an input). The crawler adds what seed 001 §5.2 does not
state: the gait's arch pressure, the cups' friction, how completely a vented cup lets go, and
the bellows' pitch compliance.

Which unknowns the crawler records fit. The seed prints one crawler number, 1.2 mm per cycle
(the speed is the same number over the ~1 s cycle), and says that inflating chambers 1+4 (2+3)
turns the robot left (right). At the assumed 100 kPa our crawler steps 27.6 mm: the suckers
hold and the arch's full stroke goes into the step. Three readings of the 23-fold shorter step
were simulated (README "Why 1.2 mm"): a lower arch pressure (smooth: 1.2 mm at ~22 kPa with a
released cup dragged flat), a vented cup that keeps part of its vacuum (1.2 mm only on a cliff:
2.1 mm at 17.5 % residual, 0.15 mm at 18 %), and more cup friction or a stiffer bellows (11-21
mm at mu 2, 23 mm at 1e-2 N m/rad: neither reaches it in bounds). The arch pressure meets the
step smoothly; but with a released cup dragged flat under its share of the weight, no arch
that steps 1.2 mm steers (0.08 deg per cycle at 22 kPa). A released cup that lifts and skims
the floor on its lip (its sliding resistance a few % of its weight share) both steps 1.2 mm and
steers, so `default_fitted` is the arch pressure and the released cup's friction, fitted to the
step and the two steering statements; the others are declared, bounded and held at their
assumptions (`softjump fit fourchamber --params ...`).

The wall thickness is held too: the two FEM bends (66 / 50 deg) are met within the seed's 5 %
at the assumed 1.5 mm, and their least-squares optimum (1.504 mm) is inside its linearised
1-sigma (~0.03 mm); moving it would regenerate unit.json and every generated model for
nothing. A refit of it is loaded by `ActuatorParams` (the finger recomputes its balance),
but the crawler's MJCF keeps the default section (its masses only).

Fig. 5's five wall stresses are not this model's: `wall_stress` reads them from the 3D FEM file
unit_stress_fem3d.json (a prediction; no fitted value enters).
"""

from __future__ import annotations

import dataclasses
import functools
import math
import threading

import numpy as np

from softjump.fit.problem import Unknown
from softjump.fourchamber import analytic, finger, fitted, wall_stress
from softjump.fourchamber import crawler_params as crawler
from softjump.fourchamber.params import DEFAULT, ActuatorParams
from softjump.fourchamber.unit_analytic import DEFAULT_SECTION
from softjump.records import RecordError

SOLVER_VERSION = "fourchamber-fit-v1"
# The first cycle starts from the straight pose; the mean is over cycles 2-4. The step is
# stick-slip noisy by ~0.07 mm from one arch pressure to the next (0.5 kPa apart).
GAIT_CYCLES = 4
# Record ids of the seed's worked example (§3.3): the superposition's terms.
WORKED_EXAMPLE_TERMS = {((1, 2), 60.0e3), ((4, 1), 20.0e3), ((1,), 20.0e3)}


def unknowns() -> tuple[Unknown, ...]:
    """The actuator's and the crawler's free parameters, defaults at the assumptions."""
    u = crawler.UNFITTED
    return (
        Unknown(
            "wall_thickness_m",
            low=1.0e-3,
            high=2.0e-3,
            default=DEFAULT_SECTION.wall_thickness_m,
            why_bounds="1-2 mm: castable in the seed's PLA moulds (§4.1 casts 1 mm layers); "
            "below 1.3 or above 1.6 mm the balance misses a FEM bend by > 10 %",
            why_unknown="Table 2 (the actuator's geometry) is lost",
        ),
        Unknown(
            "arch_pressure_pa",
            low=5.0e3,
            high=DEFAULT.max_pressure_pa,
            default=u["arch_pressure_pa"],
            why_bounds="up to the 100 kPa the actuator was characterised to (§4.2); from 5 kPa, "
            "where the arch first lifts the hub",
            why_unknown="§5.2 gives the gait's steps but no pressure",
        ),
        Unknown(
            "friction_ratio",
            low=0.3,
            high=2.0,
            default=u["friction_ratio"],
            why_bounds="silicone rubber on smooth rigid floors, 0.3 (glossy, dusty) to 2 "
            "(clean, tacky)",
            why_unknown="the seed names no floor and no cup material",
        ),
        Unknown(
            "vented_cup_residual_fraction",
            low=0.0,
            high=0.5,
            default=u["vented_cup_residual_fraction"],
            why_bounds="0 (lets go at once) to half the vacuum: a cup holding more would not "
            "be called vented",
            why_unknown="how completely the seed's 'vent the rear sucker' releases it",
        ),
        Unknown(
            "vented_cup_friction_ratio",
            low=0.02,
            high=1.0,
            default=u["vented_cup_friction_ratio"],
            scale="log",
            why_bounds="a released cup's sliding resistance over its share of the weight: 1 "
            "(its pad flat on the floor, the held cup's silicone) down to 0.02 (the cup lifts "
            "and only its lip skims the floor)",
            why_unknown="the seed vents the sucker (§5.2) but does not say how it then drags",
        ),
        Unknown(
            "bellows_pitch_stiffness_nm_per_rad",
            low=1.0e-5,
            high=1.0e-2,
            default=u["bellows_pitch_stiffness_nm_per_rad"],
            scale="log",
            why_bounds="from a free joint to a stiff rubber neck that carries a tenth of a unit's "
            "0.16 N m/rad",
            why_unknown="the suckers are shown (Fig. 19), not sized",
        ),
    )


def actuator(values: dict[str, float]) -> ActuatorParams:
    """ActuatorParams with the fitted wall thickness (the default if `values` lacks it)."""
    wall = float(values.get("wall_thickness_m", DEFAULT.wall_thickness_m))
    return (
        DEFAULT
        if wall == DEFAULT.wall_thickness_m
        else (dataclasses.replace(DEFAULT, wall_thickness_m=wall))
    )


def crawler_params(values: dict[str, float]) -> crawler.CrawlerParams:
    """CrawlerParams with the crawler unknowns in `values`."""
    return crawler.with_values(values)


def _pressures(conditions: dict) -> list[float]:
    if "p1_pa" in conditions:
        return [float(conditions.get(f"p{i}_pa", 0.0)) for i in range(1, 5)]
    p = float(conditions["pressure_pa"])
    on = {"1": [1, 0, 0, 0], "1+2": [1, 1, 0, 0]}[conditions["chambers"]]
    return [p * x for x in on]


@functools.lru_cache(maxsize=8)
def _curves(wall_thickness_m: float) -> analytic.UnitCurves:
    return analytic.analytic_curves(actuator({"wall_thickness_m": wall_thickness_m}))


@functools.lru_cache(maxsize=4)
def _hysteresis(mode: str, unit: str | None = None) -> dict:
    from softjump.fourchamber import finger_rig

    cal = None if unit is None else finger.unit_calibration(unit)
    return finger_rig.hysteresis_loop(mode, calibration=cal)


class FourChamberFit:
    """seed 001's finger, gripper and crawler as one fit problem (softjump.fit.problem)."""

    robot = fitted.ROBOT
    fitted_name = fitted.NAME
    solver_version = SOLVER_VERSION
    default_fitted = ("arch_pressure_pa", "vented_cup_friction_ratio")
    # The step is smooth in the arch pressure (README "Why 1.2 mm"); the steering statements
    # are met below a released-cup friction (a cliff, not a slope): a global stage that samples
    # both, then one least-squares run; each evaluation is three 4-cycle gaits (~2 s).
    global_points = 8
    starts = 1
    max_nfev = 30
    # Finite differences over ~2 kPa of arch pressure: across the step's stick-slip noise
    # (~0.07 mm between pressures 0.5 kPa apart), where 1e-4 would sample the noise.
    diff_step = 0.02
    _QUANTITIES = (
        "bend_angle_rad",
        "bend_direction_rad",
        "decomposition_matches_bool",
        "response_time_s",
        "hysteresis_width_fraction",
        "deflation_above_inflation_bool",
        "held_bool",
        "seated_bool",
        "step_length_m",
        "speed_m_per_s",
        "cycle_s",
        "turns_bool",
        wall_stress.QUANTITY,  # the 3D FEM file's, a prediction (wall_stress)
    )

    def __init__(self, unit: str | None = None):
        """`unit` names the finger's unit calibration ("unit_fem3d", ...) for the finger and
        gripper records (None: the default `unit.json`); the crawler keeps the default."""
        self.unknowns = unknowns()
        self._gaits, self._gaits_lock = 0, threading.Lock()  # predict runs on threads
        self.unit = unit
        self._mechanics = None if unit is None else finger.mechanics_for(unit)
        self._gripper = None

    def supports(self, record) -> bool:
        return record.quantity in self._QUANTITIES

    def check_conditions(self, record) -> None:
        if record.quantity == wall_stress.QUANTITY:
            wall_stress.check(record)
        for key in ("pressure_pa", "p1_pa", "p2_pa", "p3_pa", "p4_pa"):
            p = record.conditions.get(key)
            if p is not None and not 0.0 <= float(p) <= DEFAULT.max_pressure_pa:
                raise RecordError.at(
                    record,
                    f"conditions.{key}",
                    f"{p!r} Pa is outside the actuator's 0-{DEFAULT.max_pressure_pa:g} Pa",
                )

    def simulation_count(self) -> int:
        return self._gaits

    def predict(self, values: dict[str, float], records) -> dict[str, float]:
        """Model value of each record (SI), the gait simulated once per setting."""
        act = actuator(values)
        mech = self._mechanics
        curves = _curves(act.wall_thickness_m) if mech is None else mech.curves
        params = crawler_params(values)
        gaits: dict = {}

        def gait(steer=None):
            if steer not in gaits:
                from softjump.fourchamber import crawler_gait

                with self._gaits_lock:
                    self._gaits += 1
                gaits[steer] = crawler_gait.run_gait(
                    GAIT_CYCLES, steer=steer, params=params, actuator=act
                )
            return gaits[steer]

        out: dict[str, float] = {}
        for record in records:
            c, q = record.conditions, record.quantity
            if q in ("bend_angle_rad", "bend_direction_rad"):
                bend = analytic.bend_from_pressures(_pressures(c), act, curves)
                out[record.id] = bend.angle_rad if q == "bend_angle_rad" else bend.direction_rad
            elif q == "decomposition_matches_bool":
                terms = {
                    (tuple(t.chambers), round(t.pressure_pa, 6))
                    for t in analytic.decompose(_pressures(c), act)
                }
                out[record.id] = float(terms == WORKED_EXAMPLE_TERMS)
            elif q == "response_time_s":
                from softjump.fourchamber import finger_rig

                out[record.id] = finger_rig.response_time_s(float(c["pressure_pa"]), act)
            elif q == "hysteresis_width_fraction":
                loop = _hysteresis("single" if c["chambers"] == "1" else "dual", self.unit)
                inner = (loop["pressure_pa"] > 0) & (loop["pressure_pa"] < DEFAULT.max_pressure_pa)
                out[record.id] = float(np.mean(loop["width"][inner]))
            elif q == "deflation_above_inflation_bool":
                loop = _hysteresis("single" if c["chambers"] == "1" else "dual", self.unit)
                inner = slice(1, -1)
                above = loop["deflation_angle_rad"][inner] > loop["inflation_angle_rad"][inner]
                out[record.id] = float(bool(np.all(above)))
            elif q == "held_bool":
                from softjump.fourchamber import gripper

                if mech is not None and self._gripper is None:
                    spec, hands, _ = gripper.gripper_spec(DEFAULT, mechanics=mech)
                    self._gripper = (spec.compile(), hands, mech)
                grasp = gripper.run_grasp(c["object"], c["pressure_pa"], compiled=self._gripper)
                out[record.id] = float(grasp.held)
            elif q == "seated_bool":
                out[record.id] = float(_screw_seated(float(c["time_limit_s"]), self.unit))
            elif q == "step_length_m":
                out[record.id] = gait().mean_step_length_m
            elif q == "speed_m_per_s":
                out[record.id] = gait().speed_m_per_s
            elif q == "cycle_s":
                out[record.id] = params.cycle_s
            elif q == "turns_bool":
                sign = 1.0 if c["steer"] == "left" else -1.0
                turn = sign * gait(c["steer"]).mean_heading_change_rad
                out[record.id] = float(turn > float(c["min_turn_per_cycle_rad"]))
            elif q == wall_stress.QUANTITY:
                out[record.id] = wall_stress.predict(record)
        return out

    def findings(self) -> list[str]:
        """What the validation page says beside the table: the crawler's gap and readings."""
        values = {u.name: u.default for u in self.unknowns}
        values.update(fitted.values())
        act = actuator(values)
        p = values["arch_pressure_pa"]
        bend = analytic.bend_from_pressures([p, p, 0.0, 0.0], act).angle_rad
        full = analytic.bend_from_pressures([DEFAULT.max_pressure_pa] * 2 + [0.0] * 2, act)
        from softjump.fourchamber import crawler_gait

        at_max = crawler.with_values({**values, "arch_pressure_pa": DEFAULT.max_pressure_pa})
        step_max = crawler_gait.run_gait(GAIT_CYCLES, params=at_max, actuator=act)
        turn_max = crawler_gait.run_gait(GAIT_CYCLES, "left", params=at_max, actuator=act)
        turn_fit = crawler_gait.run_gait(
            GAIT_CYCLES, "left", params=crawler.with_values(values), actuator=act
        )
        return [
            (
                f"Crawler step: the seed's 1.2 mm per cycle is met at an arch pressure of "
                f"{p / 1e3:.1f} kPa (fitted; the seed states none), where each actuator bends "
                f"{math.degrees(bend):.1f} deg against {math.degrees(full.angle_rad):.1f} deg at "
                f"100 kPa. At 100 kPa our crawler steps {step_max.mean_step_length_m * 1e3:.1f} mm "
                f"({step_max.mean_step_length_m / 1.2e-3:.0f} times the seed's). The "
                "step alone cannot tell this reading from cups that hold on: a vented cup "
                "keeping ~18 % of its vacuum also gives 1.2 mm at 100 kPa, but on a cliff "
                "(2.1 mm at 17.5 %, 0.15 mm at 18 %; models/fourchamber/README.md, 'Why "
                "1.2 mm'), and it does not steer. The arch's bend in Fig. 19b (lost) would "
                "settle it."
            ),
            (
                "Steering (Fig. 19d): with a released cup dragged flat on the floor (friction "
                "1, the assumption before the fit) no arch that steps 1.2 mm steers (0.08 deg "
                "per cycle at 22 kPa, with any cup friction in 0.3-2: < 0.3 deg): the side "
                "bend must overcome the dragged cup's friction both ways. A released cup that "
                "lifts and skims the floor on its lip does both: fitted jointly, its sliding "
                f"resistance is {values['vented_cup_friction_ratio']:.3g} of its weight share "
                "(bounded above by the steering statements, about 0.1 at 15-18 kPa; not "
                "identifiable below: README 'Fit') and the steering cycles turn "
                f"{math.degrees(turn_fit.mean_heading_change_rad):.1f} deg per cycle; at 100 "
                f"kPa {math.degrees(turn_max.mean_heading_change_rad):.0f} deg. Fig. 19's "
                "lost frames (does the vented sucker lift?) would test the reading."
            ),
            wall_stress.finding(),
            (
                "Withheld, predicted (no record): the gripper's payload at 100 kPa "
                "(`softjump fourchamber payload OBJECT`; README table) and the four-chamber "
                "test's directions and angles (Fig. 13; pressures withheld too)."
            ),
        ]


def _screw_seated(time_limit_s: float, unit: str | None = None) -> bool:
    """The scripted twist gait (seed Fig. 18) seats the bulb within `time_limit_s`."""
    from softjump import suite

    kwargs = {"random": 0, "time_limit": time_limit_s, **({"unit": unit} if unit else {})}
    env = suite.load("gripper", "screw_bulb", task_kwargs=kwargs)
    policy = suite.policies("gripper")["screw_bulb"](env)
    ts = env.reset()
    while not ts.last():
        ts = env.step(policy(ts))
        if ts.reward > 0.99:
            return True
    return False
