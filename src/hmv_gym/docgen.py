"""The generated docs: which command makes each, what it read, and whether it is stale (``hmv-gym docs``).

Every generated doc is made by the commands of one entry of :data:`DOCS`, run from a source
checkout. ``hmv-gym docs [NAME ...]`` runs them under a trace that records the files each command
read inside the checkout (the Python modules it imported, the data and configs it opened) and the
files or sections it wrote, and keeps a sha256 of each in ``docs/generated.json``. ``hmv-gym docs
--check`` hashes those inputs again: a doc is **stale** when one of its inputs changed since it was
made (whoever changed it), and **edited** when one of its outputs no longer holds what the
generator wrote. It exits 1 naming the doc and the changed files, 0 when every doc is current.

Two files are written by hand and by generators alike: ``README.md`` (its drivetrain table) and
``docs/reliability.md`` (three generated sections). Their generated parts are sections, from a
``## `` heading to the next, written with :func:`replace_section`; only those sections are the
generator's output (``FILE::HEADING`` in the manifest), and neither file counts as an input. The
trace sees what the generator's own process reads: a generator that starts other Python processes
(``benchmarks/profile_kernels.py``'s profiled child) has their reads counted only where the parent
imports the same modules.
"""

from __future__ import annotations

import hashlib
import json
import os
import runpy
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hmv_gym.fileio import write_atomic
from hmv_gym.protocol.versioning import DOCS_COMMIT_ENV, git_commit

MANIFEST = "docs/generated.json"
"""Where the inputs and outputs of every generated doc are recorded, relative to the checkout."""

_SECTIONS_ENV = "HMV_GYM_DOCS_SECTIONS"  # a file the traced run appends the sections it wrote to


@dataclass(frozen=True)
class Doc:
    """A generated doc: its name, the commands that make it (argv after ``python``) and what it is."""

    name: str
    commands: tuple[tuple[str, ...], ...]
    what: str


DOCS: tuple[Doc, ...] = (
    Doc("engine-maps", (("scripts/make_engine_map.py",),), "the generated engine maps (data/engine, configs)"),
    Doc("readme-sample", (("scripts/make_readme_sample.py",),), "the README's sample output of the first command"),
    Doc("baselines", (("scripts/make_baseline_table.py",),), "docs/baselines.md: the passive baseline per cycle"),
    Doc("drivetrains", (("scripts/make_drivetrain_doc.py",),), "docs/drivetrains.md, its figure, the README table"),
    Doc(
        "designs",
        (("scripts/make_designs_doc.py",), ("benchmarks/bench_designs.py", "--doc", "docs/designs.md")),
        "docs/designs.md: the design study against the automatic and the CVT, its speed, resuming, Ray",
    ),
    Doc("physics-figures", (("scripts/make_physics_plots.py",),), "docs/physics.md's figures"),
    Doc("protocol", (("scripts/make_protocol_doc.py",),), "docs/protocol.md: the tracks, the fair score and its test"),
    Doc("leaderboard", (("-m", "hmv_gym.cli", "leaderboard"),), "LEADERBOARD.md and leaderboard.json"),
    Doc("oracle", (("scripts/make_oracle_doc.py",),), "docs/oracle.md and its figures (reads leaderboard.json)"),
    Doc("agent-figures", (("scripts/make_agent_figures.py",),), "docs/agents.md's figures"),
    Doc("unseen-trips", (("scripts/unseen_trips.py",),), "docs/unseen_trips.md: the agents on imported GPS logs"),
    Doc(
        "reliability",
        (
            ("scripts/bad_inputs.py",),
            ("scripts/fuzz_env.py", "--steps", "1000000"),
            ("scripts/long_trip.py", "--repeats", "31"),
        ),
        "docs/reliability.md: bad inputs, fuzzing, long trips",
    ),  # fmt: skip
    Doc("performance", (("benchmarks/bench_env.py",),), "docs/performance.md: speed against the peers"),
    Doc(
        "kernel-profile",
        (("benchmarks/profile_kernels.py", "--doc", "docs/kernel_profile.md"),),
        "docs/kernel_profile.md: where the compiled kernels spend their time (needs Linux perf)",
    ),
)
"""Every generated doc, in the order ``hmv-gym docs`` makes them: a doc that reads another's output comes after it
(the engine maps first; the oracle's doc after the leaderboard, whose PPO rows it quotes)."""

