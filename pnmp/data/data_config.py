"""The run's ``data`` and ``supervised`` sections: pair sampling, and the expert data of ``supervised_fmm``."""

from __future__ import annotations

from pydantic import Field

from pnmp.schema import Seed, Strict


class DataConfig(Strict):
    """Pair sampling: starts kept in the band d_min < d < d_max, goals along a random ray from the start."""

    pairs_per_env: int = Field(ge=1, le=10_000_000)
    seed: Seed = 0
    band_fraction: float = Field(1.0, ge=0, le=1)
    goal_min_distance: float | None = None  # redraw goals with d(goal) <= this (e.g. deep in a building's shell)
    candidate_batch: int = Field(200_000, ge=1000, le=10_000_000)


class SupervisedConfig(Strict):
    """Expert data for ``supervised_fmm``: FMM travel times from ``sources_per_env`` seeded free points,
    to goals at grid nodes, ``pairs_per_source`` pairs from each."""

    sources_per_env: int = Field(64, ge=1)
    pairs_per_source: int = Field(2000, ge=1)
    seed: Seed = 0
