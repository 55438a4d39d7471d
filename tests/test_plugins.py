"""A new learned method is one module plus one YAML: a toy method added to a copy of the package trains and
evaluates through the CLI without touching any other file, and one from another distribution comes in
through the ``pnmp.methods`` entry-point group, its config model checking its settings."""

from __future__ import annotations

import pytest

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

from typer.testing import CliRunner

from pnmp_app.cli import app

REPO = Path(__file__).resolve().parent.parent

TOY_MODULE = '''"""A toy method: tau regressed on the scheduled speed at the start (scaled)."""

from pydantic import Field

from pnmp.methods import LearnedMethod, register, scheduled_speed
from pnmp.methods.method_config import MethodConfig


@register("toy")
class Toy(LearnedMethod):
    class Config(MethodConfig):
        scale: float = Field(1.0, gt=0)

    def loss(self, field, batch, alpha):
        tau = field(batch["starts"], batch["goals"], batch["env"])
        return ((tau - self.cfg.scale * scheduled_speed(batch["speed_start"], alpha)) ** 2).mean()
'''


def _pnmp(commands: list[list[str]], cwd: Path, env: dict) -> list[tuple[int, str, str]]:
    """``pnmp`` commands in turn in one new process (``cli_in_child.py``): (exit code, stdout, stderr) each."""
    child = subprocess.run([sys.executable, str(Path(__file__).with_name("cli_in_child.py"))], input=json.dumps(commands),
                           cwd=cwd, env=env, capture_output=True, text=True, timeout=300)
    assert child.returncode == 0, child.stderr[-3000:]
    return [tuple(outcome) for outcome in json.loads(child.stdout.splitlines()[-1])]


@pytest.mark.slow
def test_a_new_method_is_one_module_plus_one_yaml(tmp_path, wall_scene, compiled_kernels):
    code = tmp_path / "code"
    shutil.copytree(REPO / "pnmp", code / "pnmp")   # with numba's cached kernels (they key on the sources' mtimes)
    (code / "pnmp" / "methods" / "toy.py").write_text(TOY_MODULE)
    plugin = tmp_path / "plugin"   # the same class from another distribution, by entry point
    (plugin / "toy_plugin-0.1.dist-info").mkdir(parents=True)
    (plugin / "toy_plugin-0.1.dist-info" / "METADATA").write_text("Metadata-Version: 2.1\nName: toy-plugin\nVersion: 0.1\n")
    (plugin / "toy_plugin-0.1.dist-info" / "entry_points.txt").write_text("[pnmp.methods]\ntoy_ep = toy_plugin:Toy\n")
    (plugin / "toy_plugin.py").write_text(TOY_MODULE.replace('@register("toy")\n', "").replace(", register", ""))
    conf = tmp_path / "conf"
    shutil.copytree(REPO / "conf", conf)
    (conf / "methods" / "toy.yaml").write_text("name: toy\ntype: toy\nlabel: toy method\nscale: 0.5\n")
    (tmp_path / "toy_ep.yaml").write_text("name: toy_ep\ntype: toy_ep\n")

    runner = CliRunner()
    for stage in ("sample", "label", "queries"):
        assert runner.invoke(app, [stage, "--scene", str(wall_scene), "--preset", "smoke"]).exit_code == 0
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(code), str(plugin)]), "PNMP_CONF_DIR": str(conf)}
    toy = [[stage, "--scene", str(wall_scene), "--preset", "smoke", "--method", "toy"] for stage in ("train", "evaluate")]
    # the entry point's method is found by the same registry lookup: its own config model checks the --set
    # (before training starts: the toy module's run is what training and evaluation do with a type)
    bad = ["train", "--scene", str(wall_scene), "--preset", "smoke", "--method", str(tmp_path / "toy_ep.yaml"),
           "--set", "method.scale=-1"]
    *ran, refused = _pnmp([*toy, bad], tmp_path, env)
    for exit_code, _, err in ran:   # the module's method through both stages
        assert exit_code == 0, err[-3000:]
    metrics = json.loads((tmp_path / "metrics" / "wall" / "toy.json").read_text())
    assert metrics["n_queries"] == 10 and metrics["kind"] == "learned" and metrics["label"] == "toy method"
    assert refused[0] == 2 and refused[2].strip().splitlines() == [
        "error: --set method.scale=-1: method.scale: Input should be greater than 0 (got -1)"]
    # the installed package knows no toy type: the registry names the ones it has
    unknown = runner.invoke(app, ["train", "--scene", str(wall_scene), "--preset", "smoke", "--method",
                                  str(conf / "methods" / "toy.yaml")])
    assert unknown.exit_code == 2 and "unknown method type 'toy'" in unknown.output and "bellman" in unknown.output
