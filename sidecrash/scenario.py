"""Scenario: one collision to simulate, from YAML, a dict or keyword overrides of the default.

User-facing speeds are in km/h and angles in degrees (named so); :class:`Scenario` converts them
to SI where the simulator reads them.
"""
from __future__ import annotations

import hashlib
import json
import marshal
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from . import schema
from .errors import InputError, excerpt
from .limits import check_scenario_numbers
from .yamlio import copy_tree, read_yaml_file

__all__ = ["Scenario", "DEFAULT_SCENARIO", "ID_HEX_DIGITS", "canonical_json", "data_fingerprint", "scenario_id", "text_id"]

#: The default scenario: the paper's example collision (1532 kg at 48 km/h into the standing
#: struck car, centre of the striking front on the middle of the struck car's left side). Its
#: sections, keys (in this order), words and values are the defaults of the scenario schema
#: (``sidecrash/data/schemas/scenario.schema.yaml``, each key described with its unit there).
DEFAULT_SCENARIO: dict[str, Any] = schema.defaults("scenario")

#: Shortest simulated time with the occupant model on [s] (the paper evaluates loads to 0.1 s).
OCCUPANT_MIN_END_s = 0.1

#: Digests of the scenario data already validated in this process (:func:`data_fingerprint`: equal
#: digests are equal values of equal types), so that a grid point is checked once when the grid
#: is built and not again by the preflight that rebuilds it from its JSON. Only data that passed
#: every check is recorded; the checks read no file.
_VALIDATED: set[bytes] = set()

#: Deepest nesting a fingerprint follows [-] (deeper data is validated every time; the schema
#: refuses it anyway).
FINGERPRINT_MAX_DEPTH = 16

#: Types whose values a fingerprint spells out (anything else: no fingerprint, no cache); exact
#: types, so that a subclass (numpy's float64, a bool-like) is not taken for its base.
_PLAIN_TYPES = frozenset((str, int, float, bool, type(None)))

#: The marshal format of the fingerprint: version 2 writes values without back-references, so
#: the bytes depend on the values and their types only, not on which objects are shared.
_MARSHAL_VERSION = 2


class _Unfit(Exception):
    """Data a fingerprint does not spell out (:func:`data_fingerprint` returns None)."""


def _canonical(value: Any, depth: int) -> Any:
    """The data as nested tuples that tell its types apart: a mapping is its tag (``"\\x00{"``,
    with the type's name for a mapping other than dict) and its keys, sorted, each followed by
    its value; a list or tuple its tag (``"\\x00["``, ``"\\x00("``) and its items; a plain value
    itself (marshal tells str, int, float, bool and None apart). A container is always a tuple
    with a tag first and a plain value never one, so two different data cannot give the same
    tuples."""
    if depth > FINGERPRINT_MAX_DEPTH:
        raise _Unfit
    kind = type(value)
    if kind in _PLAIN_TYPES:
        return value
    if kind is list or kind is tuple:
        return ("\x00[" if kind is list else "\x00(", *[_canonical(v, depth + 1) for v in value])
    if isinstance(value, Mapping):
        if not all(type(k) is str for k in value):
            raise _Unfit
        out = ["\x00{" if kind is dict else f"\x00{{{kind.__module__}.{kind.__qualname__}"]
        for k in sorted(value):
            out.append(k)
            out.append(_canonical(value[k], depth + 1))
        return tuple(out)
    raise _Unfit


def data_fingerprint(data: Any) -> bytes | None:
    """SHA-256 of the data's values with their types and the mappings' keys sorted, or None when
    the data holds anything but mappings with text keys, lists, tuples and plain values (str,
    int, float, bool, None; exact types) or is nested deeper than :data:`FINGERPRINT_MAX_DEPTH`
    (such data is not cached).

    The digest is of the marshal bytes of :func:`_canonical` (format
    :data:`_MARSHAL_VERSION`): marshal writes each float's 8 bytes and each text's UTF-8, and
    reading the bytes back gives the same values and types, so equal digests are equal data
    (up to SHA-256's collisions). Different bytes for equal data (a NaN's payload) only cost a
    second validation. About 4 times faster than spelling the values out as text (the first
    implementation), which cost more than the validation it saved on the uncertainty study's
    scenarios, each new.
    """
    try:
        canonical = _canonical(data, 0)
    except _Unfit:
        return None
    return hashlib.sha256(marshal.dumps(canonical, _MARSHAL_VERSION)).digest()

