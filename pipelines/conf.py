"""The project's configuration folder: where scene, preset, method and baseline files are found, and how a
run's configuration is layered from them.

A run's configuration is, in order: the preset (``conf/presets/<preset>.yaml``), then the method
(``conf/methods/<method>.yaml`` or a path to a method YAML), then the preset's settings for the method's
type (``methods.<type>`` in the preset file: a budget's sizes), then, for a scene with a robot, the robot
defaults derived by rule from the robot (``pnmp.robots.robot_defaults``: the run sections and the method
type's settings) and the preset's own ``robot:`` section, then the scene's settings for the method's type
(``methods.<type>`` in the scene file), then the scene's own per-preset overrides (``presets.<preset>`` in
the scene file), then ``--set key=value`` overrides. The planner's layers are the robot defaults'
(``RunConfig.planner_defaults``), the scene's ``planner:``, the method's and ``evaluate.planner``
(``pnmp.planning.planner_config``). Every leaf remembers which layer set it, so a bad value is reported
against the file that holds it (``robot defaults (rule)`` for the rules').
"""

from __future__ import annotations

import copy
import os
from functools import lru_cache
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from pnmp.config import RunConfig
from pnmp.errors import PnmpError, cut, short_repr
from pnmp.files import is_file, parse_yaml, read_yaml
from pnmp.methods.method_config import MethodConfig
from pnmp.scenes import Scene
from pnmp.scenes.scene import build_scene
from pnmp.scenes.scene_config import SceneConfig
from pnmp.schema import check_name, validation_error


def conf_dir() -> Path:
    """``$PNMP_CONF_DIR``, else ``./conf`` of the project the command runs in, else the one beside the package."""
    if os.environ.get("PNMP_CONF_DIR"):
        return Path(os.environ["PNMP_CONF_DIR"])
    local = Path.cwd() / "conf"
    return local if (local / "presets").is_dir() else Path(__file__).resolve().parent.parent / "conf"


def names(folder: str) -> list[str]:
    """The config names in ``conf/<folder>``."""
    return sorted(p.stem for p in (conf_dir() / folder).glob("*.yaml"))


def config_file(folder: str, name: str, option: str) -> Path:
    """``conf/<folder>/<name>.yaml``, or ``name`` itself when it is a path to a YAML file; a one-line error
    naming ``option`` and the known names otherwise."""
    as_path = Path(name)
    if as_path.suffix in (".yaml", ".yml"):
        if not is_file(as_path):
            raise PnmpError(f"{option}: {short_repr(name)}: file not found")
        return as_path
    path = conf_dir() / folder / f"{check_name(name, option)}.yaml"
    if not path.is_file():
        raise PnmpError(f"{option}: unknown {folder[:-1]} {name!r} (known: {', '.join(names(folder))}; "
                        f"or give a path to a YAML file)")
    return path


def config_argument(folder: str, path: Path) -> str:
    """How the command line names the config file ``path``: its name when it is ``conf/<folder>/<name>.yaml``,
    else the path itself."""
    return path.stem if path.parent.resolve() == (conf_dir() / folder).resolve() else str(path)


def load_scene_config(scene: str) -> tuple[SceneConfig, Path]:
    """The scene file validated (its ``planner`` section a mapping: the stages that plan check it as the
    planner's settings, ``pnmp.planning.planner_config.scene_planner``)."""
    path = config_file("scenes", scene, "--scene")
    try:
        return SceneConfig.model_validate(read_yaml(path)), path
    except ValidationError as exc:
        raise validation_error(str(path), exc) from None


def load_scene(scene: str, cache_dir: Path | None = None) -> Scene:
    """A scene by name (``conf/scenes/<name>.yaml``) or from a user's YAML path; grids of meshes and point
    clouds are cached in ``cache_dir``."""
    config, path = load_scene_config(scene)
    return build_scene(config, path, cache_dir)


def _merge(base: dict, layer: dict, source: str, sources: dict, prefix: tuple = ()) -> None:
    """Deep-merge ``layer`` into ``base``, recording in ``sources`` which file set each key path."""
    for key, value in layer.items():
        path = (*prefix, key)
        if isinstance(value, dict) and isinstance(base.get(key), dict):
            _merge(base[key], value, source, sources, path)
        else:
            base[key] = copy.deepcopy(value)
        sources[path] = source


MAX_KEY_PARTS = 16   # of a --set key (a.b.c): deeper than any setting


def parse_override(text: str) -> tuple[list[str], Any]:
    """``train.epochs=10`` -> (["train", "epochs"], 10); the value is parsed as YAML."""
    if "=" not in text:
        raise PnmpError(f"--set: expected key=value, got {short_repr(text)}")
    key, raw = text.split("=", 1)
    if not key.strip():
        raise PnmpError(f"--set: empty key in {short_repr(text)}")
    if key.count(".") >= MAX_KEY_PARTS:
        raise PnmpError(f"--set: {short_repr(key)}: a key of at most {MAX_KEY_PARTS} parts, got {key.count('.') + 1}")
    try:
        value = parse_yaml(raw, "--set")
    except PnmpError:   # not YAML: the text itself
        value = raw
    return key.strip().split("."), value


def _nest(keys: list[str], value: Any) -> dict:
    out: Any = value
    for k in reversed(keys):
        out = {k: out}
    return out


def _source(sources: dict[tuple, str], loc: tuple, default: str) -> str:
    """The layer that set the longest prefix of ``loc``."""
    return next((sources[loc[:n]] for n in range(len(loc), 0, -1) if loc[:n] in sources), default)


