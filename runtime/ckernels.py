"""Typed ctypes front ends of the generated C kernels of any paper, from the kernel manifest
(generated/kernels.json): no signature is typed by hand.

``load(key)`` compiles (runtime.loader, cached) and returns a :class:`CFrontEnd` whose
attribute ``<name>`` is the scalar kernel (Python floats in; a float, a bool, or a tuple of
floats out -- a matrix as an ndarray of its shape) and ``<name>_n`` the batch form (arrays
broadcast to a common shape; packed arguments with their width as last axis; returns arrays
of that shape: bool for a predicate, (..., M) or (..., rows, cols) for several outputs).
"""
from __future__ import annotations

import ctypes
import functools

import numpy as np

from . import kernel_manifest
from .loader import load_c_library

__all__ = ["load", "CFrontEnd"]

_D = ctypes.c_double
_DP = ctypes.POINTER(ctypes.c_double)


class _Scalar:
    """A scalar kernel; ``raw`` is the typed ctypes function itself (pointers for packed
    arguments and ``out``), for callers that manage their own buffers."""

    def __init__(self, fn, info):
        self.info, self._fn, self.raw = info, fn, fn
        fn.restype = {"predicate": ctypes.c_int, "value": _D, "array": None}[info.returns]
        fn.argtypes = [_DP if a.width > 1 else _D for a in info.args] + ([_DP] if info.returns == "array" else [])
        self.__doc__ = info.description

    def __call__(self, *args):
        info = self.info
        if len(args) != len(info.args):
            raise TypeError(f"{info.name}() takes {len(info.args)} arguments ({', '.join(a.name for a in info.args)}), got {len(args)}")
        cargs = []
        for a, x in zip(info.args, args):
            if a.width > 1:
                if len(x) != a.width:
                    raise ValueError(f"{info.name}: {a.name} needs {a.width} components, got {len(x)}")
                cargs.append((_D * a.width)(*[float(v) for v in x]))
            else:
                cargs.append(float(x))
        if info.returns == "predicate":
            return bool(self._fn(*cargs))
        if info.returns == "value":
            return self._fn(*cargs)
        out = (_D * info.n_out)()
        self._fn(*cargs, out)
        if len(info.shape) == 2:
            return np.array(out[:], dtype=float).reshape(info.shape)
        return tuple(out)


class _Batch:
    """A batch kernel over arrays; ``raw`` is the typed ctypes function (n, pointers...)."""

    def __init__(self, fn, info):
        self.info, self._fn, self.raw = info, fn, fn
        fn.restype = None
        fn.argtypes = [ctypes.c_long] + [_DP] * (len(info.args) + 1)
        self.__doc__ = f"{info.description} (batch form)"

    def __call__(self, *args):
        info = self.info
        if len(args) != len(info.args):
            raise TypeError(f"{info.name}_n() takes {len(info.args)} arguments, got {len(args)}")
        arrs = [np.asarray(x, dtype=np.float64) for x in args]
        # the common point shape: plain arguments broadcast as they are, packed ones without
        # their last (component) axis
        shape = np.broadcast_shapes(*[x.shape[:-1] if a.width > 1 else x.shape for a, x in zip(info.args, arrs)])
        flat = []
        for a, x in zip(info.args, arrs):
            if a.width > 1:
                if x.shape[-1:] != (a.width,):
                    raise ValueError(f"{info.name}_n: {a.name} needs last axis {a.width}, got shape {x.shape}")
                x = np.broadcast_to(x, shape + (a.width,))
            else:
                x = np.broadcast_to(x, shape)
            flat.append(np.ascontiguousarray(x, dtype=np.float64).reshape(-1))
        n = int(np.prod(shape, dtype=np.int64))
        out = np.zeros(n * info.n_out, dtype=np.float64)
        if n:
            self._fn(n, *[x.ctypes.data_as(_DP) for x in flat], out.ctypes.data_as(_DP))
        if info.returns == "predicate":
            return (out != 0).reshape(shape)           # a 1.0/0.0 mask (see the generated header)
        if info.returns == "value":
            return out.reshape(shape)
        return out.reshape(shape + tuple(info.shape))


class CFrontEnd:
    """The C kernels of one paper, typed from the kernel manifest.  ``lib`` is the ctypes.CDLL,
    ``kernels`` the manifest entries (runtime.kernel_manifest.KernelInfo) by name.  A kernel's
    symbols are looked up when it is first used (AttributeError naming the symbol if the library
    lacks it)."""

    def __init__(self, key, lib, infos):
        self.key, self.lib = key, lib
        self.kernels = {k.name: k for k in infos}

    def __getattr__(self, attr):
        kernels = self.__dict__.get("kernels", {})
        name, form = (attr[:-2], "batch") if attr.endswith("_n") and attr[:-2] in kernels else (attr, "scalar")
        if name not in kernels:
            raise AttributeError(f"{type(self).__name__} of {self.__dict__.get('key')!r} has no kernel {attr!r}")
        info = kernels[name]
        sym = info.symbols["c"][form]
        try:
            fn = getattr(self.lib, sym)
        except AttributeError as exc:
            raise AttributeError(f"{self.key}: symbol {sym} of kernel {name} not in the library ({exc})") from exc
        wrapper = _Batch(fn, info) if form == "batch" else _Scalar(fn, info)
        setattr(self, attr, wrapper)          # bound once: later calls skip __getattr__
        return wrapper

    def __dir__(self):
        return sorted(set(super().__dir__()) | {n + s for n in self.kernels for s in ("", "_n")})


@functools.lru_cache(maxsize=None)
def load(key: str) -> CFrontEnd:
    """The typed C front end of paper ``key`` (compiled and cached by runtime.loader)."""
    return CFrontEnd(key, load_c_library(key), kernel_manifest.kernels(key))
