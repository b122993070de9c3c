"""The four-chamber finger's mechanics and pressure drive: calibrated hinges, tip-axis geometry.

The MJCF it drives is built in `finger_model`: a chain of n units with two bending hinges each.

Mechanics (seed 001 §3 assumption 4: every unit bends by the same central angle):
- A unit is a rigid segment with two orthogonal hinges at its centre (`bend_x_i`, `bend_y_i`),
  a piecewise-constant-curvature discretisation of the bent actuator; a linear hinge spring of
  stiffness K per unit. The chamber pressures enter as one bending moment per unit, applied to
  every unit through two fixed tendons (`bend_x`, `bend_y`, coefficient 1 on each unit's hinge)
  driven by motors whose control is that moment in N m.
- `chamber_controls(pressures_pa, mechanics)` maps (p1..p4) to the two motor controls through
  the seed's superposition (`analytic.bend_from_pressures`, on the calibrated unit curves):
  tau = K (a, b) with (a, b) the hinge angles whose 7-fold chain puts the tip axis at the
  model's (phi, theta_t) (`hinge_angles_for_bend` corrects the two-hinge twist, second order in
  theta_u), so a free, weightless finger settles exactly there.
- K is the dual-chamber secant at maximum pressure, K = p_max S_dual / theta_u,dual(p_max): the
  held-straight (blocked) moment at p_max is then the balance's p_max S_dual (seed §3.1).
  A file with moment-angle curves (the 3D `unit_fem3d.json`) gives K(p) from them instead
  (`unit_moment_angle`): the hinges resist an external moment as the curves say.

The finger grows along its base frame's +z; phi is measured in that frame's x-y plane from +x
(chamber 1 alone bends toward +x+y, chambers 1 and 2 toward +y).
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from softjump import calibration as calibration_files
from softjump.fourchamber import analytic, unit_analytic, unit_moment_angle
from softjump.fourchamber.params import DEFAULT, ActuatorParams

ROBOT = "fourchamber"


@dataclasses.dataclass(frozen=True)
class FingerMechanics:
    """What the MuJoCo finger needs from the calibration: curves and the unit hinge stiffness."""

    curves: analytic.UnitCurves
    stiffness_nm_per_rad: float
    max_moment_nm: float
    source: str
    # Secant stiffness tables K(p) = blocked moment / unit angle per mode (N m/rad), on
    # `curves.pressure_pa`; used by `FingerDrive` (pressure-dependent hinge stiffness).
    secant_single_nm_per_rad: tuple[float, ...] = ()
    secant_dual_nm_per_rad: tuple[float, ...] = ()
    # Where the tables come from: "secant" (blocked moment / free angle of the pressure curves)
    # or "moment_angle" (the file's moment-angle curves, `unit_moment_angle`).
    stiffness_source: str = "secant"
    moment_angle: tuple[unit_moment_angle.MomentAngleCurve, ...] = ()

    def secant_stiffness_nm_per_rad(self, pressures_pa: np.ndarray) -> float:
        """Hinge stiffness for chamber pressures: each superposition term's secant K(p) =
        p S / theta_u(p), weighted by the term's bend; the dual limit at zero pressure."""
        grid = self.curves.pressure_pa
        total_k, total_w = 0.0, 0.0
        for term in analytic._peel(pressures_pa):
            dual = len(term.chambers) == 2
            table = self.secant_dual_nm_per_rad if dual else self.secant_single_nm_per_rad
            weight = self.curves.angle_rad("dual" if dual else "single", term.pressure_pa)
            total_k += weight * float(np.interp(term.pressure_pa, grid, table))
            total_w += weight
        return total_k / total_w if total_w > 0.0 else self.secant_dual_nm_per_rad[0]

    @classmethod
    def load(cls, params: ActuatorParams = DEFAULT, calibration=None) -> FingerMechanics:
        """From a `fourchamber/unit` calibration (default: the committed file)."""
        cal = calibration or calibration_files.load(
            ROBOT,
            "unit",
            required=unit_analytic.REQUIRED,
            required_curves=unit_analytic.REQUIRED_CURVES,
        )
        calibration_files.require_curves(cal, unit_analytic.REQUIRED_CURVES)
        # An analytic file for another section than this finger's is recomputed for this one
        # (the moment balance is closed form), so every ActuatorParams section field acts.
        if cal.source == "analytic" and not unit_analytic.same_section(
            cal.inputs, params.section()
        ):
            cal = unit_analytic.in_memory(params.section())
        # The file's curves are one unit's; they hold for this finger only if it was computed
        # for the same unit count and covers the finger's pressure range.
        if cal.values.get("n_units", params.n_units) != params.n_units:
            raise calibration_files.CalibrationError(
                f"{cal.path or cal.name}: computed for n_units = {cal.values['n_units']!r}, the "
                f"finger has {params.n_units!r}"
            )
        if cal.values.get("max_pressure_pa", params.max_pressure_pa) < params.max_pressure_pa:
            raise calibration_files.CalibrationError(
                f"{cal.path or cal.name}: max_pressure_pa {cal.values['max_pressure_pa']!r} is "
                f"below the finger's {params.max_pressure_pa!r} Pa"
            )
        curves = analytic.UnitCurves.from_calibration(cal, params.n_units)
        dual = cal.curves["dual_chamber"]
        blocked = float(
            np.interp(params.max_pressure_pa, dual["pressure_pa"], dual["blocked_moment_nm"])
        )
        theta_u = float(
            np.interp(params.max_pressure_pa, dual["pressure_pa"], dual["unit_angle_rad"])
        )
        stiffness = blocked / theta_u
        secants = []
        for name in ("single_chamber", "dual_chamber"):
            table = cal.curves[name]
            p = np.asarray(table["pressure_pa"])
            ratio = np.divide(
                np.asarray(table["blocked_moment_nm"]), np.asarray(table["unit_angle_rad"]),
                out=np.full(p.shape, np.nan), where=p > 0,
            )  # fmt: skip
            ratio[~np.isfinite(ratio)] = ratio[np.isfinite(ratio)][0]  # p = 0: first point's
            secants.append(tuple(np.interp(curves.pressure_pa, p, ratio)))
        source = "secant"
        moment_angle = unit_moment_angle.curves_of(cal)
        if moment_angle:  # a file with moment-angle curves: the hinges resist as they say
            grid = np.asarray(curves.pressure_pa)
            dual, single = unit_moment_angle.stiffness_table_nm_per_rad(
                grid, secants[1], secants[0], moment_angle,
                lambda p: curves.angle_rad("dual", p) / params.n_units,
            )  # fmt: skip
            secants = [tuple(single.tolist()), tuple(dual.tolist())]
            stiffness = float(np.interp(params.max_pressure_pa, grid, dual))
            source = "moment_angle"
        return cls(
            curves=curves,
            stiffness_nm_per_rad=stiffness,
            # The largest unit moment, p_max S_dual (with the secant K it is also the held-straight
            # moment at p_max, the largest of any pressures).
            max_moment_nm=stiffness * curves.max_angle_rad("dual") / params.n_units,
            source=cal.source,
            secant_single_nm_per_rad=secants[0],
            secant_dual_nm_per_rad=secants[1],
            stiffness_source=source,
            moment_angle=moment_angle,
        )


