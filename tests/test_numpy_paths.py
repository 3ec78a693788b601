"""The two paths of every generated numpy kernel: the plain-float scalar fast path equals the array
path bit for bit where numpy's loops call libm (tests/libm_parity.py; else within a stated bound), the blocked evaluation of
large inputs equals one whole-array call bit for bit, and a scalar call that hits an IEEE
exception (x/0, sqrt of a negative) returns the array path's IEEE value."""
import math

import numpy as np
import pytest

from common.papers import PAPERS
from runtime.loader import load_python
from tools.kernel_domains import points
from tests.libm_parity import numpy_uses_libm
from tests.test_sanitizers import prototypes

KERNELS = [(p.key, proto) for p in PAPERS for proto in prototypes(p.key)]
#: bound: exact where numpy's array loops call libm (tests/libm_parity.py): the scalar path (math
#: module = the same libm) then evaluates the same operations in the same order (measured 0 ulp in
#: the AVX-512, AVX2 and noAVX2 environments).  Where numpy uses its own SIMD sin/cos, the paths
#: are compared relative to the output scale instead (ARRAY_PATH_BOUND).
ULP_BOUND = 0
#: bound: model, both paths within BOUND = 2e-13 of the 50-digit reference (tests/test_all_kernels.py)
ARRAY_PATH_BOUND = 4e-13


def _split(row, args):
    out, j = [], 0
    for _, w in args:
        out.append(row[j] if w == 1 else row[j:j + w])
        j += w
    return out


def _flat(r):
    if isinstance(r, tuple):
        return np.array([float(x) for x in r])
    return np.atleast_1d(np.asarray(r, dtype=float)).ravel()


