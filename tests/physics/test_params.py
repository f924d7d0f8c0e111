"""Parameter validation and YAML configs."""

from __future__ import annotations

from pathlib import Path

import pytest

from hmv_gym.physics import (
    EngineParams,
    HydraulicParams,
    PowertrainParams,
    ThermalParams,
    VariatorParams,
    VehicleParams,
    load_params,
)
from hmv_gym.physics.params import dump_params

ROOT = Path(__file__).resolve().parents[2]


def test_default_yaml_equals_the_dataclass_defaults() -> None:
    assert load_params(ROOT / "configs" / "default.yaml") == PowertrainParams()


def test_k_is_derived_from_the_paper_parameters() -> None:
    v = VariatorParams(i14=1.6, v_gh_m3=1e-4, v_gm_m3=1e-4, i78=1.25)
    assert v.k == pytest.approx(2.0)
    assert v.dm_m3_rad == pytest.approx(v.k * v.a_m3_rad)
    assert v.a_m3_rad == pytest.approx(1e-4 / (2 * 3.141592653589793 * 1.6))


@pytest.mark.parametrize(
    ("factory", "field", "value"),
    [
        (VariatorParams, "i78", 0.5),  # K = 1.6 * 0.5 = 0.8 <= 1
        (VehicleParams, "mass_kg", -1500.0),
        (VariatorParams, "v_gh_m3", -1e-4),
        (HydraulicParams, "relief_pressure_pa", 0.0),
        (HydraulicParams, "relief_pressure_pa", -2e7),
        (EngineParams, "inertia_kg_m2", float("nan")),
        (ThermalParams, "heat_capacity_j_k", float("inf")),
        (VehicleParams, "final_drive_efficiency", 1.2),
    ],
)
def test_impossible_parameters_raise_naming_the_field(factory, field: str, value: float) -> None:
    with pytest.raises(ValueError) as err:
        factory(**{field: value})
    msg = str(err.value)
    assert field in msg or "K =" in msg
    assert repr(value) in msg or str(value) in msg


def test_k_not_above_one_names_k_and_the_fields() -> None:
    with pytest.raises(ValueError, match=r"K = i14 \* \(v_gm_m3 / v_gh_m3\) \* i78 = .*expected K > 1"):
        VariatorParams(i14=1.0, i78=1.0)


def test_unknown_keys_and_sections_are_errors_naming_them(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="unknown key 'mass'"):
        load_params({"vehicle": {"mass": 1500.0}})
    with pytest.raises(ValueError, match="unknown section 'gearbox'"):
        load_params({"gearbox": {}})
    cfg = tmp_path / "c.yaml"
    cfg.write_text("vehicle:\n  mass_kg: 1.5e3\n  coast_c: 0.4\n")
    with pytest.raises(ValueError, match=r"c.yaml: vehicle: unknown key 'coast_c'"):
        load_params(cfg)


def test_wrong_types_are_errors(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=r"vehicle.mass_kg = 'heavy': expected a number"):
        load_params({"vehicle": {"mass_kg": "heavy"}})
    cfg = tmp_path / "c.yaml"
    cfg.write_text("hydraulics:\n  relief_pressure_pa: 2e7\n  bulk_modulus_pa: 1.4E+9\n")  # YAML 1.2 floats
    assert load_params(cfg).hydraulics.relief_pressure_pa == 2.0e7
    with pytest.raises(ValueError, match="expected true or false"):
        load_params({"hydraulics": {"valve17_in_series": 1}})
    with pytest.raises(ValueError, match="not valid YAML"):
        (tmp_path / "bad.yaml").write_text("engine: [1, 2\n")
        load_params(tmp_path / "bad.yaml")
    with pytest.raises(ValueError, match="no such file"):
        load_params(tmp_path / "missing.yaml")


def test_partial_override_keeps_the_rest_and_dump_round_trips(tmp_path: Path) -> None:
    p = load_params({"vehicle": {"mass_kg": 1800}})
    assert p.vehicle.mass_kg == 1800.0
    assert p.engine == EngineParams()
    cfg = tmp_path / "dump.yaml"
    cfg.write_text(dump_params(p))
    assert load_params(cfg) == p


def test_vehicle_from_crr_and_cda() -> None:
    v = VehicleParams.from_crr_cda(1500.0, 0.009, 0.65)
    assert v.coast_a_n == pytest.approx(1500 * 9.80665 * 0.009)
    assert v.coast_c_n_s2_m2 == pytest.approx(0.39)
    with pytest.raises(ValueError, match="crr"):
        VehicleParams.from_crr_cda(1500.0, -0.01, 0.65)


def test_compiled_kernels_are_cached_under_a_hash_of_every_source_file() -> None:
    """A kernel inlines functions of other files; its disk cache must change when any of them does."""
    from numba.core import caching

    from hmv_gym.physics import numerics

    assert numerics.CACHE_ROOT.name == f"numba-{numerics._source_hash()}"
    assert caching.CacheImpl._locator_classes[0] is numerics._SourceHashedLocator
    loc = numerics._SourceHashedLocator.from_function(numerics.interp1.py_func, numerics.__file__)
    assert loc is not None and Path(loc.get_cache_path()).is_relative_to(numerics.CACHE_ROOT)
    outside = test_default_yaml_equals_the_dataclass_defaults  # a function outside the package
    assert numerics._SourceHashedLocator.from_function(outside, __file__) is None


def test_results_hash_covers_the_sections_the_drivetrain_reads() -> None:
    from hmv_gym.envs.rules import EpisodeParams
    from hmv_gym.protocol.versioning import results_hash

    ep = EpisodeParams()
    base = results_hash(ep, load_params(None))
    assert results_hash(ep, load_params({"automatic": {"spin_loss_nm": 2.0}})) == base
    assert results_hash(ep, load_params({"variator": {"pump_torque_loss": 0.05}})) != base
    assert results_hash(ep, load_params({"drivetrain": "automatic"})) != base
    auto = results_hash(ep, load_params({"drivetrain": "automatic"}))
    assert results_hash(ep, load_params({"drivetrain": "automatic", "variator": {"i14": 2.0}})) == auto
    assert results_hash(ep, load_params({"drivetrain": "automatic", "automatic": {"spin_loss_nm": 2.0}})) != auto
