"""The seed's energy model of the snap (seed 000 §2.2 and §3.2, Eqs. 1-5).

U_t = U_s + U_a, U_a = c p_i V_1 (Eq. 4): c = 0.12 under a preset pressure p_i, 0.07 under
quasi-static inflation where p_i = p_c. The kinematic model stores U_t in a torsional spring that
holds all of it at theta_1 and none at theta_2: k_s = 2 U_t / (theta_1 - theta_2)^2 (Eq. 5).
The shell's p_c, V_1, U_s, theta_1, theta_2 come from the calibration file, seed or FEM alike.
"""

from __future__ import annotations

import dataclasses
from typing import Literal

from softjump import calibration, validation
from softjump.jumper import fitted as fitted_values
from softjump.jumper import shell_seed
from softjump.jumper.params import JumperParams

Mode = Literal["quasi_static", "preset"]
MODES: tuple[str, ...] = ("quasi_static", "preset")
REQUIRED_KEYS = shell_seed.REQUIRED  # every jumper shell calibration has these, seed or FEM
REQUIRED_CURVES: dict = {}  # the snap model reads values only (the FEM file's `pv` is for plots)


@dataclasses.dataclass(frozen=True)
class EnergyBudget:
    """Energies of one snap (J) and the pressure that set them (Pa)."""

    mode: str
    pressure_pa: float
    snap_energy_j: float  # U_s, released elastic energy
    ejection_energy_j: float  # U_a, air ejection
    total_energy_j: float  # U_t


@dataclasses.dataclass(frozen=True)
class SnapModel:
    snap_pressure_pa: float  # p_c
    snap_volume_change_m3: float  # V_1
    post_snap_volume_change_m3: float
    snap_energy_j: float  # U_s
    theta_1_rad: float
    theta_2_rad: float
    source: str = "seed"
    # The body geometry and moduli a FEM calibration was computed for, (name, value) pairs;
    # empty for the seed's values, which hold for the seed's body only.
    calibrated_for: tuple[tuple[str, float], ...] = ()

    @classmethod
    def load(cls, path=None, name: str = "shell", fitted: bool = True) -> SnapModel:
        """From `models/jumper/calibration/<name>.json` (or `path`).

        "shell" (default) is the FEM calibration, "shell_seed" the seed's values. With `fitted`
        (default) the FEM shell's U_s, V_1, theta_1 and theta_2 are replaced by the shipped fit
        (`fit.json`, `softjump fit jumper`); source then reads "fem+fit".
        """
        cal = calibration.load(
            "jumper", name, required=REQUIRED_KEYS, path=path, required_curves=REQUIRED_CURVES
        )
        values = {key: cal.value(key) for key in REQUIRED_KEYS}
        source = cal.source
        fit = fitted_values.values() if fitted and name == "shell" and path is None else {}
        if fit:
            values.update({key: fit[key] for key in fitted_values.SHELL_KEYS})
            source = f"{cal.source}+fit"
        if not values["theta_2_rad"] > values["theta_1_rad"]:
            raise calibration.CalibrationError(
                f"{cal.path}: theta_2_rad ({values['theta_2_rad']}) must exceed theta_1_rad "
                f"({values['theta_1_rad']})"
            )
        for key in ("snap_pressure_pa", "snap_volume_change_m3", "snap_energy_j"):
            if values[key] <= 0.0:
                raise calibration.CalibrationError(
                    f"{cal.path}: {key} must be > 0, got {values[key]}"
                )
        # U_s = p_c (V_2 - V_1) + E_1 - E_2 with E_2 >= 0 and E_1 <= p_c V_1 (p <= p_c up to the
        # limit point): the snap cannot release more than p_c V_2.
        bound_j = values["snap_pressure_pa"] * values["post_snap_volume_change_m3"]
        if values["snap_energy_j"] > bound_j:
            raise calibration.CalibrationError(
                f"{cal.path}: snap_energy_j {values['snap_energy_j']!r} J exceeds p_c V_2 = "
                f"{bound_j:.4g} J, the most a snap at p_c can release"
            )
        body = dict(cal.inputs.get("body", {}))
        for key in ("shell_shear_modulus_pa", "cap_shear_modulus_pa"):
            if key in cal.inputs:
                body[key] = cal.inputs[key]
        calibrated_for = tuple(
            sorted((k, float(v)) for k, v in body.items() if isinstance(v, (int, float)))
        )
        return cls(**values, source=source, calibrated_for=calibrated_for)

    def require_matches(self, p: JumperParams) -> None:
        """InputError if `p` changes the shell this calibration was computed for: its snap
        (p_c, V_1, U_s, theta_1 / theta_2) would then belong to another body."""
        for key, value in self.calibrated_for:
            mine = getattr(p, key, None)
            if mine is not None and abs(float(mine) - value) > 1e-9 * max(1.0, abs(value)):
                raise validation.InputError(
                    f"JumperParams.{key} = {mine!r} differs from the {value!r} the "
                    f"{self.source!r} shell calibration was computed for; recompute it "
                    "(`softjump calibrate --robot jumper` after changing shell_calibration.BODY) or "
                    "pass a SnapModel for this shell"
                )

    def energy(self, mode: str, pressure_pa: float | None, p: JumperParams) -> EnergyBudget:
        """The energy budget of a snap under `mode` (Eq. 4); preset needs p_c <= p_i <= p_max."""
        if mode not in MODES:
            raise validation.InputError(f"unknown inflation mode {mode!r}; known: {list(MODES)}")
        if mode == "quasi_static":
            p_i, c = self.snap_pressure_pa, p.ejection_coefficient_quasi_static
        else:
            if pressure_pa is None:
                raise validation.InputError("a preset inflation needs a pressure")
            p_i = validation.pressure_pa(pressure_pa, p.max_pressure_pa, "preset pressure")
            if p_i < self.snap_pressure_pa:
                raise BelowSnapPressure(p_i, self.snap_pressure_pa)
            c = p.ejection_coefficient_preset
        u_a = c * p_i * self.snap_volume_change_m3
        return EnergyBudget(mode, p_i, self.snap_energy_j, u_a, self.snap_energy_j + u_a)

    def quasi_static_energy_j(self, p: JumperParams) -> float:
        return self.energy("quasi_static", None, p).total_energy_j

    def spring_stiffness_nm_per_rad(self, total_energy_j: float) -> float:
        """k_s = 2 U_t / (theta_1 - theta_2)^2 (Eq. 5)."""
        return 2.0 * total_energy_j / (self.theta_1_rad - self.theta_2_rad) ** 2

    def syringe_time_to_snap_s(self, p: JumperParams) -> float:
        """Time the 0.1 mL/s syringe takes to reach p_c, with air compression (Eq. 3)."""
        compressed_m3 = self.snap_pressure_pa / p.atmospheric_pressure_pa * p.system_volume_m3
        return (self.snap_volume_change_m3 + compressed_m3) / p.syringe_rate_m3_per_s


class BelowSnapPressure(validation.InputError):
    """A preset pressure under p_c: the shell never snaps."""

    def __init__(self, pressure_pa: float, snap_pressure_pa: float):
        self.pressure_pa = pressure_pa
        self.snap_pressure_pa = snap_pressure_pa
        super().__init__(
            f"preset pressure {pressure_pa:g} Pa is below the snapping pressure p_c = "
            f"{snap_pressure_pa:g} Pa: the shell never snaps and the robot does not jump"
        )
