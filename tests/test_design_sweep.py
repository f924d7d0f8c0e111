"""Design studies (``hmv-gym designs``): parameters, the drives, the table, resuming, Ray, the command."""

from __future__ import annotations

import json

import numpy as np
import pytest

from hmv_gym import cli, designs
from hmv_gym.designs import Study, acceleration_times, design_config, journal_paths, read_table, run
from hmv_gym.physics.engine import load_engine_map
from hmv_gym.physics.params import load_params
from hmv_gym.plots import pareto_front
from hmv_gym.protocol.drivetrains import drive, performance, with_drivetrain
from hmv_gym.protocol.evaluation import passive_drives
from hmv_gym.protocol.gate import feasible

CYCLE = "wltc_low_3"
GRID = ["variator.k=1.6,2.4", "final_drive_ratio=2.0,2.8", "variator.machine_loss_scale=0,1"]


@pytest.fixture(scope="module")
def study() -> Study:
    return Study.grid(GRID, [CYCLE, "hwfet"])


@pytest.fixture(scope="module")
def whole(study: Study, tmp_path_factory: pytest.TempPathFactory) -> designs.Table:
    return run(study, tmp_path_factory.mktemp("whole") / "study.csv", chunk=100)


# --- parameters ------------------------------------------------------------------------------------------------


def test_names_resolve_to_their_section_or_say_what_is_wrong() -> None:
    base = designs.base_config()
    assert designs.resolve("final_drive_ratio", base) == "vehicle.final_drive_ratio"
    assert designs.resolve("k", base) == "variator.k"
    assert designs.resolve("hydraulics.relief_pressure_pa", base) == "hydraulics.relief_pressure_pa"
    with pytest.raises(ValueError, match=r"'final_drive_ration'.*did you mean vehicle.final_drive_ratio"):
        designs.resolve("final_drive_ration", base)
    with pytest.raises(ValueError, match=r"valve17_in_series = False is not a number"):
        designs.resolve("valve17_in_series", base)
    with pytest.raises(ValueError, match=r"the 'automatic' section is not a variator design parameter"):
        designs.resolve("automatic.spin_loss_nm", base)
    with pytest.raises(ValueError, match=r"'1\.5:3' is not LOW:HIGH:N"):
        Study.grid(["variator.k=1.5:3"], [CYCLE])
    with pytest.raises(ValueError, match=r"variator.k is set through variator.i78"):
        Study.grid(["variator.k=2", "i78=1.2"], [CYCLE])
    with pytest.raises(ValueError, match=r"design 1 \(vehicle.mass_kg=-5\): .*mass_kg"):
        Study.grid(["vehicle.mass_kg=1500,-5"], [CYCLE])
    with pytest.raises(ValueError, match=r"nosuchcycle"):
        Study.grid(["variator.k=2"], ["nosuchcycle"])
    with pytest.raises(ValueError, match=r"expected LOW < HIGH"):
        Study.sample(["variator.k=3:2"], 5, [CYCLE])


