"""Side-by-side benchmark: generated stability criterion vs. eigenvalues of D (``make bench``).

    python -m runtime.wang_gui_xu.bench [--quick] [--json PATH] [--n N] [--n-eig M] [--repeat K]
                            [--seed S] [--tol T] [--block B] [--no-derive] [--run-tests]

Everything printed is measured in this one run (nothing is hard-coded):

1. Time per point of the linear-stability test at the relative equilibrium (21) on a
   realistic batch: N points drawn uniformly from the paper's sigma square (44), spread
   evenly over the 15 (J2, Ixx/m) cases of (41), (43) and shuffled; moments from (42)
   (``runtime.wang_gui_xu.inertia.inertia_from_sigmas``, m = 1 kg), R_e from (17) by
   ``runtime.wang_gui_xu.orbit.solve_Re`` beforehand (not timed); all 7 inputs are prebuilt
   contiguous float64 arrays, so no broadcasting copy is timed.
     a. generated C kernel, batch form: ``load_c().linearly_stable_n`` (one call, whole batch);
     b. generated numpy kernel ``linearly_stable`` (one call, whole batch);
     c. ``numpy.linalg.eigvals`` of the 12x12 D = ``system_matrix(mu, Omega, Re, ...)`` with
        Omega = sqrt(omega_e_squared(...)), on prebuilt matrices (building not timed), on the
        first M points of the batch (a sub-batch, eigvals is slow); verdict "stable" iff
        max Re(lambda) <= tol * max|lambda| (per point, relative tolerance ``--tol``).
   time.perf_counter, best of K repeats after one warm-up call, ns per point.  Ratios
   eigvals/C and eigvals/numpy against the targets C >= 1000x, numpy >= 50x.
   Diagnostics without target: the raw ctypes call (no wrapper conversions), the numpy
   kernel evaluated in cache-sized blocks, the setup steps.
   Size sweep of the numpy kernel (issue 21): linearly_stable at 1e3, 4096, 8192, 1e4, 16384,
   3e4, 1e5, 1e6, 1e7 points (the batch tiled; --quick: up to 1e5), per point: CPU time of
   the process (time.process_time) and wall time, best of k, and the ratio to eigvals per
   point measured in the same run with the same clock (eigvals timed before and after the
   sweep, the faster kept: the ratios are not flattered by a slow moment of eigvals).
   Targets, judged on CPU time (on a shared machine the wall time of a long call also counts
   the time spent waiting for a core, which short calls dodge): >= 100x eigvals at every size
   from 4096 points (below that the fixed cost of the numpy calls dominates: reported, no
   target), and per-point time within 1.5x of the best one at every size from 1e4 points.
   The 1-minute load average is printed before and after.  Diagnostic: the per-point time at
   1e6 points (--quick: 1e5) for several BLOCK sizes.
2. Operation count (after CSE) of the generated kernels, parsed from the docstrings of the
   generated module and cross-checked against the C header comments.
3. Wall time of the derivation: cold = ``python -m derive --force --out <fresh tmpdir>``;
   no-op = ``python -m derive`` on an up-to-date output (run twice, the second reported).
   generated/ is never written: if ``derive.core.build.up_to_date('generated')`` is false
   the no-op is skipped with a message; otherwise it runs with ``--out`` pointing at a
   temporary copy of generated/ (same up-to-date check over the same input tree, so the
   same code path as `make derive`, but a concurrent edit of derive/ cannot make it
   rewrite generated/).  Targets: cold <= 60 s, no-op <= 2 s.
4. One-line machine summary (CPU, cores, numpy, compiler).
5. Budget (issue 21): one summary of the test loop (the wall time of the last full `make test`,
   recorded by tests/loop_timing.py in build/timings/test-loop.json, with its date; --run-tests
   runs the suite first to measure it; target <= 180 s), cold and no-op derive, and the numpy
   sweep, each marked OK or MISS against its target.
"""
from __future__ import annotations

import argparse
import json
import re
import sys
import time
from pathlib import Path

import numpy as np

from ..loader import REPO_ROOT, find_c_compiler
from ..timing import (best_time, best_times, format_scalar_table, load_average, machine_summary,
                      read_test_loop, run_test_loop, scalar_call_table, time_derive)
from . import constants as C
from .ckernels import load_c, load_python
from .inertia import inertia_from_sigmas, physical_mask
from .orbit import solve_Re

