"""``check-config`` sees the configs that would crash Snakemake or exhaust memory, and no file
read is unbounded (issue "Hardening II", item 5).

* every key of the config schema has a range (numbers both bounds, texts a length, lists a
  length), checked on the schema itself;
* NaN or 1e308 ``cluster.scenario_cpu_s``, ``uncertainty.sensitivity.n_base: 1e9``,
  ``study.chunk_size: 1e23``, a 256-character or newline-bearing ``output.name``, and configs of
  keys each in range whose derived sizes (jobs, memory) are too large are one error naming the
  key, before any grid is built (sidecrash.study.budget);
* ``--coefficients /dev/zero`` (an endless file) is refused after reading at most the cap.
"""
from __future__ import annotations

import resource
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml

from sidecrash import studyconfig
from sidecrash.errors import InputError
from sidecrash.schema import load_schema
from sidecrash.study import budget, preflight

ROOT = Path(__file__).resolve().parents[1]
SIDECRASH = str(Path(sys.executable).parent / "sidecrash")

#: Memory a child process may map while reading an endless file [bytes] (the cap is 2 MB).
CHILD_MEMORY_BYTES = 2 * 1024**3


def _nodes(node: Any, where: str, root: dict) -> Iterator[tuple[str, dict]]:
    """Every schema node of a config key (refs followed once), with its dotted place."""
    if not isinstance(node, dict):
        return
    if "$ref" in node:
        target = root["$defs"][node["$ref"].split("/")[-1]]
        node = {**target, **{k: v for k, v in node.items() if k != "$ref"}}
    yield where, node
    for key, child in (node.get("properties") or {}).items():
        yield from _nodes(child, f"{where}.{key}" if where else key, root)
    if isinstance(node.get("items"), dict):
        yield from _nodes(node["items"], f"{where}[]", root)
    for option in node.get("oneOf", []):
        yield from _nodes(option, f"{where}|", root)


def _kinds(node: dict) -> set[str]:
    kind = node.get("type", [])
    return set(kind if isinstance(kind, list) else [kind])


def test_every_config_key_has_a_range():
    root = load_schema(studyconfig.SCHEMA_PATH)
    unbounded = []
    for where, node in _nodes(root, "", root):
        if "scenario_overrides" in where or "enum" in node or "const" in node or "not" in node and not _kinds(node):
            continue  # scenario values: ranged by sidecrash.limits when the model is built
        kinds = _kinds(node)
        if kinds & {"number", "integer"}:
            if not ({"minimum", "exclusiveMinimum"} & set(node) and {"maximum", "exclusiveMaximum"} & set(node)):
                unbounded.append(f"{where}: number without both bounds")
        if "string" in kinds and "maxLength" not in node:
            unbounded.append(f"{where}: text without maxLength")
        if "array" in kinds and "maxItems" not in node:
            unbounded.append(f"{where}: list without maxItems")
    assert not unbounded, unbounded


def _config(tmp_path: Path, overrides: dict) -> dict:
    path = tmp_path / "override.yaml"
    path.write_text(yaml.safe_dump(overrides), encoding="utf-8")
    return studyconfig.load_study_config([ROOT / "config" / "ci.yaml", path])


@pytest.mark.parametrize("overrides, field", [
    ({"cluster": {"scenario_cpu_s": float("nan")}}, "cluster.scenario_cpu_s"),
    ({"cluster": {"scenario_cpu_s": 1e308}}, "cluster.scenario_cpu_s"),
    ({"uncertainty": {"sensitivity": {"n_base": 1e9}}}, "uncertainty.sensitivity.n_base"),
    ({"study": {"chunk_size": 1e23}}, "study.chunk_size"),
    ({"output": {"name": "a" * 256}}, "output.name"),
    ({"output": {"name": "study\n"}}, "output.name"),
    ({"validation": {"params": "sedan.yaml\n"}}, "validation.params"),
    ({"study": {"offset_m": [float("inf")]}}, "study.offset_m"),
    ({"uncertainty": {"sensitivity": {"nested_n_base": [1000]}}}, "uncertainty.sensitivity.nested_n_base"),
    ({"uncertainty": {"sensitivity": {"replicates": 3}}}, "uncertainty.sensitivity.replicates"),  # 8 / 3
    ({"uncertainty": {"sensitivity": {"replicates": 2.5}}}, "uncertainty.sensitivity.replicates"),
    # each key in range, the derived sizes not:
    ({"study": {"chunk_size": 1, "striking_mass_kg": {"min": 1000.0, "max": 3500.0, "step": 1.0}}},
     "study.chunk_size"),  # 30 012 jobs
    ({"uncertainty": {"chunk_size": 1, "sensitivity": {"n_base": 2048}}}, "uncertainty.chunk_size"),  # 53 264 jobs (24 inputs)
    ({"uncertainty": {"sensitivity": {"n_base": 65536}}}, "uncertainty.sensitivity.n_base"),  # 1 703 952 rows
    ({"study": {"chunk_size": 20000, "timeseries": True,
                "striking_mass_kg": {"min": 1000.0, "max": 3500.0, "step": 1.0}}}, "study.chunk_size"),  # 20 GB
    ({"study": {"chunk_size": 20000, "striking_mass_kg": {"min": 1000.0, "max": 3500.0, "step": 1.0}},
      "cluster": {"scenario_cpu_s": 100.0}}, "study.chunk_size"),  # 46 days of wall time per job
    ({"uncertainty": {"chunk_size": 5000, "sensitivity": {"n_base": 2048}},
      "cluster": {"scenario_cpu_s": 100.0}}, "uncertainty.chunk_size"),  # 11.6 days per uncertainty job
], ids=["cpu-nan", "cpu-1e308", "n_base-1e9", "chunk-1e23", "name-256", "name-newline", "path-newline",
        "offset-inf", "nested-above-n_base", "replicates-not-dividing", "replicates-fraction", "too-many-chunks", "too-many-uncertainty-chunks", "too-large-design", "chunk-memory",
        "chunk-runtime", "uncertainty-chunk-runtime"])
