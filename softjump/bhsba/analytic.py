"""The seed's energy model of the BH-SBA (seed 002 S-1 ... S-11) and its SBA / H-SBA limits.

Angles are the joint angle theta between the two spine links (0 = planar state I, +-theta_eq the
rest states). With the spine, the actuators' curvature and strain follow the seed's kinematics,
kappa = 2 tan(theta/2) / L and eps = 1 - theta / (2 tan(theta/2)) (S-2). Without it (SBA) the
actuator bends freely at uniform curvature kappa = theta / L and does not stretch. The spring's
extension is Delta x_I - L_1 (1 - cos(theta/2)) (S-2), i.e. anchors on the spine axis L_1 / 2 from
the joint. Energies in J, torques in N m, forces in N; T = dU/dtheta (S-9).
"""

from __future__ import annotations

import math

import numpy as np
from scipy import optimize

from softjump import validation
from softjump.bhsba import actuator_analytic
from softjump.bhsba.params import BhsbaParams


def curvature_per_m(p: BhsbaParams, theta_rad: float | np.ndarray) -> np.ndarray:
    """Actuator curvature: 2 tan(theta/2) / L on the spine (S-2), theta / L alone (SBA)."""
    theta = np.asarray(theta_rad, dtype=float)
    if not p.has_spine:
        return theta / p.length_m
    return 2.0 * np.tan(0.5 * theta) / p.length_m


def _dcurvature(p: BhsbaParams, theta: np.ndarray) -> np.ndarray:
    if not p.has_spine:
        return np.full_like(theta, 1.0 / p.length_m)
    return 1.0 / (p.length_m * np.cos(0.5 * theta) ** 2)


def strain(p: BhsbaParams, theta_rad: float | np.ndarray) -> np.ndarray:
    """Axial (compressive) strain of the actuator, 1 - theta / (2 tan(theta/2)) (S-2); 0 alone."""
    if not p.has_spine:
        return np.zeros_like(np.asarray(theta_rad, dtype=float))
    return actuator_analytic.spine_strain(theta_rad)


def _dstrain(p: BhsbaParams, theta_rad: np.ndarray) -> np.ndarray:
    if not p.has_spine:
        return np.zeros_like(np.asarray(theta_rad, dtype=float))
    return actuator_analytic.spine_strain_rate(theta_rad)


def actuator_energy_j(p: BhsbaParams, theta_rad: float | np.ndarray) -> np.ndarray:
    """U_actuator: n (EI kappa^2 L / 2 + E eps^2 V / 2), bending plus stretching (S-2, S-7)."""
    a = p.actuator
    kappa = curvature_per_m(p, theta_rad)
    eps = strain(p, theta_rad)
    per_actuator = 0.5 * a.bending_stiffness_n_m2 * kappa**2 * p.length_m + 0.5 * (
        a.axial_stiffness_n * eps**2 * p.length_m
    )  # E eps^2 V / 2 with V = A L, EA = E A
    return p.n_actuators * per_actuator


def actuator_torque_nm(p: BhsbaParams, theta_rad: float | np.ndarray) -> np.ndarray:
    """dU_actuator / dtheta (N m): the actuators' elastic torque resisting the bend."""
    a = p.actuator
    theta = np.asarray(theta_rad, dtype=float)
    bend = a.bending_stiffness_n_m2 * p.length_m * curvature_per_m(p, theta) * _dcurvature(p, theta)
    stretch = a.axial_stiffness_n * p.length_m * strain(p, theta) * _dstrain(p, theta)
    return p.n_actuators * (bend + stretch)


def spring_extension_m(p: BhsbaParams, theta_rad: float | np.ndarray) -> np.ndarray:
    """Delta x_I - L_1 (1 - cos(theta/2)) (S-2)."""
    theta = np.asarray(theta_rad, dtype=float)
    return p.pretension_m - p.anchor_distance_m * (1.0 - np.cos(0.5 * theta))


def spring_energy_j(p: BhsbaParams, theta_rad: float | np.ndarray) -> np.ndarray:
    """U_spring = k x^2 / 2 (S-2); zero without a spring."""
    if not p.has_spring:
        return np.zeros_like(np.asarray(theta_rad, dtype=float))
    return 0.5 * p.spring_stiffness_n_per_m * spring_extension_m(p, theta_rad) ** 2


def spring_torque_nm(p: BhsbaParams, theta_rad: float | np.ndarray) -> np.ndarray:
    """dU_spring / dtheta (N m): negative for theta > 0 (the spring drives the bend outward)."""
    theta = np.asarray(theta_rad, dtype=float)
    if not p.has_spring:
        return np.zeros_like(theta)
    return (
        -p.spring_stiffness_n_per_m
        * spring_extension_m(p, theta)
        * (0.5 * p.anchor_distance_m * np.sin(0.5 * theta))
    )