SHARED = ("README.md", "docs/reliability.md")
"""Files written partly by hand: only their generated sections are outputs, and they are never inputs."""
IGNORED_PARTS = {".git", ".venv", ".ci-venv", "__pycache__", ".leaderboard_work", ".unseen_trips", ".pytest_cache",
                 ".mypy_cache", ".ruff_cache", ".hypothesis", "runs"}  # fmt: skip


def checkout_root() -> Path:
    """The source checkout this package runs from; an error if it is an installed copy (no scripts)."""
    root = Path(__file__).resolve().parents[2]
    if not ((root / "pyproject.toml").is_file() and (root / "scripts").is_dir() and (root / "docs").is_dir()):
        raise RuntimeError(f"hmv-gym docs: {root} is not a source checkout of hmv_gym (the generators live there)")
    return root


def by_name(names: Sequence[str]) -> list[Doc]:
    """The docs named (all when ``names`` is empty); an unknown name is an error that lists the known ones."""
    known = {d.name: d for d in DOCS}
    unknown = [n for n in names if n not in known]
    if unknown:
        raise ValueError(f"hmv-gym docs: unknown doc(s) {unknown}; expected names from {list(known)}")
    return [d for d in DOCS if not names or d.name in names]


def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()[:16]


def file_digest(path: Path) -> str:
    """sha256 (16 hex digits) of a file's bytes, or ``missing``."""
    return _digest(path.read_bytes()) if path.is_file() else "missing"


def section_text(path: Path, heading: str) -> str | None:
    """The section of a Markdown file from the line ``heading`` to the next ``## `` heading, or None."""
    if not path.is_file():
        return None
    body = path.read_text(encoding="utf-8")
    if heading not in body:
        return None
    rest = body.partition(heading)[2]
    return heading + rest.split("\n## ", 1)[0]


def replace_section(path: Path, heading: str, text: str, *, before: str | None = None, new: str = "") -> None:
    """Put ``text`` (which starts with the line ``heading``) in place of that section of a Markdown file.

    The section runs from ``heading`` to the next ``## `` heading. If absent it goes before the line
    ``before`` (if given and present), else at the end; a missing file starts as ``new``. Under
    ``hmv-gym docs`` the section is recorded as the generator's output.
    """
    body = path.read_text(encoding="utf-8") if path.exists() else new
    if heading in body:
        head, _, rest = body.partition(heading)
        tail = rest.split("\n## ", 1)
        body = head + text + ("\n## " + tail[1] if len(tail) > 1 else "")
    elif before is not None and before in body:
        head, _, rest = body.partition(before)
        body = head + text + "\n" + before + rest
    else:
        body = body.rstrip("\n") + "\n\n" + text
    write_atomic(path, body)
    log = os.environ.get(_SECTIONS_ENV)
    if log:
        with open(log, "a", encoding="utf-8") as f:
            f.write(json.dumps([str(Path(path).resolve()), heading]) + "\n")


# --- the traced run ---------------------------------------------------------------------------------


def _inside(root: Path, path: str | os.PathLike[str]) -> str | None:
    """``path`` relative to the checkout if it is a file inside it (and not in an ignored folder), else None."""
    try:
        rel = Path(os.path.abspath(path)).relative_to(root)
    except ValueError:
        return None
    if set(rel.parts) & IGNORED_PARTS:
        return None
    return rel.as_posix()


