"""Load the generated kernels: the numpy module, or the C library through ctypes.

Locations (override with keyword arguments, or the environment variables
``WGX_GENERATED_DIR`` / ``WGX_BUILD_DIR``):
  generated/python/<name>.py          numpy-only module, imported by file path
  generated/c/<name>.c, <name>.h      C99 source, compiled on demand into
  build/c/<name>-<key>.so             key = sha256 over the .c and .h contents and the
                                      compile command, so rebuilds happen only when the
                                      sources (or flags/compiler) change.

Both loaders return an object with the same function names:
  omega_e_squared(mu, Re, eps, m, Ixx, Iyy, Izz)                 Eq. (17), [1/s^2]
  char_coeffs(mu, Omega, Re, eps, m, Ixx, Iyy, Izz)  -> (A2, A0, B4, B2, B0), Eq. (38)
  equilibrium_char_coeffs(mu, Re, eps, m, Ixx, Iyy, Izz) -> (A2, A0, B4, B2, B0),
                                                       with Omega^2 from Eq. (17)
  linearly_stable(mu, Re, eps, m, Ixx, Iyy, Izz)     -> criterion (39)-(40)
Units: mu [m^3/s^2], Omega [1/s], Re [m], eps = J2 a_E^2 [m^2], m [kg], I [kg m^2].
The C object's scalar methods take Python floats; ``linearly_stable_n`` takes arrays.
"""
from __future__ import annotations

import ctypes
import functools
import hashlib
import importlib.util
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

__all__ = ["load_python", "load_c", "load_c_library", "build_c", "CKernels", "find_c_compiler", "REPO_ROOT"]

REPO_ROOT = Path(__file__).resolve().parents[1]

#: Compile flags.  -ffp-contract=off forbids fused multiply-add contraction (clang's default
#: is "on", and aarch64 has FMA), so that the C and numpy kernels round identically.
CFLAGS = ("-O3", "-std=c99", "-fPIC", "-shared", "-ffp-contract=off", "-fopenmp-simd", "-DWGX_SIMD")
LDLIBS = ("-lm",)
#: Tried in addition, if the compiler accepts it: the .so is built for (and cached on) this
#: machine, so the widest vector unit can be used (AVX2 doubles the batch throughput).
#: Results are unchanged: vector IEEE operations round like scalar ones, and contraction
#: stays off.
NATIVE_FLAGS = ("-march=native",)


@functools.lru_cache(maxsize=None)
def _native_flags(cc: str) -> tuple:
    """NATIVE_FLAGS if ``cc`` compiles a trivial C file with them, else ()."""
    with tempfile.TemporaryDirectory() as d:
        src = Path(d) / "probe.c"
        src.write_text("int probe(void) { return 0; }\n")
        cmd = [cc, *NATIVE_FLAGS, "-c", str(src), "-o", str(Path(d) / "probe.o")]
        try:
            ok = subprocess.run(cmd, capture_output=True).returncode == 0
        except OSError:
            ok = False
    return NATIVE_FLAGS if ok else ()


def _generated_dir(generated_dir=None) -> Path:
    if generated_dir is not None:
        return Path(generated_dir)
    return Path(os.environ.get("WGX_GENERATED_DIR", REPO_ROOT / "generated"))


def _build_dir(build_dir=None) -> Path:
    if build_dir is not None:
        return Path(build_dir)
    return Path(os.environ.get("WGX_BUILD_DIR", REPO_ROOT / "build" / "c"))