def total_energy_j(p: BhsbaParams, theta_rad: float | np.ndarray) -> np.ndarray:
    """U_total = U_actuator + U_spring (S-1, S-2)."""
    return actuator_energy_j(p, theta_rad) + spring_energy_j(p, theta_rad)


def joint_torque_nm(p: BhsbaParams, theta_rad: float | np.ndarray) -> np.ndarray:
    """T = dU/dtheta (S-9)."""
    return actuator_torque_nm(p, theta_rad) + spring_torque_nm(p, theta_rad)


def critical_pretension_m(p: BhsbaParams) -> float:
    """Smallest Delta x_I for which the planar state is unstable: U''(0) = 0.

    Near 0, U_actuator ~ n EI theta^2 / (2L) (the strain is O(theta^2), its energy O(theta^4)) and
    U_spring'' (0) = -k Delta x_I L_1 / 4, so Delta x_crit = 4 n EI / (k L_1 L).
    """
    return (
        4.0
        * p.n_actuators
        * p.bending_stiffness_n_m2
        / (p.spring_stiffness_n_per_m * p.anchor_distance_m * p.length_m)
    )


def is_bistable(p: BhsbaParams) -> bool:
    return p.has_spring and p.pretension_m > critical_pretension_m(p)


def require_bistable(p: BhsbaParams) -> None:
    """InputError (quoting the pretension and the threshold) unless the BH-SBA is bistable."""
    if not p.has_spring:
        raise validation.InputError(f"variant {p.variant!r} has no spring, so no bistability")
    crit = critical_pretension_m(p)
    if p.pretension_m <= crit:
        raise validation.InputError(
            f"pretension {p.pretension_m * 1e3:g} mm leaves no bistability: the planar state is "
            f"stable below Delta x_crit = 4 n EI / (k L_1 L) = {crit * 1e3:.3g} mm"
        )


def equilibrium_angle_rad(p: BhsbaParams) -> float:
    """theta_eq > 0 solving dU/dtheta = 0 (S-3), ignoring the stops; InputError if not bistable."""
    require_bistable(p)
    upper = math.pi - 1e-6
    if joint_torque_nm(p, upper) < 0.0:  # still falling at the fold: no interior minimum
        return upper
    low = 1e-4
    while joint_torque_nm(p, low) >= 0.0 and low < 0.5:  # pretension just above critical
        low *= 0.5
        if low < 1e-9:
            break
    return float(optimize.brentq(lambda t: float(joint_torque_nm(p, t)), low, upper, xtol=1e-12))


def rest_angle_rad(p: BhsbaParams) -> float:
    """The rest state II: theta_eq, or the stop theta_s if the spring would bend it further."""
    return min(equilibrium_angle_rad(p), p.stop_angle_rad)


def energy_barrier_j(p: BhsbaParams, theta_rest_rad: float | None = None) -> float:
    """Delta E = U_I - U_eq (S-4) = k a (2 Delta x_I - a) / 2 - U_actuator, a = L_1(1 - cos)."""
    theta = rest_angle_rad(p) if theta_rest_rad is None else theta_rest_rad
    a = p.anchor_distance_m * (1.0 - math.cos(0.5 * theta))
    spring_release = 0.5 * p.spring_stiffness_n_per_m * a * (2.0 * p.pretension_m - a)
    return float(spring_release - actuator_energy_j(p, theta))


def actuator_energy_at_stop_j(p: BhsbaParams) -> float:
    """U_actuator,II at the stop angle (S-7)."""
    return float(actuator_energy_j(p, p.stop_angle_rad))


def saves_energy(p: BhsbaParams) -> bool:
    """S-6: k {2 Delta x_I - L_1 (1 - cos(theta_s/2))} L_1 (1 - cos(theta_s/2)) / 2 < 2 U_act,II.

    Printed as in the seed (the factor 2 on the right is the seed's).
    """
    a = p.anchor_distance_m * (1.0 - math.cos(0.5 * p.stop_angle_rad))
    lhs = 0.5 * p.spring_stiffness_n_per_m * (2.0 * p.pretension_m - a) * a
    return lhs < 2.0 * actuator_energy_at_stop_j(p)


def blocking_force_n(p: BhsbaParams, theta_rad: float | np.ndarray) -> np.ndarray:
    """f_b = T / ((L/2) cos theta) (S-10), signed so it is positive when pushing outward (T < 0)."""
    theta = np.asarray(theta_rad, dtype=float)
    return -joint_torque_nm(p, theta) / (0.5 * p.length_m * np.cos(theta))


