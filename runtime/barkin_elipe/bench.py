"""Barkin & Elipe benchmark (part of `make bench`): everything printed is measured in this run.

1. Derive time of the eps-series for N = 3, 4, 5, 6: ``derive.barkin_elipe.unrestricted.
   series_solution(N)`` in a fresh subprocess each (no cache), wall time; and the size of the
   result (operation count), to show how it grows with N.
2. Per-call time of the generated series kernel (order 3): numpy (``series_coefficients_packed``,
   one scalar call; and per point in one vectorised call on 100 000 points) and C
   (``be_series_coefficients_packed`` called 1e6 times from a small C driver compiled here with
   the loader's flags, clock_gettime; and through ctypes, which adds the call overhead).

    python -m runtime.barkin_elipe.bench [--orders 3 4 5 6] [--quick]
"""
from __future__ import annotations

import argparse
import ctypes
import json
import subprocess
import sys
import time

import numpy as np

from ..loader import REPO_ROOT, load_python
from ..timing import best_time, format_scalar_table, scalar_call_table, time_c_driver

_DERIVE_SNIPPET = r"""
import json, sys, time
import sympy as sp
t = time.perf_counter()
from derive.barkin_elipe import unrestricted as UN
sol = UN.series_solution({N})
dt = time.perf_counter() - t
print(json.dumps({{"seconds": dt, "ops": int(sum(sp.count_ops(v) for v in sol.values()))}}))
"""

_DRIVER = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>
#include "barkin_elipe.h"
int main(void)
{
    double c[%(K)d], out[%(M)d], acc = 0.0, psi0 = 0.3;
    struct timespec t0, t1;
    long i, n = %(CALLS)ld;
    for (i = 0; i < %(K)d; ++i) c[i] = 0.01 * (double)(i + 1);
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (i = 0; i < n; ++i) {
        be_series_coefficients_packed(psi0 + 1e-9 * (double)i, 0.5, c, out);
        acc += out[2];
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("%%.6e %%.17g\n", ((t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec)) / (double)n, acc);
    return 0;
}
"""


def derive_times(orders):
    out = {}
    for N in orders:
        t = time.perf_counter()
        proc = subprocess.run([sys.executable, "-c", _DERIVE_SNIPPET.format(N=N)], cwd=REPO_ROOT,
                              capture_output=True, text=True, check=True)
        res = json.loads(proc.stdout.strip().splitlines()[-1])
        res["wall_with_import"] = time.perf_counter() - t
        out[N] = res
    return out


def numpy_times(be, n_vec=100_000, repeat=5):
    K = len(be.SERIES_COEFFICIENTS)
    rng = np.random.default_rng(0)
    coeffs = rng.uniform(-1, 1, K)
    t_scalar = _per_call(lambda: be.series_coefficients_packed(0.3, 0.5, coeffs), 200, repeat)
    psi0 = rng.uniform(0, 6.28, n_vec)
    cv = np.broadcast_to(coeffs, (n_vec, K))
    t_vec = _per_call(lambda: be.series_coefficients_packed(psi0, 0.5, cv), 1, repeat) / n_vec
    return t_scalar, t_vec


def _per_call(fn, n, repeat):
    """Best time [s] per call of ``fn`` called n times in a row (runtime.timing.best_time)."""
    return best_time(lambda: [fn() for _ in range(n)], repeat)[0] / n


def c_times(be, calls=1_000_000):
    K, M = len(be.SERIES_COEFFICIENTS), 3 * be.SERIES_ORDER
    per_call = time_c_driver(_DRIVER % {"K": K, "M": M, "CALLS": calls}, "barkin_elipe")
    from ..ckernels import load
    fn = load("barkin_elipe").series_coefficients_packed.raw     # typed from generated/kernels.json
    dp = ctypes.POINTER(ctypes.c_double)
    c = np.linspace(0.01, 0.2, K)
    out = np.zeros(M)
    cp, op = c.ctypes.data_as(dp), out.ctypes.data_as(dp)
    t_ctypes = _per_call(lambda: fn(0.3, 0.5, cp, op), 20000, 3)
    return per_call, t_ctypes


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m runtime.barkin_elipe.bench", description=__doc__.splitlines()[0])
    ap.add_argument("--orders", type=int, nargs="+", default=[3, 4, 5, 6])
    ap.add_argument("--quick", action="store_true", help="orders 3 4 only, fewer C calls")
    a = ap.parse_args(argv)
    orders = [3, 4] if a.quick else a.orders
    if any(N < 1 for N in orders):
        ap.error("orders must be >= 1")
    be = load_python("barkin_elipe")
    print("Barkin & Elipe (1994): eps-series of the unrestricted stationary solution")
    print("\n  derive time of series_solution(N) (fresh process each; ops = size of p_k, r_k, psi_k)")
    dts = derive_times(orders)
    prev = None
    for N in orders:
        r = dts[N]
        growth = f"  x{r['seconds'] / prev:5.1f} vs N-1" if prev else ""
        print(f"    N = {N}:  {r['seconds']:7.2f} s  (with imports {r['wall_with_import']:6.2f} s), {r['ops']:6d} ops{growth}")
        prev = r["seconds"]
    print(f"\n  generated series kernel, order {be.SERIES_ORDER} ({len(be.SERIES_COEFFICIENTS)} coefficients in, {3 * be.SERIES_ORDER} out)")
    ts, tv = numpy_times(be)
    cc, ct = c_times(be, calls=200_000 if a.quick else 1_000_000)
    print(f"    C, direct call from C (driver)      : {cc * 1e9:9.1f} ns/call")
    print(f"    C, through ctypes                   : {ct * 1e9:9.1f} ns/call")
    print(f"    numpy, one scalar call              : {ts * 1e9:9.1f} ns/call")
    print(f"    numpy, vectorised (100000 points)   : {tv * 1e9:9.1f} ns/point")
    print(f"    ratio numpy scalar / C direct       : {ts / cc:9.0f}x")
    rows, per_op = scalar_call_table("barkin_elipe")
    print()
    print("\n".join(format_scalar_table(rows, per_op)))


if __name__ == "__main__":
    main()
