"""Lightning's MLflow logger through the stages' :class:`~pnmp_app.tracking.Tracker`, in its own module so
that only training imports Lightning (about 10 s of a CLI process's start on a 2-core machine); and the
two lines of Lightning's that are not the stage's output left out."""

from __future__ import annotations

import contextlib
import logging
import warnings
from collections.abc import Iterator
from typing import Any

from lightning.pytorch.loggers import MLFlowLogger
from typing_extensions import override

from pnmp_app.tracking import Tracker


class _NoLitLoggerTip(logging.Filter):
    """Drops Lightning's advertisement for its cloud logger, logged at every Trainer's start without one."""

    def filter(self, record: logging.LogRecord) -> bool:
        return "litlogger" not in record.getMessage()


# rank_zero_info logs through whichever of these two loggers Lightning's modules set up last.
for _name in ("lightning.pytorch.utilities.rank_zero", "lightning_fabric.utilities.rank_zero"):
    logging.getLogger(_name).addFilter(_NoLitLoggerTip())


@contextlib.contextmanager
def without_leafspec_warning() -> Iterator[None]:
    """A block (a ``trainer.fit``) without the FutureWarning that torch gives at each construction of its
    deprecated ``LeafSpec``, which Lightning 2.6's pytree helper builds."""
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=r"`isinstance\(treespec, LeafSpec\)` is deprecated",
                                category=FutureWarning)
        yield


class TrackedLogger(MLFlowLogger):
    """Lightning's MLflow logger whose calls go through a :class:`Tracker`: skipped once tracking is off."""

    def __init__(self, tracker: Tracker, **kwargs: Any):
        super().__init__(**kwargs)
        self.tracker = tracker

    @override
    def log_hyperparams(self, params: Any) -> None:
        self.tracker.call(super().log_hyperparams, params)

    @override
    def log_metrics(self, metrics: Any, step: int | None = None) -> None:
        self.tracker.call(super().log_metrics, metrics, step)

    @override
    def finalize(self, status: str = "success") -> None:
        self.tracker.call(super().finalize, status)


def lightning_logger(tracker: Tracker, run_id: str | None, experiment: str) -> TrackedLogger | None:
    """Lightning's logger of the run ``run_id``, connected now (later it only logs); None when tracking is off."""
    if run_id is None:
        return None
    logger = tracker.call(TrackedLogger, tracker, tracking_uri=tracker.uri, run_id=run_id, experiment_name=experiment)
    return logger if logger is not None and tracker.call(lambda: logger.experiment) is not None else None
