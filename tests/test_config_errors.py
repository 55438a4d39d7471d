"""Bad input gets one line naming the file, key and value, exit code 2, and nothing half written."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from pnmp_app.cli import app

runner = CliRunner()


def _run(*args):
    result = runner.invoke(app, list(args))
    return result.exit_code, (result.stderr or "") + (result.stdout or "")


def _assert_one_line_error(code, out, *needles):
    assert code == 2, out
    lines = [ln for ln in out.strip().splitlines() if ln.strip()]
    assert len(lines) == 1, out
    assert lines[0].startswith("error: ")
    assert "Traceback" not in out
    for n in needles:
        assert n in lines[0], (n, lines[0])


@pytest.mark.parametrize(
    "body, needles",
    [
        ("name: x\ndim: 2\nobstacles: []\ncolour: red\n", ["colour", "unknown key"]),
        ("name: x\ndim: 4\nobstacles: []\n", ["dim", "4"]),
        ("name: x\ndim: 2\nobstacles:\n  - {type: box, center: [0.0, 0.0, 0.0], size: [0.1, 0.1]}\n",
         ["obstacles.0.center", "expected 2 values", "[0.0, 0.0, 0.0]"]),
        ("name: x\ndim: 2\nobstacles:\n  - {type: box, center: [0.45, 0.0], size: [0.2, 0.1]}\n",
         ["obstacles.0", "outside the workspace", "[0.45, 0.0]"]),
        ("name: x\ndim: 2\nobstacles:\n  - {type: box, center: [0.0, 0.0], size: [-0.1, 0.1]}\n",
         ["obstacles.0.size", "positive"]),
        ("name: x\ndim: 2\nobstacles: [\n", ["not valid YAML"]),
    ],
)
def test_bad_scene_file(tmp_path, body, needles):
    path = tmp_path / "bad.yaml"
    path.write_text(body)
    code, out = _run("sample", "--scene", str(path), "--preset", "smoke")
    _assert_one_line_error(code, out, str(path), *needles)
    assert not (tmp_path / "data").exists()


def test_bad_override_names_its_source(wall_scene):
    code, out = _run("sample", "--scene", str(wall_scene), "--preset", "smoke", "--set", "data.pairs_per_env=-5")
    _assert_one_line_error(code, out, "--set data.pairs_per_env=-5", "data.pairs_per_env", "-5")
    code, out = _run("sample", "--scene", str(wall_scene), "--preset", "smoke", "--set", "train.epocs=3")
    _assert_one_line_error(code, out, "train.epocs", "unknown key")


def test_unknown_scene_and_preset(wall_scene):
    _assert_one_line_error(*_run("sample", "--scene", "nowhere", "--preset", "smoke"), "--scene", "nowhere")
    _assert_one_line_error(*_run("sample", "--scene", str(wall_scene), "--preset", "huge"), "--preset", "huge")


def test_missing_checkpoint(wall_scene):
    code, out = _run("evaluate", "--scene", str(wall_scene), "--preset", "smoke")
    _assert_one_line_error(code, out, "model.pt", "not found")
    assert not (wall_scene.parent / "metrics").exists()


@pytest.mark.parametrize(
    "start, needle",
    [("0.0,-0.2", "in collision"), ("0.7,0.0", "outside the workspace"), ("0.1", "expected 2 coordinates")],
)
def test_plan_rejects_bad_start(wall_scene, start, needle):
    code, out = _run("plan", "--scene", str(wall_scene), "--preset", "smoke", "--start", start, "--goal", "0.3,0.0")
    _assert_one_line_error(code, out, "--start", needle, )


def test_bad_queries_file(wall_scene, tmp_path):
    queries = tmp_path / "q.json"
    queries.write_text(json.dumps({"starts": [[-0.3, 0.0], [0.0, -0.3]], "goals": [[0.3, 0.0], [0.3, 0.1]]}))
    code, out = _run("evaluate", "--scene", str(wall_scene), "--preset", "smoke", "--queries", str(queries))
    _assert_one_line_error(code, out, str(queries), "starts.1", "[0.0, -0.3]", "in collision")
    queries.write_text(json.dumps({"starts": [[-0.3, 0.0]], "goals": [[0.3, 0.0, 0.1]]}))
    code, out = _run("evaluate", "--scene", str(wall_scene), "--preset", "smoke", "--queries", str(queries))
    _assert_one_line_error(code, out, "goals.0", "expected 2 coordinates")


def test_yaml_lists_and_exponent_floats_validate(tmp_path):
    from pnmp.files import read_yaml
    from pnmp.robots.robot_config import RobotSpec

    path = tmp_path / "robot.yaml"
    path.write_text("urdf: airo-models:ur5e\nallowed_collisions: [[wrist_1_link, wrist_3_link]]\nsdf_resolution: 1e-2\n")
    spec = RobotSpec.model_validate(read_yaml(path))
    assert spec.allowed_collisions == [("wrist_1_link", "wrist_3_link")] and spec.sdf_resolution == 0.01


def test_outputs_outside_the_project_are_refused(wall_scene, tmp_path):
    from pnmp.errors import PnmpError
    from pnmp_app.context import make_context

    ctx = make_context(str(wall_scene), "smoke", root=tmp_path / "project")
    assert ctx.metrics_file("fmm") == tmp_path / "project" / "metrics" / "wall" / "fmm.json"
    for name in ("../../../x", str(tmp_path / "elsewhere")):
        with pytest.raises(PnmpError, match="outside the project folder"):
            ctx.metrics_file(name)


def test_plan_output_has_no_nan():
    from pnmp_app.plan_one import finite_or_null

    out = finite_or_null({"length": float("nan"), "margin": float("inf"), "path": [[0.1, float("nan")]], "env": 0})
    assert json.dumps(out, allow_nan=False) == '{"length": null, "margin": null, "path": [[0.1, null]], "env": 0}'


def test_every_shipped_config_resolves():
    """Every method config of conf/methods, with every preset, on every scene, validates against its
    registered type; stages that train nothing resolve without a method."""
    from pnmp.methods import method_type
    from pnmp_app.conf import load_run_config, load_scene_config, names

    for scene_name in names("scenes"):
        scene, path = load_scene_config(scene_name)
        for preset in names("presets"):
            assert load_run_config(scene, path, preset, None).method is None
            for method in names("methods"):
                run = load_run_config(scene, path, preset, method)
                assert run.method.name == method
                assert isinstance(run.method, method_type(run.method.type, method).Config)


def test_a_scene_sets_its_own_method_settings(wall_scene):
    """``methods.<type>`` in a scene file is merged over the method's file for that type only, and a bad
    value there is reported against the scene file."""
    from pnmp_app.conf import load_run_config, load_scene_config

    wall_scene.write_text(wall_scene.read_text() + "methods:\n  bellman: {steps: [0.05, 0.2], directions: 12}\n")
    scene, path = load_scene_config(str(wall_scene))
    bellman = load_run_config(scene, path, "smoke", "bellman").method
    assert bellman.steps == [0.05, 0.2] and bellman.directions == 12 and bellman.horizon == 4   # the rest from the file
    assert load_run_config(scene, path, "smoke", "pntfields").method.type == "pntfields"
    wall_scene.write_text(wall_scene.read_text().replace("directions: 12", "directions: -1"))
    code, out = _run("train", "--scene", str(wall_scene), "--preset", "smoke", "--method", "bellman")
    _assert_one_line_error(code, out, f"{wall_scene} (methods.bellman)", "method.directions", "-1")


def test_the_alias_guard_counts_what_aliases_add_not_the_document(monkeypatch):
    """A document without aliases is read whatever its size (as a 20,480-triangle MoveIt mesh is, with the
    limit at 100,000); aliases that add more than MAX_YAML_VALUES values are refused, fewer are read. Here
    with the limit at 1,000 values, so that the documents are small."""
    import pnmp.files
    from pnmp.errors import PnmpError
    from pnmp.files import parse_yaml

    monkeypatch.setattr(pnmp.files, "MAX_YAML_VALUES", 1000)
    mesh = parse_yaml("triangles: [" + ", ".join(f"[{i}, {i + 1}, {i + 2}]" for i in range(1000)) + "]\n", "mesh")
    assert len(mesh["triangles"]) == 1000 and mesh["triangles"][-1] == [999, 1000, 1001]   # 4,001 values
    row = "[" + ", ".join(["0"] * 99) + "]"   # 100 values
    assert len(parse_yaml(f"a: &a {row}\nb: [{', '.join(['*a'] * 10)}]\n", "small")["b"]) == 10   # adds 1,000
    with pytest.raises(PnmpError, match="aliases expand it by more than 1000 values"):
        parse_yaml(f"a: &a {row}\nb: [{', '.join(['*a'] * 11)}]\n", "bomb")   # adds 1,100


def test_a_presets_method_settings_come_after_the_method_file_and_before_the_scene(tmp_path, wall_scene, monkeypatch):
    """``methods.<type>`` in a preset: over the method file, under the scene's ``methods.<type>`` and --set;
    a bad value is one line naming the preset's section."""
    import shutil

    from pnmp_app.context import make_context

    from conftest import REPO

    conf = tmp_path / "conf"
    shutil.copytree(REPO / "conf", conf)
    monkeypatch.setenv("PNMP_CONF_DIR", str(conf))
    smoke = (conf / "presets" / "smoke.yaml").read_text().split("\nmethods:")[0]   # the smoke preset without its own

    def preset(methods: str) -> None:
        (conf / "presets" / "tiny.yaml").write_text(f"{smoke}\nmethods: {methods}\n")

    preset("{bellman: {speed_grid: 4096, horizon: 2}}")
    assert make_context(str(wall_scene), "tiny", "bellman").run.method.speed_grid == 4096
    assert make_context(str(wall_scene), "tiny", "pntfields").run.method.type == "pntfields"   # another type's
    scene = tmp_path / "scene.yaml"
    scene.write_text(wall_scene.read_text() + "methods:\n  bellman: {speed_grid: 1024}\n")
    run = make_context(str(scene), "tiny", "bellman").run
    assert (run.method.speed_grid, run.method.horizon) == (1024, 2)
    assert make_context(str(scene), "tiny", "bellman", ["method.speed_grid=512"]).run.method.speed_grid == 512
    preset("{bellman: {speed_grid: 3}}")
    _assert_one_line_error(*_run("train", "--scene", str(wall_scene), "--preset", "tiny", "--method", "bellman"),
                           "tiny.yaml (methods.bellman)", "method.speed_grid")
    preset("[bellman]")
    _assert_one_line_error(*_run("sample", "--scene", str(wall_scene), "--preset", "tiny"), "tiny.yaml", "methods")
