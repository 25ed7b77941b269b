"""The one kind of bad-input error (sidecrash.errors): field, value, allowed; bounded length."""
from __future__ import annotations

import pytest

from sidecrash.errors import MAX_VALUE_CHARS, InputError, excerpt, one_line_errors


def test_message_names_field_value_and_allowed():
    exc = InputError("struck.mass_kg", -3, "a number >= 500")
    assert str(exc) == "struck.mass_kg: got -3; allowed: a number >= 500"
    assert (exc.field, exc.value, exc.allowed) == ("struck.mass_kg", -3, "a number >= 500")


def test_a_huge_or_deep_value_gives_a_short_one_line_message():
    deep: list = []
    for _ in range(10_000):
        deep = [deep]
    for value in ("x" * 10**6, deep, {i: i for i in range(10**5)}, "line\nbreak"):
        text = str(InputError("f", value, "something"))
        assert "\n" not in text and len(text) < 3 * MAX_VALUE_CHARS + 200
    assert len(excerpt("y" * 10**6)) <= MAX_VALUE_CHARS + 40


def test_one_line_errors_exits_with_the_message_and_no_traceback():
    with pytest.raises(SystemExit) as info, one_line_errors("gather_simulations"):
        raise InputError("chunk", "chunk_0003.parquet", "a chunk table")
    assert str(info.value) == "sidecrash gather_simulations: error: chunk: got 'chunk_0003.parquet'; allowed: a chunk table"
