"""Whether the speed model S* = clip(d, d_min, d_max) / d_max keeps obstacles obstacles, and a d_min that does.

Inside an obstacle S* is rho = d_min / d_max, not zero: a path through an obstacle is slow, not forbidden,
and where going round is long enough, the S*-optimal path goes through a wall. Write a path's time as its
length plus its excess, the integral of 1/S* - 1 along it, between ends a, b with clearance >= d_max (the
test queries'). A path that passes through an obstacle whose least crossing length in C-space is w (a
box: its smallest side along an axis on which both its faces lie inside the workspace) spends a length
>= w inside it, excess 1/rho - 1 per unit; it also crosses the band 0 < d < d_max on each side, and with
d K-Lipschitz in C-space (a point robot: K = 1) that costs at least the integral of
d_max / clip(x, d_min, d_max) - 1 over x in (0, d_max), divided by K, each time. Its excess is at least

    X(rho) = w (1/rho - 1) + 2 (d_max / K) ln(1/rho).

Going round, the excess is E(a, b) = T_free(a, b) - |a - b| (T_free: the travel time with obstacles
impassable), at most E*. Two tests:

- **sufficient**: X(rho) >= E*. Then no path through an obstacle is faster than the best way round, for
  any pair. It needs no FMM, so it also covers arms. For a point robot in 2-D or 3-D, E* is measured by
  fast marching with obstacle nodes blocked (:class:`GridTimes`, sweeps that look for the worst pair; a
  measured E* can miss a pair that is worse, which :data:`MARGIN` covers); a mesh or point cloud has no
  known w (0: the band alone). For an arm, E* is an assumption, sqrt(dof), the C-space's diagonal (no
  free path takes longer than the straight distance plus the diagonal); w = min(w_box + 2 r, 2 s) / K
  with r and s the least covering and self-collision ball radii (a ball passes a box of side w_box
  over w_box + 2 r, two balls pass each other over 2 (s + s') with twice a ball's speed), K the largest
  Frobenius norm of a ball centre's Jacobian in normalised joints at seeded configurations, and the band
  term halved (the self-collision distance moves with two balls).
- **exact** (2-D and 3-D point robots, on the grid, from the sweeps' sources to every valid node): fast
  marching on S* against fast marching on the same S* with obstacle nodes blocked; a node that S*
  reaches more than :data:`TOLERANCE` sooner is a pair for which crossing is cheaper than going round.
  Exact for those pairs up to the grid, with no bound involved.

Policy (:func:`speed_model`): without d_min in the scene file, the largest rung of :data:`LADDER` (the
paper's d_max / 10 and below) that passes a test at MARGIN times itself (twice as fast inside obstacles as
the value used) is chosen. A scene file's own d_min is checked as it is (the sufficient test first, then
the exact one) and refused, with the chosen value to set, when it fails both. ``speed_check: false`` keeps
the file's d_min, or the paper's d_max / 10, unchecked; a robot's scene is not checked unless it sets
``speed_check: true`` (:func:`checked`).
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from pnmp.atomic import write_json
from pnmp.errors import PnmpError
from pnmp.grid import Grid

if TYPE_CHECKING:
    from pnmp.robots.arm import SerialArm
    from pnmp.scenes.scene_config import SceneConfig


class Scene(Protocol):
    """What the check reads of a scene being built (``pnmp.scenes.scene.SceneParts``)."""

    config: SceneConfig
    envs: tuple
    source: Path
    robot: SerialArm | None
    cache_dir: Path | None

    @property
    def name(self) -> str: ...

    @property
    def dim(self) -> int: ...

    @property
    def d_max(self) -> float: ...

PAPER_RATIO = 0.1                  # the paper's d_min / d_max
LADDER = (0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001)   # the d_min / d_max that choose() tries, largest first
MARGIN = 2.0                       # a chosen rung passes the tests at this many times itself
TOLERANCE = 0.01                   # exact test: T on S* this much below T round obstacles is a crossing
SWEEPS = 4                         # fast marchings that look for E*, at least 2 per environment
NODE_BUDGET = {2: 2**16, 3: 2**18}  # grid nodes of the exact test (more where the thinnest wall needs them)
ARM_CONFIGURATIONS = 512           # arm: seeded configurations at which K is estimated
CHECK_VERSION = 1                  # part of the cache key: raise it when the tests change


def crossing_excess(rho: float, thickness: float, band: float) -> float:
    """X(rho) = w (1/rho - 1) + 2 b ln(1/rho): the least excess time of a path that crosses an obstacle of
    C-space thickness w between ends of clearance >= d_max, with b = d_max / K."""
    return thickness * (1 / rho - 1) + 2 * band * math.log(1 / rho)


@dataclass(frozen=True)
class SpeedModel:
    """The d_min a scene's S* uses and how it was decided: ``source`` "chosen" (by :func:`speed_model`),
    "set" (the scene file's, checked), "unchecked" (the file's, ``speed_check: false``) or "paper" (d_max
    / 10, ``speed_check: false``); ``test`` "exact", "sufficient" or "none"; ``safe_d_min``, the value to
    set, when the file's own d_min fails."""

    d_min: float
    d_max: float
    source: str
    test: str
    excess: float | None = None        # E*, the largest excess of going round
    thickness: float | None = None     # w, the thinnest obstacle (C-space)
    safe_d_min: float | None = None

    @property
    def safe(self) -> bool:
        return self.safe_d_min is None

    def describe(self) -> str:
        """One line for the log: the speed model, its d_min, how it came and by which test."""
        how = {"chosen": "chosen automatically", "set": "from the scene file", "unchecked":
               "from the scene file, unchecked (speed_check off)", "paper": "the paper's (speed_check off)"}
        test = {"exact": ", passes the exact test (FMM on S*)", "sufficient": ", passes the sufficient condition",
                "none": ""}
        found = f"; E* {self.excess:.3g}, w {self.thickness:.3g}" if self.excess is not None else ""
        return (f"S* = clip(d, d_min, d_max) / d_max with d_min {self.d_min:.3g} = d_max / {self.d_max / self.d_min:.4g}, {how[self.source]}{test[self.test]}"
                f"{found}")

    def params(self) -> dict[str, Any]:
        """What MLflow and the metrics record: d_min, its ratio to d_max, source and test."""
        return {"d_min": self.d_min, "d_min_ratio": self.d_min / self.d_max, "d_min_source": self.source,
                "d_min_test": self.test}