__all__ = ["main", "run", "make_batch", "best_time", "op_counts", "machine_summary", "size_sweep",
           "budget", "TARGET_C", "TARGET_NUMPY", "TARGET_DERIVE_COLD_S", "TARGET_DERIVE_NOOP_S",
           "TARGET_TEST_LOOP_S", "SWEEP_SIZES", "TARGET_SWEEP_RATIO", "TARGET_SWEEP_FLAT"]

#: Targets of the issue: per-point speed-up over batched eigvals, derive wall times.
TARGET_C = 1000.0
TARGET_NUMPY = 50.0
TARGET_DERIVE_COLD_S = 60.0
TARGET_DERIVE_NOOP_S = 2.0
#: the whole suite, `make test` (issue 21)
TARGET_TEST_LOOP_S = 180.0

#: The numpy size sweep (issue 21): sizes, and the targets on the per-point CPU time: at least
#: TARGET_SWEEP_RATIO x eigvals from SWEEP_RATIO_FROM points on, within TARGET_SWEEP_FLAT x the
#: best per-point time of the sizes from SWEEP_FLAT_FROM points on.
SWEEP_SIZES = (1000, 4096, 8192, 10_000, 16384, 30_000, 100_000, 1_000_000, 10_000_000)
QUICK_SWEEP_SIZES = tuple(n for n in SWEEP_SIZES if n <= 100_000)
TARGET_SWEEP_RATIO = 100.0
SWEEP_RATIO_FROM = 4096
TARGET_SWEEP_FLAT = 1.5
SWEEP_FLAT_FROM = 10_000

FULL = dict(n=200_000, n_eig=20_000, repeat=5)
QUICK = dict(n=20_000, n_eig=2_000, repeat=1)

#: Kernels whose operation counts are reported (criterion first).
OPCOUNT_KERNELS = ("linearly_stable", "equilibrium_char_coeffs", "omega_e_squared",
                   "system_matrix")
_OPCOUNT_RE = re.compile(r"Operation count \(after CSE\):\s*(\d+)")


# ------------------------------------------------------------------------------ helpers

def make_batch(n, seed=0, m=1.0):
    """N points of the paper's case study: (J2, Ixx/m) cycling over the 15 cases of
    (41) x (43) then shuffled, (sigma_x, sigma_y) uniform on the square (44); moments from
    (42), R_e from (17) (largest root, ``solve_Re``).  Non-physical points and points
    without a root of (17) are dropped (none expected inside the square).

    Returns (dict of 7 contiguous float64 input arrays mu, Re, eps, m, Ixx, Iyy, Izz,
    dict of metadata incl. the setup time of solve_Re [s])."""
    rng = np.random.default_rng(seed)
    cases = [(j2, a) for j2 in C.J2_VALUES for a in C.IXX_OVER_M_VALUES]
    ci = rng.permutation(np.arange(n) % len(cases))
    J2 = np.array([c[0] for c in cases])[ci]
    a = np.array([c[1] for c in cases])[ci]
    sx = rng.uniform(*C.SIGMA_RANGE, size=n)
    sy = rng.uniform(*C.SIGMA_RANGE, size=n)
    Ixx, Iyy, Izz = inertia_from_sigmas(a, sx, sy, m=m)
    eps = J2 * C.A_E * C.A_E          # = eps_of_J2(J2) elementwise
    ok = physical_mask(Ixx, Iyy, Izz)
    mu = np.full(n, C.GM1)
    mm = np.full(n, float(m))
    t0 = time.perf_counter()
    Re = np.full(n, np.nan)
    Re[ok] = solve_Re(C.GM1, C.OMEGA_E, eps[ok], m, Ixx[ok], Iyy[ok], Izz[ok],
                      nan_if_no_root=True)
    t_solve = time.perf_counter() - t0
    ok &= np.isfinite(Re)
    arrs = {k: np.ascontiguousarray(v[ok], dtype=np.float64)
            for k, v in (("mu", mu), ("Re", Re), ("eps", eps), ("m", mm),
                         ("Ixx", Ixx), ("Iyy", Iyy), ("Izz", Izz))}
    meta = {"n_drawn": int(n), "n_dropped": int(n - ok.sum()), "seed": int(seed),
            "m_kg": float(m), "solve_Re_s": t_solve, "case": ci[ok]}
    return arrs, meta


