"""The seed's crawling gait (seed 001 §5.2), its simulation and its closed-form predictions.

Gait (seed §5.2, steps 1-6, a cycle of about 1 s): (1) vent the rear cup, vacuum the front;
(2) inflate 1+2: the body arches and the rear foot slides forward; (3) vacuum the rear, vent the
front; (4) deflate: the body extends and pushes the front foot forward; (5) repeat. (6) Steering
adds the side pair to step 2: (p, p (1 - s), 0, p s) for left (chambers 1 and 4), (p (1 - s), p,
p s, 0) for right (2 and 3), i.e. the seed's superposition of pair 1+2 at p (1 - s) and pair 1+4
at p s. With the front foot anchored the curved body swings the rear foot sideways; anchoring it
and straightening turns the heading toward the inflated side.

Closed form (`arch_step_length_m`): with the front foot anchored, arching both actuators by
theta_t (the analytic model's dual-chamber bend at p) brings the two cup pivots closer by twice
one actuator's horizontal shortening, which the gait turns into one step per cycle.
`loaded_step_length_m` solves the same hinge chain quasi-statically under the body's weight and
the sliding cup's friction, the loads that make the simulated step shorter than that.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from softjump import validation
from softjump.fourchamber import analytic
from softjump.fourchamber.crawler_drive import CrawlerDrive, line_pressures_pa
from softjump.fourchamber.crawler_model import LINES, compile_scene
from softjump.fourchamber.crawler_params import DEFAULT_CRAWLER, CrawlerParams
from softjump.fourchamber.params import DEFAULT, ActuatorParams


@dataclasses.dataclass(frozen=True)
class Gait:
    """The seed's crawling sequence as a function of time: action = (4 lines, 2 vacuums).

    `arch_pressure_pa`, `steer_fraction` and `vacuum_pa` left None are `params`' (its arch
    pressure is the fitted one by default, `crawler_params.crawler_params`).
    """

    params: CrawlerParams = DEFAULT_CRAWLER
    arch_pressure_pa: float | None = None
    steer: str | None = None
    steer_fraction: float | None = None
    vacuum_pa: float | None = None

    def __post_init__(self) -> None:
        for name, value in (
            ("arch_pressure_pa", self.params.arch_pressure_pa),
            ("steer_fraction", self.params.steer_fraction),
            ("vacuum_pa", self.params.max_vacuum_pa),
        ):
            if getattr(self, name) is None:
                object.__setattr__(self, name, value)
        line_pressures_pa(self.arch_pressure_pa, self.steer, self.steer_fraction)
        validation.pressure_pa(self.vacuum_pa, self.params.max_vacuum_pa, name="vacuum")

    def step_of(self, time_s: float) -> int:
        """Which of the seed's steps 1-4 is running at `time_s`."""
        phase = (time_s / self.params.cycle_s) % 1.0
        switch = self.params.switch_fraction
        if phase < switch:
            return 1
        if phase < 0.5:
            return 2
        if phase < 0.5 + switch:
            return 3
        return 4

    def action(self, time_s: float) -> np.ndarray:
        """Commands at `time_s` (Pa): lines 1-4, front vacuum, rear vacuum."""
        step = self.step_of(time_s)
        inflated = step in (2, 3)
        lines = (
            line_pressures_pa(self.arch_pressure_pa, self.steer, self.steer_fraction)
            if inflated
            else np.zeros(LINES)
        )
        front_anchored = step in (1, 2)
        # A vented cup keeps `vented_cup_residual_fraction` of the vacuum (partial release).
        vented = self.params.vented_cup_residual_fraction * self.vacuum_pa
        vacuum = [self.vacuum_pa, vented] if front_anchored else [vented, self.vacuum_pa]
        return np.concatenate([lines, vacuum])


def hub_heading_rad(data: mujoco.MjData, hub_id: int) -> float:
    """Yaw of the hub's forward axis in the floor plane (rad, counter-clockwise from +x)."""
    forward = data.xmat[hub_id].reshape(3, 3)[:, 0]
    return math.atan2(forward[1], forward[0])


