"""An arm among boxes as an Environment: configurations are the arm's normalised joint angles.

``signed_distance`` is the fast batched approximation (link surface points against a grid of the scene's
signed distance, covering spheres for self-collision; metres), used for sampling and labels;
``clearance`` is python-fcl's exact robot-scene distance, 0 where two non-adjacent links touch.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from pnmp.config import RobotSpec
from pnmp.geometry.fcl_distance import FclArmChecker
from pnmp.geometry.link_points import LinkGeometry
from pnmp.geometry.sdf_grid import SdfGrid
from pnmp.robots.arm import SerialArm
from pnmp.scenes.environment import BoxEnvironment


@dataclass(frozen=True)
class ArmEnvironment:
    arm: SerialArm
    boxes: BoxEnvironment          # world frame, metres
    links: LinkGeometry
    grid: SdfGrid
    exact: FclArmChecker
    chunk: int = 32768   # configurations per batched FK call: pytorch-kinematics is faster per configuration
                         # in large chunks (docs/results.md#labelling-and-distance-benchmarks)

    @classmethod
    def build(cls, arm: SerialArm, boxes: BoxEnvironment, links: LinkGeometry, spec: RobotSpec,
              d_max: float) -> ArmEnvironment:
        grid = SdfGrid.from_boxes(boxes.centers, boxes.halves, spec.sdf_resolution, margin=2 * d_max)
        return cls(arm, boxes, links, grid, FclArmChecker(arm, boxes.centers, boxes.halves))

    def scene_distance(self, q: np.ndarray) -> np.ndarray:
        """Robot-scene part of the approximation alone, (N,) metres."""
        return self._approximate(q, with_self=False)

    def signed_distance(self, q: np.ndarray) -> np.ndarray:
        return self._approximate(q, with_self=True)

    def _exact_sdf(self, points: torch.Tensor) -> torch.Tensor:
        return torch.as_tensor(self.boxes.signed_distance(points.numpy()), dtype=torch.float32)

    @torch.no_grad()
    def _approximate(self, q: np.ndarray, with_self: bool) -> np.ndarray:
        """Capped at the grid's margin (2 d_max): beyond it only "far" matters."""
        out, cap = [], self.grid.margin
        for i in range(0, len(q), self.chunk):
            poses = self.arm.link_poses(q[i : i + self.chunk])
            d = self.links.scene_distance(poses, self.grid, self._exact_sdf, cap)
            if with_self:
                d = torch.minimum(d, self.links.self_distance(poses, cap))
            out.append(d.numpy())
        return np.concatenate(out).astype(np.float64) if out else np.zeros(0)

    def clearance(self, q: np.ndarray) -> np.ndarray:
        return self.exact.clearance(np.asarray(q, dtype=np.float64))

    def is_free(self, q: np.ndarray) -> np.ndarray:
        return self.exact.is_free(np.asarray(q, dtype=np.float64))
