"""Every generated kernel of every paper, in both languages: the numpy function against a 50-digit
evaluation of the kernel's derived expressions (its steps and outputs, as the derivation hands
them to the code generator, evaluated in mpmath at the same double inputs), and the C batch
form against numpy bit for bit, at random points of the documented domain
(tools.kernel_domains).

Errors are relative to the largest output of the point (the natural scale); the measured
maximum of each kernel is printed and the bound below sits near the largest measured.  For a
kernel evaluated in double-double (WGX equilibrium_char_coeffs) the reference evaluates the dd
program's exact definitions (DDProgram.definitions) in 50 digits; its per-coefficient relative
accuracy near cancellations is tested in tests/wang_gui_xu/test_accuracy.py."""
import ctypes
import functools

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from common.papers import PAPERS
from tools.kernel_domains import kernel_arguments, points
from runtime import kernel_manifest
from runtime.kernel_manifest import kernels
from runtime.loader import load_c_library, load_python
from tests.libm_parity import numpy_uses_libm

N_POINTS = 30
#: bound: measured x 4.8 -- maxima relative to the output scale (printed per kernel): the BE series
#: kernel 4.2e-14 (AVX-512, AVX2 and noAVX2 alike), WGX char_coeffs 1.8e-14 (off the equilibrium
#: manifold, its purpose), DM F1 9.2e-15, the double-double equilibrium_char_coeffs 5.5e-16; every
#: other kernel <= 8e-15.  A coefficient wrong by 1e-10 relative exceeds it ~500 times.
BOUND = 2e-13


@functools.lru_cache(maxsize=None)
def kernel_specs(key):
    """The kernels of the paper's build in this run (tests/conftest.py:paper_build, shared with
    the freshness and registry tests of the paper: the tests using it are in its xdist group)."""
    from tests.conftest import paper_build
    return {kk.name: kk for kk in paper_build(key).kernels}


@functools.lru_cache(maxsize=None)
def _compiled(key, name):
    kernel = kernel_specs(key)[name]

    def comp(expr):
        fs = sorted(sp.sympify(expr).free_symbols, key=str)
        return [str(f) for f in fs], sp.lambdify(fs, expr, modules="mpmath")
    # a double-double kernel's dd definitions come first (exact expressions; the dd arithmetic
    # is how the code evaluates them, the reference evaluates them in 50 digits)
    dd = kernel.dd.definitions if kernel.dd is not None else []
    return ([(str(sym), *comp(e)) for sym, e in [*dd, *kernel.steps]],
            [comp(e) for _, e, _ in kernel.outputs])


def _real(x):
    """mpmath results of real expressions written with sqrt(-1) (the complexified normal form)."""
    if isinstance(x, mp.mpc):
        assert abs(x.imag) <= mp.mpf(10) ** -40 * max(abs(x.real), 1), x
        return x.real
    return x


def _reference(key, name, values):
    """Outputs of a Kernel at values {argument or component name: float}, 50 digits."""
    steps, outs = _compiled(key, name)
    with mp.workdps(50):
        env = {n: mp.mpf(v) for n, v in values.items()}
        for sym, names, f in steps:
            env[sym] = f(*[env[n] for n in names])
        return [_real(f(*[env[n] for n in names])) for names, f in outs]


def manifest_papers():
    """{paper key: [KernelInfo]} of generated/kernels.json ({} if it is missing: the tests
    parametrised by it then collect nothing, and the freshness test says `make derive`)."""
    try:
        return {k: kernels(k) for k in kernel_manifest.papers()}
    except FileNotFoundError:
        return {}


def manifest_cases(papers, group="paper"):
    """One pytest parameter (key, kernel name) per kernel, in the xdist group ``<group>:<key>``:
    "paper" (the default) for tests that need the paper's build (they share it: the 50-digit
    references evaluate the derived expressions), another name for tests that need only the
    generated files (a language's bitwise comparison with C: its own group, so that its compile
    runs on the other worker while the paper's build runs; the compiled module is cached on disk,
    under a lock, for the paper group's tests of the same language)."""
    return [pytest.param(key, k.name, id=f"{key}.{k.name}", marks=pytest.mark.xdist_group(f"{group}:{key}"))
            for key, ks in papers.items() for k in ks]


def c_batch(lib, k, cols):
    """The C batch form of manifest kernel ``k`` (runtime.kernel_manifest.KernelInfo) from ``lib``
    on contiguous float64 columns (one per argument; packed ones n x K): the raw (n, M) doubles it
    writes (a predicate: its 1.0/0.0 mask); symbol and signature from the manifest entry."""
    dp = ctypes.POINTER(ctypes.c_double)
    fn = getattr(lib, k.symbols["c"]["batch"])
    fn.restype, fn.argtypes = None, [ctypes.c_long] + [dp] * (len(k.args) + 1)
    n = len(cols[0])
    out = np.zeros((n, k.n_out if k.returns == "array" else 1))
    fn(n, *[c.ctypes.data_as(dp) for c in cols], out.ctypes.data_as(dp))
    return out


