"""Ground-truth speed labels S*(q) = clip(d(q), d_min, d_max) / d_max at both ends of every pair."""

from __future__ import annotations

import numpy as np

from pnmp.scenes import Scene
from pnmp.scenes.speed import speeds


def label_pairs(scene: Scene, starts: np.ndarray, goals: np.ndarray, env: np.ndarray) -> dict[str, np.ndarray]:
    return {"speed_start": speeds(scene, starts, env), "speed_goal": speeds(scene, goals, env)}
