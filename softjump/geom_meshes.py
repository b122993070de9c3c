"""MuJoCo geoms as triangle meshes in their own frames (for rerun and other viewers), their
colours, the geoms MuJoCo's viewer shows, and the quaternion order conversion."""

from __future__ import annotations

import numpy as np

VISIBLE_GROUPS = (0, 1, 2)  # geom groups MuJoCo's viewer shows by default
_SPHERE_SUBDIVISIONS = 2
_ROUND_SECTIONS = 24
_INFINITE_PLANE_HALF_SIZE_M = 2.0  # m, drawn half-size of a plane declared infinite (size 0)


def geom_mesh(model, geom: int) -> tuple[np.ndarray, np.ndarray] | None:
    """(vertices in m, triangles) of geom `geom` in its own frame, or None if not drawable.

    Mesh geoms use the compiled MuJoCo mesh (already in the geom frame); primitives are
    tessellated with trimesh from `geom_size` (MuJoCo's half-sizes and radii).
    """
    import mujoco
    import trimesh

    kind = mujoco.mjtGeom(model.geom_type[geom])
    size = np.asarray(model.geom_size[geom], dtype=float)
    if kind == mujoco.mjtGeom.mjGEOM_MESH:
        mesh = model.geom_dataid[geom]
        vert0, nvert = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
        face0, nface = model.mesh_faceadr[mesh], model.mesh_facenum[mesh]
        return (
            np.array(model.mesh_vert[vert0 : vert0 + nvert], dtype=np.float32),
            np.array(model.mesh_face[face0 : face0 + nface], dtype=np.uint32),
        )
    if kind == mujoco.mjtGeom.mjGEOM_PLANE:
        hx, hy = (s if s > 0 else _INFINITE_PLANE_HALF_SIZE_M for s in size[:2])
        vertices = np.array([[-hx, -hy, 0], [hx, -hy, 0], [hx, hy, 0], [-hx, hy, 0]])
        return vertices.astype(np.float32), np.array([[0, 1, 2], [0, 2, 3]], dtype=np.uint32)
    if kind == mujoco.mjtGeom.mjGEOM_HFIELD:
        return _hfield_mesh(model, model.geom_dataid[geom])
    if kind == mujoco.mjtGeom.mjGEOM_SPHERE:
        solid = trimesh.creation.icosphere(subdivisions=_SPHERE_SUBDIVISIONS, radius=size[0])
    elif kind == mujoco.mjtGeom.mjGEOM_ELLIPSOID:
        solid = trimesh.creation.icosphere(subdivisions=_SPHERE_SUBDIVISIONS, radius=1.0)
        solid.apply_scale(size[:3])
    elif kind == mujoco.mjtGeom.mjGEOM_CAPSULE:
        solid = trimesh.creation.capsule(
            height=2 * size[1], radius=size[0], count=[_ROUND_SECTIONS, _ROUND_SECTIONS]
        )
    elif kind == mujoco.mjtGeom.mjGEOM_CYLINDER:
        solid = trimesh.creation.cylinder(
            radius=size[0], height=2 * size[1], sections=_ROUND_SECTIONS
        )
    elif kind == mujoco.mjtGeom.mjGEOM_BOX:
        solid = trimesh.creation.box(extents=2 * size[:3])
    else:  # SDF and future types: not drawn
        return None
    return (
        np.asarray(solid.vertices, dtype=np.float32),
        np.asarray(solid.faces, dtype=np.uint32),
    )


def _hfield_mesh(model, hfield: int) -> tuple[np.ndarray, np.ndarray]:
    """Triangulated height field: `hfield_size` = (x half, y half, top z, base z) in m."""
    nrow, ncol = model.hfield_nrow[hfield], model.hfield_ncol[hfield]
    sx, sy, sz, _ = model.hfield_size[hfield]
    adr = model.hfield_adr[hfield]
    heights = np.asarray(model.hfield_data[adr : adr + nrow * ncol]).reshape(nrow, ncol)
    x, y = np.meshgrid(np.linspace(-sx, sx, ncol), np.linspace(-sy, sy, nrow))
    vertices = np.stack([x, y, heights * sz], axis=-1).reshape(-1, 3)
    index = np.arange(nrow * ncol).reshape(nrow, ncol)
    a, b = index[:-1, :-1].ravel(), index[:-1, 1:].ravel()
    c, d = index[1:, :-1].ravel(), index[1:, 1:].ravel()
    faces = np.concatenate([np.stack([a, b, d], 1), np.stack([a, d, c], 1)])
    return vertices.astype(np.float32), faces.astype(np.uint32)


def geom_rgba(model, geom: int) -> np.ndarray:
    material = model.geom_matid[geom]
    rgba = model.mat_rgba[material] if material >= 0 else model.geom_rgba[geom]
    return np.asarray(rgba, dtype=np.float32)


def drawn_geoms(model) -> list[int]:
    """Geoms in the viewer's default groups with some opacity (all geoms if none are)."""
    shown = [
        g
        for g in range(model.ngeom)
        if model.geom_group[g] in VISIBLE_GROUPS and geom_rgba(model, g)[3] > 0
    ]
    return shown or list(range(model.ngeom))


def wxyz_to_xyzw(quat_wxyz: np.ndarray) -> np.ndarray:
    """MuJoCo's (w, x, y, z) quaternions as rerun's (x, y, z, w), along the last axis."""
    quat = np.asarray(quat_wxyz, dtype=float)
    return np.concatenate([quat[..., 1:], quat[..., :1]], axis=-1)
