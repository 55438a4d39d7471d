"""Bad input through the CLI, many kinds at once: every case exits with code 2 and one line on stderr that
starts with ``error: ``, with no traceback, writes nothing outside its own folder and leaves no MLflow run
RUNNING. Each case runs in a fresh folder as its working directory, one after the other in the test's own
process (the CLI through typer's CliRunner, as a user's shell would run it but without a new interpreter's
imports per case), each within a time limit; most fail at validation, a few reach sampling with the smoke
preset."""

from __future__ import annotations

import os
import signal
import sqlite3
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from conftest import REPO, WALL_SCENE as WALL

BOX = "  - {type: box, center: [0.0, 0.0], size: [0.1, 0.1]}\n"
BOMB = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} [{', '.join(['*' + chr(97 + i)] * 9)}]\n" for i in range(8))
CUBE_OBJ = "".join(f"v {x} {y} {z}\n" for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)) + "".join(
    f"f {a} {b} {c}\n" for a, c, b in [(1, 3, 4), (1, 4, 2), (5, 6, 8), (5, 8, 7), (1, 2, 6), (1, 6, 5),
                                       (3, 7, 8), (3, 8, 4), (1, 5, 7), (1, 7, 3), (2, 4, 8), (2, 8, 6)])
MODEL_FILE = "models/wall/pntfields/model.pt"


@dataclass(frozen=True)
class Case:
    """A command line run in a fresh folder holding ``files``; ``needle`` is a piece of the error line."""

    name: str
    args: tuple[str, ...]
    needle: str
    files: dict[str, str | bytes] = field(default_factory=dict)


PLANS = ("evaluate", "-s", "s.yaml", "-p", "smoke", "-m", "pntfields")   # a stage that plans


def scene(name: str, body: str, *args: str, needle: str, extra: dict | None = None) -> Case:
    """``pnmp sample`` (or ``args``) on the scene file ``body``."""
    command = args or ("sample", "-s", "s.yaml", "-p", "smoke")
    return Case(name, command, needle, {"s.yaml": body, **(extra or {})})


def wall_scene(name: str, *args: str, needle: str, files: dict | None = None) -> Case:
    """A command on the good wall scene (``wall.yaml``), given as ``args`` after ``-s wall.yaml``."""
    return Case(name, (args[0], "-s", "wall.yaml", *args[1:]), needle, {"wall.yaml": WALL, **(files or {})})


def queries(name: str, body: str | bytes, needle: str) -> Case:
    return wall_scene(name, "evaluate", "-p", "smoke", "--queries", "q.json", needle=needle, files={"q.json": body})


def override(name: str, setting: str, needle: str, stage: str = "sample") -> Case:
    return wall_scene(name, stage, "-p", "smoke", "--set", setting, needle=needle)


def boxes(*lines: str) -> str:
    return "name: x\ndim: 2\nobstacles:\n" + "".join(f"  - {line}\n" for line in lines)


BOXED = boxes("{center: [0, 0], size: [0.1, 0.1]}")


