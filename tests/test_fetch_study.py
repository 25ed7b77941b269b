"""The study config's ``experiments.tests: [{nhtsa_test: N, format: ...}]`` entries.

Tests by number are read from the cache of :mod:`sidecrash.fetch` (here a pre-filled cache in
``tmp_path``, through ``$SIDECRASH_NHTSA_CACHE``), and fetched from a loopback server on
127.0.0.1 (``$SIDECRASH_NHTSA_BASE_URL``) when ``experiments.fetch`` is true.  The bundles are
SYNTHETIC (:mod:`nhtsa_synthetic`); nothing touches the internet.
"""
from __future__ import annotations

import copy
import re
from pathlib import Path

import jsonschema
import numpy as np
import pytest
import yaml

import nhtsa_synthetic as syn
from sidecrash import fetch
from sidecrash.study import experiments as study
from sidecrash.errors import InputError
from test_fetch import _closed_port, _serve, server  # noqa: F401 - the loopback server fixture

ROOT = Path(__file__).resolve().parent.parent
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
#: The paper's four NHTSA tests, the commented example of config/config.yaml.
PAPER_TESTS = [5146, 5151, 5156, 5161]


@pytest.fixture()
def cache(tmp_path, monkeypatch) -> Path:
    root = tmp_path / "SYNTHETIC_cache"
    monkeypatch.setenv(fetch.CACHE_ENV, str(root))
    monkeypatch.delenv(fetch.BASE_URL_ENV, raising=False)
    return root


def _config(tests, fetch_allowed=False) -> dict:
    cfg = copy.deepcopy(study.DEFAULT_EXPERIMENTS)
    cfg.update(tests=tests, fetch=fetch_allowed)
    return cfg


def test_default_is_no_fetching():
    assert study.DEFAULT_EXPERIMENTS["fetch"] is False


def test_cached_test_is_read_by_number(cache, tmp_path):
    syn.write_ev5(fetch.test_folder(syn.TEST_NO, "ev5"))
    syn.write_mme(fetch.test_folder(syn.TEST_NO, "iso"))
    tests = [{"nhtsa_test": syn.TEST_NO}, {"nhtsa_test": f"v{syn.TEST_NO}", "format": "iso"}]
    entries = study.check_experiments(_config(tests))
    assert [(e.kind, e.test_no, e.fmt) for e in entries] == \
        [("nhtsa_test", syn.TEST_NO, "ev5"), ("nhtsa_test", syn.TEST_NO, "iso")]
    assert entries[1].resolved == cache / "iso" / f"v{syn.TEST_NO}"
    assert study.experiment_input_files(_config(tests)) == [str(e.resolved) for e in entries]
    table = study.experiments_table(tests)
    assert list(table["status"]) == ["ok", "ok"]
    assert list(table["input_kind"]) == ["nhtsa_test", "nhtsa_test"]
    assert list(table["input_path"]) == [f"{syn.TEST_NO} (ev5)", f"{syn.TEST_NO} (iso)"]  # no machine paths
    # The same synthetic test in EV5 and ISO-MME gives the same metrics.
    for column in ("delta_v_B_kmh", "HIC36", "rib_deflection_mm", "P_joint_AIS3"):
        assert np.isfinite(table[column][0])
        assert table[column][1] == pytest.approx(table[column][0], rel=1e-12), column


def test_missing_test_without_fetch_names_the_entry(cache):
    with pytest.raises(InputError) as info:
        study.check_experiments(_config([{"nhtsa_test": 5146, "format": "uds"}]))
    message = str(info.value)
    assert message.startswith("experiments.tests[0].nhtsa_test: got 5146;")
    assert "sidecrash fetch nhtsa 5146 --format uds" in message
    assert "experiments.fetch: true" in message
    assert not cache.exists()


@pytest.mark.parametrize("entry, field, allowed", [
    ({"nhtsa_test": "51a6"}, "experiments.tests[0].nhtsa_test", "an NHTSA test number"),
    ({"nhtsa_test": 5146, "format": "pdf"}, "experiments.tests[0].format", "one of: ev5"),
    ({"nhtsa": "x", "format": "ev5"}, "experiments.tests[0].format", "only with nhtsa_test"),
    ({"nhtsa_test": 5146, "nhtsa": "x"}, "experiments.tests[0]", "exactly one of nhtsa"),
    ({"nhtsa_test": 5146, "options": {"seat": True}}, "experiments.tests[0].options.seat",
     "a seat code"),
])
def test_bad_entries(cache, entry, field, allowed):
    with pytest.raises(InputError) as info:
        study.check_experiments(_config([entry], fetch_allowed=True))
    assert info.value.field == field and allowed in info.value.allowed


def test_fetch_flag_must_be_boolean(cache):
    with pytest.raises(InputError, match="experiments.fetch"):
        study.check_experiments(_config([], fetch_allowed="yes"))


def test_missing_test_is_fetched_when_allowed(cache, server, tmp_path, monkeypatch):  # noqa: F811
    base, state = server
    monkeypatch.setenv(fetch.BASE_URL_ENV, base)
    _serve(state, syn.bundle(tmp_path, "iso"), fmt="iso")
    tests = [{"nhtsa_test": syn.TEST_NO, "format": "iso", "options": {"seat": "01"}}]
    assert study.experiment_input_files(_config(tests, True)) == []  # not fetched yet
    output = tmp_path / "results" / "experiments.parquet"
    frame = study.write_experiments(tests, output, fetch=True)
    assert output.is_file()
    assert list(frame["status"]) == ["ok"] and np.isfinite(frame["HIC36"][0])
    assert (cache / "iso" / f"v{syn.TEST_NO}" / f"{syn.TEST_NO}.mme").is_file()
    assert len(state.requests) == 1


def test_failed_fetch_stops_the_table_with_the_entry_named(cache, tmp_path, monkeypatch):
    monkeypatch.setenv(fetch.BASE_URL_ENV, f"http://127.0.0.1:{_closed_port()}")
    output = tmp_path / "results" / "experiments.parquet"
    with pytest.raises(InputError) as info:
        study.write_experiments([{"nhtsa_test": syn.TEST_NO}], output, fetch=True)
    assert str(info.value).startswith(f"experiments.tests[0].nhtsa_test: NHTSA test {syn.TEST_NO}")
    assert "a reachable server" in str(info.value)
    assert not output.exists()


def test_config_example_of_the_papers_four_tests(cache):
    """The commented example in config/config.yaml is valid once uncommented."""
    text = (ROOT / "config" / "config.yaml").read_text(encoding="utf-8")
    lines = [re.sub(r"^\s*#\s*", "", line).split("  #")[0]
             for line in text.splitlines() if re.match(r"^\s*#\s+- \{nhtsa_test:", line)]
    tests = yaml.safe_load("\n".join(lines))
    assert [t["nhtsa_test"] for t in tests] == PAPER_TESTS
    config = yaml.safe_load(text)
    config["experiments"]["tests"] = tests
    schema = yaml.safe_load(SCHEMA.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator(schema).validate(config)
    with pytest.raises(InputError, match=r"experiments\.tests\[0\]\.nhtsa_test: got 5146"):
        study.check_experiments(config["experiments"])  # fetch: false and an empty cache
    config["experiments"]["fetch"] = True
    entries = study.check_experiments(config["experiments"])
    assert [(e.test_no, e.fmt) for e in entries] == [(n, "ev5") for n in PAPER_TESTS]
    assert all(e.options == {"crush": "test"} for e in entries)
