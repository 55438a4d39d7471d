"""Reading a user's text files with one-line errors: UTF-8 text, YAML mappings and JSON.

YAML is read by :class:`StrictYamlLoader`: the safe loader that also refuses duplicate keys, refuses a
document whose aliases add more than :data:`MAX_YAML_VALUES` values to it (an alias bomb) or that is nested
deeper than :data:`MAX_YAML_DEPTH` levels, and reads ``1e-3`` as a number, as YAML 1.2 does (PyYAML's YAML
1.1 makes it a string).
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import yaml

from pnmp.errors import PnmpError, short_repr

MAX_YAML_VALUES = 100_000   # values that a document's aliases may add to it, expanded
MAX_YAML_DEPTH = 64         # levels of nesting: deeper than any config or MoveIt file

_FLOAT_1_2 = re.compile(r"^[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?$")   # 1e-3, 1.0e3: not YAML 1.1 floats


class StrictYamlLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` without duplicate keys or alias bombs, with YAML 1.2 floats."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        seen = set()
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue   # keys merged in by ``<<`` may be overridden: that is what a merge is for
            key = self.construct_object(key_node, deep=True)
            try:
                duplicate = key in seen
            except TypeError:   # an unhashable key: the safe loader says so itself
                continue
            if duplicate:
                raise yaml.constructor.ConstructorError(None, None, f"duplicate key {short_repr(key)}", key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep)

    def get_single_node(self) -> yaml.Node | None:
        node = super().get_single_node()
        if node is not None:
            counts: dict[int, int] = {}
            expanded = _count_values(node, counts, set(), 0)
            if expanded - len(counts) > MAX_YAML_VALUES:   # values that aliases add to the document's own nodes
                raise yaml.composer.ComposerError(None, None, f"its aliases expand it by more than {MAX_YAML_VALUES} "
                                                  f"values", node.start_mark)
        return node


StrictYamlLoader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_1_2, list("-+0123456789."))


def _count_values(node: yaml.Node, counts: dict[int, int], open_nodes: set[int], depth: int) -> int:
    """The number of values under ``node`` with every alias expanded (``counts``: each distinct node's); an
    error on a recursive alias (a collection that holds itself) or past :data:`MAX_YAML_DEPTH` levels."""
    key = id(node)
    if key in counts:
        return counts[key]
    if key in open_nodes:
        raise yaml.composer.ComposerError(None, None, "recursive alias (a collection that holds itself)", node.start_mark)
    if depth > MAX_YAML_DEPTH:
        raise yaml.composer.ComposerError(None, None, f"nested deeper than {MAX_YAML_DEPTH} levels", node.start_mark)
    open_nodes.add(key)
    children = ([c for pair in node.value for c in pair] if isinstance(node, yaml.MappingNode)
                else node.value if isinstance(node, yaml.SequenceNode) else [])
    counts[key] = 1 + sum(_count_values(c, counts, open_nodes, depth + 1) for c in children)
    open_nodes.discard(key)
    return counts[key]


def is_file(path: Path) -> bool:
    """``path.is_file()``, and False for a name the system refuses (too long, say) instead of an OSError."""
    try:
        return path.is_file()
    except (OSError, ValueError):
        return False


def read_text(path: Path, what: str) -> str:
    """The file's text, decoded as UTF-8; a one-line error naming the file otherwise."""
    if not is_file(path):
        raise PnmpError(f"{path}: {what} not found")
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise PnmpError(f"{path}: {what} is not UTF-8 text (byte {exc.start}: {exc.object[exc.start:exc.start + 1]!r})") from None
    except OSError as exc:
        raise PnmpError(f"{path}: cannot read the {what}: {exc.strerror}") from None


def parse_yaml(text: str, source: str) -> Any:
    """One YAML document, parsed by :class:`StrictYamlLoader`; a one-line error naming ``source`` and the line."""
    try:
        return yaml.load(text, Loader=StrictYamlLoader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1})" if mark else ""
        raise PnmpError(f"{source}{where}: not valid YAML: {getattr(exc, 'problem', None) or exc}") from None
    except RecursionError:
        raise PnmpError(f"{source}: not valid YAML: nested too deeply") from None


def read_yaml(path: Path) -> dict[str, Any]:
    """Parse a YAML mapping, or raise a one-line PnmpError naming the file."""
    data = parse_yaml(read_text(path, "file"), str(path))
    if not isinstance(data, dict):
        raise PnmpError(f"{path}: expected a mapping of keys to values, got {type(data).__name__}")
    return data


def read_json(path: Path, what: str) -> Any:
    """Parse a JSON file, or raise a one-line PnmpError naming the file and the line."""
    text = read_text(path, what)
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise PnmpError(f"{path}: not valid JSON: {exc.msg} (line {exc.lineno})") from None
    except RecursionError:
        raise PnmpError(f"{path}: not valid JSON: nested too deeply") from None