def op_counts(py_module, header_path):
    """{kernel: {"python": N, "c_header": N or None}} parsed from the generated docstrings
    and the comments of the generated C header."""
    header = Path(header_path).read_text() if Path(header_path).is_file() else ""
    out = {}
    for name in OPCOUNT_KERNELS:
        fn = getattr(py_module, name, None)
        m = _OPCOUNT_RE.search((fn.__doc__ or "") if fn is not None else "")
        # The header comment block of wgx_<name> ends with the count, just before the prototype.
        hm = re.search(r"\*\s*wgx_%s:(?:(?!\*/).)*?Operation count \(after CSE\):\s*(\d+)"
                       % re.escape(name), header, re.S)
        out[name] = {"python": int(m.group(1)) if m else None,
                     "c_header": int(hm.group(1)) if hm else None}
    return out


# ------------------------------------------------------------------------------ the bench

def run(n, n_eig, repeat, seed=0, tol=1e-8, block=16384, derive=True, quick=False,
        progress=None, run_tests=False):
    """Run every measurement; return the result dict (what --json writes)."""
    say = progress or (lambda msg: None)
    py = load_python()
    c_err = None
    try:
        ck = load_c()
    except (RuntimeError, FileNotFoundError) as exc:
        ck, c_err = None, str(exc)

    say(f"building the batch (N = {n}) and solving R_e ...")
    arrs, meta = make_batch(n, seed=seed)
    args = tuple(arrs[k] for k in ("mu", "Re", "eps", "m", "Ixx", "Iyy", "Izz"))
    N = args[0].size
    n_eig = min(int(n_eig), N)
    t = {}                                    # ns per point
    say("timing the generated C kernel ...")
    if ck is not None:
        s, stable_c = best_time(lambda: ck.linearly_stable_n(*args), repeat)
        t["c_batch"] = s / N * 1e9
        import ctypes
        dp = ctypes.POINTER(ctypes.c_double)
        raw_out = np.zeros(N, dtype=np.float64)        # the kernel writes a 1.0/0.0 mask
        ptrs = [a.ctypes.data_as(dp) for a in args]
        optr = raw_out.ctypes.data_as(dp)
        raw = ck.linearly_stable_n.raw          # the ctypes function, typed from kernels.json
        s, _ = best_time(lambda: raw(N, *ptrs, optr), repeat)
        t["c_raw_ctypes"] = s / N * 1e9
        if not np.array_equal(raw_out != 0, stable_c):
            raise AssertionError("raw C call and loader.linearly_stable_n disagree")
    else:
        stable_c = None
        t["c_batch"] = t["c_raw_ctypes"] = None

    say("timing the generated numpy kernel ...")
    s, stable_np = best_time(lambda: py.linearly_stable(*args), repeat)
    stable_np = np.asarray(stable_np, dtype=bool)
    t["numpy"] = s / N * 1e9

    def blocked():
        r = np.empty(N, dtype=bool)
        for i in range(0, N, block):
            r[i:i + block] = py.linearly_stable(*(a[i:i + block] for a in args))
        return r
    s, stable_blk = best_time(blocked, repeat)
    t["numpy_blocked"] = s / N * 1e9
    if not np.array_equal(stable_blk, stable_np):
        raise AssertionError("blocked and whole-array numpy kernel disagree")

    say(f"building {n_eig} system matrices D and timing eigvals ...")
    sub = tuple(a[:n_eig] for a in args)
    mu_s, Re_s, eps_s, m_s, Ixx_s, Iyy_s, Izz_s = sub
    t0 = time.perf_counter()
    Omega = np.sqrt(py.omega_e_squared(*sub))
    D = np.ascontiguousarray(py.system_matrix(mu_s, Omega, Re_s, eps_s, m_s, Ixx_s, Iyy_s, Izz_s))
    t_build = time.perf_counter() - t0
    s, s_cpu, ev = best_times(lambda: np.linalg.eigvals(D), repeat)
    t["eigvals"] = s / n_eig * 1e9
    t["eigvals_cpu"] = s_cpu / n_eig * 1e9
    t["setup_system_matrix"] = t_build / n_eig * 1e9
    t["setup_solve_Re"] = meta["solve_Re_s"] / N * 1e9

    maxre = ev.real.max(axis=-1)
    scale = np.abs(ev).max(axis=-1)
    rel = maxre / scale
    stable_eig = rel <= tol
    crit_sub = stable_c[:n_eig] if stable_c is not None else stable_np[:n_eig]
    verdicts = {
        "n_sub": n_eig,
        "tol_rel": tol,
        "rule": "stable iff max Re(lambda) <= tol * max|lambda|",
        "agreement_c_eigvals": (float(np.mean(stable_c[:n_eig] == stable_eig))
                                if stable_c is not None else None),
        "agreement_numpy_eigvals": float(np.mean(stable_np[:n_eig] == stable_eig)),
        "agreement_c_numpy_full": (float(np.mean(stable_c == stable_np))
                                   if stable_c is not None else None),
        "stable_fraction_criterion_full": float(np.mean(stable_np)),
        "stable_fraction_eigvals_sub": float(np.mean(stable_eig)),
        # separation of the eigenvalue verdict: how close either class comes to the tolerance
        "max_rel_re_where_criterion_stable": (float(rel[crit_sub].max())
                                              if crit_sub.any() else None),
        "min_rel_re_where_criterion_unstable": (float(rel[~crit_sub].min())
                                                if (~crit_sub).any() else None),
    }

    ratios = {"eigvals_over_c": (t["eigvals"] / t["c_batch"]) if t["c_batch"] else None,
              "eigvals_over_numpy": t["eigvals"] / t["numpy"],
              "eigvals_over_numpy_blocked": t["eigvals"] / t["numpy_blocked"]}
    targets = {
        "c": {"target_ratio": TARGET_C, "ratio": ratios["eigvals_over_c"],
              "pass": bool(ratios["eigvals_over_c"] is not None
                           and ratios["eigvals_over_c"] >= TARGET_C)},
        "numpy": {"target_ratio": TARGET_NUMPY, "ratio": ratios["eigvals_over_numpy"],
                  "pass": bool(ratios["eigvals_over_numpy"] >= TARGET_NUMPY)},
    }

    res = {
        "config": {"quick": bool(quick), "n": N, "n_eig": n_eig, "repeat": int(repeat),
                   "seed": int(seed), "block": int(block), "tol_rel": tol,
                   "n_drawn": meta["n_drawn"], "n_dropped": meta["n_dropped"],
                   "m_kg": meta["m_kg"], "cases": 15,
                   "c_library": str(ck.path) if ck is not None else None,
                   "c_error": c_err},
        "timings_ns_per_point": t,
        "ratios": ratios,
        "targets": targets,
        "verdicts": verdicts,
        "op_counts": op_counts(py, REPO_ROOT / "generated" / "c" / "wang_gui_xu.h"),
        "machine": machine_summary(),
    }
    say("size sweep of the numpy kernel (per point, peak extra memory) ...")
    res["size_sweep"] = size_sweep(py, args, lambda k: best_times(lambda: np.linalg.eigvals(D), k),
                                   n_eig, (t["eigvals"], t["eigvals_cpu"]), quick=quick)
    say("scalar calls ...")
    rows, per_op = scalar_call_table("wang_gui_xu")
    res["scalar_calls"] = {"rows": rows, "plain_float_op_s": per_op}
    if derive:
        say("timing `python -m derive` (cold, then no-op) ...")
        d = time_derive()
        d["target_cold_s"] = TARGET_DERIVE_COLD_S
        d["target_noop_s"] = TARGET_DERIVE_NOOP_S
        d["cold_pass"] = bool(d["cold_s"] is not None and d["cold_s"] <= TARGET_DERIVE_COLD_S)
        d["noop_pass"] = (None if d["noop_s"] is None
                          else bool(d["noop_s"] <= TARGET_DERIVE_NOOP_S))
        res["derive"] = d
    else:
        res["derive"] = None
    if run_tests:
        say("running the whole suite (as `make test`) to measure the test loop ...")
        status, rec = run_test_loop()
        if rec is None:
            say(f"the suite ended with exit status {status} and recorded no time")
    res["test_loop"] = read_test_loop()
    res["budget"] = budget(res, res["test_loop"])
    return res


