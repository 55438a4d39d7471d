"""The shipped MotionBenchMaker UR5 benchmark (benchmarks/motionbenchmaker/ur5/): each scenario's scene file
is the README's robot example over its 100 planning scenes, its requests.json plans request i in scene i,
and the requests (a start naming the gripper's joints too, a goal of joint constraints) load with valid
ends on their scenes. Every request of every scenario: benchmarks/motionbenchmaker/check_ur5.py."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import yaml

from pnmp.files import read_yaml
from pnmp.planning.user_queries import load_queries
from pnmp.scenes.scene import load_scene_file
from pnmp_app.conf import load_scene_config

ROOT = Path(__file__).resolve().parent.parent
PROBLEMS = ROOT / "benchmarks/motionbenchmaker/ur5/problems"
SCENARIOS = ("bookshelf_small", "bookshelf_tall", "bookshelf_thin", "box", "cage", "table_pick", "table_under_pick")


def test_every_scenario_pairs_request_i_with_scene_i():
    for scenario in SCENARIOS:
        config, path = load_scene_config(f"mbm_{scenario}")
        assert set(config.model_fields_set) == {"name", "dim", "robot", "d_max", "environments"}
        assert set(config.robot.model_fields_set) == {"urdf", "srdf", "group"}
        scenes = [(path.parent / e.moveit_scene).resolve() for e in config.environments]
        queries = json.loads((PROBLEMS / scenario / "requests.json").read_text())
        assert len(scenes) == len(queries["moveit_requests"]) == 100 and queries["env"] == list(range(100))
        for scene, request in zip(scenes, queries["moveit_requests"]):
            assert scene.parent == PROBLEMS / scenario and scene.is_file()
            assert (scene.parent / request).is_file() and request == scene.name.replace("scene", "request")


def test_a_few_requests_load_valid_on_their_scenes(tmp_path):
    """The first two problems of bookshelf_small as a scene of two environments: every start and goal
    is inside the joint limits and out of collision (the success check's verdict), and the start state names
    the gripper's (fixed) joints besides the arm's."""
    config = read_yaml(ROOT / "conf/scenes/mbm_bookshelf_small.yaml")
    base = ROOT / "conf/scenes"
    config["robot"] = {k: str(base / v) if k != "group" else v for k, v in config["robot"].items()}
    config["environments"] = [{"moveit_scene": str(base / e["moveit_scene"])} for e in config["environments"][:2]]
    (tmp_path / "scene.yaml").write_text(yaml.safe_dump(config))
    scene = load_scene_file(tmp_path / "scene.yaml")
    requests = [f"request000{i}.yaml" for i in (1, 2)]
    (tmp_path / "requests.json").write_text(json.dumps({"moveit_requests": [str(PROBLEMS / "bookshelf_small" / r) for r in requests],
                                                        "env": [0, 1]}))
    queries = load_queries(tmp_path / "requests.json", scene)
    assert queries.invalid == [] and len(queries.queries["starts"]) == 2
    for kind in ("starts", "goals"):
        assert scene.is_free(0, queries.queries[kind][:1]).all() and np.abs(queries.queries[kind]).max() <= 0.5
    names = read_yaml(PROBLEMS / "bookshelf_small" / requests[0])["start_state"]["joint_state"]["name"]
    assert len(names) == 12 and set(scene.robot.joint_names) < set(names)
