"""What a scene's environment must offer, and the box environment of the point-robot scenes.

An environment lives in the normalised configuration space [-0.5, 0.5]^dim. Two distances:
``signed_distance`` is the fast batched one used for sampling and labels; ``clearance`` is the exact one
that the success check and the baselines' validity checkers use. For boxes they are the same function;
an arm approximates the first with points on its links and computes the second with fcl.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from pnmp.boxes import box_signed_distance, boxes_segments_free


class Environment(Protocol):
    def signed_distance(self, q: np.ndarray) -> np.ndarray:
        """Fast batched clearance of configurations ``q`` (N, dim), negative in collision."""

    def clearance(self, q: np.ndarray) -> np.ndarray:
        """Exact clearance of configurations ``q`` (N, dim), negative (or zero) in collision."""

    def is_free(self, q: np.ndarray) -> np.ndarray:
        """Exact ``clearance(q) > 0``, (N,) bool, by the cheapest exact test the environment has."""


@dataclass(frozen=True)
class BoxEnvironment:
    """A union of axis-aligned boxes given by centres and half side lengths, shape (M, dim)."""

    centers: np.ndarray
    halves: np.ndarray
    clearance_is_distance = True   # the exact Euclidean distance (pnmp.scenes.scene.Scene.clearance_is_distance)

    def segments_free(self, a: np.ndarray, b: np.ndarray, resolution: float, bound: float) -> np.ndarray:
        """Whether segments a_i -> b_i stay in |q| <= bound and keep their check points, ``resolution``
        apart, out of the boxes (a compiled conservative advancement, ``pnmp.boxes.boxes_segments_free``)."""
        return boxes_segments_free(a, b, resolution, bound, self.centers, self.halves)

    def signed_distance(self, q: np.ndarray) -> np.ndarray:
        return box_signed_distance(q, self.centers, self.halves)

    def clearance(self, q: np.ndarray) -> np.ndarray:
        return box_signed_distance(q, self.centers, self.halves)

    def is_free(self, q: np.ndarray) -> np.ndarray:
        return self.clearance(q) > 0


@dataclass(frozen=True)
class BoxEnvironments:
    """Every box environment of a scene in one array: environment e's boxes are rows offsets[e] ..
    offsets[e + 1] - 1 of ``centers`` and ``halves``, so a batch whose rows lie in several environments is
    one compiled call (the same distances and walks as each environment's own)."""

    centers: np.ndarray
    halves: np.ndarray
    offsets: np.ndarray

    @classmethod
    def pack(cls, envs: tuple[Environment, ...]) -> BoxEnvironments | None:
        """The packed boxes of ``envs``, None unless every one is a :class:`BoxEnvironment`."""
        if not all(type(e) is BoxEnvironment for e in envs):
            return None
        dim = envs[0].centers.shape[-1]
        centers, halves = ([np.reshape(getattr(e, k), (-1, dim)) for e in envs] for k in ("centers", "halves"))
        offsets = np.concatenate([[0], np.cumsum([len(c) for c in centers])]).astype(np.int64)
        return cls(np.concatenate(centers).astype(np.float64), np.concatenate(halves).astype(np.float64), offsets)

    def segments_free(self, a: np.ndarray, b: np.ndarray, env: np.ndarray, resolution: float,
                      bound: float) -> np.ndarray:
        """:meth:`BoxEnvironment.segments_free` of each segment a_i -> b_i in its environment env_i."""
        return boxes_segments_free(a, b, resolution, bound, self.centers, self.halves, env, self.offsets)

    def signed_distance(self, q: np.ndarray, env: np.ndarray) -> np.ndarray:
        """:meth:`BoxEnvironment.signed_distance` of each configuration q_i in its environment env_i."""
        return box_signed_distance(q, self.centers, self.halves, env, self.offsets)
