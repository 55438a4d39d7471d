"""Planning latency on one scene's held-out queries, in one run: the neural planner one query at a time and
batched, OMPL RRT-Connect (its first solution and its simplified path, one query at a time in this
process), the straight line, a profile of one neural iteration, and the floor the network's arithmetic sets on the
batched time. One JSON line per measurement.

Uses the pipeline's trained model (``models/<scene>/<method>/model.pt``) and the evaluate stage's queries.
Run on an idle machine with one thread:

    OMP_NUM_THREADS=1 python benchmarks/planning_latency.py --scene c3d [--method pntfields] [--ompl 200]
        [--smooth N]        # the first N queries planned and smoothed one at a time, and all at once
        [--before COMMIT]   # also the planner of that commit, on the same model and queries
        [--set KEY=VALUE]   # the overrides the query set was made with (pnmp queries --set ...)
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np
import torch


def timed(fn, repeat: int) -> float:
    """Median seconds of ``repeat`` calls after one warm-up call."""
    fn()
    out = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return float(np.median(out))


def emit(**row) -> None:
    print(json.dumps({k: round(v, 7) if isinstance(v, float) else v for k, v in row.items()}), flush=True)


def profile_iteration(field, spec, queries, scene_name: str) -> None:
    """One iteration of one query: network + derivatives by the training jets, by the torch module's forward
    and autograd (backend torch) and by the compiled pass; the planner's own Python around them (a
    1-iteration plan minus the compiled pass)."""
    from pnmp.planning.planner import plan
    from pnmp.planning.time_gradients import TimeGradients

    s, g, e = (queries[k][:1] for k in ("starts", "goals", "env"))
    ts, tg, te = torch.as_tensor(s, dtype=torch.float32), torch.as_tensor(g, dtype=torch.float32), torch.as_tensor(e)
    by_torch, grads = TimeGradients(field, backend="torch"), TimeGradients(field)
    with torch.no_grad():
        jets = timed(lambda: field.tau_jet(ts, tg, te, order=1), 200)
    autograd = timed(lambda: by_torch.tau(s, g, e), 200)
    compiled = timed(lambda: grads(s, g, e), 500)
    one = spec.changed({"max_iters": 1, "step": {"rule": "gradient"},
                        "join": {"straight_first": False, "checked": False, "line_of_sight_every": 0}})   # one gradient step
    loop = timed(lambda: plan(field, s, g, e, one), 300)
    emit(benchmark="planning_latency", scene=scene_name, measure="iteration_profile", queries=1,
         jets_network_and_derivatives_s=jets, torch_autograd_s=autograd, compiled_pass_s=compiled,
         planner_python_s=loop - compiled)
    for n in (1, 2, 4, 8, 16, 32, 64, 256, 1024, 4096):
        idx = np.arange(n) % len(queries["env"])
        s, g, e = (queries[k][idx] for k in ("starts", "goals", "env"))
        repeat = max(5, 3200 // n)
        t_torch = timed(lambda: by_torch.tau(s, g, e), repeat)
        t_comp = timed(lambda: grads.compiled[0](s, g, e), repeat) if grads.compiled and len(grads.compiled) == 1 else None
        emit(benchmark="planning_latency", scene=scene_name, measure="crossover", queries=n,
             torch_autograd_s=t_torch, compiled_pass_s=t_comp)
    lookahead = _lookahead(spec)
    if lookahead is not None and grads.compiled:   # tau of a lookahead step's candidates, both ends
        k, d = lookahead.directions + 1, queries["starts"].shape[1]
        compiled, torch_only = TimeGradients(field, backend="compiled"), TimeGradients(field, backend="torch")
        for n in (1, 2, 4, 8, 16, 32, 64, 256, 1024, 4096):
            rng = np.random.default_rng(n)
            repeat = max(5, 3200 // n)
            cand = rng.uniform(-0.5, 0.5, (2 * n * k, d)).astype(np.float32)
            rows = np.arange(2 * n).repeat(k)
            other = rng.uniform(-0.5, 0.5, (2 * n, d)).astype(np.float32)
            e = np.arange(2 * n) % len(np.unique(queries["env"]))
            emit(benchmark="planning_latency", scene=scene_name, measure="candidate_crossover", queries=n,
                 candidates=2 * n * k, torch_pass_s=timed(lambda: torch_only.tau_rows(cand, rows, other, e), repeat),
                 compiled_pass_s=timed(lambda: compiled.tau_rows(cand, rows, other, e), repeat))


def _lookahead(spec):
    """The settings of the planner's lookahead step rule (its step or the fallback of a long one), or None."""
    return next((s for s in (spec.step, getattr(spec.step, "fallback", None)) if s is not None
                 and s.rule == "lookahead"), None)


