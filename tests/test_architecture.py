"""The package's layers: no import circle, no import from a lower layer to a higher one (docs/architecture.md)."""

from __future__ import annotations

import ast
import warnings
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
LAYERS = (
    ("base", ("hmv_gym", "hmv_gym.units", "hmv_gym.fileio", "hmv_gym.csvio", "hmv_gym.yamlio", "hmv_gym._moved")),
    ("data", ("hmv_gym.traces", "hmv_gym.cycles", "hmv_gym.logs", "hmv_gym.synthetic")),
    ("physics", ("hmv_gym.physics", "hmv_gym.metrics")),
    ("envs", ("hmv_gym.envs",)),
    ("policies", ("hmv_gym.policies", "hmv_gym.rl.vecenv", "hmv_gym.rl.config", "hmv_gym.rl")),
    ("protocol and oracle", ("hmv_gym.protocol", "hmv_gym.oracle", "hmv_gym.designs")),
    ("applications", ("hmv_gym.rl.train", "hmv_gym.rl.select", "hmv_gym.cli", "hmv_gym.plots", "hmv_gym.docgen")),
)
MOVED = {"hmv_gym.baselines", "hmv_gym.evaluation", "hmv_gym.envs.spec"}
"""Old names that forward to the new homes (with a DeprecationWarning); nothing in the package imports them."""


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted((SRC / "hmv_gym").rglob("*.py")):
        parts = list(path.relative_to(SRC).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _imports(modules: dict[str, Path]) -> dict[str, set[str]]:
    """Each module's imports of package modules, function-local ones too (``from pkg import mod``: the module)."""
    edges: dict[str, set[str]] = {}
    for name, path in modules.items():
        found = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                found |= {a.name for a in node.names if a.name in modules}
            elif isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("hmv_gym"):
                subs = {f"{node.module}.{a.name}" for a in node.names} & modules.keys()
                found |= subs or ({node.module} & modules.keys())
        edges[name] = found - {name}
    return edges


def _layer(module: str) -> int:
    best, rank = -1, -1
    for k, (_, prefixes) in enumerate(LAYERS):
        for p in prefixes:
            if (module == p or module.startswith(p + ".")) and len(p) > best:
                best, rank = len(p), k
    assert rank >= 0, f"{module} is in no layer of tests/test_architecture.py (and docs/architecture.md)"
    return rank


def test_no_module_imports_from_a_higher_layer() -> None:
    edges = _imports(_modules())
    upward = [
        f"{a} ({LAYERS[_layer(a)][0]}) imports {b} ({LAYERS[_layer(b)][0]})"
        for a, targets in edges.items() if a not in MOVED
        for b in sorted(targets) if b not in MOVED and _layer(b) > _layer(a)
    ]  # fmt: skip
    assert upward == []


def test_the_imports_have_no_circle() -> None:
    edges = _imports(_modules())
    # a package's __init__ re-exporting its modules is not a circle with them: leave out the edges into a package
    # from its own modules
    for a in edges:
        edges[a] = {b for b in edges[a] if not a.startswith(b + ".")}
    state: dict[str, int] = {}
    circles: list[list[str]] = []

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(edges.get(node, ())):
            if state.get(nxt) == 1:
                circles.append(path[path.index(nxt) :] + [nxt])
            elif nxt not in state:
                visit(nxt, [*path, nxt])
        state[node] = 2

    for m in sorted(edges):
        if m not in state:
            visit(m, [m])
    assert circles == []


def test_nothing_in_the_package_imports_a_moved_name() -> None:
    edges = _imports(_modules())
    assert [(a, sorted(b & MOVED)) for a, b in edges.items() if b & MOVED and a not in MOVED] == []


def test_moved_names_forward_with_one_deprecation_warning() -> None:
    import hmv_gym.baselines as old
    from hmv_gym.policies.passive import PassiveDriver

    with pytest.warns(DeprecationWarning, match="hmv_gym.baselines has moved to hmv_gym.policies.passive"):
        assert old.PassiveDriver is PassiveDriver
    import hmv_gym.evaluation as old_eval
    from hmv_gym.protocol.evaluation import passive_drives

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        assert old_eval.passive_drives is passive_drives
    from hmv_gym.envs import spec
    from hmv_gym.envs.contract import Obs
    from hmv_gym.envs.rules import EpisodeParams

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        assert spec.Obs is Obs and spec.EpisodeParams is EpisodeParams
    with pytest.raises(AttributeError):
        _ = old.NoSuchName  # noqa: B018


def test_at_most_three_functions_take_more_than_ten_positional_parameters_each_saying_why() -> None:
    many = []
    for path in sorted((SRC / "hmv_gym").rglob("*.py")):
        lines = path.read_text().splitlines()
        for node in ast.walk(ast.parse("\n".join(lines))):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = len(node.args.posonlyargs) + len(node.args.args)
                if node.args.args and node.args.args[0].arg in ("self", "cls"):
                    n -= 1
                if n > 10:
                    first = min([node.lineno, *(d.lineno for d in node.decorator_list)])
                    said = any("positional" in line for line in lines[max(first - 4, 0) : node.body[0].lineno])
                    many.append((f"{path.relative_to(SRC)}:{node.lineno} {node.name}", said))
    assert len(many) <= 3, many
    assert all(said for _, said in many), many
