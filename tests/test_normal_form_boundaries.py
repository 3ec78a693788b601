"""runtime.normal_form's decisions on their boundaries (issue 20): the linear step (a zero or a
double frequency, a real pair, a complex quadruple), condition 2 (the resonances of order <= 4)
and condition 3 (D0 = 0) of the Kovalev-Savchenko theorem, the energy case, and the rule helpers
the maps share (linear_kind, resonant_mask, definite_sign, d0_is_zero).

The Hamiltonians are built here in closed form, so that the quantity each rule tests is known
exactly as a function of one parameter:
  * H2 = s1 w1 (q1^2 + p1^2)/2 + s2 w2 (q2^2 + p2^2)/2 (diagonal; signs s_k are the Krein
    signs): b = w1^2 + w2^2, c = w1^2 w2^2, d = b^2 - 4c = (w1^2 - w2^2)^2;
  * a saddle in the second pair, H2 = w1 (q1^2 + p1^2)/2 + (q2^2 + s p2^2)/2: c = w1^2 s (s < 0: a
    real pair);
  * two modes of opposite Krein sign coupled by e q1 q2: b, c of its characteristic polynomial by
    SymPy (exact, in e), a Krein collision at d(e) = 0;
  * H4 = beta11 I1^2 + 2 beta12 I1 I2 + beta22 I2^2 (I_k = (q_k^2 + p_k^2)/2) and no cubic part:
    the Birkhoff coefficients are these betas, D0 = -(beta11 a2^2 - 2 beta12 a1 a2 + beta22 a1^2).
Boundary points are found by root finding (brentq) on these closed forms at test time; the band of
each rule is |m| <= tol (runtime.normal_form's module docstring): "on" is |m| = tol/2, "beside" is
|m| = 2 tol.  Expected verdicts follow from the theorem as stated there, reasons verbatim.
"""
from __future__ import annotations

import functools
import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings, strategies as st
from scipy.optimize import brentq

from runtime import normal_form as nf
from runtime.normal_form import kovalev_savchenko, linear_normal_form

# bound: decision threshold -- runtime.normal_form's default tolerance (the band of its rules)
TOL = 1e-8
# bound: model -- the test points sit at half and at twice the band edge |m| = TOL (module docstring)
INSIDE, OUTSIDE = 0.5, 2.0
XTOL = dict(xtol=1e-300, rtol=4 * 2.0 ** -52, maxiter=500)


def oscillators(a1, a2, extra=None):
    """H = a1 (q1^2 + p1^2)/2 + a2 (q2^2 + p2^2)/2 + extra."""
    H = {(2, 0, 0, 0): a1 / 2, (0, 2, 0, 0): a1 / 2, (0, 0, 2, 0): a2 / 2, (0, 0, 0, 2): a2 / 2}
    for k, v in (extra or {}).items():
        H[k] = H.get(k, 0.0) + v
    return H


def quartic(b11, b12, b22):
    """beta11 I1^2 + 2 beta12 I1 I2 + beta22 I2^2 with I_k = (q_k^2 + p_k^2)/2, as Taylor entries."""
    H = {}
    for pair, coef in (((0, 1), b11), ((2, 3), b22)):
        for e, c in (((4, 0), 0.25), ((2, 2), 0.5), ((0, 4), 0.25)):
            key = [0, 0, 0, 0]
            key[pair[0]], key[pair[1]] = e
            H[tuple(key)] = H.get(tuple(key), 0.0) + coef * c
    for e1, c1 in (((2, 0), 0.5), ((0, 2), 0.5)):
        for e2, c2 in (((2, 0), 0.5), ((0, 2), 0.5)):
            key = (e1[0], e1[1], e2[0], e2[1])
            H[key] = H.get(key, 0.0) + 2 * b12 * c1 * c2
    return H


def expected_d0(b11, b12, b22, a1, a2):
    return -(b11 * a2 ** 2 - 2 * b12 * a1 * a2 + b22 * a1 ** 2)


def solve(f, lo, hi):
    return brentq(f, lo, hi, **XTOL)


BETAS = (0.3, -0.2, 0.5)                     # a quartic part with D0 far from 0 (checked below)


# --------------------------------------------------------------------------- condition 3: D0 = 0

