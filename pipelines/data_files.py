"""The data stages' ``.npz`` files: what each holds, what it was written for, and the checks on load.

Every file carries a ``meta`` entry (JSON: format, stage, scene, preset, dimension, environment count,
and the settings that made it where a stage records them) written with it. :func:`read_data` checks it
and every array (key, dtype, shape, finite values, environment indices) from the headers before anything
is allocated, so a bad file is one line naming the file and the key, with the command that writes it
again, never a traceback.
"""

from __future__ import annotations

import json
import os
import zipfile
from pathlib import Path
from typing import Any, BinaryIO

import numpy as np

from pnmp.atomic import write_npz
from pnmp.errors import PnmpError, short_repr
from pnmp_app.conf import config_argument
from pnmp_app.context import StageContext

FORMAT = "pnmp-data/1"
META = "meta"
POINTS, VALUES, ENV = "points", "values", "env"   # (n, dim) float32, (n,) float32, (n,) int64 in [0, n_envs)
QUERY_POINTS, FLAGS, LENGTHS = "query points", "flags", "lengths"   # (n, dim) float64, (n,) bool, (n,) float64
KEYS: dict[str, dict[str, str]] = {
    "sample": {"starts": POINTS, "goals": POINTS, "env": ENV},
    "label": {"speed_start": VALUES, "speed_goal": VALUES},
    "fmm_data": {"starts": POINTS, "goals": POINTS, "env": ENV, "time": VALUES},
    "queries": {"starts": QUERY_POINTS, "goals": QUERY_POINTS, "env": ENV, "kept": FLAGS, "unfiltered": FLAGS,
                "witness_length": LENGTHS},
}
DTYPES = {POINTS: np.dtype(np.float32), VALUES: np.dtype(np.float32), ENV: np.dtype(np.int64),
          QUERY_POINTS: np.dtype(np.float64), FLAGS: np.dtype(bool), LENGTHS: np.dtype(np.float64)}
HEADER_READERS = {(1, 0): np.lib.format.read_array_header_1_0, (2, 0): np.lib.format.read_array_header_2_0}
Header = tuple[tuple[int, ...], np.dtype]


def command(ctx: StageContext, stage: str) -> str:
    """The command line that writes ``stage``'s file for this scene and preset."""
    method = f" --method {ctx.method}" if stage == "fmm_data" else ""   # the expert data is the method's
    return (f"pnmp {stage.replace('_', '-')} --scene {config_argument('scenes', ctx.scene.source)} "
            f"--preset {ctx.run.preset}{method}")


def data_meta(ctx: StageContext, stage: str, settings: dict[str, Any] | None = None) -> dict[str, Any]:
    """What a data file records about itself (with the d_min of S* that its band and labels used); with
    ``settings`` (JSON values), those too."""
    meta = {"format": FORMAT, "stage": stage, "scene": ctx.scene.name, "preset": ctx.run.preset,
            "dim": ctx.scene.dim, "n_envs": len(ctx.scene.envs), "d_min": ctx.scene.d_min}
    return meta if settings is None else {**meta, "settings": settings}


def write_data(ctx: StageContext, stage: str, arrays: dict[str, np.ndarray],
               settings: dict[str, Any] | None = None) -> Path:
    """Write ``stage``'s file with its ``meta`` entry (atomically); the path written."""
    path = ctx.data_file(stage)
    meta = json.dumps(data_meta(ctx, stage, settings), sort_keys=True)
    write_npz(path, **arrays, **{META: np.array([meta])})
    return path


def read_data(ctx: StageContext, stage: str, settings: dict[str, Any] | None = None) -> dict[str, np.ndarray]:
    """``stage``'s arrays for this scene and preset (and ``settings``, when the stage records them), checked;
    a one-line error otherwise."""
    path = ctx.data_file(stage)
    if not path.is_file():
        raise PnmpError(f"{path}: the output of `pnmp {stage.replace('_', '-')}` not found "
                        f"(run `{command(ctx, stage)}` first)")
    try:
        with zipfile.ZipFile(path) as zf:
            return _checked_arrays(ctx, stage, path, zf, settings)
    except PnmpError as exc:
        raise PnmpError(f"{exc} (write it again: `{command(ctx, stage)}`)") from None
    except (zipfile.BadZipFile, OSError, ValueError, EOFError) as exc:
        raise PnmpError(f"{path}: not a readable .npz file ({type(exc).__name__}; write it again: "
                        f"`{command(ctx, stage)}`)") from None


def _checked_arrays(ctx: StageContext, stage: str, path: Path, zf: zipfile.ZipFile,
                    settings: dict[str, Any] | None) -> dict[str, np.ndarray]:
    """Meta first, then every array's header, the memory they need, then the values."""
    _header(zf, path, META)
    check_meta(ctx, stage, path, json_meta(path, _member(zf, META)), settings)
    headers = {key: _header(zf, path, key) for key in KEYS[stage]}
    check_shapes(ctx, path, KEYS[stage], headers)
    need = sum(int(np.prod(shape, dtype=np.int64)) * dtype.itemsize for shape, dtype in headers.values())
    if need > memory_bytes():
        raise PnmpError(f"{path}: its arrays need {need / 2**30:.1f} GiB, more than this machine's "
                        f"{memory_bytes() / 2**30:.1f} GiB of memory")
    arrays = {key: _member(zf, key) for key in KEYS[stage]}
    for key, kind in KEYS[stage].items():
        check_values(ctx, path, key, kind, arrays[key])
    return arrays