def _ulps(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    both_nan = np.isnan(a) & np.isnan(b)
    scale = np.spacing(np.maximum(np.abs(a), np.abs(b)))
    d = np.where(both_nan | (a == b), 0.0, np.abs(a - b) / np.where(scale > 0, scale, 1.0))
    return float(np.max(d)) if d.size else 0.0


@pytest.mark.parametrize("module, proto", KERNELS, ids=[f"{m}.{p[0]}" for m, p in KERNELS])
def test_scalar_path_agrees_with_array_path(module, proto):
    name, rtype, args, nout = proto
    mod = load_python(module)
    fn = getattr(mod, name.split("_", 1)[1])
    rng = np.random.default_rng(23)
    X = points(module, args, rng, 200, kernel=name.split("_", 1)[1])
    worst = 0.0
    for row in X:
        a = _split(row, args)
        scal = fn(*[float(x) if np.ndim(x) == 0 else [float(c) for c in x] for x in a])
        arr = fn(*[np.array([x]) if np.ndim(x) == 0 else np.array([x]) for x in a])
        if rtype == "int":
            assert isinstance(scal, bool) and scal == bool(np.asarray(arr).ravel()[0])
            continue
        s, r = _flat(scal), _flat(arr if not isinstance(arr, tuple) else tuple(np.asarray(x).ravel()[0] for x in arr))
        if numpy_uses_libm():
            worst = max(worst, _ulps(s, r))
        else:
            scale = max(float(np.max(np.abs(r))), 1e-300)
            assert float(np.max(np.abs(s - r))) <= ARRAY_PATH_BOUND * scale, (name, row)  # bound: model (ARRAY_PATH_BOUND)
    print(f"{module}.{name}: scalar vs array path, max {worst:.0f} ulp")
    assert worst <= ULP_BOUND                  # exact: see ULP_BOUND


@pytest.mark.parametrize("module", [p.key for p in PAPERS])
def test_blocked_evaluation_equals_one_call(module, monkeypatch):
    """With BLOCK = 7 (ragged blocks, 2-d inputs, a broadcast scalar argument) every kernel gives
    exactly the whole-array result."""
    mod = load_python(module)
    rng = np.random.default_rng(29)
    for name, rtype, args, nout in prototypes(module):
        fn = getattr(mod, name.split("_", 1)[1])
        X = points(module, args, rng, 50, kernel=name.split("_", 1)[1])
        cols = _split(X.T, args)
        shaped = [c.reshape(5, 10) if np.ndim(c) == 1 else c.T.reshape(5, 10, -1) for c in cols]
        shaped[0] = shaped[0][0, 0] if np.ndim(cols[0]) == 1 else shaped[0]      # broadcast a scalar
        with np.errstate(all="ignore"):             # the broadcast first argument may leave the domain
            monkeypatch.setattr(mod, "BLOCK", 10 ** 9)
            whole = fn(*shaped)
            monkeypatch.setattr(mod, "BLOCK", 7)
            blocked = fn(*shaped)
        for w, b in zip(whole if isinstance(whole, tuple) else (whole,), blocked if isinstance(blocked, tuple) else (blocked,)):
            assert w.shape == b.shape and np.array_equal(w, b, equal_nan=True), name


def test_ieee_exceptions_fall_back_to_the_array_path():
    wgx, dm = load_python("wang_gui_xu"), load_python("de_moraes")
    # Re = 0: mu/Re^3 divides by zero -> inf/nan as in numpy, not ZeroDivisionError
    with np.errstate(all="ignore"):
        v = wgx.omega_e_squared(3.986e14, 0.0, 1e13, 1.0, 5e3, 6e3, 7e3)
        a = wgx.omega_e_squared(np.array([3.986e14]), 0.0, 1e13, 1.0, 5e3, 6e3, 7e3)[0]
    assert isinstance(v, float) and (v == a or (math.isnan(v) and math.isnan(a)))
    # |L1| > L2: sqrt of a negative -> nan
    with np.errstate(all="ignore"):
        f = dm.gravity_gradient_F1(2.0, 1.0, 0.2, 0.1, 0.4, 0.5, 0.0, 0.1, 0.2, 1.0, 0.01, 0.5, 1.0, 1.2, 1.5, 1.0)
    assert isinstance(f, float) and math.isnan(f)


PACKED = [(m, p) for m, p in KERNELS if any(w > 1 for _, w in p[2])]


@pytest.mark.parametrize("module, proto", PACKED, ids=[f"{m}.{p[0]}" for m, p in PACKED])
def test_every_form_of_a_packed_point_gives_the_same_floats(module, proto):
    """One point of a packed argument as a list or tuple of floats, a float64 ndarray (the fast
    path takes both), a list of ints or an int ndarray (converted to floats first): the same
    values bit for bit, returned as Python floats (a bool for a predicate)."""
    name, rtype, args, nout = proto
    fn = getattr(load_python(module), name.split("_", 1)[1])
    row = _split(points(module, args, np.random.default_rng(41), 1)[0], args)
    as_floats = [float(x) if np.ndim(x) == 0 else [float(c) for c in x] for x in row]
    ref = fn(*as_floats)
    # integer-valued points (the kernels are polynomial/trigonometric: any values are fine)
    ints = [float(round(x)) if np.ndim(x) == 0 else [float(round(c)) for c in x] for x in row]
    with np.errstate(all="ignore"):          # rounding may leave the domain: nan, alike everywhere
        ref_int = fn(*ints)
    forms = {
        "tuple": ([a if np.ndim(a) == 0 else tuple(a) for a in as_floats], ref),
        "float64 ndarray": ([a if np.ndim(a) == 0 else np.array(a) for a in as_floats], ref),
        "list of ints": ([a if np.ndim(a) == 0 else [int(c) for c in a] for a in ints], ref_int),
        "int ndarray": ([a if np.ndim(a) == 0 else np.array(a, dtype=np.int64) for a in ints], ref_int),
    }
    for form, (call, expected) in forms.items():
        with np.errstate(all="ignore"):
            got = fn(*call)
        if rtype == "int":
            assert type(got) is bool and got == expected, form
            continue
        got_t = got if isinstance(got, tuple) else (got,)
        exp_t = expected if isinstance(expected, tuple) else (expected,)
        assert all(type(g) is float for g in got_t), (form, [type(g) for g in got_t])
        assert np.array_equal(_flat(got), _flat(expected), equal_nan=True), form