def reference_error(key, name, info, cols, results, n):
    """Largest error / output scale of ``results`` (rows of a kernel's outputs, e.g. another
    language's scalar form) at the first ``n`` points of ``cols`` (one array per argument of the
    manifest entry ``info``) against the 50-digit reference; predicates must agree exactly."""
    worst = 0.0
    for i in range(n):
        vals = {}
        for a, col in zip(info.args, cols):
            if a.width == 1:
                vals[a.name] = float(col[i])
            else:
                vals.update({comp: float(v) for comp, v in zip(a.components, col[i])})
        ref = _reference(key, name, vals)
        if info.returns == "predicate":
            assert bool(results[i][0]) == bool(ref[0]), (name, i)
            continue
        r = np.array([float(x) for x in ref])
        scale = max(float(np.max(np.abs(r))), 1e-300)
        worst = max(worst, float(np.max(np.abs(np.asarray(results[i], dtype=float) - r))) / scale)
    return worst


CASES = [pytest.param(p.key, name, id=f"{p.key}.{name}", marks=pytest.mark.xdist_group(f"paper:{p.key}"))
         for p in PAPERS for name, _ in kernel_arguments(p.key)]


@pytest.mark.parametrize("key, name", CASES)
def test_numpy_against_50_digit_evaluation(key, name):
    kernel = kernel_specs(key)[name]
    args = dict(kernel_arguments(key))[name]
    fn = getattr(load_python(key), name)
    rng = np.random.default_rng(31)
    X = points(key, args, rng, N_POINTS, kernel=name)
    worst = 0.0
    for row in X:
        vals, call, j = {}, [], 0
        for a, w in args:
            if w == 1:
                vals[a] = float(row[j])
                call.append(float(row[j]))
            else:
                comps = next(arg.components for arg in kernel.args if arg.name == a)
                vals.update({c: float(v) for c, v in zip(comps, row[j:j + w])})
                call.append([float(v) for v in row[j:j + w]])
            j += w
        got = fn(*call)
        ref = _reference(key, name, vals)
        if kernel.kind == "bool":
            assert bool(got) == bool(ref[0]), (name, row)
            continue
        g = np.atleast_1d(np.asarray(got, dtype=float)).ravel()
        r = [float(x) for x in ref]
        scale = max(max(abs(x) for x in r), 1e-300)
        worst = max(worst, max(abs(a - b) for a, b in zip(g, r)) / scale)
    print(f"{key}.{name}: max error / scale = {worst:.2e}")
    assert worst <= BOUND


@pytest.mark.parametrize("key", [p.key for p in PAPERS])
def test_c_batch_forms_equal_numpy_bitwise(key):
    """<prefix><name>_n of every kernel (packed arguments and outputs point-major) equals the
    numpy function on 500 points, bit for bit where numpy's array loops use libm's sin/cos
    (tests/libm_parity.py; else within twice the 50-digit bound)."""
    lib = load_c_library(key)
    mod = load_python(key)
    info = {k.name: k for k in kernels(key)}                                  # the kernel manifest
    rng = np.random.default_rng(37)
    checked = 0
    for name, args in kernel_arguments(key):
        X = points(key, args, rng, 500, kernel=name)
        n = X.shape[0]
        cols, j = [], 0
        for a, w in args:
            cols.append(np.ascontiguousarray(X[:, j:j + w] if w > 1 else X[:, j]))
            j += w
        with np.errstate(all="ignore"):
            py = mod.__dict__[name](*[c for c in cols])
        py = np.stack([np.asarray(o, dtype=float) for o in py], axis=-1) if isinstance(py, tuple) else np.asarray(py, dtype=float)
        py = py.reshape(n, -1)
        out = c_batch(lib, info[name], cols).reshape(py.shape)
        if numpy_uses_libm():
            # exact: the same operations in the same order (one printer pass, -ffp-contract=off,
            # -fno-tree-slp-vectorize: runtime/loader.py) through the same libm (tests/libm_parity.py)
            assert np.array_equal(out, py, equal_nan=True), name
        else:
            # bound: model, C and the numpy array path are each within BOUND of the 50-digit
            # reference (test_numpy_against_50_digit_evaluation; C == the libm scalar path)
            scale = np.maximum(np.nanmax(np.abs(py), axis=-1, keepdims=True), 1e-300)
            assert np.all((np.abs(out - py) <= 2 * BOUND * scale) | (np.isnan(out) & np.isnan(py))), name
        checked += 1
    assert checked == len(kernel_arguments(key))
