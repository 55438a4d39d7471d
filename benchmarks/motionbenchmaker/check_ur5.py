"""Whether every request of the shipped MotionBenchMaker UR5 scenarios loads and has a valid start and goal:
inside the joint limits and out of collision by fcl's test on the request's planning scene (the verdict of
the success check, ``ArmEnvironment.is_free``, without building the distance grids that planning with the
fast approximation needs). Prints one JSON line per scenario (valid queries, and each invalid one's reason):
    python benchmarks/motionbenchmaker/check_ur5.py [--scenario bookshelf_small ...]
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from pnmp.files import read_json
from pnmp.planning.moveit_requests import read_request
from pnmp.robots.arm import load_arm
from pnmp.robots.fcl_clearance import FclArmChecker, LinkGeometries
from pnmp.scenes.moveit import planning_scene_obstacles
from pnmp.scenes.scene import WORKSPACE_HALF
from pnmp_app.conf import load_scene_config

SCENARIOS = ("bookshelf_small", "bookshelf_tall", "bookshelf_thin", "box", "cage", "table_pick", "table_under_pick")
QUERIES = "benchmarks/motionbenchmaker/ur5/problems/{}/requests.json"


def check(scenario: str) -> dict:
    """{scenario, requests, valid, invalid: [reason, ...], seconds} of one scenario."""
    start_time = time.process_time()
    config, path = load_scene_config(f"mbm_{scenario}")
    arm = load_arm(config.robot, path.parent)
    links = LinkGeometries.of(arm)   # the robot's fcl geometries, shared by every planning scene's checker
    queries_path = path.parent.parent.parent / QUERIES.format(scenario)
    queries = read_json(queries_path, "queries file")
    invalid = []
    for i, (name, env) in enumerate(zip(queries["moveit_requests"], queries["env"])):
        scene = path.parent / config.environments[env].moveit_scene
        ends = np.stack([arm.normalised(t) for t in read_request(queries_path.parent / name, arm)])
        free = FclArmChecker(arm, planning_scene_obstacles(scene, arm.world_frames, arm.base_pose), links).is_free(ends)
        inside = np.all(np.abs(ends) <= WORKSPACE_HALF + 1e-9, axis=1)
        reasons = [f"{end} {'in collision' if ok else 'outside the joint limits'}"
                   for end, ok, good in zip(("start", "goal"), inside, free & inside) if not good]
        if reasons:
            invalid.append(f"query {i} ({name}): {' and '.join(reasons)}")
    n = len(queries["moveit_requests"])
    return {"scenario": scenario, "requests": n, "valid": n - len(invalid), "invalid": invalid,
            "cpu_s": round(time.process_time() - start_time, 1)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", nargs="*", default=list(SCENARIOS), choices=SCENARIOS)
    for scenario in parser.parse_args().scenario:
        print(json.dumps(check(scenario)), flush=True)


if __name__ == "__main__":
    main()
