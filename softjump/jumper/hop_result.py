"""What a continuous-jumping run produced (`softjump.jumper.hop` makes them): each jump, the
run, and how they read (attitude, stuck). Positions are the tube centroid C (m), times
data.time (s)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

STUCK_TILT_RAD = math.radians(60.0)  # ASSUMPTION: beyond this the bar cannot push off ground
UPRIGHT_TILT_RAD = math.radians(30.0)  # attitude labels: upright below, "side" up to 120 deg
_UPSIDE_DOWN_TILT_RAD = math.radians(120.0)


@dataclasses.dataclass(frozen=True)
class Jump:
    """One jump of the cycle; positions are the tube centroid C (m), times data.time (s)."""

    index: int
    command_time_s: float  # the supply opened toward the preset pressure
    snap_time_s: float
    supply_pressure_pa: float  # the latch budget's pressure: the preset of this snap
    snap_chamber_pa: float  # the chamber's pressure when the shell snapped (p_c, reached)
    snap_bar_angle_rad: float  # the bar's angle at the snap: theta_1 if the shell had returned
    total_energy_j: float  # U_t of this snap
    start_m: np.ndarray  # C at the snap
    jumped: bool
    apex_z_m: float
    landing_m: np.ndarray | None  # C at the first touch-down after the flight
    rearm_time_s: float
    rest_m: np.ndarray  # C when the latch re-armed
    rest_tilt_rad: float  # tube axis from vertical at re-arm
    at_rest: bool  # re-armed at rest (False: after the dwell)

    @property
    def attitude(self) -> str:
        if self.rest_tilt_rad < UPRIGHT_TILT_RAD:
            return "upright"
        return "side" if self.rest_tilt_rad < _UPSIDE_DOWN_TILT_RAD else "upside_down"

    def summary(self) -> dict:
        return {
            "jump": self.index + 1,  # 1-based, as `jump_1` in the CLI
            "snap_time_s": self.snap_time_s,
            "supply_pressure_pa": self.supply_pressure_pa,
            "snap_chamber_pressure_pa": self.snap_chamber_pa,
            "snap_bar_angle_rad": self.snap_bar_angle_rad,
            "total_energy_j": self.total_energy_j,
            "start_m": self.start_m,
            "jumped": self.jumped,
            "apex_z_m": self.apex_z_m,
            "landing_m": self.landing_m,
            "rest_m": self.rest_m,
            "rest_tilt_rad": self.rest_tilt_rad,
            "attitude": self.attitude,
            "rearm_time_s": self.rearm_time_s,
            "rearmed_at_rest": self.at_rest,
        }


@dataclasses.dataclass(frozen=True)
class HopResult:
    terrain: str
    seed: int
    pressure_pa: float
    jumps: tuple[Jump, ...]
    start_m: np.ndarray  # C before the first inflation
    end_m: np.ndarray
    end_time_s: float
    refill_time_s: float  # closed form, the line's lag from vented to p_c
    shell_return_s: float  # the shell's return after re-arming (the cycle's assumption)
    stuck_from: int | None  # first jump of the tilted run that lasts to the end, or None

    @property
    def distance_m(self) -> float:
        """Distance made good along +x (toward the goal), m."""
        return float(self.end_m[0] - self.start_m[0])

    @property
    def mean_speed_m_per_s(self) -> float:
        return self.distance_m / self.end_time_s if self.end_time_s > 0 else 0.0

    def snap_intervals_s(self) -> np.ndarray:
        return np.diff([j.snap_time_s for j in self.jumps])

    def summary(self) -> dict:
        return {
            "terrain": self.terrain,
            "seed": self.seed,
            "pressure_pa": self.pressure_pa,
            "jumps": [j.summary() for j in self.jumps],
            "time_between_snaps_s": self.snap_intervals_s(),
            "refill_time_s": self.refill_time_s,
            "shell_return_s": self.shell_return_s,
            "distance_made_good_m": self.distance_m,
            "mean_speed_m_per_s": self.mean_speed_m_per_s,
            "stuck": self.stuck_from is not None,
            "stuck_from_jump": None if self.stuck_from is None else self.stuck_from + 1,  # 1-based
            "stuck_tilt_rad": STUCK_TILT_RAD,
        }


def stuck_from(jumps) -> int | None:
    """First jump of the run of rests beyond STUCK_TILT_RAD that lasts to the end."""
    first = None
    for j in reversed(jumps):
        if j.rest_tilt_rad <= STUCK_TILT_RAD:
            break
        first = j.index
    return first
