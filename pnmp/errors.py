"""The one exception type that reaches users as a one-line message (exit code 2), and how a message shows
the value it is about."""

from __future__ import annotations

import reprlib
from typing import Any

SHOWN_CHARS = 200   # the most of a value that a message prints

_SHORT = reprlib.Repr()
_SHORT.maxlevel, _SHORT.maxstring, _SHORT.maxother, _SHORT.maxlong = 3, SHOWN_CHARS, SHOWN_CHARS, 60
for _kind in ("tuple", "list", "array", "dict", "set", "frozenset", "deque"):
    setattr(_SHORT, f"max{_kind}", 8)


class PnmpError(Exception):
    """A problem with the user's input: a file, a key or a value. Printed as one line, never a traceback."""


def cut(text: str) -> str:
    """``text`` on one line, at most :data:`SHOWN_CHARS` characters."""
    text = " ".join(text.split())
    return text if len(text) <= SHOWN_CHARS else text[: SHOWN_CHARS - 3] + "..."


def one_line(exc: Exception) -> str:
    """An exception's message, cut (its type's name when it has none)."""
    return cut(str(exc)) or type(exc).__name__


def short_repr(value: Any) -> str:
    """``repr(value)``, cut, without building the whole repr first (a YAML alias bomb's value would take
    hundreds of megabytes)."""
    return cut(_SHORT.repr(value))
