"""Validation of the Lie-Hori normaliser (common/lie_series.py) and of the numeric front
end runtime/normal_form.py (Birkhoff normal form, Kovalev-Savchenko test), before it is used
on a satellite.  Every expected value carries its provenance.

(a) closed-form normal forms: uncoupled anharmonic oscillators (first-order averaging, and the
    quartic oscillator's Birkhoff series to I^5, its coefficients checked by the action
    integral), a q1^2 q2^2 coupling, a negative-energy mode, the order-5 resonances 1:4 and 2:3
    (outside condition 2 of Kovalev-Savchenko: still stable), a cubic term at second order
    (Landau & Lifshitz), an independent SymPy transcription of de Moraes Eqs. 24-25 (exact
    rationals), and lie_series itself run with SymPy (symbolic frequencies) and mpmath
    coefficients;
(b) L4 of the planar circular restricted three-body problem, Taylor expansion built here:
    Routh's value, omega1^2 omega2^2 = 27 mu (1 - mu)/4, the 1:2 and 1:3 resonances, the
    Deprit & Deprit-Bartholome determinant D and mu_c by root finding on D0, A, B, C (and these
    against the independent transcription of (a) at 40 digits);
(c) action drift along the exact L4 flow: observed orders N + 1 for normalisation order N;
(d) canonicity of D, of the complexification and of the Lie transform; the composed Lie
    series reproduces the normal form;
(e) bad input.

Helper: the relation checked in (b) and stated in runtime.normal_form is D0 = -D/2.
"""
import math
import random
from functools import lru_cache

import mpmath
import numpy as np
import pytest
import sympy as sp

from common import lie_series as ls
from runtime import normal_form as nfm
from runtime.normal_form import kovalev_savchenko, normal_form


U = 2.0 ** -53      # the unit roundoff u of the error models below


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


def oscillators(w1, w2, extra=None):
    """H = w1 (q1^2 + p1^2)/2 + w2 (q2^2 + p2^2)/2 + extra (w may be negative)."""
    H = {(2, 0, 0, 0): w1 / 2, (0, 2, 0, 0): w1 / 2, (0, 0, 2, 0): w2 / 2, (0, 0, 0, 2): w2 / 2}
    for k, v in (extra or {}).items():
        H[k] = H.get(k, 0.0) + v
    return H


# Birkhoff series of the quartic oscillator H = (q^2 + p^2)/2 + c q^4:
#   N = I + 3/2 c I^2 - 17/4 c^2 I^3 + 375/16 c^3 I^4 - 10689/64 c^4 I^5 + ...
# (3/2: first-order averaging, <q^4> = <(2I)^2 sin^4> = 4 I^2 * 3/8 = 3 I^2/2.  The higher ones
# are the leading powers of n in the Rayleigh-Schroedinger series of the quantum quartic
# oscillator, i.e. its classical limit (Bender & Wu, Phys. Rev. 184 (1969) 1231), quoted from
# memory and written down before the normaliser was run; -17/4 is also obtained in closed
# form with symbolic coefficients in test_lie_series_with_sympy_and_mpmath_coefficients, but
# by the same code, so that is a check of coefficient-agnosticism, not of the value.  All five
# are checked independently of the normaliser in test_kappa_by_the_action_integral: the
# action I(E) of the 1-DOF oscillator by quadrature, E - sum_m kappa_m I^m = O(I^6).)
# For H = w (q^2 + p^2)/2 + c q^4 = w [I + (c/w) q^4]:  N = w sum_m kappa_m (c/w)^(m-1) I^m
# (a constant factor of H does not change the canonical transformation), valid for w < 0 too.
KAPPA = {1: 1.0, 2: 1.5, 3: -17 / 4, 4: 375 / 16, 5: -10689 / 64}


def quartic_coefficient(w, c, m):
    return w * KAPPA[m] * (c / w) ** (m - 1)


# --------------------------------------------------------------------------- (a)
# Bounds of (a).  H2 is diagonal here: D comes out block-diagonal, its off-block entries exactly
# 0 and the others within 2 ulp of 0 or +-1, bit for bit the same in AVX2 and noAVX2; all that
# follows is pure-Python float/complex arithmetic in lie_series (no SIMD loop, BLAS kernel or
# libm call), and the errors below were identical in the two environments.  No model sharper
# than "a few roundings per bracket" is at hand; measured, over every assertion of its kind in
# (a) (the largest: D0 in test_negative_energy_mode at degree 4, n_50 of the quartic series at
# degrees 6-10):
# bound: measured 1.1e-15 (AVX-512), 1.09e-15 (AVX2), 1.09e-15 (noAVX2) x 4.6: degree 4 and D0
REL_DEG4 = 5e-15
# bound: measured 2.1e-15 (AVX-512), 2.05e-15 (AVX2), 2.05e-15 (noAVX2) x 4.9: degrees 6-10
REL_DEG6 = 1e-14
# bound: model 8 u max|n| (max|n| = omega1 = 1.3): a coefficient that vanishes in exact
# arithmetic can only pick up rounding residues through off-block entries of D (each below a
# few u; exactly 0 here) times coefficients <= 1.3; measured exactly 0 (the monomial is absent)
# in AVX-512, AVX2 and noAVX2.  (Not used where D is generic: test_order5_... has its model.)
ABS_ZERO = 1e-15

def test_uncoupled_quartic_closed_form():
    """H = w1 I1 + w2 I2 + c1 q1^4 + c2 q2^4:  n_20 = 3 c1/2, n_02 = 3 c2/2, n_11 = 0 (first-order
    averaging, exact at degree 4: a quartic term has no second-order effect below degree 6);
    degree 6: n_30 = -17 c1^2/(4 w1), n_03 likewise, n_21 = n_12 = 0 (the modes are uncoupled)."""
    w1, w2, c1, c2 = 1.3, 0.7, 0.11, -0.07
    H = oscillators(w1, w2, {(4, 0, 0, 0): c1, (0, 0, 4, 0): c2})
    n = normal_form(H, 6)
    assert rel(n[(1, 0)], w1) < REL_DEG4 and rel(n[(0, 1)], w2) < REL_DEG4
    assert rel(n[(2, 0)], 3 * c1 / 2) < REL_DEG4 and rel(n[(0, 2)], 3 * c2 / 2) < REL_DEG4
    assert rel(n[(3, 0)], quartic_coefficient(w1, c1, 3)) < REL_DEG6
    assert rel(n[(0, 3)], quartic_coefficient(w2, c2, 3)) < REL_DEG6
    for k in ((1, 1), (2, 1), (1, 2)):
        assert abs(n.get(k, 0)) < ABS_ZERO
    r = kovalev_savchenko(H)
    assert r.stable is True and r.signs == (1, 1) and r.resonances == []
    (b11, b12), (b21, b22) = r.beta
    assert abs(b12) < ABS_ZERO
    assert rel(b11, 3 * c1 / 2) < REL_DEG4 and rel(b22, 3 * c2 / 2) < REL_DEG4
    # (41): D0 = -(beta11 alpha2^2 - 2 beta12 alpha1 alpha2 + beta22 alpha1^2)
    assert rel(r.D0, -(3 * c1 / 2 * w2 ** 2 + 3 * c2 / 2 * w1 ** 2)) < REL_DEG4


def test_quartic_oscillator_series_to_order_10():
    """One anharmonic mode embedded in 2 DOF, normalised to degree 10 (I^5): KAPPA above."""
    w1, w2, c = 1.3, 0.7, 0.1
    n = normal_form(oscillators(w1, w2, {(4, 0, 0, 0): c}), 10)
    for m in range(1, 6):
        assert rel(n[(m, 0)], quartic_coefficient(w1, c, m)) < REL_DEG6, m
    assert rel(n[(0, 1)], w2) < REL_DEG4
    # every other coefficient up to I^5 vanishes (mode 2 is harmonic and uncoupled); listed
    # explicitly, so that the check does not run over an empty set
    others = [(m1, m2) for m1 in range(6) for m2 in range(1, 6 - m1) if (m1, m2) != (0, 1)]
    assert len(others) == 14 and set(n) <= set(others) | {(m, 0) for m in range(1, 6)} | {(0, 1)}
    for k in others:
        assert abs(n.get(k, 0)) < ABS_ZERO, k