def size_sweep(py, args, eig_times, n_eig, eig_before, quick=False):
    """numpy linearly_stable at SWEEP_SIZES points (--quick: up to 1e5; inputs: the batch tiled):
    per point the best CPU (process_time) and wall time, the peak extra memory (tracemalloc
    peak minus the output) and the ratios to eigvals per point with the same clock.  eigvals:
    ``eig_before`` (wall, cpu ns/point of the run) and ``eig_times(k)`` (best of k, seconds for
    ``n_eig`` points) measured again after the sweep; the faster of each clock is used.  Then
    the per-point time at 1e6 points (--quick: 1e5) for several BLOCK sizes."""
    import tracemalloc
    load0 = load_average()
    sizes = QUICK_SWEEP_SIZES if quick else SWEEP_SIZES
    budget_s = 0.2 if quick else 1.0              # timed seconds per size (at least 3 calls)
    rows = []
    for n in sizes:
        big = [np.resize(a, n) for a in args]
        t0 = time.perf_counter()
        py.linearly_stable(*big)                  # warm-up, and the length of one call
        one = time.perf_counter() - t0
        rep = max(3, min(50, int(budget_s / max(one, 1e-9))))
        wall, cpu, out = best_times(lambda: py.linearly_stable(*big), rep, warmup=0)
        tracemalloc.start()
        out = py.linearly_stable(*big)
        peak = tracemalloc.get_traced_memory()[1] - out.nbytes
        tracemalloc.stop()
        rows.append({"n": n, "repeat": rep, "ns_per_point": cpu / n * 1e9, "wall_ns_per_point": wall / n * 1e9,
                     "peak_extra_bytes": int(peak)})
        del big, out
    w, c, _ = eig_times(1 if quick else 3)
    eig_wall = min(eig_before[0], w / n_eig * 1e9)
    eig_cpu = min(eig_before[1], c / n_eig * 1e9)
    flat = [r["ns_per_point"] for r in rows if r["n"] >= SWEEP_FLAT_FROM]
    best = min(flat) if flat else None
    for r in rows:
        r["eigvals_over_numpy"] = eig_cpu / r["ns_per_point"]
        r["eigvals_over_numpy_wall"] = eig_wall / r["wall_ns_per_point"]
        r["ratio_pass"] = bool(r["eigvals_over_numpy"] >= TARGET_SWEEP_RATIO) if r["n"] >= SWEEP_RATIO_FROM else None
        r["over_best"] = r["ns_per_point"] / best if r["n"] >= SWEEP_FLAT_FROM else None
        r["flat_pass"] = bool(r["over_best"] <= TARGET_SWEEP_FLAT) if r["over_best"] is not None else None
        checks = [x for x in (r["ratio_pass"], r["flat_pass"]) if x is not None]
        r["pass"] = all(checks) if checks else None
    nb = 10 ** 5 if quick else 10 ** 6
    big = [np.resize(a, nb) for a in args]
    blocks = {}
    saved = py.BLOCK
    try:
        for b in (2048, 4096, 8192, 16384, 32768, 65536):
            py.BLOCK = b
            blocks[b] = best_times(lambda: py.linearly_stable(*big), 1 if quick else 2)[1] / nb * 1e9
    finally:
        py.BLOCK = saved
    return {"rows": rows, "eigvals_ns_per_point": eig_cpu, "eigvals_wall_ns_per_point": eig_wall,
            "load_before": load0[0], "load_after": load_average()[0], "cores": load0[1],
            "block_ns_per_point": blocks, "default_block": saved, "block_test_n": nb,
            "pass": all(r["pass"] for r in rows if r["pass"] is not None)}