@dataclasses.dataclass(frozen=True)
class GaitResult:
    """What `run_gait` measured, per cycle and on average (SI)."""

    cycles: int
    cycle_s: float
    arch_pressure_pa: float
    steer: str | None
    steer_fraction: float
    step_length_m: tuple[float, ...]  # hub advance per cycle along its heading
    heading_change_rad: tuple[float, ...]  # hub yaw change per cycle (+ = left)
    hub_xy_m: tuple[tuple[float, float], ...]  # hub position at each cycle boundary
    predicted_step_length_m: float  # closed form, `arch_step_length_m` (forward gait)
    loaded_step_length_m: float  # the same under weight and sliding friction (forward gait)
    predicted_bend_rad: float  # analytic dual-chamber bend at the felt arch pressure
    heading_bound_rad: float  # 2 x the analytic side-pair bend: cups that never slip (steering)

    def _steady(self, values: tuple[float, ...]) -> float:
        """Mean over the cycles after the first (which starts from the unbent home pose)."""
        return float(np.mean(values[1:] if len(values) > 1 else values))

    @property
    def mean_step_length_m(self) -> float:
        return self._steady(self.step_length_m)

    @property
    def speed_m_per_s(self) -> float:
        return self.mean_step_length_m / self.cycle_s

    @property
    def mean_heading_change_rad(self) -> float:
        return self._steady(self.heading_change_rad)

    def to_dict(self) -> dict:
        """SI-suffixed summary for the CLI's JSON."""
        displacement = np.subtract(self.hub_xy_m[-1], self.hub_xy_m[0])
        return {
            "cycles": self.cycles,
            "cycle_s": self.cycle_s,
            "arch_pressure_pa": self.arch_pressure_pa,
            "steer": self.steer or "none",
            "steer_fraction": self.steer_fraction if self.steer else 0.0,
            "speed_m_per_s": self.speed_m_per_s,
            "mean_step_length_m": self.mean_step_length_m,
            "means_over": "cycles 2..N (cycle 1 starts from the straight home pose)"
            if self.cycles > 1
            else "cycle 1",
            "mean_heading_change_per_cycle_rad": self.mean_heading_change_rad,
            "total_heading_change_rad": float(np.sum(self.heading_change_rad)),
            "net_displacement_m": float(np.hypot(*displacement)),
            **(
                {
                    "predicted_step_length_m": self.predicted_step_length_m,
                    "loaded_step_length_m": self.loaded_step_length_m,
                    "predicted_bend_rad": self.predicted_bend_rad,
                }
                if not self.steer
                else {"heading_change_bound_per_cycle_rad": self.heading_bound_rad}
            ),
            "step_length_per_cycle_m": list(self.step_length_m),
            "heading_change_per_cycle_rad": list(self.heading_change_rad),
            "hub_xy_per_cycle_m": [list(xy) for xy in self.hub_xy_m],
        }


def arch_step_length_m(
    bend_rad: float, actuator: ActuatorParams = DEFAULT, params: CrawlerParams = DEFAULT_CRAWLER
) -> float:
    """Closed form: how much closer the two cup pivots get when both actuators bend by bend_rad.

    The model's actuator is rigid from its base to the first hinge (connector + half a unit),
    then n hinges a pitch l apart, each turned by theta_t / n (seed 001 §3 assumption 4), then
    half a unit and the tip cap e, then the stem s (perpendicular, downward) to the cup pivot.
    The horizontal reach of one side is x(theta) = c + l/2 + l sum_{k=1}^{n-1} cos(k theta/n)
    + (l/2 + e) cos(theta) - s sin(theta); the step is 2 [x(0) - x(theta)]. theta > 0 bends
    the tips toward the floor; a sagging body (theta < 0) is allowed.
    """
    theta = validation.finite("bend angle", bend_rad, "rad")
    stem_m = params.stem_length_m
    n, pitch = actuator.n_units, actuator.unit_length_m
    unit = theta / n

    def reach(turn: float) -> float:
        inner = sum(math.cos(k * turn) for k in range(1, n))
        last = (0.5 * pitch + actuator.tip_length_m) * math.cos(n * turn)
        stem = stem_m * math.sin(n * turn)
        return actuator.connector_length_m + 0.5 * pitch + pitch * inner + last - stem

    return 2.0 * (reach(0.0) - reach(unit))


def predicted_step_length_m(
    arch_pressure_pa: float,
    actuator: ActuatorParams = DEFAULT,
    params: CrawlerParams = DEFAULT_CRAWLER,
    curves: analytic.UnitCurves | None = None,
    hysteresis: bool = True,
) -> tuple[float, float]:
    """(step length m, arch bend rad) the analytic model predicts for the forward gait.

    With hysteresis the chambers feel p - h at the end of inflation and h after deflation (the
    play operator of `softjump.pneumatics`), so the step is the difference of the two arches.
    """
    h = actuator.hysteresis_half_width_pa("dual") if hysteresis else 0.0
    high = max(arch_pressure_pa - h, 0.0)
    low = min(h, arch_pressure_pa)
    bend_high = analytic.bend_from_pressures([high, high, 0.0, 0.0], actuator, curves).angle_rad
    bend_low = analytic.bend_from_pressures([low, low, 0.0, 0.0], actuator, curves).angle_rad
    step = arch_step_length_m(bend_high, actuator, params) - arch_step_length_m(
        bend_low, actuator, params
    )
    return step, bend_high