def d0_scale(b11, b12, b22, a1, a2):
    """The scale S of the D0 = 0 test for H2 diagonal plus the quartic of ``quartic`` (no cubic
    part): max(terms, omega1^2 max|h4|), h4 the quartic coefficients in the complex normal
    coordinates -- beta11 (x1 y1)^2, 2 beta12 x1 y1 x2 y2, beta22 (x2 y2)^2 up to the factor
    (-i)^2 (I_k = i x_k y_k): max|h4| = max(|beta11|, 2|beta12|, |beta22|)."""
    terms = abs(b11) * a2 ** 2 + 2 * abs(b12 * a1 * a2) + abs(b22) * a1 ** 2
    return max(terms, max(abs(a1), abs(a2)) ** 2 * max(abs(b11), 2 * abs(b12), abs(b22)))


@pytest.mark.parametrize("a1, a2", [(1.3, -0.7), (-1.3, 0.7), (1.7, -0.4)])
def test_condition_3_on_and_beside_d0_equals_zero(a1, a2):
    """beta11 is varied until D0 = m S (m = +-TOL/2 inside the band, +-2 TOL beside it): undecided
    with the reason of condition 3 inside, stable beside it; D0 and the betas are the closed forms."""
    _, b12, b22 = BETAS
    for m, stable in ((INSIDE * TOL, None), (-INSIDE * TOL, None), (OUTSIDE * TOL, True), (-OUTSIDE * TOL, True)):
        b11 = solve(lambda t: expected_d0(t, b12, b22, a1, a2) - m * d0_scale(t, b12, b22, a1, a2), -10, 10)
        r = kovalev_savchenko({**oscillators(a1, a2), **quartic(b11, b12, b22)})
        assert r.stable is stable, (m, r.reason)
        (g11, g12), (_, g22) = r.beta
        # bound: model -- diagonal H2: D is +-1 and 0 up to 2 ulp, the betas are the inputs to a few
        # roundings (~1e-15 of them); D0 then to ~1e-15 S, far below the 1e-8 S of the band
        assert abs(r.D0 - expected_d0(b11, b12, b22, a1, a2)) < 1e-13 * d0_scale(b11, b12, b22, a1, a2)
        # bound: model -- the same: the betas are the inputs (of size <= 0.5) to a few roundings
        assert abs(g11 - b11) + abs(g12 - b12) + abs(g22 - b22) < 1e-13
        if stable is None:
            assert r.reason.startswith(f"condition 3 fails: D0 = {r.D0:.12g} is zero within tolerance (1e-08 x ")
            assert r.normal_form6 is not None
        else:
            assert r.reason == ("Kovalev-Savchenko conditions hold: simple imaginary eigenvalues, no resonance "
                                f"of order <= 4, D0 = {r.D0:.12g} != 0")
            assert r.normal_form6 is None


#: (D0, scale, tol, zero?) -- inputs of the rule, not tolerances of the test
D0_RULE = [(1e-8, 1.0, 1e-8, True), (1.0000001e-8, 1.0, 1e-8, False), (-3e-8, 3.0, 1e-8, True),
           (-3.1e-8, 3.0, 1e-8, False), (math.nan, 1.0, 1e-8, True), (5e-9, 1.0, 1e-8, True),
           (2e-8, 1.0, 1e-8, False), (2.0, 100.0, 1e-8, False)]


def test_d0_is_zero_rule():
    """not |D0| > tol S: the tie |D0| = tol S is zero (undecided), NaN is zero, the scale is
    relative (tol times S, not tol over S)."""
    for D0, scale, tol, zero in D0_RULE:
        # exact: a comparison of the inputs (the tie 1e-8 * 1.0 is exact)
        assert bool(nf.d0_is_zero(D0, scale, tol)) is zero, (D0, scale, tol)
    got = nf.d0_is_zero(np.array([0.0, 1e-9, -2e-8, np.nan]), np.array([1.0, 1.0, 1.0, 1.0]))
    assert got.tolist() == [True, True, False, True]
    for args in ((0.5, -0.25, 2.0, 3.0, -1.0), (-0.5, 0.25, -2.0, -3.0, 1.0)):
        # exact: d0_terms is the sum of three products of the inputs, binary fractions here
        assert nf.d0_terms(*args) == 0.5 * 1 + 2 * 0.25 * 3 + 2.0 * 9


