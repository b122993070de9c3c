"""A closed-form fit problem: a projectile launched at speed v and angle a from a height.

Records of range and apex height at several launch heights, made at known (v, a), let the
tests and `scripts/bench_fit.py` check that `fit` recovers them. Not registered anywhere.
"""

from __future__ import annotations

import math

import numpy as np

from softjump.fit.problem import Unknown
from softjump.records import Record, parse_record

GRAVITY_M_PER_S2 = 9.81
ROBOT = "projectile"


class ProjectileProblem:
    """Unknowns `launch_speed_m_per_s` (log) and `launch_angle_rad`; optional ones for tests.

    Args:
        extra: add `spin_rad_per_s`, which no record depends on (not identifiable).
        speed_high_m_per_s: upper bound of the speed (a low one makes the fit hit it).
    """

    robot = ROBOT
    fitted_name = "fit"
    solver_version = "projectile-1"

    def __init__(self, extra: bool = False, speed_high_m_per_s: float = 20.0):
        self.unknowns = (
            Unknown(
                "launch_speed_m_per_s",
                1.0,
                speed_high_m_per_s,
                3.0,
                "log",
                "a hand throw",
                "not measured",
            ),
            Unknown(
                "launch_angle_rad",
                0.1,
                1.4,
                0.6,
                "linear",
                "above the ground, below vertical",
                "not measured",
            ),
        )
        if extra:
            self.unknowns += (Unknown("spin_rad_per_s", 0.0, 10.0, 1.0, "linear", "any", "none"),)
        self.predict_calls = 0

    def supports(self, record: Record) -> bool:
        return record.quantity in ("range_m", "apex_height_m")

    def check_conditions(self, record: Record) -> None:
        """Launch heights must be >= 0 m (the record's `launch_height_m`)."""
        from softjump.records import RecordError

        if record.conditions.get("launch_height_m", 0.0) < 0:
            raise RecordError.at(record, "conditions.launch_height_m", "must be >= 0 m")

    def predict(self, values: dict[str, float], records: list[Record]) -> dict[str, float]:
        self.predict_calls += 1
        v, a = values["launch_speed_m_per_s"], values["launch_angle_rad"]
        return {
            r.id: trajectory(v, a, r.conditions.get("launch_height_m", 0.0))[r.quantity]
            for r in records
        }

    def findings(self) -> list[str]:
        return ["A closed form: no finding."]


def trajectory(v: float, a: float, height_m: float) -> dict[str, float]:
    """Range (m) to the ground and apex height (m) of a drag-free projectile."""
    vx, vz = v * math.cos(a), v * math.sin(a)
    flight = (vz + math.sqrt(vz * vz + 2 * GRAVITY_M_PER_S2 * height_m)) / GRAVITY_M_PER_S2
    return {"range_m": vx * flight, "apex_height_m": height_m + vz * vz / (2 * GRAVITY_M_PER_S2)}


def synthetic_records(
    speed_m_per_s: float = 7.0,
    angle_rad: float = 0.8,
    heights_m: tuple[float, ...] = (0.0, 0.5, 1.0, 2.0),
    relative_tolerance: float = 0.02,
    noise: float = 0.0,
    rng: np.random.Generator | None = None,
    check_heights_m: tuple[float, ...] = (3.0,),
) -> list[Record]:
    """Range and apex records at each height (calibration) and at `check_heights_m` (check).

    Args:
        noise: relative standard deviation of Gaussian noise on each value (needs `rng`).
    """
    out = []
    for role, heights in (("calibration", heights_m), ("check", check_heights_m)):
        for h in heights:
            for quantity, value in trajectory(speed_m_per_s, angle_rad, h).items():
                if noise:
                    value *= 1.0 + noise * rng.standard_normal()
                raw = {
                    "id": f"{ROBOT}/{quantity}_{h * 1000:.0f}mm",
                    "quantity": quantity,
                    "value": value,
                    "tolerance": {"relative": relative_tolerance, "by": "ours"},
                    "conditions": {"launch_height_m": h},
                    "source": {"user": "synthetic", "figure": quantity},
                    "role": role,
                }
                out.append(parse_record(raw, robot=ROBOT))
    return out
