"""The compiled batch kernels rp_<family>_normal_form_n through ctypes (runtime.loader builds and
caches the library)."""
from __future__ import annotations

import ctypes
import functools

import numpy as np

from ..loader import load_c_library

NOUT = 14


@functools.lru_cache(maxsize=None)
def _lib():
    return load_c_library("regular_precessions")


def normal_form(family, alpha, x):
    """(..., 14) outputs of rp_<family>_normal_form at the broadcast (alpha, x)."""
    a, b = np.broadcast_arrays(np.asarray(alpha, dtype=float), np.asarray(x, dtype=float))
    shape = a.shape
    a, b = np.ascontiguousarray(a.ravel()), np.ascontiguousarray(b.ravel())
    out = np.empty(a.size * NOUT)
    fn = getattr(_lib(), f"rp_{family}_normal_form_n")
    dp = ctypes.POINTER(ctypes.c_double)
    fn.restype = None
    fn.argtypes = [ctypes.c_long, dp, dp, dp]
    fn(a.size, a.ctypes.data_as(dp), b.ctypes.data_as(dp), out.ctypes.data_as(dp))
    return out.reshape(shape + (NOUT,))