def budget(res, test_loop):
    """The budget summary (issue 21): [(item, value text, target text, pass or None, note)]."""
    items = []
    if test_loop is None:
        items.append(("make test (full tests/)", "none recorded", f"<= {TARGET_TEST_LOOP_S:g} s", None,
                      "run `make test` (it records its wall time) or `python -m runtime.wang_gui_xu.bench --run-tests`"))
    else:
        c = test_loop.get("counts", {})
        note = (f"recorded {test_loop.get('date')}, {test_loop.get('tests')} tests"
                + (f", {c.get('failed')} failed" if c.get("failed") else "")
                + (f", commit {test_loop['commit']}" if test_loop.get("commit") else "")
                + (f", load {test_loop['load_start']} -> {test_loop['load_end']}"
                   if test_loop.get("load_start") is not None else ""))
        items.append(("make test (full tests/)", f"{test_loop['wall_s']:.1f} s", f"<= {TARGET_TEST_LOOP_S:g} s",
                      bool(test_loop["wall_s"] <= TARGET_TEST_LOOP_S), note))
    d = res.get("derive")
    if d is None:
        items.append(("cold derive", "not measured (--no-derive)", f"<= {TARGET_DERIVE_COLD_S:g} s", None, ""))
        items.append(("no-op derive", "not measured (--no-derive)", f"<= {TARGET_DERIVE_NOOP_S:g} s", None, ""))
    else:
        items.append(("cold derive", f"{d['cold_s']:.1f} s", f"<= {TARGET_DERIVE_COLD_S:g} s", d["cold_pass"],
                      "python -m derive --force --out <tmpdir>"))
        items.append(("no-op derive", "skipped" if d["noop_s"] is None else f"{d['noop_s']:.2f} s",
                      f"<= {TARGET_DERIVE_NOOP_S:g} s", d["noop_pass"], d["noop_skipped"] or ""))
    sw = res.get("size_sweep")
    if sw:
        for r in sw["rows"]:
            target = (f">= {TARGET_SWEEP_RATIO:g}x" if r["ratio_pass"] is not None else "no target")
            if r["flat_pass"] is not None:
                target += f", <= {TARGET_SWEEP_FLAT:g}x best"
            value = f"{r['ns_per_point']:.1f} ns/pt, {_fmt_ratio(r['eigvals_over_numpy'])}"
            if r["over_best"] is not None:
                value += f", {r['over_best']:.2f}x best"
            items.append((f"numpy {r['n']:,} points", value, target, r["pass"],
                          "fixed cost of a numpy call" if r["pass"] is None else ""))
    return items


