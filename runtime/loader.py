"""Load the generated kernels of any paper: the numpy module, or the C library (ctypes).

Locations (override with keyword arguments, or the environment variables
``SATSTAB_GENERATED_DIR`` / ``SATSTAB_BUILD_DIR``; the former names ``WGX_GENERATED_DIR`` /
``WGX_BUILD_DIR`` still work, with a DeprecationWarning):
  generated/python/<name>.py          numpy-only module, imported by file path
  generated/c/<name>.c, <name>.h      C99 source, compiled on demand into
  build/c/<name>-<key>.o              key = sha256 over the .c and .h contents and the
                                      compile command, so rebuilds happen only when the
                                      sources (or flags/compiler) change; linked into
  build/c/<name>-<key'>.so            the shared object (and, statically, into the
                                      benchmarks' C drivers).

<name> is the paper key (``wang_gui_xu``, ``barkin_elipe``, ``de_moraes``).  ``load_python`` returns the
module, ``load_c_library`` the raw ``ctypes.CDLL``; typed C front ends live with their paper
(``runtime.wang_gui_xu.ckernels``).
"""
from __future__ import annotations

import contextlib
import ctypes
import functools
import hashlib
import importlib.util
import os
import shutil
import subprocess
import sys
import tempfile
import warnings
from pathlib import Path

__all__ = ["load_python", "load_c_library", "build_c", "find_c_compiler", "native_flags", "REPO_ROOT",
           "generated_dir_path", "build_lock",
           "GENERATED_DIR_VARIABLE", "BUILD_DIR_VARIABLE"]

REPO_ROOT = Path(__file__).resolve().parents[1]

#: Compile flags.  -ffp-contract=off forbids fused multiply-add contraction (clang's default
#: is "on", and aarch64 has FMA), so that the C and numpy kernels round identically.
CFLAGS = ("-O3", "-std=c99", "-fPIC", "-shared", "-ffp-contract=off", "-fopenmp-simd", "-DSATSTAB_SIMD")
LDLIBS = ("-lm",)
#: Warnings of the object build; the compiler's output is kept in ``<object>.log`` (empty for
#: the committed kernels: tests/test_generated_fresh.py), so the one optimised compilation is
#: also the warning check.
WARNINGS = ("-Wall", "-Wextra", "-Wpedantic")
#: Tried in addition, if the compiler accepts them (the first set that compiles): the .so is
#: built for (and cached on) this machine, so the widest vector unit can be used (AVX2 doubles
#: the batch throughput).  Results are unchanged: vector IEEE operations round like scalar ones
#: and contraction stays off -- with one exception that -fno-tree-slp-vectorize removes: GCC 12's
#: SLP (straight-line) vectorizer fuses adjacent a*b + c and a*b - c into vfmaddsub/vfmsubadd
#: (FMA3 or AVX-512) even with -ffp-contract=off (measured on the de Moraes derivative kernels:
#: 1-ulp differences from numpy in 26 of 600 outputs with -march=native or -mavx2 -mfma, none with
#: -fno-tree-slp-vectorize; -mno-fma does not help, AVX-512 brings its own FMA).  The batch loops
#: are vectorized by the loop vectorizer, which stays on.
NATIVE_FLAG_SETS = (("-march=native", "-fno-tree-slp-vectorize"), ("-march=native",))


@functools.lru_cache(maxsize=None)
def native_flags(cc: str) -> tuple:
    """The first of NATIVE_FLAG_SETS that ``cc`` accepts on a trivial C file, else ()."""
    with tempfile.TemporaryDirectory() as d:
        src = Path(d) / "probe.c"
        src.write_text("int probe(void) { return 0; }\n")
        for flags in NATIVE_FLAG_SETS:
            cmd = [cc, *flags, "-c", str(src), "-o", str(Path(d) / "probe.o")]
            try:
                if subprocess.run(cmd, capture_output=True).returncode == 0:
                    return flags
            except OSError:
                return ()
    return ()


#: Environment variables that relocate the generated tree and the compiled-library cache.
GENERATED_DIR_VARIABLE = "SATSTAB_GENERATED_DIR"
BUILD_DIR_VARIABLE = "SATSTAB_BUILD_DIR"
#: Their former names (from when the loader served one paper), still honoured.
_DEPRECATED_VARIABLES = {GENERATED_DIR_VARIABLE: "WGX_GENERATED_DIR", BUILD_DIR_VARIABLE: "WGX_BUILD_DIR"}


def _from_environment(variable, default) -> Path:
    value = os.environ.get(variable)
    if value is None:
        old = _DEPRECATED_VARIABLES[variable]
        value = os.environ.get(old)
        if value is not None:
            warnings.warn(f"{old} is deprecated; use {variable}", DeprecationWarning, stacklevel=3)
    return Path(value) if value is not None else Path(default)


def generated_dir_path(generated_dir=None) -> Path:
    """The generated tree: ``generated_dir`` if given, else $SATSTAB_GENERATED_DIR, else
    <repo>/generated."""
    if generated_dir is not None:
        return Path(generated_dir)
    return _from_environment(GENERATED_DIR_VARIABLE, REPO_ROOT / "generated")


def _build_dir(build_dir=None) -> Path:
    if build_dir is not None:
        return Path(build_dir)
    return _from_environment(BUILD_DIR_VARIABLE, REPO_ROOT / "build" / "c")


