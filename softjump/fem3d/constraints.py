"""Kinematic constraints as energy terms: planes that stay plane, mean-displacement
multipliers against rigid motion, and unilateral (penalty) contact with a mirror plane.

- `plane_face`: a face that must stay on the plane z = d + s_x x + s_y y (deformed
  coordinates; d, s_x, s_y global unknowns): a mirror plane of a periodic structure (a PneuNet
  chain whose units bend alike), frictionless. Penalty k/2 (z - d - s_x x - s_y y)^2 with
  k = PLANE_PENALTY_RATIO mu / L (ASSUMPTION, solver choice: gaps ~ 1e-4 of the deformation).
- `mean_zero`: Lagrange multipliers holding the mean of u_i over a face at zero (removes
  rigid translations without stiffening the face).
- `mirror_contact`: a face may touch its mirror image across such a plane but not cross it:
  penalty k/2 min(g, 0)^2 on the signed gap g (ASSUMPTION: contact stiffness
  CONTACT_PENALTY_RATIO mu / L; the closed gap's interpenetration is ~ p L / k < 1e-3 L).
"""

from __future__ import annotations

PLANE_PENALTY_RATIO = 1.0e4  # k L / mu for plane faces (ASSUMPTION, solver choice)
CONTACT_PENALTY_RATIO = 1.0e3  # k L / mu for contact (ASSUMPTION, solver choice)


def _deformed(model):
    import ngsolve as ng

    u = model.u
    return ng.x + u[0], ng.y + u[1], ng.z + u[2]


def plane_gap(model, d: int, sx: int, sy: int, deformed=True):
    """Signed distance (m) of a point to the plane z = d + s_x x + s_y y (positive below)."""
    import ngsolve as ng

    x, y, z = _deformed(model)
    s = model.scalars
    return (s[d] + s[sx] * x + s[sy] * y - z) / ng.sqrt(1.0 + s[sx] * s[sx] + s[sy] * s[sy])


def plane_face(model, boundary: str, d: int, sx: int, sy: int, mu_pa: float, length_m: float):
    """Hold `boundary` on the plane (d, s_x, s_y are indices of the model's scalars)."""
    import ngsolve as ng

    k = PLANE_PENALTY_RATIO * mu_pa / length_m

    def term(m):
        g = plane_gap(m, d, sx, sy)
        return 0.5 * k * g * g

    model.add_energy(term, ng.ds(definedon=model.mesh.Boundaries(boundary)))


def mean_zero(model, boundary: str, component: int, multiplier: int) -> None:
    """Multiplier `multiplier` (a scalar index) holds mean u[component] over `boundary` at 0."""
    import ngsolve as ng

    model.add_energy(
        lambda m: m.scalars[multiplier] * m.u[component],
        ng.ds(definedon=model.mesh.Boundaries(boundary)),
    )


def mean_twist_zero(model, boundary: str, multiplier: int) -> None:
    """Multiplier holds the mean rotation about z, mean(x u_y - y u_x), over `boundary` at 0."""
    import ngsolve as ng

    model.add_energy(
        lambda m: m.scalars[multiplier] * (ng.x * m.u[1] - ng.y * m.u[0]),
        ng.ds(definedon=model.mesh.Boundaries(boundary)),
    )


def mirror_contact(
    model, boundary: str, d: int, sx: int, sy: int, mu_pa: float, length_m: float
) -> None:
    """`boundary` may reach but not cross the plane (its mirror image's face)."""
    import ngsolve as ng

    k = CONTACT_PENALTY_RATIO * mu_pa / length_m

    def term(m):
        g = plane_gap(m, d, sx, sy)
        neg = ng.IfPos(g, 0.0, g)
        return 0.5 * k * neg * neg

    model.add_energy(term, ng.ds(definedon=model.mesh.Boundaries(boundary)))


def half_space_contact(model, boundary: str, component: int, sign: float, mu_pa, length_m):
    """`boundary` stays on the side sign * x[component] >= 0 (contact with a mirror plane
    through the origin, normal along `component`)."""
    import ngsolve as ng

    k = CONTACT_PENALTY_RATIO * mu_pa / length_m
    coords = (ng.x, ng.y, ng.z)

    def term(m):
        g = sign * (coords[component] + m.u[component])
        neg = ng.IfPos(g, 0.0, g)
        return 0.5 * k * neg * neg

    model.add_energy(term, ng.ds(definedon=model.mesh.Boundaries(boundary)))