CASES = [
    # scene files: encoding, YAML itself
    scene("not utf-8", "name: x\ndim: 2\nobstacles: []\n# caf\xe9\n".encode("latin-1"), needle="not UTF-8"),
    scene("duplicate key", "name: x\ndim: 2\ndim: 3\nobstacles: []\n", needle="(line 3): not valid YAML: duplicate key 'dim'"),
    scene("alias bomb", BOMB, needle="aliases expand"),
    scene("recursive alias", "name: &a [*a]\n", needle="recursive alias"),
    scene("deep nesting", "name: " + "[" * 20000 + "]" * 20000 + "\n", needle="not valid YAML"),
    scene("python tag", "name: !!python/object/apply:os.system [ls]\n", needle="constructor"),
    scene("a list", "- name: x\n", needle="expected a mapping"),
    scene("empty file", "", needle="expected a mapping"),
    scene("unknown key", "name: x\ndim: 2\nobstacles: []\ncolour: red\n", needle="colour: unknown key"),
    # scene files: numbers
    scene("dim float", "name: x\ndim: 2.0\nobstacles: []\n", needle="dim: Input should be a valid integer"),
    scene("dim bool", "name: x\ndim: true\nobstacles: []\n", needle="dim: Input should be a valid integer"),
    scene("dim 4", "name: x\ndim: 4\nobstacles: []\n", needle="dim 2 or 3"),
    scene("d_max inf", "name: x\ndim: 2\nd_max: .inf\nobstacles: []\n", needle="d_max: Input should be a finite number"),
    scene("d_max nan", "name: x\ndim: 2\nd_max: .nan\nobstacles: []\n", needle="d_max: Input should be a finite number"),
    scene("d_max negative", "name: x\ndim: 2\nd_max: -1\nobstacles: []\n", needle="d_max"),
    scene("d_min above d_max", "name: x\ndim: 2\nd_min: 0.5\nobstacles: []\n", needle="d_min (0.5) must be below"),
    scene("box centre nan", boxes("{center: [.nan, 0], size: [0.1, 0.1]}"), needle="obstacles.0.center.0: Input should be a finite"),
    scene("box size inf", boxes("{center: [0, 0], size: [.inf, 0.1]}"), needle="obstacles.0.size.0: Input should be a finite"),
    scene("box size negative", boxes("{center: [0, 0], size: [-0.1, 0.1]}"), needle="positive"),
    scene("box outside", boxes("{center: [0.45, 0], size: [0.2, 0.1]}"), needle="outside the workspace"),
    scene("box 3 values in 2-D", boxes("{center: [0, 0, 0], size: [0.1, 0.1]}"), needle="expected 2 values"),
    scene("too many boxes", "name: x\ndim: 2\nobstacles:\n" + BOX * 1001, needle="at most 1000 items"),
    scene("no geometry", "name: x\ndim: 2\n", needle="exactly one of"),
    scene("two geometries", "name: x\ndim: 2\nobstacles: []\ngenerator: {type: maze}\n", needle="exactly one of"),
    # a scene's planner is checked by the stages that plan, before the queries and the model
    scene("planner beta inf", BOXED + "planner: {beta: .inf}\n", *PLANS, needle="planner.beta: Input should be a finite"),
    scene("planner max_iters bool", BOXED + "planner: {max_iters: true}\n", *PLANS, needle="planner.max_iters"),
    scene("planner max_iters huge", BOXED + "planner: {max_iters: 1000000000000}\n", *PLANS,
          needle="planner.max_iters: Input should be less"),
    scene("planner step rule unknown", BOXED + "planner: {step: {rule: sideways}}\n", *PLANS,
          needle="planner.step: Value error, rule: unknown step rule 'sideways' (known: "),
    scene("planner step key unknown", BOXED + "planner: {step: {rule: free_segment, length: 0.2, far: 1}}\n", *PLANS,
          needle="planner.step.far: unknown key (got 1)"),
    scene("planner long step too short", BOXED + "planner: {step: {rule: free_segment, length: 0.01}}\n", *PLANS,
          needle="step.length: the step along free segments must be longer than beta (0.03), got 0.01"),
    scene("planner restart window 0", BOXED + "planner: {restart: {window: 0}}\n", *PLANS,
          needle="planner.restart.window: Input should be greater than or equal to 1 (got 0)"),
    scene("plan_view_z out of range", WALL + "plan_view_z: 2\n", needle="plan_view_z"),
    scene("scene preset bad", WALL + "presets: {smoke: {train: {epochs: 0}}}\n", needle="presets.smoke"),
    # scene files: names that would become paths
    scene("name dot dot", "name: ..\ndim: 2\nobstacles: []\n", needle="name: String should match pattern"),
    scene("name dot", "name: .\ndim: 2\nobstacles: []\n", needle="name: String should match pattern"),
    scene("name traversal", "name: ../../x\ndim: 2\nobstacles: []\n", needle="name: String should match pattern"),
    scene("name absolute", "name: /abs/x\ndim: 2\nobstacles: []\n", needle="name: String should match pattern"),
    scene("name --help", "name: --help\ndim: 2\nobstacles: []\n", needle="name: String should match pattern"),
    scene("name a number", "name: 12\ndim: 2\nobstacles: []\n", needle="name: Input should be a valid string"),
    scene("name too long", f"name: {'a' * 300}\ndim: 2\nobstacles: []\n", needle="name: String should match pattern"),
    # generators
    scene("n_envs huge", "name: x\ndim: 2\ngenerator: {type: maze, n_envs: 100000000}\n", needle="generator.n_envs: Input should be less than or equal to 1000"),
    scene("20000 boxes", "name: x\ndim: 3\ngenerator: {type: random_boxes, params: {n_boxes: 20000}}\n", needle="params: n_boxes: Input should be less than or equal to 1000"),
    scene("n_boxes float", "name: x\ndim: 3\ngenerator: {type: random_boxes, params: {n_boxes: 2.5}}\n", needle="n_boxes: Input should be a valid integer"),
    scene("world_half nan", "name: x\ndim: 3\ngenerator: {type: random_boxes, params: {world_half: .nan}}\n", needle="world_half: expected a finite number"),
    scene("sides empty", "name: x\ndim: 3\ngenerator: {type: random_boxes, params: {sides: []}}\n", needle="sides"),
    scene("unknown generator", "name: x\ndim: 2\ngenerator: {type: nope}\n", needle="unknown generator 'nope'"),
    scene("unknown generator param", "name: x\ndim: 2\ngenerator: {type: maze, params: {doors: 2}}\n", needle="params.doors: unknown parameter"),
    scene("maze cells huge", "name: x\ndim: 2\ngenerator: {type: maze, params: {cells: 100000}}\n", needle="cells: Input should be less than or equal to 64"),
    # meshes and robots
    scene("mesh missing", "name: x\ndim: 3\nmesh: {path: nowhere.obj, grid: 8}\n", needle="mesh file not found"),
    scene("mesh not a mesh", "name: x\ndim: 3\nmesh: {path: m.obj, grid: 8}\n", needle="m.obj", extra={"m.obj": "not a mesh\n"}),
    scene("mesh grid float", "name: x\ndim: 3\nmesh: {path: m.obj, grid: 8.0}\n", needle="mesh.grid: Input should be a valid integer"),
    scene("urdf missing", "name: x\ndim: 6\nrobot: {urdf: nowhere.urdf}\nobstacles: []\n", needle="robot.urdf"),
    scene("urdf not utf-8", "name: x\ndim: 6\nrobot: {urdf: r.urdf}\nobstacles: []\n", needle="not UTF-8",
          extra={"r.urdf": b"<robot name='\xff'></robot>"}),
    # sampling that cannot fill the band: a one-line error, not a hang
    scene("obstacles empty", "name: x\ndim: 2\nobstacles: []\n", needle="set data.band_fraction=0"),
    scene("box fills the workspace", boxes("{center: [0, 0], size: [1, 1]}"), needle="obstacles fill the workspace"),
    scene("band unreachable", "name: x\ndim: 2\nd_min: 2\nd_max: 3\nobstacles:\n" + BOX, needle="widen the band"),
    scene("mesh fills the cube", "name: x\ndim: 3\nmesh: {path: cube.obj, grid: 8}\n", needle="100% in collision",
          extra={"cube.obj": CUBE_OBJ}),
    scene("no free grid node", boxes("{center: [0, 0], size: [1, 1]}"), "fmm-data", "-s", "s.yaml", "-p", "smoke",
          needle="no grid node with clearance > d_min"),
    override("goals unreachable", "data.goal_min_distance=5", "lower data.goal_min_distance"),
    # queries files
    queries("queries not utf-8", b'{"starts": [[0.3, 0.0]], "goals": [[0.3, 0.1]]}\xff', "not UTF-8"),
    queries("queries not json", "{starts", "not valid JSON"),
    queries("queries nested deeply", "[" * 100000 + "]" * 100000, "nested too deeply"),
    queries("queries a list", "[]", "expected an object"),
    queries("queries unknown key", '{"starts": [[0.3, 0]], "goals": [[0.3, 0.1]], "x": 1}', "x: unknown key"),
    queries("queries empty", '{"starts": [], "goals": []}', "starts: expected a non-empty list"),
    queries("queries count mismatch", '{"starts": [[0.3, 0]], "goals": [[0.3, 0.1], [0.3, 0.2]]}', "2 goals for 1 starts"),
    queries("queries env out of range", '{"starts": [[0.3, 0]], "goals": [[0.3, 0.1]], "env": [3]}', "env: expected 1 environment indices"),
    queries("queries env bool", '{"starts": [[0.3, 0]], "goals": [[0.3, 0.1]], "env": [true]}', "env: expected 1 environment indices"),
    queries("queries bool coordinate", '{"starts": [[true, 0]], "goals": [[0.3, 0.1]]}', "starts.0: expected a list of 2 numbers"),
    queries("queries nan coordinate", '{"starts": [[NaN, 0]], "goals": [[0.3, 0.1]]}', "starts.0: expected finite coordinates"),
    queries("queries huge integer", '{"starts": [[1' + "0" * 400 + ', 0]], "goals": [[0.3, 0.1]]}', "starts.0: expected a list of 2 numbers"),
    queries("queries in collision", '{"starts": [[0.0, -0.3]], "goals": [[0.3, 0.1]]}', "in collision"),
    queries("queries outside", '{"starts": [[0.7, 0.0]], "goals": [[0.3, 0.1]]}', "outside the workspace"),
    queries("queries 3 coordinates", '{"starts": [[0.3, 0.0, 0.0]], "goals": [[0.3, 0.1]]}', "expected 2 coordinates"),
    wall_scene("queries missing", "evaluate", "-p", "smoke", "--queries", "nowhere.json", needle="queries file not found"),
    # config overrides
    override("lr inf", "train.lr=inf", "train.lr: Input should be a valid number"),
    override("lr .inf", "train.lr=.inf", "train.lr: Input should be a finite number"),
    override("epochs bool", "train.epochs=true", "train.epochs: Input should be a valid integer"),
    override("epochs float", "train.epochs=2.0", "train.epochs: Input should be a valid integer"),
    override("pairs huge", "data.pairs_per_env=100000000000", "data.pairs_per_env: Input should be less than or equal"),
    override("trainer nan", "train.trainer.gradient_clip_val=.nan", "train.trainer: Value error, gradient_clip_val: expected a finite number"),
    override("seed negative", "data.seed=-1", "data.seed: Input should be greater than or equal to 0"),
    override("accelerator unknown", "train.accelerator=bogus", "train.accelerator: Input should be 'auto'"),
    override("precision unknown", "train.precision=bogus", "train.precision: Input should be"),
    override("no devices", "train.devices=0", "train.devices: Value error, a number of devices is at least 1"),
    override("batch huge", "train.batch_size=100000000", "train.batch_size: Input should be less than or equal"),
    override("network huge", "model.fourier_features=100000000", "model.fourier_features: Input should be less than"),
    override("no equals sign", "train.epochs", "--set: expected key=value"),
    override("empty key", "=3", "--set: empty key"),
    override("method name traversal", "method.name=../../x", "method.name: String should match pattern", stage="train"),
    override("method name absolute", "method.name=/abs/x", "method.name: String should match pattern", stage="train"),
    override("method name --help", "method.name=--help", "method.name: String should match pattern", stage="train"),
    # names on the command line
    wall_scene("data folder is a file", "sample", "-p", "smoke", needle="data/wall: Not a directory", files={"data": ""}),
    wall_scene("metrics folder is a file", "sample", "-p", "smoke", needle="metrics/wall: File exists",
               files={"metrics/wall": ""}),
    wall_scene("preset traversal", "sample", "-p", "../scenes/demo2d", needle="--preset: '../scenes/demo2d' is not a name"),
    wall_scene("preset --help", "sample", "-p", "--help", needle="--preset: '--help' is not a name"),
    wall_scene("preset unknown", "sample", "-p", "huge", needle="unknown preset 'huge'"),
    Case("scene traversal", ("sample", "-s", "../conf/scenes/demo2d", "-p", "smoke"), "--scene: '../conf/scenes/demo2d' is not a name"),
    Case("scene --help", ("sample", "-s", "--help"), "--scene: '--help' is not a name"),
    Case("scene empty", ("sample", "-s", ""), "--scene: '' is not a name"),
    Case("scene yaml missing", ("sample", "-s", "nowhere.yaml"), "--scene: 'nowhere.yaml': file not found"),
    wall_scene("method traversal", "train", "-p", "smoke", "-m", "../methods/pntfields", needle="--method: '../methods/pntfields' is not a name"),
    wall_scene("method file name dot dot", "train", "-p", "smoke", "-m", "m.yaml", needle="method.name: String should match pattern",
               files={"m.yaml": "name: ..\ntype: pntfields\n"}),
    wall_scene("method file duplicate key", "train", "-p", "smoke", "-m", "m.yaml", needle="duplicate key 'type'",
               files={"m.yaml": "name: m\ntype: pntfields\ntype: ntfields\n"}),
    wall_scene("method file nan", "train", "-p", "smoke", "-m", "m.yaml", needle="method.viscosity: Input should be a finite number",
               files={"m.yaml": "name: m\ntype: pntfields\nviscosity: .nan\n"}),
    wall_scene("baseline traversal", "baseline", "-p", "smoke", "-b", "../../x", needle="--baseline: '../../x' is not a name"),
    wall_scene("baseline --help", "baseline", "-p", "smoke", "-b", "--help", needle="--baseline: '--help' is not a name"),
    wall_scene("compare traversal", "compare", "-p", "smoke", "-m", "../x", needle="--method: '../x' is not a name"),
    # other command-line arguments
    wall_scene("plan start nan", "plan", "-p", "smoke", "--start", "nan,0", "--goal", "0.3,0", needle="--start: expected finite coordinates"),
    wall_scene("plan start words", "plan", "-p", "smoke", "--start", "a,b", "--goal", "0.3,0", needle="--start: expected numbers"),
    wall_scene("plan env out of range", "plan", "-p", "smoke", "--start", "0.3,0", "--goal", "0.3,0.1", "--env", "5", needle="--env: 5"),
    wall_scene("plan plot missing folder", "plan", "-p", "smoke", "--start", "0.3,0", "--goal", "0.3,0.1", "--plot", "missing/p.png",
               needle="--plot: missing/p.png: expected a PNG file name in an existing folder"),
    wall_scene("plan env not a number", "plan", "-p", "smoke", "--start", "0.3,0", "--goal", "0.3,0.1", "--env", "x", needle="'--env'"),
    wall_scene("unknown option", "sample", "--bogus", needle="No such option: --bogus"),
    Case("unknown command", ("bogus",), "No such command 'bogus'"),
    Case("missing scene option", ("sample",), "Missing option '--scene'"),
    wall_scene("evaluate without model", "evaluate", "-p", "smoke", needle="model checkpoint not found"),
]


