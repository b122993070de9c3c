"""A sweep's table: rows in grid order, one column per input and scalar result, written atomically."""

from __future__ import annotations

import csv
import io
import os
from pathlib import Path
from typing import Any

from softjump import jsonio
from softjump.validation import InputError

SUFFIXES = (".parquet", ".csv")


def columns(rows: list[dict[str, Any]]) -> list[str]:
    """`index`, the inputs, the results in first-seen order (rows in index order), `error`."""
    names: dict[str, None] = {}
    for row in rows:
        names.update(dict.fromkeys(k for k in row if k != "error"))
    return [*names, "error"]


def normalized(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Rows sorted by index, each with every column (None where a run has no value)."""
    names = columns(rows)
    return [{k: row.get(k) for k in names} for row in sorted(rows, key=lambda r: r["index"])]


def check_out(path: str | os.PathLike) -> Path:
    """An output path the sweep can write (checked before any run): .parquet or .csv, its folder
    existing and writable, not a directory."""
    target = Path(path)
    if target.suffix not in SUFFIXES:
        raise InputError(f"--out {str(path)!r} must end in .parquet or .csv")
    if target.is_dir():
        raise InputError(f"--out {str(path)!r} is a directory")
    folder = target.parent
    if not folder.is_dir():
        raise InputError(f"--out {str(path)!r}: folder {str(folder)!r} does not exist")
    if not os.access(folder, os.W_OK | os.X_OK) or (
        target.exists() and not os.access(target, os.W_OK)
    ):
        raise InputError(f"--out {str(path)!r} cannot be written (permission denied)")
    return target


def csv_text(rows: list[dict[str, Any]]) -> str:
    """The rows as CSV (floats as Python repr: they read back exactly; None as empty)."""
    rows = normalized(rows)
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=columns(rows), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return buffer.getvalue()


def arrow_table(rows: list[dict[str, Any]]):
    """The rows as a pyarrow.Table (columns in `columns` order)."""
    import pyarrow as pa

    rows = normalized(rows)
    names = columns(rows)
    arrays = {k: [row[k] for row in rows] for k in names}
    return pa.table({k: pa.array(v) for k, v in arrays.items()})


def write(rows: list[dict[str, Any]], path: str | os.PathLike) -> Path:
    """Write the table to `path` (.parquet via pyarrow, or .csv): a temporary file beside it,
    renamed onto it when complete; nothing is left at `path` if writing fails."""
    target = Path(path)
    if target.suffix == ".parquet":
        try:
            import pyarrow.parquet as pq
        except ImportError:
            raise InputError(
                "--out .parquet needs pyarrow: pip install 'softjump[sweep]' (or use .csv)"
            ) from None
        table = arrow_table(rows)
        with jsonio.atomic_path(target) as tmp:
            pq.write_table(table, tmp)
    else:
        jsonio.write_text_atomic(target, csv_text(rows))
    return target


def read(path: str | os.PathLike) -> list[dict[str, Any]]:
    """A written table back as rows (parquet or csv; csv values stay strings)."""
    target = Path(path)
    if target.suffix == ".parquet":
        import pyarrow.parquet as pq

        return pq.read_table(target).to_pylist()
    with open(target, newline="") as f:
        return list(csv.DictReader(f))
