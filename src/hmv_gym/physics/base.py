"""Shared machinery of the parameter dataclasses: validation and kernel tuples.

Every subsystem keeps its parameters in a frozen dataclass (SI units, the unit
in the field name). The compiled kernel cannot take dataclasses, so each class
also has a *kernel type*: a numpy record dtype with the same numeric fields
plus derived quantities, generated from the dataclass so the two never drift
apart.
"""

from __future__ import annotations

import dataclasses
import math
import typing
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

Kernel = Any
"""Type of a kernel record (a numpy record; its fields are not known statically)."""


def _value(obj: object, name: str) -> float:
    value = getattr(obj, name)
    where = f"{type(obj).__name__}.{name}"
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{where} = {value!r}: expected a real number")
    if not math.isfinite(value):
        raise ValueError(f"{where} = {value!r}: expected a finite number")
    return float(value)


def positive(obj: object, *names: str) -> None:
    """Require each named field to be a finite number > 0."""
    for name in names:
        if _value(obj, name) <= 0.0:
            raise ValueError(f"{type(obj).__name__}.{name} = {getattr(obj, name)!r}: expected > 0")


def non_negative(obj: object, *names: str) -> None:
    """Require each named field to be a finite number >= 0."""
    for name in names:
        if _value(obj, name) < 0.0:
            raise ValueError(f"{type(obj).__name__}.{name} = {getattr(obj, name)!r}: expected >= 0")


def in_range(obj: object, name: str, low: float, high: float, *, open_low: bool = False) -> None:
    """Require ``low <= field <= high`` (``low < field`` with ``open_low``)."""
    v = _value(obj, name)
    bad = (v <= low if open_low else v < low) or v > high
    if bad:
        bracket = "(" if open_low else "["
        raise ValueError(f"{type(obj).__name__}.{name} = {getattr(obj, name)!r}: expected in {bracket}{low}, {high}]")


def finite(obj: object, *names: str) -> None:
    """Require each named field to be a finite real number."""
    for name in names:
        _value(obj, name)


def require(obj: object, ok: bool, name: str, expected: str) -> None:
    """Raise a ValueError naming ``name`` and its value unless ``ok``."""
    if not ok:
        raise ValueError(f"{type(obj).__name__}.{name} = {getattr(obj, name)!r}: expected {expected}")


def number_list(obj: object, name: str, low: int, high: int) -> None:
    """Require the named field to be a tuple of ``low`` to ``high`` finite floats (a table's axis or values)."""
    values = getattr(obj, name)
    ok = (
        isinstance(values, tuple)
        and low <= len(values) <= high
        and all(isinstance(v, float) and math.isfinite(v) for v in values)
    )
    require(obj, ok, name, f"a list of {low} to {high} finite numbers")


def numeric_fields(cls: type) -> list[str]:
    """Names of the dataclass fields of ``cls`` that are float or bool."""
    hints = typing.get_type_hints(cls)
    return [f.name for f in dataclasses.fields(cls) if hints[f.name] in (float, bool)]


def kernel_type(cls: type, derived: tuple[str, ...] = ()) -> np.dtype:
    """Make the record dtype the compiled kernels read ``cls`` through.

    One field per float (float64) or bool (bool_) field of the dataclass, plus
    the ``derived`` quantities (float64). A record, not a NamedTuple: numba
    types a record array in a fraction of a microsecond per call, a
    NamedTuple of 30 fields in over two.
    """
    hints = typing.get_type_hints(cls)
    fields = [(name, np.bool_ if hints[name] is bool else np.float64) for name in numeric_fields(cls)]
    return np.dtype(fields + [(name, np.float64) for name in derived])


def to_kernel(obj: Any, dtype: np.dtype, derived: Mapping[str, float] | None = None) -> np.ndarray:
    """Fill a one-element record array of ``dtype`` from the dataclass ``obj`` and the derived values."""
    rec = np.zeros(1, dtype=dtype)
    for name in dtype.names or ():
        rec[name] = derived[name] if derived is not None and name in derived else getattr(obj, name)
    return rec


class FieldView:
    """A read-only attribute that is a view of one field of a structured-array attribute.

    ``book = FieldView("rows", "book", "...")`` makes ``obj.book`` the array ``obj.rows["book"]``,
    taken at each access, so it stays a view of the owner's array (also after unpickling).
    """

    def __init__(self, array: str, field: str, doc: str) -> None:
        self.array = array
        self.field = field
        self.__doc__ = doc

    def __get__(self, obj: object, objtype: type | None = None) -> Any:
        if obj is None:
            return self
        return getattr(obj, self.array)[self.field]


def from_mapping(cls: Callable[..., Any], data: Mapping[str, Any], where: str) -> Any:
    """Build dataclass ``cls`` from a mapping; an unknown key is an error naming it.

    ``where`` is the mapping's place as the user wrote it (``configs/car.yaml: vehicle``): every error
    names the key under it (``configs/car.yaml: vehicle.mass_kg = -5.0: expected > 0``).

    Integers are accepted for float fields (and inside lists for list fields); strings and booleans are not.
    """
    assert dataclasses.is_dataclass(cls)
    hints = typing.get_type_hints(cls)
    known = {f.name for f in dataclasses.fields(cls)}
    kwargs: dict[str, Any] = {}
    for key, value in data.items():
        if key not in known:
            raise ValueError(f"{where}: unknown key {key!r}; expected one of {sorted(known)}")
        hint = hints[key]
        if hint is float:
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"{where}.{key} = {value!r}: expected a number")
            value = float(value)
        elif hint is bool:
            if not isinstance(value, bool):
                raise ValueError(f"{where}.{key} = {value!r}: expected true or false")
        elif hint is int:
            if isinstance(value, bool) or not isinstance(value, int):
                raise ValueError(f"{where}.{key} = {value!r}: expected an integer")
        elif hint == tuple[float, ...]:
            if not isinstance(value, (list, tuple)) or any(
                isinstance(v, bool) or not isinstance(v, (int, float)) for v in value
            ):
                raise ValueError(f"{where}.{key} = {value!r}: expected a list of numbers")
            value = tuple(float(v) for v in value)
        elif hint in (str, str | None):
            if value is not None and not isinstance(value, str):
                raise ValueError(f"{where}.{key} = {value!r}: expected a string")
        kwargs[key] = value
    try:
        return cls(**kwargs)
    except ValueError as exc:  # the key as the user wrote it: "vehicle.mass_kg", not "VehicleParams.mass_kg"
        message = str(exc)
        own = f"{getattr(cls, '__name__', '')}."
        named = f"{where}.{message[len(own) :]}" if message.startswith(own) else f"{where}: {message}"
        raise ValueError(named) from None