def _model_cases(tmp_path: Path) -> list[Case]:
    """A 3-D model where the 2-D wall scene's model belongs; models a training on the wall scene cannot start
    from (``--init-from``): a 3-D one, another network, an index model of 3 environments (the wall has 1)."""
    from pnmp.model.checkpoint import save_time_field
    from pnmp.model.model_config import ModelConfig
    from pnmp.model.network import TimeField

    def model_bytes(dim: int, n_envs: int, cfg: ModelConfig) -> bytes:
        save_time_field(tmp_path / "model.pt", TimeField(dim, n_envs, cfg), {"scene": "elsewhere"})
        model = (tmp_path / "model.pt").read_bytes()
        (tmp_path / "model.pt").unlink()
        return model

    tiny = ModelConfig(fourier_features=4, encoder_width=8, encoder_blocks=0, generator_blocks=0)
    smoke = ModelConfig(fourier_features=16, encoder_width=32, encoder_blocks=1, generator_blocks=1)   # the preset's
    files = {MODEL_FILE: model_bytes(3, 1, tiny), "q.json": '{"starts": [[0.3, 0.0]], "goals": [[0.3, 0.1]]}'}
    adapt = ("train", "-p", "smoke", "--init-from", "start.pt")
    return [wall_scene("plan with a 3-D model", "plan", "-p", "smoke", "--start", "0.3,0", "--goal", "0.3,0.1",
                       needle="a model of 3-D configurations", files=files),
            wall_scene("evaluate with a 3-D model", "evaluate", "-p", "smoke", "--queries", "q.json",
                       needle="a model of 3-D configurations", files=files),
            wall_scene("init-from missing file", *adapt, needle="--init-from: start.pt: model checkpoint not found"),
            wall_scene("init-from a 3-D model", *adapt, needle="--init-from: start.pt: a model of 3-D configurations, "
                       "but scene wall is 2-D", files={"start.pt": model_bytes(3, 1, smoke)}),
            wall_scene("init-from another network", *adapt, needle="--init-from: start.pt: model.fourier_features: 4 "
                       "in the starting model, 16 in this run", files={"start.pt": model_bytes(2, 1, tiny)}),
            wall_scene("init-from an index model of other environments", *adapt,
                       needle="--init-from: start.pt: a model of environment indices for 3 environment(s) (trained on "
                       "scene 'elsewhere'), but scene wall has 1", files={"start.pt": model_bytes(2, 3, smoke)}),
            wall_scene("init-from with resume", *adapt, "--resume", needle="--init-from: start.pt: not with --resume",
                       files={"start.pt": model_bytes(2, 1, smoke)})]


