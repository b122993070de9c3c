"""Physical parameters of the T-incision directional jumper: one frozen dataclass, one source of truth.

Seed: `../shared/seeds/000_1f52223c87bac0ff.txt` (cited as "seed 000 §x"), parameter reading in
`../shared/seeds/README.md`. Values marked ASSUMPTION are ours; `models/jumper/README.md`
lists them all with units. The shell's snapping mechanics (p_c, V_1, U_s, theta_1, theta_2) are
not here: they come from `models/jumper/calibration/shell.json` (FEM; `shell_seed.json` holds
the seed's values for comparison).
"""

from __future__ import annotations

import dataclasses
import math

from softjump.constants import ATMOSPHERIC_PRESSURE_PA
from softjump.jumper import fitted

# Torsional damping c_s before the fit, seed 000 §3.2 prints "0.3 kg/s", not a torsional unit.
# ASSUMPTION (our earlier reading): 0.3 in Adams' MMKS units, N mm s/rad, = 3.0e-4 N m s/rad.
# The shipped value is fitted (`softjump fit jumper`, models/jumper/README.md "Fit").
UNFITTED_BAR_DAMPING_NMS_PER_RAD = 0.3e-3
from softjump.jumper.body import (
    BODY,
    CAP_SHEAR_MODULUS_PA,
    INCISION_L1_M,
    INCISION_L2_M,
    SHELL_SHEAR_MODULUS_PA,
)
from softjump.jumper.shell_calibration import SYRINGE_SYSTEM_VOLUME_M3


@dataclasses.dataclass(frozen=True)
class JumperParams:
    # Geometry, seed 000 §2.2, and materials, §2.1: defined once in calibration/jumper_body.py.
    tube_thickness_m: float = BODY.tube_thickness_m  # t_o
    tube_inner_radius_m: float = BODY.tube_inner_radius_m  # r_o
    tube_height_m: float = BODY.tube_height_m  # h_o
    cap_thickness_m: float = BODY.cap_thickness_m  # t
    shell_radius_m: float = BODY.shell_radius_m  # r_i
    shell_polar_angle_rad: float = BODY.shell_polar_angle_rad  # theta
    shell_thickness_m: float = BODY.shell_thickness_m  # t_i
    film_thickness_m: float = BODY.film_thickness_m  # t_f
    incision_l1_m: float = INCISION_L1_M  # l_1
    incision_l2_m: float = INCISION_L2_M  # l_2
    shell_shear_modulus_pa: float = SHELL_SHEAR_MODULUS_PA  # tube and shell (NE 9370)
    cap_shear_modulus_pa: float = CAP_SHEAR_MODULUS_PA  # cap (NE 9340)
    density_kg_m3: float = 1.1e3  # ASSUMPTION: silicone rubber, not given by the seed
    # Energy model, seed 000 §3.2, Eq. 4: U_a = c p_i V_1.
    ejection_coefficient_preset: float = 0.12
    ejection_coefficient_quasi_static: float = 0.07
    # Torsional damping c_s: FITTED (models/jumper/calibration/fit.json; the seed prints "0.3
    # kg/s", a unit a torsional damper does not have), the unfitted reading without a fit file.
    bar_damping_nms_per_rad: float = fitted.values().get(
        "bar_damping_nms_per_rad", UNFITTED_BAR_DAMPING_NMS_PER_RAD
    )
    # NUMERICAL ASSUMPTION: the bar's own inertia about the hinge (~2.1e-9 kg m^2) over c_s is a
    # 7 us time, below any affordable step; the motion is damping-dominated, so an armature of
    # 5e-9 kg m^2 lifts it to ~24 us and moves apex and range by ~5% from the no-armature limit
    # (dt = 1e-6), while making the jump converge in dt (models/jumper/README.md).
    bar_armature_kg_m2: float = 5.0e-9
    # Inflation, seed 000 §3.1: syringe pump at 0.1 mL/s; Eq. 3 for air compressibility.
    syringe_rate_m3_per_s: float = 0.1e-6
    # Eq. 3's V_system (syringe + tubing + actuator): not printed; derived from seed §3.1's own
    # 28 -> 22 kPa drop with the 1.7 -> 2.4 mL jump at fixed stroke: 11.8 mL.
    system_volume_m3: float = SYRINGE_SYSTEM_VOLUME_M3
    atmospheric_pressure_pa: float = ATMOSPHERIC_PRESSURE_PA  # p_0, standard atmosphere
    pulse_time_constant_s: float = 5.0e-3  # ASSUMPTION: pulse system (seed Fig. S5) line lag
    # ASSUMPTION: pulse-system regulator range, 2 bar gauge (seed §3.2 used 30-50 kPa). Raised
    # from 150 kPa with the FEM shell, whose bottle escape needs 168 kPa (models/jumper/README.md).
    max_pressure_pa: float = 200.0e3
    # Contact, ASSUMPTIONS: silicone on a rigid floor/pillar/glass.
    friction: float = 0.8  # sliding friction coefficient
    contact_timeconst_s: float = 2.0e-4  # MuJoCo solref time constant (stiff, mm-scale impacts)
    contact_dampratio: float = 1.0  # MuJoCo solref damping ratio
    # Numerics.
    timestep_s: float = (
        1.0e-5  # halving it changes apex and range < 2% (tests/test_jumper_physics.py)
    )

    @property
    def tube_outer_radius_m(self) -> float:
        return self.tube_inner_radius_m + self.tube_thickness_m

    @property
    def bar_length_m(self) -> float:
        """Active bar length r_i - l_1 (seed 000 §3.2)."""
        return self.shell_radius_m - self.incision_l1_m

    @property
    def shell_base_radius_m(self) -> float:
        """Radius of the shell's rim circle, r_i sin(theta)."""
        return self.shell_radius_m * math.sin(self.shell_polar_angle_rad)

    @property
    def shell_rise_m(self) -> float:
        """Height of the inverted shell's pole above its rim, r_i (1 - cos theta)."""
        return self.shell_radius_m * (1.0 - math.cos(self.shell_polar_angle_rad))

    @property
    def centroid_height_m(self) -> float:
        """Height of the tube centroid C above the tube's bottom rim."""
        return 0.5 * self.tube_height_m


DEFAULT_PARAMS = JumperParams()
