"""One validator for every input document: a JSON schema (2020-12, kept as YAML), the first
violation turned into one :class:`~sidecrash.errors.InputError`.

The bundled data files (parameter sets ``params``, tyres ``tyre``, risk curves ``risk_curves``,
literature points ``literature``, calibration specs ``calibration``, side-test figures
``sidetests``, paper statements ``paper_statements``, uncertainty inputs ``uncertainty``) and the
scenario documents (``scenario``) have their schemas in ``sidecrash/data/schemas/``, loaded by
name with :func:`load_schema`; the study configuration has its schema in the
workflow (``sidecrash/data/schemas/config.schema.yaml``), applied by
:func:`sidecrash.studyconfig.apply_schema` through :func:`validate` too.

A schema states a field's type, range, allowed values and default once.  The message says
what the hand-written checks said: the dotted field, the value given and what is allowed
(``struck.mass_kg: got -3; allowed: a number >= 500``).  A ``number`` is a finite one here
(NaN and infinity are rejected), and a boolean is never a number.

A keyword ``x-allowed`` on a schema node overrides the generated "allowed" text of any
violation at that node (for a rule whose reason the reader needs, such as a physical range).
"""
from __future__ import annotations

import copy
import functools
import math
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from .errors import InputError, excerpt

__all__ = ["SCHEMA_DIR", "schema_names", "load_schema", "validate", "violation", "Violation", "subschema",
           "dotted_path",
           "fill_defaults", "defaults", "require_unique", "bundled_file", "bundled_path",
           "finite_number"]

#: Folder of the bundled data files' schemas (``<name>.schema.yaml``).
SCHEMA_DIR = Path(__file__).resolve().parent / "data" / "schemas"

#: Suffix of a schema file.
SCHEMA_SUFFIX = ".schema.yaml"

#: Longest list of allowed keys or values spelled out in a message [-].
MAX_LISTED = 40


def schema_names() -> list[str]:
    """Names of the bundled schemas (``load_schema`` accepts these)."""
    return sorted(p.name[: -len(SCHEMA_SUFFIX)] for p in SCHEMA_DIR.glob(f"*{SCHEMA_SUFFIX}"))


@functools.lru_cache(maxsize=None)
def _read_schema(path: str) -> Mapping[str, Any]:
    from .yamlio import read_yaml_file

    data = read_yaml_file(path, "schema")
    if not isinstance(data, Mapping):
        raise InputError("schema", path, "a JSON schema (a YAML mapping)")
    return data


def load_schema(name_or_path: str | Path) -> Mapping[str, Any]:
    """A schema by bundled name (``"params"``) or by path to a YAML file.

    Raises
    ------
    InputError
        An unknown name (the message lists the bundled ones) or an unreadable file.
    """
    text = str(name_or_path)
    path = Path(text)
    if path.suffix not in {".yaml", ".yml"}:
        path = SCHEMA_DIR / f"{text}{SCHEMA_SUFFIX}"
        if not path.is_file():
            raise InputError("schema", text, "one of: " + ", ".join(schema_names()))
    return _read_schema(str(path))


def bundled_file(folder: Path, name: str) -> Path | None:
    """``folder/<name>.yaml`` where ``name`` is a plain name (no folder part) of an existing file,
    else None: the one bundled document a name can mean, found without listing the folder."""
    path = folder / f"{name}.yaml"
    return path if name and Path(name).name == name and path.is_file() else None


def bundled_path(name_or_path: str | Path, folder: Path, field: str, what: str,
                 listed: Sequence[str] | None = None) -> Path:
    """The file of a document given by bundled name (``folder/<name>.yaml``) or by path.

    A text ending in ``.yaml``/``.yml``, or naming an existing path, is a path; any other text
    must be the stem of a file in ``folder``.

    Parameters
    ----------
    name_or_path : str or Path
        A bundled name (``"sedan-2001"``) or a file.
    folder : Path
        Folder of the bundled documents.
    field, what : str
        The field of the message and what a path would be (``"a parameter-set file"``).
    listed : sequence of str, optional
        The names the message lists (default: every bundled name).

    Raises
    ------
    InputError
        ``field: got <text>; allowed: <what> or one of: <names>`` for an unknown name.
    """
    text = str(name_or_path)
    path = Path(text)
    if path.suffix in {".yaml", ".yml"} or path.exists():
        return path
    bundled = bundled_file(folder, text)
    if bundled is not None:
        return bundled
    names = sorted(p.stem for p in folder.glob("*.yaml"))
    if text not in names:
        raise InputError(field, text, f"{what} or one of: " + ", ".join(names if listed is None else listed))
    return folder / f"{text}.yaml"


