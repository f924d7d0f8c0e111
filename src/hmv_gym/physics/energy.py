"""The energy book (docs/physics.md §7): where every joule of engine work went, per env per step.

Multiplying each equation of the implicit substep by its own new unknown and
adding them up gives, exactly (the coupling terms are skew and cancel, the
freewheel and make-up valves are complementary)::

    engine work + freewheel work = kinetic change + hydraulic storage change
                                   + numerical damping + sum of losses + road work

Backward Euler dissipates ``J dw**2 / 2`` per inertia and ``C dp**2 / 2`` per
compliance each substep; that is booked as ``numerical_j``. With it booked the
residual is round-off. Fuel energy is booked beside it (``fuel_j``) so that
the engine's own loss, ``fuel_j - engine_work_j``, completes the picture.
"""

from __future__ import annotations

import numpy as np
from numba import literal_unroll

from hmv_gym.physics.base import Kernel
from hmv_gym.physics.numerics import jit

# (field, meaning); every field is J per step, per env, unless its name says otherwise.
BOOK_FIELDS: tuple[tuple[str, str], ...] = (
    ("fuel_kg", "fuel burnt (kg)"),
    ("fuel_j", "fuel chemical energy at the lower heating value"),
    ("engine_work_j", "engine brake work on shaft 1 (negative while motoring)"),
    ("relief_j", "relief valve 16 throttling loss"),
    ("valve17_j", "valve 17 throttling loss"),
    ("channel_j", "annular channel 22 flow loss"),
    ("leakage_j", "pump and motor leakage loss"),
    ("makeup_j", "make-up check valve throttling (cavitation) loss"),
    ("machine_friction_j", "hydro-mechanical and viscous losses of pump and motor"),
    ("carrier_drag_j", "drag of carrier 12 in the oil-filled case"),
    ("converter_j", "torque converter slip (automatic, CVT)"),
    ("lockup_j", "lock-up clutch slip (automatic, CVT)"),
    ("shift_j", "shift clutch slip: the turbine brought to the new gear's speed (automatic)"),
    ("mesh_j", "gear mesh loss of the automatic's gear set"),
    ("spin_j", "spin loss: open clutches and churning (automatic)"),
    ("belt_j", "belt variator and reduction gear loss (CVT)"),
    ("pump_j", "the transmission's oil pump (automatic, CVT)"),
    ("accessory_j", "accessory load on the crankshaft"),
    ("final_drive_j", "final drive loss"),
    ("rolling_j", "rolling resistance (coast-down A and B)"),
    ("aero_j", "aerodynamic drag (coast-down C)"),
    ("grade_j", "work against grade (potential energy, either sign)"),
    ("brake_j", "friction brake work"),
    ("kinetic_j", "change of kinetic energy of every inertia"),
    ("hydraulic_j", "change of energy stored in the node compliances"),
    ("numerical_j", "backward-Euler numerical damping"),
    ("freewheel_j", "work of freewheel 11 (zero by complementarity)"),
    ("residual_j", "engine work + freewheel work - everything else (round-off)"),
    ("heat_to_ambient_j", "heat from the oil to the air via exchanger 23 and the case"),
    ("oil_heat_j", "change of the oil's internal energy"),
)

BOOK_NAMES: tuple[str, ...] = tuple(name for name, _ in BOOK_FIELDS)
BOOK_DTYPE = np.dtype([(name, np.float64) for name in BOOK_NAMES])

# The reference drivetrains' own losses (physics/geared.py), all in the transmission's oil.
REFERENCE_LOSS_TERMS: tuple[str, ...] = ("converter_j", "lockup_j", "shift_j", "mesh_j", "spin_j", "belt_j", "pump_j")

# The terms on the right-hand side of the balance, in display order.
SINK_TERMS: tuple[str, ...] = (
    "relief_j",
    "valve17_j",
    "channel_j",
    "leakage_j",
    "makeup_j",
    "machine_friction_j",
    "carrier_drag_j",
    *REFERENCE_LOSS_TERMS,
    "accessory_j",
    "final_drive_j",
    "rolling_j",
    "aero_j",
    "grade_j",
    "brake_j",
    "kinetic_j",
    "hydraulic_j",
    "numerical_j",
)

# Losses dissipated in the transmission's oil (they heat it).
OIL_LOSS_TERMS: tuple[str, ...] = (
    "relief_j",
    "valve17_j",
    "channel_j",
    "leakage_j",
    "makeup_j",
    "machine_friction_j",
    "carrier_drag_j",
    *REFERENCE_LOSS_TERMS,
)


@jit
def clear_book(b: Kernel) -> None:
    """Set every term of the book record ``b`` to zero."""
    for name in literal_unroll(BOOK_NAMES):
        b[name] = 0.0


@jit
def add_book(total: Kernel, b: Kernel) -> None:
    """Add the book record ``b`` into ``total``, term by term."""
    for name in literal_unroll(BOOK_NAMES):
        total[name] += b[name]


@jit
def close_book(b: Kernel) -> None:
    """Write the residual of the book record ``b``: engine work + freewheel work - every sink term."""
    sinks = 0.0
    for name in literal_unroll(SINK_TERMS):
        sinks += b[name]
    b.residual_j = b.engine_work_j + b.freewheel_j - sinks


def residual(book: np.ndarray) -> np.ndarray:
    """Recompute the residual from the terms (J); equals ``book['residual_j']`` up to round-off."""
    sinks = sum(book[name] for name in SINK_TERMS)
    return book["engine_work_j"] + book["freewheel_j"] - sinks


def totals(books: np.ndarray) -> dict[str, float]:
    """Sum a sequence of book records (any shape) field by field."""
    return {name: float(np.sum(books[name])) for name, _ in BOOK_FIELDS}


def shares(total: dict[str, float]) -> dict[str, float]:
    """Each sink term and the engine's own loss as a fraction of the fuel energy."""
    fuel = total["fuel_j"]
    if fuel <= 0.0:
        return {}
    out = {"engine_loss_j": (fuel - total["engine_work_j"]) / fuel}
    out.update({name: total[name] / fuel for name in SINK_TERMS})
    return out
