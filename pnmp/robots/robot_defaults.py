"""What a robot gets without a line of YAML: the planner's, the methods' and the run's settings derived by rule
from what its model provides, its number of planned joints d and the size of its motion L.

L is the largest displacement of any link point per unit of normalised configuration, the Lipschitz
constant of the forward kinematics x -> p(x) over the links' collision surfaces:
    L = max_{x, p} ||J_p(x)||_2,   J_p = dp/dx (3 x d), column k = (hi_k - lo_k) sum_i A_ik a_i x (p - o_i)
(a_i, o_i the world axis and origin of chain joint i, A the map from planned to chain joints; a prismatic
joint's column is its axis), taken at seeded random configurations over the corners of each collision
shape's bounding box in its link frame: J_p u is affine in p, so its norm is largest at a corner of any
box holding the shape, and the corners bound every point of the link. A point robot, whose configuration
is its position, has L = 1: the rules' constants are the point scenes' own settings read in units of
d_max / L (docs/reference.md, "What a robot gets").
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from pnmp.robots.arm import SerialArm

STEP_CLEARANCE = 0.3   # a gradient step (beta S) moves no point by more than 0.3 d_max, as beta = 0.03 at
                       # d_max 0.1 (demo2d, C3D, the planner's defaults) and 0.01 at 0.03 (maze6) do
BELLMAN_STEP_CLEARANCE = 3.0   # bellman's step (its lookahead's candidates, each segment-tested) moves no point
                               # by more than 3 d_max: its 0.1 is 1 (C3D, demo2d) to 3.3 (maze6) d_max on the
                               # point scenes, the top of that range
JOIN_STEPS = 2.0       # d_g: two shortest steps (the planner's defaults, C3D)
CROSSINGS = 7.0        # max_iters: seven diagonals sqrt(d) of the C-space in shortest steps (C3D 400 x 0.03
                       # = 6.9 sqrt(3), maze6 1000 x 0.01 = 7.1 sqrt(2))
RESTART_DIAGONAL = 0.1   # a stall restart jumps a tenth of the C-space's diagonal (bellman's 1.5 steps of
                         # 0.1 on the point scenes: 0.09-0.11 of sqrt(2) or sqrt(3))
POINT_DIM = 2          # the presets' data and epochs are those of a 2-D point scene
ROBOT_BAND_FRACTION = 0.5   # of the starts drawn in the band d_min < d < d_max, the rest anywhere
CANDIDATES_PER_START = 10   # candidates drawn per sampling batch: at most ten per band start wanted
LEAST_BATCH = 1000          # data.candidate_batch's lower limit
FOURIER_STD = 0.5           # the paper's, beyond two dimensions (a larger std starts with a Laplacian term
                            # far too large in 3-D)
ROBOT_PICTURES = 2     # path pictures of a robot: a strip of arm frames each


@dataclass(frozen=True)
class RobotSize:
    """What the rules read from a robot: its planned joints and L (module docstring), metres per unit of x."""

    dof: int
    lipschitz: float


def link_corners(arm: SerialArm) -> dict[str, np.ndarray]:
    """The corners of each collision shape's bounding box in its link's frame, (8 shapes, 3) per link."""
    signs = np.array(np.meshgrid([0, 1], [0, 1], [0, 1], indexing="ij")).reshape(3, -1).T   # (8, 3)
    return {link: np.concatenate([np.where(signs, *s.mesh.bounds[::-1]) for s in shapes])
            for link, shapes in arm.shapes.items()}


def robot_size(arm: SerialArm, samples: int = 256, seed: int = 0, eps: float = 1e-6) -> RobotSize:
    """L = max ||J_p(x)||_2 over ``samples`` seeded configurations and every box corner (module docstring),
    J by forward differences of step ``eps`` in float64, ||J||_2^2 the largest eigenvalue of J J^T."""
    x = np.random.default_rng(seed).uniform(-0.5, 0.5 - eps, (samples, arm.dof))
    shifted = np.concatenate([x] + [x + eps * np.eye(arm.dof)[k] for k in range(arm.dof)])
    poses = arm.link_poses(shifted)
    largest = 0.0
    for link, corners in link_corners(arm).items():
        pose = poses[link].numpy().reshape(arm.dof + 1, samples, 4, 4)
        points = pose[..., :3, :3] @ corners.T + pose[..., :3, 3:]           # (dof + 1, N, 3, V)
        jacobian = np.moveaxis((points[1:] - points[0]) / eps, 0, -1)        # (N, 3, V, dof)
        gram = np.einsum("nivk,njvk->nvij", jacobian, jacobian)              # J J^T, (N, V, 3, 3)
        largest = max(largest, float(np.linalg.eigvalsh(gram)[..., -1].max()))
    return RobotSize(arm.dof, math.sqrt(largest))


def step_and_join(size: RobotSize, d_max: float, clearance: float = STEP_CLEARANCE) -> dict[str, Any]:
    """beta = clearance d_max / L (a step of beta S moves no link point by more than ``clearance`` d_max),
    d_g = JOIN_STEPS beta and max_iters = 7 sqrt(d) / beta, as ``planner:`` keys."""
    beta = clearance * d_max / size.lipschitz
    return {"beta": beta, "d_g": JOIN_STEPS * beta, "max_iters": math.ceil(CROSSINGS * math.sqrt(size.dof) / beta)}


def planner_defaults(size: RobotSize, d_max: float) -> dict[str, Any]:
    """The planner of a robot's scene (``planner:`` keys): beta, d_g and max_iters by :func:`step_and_join`;
    no straight segment first and no line of sight (a robot's segment is a check point every
    ``robot.path_step_rad``, whose tests cost more than the steps they save); the repairing planner's row on."""
    return {**step_and_join(size, d_max), "join": {"straight_first": False, "line_of_sight_every": 0},
            "repair": {"enabled": True}}


