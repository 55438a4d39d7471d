"""A few planned paths of one method in one ``.npz`` (ragged: points concatenated, with offsets), so the
comparison can draw every method's paths for the same queries on one figure, and every query's outcome
(success and length), so it can compare lengths on the queries two methods both solve."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pnmp.atomic import write_npz


def save_paths(path: Path, query_index: np.ndarray, paths: list[np.ndarray | None], success: list[bool],
               solved: np.ndarray, length: np.ndarray) -> None:
    """``paths[i]`` is the path of query ``query_index[i]`` (None: no path, stored empty); ``solved`` and
    ``length`` (Q,) every query's success and path length."""
    dim = next((len(p[0]) for p in paths if p is not None and len(p)), 1)
    parts = [np.asarray(p, dtype=np.float64).reshape(-1, dim) if p is not None else np.zeros((0, dim)) for p in paths]
    offsets = np.cumsum([0, *[len(p) for p in parts]])
    write_npz(path, query_index=np.asarray(query_index, dtype=np.int64), offsets=offsets.astype(np.int64),
              points=np.concatenate(parts) if parts else np.zeros((0, dim)), success=np.asarray(success, dtype=bool),
              solved=np.asarray(solved, dtype=bool), length=np.asarray(length, dtype=np.float64))


def load_outcomes(path: Path) -> tuple[np.ndarray, np.ndarray] | None:
    """Every query's (success (Q,) bool, path length (Q,)) as :func:`save_paths` stored them; None for a
    file written before outcomes were stored."""
    with np.load(path) as f:
        return (f["solved"], f["length"]) if "solved" in f.files else None


def load_paths(path: Path) -> dict[int, tuple[np.ndarray | None, bool]]:
    """Query index -> (path or None, success)."""
    with np.load(path) as f:
        idx, off, pts, ok = f["query_index"], f["offsets"], f["points"], f["success"]
    return {int(q): (pts[off[i] : off[i + 1]] if off[i + 1] > off[i] else None, bool(ok[i])) for i, q in enumerate(idx)}
