"""The T-incision directional jumper (seed 000): parameters, snap energy, MJCF, jumps, designs."""

from softjump.jumper.analytic import BelowSnapPressure, EnergyBudget, SnapModel
from softjump.jumper.params import JumperParams

__all__ = ["BelowSnapPressure", "EnergyBudget", "JumperParams", "SnapModel"]

from softjump.jumper.design import Design, design_bottle, design_bottle_into, design_pillar
from softjump.jumper.simulate import JumpResult, simulate_jump

__all__ += [
    "Design",
    "JumpResult",
    "design_bottle",
    "design_bottle_into",
    "design_pillar",
    "simulate_jump",
]