def load_python(name: str = "wang_gui_xu", *, generated_dir=None):
    """Import ``generated/python/<name>.py`` by file path (importlib) and return the module.

    The module is numpy-only; it is registered in ``sys.modules`` as
    ``wgx_generated.<name>`` (re-imported if the file's sha256 changed).  Raises FileNotFoundError
    with a hint (``make derive``) if the file does not exist.
    """
    path = _generated_dir(generated_dir) / "python" / f"{name}.py"
    if not path.is_file():
        raise FileNotFoundError(
            f"generated Python kernel {path} not found; run `make derive` to generate it")
    modname = f"wgx_generated.{name}"
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    old = sys.modules.get(modname)
    if old is not None and getattr(old, "__wgx_source__", None) == (str(path), digest):
        return old
    spec = importlib.util.spec_from_file_location(modname, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[modname] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        sys.modules.pop(modname, None)
        raise
    module.__wgx_source__ = (str(path), digest)
    return module


def find_c_compiler() -> str:
    """Path of the C compiler: $CC if set, else ``cc`` (then gcc, clang) on PATH.

    Raises RuntimeError if none is found."""
    cands = [os.environ["CC"]] if os.environ.get("CC") else ["cc", "gcc", "clang"]
    for c in cands:
        exe = shutil.which(c)
        if exe:
            return exe
    raise RuntimeError(
        "no C compiler found (looked for " + ", ".join(cands) + " on PATH); install one "
        "(e.g. `apt-get install gcc`) or set CC, or use the Python backend")


_c_double = ctypes.c_double
_c_double_p = ctypes.POINTER(ctypes.c_double)

# symbol -> (restype, argtypes)
_SIGNATURES = {
    "omega_e_squared": (_c_double, [_c_double] * 7),
    "char_coeffs": (None, [_c_double] * 8 + [_c_double_p]),
    "equilibrium_char_coeffs": (None, [_c_double] * 7 + [_c_double_p]),
    "linearly_stable": (ctypes.c_int, [_c_double] * 7),
    "linearly_stable_n": (None, [ctypes.c_long] + [_c_double_p] * 7 + [_c_double_p]),
}


class CKernels:
    """ctypes front end of the compiled ``generated/c/<name>.c`` (prefix ``wgx_``).

    Attributes: ``path`` (the loaded .so), ``lib`` (the ctypes.CDLL).  Methods mirror the
    generated Python module; see the module docstring for arguments and units.
    """

    def __init__(self, so_path: Path, prefix: str = "wgx_"):
        self.path = Path(so_path)
        self.lib = ctypes.CDLL(str(self.path))
        self._f = {}
        for short, (res, args) in _SIGNATURES.items():
            sym = prefix + short
            try:
                fn = getattr(self.lib, sym)
            except AttributeError as exc:
                raise AttributeError(f"{self.path}: symbol {sym} not found") from exc
            fn.restype = res
            fn.argtypes = args
            self._f[short] = fn

    def omega_e_squared(self, mu, Re, eps, m, Ixx, Iyy, Izz) -> float:
        """Omega_e^2 [1/s^2] from Eq. (17) (scalar)."""
        return self._f["omega_e_squared"](mu, Re, eps, m, Ixx, Iyy, Izz)

    def char_coeffs(self, mu, Omega, Re, eps, m, Ixx, Iyy, Izz):
        """(A2, A0, B4, B2, B0) of Eq. (38) for free Omega (scalar)."""
        out = (_c_double * 5)()
        self._f["char_coeffs"](mu, Omega, Re, eps, m, Ixx, Iyy, Izz, out)
        return tuple(out)

    def equilibrium_char_coeffs(self, mu, Re, eps, m, Ixx, Iyy, Izz):
        """(A2, A0, B4, B2, B0) of Eq. (38) at the equilibrium, Omega from Eq. (17) (scalar)."""
        out = (_c_double * 5)()
        self._f["equilibrium_char_coeffs"](mu, Re, eps, m, Ixx, Iyy, Izz, out)
        return tuple(out)

    def linearly_stable(self, mu, Re, eps, m, Ixx, Iyy, Izz) -> bool:
        """Criterion (39)-(40) at the equilibrium (scalar)."""
        return bool(self._f["linearly_stable"](mu, Re, eps, m, Ixx, Iyy, Izz))

    def linearly_stable_n(self, mu, Re, eps, m, Ixx, Iyy, Izz):
        """Criterion (39)-(40), batch: arguments broadcast to a common shape, passed as
        contiguous float64 to ``wgx_linearly_stable_n``; returns a bool array of that shape."""
        arrs = np.broadcast_arrays(*(np.asarray(a, dtype=np.float64)
                                     for a in (mu, Re, eps, m, Ixx, Iyy, Izz)))
        shape = arrs[0].shape
        flat = [np.ascontiguousarray(a.reshape(-1), dtype=np.float64) for a in arrs]
        n = flat[0].size
        out = np.zeros(n, dtype=np.float64)          # 1.0/0.0 mask, see the generated header
        if n:
            self._f["linearly_stable_n"](
                n, *(a.ctypes.data_as(_c_double_p) for a in flat), out.ctypes.data_as(_c_double_p))
        return (out != 0).reshape(shape)


def load_c(name: str = "wang_gui_xu", *, generated_dir=None, build_dir=None,
           verbose: bool = False) -> CKernels:
    """Compile ``generated/c/<name>.c`` (if not cached, see build_c) and return a ``CKernels``
    object (the typed front end of the WGX kernels)."""
    return CKernels(build_c(name, generated_dir=generated_dir, build_dir=build_dir, verbose=verbose))


def load_c_library(name: str, *, generated_dir=None, build_dir=None, verbose: bool = False):
    """Compile ``generated/c/<name>.c`` (if not cached) and return the raw ``ctypes.CDLL``."""
    return ctypes.CDLL(str(build_c(name, generated_dir=generated_dir, build_dir=build_dir, verbose=verbose)))


def build_c(name: str, *, generated_dir=None, build_dir=None, verbose: bool = False) -> Path:
    """Compile ``generated/c/<name>.c`` (if not cached) into a shared object; returns its path.

    Compiler: $CC or ``cc``; flags ``-O3 -std=c99 -fPIC -shared -ffp-contract=off ... -lm``
    (CFLAGS), plus ``-march=native`` when the compiler accepts it (NATIVE_FLAGS).
    The shared object goes to ``build/c/<name>-<sha256[:16]>.so`` where the hash covers the
    .c and .h contents and the compile command; it is written to a temporary file in the
    same directory and atomically renamed, so concurrent builds are safe.  Raises
    FileNotFoundError if the sources are missing, RuntimeError if no compiler is found or
    compilation fails (with the compiler's output).
    """
    cdir = _generated_dir(generated_dir) / "c"
    src, hdr = cdir / f"{name}.c", cdir / f"{name}.h"
    for p in (src, hdr):
        if not p.is_file():
            raise FileNotFoundError(
                f"generated C kernel {p} not found; run `make derive` to generate it")
    cc = find_c_compiler()
    flags = CFLAGS + _native_flags(cc)
    h = hashlib.sha256()
    for part in (src.read_bytes(), hdr.read_bytes(),
                 "\0".join((cc,) + flags + LDLIBS).encode()):
        h.update(hashlib.sha256(part).digest())
    key = h.hexdigest()[:16]
    bdir = _build_dir(build_dir)
    so = bdir / f"{name}-{key}.so"
    if not so.is_file():
        bdir.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{name}-{key}.", suffix=".so", dir=bdir)
        os.close(fd)
        cmd = [cc, *flags, "-I", str(cdir), "-o", tmp, str(src), *LDLIBS]
        if verbose:
            print(" ".join(cmd), file=sys.stderr)
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True)
            if proc.returncode != 0:
                raise RuntimeError(
                    f"compiling {src} failed (exit {proc.returncode}):\n$ {' '.join(cmd)}\n"
                    f"{proc.stdout}{proc.stderr}")
            os.chmod(tmp, 0o755)          # mkstemp creates 0600
            os.replace(tmp, so)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
    return so