def unit_calibration(unit: str):
    """The `fourchamber` unit calibration named `unit` ("unit", "unit_fem", "unit_fem3d")."""
    if not isinstance(unit, str):
        raise calibration_files.CalibrationError(f"unit must be a calibration name, got {unit!r}")
    return calibration_files.load(
        ROBOT, unit, required=unit_analytic.REQUIRED, required_curves=unit_analytic.REQUIRED_CURVES
    )


def mechanics_for(unit: str | None, params: ActuatorParams = DEFAULT) -> FingerMechanics:
    """The finger mechanics of unit calibration `unit` (None: the default, `unit.json`)."""
    return FingerMechanics.load(params, None if unit is None else unit_calibration(unit))


@dataclasses.dataclass(frozen=True)
class FingerHandles:
    """Names of one finger's MuJoCo elements (all prefixed)."""

    prefix: str
    base_body: str
    unit_bodies: tuple[str, ...]
    tip_body: str
    joints_x: tuple[str, ...]
    joints_y: tuple[str, ...]
    tendons: tuple[str, str]
    actuators: tuple[str, str]
    tip_site: str
    tip_geom: str

    @property
    def joints(self) -> tuple[str, ...]:
        return tuple(j for pair in zip(self.joints_x, self.joints_y, strict=True) for j in pair)


def chamber_controls(
    pressures_pa, mechanics: FingerMechanics, params: ActuatorParams = DEFAULT
) -> np.ndarray:
    """Motor controls (tau_x, tau_y) in N m per unit for chamber pressures (p1..p4) in Pa.

    tau = K (a, b), where (a, b) are the hinge angles whose n-fold chain puts the tip axis at the
    model's (phi, theta_t) (`hinge_angles_for_bend`): a weightless free finger settles there.
    """
    bend = analytic.bend_from_pressures(pressures_pa, params, mechanics.curves)
    return mechanics.stiffness_nm_per_rad * hinge_angles_for_bend(bend, params.n_units)