def load_python(name: str, *, generated_dir=None):
    """Import ``generated/python/<name>.py`` by file path (importlib) and return the module.

    The module is numpy-only; it is registered in ``sys.modules`` as
    ``generated_kernels.<name>`` (re-imported if the file's sha256 changed; the hash is taken
    again only when the file's modification time, size or inode changed).  Raises FileNotFoundError
    with a hint (``make derive``) if the file does not exist.
    """
    path = generated_dir_path(generated_dir) / "python" / f"{name}.py"
    if not path.is_file():
        raise FileNotFoundError(
            f"generated Python kernel {path} not found; run `make derive` to generate it")
    modname = f"generated_kernels.{name}"
    st = path.stat()
    stamp = (str(path), st.st_mtime_ns, st.st_size, st.st_ino)
    old = sys.modules.get(modname)
    if old is not None and getattr(old, "__generated_stat__", None) == stamp:
        return old                       # the file is untouched since it was hashed: no re-read
    digest = hashlib.sha256(path.read_bytes()).hexdigest()
    if old is not None and getattr(old, "__generated_source__", None) == (str(path), digest):
        old.__generated_stat__ = stamp
        return old
    spec = importlib.util.spec_from_file_location(modname, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[modname] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        sys.modules.pop(modname, None)
        raise
    module.__generated_source__ = (str(path), digest)
    module.__generated_stat__ = stamp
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


def load_c_library(name: str, *, generated_dir=None, build_dir=None, verbose: bool = False):
    """Compile ``generated/c/<name>.c`` (if not cached) and return the raw ``ctypes.CDLL``."""
    return ctypes.CDLL(str(build_c(name, generated_dir=generated_dir, build_dir=build_dir, verbose=verbose)))


def _compile_atomically(cmd_tail, target: Path, cc: str, flags, what: str, verbose: bool):
    """Run ``cc *flags -o <tmp> *cmd_tail`` and rename the result to ``target`` (a temporary
    file in the same directory, atomically renamed: concurrent builds are safe)."""
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.stem}.", suffix=target.suffix, dir=target.parent)
    os.close(fd)
    cmd = [cc, *flags, "-o", tmp, *cmd_tail]
    if verbose:
        print(" ".join(cmd), file=sys.stderr)
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            raise RuntimeError(
                f"{what} failed (exit {proc.returncode}):\n$ {' '.join(cmd)}\n{proc.stdout}{proc.stderr}")
        os.chmod(tmp, 0o755)          # mkstemp creates 0600
        os.replace(tmp, target)
        return proc.stdout + proc.stderr
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


@contextlib.contextmanager
def build_lock(target: Path):
    """An exclusive lock on ``<target>.lock`` (where fcntl exists): two processes that need the
    same object compile it once, the second waits and reuses it."""
    target.parent.mkdir(parents=True, exist_ok=True)
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX: the atomic rename alone keeps it safe
        yield
        return
    with open(target.with_name(target.name + ".lock"), "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def build_c_object(name: str, *, generated_dir=None, build_dir=None, verbose: bool = False) -> Path:
    """Compile ``generated/c/<name>.c`` (if not cached) into a position-independent object file
    ``build/c/<name>-<sha256[:16]>.o`` (the flags of ``build_c`` without ``-shared``; the hash
    covers the .c and .h contents and the compile command).  ``build_c`` links the shared
    object from it, and the benchmarks' C drivers link it statically, so the (for de Moraes,
    ~9 s) compilation happens once for both."""
    cdir = generated_dir_path(generated_dir) / "c"
    src, hdr = cdir / f"{name}.c", cdir / f"{name}.h"
    for p in (src, hdr):
        if not p.is_file():
            raise FileNotFoundError(
                f"generated C kernel {p} not found; run `make derive` to generate it")
    cc = find_c_compiler()
    flags = tuple(f for f in CFLAGS if f != "-shared") + tuple(native_flags(cc)) + WARNINGS
    h = hashlib.sha256()
    for part in (src.read_bytes(), hdr.read_bytes(), "\0".join((cc,) + flags).encode()):
        h.update(hashlib.sha256(part).digest())
    obj = _build_dir(build_dir) / f"{name}-{h.hexdigest()[:16]}.o"
    with build_lock(obj):
        if not obj.is_file():
            log = _compile_atomically(["-c", "-I", str(cdir), str(src)], obj, cc, flags, f"compiling {src}", verbose)
            tmp = obj.with_name(obj.name + ".log.tmp")
            tmp.write_text(log)
            os.replace(tmp, obj.with_suffix(".log"))
    return obj


def build_c(name: str, *, generated_dir=None, build_dir=None, verbose: bool = False) -> Path:
    """Compile ``generated/c/<name>.c`` (if not cached) into a shared object; returns its path.

    Compiler: $CC or ``cc``; flags ``-O3 -std=c99 -fPIC -shared -ffp-contract=off ... -lm``
    (CFLAGS), plus ``-march=native -fno-tree-slp-vectorize`` when the compiler accepts them
    (NATIVE_FLAG_SETS).  The source is compiled once into the object of ``build_c_object``
    and linked into ``build/c/<name>-<key>.so`` (key: that object's name and the link command).
    Both are written to temporary files in the same directory and atomically renamed, so
    concurrent builds are safe.  Raises FileNotFoundError if the sources are missing,
    RuntimeError if no compiler is found or compilation fails (with the compiler's output).
    """
    obj = build_c_object(name, generated_dir=generated_dir, build_dir=build_dir, verbose=verbose)
    cc = find_c_compiler()
    link = ("-shared",)
    h = hashlib.sha256("\0".join((obj.name, cc) + link + LDLIBS).encode())
    so = obj.parent / f"{name}-{h.hexdigest()[:16]}.so"
    with build_lock(so):
        if not so.is_file():
            _compile_atomically([str(obj), *LDLIBS], so, cc, link, f"linking {obj}", verbose)
    return so
