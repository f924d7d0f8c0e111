"""What every drivetrain's substep does once its unknowns are solved: the shared book and the write-back.

The variator's substep (:mod:`.powertrain`) and the reference drivetrains' (:mod:`.geared`) each
assemble and solve their own system; both then book the engine's work, the accessories and the
road at the new speeds, move the oil's temperature with the heat the step dissipated, book the
fuel (latching a stall) and write the step's outputs. That part is written once, here.
"""

from __future__ import annotations

from hmv_gym.physics import engine, thermal, vehicle
from hmv_gym.physics.base import Kernel
from hmv_gym.physics.numerics import jit


@jit
def book_engine_and_road(
    r: Kernel, p: Kernel, t_e: float, c_acc: float, w1: float, w8: float,
    road: tuple[float, float, float, float, float], t_grade: float, h: float,
) -> None:  # fmt: skip
    """Book the engine's work, the accessories and the road over a substep (J) at the new ``w1``, ``w8``.

    ``road`` is ``(f_roll, f_aero, f_brake, c_fd, c_o)`` as :func:`.vehicle.output_coeffs` returns it.
    """
    b = r.book
    b.engine_work_j += t_e * w1 * h
    b.accessory_j += c_acc * w1 * w1 * h
    f_roll, f_aero, f_brake, c_fd = road[0], road[1], road[2], road[3]
    vehicle.book_road(b, p.vehicle, c_fd, f_roll, f_aero, f_brake, t_grade, w8, h)


@jit
def close(
    r: Kernel, p: Kernel, heat_j: float, w1: float, t_e: float, cut: bool, t1: float, t8: float, h: float,
) -> None:  # fmt: skip
    """The slow states and the outputs: the oil takes ``heat_j`` (J), the fuel is booked, ``t1``/``t8`` reported."""
    s, o = r.state, r.out
    thermal.book_oil(r, p.thermal, heat_j, h)
    rate = engine.book_fuel_and_stall(r, p.engine, p.engine_map, w1, t_e, cut, h)
    s.t8 = t8
    o.engine_torque_nm = t_e
    o.t1_nm = t1
    o.t8_nm = t8
    o.fuel_rate_kg_s = rate
    o.fuel_cut = cut
