"""The jumper's body as the seed gives it: one definition for the FEM and the MuJoCo model.

Geometry: seed 000 §2.2 (reading in `../shared/seeds/README.md`, "Jumper"); materials: seed 000
§2.1 (incompressible neo-Hookean). `softjump.jumper.params.JumperParams` takes its defaults from
here; the calibration may not import the robot package (data flows fem -> calibration -> robot).
"""

from __future__ import annotations

import math

from softjump.jumper import shell_mesh

BODY = shell_mesh.JumperBody(
    tube_thickness_m=1.0e-3,  # t_o, seed 000 §2.2
    tube_inner_radius_m=10.6e-3,  # r_o, seed 000 §2.2
    tube_height_m=9.3e-3,  # h_o, seed 000 §2.2
    cap_thickness_m=1.5e-3,  # t, seed 000 §2.2
    shell_radius_m=10.0e-3,  # r_i, seed 000 §2.2 (ASSUMPTION: mid-surface radius)
    shell_polar_angle_rad=math.radians(60.0),  # theta, seed 000 §2.2
    shell_thickness_m=1.0e-3,  # t_i, seed 000 §2.2
    film_thickness_m=0.5e-3,  # t_f, seed 000 §2.2
    # Junction: sharp corners (ASSUMPTION; the seed's Fig. 1A is lost). Fillets were tried and
    # predict the seed no better (softjump/fem/README.md, "Jumper shell").
    rim_fillet_m=0.0,
    foot_fillet_m=0.0,
)
INCISION_L1_M = 4.0e-3  # l_1, seed 000 §2.2
INCISION_L2_M = 4.0e-3  # l_2, seed 000 §2.2
SHELL_SHEAR_MODULUS_PA = 2.0e6  # shell, tube (and film: ASSUMPTION), seed 000 §2.1 (NE 9370)
CAP_SHEAR_MODULUS_PA = 0.5e6  # top cap, seed 000 §2.1 (NE 9340)
