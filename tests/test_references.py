"""References by key: every ``docs/references.md, key X`` cited in the package, the configs and
the docs names an entry of docs/references.md, and every entry's key is unique."""
from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
REFERENCES = ROOT / "docs" / "references.md"

#: A citation: "references.md" then, within a few words, "key X" or "keys X, Y" (backquotes allowed).
CITATION = re.compile(r"references\.md\W{1,12}(?:\w+\W+){0,3}?keys?\W{1,4}((?:`{0,2}[A-Z][A-Za-z0-9-]*`{0,2}(?:,\s*|\s+and\s+)?)+)")

#: Folders and files that may cite.
CITING = ("sidecrash", "config", "workflow", "docs", "README.md")


def _entries() -> list[str]:
    return [line.split("|")[1].strip() for line in REFERENCES.read_text(encoding="utf-8").splitlines()
            if re.match(r"^\| [A-Za-z]", line) and not line.startswith("| key")]


def _citations() -> set[tuple[str, str]]:
    found = set()
    for name in CITING:
        root = ROOT / name
        paths = [root] if root.is_file() else [p for p in root.rglob("*") if p.suffix in {".py", ".yaml", ".md", ".smk", ".rst"}]
        for path in paths:
            text = " ".join(path.read_text(encoding="utf-8").split())  # citations wrap over lines and comment marks
            text = text.replace(" # ", " ")
            for match in CITATION.finditer(text):
                for key in re.findall(r"[A-Z][A-Za-z0-9-]*", match.group(1)):
                    found.add((str(path.relative_to(ROOT)), key))
    return found


def test_reference_keys_are_unique():
    keys = _entries()
    assert keys and len(keys) == len(set(keys)), sorted(k for k in keys if keys.count(k) > 1)


def test_every_cited_key_is_a_reference():
    keys = set(_entries())
    citations = _citations()
    assert len(citations) >= 10  # the parameter sets, scenarios, curves and readers cite by key
    missing = sorted((path, key) for path, key in citations if key not in keys)
    assert not missing, missing


def _resolves(dotted: str) -> bool:
    import importlib

    parts = dotted.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        try:
            for name in parts[i:]:
                obj = getattr(obj, name)
        except AttributeError:
            return False
        return True
    return False


def test_every_sidecrash_name_in_the_docs_exists():
    """A module, function or constant the README and docs name in backquotes (``sidecrash.x.y``)
    is there: a move that forgets the docs fails here."""
    named = {(str(path.relative_to(ROOT)), name)
             for path in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
             for name in re.findall(r"`(sidecrash(?:\.\w+)+)", path.read_text(encoding="utf-8"))}
    assert len(named) >= 10  # the regex finds the names (19 when written)
    assert sorted((path, name) for path, name in named if not _resolves(name)) == []
