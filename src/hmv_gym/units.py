"""Unit conversions and physical constants, defined once.

Everything inside hmv_gym is SI (rad/s, N·m, Pa, m³, kg, s, W, J). The helpers
below are for the edges only: files, plots and tables.
"""

from __future__ import annotations

import math

# --- physical constants -------------------------------------------------------
GRAVITY_M_S2 = 9.80665
ZERO_CELSIUS_K = 273.15

# The fuel: EPA's Tier 3 certification gasoline (E10, 9.66 vol % ethanol), the fuel of the chassis
# dynamometer tests this benchmark is held against and of the measured A25A-FKS map. EPA NVFEL fuel
# analysis 26781 in "2018 Toyota 2.5L A25A-FKS Engine Tier 3 Fuel - Test Data Package" (2020; the
# same values in SAE 2019-01-0249, Table 4): density 0.74326 g/cm³ at 60 °F (ASTM D4052), net heating
# value 18037 BTU/lb = 41.954 MJ/kg (ASTM D240), carbon 82.99 % by mass (ASTM D5291). docs/physics.md §5.
GASOLINE_DENSITY_KG_L = 0.74326
GASOLINE_LHV_J_KG = 18037.0 * 2326.0  # BTU/lb -> J/kg (1 BTU/lb = 2.326 kJ/kg exactly)
GASOLINE_CARBON_MASS_FRACTION = 0.8299
GASOLINE_CO2_KG_PER_KG = GASOLINE_CARBON_MASS_FRACTION * 44.01 / 12.011

# --- conversions ----------------------------------------------------------------
RPM_TO_RAD_S = 2.0 * math.pi / 60.0
RAD_S_TO_RPM = 1.0 / RPM_TO_RAD_S
KMH_TO_M_S = 1.0 / 3.6
M_S_TO_KMH = 3.6
MPH_TO_M_S = 0.44704
MPA_TO_PA = 1.0e6
G_S_TO_KG_S = 1.0e-3
US_GALLON_L = 3.785411784  # exact (231 cubic inches; NIST SP 811, appendix B)
MILE_M = 1609.344  # the international mile, exact
EPA_CITY_WEIGHT = 0.55
"""The city test's weight in EPA's combined fuel economy (40 CFR 600.002: the city and highway values
averaged harmonically, weighted 0.55 and 0.45); the city test is the FTP (FTP-75), the highway one the HFET."""


def rpm(value: float) -> float:
    """Convert a speed in rpm to rad/s."""
    return value * RPM_TO_RAD_S


def celsius(value: float) -> float:
    """Convert a temperature in °C to K."""
    return value + ZERO_CELSIUS_K


def fuel_l_per_100km(fuel_kg: float, distance_m: float) -> float:
    """Volumetric fuel consumption in L/100 km (nan for zero distance)."""
    if distance_m <= 0.0:
        return math.nan
    return fuel_kg / GASOLINE_DENSITY_KG_L / (distance_m / 1.0e5)


def co2_g_per_km(fuel_kg: float, distance_m: float) -> float:
    """Tailpipe CO2 in g/km from the fuel's carbon content (nan for zero distance)."""
    if distance_m <= 0.0:
        return math.nan
    return fuel_kg * GASOLINE_CO2_KG_PER_KG * 1.0e3 / (distance_m / 1.0e3)


def mpg_us(l_per_100km: float) -> float:
    """Fuel economy in miles per US gallon from a consumption in L/100 km (nan for nan or 0)."""
    if not l_per_100km > 0.0:
        return math.nan
    return 100.0 * US_GALLON_L / (MILE_M / 1.0e3) / l_per_100km


def epa_combined_l_per_100km(city: float, highway: float) -> float:
    """EPA's combined figure of a city and a highway consumption (L/100 km).

    The harmonic 55/45 mean of the two fuel economies (mpg) is the arithmetic 55/45 mean of the two
    consumptions, since consumption is fuel per distance.
    """
    return EPA_CITY_WEIGHT * city + (1.0 - EPA_CITY_WEIGHT) * highway
