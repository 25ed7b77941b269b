"""Atomic output: every file is written to a temporary sibling and renamed into place.

A reader (or a restarted Snakemake run) therefore sees either the old file or the complete new
one, never a partial file.
"""
from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any


def _current_umask() -> int:
    """The process umask [-] (read by setting it and setting it back)."""
    mask = os.umask(0)
    os.umask(mask)
    return mask


#: The process umask, read once at import (os.umask can only be read by setting it).
_UMASK = _current_umask()

__all__ = [
    "atomic_write",
    "atomic_write_text",
    "atomic_write_json",
    "atomic_write_parquet",
    "atomic_write_csv",
]


def atomic_write(path: str | os.PathLike, writer: Callable[[Path], None]) -> Path:
    """Call ``writer(tmp_path)`` and rename the temporary file to ``path``.

    The temporary file lives in the destination folder (same file system, so the rename is
    atomic) and is removed if ``writer`` raises.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        writer(tmp_path)
        # mkstemp creates the file readable by its owner only; give it the usual permissions.
        os.chmod(tmp_path, 0o666 & ~_UMASK)
        os.replace(tmp_path, path)
    except BaseException:
        tmp_path.unlink(missing_ok=True)
        raise
    return path


def atomic_write_text(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` (UTF-8, ``\\n`` line ends) atomically."""
    return atomic_write(path, lambda p: p.write_text(text, encoding="utf-8", newline="\n"))


def atomic_write_json(path: str | os.PathLike, data: Mapping[str, Any]) -> Path:
    """Write ``data`` as indented, key-sorted JSON atomically (byte-stable for equal data)."""
    text = json.dumps(data, indent=2, sort_keys=True, allow_nan=True) + "\n"
    return atomic_write_text(path, text)


def atomic_write_parquet(path: str | os.PathLike, frame, metadata: Mapping[str, str] | None = None,
                         row_group_size: int | None = None) -> Path:
    """Write a pandas DataFrame to Parquet atomically, without the pandas index.

    Compression and writer settings are fixed so that equal frames give equal bytes.
    ``metadata`` (str keys and values, e.g. :func:`sidecrash.provenance.parquet_metadata`)
    becomes the file's key-value metadata; it must hold no time stamps to keep that property.
    ``row_group_size`` (rows; None: pyarrow's default) lets a reader that filters on a column
    read only the row groups it needs.
    """
    def _write(p: Path) -> None:
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.Table.from_pandas(frame, preserve_index=False)
        # Drop the pandas metadata blob: it embeds library versions, not data.
        table = table.replace_schema_metadata(dict(sorted(metadata.items())) if metadata else None)
        pq.write_table(table, p, compression="zstd", write_statistics=True, row_group_size=row_group_size)

    return atomic_write(path, _write)


def atomic_write_csv(path: str | os.PathLike, frame, float_format: str = "%.10g") -> Path:
    """Write a pandas DataFrame to CSV atomically, without the index."""
    return atomic_write(
        path, lambda p: frame.to_csv(p, index=False, float_format=float_format, lineterminator="\n")
    )