# --------------------------------------------------------------------------- condition 2: resonances

def independent_resonances(a1, a2, max_order=4, tol=TOL):
    scale = max(abs(a1), abs(a2))
    out = set()
    for k1 in range(-max_order, max_order + 1):
        for k2 in range(-max_order, max_order + 1):
            if 0 < abs(k1) + abs(k2) <= max_order and abs(k1 * a1 + k2 * a2) <= tol * scale:
                out.add((k1, k2) if (k1 > 0 or (k1 == 0 and k2 > 0)) else (-k1, -k2))
    return sorted(out, key=lambda k: (abs(k[0]) + abs(k[1]), k[0], -k[1]))


@pytest.mark.parametrize("k", [2, 3])
@pytest.mark.parametrize("krein", [1, -1])
def test_condition_2_on_and_beside_the_resonance_omega1_equals_k_omega2(k, krein):
    """alpha = (w1, krein w2) with w2 = 1 and w1 = k + delta, delta found where (w1 - k w2)/w1 = m:
    inside the band (|m| = TOL/2) the resonance (1, -krein k) is the only one of order <= 4 and the
    theorem is silent (order 3: no fourth-order form; order 4: betas computed, normal_form6 for the
    sixth order); beside it (|m| = 2 TOL) nothing is listed and the theorem decides (D0 != 0).
    With equal Krein signs H2 is definite: stable by the energy, the resonance listed."""
    for m, on in ((INSIDE * TOL, True), (-INSIDE * TOL, True), (OUTSIDE * TOL, False), (-OUTSIDE * TOL, False)):
        w1 = solve(lambda w: (w - k) / w - m, k - 0.5, k + 0.5)
        a1, a2 = w1, krein * 1.0
        r = kovalev_savchenko({**oscillators(a1, a2), **quartic(*BETAS)})
        kk = (1, -krein * k)
        assert r.resonances == ([kk] if on else []) == independent_resonances(a1, a2), (m, r.resonances)
        assert nf.resonances((a1, a2), 4) == r.resonances
        if krein == 1:
            assert r.stable is True
            assert r.reason == ("energy: H2 is positive definite, a Lyapunov function (Dirichlet): stable whatever "
                                "the resonances" + (f" (resonances [{kk}] listed)" if on else ""))
        elif not on:
            assert r.stable is True and r.reason.startswith("Kovalev-Savchenko conditions hold"), r.reason
        elif k + 1 <= 3:
            assert r.stable is None and r.beta is None and r.D0 is None
            assert r.reason == f"condition 2 fails: resonance(s) [{kk}] (order <= 3: no fourth-order Birkhoff form)"
        else:
            assert r.stable is None and r.beta is not None and r.normal_form6 is None   # order-6 resonant too? no:
            assert r.reason == f"condition 2 fails: resonance(s) [{kk}] of order 4"


#: (alpha, max_order, tol, resonances) -- inputs of the rule and the lists it must give
RESONANCE_RULE = [
    ((2.0, -1.0), 4, 0.0, [(1, 2)]),                  # tol = 0: an exact resonance is a tie, listed
    ((3.0, 1.0), 4, 0.0, [(1, -3)]),
    ((1.0, 1.0), 4, 0.0, [(1, -1), (2, -2)]),
    ((1.0, 0.0), 4, 0.0, [(0, 1), (0, 2), (0, 3), (0, 4)]),
    ((0.0, -2.0), 2, 0.0, [(1, 0), (2, 0)]),
    # |2 - 2 (1 + 1e-9)| = 2e-9 against tol max|alpha| = 2e-8: listed
    ((2.0, -(1 + 1e-9)), 3, 1e-8, [(1, 2)]),
    # |2 - 2 x| = 3e-8 with max|alpha| = 2: 3e-8 > 2e-8 (tol 1e-8) but <= 4e-8 (tol 2e-8)
    ((2.0, -(1 + 1.5e-8)), 3, 1e-8, []),
    ((2.0, -(1 + 1.5e-8)), 3, 2e-8, [(1, 2)]),
    # the scale is the larger |alpha|, 2e-3: |2e-3 (1 + 1e-9) - 2e-3| = 2e-12 <= 1e-8 * 2e-3
    ((2e-3 * (1 + 1e-9), -1e-3), 3, 1e-8, [(1, 2)]),
    ((-1e-3, 2e-3 * (1 + 1e-9)), 3, 1e-8, [(2, 1)]),
    ((0.0, 1.0), 1, 1e-8, [(1, 0)]),
    ((1.0, 0.0), 1, 1e-8, [(0, 1)]),
]


