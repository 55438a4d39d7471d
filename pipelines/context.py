"""What every stage needs: the scene, the resolved run config, the file layout and the device."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import torch

from pnmp.config import RunConfig, load_run_config, load_scene_config
from pnmp.scenes import Scene
from pnmp.scenes.scene import build_scene


@dataclass(frozen=True)
class StageContext:
    scene: Scene
    run: RunConfig
    root: Path

    @property
    def method(self) -> str:
        return self.run.method.name

    @property
    def pairs_file(self) -> Path:
        return self.root / "data" / self.scene.name / "pairs.npz"

    @property
    def labels_file(self) -> Path:
        return self.root / "data" / self.scene.name / "labels.npz"

    @property
    def model_file(self) -> Path:
        return self.root / "models" / self.scene.name / self.method / "model.pt"

    @property
    def checkpoint_dir(self) -> Path:
        return self.root / "checkpoints" / self.scene.name / self.method

    @property
    def metrics_dir(self) -> Path:
        return self.root / "metrics" / self.scene.name

    @property
    def plots_dir(self) -> Path:
        return self.root / "plots" / self.scene.name


def make_context(scene: str, preset: str = "cpu", method: str = "pntfields", overrides: list[str] = (),
                 root: str | Path = ".") -> StageContext:
    """Load and validate everything a stage needs; bad input raises a one-line PnmpError."""
    scene_cfg, path = load_scene_config(scene)
    run = load_run_config(scene_cfg, path, preset, method, list(overrides))
    return StageContext(scene=build_scene(scene_cfg, path), run=run, root=Path(root))


def device() -> torch.device:
    """CUDA when present, else CPU."""
    return torch.device("cuda" if torch.cuda.is_available() else "cpu")

