"""Longitudinal vehicle: one mass, coast-down road load, grade, final drive, brakes.

docs/physics.md §5::

    m_eff dv/dt = F_wheel - (A + B v + C v**2) - m g sin(theta) - F_brake

with ``F_road`` in the EPA coast-down convention (also from Crr and CdA), the
wheels' and axles' inertia reflected into ``m_eff``, and a final drive of
ratio ``i_fd`` and torque efficiency ``eta_fd`` between sun 8 and the wheels.
Inside the implicit step every dissipative force is a lagged non-negative
coefficient times the new speed (rolling and brake as smoothed Coulomb
forces, aero as ``C |v_last| v``), so each books ``c v**2 >= 0``. Grade is
an explicit force: its work is potential energy, of either sign.

The friction brake is not the agent's: the environment commands a brake
force and this module only applies it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hmv_gym.physics import base
from hmv_gym.physics.numerics import jit, secant_tanh
from hmv_gym.units import GRAVITY_M_S2


@dataclass(frozen=True)
class VehicleParams:
    """A mid-size car (SI). Coast-down coefficients in the EPA convention."""

    mass_kg: float = 1500.0  # test mass
    wheel_radius_m: float = 0.31  # dynamic rolling radius
    final_drive_ratio: float = 2.4  # i_fd: sun 8 speed / wheel speed
    final_drive_efficiency: float = 0.97  # torque efficiency of the final drive
    wheel_inertia_kg_m2: float = 3.0  # four wheels, brakes and half-shafts, at wheel speed
    coast_a_n: float = 130.0  # A, N
    coast_b_n_s_m: float = 1.0  # B, N per m/s
    coast_c_n_s2_m2: float = 0.42  # C, N per (m/s)^2
    rolling_smoothing_m_s: float = 0.1  # tanh scale of rolling resistance near standstill
    brake_smoothing_m_s: float = 0.05  # tanh scale of the brake force near standstill
    max_brake_force_n: float = 15000.0  # about 1 g
    torque_smoothing_rad_s: float = 1.0  # tanh scale of the final-drive loss

    def __post_init__(self) -> None:
        """Validate ranges."""
        base.positive(
            self,
            "mass_kg",
            "wheel_radius_m",
            "final_drive_ratio",
            "rolling_smoothing_m_s",
            "brake_smoothing_m_s",
            "torque_smoothing_rad_s",
        )
        base.non_negative(
            self, "wheel_inertia_kg_m2", "coast_a_n", "coast_b_n_s_m", "coast_c_n_s2_m2", "max_brake_force_n"
        )
        base.in_range(self, "final_drive_efficiency", 0.5, 1.0)

    @classmethod
    def from_crr_cda(
        cls, mass_kg: float, crr: float, cd_a_m2: float, air_density_kg_m3: float = 1.2, **kwargs: float
    ) -> VehicleParams:
        """Build from rolling-resistance coefficient and drag area: A = m g Crr, B = 0, C = rho CdA / 2."""
        if not (0.0 <= crr < 0.1):
            raise ValueError(f"VehicleParams.from_crr_cda: crr = {crr!r}, expected in [0, 0.1)")
        if not (0.0 <= cd_a_m2 < 20.0):
            raise ValueError(f"VehicleParams.from_crr_cda: cd_a_m2 = {cd_a_m2!r}, expected in [0, 20)")
        return cls(
            mass_kg=mass_kg,
            coast_a_n=mass_kg * GRAVITY_M_S2 * crr,
            coast_b_n_s_m=0.0,
            coast_c_n_s2_m2=0.5 * air_density_kg_m3 * cd_a_m2,
            **kwargs,
        )

    @property
    def speed_per_output_rad_s(self) -> float:
        """Vehicle speed (m/s) per rad/s of sun 8: r / i_fd."""
        return self.wheel_radius_m / self.final_drive_ratio


VehicleKernel = base.kernel_type(VehicleParams, ("r_over_i",))


def vehicle_kernel(params: VehicleParams) -> base.Kernel:
    """The compiled kernel's view of ``params``."""
    return base.to_kernel(params, VehicleKernel, {"r_over_i": params.speed_per_output_rad_s})


@jit
def reflected_inertia(vk: base.Kernel) -> float:
    """Mass and wheel inertia reflected to sun 8 (kg·m²)."""
    return (vk.mass_kg * vk.wheel_radius_m**2 + vk.wheel_inertia_kg_m2) / vk.final_drive_ratio**2


@jit
def road_coeffs(vk: base.Kernel, v_last: float, brake_n: float) -> tuple[float, float, float]:
    """Lagged force coefficients (N per m/s) of rolling (A and B), aero and brake at ``v_last``."""
    rolling = vk.coast_a_n * secant_tanh(v_last, vk.rolling_smoothing_m_s) + vk.coast_b_n_s_m
    aero = vk.coast_c_n_s2_m2 * abs(v_last)
    brake = min(max(brake_n, 0.0), vk.max_brake_force_n) * secant_tanh(v_last, vk.brake_smoothing_m_s)
    return rolling, aero, brake


@jit
def grade_force(vk: base.Kernel, grade: float) -> float:
    """Grade force (N) opposing forward motion on ``grade`` (rise over run).

    On the flat (``grade`` 0.0 or -0.0) ``sin(atan(grade))`` is ``grade`` itself, to the sign:
    taken without the two libm calls (the standard cycles are flat).
    """
    return vk.mass_kg * GRAVITY_M_S2 * (math.sin(math.atan(grade)) if grade != 0.0 else grade)


@jit
def final_drive_coeff(vk: base.Kernel, t8_last: float, w8_last: float) -> float:
    """Final-drive loss coefficient at sun 8 (N·m·s): (1 - eta) |T8_last| tanh(w8 / s) / w8."""
    return (1.0 - vk.final_drive_efficiency) * abs(t8_last) * secant_tanh(w8_last, vk.torque_smoothing_rad_s)


@jit
def output_coeffs(
    vk: base.Kernel, t8_last: float, w8_last: float, brake_n: float
) -> tuple[float, float, float, float, float]:
    """The output side's lagged coefficients at sun 8 / the transmission output, from the last substep.

    ``(f_roll, f_aero, f_brake, c_fd, c_o)``: the road-load and brake force coefficients (N per m/s), the
    final drive's loss coefficient and their sum reflected to the output shaft (N·m·s).
    """
    ri = vk.r_over_i
    f_roll, f_aero, f_brake = road_coeffs(vk, w8_last * ri, brake_n)
    c_fd = final_drive_coeff(vk, t8_last, w8_last)
    return f_roll, f_aero, f_brake, c_fd, c_fd + ri * ri * (f_roll + f_aero + f_brake)


@jit
def book_road(b: base.Kernel, vk: base.Kernel, c_fd: float, f_roll: float, f_aero: float, f_brake: float,
              t_grade: float, w8: float, h: float) -> None:  # fmt: skip
    """Book the final drive, road load, brakes and grade of a substep (J) at the new output speed ``w8``."""
    ri = vk.r_over_i
    b.final_drive_j += c_fd * w8 * w8 * h
    b.rolling_j += ri * ri * f_roll * w8 * w8 * h
    b.aero_j += ri * ri * f_aero * w8 * w8 * h
    b.brake_j += ri * ri * f_brake * w8 * w8 * h
    b.grade_j += t_grade * w8 * h