def test_resonance_tie_and_scale():
    """The resonance test is |k.alpha| <= tol max|alpha|: at tol = 0 an exact resonance is a tie
    (listed), the scale is max(|alpha1|, |alpha2|) (not the smaller one, not a quotient)."""
    for alpha, order, tol, want in RESONANCE_RULE:
        # exact: the lists of RESONANCE_RULE (its comments give each comparison)
        assert nf.resonances(alpha, order, tol=tol) == want, (alpha, order, tol)


def test_resonance_vectors_enumerate_every_order():
    """resonance_vectors(n): every (k1, k2) with 0 < |k1| + |k2| <= n up to sign, the first non-zero
    entry positive, ordered by order, then k1, then k2 descending -- against a count and an
    enumeration written here."""
    for n in range(1, 7):
        got = nf.resonance_vectors(n)
        want = sorted({(k1, k2) if (k1 > 0 or (k1 == 0 and k2 > 0)) else (-k1, -k2)
                       for k1 in range(-n, n + 1) for k2 in range(-n, n + 1) if 0 < abs(k1) + abs(k2) <= n},
                      key=lambda k: (abs(k[0]) + abs(k[1]), k[0], -k[1]))
        assert got == want
        assert len(got) == n * (n + 1)          # 4 vectors of each order j, half of them up to sign
    assert nf.resonance_vectors(2) == [(0, 1), (1, 0), (0, 2), (1, 1), (1, -1), (2, 0)]
    assert nf.KS_ORDER == 4
    for bad in (0, -1, 1.5, True, "4"):
        with pytest.raises(nf.InputError, match=r"^max_order must be an integer >= 1, got "):
            nf.resonance_vectors(bad)
        with pytest.raises(nf.InputError, match=r"^max_order must be an integer >= 1, got "):
            nf.resonances((1.0, 0.3), bad)


@settings(max_examples=200, deadline=None, derandomize=True)
@given(st.integers(-3, 3), st.integers(-3, 3), st.floats(0.1, 3.0), st.sampled_from([1e-8, 1e-6, 0.0]))
def test_resonances_equal_an_independent_enumeration(p, q, w, tol):
    """At alpha = (w, w r) with r = p/q a rational of small height (so that exact resonances occur)
    resonances() lists exactly what the enumeration of the whole square lists, for any tol; and
    resonant_mask agrees with it vectorised."""
    a1, a2 = w, w * (p / q if q else p * 0.37)
    if a1 == 0.0 and a2 == 0.0:
        return
    assert nf.resonances((a1, a2), 4, tol) == independent_resonances(a1, a2, 4, tol)
    mask = nf.resonant_mask(np.array([a1, a1]), np.array([a2, a2]), 4, tol)
    assert mask.shape == (2, 20)
    assert [k for k, hit in zip(nf.resonance_vectors(4), mask[1]) if hit] == independent_resonances(a1, a2, 4, tol)


def test_resonances_bad_alpha():
    for bad, msg in (((math.nan, 1.0), r"^alpha must be finite and not both zero, got \(nan, 1\.0\)$"),
                     ((1.0, math.inf), r"^alpha must be finite and not both zero, got \(1\.0, inf\)$"),
                     ((0.0, 0.0), r"^alpha must be finite and not both zero, got \(0\.0, 0\.0\)$"),
                     ((1.0,), r"^alpha must be two real numbers, got \(1\.0,\)$"),
                     ("ab", r"^alpha must be two real numbers, got 'ab'$")):
        with pytest.raises(nf.InputError, match=msg):
            nf.resonances(bad, 4)


# --------------------------------------------------------------------------- the linear step

def band_w1(kind, m):
    """w1 of a diagonal H2 with w2 = 1 (zero frequency: w2 = w, w1 = 1) where the rule's measure
    equals m: c/S (zero) or d/S (double), S = b^2 + |c|, from the closed forms of b, c, d."""
    def measure(w):
        x, y = (1.0, w) if kind == "zero" else (w, 1.0)
        b, c = x * x + y * y, (x * y) ** 2
        return (c if kind == "zero" else (x * x - y * y) ** 2) / (b * b + abs(c))
    lo, hi = (0.0, 0.5) if kind == "zero" else (1.0, 1.5)
    return solve(lambda w: measure(w) - m, lo, hi)


