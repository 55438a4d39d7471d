"""A planned path as a joint trajectory a controller can take, shaped as ``trajectory_msgs/JointTrajectory``.

``joint_names`` are the planned joints; point k holds ``positions`` theta_k (radians, metres for a
prismatic joint), ``velocities``, ``accelerations`` and ``time_from_start`` (``{sec, nanosec}``): the
path's fastest timing within every joint's velocity and acceleration limit (``pnmp.planning.timing``; the
limits are the robot's, ``pnmp.robots.joint_limits``), at rest at both ends and at its corners. Written as JSON or YAML by the file's
suffix.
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
from pnmp.planning.timing import Limits, Timed, timed_polyline
from pnmp.scenes import Scene

FORMATS = (".json", ".yaml", ".yml")


def _stamp(t: float) -> dict[str, int]:
    sec = int(np.floor(t))
    return {"sec": sec, "nanosec": min(int(round((t - sec) * 1e9)), 999_999_999)}


def joint_trajectory(joint_names: list[str], timed: Timed) -> dict[str, Any]:
    """The trajectory mapping of a timed path (module docstring)."""
    points = [{"positions": [float(v) for v in q], "velocities": [float(v) for v in qd],
               "accelerations": [float(v) for v in qdd], "time_from_start": _stamp(float(t))}
              for t, q, qd, qdd in zip(timed.times, timed.positions, timed.velocities, timed.accelerations)]
    return {"joint_names": list(joint_names), "points": points}


def arm_limits(scene: Scene, velocity_scaling: float = 1.0, acceleration_scaling: float = 1.0) -> Limits:
    """The planned joints' limits, scaled as a MoveIt request's factors in (0, 1] scale them."""
    arm = scene.robot
    return Limits(arm.max_velocity, arm.max_acceleration).scaled(velocity_scaling, acceleration_scaling)


def arm_trajectory(scene: Scene, path: np.ndarray, limits: Limits | None = None) -> dict[str, Any]:
    """The trajectory of a path (K, dof) of the scene's normalised configurations, timed within ``limits``
    (the robot's by default), its points at most ``robot.path_step_rad`` apart."""
    arm = scene.robot
    timed = timed_polyline(arm.joints(np.asarray(path, float)), limits or arm_limits(scene), scene.config.robot.path_step_rad)
    return joint_trajectory(arm.joint_names, timed)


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


def read_trajectory(path: Path) -> tuple[list[str], Timed]:
    """(joint names, the timed points) of a trajectory file."""
    data = read_json(path, "trajectory file") if path.suffix.lower() == ".json" else read_yaml(path)
    try:
        names = [str(n) for n in data["joint_names"]]
        arrays = [np.array([p[key] for p in data["points"]], float).reshape(-1, len(names))
                  for key in ("positions", "velocities", "accelerations")]
        times = np.array([p["time_from_start"]["sec"] + 1e-9 * p["time_from_start"]["nanosec"]
                          for p in data["points"]], float)
    except (KeyError, TypeError, ValueError) as exc:
        raise PnmpError(f"{path}: not a joint trajectory ({short_repr(exc)})") from None
    return names, Timed(times, *arrays)
