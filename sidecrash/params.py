"""Parameter sets: cars, deformation zones, tyres and dummy, stored as YAML data files.

A parameter set is loaded by name (a file ``sidecrash/data/params/<name>.yaml``) or by path.
Every numeric value carries a provenance entry (section ``provenance``, keyed by dotted path with
``*`` wildcards), see :func:`missing_provenance`.
"""
from __future__ import annotations

import copy
import fnmatch
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from . import schema
from .yamlio import copy_tree, read_yaml_file

__all__ = [
    "PARAMS_DIR",
    "available_parameter_sets",
    "load_parameter_set",
    "leaf_paths",
    "missing_provenance",
    "set_by_path",
    "get_by_path",
    "require_number",
]

#: Folder of the bundled parameter sets.
PARAMS_DIR = Path(__file__).resolve().parent / "data" / "params"


def available_parameter_sets() -> list[str]:
    """Names of the bundled parameter sets (file stems in :data:`PARAMS_DIR`)."""
    return sorted(p.stem for p in PARAMS_DIR.glob("*.yaml"))




def _read_cached(path: Path, field: str) -> dict[str, Any]:
    """The parsed file, read once per version of the file (keyed by its resolved path, size and
    modification time) and returned as a copy (:func:`~sidecrash.yamlio.copy_tree`), so callers
    may change it."""
    try:
        stat = path.stat()
        key = (str(path.resolve()), stat.st_size, stat.st_mtime_ns)
    except (OSError, ValueError):
        key = None  # unreadable: read_yaml_file names the problem
    if key is None or key not in _CACHE:
        data = read_yaml_file(path, field)
        schema.validate(data, "params", f"{path.name}:")
        if key is None:
            return data
        if len(_CACHE) >= _CACHE_SIZE:
            _CACHE.pop(next(iter(_CACHE)))
        _CACHE[key] = data
    return copy_tree(_CACHE[key])


#: Parsed parameter-set files by (path, size, mtime) and how many are kept.
_CACHE: dict[tuple[str, int, int], dict[str, Any]] = {}
_CACHE_SIZE = 16


def load_parameter_set(name_or_path: str | Path | Mapping[str, Any]) -> dict[str, Any]:
    """Load a parameter set as a nested dict.

    Parameters
    ----------
    name_or_path : str, Path or mapping
        A bundled set's name (see :func:`available_parameter_sets`), a path to a YAML file, or
        an already loaded mapping (returned as a copy, :func:`sidecrash.yamlio.copy_tree`).

    Raises
    ------
    InputError
        Unknown name (the message lists the valid names), unreadable file or a file that does
        not follow the parameter-set schema (``sidecrash/data/schemas/params.schema.yaml``,
        named ``<file>: <dotted key>``).
    """
    if isinstance(name_or_path, Mapping):
        return copy_tree(dict(name_or_path))
    path = schema.bundled_path(name_or_path, PARAMS_DIR, "params", "a parameter-set file")
    data = _read_cached(path, "params")
    data.setdefault("name", path.stem)
    if "base" in data:
        data = _with_base(data)
    return data