@pytest.mark.parametrize("krein", [1, -1])
def test_zero_frequency_band(krein):
    """omega2 -> 0 with omega1 = 1: inside the band (c/S = TOL/2) the linear step is degenerate
    ("zero frequency"), and the theorem silent (condition 1) -- unless H2 is definite (energy);
    beside it (2 TOL) the frequencies are simple and the theorem decides."""
    for m, degenerate in ((INSIDE * TOL, True), (OUTSIDE * TOL, False)):
        w2 = band_w1("zero", m)
        H = {**oscillators(1.0, krein * w2), **quartic(*BETAS)}
        lin = linear_normal_form(nf.hessian(H))
        assert lin.kind == ("degenerate" if degenerate else "elliptic"), (m, lin.reason)
        r = kovalev_savchenko(H)
        if krein == 1:
            assert r.stable is True and r.reason.startswith("energy: H2 is positive definite")
        elif degenerate:
            assert lin.reason == f"zero frequency: omega2 = {w2:.12g}"
            assert r.stable is None and r.reason == f"condition 1 fails: zero frequency: omega2 = {w2:.12g}"
        else:
            assert r.stable is True, r.reason


def test_real_pair_band():
    """A saddle in the second pair, H2 = (q1^2 + p1^2)/2 + (q2^2 + s p2^2)/2: c = s.  c/S = -TOL/2
    is inside the zero-frequency band (degenerate, not unstable); c/S = -2 TOL is a real pair:
    linearly unstable, with the real eigenvalue in the reason; +2 TOL elliptic."""
    def H(s):
        return {(2, 0, 0, 0): 0.5, (0, 2, 0, 0): 0.5, (0, 0, 2, 0): 0.5, (0, 0, 0, 2): s / 2}
    for m, kind in ((-INSIDE * TOL, "degenerate"), (-OUTSIDE * TOL, "unstable"), (OUTSIDE * TOL, "elliptic")):
        s = solve(lambda s: s / ((1 + s) ** 2 + abs(s)) - m, -0.5, 0.5)
        lin = linear_normal_form(nf.hessian(H(s)))
        assert lin.kind == kind, (m, lin.reason)
        if kind == "unstable":
            lam = math.sqrt(-s)
            assert lin.reason == (f"linearly unstable: eigenvalue ({lam:.12g}+0j) of J*Hessian has a non-zero "
                                  f"real part ({lam:.12g})")
            r = kovalev_savchenko(H(s))
            assert r.stable is False and r.reason == lin.reason and r.frequencies is None


@functools.lru_cache(maxsize=None)
def _krein_invariants():
    """b(e), c(e) of H2 = w1 (q1^2 + p1^2)/2 - w2 (q2^2 + p2^2)/2 + e q1 q2 (w1 = 1.1, w2 = 0.9):
    the characteristic polynomial of J P by SymPy, exact in e."""
    e, lam = sp.symbols("e lambda")
    w1, w2 = sp.Rational(11, 10), sp.Rational(9, 10)
    P = sp.Matrix([[w1, 0, e, 0], [0, w1, 0, 0], [e, 0, -w2, 0], [0, 0, 0, -w2]])
    Jm = sp.Matrix([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1], [0, 0, -1, 0]])
    poly = sp.Poly((lam * sp.eye(4) - Jm * P).det(), lam)
    assert poly.coeff_monomial(lam ** 3) == 0 and poly.coeff_monomial(lam) == 0
    b, c = poly.coeff_monomial(lam ** 2), poly.coeff_monomial(1)
    return sp.lambdify(e, b), sp.lambdify(e, c)


def krein_H(e):
    return {(2, 0, 0, 0): 0.55, (0, 2, 0, 0): 0.55, (0, 0, 2, 0): -0.45, (0, 0, 0, 2): -0.45, (1, 0, 1, 0): e}