def traced_main(argv: list[str]) -> int:
    """``python -m hmv_gym.docgen TRACE.json ARGV...``: run ARGV (a script, or ``-m module ...``) and record its files.

    What it read (opened for reading, imported) and wrote (opened for writing, or renamed into place)
    inside the checkout goes to TRACE.json when it ends.
    """
    trace_path, argv = Path(argv[0]), argv[1:]
    root = checkout_root()
    read: set[str] = set()
    written: set[str] = set()

    def hook(event: str, args: tuple[Any, ...]) -> None:
        if event == "open" and isinstance(args[0], (str, os.PathLike)):
            rel = _inside(root, args[0])
            if rel is not None:
                mode = args[1] or "r"
                flags = args[2] if len(args) > 2 and isinstance(args[2], int) else 0
                writes = any(c in str(mode) for c in "wax+") or bool(flags & (os.O_WRONLY | os.O_RDWR))
                (written if writes else read).add(rel)
        elif event == "os.rename" or event == "os.replace":
            rel = _inside(root, args[1])
            if rel is not None:
                written.add(rel)

    sys.addaudithook(hook)
    code = 0
    try:
        if argv[0] == "-m":
            sys.argv = [argv[1], *argv[2:]]
            runpy.run_module(argv[1], run_name="__main__", alter_sys=True)
        else:
            sys.argv = list(argv)
            sys.path.insert(0, str(Path(argv[0]).resolve().parent))
            runpy.run_path(argv[0], run_name="__main__")
    except SystemExit as stop:
        code = stop.code if isinstance(stop.code, int) else (0 if stop.code is None else 1)
    # the modules the command imported; this runner itself (``__main__``) is not an input of the doc, though
    # hmv_gym.docgen is where a generator imports it from (replace_section)
    modules = {getattr(m, "__file__", None) for key, m in list(sys.modules.items()) if key != "__main__"}
    for name in modules:
        rel = _inside(root, name) if name else None
        if rel is not None and rel.endswith(".py"):
            read.add(rel)
    trace_path.write_text(json.dumps({"read": sorted(read), "written": sorted(written), "code": code}))
    return code


# --- making and checking ------------------------------------------------------------------------------


def load_manifest(root: Path) -> dict[str, Any]:
    """``docs/generated.json``, or an empty manifest."""
    path = root / MANIFEST
    return json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}


def make(doc: Doc, root: Path, commit: str, log: Callable[[str], None] = print) -> dict[str, Any]:
    """Run ``doc``'s commands under the trace; its manifest entry (inputs and outputs with their digests).

    ``commit`` is what the generators stamp (:data:`~hmv_gym.protocol.versioning.DOCS_COMMIT_ENV`): the
    commit the run started from, since the docs written on the way leave the tree changed.
    """
    read: set[str] = set()
    written: set[str] = set()
    sections: list[tuple[str, str]] = []
    started = time.perf_counter()
    for command in doc.commands:
        trace = root / "docs" / f".trace-{doc.name}.json"
        section_log = root / "docs" / f".sections-{doc.name}.jsonl"
        section_log.unlink(missing_ok=True)
        env = {**os.environ, _SECTIONS_ENV: str(section_log), DOCS_COMMIT_ENV: commit, "MPLBACKEND": "Agg"}
        log(f"hmv-gym docs {doc.name}: python {' '.join(command)}")
        done = subprocess.run([sys.executable, "-m", "hmv_gym.docgen", str(trace), *command], cwd=root, env=env)
        if done.returncode != 0:
            raise RuntimeError(f"hmv-gym docs {doc.name}: 'python {' '.join(command)}' exited {done.returncode}")
        data = json.loads(trace.read_text())
        trace.unlink()
        read |= set(data["read"])
        written |= set(data["written"])
        if section_log.is_file():
            for line in section_log.read_text(encoding="utf-8").splitlines():
                path, heading = json.loads(line)
                sections.append((Path(path).resolve().relative_to(root).as_posix(), heading))
            section_log.unlink()
    shared = set(SHARED)
    outputs: dict[str, str] = {}
    for path in sorted(written - shared):
        if (root / path).is_file():
            outputs[path] = file_digest(root / path)
    for path, heading in sections:
        text = section_text(root / path, heading)
        outputs[f"{path}::{heading}"] = _digest(text.encode()) if text is not None else "missing"
    inputs = {p: file_digest(root / p) for p in sorted(read - written - shared) if (root / p).is_file()}
    return {
        "what": doc.what,
        "commands": [list(c) for c in doc.commands],
        "commit": commit,
        "made": time.strftime("%Y-%m-%d", time.gmtime()),
        "minutes": round((time.perf_counter() - started) / 60.0, 1),
        "inputs": inputs,
        "outputs": outputs,
    }


