"""Hyperelastic materials in decoupled form W = W_iso(I1_bar) + U(J), all as Yeoh series.

Every model here is W_iso = C10 (I1b - 3) + C20 (I1b - 3)^2 + C30 (I1b - 3)^3 with
I1b = J^(-2/3) tr(C), and U(J) = kappa/2 (J - 1)^2 (Abaqus' NEO HOOKE / YEOH volumetric term,
D1 = 2/kappa). Neo-Hookean is C10 = mu/2. "Incompressible" materials are treated as nearly
incompressible with kappa = bulk_ratio * mu; the mixed element (softjump.fem.model) keeps that
penalty free of locking.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from softjump.validation import InputError, finite, positive

# ASSUMPTION (solver choice, not physics): kappa/mu for "incompressible" rubber. With the Q2/P0
# mixed element the volume error is ~p/kappa, i.e. < 0.1 % here (see softjump/fem/README.md).
DEFAULT_BULK_RATIO = 5.0e3


@dataclasses.dataclass(frozen=True)
class Material:
    """Yeoh coefficients c10_pa, c20_pa, c30_pa and bulk modulus kappa_pa (all Pa)."""

    c10_pa: float
    c20_pa: float = 0.0
    c30_pa: float = 0.0
    kappa_pa: float = 0.0
    name: str = ""

    @property
    def shear_modulus_pa(self) -> float:
        """Initial shear modulus mu = 2 C10."""
        return 2.0 * self.c10_pa

    def as_dict(self) -> dict[str, float | str]:
        return dataclasses.asdict(self)


def neo_hookean(shear_modulus_pa: float, bulk_ratio: float = DEFAULT_BULK_RATIO) -> Material:
    """Nearly incompressible neo-Hookean, W = mu/2 (I1b - 3) + kappa/2 (J - 1)^2."""
    mu = positive("shear modulus", shear_modulus_pa, "Pa")
    ratio = positive("bulk ratio", bulk_ratio)
    return Material(mu / 2.0, 0.0, 0.0, ratio * mu, name="neo-Hookean")


def yeoh(
    c10_pa: float, c20_pa: float = 0.0, c30_pa: float = 0.0, bulk_ratio: float = DEFAULT_BULK_RATIO
) -> Material:
    """Nearly incompressible Yeoh; needs C10 > 0 (initial shear modulus 2 C10)."""
    c10 = positive("Yeoh C10", c10_pa, "Pa")
    c20 = finite("Yeoh C20", c20_pa, "Pa")
    c30 = finite("Yeoh C30", c30_pa, "Pa")
    ratio = positive("bulk ratio", bulk_ratio)
    return Material(c10, c20, c30, ratio * 2.0 * c10, name="Yeoh")


def compressible_neo_hookean(young_pa: float, poisson: float) -> Material:
    """Compressible neo-Hookean from (E, nu): mu = E/(2(1+nu)), kappa = E/(3(1-2nu))."""
    young = positive("Young's modulus", young_pa, "Pa")
    nu = finite("Poisson's ratio", poisson)
    if not -1.0 < nu < 0.5:
        raise InputError(f"Poisson's ratio must be in (-1, 0.5), got {poisson!r}")
    mu = young / (2.0 * (1.0 + nu))
    kappa = young / (3.0 * (1.0 - 2.0 * nu))
    return Material(mu / 2.0, 0.0, 0.0, kappa, name="compressible neo-Hookean")


def iso_derivatives(
    i1b: np.ndarray, c10: np.ndarray, c20: np.ndarray, c30: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(W_iso, dW/dI1b, d2W/dI1b2) of the Yeoh series at I1b (arrays broadcast)."""
    x = i1b - 3.0
    w = c10 * x + c20 * x**2 + c30 * x**3
    w1 = c10 + 2.0 * c20 * x + 3.0 * c30 * x**2
    w11 = 2.0 * c20 + 6.0 * c30 * x
    return w, w1, w11
