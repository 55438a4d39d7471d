"""The LightningModule: the P-NTFields loss on speeds scheduled by alpha, optimised with AdamW."""

from __future__ import annotations

import functools
from typing import Any

import lightning as L
import torch

from pnmp.config import MethodConfig, ModelConfig, TrainConfig
from pnmp.model.bellman import Speed, bellman_target, candidate_times
from pnmp.model.network import build_field
from pnmp.model.eikonal import inverse_speeds, travel_time_gradients
from pnmp.model.losses import LOSSES, ratio_penalty, supervised_time_loss
from pnmp.errors import PnmpError
from pnmp.training.schedules import scheduled_speed


def lr_factor(epoch: int, train: TrainConfig) -> float:
    """Constant learning rate, then a linear decay to lr_final over the last lr_decay_fraction of epochs."""
    start = train.epochs * (1 - train.lr_decay_fraction)
    if epoch < start or train.lr_decay_fraction == 0:
        return 1.0
    t = min(1.0, (epoch - start) / (train.epochs * train.lr_decay_fraction))
    return 1.0 + t * (train.lr_final / train.lr - 1.0)


class TimeFieldModule(L.LightningModule):
    """Trains ``TimeField`` so that its speed 1/|grad T| (+ eps lap tau) matches S*_alpha at both ends,
    where S*_alpha = alpha S* + 1 - alpha or S*^alpha (the progressive schedule; alpha is set by AlphaScheduler) and
    eps = method viscosity x train.viscosity_scale (presets that compress the schedule raise the scale).
    A method with a ``bellman`` term adds weight x (rho + 1/rho - 2) at one end of each pair, rho =
    T / T_Bellman (``pnmp.model.bellman``), which reads S* at new points through ``speed`` (S* of points in
    their env), over a pool of the last ``bellman.reuse`` steps' targets; ``loss: bellman`` trains on that
    term alone, with forward passes only."""

    def __init__(self, dim: int, n_envs: int, model: dict[str, Any], method: dict[str, Any], train: dict[str, Any],
                 speed: Speed | None = None):
        super().__init__()
        self.save_hyperparameters(ignore=["speed"])
        self.speed = speed
        self.model_cfg = ModelConfig(**model)
        self.method_cfg = MethodConfig(**method)
        self.train_cfg = TrainConfig(**train)
        self.field = build_field(dim, n_envs, self.model_cfg)
        self.loss_fn = LOSSES.get(self.method_cfg.loss)
        self.viscosity = self.method_cfg.viscosity * self.train_cfg.viscosity_scale
        if self.method_cfg.bellman is not None and speed is None:
            raise PnmpError(f"method {self.method_cfg.name}: its bellman term needs the scene's speed")
        self.alpha = 1.0
        self.epoch_rejected = False
        self.epoch_metrics: dict[str, float] = {}
        self._loss_sum = torch.zeros(())
        self._batches = 0
        self._target_pool: list[tuple[torch.Tensor, ...]] = []   # the Bellman targets of the last steps

    def on_train_epoch_start(self) -> None:
        self._loss_sum = torch.zeros((), device=self.device)
        self._batches = 0
        self.epoch_rejected = False
        self.epoch_metrics = {}

    def training_step(self, batch: dict[str, torch.Tensor], batch_idx: int) -> torch.Tensor:
        xs, xg, env = batch["starts"], batch["goals"], batch["env"]
        if self.method_cfg.loss == "supervised_fmm":
            loss = supervised_time_loss(self.field(xs, xg, env), (xg - xs).norm(dim=1) / batch["time"]).mean()
        elif self.method_cfg.loss == "bellman":   # no labels needed: a share of starts is redrawn uniformly
            fresh = torch.rand(len(xs), 1, device=xs.device) < self.method_cfg.bellman.fresh_fraction
            xs = torch.where(fresh, torch.rand_like(xs) - 0.5, xs)
            loss = self.bellman_loss(xs, xg, env, None)
        else:
            eps = self.viscosity
            jet = self.field.tau_jet(xs, xg, env, order=2 if eps > 0 else 1)
            inv_s, inv_g = inverse_speeds(jet, xs, xg, eps)
            target_s, target_g = (self.scheduled(batch[k]) for k in ("speed_start", "speed_goal"))
            loss = self.loss_fn(inv_s, inv_g, target_s, target_g).mean()
            if self.method_cfg.bellman is not None:
                grads = travel_time_gradients(jet, xs, xg)[1:] if self.method_cfg.bellman.greedy else None
                loss = loss + self.method_cfg.bellman.weight * self.bellman_loss(xs, xg, env, grads)
        self._loss_sum = self._loss_sum + loss.detach()
        self._batches += 1
        return loss

    def scheduled(self, speed: torch.Tensor) -> torch.Tensor:
        return scheduled_speed(speed, self.alpha, self.train_cfg.alpha.blend)

    def bellman_loss(self, xs: torch.Tensor, xg: torch.Tensor, env: torch.Tensor,
                     grads: tuple[torch.Tensor, torch.Tensor] | None) -> torch.Tensor:
        """Mean over the target pool of rho + 1/rho - 2, rho = T(q, other) / min_q' [c(q, q') + T(q', other)].
        Each step the first B / reuse pairs get new targets, q one end drawn at random (T is symmetric, so
        either end's equation holds; ``grads`` are grad T at both ends, for the greedy candidate), and the
        pool keeps the last ``reuse`` steps' targets, so that each is fitted ``reuse`` times."""
        cfg = self.method_cfg.bellman
        m = max(1, len(xs) // cfg.reuse)
        xs, xg, env = xs[:m], xg[:m], env[:m]
        at_start = (torch.rand(m, device=xs.device) < 0.5)[:, None]
        q, other = torch.where(at_start, xs, xg), torch.where(at_start, xg, xs)
        grad = None if grads is None else torch.where(at_start, grads[0][:m], grads[1][:m])

        def scheduled(points: torch.Tensor, e: torch.Tensor) -> torch.Tensor:
            return self.scheduled(self.speed(points, e))

        times = functools.partial(candidate_times, self.field)
        target = bellman_target(times, q, other, env, grad, scheduled, cfg.steps, cfg.directions, cfg.piece_length,
                                cfg.horizon)
        self._target_pool = (self._target_pool + [(q, other, env, target)])[-cfg.reuse:]
        q, other, env, target = (torch.cat(part) for part in zip(*self._target_pool))
        t = (other - q).norm(dim=1) / self.field(q, other, env)
        return ratio_penalty(t.clamp_min(1e-6) / target.clamp_min(1e-6)).mean()

    def epoch_loss(self) -> float:
        """Mean training loss of this epoch over batches (and ranks)."""
        mean = self._loss_sum / max(1, self._batches)
        return float(self.trainer.strategy.reduce(mean, reduce_op="mean"))

    def configure_optimizers(self) -> dict[str, Any]:
        cfg = self.train_cfg
        opt = torch.optim.AdamW(self.field.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
        sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda e: lr_factor(e, cfg))
        return {"optimizer": opt, "lr_scheduler": {"scheduler": sched, "interval": "epoch"}}