def test_check_config_refuses_resource_traps_by_name(tmp_path, overrides, field):
    with pytest.raises(InputError) as info:
        preflight.check_config(_config(tmp_path, overrides))
    assert info.value.field.startswith(field), str(info.value)


def test_budget_of_the_shipped_configs_is_within_the_limits():
    for name, chunks in (("ci.yaml", 4), ("config.yaml", None)):
        config = studyconfig.load_study_config([ROOT / "config" / name])
        found = budget.check_budget(config)
        assert found.jobs <= budget.MAX_JOBS and found.chunk_memory_mb <= budget.MAX_JOB_MEMORY_MB
        if chunks is not None:  # 12 points in chunks of 3 (the CI grid), no energy filter drops one
            assert found.grid_points == 12 and found.chunks == chunks
        assert found.chunk_runtime_min == budget.runtime_min(
            config["cluster"]["scenario_cpu_s"] * min(config["study"]["chunk_size"], found.grid_points))


def _limit_memory():  # pragma: no cover - runs in the child
    resource.setrlimit(resource.RLIMIT_AS, (CHILD_MEMORY_BYTES, CHILD_MEMORY_BYTES))


@pytest.mark.parametrize("argv", [
    ["risk", "--coefficients", "/dev/zero", "--esi", "100"],
    ["check-config", "/dev/zero"],
], ids=["coefficients", "configfile"])
def test_an_endless_file_is_refused(argv):
    # /dev/zero never ends: refused (as a special file, sidecrash.filecheck) before it is read, in
    # bounded memory and time.
    proc = subprocess.run([SIDECRASH, *argv], capture_output=True, text=True, timeout=120, preexec_fn=_limit_memory)
    assert proc.returncode == 2, proc.stderr[-2000:]
    assert "Traceback" not in proc.stderr
    assert "/dev/zero" in proc.stderr and "special files are refused" in proc.stderr, proc.stderr


@pytest.mark.parametrize("flag", ["coefficients", "configfile"])
def test_a_file_over_the_cap_is_refused_after_the_cap(flag, tmp_path):
    from sidecrash.yamlio import MAX_FILE_BYTES

    big = tmp_path / ("big.csv" if flag == "coefficients" else "big.yaml")
    with big.open("wb") as handle:  # a sparse regular file one byte over the cap
        handle.truncate(MAX_FILE_BYTES + 1)
    argv = (["risk", "--coefficients", str(big), "--esi", "100"] if flag == "coefficients"
            else ["check-config", str(big)])
    proc = subprocess.run([SIDECRASH, *argv], capture_output=True, text=True, timeout=120, preexec_fn=_limit_memory)
    assert proc.returncode == 2, proc.stderr[-2000:]
    assert "Traceback" not in proc.stderr
    assert str(big) in proc.stderr and f"at most {MAX_FILE_BYTES} bytes" in proc.stderr, proc.stderr


def test_crash_test_files_are_read_up_to_a_cap(tmp_path):
    from sidecrash.crashtest import ev5, isomme
    from sidecrash.crashtest.model import MAX_TEST_FILE_BYTES

    with pytest.raises(InputError, match=f"at most {MAX_TEST_FILE_BYTES} bytes"):
        ev5.read_ascii(Path("/dev/zero"), "an EV5 file")  # endless: refused after the cap
    big = tmp_path / "T1.mme"
    with big.open("wb") as handle:  # a sparse file one byte over the cap, in the ISO-MME layout
        handle.truncate(MAX_TEST_FILE_BYTES + 1)
    (tmp_path / "Channel").mkdir()
    (tmp_path / "Channel" / "T1.chn").write_text("Number of channels :1\n", encoding="utf-8")
    with pytest.raises(InputError, match=f"at most {MAX_TEST_FILE_BYTES} bytes"):
        isomme.read_mme(big)


def test_the_uncertainty_jobs_ask_for_more_than_they_were_measured_to_use():
    # Measured 2026-12-25 on the default config (/usr/bin/time): the design, written a row group
    # at a time, 578 MB; a chunk job of 1620 rows 690 MB.
    config = studyconfig.load_study_config([ROOT / "config" / "config.yaml"])
    found = budget.check_budget(config)
    assert found.uncertainty_rows == 2048 * (25 + 2) + 48 * 102
    assert found.table_memory_mb > 578
    assert found.uncertainty_chunk_memory_mb == budget.uncertainty_chunk_memory_mb(config["uncertainty"]["chunk_size"])
    assert found.uncertainty_chunk_memory_mb > 690
