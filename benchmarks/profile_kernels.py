"""Where the compiled kernels spend their time, function by function, sampled by Linux perf.

Usage:  python benchmarks/profile_kernels.py [--load vector|passive] [--envs 1024] [--serial] [--seconds 8]
        python benchmarks/profile_kernels.py --doc docs/kernel_profile.md   (the three loads below)

numba's compiled code carries no symbols perf can read, so the script runs itself under
``perf record -e cpu-clock -k CLOCK_MONOTONIC`` with the kernels compiled afresh in a temporary
cache (about 40 s: only a library built in the process lists its functions), writes perf's map
file ``/tmp/perf-<pid>.map`` from the address of every function in the kernel's compiled library
(each function taken to run up to the next one's address), drives the load, and reads back the
samples of the load's time window only (not the compile's). Functions that numba or LLVM inlined
count as their caller.

Loads:

* ``vector``: the vector env's step (``HMVariatorVectorEnv``, one compiled call a step) over ``--envs``
  envs with random actions uniform in the action box, autoreset, as ``benchmarks/bench_env.py``'s vector
  rows drive it; the parallel kernel from ``PARALLEL_MIN_ENVS`` envs on (the serial one with ``--serial``);
* ``passive``: whole drives with the passive driver (``hmv_gym.protocol.evaluation.passive_drives``, the
  compiled whole-drive kernel) of the seven standard cycles, over and over.

Prints a table of the samples by function (share, and CPU ns per env-step in the window); ``--doc``
profiles the vector load at 1024 envs, at 64 serial (the PPO training's size) and the passive load,
and writes them into the given file. Needs ``perf`` (Debian's linux-perf); exits 2 without it.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from hmv_gym.fileio import write_atomic
from hmv_gym.protocol.versioning import git_commit

LIBM = {"__tanh": "tanh", "__expm1_fma": "tanh", "__ieee754_exp_fma": "exp", "exp@GLIBC_2.2.5": "exp",
        "__atan_fma": "atan", "__sin_fma": "sin", "__ieee754_log_fma": "log", "__ieee754_pow_fma": "pow",
        "@plt": "call stubs"}  # fmt: skip
"""libm's functions by what the kernels call (glibc's tanh works through expm1)."""
SAMPLE_HZ = 1999
OUTSIDE = "outside the kernel (Python, numpy, the OS)"
WAITING = "threads waiting in the threading layer (OpenMP)"
THREADING_LAYERS = ("libgomp", "libiomp", "libomp", "libtbb", "omppool", "tbbpool", "workqueue")
"""The shared objects of numba's threading layers: where a core spins while the other runs Python or its share."""
CYCLES = ("udds", "hwfet", "us06", "nedc", "ftp75", "wltc_3b", "wltc_3a")


def short_name(symbol: str) -> str:
    """``hmv_gym.physics.powertrain._substep`` from numba's mangled ``_ZN7hmv_gym7physics10powertrain8_substepB...``."""
    if not symbol.startswith("_ZN"):
        return symbol
    parts, k = [], 3
    while k < len(symbol) and symbol[k].isdigit():
        m = re.match(r"\d+", symbol[k:])
        assert m is not None
        n = int(m.group())
        k += len(m.group())
        parts.append(symbol[k : k + n])
        k += n
    name = ".".join(parts).replace("_3c", "<").replace("_3e", ">")
    return re.sub(r"__numba_parfor_gufunc_0x[0-9a-f]+", "parfor gufunc (prange loop)", name)


def write_perf_map(dispatcher: object) -> int:
    """Write ``/tmp/perf-<pid>.map`` for every function of ``dispatcher``'s compiled library; the number of symbols."""
    overload = dispatcher.overloads[dispatcher.signatures[0]]  # type: ignore[attr-defined]
    library = overload.library
    module = getattr(library, "_final_module", None)
    if module is None:
        raise SystemExit("profile_kernels: the kernel came from numba's cache, so it lists no functions")
    starts = []
    for fn in module.functions:
        if not fn.is_declaration:
            address = library.get_pointer_to_function(fn.name)
            if address:
                starts.append((address, fn.name))
    starts.sort()
    with open(f"/tmp/perf-{os.getpid()}.map", "w", encoding="utf-8") as fh:
        for (address, name), (following, _) in zip(starts, [*starts[1:], (starts[-1][0] + 4096, "")], strict=True):
            fh.write(f"{address:x} {following - address:x} {name}\n")
    return len(starts)


