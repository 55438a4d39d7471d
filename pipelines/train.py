"""Stage ``train``: a learned method trained with Lightning from the run config, logged to MLflow, resumable.

:func:`run` builds everything from the context (method, field, data, callbacks, Trainer), fits, writes the
model file and returns a :class:`TrainResult` with the metrics and the objects, as lightning-hydra-template's
``train(cfg)`` does.
"""

from __future__ import annotations

import contextlib
import functools
import inspect
import logging
import math
import os
import tempfile
import warnings
from collections.abc import Iterator
from dataclasses import dataclass, field as dataclass_field
from pathlib import Path
from typing import Any

import lightning as L
from lightning.pytorch.accelerators import CPUAccelerator
from lightning.pytorch.callbacks import Callback, ModelCheckpoint
from lightning.pytorch.strategies import DDPStrategy

from pnmp.atomic import atomic_path
from pnmp.data.datamodule import PairDataModule
from pnmp.errors import PnmpError, one_line, short_repr
from pnmp.methods import LearnedMethod, make_method
from pnmp.model.checkpoint import nonfinite_weights, save_time_field, snapshot_files
from pnmp.model.conditioned_network import condition
from pnmp.model.build_field import build_field
from pnmp.model.warm_start import StartingModel, starting_model
from pnmp.training.callbacks import FieldImages, last_good_loss, training_callbacks
from pnmp.training.clock import TrainingClock
from pnmp.training.epoch_bar import EpochBar
from pnmp.training.module import TimeFieldModule
from pnmp.training.rendezvous import RendezvousDDP
from pnmp.training.resume import CheckpointIdentity, check_checkpoint
from pnmp.training.snapshots import FieldSnapshots
from pnmp.training_config import TrainConfig
from pnmp.viz.fields import field_figure
from pnmp_app.context import StageContext
from pnmp_app.data_files import command, read_data
from pnmp_app.locks import owner_lock
from pnmp_app.lightning_log import lightning_logger, without_leafspec_warning
from pnmp_app.tracking import Tracker, launched_as_rank_zero, log_metrics, rank_zero_stage_run, run_status, tracking_uri

LAST = "last.ckpt"


@dataclass
class TrainResult:
    metrics: dict[str, float]
    module: TimeFieldModule
    trainer: L.Trainer
    model_file: Path | None   # None on ranks other than 0


def build_method(ctx: StageContext) -> LearnedMethod:
    return make_method(ctx.run.method, ctx.run.train, ctx.scene)


def training_arrays(ctx: StageContext) -> dict:
    """The outputs of the method's data stages, checked and merged (pairs with speed labels, or FMM-labelled
    pairs); a one-line error when they do not hold the same number of pairs."""
    arrays: dict = {}
    for stage in ctx.data_stages():
        part = read_data(ctx, stage)
        rows = len(next(iter(part.values())))
        if arrays and rows != len(arrays["env"]):
            raise PnmpError(f"{ctx.data_file(stage)}: {rows} rows for "
                            f"{len(arrays['env'])} pairs (write it again: `{command(ctx, stage)}`)")
        arrays.update(part)
    return arrays


# Trainer keywords the stage sets itself, which ``train.trainer`` cannot change
STAGE_OPTIONS = {"use_distributed_sampler": False, "enable_model_summary": False, "num_sanity_val_steps": 0,
                 "log_every_n_steps": 1, "deterministic": False}   # the module logs per epoch itself (EpochMetrics)
OWN_KEYWORDS = {"logger", "callbacks", "enable_checkpointing", *STAGE_OPTIONS}
TRAINER_KEYWORDS = set(inspect.signature(L.Trainer.__init__).parameters) - {"self"}


def given_options(cfg: TrainConfig) -> list[tuple[str, str, Any]]:
    """The Trainer keywords that ``train`` gives, as (config key, keyword, value): epochs, accelerator,
    devices, nodes, strategy, precision, then any ``train.trainer``."""
    own = [(f"train.{k}", k, getattr(cfg, k)) for k in ("accelerator", "devices", "num_nodes", "strategy", "precision")]
    extra = [(f"train.trainer.{k}", k, v) for k, v in cfg.trainer.items()]
    return [("train.epochs", "max_epochs", cfg.epochs), *own, *extra]


