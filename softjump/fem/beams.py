"""Plane-strain chambered beams (PneuNet sections) for the FEM calibrations of bending actuators.

Coordinates in metres; x along the beam, y across. Each generator returns a `PatternedBeam`
with its clamped base, its cavity and the nodes the post-processing needs.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from softjump.fem import material, mesh
from softjump.fem.model import Model
from softjump.validation import InputError


@dataclasses.dataclass
class PatternedBeam:
    """Plane-strain longitudinal section of a chambered beam (x along the beam, y across)."""

    model: Model
    base_nodes: np.ndarray  # x = 0 face
    tip_nodes: np.ndarray  # x = length face (of the solid rows listed in tip_rows)
    length_m: float
    neutral_y_m: float  # y of the reference axis for moments and rotations


def patterned_beam(
    columns_m: list[float],
    rows_m: list[float],
    cells: list[str],
    mat: material.Material,
    elements_per_mm: float,
    neutral_y_m: float = 0.0,
    tip_rows: tuple[int, ...] | None = None,
) -> PatternedBeam:
    """Beam made of a grid of cells; `cells[j][i]` is row j (bottom up), column i (base out):

    's' solid, 'c' pressurised chamber, 'v' void (an unpressurised chamber or a gap); per
    unit depth. The base face (x = 0) is clamped; chambers 'c' form the cavity.
    """
    depth = [[1.0 if ch == "s" else 0.0 for ch in row] for row in cells]
    chambers = [(i, j) for j, row in enumerate(cells) for i, ch in enumerate(row) if ch == "c"]
    return layered_beam(
        columns_m, rows_m, depth, chambers, None, mat, elements_per_mm, neutral_y_m, tip_rows
    )


def layered_beam(
    columns_m: list[float],
    rows_m: list[float],
    depth_m: list[list[float]],
    chambers: list[tuple[int, int]],
    chamber_depth_m: float | None,
    mat: material.Material,
    elements_per_mm: float,
    neutral_y_m: float = 0.0,
    tip_rows: tuple[int, ...] | None = None,
    thin: list[tuple[int, int]] = (),
) -> PatternedBeam:
    """Plane-strain beam of cells with an out-of-plane depth each (0: no material).

    Cells listed in `thin` are thin plates in the plane (plane stress, exactly incompressible):
    webs and side walls whose faces are free or pressurised across the depth.

    `depth_m[j][i]` is row j (bottom up), column i (base out). A chamber cell (i, j) is a
    pressurised cavity of depth `chamber_depth_m` bounded by the cell's edges; the cell may
    itself hold material of its own depth beside the chamber (side walls, webs), which makes a
    2D model of a section whose walls differ across the width ("2.5D"). With
    `chamber_depth_m` None the results are per unit depth and chamber cells hold no material.
    The base face (x = 0) is clamped. Rows start at y = 0.
    """
    nrow, ncol = len(rows_m), len(columns_m)
    if len(depth_m) != nrow or any(len(r) != ncol for r in depth_m):
        raise InputError(f"depth table must be {nrow} rows of {ncol} values")
    xs = np.concatenate([[0.0], np.cumsum(columns_m)])
    ys = np.concatenate([[0.0], np.cumsum(rows_m)])

    def count(size):
        return max(1, round(size * 1e3 * elements_per_mm))

    b = mesh.MeshBuilder(2)
    depths = []
    block_depth = {}
    for j in range(nrow):
        for i in range(ncol):
            d = float(depth_m[j][i])
            if d <= 0 or (chamber_depth_m is None and (i, j) in chambers):
                continue
            region = f"d{d:.6g}" + ("_thin" if (i, j) in thin else "")
            block_depth[region] = d
            b.block(
                region,
                mesh.bilinear(
                    (xs[i], ys[j]), (xs[i + 1], ys[j]), (xs[i + 1], ys[j + 1]), (xs[i], ys[j + 1])
                ),
                count(columns_m[i]),
                count(rows_m[j]),
                sides={
                    "t1": f"top_{i}_{j}",
                    "t0": f"bottom_{i}_{j}",
                    "s0": f"left_{i}_{j}",
                    "s1": f"right_{i}_{j}",
                },
            )
    msh = b.build()
    depths = np.array([block_depth[msh.region_names[r]] for r in msh.regions])
    chains = []
    for i, j in chambers:
        if chamber_depth_m is not None and depth_m[j][i] > 0:
            chains.append(
                msh.chain(f"bottom_{i}_{j}", f"right_{i}_{j}", f"-top_{i}_{j}", f"-left_{i}_{j}")
            )
            continue
        need = [(i, j - 1), (i + 1, j), (i, j + 1), (i - 1, j)]
        if any(not (0 <= a < ncol and 0 <= c < nrow) or depth_m[c][a] <= 0 for a, c in need):
            raise InputError(f"chamber cell (column {i}, row {j}) must be enclosed by material")
        chains.append(
            msh.chain(
                f"top_{i}_{j - 1}",
                f"left_{i + 1}_{j}",
                f"-bottom_{i}_{j + 1}",
                f"-right_{i - 1}_{j}",
            )
        )
    mats = {name: mat for name in msh.region_names}
    pstress = np.array([msh.region_names[r].endswith("_thin") for r in msh.regions])
    model = Model(
        msh,
        mats,
        "plane_strain",
        depth_m=None if chamber_depth_m is None else depths,
        plane_stress=pstress,
    )
    x = msh.nodes[:, 0]
    length = float(xs[-1])
    base = np.nonzero(np.abs(x) < 1e-12)[0]
    model.fix(base)
    tip = np.nonzero(np.abs(x - length) < 1e-9 * length)[0]
    if tip_rows is not None:
        y = msh.nodes[tip, 1]
        keep = np.zeros(len(tip), dtype=bool)
        for r in tip_rows:
            keep |= (y >= ys[r] - 1e-12) & (y <= ys[r + 1] + 1e-12)
        tip = tip[keep]
    if chains:
        model.set_cavity(chains, chamber_depth_m)
    return PatternedBeam(model, base, tip, length, neutral_y_m)


def tip_rotation_rad(beam: PatternedBeam, u: np.ndarray) -> float:
    """Rotation of the tip face from vertical (rad), continuous through +-180 deg.

    Measured on the chord from the face's lowest to its highest node (reference y); positive
    counter-clockwise (the beam bends toward +y).
    """
    y0 = beam.model.mesh.nodes[beam.tip_nodes, 1]
    lo, hi = beam.tip_nodes[np.argmin(y0)], beam.tip_nodes[np.argmax(y0)]
    x = beam.model.mesh.nodes + u.reshape(-1, 2)
    d = x[hi] - x[lo]
    return float(math.atan2(-d[0], d[1]))


def blocked_moment(beam: PatternedBeam, solver, state) -> float:
    """Moment (N m per unit depth) the tip support applies to hold the face's x displacement.

    About the reference axis y = neutral_y_m; sign as tip_rotation_rad.
    """
    m = beam.model
    fint, _ = m.internal(state.u, False, state.pe)
    _, g, _ = m.volume(state.u, True)
    r = (fint - state.pressure_pa * g).reshape(-1, 2)  # = reaction on fixed dofs
    y = m.mesh.nodes[beam.tip_nodes, 1] + state.u.reshape(-1, 2)[beam.tip_nodes, 1]
    # The support pushes with -r; its moment about (x_tip, y_n) is -sum(x-force * (y - y_n)) * -1.
    return float(np.sum(r[beam.tip_nodes, 0] * (y - beam.neutral_y_m)))
