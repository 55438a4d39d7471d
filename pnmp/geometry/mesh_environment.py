"""A user's mesh or point cloud as an environment: a precomputed distance grid for sampling and labels,
and the surface distance with an inside test for the exact clearance.

Sign: inside a watertight mesh is solid (negative), by ray parity. An open mesh (a scan) gets its unsigned
distance, negated where the chosen inside test (``winding`` number or ray ``parity``) says inside. A point
cloud has no inside: its distance is the unsigned distance to the points minus ``radius``.
"""

from __future__ import annotations

import hashlib
import json
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from pnmp.atomic import write_npz
from pnmp.geometry.surface_specs import MeshSpec, PointsSpec
from pnmp.grid import Grid

if TYPE_CHECKING:   # the mesh modules import trimesh (about 1 s), which scenes of boxes never need
    from pnmp.geometry.surface import SurfaceDistance

GRID_VERSION = 1   # part of the cache key: raise it when the way grids are computed changes


@dataclass(frozen=True)
class MeshEnvironment:
    grid: Grid                 # n^3 nodes over [-0.5, 0.5]^3
    distances: np.ndarray      # (n, n, n) float32, the signed distance at the grid's nodes
    exact: Callable[[np.ndarray], np.ndarray]

    def signed_distance(self, q: np.ndarray) -> np.ndarray:
        """Trilinear read of the precomputed grid (fast: for sampling and labels); the distance is
        1-Lipschitz, so it errs by at most sqrt(3) h / 2 (``Grid.error_bound``), less where it is smooth."""
        return self.grid.read(self.distances, q)

    def clearance(self, q: np.ndarray) -> np.ndarray:
        """Exact distance to the surface near it (sample distance further away), with the inside test."""
        return self.exact(np.asarray(q, np.float64))

    def is_free(self, q: np.ndarray) -> np.ndarray:
        return self.clearance(q) > 0


def _signed(surface: SurfaceDistance, inside: Callable[[np.ndarray], np.ndarray] | None, radius: float):
    def fn(q: np.ndarray) -> np.ndarray:
        d = surface(q) - radius
        if inside is not None:
            d = np.where(inside(q), -d, d)
        return d
    return fn


def _gridded(source: Path, spec: MeshSpec | PointsSpec, exact: Callable[[np.ndarray], np.ndarray],
             cache_dir: Path | None) -> MeshEnvironment:
    """The environment of ``exact`` with its values on the ``spec.grid``^3 cube grid, cached in
    ``cache_dir`` (when given) under a hash of the file, the spec and GRID_VERSION."""
    grid = Grid.cube(spec.grid, 3)
    settings = json.dumps({"spec": spec.model_dump(), "version": GRID_VERSION}, sort_keys=True)
    key = hashlib.sha256(source.read_bytes() + settings.encode()).hexdigest()
    path = cache_dir / f"{source.stem}-{key[:16]}.npz" if cache_dir is not None else None
    if path is not None and path.is_file():
        with np.load(path) as f:
            return MeshEnvironment(grid, f["values"], exact)
    values = grid.sample(exact, np.float32, progress=True, description=f"distance grid {spec.grid}^3")
    if path is not None:
        write_npz(path, values=values)
    return MeshEnvironment(grid, values, exact)


def mesh_environment(spec: MeshSpec, scene_dir: Path, cache_dir: Path | None = None) -> MeshEnvironment:
    from pnmp.geometry.loading import load_mesh, normalisation
    from pnmp.geometry.surface import SurfaceDistance, inside_test

    path = scene_dir / spec.path
    mesh = load_mesh(path)
    centre, scale = normalisation(path, np.asarray(mesh.vertices), spec.squash_axes)
    mesh.vertices = (np.asarray(mesh.vertices) - centre) * scale
    method = "parity" if mesh.is_watertight else spec.inside
    if not mesh.is_watertight:
        warnings.warn(f"{path}: the mesh is not watertight: unsigned distance, inside by {method}", stacklevel=2)
    spacing = 0.5 / (spec.grid - 1)
    surface = SurfaceDistance.of_mesh(mesh, spacing, refine=4 * spacing)
    exact = _signed(surface, inside_test(mesh, method), 0.0)
    return _gridded(path, spec, exact, cache_dir)


def points_environment(spec: PointsSpec, scene_dir: Path, cache_dir: Path | None = None) -> MeshEnvironment:
    from pnmp.geometry.loading import load_points, normalisation
    from pnmp.geometry.surface import SurfaceDistance

    path = scene_dir / spec.path
    points = load_points(path)
    centre, scale = normalisation(path, points, spec.squash_axes)
    exact = _signed(SurfaceDistance.of_points((points - centre) * scale), None, spec.radius)
    return _gridded(path, spec, exact, cache_dir)