_OPTIONAL_NUMBERS = {("striking", "mass_kg"), ("struck", "mass_kg"),
                     ("striking", "yaw_inertia_kg_m2"), ("struck", "yaw_inertia_kg_m2")}


def _merge(base: dict[str, Any], update: Mapping[str, Any]) -> dict[str, Any]:
    """``base`` with the sections and keys of ``update`` (unknown ones kept: the schema names
    them); ``base`` is copied (:func:`sidecrash.yamlio.copy_tree`), ``update``'s values are
    taken as they are."""
    out = copy_tree(base)
    for key, value in update.items():
        if isinstance(out.get(key), dict) and isinstance(value, Mapping):
            out[key] = _merge(out[key], value)
        else:
            out[key] = value
    return out


def _insert(nested: dict[str, Any], key: str, value: Any) -> None:
    """Put ``value`` at the dotted ``key`` (``striking.speed_kmh`` or ``striking__speed_kmh``)
    of ``nested`` in place; a key given twice, or given both as a value and as a section of
    keys, is refused (no silent "last one wins")."""
    parts = key.replace("__", ".").split(".")
    node, taken = nested, None  # taken: (a section of the key already given a value, that value)
    for depth, part in enumerate(parts[:-1] if all(parts) else []):
        child = node.get(part, {})
        if not isinstance(child, Mapping):
            taken = (".".join(parts[: depth + 1]), child)
            break
        node[part] = child = dict(child)
        node = child
    last = parts[-1]
    given = "" if taken or last not in node else (
        f"{'the section' if isinstance(node[last], Mapping) else 'the value'} {excerpt(node[last])}")
    if not all(parts):
        raise InputError(key, value, "SECTION.KEY with non-empty names, e.g. striking.speed_kmh")
    if taken is not None:
        raise InputError(key, value,
                         f"either {taken[0]} or its keys, not both ({taken[0]} is already given the value {excerpt(taken[1])})")
    if given:
        raise InputError(key, value, f"one value per key ({'.'.join(parts)} is already given {given})")
    node[last] = value


def _nest(flat: Mapping[str, Any]) -> dict[str, Any]:
    """Turn ``{"striking.speed_kmh": 50}`` or ``{"striking__speed_kmh": 50}`` into nested dicts.

    Raises
    ------
    InputError
        A key that is not a string, or conflicting keys (see :func:`_insert`).
    """
    nested: dict[str, Any] = {}
    for key, value in flat.items():
        if not isinstance(key, str):
            raise InputError("scenario", key, "keys that are section names or SECTION.KEY strings")
        _insert(nested, key, value)
    return nested