def test_double_frequency_band_and_krein_collision():
    """Two modes of opposite Krein sign pushed together by a coupling e q1 q2 collide at d(e) = 0,
    found by brentq on the exact invariants: inside the band (d/S = +-TOL/2) a double frequency
    (degenerate; the theorem silent), beside it at d/S = -2 TOL a complex quadruple (unstable,
    confirmed by eigvals), at +2 TOL simple frequencies (elliptic)."""
    fb, fc = _krein_invariants()

    def measure(e):
        b, c = fb(e), fc(e)
        return (b * b - 4 * c) / (b * b + abs(c))
    e0 = solve(measure, 0.0, 2.0)
    for m, kind in ((INSIDE * TOL, "degenerate"), (-INSIDE * TOL, "degenerate"), (-OUTSIDE * TOL, "unstable"),
                    (OUTSIDE * TOL, "elliptic")):
        lo, hi = (0.0, e0) if m > 0 else (e0, 2.0)
        e = solve(lambda e: measure(e) - m, lo, hi)
        lin = linear_normal_form(nf.hessian(krein_H(e)))
        assert lin.kind == kind, (m, lin.reason)
        lam = np.linalg.eigvals(nf.J @ nf.hessian(krein_H(e)))
        re = float(np.max(np.abs(lam.real)) / np.max(np.abs(lam)))
        if kind == "degenerate":
            assert lin.reason.startswith("double frequency: omega1 = ")
            r = kovalev_savchenko(krein_H(e))
            assert r.stable is None and r.reason == f"condition 1 fails: {lin.reason}"
        elif kind == "unstable":
            # bound: model -- d = -2 TOL S: |Re lambda| ~ sqrt(2 TOL)/2 |lambda| ~ 7e-5; eigvals is
            # accurate to ~sqrt(u) ~ 1e-8 at a near-double eigenvalue
            assert re > 10 * TOL, re
            assert kovalev_savchenko(krein_H(e)).stable is False


#: (b, c, tol, kind) -- inputs of the rule (binary fractions where a tie is meant) and the kind
LINEAR_RULE = [
    (5.0, 4.0, 1e-8, "elliptic"),                     # frequencies 2, 1
    (-5.0, 4.0, 1e-8, "unstable"),                    # real eigenvalues +-2, +-1
    (0.0, 0.0, 1e-8, "degenerate"),                   # H2 = 0
    (0.0, 1.0, 1e-8, "unstable"),
    (math.nan, 1.0, 1e-8, "unstable"), (1.0, math.nan, 1e-8, "unstable"),
    # |c| = tol S exactly (S = 1 + 2^-10): the tie is degenerate
    (1.0, 2.0 ** -10, 2.0 ** -10 / (1 + 2.0 ** -10), "degenerate"),
    (1.0, 2.0 ** -10, 0.9 * 2.0 ** -10, "elliptic"),
    (1.0, -2.0 ** -10, 0.9 * 2.0 ** -10, "unstable"),
    (1.0, 0.25, 1e-8, "degenerate"), (1.0, 0.25, 0.0, "degenerate"),     # d = 0: a double root
    (1.0, 0.25 + 2.0 ** -20, 2.0 ** -24, "unstable"),                    # d = -2^-18 < -tol S
    (1.0, 0.25 - 2.0 ** -20, 2.0 ** -24, "elliptic"),
    (1.0, 0.25 - 2.0 ** -20, 2.0 ** -16, "degenerate"),
]
#: (b, c, tol, zero frequency?) -- inputs of the rule
ZERO_RULE = [(1.0, 1e-9, 1e-8, True), (1.0, 1e-7, 1e-8, False), (2.0, -4e-8, 1e-8, True), (2.0, -4.1e-8, 1e-8, False)]


def test_linear_kind_rule():
    """linear_kind on invariants: the band edges are ties (|c| = tol S and |d| = tol S are
    degenerate), b <= 0 is unstable, b = c = 0 (H2 = 0) degenerate, NaN unstable; the frequencies
    are the moduli of the imaginary parts, omega1 >= omega2."""
    K = nf.LINEAR_KINDS
    assert K == ("unstable", "degenerate", "elliptic")
    for b, c, tol, kind in LINEAR_RULE:
        assert K[int(nf.linear_kind(b, c, tol)[0])] == kind, (b, c, tol)
    _, w1, w2 = nf.linear_kind(5.0, 4.0)
    # exact: sqrt(-x) of the exact roots -4, -1
    assert (float(w1), float(w2)) == (2.0, 1.0)
    b = np.array([5.0, -5.0, 1.0, 1.0, math.nan])
    c = np.array([4.0, 4.0, 0.25, -1e-3, 0.0])
    assert [K[i] for i in nf.linear_kind(b, c)[0]] == ["elliptic", "unstable", "degenerate", "unstable", "unstable"]
    for b, c, tol, zero in ZERO_RULE:
        assert bool(nf.is_zero_frequency(b, c, tol)) is zero, (b, c, tol)


