"""The substep's structured solve satisfies the equations it stands for to round-off, every active set."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from hmv_gym.physics.powertrain import UnitSystem, solve_unit

PMIN = -5.0e4


def backward_errors(c: dict, x: np.ndarray, fw: bool, m1: bool, m2: bool, rigid: bool) -> np.ndarray:
    """Each equation the solve must satisfy: |residual| / (sum of |terms|), with the held ones left out.

    A held unknown's row is satisfied by its multiplier (carrier torque, make-up flow), which the
    caller computes from the solution; a rigid channel has one node row, the sum of the two.
    """
    a, dm, g = c["a"], c["dm"], c["g"]
    w1, wc, w8, p1, p2 = x
    rows = {
        "w1": ([c["m00"] * w1, c["m01"] * wc, a * p1], c["r0"]),
        "wc": ([c["m01"] * w1, c["m11"] * wc, c["m12"] * w8, -a * p1, dm * p2], c["r1"]),
        "w8": ([c["m12"] * wc, c["m22"] * w8, -dm * p2], c["r2"]),
        "node1": ([-a * w1, a * wc, c["n1"] * p1, g * p1, -g * p2], c["rh1"]),
        "node2": ([-dm * wc, dm * w8, -g * p1, c["n2"] * p2, g * p2], c["rh2"]),
    }
    if rigid:
        rows["node1"] = (rows["node1"][0] + rows["node2"][0], c["rh1"] + c["rh2"])
        del rows["node2"]
    skip = {"wc"} if fw else set()
    skip |= {"node1"} if m1 else set()
    skip |= {"node2"} if m2 and not rigid else set()
    return np.array(
        [abs(sum(t) - b) / (sum(abs(v) for v in t) + abs(b)) for k, (t, b) in rows.items() if k not in skip]
    )


def random_system(rng: np.random.Generator) -> dict:
    """Coefficients over the ranges the default car reaches, with valve 17 from shut to open and stiff channels."""
    h = 0.025
    c_p, c_m, c_e, c_c, c_o = rng.uniform(0.0, 3.0, 5)
    m00 = rng.uniform(0.1, 0.3) / h + c_e + c_p
    return {
        "m00": m00, "m01": -c_p, "m11": rng.uniform(0.01, 0.5) / h + c_p + c_m + c_c, "m12": -c_m,
        "m22": rng.uniform(5.0, 60.0) / h + c_m + c_o,
        "r0": rng.uniform(0.0, 2.0e4), "r1": rng.uniform(0.0, 2.0e3), "r2": rng.uniform(-1.0e3, 6.0e4),
        "a": rng.uniform(5.0e-6, 2.0e-5), "dm": rng.uniform(1.0e-5, 6.0e-5),
        "n1": 4.3e-12 + 10.0 ** rng.uniform(-12.0, -6.0), "n2": 4.3e-12 + 10.0 ** rng.uniform(-12.0, -10.0),
        "g": 10.0 ** rng.uniform(-9.0, -3.0),
        "rh1": rng.uniform(-1.0e-5, 1.0e-4), "rh2": rng.uniform(-1.0e-5, 1.0e-4),
    }  # fmt: skip


@pytest.mark.parametrize(("fw", "m1", "m2", "rigid"), list(itertools.product([False, True], repeat=4)))
def test_structured_solve_equals_dense_solve(fw: bool, m1: bool, m2: bool, rigid: bool) -> None:
    rng = np.random.default_rng(17)
    for _ in range(200):
        c = random_system(rng)
        if rigid:
            c["g"] = 0.0
        unit = UnitSystem(c["m00"], c["m01"], c["m11"], c["m12"], c["m22"], c["r0"], c["r1"], c["r2"], c["a"],
                          c["dm"], c["n1"], c["n2"], c["g"], c["rh1"], c["rh2"], PMIN, 0.0, 0.0, rigid)  # fmt: skip
        got = np.array(solve_unit(fw, m1, m2, False, unit))
        assert got[1] == 0.0 if fw else True
        assert got[3] == PMIN if m1 else True
        assert got[4] == (got[3] if rigid else PMIN if m2 else got[4])
        assert np.all(backward_errors(c, got, fw, m1, m2, rigid) <= 1.0e-13), (c, got)


def test_open_relief_valve_adds_its_gain_to_node_1() -> None:
    rng = np.random.default_rng(3)
    c = random_system(rng)
    k16, pmax = 2.0e-10, 3.0e7
    base = (c["m00"], c["m01"], c["m11"], c["m12"], c["m22"], c["r0"], c["r1"], c["r2"], c["a"], c["dm"])
    shut = UnitSystem(*base, c["n1"] + k16, c["n2"], c["g"], c["rh1"] + k16 * pmax, c["rh2"], PMIN, 0.0, 0.0, False)
    open_ = UnitSystem(*base, c["n1"], c["n2"], c["g"], c["rh1"], c["rh2"], PMIN, k16, pmax, False)
    assert solve_unit(False, False, False, True, open_) == solve_unit(False, False, False, False, shut)
    assert solve_unit(False, False, False, True, open_) != solve_unit(False, False, False, False, open_)
