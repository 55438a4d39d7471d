"""Training throughput (pairs/s) of one optimisation step: exact forward-mode jets against nested autograd.

Each configuration runs in its own process so that its peak memory is its own. Prints one JSON line per
configuration. Usage: python benchmarks/training_throughput.py [--dims 2 3 6] [--batches 1000 10000]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import resource
import time


def measure(dim: int, batch: int, mode: str, width: int, steps: int, queue) -> None:
    import torch

    from pnmp.model.network import TimeField
    from pnmp.model.eikonal import inverse_speeds
    from pnmp.model.jets import Jet
    from pnmp.model.losses import pntfields_loss
    from pnmp.model.model_config import ModelConfig
    from pnmp.model.reference import autograd_tau_derivatives

    device = torch.device("cuda" if torch.cuda.is_available() else "cpu")
    cfg = ModelConfig(fourier_features=width, encoder_width=width)
    field = TimeField(dim, 8, cfg).to(device)
    opt = torch.optim.AdamW(field.parameters(), lr=1e-3, weight_decay=0.1)
    xs = torch.rand(batch, dim, device=device) - 0.5
    xg = torch.rand(batch, dim, device=device) - 0.5
    env = torch.randint(0, 8, (batch,), device=device)
    target = torch.rand(batch, device=device) * 0.9 + 0.1

    def step() -> None:
        if mode == "forward-mode":
            jet = field.tau_jet(xs, xg, env, order=2)
        else:
            tau, grad, lap = autograd_tau_derivatives(field, xs, xg, env, create_graph=True)
            jet = Jet(tau[:, None], grad[:, :, None], lap[:, :, None])
        inv_s, inv_g = inverse_speeds(jet, xs, xg, 1e-3)
        loss = pntfields_loss(inv_s, inv_g, target, target).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()

    step()
    if device.type == "cuda":
        torch.cuda.synchronize()
        torch.cuda.reset_peak_memory_stats()
    t0 = time.perf_counter()
    for _ in range(steps):
        step()
    if device.type == "cuda":
        torch.cuda.synchronize()
    seconds = time.perf_counter() - t0
    peak = (torch.cuda.max_memory_allocated() if device.type == "cuda"
            else resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024)
    queue.put({"benchmark": "training_throughput", "device": str(device), "threads": torch.get_num_threads(),
               "dim": dim, "batch": batch, "derivatives": mode, "parameters": sum(p.numel() for p in field.parameters()),
               "pairs_per_s": round(batch * steps / seconds, 1), "peak_memory_mb": round(peak / 2**20, 1)})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--dims", type=int, nargs="+", default=[2, 3, 6])
    parser.add_argument("--batches", type=int, nargs="+", default=[1000, 10000])
    parser.add_argument("--width", type=int, default=128, help="encoder width = Fourier features (128: the paper's)")
    parser.add_argument("--pairs", type=int, default=20000, help="pairs per measurement")
    args = parser.parse_args()
    ctx = mp.get_context("spawn")
    for dim in args.dims:
        for batch in args.batches:
            for mode in ("forward-mode", "autograd"):
                queue = ctx.Queue()
                proc = ctx.Process(target=measure, args=(dim, batch, mode, args.width, max(2, args.pairs // batch), queue))
                proc.start()
                proc.join()
                result = queue.get() if not queue.empty() else {
                    "benchmark": "training_throughput", "dim": dim, "batch": batch, "derivatives": mode,
                    "error": f"measurement process exited with code {proc.exitcode} (out of memory?)"}
                print(json.dumps(result), flush=True)


if __name__ == "__main__":
    main()
