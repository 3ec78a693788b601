"""Benchmarks of the regular precessions (``make bench``): the 1000 x 1000 map of the cylindrical
family in C (Taylor coefficients and the normal form included; target <= 10 s on one core, i.e.
<= 10 us per point), measured side by side with the per-point cost of the general Python
normaliser (runtime.normal_form.kovalev_savchenko on the Taylor coefficients of the generated
taylor kernel).

    python -m runtime.regular_precessions.bench [--quick]
"""
from __future__ import annotations

import argparse
import sys
import time

import numpy as np

from ..timing import machine_summary, time_c_driver

_DRIVER = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "regular_precessions.h"
int main(void) {
    const long n = %(N)d;
    double *a = malloc(n * sizeof(double)), *b = malloc(n * sizeof(double)), *out = malloc(14 * n * sizeof(double));
    for (long i = 0; i < n; i++) {
        a[i] = 0.05 + 1.95 * ((double)(i / %(SIDE)d) + 0.5) / %(SIDE)d.0;
        b[i] = -3.0 + 6.0 * ((double)(i %% %(SIDE)d) + 0.5) / %(SIDE)d.0;
    }
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    rp_cylindrical_normal_form_n(n, a, b, out);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double s = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    double chk = 0.0;
    for (long i = 0; i < 14 * n; i++) if (out[i] == out[i]) chk += out[i];
    printf("%%.6e %%g\n", s / (double)n, chk);
    free(a); free(b); free(out);
    return 0;
}
"""


def c_map_seconds_per_point(side=1000):
    return time_c_driver(_DRIVER % {"N": side * side, "SIDE": side}, "regular_precessions")


def full_map_seconds(side=1000):
    """The whole map as the CLI computes it (C kernel through ctypes + the numpy classification)."""
    from .maps import precession_map
    t0 = time.perf_counter()
    precession_map("cylindrical", n=side, backend="c")
    return time.perf_counter() - t0


def normaliser_seconds_per_point(n_points=50):
    """runtime.normal_form.kovalev_savchenko per point on gyroscopic cylindrical points."""
    from ..normal_form import kovalev_savchenko
    from .verdict import taylor
    rng = np.random.default_rng(0)
    pts = [(float(rng.uniform(0.9, 1.8)), float(rng.uniform(-2.5, -0.5))) for _ in range(n_points)]
    tays = [taylor("cylindrical", a, b) for a, b in pts]
    t0 = time.perf_counter()
    for t in tays:
        kovalev_savchenko(t)
    return (time.perf_counter() - t0) / n_points


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m runtime.regular_precessions.bench", description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a 300 x 300 map (smoke test)")
    a = ap.parse_args(argv)
    side = 300 if a.quick else 1000
    print("Regular precessions: the cylindrical map in C against the general Python normaliser\n")
    c = c_map_seconds_per_point(side)
    full = full_map_seconds(side)
    py = normaliser_seconds_per_point(20 if a.quick else 50)
    print(f"  C batch kernel rp_cylindrical_normal_form_n, {side} x {side} points: {c * 1e6:8.3f} us/point "
          f"({c * side * side:.2f} s for the map; target 10 us/point, 10 s for 1000 x 1000: "
          f"{c / 1e-5:.3f} x target)")
    print(f"  whole map as the CLI computes it (ctypes + numpy classification): {full:.2f} s "
          f"({full / (side * side) * 1e6:.3f} us/point)")
    print(f"  general Python normaliser (kovalev_savchenko on the Taylor coefficients): {py * 1e3:8.3f} ms/point")
    print(f"  ratio normaliser / C kernel: {py / c:10.0f} x")
    m = machine_summary()
    print(f"\nmachine: {m['cpu']} ({m['cores']} cores); numpy {m['numpy']}; cc: {m['cc']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