@settings(max_examples=300, deadline=None)
@given(b=st.floats(1e-3, 1e3), r=st.floats(0.0, 1.0), tol=st.sampled_from([1e-12, 1e-8, 1e-4, 1e-2]))
def test_no_elliptic_point_has_a_double_frequency(b, r, tol):
    """The regular-precession verdict needs no 1:1 test of its own: where linear_kind says
    "elliptic" (d = b^2 - 4c > tol S), (omega1 - omega2) / omega1 > sqrt(tol) / 2 (omega1^2 - omega2^2
    = sqrt(d), omega1^2 <= b), far outside a 1:1 band of tol omega1 (runtime/regular_precessions/
    verdict.py); c = r b^2 / 4 sweeps the elliptic range up to the double root."""
    c = r * b * b / 4
    kind, w1, w2 = nf.linear_kind(b, c, tol)
    if nf.LINEAR_KINDS[int(kind)] == "elliptic":
        # bound: model, the inequality of the docstring with a factor 0.9 for the rounding of the
        # frequencies (relative error ~ u / sqrt(tol) << 0.1 sqrt(tol))
        assert float(w1 - w2) > 0.9 * math.sqrt(tol) / 2 * float(w1), (b, c, tol)


#: leading minors and the sign Sylvester gives -- inputs of the rule
DEFINITE_RULE = [((1.0, 2.0, 3.0, 4.0), 1), ((-1.0, 2.0, -3.0, 4.0), -1), ((1.0, 2.0, 0.0, 4.0), 0),
                 ((0.0, 2.0, 3.0, 4.0), 0), ((-1.0, 2.0, -3.0, 0.0), 0), ((1.0, -2.0, 3.0, 4.0), 0),
                 ((-1.0, -2.0, -3.0, -4.0), 0), ((math.nan, 1.0, 1.0, 1.0), 0)]


def test_definite_sign_rule():
    """Sylvester: +1 iff every leading minor > 0, -1 iff they alternate starting negative, 0 else
    (a zero minor is not definite)."""
    for minors, sign in DEFINITE_RULE:
        assert int(nf.definite_sign(minors)) == sign, minors
    got = nf.definite_sign((np.array([1.0, -1.0, 1.0]), np.array([1.0, 1.0, -1.0])))
    assert got.tolist() == [1, -1, 0]


def test_energy_case_at_a_double_frequency():
    """Definite H2 at a double frequency: stable by the energy whatever the linear step says (inside
    the double-frequency band it is degenerate); the 1:1 is listed, (1, -1) and (2, -2), where it is
    a resonance within tol (omega1 = omega2 exactly), not at the band's edge (omega1 - omega2 ~
    sqrt(TOL) omega1 there, far above tol omega1)."""
    w = band_w1("double", INSIDE * TOL)
    H = {**oscillators(w, 1.0), **quartic(*BETAS)}
    assert linear_normal_form(nf.hessian(H)).kind == "degenerate"
    r = kovalev_savchenko(H)
    assert r.stable is True and r.resonances == []
    assert r.reason == "energy: H2 is positive definite, a Lyapunov function (Dirichlet): stable whatever the resonances"
    r = kovalev_savchenko({**oscillators(1.0, 1.0), **quartic(*BETAS)})
    assert r.stable is True and r.resonances == [(1, -1), (2, -2)]
    assert r.reason == ("energy: H2 is positive definite, a Lyapunov function (Dirichlet): stable whatever the "
                        "resonances (resonances [(1, -1), (2, -2)] listed)")
    r = kovalev_savchenko({**oscillators(-w, -1.0), **quartic(*BETAS)})
    assert r.stable is True and r.reason.startswith("energy: H2 is negative definite")
    assert r.signs == (-1, -1)