def child(args: argparse.Namespace) -> None:
    """Drive the load in this process (under perf); print its time window and how many env-steps it took."""
    from hmv_gym.envs import kernel
    from hmv_gym.envs.vector import HMVariatorVectorEnv
    from hmv_gym.physics.numerics import PARALLEL_MIN_ENVS
    from hmv_gym.policies import passive
    from hmv_gym.protocol.evaluation import passive_drives

    rng = np.random.default_rng(0)
    if args.load == "vector":
        n = args.envs
        env = HMVariatorVectorEnv(n)
        b = env.batch
        parallel = n >= PARALLEL_MIN_ENVS and not args.serial
        b._vector_kernel = kernel.vector_step_kernel_parallel if parallel else kernel.vector_step_kernel
        env.reset(seed=0)
        actions = rng.uniform(-1.0, 1.0, size=(200, n, 2)).astype(np.float32)
        env.step(actions[0])  # compiles the kernel
        b.summary(0)  # and the summaries' gather (compiled on first use: in the window it took a fifth of it)
        symbols = write_perf_map(b._vector_kernel)
        env.reset(seed=0)

        def run() -> int:
            for k in range(200):
                env.step(actions[k])
            return 200 * n

        what = f"{'parallel' if parallel else 'serial'} vector env step, {n} envs, random actions"
    else:
        passive_drives([(None, "udds")])  # compiles the whole-drive kernel
        symbols = write_perf_map(passive.drive_kernel)
        pairs = [(None, c) for c in CYCLES]

        def run() -> int:
            return sum(int(d["steps"]) for d in passive_drives(pairs))

        what = "passive whole drives of " + ", ".join(CYCLES)
    steps = 0
    t0 = time.clock_gettime(time.CLOCK_MONOTONIC)
    while time.clock_gettime(time.CLOCK_MONOTONIC) - t0 < args.seconds:
        steps += run()
    t1 = time.clock_gettime(time.CLOCK_MONOTONIC)
    print(f"WINDOW {t0:.6f} {t1:.6f} {steps} {symbols} {os.getpid()} {what}")


def report(data: Path, window: str) -> tuple[list[tuple[str, int]], int]:
    """The samples of the window in ``data`` grouped by function: ([(label, samples)], all samples)."""
    out = subprocess.run(
        ["perf", "report", "-i", str(data), "--stdio", "--no-children", "--sort", "dso,sym", "-g", "none",
         "--time", window, "-F", "sample,dso,sym"],
        capture_output=True, text=True, check=True,
    ).stdout  # fmt: skip
    grouped: dict[str, int] = {}
    for line in out.splitlines():
        m = re.match(r"\s*(\d+)\s+(\S.*?)\s+\[[.k]\]\s+(\S+)", line)
        if not m:
            continue
        count, dso, sym = int(m.group(1)), m.group(2).strip(), m.group(3)
        if dso.startswith("[JIT]"):
            label = "numba's reference counts (NRT_incref, NRT_decref)" if sym.startswith("NRT_") else short_name(sym)
        elif dso.startswith("libm"):
            label = f"libm ({LIBM.get(sym, sym)})"
        elif dso.startswith(THREADING_LAYERS):
            label = WAITING
        else:
            label = OUTSIDE
        grouped[label] = grouped.get(label, 0) + count
    return sorted(grouped.items(), key=lambda kv: -kv[1]), sum(grouped.values())