def neural(scene, field, spec, queries, single: int) -> None:
    from pnmp.planning.evaluation import plan_queries
    from pnmp.planning.judging import judge

    starts, goals, env = queries["starts"], queries["goals"], queries["env"]
    for n in (1, 64):   # load the compiled code of both passes (a few queries; many, the torch pass's steps)
        plan_queries(scene, field, starts[:n], goals[:n], env[:n], spec)
    variants = {"neural": spec, "neural_no_straight_first": spec.changed({"join": {"straight_first": False}}),
                "neural_no_line_of_sight": spec.changed({"join": {"line_of_sight_every": 0}})}
    if spec.step.rule == "free_segment":   # every step the fallback's (beta S long)
        variants["neural_short_steps_only"] = spec.changed({"step": spec.step.fallback.model_dump()})
    for label, s in variants.items():
        times, iters, ok = [], [], []
        for i in range(min(single, len(env))):
            t0 = time.perf_counter()
            r = plan_queries(scene, field, starts[i : i + 1], goals[i : i + 1], env[i : i + 1], s)
            times.append(time.perf_counter() - t0)
            iters.append(int(r.iterations[0]))
            ok.append(bool(r.reached[0]) and judge(scene, {k: v[i : i + 1] for k, v in queries.items()},
                                                   [r.paths[0]])[0].success)
        times, iters = np.array(times), np.array(iters)
        stepped = iters > 0
        batched = timed(lambda: plan_queries(scene, field, starts, goals, env, s), 3)
        batch = plan_queries(scene, field, starts, goals, env, s)
        checks = judge(scene, queries, [p if r else None for p, r in zip(batch.paths, batch.reached)])
        emit(benchmark="planning_latency", scene=scene.name, measure=label, queries=len(times),
             single_median_s=float(np.median(times)), single_mean_s=float(times.mean()),
             single_median_s_stepped=float(np.median(times[stepped])) if stepped.any() else None,
             stepped_share=float(stepped.mean()), iterations_mean=float(iters.mean()),
             single_s_per_iteration=float(times.sum() / max(1, iters.sum())),
             single_success_rate=float(np.mean(ok)),
             batched_queries=len(env), batched_per_query_s=batched / len(env), **_batched_quality(checks))


def smoothed(scene, field, spec, queries, single: int) -> None:
    """Planning with the evaluate stage's smoothing: each of the first ``single`` queries planned alone and
    its path smoothed alone, as ``pnmp plan`` answers a query (its test of which segments are free
    included, the segments its planner tested remembered), then all of them planned and smoothed at once;
    the success rate and mean length of the planner's own paths and of the smoothed ones."""
    from pnmp.planning.evaluation import plan_and_smooth
    from pnmp.planning.judging import judge

    n = min(single, len(queries["env"]))
    part = {k: v[:n] for k, v in queries.items()}
    starts, goals, env = part["starts"], part["goals"], part["env"]

    def planned(rows: slice) -> tuple[list, list, float, float]:
        return plan_and_smooth(scene, field, starts[rows], goals[rows], env[rows], spec)[1:]

    planned(slice(0, 1))   # the compiled passes loaded
    alone = [planned(slice(i, i + 1)) for i in range(n)]
    plan_s, smooth_s = np.array([a[2] for a in alone]), np.array([a[3] for a in alone])
    raw, out, batch_plan, batch_smooth = planned(slice(0, n))
    quality = {f"{label}_{k}": v for label, paths in (("raw", raw), ("smoothed", out))
               for k, v in _batched_quality(judge(scene, part, paths)).items()}
    same = judge(scene, part, [a[1][0] for a in alone])
    emit(benchmark="planning_latency", scene=scene.name, measure="neural_smoothed", queries=n,
         single_median_s=float(np.median(plan_s + smooth_s)), single_plan_median_s=float(np.median(plan_s)),
         single_smoothing_median_s=float(np.median(smooth_s)), single_mean_s=float((plan_s + smooth_s).mean()),
         single_success_rate=float(np.mean([c.success for c in same])),
         batched_per_query_s=(batch_plan + batch_smooth) / n, batched_plan_per_query_s=batch_plan / n, **quality)


