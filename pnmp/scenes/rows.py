"""The rows of a batch that lie in each of its environments."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np


def rows_by_environment(env: np.ndarray) -> Iterator[tuple[int, slice | np.ndarray]]:
    """(e, the rows in environment e) for each environment in ``env`` (N,): one slice over all rows when they
    share one environment (a planner's step of one query), so that nothing is indexed by a mask."""
    if len(env) and (env == env[0]).all():
        yield int(env[0]), slice(None)
        return
    for e in np.unique(env):
        yield int(e), env == e