def write_manifest(root: Path, manifest: dict[str, Any]) -> None:
    """Write ``docs/generated.json`` in the order of :data:`DOCS`."""
    ordered = {d.name: manifest[d.name] for d in DOCS if d.name in manifest}
    write_atomic(root / MANIFEST, json.dumps(ordered, indent=1, sort_keys=False) + "\n")


def stale(root: Path, docs: Sequence[Doc] | None = None) -> dict[str, list[str]]:
    """Every doc that is not current, with why: never made, an input changed, an output edited or missing."""
    manifest = load_manifest(root)
    problems: dict[str, list[str]] = {}
    for doc in docs or DOCS:
        entry = manifest.get(doc.name)
        if entry is None:
            problems[doc.name] = ["never made by hmv-gym docs"]
            continue
        why = []
        if entry.get("commands") != [list(c) for c in doc.commands]:
            why.append("its commands changed")
        for path, digest in entry["inputs"].items():
            now = file_digest(root / path)
            if now != digest:
                why.append(f"input {path} {'is gone' if now == 'missing' else 'changed'}")
        for out, digest in entry["outputs"].items():
            path, _, heading = out.partition("::")
            if heading:
                text = section_text(root / path, heading)
                now = _digest(text.encode()) if text is not None else "missing"
            else:
                now = file_digest(root / path)
            if now != digest:
                why.append(f"output {out} {'is missing' if now == 'missing' else 'was edited after it was made'}")
        if why:
            problems[doc.name] = why
    return problems


def main(names: Sequence[str], check: bool = False, list_only: bool = False) -> int:
    """``hmv-gym docs``: make the named docs (all by default), or ``--check`` which are stale, or ``--list``."""
    root = checkout_root()
    docs = by_name(names)
    if list_only:
        manifest = load_manifest(root)
        for d in docs:
            entry = manifest.get(d.name, {})
            made = f"made at {entry['commit']} in {entry['minutes']} min" if entry else "never made"
            print(f"{d.name:16s} {d.what} ({made})")
        return 0
    if check:
        started = time.perf_counter()
        problems = stale(root, docs)
        for name, why in problems.items():
            print(f"stale: {name}: {'; '.join(why[:6])}{f'; and {len(why) - 6} more' if len(why) > 6 else ''}")
        took = time.perf_counter() - started
        if problems:
            print(f"{len(problems)} of {len(docs)} generated docs stale ({took:.1f} s); regenerate with "
                  f"'hmv-gym docs {' '.join(problems)}' at a clean commit")  # fmt: skip
            return 1
        print(f"all {len(docs)} generated docs current ({took:.1f} s)")
        return 0
    manifest = load_manifest(root)
    commit = git_commit()
    if commit.endswith("+dirty"):
        print(f"hmv-gym docs: the tree has changes not committed ({commit}); the docs say so")
    for d in docs:
        manifest[d.name] = make(d, root, commit)
        write_manifest(root, manifest)
    behind = stale(root, docs)  # a doc that read what a later one wrote in this run
    for name, why in behind.items():
        print(f"hmv-gym docs: {name} is stale already: {'; '.join(why)}; make it again (and fix the order of DOCS)")
    return 1 if behind else 0


if __name__ == "__main__":
    raise SystemExit(traced_main(sys.argv[1:]))