def work_floor(scene, field, spec, queries) -> None:
    """The network's arithmetic in one batched plan of the queries, against this core's BLAS: the planner's
    gradient passes (one per query and iteration that takes a gradient step: forward and reverse sweeps of
    both ends' encodings and the generator) and the lookahead's candidates (forward: an encoding and the
    generator each, plus one encoding per end looking ahead), counted on the run; their floating-point
    operations from the layers' shapes (2 per multiply-add); and the time of those products alone, each layer
    one BLAS product of 1024 rows timed here. The batched time per query cannot go below that floor on this
    core, whatever the rest of the planner costs."""
    from pnmp.planning.evaluation import plan_queries
    from pnmp.planning.time_gradients import TimeGradients

    grads = TimeGradients.of(field)
    if not grads.compiled:
        return
    counted = {"candidates": 0, "looking": 0}
    tau_rows = grads.tau_rows

    def counting(points, rows, other, env):
        counted["candidates"] += len(points)
        counted["looking"] += len(other)
        return tau_rows(points, rows, other, env)

    grads.tau_rows = counting
    try:
        r = plan_queries(scene, field, queries["starts"], queries["goals"], queries["env"], spec)
    finally:
        del grads.tau_rows
    gradient_steps = spec.step.rule != "lookahead"
    pairs = int(r.iterations.sum()) if gradient_steps else 0
    dims = grads.compiled[0].dims   # (out, in, offset) per layer: the encoder's, then the generator's
    n_enc = 2 + 2 * grads.compiled[0].n_enc
    rng = np.random.default_rng(0)

    def blas_seconds(layers) -> float:
        """Seconds per row of the layers' products, each 1024 rows by BLAS."""
        total = 0.0
        for out, inp, _ in layers:
            x, w = rng.random((1024, inp), np.float32), rng.random((inp, out), np.float32)
            y = np.empty((1024, out), np.float32)
            total += timed(lambda: np.dot(x, w, y), 20) / 1024
        return total

    # layer sweeps: a gradient pass sweeps two encodings and the generator forwards and back, a candidate one
    # encoding and the generator, an end looking ahead one encoding
    encodings = 4 * pairs + counted["candidates"] + counted["looking"]
    generators = 2 * pairs + counted["candidates"]
    flops = sum(count * 2 * float((d[:, 0] * d[:, 1]).sum())
                for count, d in ((encodings, dims[:n_enc]), (generators, dims[n_enc:])))
    floor = encodings * blas_seconds(dims[:n_enc]) + generators * blas_seconds(dims[n_enc:])
    n = len(queries["env"])
    emit(benchmark="planning_latency", scene=scene.name, measure="work_floor", queries=n,
         gradient_passes_per_query=pairs / n, candidates_per_query=counted["candidates"] / n,
         flops_per_query=flops / n, blas_gflops=flops / floor / 1e9, floor_per_query_s=floor / n)


def before(scene, field, spec, queries, single: int, commit: str) -> None:
    """The planner of an earlier commit (its ``pnmp/planning/planner.py``, read with ``git show``) on the
    same model and queries, one query at a time and batched, with the segment test it was given then
    (only for ``checked`` planners). The commit's planner takes this planner's settings: one with the
    planner's step rules (``pnmp.planning.planner_config``)."""
    import importlib.util
    import subprocess
    import tempfile
    from pathlib import Path

    from pnmp.planning.judging import judge
    from pnmp.planning.metrics import segments_free
    from pnmp.scenes.speed_oracle import SpeedOracle

    source = subprocess.run(["git", "show", f"{commit}:pnmp/planning/planner.py"], check=True,
                            capture_output=True, text=True).stdout
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "planner_before.py"
        path.write_text(source)
        module_spec = importlib.util.spec_from_file_location("planner_before", path)
        old = sys.modules["planner_before"] = importlib.util.module_from_spec(module_spec)   # for its dataclass
        module_spec.loader.exec_module(old)
    old_spec = spec.changed({"join": {"straight_first": False}})
    test = (lambda a, b, e: segments_free(scene, e, a, b)) if spec.join.checked else None  # noqa: E731
    speed = SpeedOracle(scene) if spec.step.needs_speed else None
    starts, goals, env = queries["starts"], queries["goals"], queries["env"]
    times, iters = [], []
    for i in range(min(single, len(env))):
        t0 = time.perf_counter()
        r = old.plan(field, starts[i : i + 1], goals[i : i + 1], env[i : i + 1], old_spec, test, speed)
        times.append(time.perf_counter() - t0)
        iters.append(int(r.iterations[0]))
    t0 = time.perf_counter()
    batch = old.plan(field, starts, goals, env, old_spec, test, speed)
    batched = time.perf_counter() - t0
    checks = judge(scene, queries, [p if r else None for p, r in zip(batch.paths, batch.reached)])
    emit(benchmark="planning_latency", scene=scene.name, measure=f"neural_at_{commit}", queries=len(times),
         single_median_s=float(np.median(times)), iterations_mean=float(batch.iterations.mean()),
         single_iterations_mean=float(np.mean(iters)), single_s_per_iteration=sum(times) / max(1, sum(iters)),
         batched_queries=len(env), batched_per_query_s=batched / len(env), **_batched_quality(checks))