class Scenario:
    """A validated collision scenario.

    Build one with :meth:`default` (keyword overrides such as ``striking__speed_kmh=50``),
    :meth:`from_dict` or :meth:`from_yaml`. The data are in :attr:`data` (nested dict with the
    keys of :data:`DEFAULT_SCENARIO`).
    """

    def __init__(self, data: Mapping[str, Any]):
        dotted = [k for k in data if isinstance(k, str) and ("." in k or "__" in k)]
        if dotted:
            nested = {k: v for k, v in data.items() if k not in dotted}
            for key in dotted:
                _insert(nested, key, data[key])
            data = nested
        self.data = _merge(DEFAULT_SCENARIO, data)
        self._validate()

    # -- construction -------------------------------------------------------------------
    @classmethod
    def default(cls, **overrides: Any) -> "Scenario":
        """The default scenario with overrides (``section__key=value`` or ``{"section.key": v}``)."""
        return cls(_nest(overrides))

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> "Scenario":
        """A scenario from a (possibly partial) nested mapping; missing keys take defaults."""
        if not isinstance(data, Mapping):
            raise InputError("scenario", data, "a mapping")
        return cls(data)

    @classmethod
    def from_yaml(cls, path: str | Path) -> "Scenario":
        """A scenario from a YAML file.

        Relative ``params``, ``striking.params``, ``struck.params`` and ``occupant.risk_curves``
        paths are taken relative to the file.
        An empty file is refused (write ``{}`` for the default scenario).
        """
        path = Path(path)
        data = read_yaml_file(path, "scenario")
        if not isinstance(data, Mapping):
            raise InputError(str(path), data, "a YAML mapping of scenario sections ({} for the default scenario)")
        data = dict(data)
        params = data.get("params")
        if isinstance(params, str) and params.endswith((".yaml", ".yml")) and not Path(params).is_absolute():
            data["params"] = str((path.parent / params).resolve())
        for car in ("striking", "struck"):  # a class set named by file (sidecrash.classes)
            section = data.get(car)
            name = section.get("params") if isinstance(section, Mapping) else None
            if isinstance(name, str) and name.endswith((".yaml", ".yml")) and not Path(name).is_absolute():
                data[car] = {**section, "params": str((path.parent / name).resolve())}
        occupant = data.get("occupant")
        curves = occupant.get("risk_curves") if isinstance(occupant, Mapping) else None
        if isinstance(curves, str) and curves and not Path(curves).expanduser().is_absolute():
            data["occupant"] = {**occupant, "risk_curves": str((path.parent / curves).resolve())}
        return cls(data)

    def replace(self, **overrides: Any) -> "Scenario":
        """A copy with overrides (same syntax as :meth:`default`)."""
        return Scenario(_merge(self.data, _nest(overrides)))

    def to_dict(self) -> dict[str, Any]:
        """A copy of the scenario data (new dicts and lists all the way down,
        :func:`sidecrash.yamlio.copy_tree`)."""
        return copy_tree(self.data)

    # -- validation ---------------------------------------------------------------------
    def _validate(self) -> None:
        d = self.data
        key = data_fingerprint(d)
        if key is not None and key in _VALIDATED:  # the same data, value for value and type for type
            return
        schema.validate(d, "scenario", "")
        check_scenario_numbers(d, _OPTIONAL_NUMBERS)
        curves = d["occupant"]["risk_curves"]
        if not isinstance(d["params"], (str, Path, Mapping)):
            raise InputError("params", d["params"], "a parameter-set name, a YAML path or a mapping")
        if d["occupant"]["enabled"] and not d["solver"]["t_max_s"] >= OCCUPANT_MIN_END_s:
            raise InputError("solver.t_max_s", d["solver"]["t_max_s"],
                             f"at least {OCCUPANT_MIN_END_s:g} s when the occupant runs (its loads are "
                             "evaluated to 0.1 s, as in the paper), or occupant.enabled: false")
        if not (curves is None or isinstance(curves, (str, Path))):
            raise InputError("occupant.risk_curves", curves, "null or a path to a YAML file of risk curves")
        if key is not None:
            _VALIDATED.add(key)

    def __getitem__(self, section: str) -> Any:
        return self.data[section]

    def __repr__(self) -> str:  # pragma: no cover - cosmetic
        return f"Scenario({self.data!r})"


#: Hex digits of the SHA-256 of the canonical JSON kept as the scenario id (48 bits).
ID_HEX_DIGITS = 12


def canonical_json(data: Mapping[str, Any]) -> str:
    """Canonical JSON of a scenario mapping: sorted keys, no spaces, shortest float repr."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=False, default=str)


def scenario_id(scenario: Scenario | Mapping[str, Any]) -> str:
    """Stable id of a scenario: the first hex digits of the SHA-256 of its canonical JSON.

    Parameters
    ----------
    scenario : Scenario or mapping
        A scenario or its (complete) data.

    Returns
    -------
    str
        :data:`ID_HEX_DIGITS` lowercase hex digits.
    """
    data = scenario.to_dict() if isinstance(scenario, Scenario) else scenario
    return text_id(canonical_json(data))


def text_id(text: str) -> str:
    """The id of a canonical JSON text: its SHA-256's first :data:`ID_HEX_DIGITS` hex digits."""
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:ID_HEX_DIGITS]
