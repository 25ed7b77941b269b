"""sidecrash.schema.fast_verdict: the direct walk of the schemas' keywords that answers for a
valid document before jsonschema is asked, against jsonschema itself (the reference, which
writes every message).

The walk may say "valid" only where jsonschema finds no error: checked on every bundled
document, on mutations of them (hypothesis: a node replaced by any JSON-like value, NaN,
infinities, booleans and tuples among them; a key removed or added; a list item duplicated)
and on the keyword semantics where Python and JSON Schema differ (a boolean is not a number,
1 equals 1.0, True does not equal 1, a tuple is not an array).
"""
from __future__ import annotations

import copy
import math
import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sidecrash import schema
from sidecrash.scenario import DEFAULT_SCENARIO
from sidecrash.yamlio import read_yaml_file

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "sidecrash" / "data"

#: Bundled documents and the schema each is read with (file, schema name or subschema).
DOCUMENTS = [
    *[(p, "params") for p in sorted((DATA / "params").glob("*.yaml"))],
    *[(p, "tyre") for p in sorted((DATA / "tyres").glob("*.yaml"))],
    (DATA / "risk_curves.yaml", "risk_curves"),
    (DATA / "literature_reference_points.yaml", "literature"),
    (DATA / "paper_statements.yaml", "paper_statements"),
    *[(p, "params" if p.stem.endswith("-prior") else "calibration") for p in sorted((DATA / "calibration").glob("*.yaml"))],
    *[(p, "calibration_variants") for p in sorted((DATA / "calibration" / "variants").glob("*.yaml"))],
    *[(p, "sidetests") for p in sorted((DATA / "sidetests").glob("*.yaml"))],
    *[(p, "uncertainty") for p in sorted((DATA / "uncertainty").glob("*.yaml"))],
    *[(p, "config") for p in sorted((ROOT / "config").glob("*.yaml"))],
    *[(p, "scenario") for p in sorted((ROOT / "config" / "scenarios").glob("*.yaml"))],
]

#: Share of the fuzz examples run (SIDECRASH_FUZZ_SHARE, as tests/test_fuzz.py).
FUZZ_SHARE = float(os.environ.get("SIDECRASH_FUZZ_SHARE", "1"))
EXAMPLES = 120


def _settings(examples: int):
    examples = max(5, round(examples * FUZZ_SHARE)) if 0.0 < FUZZ_SHARE < 1.0 else examples
    return settings(max_examples=examples, derandomize=True, database=None, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.function_scoped_fixture])


def _reference(instance, schema_doc) -> bool:
    """jsonschema's verdict with the project's types (no error = valid)."""
    return schema._first_error(schema._validator_class()(schema_doc), instance) is None


def _cases():
    """(id, document, schema) for every bundled document, and each car and dummy of the
    parameter sets against their own subschemas (as the model builder checks them)."""
    out = []
    for path, name in DOCUMENTS:
        out.append((f"{name}:{path.name}", read_yaml_file(path, "test"), schema.load_schema(name)))
    for path in sorted((DATA / "params").glob("*.yaml")):
        doc = read_yaml_file(path, "test")
        for car, spec in (doc.get("vehicles") or {}).items():
            out.append((f"vehicle:{path.stem}.{car}", spec, schema.subschema("params", "vehicle")))
        if "dummy" in doc:
            out.append((f"dummy:{path.stem}", doc["dummy"], schema.subschema("params", "dummy")))
    out.append(("scenario:default", copy.deepcopy(DEFAULT_SCENARIO), schema.load_schema("scenario")))
    return out


CASES = _cases()


@pytest.mark.parametrize("ident,doc,schema_doc", CASES, ids=[c[0] for c in CASES])
def test_every_bundled_document_gets_the_reference_verdict_from_the_walk(ident, doc, schema_doc):
    verdict = schema.fast_verdict(doc, schema_doc)
    assert verdict is not None, f"{ident}: the walk does not follow its schema"
    assert verdict == _reference(doc, schema_doc)
    # The documents read whole are valid as they stand; a class set's cars are completed from
    # the set they derive from, and a barrier's from its face, before they are checked whole.
    if not ident.startswith("vehicle:"):
        assert verdict is True, ident


def _paths(node, prefix=()):
    """Every (path) to a node of a document, the root included."""
    yield prefix
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _paths(v, (*prefix, i))


def _at(doc, path):
    for part in path:
        doc = doc[part]
    return doc


_LEAVES = (st.none() | st.booleans() | st.integers(-3, 3) | st.integers(-10**9, 10**9)
           | st.floats(allow_nan=True, allow_infinity=True)
           | st.sampled_from([0.0, -0.0, 1e-300, -1e-300, 1.0, 0.5, 1e9, math.nan, math.inf, -math.inf])
           | st.text(max_size=6) | st.sampled_from(["", "B4", "front", "side", "sedan-2001", "a\nb", "near"]))
_VALUES = st.recursive(_LEAVES, lambda kids: (st.lists(kids, max_size=3) | st.tuples(kids, kids)
                                              | st.dictionaries(st.text(max_size=5), kids, max_size=3)),
                       max_leaves=6)


