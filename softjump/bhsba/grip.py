"""The gripper's payload (seed 002 S-11, Movie S9): the motor-stretched spring's grip."""

from __future__ import annotations

import dataclasses

from softjump import validation
from softjump.bhsba import analytic, gripper_model
from softjump.bhsba.params import GRIPPER_PRETENSION_M, gripper_params
from softjump.constants import GRAVITY_M_PER_S2

MAX_STRETCH_M = 20.0e-3  # ASSUMPTION: the motor's stroke on the gripper spring (README)


def payload(stretch_m: float, pretension_m: float = GRIPPER_PRETENSION_M) -> dict[str, float]:
    """Largest payload the motor-stretched BH-SBA gripper holds (seed 002 S-11, Movie S9).

    Two fingers squeeze the object with the S-11 blocking force each; friction (ASSUMPTION
    mu = gripper_model.GRIPPER_FRICTION) holds m g <= 2 mu f_b. S-10 with the soft actuators' torque
    at the stop is given beside it (S-11 neglects them, valid for the stiff spring).
    """
    validation.in_range("stretch", stretch_m, 0.0, MAX_STRETCH_M, "m")
    p = gripper_params(pretension_m)
    analytic.require_bistable(p)
    minimum = -analytic.rest_extension_m(p)
    if stretch_m <= minimum:
        raise validation.InputError(
            f"stretch {stretch_m * 1e3:g} mm leaves the spring slack at the stop (pretension "
            f"{pretension_m * 1e3:g} mm): S-11 needs stretch > {minimum * 1e3:.3g} mm"
        )
    force = float(analytic.gripper_blocking_force_n(p, stretch_m))
    stretched = dataclasses.replace(p, pretension_m=p.pretension_m + stretch_m)
    full = float(analytic.blocking_force_n(stretched, p.stop_angle_rad))
    mu = gripper_model.GRIPPER_FRICTION
    return {
        "stretch_m": stretch_m,
        "pretension_m": pretension_m,
        "spring_stiffness_n_per_m": p.spring_stiffness_n_per_m,
        "stop_angle_rad": p.stop_angle_rad,
        "rest_extension_m": analytic.rest_extension_m(p),
        "blocking_force_n": force,
        "blocking_force_with_actuators_n": full,
        "friction_coefficient": mu,
        "minimum_stretch_m": minimum,
        "payload_kg": 2.0 * mu * force / GRAVITY_M_PER_S2,
    }