URDF = "robot/arm3_description/urdf/arm3.urdf"
SRDF = "robot/arm3.srdf"
MOVEIT_SCENE = "scenes/scene0000.yaml"
REQUEST = "requests/request0000.yaml"
JOINT2_ORIGIN = '<origin xyz="0 0 0.3"/>'
INERTIAL = '<link name="link1">\n    <inertial><mass value="{}"/><inertia ixx="{}" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>'


def _npy(array) -> bytes:
    import io

    import numpy as np

    out = io.BytesIO()
    np.save(out, np.asarray(array), allow_pickle=True)
    return out.getvalue()


LAST_TRAINING = {"checkpoints/wall/pntfields/last.ckpt": b"a checkpoint", "checkpoints/wall/pntfields.mlflow_run_id": "0" * 32,
                 "checkpoints/wall/pntfields/snapshots/t0000001.00.pt": b"a snapshot"}   # the last training's files


def _trainer_cases() -> list[Case]:
    """Trainer options that Lightning or this machine refuses, each a start over the last training's
    checkpoint, snapshot and run-id file (which the fuzz test checks are left as they were)."""
    import torch

    refused = [("train.trainer.bogus=1", "train.trainer.bogus: 1: not a keyword of Lightning's Trainer"),
               ("train.trainer.logger=1", "train.trainer.logger: 1: set by the train stage itself"),
               ("train.trainer.gradient_clip_algorithm=sideways", "train.trainer.gradient_clip_algorithm: 'sideways': refused"),
               ("train.devices=many", "train.devices: 'many': refused by Lightning's Trainer on this machine"),
               (f"train.devices={max(64, os.cpu_count() + 1)}", "training processes on this machine's"),
               ("train.strategy=warp_drive", "train.strategy: 'warp_drive': refused")]
    if not torch.cuda.is_available():   # a GPU machine serves these
        refused += [("train.accelerator=cuda", "train.accelerator: 'cuda': refused by Lightning's Trainer on this machine"),
                    ("train.strategy=fsdp", "train.strategy: 'fsdp': refused")]
    return [wall_scene(f"trainer {option}", "train", "-p", "smoke", "--set", option, needle=needle, files=LAST_TRAINING)
            for option, needle in refused]


