"""A planned path as a joint trajectory a controller can take, shaped as ``trajectory_msgs/JointTrajectory``.

``joint_names`` are the planned joints; point k holds ``positions`` theta_k (radians, metres for a
prismatic joint) and ``time_from_start`` t_k = t_{k-1} + max_j |theta_k,j - theta_{k-1},j| / v (t_0 = 0,
v the largest joint speed), as ``{sec, nanosec}``. Written as JSON or YAML by the file's suffix.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from pnmp.atomic import atomic_path
from pnmp.errors import PnmpError, short_repr
from pnmp.files import read_json, read_yaml
from pnmp.scenes import Scene

FORMATS = (".json", ".yaml", ".yml")


def joint_trajectory(joint_names: list[str], theta: np.ndarray, max_speed: float) -> dict[str, Any]:
    """The trajectory mapping of joint values ``theta`` (K, dof) timed by ``max_speed`` (module docstring)."""
    theta = np.asarray(theta, float)
    steps = np.abs(np.diff(theta, axis=0)).max(1) if len(theta) > 1 else np.zeros(0)
    times = np.concatenate([[0.0], np.cumsum(steps / max_speed)])
    points = []
    for row, t in zip(theta, times):
        sec = int(np.floor(t))
        points.append({"positions": [float(v) for v in row],
                       "time_from_start": {"sec": sec, "nanosec": min(int(round((t - sec) * 1e9)), 999_999_999)}})
    return {"joint_names": list(joint_names), "points": points}


def arm_trajectory(scene: Scene, path: np.ndarray) -> dict[str, Any]:
    """The trajectory of a path (K, dof) of the scene's normalised configurations, timed by the robot's
    ``max_joint_speed``."""
    arm = scene.robot
    return joint_trajectory(arm.joint_names, arm.joints(np.asarray(path, float)), scene.config.robot.max_joint_speed)


def check_format(path: Path, option: str) -> None:
    """A one-line error unless ``path`` is a JSON or YAML file name in an existing folder."""
    if path.suffix.lower() not in FORMATS or path.is_dir() or not path.parent.is_dir():
        raise PnmpError(f"{option}: {path}: expected a .json or .yaml file name in an existing folder")


def write_trajectory(path: Path, trajectory: dict[str, Any]) -> None:
    """The trajectory as JSON or YAML (by the suffix), written whole or not at all."""
    with atomic_path(path) as tmp:
        if path.suffix.lower() == ".json":
            tmp.write_text(json.dumps(trajectory, indent=2) + "\n")
        else:
            tmp.write_text(yaml.safe_dump(trajectory, sort_keys=False))


def read_trajectory(path: Path) -> tuple[list[str], np.ndarray, np.ndarray]:
    """(joint names, positions (K, dof), seconds from the start (K,)) of a trajectory file."""
    data = read_json(path, "trajectory file") if path.suffix.lower() == ".json" else read_yaml(path)
    try:
        names = [str(n) for n in data["joint_names"]]
        positions = np.array([p["positions"] for p in data["points"]], float).reshape(-1, len(names))
        times = np.array([p["time_from_start"]["sec"] + 1e-9 * p["time_from_start"]["nanosec"]
                          for p in data["points"]], float)
    except (KeyError, TypeError, ValueError) as exc:
        raise PnmpError(f"{path}: not a joint trajectory ({short_repr(exc)})") from None
    return names, positions, times
