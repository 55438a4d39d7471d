"""Exact clearance of an arm among obstacles with python-fcl: robot-scene distance and self-collision.

Boxes, cylinders and spheres are fcl's primitives (exact distance and depth), meshes its BVH models.
clearance(q) = min over links and obstacles of the fcl distance (metres) when no two non-adjacent links touch,
else 0. fcl gives primitives a negative penetration depth but a triangle mesh 0 when it penetrates, so
"in collision" is clearance <= 0, never a depth.
"""

from __future__ import annotations

from dataclasses import dataclass

import fcl
import numpy as np

from pnmp.robots.arm import SerialArm
from pnmp.solids import Obstacles, Solid


def _geometry(shape: Solid) -> tuple[fcl.CollisionGeometry, np.ndarray]:
    """An fcl geometry and its pose in the parent frame (meshes carry their pose in their vertices)."""
    if shape.kind == "sphere":
        return fcl.Sphere(*shape.params), shape.pose
    if shape.kind == "box":
        return fcl.Box(*shape.params), shape.pose
    if shape.kind == "cylinder":
        return fcl.Cylinder(*shape.params), shape.pose
    bvh = fcl.BVHModel()
    bvh.beginModel(len(shape.mesh.vertices), len(shape.mesh.faces))
    bvh.addSubModel(np.asarray(shape.mesh.vertices, float), np.asarray(shape.mesh.faces, np.int32))
    bvh.endModel()
    return bvh, np.eye(4)


def _transform(pose: np.ndarray) -> fcl.Transform:
    return fcl.Transform(pose[:3, :3], pose[:3, 3])


@dataclass(frozen=True)
class LinkGeometries:
    """The arm's fcl geometries, link -> [(geometry, pose in the link's frame)]: built once per robot and
    shared by the checkers of all its environments (a mesh's BVH is most of a checker's memory)."""

    shapes: dict[str, list[tuple[fcl.CollisionGeometry, np.ndarray]]]

    @classmethod
    def of(cls, arm: SerialArm) -> LinkGeometries:
        return cls({link: [_geometry(shape) for shape in shapes] for link, shapes in arm.shapes.items()})