def rest_extension_m(p: BhsbaParams) -> float:
    """Delta x_II: spring extension at the stop (state II), Delta x_I - L_1 (1 - cos(theta_s/2))."""
    return float(spring_extension_m(p, p.stop_angle_rad))


def indentation_force_n(p: BhsbaParams, indentation_m: float | np.ndarray) -> np.ndarray:
    """F_indent(delta) of the bare linkage (S-8), spring extension held at Delta x_II."""
    delta = np.asarray(indentation_m, dtype=float)
    u = (-2.0 * delta + p.length_m * math.sin(p.stop_angle_rad)) / p.length_m
    num = (
        p.spring_stiffness_n_per_m
        * rest_extension_m(p)
        * p.anchor_distance_m
        * np.sin(0.5 * np.arcsin(u))
    )
    return num / (p.length_m * np.sqrt(1.0 - u**2))


def gripper_blocking_force_n(p: BhsbaParams, stretch_m: float | np.ndarray) -> np.ndarray:
    """S-11: f_b ~ k (Delta x_II + Delta x) sin(theta_s/2) / cos(theta_s) L_1 / L (stiff spring)."""
    dx = np.asarray(stretch_m, dtype=float)
    s = p.stop_angle_rad
    return (
        p.spring_stiffness_n_per_m
        * (rest_extension_m(p) + dx)
        * math.sin(0.5 * s)
        / math.cos(s)
        * p.anchor_distance_m
        / p.length_m
    )


def snap_torque_nm(p: BhsbaParams) -> float:
    """Quasi-static pressure torque that pushes the BH-SBA over the barrier from -theta_rest.

    The largest dU/dtheta on [-theta_rest, 0]: the torque must beat the stiffest point of the
    climb toward the planar state.
    """
    theta = np.linspace(-rest_angle_rad(p), 0.0, 4001)
    torque = joint_torque_nm(p, theta)
    i = int(np.argmax(torque))
    lo, hi = theta[max(i - 1, 0)], theta[min(i + 1, theta.size - 1)]
    res = optimize.minimize_scalar(
        lambda t: -float(joint_torque_nm(p, t)),
        bounds=(lo, hi),
        method="bounded",
        options={"xatol": 1e-10},
    )
    return float(max(-res.fun, torque[i]))


def pressure_for_torque_pa(p: BhsbaParams, torque_nm: float) -> float:
    """Pressure whose straight blocked torque (all n actuators' faces) is `torque_nm`."""
    a = p.actuator
    total = p.n_actuators * np.asarray(a.torque_grid_nm)
    if torque_nm > total[-1]:
        return math.inf
    return float(np.interp(torque_nm, total, a.pressure_grid_pa))


def lowest_climbing_pressure_pa(
    p: BhsbaParams, theta_rad: np.ndarray, need_nm: np.ndarray
) -> float:
    """Smallest pressure whose one-face torque T_p(p, theta) beats `need_nm` at every angle of
    `theta_rad` (bisection to 1 Pa; inf if the map's top pressure does not)."""

    def climbs(pressure_pa: float) -> bool:
        drive = np.array([float(p.face_torque_nm(pressure_pa, t)) for t in theta_rad])
        return bool(np.all(drive > need_nm))

    lo, hi = 0.0, p.actuator.max_pressure_pa
    if not climbs(hi):
        return math.inf
    while hi - lo > 1.0:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if climbs(mid) else (mid, hi)
    return hi


def snap_pressure_pa(p: BhsbaParams) -> float:
    """Smallest steady pressure that snaps the BH-SBA quasi-statically (inf beyond the map).

    One face pressurised, the other vented: the face's pressure torque at each angle of the
    climb from -theta_rest to the planar state, T_p(p, theta) (the calibrated map; it depends
    on the angle when the file has a torque_map), must exceed dU/dtheta there. Bisection on p.
    """
    a = p.actuator
    if not a.map_angles_rad:
        return pressure_for_torque_pa(p, snap_torque_nm(p))
    theta = np.linspace(-rest_angle_rad(p), 0.0, 241)
    return lowest_climbing_pressure_pa(p, theta, joint_torque_nm(p, theta))


def summary(p: BhsbaParams) -> dict:
    """The energy model's numbers for a spring variant (S-3, S-4, S-6), SI-suffixed; {} without one."""
    if not p.has_spring:
        return {}
    require_bistable(p)
    return {
        "equilibrium_angle_rad": equilibrium_angle_rad(p),
        "rest_angle_rad": rest_angle_rad(p),
        "energy_barrier_j": energy_barrier_j(p),
        "critical_pretension_m": critical_pretension_m(p),
        "quasi_static_snap_pressure_pa": snap_pressure_pa(p),
        "saves_energy_s6": saves_energy(p),
    }
