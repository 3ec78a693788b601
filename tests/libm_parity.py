"""Do numpy's array loops and the C library compute sin, cos, sqrt alike on this machine?

The generated C kernels call libm (glibc); the numpy modules' scalar fast path calls Python's
math module, which is the same libm in the same process; so C and the scalar path evaluate the
same operations in the same order through the same functions: bit for bit equal by
construction.  The numpy *array* path calls numpy's ufuncs, and numpy carries its own SIMD
implementations of some of them for some processors (AVX-512 loops for exp/log/sin/cos in
some numpy versions); where it uses them, its last bits may differ from libm's.  Whether it
does is checked here, on this machine, once per run: ``numpy_uses_libm()`` compares numpy's
sin, cos, sqrt with math's on 3e4 arguments (the kernels' ranges: angles up to +-50 rad, the
moduli of the de Moraes chart), bit for bit.  Tests that compare the array path with C or with
the scalar path assert exact equality when it holds and a stated bound otherwise."""
from __future__ import annotations

import functools
import math

import numpy as np

FUNCTIONS = ("sin", "cos", "sqrt")


@functools.lru_cache(maxsize=None)
def numpy_uses_libm(functions=FUNCTIONS) -> bool:
    rng = np.random.default_rng(2024)
    x = np.concatenate([rng.uniform(-50.0, 50.0, 10000), rng.uniform(-4.0, 4.0, 10000),
                        rng.uniform(0.0, 2.0, 10000)])
    for name in functions:
        got = getattr(np, name)(np.abs(x) if name == "sqrt" else x)
        ref = np.array([getattr(math, name)(abs(v) if name == "sqrt" else v) for v in x.tolist()])
        if not np.array_equal(got, ref):
            return False
    return True


def describe() -> str:
    return ("numpy's sin/cos/sqrt loops equal libm's here (array path == C bit for bit)" if numpy_uses_libm()
            else "numpy uses its own SIMD sin/cos here (array path compared with C within a bound)")
