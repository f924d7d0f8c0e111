"""Strict reading of the small numeric CSV files hmv_gym takes from users.

Engine maps and drive cycles come from test cells, regulations and other
tools, so the reader accepts what those produce (a UTF-8 byte order mark,
Windows line ends, ``#`` comment lines, blank lines) and refuses everything
else with a ``ValueError`` that names the file, the line and the problem.
"""

from __future__ import annotations

import csv
import hashlib
import io
import math
import os
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path

import numpy as np

MAX_CSV_BYTES = 64 * 1024 * 1024
"""Largest CSV accepted (64 MiB, about 3 million 1 Hz rows: 35 days of driving)."""

PARSED_CACHE_FILES = 32
PARSED_CACHE_MAX_BYTES = 1024 * 1024
"""Files up to 1 MiB (every shipped cycle and engine map: 70 kB at most) are parsed once per content and kept, the
last 32 of them (the first kept, the first dropped; the shipped files' arrays take under 1 MB): each env, batch and
whole-drive call reads its cycles and engine map again, and parsing them took a third of a call driving the seven
standard cycles (``hmv_gym.protocol.evaluation.passive_drives``: 120 ms; 79 ms with the cache and the engine map's grid
built by numpy)."""

_PARSED: OrderedDict[tuple[bytes, str, str], tuple[dict[str, np.ndarray], np.ndarray]] = OrderedDict()


@dataclass(frozen=True)
class Table:
    """Columns of a numeric CSV file, with the line number of every row."""

    path: str
    columns: dict[str, np.ndarray]
    line_numbers: np.ndarray

    def __len__(self) -> int:
        """Number of data rows."""
        return int(self.line_numbers.shape[0])


def read_header(path: str | os.PathLike[str]) -> list[str]:
    """The column names of a CSV file (stripped, lower-cased; comment and blank lines skipped); [] if unreadable.

    Lets a loader name unknown columns before the cells are parsed (a text column would otherwise fail
    first, as a cell that is not a number).
    """
    try:
        with open(path, encoding="utf-8-sig", newline="") as fh:
            for row in csv.reader(fh):
                if row and not row[0].lstrip().startswith("#") and any(c.strip() for c in row):
                    return [c.strip().lower() for c in row]
    except (OSError, UnicodeDecodeError, csv.Error):
        return []
    return []


def read_numeric_csv(path: str | os.PathLike[str], *, what: str = "CSV file") -> Table:
    """Read a CSV file with a header row and numeric cells.

    Column names are stripped and lower-cased. Every cell must parse as a
    finite float; the checks of meaning (monotonic time, ranges) belong to
    the caller, which gets the line numbers to report them. The arrays are
    read-only: a file's content is parsed once and its arrays shared by every
    later read of the same bytes (files up to :data:`PARSED_CACHE_MAX_BYTES`).
    """
    p = Path(path)
    name = str(p)
    if not p.is_file():
        raise ValueError(f"{what} {name!r}: no such file")
    size = p.stat().st_size
    if size > MAX_CSV_BYTES:
        raise ValueError(f"{what} {name!r}: {size} bytes, larger than the limit of {MAX_CSV_BYTES} bytes")
    raw = p.read_bytes()
    key = (hashlib.blake2b(raw, digest_size=16).digest(), name, what)  # the content, not the file's time stamp
    hit = _PARSED.get(key)
    if hit is not None:
        columns, lines = hit
        return Table(path=name, columns=dict(columns), line_numbers=lines)
    table = _parse(raw, name, what)
    for arr in (*table.columns.values(), table.line_numbers):
        arr.setflags(write=False)
    if len(raw) <= PARSED_CACHE_MAX_BYTES:
        _PARSED[key] = (dict(table.columns), table.line_numbers)
        while len(_PARSED) > PARSED_CACHE_FILES:
            _PARSED.popitem(last=False)
    return table


def _parse(raw: bytes, name: str, what: str) -> Table:
    """The cells of the CSV text ``raw`` (the file ``name``) as a :class:`Table`; see :func:`read_numeric_csv`."""
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ValueError(f"{what} {name!r}: not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    if "\x00" in text:
        raise ValueError(f"{what} {name!r}: contains NUL bytes; expected a text CSV file")

    header: list[str] | None = None
    rows: list[list[float]] = []
    lines: list[int] = []
    reader = csv.reader(io.StringIO(text, newline=""))
    for row in reader:
        line = reader.line_num
        if not row or all(not cell.strip() for cell in row):
            continue
        if row[0].lstrip().startswith("#"):
            continue
        if header is None:
            header = [cell.strip().lower() for cell in row]
            dupes = {h for h in header if header.count(h) > 1}
            if dupes or "" in header:
                raise ValueError(f"{what} {name!r} line {line}: bad header {row!r} (empty or repeated column names)")
            continue
        if len(row) != len(header):
            raise ValueError(
                f"{what} {name!r} line {line}: {len(row)} cells, expected {len(header)} ({','.join(header)})"
            )
        values = []
        for col, cell in zip(header, row, strict=True):
            try:
                v = float(cell)
            except ValueError:
                raise ValueError(f"{what} {name!r} line {line}: {col} = {cell.strip()!r} is not a number") from None
            if not math.isfinite(v):
                raise ValueError(f"{what} {name!r} line {line}: {col} = {cell.strip()!r}, expected a finite number")
            values.append(v)
        rows.append(values)
        lines.append(line)
    if header is None:
        raise ValueError(f"{what} {name!r}: empty file, expected a header row and data rows")
    if not rows:
        raise ValueError(f"{what} {name!r}: header {','.join(header)} but no data rows")
    data = np.asarray(rows, dtype=np.float64)
    columns = {h: data[:, k].copy() for k, h in enumerate(header)}
    return Table(path=name, columns=columns, line_numbers=np.asarray(lines, dtype=np.int64))


def require_columns(table: Table, required: tuple[str, ...], *, what: str) -> None:
    """Raise naming the file and the missing columns unless all of ``required`` are present."""
    missing = [c for c in required if c not in table.columns]
    if missing:
        raise ValueError(
            f"{what} {table.path!r}: missing column(s) {', '.join(missing)}; "
            f"found {', '.join(table.columns)}, expected {', '.join(required)}"
        )