def _batched_quality(checks) -> dict:
    """The success rate of the batched paths and the mean length of their successes."""
    good = [c.length for c in checks if c.success]
    return {"batched_success_rate": float(np.mean([c.success for c in checks])),
            "batched_length_mean": float(np.mean(good)) if good else None}


def throughput(scene, field, spec, n: int) -> None:
    """``n`` queries at once (fresh ones, the evaluate stage's sampler): seconds per query and peak memory."""
    import resource

    from pnmp.data.sampling import sample_queries
    from pnmp.planning.evaluation import plan_queries

    q = sample_queries(scene, -(-n // len(scene.envs)), 12345, scene.d_max)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    t0 = time.perf_counter()
    r = plan_queries(scene, field, q["starts"][:n], q["goals"][:n], q["env"][:n], spec)
    seconds = time.perf_counter() - t0
    emit(benchmark="planning_latency", scene=scene.name, measure="throughput", queries=n,
         per_query_s=seconds / n, reached_rate=float(r.reached.mean()),
         peak_rss_growth_mb=(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1024)


def classical(scene, queries, n: int, time_limit: float) -> None:
    """RRT-Connect + simplify one query at a time in this process (its first solution and the simplified
    path's time), and the straight line (one segment test)."""
    from pnmp.ompl_planning import EnvPlanner, OmplParams
    from pnmp.planning.judging import judge
    from pnmp.planning.metrics import segments_free

    from ompl import util as ou

    ou.setLogLevel(ou.LOG_ERROR)
    ou.RNG.setSeed(0)
    params = OmplParams(planner="RRTConnect", simplify=True, time_limit=time_limit)
    planners = {}
    first, total, ok, line = [], [], [], []
    for i in range(min(n, len(queries["env"]))):
        e = int(queries["env"][i])
        planner = planners.setdefault(e, EnvPlanner(scene, e, params))
        s, g = queries["starts"][i], queries["goals"][i]
        path, seconds, first_s = planner.solve(s, g)
        total.append(seconds)
        first.append(first_s)
        ok.append(path is not None and judge(scene, {k: v[i : i + 1] for k, v in queries.items()}, [path])[0].success)
        t0 = time.perf_counter()
        segments_free(scene, queries["env"][i : i + 1], s[None], g[None])
        line.append(time.perf_counter() - t0)
    emit(benchmark="planning_latency", scene=scene.name, measure="rrt_connect", queries=len(total),
         first_solution_median_s=float(np.nanmedian(first)), simplified_median_s=float(np.median(total)),
         success_rate=float(np.mean(ok)))
    emit(benchmark="planning_latency", scene=scene.name, measure="straight_line", queries=len(line),
         segment_test_median_s=float(np.median(line)))


def main() -> None:
    from pnmp_app.context import make_context
    from pnmp_app.trained import trained_field
    from pnmp_app.evaluate import query_set, run_planner

    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scene", default="c3d")
    parser.add_argument("--method", default="pntfields")
    parser.add_argument("--preset", default="cpu")
    parser.add_argument("--single", type=int, default=200, help="queries planned one at a time")
    parser.add_argument("--smooth", type=int, default=0, help="queries planned and smoothed one at a time (0: skip)")
    parser.add_argument("--ompl", type=int, default=200, help="queries for RRT-Connect (0: skip)")
    parser.add_argument("--ompl-time-limit", type=float, default=5.0)
    parser.add_argument("--throughput", type=int, default=10_000, help="queries planned at once (0: skip)")
    parser.add_argument("--before", default=None, help="a commit whose planner to time on the same queries")
    parser.add_argument("--set", action="append", default=[], help="a config override, as the CLI's --set")
    args = parser.parse_args()
    ctx = make_context(args.scene, args.preset, args.method, args.set)
    field, _ = trained_field(ctx)
    queries = query_set(ctx, None)
    spec = run_planner(ctx)
    emit(benchmark="planning_latency", scene=ctx.scene.name, measure="setup", method=args.method,
         queries=len(queries["env"]), threads=torch.get_num_threads(), device=str(next(field.parameters()).device))
    profile_iteration(field, spec, queries, ctx.scene.name)
    if args.single:
        neural(ctx.scene, field, spec, queries, args.single)
    if args.smooth:
        smoothed(ctx.scene, field, spec, queries, args.smooth)
    work_floor(ctx.scene, field, spec, queries)
    if args.before:
        before(ctx.scene, field, spec, queries, args.single, args.before)
    if args.throughput:
        throughput(ctx.scene, field, spec, args.throughput)
    if args.ompl:
        classical(ctx.scene, queries, args.ompl, args.ompl_time_limit)


if __name__ == "__main__":
    main()
