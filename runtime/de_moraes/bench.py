"""de Moraes et al. (2009) benchmark (part of `make bench`): everything printed is measured in
this run, side by side.

1. Derive time and size of F1 for e-orders 1, 2, 3: derive.de_moraes.potential.f1_real_terms(N)
   in a fresh subprocess each (no cache); the number of real Fourier terms of h1 and h2.
2. The normaliser (runtime.normal_form.normal_form) at orders 4, 6, 8 on the Taylor expansion
   of F at one state (Table 6, point 1, a centre-centre point once the linear terms are dropped:
   the model has no regular
   equilibrium, registry entry dm:sec7-equilibria); degrees above the committed derivative
   kernels (4) are taken as zero unless `make derive DM_TAYLOR_ORDER=N` built them.
3. One full stability verdict for one satellite: the equilibrium search (200 starts) at the
   printed L1 of Table 4, plus the analysis of one point.
4. The generated F1 kernel per point: C (a driver compiled here with the loader's flags), numpy
   (one vectorised call), against sympy.lambdify of the uncollected Fourier expression of F1
   (derive.de_moraes.potential.f1_expression) on the same points.

    python -m runtime.de_moraes.bench [--quick]
"""
from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import time

import numpy as np

from ..loader import REPO_ROOT, load_python
from ..timing import best_time, format_scalar_table, machine_summary, scalar_call_table, time_c_driver

_DERIVE_SNIPPET = r"""
import json, time
t = time.perf_counter()
from derive.de_moraes import potential
terms = potential.f1_real_terms({N})
print(json.dumps({{"seconds": time.perf_counter() - t, "h1": len(terms[0]), "h2": len(terms[1])}}))
"""