class FingerDrive:
    """Writes one finger's pressures into MuJoCo: motor controls and the hinge stiffness.

    With `variable_stiffness` the hinge springs take the secant K(p) = p S / theta_u(p) of the
    current pressures (`FingerMechanics.secant_stiffness_nm_per_rad`) and the motors K (a, b):
    the free bend is the model's as before, and the held-straight moment is the balance's p S
    at every pressure and in both modes (a fixed K gives it only at 100 kPa, two chambers).
    Without it this is `chamber_controls` with the MJCF's fixed K.
    """

    def __init__(
        self,
        mjmodel: mujoco.MjModel,
        handles: FingerHandles,
        mechanics: FingerMechanics,
        params: ActuatorParams = DEFAULT,
        variable_stiffness: bool = True,
    ):
        self.mechanics, self.params = mechanics, params
        self.variable_stiffness = variable_stiffness
        self._actuators = [mjmodel.actuator(name).id for name in handles.actuators]
        self._joints = np.array([mjmodel.joint(j).id for j in handles.joints])
        self._last = np.full(4, np.nan)

    def reset(self) -> None:
        self._last = np.full(4, np.nan)

    def apply(self, mjmodel: mujoco.MjModel, data: mujoco.MjData, pressures_pa: np.ndarray) -> None:
        """Set this finger's controls (and stiffness) for checked chamber pressures (Pa)."""
        if np.array_equal(pressures_pa, self._last):  # settled lines: nothing changes
            return
        self._last = np.array(pressures_pa, dtype=float)
        bend = analytic.bend_of_checked(self._last, self.mechanics.curves)
        q = hinge_angles_for_bend(bend, self.params.n_units)
        k = self.mechanics.stiffness_nm_per_rad
        if self.variable_stiffness:
            k = self.mechanics.secant_stiffness_nm_per_rad(self._last)
            mjmodel.jnt_stiffness[self._joints] = k
        data.ctrl[self._actuators] = k * q


def tip_axis(hinge_angles_rad, n_units: int) -> np.ndarray:
    """Tip axis in the base frame of n units each turned by R_x(a) R_y(b) (MuJoCo joint order).

    One unit is the quaternion q = q_x(a) q_y(b); n units are q^n, the same axis turned n times.
    """
    a, b = float(hinge_angles_rad[0]), float(hinge_angles_rad[1])
    ca, sa, cb, sb = math.cos(a / 2), math.sin(a / 2), math.cos(b / 2), math.sin(b / 2)
    w, x, y, z = ca * cb, sa * cb, ca * sb, sa * sb  # q_x(a) * q_y(b)
    norm_v = math.sqrt(x * x + y * y + z * z)
    if norm_v < 1e-15:
        return np.array([0.0, 0.0, 1.0])
    half = n_units * math.atan2(norm_v, w)
    s = math.sin(half) / norm_v
    w, x, y, z = math.cos(half), x * s, y * s, z * s
    # Third column of the rotation matrix of (w, x, y, z).
    return np.array([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])


def hinge_angles_for_bend(bend: analytic.Bend, n_units: int) -> np.ndarray:
    """Per-unit hinge angles (a, b) whose chain bends the tip axis to (phi, theta_t).

    A bend toward phi is a rotation about (-sin phi, cos phi, 0); split evenly over n units that
    is (a, b) = theta_u (-sin phi, cos phi) to first order. Two hinges in series add a small
    twist (second order in theta_u), so a few Newton steps correct (a, b) on the tip axis.
    """
    phi, theta = bend.direction_rad, bend.angle_rad
    target = np.array([math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi)])
    q = theta / n_units * np.array([-math.sin(phi), math.cos(phi)])
    if theta == 0.0:
        return q
    # Newton on the tip axis' (x, y); the Jacobian is refreshed once, then reused (chord method).
    jac = None
    for _ in range(8):
        axis = tip_axis(q, n_units)[:2]
        residual = axis - target
        if np.max(np.abs(residual)) < 1e-10:
            break
        if jac is None:
            eps = 1e-7
            jac = np.column_stack(
                [(tip_axis(q + eps * e, n_units)[:2] - axis) / eps for e in np.eye(2)]
            )
        q = q - solve_2x2(jac, residual)
    return q


def solve_2x2(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """x with a x = b: LU with partial pivoting, the operations of LAPACK's dgesv (OpenBLAS)
    written out, so numpy's `linalg.solve` on this machine and the C drive give the same bits."""
    a00, a01, a10, a11 = float(a[0, 0]), float(a[0, 1]), float(a[1, 0]), float(a[1, 1])
    b0, b1 = float(b[0]), float(b[1])
    if abs(a10) > abs(a00):  # the pivot: the first largest |a_i0|
        a00, a01, a10, a11, b0, b1 = a10, a11, a00, a01, b1, b0
    low = a10 * (1.0 / a00)
    x1 = (b1 - low * b0) / (a11 - low * a01)
    return np.array([(b0 - a01 * x1) / a00, x1])


def bend_of(model: mujoco.MjModel, data: mujoco.MjData, handles: FingerHandles) -> analytic.Bend:
    """The finger's (phi, theta_t) in simulation: the tip frame's axis in the base frame."""
    base = data.xmat[model.body(handles.base_body).id].reshape(3, 3)
    tip = data.site_xmat[model.site(handles.tip_site).id].reshape(3, 3)
    axis = base.T @ tip[:, 2]
    angle = math.acos(max(-1.0, min(1.0, axis[2])))
    direction = math.atan2(axis[1], axis[0]) if angle > 1e-9 else 0.0
    return analytic.Bend(direction_rad=direction, angle_rad=angle)
