"""The physics of the hydro-mechanical differential variator, one module per subsystem.

Read in this order: :mod:`.variator` (kinematics, statics, the fixed ratio K),
:mod:`.hydraulics`, :mod:`.engine`, :mod:`.vehicle`, :mod:`.thermal`, then
:mod:`.powertrain` (the coupled implicit step) and :mod:`.energy` (the book).
"""

from hmv_gym.physics.energy import BOOK_DTYPE, BOOK_FIELDS
from hmv_gym.physics.engine import EngineMap, EngineParams, load_engine_map
from hmv_gym.physics.hydraulics import HydraulicParams
from hmv_gym.physics.model import Powertrain
from hmv_gym.physics.params import PowertrainParams, SolverParams, load_params
from hmv_gym.physics.thermal import ThermalParams
from hmv_gym.physics.variator import VariatorParams
from hmv_gym.physics.vehicle import VehicleParams

__all__ = [
    "BOOK_DTYPE",
    "BOOK_FIELDS",
    "EngineMap",
    "EngineParams",
    "HydraulicParams",
    "Powertrain",
    "PowertrainParams",
    "SolverParams",
    "ThermalParams",
    "VariatorParams",
    "VehicleParams",
    "load_engine_map",
    "load_params",
]
