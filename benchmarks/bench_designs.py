"""How fast ``hmv-gym designs`` runs a 1,000-design grid, whether it resumes after an interrupt, and on Ray.

Usage:  python benchmarks/bench_designs.py [--doc docs/designs.md] [--repeats 1] [--no-ray]

1. A 1,000-design grid (K x final drive x relief pressure, 10 values each) over UDDS and HWFET, the
   whole command timed from its start to its exit (kernels already compiled: a small study runs first).
   Target: at most 60 s on the project's 2-core machine.
2. The same study interrupted with SIGINT (Ctrl-C) once its journal holds a few chunks, then run again:
   the second run must drive only what the first did not finish and write the same table, byte for byte.
3. Where Ray is installed (``pip install -e '.[sweep]'``): a local two-CPU cluster (``ray start --head
   --num-cpus 2``, after ``ray get-auth-token --generate`` on Ray >= 2.52), the same study with
   ``--address auto``, the table compared byte for byte.

With ``--doc`` the results go to that file's section "Speed, resuming and a Ray cluster".
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GRID = ["variator.k=1.5:3.0:10", "final_drive_ratio=2:4:10", "relief_pressure_pa=1.4e7:3.5e7:10"]
CYCLES = ["--cycle", "udds", "--cycle", "hwfet"]
HEADING = "## Speed, resuming and a Ray cluster"


def designs(out: Path, *extra: str) -> list[str]:
    """The command line of the benchmark's study."""
    return [sys.executable, "-m", "hmv_gym.cli", "designs", "--grid", *GRID, *CYCLES, "--out", str(out), "--quiet",
            *extra]  # fmt: skip


def timed(command: list[str]) -> tuple[float, str]:
    """Run ``command``; its wall time from start to exit and its output. A failure stops the benchmark."""
    started = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, cwd=ROOT)
    took = time.perf_counter() - started
    if done.returncode != 0:
        shown = " ".join(command[:6]) + (" ..." if len(command) > 6 else "")
        raise SystemExit(f"bench_designs: {shown} exited {done.returncode}: {done.stdout}{done.stderr}")
    return took, done.stdout


def driven(output: str) -> int:
    """How many designs and references the run drove (its line '... N of M designs and references driven')."""
    found = re.search(r"(\d+) of (\d+) designs and references driven", output)
    if found is None:
        raise SystemExit(f"bench_designs: no count in the output: {output[-300:]}")
    return int(found.group(1))


def interrupted(out: Path) -> tuple[int, float, int]:
    """Start the study, send SIGINT once its journal holds three chunks; (exit code, seconds to exit, rows kept)."""
    journal = out.with_name(out.name + ".partial")
    # a shell's background job has SIGINT ignored, and Python keeps an ignored SIGINT: restore it in the child
    proc = subprocess.Popen(designs(out, "--chunk", "100"), cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))  # fmt: skip
    while proc.poll() is None:
        if journal.is_file() and journal.read_text(encoding="utf-8").count("\n") >= 1 + 4 + 3 * 200:
            break
        time.sleep(0.2)
    if proc.poll() is not None:
        raise SystemExit("bench_designs: the study finished before it could be interrupted")
    sent = time.perf_counter()
    proc.send_signal(signal.SIGINT)
    proc.communicate()
    exit_s = time.perf_counter() - sent
    rows = journal.read_text(encoding="utf-8").count("\n") - 1 if journal.is_file() else 0
    return proc.returncode, exit_s, rows


def ray_run(out: Path) -> tuple[float, str] | None:
    """The study on a local two-CPU Ray cluster started for it (None without Ray)."""
    ray = shutil.which("ray", path=os.path.dirname(sys.executable)) or shutil.which("ray")
    try:
        import ray as ray_module
    except ImportError:
        return None
    if ray is None:
        return None
    if tuple(int(p) for p in ray_module.__version__.split(".")[:2]) >= (2, 52):
        # Ray 2.61 asks every cluster for a token (2.59: every local one): make one at ~/.ray/auth_token if none is.
        timed([ray, "get-auth-token", "--generate"])
    timed([ray, "start", "--head", "--num-cpus", "2", "--include-dashboard=false", "--disable-usage-stats"])
    try:
        return timed(designs(out, "--address", "auto"))
    finally:
        subprocess.run([ray, "stop", "--force"], capture_output=True, cwd=ROOT)


