"""A baseline's file (``conf/baselines/<name>.yaml``) with the preset's changes to its params; apart from
``pnmp_app.conf`` so that only the stages that run a baseline depend on the baselines' code."""

from __future__ import annotations

from pydantic import ValidationError

from pnmp.baselines import make_baseline
from pnmp.baselines.baseline_config import BaselineConfig
from pnmp.config import RunConfig
from pnmp.errors import PnmpError
from pnmp.files import read_yaml
from pnmp.schema import check_name, validation_error
from pnmp_app.conf import conf_dir, names, shown
from pnmp_app.context import StageContext


def load_baseline_config(name: str, run: RunConfig) -> tuple[BaselineConfig, str]:
    """The baseline's file with the preset's ``baselines.<name>`` params merged over it; returns the config
    and a description of where its params came from (for error messages)."""
    path = conf_dir() / "baselines" / f"{check_name(name, '--baseline')}.yaml"
    if not path.is_file():
        raise PnmpError(f"--baseline: unknown baseline {name!r} (known: {', '.join(names('baselines'))})")
    try:
        cfg = BaselineConfig.model_validate(read_yaml(path))
    except ValidationError as exc:
        raise validation_error(shown(path), exc) from None
    overrides = run.baselines.get(name, {})
    source = shown(path) + (f" with presets/{run.preset}.yaml baselines.{name}" if overrides else "")
    return cfg.model_copy(update={"params": {**cfg.params, **overrides}}), source


def fmm_grid(ctx: StageContext) -> int:
    """The FMM baseline's grid size for this scene: the field error uses the same grid."""
    cfg, source = load_baseline_config("fmm", ctx.run)
    baseline, params = make_baseline(cfg.type, cfg.params, source)
    return baseline.grid_size(ctx.scene, params)
