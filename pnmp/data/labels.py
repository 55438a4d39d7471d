"""Ground-truth speed labels S*(q) = clip(d(q), d_min, d_max) / d_max at both ends of every pair."""

from __future__ import annotations

import numpy as np

from pnmp.scenes import Scene


def label_pairs(scene: Scene, starts: np.ndarray, goals: np.ndarray, env: np.ndarray) -> dict[str, np.ndarray]:
    speed_start = np.empty(len(starts), np.float32)
    speed_goal = np.empty(len(goals), np.float32)
    for e in np.unique(env):
        sel = env == e
        speed_start[sel] = scene.speed(int(e), starts[sel])
        speed_goal[sel] = scene.speed(int(e), goals[sel])
    return {"speed_start": speed_start, "speed_goal": speed_goal}