def main(argv: list[str] | None = None) -> int:
    """Run the three measurements; print them (and write them to ``--doc``)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--doc", type=Path, default=None, help="write the results to this Markdown file's section")
    parser.add_argument("--repeats", type=int, default=1, help="timed runs of the 1,000-design grid")
    parser.add_argument("--no-ray", action="store_true", help="skip the Ray cluster")
    args = parser.parse_args(argv)
    lines = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        warm = [sys.executable, "-m", "hmv_gym.cli", "designs", "--grid", "variator.k=2.0", *CYCLES, "--out",
                str(work / "warm.csv"), "--quiet", "--plot", "none"]  # fmt: skip
        timed(warm)  # compiles the kernels if the cache has none
        runs = []
        for k in range(args.repeats):
            took, output = timed(designs(work / f"grid{k}.csv"))
            runs.append(took)
            print(f"1,000 designs x 2 cycles: {took:.1f} s ({driven(output)} designs and references driven)")
        reference = (work / "grid0.csv").read_bytes()
        code, exit_s, kept = interrupted(work / "cut.csv")
        took, output = timed(designs(work / "cut.csv"))
        again = driven(output)
        same = (work / "cut.csv").read_bytes() == reference
        if code != 130 or again >= 1002 or not same:
            raise SystemExit(f"bench_designs: the interrupt did not work as it should (exit code {code}, {again} of "
                             f"1002 driven again, same table: {same})")  # fmt: skip
        print(f"interrupted: exit code {code} {exit_s:.2f} s after SIGINT, {kept} rows in the journal; resumed in "
              f"{took:.1f} s driving {again} of 1002; same table: {same}")  # fmt: skip
        ray = None if args.no_ray else ray_run(work / "ray.csv")
        if ray is not None:
            ray_same = (work / "ray.csv").read_bytes() == reference
            print(f"Ray, local two-CPU cluster: {ray[0]:.1f} s; same table: {ray_same}")
    command = "hmv-gym designs --grid " + " ".join(GRID) + " --cycle udds --cycle hwfet"
    lines += [
        HEADING,
        "",
        f"Measured by `python benchmarks/bench_designs.py` on this machine (2 cores), kernels compiled: `{command}` "
        f"(1,000 designs, 2,004 drives with the references, the table and its figure) took "
        f"{', '.join(f'{t:.1f}' for t in runs)} s from start to exit (target: at most 60 s). The drives run in "
        "chunks of 100 designs, one compiled call each, spread over the cores by the kernels' own threads.",
        "",
        f"**Resuming.** The same command interrupted with SIGINT once its journal (`OUT.partial`) held three "
        f"chunks exited with code {code} within {exit_s:.2f} s, {kept} rows kept; run again, it drove {again} of "
        f"the 1,002 designs and references (the rest were in the journal) in {took:.1f} s and wrote "
        f"{'the same table, byte for byte' if same else 'a DIFFERENT table'}. A chunk cut off mid-line is driven "
        "again (`tests/test_design_sweep.py`).",
        "",
        "**On a Ray cluster** (Ray is the optional extra `pip install -e '.[sweep]'`): start one on this machine "
        "with `ray start --head --num-cpus 2` (or join machines to a head with `ray start --address HEAD:6379`; "
        "Ray 2.61 and later ask every cluster for a token: `ray get-auth-token --generate` makes one at "
        "`~/.ray/auth_token` before the first `ray start`, and every node and client needs the same one), "
        "then add `--address auto` (on the head) or `--address ray://HEAD:10001` (from elsewhere) to the same "
        "command: one task per chunk, each a compiled call on a worker, the table written in the designs' order, "
        "so it is the local table byte for byte (`tests/test_design_sweep.py` checks it on a two-worker "
        "`ray.init` where Ray is installed). Every worker needs hmv_gym installed, and the base config's files "
        "at the same paths. " + (
            f"Measured here, a local two-CPU cluster: {ray[0]:.1f} s, "
            f"{'the same table, byte for byte' if ray_same else 'a DIFFERENT table'}; on one machine Ray adds its "
            "start-up and gains nothing over the local run, which already uses both cores."
            if ray is not None else "Ray is not installed here, so the cluster run was not measured."
        ),
        "",
    ]  # fmt: skip
    text = "\n".join(lines)
    print(text)
    if args.doc is not None:
        from hmv_gym.docgen import replace_section

        replace_section(args.doc, HEADING, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