def test_derived_parameters_set_what_they_say() -> None:
    base = designs.base_config()
    p = load_params(design_config(base, {"variator.k": 2.6, "variator.displacement_scale": 1.5}))
    assert p.variator.k == pytest.approx(2.6, rel=1e-12)
    assert p.variator.v_gh_m3 == pytest.approx(1.5 * base["variator"]["v_gh_m3"])
    ideal = load_params(design_config(base, {"variator.machine_loss_scale": 0.0}))
    for section, key in designs.MACHINE_LOSS_KEYS:
        assert getattr(getattr(ideal, section), key) == 0.0
    assert ideal.variator.carrier_drag_nm == base["variator"]["carrier_drag_nm"]  # not a machine loss
    small = load_params(design_config(base, {"engine.size_scale": 0.8}))
    m, m0 = load_engine_map(small.engine.fuel_map_csv, small.engine.curves_csv), load_engine_map()
    np.testing.assert_allclose(m.wot_torque_nm, 0.8 * m0.wot_torque_nm, rtol=1e-12)
    np.testing.assert_allclose(m.map_torque_nm, 0.8 * m0.map_torque_nm, rtol=1e-12)
    np.testing.assert_allclose(m.fuel_kg_s, 0.8 * m0.fuel_kg_s, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(m.curve_speed_rad_s, m0.curve_speed_rad_s, rtol=1e-12)
    # the same BSFC at the same speed and the same share of full load
    w, t = 300.0, 100.0
    assert float(m.bsfc_g_kwh(w, 0.8 * t)) == pytest.approx(float(m0.bsfc_g_kwh(w, t)), rel=1e-9)
    assert small.engine.inertia_kg_m2 == pytest.approx(0.8 * base["engine"]["inertia_kg_m2"])
    assert design_config(base, {"engine.size_scale": 1.0})["engine"] == base["engine"]


def test_a_latin_hypercube_puts_one_point_in_every_stratum() -> None:
    u = designs.latin_hypercube(40, 3, seed=7)
    for d in range(3):
        assert sorted(np.floor(u[:, d] * 40).astype(int)) == list(range(40))
    s = Study.sample(["variator.k=1.5:3.0", "final_drive_ratio=2:4"], 12, [CYCLE], seed=7)
    ks = np.array([p[0] for p in s.points])
    assert len(s.points) == 12 and ks.min() >= 1.5 and ks.max() <= 3.0
    assert s.points == Study.sample(["variator.k=1.5:3.0", "final_drive_ratio=2:4"], 12, [CYCLE], seed=7).points


def test_pareto_front_keeps_exactly_the_points_nothing_beats() -> None:
    x = np.array([1.0, 2.0, 3.0, 2.5, 1.5])
    y = np.array([5.0, 3.0, 1.0, 3.5, 6.0])
    assert list(pareto_front(x, y)) == [0, 1, 2]


# --- the drives and the table ----------------------------------------------------------------------------------


def test_each_row_is_the_drive_simulate_gives_for_that_design(study: Study, whole: designs.Table) -> None:
    records = whole.records()
    assert len(records) == (len(study.points) + 2) * 2
    for n in (0, 5):
        params = study.params(n)
        alone = passive_drives([(params, c) for c in study.cycles])
        rows = [r for r in records if r["design"] == n]
        for row, s in zip(rows, alone, strict=True):
            assert row["fuel_g"] == s["fuel_g"] and row["energy.brake_j"] == s["energy"]["brake_j"]
            assert row["valid"] == feasible(s)[0] and row["K"] == params.variator.k
    auto = drive(with_drivetrain(None, "automatic"), list(study.cycles))
    assert [r["fuel_g"] for r in records if r["design"] == "automatic:0"] == [s["fuel_g"] for s in auto]
    # ideal machines burn less than the same design with today's
    by = {(r["design"], r["cycle"]): r["fuel_g"] for r in records}
    assert by[0, CYCLE] < by[1, CYCLE]


def test_acceleration_times_are_those_of_performance() -> None:
    params = [load_params(design_config(designs.base_config(), {"variator.k": k})) for k in (1.8, 2.4)]
    times = acceleration_times(params)
    for p, t in zip(params, times, strict=True):
        assert t == performance(p)["t_0_100_s"]
    assert times[1] < times[0]  # the shorter gearing launches faster


def test_invalid_designs_are_kept_with_their_reason(whole: designs.Table) -> None:
    study = Study.grid(["final_drive_ratio=2.4,1.2", "relief_pressure_pa=1.0e7"], [CYCLE])  # a tall gear, a low relief
    table = run(study)
    ok, hot = [r for r in table.records() if r["drivetrain"] == "variator"]
    assert ok["valid"] is True and ok["invalid_reason"] is None
    assert hot["valid"] is False and hot["invalid_reason"] == "oil over its limit" and hot["max_oil_temp_c"] > 120.0
    assert hot["fuel_l_per_100km"] > 0


def test_the_table_is_the_same_in_any_chunks_and_resumes_without_driving_again(
    study: Study, whole: designs.Table, tmp_path, monkeypatch: pytest.MonkeyPatch
) -> None:
    out = tmp_path / "study.csv"
    driven: list = []
    real = designs.drive_chunk

    def counting(spec, ids):
        driven.extend(ids)
        return real(spec, ids)

    monkeypatch.setattr(designs, "drive_chunk", counting)

    def stop_after_two(done: int, total: int) -> None:
        if done >= 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run(study, out, chunk=3, progress=stop_after_two)
    spec, journal = journal_paths(out)
    assert journal.is_file() and not out.exists()
    first = list(driven)
    assert first == ["automatic:0", "cvt:0", 0, 1, 2]
    # a chunk cut off in the middle of a line (a kill while writing): that design is driven again, the rest not
    text = journal.read_text()
    journal.write_text(text[: len(text) - 40])
    driven.clear()
    table = run(study, out, chunk=3)
    assert driven == [2, 3, 4, 5, 6, 7]
    assert table.computed == 6
    assert out.read_bytes() == whole.path.read_bytes()
    assert not journal.exists() and json.loads(spec.read_text())["complete"] is True
    driven.clear()
    again = run(study, out, chunk=3)
    assert driven == [] and again.rows == table.rows
    assert out.with_suffix(".parquet").exists() == (designs.write_parquet(out) is not None)


def test_another_study_at_the_same_place_is_refused_unless_restarted(study: Study, tmp_path) -> None:
    out = tmp_path / "s.csv"
    small = Study.grid(["variator.k=2.0"], [CYCLE])
    run(small, out)
    other = Study.grid(["variator.k=2.2"], [CYCLE])
    with pytest.raises(ValueError, match=r"holds another study \(its 'how' differs\); pass --restart"):
        run(other, out)
    table = run(other, out, restart=True)
    assert read_table(out).rows == table.rows and table.records()[-1]["variator.k"] == 2.2


def test_read_table_names_a_damaged_line(tmp_path) -> None:
    bad = tmp_path / "t.csv"
    bad.write_text("design,cycle,fuel\n0,udds,1.0\n1,udds\n")
    with pytest.raises(ValueError, match=r"line 3 has"):
        read_table(bad)


def test_ray_gives_the_same_table_as_this_machine(study: Study, whole: designs.Table, tmp_path) -> None:
    ray = pytest.importorskip("ray")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        table = run(study, tmp_path / "ray.csv", address="auto", chunk=3)
    finally:
        ray.shutdown()
    assert (tmp_path / "ray.csv").read_bytes() == whole.path.read_bytes()
    assert table.rows == whole.rows


def test_an_address_that_is_not_rays_is_refused(study: Study) -> None:
    with pytest.raises(ValueError, match=r"--address 'localhost:6379': expected auto .* or ray://HEAD:10001"):
        run(study, address="localhost:6379")


# --- the command ---------------------------------------------------------------------------------------------


def test_the_command_writes_the_table_and_the_figure(tmp_path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "grid.csv"
    code = cli.main(["designs", "--grid", "variator.k=1.8,2.2", "--cycle", CYCLE, "--out", str(out), "--quiet"])
    text = capsys.readouterr().out
    assert code == 0, text
    assert "best valid variator design" in text and f"table written to {out}" in text
    assert out.is_file() and out.with_suffix(".png").stat().st_size > 10_000
    assert len(read_table(out).rows) == 4
    assert cli.main(["designs", "--grid", "variator.k=1.8,2.2", "--cycle", CYCLE, "--out", str(out), "--quiet",
                     "--plot", "none"]) == 0  # fmt: skip
    assert "0 of 4 designs and references driven in this run" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--grid", "nokey=1"], "parameter 'nokey': not a parameter"),
        (["--sample", "5"], "--sample: expected --range NAME=LOW:HIGH"),
        (["--grid", "k=2", "--sample", "3"], "expected --grid NAME=VALUES ... or --sample N"),
        (["--grid", "k=2", "--chunk", "0"], "chunk = 0: expected a number of designs per batch >= 1"),
        (["--grid", "k=2", "--address", "nowhere"], "--address 'nowhere': expected auto"),
    ],
)
def test_bad_flags_are_one_line(argv, message, tmp_path, capsys: pytest.CaptureFixture[str]) -> None:
    code = cli.main(["designs", "--cycle", CYCLE, "--out", str(tmp_path / "x.csv"), "--quiet", *argv])
    err = capsys.readouterr().err
    assert code == 2 and message in err and err.count("\n") == 1, err


def test_list_parameters_names_the_derived_ones(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["designs", "--list-parameters"]) == 0
    text = capsys.readouterr().out
    assert "variator.machine_loss_scale" in text and "vehicle.final_drive_ratio" in text and "2.4" in text
