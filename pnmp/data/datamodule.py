"""Batches of pairs for Lightning: a fixed number of batches per epoch, drawn from a seeded permutation.

The permutation depends on (seed, epoch, shuffle round): Lightning calls ``set_epoch`` every epoch, and
the spike guard calls :meth:`PairDataModule.reshuffle` to retry an epoch on other batches. Under a
distributed strategy each rank takes every world-th batch of the same permutation, ceil(steps / world) of
them on every rank (an epoch then holds ceil(steps / world) x world batches): DDP needs every rank to take
the same number of steps, or the ranks' collectives no longer pair up and training hangs.
"""

from __future__ import annotations

from collections.abc import Iterator

import lightning as L
import numpy as np
import torch
from torch.utils.data import DataLoader, Dataset, Sampler

class PairDataset(Dataset):
    """All pairs as tensors (starts, goals, env and their targets: speeds, or expert times); indexing with
    a tensor of indices returns a whole batch."""

    def __init__(self, arrays: dict[str, np.ndarray]):
        self.tensors = {k: torch.from_numpy(np.asarray(v)) for k, v in arrays.items()}
        self.tensors["env"] = self.tensors["env"].long()

    def __len__(self) -> int:
        return len(self.tensors["env"])

    def __getitem__(self, idx: torch.Tensor) -> dict[str, torch.Tensor]:
        return {k: t[idx] for k, t in self.tensors.items()}


class EpochBatchSampler(Sampler):
    def __init__(self, n: int, batch_size: int, steps: int, seed: int):
        self.n, self.batch_size, self.steps, self.seed = n, batch_size, steps, seed
        self.epoch = 0
        self.round = 0

    def set_epoch(self, epoch: int) -> None:
        self.epoch = epoch

    @staticmethod
    def _rank_world() -> tuple[int, int]:
        if torch.distributed.is_available() and torch.distributed.is_initialized():
            return torch.distributed.get_rank(), torch.distributed.get_world_size()
        return 0, 1

    def steps_per_rank(self, world: int) -> int:
        """Batches each rank takes per epoch: ceil(steps / world), the same on every rank."""
        return -(-self.steps // world)

    def __len__(self) -> int:
        return self.steps_per_rank(self._rank_world()[1])

    def __iter__(self) -> Iterator[torch.Tensor]:
        seed = int(np.random.SeedSequence([self.seed, self.epoch, self.round]).generate_state(1)[0])
        gen = torch.Generator().manual_seed(seed)
        rank, world = self._rank_world()
        batches = self.steps_per_rank(world) * world
        need = batches * self.batch_size
        perm = torch.cat([torch.randperm(self.n, generator=gen) for _ in range(-(-need // self.n))])
        for i in range(rank, batches, world):
            yield perm[i * self.batch_size : (i + 1) * self.batch_size]


class PairDataModule(L.LightningDataModule):
    def __init__(self, arrays: dict[str, np.ndarray], batch_size: int, steps_per_epoch: int, seed: int):
        super().__init__()
        self.dataset = PairDataset(arrays)
        self.sampler = EpochBatchSampler(len(self.dataset), batch_size, steps_per_epoch, seed)

    def train_dataloader(self) -> DataLoader:
        return DataLoader(self.dataset, sampler=self.sampler, batch_size=None, num_workers=0)

    @property
    def shuffle_round(self) -> int:
        return self.sampler.round

    @shuffle_round.setter
    def shuffle_round(self, value: int) -> None:
        self.sampler.round = value

    def reshuffle(self) -> None:
        """Draw the next epoch's batches from a fresh permutation."""
        self.sampler.round += 1