def _with_base(data: dict[str, Any]) -> dict[str, Any]:
    """A derived parameter set: its ``base`` (a bundled name or file) with some values replaced.

    The derived set gives, per car, the keys of ``vehicles.<car>`` it replaces (the rest of the
    car is the base's), and optionally a whole ``dummy``. Provenance: the derived set's own
    entries for what it replaces; the base's entries for what it keeps (a base wildcard such as
    ``vehicles.*.mass_kg`` is narrowed to the car whose value is kept).
    """
    base_name = data["base"]
    base = load_parameter_set(base_name)
    out = copy.deepcopy(base)
    overridden: list[str] = []
    for key, value in data.items():
        if key in ("base", "provenance"):
            continue
        if key == "vehicles":
            for car, spec in value.items():
                for k, v in spec.items():
                    out["vehicles"][car][k] = copy.deepcopy(v)
                    overridden.append(f"vehicles.{car}.{k}")
        else:
            out[key] = copy.deepcopy(value)
            if key == "dummy":
                overridden.append("dummy")
    provenance: dict[str, Any] = {}
    for pattern, text in base.get("provenance", {}).items():
        parts = pattern.split(".")
        hit = next((o.split(".") for o in overridden
                    if len(parts) >= len(o.split(".")) and all(fnmatch.fnmatchcase(a, b) for a, b in zip(o.split("."), parts))),
                   None)
        if hit is None:
            provenance[pattern] = text
        elif parts[:len(hit)] != hit and parts[:2] == ["vehicles", "*"]:
            for car in ("striking", "struck"):
                if f"vehicles.{car}.{parts[2]}" not in overridden:
                    provenance[".".join(["vehicles", car, *parts[2:]])] = text
    provenance.update(data.get("provenance", {}))
    out["provenance"] = provenance
    out["base"] = base_name
    return out


def leaf_paths(data: Any, prefix: str = "") -> list[str]:
    """Dotted paths of every scalar leaf of a nested mapping (lists of mappings use their
    ``name`` entry or index as the path element)."""
    out: list[str] = []
    if isinstance(data, Mapping):
        for key, value in data.items():
            out.extend(leaf_paths(value, f"{prefix}.{key}" if prefix else str(key)))
    elif isinstance(data, list) and data and all(isinstance(v, Mapping) for v in data):
        for i, value in enumerate(data):
            out.extend(leaf_paths(value, f"{prefix}.{value.get('name', i)}"))
    else:
        out.append(prefix)
    return out


def missing_provenance(params: Mapping[str, Any]) -> list[str]:
    """Dotted paths of the values in ``params`` that no provenance pattern covers.

    A pattern covers a path when it matches it (``fnmatch``, ``*`` one level or more) or
    matches one of its prefixes.
    """
    patterns = list((params.get("provenance") or {}).keys())
    body = {k: v for k, v in params.items() if k not in {"provenance", "name", "description", "base"}}
    missing = []
    for path in leaf_paths(body):
        parts = path.split(".")
        prefixes = [".".join(parts[: i + 1]) for i in range(len(parts))]
        if not any(fnmatch.fnmatchcase(p, pat) for pat in patterns for p in prefixes):
            missing.append(path)
    return missing


def get_by_path(data: Mapping[str, Any], path: str) -> Any:
    """Value at a dotted path (list elements addressed by their ``name``)."""
    node: Any = data
    for part in path.split("."):
        if isinstance(node, list):
            matches = [v for v in node if isinstance(v, Mapping) and v.get("name") == part]
            if not matches:
                raise KeyError(path)
            node = matches[0]
        else:
            node = node[part]
    return node


def set_by_path(data: dict[str, Any], path: str, value: Any) -> None:
    """Set the value at a dotted path in place (see :func:`get_by_path`)."""
    parent_path, _, key = path.rpartition(".")
    parent = get_by_path(data, parent_path) if parent_path else data
    parent[key] = value


def require_number(mapping: Mapping[str, Any], key: str, field: str, *, minimum: float | None = None,
                   exclusive: bool = True, default: float | None = None) -> float:
    """Fetch ``mapping[key]`` as a finite float, checking a lower bound (by
    :func:`sidecrash.schema.validate`: a JSON-schema number, finite and not a boolean).

    Raises :class:`InputError` naming ``field.key`` when it is missing, not a number or out of
    range.
    """
    if key not in mapping and default is not None:
        return float(default)
    bound = {} if minimum is None else {"exclusiveMinimum" if exclusive else "minimum": minimum}
    schema.validate(dict(mapping), {"required": [key], "properties": {key: {"type": "number", **bound}},
                                    "x-allowed": "a number (missing)"}, field)
    return float(mapping[key])
