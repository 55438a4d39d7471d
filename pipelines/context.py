"""What every stage needs: the scene, the resolved run config and the project's file layout (without torch:
the stages of data, queries and comparison do not import it; a trained field is ``pnmp_app.trained``'s)."""

from __future__ import annotations

import os
import sys
from dataclasses import dataclass
from pathlib import Path

from pnmp.config import RunConfig
from pnmp.errors import PnmpError
from pnmp.files import read_yaml
from pnmp.scenes import Scene, build_scene
from pnmp_app.conf import load_run_config, load_scene_config

PROGRESS_SUFFIX = "_progress.json"


def result_name(name: str, queries_file: str | None, trained_on: str | None = None) -> str:
    """The name a method's or baseline's metrics, paths and picture are written under: its own for the
    held-out queries, ``<name>@<file stem>`` for a query file, so neither overwrites the other; with a model
    trained on another scene (``--model``), ``<name>@<that scene>`` first."""
    name = name if trained_on is None else f"{name}@{trained_on}"
    return name if queries_file is None else f"{name}@{Path(queries_file).stem}"


@dataclass(frozen=True)
class StageContext:
    scene: Scene
    run: RunConfig
    root: Path

    @property
    def method(self) -> str:
        """The learned method's name (a one-line error for a stage run without ``--method``)."""
        if self.run.method is None:
            raise PnmpError("--method: this stage needs a learned method (conf/methods)")
        return self.run.method.name

    def _output(self, *parts: str) -> Path:
        """``root/parts``, or a one-line error when it would lie outside the project root (checked on the
        path as written, so a folder the user links elsewhere stays usable)."""
        path = self.root.joinpath(*parts)
        root = os.path.abspath(self.root)
        if os.path.commonpath([root, os.path.abspath(path)]) != root:
            raise PnmpError(f"{path}: outside the project folder {root}; nothing is written there")
        return path

    @property
    def pairs_file(self) -> Path:
        return self._output("data", self.scene.name, "pairs.npz")

    @property
    def labels_file(self) -> Path:
        return self._output("data", self.scene.name, "labels.npz")

    @property
    def model_file(self) -> Path:
        return self._output("models", self.scene.name, self.method, "model.pt")

    @property
    def checkpoint_dir(self) -> Path:
        return self._output("checkpoints", self.scene.name, self.method)

    @property
    def snapshot_dir(self) -> Path:
        """Field snapshots taken during training (``train.snapshot_every_s``), one ``t<seconds>.pt`` each."""
        return self.checkpoint_dir / "snapshots"

    @property
    def metrics_dir(self) -> Path:
        return self._output("metrics", self.scene.name)

    @property
    def plots_dir(self) -> Path:
        return self._output("plots", self.scene.name)

    def metrics_file(self, name: str) -> Path:
        """Metrics of a learned method or a baseline, by its name: ``metrics/<scene>/<name>.json``."""
        return self._output("metrics", self.scene.name, f"{name}.json")

    def progress_file(self, name: str) -> Path:
        """Success rate of a learned method's snapshots against training time: ``metrics/<scene>/<name>_progress.json``."""
        return self._output("metrics", self.scene.name, f"{name}{PROGRESS_SUFFIX}")

    def progress_files(self) -> list[Path]:
        """Every method's progress file of this scene, by name."""
        return sorted(p for p in self.metrics_dir.glob(f"*{PROGRESS_SUFFIX}") if "@" not in p.name)

    def result_name(self, queries_file: str | None, trained_on: str | None = None) -> str:
        """The name ``evaluate`` writes its metrics, paths and picture under (:func:`result_name`)."""
        return result_name(self.method, queries_file, trained_on)

    def paths_file(self, name: str) -> Path:
        """The paths of the first plotted queries: ``paths/<scene>/<name>.npz``."""
        return self._output("paths", self.scene.name, f"{name}.npz")

    def trajectory_file(self, name: str, query: int) -> Path:
        """A plotted query's joint trajectory: ``paths/<scene>/<name>_trajectories/query_<i>.json``."""
        return self._output("paths", self.scene.name, f"{name}_trajectories", f"query_{query}.json")

    @property
    def fmm_pairs_file(self) -> Path:
        """Expert data (``fmm_data`` stage) of the method that trains on it: FMM travel times of sampled
        pairs, ``data/<scene>/<method>/fmm_pairs.npz``."""
        return self._output("data", self.scene.name, self.method, "fmm_pairs.npz")

    def stats_file(self, stage: str, method: str | None = None) -> Path:
        """What a data stage cost and wrote: ``metrics/<scene>/<stage>.json``; for ``fmm_data``, whose data is
        a method's (``method``, default this run's), ``metrics/<scene>/<method>_fmm_data.json``."""
        return self.metrics_file(f"{method or self.method}_{stage}" if stage == "fmm_data" else stage)

    def summary_file(self, name: str) -> Path:
        """A method's or baseline's headline numbers, one row of ``dvc metrics show``: ``summary/<scene>/<name>.json``."""
        return self._output("summary", self.scene.name, f"{name}.json")

    @property
    def summary_dir(self) -> Path:
        """The scene's files for ``dvc metrics show`` and ``dvc plots show``."""
        return self._output("summary", self.scene.name)

    def data_stages(self) -> list[str]:
        """The stages whose output the method trains on (their time is the method's data-generation time)."""
        from pnmp.methods import method_type   # the registry imports torch, which stages of data do without

        where = f"method {self.method}: type"   # a one-line error for a context without a method
        kind = method_type(self.run.method.type, where)
        why = kind.unsupported(self.scene)
        if why is not None:
            raise PnmpError(f"--method {self.method}: {why}")
        return list(kind.data_stages)

    @property
    def queries_file(self) -> Path:
        """The held-out query set every method is evaluated on (``queries`` stage)."""
        return self._output("data", self.scene.name, "queries.npz")

    def data_file(self, stage: str) -> Path:
        """The file a data stage writes (what a learned method's ``data_stages`` name, and the queries)."""
        files = {"sample": "pairs_file", "label": "labels_file", "fmm_data": "fmm_pairs_file", "queries": "queries_file"}
        return getattr(self, files[stage])

    @property
    def report_dir(self) -> Path:
        return self._output("reports", self.scene.name)

    def queries_report_dir(self, queries_file: str) -> Path:
        """The comparison of the rows on a user's query file: ``reports/<scene>/<file stem>/``."""
        return self._output("reports", self.scene.name, Path(queries_file).stem)


