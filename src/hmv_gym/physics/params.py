"""The whole parameter set: one frozen dataclass per subsystem, loaded from YAML.

The dataclass defaults are the default design; ``configs/default.yaml`` spells
it out (a test keeps the two equal). A config file or dict overrides any
subset; an unknown section or key is an error that names it.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from hmv_gym.physics import base
from hmv_gym.physics.automatic import AutomaticParams
from hmv_gym.physics.converter import ConverterParams
from hmv_gym.physics.cvt import CvtParams
from hmv_gym.physics.engine import EngineParams
from hmv_gym.physics.hydraulics import HydraulicParams
from hmv_gym.physics.thermal import ThermalParams
from hmv_gym.physics.variator import VariatorParams
from hmv_gym.physics.vehicle import VehicleParams
from hmv_gym.yamlio import load_yaml


@dataclass(frozen=True)
class SolverParams:
    """Numerical settings of the implicit step."""

    substep_s: float = 0.025  # target substep h; the control step is cut into round(dt / h) parts
    max_active_set_passes: int = 6  # flips of the active set allowed in one substep

    def __post_init__(self) -> None:
        """Validate ranges."""
        base.in_range(self, "substep_s", 1.0e-4, 0.1)
        base.require(
            self,
            isinstance(self.max_active_set_passes, int) and 1 <= self.max_active_set_passes <= 50,
            "max_active_set_passes",
            "an integer in [1, 50]",
        )


DRIVETRAINS: tuple[str, ...] = ("variator", "automatic", "cvt")
"""The transmissions between the engine and the final drive; the index is the kernels' ``drivetrain`` code."""


@dataclass(frozen=True)
class PowertrainParams:
    """Every parameter of the model, by subsystem; ``drivetrain`` picks the transmission."""

    drivetrain: str = "variator"
    engine: EngineParams = field(default_factory=EngineParams)
    variator: VariatorParams = field(default_factory=VariatorParams)
    hydraulics: HydraulicParams = field(default_factory=HydraulicParams)
    thermal: ThermalParams = field(default_factory=ThermalParams)
    vehicle: VehicleParams = field(default_factory=VehicleParams)
    solver: SolverParams = field(default_factory=SolverParams)
    converter: ConverterParams = field(default_factory=ConverterParams)
    automatic: AutomaticParams = field(default_factory=AutomaticParams)
    cvt: CvtParams = field(default_factory=CvtParams)

    def __post_init__(self) -> None:
        """Validate the drivetrain's name."""
        if self.drivetrain not in DRIVETRAINS:
            raise ValueError(f"drivetrain = {self.drivetrain!r}: expected one of {list(DRIVETRAINS)}")

    @property
    def drivetrain_code(self) -> int:
        """The kernels' code of the drivetrain (its index in :data:`DRIVETRAINS`)."""
        return DRIVETRAINS.index(self.drivetrain)

    @property
    def overall_ratio(self) -> float:
        """Engine speed per wheel speed with the carrier held: K * i_fd."""
        return self.variator.k * self.vehicle.final_drive_ratio

    def to_dict(self) -> dict[str, Any]:
        """Plain nested dict (the YAML layout): the drivetrain's name, then one mapping per section."""
        out: dict[str, Any] = {"drivetrain": self.drivetrain}
        for f in dataclasses.fields(self):
            if f.name != "drivetrain":
                out[f.name] = {k: list(v) if isinstance(v, tuple) else v
                               for k, v in dataclasses.asdict(getattr(self, f.name)).items()}  # fmt: skip
        return out


_SECTION_TYPES = {
    "engine": EngineParams,
    "variator": VariatorParams,
    "hydraulics": HydraulicParams,
    "thermal": ThermalParams,
    "vehicle": VehicleParams,
    "solver": SolverParams,
    "converter": ConverterParams,
    "automatic": AutomaticParams,
    "cvt": CvtParams,
}


def load_params(
    config: str | os.PathLike[str] | Mapping[str, Any] | PowertrainParams | None = None,
) -> PowertrainParams:
    """Build the parameter set from a YAML path, a nested mapping or ``None`` (defaults).

    Relative file paths inside a YAML file (``engine.fuel_map_csv``) are taken
    relative to that file.
    """
    if config is None:
        return PowertrainParams()
    if isinstance(config, PowertrainParams):
        return config
    where = "config"
    prefix = ""  # a file's errors start with its name: "car.yaml: vehicle.mass_kg = ..."
    base_dir: Path | None = None
    if isinstance(config, (str, os.PathLike)):
        path = Path(config)
        where = str(path)
        prefix = f"{path}: "
        data = load_yaml(path)
        base_dir = path.parent
        if data is None:
            data = {}
    else:
        data = config
    if not isinstance(data, Mapping):
        raise ValueError(f"{where}: expected a mapping of sections {sorted(_SECTION_TYPES)}, got {type(data).__name__}")
    parts: dict[str, Any] = {}
    for section, values in data.items():
        if section == "drivetrain":
            if values not in DRIVETRAINS:
                raise ValueError(f"{where}: drivetrain = {values!r}: expected one of {list(DRIVETRAINS)}")
            parts["drivetrain"] = values
            continue
        if section not in _SECTION_TYPES:
            raise ValueError(
                f"{where}: unknown section {section!r}; expected 'drivetrain' or one of {sorted(_SECTION_TYPES)}"
            )
        if values is None:
            values = {}
        if not isinstance(values, Mapping):
            raise ValueError(f"{prefix}{section}: expected a mapping of keys, got {values!r}")
        values = dict(values)
        if base_dir is not None and section == "engine":
            for key in ("fuel_map_csv", "curves_csv"):
                if isinstance(values.get(key), str) and not Path(values[key]).is_absolute():
                    values[key] = str(base_dir / values[key])
        parts[section] = base.from_mapping(_SECTION_TYPES[section], values, f"{prefix}{section}")
    return PowertrainParams(**parts)


def dump_params(params: PowertrainParams) -> str:
    """YAML text of ``params`` (floats written so YAML reads them back as floats)."""
    return yaml.safe_dump(params.to_dict(), sort_keys=False)
