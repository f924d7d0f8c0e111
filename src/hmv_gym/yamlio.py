"""YAML reading with YAML 1.2 floats.

PyYAML implements YAML 1.1, where ``1e5`` and ``2.0e7`` (no dot, or no sign in
the exponent) are strings. Configs are written by people, so this loader adds
the YAML 1.2 float rule on top of ``yaml.SafeLoader``; nothing else changes
(no tags, no Python objects).
"""

from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Any

import yaml


class _Loader(yaml.SafeLoader):
    pass


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)(?:[eE][-+]?[0-9]+)?$"),
    list("-+0123456789."),
)


def load_yaml(path: str | os.PathLike[str]) -> Any:
    """Parse a YAML file; raises ``ValueError`` naming the file when it is not valid YAML."""
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"config file {str(p)!r}: no such file")
    try:
        return yaml.load(p.read_text(encoding="utf-8-sig"), Loader=_Loader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ValueError(f"config file {str(p)!r}: not valid YAML{where}: {problem}") from None


def load_yaml_text(text: str, where: str) -> Any:
    """Parse one YAML value written on a command line (``3e-4``, ``[wltc_3b, udds]``, ``{norm_obs: true}``)."""
    try:
        return yaml.load(text, Loader=_Loader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ValueError(f"{where}: {text!r} is not a YAML value: {problem}") from None
