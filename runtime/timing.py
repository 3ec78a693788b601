"""Timing helpers shared by the benchmarks of every paper (``make bench``).

  best_time       best wall time of k calls (perf_counter, gc off), after warm-up
  best_times      the same, with the best CPU time of the process (process_time) beside it
  load_average    the 1-minute load average and the number of cores (timings on a shared machine)
  read_test_loop  the wall time of the last full `make test` (recorded by tests/loop_timing.py)
  run_test_loop   run the full suite as `make test` does, then read its record
  machine_summary one line of machine facts printed with every benchmark
  time_c_driver   seconds per call of a generated C kernel, timed by a small C driver that
                  prints them (compiled with the loader's flags, best of 3 runs)
  time_derive     wall time of ``python -m derive``: cold (``--force --out <tmpdir>``, all
                  papers) and no-op (on a temporary copy of an up-to-date generated/; the
                  same up-to-date check as `make derive`, which is never run on generated/
                  itself, so a concurrent edit of derive/ cannot make it rewrite generated/)
"""
from __future__ import annotations

import filecmp
import gc
import hashlib
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from .loader import REPO_ROOT, find_c_compiler

__all__ = ["best_time", "best_times", "load_average", "machine_summary", "time_derive", "time_c_driver",
           "TEST_LOOP_RECORD", "TEST_LOOP_COMMAND", "read_test_loop", "run_test_loop"]

#: written at the end of every full run of tests/ (tests/loop_timing.py)
TEST_LOOP_RECORD = REPO_ROOT / "build" / "timings" / "test-loop.json"
#: the pytest arguments of `make test` (Makefile, target test)
TEST_LOOP_COMMAND = ("-m", "pytest", "-q", "-rs", "-n", "2", "--dist", "loadgroup", "--durations=10", "tests",
                     "--ignore=tests/mutation")


def best_time(fn, repeat, warmup=1):
    """Best wall time [s] of ``fn()`` over ``repeat`` calls (perf_counter), after
    ``warmup`` untimed calls; garbage collection is disabled while timing.
    Returns (best seconds, result of the last call)."""
    out = None
    for _ in range(warmup):
        out = fn()
    best = float("inf")
    gc_was = gc.isenabled()
    gc.disable()
    try:
        for _ in range(max(1, int(repeat))):
            t0 = time.perf_counter()
            out = fn()
            best = min(best, time.perf_counter() - t0)
    finally:
        if gc_was:
            gc.enable()
    return best, out


def best_times(fn, repeat, warmup=1):
    """(best wall time [s], best CPU time of the process [s], result of the last call) of
    ``fn()`` over ``repeat`` calls after ``warmup`` untimed ones, garbage collection disabled.
    The CPU time (time.process_time: every thread of the process) is what a call costs
    whatever else the machine runs; the wall time also counts the time the process waited for
    a core, which on a loaded machine grows with the length of the call."""
    out = None
    for _ in range(warmup):
        out = fn()
    wall = cpu = float("inf")
    gc_was = gc.isenabled()
    gc.disable()
    try:
        for _ in range(max(1, int(repeat))):
            t0, c0 = time.perf_counter(), time.process_time()
            out = fn()
            c1, t1 = time.process_time(), time.perf_counter()
            wall, cpu = min(wall, t1 - t0), min(cpu, c1 - c0)
    finally:
        if gc_was:
            gc.enable()
    return wall, cpu, out


def load_average():
    """(1-minute load average or None, number of cores): printed with every timing."""
    try:
        return os.getloadavg()[0], os.cpu_count()
    except (OSError, AttributeError):
        return None, os.cpu_count()


def read_test_loop(path=None):
    """The record of the last full test loop (dict: wall_s, date, tests, counts, exitstatus,
    commit, environment, load_start, load_end, machine), or None when none is recorded."""
    import json
    p = Path(path) if path is not None else TEST_LOOP_RECORD
    try:
        rec = json.loads(p.read_text())
    except (OSError, ValueError):
        return None
    return rec if isinstance(rec, dict) and isinstance(rec.get("wall_s"), (int, float)) else None


def run_test_loop(python=None):
    """Run the whole suite as `make test` does (TEST_LOOP_COMMAND, cwd = repository root; its
    output goes to this process's stderr), then return (exit status, the record it wrote or None)."""
    t0 = time.time()
    p = subprocess.run([python or _venv_python(), *TEST_LOOP_COMMAND], cwd=REPO_ROOT,
                       stdout=sys.stderr, stderr=sys.stderr)
    fresh = TEST_LOOP_RECORD.is_file() and TEST_LOOP_RECORD.stat().st_mtime >= t0
    return p.returncode, (read_test_loop() if fresh else None)


