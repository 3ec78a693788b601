"""Generated Barkin & Elipe kernels (numpy and C) against 40-digit evaluations of the derived
expressions (derive/barkin_elipe), at seeded random points.

Stated bounds: force_function and stability_form |kernel - reference| <= 7e-15 * scale
(measured x 4), where scale is the sum of the absolute values of the terms (u ~ 1/r dominates;
the harmonic parts are eps^n smaller, so a relative bound on each would be meaningless for the
tiny ones); restricted kernels: the error model of a sum of four a_j trig(k_j psi)
(restricted_eval_error).  C and numpy are bitwise equal.
"""
import ctypes

import mpmath
import numpy as np
import pytest
import sympy as sp

from derive.barkin_elipe import kernels as K, restricted as RS, unrestricted as UN
from derive.barkin_elipe.symbols import beta, coefficient_symbols, eps, p, psi, r
from runtime.ckernels import CFrontEnd
from runtime.kernel_manifest import kernels

NAMES6 = coefficient_symbols(3, K.FORCE_DEGREE)
U = 2.0 ** -53   # unit roundoff of IEEE double
#: (weight of the coefficient in the existence function, in the margin, k) per coefficient
#: name of restricted3/restricted4 (Eq. (6)/(10): E3 = C31 sin psi - 30 C33 sin 3psi + ...).
RESTRICTED_WEIGHTS = {3: ((1, 1, 1), (1, 1, 1), (30, 90, 3), (30, 90, 3)),
                      4: ((1, 2, 2), (1, 2, 2), (28, 112, 4), (28, 112, 4))}


def restricted_eval_error(k, vals, psi_v):
    """Error model of restricted{k} in double: (existence, margin) are sums of four terms
    w_j c_j trig(k_j psi); each trig value within 1 ulp (2u, glibc's sin/cos), its argument
    k_j psi rounded (k_j |psi| u of the value), <= 2 roundings of each product and <= 3 of the
    sum: |error| <= u sum_j w_j |c_j| (7 + k_j |psi|)."""
    out = []
    for col in (0, 1):
        out.append(U * sum(w[col] * abs(c) * (7 + w[2] * abs(psi_v))
                           for w, c in zip(RESTRICTED_WEIGHTS[k], vals)))
    return out


def _ref(exprs, point):
    with mpmath.workdps(40):
        return [sp.N(e.xreplace(point), 40) for e in exprs]


def _random_point(rng):
    co = {s: sp.Float(float(rng.uniform(-1, 1)), 40) for s in NAMES6}
    return co, float(rng.uniform(0.9, 1.1)), float(rng.uniform(0, 6.28)), float(rng.uniform(0.01, 0.2)), float(rng.uniform(0.1, 2))


def test_force_function_and_stability_form_vs_40_digits(be_py):
    u = UN.nondimensional_force_function(K.FORCE_DEGREE)
    derivs = [u, sp.diff(u, r), sp.diff(u, psi), sp.diff(u, r, 2), sp.diff(u, r, psi), sp.diff(u, psi, 2)]
    A = list(UN.nondimensional_stability(K.FORCE_DEGREE))
    rng = np.random.default_rng(11)
    for _ in range(20):
        co, rv, pv, ev, bv = _random_point(rng)
        pp = float(rng.uniform(0.9, 1.1))
        point = {**co, r: sp.Float(rv, 40), psi: sp.Float(pv, 40), eps: sp.Float(ev, 40),
                 p: sp.Float(pp, 40), beta: sp.Float(bv, 40)}
        packed = np.array([float(co[s]) for s in NAMES6])
        got = [float(x) for x in be_py.force_function(rv, pv, ev, packed)]
        for g, ref, e in zip(got, _ref(derivs, point), derivs):
            scale = float(sum(abs(sp.N(t.xreplace(point), 30)) for t in sp.Add.make_args(sp.expand(e))))
            # bound: measured 1.7e-15 (AVX-512 machine), 1.67e-15 (AVX2), 1.67e-15 (noAVX2) x 4,
            # relative to scale (up to ~150 operations after CSE, trig arguments up to 6 psi:
            # no sharp model)
            assert abs(g - float(ref)) <= 7e-15 * scale, (e, g, ref)
        assert len(got) == 6
        got = [float(x) for x in be_py.stability_form(rv, pp, pv, ev, bv, packed)]
        assert len(got) == 3
        for g, ref, e in zip(got, _ref(A, point), A):
            scale = float(sum(abs(sp.N(t.xreplace(point), 30)) for t in sp.Add.make_args(sp.expand(e))))
            # bound: measured 1.6e-15 (AVX-512 machine), 1.61e-15 (AVX2), 1.61e-15 (noAVX2) x 4
            assert abs(g - float(ref)) <= 7e-15 * scale, (g, ref)
        stable = bool(be_py.stationary_stable(rv, pp, pv, ev, bv, packed))
        a11, a12, a22 = (float(x) for x in _ref(A, point))
        assert stable == (a11 > 0 and a11 * a22 - a12 ** 2 > 0)