class FclArmChecker:
    """The arm's collision objects and a broad-phase manager of the scene's obstacles (world frame)."""

    def __init__(self, arm: SerialArm, obstacles: Obstacles, links: LinkGeometries | None = None):
        self.arm = arm
        # keep references to every geometry: fcl objects do not own them from Python's point of view
        placed = [(fcl.Box(*(2 * h)), fcl.Transform(np.asarray(c, float))) for c, h in zip(obstacles.centers, obstacles.halves)]
        placed += [(geom, _transform(pose)) for geom, pose in map(_geometry, obstacles.solids)]
        self._geoms = [g for g, _ in placed]
        self._obstacles = [fcl.CollisionObject(g, t) for g, t in placed]
        self.scene = fcl.DynamicAABBTreeCollisionManager()
        self.scene.registerObjects(self._obstacles)
        self.scene.setup()
        self.objects: dict[str, list[tuple[fcl.CollisionObject, np.ndarray]]] = {}
        for link, shapes in (links or LinkGeometries.of(arm)).shapes.items():
            for geom, local in shapes:
                self._geoms.append(geom)
                self.objects.setdefault(link, []).append((fcl.CollisionObject(geom), local))
        self.robot = fcl.DynamicAABBTreeCollisionManager()
        self.robot.registerObjects([o for objs in self.objects.values() for o, _ in objs])
        self.robot.setup()
        # the object pairs of each pair of links that must not touch, in ``arm.self_pairs``' order
        self._link_pairs = [[(a, b) for a, _ in self.objects[la] for b, _ in self.objects[lb]] for la, lb in arm.self_pairs]
        self._pairs = [pair for pairs in self._link_pairs for pair in pairs]
        self._links, self._link_names = arm.links, arm.self_pairs

    def _place(self, poses: dict[str, np.ndarray], i: int) -> None:
        for link, objs in self.objects.items():
            for obj, local in objs:
                obj.setTransform(_transform(poses[link][i] @ local))
        self.robot.update()

    def _self_collides(self) -> bool:
        request, result = fcl.CollisionRequest(), fcl.CollisionResult()
        return any(fcl.collide(a, b, request, result) for a, b in self._pairs)

    def clearance_of_poses(self, poses: dict[str, np.ndarray]) -> np.ndarray:
        """Clearance (metres) of N configurations given as link poses (link -> (N, 4, 4))."""
        n = len(next(iter(poses.values())))
        out = np.empty(n)
        request = fcl.DistanceRequest(enable_signed_distance=True)
        for i in range(n):
            self._place(poses, i)
            data = fcl.DistanceData(request, fcl.DistanceResult())
            self.robot.distance(self.scene, data, fcl.defaultDistanceCallback)
            d = data.result.min_distance
            out[i] = min(d, 0.0) if d > 0 and self._self_collides() else d
        return out

    def link_distances(self, q: np.ndarray, links: np.ndarray) -> np.ndarray:
        """fcl's distance (metres) of link ``links[i]`` (its index in ``arm.links``) at configuration q[i] to the
        scene, (N,): the robot-scene distance of :meth:`clearance` restricted to one link's objects."""
        poses = self._poses(q)
        request = fcl.DistanceRequest(enable_signed_distance=True)
        out = np.full(len(q), np.inf)
        for i, l in enumerate(np.asarray(links).tolist()):
            link = self._links[l]
            for obj, local in self.objects.get(link, []):
                obj.setTransform(_transform(poses[link][i] @ local))
                data = fcl.DistanceData(request, fcl.DistanceResult())
                self.scene.distance(obj, data, fcl.defaultDistanceCallback)
                out[i] = min(out[i], data.result.min_distance)
        return out

    def _poses(self, q: np.ndarray) -> dict[str, np.ndarray]:
        return {k: v.double().numpy() for k, v in self.arm.link_poses(q).items()}

    def clearance(self, q: np.ndarray) -> np.ndarray:
        """Clearance (metres) of normalised configurations ``q`` (N, dof)."""
        return self.clearance_of_poses(self._poses(q))

    def is_free(self, q: np.ndarray) -> np.ndarray:
        """Whether each configuration is out of collision, (N,) bool: fcl's collision test (no distance),
        several times cheaper than :meth:`clearance` (for the planners' validity checks)."""
        poses = self._poses(q)
        out = np.empty(len(q), bool)
        for i in range(len(q)):
            self._place(poses, i)
            data = fcl.CollisionData(fcl.CollisionRequest(), fcl.CollisionResult())
            self.robot.collide(self.scene, data, fcl.defaultCollisionCallback)
            out[i] = not data.result.is_collision and not self._self_collides()
        return out

    def free_where_posed(self, poses: dict[str, np.ndarray], scene_links: np.ndarray, link_pairs: np.ndarray) -> np.ndarray:
        """:meth:`is_free` with only some of its tests, of configurations given as link poses (link ->
        (N, 4, 4), float64): configuration i is free unless a link l with ``scene_links[i, l]``
        (``arm.links``' order) touches the scene or a pair k with ``link_pairs[i, k]`` (``arm.self_pairs``'
        order) touches; the tests not asked for are taken as passed (a caller that has proven them). Only the
        links tested are placed, their objects' poses composed for every configuration at once."""
        index = {link: l for l, link in enumerate(self._links)}
        pair_links = np.array([[index[a], index[b]] for a, b in self._link_names], int).reshape(-1, 2)
        needed = scene_links.copy()
        for side in (0, 1):
            np.logical_or.at(needed, (slice(None), pair_links[:, side]), link_pairs)
        placed = {}
        for l in np.flatnonzero(needed.any(0)).tolist():
            worlds = [(obj, poses[self._links[l]] @ local) for obj, local in self.objects[self._links[l]]]
            placed[l] = [(obj, np.ascontiguousarray(w[:, :3, :3]), np.ascontiguousarray(w[:, :3, 3]))
                         for obj, w in worlds]
        request = fcl.CollisionRequest()
        out = np.ones(len(scene_links), bool)
        for i, (need, links, pairs) in enumerate(zip(needed.tolist(), scene_links.tolist(), link_pairs.tolist())):
            for l, yes in enumerate(need):
                if yes:
                    for obj, rotation, translation in placed[l]:
                        obj.setRotation(rotation[i])   # with setTranslation, 2 us less than a Transform
                        obj.setTranslation(translation[i])
            out[i] = not (any(self._touches_scene(obj, request) for l, yes in enumerate(links) if yes
                              for obj, _, _ in placed[l])
                          or any(fcl.collide(x, y, request, fcl.CollisionResult())
                                 for k, yes in enumerate(pairs) if yes for x, y in self._link_pairs[k]))
        return out

    def _touches_scene(self, obj: fcl.CollisionObject, request: fcl.CollisionRequest) -> bool:
        data = fcl.CollisionData(request, fcl.CollisionResult())
        self.scene.collide(obj, data, fcl.defaultCollisionCallback)
        return data.result.is_collision
