"""The eps-series of the unrestricted stationary solution against an independent numerical
solution (tests/barkin_elipe/convergence.py), and the generated series kernel against the derivation."""
import ctypes

import mpmath
import numpy as np
import pytest
import sympy as sp

from tests.barkin_elipe import convergence as CV


@pytest.mark.parametrize("seed", [2, 3, 4])
def test_truncation_error_falls_like_eps_to_k_plus_1(be_py, seed):
    """Observed order of the order-k truncation error is k + 1 for psi, r, p and k = 1..5
    (orders 1-3 from the generated kernel, 4-5 from the derivation at N = 5), against the
    40-digit solution of (15).

    Fit: least squares of log(error) on log(eps) over the window eps = 2.5e-4, 5e-4, 1e-3, 2e-3
    (CV.EPS_SEQUENCE), using only points whose error exceeds 1e3 times its floor
    (CV.truncation_errors: the Newton stopping test 1e-35 and the kernel's coefficient rounding,
    known exactly and itself bounded by the kernel test's 1.4e-13); all 4 points must count
    (measured: the errors are >= 1e5 times their floors).  Threshold: the midpoint between the
    expected order k + 1 and the order k of a wrong or missing eps^k term (for r, p at k = 1
    too: r1 = p1 = 0, so the order-1 error is the eps^2 term; a nonzero r1 would give order 1).
    Measured orders within 0.083 of k + 1 (the eps^(k+2) term), AVX2 and noAVX2 alike."""
    errors, floors, deviations = CV.truncation_errors(be_py, seed)
    # the floors carry the kernel's deviation from the derivation: it must be rounding.
    # bound: model, the stated bound of test_series_kernel_matches_derivation_40_digits (1.4e-13
    # relative; r1 = p1 = 0 exactly); measured <= 3e-15 here (AVX2)
    assert all(d <= 1.4e-13 for d in deviations.values()), deviations
    orders = CV.observed_orders(errors, floors)
    assert set(orders) == {(v, k) for v in ("psi", "r", "p") for k in range(1, CV.N_MAX + 1)}
    for (var, k), (slope, n) in orders.items():
        assert n == len(CV.EPS_SEQUENCE), (var, k, errors[(var, k)], floors[(var, k)])
        # bound: decision midpoint between k + 1 and k (docstring)
        assert abs(slope - (k + 1)) < 0.5, (var, k, slope, errors[(var, k)])


def _derived_series_mp(psi0, b, coeffs):
    from derive.barkin_elipe import unrestricted as UN
    from derive.barkin_elipe.symbols import beta, psi
    sol = UN.series_solution(3)
    vals = {}
    for nn in range(3, 7):
        vals.update(UN.harmonic_values(nn, 3))
    out = {}
    with mpmath.workdps(40):
        sub = {sp.Symbol(k, real=True): sp.Float(v, 40) for k, v in coeffs.items()}
        for key, v in sol.items():
            e = v.xreplace(vals).subs(psi, sp.Float(psi0, 40)).subs(beta, sp.Float(b, 40)).xreplace(sub)
            out[str(key)] = sp.N(e, 40)
    return out


def test_series_kernel_matches_derivation_40_digits(be_py):
    """Generated double kernel vs 40-digit evaluation of the derived series (same formulas,
    different code path: this checks the code generation and the double evaluation, not the
    derivation): relative error <= 1.4e-13 (psi_k divides by (dE3/dpsi0)^(2k-1); the random psi0
    are generic, |dE3/dpsi0| = O(1))."""
    rng = np.random.default_rng(7)
    names = be_py.SERIES_COEFFICIENTS
    for _ in range(10):
        coeffs = {nm: float(rng.uniform(-1, 1)) for nm in names}
        psi0, b = float(rng.uniform(0, 2 * np.pi)), float(rng.uniform(0.1, 2))
        ref = _derived_series_mp(psi0, b, coeffs)
        got = be_py.series_coefficients_packed(psi0, b, np.array([coeffs[nm] for nm in names]))
        labels = [f"{v}{k}" for v in ("psi", "r", "p") for k in range(1, 4)]
        for lab, g in zip(labels, got):
            r = float(ref[lab])
            if r == 0:                    # r1 = p1 = 0
                assert g == 0, (lab, g)   # exact: the kernel's constant 0.0
                continue
            # bound: measured 3.4e-14 (AVX-512 machine), 3.41e-14 (AVX2), 3.41e-14 (noAVX2) x 4,
            # relative (psi3: ~200 operations after CSE, no sharp model)
            assert abs(float(g) - r) <= 1.4e-13 * abs(r), (lab, g, r)


def test_c_series_kernel_equals_numpy(be_py):
    from runtime.loader import load_c_library
    lib = load_c_library("barkin_elipe")
    from runtime.ckernels import CFrontEnd
    from runtime.kernel_manifest import kernels
    fn = CFrontEnd("barkin_elipe", lib, kernels("barkin_elipe")).series_coefficients_packed.raw
    dp = ctypes.POINTER(ctypes.c_double)
    rng = np.random.default_rng(3)
    names = be_py.SERIES_COEFFICIENTS
    for _ in range(20):
        co = rng.uniform(-1, 1, len(names))
        psi0, b = rng.uniform(0, 6.28), rng.uniform(0.1, 2)
        out = np.zeros(9)
        fn(psi0, b, co.ctypes.data_as(dp), out.ctypes.data_as(dp))
        py = np.array([float(x) for x in be_py.series_coefficients_packed(psi0, b, co)])
        # exact: as in test_kernels.test_c_equals_numpy_all_kernels (one expression, no FMA
        # contraction, glibc's libm for both)
        assert np.array_equal(out, py)


def test_dict_interface(be_py):
    """series_coefficients(psi0, beta, C, S) returns the documented keys; known closed forms
    p1 = r1 = 0, p2 = 3 beta, r2 = -2 beta (Eq. 19 and Section 5, derived and printed alike)."""
    C = {(3, 1): 0.3, (3, 3): 0.01, (4, 2): 0.1, (4, 4): 0.02}
    S = {(3, 1): 0.1}
    out = be_py.series_coefficients(0.7, 0.25, C, S)
    assert sorted(out) == sorted(["psi1", "psi2", "psi3", "r1", "r2", "r3", "p1", "p2", "p3"])
    assert out["p1"] == 0 and out["r1"] == 0
    # exact: p2 = 3.0*beta, r2 = -2.0*beta, one product each, exact in binary for beta = 0.25
    assert out["p2"] == 0.75 and out["r2"] == -0.5
    with pytest.raises(ValueError, match="outside"):
        be_py.series_coefficients(0.7, 0.25, {(9, 1): 1.0}, S)
    with pytest.raises(ValueError, match="does not occur"):
        be_py.series_coefficients(0.7, 0.25, {(4, 1): 1.0}, S)
    arr = be_py.series_coefficients(np.array([0.7, 0.8]), 0.25, C, S)
    assert all(np.shape(v) == (2,) for v in arr.values())     # constant outputs broadcast too
