"""File locks (``fcntl.flock``, released by the kernel when the holder dies, however it dies): one run at a
time per output folder, and short critical sections that processes take in turn."""

from __future__ import annotations

import contextlib
import fcntl
import os
from collections.abc import Iterator
from pathlib import Path
from typing import IO

from pnmp.errors import PnmpError


def _open(path: Path) -> IO[str]:
    """``path`` opened for reading and writing, created when missing, never truncated by opening."""
    return os.fdopen(os.open(path, os.O_RDWR | os.O_CREAT, 0o666), "r+")


@contextlib.contextmanager
def waiting_lock(path: Path) -> Iterator[None]:
    """Hold ``path`` locked while the block runs, waiting while another process holds it."""
    with _open(path) as file:
        fcntl.flock(file, fcntl.LOCK_EX)
        yield


@contextlib.contextmanager
def owner_lock(path: Path, what: str) -> Iterator[str]:
    """Hold ``path`` locked while the block runs, with this process's pid in it; a one-line error naming
    the holder's pid when another process holds it. Yields what the file held before: the pid of its
    last holder, which is no longer running, or "" for a new lock."""
    with _open(path) as file:
        try:
            fcntl.flock(file, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = file.read().strip() or "unknown"
            raise PnmpError(f"{path}: {what} is in use by another run (pid {holder}); wait for it to end or "
                            f"stop it") from None
        previous = file.read().strip()
        file.seek(0)
        file.truncate()
        file.write(str(os.getpid()))
        file.flush()
        yield previous