_DRIVER = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>
#include "de_moraes.h"
int main(void) {
    volatile double sink = 0.0;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (long k = 0; k < %(CALLS)d; k++) {
        double l2 = 0.1 + 1e-6 * (double)k;
        sink += dm_gravity_gradient_F1(120.0, 400.0, 190.0, 0.4, l2, -0.55, 0.0, 0.3, 0.2, 6959640.0, 0.0167,
                                       0.5533, 394990.0, 380000.0, 103070.0, 3.986004418e14);
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("%%.6e %%g\n", ((t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec)) / %(CALLS)d, sink);
    return 0;
}
"""


def derive_f1(orders):
    out = {}
    for N in orders:
        p = subprocess.run([sys.executable, "-c", _DERIVE_SNIPPET.format(N=N)], cwd=REPO_ROOT,
                           capture_output=True, text=True, check=True)
        out[N] = json.loads(p.stdout.strip().splitlines()[-1])
    return out


def normaliser_times(orders=(4, 6, 8), repeat=3):
    from ..normal_form import normal_form
    from . import satellites as S, stability as ST
    sat = S.paper_satellite(6)           # Table 6, point 1: a centre-centre point (linear terms dropped)
    pt = (7.14211e-7 * 1e6, 5.08332e-6 * 1e6, 1.14306e-6 * 1e6, math.radians(-1.464), math.radians(-264.6))
    with np.errstate(all="ignore"):
        taylor = {e: c for e, c in ST.taylor_coefficients(sat, *pt, order=ST.available_order()).items() if sum(e) >= 2}
    out = {}
    for order in orders:
        try:
            t, _ = best_time(lambda: normal_form(taylor, order), repeat)
            out[order] = t
        except ValueError as exc:          # a resonance below that order
            out[order] = f"n/a ({exc})"
    return out, ST.available_order()


def dense_normaliser_times(orders=(4, 6, 8), repeat=3, seed=3):
    """The normaliser's worst case: every monomial of degrees 2..N present (random coefficients,
    a stable non-resonant H2 with omega ~ 1.3, 0.7); targets < 1 s for orders 4 and 6, ~2 s for 8."""
    import random
    from ..normal_form import normal_form
    from common import lie_series as ls
    out = {}
    for N in orders:
        rng = random.Random(seed)
        H = {(2, 0, 0, 0): 0.65, (0, 2, 0, 0): 0.65, (0, 0, 2, 0): 0.35, (0, 0, 0, 2): 0.35}
        for d in range(2, N + 1):
            for e in ls.monomials(4, d):
                H[e] = H.get(e, 0.0) + (0.05 if d == 2 else 0.5) * rng.uniform(-1, 1)
        out[N], _ = best_time(lambda: normal_form(H, N), repeat)
    return out


def verdict_time():
    from . import satellites as S, stability as ST
    sat = S.paper_satellite(4)
    L1 = 3.82102e-6 * 1e6
    t0 = time.perf_counter()
    with np.errstate(all="ignore"):
        found = ST.verdicts(sat, L1, n_starts=200)
    t_search = time.perf_counter() - t0
    pt = (L1, 4.45568e-6 * 1e6, 4.25629e-6 * 1e6, math.radians(-49.44), math.radians(209.6))
    with np.errstate(all="ignore"):
        t_point, _ = best_time(lambda: ST.analyse_point(sat, *pt, require_equilibrium=False), 5)
    return t_search, len(found), t_point


def f1_times(n_points=20000, calls=200000):
    import sympy as sp
    from derive.de_moraes import potential
    from derive.de_moraes.symbols import A, B, C, II2, J2, a, e, g, h, i_orb, l, l1, l2, l3, mu
    dm = load_python("de_moraes")
    rng = np.random.default_rng(0)
    P = dict(L1=120.0, L2=400.0, L3=190.0, l1=0.4, l3=-0.55, l=0.0, g=0.3, h=0.2, a=6959640.0, e=0.0167,
             i=0.5533, A=394990.0, B=380000.0, C=103070.0, mu=3.986004418e14)
    l2v = rng.uniform(0, 2 * math.pi, n_points)
    t_np, f_np = best_time(lambda: dm.gravity_gradient_F1(P["L1"], P["L2"], P["L3"], P["l1"], l2v, P["l3"], P["l"], P["g"],
                                                          P["h"], P["a"], P["e"], P["i"], P["A"], P["B"], P["C"], P["mu"]), 5)
    t0 = time.perf_counter()
    expr = potential.f1_expression(1)
    f = sp.lambdify([l, g, h, i_orb, l1, l2, l3, J2, II2, A, B, C, mu, a, e], expr, modules="numpy")
    t_build = time.perf_counter() - t0
    J = math.acos(P["L1"] / P["L2"])
    II = math.acos(P["L3"] / P["L2"])
    t_ld, f_ld = best_time(lambda: f(P["l"], P["g"], P["h"], P["i"], P["l1"], l2v, P["l3"], J, II, P["A"], P["B"], P["C"],
                                     P["mu"], P["a"], P["e"]), 3)
    agree = float(np.max(np.abs(np.asarray(f_np) - f_ld)) / np.max(np.abs(f_ld)))
    t_c = time_c_driver(_DRIVER % {"CALLS": calls}, "de_moraes")
    return {"c": t_c, "numpy": t_np / n_points, "lambdify": t_ld / n_points, "lambdify_build": t_build,
            "agreement": agree, "n_points": n_points}


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m runtime.de_moraes.bench", description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args(argv)
    print("de Moraes et al. (2009): gravity-gradient attitude Hamiltonian, normal form, verdicts\n")
    d = derive_f1((1,) if a.quick else (1, 2, 3))
    print("  derive time of F1 (fresh process each; real Fourier terms of h1, h2)")
    prev = None
    for N, r in d.items():
        grow = f"  x {r['seconds'] / prev:.1f} vs N-1" if prev else ""
        print(f"    e-order {N}: {r['seconds']:6.2f} s, {r['h1']:5d} + {r['h2']:5d} terms{grow}")
        prev = r["seconds"]
    nt, avail = normaliser_times()
    print(f"\n  normaliser (runtime.normal_form.normal_form), Table 6 point 1, Taylor degrees 2..{avail} from the kernels")
    prev = None
    for order, t in nt.items():
        if isinstance(t, str):
            print(f"    order {order}: {t}")
            continue
        grow = f"  x {t / prev:.1f} vs previous" if prev else ""
        print(f"    order {order}: {t * 1e3:8.2f} ms{grow}")
        prev = t
    dense = dense_normaliser_times(orders=(4, 6) if a.quick else (4, 6, 8))
    print("  normaliser, dense H (every monomial of degrees 2..N; targets 1 s, 1 s, 2 s): "
          + ", ".join(f"order {k}: {v:.3f} s ({v / (2.0 if k == 8 else 1.0):.2f} x target)" for k, v in dense.items()))
    ts, nfound, tp = verdict_time()
    print(f"\n  one full verdict, Table 4 satellite at its printed L1: search {ts:.2f} s (200 starts, {nfound} regular "
          f"equilibria: none exist), one point analysed {tp * 1e3:.2f} ms")
    ft = f1_times(n_points=5000 if a.quick else 20000, calls=50000 if a.quick else 200000)
    print("\n  F1 kernel per point")
    print(f"    C, direct call (driver)             : {ft['c'] * 1e9:10.1f} ns")
    print(f"    numpy, vectorised ({ft['n_points']} points)  : {ft['numpy'] * 1e9:10.1f} ns/point")
    print(f"    sympy.lambdify, uncollected series  : {ft['lambdify'] * 1e9:10.1f} ns/point  (build {ft['lambdify_build']:.1f} s)")
    print(f"    ratio lambdify / numpy              : {ft['lambdify'] / ft['numpy']:10.1f}x")
    print(f"    ratio lambdify / C                  : {ft['lambdify'] / ft['c']:10.1f}x")
    print(f"    agreement numpy vs lambdify         : {ft['agreement']:.1e} (relative)")
    rows, per_op = scalar_call_table("de_moraes")
    print()
    print("\n".join(format_scalar_table(rows, per_op)))
    m = machine_summary()
    print(f"\nmachine: {m['cpu']} ({m['cores']} cores); numpy {m['numpy']}; cc: {m['cc']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
