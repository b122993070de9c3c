"""Yeoh / neo-Hookean strain energies for NGSolve, nearly incompressible without locking.

W(F, q) = C10 (I1b - 3) + C20 (I1b - 3)^2 + C30 (I1b - 3)^3 + q (J - 1) - q^2 / (2 kappa),
I1b = J^(-2/3) tr(F^T F) (Abaqus' decoupled form, the same as `softjump.fem.material`). q is an
independent pressure field (continuous P1 beside P2 displacements: Taylor-Hood, inf-sup
stable, so it does not lock as kappa / mu grows). Stationarity in q gives J - 1 = q / kappa,
i.e. the volumetric energy kappa/2 (J - 1)^2. kappa = bulk_ratio * mu, mu = 2 C10.
"""

from __future__ import annotations

import dataclasses

DEFAULT_BULK_RATIO = 1000.0  # kappa / mu: volume error ~ p / kappa < 0.1 % (solver choice)


@dataclasses.dataclass(frozen=True)
class Yeoh:
    """Yeoh coefficients (Pa); neo-Hookean is C10 only (mu = 2 C10)."""

    c10_pa: float
    c20_pa: float = 0.0
    c30_pa: float = 0.0
    bulk_ratio: float = DEFAULT_BULK_RATIO

    @property
    def shear_modulus_pa(self) -> float:
        """Initial shear modulus mu = 2 C10."""
        return 2.0 * self.c10_pa

    @property
    def bulk_modulus_pa(self) -> float:
        """kappa = bulk_ratio * mu."""
        return self.bulk_ratio * self.shear_modulus_pa

    def scaled(self, factor: float) -> Yeoh:
        """Every modulus times `factor` (the path of an incompressible body scales exactly)."""
        return Yeoh(
            self.c10_pa * factor, self.c20_pa * factor, self.c30_pa * factor, self.bulk_ratio
        )


def neo_hookean(shear_modulus_pa: float, bulk_ratio: float = DEFAULT_BULK_RATIO) -> Yeoh:
    """Nearly incompressible neo-Hookean, C10 = mu / 2."""
    return Yeoh(0.5 * shear_modulus_pa, bulk_ratio=bulk_ratio)


def deformation_gradient(u):
    """F = I + grad u (reference configuration)."""
    import ngsolve as ng

    return ng.Id(3) + ng.Grad(u)


def energy_density(mat: Yeoh, F, q):
    """Mixed strain energy W(F, q) per reference volume (J/m^3) as a CoefficientFunction."""
    import ngsolve as ng

    J = ng.Det(F)
    i1 = ng.InnerProduct(F, F)
    d = J ** (-2.0 / 3.0) * i1 - 3.0
    w = mat.c10_pa * d
    if mat.c20_pa:
        w = w + mat.c20_pa * d * d
    if mat.c30_pa:
        w = w + mat.c30_pa * d * d * d
    return w + q * (J - 1.0) - q * q / (2.0 * mat.bulk_modulus_pa)


def cauchy_stress(mat: Yeoh, F, q):
    """Cauchy stress sigma = J^-1 dW/dF F^T of the mixed form (Pa), for post-processing."""
    import ngsolve as ng

    Fv = ng.CoefficientFunction(F)
    J = ng.Det(F)
    i1 = ng.InnerProduct(F, F)
    d = J ** (-2.0 / 3.0) * i1 - 3.0
    dw = mat.c10_pa + 2.0 * mat.c20_pa * d + 3.0 * mat.c30_pa * d * d
    b = Fv * Fv.trans
    dev = 2.0 * dw * J ** (-5.0 / 3.0) * (b - i1 / 3.0 * ng.Id(3))
    return dev + q * ng.Id(3)
