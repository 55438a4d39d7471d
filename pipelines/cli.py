"""The ``pnmp`` command line: one command per pipeline stage, plus ``plan`` (one query) and ``ui``.

Every stage command runs the same function that ``dvc repro`` runs. Errors in the user's input are printed
as one line and exit with code 2.
"""

from __future__ import annotations

import contextlib
import functools
import json
import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Annotated, Optional

import typer
from typer._click import Context
from typer._click.exceptions import NoArgsIsHelpError, UsageError   # typer 0.29 vendors click as typer._click
from typer.core import TyperGroup

from pnmp.errors import PnmpError
from pnmp_app.stop_signals import signals_stop_the_stage


@contextlib.contextmanager
def _one_line_usage_errors() -> Iterator[None]:
    """A command-line usage error (unknown option, missing or malformed value) as one line, exit code 2."""
    try:
        yield
    except NoArgsIsHelpError:
        raise
    except UsageError as exc:
        where = f" (see {exc.ctx.command_path} --help)" if exc.ctx is not None else ""
        typer.echo(f"error: {' '.join(exc.format_message().split())}{where}", err=True)
        raise typer.Exit(2) from None


class OneLineErrors(TyperGroup):
    """The command group whose usage errors print as one line, like every other input error."""

    def make_context(self, *args, **kwargs) -> Context:
        with _one_line_usage_errors():
            return super().make_context(*args, **kwargs)

    def invoke(self, ctx: Context):
        with _one_line_usage_errors():
            return super().invoke(ctx)


app = typer.Typer(cls=OneLineErrors, add_completion=False, no_args_is_help=True, pretty_exceptions_enable=False,
                  help="Physics-informed neural motion planning (P-NTFields): sample, label, queries, train, evaluate, progress, baseline, compare, grid, plan.")

Scene = Annotated[str, typer.Option("--scene", "-s", help="Scene name in conf/scenes, or a path to a scene YAML.")]
Preset = Annotated[str, typer.Option("--preset", "-p", help="A preset in conf/presets: quick, smoke, cpu, paper.")]
Method = Annotated[str, typer.Option("--method", "-m", help="Method config in conf/methods, or a path to a method YAML.")]
Sets = Annotated[Optional[list[str]], typer.Option("--set", help="Override a config key: --set train.epochs=10.")]
TrainingSeed = Annotated[Optional[int], typer.Option("--seed", min=0, max=2**31 - 1, help="Training seed K (model.seed and train.seed): the method's results under <method>.seed<K>.")]
ModelFile = Annotated[Optional[Path], typer.Option("--model", help="An environment-conditioned model file (model.environment: local_distance) trained on any scene of this dim: plan in this scene with it.")]
StartFile = Annotated[Optional[Path], typer.Option("--init-from", help="A model file to start the training from (fast adaptation): the same network; an environment-conditioned one adapts to any scene of its dim.")]
QueriesFile = Annotated[Optional[Path], typer.Option("--queries", help='JSON {"starts": [[...]], "goals": [[...]]} or {"moveit_requests": ["request.yaml", ...]}, with "env": [...].')]


@contextlib.contextmanager
def _tracking_lines_at_the_end() -> Iterator[None]:
    """After a stage that succeeds, one ``MLflow run: <link>`` line per run it ended (none when it opened
    none), or one warning line when tracking failed; a failing one keeps to its one error line."""
    tracking = sys.modules.get("pnmp_app.tracking")
    if tracking is not None:   # in a process that ran commands before (a test's): their lines are not this one's
        tracking.take_run_links()
        tracking.take_tracking_warnings()
    yield
    tracking = sys.modules.get("pnmp_app.tracking")   # not imported: the command opened no run
    if tracking is not None:
        for line in tracking.take_run_links():
            typer.echo(line)
        for line in tracking.take_tracking_warnings():
            typer.echo(line, err=True)


def user_errors(fn):
    """Turn a PnmpError, or an operating-system error on a file (a folder that is a file, a full or
    read-only disk), into one line on stderr and exit code 2, and a stopping signal into one line and exit
    code 128 + its number."""
    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            with signals_stop_the_stage(), _tracking_lines_at_the_end():
                return fn(*args, **kwargs)
        except PnmpError as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(2) from None
        except OSError as exc:
            where = exc.filename if exc.filename is not None else "a file"
            typer.echo(f"error: {where}: {exc.strerror or exc}; nothing half written is left there", err=True)
            raise typer.Exit(2) from None
    return wrapper