def _robot_cases() -> list[Case]:
    """Bad robot files, MoveIt scenes and requests: the MoveIt world of ``test_moveit`` with one edit each
    (``old`` replaced by ``new`` once in ``file``); bad mesh and point files in scenes of their own."""
    import numpy as np
    from test_moveit import write_world

    with tempfile.TemporaryDirectory() as folder:
        root = write_world(Path(folder)).parent
        world = {str(f.relative_to(root)): f.read_bytes() for f in root.rglob("*") if f.is_file()}
    evaluate = ("evaluate", "-s", "arm3.yaml", "-p", "smoke", "--queries", "queries.json")

    def edited(name: str, file: str, old: str, new: str, needle: str, args: tuple[str, ...] = (),
               extra: dict | None = None) -> Case:
        text = world[file].decode()
        assert old in text, (name, old)
        files = {**world, file: text.replace(old, new, 1).encode(), **(extra or {})}
        return Case(name, args or ("sample", "-s", "arm3.yaml", "-p", "smoke"), needle, files)

    bad_obj = "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n"
    huge_obj = "v 0 0 0\nv 1e300 0 0\nv 0 1 0\nf 1 2 3\n"
    points = "name: x\ndim: 3\npoints: {path: p.npy, grid: 8}\n"
    return [
        # URDF numbers: origins, axes, limits, mimic factors, geometry, inertia
        edited("urdf origin nan", URDF, JOINT2_ORIGIN, '<origin xyz="nan 0 0.3"/>',
               "arm3.urdf: joint 'joint2': <origin xyz>: expected 3 finite numbers of at most 10000 m, got 'nan 0 0.3'"),
        edited("urdf origin huge", URDF, JOINT2_ORIGIN, '<origin xyz="1e300 0 0.3"/>', "joint 'joint2': <origin xyz>"),
        edited("urdf origin words", URDF, JOINT2_ORIGIN, '<origin xyz="up 0 0.3"/>', "joint 'joint2': <origin xyz>"),
        edited("urdf origin two numbers", URDF, JOINT2_ORIGIN, '<origin xyz="0 0.3"/>', "joint 'joint2': <origin xyz>"),
        edited("urdf rpy inf", URDF, '<origin xyz="0 0 0.15"/>', '<origin xyz="0 0 0.15" rpy="0 inf 0"/>',
               "link 'link1': <origin rpy>: expected 3 finite numbers, got '0 inf 0'"),
        edited("urdf axis zero", URDF, '<axis xyz="0 0 1"/>', '<axis xyz="0 0 0"/>',
               "joint 'joint1': <axis xyz>: expected 3 finite numbers, not all 0"),
        edited("urdf axis nan", URDF, '<axis xyz="0 0 1"/>', '<axis xyz="0 nan 1"/>', "joint 'joint1': <axis xyz>"),
        edited("urdf limit lower nan", URDF, 'lower="-1.5"', 'lower="nan"',
               "joint 'joint2': <limit lower>: expected a finite number, got 'nan'"),
        edited("urdf limit upper words", URDF, 'upper="1.5"', 'upper="high"', "joint 'joint2': <limit upper>"),
        edited("urdf limit reversed", URDF, 'lower="-1.5" upper="1.5"', 'lower="1.5" upper="-1.5"',
               "joint 'joint2': <limit>: lower 1.5 is above upper -1.5"),
        edited("urdf limit outside a turn", URDF, 'lower="-1.5" upper="1.5"', 'lower="4" upper="5"',
               "joint 'joint2': its <limit> [4, 5] leaves no range within [-pi, pi]"),
        edited("urdf velocity negative", URDF, 'velocity="1"', 'velocity="-1"', "<limit velocity>: expected a finite number >= 0"),
        edited("urdf effort inf", URDF, 'effort="1"', 'effort="inf"', "<limit effort>"),
        edited("urdf mimic multiplier nan", URDF, 'multiplier="0.5"', 'multiplier="nan"',
               "joint 'finger_joint': <mimic multiplier>: expected a finite number"),
        edited("urdf mimic unknown joint", URDF, 'mimic joint="joint3"', 'mimic joint="joint9"', "<mimic joint='joint9'>: no such joint"),
        edited("urdf mesh scale zero", URDF, 'link3.stl"/>', 'link3.stl" scale="0 0 0"/>',
               "link 'link3': <mesh scale>: expected 1 or 3 numbers > 0, got '0 0 0'"),
        edited("urdf mesh scale nan", URDF, 'link3.stl"/>', 'link3.stl" scale="nan"/>', "link 'link3': <mesh scale>"),
        edited("urdf mesh scale two numbers", URDF, 'link3.stl"/>', 'link3.stl" scale="1 1"/>', "link 'link3': <mesh scale>"),
        edited("urdf sphere radius nan", URDF, 'radius="0.03"', 'radius="nan"', "link 'finger': <sphere radius>"),
        edited("urdf box size negative", URDF, 'size="0.3 0.06 0.06"', 'size="0.3 -0.06 0.06"', "link 'link2': <box size>"),
        edited("urdf box size missing", URDF, 'size="0.3 0.06 0.06"', '', "link 'link2': <box size>: expected 3 numbers > 0"),
        edited("urdf cylinder huge", URDF, 'length="0.3"', 'length="1e300"', "link 'link1': <cylinder length>"),
        edited("urdf mass negative", URDF, '<link name="link1">', INERTIAL.format(-1, 1), "link 'link1': <mass value>"),
        edited("urdf inertia nan", URDF, '<link name="link1">', INERTIAL.format(1, "nan"), "link 'link1': <inertia ixx>"),
        edited("urdf mesh vertex nan", URDF, "package://arm3_description/meshes/link3.stl", "../meshes/bad.obj",
               "bad.obj: vertex 2 [0.0, nan, 0.0]: expected finite coordinates",
               extra={"robot/arm3_description/meshes/bad.obj": bad_obj}),
        edited("urdf mesh vertex huge", URDF, "package://arm3_description/meshes/link3.stl", "../meshes/bad.obj",
               "bad.obj: vertex 1", extra={"robot/arm3_description/meshes/bad.obj": huge_obj}),
        # URDF trees
        edited("urdf cycle", URDF, "</robot>", '<joint name="loop" type="fixed"><parent link="tool"/><child link="base_link"/></joint></robot>',
               "lies below itself (the joints make a cycle)"),
        edited("urdf two parents", URDF, "</robot>", '<joint name="extra" type="fixed"><parent link="base_link"/><child link="link2"/></joint></robot>',
               "link 'link2' is the child of two joints ('joint2', 'extra')"),
        edited("urdf two roots", URDF, "</robot>", '<link name="loose_part"/></robot>',
               "links 'base_link' and 'loose_part' are both roots"),
        edited("urdf joint to no link", URDF, '<child link="link2"/>', '<child link="link9"/>', "joint 'joint2': 'link9' is not a <link>"),
        edited("urdf joint without child", URDF, '<child link="link2"/>', '', "joint 'joint2': expected <child link=...>"),
        edited("urdf duplicate link", URDF, "</robot>", '<link name="link1"/></robot>', "link 'link1': expected a name of its own (two links have it)"),
        edited("urdf duplicate joint", URDF, '<joint name="joint2"', '<joint name="joint1"', "joint 'joint1': expected a name of its own (two joints"),
        edited("urdf root not robot", URDF, '<robot name="arm3">', '<model name="arm3">', "not a valid URDF"),
        # SRDF numbers and groups
        edited("srdf group state nan", SRDF, "</robot>", '<group_state name="home" group="arm"><joint name="joint1" value="nan"/></group_state></robot>',
               "arm3.srdf: group_state 'home': <joint value>: expected finite numbers, got 'nan'"),
        edited("srdf sphere radius negative", SRDF, "</robot>",
               '<link_sphere_approximation link="link1"><sphere center="0 0 0" radius="-1"/></link_sphere_approximation></robot>',
               "<sphere radius>: expected a finite number >= 0"),
        edited("scene group unknown", "arm3.yaml", "group: arm,", "group: nope,", "robot.group: no group 'nope' (groups: arm, wrist)"),
        edited("fixed joint outside its limit", "arm3.yaml", "group: arm,", "joints: [joint1, joint2], fixed_joints: {joint3: 1.0e+300},",
               "robot.fixed_joints.joint3: 1e+300 is outside its <limit> [-2, 2]"),
        edited("base position huge", "arm3.yaml", "group: arm,", "group: arm, base_xyz: [1.0e+300, 0, 0],",
               "robot.base_xyz.0: Input should be less than or equal to 10000"),
        # MoveIt planning scenes
        edited("moveit position huge", MOVEIT_SCENE, "- 0.7495004165278026", "- 1.0e+300",
               "world.collision_objects.0 ('rotated_box').primitive_poses.0.position: expected 3 finite numbers of at most 10000 m"),
        edited("moveit position nan", MOVEIT_SCENE, "- 0.7495004165278026", "- .nan", "primitive_poses.0.position"),
        edited("moveit quaternion zero", MOVEIT_SCENE, "- 0.3826834323650898\n      - 0.9238795325112867", "- 0.0\n      - 0.0",
               "primitive_poses.0.orientation: a zero quaternion"),
        edited("moveit quaternion inf", MOVEIT_SCENE, "- 0.9238795325112867", "- .inf", "primitive_poses.0.orientation: expected 4 finite numbers"),
        edited("moveit dimensions huge", MOVEIT_SCENE, "- 0.1\n      type: box", "- 1.0e+300\n      type: box",
               "primitives.0.dimensions: a box needs 3 numbers > 0 and at most 10000 m"),
        # MoveIt requests
        edited("request group unknown", REQUEST, "group_name: arm", "group_name: gripper",
               "request0000.yaml: group_name 'gripper': the robot has no planning group 'gripper' (groups: arm, wrist)", evaluate),
        edited("request group of other joints", REQUEST, "group_name: arm", "group_name: wrist",
               "group_name 'wrist': plans the joints joint3, the scene's robot plans joint1, joint2, joint3", evaluate),
        edited("request group a number", REQUEST, "group_name: arm", "group_name: 7", "group_name 7: expected the name", evaluate),
        edited("request tolerance negative", REQUEST, "tolerance_above: 0.01", "tolerance_above: -0.01",
               "goal_constraints.0.joint_constraints.0.tolerance_above: expected a finite number >= 0", evaluate),
        edited("request joint the urdf lacks", REQUEST, "- finger_joint", "- gripper_joint",
               "start_state.joint_state.name.3: unknown joint 'gripper_joint'", evaluate),
        edited("request scaling above 1", REQUEST, "group_name: arm", "group_name: arm\nmax_velocity_scaling_factor: 2",
               "request0000.yaml: max_velocity_scaling_factor: expected a number in (0, 1] (0: 1), got 2",
               ("plan", "-s", "arm3.yaml", "-p", "smoke", "--request", REQUEST)),
        edited("request position nan", REQUEST, "position: -0.4", "position: .nan", "joint 'joint2': expected a finite number", evaluate),
        # point clouds and meshes
        scene("npy of strings", points, needle="p.npy: expected an array of numbers, got dtype <U1", extra={"p.npy": _npy([["a", "b", "c"]])}),
        scene("npy of records", points, needle="p.npy: expected an array of numbers",
              extra={"p.npy": _npy(np.zeros(4, dtype=[("x", "f4"), ("y", "f4"), ("z", "f4")]))}),
        scene("npy of objects", points, needle="p.npy: cannot read the point cloud", extra={"p.npy": _npy(np.array([[1, None, 2]], dtype=object))}),
        scene("npy 2 columns", points, needle="expected points of shape (N, 3), got (4, 2)", extra={"p.npy": _npy(np.zeros((4, 2)))}),
        scene("npy point huge", points, needle="p.npy: point [1e+300, 0.0, 0.0]: expected coordinates of at most 10000",
              extra={"p.npy": _npy([[0.0, 0.0, 0.0], [1e300, 0.0, 0.0], [0.0, 1.0, 0.0]])}),
        scene("npy all nan", points, needle="no points with finite coordinates", extra={"p.npy": _npy(np.full((4, 3), np.nan))}),
        scene("mesh vertex nan", "name: x\ndim: 3\nmesh: {path: m.obj, grid: 8}\n", needle="m.obj: vertex 2", extra={"m.obj": bad_obj}),
        scene("mesh vertex huge", "name: x\ndim: 3\nmesh: {path: m.obj, grid: 8}\n", needle="m.obj: vertex 1", extra={"m.obj": huge_obj}),
        # method files and --set keys
        wall_scene("method overrides a list", "train", "-p", "smoke", "-m", "m.yaml", needle="m.yaml: overrides: expected a mapping",
                   files={"m.yaml": "name: m\ntype: pntfields\noverrides: [train]\n"}),
        wall_scene("method overrides a string", "train", "-p", "smoke", "-m", "m.yaml", needle="m.yaml: overrides: expected a mapping",
                   files={"m.yaml": "name: m\ntype: pntfields\noverrides: fast\n"}),
        wall_scene("method file nested deeply", "train", "-p", "smoke", "-m", "m.yaml", needle="nested deeper than 64 levels",
                   files={"m.yaml": "name: m\ntype: pntfields\noverrides: " + "{a: " * 300 + "1" + "}" * 300 + "\n"}),
        override("set key 1500 deep", ".".join(["a"] * 1500) + "=1", "--set: 'a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a."),
        override("set value nested deeply", "train.trainer=" + "{a: " * 300 + "1" + "}" * 300,
                 "...: train.trainer: Input should be a valid dictionary"),
    ]