@pytest.mark.parametrize("k", [3, 4])
def test_restricted_kernels_vs_derivation(be_py, k):
    E, M = RS.existence_stability(k)
    names = ["C_3_1", "S_3_1", "C_3_3", "S_3_3"] if k == 3 else ["C_4_2", "S_4_2", "C_4_4", "S_4_4"]
    fn = be_py.restricted3 if k == 3 else be_py.restricted4
    rng = np.random.default_rng(k)
    for _ in range(20):
        vals = [float(v) for v in rng.uniform(-1, 1, 4)]
        pv = float(rng.uniform(0, 6.28))
        point = {sp.Symbol(nm, real=True): sp.Float(v, 40) for nm, v in zip(names, vals)}
        point[psi] = sp.Float(pv, 40)
        got = fn(pv, *vals)
        assert len(got) == 2
        for g, ref, tol in zip(got, _ref([E, M], point), restricted_eval_error(k, vals, pv)):
            # bound: model, restricted_eval_error (the 40-digit reference's error is 1e-40);
            # measured <= 0.50 of it (AVX2, noAVX2 alike): the rounding of 3 psi (<= 1.8e-15 here)
            # dominates, nearly at the model's worst case
            assert abs(float(g) - float(ref)) <= tol


def _c_fn(lib, name):
    """The ctypes function of C kernel ``name``, typed from the kernel manifest (runtime.ckernels)."""
    return getattr(CFrontEnd("barkin_elipe", lib, kernels("barkin_elipe")), name.removeprefix("be_")).raw


def test_c_equals_numpy_all_kernels(be_py):
    from runtime.loader import load_c_library
    lib = load_c_library("barkin_elipe")
    dp = ctypes.POINTER(ctypes.c_double)
    rng = np.random.default_rng(5)
    ff = _c_fn(lib, "be_force_function")
    sf = _c_fn(lib, "be_stability_form")
    st = _c_fn(lib, "be_stationary_stable")
    r3 = _c_fn(lib, "be_restricted3")
    for _ in range(50):
        co = rng.uniform(-1, 1, len(NAMES6))
        rv, pv, ev, bv, pp = rng.uniform(0.9, 1.1), rng.uniform(0, 6.28), rng.uniform(0.01, 0.3), rng.uniform(0.1, 2), rng.uniform(0.9, 1.1)
        out = np.zeros(6)
        ff(rv, pv, ev, co.ctypes.data_as(dp), out.ctypes.data_as(dp))
        # exact: C and numpy's float path are rendered from one CSE'd expression (same operations
        # in the same order), -ffp-contract=off (runtime/loader.py), both call glibc's sin/cos
        assert np.array_equal(out, np.array([float(x) for x in be_py.force_function(rv, pv, ev, co)]))
        out3 = np.zeros(3)
        sf(rv, pp, pv, ev, bv, co.ctypes.data_as(dp), out3.ctypes.data_as(dp))
        assert np.array_equal(out3, np.array([float(x) for x in be_py.stability_form(rv, pp, pv, ev, bv, co)]))
        assert bool(st(rv, pp, pv, ev, bv, co.ctypes.data_as(dp))) == bool(be_py.stationary_stable(rv, pp, pv, ev, bv, co))
        o2 = np.zeros(2)
        c4 = rng.uniform(-1, 1, 4)
        r3(pv, *c4, o2.ctypes.data_as(dp))
        assert np.array_equal(o2, np.array([float(x) for x in be_py.restricted3(pv, *c4)]))
