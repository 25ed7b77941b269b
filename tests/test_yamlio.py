"""The one YAML reader (sidecrash.yamlio): YAML 1.2 floats, one document, refusals named.

The hostile inputs (alias bombs, deep nesting, binary files, fuzzing) are in
tests/test_hardening.py and tests/test_fuzz.py; these are the rules a parameter file relies on.
"""
from __future__ import annotations

import pytest

from sidecrash import yamlio
from sidecrash.errors import InputError


@pytest.mark.parametrize("text, value", [("1e-4", 1e-4), ("2.0e6", 2.0e6), ("-3E2", -300.0), ("2.0e+6", 2.0e6),
                                         (".5", 0.5), ("7", 7), (".inf", float("inf"))])
def test_scientific_notation_is_a_number_as_in_yaml_1_2(text, value):
    parsed = yamlio.load_text(f"x: {text}\n", "t")["x"]
    assert parsed == value and not isinstance(parsed, str)


def test_quoted_numbers_stay_text():
    assert yamlio.load_text('x: "1e-4"\n', "t") == {"x": "1e-4"}


def test_a_key_given_twice_is_refused_with_its_line():
    with pytest.raises(InputError) as info:
        yamlio.load_text("a: 1\nb: 2\na: 3\n", "cfg.yaml")
    assert "cfg.yaml" in info.value.field and ":3" in info.value.field


def test_two_documents_are_refused():
    with pytest.raises(InputError) as info:
        yamlio.load_text("a: 1\n---\nb: 2\n", "two.yaml")
    assert "two.yaml" in str(info.value)


def test_an_empty_file_is_refused_not_read_as_defaults(tmp_path):
    path = tmp_path / "empty.yaml"
    path.write_text("# only a comment\n", encoding="utf-8")
    with pytest.raises(InputError) as info:
        yamlio.read_yaml_file(path, "params")
    assert "empty.yaml" in str(info.value) and "{}" in info.value.allowed


def test_a_file_is_read_with_a_byte_order_mark(tmp_path):
    path = tmp_path / "bom.yaml"
    path.write_bytes("\ufeffmass_kg: 1532\n".encode("utf-8"))
    assert yamlio.read_yaml_file(path, "params") == {"mass_kg": 1532}
