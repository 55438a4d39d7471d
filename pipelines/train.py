"""Stage ``train``: progressive P-NTFields training with Lightning, logged to MLflow, resumable."""

from __future__ import annotations

import functools
from collections.abc import Sequence
from pathlib import Path

import lightning as L
from lightning.pytorch.callbacks import Callback, ModelCheckpoint
from lightning.pytorch.loggers import MLFlowLogger

from pipelines.context import StageContext
from pipelines.label import load_npz
from pipelines.tracking import launched_as_rank_zero, log_metrics, rank_zero_stage_run, tracking_uri
from pnmp.data.datamodule import PairDataModule
from pnmp.data.labels import SpeedOracle
from pnmp.errors import PnmpError
from pnmp.model.checkpoint import save_time_field
from pnmp.training.callbacks import training_callbacks
from pnmp.training.clock import TrainingClock
from pnmp.training.module import TimeFieldModule
from pnmp.training.snapshots import SUFFIX as SNAPSHOT_SUFFIX
from pnmp.training.snapshots import FieldSnapshots
from pnmp.viz.fields import field_figure

LAST = "last.ckpt"


def build_module(ctx: StageContext) -> TimeFieldModule:
    bellman = ctx.run.method.bellman
    oracle = SpeedOracle(ctx.scene, bellman.speed_grid if bellman else None)
    return TimeFieldModule(ctx.scene.dim, len(ctx.scene.envs), ctx.run.model.model_dump(),
                           ctx.run.method.model_dump(), ctx.run.train.model_dump(), oracle)


def data_stages(ctx: StageContext) -> list[str]:
    """The stages whose output the method trains on (their time is the method's data-generation time)."""
    return ["fmm_data"] if ctx.run.method.loss == "supervised_fmm" else ["sample", "label"]


def training_arrays(ctx: StageContext) -> dict:
    """Pairs with their speed labels, or, for the supervised method, FMM-labelled pairs."""
    if data_stages(ctx) == ["fmm_data"]:
        return load_npz(ctx.fmm_pairs_file, "FMM-labelled pairs (`pnmp fmm-data`)")
    return {**load_npz(ctx.pairs_file, "pairs"), **load_npz(ctx.labels_file, "labels")}


def run(ctx: StageContext, resume: bool = False, extra_callbacks: Sequence[Callback] = ()) -> None:
    """Train (or resume) the method, in one process or, with ``train.devices`` > 1, in one per rank, each
    running this function: rank 0 owns the MLflow run and the files (``rank_zero_stage_run``).
    ``extra_callbacks`` run after the stage's own and before the checkpoint."""
    cfg = ctx.run.train
    arrays = training_arrays(ctx)
    ckpt_dir = ctx.checkpoint_dir
    last = ckpt_dir / LAST
    run_id_file = ckpt_dir.with_name(f"{ckpt_dir.name}.mlflow_run_id")   # beside the directory Lightning owns
    run_id = None
    if resume:
        if not last.is_file():
            raise PnmpError(f"{last}: no checkpoint to resume from (train without --resume first)")
        run_id = run_id_file.read_text().strip() if run_id_file.is_file() else None
    elif ckpt_dir.exists() and launched_as_rank_zero():
        for stale in [*ckpt_dir.glob("*.ckpt"), *ctx.snapshot_dir.glob(f"*{SNAPSHOT_SUFFIX}")]:
            stale.unlink()
    L.seed_everything(cfg.seed, workers=True, verbose=False)
    module = build_module(ctx)
    data = PairDataModule(arrays, cfg.batch_size, cfg.steps_per_epoch, cfg.seed)
    with rank_zero_stage_run(ctx, "train", run_id=run_id) as (client, run_id):
        ckpt_dir.mkdir(parents=True, exist_ok=True)
        if client is not None:   # rank 0
            run_id_file.write_text(run_id)
        logger = MLFlowLogger(tracking_uri=tracking_uri(), run_id=run_id, experiment_name=ctx.scene.name)
        clock = TrainingClock(budget_s=cfg.time_budget_s)
        snapshots = (FieldSnapshots(cfg.snapshot_every_s, ctx.snapshot_dir, model_meta(ctx, run_id), clock)
                     if cfg.snapshot_every_s is not None else None)
        callbacks = training_callbacks(
            cfg.alpha, cfg.spike, cfg.batch_size * cfg.steps_per_epoch, cfg.field_images_every,
            functools.partial(field_figure, ctx.scene), clock, snapshots,
        )
        checkpoint = ModelCheckpoint(dirpath=ckpt_dir, filename="epoch{epoch:04d}", save_last=True,
                                     save_top_k=1, every_n_epochs=1)
        trainer = L.Trainer(
            max_epochs=cfg.epochs, accelerator=cfg.accelerator, devices=cfg.devices, strategy=cfg.strategy,
            precision=cfg.precision, logger=logger, callbacks=[*callbacks, *extra_callbacks, checkpoint],
            use_distributed_sampler=False, enable_model_summary=False, num_sanity_val_steps=0,
            log_every_n_steps=max(1, cfg.steps_per_epoch), deterministic=False,
        )
        trainer.fit(module, datamodule=data, ckpt_path=str(last) if resume else None)
        if trainer.is_global_zero:   # training seconds of all fits of this run, snapshot writing excluded
            export(ctx, module, client, run_id, clock.seconds(), trainer)


def model_meta(ctx: StageContext, run_id: str) -> dict[str, str]:
    """What a model file or snapshot says about where it comes from."""
    return {"scene": ctx.scene.name, "method": ctx.method, "preset": ctx.run.preset, "run_id": run_id}


def export(ctx: StageContext, module: TimeFieldModule, client, run_id: str, seconds: float, trainer) -> None:
    """Write the model file and log it, the last checkpoint and the final metrics to MLflow."""
    field = module.field.to("cpu").float()
    save_time_field(ctx.model_file, field, {**model_meta(ctx, run_id), "epochs": trainer.current_epoch,
                                            "train_time_s": seconds})
    client.log_artifact(run_id, str(ctx.model_file), "checkpoints")
    last = Path(ctx.checkpoint_dir) / LAST
    if last.is_file():
        client.log_artifact(run_id, str(last), "checkpoints")
    n_params = sum(p.numel() for p in field.parameters())
    log_metrics(client, run_id, {"train_time_s": seconds, "n_parameters": n_params})
    print(f"wrote {ctx.model_file} ({n_params} parameters) after {seconds:.0f} s")