def loaded_reach_m(
    bend_rad: float,
    mjmodel: mujoco.MjModel,
    gravity_m_per_s2: float,
    friction_n: float = 0.0,
    side: str = "front",
    iterations: int = 300,
) -> float:
    """Horizontal reach (m) of one actuator's cup pivot from its base, bent by bend_rad under
    the body's weight and a horizontal friction force at its cup: quasi-static hinge chain.

    Each of the n hinges carries the pressure moment K theta_t/n and a spring K (the finger's
    model), so q_j = theta_t/n + M_j/K, M_j the moment about hinge j of the distal weights
    (units, tip cap and stem, cup: masses and centres read from `mjmodel`), of the floor's
    reaction W/2 at the cup (symmetric body, level hub, free bellows pitch) and of `friction_n`
    (N, + pulling the cup outward, away from the hub) at the cup face. Fixed-point iteration;
    the geometry is that of `arch_step_length_m`, in the bending plane.
    """
    n = sum(1 for i in range(mjmodel.nbody) if mjmodel.body(i).name.startswith(f"{side}_unit_"))
    units = [mjmodel.body(f"{side}_unit_{j}") for j in range(n)]
    tip, cup = mjmodel.body(f"{side}_tip"), mjmodel.body(f"{side}_cup")
    stiffness = float(mjmodel.joint(f"{side}_bend_x_0").stiffness[0])
    face_depth = -float(mjmodel.site(f"{side}_cup_center").pos[2])  # cup face below the pivot
    g = gravity_m_per_s2
    weight = float(mjmodel.body_subtreemass[mjmodel.body("hub").id]) * g
    theta_u = validation.finite("bend angle", bend_rad, "rad") / n
    # In-plane local coordinates (down, along the axis) of each point, on the body after hinge j.
    pitch = [float(units[j + 1].pos[2]) for j in range(n - 1)]

    def layout(q):
        """(x, z) of the hinges and of the loads, z up, origin at the first hinge."""
        phi = np.cumsum(q)

        def move(origin, j, down, along):
            c, s = math.cos(phi[j]), math.sin(phi[j])
            return (origin[0] + along * c - down * s, origin[1] - along * s - down * c)

        hinges = [(0.0, 0.0)]
        for j in range(n - 1):
            hinges.append(move(hinges[-1], j, 0.0, pitch[j]))
        loads = [
            (move(hinges[j], j, b.ipos[1], b.ipos[2]), float(b.mass[0]) * g, j)
            for j, b in enumerate(units)
        ]
        tip_origin = move(hinges[-1], n - 1, 0.0, float(tip.pos[2]))
        loads.append((move(tip_origin, n - 1, tip.ipos[1], tip.ipos[2]), float(tip.mass[0]) * g, n))
        pivot = move(tip_origin, n - 1, float(cup.pos[1]), float(cup.pos[2]))
        return hinges, loads, pivot

    q = np.full(n, theta_u)
    for _ in range(iterations):
        hinges, loads, pivot = layout(q)
        moments = np.zeros(n)
        for j, (xj, zj) in enumerate(hinges):
            m_j = sum(w * (x - xj) for (x, _z), w, k in loads if k >= j)
            m_j += (float(cup.mass[0]) * g - 0.5 * weight) * (pivot[0] - xj)
            m_j -= friction_n * (zj - (pivot[1] - face_depth))
            moments[j] = m_j
        q = 0.5 * q + 0.5 * (theta_u + moments / stiffness)
    return layout(q)[2][0] + float(units[0].pos[2])


def loaded_step_length_m(
    arch_pressure_pa: float,
    gravity_scale: float = 1.0,
    actuator: ActuatorParams = DEFAULT,
    params: CrawlerParams = DEFAULT_CRAWLER,
    hysteresis: bool = True,
    friction: bool = True,
) -> float:
    """Forward-gait step (m) of the analytic bend under load (`loaded_reach_m`).

    Loads: the body's weight, and the sliding cup's friction mu W/2 (`params.friction`): at the
    end of step 2 the rear cup has slid toward the hub, its friction pulls it outward (and the
    anchored front cup holds the same); at the end of step 4 the front cup has slid outward,
    its friction pushes it inward. The step is twice the change of one side's reach.
    """
    h = actuator.hysteresis_half_width_pa("dual") if hysteresis else 0.0
    high = max(arch_pressure_pa - h, 0.0)
    low = min(h, arch_pressure_pa)
    mjmodel = compile_scene(params)
    g = float(-mjmodel.opt.gravity[2]) * validation.non_negative("gravity_scale", gravity_scale)
    weight = float(mjmodel.body_subtreemass[mjmodel.body("hub").id]) * g
    slide = params.vented_cup_friction * 0.5 * weight if friction else 0.0  # the released cup
    reach = {}
    for name, pressure, pull in (("high", high, slide), ("low", low, -slide)):
        bend = analytic.bend_from_pressures([pressure, pressure, 0.0, 0.0], actuator).angle_rad
        reach[name] = loaded_reach_m(bend, mjmodel, g, pull)
    return 2.0 * (reach["low"] - reach["high"])