def test_kappa_by_the_action_integral():
    """KAPPA independently of the normaliser.  For the 1-DOF oscillator H = (q^2 + p^2)/2 + q^4
    the action of the orbit of energy E is I(E) = (2/pi) int_0^qmax sqrt(2 E - q^2 - 2 q^4) dq;
    with 2 E - q^2 - 2 q^4 = 2 (a - q^2)(q^2 + a + 1/2), a = qmax^2 = (sqrt(1 + 16 E) - 1)/4, and
    q = sqrt(a) sin t:  I = (2 sqrt 2 a/pi) int_0^(pi/2) cos^2 t sqrt(a sin^2 t + a + 1/2) dt (a
    smooth periodic integrand: mpmath quadrature to ~40 digits).  The Birkhoff series is the
    inverse function, E = sum_m kappa_m I^m, so r(E) = E - sum_(m <= 5) kappa_m I^m = O(I^6); a
    wrong kappa_m (m <= 5) makes r O(I^m).  The KAPPA values are dyadic rationals (exact floats)."""
    with mpmath.workdps(40):
        def action(E):
            a = (mpmath.sqrt(1 + 16 * E) - 1) / 4
            half = mpmath.mpf(1) / 2

            def f(t):
                return mpmath.cos(t) ** 2 * mpmath.sqrt(a * mpmath.sin(t) ** 2 + a + half)
            return 2 * mpmath.sqrt(2) * a / mpmath.pi * mpmath.quad(f, [0, mpmath.pi / 2])
        Is, rs = [], []
        for E in (mpmath.mpf(2) / 1000, mpmath.mpf(1) / 1000, mpmath.mpf(1) / 2000):
            I = action(E)
            Is.append(I)
            rs.append(E - mpmath.fsum(mpmath.mpf(KAPPA[m]) * I ** m for m in range(1, 6)))
        orders = [float(mpmath.log(rs[j] / rs[j + 1]) / mpmath.log(Is[j] / Is[j + 1]))
                  for j in range(2)]
    print(f"kappa check: order of E - sum_(m<=5) kappa_m I^m: {orders} (expected 6)")
    # bound: decision midpoint between 6 and the order 5 of a wrong kappa_5 would be 0.5;
    # asserted 0.1: the deviation is the relative size O(I) of the next term, measured 0.0127
    # and 0.0064 (mpmath's integer arithmetic: the same in AVX2, noAVX2 and on every machine)
    # x 7.9
    assert all(abs(o - 6) < 0.1 for o in orders), orders


def test_coupled_quartic_average():
    """c12 q1^2 q2^2 + d12 p1^2 p2^2: with q_k = sqrt(2 I_k) sin(theta_k), p_k = sqrt(2 I_k)
    cos(theta_k) and independent angles (non-resonant), <q1^2 q2^2> = <p1^2 p2^2> = I1 I2:
    n_11 = c12 + d12, i.e. beta12 = (c12 + d12)/2."""
    w1, w2, c12, d12 = 1.3, 0.7, 0.05, -0.02
    H = oscillators(w1, w2, {(2, 0, 2, 0): c12, (0, 2, 0, 2): d12})
    n = normal_form(H, 4)
    assert rel(n[(1, 1)], c12 + d12) < REL_DEG4
    assert abs(n.get((2, 0), 0)) < ABS_ZERO and abs(n.get((0, 2), 0)) < ABS_ZERO
    r = kovalev_savchenko(H)
    assert rel(r.beta[0][1], (c12 + d12) / 2) < REL_DEG4
    # (41) with beta11 = beta22 = 0: D0 = 2 beta12 alpha1 alpha2 = (c12 + d12) w1 w2
    assert rel(r.D0, (c12 + d12) * w1 * w2) < REL_DEG4


def test_negative_energy_mode():
    """H2 = w1 I1 - w2 I2: signs (+1, -1), alpha = (w1, -w2); averaging does not see the sign:
    n_02 = 3 c2/2, n_11 = c12; degree 6: n_03 = -17 c2^2/(4 alpha2) = +17 c2^2/(4 w2)."""
    w1, w2, c1, c2, c12 = 1.3, 0.7, 0.11, -0.07, 0.05
    H = oscillators(w1, -w2, {(4, 0, 0, 0): c1, (0, 0, 4, 0): c2, (2, 0, 2, 0): c12})
    r = kovalev_savchenko(H)
    # bound: model 9 u: the roots of x^2 + b x + c (b = omega1^2 + omega2^2 = 2.18, disc / b^2 =
    # 0.30: cancellation x 3.3 in the discriminant, halved by its square root) and their square
    # roots, <= 4 u each, plus the rounding of w1, w2 themselves; measured 0 (AVX2, noAVX2)
    assert r.signs == (1, -1) and r.alpha == pytest.approx((w1, -w2), rel=1e-15, abs=0)
    assert r.frequencies == pytest.approx((w1, w2), rel=1e-15, abs=0)   # bound: model 9 u (above)
    n = normal_form(H, 6)
    assert rel(n[(0, 1)], -w2) < REL_DEG4
    assert rel(n[(2, 0)], 3 * c1 / 2) < REL_DEG4 and rel(n[(0, 2)], 3 * c2 / 2) < REL_DEG4
    assert rel(n[(1, 1)], c12) < REL_DEG4
    assert rel(n[(0, 3)], quartic_coefficient(-w2, c2, 3)) < REL_DEG6
    a1, a2 = w1, -w2
    b11, b12, b22 = 3 * c1 / 2, c12 / 2, 3 * c2 / 2
    assert rel(r.D0, -(b11 * a2 ** 2 - 2 * b12 * a1 * a2 + b22 * a1 ** 2)) < REL_DEG4
    # both modes negative: signs (-1, -1)
    r2 = kovalev_savchenko(oscillators(-w1, -w2, {(4, 0, 0, 0): c1}))
    assert r2.signs == (-1, -1)


def test_mode_ordering_omega1_largest():
    """The mode of larger frequency is mode 1 whatever the input pair order."""
    w1, w2, c2 = 1.3, 0.7, 0.11
    H = oscillators(w2, w1, {(4, 0, 0, 0): c2})
    n = normal_form(H, 4)
    assert rel(n[(1, 0)], w1) < REL_DEG4 and rel(n[(0, 1)], w2) < REL_DEG4
    assert rel(n[(0, 2)], 3 * c2 / 2) < REL_DEG4


def test_order5_resonances_leave_the_theorem_stable():
    """Condition 2 of Kovalev-Savchenko excludes the resonances of order <= 4 only.  On the order-5
    resonances 1:4 (omega1 = 4 omega2, k = (1, -4)) and 2:3 (2 omega1 = 3 omega2, k = (2, -3)) with
    D0 != 0 (uncoupled quartic terms: beta11 = 3 c1/2, beta22 = 3 c2/2, beta12 = 0, so
    D0 = -(3 c1 omega2^2 + 3 c2 omega1^2)/2, first-order averaging as in
    test_uncoupled_quartic_closed_form), the theorem says stable and .resonances (order <= 4) is
    empty; the same with a negative-energy second mode (alpha = (omega1, -omega2), the resonance
    is then (1, 4), (2, 3)).  Not vacuous: ``resonances(alpha, 5)`` finds exactly that resonance
    (the frequencies are on it within the tolerance), and the order-6 Birkhoff form, which it
    forbids, is refused."""
    c1, c2 = 0.11, -0.07
    for w1, w2, (k1, k2) in ((1.2, 0.3, (1, -4)), (1.2, 0.8, (2, -3))):
        for s in (1, -1):
            H = oscillators(w1, s * w2, {(4, 0, 0, 0): c1, (0, 0, 4, 0): c2})
            r = kovalev_savchenko(H)
            assert r.alpha is not None and nfm.resonances(r.alpha, 5) == [(k1, s * k2)], (w1, w2, s)
            assert nfm.resonances(r.alpha, 4) == []
            assert r.stable is True and r.resonances == [], (w1, w2, s, r.reason)
            # s = +1: H2 definite, stable by the energy (Dirichlet) before the theorem is needed;
            # s = -1: indefinite, the Kovalev-Savchenko conditions decide
            assert ("energy" in r.reason) if s == 1 else ("conditions hold" in r.reason), (s, r.reason)
            D0 = -(3 * c1 * w2 ** 2 + 3 * c2 * w1 ** 2) / 2
            cond = (3 * abs(c1) * w2 ** 2 + 3 * abs(c2) * w1 ** 2) / abs(2 * D0)
            # bound: model 64 u cond: cond = the cancellation of (41) (1.2 and 5.6 here); D is
            # diagonal only up to rounding for these frequencies (entries 1 +- 2 ulp), each beta
            # a product of four of them (<= 16 u) plus a few roundings; measured
            # rel / (u cond) <= 13.1 (AVX2), 13.1 (noAVX2) x 4.9
            assert rel(r.D0, D0) < 64 * U * cond, (w1, w2, s, rel(r.D0, D0) / (U * cond))
            with pytest.raises(ValueError, match=rf"resonance \(k1, k2\) = \({k1}, {s * k2}\)"):
                normal_form(H, 6)


def test_cubic_second_order_landau_lifshitz():
    """H = (q^2 + p^2)/2 + a q^3 (+ a harmonic second mode): Landau & Lifshitz, Mechanics, Sec. 28:
    for U = x^2/2 + alpha x^3/3 (m = 1, omega0 = 1) the frequency is 1 - 5 alpha^2 A^2/12; with
    alpha = 3 a and A^2 = 2 I, dN/dI = 1 - 15 a^2 I/2, so N = I - 15 a^2 I^2/4 (a second-order
    effect of the cubic term: {H3, G3}/2).  For w (q^2 + p^2)/2 + a q^3 = w [I + (a/w) q^3]:
    n_20 = -15 a^2/(4 w)."""
    a = 0.3
    n = normal_form(oscillators(1.0, 0.7, {(3, 0, 0, 0): a}), 4)
    assert rel(n[(2, 0)], -15 * a * a / 4) < REL_DEG4
    w1 = 1.3
    n = normal_form(oscillators(w1, 0.7, {(3, 0, 0, 0): a}), 4)
    assert rel(n[(2, 0)], -15 * a * a / (4 * w1)) < REL_DEG4


# ---- independent SymPy transcription of de Moraes (18), (20), (24), (25), (28)-(30)

