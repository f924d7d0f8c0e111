"""Forwarding for modules that moved: the old name keeps working, with one DeprecationWarning."""

from __future__ import annotations

import importlib
import warnings
from collections.abc import Callable
from typing import Any


def forward(old: str, new: str) -> Callable[[str], Any]:
    """A module ``__getattr__`` for ``old`` that warns once and returns the attribute of module ``new``."""
    warned = False

    def __getattr__(name: str) -> Any:
        nonlocal warned
        if name.startswith("__"):
            raise AttributeError(name)
        if not warned:
            warnings.warn(f"{old} has moved to {new}; import {name} from there", DeprecationWarning, stacklevel=2)
            warned = True
        return getattr(importlib.import_module(new), name)

    return __getattr__
