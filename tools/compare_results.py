"""Compare two results folders table by table (run by hand: is a refactoring a pure move?).

    .venv/bin/python tools/compare_results.py OLD_RESULTS NEW_RESULTS

Every CSV, Markdown and JSON file must be byte-identical, except the git commit and dirty flag
of a provenance JSON record.  A Parquet file must hold the same
table (schema and values, compared with pyarrow) and the same file-level metadata except the
provenance record (``sidecrash.*`` keys: the git commit and the dirty flag name the code that
wrote the file, so they differ after any commit).  Logs, checksum side files and the Snakemake
bookkeeping are skipped.  Prints one line per file that differs and a count; exits 1 when any
file differs or is missing on one side.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

import pyarrow.parquet as pq

#: Parts of a path that are not results (logs, checksums of chunk files).
SKIPPED_PARTS = ("logs",)
SKIPPED_SUFFIXES = (".sha256", ".log")

#: Prefix of the provenance keys in a Parquet file's metadata.
PROVENANCE_PREFIX = b"sidecrash."

#: Keys of a provenance JSON record that name the code's git state, not the results.
GIT_KEYS = ("git_commit", "git_dirty")


def _files(root: Path) -> set[Path]:
    return {p.relative_to(root) for p in root.rglob("*") if p.is_file()
            and not any(part in SKIPPED_PARTS for part in p.relative_to(root).parts)
            and p.suffix not in SKIPPED_SUFFIXES}


def _parquet_problem(old: Path, new: Path) -> str | None:
    a, b = pq.read_table(old), pq.read_table(new)
    if a.schema.remove_metadata() != b.schema.remove_metadata():
        return "schema differs"
    if not a.equals(b):
        return "values differ"
    meta_a = {k: v for k, v in (a.schema.metadata or {}).items() if not k.startswith(PROVENANCE_PREFIX)}
    meta_b = {k: v for k, v in (b.schema.metadata or {}).items() if not k.startswith(PROVENANCE_PREFIX)}
    return None if meta_a == meta_b else "metadata differs"


def _without_git(path: Path) -> object:
    data = json.loads(path.read_text(encoding="utf-8"))
    if isinstance(data, dict):
        for key in GIT_KEYS:
            data.pop(key, None)
    return data


def compare(old_root: Path, new_root: Path) -> list[str]:
    """Lines naming each file that differs between the two folders (empty when none does)."""
    old_files, new_files = _files(old_root), _files(new_root)
    problems = [f"{p}: only in {old_root}" for p in sorted(old_files - new_files)]
    problems += [f"{p}: only in {new_root}" for p in sorted(new_files - old_files)]
    for rel in sorted(old_files & new_files):
        old, new = old_root / rel, new_root / rel
        if rel.suffix == ".parquet":
            problem = _parquet_problem(old, new)
        elif old.read_bytes() == new.read_bytes():
            problem = None
        elif rel.suffix == ".json" and _without_git(old) == _without_git(new):
            problem = None
        else:
            problem = "bytes differ"
        if problem:
            problems.append(f"{rel}: {problem}")
    return problems


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        return 2
    old_root, new_root = Path(argv[0]), Path(argv[1])
    problems = compare(old_root, new_root)
    for line in problems:
        print(line)
    print(f"{len(_files(old_root) | _files(new_root))} files compared, {len(problems)} differ")
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