def _sympy_order4_actions(alpha, H3, H4, q1, p1, q2, p2, dps=None, residue_tol=None):
    """Coefficients (n_20, n_11, n_02) of the order-4 normal form by the paper's formulas,
    done with SymPy (no code shared with lie_series): complexify (18), G3 from (30),
    H4' = H4 + {H3, G3} + {{H2, G3}, G3}/2 (25; {H2, G4} only removes non-action terms),
    action part of H4' read with x y = -i I.  Exact coefficients (dps None): SymPy expressions,
    (28) checked exactly.  ``dps`` digits (SymPy Floats in, 1/sqrt 2 a Float): the same steps
    with sympy.Poly arithmetic (3x faster on dense input), (28) to ``residue_tol`` (absolute)."""
    x1, y1, x2, y2 = X = sp.symbols("x1 y1 x2 y2")
    if dps is None:
        r = 1 / sp.sqrt(2)
        make = sp.expand
    else:
        r = sp.sqrt(sp.Float(2, dps)) / 2

        def make(e):
            return sp.Poly(sp.expand(e), *X)
    sub = {q1: r * (x1 + sp.I * y1), p1: r * (sp.I * x1 + y1),
           q2: r * (x2 + sp.I * y2), p2: r * (sp.I * x2 + y2)}
    lam = [sp.I * alpha[0], sp.I * alpha[1]]
    H2c = make(lam[0] * x1 * y1 + lam[1] * x2 * y2)
    h3 = make(H3.xreplace(sub))
    h4 = make(H4.xreplace(sub))

    def pb(F, G):
        out = sum((F.diff(x) * G.diff(y) - F.diff(y) * G.diff(x) for x, y in ((x1, y1), (x2, y2))),
                  make(0))
        return sp.expand(out) if dps is None else out
    G3 = 0
    for (j1, m1, j2, m2), c in sp.Poly(h3, *X).terms():
        G3 += -c / (lam[0] * (m1 - j1) + lam[1] * (m2 - j2)) * x1**j1 * y1**m1 * x2**j2 * y2**m2
    G3 = make(G3)
    residue = pb(H2c, G3) + h3                                     # (28): must vanish
    if dps is None:
        assert sp.expand(residue) == 0
    else:
        assert all(abs(c) < residue_tol for c in residue.coeffs())
    H4n = h4 + pb(h3, G3) + pb(pb(H2c, G3), G3) * sp.Rational(1, 2)
    P = sp.Poly(sp.expand(H4n), *X) if dps is None else H4n
    return tuple(sp.expand(sp.expand(P.coeff_monomial(x1**a * y1**a * x2**b * y2**b)
                                        * (-sp.I) ** (a + b))) for a, b in ((2, 0), (1, 1), (0, 2)))


def test_sympy_eqs_24_25_independent():
    """A generic cubic + quartic 2-DOF Hamiltonian with exact rational coefficients and
    frequencies (13/10, +-7/10, non-resonant to order 4): the runtime's numbers vs the exact
    result of the independent transcription above, for H2 = w1 I1 + w2 I2 and with a
    negative-energy second mode."""
    q1, p1, q2, p2 = sp.symbols("q1 p1 q2 p2")
    W1, W2 = sp.Rational(13, 10), sp.Rational(7, 10)
    R = sp.Rational
    H3 = (R(3, 10) * q1**3 - R(1, 5) * q1 * q2**2 + R(1, 7) * p1 * p2 * q2
          + R(1, 4) * q1**2 * p2 - R(2, 9) * p1**3)
    H4 = (R(1, 9) * q1**4 + R(1, 20) * q1**2 * p2**2 - R(1, 13) * q2**4
          + R(1, 6) * q1 * p1 * q2 * p2)
    poly = sp.Poly(H3 + H4, q1, p1, q2, p2)
    for sgn in (1, -1):
        exact = _sympy_order4_actions((W1, sgn * W2), H3, H4, q1, p1, q2, p2)
        taylor = oscillators(float(W1), sgn * float(W2), {e: float(c) for e, c in poly.terms()})
        n = normal_form(taylor, 4)
        for key, ex in zip(((2, 0), (1, 1), (0, 2)), exact):
            assert ex.is_Rational
            # bound: measured 2.3e-14 (AVX2), 2.3e-14 (noAVX2) x 4.3, n_02 = 0.016 of the
            # negative-mode case (the others <= 2.4e-15): its terms cancel to 1/50 of their size.
            # D is block-diagonal and the same in both environments, the rest pure-Python
            # arithmetic (see the bounds of (a)); a lost or wrong term is O(1) relative
            assert rel(n[key], float(ex)) < 1e-13, (sgn, key, n[key], ex)


def test_lie_series_with_sympy_and_mpmath_coefficients():
    """lie_series is coefficient-agnostic: SymPy symbols give the closed forms exactly
    (n_20 = 3c/2 - 15 a^2/(4 w) for w I + a q^3 + c q^4: Landau-Lifshitz + averaging; n_30 of the
    quartic oscillator = -17 c^2/(4 w)), mpmath at 40 digits to 1e-35."""
    w, w2, a, c = sp.symbols("w w2 a c", positive=True)
    half = sp.Rational(1, 2)
    H = {(2, 0, 0, 0): w * half, (0, 2, 0, 0): w * half, (0, 0, 2, 0): w2 * half,
         (0, 0, 0, 2): w2 * half, (3, 0, 0, 0): a, (4, 0, 0, 0): c}
    Hc = ls.complexify(H, sp.I, 1 / sp.sqrt(2), simplify=sp.expand)
    nf = ls.normalise(Hc, [sp.I * w, sp.I * w2], 4, simplify=sp.cancel)
    n20 = nf.hamiltonian[(2, 2, 0, 0)] * (-sp.I) ** 2
    assert sp.simplify(n20 - (3 * c / 2 - 15 * a**2 / (4 * w))) == 0
    Hq = {k: v for k, v in H.items() if k != (3, 0, 0, 0)}
    nf6 = ls.normalise(ls.complexify(Hq, sp.I, 1 / sp.sqrt(2), simplify=sp.expand),
                       [sp.I * w, sp.I * w2], 6, simplify=sp.cancel)
    n30 = nf6.hamiltonian[(3, 3, 0, 0)] * (-sp.I) ** 3
    assert sp.simplify(n30 + sp.Rational(17, 4) * c**2 / w) == 0

    import mpmath as mp
    with mp.workdps(40):
        wv, av, cv = mp.mpf("1.3"), mp.mpf("0.3"), mp.mpf("0.11")
        Hm = {(2, 0, 0, 0): wv / 2, (0, 2, 0, 0): wv / 2, (0, 0, 2, 0): mp.mpf("0.35"),
              (0, 0, 0, 2): mp.mpf("0.35"), (3, 0, 0, 0): av, (4, 0, 0, 0): cv}
        Hcm = ls.complexify(Hm, mp.mpc(0, 1), mp.sqrt(mp.mpf(1) / 2))
        # bound: decision threshold for a divisor: the smallest non-zero one here is
        # |omega1 - 2 omega2| = 0.1, the zero ones are exact (action monomials)
        nfm_ = ls.normalise(Hcm, [mp.mpc(0, 1) * wv, mp.mpc(0, 1) * mp.mpf("0.7")], 4,
                            is_zero=lambda d: abs(d) < mp.mpf(10) ** -30)
        got = -nfm_.hamiltonian[(2, 2, 0, 0)]
        want = 3 * cv / 2 - 15 * av**2 / (4 * wv)
        # bound: measured 1.15e-41 (half of mpmath's eps at 40 digits, 2.3e-41: ~8 units in the
        # last of the 136 bits of got = -0.095) and 0, in AVX-512 (1.1e-41), AVX2 and noAVX2
        # (mpmath computes with Python integers, identically on every machine) x 4.3
        assert abs(got - want) < 5 * mp.mpf(10) ** -41 and abs(got.imag) < 5 * mp.mpf(10) ** -41


# --------------------------------------------------------------------------- (b) L4

SQ3 = math.sqrt(3.0)


