"""Typed front ends of the generated Wang, Gui & Xu kernels: the numpy module and the C library.

Both return an object with the same function names:
  omega_e_squared(mu, Re, eps, m, Ixx, Iyy, Izz)                 Eq. (17), [1/s^2]
  char_coeffs(mu, Omega, Re, eps, m, Ixx, Iyy, Izz)  -> (A2, A0, B4, B2, B0), Eq. (38)
  equilibrium_char_coeffs(mu, Re, eps, m, Ixx, Iyy, Izz) -> (A2, A0, B4, B2, B0),
                                                       with Omega^2 from Eq. (17)
  linearly_stable(mu, Re, eps, m, Ixx, Iyy, Izz)     -> criterion (39)-(40)
Units: mu [m^3/s^2], Omega [1/s], Re [m], eps = J2 a_E^2 [m^2], m [kg], I [kg m^2].
The C object's scalar methods take Python floats; ``<name>_n`` (e.g. ``linearly_stable_n``)
take arrays.  The C signatures come from generated/kernels.json (runtime.ckernels).
Locating, compiling and caching are the shared ``runtime.loader``'s job.
"""
from __future__ import annotations

import ctypes
from pathlib import Path

from .. import kernel_manifest, loader
from ..ckernels import CFrontEnd

__all__ = ["load_python", "load_c", "CKernels", "KEY"]

#: The paper key: generated/{c,python}/wang_gui_xu.*
KEY = "wang_gui_xu"

class CKernels(CFrontEnd):
    """ctypes front end of the compiled ``generated/c/wang_gui_xu.c`` (symbols ``wgx_*``), typed
    from the kernel manifest (runtime.ckernels).

    Attributes: ``path`` (the loaded .so), ``lib`` (the ctypes.CDLL).  Methods mirror the
    generated Python module (see the module docstring for arguments and units); each kernel
    also has its batch form ``<name>_n`` (arrays in, arrays out).
    """

    def __init__(self, so_path: Path, prefix: str = "wgx_"):
        self.path = Path(so_path)
        infos = kernel_manifest.kernels(KEY)
        if any(not k.symbols["c"]["scalar"].startswith(prefix) for k in infos):
            raise ValueError(f"the {KEY} kernels are not named {prefix}*")
        super().__init__(KEY, ctypes.CDLL(str(self.path)), infos)


def load_python(name: str = KEY, *, generated_dir=None):
    """The generated numpy module ``generated/python/wang_gui_xu.py`` (runtime.loader.load_python)."""
    return loader.load_python(name, generated_dir=generated_dir)


def load_c(name: str = KEY, *, generated_dir=None, build_dir=None,
           verbose: bool = False) -> CKernels:
    """Compile ``generated/c/<name>.c`` (if not cached, see runtime.loader.build_c) and return a
    ``CKernels`` object (the typed front end of the Wang-Gui-Xu kernels)."""
    return CKernels(loader.build_c(name, generated_dir=generated_dir, build_dir=build_dir, verbose=verbose))
