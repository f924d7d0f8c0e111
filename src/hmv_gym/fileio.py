"""Writing files so that none is ever left half-written: the one way hmv_gym writes a text file."""

from __future__ import annotations

import contextlib
import json
import os
import sys
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

IN_FLIGHT: set[Path] = set()
"""The temporary files :func:`write_atomic` is writing now (the CLI removes them if it is interrupted)."""


@contextlib.contextmanager
def atomic_path(path: Path, suffix: str = ".tmp") -> Iterator[Path]:
    """The temporary file to write ``path`` through; put in its place when the block ends without error.

    A failed write (a folder in the way, no permission, a full disk) removes the temporary file and
    raises an ``OSError`` naming ``path``, not the temporary file; an interrupted one is removed by the
    CLI (:data:`IN_FLIGHT`). ``suffix``: the temporary file's (``.tmp.png`` for matplotlib, which reads it).
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}{suffix}")
    IN_FLIGHT.add(tmp)
    try:
        yield tmp
        tmp.replace(path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise OSError(f"{path}: could not write it ({exc.strerror or exc})") from None
    finally:
        IN_FLIGHT.discard(tmp)


def write_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file (:func:`atomic_path`), so none is ever half-written."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


def _check_folder(folder: Path, what: str, given: Path) -> None:
    """Raise unless ``folder``, or the nearest of its parents that exists, is a folder this process may write in."""
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise ValueError(f"{what} {str(given)!r}: {str(folder)!r} is a file, not a folder")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise ValueError(f"{what} {str(given)!r}: no permission to write in {str(folder)!r}")


def check_writable(path: str | os.PathLike[str], what: str) -> Path:
    """``path`` as a file the run can write at its end, checked now: not a folder, in a folder it may write.

    ``what`` names the path as the user gave it (``--json``). A missing folder is fine if it can be
    made (:func:`write_atomic` makes it). Raises ``ValueError`` naming ``what``, the path and the reason.
    """
    p = Path(path)
    if p.is_dir():
        raise ValueError(f"{what} {str(p)!r}: is a folder, expected a file path")
    if p.exists() and not os.access(p, os.W_OK):
        raise ValueError(f"{what} {str(p)!r}: no permission to write it")
    _check_folder(p.parent, what, p)
    return p


def check_writable_dir(path: str | os.PathLike[str], what: str) -> Path:
    """``path`` as a folder the run can write files into at its end, checked now (see :func:`check_writable`)."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise ValueError(f"{what} {str(p)!r}: is a file, expected a folder")
    _check_folder(p, what, p)
    return p


def read_cache(path: Path, keys: Sequence[str]) -> dict[str, Any] | None:
    """A cache entry: the JSON object in ``path`` if it is whole and has ``keys``, else None (recompute it).

    A damaged entry (truncated, empty, not JSON, not an object, or a key missing) is reported on stderr
    with its path and what is wrong, and removed, so that the result computed in its place replaces it.
    """
    if not path.is_file():
        return None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        missing = [k for k in keys if k not in data] if isinstance(data, dict) else []
        why = "not a JSON object" if not isinstance(data, dict) else f"missing {', '.join(missing)}" if missing else ""
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        why = "empty" if path.stat().st_size == 0 else f"not whole JSON ({exc})"
    if not why:
        return data
    print(f"hmv-gym: cache entry {path} is damaged ({why}); discarded and recomputed", file=sys.stderr, flush=True)
    path.unlink(missing_ok=True)
    return None


def json_default(value: Any) -> Any:
    """``json.dumps(default=...)`` for summaries and leaderboards: numpy scalars as plain numbers."""
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    if isinstance(value, np.bool_):
        return bool(value)
    raise TypeError(f"not JSON serialisable: {value!r}")
