"""What the MLflow UI (3.18) shows of the project's runs: the experiments' tags that make it open on the runs
table with the headline metrics as columns, and the links that the stages print.

MLflow 3.18's UI has a global switch between "GenAI apps & agents" (its default, kept in the browser's
local storage) and "Machine learning"; a link's ``workflowType`` parameter sets it for that page. In GenAI
mode an experiment opens on its traces ("Send your first trace") and its runs are listed as "Evaluation
runs". The experiment kind tag is what the UI's experiment-kind selector shows and sets.

The runs table's columns come from a view shared by link: the UI reads the view of
``?viewStateShareKey=<key>`` from the experiment's tag ``mlflow.sharedViewState.<key>`` (JSON of its
columns and sort order), as its own "Share" button writes it.
"""

from __future__ import annotations

import json
import urllib.parse

EXPERIMENT_KIND_TAG = "mlflow.experimentKind"
EXPERIMENT_KIND = "custom_model_development"   # the UI's "Machine learning" kind (not "genai_development")
VIEW_KEY = "pnmp-headline"
VIEW_TAG = f"mlflow.sharedViewState.{VIEW_KEY}"
WORKFLOW = {"workflowType": "machine_learning"}   # the UI's "Machine learning" mode, for the page a link opens
LOCAL_UI = "http://127.0.0.1:5000"   # where `pnmp ui` (mlflow ui) serves a local SQLite store
# The runs table's columns, in order: what the comparison is about first, then what tells the runs apart.
HEADLINE_METRICS = ("success_rate", "hard_success_rate", "time_s_median", "hard_time_s_median", "length_mean",
                    "success_rate_unfiltered", "train_time_s")
# success_rate_95ci: the success rate with its interval, as text ("0.965 [0.931, 0.983]", pipelines/tracking.py)
RUN_TAGS = ("success_rate_95ci", "scene", "method", "stage", "preset")


def _column(kind: str, key: str) -> str:
    """The UI's name of a runs-table column (``metrics.`success_rate```)."""
    return f"{kind}.`{key}`"


def view_state() -> str:
    """The shared view (JSON): the headline metrics and the run tags as columns, the best success rate first."""
    metrics = [_column("metrics", k) for k in HEADLINE_METRICS]
    columns = [*metrics, *[_column("tags", k) for k in RUN_TAGS]]
    return json.dumps({"selectedColumns": columns, "columnOrder": columns, "orderByKey": metrics[0],
                       "orderByAsc": False})


def experiment_tags() -> dict[str, str]:
    """The tags every experiment of the project carries (set when created, added when missing)."""
    return {EXPERIMENT_KIND_TAG: EXPERIMENT_KIND, VIEW_TAG: view_state()}


def ui_base(tracking_uri: str) -> str | None:
    """The UI's address for a store: the local UI for a SQLite store, the server itself for an http(s)
    tracking server, None for another store."""
    if tracking_uri.startswith("sqlite:///"):
        return LOCAL_UI
    if tracking_uri.startswith(("http://", "https://")):
        return tracking_uri.rstrip("/")
    return None


def run_url(tracking_uri: str, experiment_id: str, run_id: str) -> str | None:
    """A run's page in the UI, in machine-learning mode; None for a store without a known UI."""
    base = ui_base(tracking_uri)
    return None if base is None else (f"{base}/#/experiments/{experiment_id}/runs/{run_id}?"
                                      f"{urllib.parse.urlencode(WORKFLOW)}")


def runs_table_url(base: str, experiment_id: str) -> str:
    """An experiment's runs table in the UI at ``base``, with the headline columns of :func:`view_state`."""
    query = urllib.parse.urlencode({**WORKFLOW, "viewStateShareKey": VIEW_KEY})
    return f"{base}/#/experiments/{experiment_id}/runs?{query}"