CACHE_DIR = ".pnmp-cache"   # under the project root: distance grids of meshes and point clouds


def make_context(scene: str, preset: str = "cpu", method: str | None = None, overrides: list[str] = (),
                 root: str | Path = ".") -> StageContext:
    """Load and validate everything a stage needs (``method`` None: a stage that trains nothing); bad input
    raises a one-line PnmpError."""
    scene_cfg, path = load_scene_config(scene)
    run = load_run_config(scene_cfg, path, preset, method, list(overrides))
    root = Path(root)
    built = build_scene(scene_cfg, path, root / CACHE_DIR)
    if built.robot is not None and built.robot.ignored:
        print(f"note: {built.robot.ignored}", file=sys.stderr)
    return StageContext(scene=built, run=run, root=root)


def pipeline_rows(scene: str, params_file: str | Path = "params.yaml") -> list[str]:
    """The comparison's rows for ``scene``: ``methods`` (each as ``<method>.seed<K>`` for every K of
    ``seeds``), ``expert_methods``, then ``baselines``, from the pipeline's params file."""
    params = read_yaml(Path(params_file))
    methods, seeds = params.get("methods", []), params.get("seeds", [0])
    if not isinstance(seeds, list) or not seeds or not all(type(k) is int and 0 <= k < 2**31 for k in seeds):
        raise PnmpError(f"{params_file}: seeds: expected a list of training seeds (integers >= 0), got {seeds!r}")
    rows = [*methods, *params.get("expert_methods", []), *params.get("baselines", [])]
    if not rows or not all(isinstance(r, str) for r in rows):
        raise PnmpError(f"{params_file}: methods, baselines: expected lists of config names, got {rows!r}")
    return [f"{m}.seed{k}" for m in methods for k in seeds] + rows[len(methods):]
