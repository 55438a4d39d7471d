"""SIGTERM, SIGINT and SIGHUP stop a stage as an exception, at a safe point: a signal that arrives while the
stage writes to its tracking store (an SQLite transaction) stops it when that write returns, so the store is
never left locked or half written; a second one during the write stops it at once. Whatever the stage is
doing, a second signal ends it within :data:`GRACE_S`: a watchdog thread ends the process then if the
stage has not ended by itself (its main thread waiting inside C code, where no Python handler runs: a
distributed rendezvous, a network call), after marking its MLflow run FAILED (:func:`at_forced_exit`)."""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator

import typer

STOP_SIGNALS = (signal.SIGTERM, signal.SIGINT, signal.SIGHUP)
GRACE_S = 2.0         # how long a stage may take to end after a second signal before the watchdog ends it
CLEANUP_S = 5.0       # how long the watchdog's cleanups (marking runs FAILED) may take before the process ends

_writing = 0                  # nesting depth of deferred blocks (tracking calls) now running
_pending: int | None = None   # a signal that arrived in one, delivered at its end
_stopping = False             # a signal has stopped the stage, which is ending
_cleanups: list[Callable[[], None]] = []   # what the watchdog runs before it ends the process
_watched = False              # a watchdog reads the signals' pipe


class Stopped(BaseException):
    """A stage stopped by a signal: a BaseException, so that no ``except Exception`` on the way swallows it
    and the stage's MLflow run ends FAILED."""

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


def _stop(signum: int, _frame) -> None:
    """Stop the stage at the first signal (at the end of a deferred block, inside one; a second one there
    stops it at once); once it is stopping, a further one is the watchdog's (:class:`_Watchdog`)."""
    global _pending, _stopping
    if _stopping:
        return
    if _writing and _pending is None:
        _pending = signum
        return
    _stopping = True
    raise Stopped(signum)


def _stopped_line(name: str) -> str:
    return (f"error: stopped by {name}; the stage's MLflow run is marked FAILED and its outputs may be "
            f"incomplete (a training continues with --resume)")


@contextlib.contextmanager
def at_forced_exit(cleanup: Callable[[], None]) -> Iterator[None]:
    """In this block, ``cleanup`` runs (in the watchdog's thread, the main thread being stuck) before a
    second signal ends the process."""
    _cleanups.append(cleanup)
    try:
        yield
    finally:
        _cleanups.remove(cleanup)


def _force_exit(signum: int) -> None:
    """Run the cleanups (for at most :data:`CLEANUP_S`), print the stage's line and end the process."""
    def cleanups() -> None:
        for cleanup in list(_cleanups):
            try:
                cleanup()
            except Exception:   # the process ends anyway: one cleanup's failure leaves the others to run
                pass
    worker = threading.Thread(target=cleanups, daemon=True)
    worker.start()
    worker.join(CLEANUP_S)
    print(_stopped_line(f"a second {signal.Signals(signum).name}, {GRACE_S:g} s without the stage ending"),
          file=sys.stderr, flush=True)
    sys.stdout.flush()
    os._exit(128 + signum)


class _Watchdog:
    """A thread that sees every stopping signal as it arrives (``signal.set_wakeup_fd``: the signal's number
    on a pipe), even while the main thread waits inside C code: from the second on, if the stage has not
    ended :data:`GRACE_S` later, it ends the process (:func:`_force_exit`)."""

    def __init__(self):
        global _watched
        self.read_fd, self.write_fd = os.pipe()
        os.set_blocking(self.write_fd, False)
        self.ended = threading.Event()
        self.previous_fd = signal.set_wakeup_fd(self.write_fd, warn_on_full_buffer=False)
        self.thread = threading.Thread(target=self._watch, name="pnmp-stop-signals", daemon=True)
        self.thread.start()
        _watched = True

    def _watch(self) -> None:
        seen = 0
        while True:
            for signum in os.read(self.read_fd, 64):
                if signum == 0:   # close()
                    return
                seen += signum in STOP_SIGNALS
                if seen >= 2 and not self.ended.wait(GRACE_S):
                    _force_exit(signum)

    def close(self) -> None:
        """Stop watching: the stage has ended."""
        global _watched
        _watched = False
        self.ended.set()
        signal.set_wakeup_fd(self.previous_fd)
        os.write(self.write_fd, b"\0")
        self.thread.join()
        os.close(self.read_fd)
        os.close(self.write_fd)


def _unwatched_in_forked_child() -> None:
    """A forked child's signals are its own: none reach its parent's watchdog."""
    if _watched:
        with contextlib.suppress(ValueError):   # a child forked from a thread other than the main one
            signal.set_wakeup_fd(-1)


os.register_at_fork(after_in_child=_unwatched_in_forked_child)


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
    on stderr and exit code 128 + the signal's number; a second one ends it within :data:`GRACE_S`."""
    global _pending, _stopping
    previous = {sig: signal.signal(sig, _stop) for sig in STOP_SIGNALS}
    watchdog = _Watchdog()
    try:
        yield
    except Stopped as exc:
        typer.echo(_stopped_line(str(exc)), err=True)
        raise typer.Exit(128 + exc.signum) from None
    finally:
        watchdog.close()
        for sig, handler in previous.items():
            signal.signal(sig, handler)
        _pending, _stopping = None, False