@contextlib.contextmanager
def lightning_muted(warnings_too: bool = True) -> Iterator[None]:
    """A block without Lightning's information lines ("GPU available: ...", "`Trainer.fit` stopped: ...":
    the stage prints its own) and, with ``warnings_too``, its warnings (a Trainer built only to check its
    options)."""
    loggers = [logging.getLogger(name) for name in ("lightning.pytorch", "lightning.fabric")]
    levels = [logger.level for logger in loggers]
    for logger in loggers:
        logger.setLevel(logging.WARNING)
    try:
        with warnings.catch_warnings():
            if warnings_too:
                warnings.simplefilter("ignore")
            yield
    finally:
        for logger, level in zip(loggers, levels):
            logger.setLevel(level)


def _bare_trainer(options: dict[str, Any]) -> L.Trainer:
    """A Trainer of ``options`` alone (no logger, callbacks or checkpoints), built quietly."""
    with lightning_muted():
        return L.Trainer(**options, **STAGE_OPTIONS, logger=False, enable_checkpointing=False, enable_progress_bar=False)


def checked_trainer(given: list[tuple[str, str, Any]]) -> L.Trainer:
    """A Trainer of the ``given`` options alone; where Lightning refuses them, a one-line error naming the
    first one it refuses as they are added in turn."""
    for key, keyword, value in given:
        if keyword not in TRAINER_KEYWORDS:
            raise PnmpError(f"{key}: {short_repr(value)}: not a keyword of Lightning's Trainer")
        if keyword in OWN_KEYWORDS:
            raise PnmpError(f"{key}: {short_repr(value)}: set by the train stage itself; leave it out")
    try:
        return _bare_trainer({keyword: value for _, keyword, value in given})
    except Exception:   # Lightning refuses with TypeError, ValueError, MisconfigurationException...
        pass
    options: dict[str, Any] = {}
    for key, keyword, value in given:
        options[keyword] = value
        try:
            _bare_trainer(options)
        except Exception as exc:
            raise PnmpError(f"{key}: {short_repr(value)}: refused by Lightning's Trainer on this machine "
                            f"({one_line(exc)})") from None
    raise PnmpError(f"train: {short_repr(dict(options))}: refused by Lightning's Trainer on this machine")


def trainer_options(ctx: StageContext) -> dict[str, Any]:
    """Lightning Trainer keywords from ``train`` (:func:`given_options`), checked before the run reads or
    touches anything (:func:`checked_trainer`; on a CPU, at most a process per core), with Lightning's DDP
    as :class:`~pnmp.training.rendezvous.RendezvousDDP`."""
    cfg = ctx.run.train
    given = given_options(cfg)
    trainer = checked_trainer(given)
    cores = len(os.sched_getaffinity(0))
    if isinstance(trainer.accelerator, CPUAccelerator) and trainer.num_devices > cores:
        raise PnmpError(f"train.devices: {short_repr(cfg.devices)}: {trainer.num_devices} training processes "
                        f"on this machine's {cores} CPU cores; at most {cores}")
    options = {keyword: value for _, keyword, value in given}
    strategy = trainer.strategy
    if type(strategy) is DDPStrategy:   # chosen, or Lightning's pick for several processes
        options["strategy"] = RendezvousDDP(cfg.start_timeout_s, start_method=strategy._start_method,
                                            **strategy._ddp_kwargs)
    return options


