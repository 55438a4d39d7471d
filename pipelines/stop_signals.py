"""SIGTERM, SIGINT and SIGHUP stop a stage as an exception, at a safe point: a signal that arrives while the
stage writes to its tracking store (an SQLite transaction) stops it when that write returns, so the store is
never left locked or half written; a second signal stops it at once."""

from __future__ import annotations

import contextlib
import signal
from collections.abc import Iterator

import typer

STOP_SIGNALS = (signal.SIGTERM, signal.SIGINT, signal.SIGHUP)

_writing = 0                  # nesting depth of deferred blocks (tracking calls) now running
_pending: int | None = None   # a signal that arrived in one, delivered at its end


class Stopped(BaseException):
    """A stage stopped by a signal: a BaseException, so that no ``except Exception`` on the way swallows it
    and the stage's MLflow run ends FAILED."""

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


def _stop(signum: int, _frame) -> None:
    """Stop the stage at the first signal (at the end of a deferred block, inside one); a second one ends
    the process at once."""
    global _pending
    if _writing and _pending is None:
        _pending = signum
        return
    for sig in STOP_SIGNALS:
        signal.signal(sig, signal.SIG_DFL)
    raise Stopped(signum)


@contextlib.contextmanager
def signals_deferred() -> Iterator[None]:
    """A stopping signal that arrives in this block takes effect when it ends."""
    global _writing, _pending
    _writing += 1
    try:
        yield
    finally:
        _writing -= 1
        if not _writing and _pending is not None:
            signum, _pending = _pending, None
            _stop(signum, None)


@contextlib.contextmanager
def signals_stop_the_stage() -> Iterator[None]:
    """SIGTERM, SIGINT and SIGHUP stop the stage as an exception (its MLflow run ends FAILED), then one line
    on stderr and exit code 128 + the signal's number."""
    previous = {sig: signal.signal(sig, _stop) for sig in STOP_SIGNALS}
    try:
        yield
    except Stopped as exc:
        typer.echo(f"error: stopped by {exc}; the stage's MLflow run is marked FAILED and its outputs may be "
                   f"incomplete (a training continues with --resume)", err=True)
        raise typer.Exit(128 + exc.signum) from None
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
