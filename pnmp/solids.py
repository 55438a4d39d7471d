"""Solids: boxes, cylinders, spheres and triangle meshes at a pose, and a world of them.

A solid's ``pose`` maps its own frame to its parent's (a link's, or the world's). Exact signed distance
of the primitives at a point p, with u = R^T (p - t) the point in the solid's frame:
    box (sides s):             q = |u| - s / 2,  sdf = |max(q, 0)| + min(max_i q_i, 0)
    cylinder (radius r, length l, axis z):  q = (|u_xy| - r, |u_z| - l / 2), the same formula in 2-D
    sphere (radius r):         sdf = |u| - r
A mesh has no closed form: the world's exact distance covers its primitives only (``analytic``), and a
mesh's distance is read from its surface where a grid is filled (``pnmp.geometry.sdf_grid``).

:class:`Obstacles` keeps the axis-aligned boxes apart as arrays (centres, half sides): their distance is
the compiled box kernel (``pnmp.boxes``) and their grid is filled separably; every other solid
goes through its own formula above.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import trimesh

from pnmp.bounds import MAX_COORDINATE
from pnmp.boxes import box_signed_distance
from pnmp.errors import PnmpError

PRIMITIVES = ("box", "cylinder", "sphere")
CYLINDER_SECTIONS = 24   # of a cylinder's drawn and ball-fitted surface (its distance is exact)


def check_vertices(mesh: trimesh.Trimesh, where: Path | str) -> None:
    """A one-line error when a vertex is not finite or lies farther than ``MAX_COORDINATE`` from the origin."""
    bad = ~(np.abs(mesh.vertices) <= MAX_COORDINATE).all(axis=1)
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise PnmpError(f"{where}: vertex {k} {mesh.vertices[k].tolist()}: expected finite coordinates of at most "
                        f"{MAX_COORDINATE:g}")


def primitive_mesh(kind: str, params: tuple[float, ...]) -> trimesh.Trimesh:
    """The surface of a primitive in its own frame (box: sides; cylinder: radius, length; sphere: radius).
    A cylinder's prism circumscribes it (radius r / cos(pi / sections)), so that balls covering the prism
    cover the cylinder that fcl tests."""
    if kind == "box":
        return trimesh.creation.box(extents=params)
    if kind == "cylinder":
        outer = params[0] / np.cos(np.pi / CYLINDER_SECTIONS)
        return trimesh.creation.cylinder(radius=outer, height=params[1], sections=CYLINDER_SECTIONS)
    return trimesh.creation.icosphere(subdivisions=2, radius=params[0])


@dataclass(frozen=True)
class Solid:
    """One solid: ``kind`` "box" | "cylinder" | "sphere" | "mesh", its ``params`` (box: sides; cylinder:
    radius, length; sphere: radius; mesh: ()), its ``pose`` (4, 4) in the parent frame, and its surface
    ``mesh`` in the parent frame (the pose applied)."""

    name: str
    kind: str
    params: tuple[float, ...]
    pose: np.ndarray
    mesh: trimesh.Trimesh

    @classmethod
    def primitive(cls, name: str, kind: str, params: tuple[float, ...], pose: np.ndarray) -> Solid:
        mesh = primitive_mesh(kind, params)
        mesh.apply_transform(pose)
        return cls(name, kind, tuple(float(p) for p in params), np.asarray(pose, float), mesh)

    @classmethod
    def of_mesh(cls, name: str, mesh: trimesh.Trimesh, pose: np.ndarray) -> Solid:
        """A mesh given in its own frame, placed at ``pose``."""
        placed = mesh.copy()
        placed.apply_transform(pose)
        return cls(name, "mesh", (), np.asarray(pose, float), placed)

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        """Exact signed distance of a primitive at parent-frame ``points`` (N, 3) (module docstring)."""
        u = (np.asarray(points, float) - self.pose[:3, 3]) @ self.pose[:3, :3]
        if self.kind == "sphere":
            return np.linalg.norm(u, axis=1) - self.params[0]
        if self.kind == "box":
            q = np.abs(u) - np.asarray(self.params) / 2
        elif self.kind == "cylinder":
            q = np.stack([np.linalg.norm(u[:, :2], axis=1) - self.params[0], np.abs(u[:, 2]) - self.params[1] / 2], 1)
        else:
            raise ValueError(f"solid {self.name}: a mesh has no analytic distance")
        return np.linalg.norm(np.maximum(q, 0), axis=1) + np.minimum(q.max(1), 0)

    @property
    def bounds(self) -> np.ndarray:
        """The exact axis-aligned bounds (2, 3) in the parent frame: a box's corners |R| s / 2 about its
        centre; a cylinder with axis a = R e_z reaches l/2 |a_i| + r sqrt(1 - a_i^2) along axis i."""
        r, t = self.pose[:3, :3], self.pose[:3, 3]
        if self.kind == "box":
            reach = np.abs(r) @ (np.asarray(self.params) / 2)
        elif self.kind == "cylinder":
            a = r[:, 2]
            reach = self.params[1] / 2 * np.abs(a) + self.params[0] * np.sqrt(np.clip(1 - a**2, 0, 1))
        elif self.kind == "sphere":
            reach = np.full(3, self.params[0])
        else:
            return np.asarray(self.mesh.bounds, float)
        return np.stack([t - reach, t + reach])

    @property
    def thickness(self) -> float:
        """The solid's thinnest extent: a box's smallest side, a cylinder's min(2 r, l), a sphere's 2 r; 0
        for a mesh (unknown: a hollow mesh is thinner than its bounds)."""
        if self.kind == "box":
            return min(self.params)
        if self.kind == "cylinder":
            return min(2 * self.params[0], self.params[1])
        if self.kind == "sphere":
            return 2 * self.params[0]
        return 0.0


@dataclass(frozen=True)
class Obstacles:
    """A world of solids (world frame, metres): axis-aligned boxes as arrays (M, 3) of centres and half
    sides, and every other solid in ``solids``."""

    centers: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    halves: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    solids: tuple[Solid, ...] = ()

    @classmethod
    def of(cls, solids: list[Solid]) -> Obstacles:
        """The solids, the unrotated boxes among them moved to the arrays."""
        is_aligned = [s.kind == "box" and np.allclose(s.pose[:3, :3], np.eye(3), atol=1e-12) for s in solids]
        aligned = [s for s, a in zip(solids, is_aligned) if a]
        rest = tuple(s for s, a in zip(solids, is_aligned) if not a)
        return cls(np.array([s.pose[:3, 3] for s in aligned], float).reshape(-1, 3),
                   np.array([s.params for s in aligned], float).reshape(-1, 3) / 2, rest)

    @property
    def analytic(self) -> bool:
        """Whether :meth:`signed_distance` is exact everywhere (no meshes)."""
        return all(s.kind in PRIMITIVES for s in self.solids)

    @property
    def count(self) -> int:
        return len(self.centers) + len(self.solids)

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        """The union's exact signed distance at ``points`` (N, 3): the minimum over the boxes and the
        primitive solids (an error where meshes are present: see ``analytic``)."""
        points = np.asarray(points, float)
        out = box_signed_distance(points, self.centers, self.halves) if len(self.centers) else np.full(len(points), np.inf)
        for s in self.solids:
            np.minimum(out, s.signed_distance(points), out=out)
        return out

    @property
    def bounds(self) -> np.ndarray:
        """Axis-aligned bounds (2, 3) of every obstacle."""
        parts = [np.stack([self.centers - self.halves, self.centers + self.halves])] if len(self.centers) else []
        parts += [s.bounds[:, None] for s in self.solids]
        if not parts:   # an empty world: any grid reads the margin
            return np.zeros((2, 3))
        both = np.concatenate(parts, axis=1)
        return np.stack([both[0].min(0), both[1].max(0)])

    @property
    def thickness(self) -> float:
        """The thinnest extent of any obstacle (``Solid.thickness``; a box's smallest side)."""
        sides = [float(self.halves.min() * 2)] if len(self.halves) else []
        return min(sides + [s.thickness for s in self.solids])

    def fingerprint(self) -> list[np.ndarray]:
        """Arrays that determine the obstacles (for cache keys)."""
        out = [self.centers, self.halves]
        for s in self.solids:
            out += [s.pose, np.asarray(s.params, float), np.asarray(s.mesh.vertices), np.asarray(s.mesh.faces)]
        return out
