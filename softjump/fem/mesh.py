"""Structured 2D meshes of Lagrange quadrilaterals (Q9 by default) built from mapped blocks.

A block maps the unit square (s, t) onto the plane; blocks that share an edge with the same
node distribution are merged into one conforming mesh. Coordinates are (r, z) for
axisymmetric models (r >= 0) or (x, y) for plane strain, in metres. Each block names its four
sides; `Mesh.chains[name]` is the ordered node chain of that side (order along s or t).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import numpy as np
from scipy.spatial import cKDTree

from softjump.validation import InputError

Mapping = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]


@dataclasses.dataclass
class Mesh:
    """Nodes (N, 2) in m, elements (E, (order+1)^2) in tensor order, region index per element."""

    nodes: np.ndarray
    elements: np.ndarray
    order: int
    regions: np.ndarray
    region_names: list[str]
    chains: dict[str, np.ndarray]

    @property
    def n_nodes(self) -> int:
        return len(self.nodes)

    def chain(self, *names: str) -> np.ndarray:
        """Concatenate named chains ('-name' reverses one), dropping repeated joint nodes."""
        out: list[int] = []
        for name in names:
            seq = self.chains[name.lstrip("-")]
            seq = seq[::-1] if name.startswith("-") else seq
            if out and out[-1] == seq[0]:
                seq = seq[1:]
            elif out:
                raise InputError(f"chains do not join at {name!r}: {out[-1]} != {seq[0]}")
            out.extend(int(i) for i in seq)
        return np.asarray(out)

    def edges(self, chain: np.ndarray) -> np.ndarray:
        """Boundary edges (n, order+1) along a node chain."""
        k = self.order
        if (len(chain) - 1) % k:
            raise InputError(f"chain of {len(chain)} nodes does not fit order {k} edges")
        return np.stack([chain[i : len(chain) - k + i : k] for i in range(k + 1)], axis=1)

    def outline(self) -> list[np.ndarray]:
        """Closed boundary loops of the mesh (node index arrays), for plotting."""
        k = self.order
        sides = []
        for e in self.elements.reshape(-1, k + 1, k + 1):
            sides += [e[:, 0], e[-1, :], e[::-1, -1], e[0, ::-1]]
        count: dict[tuple[int, int], int] = {}
        for s in sides:
            key = (min(s[0], s[-1]), max(s[0], s[-1]), int(s[k // 2]))
            count[key[:2]] = count.get(key[:2], 0) + 1
        return [s for s in sides if count[(min(s[0], s[-1]), max(s[0], s[-1]))] == 1]


def grading(ratio: float) -> Callable[[np.ndarray], np.ndarray]:
    """Geometric-like distribution on [0, 1] whose last element is `ratio` times the first."""
    if ratio == 1.0:
        return lambda s: s
    a = np.log(ratio)
    return lambda s: (np.exp(a * s) - 1.0) / (np.exp(a) - 1.0)


def bilinear(p00, p10, p11, p01) -> Mapping:
    """Straight-edged quadrilateral with corners at (s, t) = (0,0), (1,0), (1,1), (0,1)."""
    p = [np.asarray(x, dtype=float) for x in (p00, p10, p11, p01)]

    def mapping(s, t):
        xy = (
            np.multiply.outer((1 - s) * (1 - t), p[0])
            + np.multiply.outer(s * (1 - t), p[1])
            + np.multiply.outer(s * t, p[2])
            + np.multiply.outer((1 - s) * t, p[3])
        )
        return xy[..., 0], xy[..., 1]

    return mapping


def polar(
    center: tuple[float, float], rho0: float, rho1: float, phi0: float, phi1: float
) -> Mapping:
    """Annular sector: rho = rho0 + t (rho1 - rho0), polar angle phi from +z (axis) along s.

    Point = center + rho (sin phi, cos phi), so phi = 0 is the pole on the axis.
    """

    def mapping(s, t):
        rho = rho0 + t * (rho1 - rho0)
        phi = phi0 + s * (phi1 - phi0)
        return center[0] + rho * np.sin(phi), center[1] + rho * np.cos(phi)

    return mapping


class MeshBuilder:
    """Collect mapped blocks, then `build()` one merged conforming mesh."""

    def __init__(self, order: int = 2):
        if order not in (1, 2):
            raise InputError(f"element order must be 1 or 2, got {order!r}")
        self.order = order
        self._blocks: list[tuple] = []

    def block(
        self,
        region: str,
        mapping: Mapping,
        ns: int,
        nt: int,
        sides: dict[str, str] | None = None,
        s_dist: Callable[[np.ndarray], np.ndarray] | None = None,
        t_dist: Callable[[np.ndarray], np.ndarray] | None = None,
    ) -> None:
        """Add a block of ns x nt elements; `sides` names chains: keys 's0','s1','t0','t1'.

        's0' is the side s = 0 (ordered along t), 't0' the side t = 0 (ordered along s).
        """
        if ns < 1 or nt < 1:
            raise InputError(f"a block needs >= 1 element each way, got {ns} x {nt}")
        self._blocks.append((region, mapping, int(ns), int(nt), sides or {}, s_dist, t_dist))

    def build(self) -> Mesh:
        k = self.order
        all_xy, all_el, all_reg, regions, chains_local = [], [], [], [], []
        offset = 0
        for region, mapping, ns, nt, sides, s_dist, t_dist in self._blocks:
            s = np.linspace(0.0, 1.0, k * ns + 1)
            t = np.linspace(0.0, 1.0, k * nt + 1)
            s = s_dist(s) if s_dist else s
            t = t_dist(t) if t_dist else t
            ss, tt = np.meshgrid(s, t, indexing="ij")
            x, y = mapping(ss, tt)
            grid = np.arange(ss.size).reshape(ss.shape) + offset
            els = []
            for i in range(ns):
                for j in range(nt):
                    els.append(grid[k * i : k * i + k + 1, k * j : k * j + k + 1].ravel())
            els = np.asarray(els)
            # Orientation: the (s, t) frame must map counter-clockwise.
            xa, ya = x.ravel(), y.ravel()
            e0 = els[0] - offset
            d1 = np.array([xa[e0[-1 - k]] - xa[e0[0]], ya[e0[-1 - k]] - ya[e0[0]]])
            d2 = np.array([xa[e0[k]] - xa[e0[0]], ya[e0[k]] - ya[e0[0]]])
            if d1[0] * d2[1] - d1[1] * d2[0] < 0:
                els = els.reshape(-1, k + 1, k + 1).transpose(0, 2, 1).reshape(len(els), -1)
            all_xy.append(np.stack([xa, ya], axis=1))
            all_el.append(els)
            if region not in regions:
                regions.append(region)
            all_reg.append(np.full(len(els), regions.index(region)))
            side_nodes = {"s0": grid[0, :], "s1": grid[-1, :], "t0": grid[:, 0], "t1": grid[:, -1]}
            for key, name in sides.items():
                chains_local.append((name, side_nodes[key]))
            offset += ss.size
        xy = np.concatenate(all_xy)
        scale = float(np.max(np.ptp(xy, axis=0)))
        tree = cKDTree(xy)
        pairs = tree.query_pairs(1e-9 * scale, output_type="ndarray")
        parent = np.arange(len(xy))
        for a, b in sorted((min(p), max(p)) for p in pairs):
            ra, rb = _root(parent, a), _root(parent, b)
            if ra != rb:
                parent[max(ra, rb)] = min(ra, rb)
        roots = np.array([_root(parent, i) for i in range(len(xy))])
        unique, new_index = np.unique(roots, return_inverse=True)
        elements = new_index[np.concatenate(all_el)]
        chains = {name: new_index[nodes] for name, nodes in chains_local}
        return Mesh(
            nodes=xy[unique],
            elements=elements,
            order=k,
            regions=np.concatenate(all_reg),
            region_names=regions,
            chains=chains,
        )


def _root(parent: np.ndarray, i: int) -> int:
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i