def _context(scene: str, preset: str, method: str | None, sets: list[str] | None, seed: int | None = None):
    """The stage's context, made (and the inputs checked) before the command imports its stage module, so
    that a bad input is refused before the stage's imports (Lightning's take seconds); with ``seed``, the
    method's run of that training seed."""
    from pnmp_app.context import make_context

    ctx = make_context(scene, preset, method, sets or [])
    if seed is None:
        return ctx
    from pnmp_app.seeds import with_seed

    return with_seed(ctx, seed)


@app.command()
@user_errors
def sample(scene: Scene, preset: Preset = "cpu", set: Sets = None) -> None:
    """Sample start/goal training pairs for every environment of a scene."""
    ctx = _context(scene, preset, None, set)
    from pnmp_app import sample as stage

    stage.run(ctx)


@app.command()
@user_errors
def label(scene: Scene, preset: Preset = "cpu", set: Sets = None) -> None:
    """Label the pairs with the ground-truth speed S* = clip(d, d_min, d_max) / d_max."""
    ctx = _context(scene, preset, None, set)
    from pnmp_app import label as stage

    stage.run(ctx)


@app.command()
@user_errors
def queries(scene: Scene, preset: Preset = "cpu", set: Sets = None) -> None:
    """Draw the held-out queries every method is evaluated on, keeping those a classical planner connects (evaluate.feasible); write data/<scene>/queries.npz."""
    ctx = _context(scene, preset, None, set)
    from pnmp_app import queries as stage

    stage.run(ctx)


@app.command()
@user_errors
def train(scene: Scene, preset: Preset = "cpu", method: Method = "pntfields", set: Sets = None,
          resume: Annotated[bool, typer.Option(help="Resume from the last checkpoint of this scene and method.")] = False,
          seed: TrainingSeed = None, init_from: StartFile = None) -> None:
    """Train the time field (Lightning; progress bar, MLflow logging, checkpoints), from random weights or a model's (--init-from)."""
    ctx = _context(scene, preset, method, set, seed)
    from pnmp_app import train as stage

    stage.run(ctx, resume=resume, init_from=init_from)


@app.command()
@user_errors
def evaluate(scene: Scene, preset: Preset = "cpu", method: Method = "pntfields", set: Sets = None,
             queries: QueriesFile = None, seed: TrainingSeed = None, model: ModelFile = None) -> None:
    """Plan the held-out queries of `pnmp queries` (or given ones); write metrics/<scene>/<method>.json (<method>@<queries file stem>.json for --queries, <method>@<training scene>.json for --model) and log to MLflow."""
    ctx = _context(scene, preset, method, set, seed)
    from pnmp_app import evaluate as stage

    stage.run(ctx, str(queries) if queries else None, str(model) if model else None)


@app.command()
@user_errors
def progress(scene: Scene, preset: Preset = "cpu", method: Method = "pntfields", set: Sets = None,
             seed: TrainingSeed = None) -> None:
    """Evaluate every training snapshot on the held-out queries of `pnmp queries`; write metrics/<scene>/<method>_progress.json (SR against training time)."""
    ctx = _context(scene, preset, method, set, seed)
    from pnmp_app import progress as stage

    stage.run(ctx)


@app.command()
@user_errors
def baseline(scene: Scene, name: Annotated[str, typer.Option("--baseline", "-b", help="Baseline config in conf/baselines.")],
             preset: Preset = "cpu", set: Sets = None, queries: QueriesFile = None) -> None:
    """Run one classical baseline on the held-out queries of `pnmp queries` (or given ones); write metrics/<scene>/<baseline>.json (<baseline>@<queries file stem>.json for --queries)."""
    ctx = _context(scene, preset, None, set)
    from pnmp_app import baseline as stage

    stage.run(ctx, name, str(queries) if queries else None)


@app.command("fmm-data")
@user_errors
def fmm_data(scene: Scene, preset: Preset = "cpu", method: Method = "supervised_fmm", set: Sets = None) -> None:
    """Expert FMM travel times for a method that trains on them, such as supervised_fmm (and the time they cost)."""
    ctx = _context(scene, preset, method, set)
    from pnmp_app import fmm_data as stage

    stage.run(ctx)


@app.command()
@user_errors
def compare(scene: Scene, preset: Preset = "cpu",
            methods: Annotated[Optional[list[str]], typer.Option("--method", "-m", help="Rows, in order: a method or baseline, or <method>@<training scene> (evaluate --model). Default: a scene of params.yaml, its methods, expert_methods, baselines and every model of another scene evaluated here; any other scene, every result in metrics/<scene>/.")] = None,
            queries: QueriesFile = None) -> None:
    """Side-by-side table (Markdown, CSV, JSON), SR-against-time plot and every method's paths; logged to MLflow. A model of another scene is labelled unseen, beside its seen row (its training worlds' queries). With --queries, the rows' results on that file (reports/<scene>/<file stem>/)."""
    from pnmp_app import compare as stage
    from pnmp_app.compare_rows import default_rows

    ctx = _context(scene, preset, None, None)
    queries_file = str(queries) if queries else None
    stage.run(ctx, methods or default_rows(ctx, queries_file), queries_file)