def _method(section: dict[str, Any], sources: dict[tuple, str], default: str) -> MethodConfig:
    """The method section validated by its registered type's config model."""
    kind = section.get("type")
    where = _source(sources, ("method", "type"), default)
    if not isinstance(kind, str):
        raise PnmpError(f"{where}: method.type: expected the name of a registered method type, got {short_repr(kind)}")
    from pnmp.methods import method_type   # the registry's modules import torch: only runs with a method do

    cls = method_type(kind, f"{where}: method.type")
    try:
        return cls.Config.model_validate(section)
    except ValidationError as exc:
        loc = ("method", *exc.errors()[0]["loc"])
        raise validation_error(_source(sources, loc, default), exc, prefix="method.") from None


ROBOT_RULE = "robot defaults (rule)"   # the layer of the settings derived from a scene's robot


@lru_cache(maxsize=8)
def _robot_size(robot_json: str, base_dir: Path):
    """The rules' view of a scene's robot (``pnmp.robots.robot_defaults.robot_size``), once per robot."""
    from pnmp.robots.arm import load_arm   # the arm's stack (torch, pytorch-kinematics) only for a robot
    from pnmp.robots.robot_config import RobotSpec
    from pnmp.robots.robot_defaults import robot_size

    return robot_size(load_arm(RobotSpec.model_validate_json(robot_json), base_dir))


def robot_layers(scene: SceneConfig, scene_path: Path, run: dict[str, Any]) -> dict[str, Any]:
    """For a scene with a robot, the rules' settings (``pnmp.robots.robot_defaults``) over the run sections
    ``run`` merged so far: the run sections, ``methods`` (per method type) and ``planner``; {} without one."""
    if scene.robot is None:
        return {}
    from pnmp.robots.robot_defaults import method_defaults, planner_defaults, run_defaults

    size = _robot_size(scene.robot.model_dump_json(), scene_path.parent)
    return {**run_defaults(size, run, scene.n_environments), "planner": planner_defaults(size, scene.d_max),
            "methods": method_defaults(size, scene.d_max, run.get("method") or {})}


def _popped_section(layer: dict[str, Any], key: str, where: str, expected: str,
                   of_mappings: bool = False) -> dict[str, Any]:
    """``layer``'s section ``key``, taken out of it ({} when absent), or a one-line error naming ``where``
    when it is not a mapping (of mappings, with ``of_mappings``)."""
    section = layer.pop(key, {}) or {}
    if not isinstance(section, dict) or (of_mappings and not all(isinstance(v, dict) for v in section.values())):
        raise PnmpError(f"{where}: {key}: expected {expected}, got {short_repr(section)}")
    return section


def load_run_config(scene: SceneConfig, scene_path: Path, preset: str, method: str | None,
                    overrides: list[str] = ()) -> RunConfig:
    """Resolve preset <- method <- the preset's methods.<type> <- robot defaults <- scene overrides <- --set,
    and validate with errors naming their file. Without a method (stages that train nothing) the method
    layer is left out."""
    merged: dict[str, Any] = {}
    sources: dict[tuple, str] = {}
    preset_path = conf_dir() / "presets" / f"{check_name(preset, '--preset')}.yaml"
    if not preset_path.is_file():
        raise PnmpError(f"--preset: unknown preset {preset!r} (known: {', '.join(names('presets'))})")
    preset_layer = read_yaml(preset_path)
    for_robots = _popped_section(preset_layer, "robot", shown(preset_path),
                                 "a mapping of sections to their changes for a scene with a robot")
    preset_methods = _popped_section(preset_layer, "methods", shown(preset_path),
                                     "a mapping of method types to their settings", of_mappings=True)
    _merge(merged, preset_layer, shown(preset_path), sources)
    if method is not None:
        method_path = config_file("methods", method, "--method")
        method_layer = read_yaml(method_path)
        method_overrides = _popped_section(method_layer, "overrides", shown(method_path),
                                           "a mapping of sections to their changes (data, model, train, ...)")
        _merge(merged, {"method": method_layer}, shown(method_path), sources)
        _merge(merged, method_overrides, shown(method_path), sources)
        kind = merged["method"].get("type")
        if isinstance(kind, str) and kind in preset_methods:
            _merge(merged, {"method": preset_methods[kind]}, f"{shown(preset_path)} (methods.{kind})", sources)
    robot = robot_layers(scene, scene_path, merged)
    by_type, planner = robot.pop("methods", {}), robot.pop("planner", {})
    _merge(merged, robot, ROBOT_RULE, sources)
    if scene.robot is not None:
        _merge(merged, for_robots, f"{shown(preset_path)} (robot)", sources)
    if method is not None:
        kind = merged["method"].get("type")
        if isinstance(kind, str) and kind in by_type:
            _merge(merged, {"method": by_type[kind]}, ROBOT_RULE, sources)
        if isinstance(kind, str) and kind in scene.methods:
            _merge(merged, {"method": scene.methods[kind]}, f"{scene_path} (methods.{kind})", sources)
    _merge(merged, scene.presets.get(preset, {}), f"{scene_path} (presets.{preset})", sources)
    for text in overrides:
        keys, value = parse_override(text)
        _merge(merged, _nest(keys, value), f"--set {cut(text)}", sources)
    merged["preset"] = preset
    merged["planner_defaults"] = planner
    if isinstance(merged.get("method"), dict):
        merged["method"] = _method(merged["method"], sources, shown(preset_path))
    try:
        return RunConfig.model_validate(merged)
    except ValidationError as exc:
        loc = tuple(exc.errors()[0]["loc"])
        raise validation_error(_source(sources, loc, str(preset_path)), exc) from None


def shown(path: Path) -> str:
    """A config path as the user would type it: relative to the working directory when inside it."""
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)
