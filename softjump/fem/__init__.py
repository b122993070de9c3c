"""softjump.fem: a small large-deformation hyperelastic FEM on numpy/scipy (2D: axisymmetric
and plane strain), the offline source of the robots' pressure maps.

Formulation, element choice and verification: softjump/fem/README.md.
"""

from softjump.fem.material import (
    Material,
    compressible_neo_hookean,
    neo_hookean,
    yeoh,
)
from softjump.fem.mesh import Mesh, MeshBuilder
from softjump.fem.model import Model
from softjump.fem.solver import ConvergenceError, Path, Solver, State

# Bumped whenever a change alters numbers the calibrations depend on (it enters their hash).
SOLVER_VERSION = "softjump-fem-1.0"

__all__ = [
    "SOLVER_VERSION",
    "ConvergenceError",
    "Material",
    "Mesh",
    "MeshBuilder",
    "Model",
    "Path",
    "Solver",
    "State",
    "compressible_neo_hookean",
    "neo_hookean",
    "yeoh",
]
