"""A screenshot of the MLflow UI's runs table of one experiment, from a project folder's ``mlflow.db``.

Starts a real ``mlflow server`` on 127.0.0.1 (a free port) against the folder's store and ``mlartifacts/``,
checks over its REST API that the experiment carries the project's tags (kind and shared view, see
``pipelines/mlflow_view.py``; added where missing) and holds finished runs with ``success_rate``, then
opens the experiment's runs table with the headline columns in headless Chromium and saves a PNG.

    python benchmarks/mlflow_screenshot.py [PROJECT] [--experiment demo2d] [--out docs/img/mlflow_runs.png]

Needs a ``chromium`` binary (Debian: ``apt-get install chromium``). Exits 1 with one line when a check fails.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from collections.abc import Iterator
from pathlib import Path

from pnmp_app.mlflow_view import experiment_tags, runs_table_url

BROWSERS = ("chromium", "chromium-browser", "google-chrome")


def browser() -> str | None:
    """The first Chromium-like binary on the PATH, or None."""
    return next((found for name in BROWSERS if (found := shutil.which(name))), None)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _api(base: str, endpoint: str, body: dict | None = None) -> dict:
    """GET (``body`` None) or POST to MLflow's REST API."""
    data = None if body is None else json.dumps(body).encode()
    request = urllib.request.Request(f"{base}/api/2.0/mlflow/{endpoint}", data=data,
                                     headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(request, timeout=30) as response:
        return json.loads(response.read())


@contextlib.contextmanager
def mlflow_server(project: Path, timeout_s: float = 180) -> Iterator[str]:
    """``mlflow server`` on the project's store while the block runs; its base URL."""
    port = _free_port()
    cmd = [sys.executable, "-m", "mlflow", "server", "--backend-store-uri", f"sqlite:///{project / 'mlflow.db'}",
           "--default-artifact-root", (project / "mlartifacts").as_uri(), "--host", "127.0.0.1",
           "--port", str(port), "--workers", "1"]
    # no job runner: it starts several huey consumer processes that a screenshot never uses
    env = {**os.environ, "MLFLOW_DISABLE_TELEMETRY": "true", "MLFLOW_SERVER_ENABLE_JOB_EXECUTION": "false"}
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + timeout_s
        while True:
            try:
                urllib.request.urlopen(f"{base}/health", timeout=2).close()
                break
            except OSError:
                if proc.poll() is not None or time.monotonic() > deadline:
                    raise SystemExit(f"mlflow server on port {port} did not start (exit code {proc.poll()})")
                time.sleep(0.5)
        yield base
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def check_experiment(base: str, name: str | None) -> str:
    """The experiment's id (``name``, or the first one with runs besides Default), after adding the project's
    tags where missing and checking that it holds finished runs with ``success_rate``."""
    experiments = _api(base, "experiments/search", {"max_results": 1000})["experiments"]
    wanted = [e for e in experiments if (e["name"] == name if name else e["name"] != "Default")]
    if not wanted:
        raise SystemExit(f"no experiment {name or 'besides Default'} in the store")
    exp = wanted[0]
    tags = {t["key"]: t["value"] for t in exp.get("tags", [])}
    for key, value in experiment_tags().items():
        if tags.get(key) != value:
            _api(base, "experiments/set-experiment-tag", {"experiment_id": exp["experiment_id"], "key": key, "value": value})
            print(f"added the experiment tag {key}")
    runs = _api(base, "runs/search", {"experiment_ids": [exp["experiment_id"]], "max_results": 1000}).get("runs", [])
    scored = [r for r in runs if r["info"]["status"] == "FINISHED"
              and any(m["key"] == "success_rate" for m in r["data"].get("metrics", []))]
    if not scored:
        raise SystemExit(f"experiment {exp['name']}: no finished run with a success_rate metric")
    print(f"experiment {exp['name']} ({exp['experiment_id']}): {len(runs)} runs, {len(scored)} with success_rate")
    return exp["experiment_id"]


def screenshot(binary: str, url: str, out: Path, window: str, budget_ms: int) -> None:
    """Headless Chromium's picture of ``url`` after ``budget_ms`` of virtual time (the UI's scripts render)."""
    out.parent.mkdir(parents=True, exist_ok=True)
    out.unlink(missing_ok=True)
    cmd = [binary, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", f"--window-size={window}",
           f"--virtual-time-budget={budget_ms}", f"--screenshot={out.resolve()}", url]
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120, check=False)
    if not out.is_file() or out.stat().st_size < 10_000:
        raise SystemExit(f"{out}: Chromium wrote no picture of {url}")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("project", nargs="?", default=".", type=Path, help="folder with mlflow.db (default: .)")
    parser.add_argument("--experiment", help="experiment (scene) name (default: the first besides Default)")
    parser.add_argument("--out", type=Path, default=Path("docs/img/mlflow_runs.png"))
    parser.add_argument("--window", default="1900,760", help="browser window, width,height in pixels")
    parser.add_argument("--budget-ms", type=int, default=30_000, help="virtual time for the UI to render")
    args = parser.parse_args(argv)
    project = args.project.resolve()
    if not (project / "mlflow.db").is_file():
        raise SystemExit(f"{project / 'mlflow.db'}: no MLflow store there (run the pipeline's stages first)")
    binary = browser()
    if binary is None:
        raise SystemExit(f"no browser found ({', '.join(BROWSERS)}); on Debian: apt-get install chromium")
    with mlflow_server(project) as base:
        url = runs_table_url(base, check_experiment(base, args.experiment))
        screenshot(binary, url, args.out, args.window, args.budget_ms)
    print(f"wrote {args.out}: {url}")


if __name__ == "__main__":
    main()