# ------------------------------------------------------------------------------ report

def _fmt_ns(x):
    return "n/a" if x is None else f"{x:,.1f}"


def _fmt_ratio(x):
    return "n/a" if x is None else f"{x:,.0f}x" if x >= 10 else f"{x:.2f}x"


def _pf(ok):
    return "n/a" if ok is None else ("PASS" if ok else "MISS")


def _pct(x):
    return "n/a" if x is None else f"{100.0 * x:.3f} %"


def report(res) -> str:
    cfg, t, r, tg, v = (res["config"], res["timings_ns_per_point"], res["ratios"],
                        res["targets"], res["verdicts"])
    L = []
    L.append("Stability criterion (39)-(40) at the relative equilibrium (21) vs. eigenvalues of D (35)")
    L.append(f"batch: {cfg['n']:,} points, 15 (J2, Ixx/m) cases x uniform sigma square (44), "
             f"seed {cfg['seed']}, m = {cfg['m_kg']:g} kg; R_e solved beforehand (not timed); "
             f"best of {cfg['repeat']} after 1 warm-up" + ("  [--quick]" if cfg["quick"] else ""))
    if cfg["n_dropped"]:
        L.append(f"  ({cfg['n_dropped']} drawn points dropped: non-physical or no root of (17))")
    if cfg["c_error"]:
        L.append(f"  C kernel unavailable: {cfg['c_error'].splitlines()[0]}")
    L.append("")
    hdr = f"  {'method':<50} {'points':>9} {'ns/point':>11} {'eigvals/this':>13} {'target':>9}  result"
    L.append(hdr)
    L.append("  " + "-" * (len(hdr) - 2))
    rows = [
        ("a. generated C, loader.linearly_stable_n (1 call)", cfg["n"], t["c_batch"],
         r["eigvals_over_c"], f">={TARGET_C:g}x", _pf(tg["c"]["pass"])),
        ("b. generated numpy, linearly_stable (1 call)", cfg["n"], t["numpy"],
         r["eigvals_over_numpy"], f">={TARGET_NUMPY:g}x", _pf(tg["numpy"]["pass"])),
        ("c. numpy.linalg.eigvals, prebuilt (n,12,12) D", cfg["n_eig"], t["eigvals"],
         1.0, "", "(reference)"),
    ]
    for name, npt, ns, ratio, target, res_ in rows:
        L.append(f"  {name:<50} {npt:>9,} {_fmt_ns(ns):>11} {_fmt_ratio(ratio):>13} "
                 f"{target:>9}  {res_}")
    L.append("  diagnostics (no target):")
    diag = [
        ("   C, raw ctypes call (no wrapper conversions)", cfg["n"], t["c_raw_ctypes"],
         (t["eigvals"] / t["c_raw_ctypes"]) if t["c_raw_ctypes"] else None),
        (f"   numpy kernel in blocks of {cfg['block']}", cfg["n"], t["numpy_blocked"],
         r["eigvals_over_numpy_blocked"]),
        ("   setup: solve_Re (17), whole batch", cfg["n"], t["setup_solve_Re"], None),
        ("   setup: Omega_e + system_matrix build", cfg["n_eig"], t["setup_system_matrix"], None),
    ]
    for name, npt, ns, ratio in diag:
        L.append(f"  {name:<50} {npt:>9,} {_fmt_ns(ns):>11} "
                 f"{(_fmt_ratio(ratio) if ratio is not None else ''):>13}")
    L.append("")
    L.append(f"verdicts on the eigvals sub-batch ({v['n_sub']:,} points; eigvals verdict: "
             f"stable iff max Re(lambda) <= {v['tol_rel']:g} * max|lambda|):")
    L.append(f"  criterion (C) vs eigvals      : {_pct(v['agreement_c_eigvals'])} agree")
    L.append(f"  criterion (numpy) vs eigvals  : {_pct(v['agreement_numpy_eigvals'])} agree")
    L.append(f"  C vs numpy, whole batch       : {_pct(v['agreement_c_numpy_full'])} agree")
    sep_s = v["max_rel_re_where_criterion_stable"]
    sep_u = v["min_rel_re_where_criterion_unstable"]
    L.append(f"  stable fraction: criterion {_pct(v['stable_fraction_criterion_full'])} (batch), "
             f"eigvals {_pct(v['stable_fraction_eigvals_sub'])} (sub-batch)")
    L.append("  max Re(lambda)/max|lambda|: largest where criterion stable "
             f"{'n/a' if sep_s is None else f'{sep_s:.2e}'}, smallest where unstable "
             f"{'n/a' if sep_u is None else f'{sep_u:.2e}'}")
    L.append("")
    L.append("operation count after CSE (generated docstring / C header comment):")
    for name, oc in res["op_counts"].items():
        note = "" if oc["python"] == oc["c_header"] else "   <- MISMATCH"
        L.append(f"  {name:<26} {str(oc['python']):>6} / {str(oc['c_header']):<6}{note}")
    L.append("")
    sw = res.get("size_sweep")
    if sw:
        L.append("")
        L += sweep_report(sw, res["config"]["quick"])
    sc = res.get("scalar_calls")
    if sc:
        L.append("")
        L += format_scalar_table(sc["rows"], sc["plain_float_op_s"])
    d = res.get("derive")
    if d is None:
        L.append("derive timing: skipped (--no-derive)")
    else:
        L.append("derivation wall time (subprocess, venv python, cwd = repo root):")
        ident = d["cold_identical_to_generated"]
        L.append(f"  cold  python -m derive --force --out <fresh tmpdir> : {d['cold_s']:7.2f} s   "
                 f"target <= {d['target_cold_s']:g} s  {_pf(d['cold_pass'])}"
                 f"   (output identical to generated/: "
                 f"{'n/a' if ident is None else 'yes' if ident else 'NO'})")
        if d["noop_s"] is None:
            L.append(f"  no-op python -m derive : skipped - {d['noop_skipped']}")
        else:
            runs = ", ".join(f"{x:.2f}" for x in d["noop_runs_s"])
            L.append(f"  no-op python -m derive (2nd of {len(d['noop_runs_s'])}: {runs} s)"
                     f"       : {d['noop_s']:7.2f} s   target <= {d['target_noop_s']:g} s  "
                     f"{_pf(d['noop_pass'])}")
            L.append("        (run with --out on a copy of the up-to-date generated/, "
                     "so generated/ itself is never written)")
    L.append("")
    m = res["machine"]
    L.append(f"machine: {m['cpu']} ({m['cores']} cores, {m['machine']}); python {m['python']}; "
             f"numpy {m['numpy']}; cc: {m['cc']}")
    if res.get("budget") is not None:
        L.append("")
        L += budget_report(res["budget"], res)
    return "\n".join(L)


