"""Where MLflow's own output goes, and how a tracking failure reads in one line.

MLflow logs through Python logging (its own loggers, SQLAlchemy's and alembic's), tracebacks included: a
read-only or full SQLite store prints some ninety lines per failed call. Those records go to
:data:`TRACKING_LOG` in the project's folder instead of the terminal, with the traceback of each failure
of the stage's tracker; the terminal gets one line, from :func:`describe` and :func:`log_failure`.
"""

from __future__ import annotations

import logging
import os
import re
import sqlite3
from collections.abc import Iterator
from pathlib import Path

import requests
from mlflow.store.artifact.artifact_repo import ArtifactRepository

from pnmp.errors import one_line
from pnmp_app.conf import shown

# Under the folder the command runs in, the project's root (where its data/, models/, mlflow.db are).
TRACKING_LOG = Path("logs") / "tracking.log"
# The loggers that MLflow gives a handler on stderr when it is imported.
MLFLOW_LOGGERS = ("mlflow", "sqlalchemy.engine", "alembic", "huey")
# What SQLite's messages mean, for a line that names the database.
_SQLITE_MEANING = {"readonly database": "read-only", "database or disk is full": "no space left on device",
                   "unable to open database file": "cannot be opened", "database is locked": "locked by another process"}
_ERRNO_TEXT = re.compile(r"\[Errno -?\d+\] ([^'\"()\[\]]+)")   # the reason inside urllib3's wrapped messages


class ProjectLog(logging.Handler):
    """Appends each record to :data:`TRACKING_LOG` under the current folder, opened per record (records are
    MLflow's warnings and errors: few), so that a command logs into the project it runs in. A record that
    cannot be written is dropped; :attr:`unwritten` says why until one is written again."""

    def __init__(self) -> None:
        super().__init__()
        self.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s"))
        self.unwritten: str | None = None

    def emit(self, record: logging.LogRecord) -> None:
        text = self.format(record)
        try:
            TRACKING_LOG.parent.mkdir(exist_ok=True)
            with open(TRACKING_LOG, "a", encoding="utf-8") as log:
                log.write(text + "\n")
            self.unwritten = None
        except OSError as exc:   # a full or read-only project folder: the line says the details are lost
            self.unwritten = (exc.strerror or one_line(exc)).lower()


PROJECT_LOG = ProjectLog()
_failures = logging.getLogger("pnmp_app.tracking")


def keep_mlflow_output_off_the_terminal() -> None:
    """Send MLflow's loggers, and the tracker's own record of each failure, to :data:`PROJECT_LOG`."""
    for name in (*MLFLOW_LOGGERS, _failures.name):
        logger = logging.getLogger(name)
        logger.handlers = [PROJECT_LOG]
        logger.propagate = False


def _chain(exc: BaseException) -> Iterator[BaseException]:
    """``exc`` and the exceptions it was raised from or while handling, outermost first."""
    seen: set[int] = set()
    while exc is not None and id(exc) not in seen:
        seen.add(id(exc))
        yield exc
        exc = exc.__cause__ or exc.__context__


def _shown(path: str | os.PathLike) -> str:
    """A local ``path`` as the user would type it (:func:`pnmp_app.conf.shown`), a URI as it is."""
    return str(path) if "://" in str(path) else shown(Path(path))


def _unanswered(exc: requests.RequestException) -> str:
    """Why a tracking server did not answer: the socket's reason (``connection refused``), or a timeout."""
    found = _ERRNO_TEXT.search(str(exc))
    if found:
        return found.group(1).strip().lower()
    timed_out = isinstance(exc, requests.Timeout) or "TimeoutError" in str(exc)   # urllib3's, wrapped
    return "timed out" if timed_out else one_line(exc)


def _writing_artifacts(exc: BaseException) -> str | None:
    """The folder (or URI) of the artifact repository whose code raised ``exc``, None if none did: a
    write to an open file that fails (a full disk) names no file."""
    folder, tb = None, exc.__traceback__
    while tb is not None:
        repo = tb.tb_frame.f_locals.get("self")
        if isinstance(repo, ArtifactRepository):
            folder = getattr(repo, "artifact_dir", None) or repo.artifact_uri
        tb = tb.tb_next
    return folder


def describe(exc: BaseException, database: Path | None) -> str:
    """What failed, in a few words that name the file or the server, from the first exception along
    ``exc``'s chain that tells: a server that does not answer, SQLite's error on ``database`` (the
    store's file, None for a server), an operating-system error on a file or in the artifact store;
    else ``exc`` itself."""
    for cause in _chain(exc):
        if isinstance(cause, (requests.ConnectionError, requests.Timeout)):
            return f"the server does not answer: {_unanswered(cause)}"
        if isinstance(cause, sqlite3.Error) and database is not None:
            meaning = next((m for text, m in _SQLITE_MEANING.items() if text in str(cause)), one_line(cause))
            return f"{_shown(database)}: {meaning}"
        if isinstance(cause, OSError) and cause.strerror:
            where = cause.filename or _writing_artifacts(cause)
            return f"{_shown(where)}: {cause.strerror.lower()}" if where else cause.strerror.lower()
    return f"{type(exc).__name__}: {one_line(exc)}"


def log_failure(uri: str, exc: BaseException) -> str:
    """Write ``exc`` with its traceback to :data:`TRACKING_LOG`; where its details are, for the line."""
    _failures.error("MLflow tracking at %s failed", uri, exc_info=exc)
    if PROJECT_LOG.unwritten is not None:
        return f"no details kept: {TRACKING_LOG}: {PROJECT_LOG.unwritten}"
    return f"details in {TRACKING_LOG}"
