"""softjump: pneumatic soft robots simulated in MuJoCo."""

__version__ = "0.1.0"
