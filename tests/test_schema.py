"""sidecrash.schema: the one validator of the input documents, its wording, and every bundled
data file against its schema (a broken copy of each is refused, naming the field)."""
from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest

from sidecrash import schema
from sidecrash.errors import InputError
from sidecrash.yamlio import read_yaml_file

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "sidecrash" / "data"


def _message(instance, sub, where="doc"):
    with pytest.raises(InputError) as info:
        schema.validate(instance, sub, where)
    return info.value


# --------------------------------------------------------------------------------------------
# Wording of every kind of violation
# --------------------------------------------------------------------------------------------

@pytest.mark.parametrize("sub, instance, field, allowed", [
    ({"type": "number"}, "x", "doc", "a finite number"),
    ({"type": "number", "exclusiveMinimum": 0}, "x", "doc", "a finite number > 0"),
    ({"type": "number", "minimum": 1, "maximum": 5}, 9, "doc", "a number >= 1 and <= 5"),
    ({"type": "number", "exclusiveMaximum": 5}, 5, "doc", "a number < 5"),
    ({"type": "integer", "minimum": 1}, 0, "doc", "a whole number >= 1"),
    ({"type": "integer"}, 1.5, "doc", "a whole number"),
    ({"type": ["string", "null"]}, 3, "doc", "a text or null"),
    ({"type": "boolean"}, "yes", "doc", "true or false"),
    ({"type": "array"}, {}, "doc", "a list"),
    ({"type": "object"}, [], "doc", "a mapping"),
    ({"enum": ["a", "b"]}, "c", "doc", "one of: a, b"),
    ({"const": 1}, 2, "doc", "1"),
    ({"type": "object", "properties": {"a": {}, "b": {}}, "additionalProperties": False}, {"a": 1, "z": 2},
     "doc.z", "one of the keys: a, b"),
    ({"type": "object", "additionalProperties": False}, {"z": 2}, "doc.z", "no further keys"),
    ({"type": "object", "required": ["a"]}, {}, "doc.a", "a value (the key is required)"),
    ({"type": "array", "minItems": 2}, [1], "doc", "a list of at least 2 item(s)"),
    ({"type": "array", "maxItems": 1}, [1, 2], "doc", "a list of at most 1 item(s)"),
    ({"type": "array", "uniqueItems": True}, [1, 1], "doc", "a list without repeated items"),
    ({"type": "string", "minLength": 1}, "", "doc", "a non-empty text"),
    ({"type": "string", "minLength": 3}, "ab", "doc", "a text of at least 3 characters"),
    ({"type": "string", "pattern": "^a"}, "b", "doc", "a text matching ^a"),
    ({"oneOf": [{"type": "number"}, {"enum": ["x"]}]}, "y", "doc", "a finite number or one of: x"),
    ({"anyOf": [{"const": 1}, {"type": "string", "minLength": 2}]}, 3, "doc", "1 or a text"),
    ({"anyOf": [{"x-allowed": "a thing", "type": "string"}, {"description": "another thing", "not": {}}]}, 1,
     "doc", "a thing or another thing"),
    ({"type": "object", "minProperties": 2}, {"a": 1}, "doc", "a mapping with at least 2 key(s)"),
    ({"type": "number", "multipleOf": 2}, 3, "doc", "3 is not a multiple of 2"),
    ({"type": "number", "x-allowed": "an even number of wheels"}, "x", "doc", "an even number of wheels"),
    ({"type": "object", "propertyNames": {"pattern": "^P_"}}, {"Q": 1}, "doc.Q", "a text matching ^P_"),
])
def test_wording_of_each_violation(sub, instance, field, allowed):
    error = _message(instance, sub)
    assert error.field == field
    assert error.allowed == allowed
    assert str(error).startswith(f"{field}: got ")


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf, True, False])
def test_numbers_are_finite_and_not_booleans(value):
    assert "a finite number" in _message(value, {"type": "number"}).allowed
    assert "a whole number" in _message(value, {"type": "integer"}).allowed


def test_valid_instances_pass():
    schema.validate({"a": [1, 2.5, np.float64(3.0)]}, {"type": "object", "properties": {
        "a": {"type": "array", "items": {"type": "number"}}}}, "doc")
    schema.validate(4.0, {"type": "integer"}, "doc")


def test_field_names_list_indices_in_brackets_and_files_with_a_colon():
    sub = {"type": "object", "properties": {"x": {"type": "array", "items": {"type": "number"}}}}
    assert _message({"x": [1, "a"]}, sub, "doc").field == "doc.x[1]"
    assert _message({"x": [1, "a"]}, sub, "").field == "x[1]"
    assert _message({"x": [1, "a"]}, sub, "bad.yaml:").field == "bad.yaml: x[1]"
    assert _message([], {"type": "object"}, "bad.yaml:").field == "bad.yaml"
    assert _message([], {"type": "object"}, "").field == "document"
    assert _message([1, "a"], {"type": "array", "items": {"type": "number"}}, "t_s").field == "t_s[1]"
    assert schema.dotted_path(("points", 0, "risks", 1, "risk")) == "points[0].risks[1].risk"
    assert schema.dotted_path(()) == ""


