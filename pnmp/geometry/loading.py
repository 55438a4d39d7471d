"""Reading a user's mesh (OBJ, PLY, STL, GLB) or point cloud (PLY, XYZ, NPY), with one-line errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

from pnmp.errors import PnmpError, one_line
from pnmp.bounds import MAX_COORDINATE
from pnmp.solids import check_vertices

MESH_FORMATS = (".obj", ".ply", ".stl", ".glb")
POINT_FORMATS = (".ply", ".xyz", ".npy")


def _check_file(path: Path, formats: tuple[str, ...], what: str) -> None:
    if path.suffix.lower() not in formats:
        raise PnmpError(f"{path}: unsupported {what} format {path.suffix or '(none)'!r} (use {', '.join(formats)})")
    if not path.is_file():
        raise PnmpError(f"{path}: {what} file not found")
    if path.stat().st_size == 0:
        raise PnmpError(f"{path}: {what} file is empty")


def load_mesh(path: Path) -> trimesh.Trimesh:
    """All triangles of the file as one mesh (a GLB scene is flattened), duplicate vertices merged."""
    _check_file(path, MESH_FORMATS, "mesh")
    try:
        mesh = trimesh.load(path, force="mesh", process=False)
    except Exception as exc:  # trimesh raises many kinds of errors for bad files
        raise PnmpError(f"{path}: cannot read the mesh: {one_line(exc)}") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise PnmpError(f"{path}: the file holds no triangles")
    check_vertices(mesh, path)
    mesh.process()
    mesh.merge_vertices()
    mesh.update_faces(mesh.nondegenerate_faces())
    if len(mesh.faces) == 0:
        raise PnmpError(f"{path}: every triangle is degenerate (zero area)")
    return mesh


def load_points(path: Path) -> np.ndarray:
    """The (N, 3) points of a PLY (its vertices), XYZ (whitespace columns x y z [...]) or NPY file of numbers;
    points with a coordinate that is not finite are dropped, and one farther than MAX_COORDINATE is an error."""
    _check_file(path, POINT_FORMATS, "point cloud")
    try:
        if path.suffix.lower() == ".npy":
            points = np.load(path, allow_pickle=False)
        elif path.suffix.lower() == ".xyz":
            points = np.loadtxt(path, ndmin=2)[:, :3]
        else:
            points = np.asarray(trimesh.load(path, process=False).vertices)
    except Exception as exc:
        raise PnmpError(f"{path}: cannot read the point cloud: {one_line(exc)}") from None
    if points.dtype.kind not in "iuf":
        raise PnmpError(f"{path}: expected an array of numbers, got dtype {points.dtype}")
    points = np.asarray(points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3:
        raise PnmpError(f"{path}: expected points of shape (N, 3), got {points.shape}")
    points = points[np.isfinite(points).all(axis=1)]
    if len(points) == 0:
        raise PnmpError(f"{path}: the file holds no points with finite coordinates")
    far = np.flatnonzero(np.abs(points).max(axis=1) > MAX_COORDINATE)
    if len(far):
        raise PnmpError(f"{path}: point {points[far[0]].tolist()}: expected coordinates of at most {MAX_COORDINATE:g}")
    return points


def normalisation(path: Path, vertices: np.ndarray, squash_axes: bool) -> tuple[np.ndarray, np.ndarray]:
    """(centre, scale) with x_n = (x - centre) * scale mapping the bounds into [-0.5, 0.5]^3: one scale for
    all axes (aspect ratio kept), or one per axis with ``squash_axes``. A flat input has no volume."""
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    extent = hi - lo
    if extent.max() <= 0 or (extent.min() <= 1e-9 * extent.max()):
        raise PnmpError(f"{path}: the geometry has no volume (bounding box extents {extent.round(6).tolist()})")
    scale = 1.0 / extent if squash_axes else np.full(3, 1.0 / extent.max())
    return (lo + hi) / 2, scale
