"""An arm among boxes as an Environment: configurations are the arm's normalised joint angles.

``signed_distance`` is the fast batched approximation (balls covering the links against a grid of the
scene's signed distance, smaller balls for self-collision; metres, ``pnmp.geometry.link_spheres``), used
for sampling, labels and the speed oracle (``signed_distance_torch``); ``clearance`` is python-fcl's exact
robot-scene distance, 0 where two non-adjacent links touch. ``is_free`` is fcl's collision test, asked
only where the covering balls cannot prove the configuration free (``certainly_free``): the same verdicts
at a fraction of the cost away from obstacles.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from pnmp.config import RobotSpec
from pnmp.geometry.fcl_distance import FclArmChecker
from pnmp.geometry.link_spheres import ArmBalls
from pnmp.geometry.sdf_grid import SdfGrid
from pnmp.robots.arm import SerialArm
from pnmp.scenes.environment import BoxEnvironment


@dataclass(frozen=True)
class ArmEnvironment:
    arm: SerialArm
    boxes: BoxEnvironment          # world frame, metres
    balls: ArmBalls
    grid: SdfGrid
    exact: FclArmChecker
    cap: float           # the approximation is capped at 2 d_max: beyond it only "far" matters
    # a proof of freedom needs the covering balls this far (metres) from the scene and from each other: room
    # for float32 kinematics against fcl's float64
    proof_margin: float = 1e-4
    chunk: int = 4096    # configurations per pass: the temporaries stay in cache
                         # (docs/results.md#labelling-and-distance-benchmarks)

    @classmethod
    def build(cls, arm: SerialArm, boxes: BoxEnvironment, balls: ArmBalls, spec: RobotSpec,
              d_max: float) -> ArmEnvironment:
        # the grid resolves distances up to the cap plus the largest ball's radius, so that no ball nearer
        # than the cap reads a saturated value
        margin = 2 * d_max + float(balls.radii.max())
        grid = SdfGrid.from_boxes(boxes.centers, boxes.halves, spec.sdf_resolution, margin=margin)
        return cls(arm, boxes, balls, grid, FclArmChecker(arm, boxes.centers, boxes.halves), 2 * d_max)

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
        rotations, translations = self.arm.kinematics.poses(self.arm.joints(x), self.arm.links)
        d = torch.full((len(x),), self.cap)
        if scene:
            d = torch.minimum(d, self.balls.scene_distance(self.balls.world(rotations, translations), self.grid))
        if own:
            centers = self.balls.world(rotations, translations, "self")
            d = torch.minimum(d, self.balls.self_distance(centers, self.cap))
        return d

    def clearance(self, q: np.ndarray) -> np.ndarray:
        return self.exact.clearance(np.asarray(q, dtype=np.float64))

    @torch.no_grad()
    def certainly_free(self, q: np.ndarray) -> np.ndarray:
        """Whether the covering balls prove each configuration free, (N,) bool: every ball clear of the
        scene (d~ is a lower bound of the distance) and of every covering ball of a non-adjacent link, by
        ``proof_margin``. The balls contain the links' surfaces, so fcl finds these configurations free."""
        x = torch.as_tensor(np.asarray(q, dtype=np.float32).reshape(-1, self.arm.dof))
        out = []
        for i in range(0, len(x), self.chunk):
            rotations, translations = self.arm.kinematics.poses(self.arm.joints(x[i : i + self.chunk]), self.arm.links)
            centers = self.balls.world(rotations, translations)
            d = torch.minimum(self.balls.scene_distance(centers, self.grid),
                              self.balls.self_distance(centers, self.cap, "cover"))
            out.append((d > self.proof_margin).numpy())
        return np.concatenate(out) if out else np.zeros(0, bool)

    def is_free(self, q: np.ndarray) -> np.ndarray:
        """fcl's collision test of each configuration, (N,) bool, skipped where ``certainly_free``."""
        q = np.asarray(q, dtype=np.float64).reshape(-1, self.arm.dof)
        free = self.certainly_free(q)
        rest = np.flatnonzero(~free)
        if len(rest):
            free[rest] = self.exact.is_free(q[rest])
        return free