def _first_line(cmd):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
        return (p.stdout or p.stderr).strip().splitlines()[0]
    except Exception as exc:                                    # noqa: BLE001
        return f"unavailable ({exc.__class__.__name__})"


def machine_summary():
    """dict: cpu (model name from /proc/cpuinfo), cores, machine, python, numpy, cc."""
    cpu = None
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key = line.split(":", 1)[0].strip().lower()
            if key in ("model name", "hardware", "processor model", "cpu model"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        cc = find_c_compiler()
        cc_line = _first_line([cc, "--version"])
    except RuntimeError:
        cc_line = "no C compiler"
    return {"cpu": cpu or platform.processor() or "unknown", "cores": os.cpu_count(),
            "machine": platform.machine(), "python": platform.python_version(),
            "numpy": np.__version__, "cc": cc_line}


def _venv_python():
    cand = REPO_ROOT / ".venv" / "bin" / "python"
    return str(cand) if cand.is_file() else sys.executable


def _tree_digest(d):
    d = Path(d)
    return {str(p.relative_to(d)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(d.rglob("*")) if p.is_file()}


def _run_derive(args, python):
    t0 = time.perf_counter()
    p = subprocess.run([python, "-m", "derive", *args], cwd=REPO_ROOT,
                       capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if p.returncode != 0:
        raise RuntimeError(f"python -m derive {' '.join(args)} failed (exit {p.returncode}):\n"
                           f"{p.stdout}{p.stderr}")
    return dt, p.stderr


def time_derive(noop_runs=2):
    """Wall times [s] of the derivation (see module docstring).  Never writes generated/."""
    from derive.core.build import up_to_date

    python = _venv_python()
    gen = REPO_ROOT / "generated"
    res = {"python": python, "cold_s": None, "cold_identical_to_generated": None,
           "noop_s": None, "noop_runs_s": [], "noop_skipped": None}
    with tempfile.TemporaryDirectory(prefix="bench-derive-") as tmp:
        cold_out = Path(tmp) / "cold"
        res["cold_s"], _ = _run_derive(["--force", "--out", str(cold_out)], python)
        if gen.is_dir():
            cmp = filecmp.dircmp(cold_out, gen)
            same = (not cmp.left_only and not cmp.right_only and
                    _tree_digest(cold_out) == _tree_digest(gen))
            res["cold_identical_to_generated"] = bool(same)
        if not gen.is_dir() or not up_to_date(gen):
            res["noop_skipped"] = ("generated/ is not up to date with derive/ + templates/ "
                                   "(derive.core.build.up_to_date is False); not regenerating "
                                   "it - run `make derive`, then re-run the benchmark")
            return res
        copy = Path(tmp) / "generated"
        shutil.copytree(gen, copy)
        before = _tree_digest(copy)
        for _ in range(noop_runs):
            dt, err = _run_derive(["--out", str(copy)], python)
            res["noop_runs_s"].append(dt)
            if "is up to date" not in err or _tree_digest(copy) != before:
                res["noop_skipped"] = ("inputs changed during the benchmark: `python -m derive` "
                                       "rebuilt instead of a no-op; timing discarded")
                res["noop_runs_s"] = []
                return res
        res["noop_s"] = res["noop_runs_s"][-1]
    return res


def time_c_driver(driver_source: str, module: str, runs: int = 3) -> float:
    """Compile ``driver_source`` (a C main that prints seconds per call as its first token)
    with the loader's flags, link it with the cached object of generated/c/<module>.c
    (``loader.build_c_object``, position-independent code), run it ``runs`` times, return the
    best."""
    from .loader import CFLAGS, build_c_object, native_flags
    cc = find_c_compiler()
    gen = REPO_ROOT / "generated" / "c"
    obj = build_c_object(module)           # the loader's cached object: compiled once, shared with build_c
    with tempfile.TemporaryDirectory() as d:
        drv = Path(d) / "driver.c"
        drv.write_text(driver_source)
        exe = Path(d) / "driver"
        flags = [f for f in CFLAGS if f != "-shared"] + list(native_flags(cc))
        subprocess.run([cc, *flags, "-I", str(gen), "-o", str(exe), str(drv), str(obj), "-lm"],
                       check=True, capture_output=True, text=True)
        return min(float(subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.split()[0])
                   for _ in range(runs))


def plain_float_op_seconds(n_ops: int = 2000, repeat: int = 20) -> float:
    """Seconds per plain Python float operation (a straight-line function of n_ops alternating
    multiplications and additions, the shape of the generated scalar paths)."""
    lines = ["def f(x, y):", "    z = x"]
    for k in range(n_ops // 2):
        lines.append("    z = z * y + 1.0")
    lines.append("    return z")
    env = {}
    exec("\n".join(lines), env)                                    # noqa: S102 (our own code)
    fn = env["f"]
    t, _ = best_time(lambda: [fn(0.5, 0.999999) for _ in range(50)], repeat)
    return t / 50 / n_ops


def scalar_call_table(module: str, repeat: int = 5, seed: int = 0):
    """Per kernel of generated/python/<module>.py: (name, seconds per scalar call, operation
    count, seconds of that many plain float operations, ratio, seconds of an empty call).  The
    point is in the documented domain (tools.kernel_domains); dd operations count 20 float
    operations each.  Calls are timed as a user writes them (``_call_seconds``)."""
    import re as _re

    from tools.kernel_domains import kernel_arguments, points
    from .loader import load_python
    mod = load_python(module)
    per_op = plain_float_op_seconds()
    rng = np.random.default_rng(seed)
    rows = []
    for name, args in kernel_arguments(module):
        fn = getattr(mod, name)
        row = points(module, args, rng, 1, kernel=name)[0]
        vals, j = [], 0
        for _, w in args:
            vals.append(float(row[j]) if w == 1 else [float(c) for c in row[j:j + w]])
            j += w
        doc = fn.__doc__ or ""
        m = _re.search(r"Operation count \(after CSE\): (\d+)(?: \(\+ (\d+) double-double)?", doc)
        ops = int(m.group(1)) + 20 * int(m.group(2) or 0)
        t = _call_seconds(fn, vals, repeat)
        t0 = _call_seconds(_empty_function(len(vals)), vals, repeat)
        rows.append((name, t, ops, t0))
    # the reference measured again after the kernels, the smaller (faster) one kept: a moment of
    # machine noise then cannot make the ratios look better than they are
    per_op = min(per_op, plain_float_op_seconds())
    return [(name, t, ops, ops * per_op, t / (ops * per_op), t0) for name, t, ops, t0 in rows], per_op


def _call_seconds(fn, vals, repeat, target=2e-3):
    """Seconds per call ``fn(a0, a1, ...)`` as a user writes it (timeit loop, arguments bound
    to names: no argument splat, no list of results), best of ``repeat`` runs of at least
    ``target`` seconds each."""
    import timeit
    env = {"fn": fn, **{f"a{i}": v for i, v in enumerate(vals)}}
    timer = timeit.Timer("fn(" + ", ".join(f"a{i}" for i in range(len(vals))) + ")", globals=env)
    probe = 10
    elapsed = timer.timeit(number=probe)              # warm-up and a size estimate (not autorange:
    number = max(1, int(probe * target / max(elapsed, 1e-9)))     # it runs for 0.2 s per call)
    gc_was = gc.isenabled()
    gc.disable()
    try:
        return min(timer.repeat(repeat=max(1, int(repeat)), number=number)) / number
    finally:
        if gc_was:
            gc.enable()


def _empty_function(n_args):
    """def f(a0, ..., a<n-1>): return None -- the cost of a Python call alone (the floor of a
    scalar call, reached by no kernel however few its operations)."""
    env = {}
    params = ", ".join(f"a{i}" for i in range(n_args))
    exec(f"def f({params}):\n    return None", env)                # noqa: S102 (our own code)
    return env["f"]


def format_scalar_table(rows, per_op, target=3.0):
    lines = [f"  scalar calls (plain-float fast path) against the same number of plain Python float operations "
             f"({per_op * 1e9:.1f} ns each, measured now); target <= {target:g}x",
             f"    {'kernel':<28} {'call':>10} {'ops':>7} {'ops time':>10} {'ratio':>7}        {'empty call':>10}"]
    for name, t, ops, ref, ratio, floor in rows:
        lines.append(f"    {name:<28} {t * 1e6:8.2f} us {ops:7d} {ref * 1e6:8.2f} us {ratio:6.2f}x"
                     f"  {'PASS' if ratio <= target else 'MISS'}  {floor * 1e6:8.2f} us")
    lines.append("    (empty call: a Python function of the same arguments that returns None, called the same way;"
                 " a kernel whose operations cost less than about half of it cannot meet the target)")
    return lines