def _load_text(x, cores):
    return f"load {'n/a' if x is None else f'{x:.2f}'} on {cores} cores"


def sweep_report(sw, quick=False):
    L = [f"numpy linearly_stable by input size (module blocking, BLOCK = {sw['default_block']}); "
         f"{_load_text(sw['load_before'], sw['cores'])} before, {sw['load_after']:.2f} after"
         + ("  [--quick: sizes up to 1e5]" if quick else ""),
         f"  targets on the CPU time per point: >= {TARGET_SWEEP_RATIO:g}x eigvals from {SWEEP_RATIO_FROM} points, "
         f"<= {TARGET_SWEEP_FLAT:g}x the best from {SWEEP_FLAT_FROM:,} points; eigvals "
         f"{sw['eigvals_ns_per_point']:,.0f} ns/point CPU, {sw['eigvals_wall_ns_per_point']:,.0f} wall",
         f"  {'points':>10} {'CPU ns/pt':>10} {'vs eigvals':>11} {'vs best':>8} {'wall ns/pt':>11} "
         f"{'vs eigvals':>11} {'peak extra':>11}  verdict"]
    for r in sw["rows"]:
        verdict = "no target (fixed cost of a numpy call)" if r["pass"] is None else ("OK" if r["pass"] else "MISS")
        vb = "" if r["over_best"] is None else f"{r['over_best']:.2f}x"
        L.append(f"  {r['n']:>10,} {r['ns_per_point']:>10.1f} {_fmt_ratio(r['eigvals_over_numpy']):>11} {vb:>8} "
                 f"{r['wall_ns_per_point']:>11.1f} {_fmt_ratio(r['eigvals_over_numpy_wall']):>11} "
                 f"{r['peak_extra_bytes'] / 2 ** 20:>7.2f} MiB  {verdict}")
    L.append(f"  block size at {sw['block_test_n']:,} points (CPU ns/point): " + ", ".join(
        f"{b}: {v:.1f}" for b, v in sw["block_ns_per_point"].items()))
    return L