def run(ctx: StageContext, resume: bool = False, callbacks: list[Callback] = (),
        init_from: Path | None = None) -> TrainResult:
    """:func:`fit`, once the Trainer's options and the starting model ``init_from`` (``--init-from``:
    :func:`~pnmp.model.warm_start.starting_model`) are checked (:func:`trainer_options`) and rank 0 (or the
    only process) has checked that the output folders are writable and taken the lock of the scene and
    method (:func:`output_lock`)."""
    options = trainer_options(ctx)
    start = None
    if init_from is not None:
        if resume:
            raise PnmpError(f"--init-from: {init_from}: not with --resume, which continues from the last "
                            f"checkpoint's weights")
        start = starting_model(init_from, ctx.scene.dim, len(ctx.scene.envs), ctx.scene.name, ctx.run.model)
    if not launched_as_rank_zero():
        return fit(ctx, options, resume, callbacks, start)
    check_writable([ctx.model_file.parent, ctx.checkpoint_dir])
    with output_lock(ctx):
        return fit(ctx, options, resume, callbacks, start)


def check_writable(folders: list[Path]) -> None:
    """Create each folder and a file in it, or a one-line error before any training time is spent."""
    for folder in folders:
        try:
            folder.mkdir(parents=True, exist_ok=True)
            tempfile.TemporaryFile(dir=folder).close()
        except OSError as exc:
            raise PnmpError(f"{folder}: cannot write there ({exc.strerror or exc}); nothing was trained") from None


def output_lock(ctx: StageContext) -> contextlib.AbstractContextManager:
    """The lock of the scene and method's checkpoints, run-id file and model (``<method>.lock`` beside the
    checkpoint folder): a second training of them stops with a one-line error naming the first's pid."""
    ckpt_dir = ctx.checkpoint_dir
    return owner_lock(ckpt_dir.with_name(f"{ckpt_dir.name}.lock"), f"{ctx.scene.name}/{ctx.method}")


def run_id_path(ctx: StageContext) -> Path:
    """The file naming the MLflow run of the last training (beside the directory Lightning owns)."""
    ckpt_dir = ctx.checkpoint_dir
    return ckpt_dir.with_name(f"{ckpt_dir.name}.mlflow_run_id")


def started_path(ctx: StageContext) -> Path:
    """The file naming the MLflow run of the last training started (written at its start; the run-id file
    names it only from its first checkpoint on)."""
    ckpt_dir = ctx.checkpoint_dir
    return ckpt_dir.with_name(f"{ckpt_dir.name}.mlflow_run_started")


def fail_left_running(client: Tracker, named_in: list[Path], run_id: str | None) -> None:
    """Mark FAILED each run that a file of ``named_in`` names if it is another than ``run_id`` and still
    RUNNING: its process is gone (killed with SIGKILL, or the tracking server was down when it ended), since
    this one holds the lock."""
    previous = {path.read_text().strip() for path in named_in if path.is_file()} - {"", run_id}
    for left in sorted(previous) if run_id is not None else []:
        if run_status(client, left) == "RUNNING":
            client.set_terminated(left, status="FAILED")
            print(f"note: MLflow run {left} of an earlier training was left RUNNING by a process that is gone; "
                  f"marked FAILED")


def file_identity(path: Path) -> tuple[int, int, int] | None:
    """What tells a file from one written in its place later (inode, size, modification time); None: none."""
    try:
        stat = path.stat()
    except FileNotFoundError:
        return None
    return stat.st_ino, stat.st_size, stat.st_mtime_ns


@dataclass
class PreviousTraining:
    """What a training replaces once it has written its first checkpoint (a start that fails before then
    leaves all of it as it was): the run-id file's name (``run_id``, None: tracking off) and the last
    training's checkpoints and snapshots (none on a resume), each as it was at the start."""

    run_id_file: Path
    run_id: str | None
    last: Path
    files: dict[Path, tuple[int, int, int] | None] = dataclass_field(default_factory=dict)

    @classmethod
    def of(cls, ctx: StageContext, run_id: str | None, resume: bool) -> PreviousTraining:
        last = ctx.checkpoint_dir / LAST
        stale = [] if resume else [*ctx.checkpoint_dir.glob("*.ckpt"), *snapshot_files(ctx.snapshot_dir)]
        return cls(run_id_path(ctx), run_id, last, {path: file_identity(path) for path in [last, *stale]})

    def replace_once_saved(self) -> bool:
        """When this training has written ``last.ckpt``: name its run in the run-id file (or remove it) and
        remove the last training's files that this one has not written again; whether it had."""
        if file_identity(self.last) in (None, self.files[self.last]):
            return False
        if self.run_id is None:
            self.run_id_file.unlink(missing_ok=True)
        else:
            self.run_id_file.write_text(self.run_id)
        for path, identity in self.files.items():
            if path != self.last and file_identity(path) == identity:
                path.unlink()
        return True