def run_gait(
    cycles: int = 10,
    steer: str | None = None,
    arch_pressure_pa: float | None = None,
    steer_fraction: float | None = None,
    params: CrawlerParams = DEFAULT_CRAWLER,
    actuator: ActuatorParams = DEFAULT,
    dynamics: bool = True,
    hysteresis: bool = True,
    gravity_scale: float = 1.0,
    vacuum_pa: float | None = None,
) -> GaitResult:
    """Simulate the seed's gait for `cycles` cycles on a flat floor and measure it.

    `gravity_scale` scales g: the body's weight is the gait's main load (tests use 0.1 to
    compare with the unloaded closed form). `vacuum_pa` is the cups' vacuum (default: max).
    """
    if (
        isinstance(cycles, bool)
        or not isinstance(cycles, (int, np.integer))
        or not (1 <= cycles <= 1000)
    ):
        raise validation.InputError(f"cycles must be an integer in [1, 1000], got {cycles!r}")
    gait = Gait(
        params=params,
        arch_pressure_pa=params.arch_pressure_pa if arch_pressure_pa is None else arch_pressure_pa,
        steer=steer,
        steer_fraction=params.steer_fraction if steer_fraction is None else steer_fraction,
        vacuum_pa=params.max_vacuum_pa if vacuum_pa is None else vacuum_pa,
    )
    mjmodel = compile_scene(params)
    mjmodel.opt.gravity[:] *= validation.non_negative("gravity_scale", gravity_scale)
    data = mujoco.MjData(mjmodel)
    mujoco.mj_resetDataKeyframe(mjmodel, data, mjmodel.key("home").id)
    mujoco.mj_forward(mjmodel, data)
    drive = CrawlerDrive(mjmodel, params, actuator, dynamics=dynamics, hysteresis=hysteresis)
    hub = mjmodel.body("hub").id
    n_sub = max(1, round(params.control_timestep_s / mjmodel.opt.timestep))
    dt_control = n_sub * mjmodel.opt.timestep
    per_cycle = round(params.cycle_s / dt_control)
    xy = [tuple(float(v) for v in data.xpos[hub][:2])]
    headings = [hub_heading_rad(data, hub)]
    for k in range(cycles * per_cycle):
        drive.step(gait.action(k * dt_control), dt_control, data)
        mujoco.mj_step(mjmodel, data, nstep=n_sub)
        if (k + 1) % per_cycle == 0:
            xy.append(tuple(float(v) for v in data.xpos[hub][:2]))
            headings.append(hub_heading_rad(data, hub))
    steps, turns = [], []
    for i in range(cycles):
        turn = math.remainder(headings[i + 1] - headings[i], 2.0 * math.pi)
        mid = headings[i] + 0.5 * turn
        delta = np.subtract(xy[i + 1], xy[i])
        steps.append(float(delta[0] * math.cos(mid) + delta[1] * math.sin(mid)))
        turns.append(float(turn))
    predicted, bend = predicted_step_length_m(
        gait.arch_pressure_pa, actuator, params, hysteresis=hysteresis
    )
    loaded = loaded_step_length_m(
        gait.arch_pressure_pa, gravity_scale, actuator, params, hysteresis=hysteresis
    )
    side = line_pressures_pa(gait.arch_pressure_pa, "left", gait.steer_fraction)[3]
    side_bend = analytic.bend_from_pressures([side, 0.0, 0.0, side], actuator).angle_rad
    return GaitResult(
        cycles=int(cycles),
        cycle_s=params.cycle_s,
        arch_pressure_pa=gait.arch_pressure_pa,
        steer=steer,
        steer_fraction=gait.steer_fraction,
        step_length_m=tuple(steps),
        heading_change_rad=tuple(turns),
        hub_xy_m=tuple(xy),
        predicted_step_length_m=predicted,
        loaded_step_length_m=loaded,
        predicted_bend_rad=bend,
        heading_bound_rad=2.0 * side_bend,
    )
