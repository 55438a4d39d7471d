"""Ground-truth speed labels S*(q) = clip(d(q), d_min, d_max) / d_max at both ends of every pair."""

from __future__ import annotations

import numpy as np
import torch
from torch import Tensor

from pnmp.scenes import Scene


def speeds(scene: Scene, points: np.ndarray, env: np.ndarray) -> np.ndarray:
    """S* of ``points`` (N, dim), each in its environment ``env`` (N,), as float32."""
    out = np.empty(len(points), np.float32)
    for e in np.unique(env):
        sel = env == e
        out[sel] = scene.speed(int(e), points[sel])
    return out


def label_pairs(scene: Scene, starts: np.ndarray, goals: np.ndarray, env: np.ndarray) -> dict[str, np.ndarray]:
    return {"speed_start": speeds(scene, starts, env), "speed_goal": speeds(scene, goals, env)}


class SpeedOracle:
    """S* on tensors, for losses that need the speed at points chosen during training (the Bellman term)."""

    def __init__(self, scene: Scene):
        self.scene = scene

    def __call__(self, points: Tensor, env: Tensor) -> Tensor:
        s = speeds(self.scene, points.detach().cpu().double().numpy(), env.cpu().numpy())
        return torch.from_numpy(s).to(device=points.device, dtype=points.dtype)