def _is_finite_number(_checker: Any, value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _is_integer(_checker: Any, value: Any) -> bool:
    return _is_finite_number(_checker, value) and float(value).is_integer()


@functools.lru_cache(maxsize=1)
def _validator_class():
    import jsonschema

    base = jsonschema.Draft202012Validator
    checker = base.TYPE_CHECKER.redefine_many({"number": _is_finite_number, "integer": _is_integer})
    return jsonschema.validators.extend(base, type_checker=checker)


_TYPE_WORDS = {
    "number": "a finite number", "integer": "a whole number", "string": "a text", "boolean": "true or false",
    "array": "a list", "object": "a mapping", "null": "null",
}


def _listing(values: Any) -> str:
    items = [str(v) for v in values]
    if len(items) > MAX_LISTED:
        items = [*items[:MAX_LISTED], f"... ({len(items)} in all)"]
    return ", ".join(items)


def _bound_words(schema: Mapping[str, Any]) -> str:
    parts = []
    for key, op in (("minimum", ">="), ("exclusiveMinimum", ">"), ("maximum", "<="), ("exclusiveMaximum", "<")):
        if key in schema:
            parts.append(f"{op} {schema[key]:g}" if isinstance(schema[key], (int, float)) else f"{op} {schema[key]}")
    return " and ".join(parts)


def _type_words(kind: Any) -> str:
    kinds = kind if isinstance(kind, list) else [kind]
    return " or ".join(_TYPE_WORDS.get(k, str(k)) for k in kinds)


def _allowed(error: Any) -> str:
    """What would have been accepted, in the project's wording, for one jsonschema error."""
    schema = error.schema if isinstance(error.schema, Mapping) else {}
    if "x-allowed" in schema:
        return str(schema["x-allowed"])
    kind = error.validator
    if kind == "type":
        words = _type_words(error.validator_value)
        bounds = _bound_words(schema)
        return f"{words} {bounds}" if bounds else words
    if kind in {"minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"}:
        noun = "a whole number" if schema.get("type") == "integer" else "a number"
        return f"{noun} {_bound_words(schema)}"
    if kind == "enum":
        return "one of: " + _listing(error.validator_value)
    if kind == "const":
        return f"{excerpt(error.validator_value)}"
    if kind in {"additionalProperties", "unevaluatedProperties"}:
        keys = list((schema.get("properties") or {}).keys())
        return "one of the keys: " + _listing(keys) if keys else "no further keys"
    if kind == "required":
        return "a value (the key is required)"
    if kind == "minItems":
        return f"a list of at least {error.validator_value} item(s)"
    if kind == "maxItems":
        return f"a list of at most {error.validator_value} item(s)"
    if kind == "uniqueItems":
        return "a list without repeated items"
    if kind == "minLength":
        return "a non-empty text" if error.validator_value == 1 else f"a text of at least {error.validator_value} characters"
    if kind == "pattern":
        return f"a text matching {error.validator_value}"
    if kind in {"oneOf", "anyOf"}:
        options = [_describe(option) for option in error.validator_value]
        return " or ".join(o for o in options if o) or error.message
    if kind == "minProperties":
        return f"a mapping with at least {error.validator_value} key(s)"
    return error.message


def _describe(schema: Any) -> str:
    """A short description of what a (sub)schema accepts, for a ``oneOf`` message."""
    if not isinstance(schema, Mapping):
        return ""
    if "x-allowed" in schema:
        return str(schema["x-allowed"])
    if "enum" in schema:
        return "one of: " + _listing(schema["enum"])
    if "const" in schema:
        return excerpt(schema["const"])
    if "type" in schema:
        bounds = _bound_words(schema)
        words = _type_words(schema["type"])
        return f"{words} {bounds}" if bounds else words
    return schema.get("description", "")


class _Unsure(Exception):
    """A schema the fast check (:func:`fast_verdict`) does not follow (a keyword it does not know,
    a reference outside the document): jsonschema decides."""


#: Keywords that do not constrain an instance (annotations, definitions, the dialect).
_ANNOTATIONS = frozenset(("$schema", "$comment", "$defs", "title", "description", "default", "examples",
                          "x-allowed", "deprecated", "readOnly", "writeOnly"))

#: The project's type checks (the ``number`` a finite one, never a boolean; as :func:`_validator_class`).
_TYPES = {
    "number": lambda v: _number(v),
    "integer": lambda v: _is_integer(None, v),
    "string": lambda v: isinstance(v, str),
    "boolean": lambda v: isinstance(v, bool),
    "array": lambda v: isinstance(v, list),
    "object": lambda v: isinstance(v, dict),
    "null": lambda v: v is None,
}


def _equal(one: Any, two: Any) -> bool:
    """JSON equality as jsonschema's ``enum``, ``const`` and ``uniqueItems`` take it: 1 equals
    1.0, a boolean equals only a boolean, lists and mappings item by item."""
    if one is two:
        return True
    if isinstance(one, str) or isinstance(two, str):
        return one == two
    if isinstance(one, Sequence) and isinstance(two, Sequence):
        return len(one) == len(two) and all(_equal(a, b) for a, b in zip(one, two))
    if isinstance(one, Mapping) and isinstance(two, Mapping):
        return one.keys() == two.keys() and all(_equal(one[k], two[k]) for k in one)
    if isinstance(one, bool) or isinstance(two, bool):
        return type(one) is type(two) and one == two
    return one == two


def _resolve(root: Mapping[str, Any], ref: str) -> Any:
    """A JSON pointer within the document (``#/$defs/zone``), else :class:`_Unsure` (another
    document, an anchor such as ``#zone``, a percent-encoded pointer)."""
    if not (ref == "#" or ref.startswith("#/")) or "%" in ref:
        raise _Unsure(ref)
    node: Any = root
    for part in ref[1:].split("/")[1:]:
        part = part.replace("~1", "/").replace("~0", "~")
        if isinstance(node, Mapping) and part in node:
            node = node[part]
        elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            raise _Unsure(ref)
    return node


def _number(v: Any) -> bool:
    """The project's ``number``: finite, never a boolean."""
    kind = type(v)
    if kind is float:
        return math.isfinite(v)
    if kind is int:
        return True
    return _is_finite_number(None, v)


def _size(bound: str):
    """A check of len() against a lower (``min*``) or upper (``max*``) bound for one JSON type."""
    lower = bound.startswith("min")
    kind = {"Properties": dict, "Items": list, "Length": str}[bound[3:]]

    def check(v, value, schema, root):
        return not isinstance(v, kind) or (len(v) >= value if lower else len(v) <= value)
    return check


def _k_type(v, value, schema, root):
    if type(value) is str:
        return _TYPES[value](v)
    return any(_TYPES[t](v) for t in value)


def _k_properties(v, value, schema, root):
    return not isinstance(v, dict) or all(_ok(v[k], sub, root) for k, sub in value.items() if k in v)


def _k_additional(v, value, schema, root):
    if not isinstance(v, dict):
        return True
    if "patternProperties" in schema:
        raise _Unsure("patternProperties")
    known = schema.get("properties", {})
    if value is False:
        return all(k in known for k in v)
    return all(_ok(v[k], value, root) for k in v if k not in known)


def _k_items(v, value, schema, root):
    if not isinstance(v, list):
        return True
    prefix = len(schema.get("prefixItems", ()))
    return all(_ok(item, value, root) for item in (v[prefix:] if prefix else v))


def _k_contains(v, value, schema, root):
    if not isinstance(v, list):
        return True
    if "minContains" in schema or "maxContains" in schema:
        raise _Unsure("minContains")
    return any(_ok(item, value, root) for item in v)


def _k_if(v, value, schema, root):
    branch = "then" if _ok(v, value, root) else "else"
    return branch not in schema or _ok(v, schema[branch], root)


def _bound(test):
    def check(v, value, schema, root):
        return not _number(v) or test(v, value)
    return check


#: One check per keyword: (instance, keyword value, schema, root) -> satisfied. A keyword
#: applies to its own JSON type only and passes any other, as jsonschema has it.
_KEYWORDS = {
    "type": _k_type,
    "$ref": lambda v, value, schema, root: _ok(v, _resolve(root, value), root),
    "properties": _k_properties,
    "additionalProperties": _k_additional,
    "required": lambda v, value, schema, root: not isinstance(v, dict) or all(k in v for k in value),
    "propertyNames": lambda v, value, schema, root: not isinstance(v, dict) or all(_ok(k, value, root) for k in v),
    "dependentRequired": lambda v, value, schema, root: not isinstance(v, dict) or all(
        each in v for k, deps in value.items() if k in v for each in deps),
    "prefixItems": lambda v, value, schema, root: not isinstance(v, list) or all(
        _ok(item, sub, root) for item, sub in zip(v, value)),
    "items": _k_items,
    "uniqueItems": lambda v, value, schema, root: not (value and isinstance(v, list)) or not any(
        _equal(v[i], v[j]) for i in range(len(v)) for j in range(i + 1, len(v))),
    "contains": _k_contains,
    "minimum": _bound(lambda v, b: v >= b),
    "maximum": _bound(lambda v, b: v <= b),
    "exclusiveMinimum": _bound(lambda v, b: v > b),
    "exclusiveMaximum": _bound(lambda v, b: v < b),
    "pattern": lambda v, value, schema, root: not isinstance(v, str) or re.search(value, v) is not None,
    "enum": lambda v, value, schema, root: any(_equal(v, each) for each in value),
    "const": lambda v, value, schema, root: _equal(v, value),
    "not": lambda v, value, schema, root: not _ok(v, value, root),
    "if": _k_if,
    "then": lambda v, value, schema, root: True,  # with its "if"
    "else": lambda v, value, schema, root: True,
    "allOf": lambda v, value, schema, root: all(_ok(v, sub, root) for sub in value),
    "anyOf": lambda v, value, schema, root: any(_ok(v, sub, root) for sub in value),
    "oneOf": lambda v, value, schema, root: sum(1 for sub in value if _ok(v, sub, root)) == 1,
    **{k: _size(k) for k in ("minProperties", "maxProperties", "minItems", "maxItems", "minLength", "maxLength")},
    **{k: (lambda v, value, schema, root: True) for k in _ANNOTATIONS},
}


def _ok(v: Any, schema: Any, root: Mapping[str, Any]) -> bool:
    """Whether ``v`` satisfies ``schema`` (draft 2020-12, the project's types), keyword by
    keyword as jsonschema applies them (:data:`_KEYWORDS`); :class:`_Unsure` for a keyword
    without a check."""
    if schema is True:
        return True
    if schema is False:
        return False
    if not isinstance(schema, Mapping):
        raise _Unsure(schema)
    for key, value in schema.items():
        check = _KEYWORDS.get(key)
        if check is None:
            raise _Unsure(key)
        if not check(v, value, schema, root):
            return False
    return True


def fast_verdict(instance: Any, schema: Mapping[str, Any]) -> bool | None:
    """Whether ``instance`` satisfies ``schema`` by a direct walk of the keywords the bundled
    schemas use (JSON Schema 2020-12 with the project's types: a ``number`` is finite, never a
    boolean; an ``array`` a list, an ``object`` a dict), or None where the walk meets a keyword,
    a reference or a value it does not follow (an ``$id``, a reference outside the document,
    ``patternProperties``, ``minContains``; any error on the way).

    A shortcut before jsonschema, which stays the reference and writes every message
    (:func:`violation` asks jsonschema whenever this is not True). A valid document is the
    common case, and jsonschema's generic machinery costs about 9 us a node (1.8 ms for a
    car of 191 nodes, 1.0 ms for the dummy; about 2 ms of each uncertainty-study collision),
    the walk a fifth to an eighth of that. The two agree on every bundled document and on
    mutated ones (``tests/test_schema_fast.py``).
    """
    try:
        return _ok(instance, schema, schema)
    except Exception:  # noqa: BLE001 - anything unforeseen: jsonschema decides
        return None


def _first_error(validator: Any, instance: Any) -> Any:
    import jsonschema

    return jsonschema.exceptions.best_match(validator.iter_errors(instance))


class Violation(NamedTuple):
    """The first violation of a schema: where (keys and list indices from the document's top),
    the offending value and what is allowed, in the project's wording."""

    path: tuple[str | int, ...]
    value: Any
    allowed: str


def violation(instance: Any, schema: str | Path | Mapping[str, Any]) -> Violation | None:
    """The first violation of ``schema`` by ``instance`` (None when it is valid).

    For a loader that names the offending value its own way (a file and line, a list entry by
    its name); :func:`validate` is the usual caller. A missing required key is named by itself
    (value ``None``), an unknown one likewise, and a key refused by ``propertyNames``.
    """
    if not isinstance(schema, Mapping):
        schema = load_schema(schema)
    if fast_verdict(instance, schema) is True:  # valid by the direct walk: jsonschema need not look
        return None
    error = _first_error(_validator_class()(schema), instance)
    if error is None:
        return None
    path: list[str | int] = list(error.absolute_path)
    value = error.instance
    if "propertyNames" in error.absolute_schema_path:
        path.append(str(value))  # the offending key names itself
    elif error.validator == "required":
        missing = [k for k in error.validator_value if not (isinstance(value, Mapping) and k in value)]
        path.append(missing[0] if missing else "")
        value = None
    elif error.validator in {"additionalProperties", "unevaluatedProperties"} and isinstance(value, Mapping):
        known = set((error.schema.get("properties") or {}).keys())
        unknown = sorted((k for k in value if k not in known), key=str)
        if unknown:
            path.append(str(unknown[0]))
            value = error.instance[unknown[0]]
    return Violation(tuple(path), value, _allowed(error))


def validate(instance: Any, schema: str | Path | Mapping[str, Any], where: str) -> None:
    """Check ``instance`` against ``schema``; the first violation is one :class:`InputError`.

    Parameters
    ----------
    instance : Any
        The document as read (a mapping, a list, ...).
    schema : str, path or mapping
        A bundled schema's name, a schema file or the schema itself.
    where : str
        What the document is (``"params sedan-2001"``, ``"uncertainty.inputs"``): the field of
        the message is ``where.dotted.path`` of the offending value (list indices in brackets,
        ``where.points[0].label``). A ``where`` ending in a
        colon names a file: the field is then ``where path`` (``bad.yaml: lateral.sM``).

    Raises
    ------
    InputError
        ``where.key.sub: got <value>; allowed: <what the schema allows>``. A missing required
        key is named by itself (``where.key``, value ``None``), an unknown one likewise.
    """
    found = violation(instance, schema)
    if found is None:
        return
    dotted = dotted_path(found.path)
    if where.endswith(":"):
        field = f"{where} {dotted}" if dotted else where[:-1]
    else:
        joint = "." if where and dotted and not dotted.startswith("[") else ""
        field = f"{where}{joint}{dotted}" or "document"
    raise InputError(field, found.value, found.allowed)


def dotted_path(path: Sequence[str | int]) -> str:
    """A violation's path in the project's wording: keys joined by dots, list indices in
    brackets (``points[0].risks[1].risk``)."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out


def subschema(schema: str | Path | Mapping[str, Any], definition: str) -> Mapping[str, Any]:
    """The schema of one ``$defs`` entry of ``schema`` (its references still resolve), for a
    part of a document checked on its own (one vehicle of a parameter set)."""
    if not isinstance(schema, Mapping):
        schema = load_schema(schema)
    if definition not in (schema.get("$defs") or {}):
        raise KeyError(definition)
    return {"$defs": schema["$defs"], "$ref": f"#/$defs/{definition}"}


def defaults(schema: str | Path | Mapping[str, Any]) -> dict[str, Any]:
    """The defaults a schema states for an object's properties, nested objects included
    (``defaults("config")["study"]["chunk_size"]``)."""
    if not isinstance(schema, Mapping):
        schema = load_schema(schema)
    out: dict[str, Any] = {}
    fill_defaults(out, schema)
    return out


def fill_defaults(instance: dict[str, Any], schema: Mapping[str, Any]) -> None:
    """Fill in place the defaults ``schema`` states for the properties ``instance`` lacks,
    nested objects included (a default is deep-copied, never shared)."""
    for key, sub in (schema.get("properties") or {}).items():
        if not isinstance(sub, Mapping):
            continue
        if key not in instance and "default" in sub:
            instance[key] = copy.deepcopy(sub["default"])
        if isinstance(instance.get(key), dict):
            fill_defaults(instance[key], sub)


def require_unique(name: str, values: Sequence[Any], allowed: str) -> None:
    """One :class:`InputError` naming ``name`` (showing ``values``) when a value repeats: a rule
    across list entries (unique names) that ``uniqueItems`` cannot say of one key of each entry."""
    if len(set(values)) != len(values):
        raise InputError(name, list(values), allowed)


def finite_number(name: str, value: Any, *, positive: bool = False, unit: str = "") -> float:
    """``value`` as a finite float (and > 0 with ``positive``), else one :class:`InputError`
    naming ``name``; booleans are not numbers (numpy scalars are). ``unit`` is added to the
    allowed text (``a finite number > 0 [s]``)."""
    suffix = (" > 0" if positive else "") + (f" [{unit}]" if unit else "")
    number = (not isinstance(value, (bool, np.bool_)) and isinstance(value, (int, float, np.integer, np.floating))
              and math.isfinite(value))
    if not (number and (value > 0 or not positive)):
        raise InputError(name, value, ("a number" if number else "a finite number") + suffix)
    return float(value)
