"""3D total-Lagrangian hyperelastic FEM on NGSolve/Netgen (optional extra `softjump[fem3d]`).

Modules, one job each: `geometry` (OCC solids, symmetry-plane cuts, meshing), `materials`
(Yeoh / neo-Hookean energies, mixed u-p volumetric term), `cavity` (follower pressure as the
potential -p V and the cavity volume), `solver` (Newton, pressure / volume / syringe /
displacement control, continuation), `progress` (stderr progress bar), `stress` (Cauchy and
von Mises stress, surface statistics), `benchmarks` (closed forms reused from
`softjump.fem.benchmarks` and the 3D benchmark models).

NGSolve is imported lazily, inside these modules: `import softjump` and the robots, which load
committed calibration files, never need it. `require()` raises an InputError naming the extra.
"""

from __future__ import annotations

SOLVER_VERSION = "softjump-fem3d-1.0"
NGSOLVE_VERSION = "6.2.2608"  # pinned in pyproject.toml, extras fem3d and test


def require():
    """Import and return ngsolve; InputError naming the optional extra if it is missing."""
    try:
        import ngsolve
    except ModuleNotFoundError as err:  # pragma: no cover - depends on the install
        from softjump.validation import InputError

        raise InputError(
            f"the 3D FEM needs NGSolve {NGSOLVE_VERSION}: pip install 'softjump[fem3d]' ({err})"
        ) from None
    ngsolve.SetNumThreads(1)
    return ngsolve