def _tree(root: Path) -> dict[str, tuple[int, int]]:
    """Every file under ``root``: (size, modification time)."""
    return {str(p.relative_to(root)): (p.stat().st_size, p.stat().st_mtime_ns) for p in root.rglob("*") if p.is_file()}


CASE_SECONDS = 60   # a case that has not ended by then is a hang


class _Hang(BaseException):
    """Raised by the alarm: not an Exception, so that no handler of the code under test can take it."""


def _alarm(signum, frame):
    raise _Hang(f"no exit within {CASE_SECONDS} s")


def _run(case: Case, work: Path) -> tuple[int, str, str, list[str]]:
    """The case in its folder: (exit code, stderr, the exception if not an exit, MLflow run statuses)."""
    from typer.testing import CliRunner

    from pnmp_app.cli import app

    os.chdir(work)
    env = {"PNMP_CONF_DIR": str(REPO / "conf"), "MLFLOW_TRACKING_URI": f"sqlite:///{work / 'mlflow.db'}"}
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(CASE_SECONDS)
    try:
        result = CliRunner().invoke(app, list(case.args), env=env)
    except _Hang as exc:
        return 1, "", repr(exc), []
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
    crash = "" if isinstance(result.exception, SystemExit) or result.exception is None else repr(result.exception)
    statuses = []
    if (work / "mlflow.db").is_file():
        with sqlite3.connect(work / "mlflow.db") as db:
            statuses = [row[0] for row in db.execute("SELECT status FROM runs")]
    return result.exit_code, result.stderr, crash, statuses