@app.command()
@user_errors
def grid(name: Annotated[str, typer.Option("--name", help="The grid's name: its tables go to grids/<name>/reports/<scene>/, its MLflow runs are tagged grid=<name>.")],
         experiments: Annotated[Optional[list[str]], typer.Option("--experiment", "-e", help="DVC experiments in the grid (default: every one of the project).")] = None) -> None:
    """Compare a grid of finished DVC experiments (dvc exp run --queue ..., dvc queue start -j N): one table per scene, a method under several seeds one row."""
    from pnmp.schema import check_name
    from pnmp_app import grid as stage

    stage.run(Path("."), check_name(name, "--name"), experiments)


def _point(text: str, option: str) -> list[float]:
    try:
        return [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise PnmpError(f"{option}: expected numbers separated by commas, got {text!r}") from None


@app.command()
@user_errors
def plan(scene: Scene, start: Annotated[Optional[str], typer.Option(help="Start, e.g. '-0.4,0.3' (normalised joints for an arm).")] = None,
         goal: Annotated[Optional[str], typer.Option(help="Goal, e.g. '0.4,-0.3'.")] = None,
         request: Annotated[Optional[Path], typer.Option(help="With a robot: start and goal from a MoveIt motion-plan request (YAML) instead.")] = None,
         env: Annotated[int, typer.Option(help="Environment index of the scene.")] = 0,
         preset: Preset = "cpu", method: Method = "pntfields", set: Sets = None, model: ModelFile = None,
         plot: Annotated[Optional[Path], typer.Option(help="Save a picture of the path (PNG).")] = None,
         out: Annotated[Optional[Path], typer.Option(help="With a robot: write a successful path as a joint trajectory (.json or .yaml).")] = None) -> None:
    """Plan one query with the trained model; print the path and its metrics as JSON."""
    from pnmp_app import plan_one

    by_points = start is not None or goal is not None
    if (request is not None) == by_points or (by_points and (start is None or goal is None)):
        raise PnmpError("--start and --goal, or --request: give one of the two")
    ctx = _context(scene, preset, method, set)
    limits = None
    if request is not None:
        ends, limits = plan_one.request_query(ctx, request)
        given_by = (f"--request {request}: start", f"--request {request}: goal")
    else:
        ends, given_by = (_point(start, "--start"), _point(goal, "--goal")), ("--start", "--goal")
    result = plan_one.run(ctx, *ends, env, plot, out, given_by, limits, model)
    if out is not None and result["trajectory"] is None:
        typer.echo(f"warning: --out: no successful path, {out} not written", err=True)
    typer.echo(json.dumps(result, allow_nan=False))


@app.command()
def ui(port: Annotated[int, typer.Option(help="Port of the MLflow UI.")] = 5000) -> None:
    """Open the MLflow UI on the project's tracking store (sqlite:///mlflow.db unless MLFLOW_TRACKING_URI);
    a tracking server serves its own, whose links are printed."""
    from pnmp_app.mlflow_view import runs_table_url
    from pnmp_app.tracking import Tracker, tracking_uri, ui_experiments

    uri = tracking_uri()
    tracker = Tracker(uri)
    experiments = ui_experiments(tracker)
    if experiments is None:
        typer.echo(f"error: MLflow tracking at {uri} failed ({tracker.failure}); no UI started", err=True)
        raise typer.Exit(2)
    if tracker.failure is not None:
        typer.echo(f"warning: MLflow tracking at {uri} failed ({tracker.failure}); experiments without the "
                   f"project's tags open without the headline columns", err=True)
    server = uri.startswith(("http://", "https://"))
    base = uri.rstrip("/") if server else f"http://127.0.0.1:{port}"
    for name, exp_id in experiments:   # each scene's runs, headline columns first
        typer.echo(f"{name}: {runs_table_url(base, exp_id)}")
    if server:
        typer.echo(f"the tracking server serves the UI: {base}")
        return
    cmd = [sys.executable, "-m", "mlflow", "ui", "--backend-store-uri", uri, "--port", str(port)]
    raise typer.Exit(subprocess.call(cmd, env=os.environ.copy()))


if __name__ == "__main__":
    app()
