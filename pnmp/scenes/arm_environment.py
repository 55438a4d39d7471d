"""An arm among obstacles (``pnmp.solids``) as an Environment: configurations are the arm's
normalised joint angles.

``signed_distance`` is the fast batched approximation (balls covering the links against a grid of the
scene's signed distance, smaller balls for self-collision; metres, ``pnmp.geometry.link_spheres``), used
for sampling, labels and the speed oracle (``signed_distance_torch``), and by the planner for rows in
many environments at once (:func:`signed_distances`, in numpy); ``clearance`` is python-fcl's exact
robot-scene distance, 0 where two non-adjacent links touch. ``is_free`` gives fcl's collision test's
verdicts, asking fcl only about the links and link pairs that the covering balls do not prove free: the
same verdicts at a fraction of the cost. ``segments_free`` is the success check's segment test, by
conservative advancement from the balls' gaps (``pnmp.scenes.arm_segments``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import torch

from pnmp.robots.fcl_clearance import FclArmChecker, LinkGeometries
from pnmp.geometry.link_spheres import ArmBalls
from pnmp.geometry.sdf_grid import SdfGrid
from pnmp.robots.arm import SerialArm
from pnmp.robots.robot_config import RobotSpec
from pnmp.scenes import arm_segments
from pnmp.solids import Obstacles


@dataclass(frozen=True)
class ArmEnvironment:
    arm: SerialArm
    obstacles: Obstacles           # world frame, metres
    balls: ArmBalls
    grid: SdfGrid
    exact: FclArmChecker
    cap: float           # the approximation is capped at 2 d_max: beyond it only "far" matters
    # a proof of freedom needs the covering balls this far (metres) from the scene and from each other: room
    # for the balls' float32 gaps against fcl's float64
    proof_margin: float = 1e-4
    chunk: int = 4096    # configurations per pass: the temporaries stay in cache
                         # (docs/results.md#labelling-and-distance-benchmarks)
    check_chunk: int = 1024   # configurations per pass of the exact test (ball_gaps): its (ball pairs, N)
                              # float32 temporaries stay in cache (docs/results.md, "The arm's query with smoothing")
    verdicts: arm_segments.Verdicts = field(default_factory=arm_segments.Verdicts, compare=False, repr=False)

    @classmethod
    def build(cls, arm: SerialArm, obstacles: Obstacles, balls: ArmBalls, spec: RobotSpec,
              d_max: float, cache_dir: Path | None = None, links: LinkGeometries | None = None) -> ArmEnvironment:
        """The environment of ``obstacles``, its checker on the robot's shared fcl geometries ``links``
        (built for it when not given); a grid with rotated or round solids or meshes is cached in
        ``cache_dir`` when given (``SdfGrid.from_obstacles``)."""
        # the grid resolves distances up to the cap plus the largest ball's radius, so that no ball nearer
        # than the cap reads a saturated value
        margin = 2 * d_max + float(balls.radii.max())
        grid = SdfGrid.from_obstacles(obstacles, spec.sdf_resolution, margin, cache_dir)
        return cls(arm, obstacles, balls, grid, FclArmChecker(arm, obstacles, links), 2 * d_max)

    def scene_distance(self, q: np.ndarray) -> np.ndarray:
        """Robot-scene part of the approximation alone, (N,) metres."""
        return self._numpy(q, scene=True, own=False)

    def self_distance(self, q: np.ndarray) -> np.ndarray:
        """Self-collision part of the approximation alone, (N,) metres."""
        return self._numpy(q, scene=False, own=True)

    def signed_distance(self, q: np.ndarray) -> np.ndarray:
        return self._numpy(q, scene=True, own=True)

    def _numpy(self, q: np.ndarray, scene: bool, own: bool) -> np.ndarray:
        x = torch.as_tensor(np.asarray(q, dtype=np.float32).reshape(-1, self.arm.dof))
        return self.signed_distance_torch(x, scene, own).double().numpy()

    @torch.no_grad()
    def signed_distance_torch(self, x: torch.Tensor, scene: bool = True, own: bool = True) -> torch.Tensor:
        """min(robot-scene part (``scene``), self-collision part (``own``), ``cap``) at normalised
        configurations x (N, dof), float32 on the CPU -> (N,)."""
        x = x.detach().to(device="cpu", dtype=torch.float32)
        parts = [self._chunk(x[i : i + self.chunk], scene, own) for i in range(0, len(x), self.chunk)]
        return torch.cat(parts) if parts else torch.zeros(0)

    def _chunk(self, x: torch.Tensor, scene: bool, own: bool) -> torch.Tensor:
        return _distances((self,), x, np.zeros(len(x), np.int64), scene, own)

    def clearance(self, q: np.ndarray) -> np.ndarray:
        return self.exact.clearance(np.asarray(q, dtype=np.float64))

    def scene_bound(self, q: np.ndarray) -> np.ndarray:
        """A lower bound of the exact robot-scene distance, (N,) metres: the least of :meth:`link_bounds`."""
        return self.link_bounds(q).min(1)

    @torch.no_grad()
    def link_bounds(self, q: np.ndarray) -> np.ndarray:
        """A lower bound of each link's exact distance to the scene, (N, L) metres in ``arm.links``' order:
        min over the link's covering balls of sdf(c_k) - r_k, with the obstacles' exact signed distance at the
        balls' centres (uncapped), or, where meshes have no exact one, the grid's read (a lower bound, capped
        at its margin), less ``proof_margin``."""
        x = torch.as_tensor(np.asarray(q, dtype=np.float32).reshape(-1, self.arm.dof))
        radii = self.balls.radii.double().numpy()
        out = [np.zeros((0, len(self.arm.links)))]
        for i in range(0, len(x), self.chunk):
            rotations, translations = self.arm.kinematics.poses(self.arm.joints(x[i : i + self.chunk]), self.arm.links)
            world = self.balls.world(rotations, translations)                                   # (S, 3, N)
            if self.obstacles.analytic:
                centers = world.permute(2, 0, 1).double().numpy()                                  # (N, S, 3)
                sdf = self.obstacles.signed_distance(centers.reshape(-1, 3)).reshape(len(centers), -1).T
            else:
                sdf = self.grid(world).double().numpy()
            out.append(self.balls.arrays.per_link(sdf - radii[:, None]).T - self.proof_margin)
        return np.concatenate(out)

    def min_clearance(self, q: np.ndarray, chunk: int = 32) -> float:
        """min of :meth:`clearance` over the configurations ``q`` where all are free, exactly, with fcl's
        distance of few links at few of them: the (configuration, link) pairs in the order of
        :meth:`link_bounds`, a chunk at a time, until the next one's bound is no lower than the least link
        distance found (none after it can be lower; a free configuration's clearance is its least link's
        distance to the scene). Where some collide, the clearance (<= 0) of the first that does: fcl measures
        no depth between meshes (0), so a colliding path has no margin to rank, only its verdict."""
        q = np.asarray(q, dtype=np.float64).reshape(-1, self.arm.dof)
        free = self.is_free(q)
        if not free.all():
            return float(self.clearance(q[np.argmin(free)][None]).min())
        bound = self.link_bounds(q)
        flat = bound.reshape(-1)
        order = np.argsort(flat, kind="stable")
        best = np.inf
        for k in range(0, len(order), chunk):
            if flat[order[k]] >= best:
                break
            conf, link = np.divmod(order[k : k + chunk], bound.shape[1])
            best = min(best, float(self.exact.link_distances(q[conf], link).min()))
        return best

    def ball_gaps(self, q: np.ndarray) -> tuple[tuple[list[np.ndarray], list[np.ndarray]], np.ndarray, np.ndarray]:
        """For at most ``check_chunk`` configurations q (N, dof): one float64 kinematics pass in numpy (at the
        checker's small batches torch's cost per operation dominates), its link rotations and translations
        (which pose fcl), and from it the covering balls' float32 gaps per ball (S, N) and per ball pair of
        non-adjacent links (R, N) (``ArmBalls.ball_gaps``)."""
        exact = self.arm.kinematics.poses(self.arm.joints(np.asarray(q, dtype=np.float64)), self.arm.links)
        return exact, *self.balls.ball_gaps(self.balls.world(*exact), self.grid)

    def _unproven(self, balls: np.ndarray, pairs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The links the balls do not prove clear of the scene, (N, L) bool in ``arm.links``' order, the
        pairs of links they do not prove apart, (N, P) in ``arm.self_pairs``' order (a proof needs a gap above
        ``proof_margin``), and whether they prove each configuration free, (N,)."""
        links, own = self.balls.link_gaps(balls, pairs)
        links, own = (links <= self.proof_margin).T, (own <= self.proof_margin).T
        return links, own, ~(links.any(1) | own.any(1))

    def decide(self, exact: tuple[list[np.ndarray], list[np.ndarray]], balls: np.ndarray,
               pairs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """At the configurations of one :meth:`ball_gaps` pass: fcl's collision verdict (N,) bool, fcl asked
        only about the links and pairs that the balls do not prove, and whether the balls proved each."""
        links, own, proven = self._unproven(balls, pairs)
        free = proven.copy()
        rest = np.flatnonzero(~proven)
        if len(rest):
            poses = self.arm.pose_matrices(*([p[..., rest] for p in parts] for parts in exact))
            free[rest] = self.exact.free_where_posed(poses, links[rest], own[rest])
        return free, proven

    def _chunks(self, q: np.ndarray) -> list[np.ndarray]:
        q = np.asarray(q, dtype=np.float64).reshape(-1, self.arm.dof)
        return [q[i : i + self.check_chunk] for i in range(0, len(q), self.check_chunk)]

    def certainly_free(self, q: np.ndarray) -> np.ndarray:
        """Whether the covering balls prove each configuration free, (N,) bool."""
        return np.concatenate([np.zeros(0, bool)] + [self._unproven(*self.ball_gaps(part)[1:])[2]
                                                     for part in self._chunks(q)])

    def is_free(self, q: np.ndarray) -> np.ndarray:
        """fcl's collision verdict of each configuration, (N,) bool, fcl asked only what the balls leave
        unproven."""
        return np.concatenate([np.zeros(0, bool)] + [self.decide(*self.ball_gaps(part))[0] for part in self._chunks(q)])

    @cached_property
    def speeds(self) -> arm_segments.BallSpeeds:
        """How fast the covering balls can move per unit of each normalised joint (from the chain)."""
        return arm_segments.BallSpeeds.of(self.arm, self.balls)

    def segments_free(self, a: np.ndarray, b: np.ndarray, resolution: float, bound: float) -> np.ndarray:
        """Whether every point of each segment a_i -> b_i at ``resolution`` (largest joint step) is free by
        :meth:`is_free`, both ends within ``bound`` of 0 (``pnmp.scenes.arm_segments``)."""
        return arm_segments.segments_free(self, a, b, resolution, bound)


def signed_distances(envs: tuple[ArmEnvironment, ...], q: np.ndarray, env: np.ndarray) -> np.ndarray:
    """``signed_distance`` of each configuration q (N, dof) in its environment envs[env_i], (N,) metres, for
    environments of one arm and one set of balls, in numpy (float64 kinematics of the float32
    configurations: torch's cost per operation dominates at a planner's batches): the rows sorted by
    environment, then ``check_chunk`` at a time (the self-collision part's (ball pairs, N) temporaries stay
    in cache) the kinematics and the self-collision part of the whole chunk in one pass, the grid's read per
    environment's slice of it (rows in many environments cost about one pass, not one each)."""
    env = np.asarray(env, np.int64)
    order = np.argsort(env, kind="stable")
    x = np.asarray(q, dtype=np.float32).reshape(-1, envs[0].arm.dof)[order].astype(np.float64)
    out = np.empty(len(env))
    for i in range(0, len(x), envs[0].check_chunk):
        rows = order[i : i + envs[0].check_chunk]
        out[rows] = _distances(envs, x[i : i + envs[0].check_chunk], env[rows], True, True)
    return out


def _distances(envs: tuple[ArmEnvironment, ...], x, env: np.ndarray, scene: bool, own: bool):
    """min(robot-scene part, self-collision part, cap) of rows x (N, dof) in environments envs[env], ``env``
    sorted: a float32 torch tensor for float32 x (a float32 tensor), numpy float32 for numpy x (float64)."""
    first = envs[0]
    arm, balls = first.arm, first.balls
    numeric = isinstance(x, np.ndarray)
    lower = np.minimum if numeric else torch.minimum
    rotations, translations = arm.kinematics.poses(arm.joints(x), arm.links)
    d = np.full(len(x), first.cap, np.float32) if numeric else torch.full((len(x),), first.cap)
    if scene:
        world = balls.world(rotations, translations)
        bounds = [0, *(np.flatnonzero(np.diff(env)) + 1).tolist(), len(env)]
        for lo, hi in zip(bounds[:-1], bounds[1:]):
            d[lo:hi] = lower(d[lo:hi], balls.scene_distance(world[..., lo:hi], envs[int(env[lo])].grid))
    if own:
        d = lower(d, balls.self_distance(balls.world(rotations, translations, "self"), first.cap))
    return d
