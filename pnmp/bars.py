"""Progress bars that also show in a log: a rich bar on a terminal, plain lines elsewhere.

Rich draws nothing when its stream is not a terminal (``dvc repro``'s logs, a pipe), so a long stage would be
silent there. :class:`Bar` draws rich's bar on a terminal and otherwise prints ``<description>: <done>/<total>
(<seconds> s)`` lines, one per :data:`LINE_FRACTION` of the total or per :data:`LINE_SECONDS`, whichever comes
first, and one at the end. Both go to stdout, with the stage's other lines (rich's default).
"""

from __future__ import annotations

import sys
import time
from collections.abc import Iterable, Iterator
from typing import TypeVar

from rich.progress import Progress

LINE_FRACTION = 0.1   # a plain line each time another tenth of the total is done
LINE_SECONDS = 15.0   # and at least one every 15 s while something is done

T = TypeVar("T")


class Bar:
    """One progress bar of ``total`` steps (a context manager); nothing at all with ``disable``."""

    def __init__(self, description: str, total: float, disable: bool = False):
        self.description, self.total, self.disable = description, total, disable
        self.completed = 0.0
        self.terminal = sys.stdout.isatty()
        self._rich: Progress | None = None
        self._t0 = self._last_time = time.perf_counter()
        self._last_done, self._last_description = 0.0, description

    def __enter__(self) -> Bar:
        if not self.disable and self.terminal:
            self._rich = Progress()
            self._task = self._rich.add_task(self.description, total=self.total)
            self._rich.__enter__()
        return self

    def __exit__(self, *exc_info) -> None:
        if self._rich is not None:
            self._rich.__exit__(*exc_info)
        elif not self.disable and exc_info[0] is None and self.completed != self._last_done:
            self._line()

    def advance(self, steps: float = 1) -> None:
        self.update(completed=self.completed + steps)

    def update(self, completed: float | None = None, description: str | None = None) -> None:
        """Set how much is done and (optionally) a new description."""
        self.completed = self.completed if completed is None else completed
        self.description = description or self.description
        if self._rich is not None:
            self._rich.update(self._task, completed=self.completed, description=self.description)
        elif not self.disable and self._due():
            self._line()

    def _due(self) -> bool:
        """Another tenth done (or all), or 15 s since the last line with something new: more done, or
        a new description (a batch's iteration while none of its queries ends)."""
        step = LINE_FRACTION * self.total if self.total else 0
        moved = self.completed != self._last_done
        tenth = (self.completed >= self.total or self.completed - self._last_done >= step) and moved
        new = moved or self.description != self._last_description
        return tenth or (time.perf_counter() - self._last_time >= LINE_SECONDS and new)

    def _line(self) -> None:
        now = time.perf_counter()
        print(f"{self.description}: {self.completed:g}/{self.total:g} ({now - self._t0:.0f} s)", flush=True)
        self._last_time, self._last_done, self._last_description = now, self.completed, self.description


def track(items: Iterable[T], description: str, disable: bool = False) -> Iterator[T]:
    """``items`` one by one, with a :class:`Bar` over them (``items`` must have a length)."""
    items = list(items)
    with Bar(description, len(items), disable) as bar:
        for item in items:
            yield item
            bar.advance()