@dataclass
class Tests:
    """The two tests of one scene: the sufficient condition X(rho) >= E*, and the exact test on the grid
    (``exact``: rho -> passes, None where there is none)."""

    excess: float
    thickness: float
    band: float
    exact: Callable[[float], bool] | None = None

    def sufficient(self, rho: float) -> bool:
        return crossing_excess(rho, self.thickness, self.band) >= self.excess

    def passes(self, rho: float) -> str | None:
        """The test that ``rho`` passes ("sufficient" tried first), else None."""
        if self.sufficient(rho):
            return "sufficient"
        return "exact" if self.exact is not None and self.exact(rho) else None

    def choose(self) -> tuple[float, str] | None:
        """The largest rung that passes at MARGIN times itself, and the test; None when none does. Both
        tests get easier as rho falls, so the exact one is bisected between the top and the sufficient
        condition's rung."""
        known = next((i for i, r in enumerate(LADDER) if self.sufficient(MARGIN * r)), len(LADDER))
        if self.exact is None or known == 0:
            return (LADDER[known], "sufficient") if known < len(LADDER) else None
        lo, hi = -1, known       # rungs <= lo fail (or are untried), rung hi passes (or is past the end)
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if self.exact(MARGIN * LADDER[mid]):
                hi = mid
            else:
                lo = mid
        if hi == len(LADDER):
            return None
        return LADDER[hi], "sufficient" if hi == known else "exact"


# ------------------------------------------------------------------------------------- point robots
def box_thickness(envs: tuple, half: float = 0.5) -> float | None:
    """The smallest side of any box, over the axes along which a path can pass through it: those on
    which the box, cut to the workspace [-half, half]^dim, ends inside it at both sides (inf without such
    a side). None when an environment is not made of boxes."""
    sides = [math.inf]
    for env in envs:
        if not hasattr(env, "halves"):
            return None
        lo = np.clip(env.centers - env.halves, -half, half)
        hi = np.clip(env.centers + env.halves, -half, half)
        inner = (lo > -half) & (hi < half)
        sides.extend((hi - lo)[inner & (hi > lo).all(axis=1, keepdims=True)])
    return float(min(sides))


def free_box(env, dim: int, n: int = 33) -> tuple[np.ndarray, np.ndarray]:
    """The bounding box of the free nodes of an n^dim grid, one spacing wider, within the workspace."""
    grid = Grid.cube(n, dim)
    nodes = grid.nodes()
    free = nodes[env.signed_distance(nodes) > 0]
    if not len(free):
        return np.full(dim, -0.5), np.full(dim, 0.5)
    h = 1 / (n - 1)
    return np.maximum(free.min(0) - h, -0.5), np.minimum(free.max(0) + h, 0.5)


