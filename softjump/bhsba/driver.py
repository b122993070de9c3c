"""The BH-SBA's joint driver: what MuJoCo cannot do natively, once per supply step (1 ms).

`SpineDriver` writes the actuators' elastic torque dU_actuator/dtheta (seed 002 S-2's bending +
stretching, nonlinear in theta), a Kelvin-Voigt damping torque tau_r * d2U/dtheta2 * omega
(tau_r from the loss factor), and the pressure torque of the two faces from the calibrated map
T_p(p, theta), with each face's pressure from its air mass (`softjump.pneumatics.
isothermal_fill_step`: tube + chambers whose volume follows the bend by virtual work, fed
through the supply's flow limit). The spring and the stops are MuJoCo's own (tendon, joint
limit). Between supply steps the torques are held, linearised, as MuJoCo's joint spring and
damper (`SpineDriver`; `per_step=True` evaluates them in Python every physics step instead).
The experiments that use it are `softjump.bhsba.swing`, `crawl`, `swim`.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from softjump import validation
from softjump.bhsba import hinge_maps
from softjump.bhsba.params import ORIFICE_REFERENCE_DROP_PA, BhsbaParams


class SpineDriver:
    """Elastic, damping and pressure torques of every spine joint of a compiled rig.

    Each joint has two faces: face "pos" bends toward +theta, face "neg" toward -theta. Pressure
    commands are ordered (joint0_pos, joint0_neg, joint1_pos, ...). The supply is advanced every
    `SUPPLY_INTERVAL_S` (the first-order lag's target, reached through the capped air flow at
    the faces' volumes then), the elastic torque every physics step.
    """

    SUPPLY_INTERVAL_S = 1.0e-3  # s: 0.26 kPa steps of the 76 ms 20 kPa fill; 0.2 ms: < 0.6 %
    PER_STEP = False  # the default mode of new drivers (True: the per-step reference)
    NATIVE = True  # per-step mode in C where it can be built (`native`); False: Python

    def __init__(
        self,
        m: mujoco.MjModel,
        joints: dict[str, BhsbaParams],
        motors: dict[str, str],
        per_step: bool | None = None,
    ):
        """`per_step`: evaluate the elastic and pressure torques before every physics step (the
        reference; in C where `native`, bit for bit the Python `apply`). Otherwise (the default, at raw MuJoCo speed) they are linearised
        about the joint angle at every supply step and held as MuJoCo's own joint spring,
        damper and constant torques until the next: the hold's error is second order in the
        ~1 ms swing of the angle (tests/test_bhsba_driver_hold.py bounds it). None: PER_STEP."""
        self.per_step = self.PER_STEP if per_step is None else per_step
        self.jnt = [int(m.joint(name).id) for name in joints]
        self.params = list(joints.values())
        self.dof = [int(m.joint(name).dofadr[0]) for name in joints]
        self.qpos = [int(m.joint(name).qposadr[0]) for name in joints]
        self.ctrl = [int(m.actuator(motors[name]).id) for name in joints]
        self.torque = [hinge_maps.ScalarTorque(p) for p in self.params]
        self.face_torque = [hinge_maps.FaceTorque(p) for p in self.params]
        self.face_volume = [hinge_maps.FaceVolume(p) for p in self.params]
        # An angle-independent map changes the pressure torque only when the supply steps.
        self._angle_dependent = any(face.angles for face in self.face_torque)
        self.tau_r = [p.retardation_time_s for p in self.params]
        p0 = self.params[0]
        self.supply_params = p0.supply()
        self.flow_m3_per_s = p0.supply_flow_m3_per_s
        self.orifice = p0.supply_model == "orifice"
        self.atmospheric_pressure_pa = p0.atmospheric_pressure_pa
        # Each face's air: tube + chambers; the chambers' volume follows the bend
        # (`BhsbaParams.face_volume_change_m3`, the map's virtual work).
        self.base_volume_m3 = np.repeat(
            [p.dead_volume_m3 + p.chamber_volume_m3 for p in self.params], 2
        )
        self._base_volume = [float(v) for v in self.base_volume_m3]
        self.pressure_pa = np.zeros(2 * len(self.params))
        self._volume_m3: list[float] | None = None
        self._checked: tuple | None = None  # the last command that passed check_command
        self._held_on: mujoco.MjModel | None = None  # the model holding our springs, if any
        self._views_of: tuple | None = None  # (m, d, their arrays) for `_hold`
        self._compiled = [  # each joint's own (stiffness, spring reference, damping)
            (float(m.jnt_stiffness[j]), float(m.qpos_spring[q]), float(m.dof_damping[v]))
            for j, q, v in zip(self.jnt, self.qpos, self.dof, strict=True)
        ]
        self.max_pressure_pa = self.params[0].actuator.max_pressure_pa
        self._bend = [0.0] * len(self.params)
        self._theta = [0.0] * len(self.params)
        self._until_supply_s = 0.0
        # Optional hook f(m, d) run before every mj_step (the crawler's DirectionalFeet).
        self.before_physics_step = None
        # Per-step mode: run `apply` and a DirectionalFeet hook in C (softjump.bhsba.native,
        # bit-identical) where a kernel can be built; False keeps the Python reference.
        self.native = self.NATIVE
        self._kernel_for: tuple | None = None  # (m, d, hook's pads, kernel or None)

    def reset(self, pressure_pa: np.ndarray | float = 0.0) -> None:
        if self.per_step and self._held_on is not None:  # switched from holding: MuJoCo's
            self.release(self._held_on)  # springs would count the torques twice
        self.pressure_pa[:] = pressure_pa
        self._volume_m3 = None  # taken at the next supply step, at the joints' angles then
        self._until_supply_s = 0.0
        self._update_bend()

    def pressures_pa(self) -> np.ndarray:
        return self.pressure_pa.copy()

    def face_volumes_m3(self, d: mujoco.MjData) -> np.ndarray:
        """Air volume of every face at the joints' current angles (m^3)."""
        return np.asarray(self._face_volumes(d), dtype=float)

    def _face_volumes(self, d: mujoco.MjData) -> list[float]:
        out = []
        base = self._base_volume
        qpos = d.qpos
        for i, (volume, adr) in enumerate(zip(self.face_volume, self.qpos, strict=True)):
            theta = float(qpos[adr])
            out += [base[2 * i] + volume(theta), base[2 * i + 1] + volume(-theta)]
        return out

    def _supply_step(self, d: mujoco.MjData, command: np.ndarray, dt_s: float) -> None:
        """Isothermal air mass in each face, fed toward the first-order lag's target.

        `pneumatics.isothermal_fill_step` written out on Python floats (the same operations in
        the same order: the same numbers), as it runs every supply step."""
        volume = self._face_volumes(d)
        old = volume if self._volume_m3 is None else self._volume_m3
        tau = self.supply_params.time_constant_s
        decay = math.exp(-dt_s / tau) if tau != 0.0 else 0.0
        p0, flow_max = self.atmospheric_pressure_pa, self.flow_m3_per_s
        if not (min(old) > 0.0 and min(volume) > 0.0):
            raise validation.InputError(f"gas volumes must be > 0 m^3, got {old!r} -> {volume!r}")
        felt = self.pressure_pa
        for j, (u, v_old, v_new) in enumerate(zip(command.tolist(), old, volume, strict=True)):
            p = float(felt[j])
            target = u if tau == 0.0 else u + (p - u) * decay
            if math.isinf(flow_max):
                felt[j] = target
                continue
            limit = flow_max
            if self.orifice:  # Q sqrt(dp / 30 kPa), dp across the valve
                limit = flow_max * math.sqrt(max(abs(u - p), 1.0) / ORIFICE_REFERENCE_DROP_PA)
            held = (p + p0) * v_old / p0
            wanted = (target + p0) * v_new / p0
            flow = min(max((wanted - held) / dt_s, -limit), limit)
            felt[j] = (held + flow * dt_s) * p0 / v_new - p0
        self._volume_m3 = volume

    def check_command(self, command_pa: np.ndarray) -> np.ndarray:
        key = tuple(command_pa) if isinstance(command_pa, np.ndarray) else None
        if key is not None and key == self._checked:  # the same command as the last step
            return command_pa
        command = np.asarray(command_pa, dtype=float)
        if (
            np.any(~np.isfinite(command))
            or np.any(command < 0.0)
            or np.any(command > self.max_pressure_pa)
        ):
            raise validation.InputError(
                f"pressure commands must be in [0, {self.max_pressure_pa:g}] Pa, got {command!r}"
            )
        self._checked = key
        return command

    def elastic_torque_nm(self, i: int, theta: float, omega: float) -> float:
        """Actuator elasticity plus Kelvin-Voigt damping at joint i (N m, resisting)."""
        torque, stiffness = self.torque[i].torque_and_stiffness(theta)
        return torque + self.tau_r[i] * stiffness * omega

    def bend_torque_nm(self, i: int) -> float:
        """Pressure torque at joint i from the two faces' felt pressures (N m)."""
        return self._bend[i]

    def _update_bend(self) -> None:
        """Both faces' pressure torques at the joints' angles: the "neg" face is the mirror
        image of the "pos" one, T_neg(p, theta) = T_pos(p, -theta) acting toward -theta."""
        felt = self.pressure_pa
        for i, face in enumerate(self.face_torque):
            theta = self._theta[i]
            self._bend[i] = face(float(felt[2 * i]), theta) - face(float(felt[2 * i + 1]), -theta)

    def apply(self, d: mujoco.MjData) -> None:
        """Write the pressure torque to the bend motors and the elastic torque to qfrc_applied."""
        self._theta = [float(d.qpos[adr]) for adr in self.qpos]
        if self._angle_dependent:
            self._update_bend()
        for i, (dof, adr, ctrl) in enumerate(zip(self.dof, self.qpos, self.ctrl, strict=True)):
            d.ctrl[ctrl] = self._bend[i]
            d.qfrc_applied[dof] = -self.elastic_torque_nm(i, float(d.qpos[adr]), float(d.qvel[dof]))

    def _hold(self, m: mujoco.MjModel, d: mujoco.MjData) -> None:
        """Linearise every joint's torques about its angle now and hand them to MuJoCo until
        the next supply step: pressure torque T_p(theta0) on the bend motor, -dU/dtheta(theta0)
        in qfrc_applied, the joint spring K = d2U/dtheta2 - dT_p/dtheta about theta0 and the
        Kelvin-Voigt damper tau_r d2U/dtheta2 as the joint's damping."""
        felt = self.pressure_pa
        qpos, qvel, ctrls, applied, stiff, spring, damping = self._views(m, d)
        for i, face in enumerate(self.face_torque):
            dof, adr, ctrl = self.dof[i], self.qpos[i], self.ctrl[i]
            # About the angle halfway through the hold at the present speed: the linear
            # terms' error over the hold is then a quarter of what it is about its start.
            theta = float(qpos[adr]) + 0.5 * self.SUPPLY_INTERVAL_S * float(qvel[dof])
            p_pos, p_neg = float(felt[2 * i]), float(felt[2 * i + 1])
            t_pos, s_pos = face.value_and_slope(p_pos, theta)
            t_neg, s_neg = face.value_and_slope(p_neg, -theta)
            bend, slope = t_pos - t_neg, s_pos + s_neg  # the neg face mirrored: T_pos(p, -theta)
            torque, stiffness = self.torque[i].torque_and_stiffness(theta)
            self._bend[i] = bend
            ctrls[ctrl] = bend
            applied[dof] = -torque
            # Added to the joint's own spring and damper, if its MJCF has any.
            k0, ref0, b0 = self._compiled[i]
            k = stiffness - slope
            stiff[self.jnt[i]] = k0 + k
            spring[adr] = (k0 * ref0 + k * theta) / (k0 + k) if k0 + k != 0.0 else theta
            damping[dof] = b0 + self.tau_r[i] * stiffness
        self._held_on = m

    def _views(self, m: mujoco.MjModel, d: mujoco.MjData) -> tuple:
        """The arrays the hold reads and writes, fetched once per (model, data): each
        attribute access builds a new numpy view, which costs more than the arithmetic."""
        if self._views_of is None or self._views_of[0] is not m or self._views_of[1] is not d:
            views = (d.qpos, d.qvel, d.ctrl, d.qfrc_applied)
            views += (m.jnt_stiffness, m.qpos_spring, m.dof_damping)
            self._views_of = (m, d, views)
        return self._views_of[2]

    def _native_kernel(self, m: mujoco.MjModel, d: mujoco.MjData):
        hook = self.before_physics_step
        owner = getattr(hook, "__self__", hook)
        cached = self._kernel_for
        if cached is None or cached[0] is not m or cached[1] is not d or cached[2] is not owner:
            from softjump.bhsba import native

            self._kernel_for = (m, d, owner, native.kernel(self, hook, m, d))
        return self._kernel_for[3]

    def release(self, m: mujoco.MjModel) -> None:
        """Give the joints back their own springs and dampers (the model as compiled)."""
        for (k0, ref0, b0), jnt, adr, dof in zip(
            self._compiled, self.jnt, self.qpos, self.dof, strict=True
        ):
            m.jnt_stiffness[jnt], m.qpos_spring[adr], m.dof_damping[dof] = k0, ref0, b0
        self._held_on = None

    def step(self, m: mujoco.MjModel, d: mujoco.MjData, command_pa: np.ndarray, n: int = 1) -> None:
        """n physics steps under constant pressure commands."""
        command = self.check_command(command_pa)
        dt = m.opt.timestep
        if not self.per_step:
            hook = self.before_physics_step
            done = 0
            if hook is None and self.native:
                kernel = self._native_kernel(m, d)
                if kernel is not None:
                    done = kernel.run_held(command, n)  # n, unless a gas volume fails below
            while done < n:
                if self._until_supply_s <= 0.5 * dt:
                    self._supply_step(d, command, self.SUPPLY_INTERVAL_S)
                    self._until_supply_s += self.SUPPLY_INTERVAL_S
                    self._hold(m, d)
                # Steps to the next supply step, as the per-step countdown would count them.
                k = min(n - done, max(1, math.ceil(self._until_supply_s / dt - 0.5)))
                if hook is None:
                    mujoco.mj_step(m, d, k)
                else:
                    for _ in range(k):
                        hook(m, d)
                        mujoco.mj_step(m, d)
                self._until_supply_s -= k * dt
                done += k
            return
        kernel = self._native_kernel(m, d) if self.native else None
        if kernel is not None:
            done = kernel.run_all(command, n)  # n, unless a gas volume fails below
            while done < n:
                if self._until_supply_s <= 0.5 * dt:
                    self._supply_step(d, command, self.SUPPLY_INTERVAL_S)
                    self._until_supply_s += self.SUPPLY_INTERVAL_S
                    if not self._angle_dependent:
                        self._update_bend()
                done += kernel.run(n - done)  # to the next supply step: as the loop below
            return
        for _ in range(n):
            if self._until_supply_s <= 0.5 * dt:
                self._supply_step(d, command, self.SUPPLY_INTERVAL_S)
                self._until_supply_s += self.SUPPLY_INTERVAL_S
                if not self._angle_dependent:
                    self._update_bend()
            self._until_supply_s -= dt
            self.apply(d)
            if self.before_physics_step is not None:
                self.before_physics_step(m, d)
            mujoco.mj_step(m, d)
