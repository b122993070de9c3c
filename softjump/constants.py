"""Physical constants shared by every robot (SI)."""

GRAVITY_M_PER_S2 = 9.81  # |g|, MuJoCo's default option gravity (0 0 -9.81)
ATMOSPHERIC_PRESSURE_PA = 101.325e3  # standard atmosphere