def test_violation_gives_path_value_and_allowed():
    assert schema.violation({"a": 1}, {"type": "object"}) is None
    found = schema.violation({"a": {"b": "x"}}, {"properties": {"a": {"properties": {"b": {"type": "number"}}}}})
    assert found == schema.Violation(("a", "b"), "x", "a finite number")


def test_the_least_deep_violation_is_reported():
    sub = {"type": "object", "properties": {"a": {"enum": [1]}, "b": {"type": "object", "properties": {
        "c": {"type": "number"}}}}}
    assert _message({"a": 2, "b": {"c": "x"}}, sub).field == "doc.a"


def test_load_schema_by_name_and_by_path(tmp_path):
    assert set(schema.schema_names()) >= {"params", "tyre", "risk_curves", "literature", "calibration",
                                          "scenario", "paper_statements", "sidetests", "uncertainty"}
    assert schema.load_schema("params")["title"] == "sidecrash parameter set"
    path = tmp_path / "own.yaml"
    path.write_text("type: number\n")
    assert schema.load_schema(path) == {"type": "number"}
    schema.validate(1, path, "doc")
    with pytest.raises(InputError) as info:
        schema.load_schema("nope")
    assert info.value.field == "schema" and "params" in info.value.allowed
    bad = tmp_path / "list.yaml"
    bad.write_text("- 1\n")
    with pytest.raises(InputError) as info:
        schema.load_schema(bad)
    assert "JSON schema" in info.value.allowed


def test_subschema_resolves_references():
    vehicle = schema.subschema("params", "vehicle")
    params = read_yaml_file(DATA / "params" / "sedan-2001.yaml", "params")
    schema.validate(params["vehicles"]["struck"], vehicle, "vehicles.struck")
    struck = {k: v for k, v in params["vehicles"]["struck"].items() if k != "mass_kg"}
    assert _message(struck, vehicle, "vehicles.struck").field == "vehicles.struck.mass_kg"
    with pytest.raises(KeyError):
        schema.subschema("params", "nope")


def test_defaults_and_fill_defaults():
    sub = {"type": "object", "properties": {
        "a": {"type": "number", "default": 1.0},
        "s": {"type": "object", "default": {}, "properties": {"b": {"type": "string", "default": "x"}}}}}
    assert schema.defaults(sub) == {"a": 1.0, "s": {"b": "x"}}
    given = {"s": {}, "a": 2.0}
    schema.fill_defaults(given, sub)
    assert given == {"a": 2.0, "s": {"b": "x"}}  # a given value is kept, a missing nested one filled
    first, second = schema.defaults(sub), schema.defaults(sub)
    first["s"]["b"] = "changed"
    assert second["s"]["b"] == "x"  # defaults are copies, not shared


def test_require_unique():
    schema.require_unique("names", ["a", "b"], "unique names")
    with pytest.raises(InputError) as info:
        schema.require_unique("names", ("a", "b", "a"), "unique names")
    assert (info.value.field, info.value.value, info.value.allowed) == ("names", ["a", "b", "a"], "unique names")


def test_finite_number():
    assert schema.finite_number("x", 2) == 2.0 and isinstance(schema.finite_number("x", np.int64(2)), float)
    assert schema.finite_number("x", np.float64(0.5), positive=True) == 0.5
    for value, positive, unit, allowed in [
        ("2", False, "", "a finite number"),
        (True, False, "", "a finite number"),
        (math.nan, True, "s", "a finite number > 0 [s]"),
        (0.0, True, "", "a number > 0"),
        (-1, True, "m/s", "a number > 0 [m/s]"),
        (None, False, "N", "a finite number [N]"),
    ]:
        with pytest.raises(InputError) as info:
            schema.finite_number("x", value, positive=positive, unit=unit)
        assert (info.value.field, info.value.allowed) == ("x", allowed)


# --------------------------------------------------------------------------------------------
# Every bundled data file against its schema
# --------------------------------------------------------------------------------------------