def _problems(case: Case, code: int, stderr: str, crash: str, statuses: list[str], folder: Path) -> list[str]:
    lines = stderr.strip().splitlines()
    found = []
    if code != 2 or crash:
        found.append(f"exit code {code} {crash}")
    if len(lines) != 1 or not lines[0].startswith("error: ") or "Traceback" in stderr:
        found.append(f"stderr is not one error line: {stderr[-600:]!r}")
    elif case.needle not in lines[0]:
        found.append(f"{case.needle!r} not in {lines[0]!r}")
    if "RUNNING" in statuses:
        found.append(f"MLflow runs left {statuses}")
    if sorted(p.name for p in folder.iterdir()) != ["work"]:
        found.append(f"wrote beside its folder: {sorted(p.name for p in folder.iterdir())}")
    changed = [name for name, body in case.files.items() if not (folder / "work" / name).is_file()
               or (folder / "work" / name).read_bytes() != (body if isinstance(body, bytes) else body.encode())]
    if changed:
        found.append(f"changed or removed its input files {changed}")
    return found


HALVES = 2   # the cases split in turn over this many tests, which the suite's workers run side by side


@pytest.mark.long
@pytest.mark.parametrize("half", range(HALVES))
def test_bad_inputs_get_one_line_errors(tmp_path, half):
    every = CASES + _model_cases(tmp_path) + _robot_cases() + _trainer_cases()
    assert len(every) >= 160 and len({c.name for c in every}) == len(every)
    cases = every[half::HALVES]
    cases_dir = tmp_path / "cases"
    folders = []
    for i, case in enumerate(cases):
        work = cases_dir / f"{i:03d}" / "work"
        work.mkdir(parents=True)
        for name, body in case.files.items():
            (work / name).parent.mkdir(parents=True, exist_ok=True)
            (work / name).write_bytes(body if isinstance(body, bytes) else body.encode())
        folders.append(work.parent)
    conf, parent, repo = _tree(REPO / "conf"), sorted(os.listdir(tmp_path.parent)), sorted(os.listdir(REPO))

    outcomes = [_run(case, folder / "work") for case, folder in zip(cases, folders)]
    os.chdir(tmp_path)

    failures = [f"{case.name}: {problem}" for case, outcome, folder in zip(cases, outcomes, folders)
                for problem in _problems(case, *outcome, folder)]
    assert not failures, "\n".join(failures)
    assert sorted(os.listdir(cases_dir)) == sorted(f.name for f in folders)
    assert sorted(os.listdir(tmp_path)) == ["cases", "mlflow.db"]   # the cases and the test's own store
    assert sorted(os.listdir(tmp_path.parent)) == parent
    assert sorted(os.listdir(REPO)) == repo
    assert _tree(REPO / "conf") == conf

