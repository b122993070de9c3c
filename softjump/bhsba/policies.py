"""Scripted policies of the `bhsba` tasks: the seed's gaits and the grasp's timing, commanded in SI
and normalised through the task's `action_map` (softjump.actions)."""

from __future__ import annotations

from softjump.bhsba.experiment import alternating_command
from softjump.bhsba.params import SEED_FREQUENCY_HZ, SEED_PRESSURE_PA, SWIM_FREQUENCY_HZ
from softjump.bhsba.swim import swim_pressure_pa

# POLICIES: Table S2's timing is lost; ASSUMPTION: 50 % alternation of the two faces.
CRAWL_PRESSURE_PA = SEED_PRESSURE_PA  # seed 002 Movie S4
CRAWL_FREQUENCY_HZ = SEED_FREQUENCY_HZ  # seed 002 Movie S4
# Swing gait per variant, (pressure Pa, frequency Hz): seed 002 Movie S1 (BH-SBA, 20 kPa,
# 3.2 Hz) and Movie S2's pressures for 60 deg (SBA 38, H-SBA 80 kPa); the soft variants'
# frequencies are ASSUMPTIONS: 3.2 Hz for the SBA (Movie S2: 0.16 s a swing), 1.6 Hz for the
# H-SBA (Movie S2: 0.27 s a swing, inside a 0.31 s half period).
SWING_GAITS = {
    "bh-sba": (SEED_PRESSURE_PA, SEED_FREQUENCY_HZ),
    "sba": (38.0e3, SEED_FREQUENCY_HZ),
    "h-sba": (80.0e3, 1.6),
}
GRASP_PRESSURE_PA = 90.0e3  # seed 002 Movie S9
GRASP_CLOSE_S = 0.4  # ASSUMPTION: close for 0.4 s, then lift
GRASP_LIFT_M = 0.05  # ASSUMPTION: lift stroke


def _alternating(pressure_pa: float | None, frequency_hz: float):
    """The gait's policy factory; pressure None: the swimmer's (read when the policy is made)."""

    def factory(env):
        pressure = swim_pressure_pa() if pressure_pa is None else pressure_pa
        to_action = env.task.action_map.to_normalised

        def policy(time_step):
            return to_action(alternating_command(env.physics.data.time, pressure, frequency_hz))

        return policy

    return factory


def _grasp_policy(env):
    def policy(time_step):
        t = env.physics.data.time
        close = [GRASP_PRESSURE_PA, 0.0]  # held: the pressure adds to the spring's grip
        lift = GRASP_LIFT_M if t >= GRASP_CLOSE_S else 0.0
        return env.task.action_map.to_normalised(close + close + [lift])

    return policy


def _swing_policy(env):
    """The variant's swing gait (SWING_GAITS), faces alternating from the positive one."""
    pressure_pa, frequency_hz = SWING_GAITS[env.task.variant]
    return _alternating(pressure_pa, frequency_hz)(env)


POLICIES = {
    "swing": _swing_policy,
    "crawl": _alternating(CRAWL_PRESSURE_PA, CRAWL_FREQUENCY_HZ),
    "swim": _alternating(None, SWIM_FREQUENCY_HZ),  # 160 kPa capped (swim.swim_pressure_pa)
    "grasp": _grasp_policy,
}