class GridTimes:
    """Travel times on a grid over the free space of each environment: spacing at most half the thinnest
    box (so that a wall blocks the grid) and d_max / 4 where :data:`NODE_BUDGET` allows; sources and
    targets are the nodes with clearance >= d_max. ``resolved`` is False when the thinnest box needs more
    than 8 times the budget (the grid tests do not apply there).

    E* (``excess``) is found by sweeps: from a seeded random source, then from the node where its excess
    T_free - |a - b| is largest (the far end of the worst pair, as a double sweep finds a graph's
    diameter), :data:`SWEEPS` fast marchings in all and at least 2 per environment; the exact test
    starts from the same sources."""

    def __init__(self, scene: Scene, thickness: float | None, seed: int = 0):
        self.d_max = scene.d_max
        self.sources: list[tuple[Grid, np.ndarray, np.ndarray, np.ndarray]] = []   # grid, d, valid, source
        self.resolved = True
        self.excess = 0.0
        per_env = max(2, math.ceil(SWEEPS / len(scene.envs)))
        for e, env in enumerate(scene.envs):
            lower, upper = free_box(env, scene.dim)
            extent = upper - lower
            h = max(scene.d_max / 4, float(np.prod(extent) / NODE_BUDGET[scene.dim]) ** (1 / scene.dim))
            if thickness is not None and math.isfinite(thickness):
                h = min(h, thickness / 2)
            shape = tuple(int(s) for s in np.ceil(extent / h).astype(int) + 1)
            if int(np.prod(shape)) > 8 * NODE_BUDGET[scene.dim]:
                self.resolved = False
                return
            grid = Grid(tuple(lower), tuple(upper), shape)
            d = grid.sample(env.signed_distance)
            valid = d >= scene.d_max
            targets = grid.nodes()[valid.reshape(-1)]
            rng = np.random.default_rng([seed, e])
            for k in range(per_env if len(targets) else 0):
                source = targets[rng.integers(len(targets))] if k % 2 == 0 else targets[worst]
                self.sources.append((grid, d, valid, source))
                t = self._times(grid, d, valid, source, LADDER[-1], blocked=True)
                gap = np.where(np.isfinite(t), t - np.linalg.norm(targets - source, axis=1), -np.inf)
                worst = int(np.argmax(gap))
                self.excess = max(self.excess, float(gap[worst]))

    def _times(self, grid: Grid, d: np.ndarray, valid: np.ndarray, source: np.ndarray, rho: float,
               blocked: bool) -> np.ndarray:
        """T from ``source`` on S* at rho (obstacle nodes impassable when ``blocked``), at the valid nodes;
        with the smallest rung's band, T_free bounds every rung's (the band's speed falls with rho)."""
        speed = np.clip(d, rho * self.d_max, self.d_max) / self.d_max
        return grid.travel_time(speed, source, d <= 0 if blocked else None)[valid]

    def crossings(self, rho: float, first: bool = False) -> tuple[int, int]:
        """(pairs, valid pairs): the (source, valid node) pairs that S* at rho joins more than TOLERANCE
        sooner than the same S* with obstacles blocked (pairs only S* joins count too), and all of them;
        with ``first``, stop at the first source that has any."""
        crossing = total = 0
        for grid, d, valid, s in self.sources:
            free = self._times(grid, d, valid, s, rho, blocked=True)
            through = self._times(grid, d, valid, s, rho, blocked=False)
            crossing += int(np.sum(through < (1 - TOLERANCE) * free))
            total += len(free)
            if first and crossing:
                break
        return crossing, total


def point_tests(scene: Scene) -> Tests:
    """The tests of a point robot among boxes, a mesh or a point cloud."""
    thickness = box_thickness(scene.envs)
    if thickness == math.inf:   # no box to pass through: nothing to test
        return Tests(0.0, thickness, scene.d_max)
    grid = GridTimes(scene, thickness)
    w = thickness if thickness is not None else 0.0   # a mesh's or point cloud's: unknown, the band alone
    if not grid.resolved:    # walls too thin for the budget's grid: the sufficient condition, E* assumed
        return Tests(math.sqrt(scene.dim), w, scene.d_max)
    return Tests(grid.excess, w, scene.d_max, lambda rho: grid.crossings(rho, first=True)[0] == 0)