def budget_report(items, res):
    L = ["budget (issue 21): the test loop, the derivation and the numpy sweep against their targets"]
    for name, value, target, ok, note in items:
        L.append((f"  {name:<24} {value:<34} {target:<22} {'n/a' if ok is None else 'OK' if ok else 'MISS':<5}"
                  + (f" {note}" if note else "")).rstrip())
    sw = res.get("size_sweep")
    if sw:
        L.append(f"  (numpy: CPU time per point, ratio to eigvals with the same clock; "
                 f"{_load_text(sw['load_before'], sw['cores'])} during the sweep)")
    return L


def _jsonable(x):
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.generic):
        return x.item()
    return x


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m runtime.wang_gui_xu.bench",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help=f"small run: N={QUICK['n']}, eigvals sub-batch {QUICK['n_eig']}, "
                         "1 repeat (smoke test)")
    ap.add_argument("--json", metavar="PATH", help="also write the numbers as JSON")
    ap.add_argument("--n", type=int, help=f"batch size (default {FULL['n']})")
    ap.add_argument("--n-eig", type=int, help=f"eigvals sub-batch (default {FULL['n_eig']})")
    ap.add_argument("--repeat", type=int, help=f"best of K (default {FULL['repeat']})")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--tol", type=float, default=1e-8,
                    help="eigvals verdict: stable iff max Re <= tol * max|lambda| (default 1e-8)")
    ap.add_argument("--block", type=int, default=16384,
                    help="block size of the blocked numpy diagnostic (default 16384)")
    ap.add_argument("--no-derive", action="store_true", help="skip the derive timings")
    ap.add_argument("--run-tests", action="store_true",
                    help="run the whole suite first (as `make test`, ~3 min) to measure the test loop; "
                         "otherwise the budget reports the time the last full `make test` recorded")
    a = ap.parse_args(argv)
    base = QUICK if a.quick else FULL
    n = a.n if a.n is not None else base["n"]
    n_eig = a.n_eig if a.n_eig is not None else base["n_eig"]
    repeat = a.repeat if a.repeat is not None else base["repeat"]
    if n < 1 or n_eig < 1 or repeat < 1 or a.block < 1:
        ap.error("--n, --n-eig, --repeat and --block must be positive")

    def progress(msg):
        print(f"[bench] {msg}", file=sys.stderr, flush=True)

    res = run(n, n_eig, repeat, seed=a.seed, tol=a.tol, block=a.block,
              derive=not a.no_derive, quick=a.quick, progress=progress, run_tests=a.run_tests)
    print(report(res))
    if a.json:
        Path(a.json).write_text(json.dumps(_jsonable(res), indent=2, sort_keys=True) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