DATA_FILES = [
    *[(p, "params") for p in sorted((DATA / "params").glob("*.yaml"))],
    (DATA / "calibration" / "sedan-2001-prior.yaml", "params"),
    *[(p, "tyre") for p in sorted((DATA / "tyres").glob("*.yaml"))],
    (DATA / "risk_curves.yaml", "risk_curves"),
    (DATA / "literature_reference_points.yaml", "literature"),
    (DATA / "calibration" / "sedan-2001.yaml", "calibration"),
    (DATA / "paper_statements.yaml", "paper_statements"),
    (DATA / "sidetests" / "published.yaml", "sidetests"),
    *[(p, "uncertainty") for p in sorted((DATA / "uncertainty").glob("*.yaml"))],
    *[(p, "calibration_variants") for p in sorted((DATA / "calibration" / "variants").glob("*.yaml"))],
    *[(p, "scenario") for p in sorted((ROOT / "config" / "scenarios").glob("*.yaml"))],
]


def test_every_data_file_has_a_schema():
    listed = {p for p, _ in DATA_FILES}
    bundled = {p for p in DATA.rglob("*.yaml") if "schemas" not in p.parts}
    assert bundled <= listed


@pytest.mark.parametrize("path, name", DATA_FILES, ids=lambda x: x.name if isinstance(x, Path) else x)
def test_bundled_data_file_validates(path, name):
    schema.validate(read_yaml_file(path, name), name, f"{path.name}:")


def _set(doc, path, value):
    node = doc
    for part in path[:-1]:
        node = node[part]
    node[path[-1]] = value


@pytest.mark.parametrize("path, name, where, value, field", [
    (DATA / "params" / "sedan-2001.yaml", "params", ("vehicles", "struck", "mass_kg"), -1.0,
     "vehicles.struck.mass_kg"),
    (DATA / "params" / "sedan-2001.yaml", "params", ("vehicles", "striking", "zones", 2, "polygon_m"), [[0, 0]],
     "vehicles.striking.zones[2].polygon_m"),
    (DATA / "params" / "fmvss214-mdb.yaml", "params", ("vehicles", "striking", "colour"), "red",
     "vehicles.striking.colour"),
    (DATA / "params" / "iihs-side-mdb.yaml", "params", ("base",), "", "base"),
    (DATA / "calibration" / "sedan-2001-prior.yaml", "params", ("dummy", "parts", "head", "mass_kg"), 0,
     "dummy.parts.head.mass_kg"),
    (DATA / "tyres" / "chrono-passcar70.yaml", "tyre", ("lateral", "Fz_nom", "sM"), "big", "lateral.Fz_nom.sM"),
    (DATA / "risk_curves.yaml", "risk_curves", ("curves", 0, "form"), "weibull", "curves[0].form"),
    (DATA / "literature_reference_points.yaml", "literature", ("points", 0, "mark"), "box", "points[0].mark"),
    (DATA / "calibration" / "sedan-2001.yaml", "calibration", ("targets", 0, "stage"), "later",
     "targets[0].stage"),
    (DATA / "paper_statements.yaml", "paper_statements", ("statements", 0, "id"), 5, "statements[0].id"),
    (DATA / "sidetests" / "published.yaml", "sidetests", ("tests", "fmvss214-mdb", "quantities", "t_max_crush_accel_ms",
                                                          "low"), "x", "tests.fmvss214-mdb.quantities.t_max_crush_accel_ms.low"),
    (DATA / "uncertainty" / "sedan-2001.yaml", "uncertainty", ("inputs", 0, "distribution"), "cauchy",
     "inputs[0].distribution"),
    (ROOT / "config" / "scenarios" / "paper-example.yaml", "scenario", ("impact", "side"), "top", "impact.side"),
])
def test_broken_copy_is_refused_naming_the_field(path, name, where, value, field):
    doc = copy.deepcopy(read_yaml_file(path, name))
    _set(doc, where, value)
    error = _message(doc, name, f"{path.name}:")
    assert error.field == f"{path.name}: {field}"
    assert "\n" not in str(error)


def test_bundled_path_takes_a_name_or_a_file(tmp_path):
    (tmp_path / "one.yaml").write_text("{}\n", encoding="utf-8")
    (tmp_path / "two-prior.yaml").write_text("{}\n", encoding="utf-8")
    assert schema.bundled_path("one", tmp_path, "f", "a file") == tmp_path / "one.yaml"
    assert schema.bundled_path("two-prior", tmp_path, "f", "a file", listed=["one"]) == tmp_path / "two-prior.yaml"
    assert schema.bundled_path("elsewhere.yml", tmp_path, "f", "a file") == Path("elsewhere.yml")
    with pytest.raises(InputError) as info:
        schema.bundled_path("three", tmp_path, "f", "a file", listed=["one"])
    assert (info.value.field, info.value.value, info.value.allowed) == ("f", "three", "a file or one of: one")
    with pytest.raises(InputError) as info:
        schema.bundled_path("../one", tmp_path / "sub", "f", "a file")
    assert info.value.allowed == "a file or one of: "