class ReplacingCheckpoint(ModelCheckpoint):
    """Lightning's ModelCheckpoint that, after the first checkpoint it writes, has rank 0 replace the
    previous training's files (:meth:`PreviousTraining.replace_once_saved`)."""

    def __init__(self, previous: PreviousTraining | None, **kwargs: Any):
        super().__init__(save_on_train_epoch_end=True, **kwargs)
        self.previous = previous

    def setup(self, trainer: L.Trainer, pl_module: L.LightningModule, stage: str) -> None:
        with warnings.catch_warnings():   # the folder holds the previous training's files until the first save
            warnings.filterwarnings("ignore", message="Checkpoint directory .* exists and is not empty")
            super().setup(trainer, pl_module, stage)

    def on_train_epoch_end(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        super().on_train_epoch_end(trainer, pl_module)
        if self.previous is not None and self.previous.replace_once_saved():
            self.previous = None


def fit(ctx: StageContext, options: dict[str, Any], resume: bool = False,
        callbacks: list[Callback] = (), start: StartingModel | None = None) -> TrainResult:
    """Train (or resume) ``ctx``'s method on its scene with the Trainer ``options`` (:func:`trainer_options`),
    in one process or, with ``train.devices`` > 1, in one per rank, each running this function: rank 0 owns
    the MLflow run and the files (``rank_zero_stage_run``), and replaces the last training's files once it
    has written its first checkpoint (:class:`PreviousTraining`). ``callbacks`` (e.g. a test's) run after
    the project's own and before the checkpoint. With ``start``, the field starts from its weights and the
    model file and MLflow run name it (``init_from``, ``init_from_scene``)."""
    cfg = ctx.run.train
    arrays = training_arrays(ctx)
    ckpt_dir = ctx.checkpoint_dir
    last = ckpt_dir / LAST
    run_id_file = run_id_path(ctx)
    run_id = None
    if resume:
        run_id = run_id_file.read_text().strip() if run_id_file.is_file() else None
    L.seed_everything(cfg.seed, workers=True, verbose=False)
    field = build_field(ctx.scene.dim, len(ctx.scene.envs), ctx.run.model)
    if start is not None:
        field.load_state_dict(start.field.state_dict())
    condition(field, ctx.scene.envs)   # an environment-conditioned field reads the scene's distance grids
    module = TimeFieldModule(field, build_method(ctx), cfg)
    if resume:   # before the MLflow run is reopened: a checkpoint that cannot continue leaves it as it was
        check_checkpoint(last, run_identity(ctx), module.state_dict())
    data = PairDataModule(arrays, cfg.batch_size, cfg.steps_per_epoch, cfg.seed)
    note = (f"training of {ctx.method} on {ctx.scene.name}: {cfg.epochs} epochs of {cfg.steps_per_epoch} batches "
            f"of {cfg.batch_size} pairs, {ctx.run.preset} preset"
            + (f", from {start.path} (trained on {start.scene})" if start is not None else ""))
    with rank_zero_stage_run(ctx, "train", run_id=run_id, note=note) as (client, run_id):
        ckpt_dir.mkdir(parents=True, exist_ok=True)
        previous = None
        if client is not None:   # rank 0
            fail_left_running(client, [run_id_file, started_path(ctx)], run_id)
            if run_id is not None:
                with atomic_path(started_path(ctx)) as tmp:
                    tmp.write_text(run_id)
            previous = PreviousTraining.of(ctx, run_id, resume)
            for key, value in (start.meta() if start is not None and run_id is not None else {}).items():
                client.set_tag(run_id, key, value)
        logger = lightning_logger(client or Tracker(tracking_uri()), run_id, ctx.scene.name)
        clock = TrainingClock(budget_s=cfg.time_budget_s)
        snapshots = (FieldSnapshots(cfg.snapshot_every_s, ctx.snapshot_dir, model_meta(ctx, run_id, start), clock)
                     if cfg.snapshot_every_s is not None else None)
        images = (FieldImages(cfg.field_images_every, functools.partial(field_figure, ctx.scene),
                              functools.partial(client.log_figure, run_id)) if client is not None else None)
        own = training_callbacks(cfg.alpha, cfg.spike, cfg.batch_size, images, clock, snapshots)
        # one file, last.ckpt, written once per epoch (Lightning writes it to a temporary file and renames it)
        checkpoint = ReplacingCheckpoint(previous, dirpath=ckpt_dir, filename=LAST.removesuffix(".ckpt"),
                                         save_top_k=1, every_n_epochs=1, enable_version_counter=False)
        with lightning_muted(warnings_too=False):
            trainer = L.Trainer(
                **options, **STAGE_OPTIONS, logger=logger or False,
                callbacks=[*own, *callbacks, EpochBar(f"training {ctx.method} on {ctx.scene.name}", cfg.epochs),
                           CheckpointIdentity(run_identity(ctx)), checkpoint],
            )
            with without_leafspec_warning():
                trainer.fit(module, datamodule=data, ckpt_path=str(last) if resume else None, weights_only=True)
        metrics = {"train_time_s": clock.seconds(), "n_parameters": float(sum(p.numel() for p in field.parameters())),
                   **module.epoch_metrics}
        model_file = None
        if trainer.is_global_zero:   # training seconds of all fits of this run, snapshot writing excluded
            model_file = export(ctx, module, client, run_id, metrics, trainer, start)
    return TrainResult(metrics, module, trainer, model_file)


def run_identity(ctx: StageContext) -> dict[str, str]:
    """What a checkpoint records about its run, and a resume must match."""
    return {"scene": ctx.scene.name, "method": ctx.method, "preset": ctx.run.preset}


def model_meta(ctx: StageContext, run_id: str | None, start: StartingModel | None = None) -> dict[str, str]:
    """What a model file or snapshot says about where it comes from (and the model it started from)."""
    return {**run_identity(ctx), "run_id": run_id or "", **(start.meta() if start is not None else {})}


def check_trained(ctx: StageContext, module: TimeFieldModule, trainer: L.Trainer) -> None:
    """A one-line error, before the model file is touched, when training ends with weights or a loss that
    are not finite (no epoch stood): the existing model is kept."""
    loss = last_good_loss(trainer)
    bad = nonfinite_weights(module.field.state_dict())
    if bad or loss is None or not math.isfinite(loss):
        last = module.epoch_metrics.get("train/loss")
        what = f"weights not finite ({bad[0]})" if bad else f"no epoch with a finite loss (the last: {last})"
        raise PnmpError(f"{ctx.model_file}: not replaced: training ended with {what}; check the data and train.lr")


def export(ctx: StageContext, module: TimeFieldModule, client, run_id: str, metrics: dict[str, float],
           trainer: L.Trainer, start: StartingModel | None = None) -> Path:
    """Write the model file (unless :func:`check_trained` refuses it) and log it, the last checkpoint and
    the final metrics to MLflow."""
    check_trained(ctx, module, trainer)
    field = module.field.to("cpu").float()
    save_time_field(ctx.model_file, field, {**model_meta(ctx, run_id, start), "epochs": trainer.current_epoch,
                                            "train_time_s": metrics["train_time_s"]})
    client.log_artifact(run_id, str(ctx.model_file), "checkpoints")
    last = Path(ctx.checkpoint_dir) / LAST
    if last.is_file():
        client.log_artifact(run_id, str(last), "checkpoints")
    log_metrics(client, run_id, {k: metrics[k] for k in ("train_time_s", "n_parameters")})
    print(f"wrote {ctx.model_file} ({int(metrics['n_parameters'])} parameters) after {metrics['train_time_s']:.0f} s")
    return ctx.model_file