# ----------------------------------------------------------------------------------------------- arms
def arm_tests(scene: Scene, seed: int = 0) -> Tests:
    """The sufficient condition of an arm: w = min(w_box + 2 r_min, 2 s_min) / K, band d_max / (2 K) (the
    self distance moves with two balls), E* = sqrt(dof)."""
    import torch

    arm, env = scene.robot, scene.envs[0]
    rng = np.random.default_rng(seed)
    x = torch.as_tensor(rng.uniform(-0.5, 0.5, (ARM_CONFIGURATIONS, arm.dof)))
    step = 1e-4

    def centres(q: torch.Tensor) -> torch.Tensor:
        rotations, translations = arm.kinematics.poses(arm.joints(q), arm.links)
        return torch.cat([env.balls.world(rotations, translations, which) for which in ("cover", "self")])

    base = centres(x)
    jacobian_sq = sum((centres(x + step * torch.eye(arm.dof, dtype=x.dtype)[j]) - base).square().sum(1)
                      for j in range(arm.dof)) / step**2
    k = float(jacobian_sq.max().sqrt())
    thinnest = min((e.obstacles.thickness for e in scene.envs if e.obstacles.count), default=math.inf)
    w_box = thinnest + 2 * float(env.balls.radii.min())
    w_self = 2 * float(env.balls.self_radii.min())
    return Tests(math.sqrt(arm.dof), min(w_box, w_self) / k, scene.d_max / (2 * k))


# ------------------------------------------------------------------------------------------ the policy
def checked(cfg: SceneConfig) -> bool:
    """Whether the scene's S* is checked: ``speed_check`` where the file sets it, else for a point robot
    only. An arm's sufficient test rests on bounds (E* taken as sqrt(dof), the balls' largest speed K)
    loose enough that it refused every arm world tried (the UR5e cabinets: d_max / 1000; a MoveIt
    bookshelf: none down to d_max / 1000), so a robot keeps the paper's d_max / 10 unless its file asks."""
    return cfg.speed_check if cfg.speed_check is not None else cfg.robot is None


def _decide(scene: Scene) -> SpeedModel:
    cfg = scene.config
    if not checked(cfg):
        if cfg.d_min is None:
            return SpeedModel(PAPER_RATIO * cfg.d_max, cfg.d_max, "paper", "none")
        return SpeedModel(cfg.d_min, cfg.d_max, "unchecked", "none")
    tests = arm_tests(scene) if scene.robot is not None else point_tests(scene)
    found = dict(excess=tests.excess, thickness=tests.thickness)
    if cfg.d_min is not None:
        test = tests.passes(cfg.d_min / cfg.d_max)
        if test is not None:
            return SpeedModel(cfg.d_min, cfg.d_max, "set", test, **found)
    chosen = tests.choose()
    if chosen is None:
        raise PnmpError(f"{scene.source}: d_min: no value down to d_max * {LADDER[-1]:g} keeps S* from crossing "
                        f"obstacles (E* {tests.excess:.3g}, thinnest w {tests.thickness:.3g}); thicken the walls "
                        f"or set speed_check: false")
    rho, test = chosen
    if cfg.d_min is not None:
        return SpeedModel(cfg.d_min, cfg.d_max, "set", "none", safe_d_min=rho * cfg.d_max, **found)
    return SpeedModel(rho * cfg.d_max, cfg.d_max, "chosen", test, **found)


def _digest(scene: Scene) -> str | None:
    """A hash of what the verdict depends on: the scene's config and geometry, and CHECK_VERSION; None
    when an environment's geometry cannot be hashed."""
    h = hashlib.sha256(f"{CHECK_VERSION}".encode())
    h.update(scene.config.model_dump_json(include={"dim", "robot", "d_max", "d_min", "speed_check"}).encode())
    for env in scene.envs:
        arrays = (env.obstacles.fingerprint() if hasattr(env, "obstacles")   # an arm's environment
                  else [getattr(env, k) for k in ("centers", "halves", "distances") if hasattr(env, k)])
        if not arrays:
            return None
        for a in arrays:
            h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()[:16]


def speed_model(scene: Scene) -> SpeedModel:
    """The scene's speed model by :func:`_decide`, cached as JSON in ``scene.cache_dir`` (when given) under
    :func:`_digest`; a one-line error when the scene file's d_min lets S* cross obstacles."""
    key = _digest(scene) if scene.cache_dir is not None else None
    path = scene.cache_dir / f"speed-{scene.name}-{key}.json" if key is not None else None
    model = None
    if path is not None and path.is_file():
        try:
            model = SpeedModel(**json.loads(path.read_text()))
        except (ValueError, TypeError):
            model = None
    if model is None:
        model = _decide(scene)
        if path is not None:
            path.parent.mkdir(parents=True, exist_ok=True)
            write_json(path, asdict(model))
    if not model.safe:
        raise PnmpError(f"{scene.source}: d_min: {model.d_min:g} (d_max / {model.d_max / model.d_min:.3g}) makes "
                        f"crossing an obstacle cheaper than going round; set d_min: {model.safe_d_min:.3g} "
                        f"(or drop it), or speed_check: false to keep it")
    return model