@lru_cache(maxsize=None)
def l4_taylor_exact(N):
    """Taylor expansion of the planar CR3BP Hamiltonian (rotating frame, unit distance, mean
    motion and total mass) H = (px^2 + py^2)/2 + y px - x py - (1 - mu)/r1 - mu/r2, primaries
    at (-mu, 0) and (1 - mu, 0), about L4 = (1/2 - mu, sqrt 3/2), p = (-sqrt 3/2, 1/2 - mu),
    in the displacements (X, PX, Y, PY) = (q1, p1, q2, p2).  From L4 both primaries are at unit
    distance, r0 = (1/2, sqrt 3/2) and (-1/2, sqrt 3/2), so (Legendre generating function)
        1/|r0 + d| = sum_n |d|^n P_n(-(r0.d)/|d|) = sum_n sum_j [u^j]P_n (-(r0.d))^j |d|^(n-j),
    exact and mu-independent; every coefficient of degree >= 2 is c0 + mu c1.  Returns
    ({e: (c0, c1)} with c0, c1 exact SymPy numbers, the degree-1 part as a SymPy expression)
    (the latter must vanish)."""
    X, Y, PX, PY, mu, u = sp.symbols("X Y PX PY mu u")
    s3 = sp.sqrt(3)

    def inv_r(r0):
        dot, d2 = r0[0] * X + r0[1] * Y, X**2 + Y**2
        tot = 0
        for n in range(N + 1):
            for (j,), c in sp.Poly(sp.legendre(n, u), u).terms():
                tot += c * (-dot) ** j * d2 ** ((n - j) // 2)
        return tot
    x0, y0 = sp.Rational(1, 2) - mu, s3 / 2
    H = (((-y0 + PX) ** 2 + (x0 + PY) ** 2) / 2 + (y0 + Y) * (-y0 + PX) - (x0 + X) * (x0 + PY)
         - (1 - mu) * inv_r((sp.Rational(1, 2), s3 / 2)) - mu * inv_r((-sp.Rational(1, 2), s3 / 2)))
    P = sp.Poly(sp.expand(H), X, PX, Y, PY)
    parts, linear = {}, 0
    for e, c in P.terms():
        if sum(e) == 1:
            linear += c * X**e[0] * PX**e[1] * Y**e[2] * PY**e[3]
        elif sum(e) >= 2:
            cm = sp.Poly(sp.expand(c), mu)
            parts[e] = (cm.coeff_monomial(1), cm.coeff_monomial(mu))
    return parts, sp.simplify(linear)


@lru_cache(maxsize=None)
def l4_taylor_parts(N):
    """l4_taylor_exact with c0, c1 rounded to floats."""
    parts, linear = l4_taylor_exact(N)
    return {e: (float(c0), float(c1)) for e, (c0, c1) in parts.items()}, linear


def l4_taylor(mu, N=6):
    parts, _ = l4_taylor_parts(N)
    return {e: c0 + mu * c1 for e, (c0, c1) in parts.items()}


def l4_frequencies_closed(mu):
    """(omega1, omega2) at L4 in closed form, from lambda^4 + lambda^2 + w = 0 with
    w = omega1^2 omega2^2 = 27 mu (1 - mu)/4: omega^2 = (1 +- sqrt(1 - 4 w))/2 (omega2^2 written
    2 w/(1 + sqrt(1 - 4 w)), without cancellation).  No code shared with the normaliser.
    Float mu: floats; mpmath mu: mpmath numbers at the working precision."""
    sqrt = mpmath.sqrt if isinstance(mu, mpmath.mpf) else math.sqrt
    w = 27 * mu * (1 - mu) / 4
    s = sqrt(1 - 4 * w)
    return sqrt((1 + s) / 2), sqrt(2 * w / (1 + s))


# Published values (Deprit & Deprit-Bartholome 1967, AJ 72, 173; Meyer, Hall & Offin,
# Introduction to Hamiltonian Dynamical Systems): mu_R = (1 - sqrt(23/27))/2, the 1:2 and 1:3
# resonances and the zero of D, printed to 10 decimals; the printed digits are truncated, not
# rounded (mu_c = 0.01091366767... is printed 0.0109136676), so a printed value is below the
# true one by less than one unit of the 10th decimal, 1e-10.
MU_ROUTH = (1 - math.sqrt(23 / 27)) / 2
# bound: printed value (Deprit & Deprit-Bartholome 1967; Meyer-Hall-Offin), 10 decimals
MU_ROUTH_PRINTED = 0.0385208965
# bound: printed values (same sources), 10 decimals
MU_12_PRINTED, MU_13_PRINTED, MU_C_PRINTED = 0.0242938971, 0.0135160160, 0.0109136676
# bound: printed value: one unit of the 10th decimal (the printed digits are truncated)
PRINTED_10 = 1e-10


def D_published(w1, w2):
    """Arnold's determinant at L4, D = (36 - 541 w + 644 w^2)/(8 (1 - 4 w)(4 - 25 w)),
    w = omega1^2 omega2^2 (Deprit & Deprit-Bartholome 1967; Meyer-Hall-Offin)."""
    w = w1 * w1 * w2 * w2
    return (36 - 541 * w + 644 * w * w) / (8 * (1 - 4 * w) * (4 - 25 * w))


def ABC_recalled(w1, w2):
    """A, B, C of N = omega1 I1 - omega2 I2 + (A I1^2 + 2 B I1 I2 + C I2^2)/2 at L4,
    omega1 > omega2, as recalled from Meyer, Hall & Offin (after Deprit & Deprit-Bartholome
    1967), not re-checked against a printed copy (the search tool found none).  A and C
    agree with the normaliser as recalled; B only in magnitude: the sign used here is the one
    for which D = A omega2^2 + 2 B omega1 omega2 + C omega1^2 holds with the published D, and
    the one the normaliser gives (whose n_11 is checked independently for generic cubic and
    quartic terms in test_sympy_eqs_24_25_independent).  All three, as used here, are checked
    against a computation sharing no code with the normaliser in
    test_l4_abc_by_the_independent_transcription (to 1e-30 at 40 digits).  Works with
    floats and with mpmath numbers."""
    A = w2**2 * (81 - 696 * w1**2 + 124 * w1**4) / (72 * (1 - 2 * w1**2) ** 2 * (1 - 5 * w1**2))
    B = w1 * w2 * (43 + 64 * w1**2 * w2**2) / (
        6 * (1 - 2 * w1**2) * (1 - 2 * w2**2) * (4 - 25 * w1**2 * w2**2))
    C = w1**2 * (81 - 696 * w2**2 + 124 * w2**4) / (72 * (1 - 2 * w2**2) ** 2 * (1 - 5 * w2**2))
    return A, B, C


def test_l4_taylor_expansion_is_right():
    """The degree-1 part vanishes identically in mu (L4 is an equilibrium), and the degree-6
    polynomial matches the exact H with an error falling like |d|^7 (observed order printed).
    Both are evaluated at 40 digits (in double the error at |d| = 0.01, 1.2e-15, is only 7x the
    rounding of H ~ 1.5, u |H| = 1.7e-16, which moved the observed order from 6.99 to 7.07): the
    remaining floor is the rounding of the float Taylor coefficients, u |c| |d|^2 ~ 1e-20, 1e5
    below the errors."""
    parts, linear = l4_taylor_parts(6)
    assert linear == 0
    mu = 0.01
    tay = l4_taylor(mu)
    v = np.array([0.3, -0.5, 0.7, 0.2])
    errs = []
    with mpmath.workdps(40):
        h0 = _l4_exact_H_mp(mu, 0, 0, 0, 0)
        for s in (0.02, 0.01):
            z = s * v
            zm = [mpmath.mpf(float(x)) for x in z]
            poly = mpmath.fsum(mpmath.mpf(c) * mpmath.fprod(zm[i] ** e[i] for i in range(4))
                               for e, c in tay.items())
            errs.append(abs(_l4_exact_H_mp(mu, *z) - h0 - poly))
        order = float(mpmath.log(errs[0] / errs[1], 2))
    print(f"L4 Taylor degree-6 truncation error order: {order:.4f} (expected 7)")
    # bound: measured |order - 7| = 0.010 (the relative size O(|d|) of the degree-8 term; 40
    # digits in mpmath's integer arithmetic, the same in AVX2, noAVX2 and on every machine) x 5;
    # the order 6 of a wrong degree-6 coefficient is 20 bounds away
    assert abs(order - 7) < 0.05


def test_l4_frequencies_and_routh():
    """omega1^2 + omega2^2 = 1 and omega1^2 omega2^2 = 27 mu (1 - mu)/4 (characteristic equation of
    L4: lambda^4 + lambda^2 + 27 mu (1 - mu)/4 = 0); H2 = omega1 I1 - omega2 I2 (signs +1, -1, as in
    Meyer-Hall-Offin); above Routh's value the linearisation is unstable (stable False)."""
    assert 0 <= MU_ROUTH - MU_ROUTH_PRINTED < PRINTED_10
    for mu in (0.001, 0.01, 0.03):
        tay = l4_taylor(mu)
        r = kovalev_savchenko(tay)
        w1, w2 = r.frequencies
        # bound: measured 2.2e-16 (AVX-512), 2.2e-16 (AVX2), 1.1e-16 (noAVX2) x 4.5
        assert abs(w1**2 + w2**2 - 1) < 1e-15
        # omega1^2 omega2^2 = det P (the normaliser's det of the Hessian, x2 = c/x1): the
        # determinant, 27 mu/4 ~ 0.007 at mu = 0.001, cancels from products of O(1) entries.
        # bound: model 8 u cond_det, cond_det = perm(|P|)/|det P| (the sum of the moduli of the
        # 24 products of the determinant over its value: 666, 66, 22); measured
        # rel/(u cond_det) <= 1.3 (AVX2), 1.3 (noAVX2) x 6
        P = nfm.hessian(tay)
        cond_det = _permanent(np.abs(P)) / abs(np.linalg.det(P))
        assert rel(w1**2 * w2**2, 27 * mu * (1 - mu) / 4) < 8 * U * cond_det, (mu, cond_det)
        assert r.signs == (1, -1)
    # (not tolerances: points at 1e-4 relative above / below Routh's value, where the
    # discriminant of the characteristic polynomial is ~1e-4 of its size, far from tol = 1e-8)
    for mu in (MU_ROUTH * (1 + 1e-4), 0.04, 0.1, 0.5):   # bound: not a tolerance (above)
        r = kovalev_savchenko(l4_taylor(mu))
        assert r.stable is False and "unstable" in r.reason, mu
    # bound: not a tolerance (above)
    assert kovalev_savchenko(l4_taylor(MU_ROUTH * (1 - 1e-4))).stable is not False
    # at Routh's value itself the computed omega1 - omega2 is sqrt(rounding of the discriminant)
    # ~ 1e-8 omega1, at the default tol: tol = 1e-6 decides "double"
    r = kovalev_savchenko(l4_taylor(MU_ROUTH), tol=1e-6)
    assert r.stable is None and "double frequency" in r.reason


def _permanent(M):
    """The permanent of a 4x4 matrix (for |P|: the sum of the moduli of det's 24 products)."""
    import itertools
    return sum(math.prod(M[i, p[i]] for i in range(4)) for p in itertools.permutations(range(4)))


def test_l4_resonances():
    """1:2 (omega1 = 2 omega2) where omega2^2 = 1/5, i.e. mu (1 - mu) = 16/675; 1:3 where
    omega2^2 = 1/10, mu (1 - mu) = 1/75 (from omega1^2 + omega2^2 = 1 and
    omega1^2 omega2^2 = 27 mu (1 - mu)/4);
    both agree with the printed values; the theorem is silent there, and the 1:3 point (order 4)
    still has the fourth-order betas (G3 has no small divisor), with D0 = -D/2."""
    mu12 = (1 - math.sqrt(1 - 4 * 16 / 675)) / 2
    mu13 = (1 - math.sqrt(1 - 4 / 75)) / 2
    assert 0 <= mu12 - MU_12_PRINTED < PRINTED_10 and 0 <= mu13 - MU_13_PRINTED < PRINTED_10
    r = kovalev_savchenko(l4_taylor(mu12))
    assert r.stable is None and r.resonances == [(1, 2)] and r.beta is None
    r = kovalev_savchenko(l4_taylor(mu13))
    assert r.stable is None and r.resonances == [(1, 3)]
    # D_published at the closed-form frequencies (not the normaliser's).
    # bound: measured 2.0e-12 (AVX-512), 1.6e-12 (AVX2), 2.5e-12 (noAVX2) x 4.4: the rounding
    # of the normaliser (the float Taylor coefficients, D, the degree-3 and 4 brackets); the
    # formula's own evaluation error is < 1e-15 (see test_l4_arnold_determinant_and_abc)
    assert rel(r.D0, -D_published(*l4_frequencies_closed(mu13)) / 2) < 1.1e-11
    assert r.normal_form6 is None                  # a resonance of order <= 6: no Birkhoff form
    with pytest.raises(ValueError, match=r"resonance \(k1, k2\) = \(1, 3\)"):
        normal_form(l4_taylor(mu13), 4)
    with pytest.raises(ValueError, match=r"resonance \(k1, k2\) = \(1, 2\)"):
        normal_form(l4_taylor(mu12), 4)


# Rounding of the normaliser's degree-4 coefficients at L4.  At small mu the slow mode's normal
# coordinates are ~ omega2^-1/2 times the original ones, its cubic and quartic coefficients
# ~ omega2^-3/2 and omega2^-2, and the O(1) results n_20, n_11, n_02 are formed from terms
# ~ omega2^-4 that cancel: the relative error is ~ 2 u/omega2^4, 1e-11 at mu = 0.0005 (measured
# against the normal form at 40 digits); for mu >= 0.005 it is <= 3.4e-12.  No sharp model over the
# whole interval; measured over the ten mu of test_l4_arnold_determinant_and_abc (the largest at
# mu = 0.0005, 0.001 or 0.002), per coefficient:
# bound: measured 4.2e-11 (AVX-512), 1.03e-11 (AVX2), 3.0e-12 (noAVX2) x 4.8
L4_REL_A = 2e-10
# bound: measured 3.1e-11 (AVX-512), 2.9e-12 (AVX2), 1.49e-11 (noAVX2) x 4.8
L4_REL_B = 1.5e-10
# bound: measured 6.6e-12 (AVX-512), 2.09e-11 (AVX2), 1.9e-12 (noAVX2) x 4.8
L4_REL_C = 1e-10
# bound: measured 2.12e-11 (AVX2), 2.3e-12 (noAVX2) x 4.7 (D0 vs -D/2; not recorded on AVX-512)
L4_REL_D0 = 1e-10


def test_l4_arnold_determinant_and_abc():
    """D0 = -D/2 (D of Deprit & Deprit-Bartholome) on the whole stable interval away from the
    resonances, and n_20 = A/2, n_11 = B, n_02 = C/2 (ABC_recalled), both at the closed-form
    frequencies (l4_frequencies_closed, no code shared with the normaliser)."""
    worst = 0.0
    for mu in (0.0005, 0.002, 0.005, 0.008, 0.012, 0.018, 0.022, 0.028, 0.033, 0.037):
        r = kovalev_savchenko(l4_taylor(mu))
        w1, w2 = l4_frequencies_closed(mu)
        worst = max(worst, rel(r.D0, -D_published(w1, w2) / 2))
        A, B, C = ABC_recalled(w1, w2)
        n = normal_form(l4_taylor(mu), 4)
        assert rel(n[(2, 0)], A / 2) < L4_REL_A, mu
        assert rel(n[(1, 1)], B) < L4_REL_B, mu
        assert rel(n[(0, 2)], C / 2) < L4_REL_C, mu
        # the recalled A, B, C against the published D, both closed forms, at 40 digits (in
        # double the identity, which needs omega1^2 + omega2^2 = 1, loses up to 9e-15 near
        # Routh's value, where 1 - 2 omega1^2 -> 0 amplifies the rounding of the frequencies)
        with mpmath.workdps(40):
            m1, m2 = l4_frequencies_closed(mpmath.mpf(mu))
            Am, Bm, Cm = ABC_recalled(m1, m2)
            ident = rel(Am * m2**2 + 2 * Bm * m1 * m2 + Cm * m1**2, D_published(m1, m2))
            # bound: model 1e-30: 40-digit evaluation, amplified at most ~1e2 (near Routh's
            # value); measured <= 3.2e-40 (mpmath: the same on every machine)
            assert ident < mpmath.mpf(10) ** -30, (mu, ident)
    print(f"max relative deviation of D0 from -D/2: {worst:.1e}")
    assert worst < L4_REL_D0


def test_l4_abc_by_the_independent_transcription():
    """ABC_recalled and D_published at one L4 point (mu = 1/50) against a computation that shares
    no code with the normaliser (runtime.normal_form, common.lie_series) nor with the two
    formulas: the exact Taylor coefficients (l4_taylor_exact) at 40 digits; D from mpmath's
    eigenvectors of J P (for the eigenvalue i omega, v = a + i b, c = a^T J b: the columns
    (a, b)/sqrt(c), or (b, a)/sqrt(-c) with energy sign -1 when c < 0; eigenvectors of distinct
    eigenvalues are symplectic-orthogonal, so D^T J D = J needs no Gram-Schmidt); H2, H3, H4 in
    those coordinates by SymPy substitution (H2 must come out diagonal); and the transcription of
    de Moraes (24)-(25) above, in 40-digit Floats.  n_20 = A/2, n_11 = B, n_02 = C/2 and
    D0 = -D/2 must then hold to the precision of the computation."""
    dps = 40
    mu = sp.Rational(1, 50)
    parts, _ = l4_taylor_exact(4)
    coef = {e: sp.N(c0 + mu * c1, dps) for e, (c0, c1) in parts.items()}
    X, PX, Y, PY = sp.symbols("X PX Y PY")
    q1, p1, q2, p2 = sp.symbols("q1 p1 q2 p2")
    with mpmath.workdps(dps):
        P = mpmath.zeros(4, 4)
        for e, c in coef.items():
            if sum(e) == 2:
                i, j = [k for k, a in enumerate(e) for _ in range(a)]
                P[i, j] += mpmath.mpf(str(c)) * (2 if i == j else 1)
                if i != j:
                    P[j, i] += mpmath.mpf(str(c))
        Jm = mpmath.matrix(nfm.J.tolist())
        ev, vecs = mpmath.eig(Jm * P)
        cols, alpha = [], []
        upper = [k for k in range(4) if mpmath.im(ev[k]) > 0]
        for k in sorted(upper, key=lambda k: -mpmath.im(ev[k])):        # omega1 > omega2
            a = mpmath.matrix([mpmath.re(x) for x in vecs[:, k]])
            b = mpmath.matrix([mpmath.im(x) for x in vecs[:, k]])
            c = (a.T * Jm * b)[0]
            cols += [a / mpmath.sqrt(c), b / mpmath.sqrt(c)] if c > 0 else \
                [b / mpmath.sqrt(-c), a / mpmath.sqrt(-c)]
            alpha.append(mpmath.im(ev[k]) * (1 if c > 0 else -1))
        Z = (q1, p1, q2, p2)
        sub = {old: sum(sp.Float(str(cols[j][i]), dps) * Z[j] for j in range(4))
               for i, old in enumerate((X, PX, Y, PY))}

        def part(d):
            return sp.expand(sum(c * X**e[0] * PX**e[1] * Y**e[2] * PY**e[3]
                                 for e, c in coef.items() if sum(e) == d).xreplace(sub))
        H2, H3, H4 = part(2), part(3), part(4)
        al = tuple(sp.Float(str(a), dps) for a in alpha)
        H2_diag = sum(a * (q**2 + p**2) / 2 for a, (q, p) in zip(al, ((q1, p1), (q2, p2))))
        # bound: model 1e-30: 40-digit arithmetic (the eigenvectors to ~1e-38, a few
        # operations per coefficient of O(1)); measured 1e-40 .. 1e-39
        assert all(abs(c) < 1e-30 for c in sp.Poly(sp.expand(H2 - H2_diag), *Z).coeffs())
        # bound: model 1e-30 (as above; the residue of (28) measured 3e-40)
        got = _sympy_order4_actions(al, H3, H4, *Z, dps=dps, residue_tol=1e-30)
        n20, n11, n02 = (mpmath.mpc(str(sp.re(v)), str(sp.im(v))) for v in got)
        w1, w2 = alpha[0], -alpha[1]
        assert alpha[0] > 0 > alpha[1] and w1 > w2 > 0
        A, B, C = ABC_recalled(w1, w2)
        D0 = -(n20 * alpha[1] ** 2 - n11 * alpha[0] * alpha[1] + n02 * alpha[0] ** 2)
        errs = [rel(n20, A / 2), rel(n11, B), rel(n02, C / 2), rel(D0, -D_published(w1, w2) / 2)]
        print(f"L4 at mu = 1/50, independent transcription vs ABC_recalled, D_published: "
              f"{[mpmath.nstr(x, 3) for x in errs]}")
        # bound: model 1e-30: 40 digits times the amplification of rounding by the cancellation
        # of the coefficients near this mu, 1e3 .. 2e4 (the normaliser's double-precision errors
        # at mu = 0.022 and 0.018, 1.9e-13 and 2.4e-12, are 1.7e3 u and 2.2e4 u): ~1e-36;
        # measured 1.1e-37 .. 5.3e-37 (mpmath and SymPy Floats: the same on every machine)
        assert all(x < mpmath.mpf(10) ** -30 for x in errs), errs


def test_l4_mu_c_root_of_D0():
    """mu_c: the zero of D0 in (0, mu_12), by Brent's method on the normaliser's D0; the printed
    0.0109136676 and the closed-form root of 36 - 541 w + 644 w^2 (w = 27 mu (1 - mu)/4)."""
    from scipy.optimize import brentq

    xtol, rtol = 1e-15, 1e-15        # Brent's stopping test: |step| <= xtol + rtol |mu|
    mu_c = brentq(lambda m: kovalev_savchenko(l4_taylor(m)).D0, 0.005, 0.013, xtol=xtol,
                  rtol=rtol)
    wc = (541 - math.sqrt(541**2 - 4 * 644 * 36)) / (2 * 644)
    mu_closed = (1 - math.sqrt(1 - 16 * wc / 27)) / 2
    print(f"mu_c: normaliser {mu_c:.12f}, closed form {mu_closed:.12f}, printed {MU_C_PRINTED}")
    # bound: model |mu_c - mu_closed| <= xtol + rtol mu_c + K u S / |dD0/dmu|: the root of the
    # computed D0 moves by its rounding error over the slope.  |dD0| <= K u S with S the size of
    # the terms D0 is formed from (runtime.normal_form._d0_scale: 704 at mu_c) and K = 64:
    # |dD0|/(u S) measured <= 14.3 (AVX2), 13.9 (noAVX2) at mu_c, against the 40-digit normal
    # form; slope 123 (central difference): bound 4.2e-14.  Measured |mu_c - mu_closed| 5.6e-15
    # (AVX-512), 9.3e-15 (AVX2), 3.7e-16 (noAVX2).
    bnf = nfm.birkhoff(l4_taylor(mu_c), 4)
    rc = kovalev_savchenko(l4_taylor(mu_c))
    S = nfm._d0_scale(bnf, rc.beta, rc.alpha)
    h = 1e-6                                    # bound: not a tolerance (difference step)
    slope = (kovalev_savchenko(l4_taylor(mu_c + h)).D0
             - kovalev_savchenko(l4_taylor(mu_c - h)).D0) / (2 * h)
    model = xtol + rtol * mu_c + 64 * U * S / abs(slope)
    assert abs(mu_c - mu_closed) < model, (mu_c - mu_closed, model, S, slope)
    assert 0 <= mu_closed - MU_C_PRINTED < PRINTED_10   # truncated digits (measured 7.7e-11)
    r = kovalev_savchenko(l4_taylor(mu_c))
    assert r.stable is None and "condition 3" in r.reason
    assert isinstance(r.normal_form6, dict) and (3, 0) in r.normal_form6
    # bound: not tolerances: mu = 0.005 and 0.02 lie on either side of mu_c and away from the
    # resonances mu_13 = 0.0135, mu_12 = 0.0243 (|D0| = 0.42 and 4.7: 2e4 and 3e5 times the
    # zero test's tol x S)
    assert kovalev_savchenko(l4_taylor(0.005)).stable is True
    assert kovalev_savchenko(l4_taylor(0.02)).stable is True   # bound: not a tolerance (above)


# --------------------------------------------------------------------------- (c)

def _poly_eval(P, Z):
    """P at the columns of Z (4, n)."""
    tot = np.zeros(Z.shape[1])
    for e, c in P.items():
        tot += c * np.prod([Z[i] ** e[i] for i in range(4)], axis=0)
    return tot


def _action_polys(taylor, N):
    """The normal-form actions I_k = i x_k y_k (new variables) as real polynomials in the
    original z, truncated at degree N: inverse Lie transform, then X = M^-1 z."""
    b = nfm.birkhoff(taylor, N)
    Minv = [[complex(b.Minv[i, j]) for j in range(4)] for i in range(4)]
    out = []
    for k in range(2):
        e = [0, 0, 0, 0]
        e[2 * k] = e[2 * k + 1] = 1
        old = ls.inverse_transform({tuple(e): 1j}, b.lie.generators, N)
        Pz = ls.linear_substitute(old, Minv)
        # bound: measured 1.3e-13 (AVX-512), 3.7e-14 (AVX2), 1.04e-13 (noAVX2) x 4.6, relative
        # to the largest coefficient (the imaginary parts are rounding of the complex algebra)
        assert max(abs(c.imag) for c in Pz.values()) < 6e-13 * max(abs(c) for c in Pz.values())
        out.append({e: c.real for e, c in Pz.items()})
    return b, out


def _l4_exact_H_mp(mu, X, PX, Y, PY):
    """l4_exact_H in mpmath at the working precision (floats in, mpf out)."""
    mu, X, PX, Y, PY = (mpmath.mpf(float(v)) for v in (mu, X, PX, Y, PY))
    s3 = mpmath.sqrt(3)
    x, y = mpmath.mpf(1) / 2 - mu + X, s3 / 2 + Y
    px, py = -s3 / 2 + PX, mpmath.mpf(1) / 2 - mu + PY
    r1, r2 = mpmath.hypot(x + mu, y), mpmath.hypot(x - 1 + mu, y)
    return (px * px + py * py) / 2 + y * px - x * py - (1 - mu) / r1 - mu / r2


def test_action_drift_orders_along_exact_l4_flow():
    """Normalised to degree N, the actions drift along the exact flow by O(eps^(N+1)) (dI/dt =
    {I, remainder of degree N+1}, plus the O(eps^(N+1)) truncation of I itself): the observed
    order for N = 2..6 must be N + 1.  mu = 0.01 (non-resonant to order 6), T = 50 (2.1 slow
    periods 2 pi/omega2, 7.7 fast ones), amplitudes 5e-4..4e-3 in the normal coordinates (the slow
    mode's nonlinearity scale is ~ omega2^2 ~ mu: larger amplitudes leave the asymptotic regime).

    Machine independence: the starting direction is D (the linear step) applied to a fixed
    vector; D's eigenvector phases are fixed by ``normal_form._null_vector`` (before that they
    came from the SVD and depended on the OpenBLAS kernel, which changed the observed order for
    N = 3 from 4.00 to 4.34).

    Fitting window: a drift counts only if it is above 100 x the integration floor, the drift of
    the exactly conserved H along the same numerical trajectory scaled to the actions
    (|dH| / |H - H(L4)| x max I) and above 1e3 u max I (rounding of the action polynomials); the
    order is fitted over the amplitudes that pass (at least 3).  Floors measured: 1.8e-18 ..
    1.7e-17 (the integrator's); 19 of 20 drifts pass (N = 6 at eps = 5e-4, 2.3e-17, is dropped).

    Bound: |order - (N + 1)| < 0.5, the midpoint between the right order and that of a
    normaliser that is wrong at degree N (drift O(eps^N)); measured |order - (N + 1)| <= 0.09 in
    both numerical environments tried (default AVX2/FMA3 + OpenBLAS Haswell kernels, and
    NPY_DISABLE_CPU_FEATURES="AVX2 FMA3" + OPENBLAS_CORETYPE=Sandybridge)."""
    from scipy.integrate import solve_ivp

    mu, T = 0.01, 50.0
    tay = l4_taylor(mu)
    polys = {}
    for N in range(2, 7):
        b, polys[N] = _action_polys(tay, N)
    direction = b.linear.D @ np.array([0.8, 0.2, 0.5, -0.6])
    with mpmath.workdps(30):
        H_eq = _l4_exact_H_mp(mu, 0.0, 0.0, 0.0, 0.0)

    def rhs(t, s):
        X, Y, PX, PY = s
        x, y = 0.5 - mu + X, SQ3 / 2 + Y
        px, py = -SQ3 / 2 + PX, 0.5 - mu + PY
        r1, r2 = math.hypot(x + mu, y), math.hypot(x - 1 + mu, y)
        Ux = -(1 - mu) * (x + mu) / r1**3 - mu * (x - 1 + mu) / r2**3
        Uy = -(1 - mu) * y / r1**3 - mu * y / r2**3
        return [px + y, py - x, py + Ux, -px + Uy]

    u = 2.0 ** -53
    eps = np.array([5e-4, 1e-3, 2e-3, 4e-3])
    drift = {N: [] for N in polys}
    floor = []
    ts = np.linspace(0.0, T, 801)
    for ep in eps:
        z0 = ep * direction                              # (X, PX, Y, PY)
        sol = solve_ivp(rhs, (0.0, T), [z0[0], z0[2], z0[1], z0[3]], method="DOP853",
                        rtol=1e-13, atol=1e-17, dense_output=True)
        S = sol.sol(ts)
        Z = np.array([S[0], S[2], S[1], S[3]])
        # H - H(L4) at 30 digits (in double it cancels to ~u |H| / eps^2) at every 16th sample
        with mpmath.workdps(30):
            dH = [_l4_exact_H_mp(mu, *Z[:, j]) - H_eq for j in range(0, Z.shape[1], 16)]
            rel_dH = float(max(abs(h - dH[0]) for h in dH) / abs(dH[0]))
        I_scale = max(np.abs(_poly_eval(P, Z)).max() for P in polys[2])
        floor.append(max(rel_dH * I_scale, 1e3 * u * I_scale))
        for N, (P1, P2) in polys.items():
            I1, I2 = _poly_eval(P1, Z), _poly_eval(P2, Z)
            drift[N].append(max(np.abs(I1 - I1[0]).max(), np.abs(I2 - I2[0]).max()))
    for N in polys:
        keep = [j for j in range(len(eps)) if drift[N][j] > 100 * floor[j]]
        assert len(keep) >= 3, (N, drift[N], floor)
        order = np.polyfit(np.log(eps[keep]), np.log(np.array(drift[N])[keep]), 1)[0]
        print(f"normalisation order {N}: action drift order {order:.2f} (expected {N + 1}) over "
              f"{len(keep)} amplitudes; drifts {[f'{d:.2g}' for d in drift[N]]}, floors {[f'{f:.2g}' for f in floor]}")
        assert abs(order - (N + 1)) < 0.5, (N, order, drift[N])   # bound: decision midpoint (docstring)


# --------------------------------------------------------------------------- (d)

def _random_dense_taylor(order, seed=3):
    """All monomials of degrees 2..order present: a stable, non-resonant H2 (omega ~ 1.3, 0.7
    plus random couplings) and random coefficients in [-0.5, 0.5] above."""
    rng = random.Random(seed)
    H = oscillators(1.3, 0.7)
    for d in range(2, order + 1):
        for e in ls.monomials(4, d):
            H[e] = H.get(e, 0.0) + (0.05 if d == 2 else 0.5) * rng.uniform(-1, 1)
    return H


def test_linear_step_is_symplectic_and_diagonalises():
    """D^T J D = J and D^T P D = diag(alpha1, alpha1, alpha2, alpha2) (i.e. the sign rule of the
    linear step is right) for a dense H2, for a negative mode and for L4; the complexification
    C and M = D C are canonical (C^T J C = J, valence 1), exactly in SymPy."""
    # bound: model k n u |A||B|: the rounding of a product of 4x4 matrices is <= n u |A||B|
    # (n = 4 terms per entry; |A||B| the product of the moduli, its largest entry), k = 8 also
    # for complex products and for the rounding D, M already carry; measured
    # err/(u |A||B|) <= 4.0 (AVX2), 4.0 (noAVX2) (i.e. k n measured 4, bound 32: x 8)
    # (the AVX-512 values behind the earlier fixed bounds 4e-15, 5e-15, 3e-15, 2e-15, i.e.
    # 1.0e-15, 1.3e-15, 7.0e-16, 4.5e-16, are below 0.37 of the smallest model bound of any
    # case, 32 u = 3.55e-15; L4's, with |D|^2 ~ 25, are 4e-14 .. 2e-13)
    def model(*Ms):
        prod = np.abs(Ms[0])
        for X in Ms[1:]:
            prod = prod @ np.abs(X)
        return 32 * U * float(prod.max())
    absJ = np.abs(nfm.J)
    for tay in (_random_dense_taylor(2), oscillators(1.3, -0.7), l4_taylor(0.01)):
        P = nfm.hessian(nfm.check_taylor(tay))
        lin = nfm.linear_normal_form(P)
        D = lin.D
        assert np.abs(D.T @ nfm.J @ D - nfm.J).max() < model(D.T, absJ, D)
        a1, a2 = lin.alpha
        assert np.abs(D.T @ P @ D - np.diag([a1, a1, a2, a2])).max() < model(D.T, P, D)
        M = nfm._complex_matrix(D)
        assert np.abs(M.T @ nfm.J @ M - nfm.J).max() < model(M.T, absJ, M)
        b = nfm.birkhoff(tay, 2)
        assert np.abs(b.M @ b.Minv - np.eye(4)).max() < model(b.M, b.Minv)
        # h2_residual: relative to omega1, lin.residual: relative to max|P| max|D|^2.
        # bound: measured 1.6e-15 (AVX2), 9.9e-16 (noAVX2) x 6.2 and 3.4e-16 (AVX2),
        # 3.4e-16 (noAVX2) x 4.4
        assert b.h2_residual < 1e-14 and lin.residual < 1.5e-15
    C = sp.Matrix(ls.complexification_matrix(2, sp.I, 1 / sp.sqrt(2)))
    Jm = sp.Matrix(nfm.J.astype(int))
    assert sp.simplify(C.T * Jm * C - Jm) == sp.zeros(4, 4)
    Ci = sp.Matrix(ls.decomplexification_matrix(2, sp.I, 1 / sp.sqrt(2)))
    assert sp.simplify(C * Ci) == sp.eye(4)
    # Eq. 20 exactly: w (q^2 + p^2)/2 -> i w x y; and realify inverts complexify
    w = sp.Symbol("w")
    H2 = {(2, 0, 0, 0): w / 2, (0, 2, 0, 0): w / 2}
    assert ls.complexify(H2, sp.I, 1 / sp.sqrt(2), simplify=sp.expand) == {(1, 1, 0, 0): sp.I * w}
    P = _random_dense_taylor(4)
    back = ls.realify(ls.complexify(P))
    # coefficients <= 0.5 + 1.3/2.  bound: measured 2.2e-16 (AVX-512), 2.2e-16 (AVX2),
    # 2.2e-16 (noAVX2) x 4.5 (pure-Python complex arithmetic, no numpy)
    assert max(abs(back.get(e, 0) - P.get(e, 0)) for e in set(back) | set(P)) < 1e-15
    # the same through the polynomial algebra: {q(x, y), p(x, y)} = 1, the rest 0, exactly
    images = [ls.linear_substitute(ls.coordinate(4, i, sp.Integer(1)), C.tolist(),
                                   simplify=sp.expand) for i in range(4)]
    assert ls.is_canonical(images, 0, is_zero=lambda c: sp.simplify(c) == 0,
                           simplify=sp.expand)


def _abs(P):
    return {e: abs(c) for e, c in P.items()}


def _max_by_degree(P):
    return {d: max(abs(c) for c in Q.values()) for d, Q in ls.by_degree(P).items()}


def test_lie_transform_canonical_and_reproduces_normal_form():
    """For a dense H to degree 6 and for L4 (mu = 0.01, generators up to ~1e5 from the divisors
    omega1 - 3 omega2, omega1 - 4 omega2): the old variables as polynomials in the new ones
    (composed Lie series, truncated at N) have canonical brackets through degree N - 1; H o that
    map, truncated at N, is the normal form; so is the Lie series of H; inverse o direct is the
    identity through degree N; the canonicity check has teeth (a rescaled coordinate fails, in
    both cases, by the same relative measure).
    Rounding scales (the tests must not depend on the conditioning): for degree d of a bracket,
    max_a m_a m_(d+2-a) (m_a the largest image coefficient of degree a); for the composition,
    the same composition done with |coefficients| (the sum of the moduli of all
    contributions)."""
    def max_image_coefficients(imgs):
        m = {}
        for im in imgs:
            for d, v in _max_by_degree(im).items():
                m[d] = max(m.get(d, 0.0), v)
        return m

    def relative_defect(imgs):
        """max over d < N of |{Z_i, Z_j} - J_ij| of degree d over its rounding scale."""
        m = max_image_coefficients(imgs)
        defect = ls.canonicity_defect(imgs, N - 1)
        out = []
        for d in range(N):
            scale = max(m[a] * m[d + 2 - a] for a in range(1, d + 2) if a in m and d + 2 - a in m)
            worst = max([abs(c) for P in defect.values() for e, c in P.items() if sum(e) == d]
                        or [0])
            out.append(worst / scale)
        return max(out)

    N = 6
    images_of = {}
    for name, tay in (("dense", _random_dense_taylor(6)), ("L4", l4_taylor(0.01))):
        b = nfm.birkhoff(tay, N)
        gens, Hc, Hn = b.lie.generators, b.H_complex, b.lie.hamiltonian
        images = ls.transform_coordinates(gens, 4, N)
        m = max_image_coefficients(images)
        # bound: measured 1.8e-15 (AVX-512), 2.0e-15 (AVX2), 2.1e-15 (noAVX2) x 4.7
        assert relative_defect(images) <= 1e-14
        bad = list(images)
        bad[0] = ls.scale(bad[0], 1.001)
        # teeth: q1 -> 1.001 q1 makes {q1, p1} = 1.001: a defect of 1e-3 at degree 0, whose
        # scale m_1^2 is 1 (the linear part of the images is the identity).
        # bound: closed form 1e-3 (the rescaling), asserted > 1e-4; rounding is below 1e-14
        assert relative_defect(bad) > 1e-4
        bound = _max_by_degree(ls.substitute(_abs(Hc), [_abs(im) for im in images], N))
        for result in (ls.substitute(Hc, images, N), ls.apply_transform(Hc, gens, N)):
            for d, err in _max_by_degree(ls.sub(result, Hn)).items():
                # bound: measured 1.3e-16 (AVX-512), 9.5e-17 (AVX2), 1.5e-16 (noAVX2) x 4
                assert err <= 6e-16 * bound[d], (d, err, bound[d])
        big = max(m.values())
        for i in range(4):
            back = ls.inverse_transform(images[i], gens, N)
            d = ls.sub(back, ls.coordinate(4, i, 1))
            # bound: measured 2.1e-15 (AVX2), 1.4e-15 (noAVX2) x 4.7, relative to the largest
            # image coefficient
            assert max((abs(c) for c in d.values()), default=0) < 1e-14 * big
        # only action monomials survive (non-resonant)
        assert all(e[0] == e[1] and e[2] == e[3] for e in Hn)
        images_of[name] = images
    # ls.is_canonical itself, with an absolute threshold, on the dense case (L4's image
    # coefficients reach 9e6, its absolute defects 2e-8: no absolute threshold fits both).
    # bound: decision threshold between the dense map's largest absolute defect, 4.9e-12
    # (AVX2), 5.7e-12 (noAVX2) (x 175) and the 1e-3 of the rescaled map (/ 1e6)
    def is_zero(c):
        return abs(c) < 1e-9
    dense = images_of["dense"]
    assert ls.is_canonical(dense, N - 1, is_zero=is_zero)
    bad = list(dense)
    bad[0] = ls.scale(bad[0], 1.001)
    assert not ls.is_canonical(bad, N - 1, is_zero=is_zero)


def test_invariance_under_linear_symplectic_change():
    """The Birkhoff normal form in the actions is a symplectic invariant: H o S for a random
    linear symplectic S = expm(J K) (K symmetric) must give the same coefficients (to order 6),
    whatever D the linear step finds for the mixed Hessian."""
    from scipy.linalg import expm

    rng = np.random.default_rng(7)
    K = rng.normal(scale=0.3, size=(4, 4))
    S = expm(nfm.J @ (K + K.T))
    # bound: measured 2.2e-16 (AVX-512 machine), 4.4e-16 (AVX2), 2.2e-16 (no AVX2/FMA) x 4
    assert np.abs(S.T @ nfm.J @ S - nfm.J).max() < 1.8e-15
    H = _random_dense_taylor(6)
    HS = ls.linear_substitute(H, S.tolist())
    n0, n1 = normal_form(H, 6), normal_form(HS, 6)
    assert n0.keys() == n1.keys()
    scale = max(abs(v) for v in n0.values())
    # bound: measured 4.3e-16 (AVX-512 machine), 1.1e-15 (AVX2), 4.2e-15 (no AVX2/FMA,
    # Sandybridge BLAS) x 4: thousands of operations per coefficient, no error model that is
    # sharp; a non-symplectic S (S[0, 0] * (1 + 1e-10)) moves the coefficients by ~1e-10
    assert max(abs(n0[k] - n1[k]) for k in n0) < 1.7e-14 * scale


def test_dense_orders_4_6_8_give_every_action_monomial():
    """Dense H (all monomials of degrees 2..N): the normal form has every action monomial
    I1^m1 I2^m2, 1 <= m1 + m2 <= N/2, and nothing else.  (Its cost is a benchmark, not a test:
    `make bench`, de Moraes section, "normaliser".)"""
    for N in (4, 6, 8):
        n = normal_form(_random_dense_taylor(N), N)
        assert sorted(n) == sorted((m1, d - m1) for d in range(1, N // 2 + 1) for m1 in range(d + 1))


# --------------------------------------------------------------------------- (e)

def test_bad_input_messages():
    good = oscillators(1.3, 0.7)
    cases = [
        ({(2, 0, 0, 0): math.nan}, r"^taylor\[\(2, 0, 0, 0\)\] must be finite, got nan$"),
        ({(0, 0, 2, 0): np.float64(-np.inf)},
         r"^taylor\[\(0, 0, 2, 0\)\] must be finite, got -inf$"),
        ({(2, 0, 0): 1.0}, r"^taylor key \(2, 0, 0\) must be a tuple of 4 non-negative integers"),
        ({(2, -1, 0, 1): 1.0}, r"^taylor key \(2, -1, 0, 1\) has a negative exponent$"),
        ({(3.0, 0, 0, 0): 1.0}, r"^taylor key \(3\.0, 0, 0, 0\) must be a tuple of 4"),
        ({(3, 0, 0, 0): 1 + 2j},
         r"^taylor\[\(3, 0, 0, 0\)\] must be real, got the complex value \(1\+2j\)$"),
        ({(3, 0, 0, 0): np.complex128(0.5j)}, r"must be real, got the complex value 0\.5j$"),
        ({(3, 0, 0, 0): "1"}, r"^taylor\[\(3, 0, 0, 0\)\] must be a real number, got '1'$"),
        ({(1, 0, 0, 0): 0.5}, r"^taylor\[\(1, 0, 0, 0\)\] is a degree-1 \(the origin is not an "
                              r"equilibrium\) term; it must be zero, got 0\.5$"),
        ({(0, 0, 0, 0): 2.0}, r"^taylor\[\(0, 0, 0, 0\)\] is a constant \(degree-0\) term"),
    ]
    for extra, msg in cases:
        H = dict(good)
        H.update(extra)
        for f in (kovalev_savchenko, lambda t: normal_form(t, 4)):
            with pytest.raises(ValueError, match=msg):
                f(H)
    # zero-valued degree-0/1 entries are allowed
    # bound: not a tolerance: the 0.0 are input entries (zero-valued degree-0/1 terms are accepted)
    assert kovalev_savchenko({**good, (0, 0, 0, 0): 0.0, (0, 1, 0, 0): 0.0}).frequencies
    with pytest.raises(ValueError, match=r"order must be an integer >= 2"):
        normal_form(good, 1)
    with pytest.raises(ValueError, match=r"order must be >= 4"):
        kovalev_savchenko(good, order=3)
    with pytest.raises(ValueError, match=r"no Birkhoff normal form: linearly unstable"):
        normal_form(l4_taylor(0.1), 4)
    with pytest.raises(ValueError, match=r"resonance \(k1, k2\) = \(1, -2\)"):
        normal_form(oscillators(1.4, 0.7), 4)
    # indefinite H2 (a negative-energy mode): the theorem decides, and is silent here
    r = kovalev_savchenko(oscillators(1.4, -0.7, {(4, 0, 0, 0): 0.1}))
    assert r.stable is None and r.resonances == [(1, 2)] and "condition 2" in r.reason
    r = kovalev_savchenko(oscillators(1.0, -1.0))
    assert r.stable is None and "double frequency" in r.reason
    r = kovalev_savchenko(oscillators(1.3, -0.7))          # no quartic terms: D0 = 0
    assert r.stable is None and "condition 3" in r.reason and r.normal_form6 is not None
    r = kovalev_savchenko(oscillators(1.3, -0.7, {(1, 3, 0, 0): 0.2}))   # <q p^3> = 0: D0 = 0
    assert r.stable is None and "condition 3" in r.reason


def test_definite_H2_is_stable_by_the_energy_whatever_the_resonances():
    """Dirichlet: a definite H2 is a Lyapunov function.  kovalev_savchenko says True with that
    reason for omega = (1, 1) (Henon-Heiles' linear part; double frequency), (3, 1) (a 1:3
    resonance), a negative definite H2, and with D0 = 0; the resonances of order <= 4 are listed,
    the 1:1 included (exact: the frequencies are the inputs)."""
    henon_heiles = oscillators(1.0, 1.0, {(2, 0, 1, 0): 1.0, (0, 0, 3, 0): -1.0 / 3})
    for H, res in ((henon_heiles, [(1, -1), (2, -2)]), (oscillators(3.0, 1.0, {(4, 0, 0, 0): 0.1}), [(1, -3)]),
                   (oscillators(-1.3, -0.7), []), (oscillators(1.3, 0.7), [])):
        r = kovalev_savchenko(H)
        assert r.stable is True and "energy" in r.reason and r.resonances == res, (r.reason, r.resonances)
        assert r.signs in ((1, 1), (-1, -1))


def test_runtime_is_sympy_free():
    """runtime.normal_form and common.lie_series import neither SymPy nor scipy."""
    import subprocess
    import sys
    code = ("import sys; import runtime.normal_form; "
            "bad = [m for m in ('sympy', 'scipy', 'mpmath') if m in sys.modules]; print(bad)")
    root = __import__("pathlib").Path(__file__).resolve().parents[1]
    out = subprocess.run([sys.executable, "-c", code], cwd=root, capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "[]"