def profile(load: str, envs: int, serial: bool, seconds: float) -> list[str]:
    """Run one load under perf in a child process; the markdown lines of its profile."""
    with tempfile.TemporaryDirectory() as tmp:
        data = Path(tmp) / "perf.data"
        env = {**os.environ, "HMV_GYM_CACHE_DIR": str(Path(tmp) / "cache")}
        flags = ["--load", load, "--envs", str(envs), "--seconds", f"{seconds:g}"] + (["--serial"] if serial else [])
        run = subprocess.run(["perf", "record", "-q", "-e", "cpu-clock", "-F", str(SAMPLE_HZ), "-k", "CLOCK_MONOTONIC",
                              "-o", str(data), "--", sys.executable, __file__, "--child", *flags],
                             capture_output=True, text=True, env=env)  # fmt: skip
        lines = [line for line in run.stdout.splitlines() if line.startswith("WINDOW ")]
        if run.returncode != 0 or not lines:
            raise RuntimeError(f"profile_kernels: the load failed (exit {run.returncode}):\n{run.stderr[-2000:]}")
        _, t0, t1, steps, symbols, pid, what = lines[-1].split(" ", 6)
        groups, samples = report(data, f"{t0},{t1}")
        Path(f"/tmp/perf-{pid}.map").unlink(missing_ok=True)
    wall = float(t1) - float(t0)
    n_steps = int(steps)
    cpu_ns = samples / SAMPLE_HZ / n_steps * 1.0e9  # CPU time of every core per env-step
    inside = sum(count for label, count in groups if label not in (OUTSIDE, WAITING))
    shown = [f for f in flags if f != "--envs" and f != str(envs)] if load == "passive" else flags
    text = [
        f"**{what}** (`python benchmarks/profile_kernels.py {' '.join(shown)}`): {n_steps:,} env-steps in "
        f"{wall:.1f} s wall, {wall / n_steps * 1e9:,.0f} ns per env-step; {samples:,} samples, {cpu_ns:,.0f} ns "
        f"of CPU time per env-step on all cores, {100 * inside / samples:.0f} % of it in the compiled code and "
        f"libm; {symbols} functions mapped.",
        "",
        "| function | share of the samples | CPU ns per env-step |",
        "|---|---:|---:|",
    ]
    for label, count in groups:
        if count >= 0.002 * samples:
            text.append(f"| {label} | {100 * count / samples:.1f} % | {count / samples * cpu_ns:,.0f} |")
    parts = {"physics": 0, "episode": 0, "outside": 0, "waiting": 0}
    for label, count in groups:
        physics = label.startswith(("hmv_gym.physics.", "libm"))
        parts["physics" if physics else "outside" if label == OUTSIDE else "waiting" if label == WAITING
              else "episode"] += count  # fmt: skip
    ns = {k: v / samples * cpu_ns for k, v in parts.items()}
    text += [
        "",
        f"By part, CPU ns per env-step: the physics (`hmv_gym.physics` and libm) {ns['physics']:,.0f}; the "
        f"episode's pieces, the passive driver and the loop around them (`hmv_gym.envs`, `hmv_gym.metrics`, "
        f"`hmv_gym.policies`, the "
        f"prange loop, reference counts) {ns['episode']:,.0f}; outside the kernel {ns['outside']:,.0f}; threads "
        f"waiting {ns['waiting']:,.0f} (libm's atan and sin, the grade's, count as physics though the passive driver "
        "calls them too).",
    ]
    return text


DOC_LOADS = (("vector", 1024, False), ("vector", 64, True), ("passive", 1, False))
"""``--doc``: the vector env's load at the size of its target, the training's (64 envs, serial), whole drives."""


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--load", choices=("vector", "passive"), default="vector")
    parser.add_argument("--envs", type=int, default=1024, help="envs of the vector load")
    parser.add_argument("--serial", action="store_true", help="the serial episode kernel at any size")
    parser.add_argument("--seconds", type=float, default=8.0, help="how long the load runs")
    parser.add_argument("--doc", type=Path, default=None,
                        help="profile the three loads of docs/kernel_profile.md and write it here")  # fmt: skip
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.envs < 1 or not 0.5 <= args.seconds <= 600.0:
        parser.error(f"--envs = {args.envs}, --seconds = {args.seconds}: expected >= 1 env and 0.5 to 600 s")
    if args.child:
        child(args)
        return 0
    if shutil.which("perf") is None:
        print("profile_kernels: needs Linux perf (Debian: apt install linux-perf)", file=sys.stderr)
        return 2
    loads = DOC_LOADS if args.doc is not None else ((args.load, args.envs, args.serial),)
    try:
        sections = [profile(load, envs, serial, args.seconds) for load, envs, serial in loads]
    except RuntimeError as err:
        print(err, file=sys.stderr)
        return 1
    body = [line for section in sections for line in [*section, ""]]
    print("\n".join(body))
    if args.doc is not None:
        commit = git_commit(short=True)
        head = [
            "# Where the compiled kernels spend their time",
            "",
            f"Generated by `python benchmarks/profile_kernels.py --doc {args.doc.as_posix()}` at commit `{commit}`, "
            f"each load for {args.seconds:g} s; do not edit by hand, rerun the script.",
            "",
            f"perf's cpu-clock samples at {SAMPLE_HZ} Hz on every core, read back for the load's time window only (not "
            "the kernels' compile); a function that numba or LLVM inlined counts as its caller. \"Outside the "
            'kernel" is Python, numpy and the OS; "threads waiting" is the parallel kernels\' threading layer, where a '
            "core spins while the other runs the Python between two steps or finishes its share of the envs (the "
            "passive load's seven drives of different lengths share two cores). docs/performance.md has the rates "
            "these loads reach.",
            "",
        ]
        write_atomic(args.doc, "\n".join(head + body))
    return 0


if __name__ == "__main__":
    sys.exit(main())