@st.composite
def _mutated(draw, doc):
    """A copy of ``doc`` with one to three edits."""
    doc = copy.deepcopy(doc)
    for _ in range(draw(st.integers(1, 3))):
        paths = list(_paths(doc))
        path = paths[draw(st.integers(0, len(paths) - 1))]
        action = draw(st.sampled_from(["replace", "replace", "scale", "delete", "add", "duplicate"]))
        if not path:
            if action == "replace":
                doc = draw(_VALUES)
            continue
        parent, key = _at(doc, path[:-1]), path[-1]
        value = parent[key]
        if action == "replace":
            parent[key] = draw(_VALUES)
        elif action == "scale" and isinstance(value, (int, float)) and not isinstance(value, bool):
            parent[key] = value * draw(st.sampled_from([-1, 0, 2, 0.5, 1e6, 1.0000001]))
        elif action == "delete":
            del parent[key]
        elif action == "add" and isinstance(value, dict):
            value[draw(st.text(max_size=5))] = draw(_VALUES)
        elif action == "duplicate" and isinstance(value, list) and value:
            value.append(copy.deepcopy(value[draw(st.integers(0, len(value) - 1))]))
    return doc


@pytest.mark.parametrize("ident,doc,schema_doc", CASES, ids=[c[0] for c in CASES])
@_settings(EXAMPLES)
@given(data=st.data())
def test_the_walk_never_calls_valid_what_jsonschema_refuses(ident, doc, schema_doc, data):
    mutated = data.draw(_mutated(doc))
    verdict = schema.fast_verdict(mutated, schema_doc)
    if verdict is not None:
        assert verdict == _reference(mutated, schema_doc), ident


@pytest.mark.parametrize("instance,fragment,valid", [
    (True, {"type": "number"}, False),              # a boolean is not a number
    (math.nan, {"type": "number"}, False),          # nor NaN, nor infinity
    (math.inf, {"type": "number"}, False),
    (2.0, {"type": "integer"}, True),               # a whole float is an integer
    (2.5, {"type": "integer"}, False),
    ((1, 2), {"type": "array"}, False),             # a tuple is not an array
    ([1, 2], {"type": "array", "items": {"type": "integer"}}, True),
    (1.0, {"enum": [1]}, True),                     # 1 equals 1.0
    (1, {"enum": [True]}, False),                   # True does not equal 1
    (True, {"const": 1}, False),
    ([1, 1.0], {"uniqueItems": True}, False),
    ([1, True], {"uniqueItems": True}, True),
    ("x", {"minimum": 3}, True),                    # a keyword passes another type
    ({"a": 1}, {"additionalProperties": False, "properties": {"b": {}}}, False),
    ({"a": 1}, {"properties": {"a": {"type": "string"}}}, False),
    ({}, {"required": ["a"]}, False),
    (5, {"if": {"minimum": 3}, "then": {"maximum": 4}, "else": {"minimum": 0}}, False),
    (-1, {"if": {"minimum": 3}, "then": {"maximum": 4}, "else": {"minimum": 0}}, False),
    (1, {"if": {"minimum": 3}, "then": {"maximum": 4}, "else": {"minimum": 0}}, True),
    (3, {"oneOf": [{"minimum": 0}, {"maximum": 5}]}, False),  # both match: not exactly one
    ([], {"contains": {"type": "string"}}, False),
    (["a\nb"], {"items": {"pattern": "^[^\n]*$"}}, False),
    ({"a": 1}, {"dependentRequired": {"a": ["b"]}}, False),
    ([1, "x"], {"prefixItems": [{"type": "integer"}], "items": {"type": "integer"}}, False),
])
def test_the_walk_reads_each_keyword_as_jsonschema(instance, fragment, valid):
    doc = {"$schema": "https://json-schema.org/draft/2020-12/schema", **fragment}
    assert _reference(instance, doc) is valid
    assert schema.fast_verdict(instance, doc) is valid


@pytest.mark.parametrize("fragment", [
    {"patternProperties": {"^x": {}}, "additionalProperties": False},
    {"$ref": "other.schema.yaml#/$defs/zone"},
    {"$ref": "#zone", "$defs": {"zone": {"$anchor": "zone", "type": "string"}}},
    {"$id": "https://example.org/s", "type": "object"},
    {"contains": {"type": "string"}, "minContains": 2},
    {"unevaluatedProperties": False},
    {"type": "no-such-type"},
])
def test_what_the_walk_does_not_follow_goes_to_jsonschema(fragment):
    assert schema.fast_verdict({"x": "a"}, fragment) is None


def test_a_refused_document_keeps_jsonschemas_message():
    spec = copy.deepcopy(read_yaml_file(DATA / "params" / "sedan-2001.yaml", "test")["vehicles"]["struck"])
    spec["mass_kg"] = -3.0
    found = schema.violation(spec, schema.subschema("params", "vehicle"))
    assert found is not None and found.path == ("mass_kg",) and found.value == -3.0