def memory_bytes() -> int:
    """The machine's physical memory."""
    return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")


def _read_header(fp: BinaryIO, path: Path, key: str) -> Header:
    version = np.lib.format.read_magic(fp)
    if version not in HEADER_READERS:
        raise PnmpError(f"{path}: {key}: .npy format version {version} is not supported")
    shape, _, dtype = HEADER_READERS[version](fp)
    return shape, dtype


def _header(zf: zipfile.ZipFile, path: Path, key: str) -> Header:
    """Shape and dtype of member ``key`` from its header alone; its data must fill the member exactly."""
    try:
        info = zf.getinfo(f"{key}.npy")
    except KeyError:
        have = sorted(n.removesuffix(".npy") for n in zf.namelist())
        raise PnmpError(f"{path}: {key}: missing (the file has {short_repr(have)})") from None
    with zf.open(info) as fp:
        shape, dtype = _read_header(fp, path, key)
        data_bytes = info.file_size - fp.tell()
    if dtype.hasobject:
        raise PnmpError(f"{path}: {key}: holds Python objects (pickled data is never loaded)")
    size = int(np.prod(shape, dtype=np.int64)) * dtype.itemsize
    if size != data_bytes:
        raise PnmpError(f"{path}: {key}: its header declares {size} bytes ({dtype} {shape}), the file holds "
                        f"{data_bytes} (truncated or altered)")
    return shape, dtype


def _member(zf: zipfile.ZipFile, key: str) -> np.ndarray:
    """The array of member ``key`` (whose header was checked)."""
    with zf.open(f"{key}.npy") as fp:
        return np.lib.format.read_array(fp, allow_pickle=False)


def json_meta(path: Path, array: np.ndarray) -> dict[str, Any]:
    """The ``meta`` entry (one JSON string) as a dict."""
    try:
        meta = json.loads(str(array.item()))
    except (ValueError, TypeError):
        meta = None
    if not isinstance(meta, dict):
        raise PnmpError(f"{path}: {META}: not a JSON object")
    return meta


def check_meta(ctx: StageContext, stage: str, path: Path, meta: dict[str, Any],
               settings: dict[str, Any] | None = None) -> None:
    """The file was written by ``stage`` for this scene (dimension, environments), preset and settings."""
    for key, want in data_meta(ctx, stage, settings).items():
        where, got, need = _difference(key, meta.get(key), want)
        if got != need:
            raise PnmpError(f"{path}: {META}.{where}: written for {short_repr(got)}, this run needs {short_repr(need)}")


def _difference(key: str, got: Any, want: Any) -> tuple[str, Any, Any]:
    """The first key path under ``key`` where two JSON values differ, with both values there (``key``
    itself when they do not differ or are not both objects)."""
    if isinstance(got, dict) and isinstance(want, dict) and got != want:
        sub = next(k for k in sorted(set(got) | set(want), key=str) if got.get(k) != want.get(k))
        return _difference(f"{key}.{sub}", got.get(sub), want.get(sub))
    return key, got, want


def check_shapes(ctx: StageContext, path: Path, kinds: dict[str, str], headers: dict[str, Header]) -> None:
    """Exact dtypes, points of the scene's dimension, one row count for every key."""
    rows = None
    for key, (shape, dtype) in headers.items():
        kind = kinds[key]
        if dtype != DTYPES[kind]:
            raise PnmpError(f"{path}: {key}: dtype {dtype}, expected {DTYPES[kind]}")
        want = ("n", ctx.scene.dim) if kind in (POINTS, QUERY_POINTS) else ("n",)
        if len(shape) != len(want) or shape[1:] != want[1:]:
            raise PnmpError(f"{path}: {key}: shape {shape}, expected {want}")
        if rows is not None and shape[0] != rows:
            raise PnmpError(f"{path}: {key}: {shape[0]} rows, the file's other arrays have {rows}")
        rows = shape[0]


def check_values(ctx: StageContext, path: Path, key: str, kind: str, array: np.ndarray) -> None:
    """Finite numbers (lengths: NaN, none, or at least 0); environment indices of the scene."""
    n_envs = len(ctx.scene.envs)
    if kind == ENV and array.size and not (0 <= array.min() and array.max() < n_envs):
        raise PnmpError(f"{path}: {key}: environment indices from {array.min()} to {array.max()}, the scene "
                        f"has {n_envs} (0 to {n_envs - 1})")
    if kind == LENGTHS and (np.isinf(array).any() or (array < 0).any()):
        raise PnmpError(f"{path}: {key}: {int((np.isinf(array) | (array < 0)).sum())} values are negative or infinite")
    if kind in (POINTS, VALUES, QUERY_POINTS) and not np.isfinite(array).all():
        raise PnmpError(f"{path}: {key}: {int((~np.isfinite(array)).sum())} values are NaN or infinite")