def method_defaults(size: RobotSize, d_max: float, method: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """Per method type, what a robot changes in its file ``method`` (``methods.<type>`` keys). ``bellman``
    reads S* from the robot's clearance and bounds no target by a roadmap (``speed_grid`` and
    ``roadmap_nodes`` null, as their ``auto`` gives a robot, over a preset's sizes for point robots: no grid
    covers a joint space, and a roadmap's edges would be exact segment tests). Where the file has a planner
    of its own, its beta, d_g and max_iters are :func:`step_and_join`'s at BELLMAN_STEP_CLEARANCE d_max
    (the steps its file tests segment by segment may be longer than the scene planner's untested ones), and
    its restarts jump a tenth of the C-space's diagonal."""
    bellman: dict[str, Any] = {"speed_grid": None, "roadmap_nodes": None}
    if method.get("planner"):
        steps = step_and_join(size, d_max, BELLMAN_STEP_CLEARANCE)
        bellman["planner"] = {**steps, "restart": {"jump": RESTART_DIAGONAL * math.sqrt(size.dof) / steps["beta"]}}
    return {"bellman": bellman}


def run_defaults(size: RobotSize, run: dict[str, Any], n_envs: int) -> dict[str, Any]:
    """What a robot changes in the run sections ``run`` (the preset's and the method's, merged): with
    f = d / 2, the epochs, alpha's period and the pictures' spacing times f (a 2-D point scene's schedule
    stretched over d dimensions), the pairs times f shared by the ``n_envs`` environments (one model for
    all of them), half the starts anywhere (``band_fraction``; the band d_min < d < d_max is a thin shell
    of a robot's C-space), at most ten candidates per band start per sampling batch, the paper's Fourier
    std 0.5 beyond two dimensions, the preset's query count shared by the environments, and at most two
    path pictures."""
    f = size.dof / POINT_DIM
    data, train, evaluate = (run.get(k, {}) for k in ("data", "train", "evaluate"))
    out: dict[str, Any] = {"data": {}, "train": {}, "model": {"fourier_std": FOURIER_STD} if size.dof > 2 else {},
                           "evaluate": {}}
    if "pairs_per_env" in data:
        pairs = max(1, math.ceil(data["pairs_per_env"] * f / n_envs))
        band = data.get("band_fraction", ROBOT_BAND_FRACTION)
        wanted = max(LEAST_BATCH, CANDIDATES_PER_START * math.ceil(pairs * band))
        out["data"] = {"pairs_per_env": pairs, "band_fraction": band,
                       "candidate_batch": min(data.get("candidate_batch", wanted), wanted)}
    for key in ("epochs", "field_images_every"):
        if key in train:
            out["train"][key] = max(1, round(train[key] * f))
    if "period_epochs" in train.get("alpha", {}):
        out["train"]["alpha"] = {"period_epochs": train["alpha"]["period_epochs"] * f}
    if "queries_per_env" in evaluate:
        out["evaluate"]["queries_per_env"] = max(1, math.ceil(evaluate["queries_per_env"] / n_envs))
    out["evaluate"]["plot_queries"] = min(evaluate.get("plot_queries", ROBOT_PICTURES), ROBOT_PICTURES)
    return {k: v for k, v in out.items() if v}
