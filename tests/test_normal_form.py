"""Validation of the Lie-Hori normaliser (derive/core/lie_series.py) and of the numeric front
end runtime/normal_form.py (Birkhoff normal form, Kovalev-Savchenko test), before it is used
on a satellite.  Every expected value carries its provenance.

(a) closed-form normal forms: uncoupled anharmonic oscillators (first-order averaging, and the
    quartic oscillator's Birkhoff series to I^5), a q1^2 q2^2 coupling, a negative-energy mode,
    a cubic term at second order (Landau & Lifshitz), an independent SymPy transcription of
    de Moraes Eqs. 24-25 (exact rationals), and lie_series itself run with SymPy (symbolic
    frequencies) and mpmath coefficients;
(b) L4 of the planar circular restricted three-body problem, Taylor expansion built here:
    Routh's value, omega1^2 omega2^2 = 27 mu (1 - mu)/4, the 1:2 and 1:3 resonances, the
    Deprit & Deprit-Bartholome determinant D and mu_c by root finding on D0, A, B, C;
(c) action drift along the exact L4 flow: observed orders N + 1 for normalisation order N;
(d) canonicity of D, of the complexification and of the Lie transform; the composed Lie
    series reproduces the normal form;
(e) bad input.

Helper: the relation checked in (b) and stated in runtime.normal_form is D0 = -D/2.
"""
import math
import random
import time
from functools import lru_cache

import mpmath
import numpy as np
import pytest
import sympy as sp

from derive.core import lie_series as ls
from runtime import normal_form as nfm
from runtime.normal_form import kovalev_savchenko, normal_form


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
# by the same code, so that is a check of coefficient-agnosticism, not of the value.)
# For H = w (q^2 + p^2)/2 + c q^4 = w [I + (c/w) q^4]:  N = w sum_m kappa_m (c/w)^(m-1) I^m
# (a constant factor of H does not change the canonical transformation), valid for w < 0 too.
KAPPA = {1: 1.0, 2: 1.5, 3: -17 / 4, 4: 375 / 16, 5: -10689 / 64}


def quartic_coefficient(w, c, m):
    return w * KAPPA[m] * (c / w) ** (m - 1)


# --------------------------------------------------------------------------- (a)
# Tolerances: measured errors of these closed forms are <= 1.1e-15 relative at degree 4 and
# <= 2.1e-15 at degrees 6-10 (more brackets); asserted 3e-15 and 5e-15.  The terms that must
# vanish are exactly 0 (measured), asserted below 1e-15, the rounding floor.

def test_uncoupled_quartic_closed_form():
    """H = w1 I1 + w2 I2 + c1 q1^4 + c2 q2^4:  n_20 = 3 c1/2, n_02 = 3 c2/2, n_11 = 0 (first-order
    averaging, exact at degree 4: a quartic term has no second-order effect below degree 6);
    degree 6: n_30 = -17 c1^2/(4 w1), n_03 likewise, n_21 = n_12 = 0 (the modes are uncoupled)."""
    w1, w2, c1, c2 = 1.3, 0.7, 0.11, -0.07
    H = oscillators(w1, w2, {(4, 0, 0, 0): c1, (0, 0, 4, 0): c2})
    n = normal_form(H, 6)
    assert rel(n[(1, 0)], w1) < 3e-15 and rel(n[(0, 1)], w2) < 3e-15
    assert rel(n[(2, 0)], 1.5 * c1) < 3e-15 and rel(n[(0, 2)], 1.5 * c2) < 3e-15
    assert rel(n[(3, 0)], quartic_coefficient(w1, c1, 3)) < 5e-15
    assert rel(n[(0, 3)], quartic_coefficient(w2, c2, 3)) < 5e-15
    for k in ((1, 1), (2, 1), (1, 2)):
        assert abs(n.get(k, 0.0)) < 1e-15
    r = kovalev_savchenko(H)
    assert r.stable is True and r.signs == (1, 1) and r.resonances == []
    (b11, b12), (b21, b22) = r.beta
    assert b12 == b21 and abs(b12) < 1e-15
    # (41): D0 = -(beta11 alpha2^2 - 2 beta12 alpha1 alpha2 + beta22 alpha1^2)
    assert rel(r.D0, -(1.5 * c1 * w2 ** 2 + 1.5 * c2 * w1 ** 2)) < 3e-15


def test_quartic_oscillator_series_to_order_10():
    """One anharmonic mode embedded in 2 DOF, normalised to degree 10 (I^5): KAPPA above."""
    w1, w2, c = 1.3, 0.7, 0.1
    n = normal_form(oscillators(w1, w2, {(4, 0, 0, 0): c}), 10)
    for m in range(1, 6):
        assert rel(n[(m, 0)], quartic_coefficient(w1, c, m)) < 5e-15, m
    assert all(abs(v) < 1e-15 for k, v in n.items() if k not in {(m, 0) for m in range(6)}
               and k != (0, 1))


def test_coupled_quartic_average():
    """c12 q1^2 q2^2 + d12 p1^2 p2^2: with q_k = sqrt(2 I_k) sin(theta_k), p_k = sqrt(2 I_k)
    cos(theta_k) and independent angles (non-resonant), <q1^2 q2^2> = <p1^2 p2^2> = I1 I2:
    n_11 = c12 + d12, i.e. beta12 = (c12 + d12)/2."""
    w1, w2, c12, d12 = 1.3, 0.7, 0.05, -0.02
    H = oscillators(w1, w2, {(2, 0, 2, 0): c12, (0, 2, 0, 2): d12})
    n = normal_form(H, 4)
    assert rel(n[(1, 1)], c12 + d12) < 3e-15
    assert abs(n.get((2, 0), 0.0)) < 1e-15 and abs(n.get((0, 2), 0.0)) < 1e-15
    r = kovalev_savchenko(H)
    assert rel(r.beta[0][1], (c12 + d12) / 2) < 3e-15
    assert rel(r.D0, 2 * r.beta[0][1] * w1 * w2) < 3e-15          # beta11 = beta22 = 0


def test_negative_energy_mode():
    """H2 = w1 I1 - w2 I2: signs (+1, -1), alpha = (w1, -w2); averaging does not see the sign:
    n_02 = 3 c2/2, n_11 = c12; degree 6: n_03 = -17 c2^2/(4 alpha2) = +17 c2^2/(4 w2)."""
    w1, w2, c1, c2, c12 = 1.3, 0.7, 0.11, -0.07, 0.05
    H = oscillators(w1, -w2, {(4, 0, 0, 0): c1, (0, 0, 4, 0): c2, (2, 0, 2, 0): c12})
    r = kovalev_savchenko(H)
    assert r.signs == (1, -1) and r.alpha == pytest.approx((w1, -w2), rel=1e-15, abs=0)
    assert r.frequencies == pytest.approx((w1, w2), rel=1e-15, abs=0)
    n = normal_form(H, 6)
    assert rel(n[(0, 1)], -w2) < 3e-15
    assert rel(n[(2, 0)], 1.5 * c1) < 3e-15 and rel(n[(0, 2)], 1.5 * c2) < 3e-15
    assert rel(n[(1, 1)], c12) < 3e-15
    assert rel(n[(0, 3)], quartic_coefficient(-w2, c2, 3)) < 5e-15
    a1, a2 = w1, -w2
    b11, b12, b22 = 1.5 * c1, c12 / 2, 1.5 * c2
    assert rel(r.D0, -(b11 * a2 ** 2 - 2 * b12 * a1 * a2 + b22 * a1 ** 2)) < 3e-15
    # both modes negative: signs (-1, -1)
    r2 = kovalev_savchenko(oscillators(-w1, -w2, {(4, 0, 0, 0): c1}))
    assert r2.signs == (-1, -1)


def test_mode_ordering_omega1_largest():
    """The mode of larger frequency is mode 1 whatever the input pair order."""
    H = oscillators(0.7, 1.3, {(4, 0, 0, 0): 0.11})
    n = normal_form(H, 4)
    assert rel(n[(1, 0)], 1.3) < 3e-15 and rel(n[(0, 1)], 0.7) < 3e-15
    assert rel(n[(0, 2)], 1.5 * 0.11) < 3e-15


def test_cubic_second_order_landau_lifshitz():
    """H = (q^2 + p^2)/2 + a q^3 (+ a harmonic second mode): Landau & Lifshitz, Mechanics, Sec. 28:
    for U = x^2/2 + alpha x^3/3 (m = 1, omega0 = 1) the frequency is 1 - 5 alpha^2 A^2/12; with
    alpha = 3 a and A^2 = 2 I, dN/dI = 1 - 15 a^2 I/2, so N = I - 15 a^2 I^2/4 (a second-order
    effect of the cubic term: {H3, G3}/2).  For w (q^2 + p^2)/2 + a q^3 = w [I + (a/w) q^3]:
    n_20 = -15 a^2/(4 w)."""
    a = 0.3
    n = normal_form(oscillators(1.0, 0.7, {(3, 0, 0, 0): a}), 4)
    assert rel(n[(2, 0)], -15 * a * a / 4) < 3e-15
    w1 = 1.3
    n = normal_form(oscillators(w1, 0.7, {(3, 0, 0, 0): a}), 4)
    assert rel(n[(2, 0)], -15 * a * a / (4 * w1)) < 3e-15


# ---- independent SymPy transcription of de Moraes (18), (20), (24), (25), (28)-(30)

def _sympy_order4_actions(alpha, H3, H4, q1, p1, q2, p2):
    """Coefficients (n_20, n_11, n_02) of the order-4 normal form by the paper's formulas,
    done with sympy.diff (no code shared with lie_series): complexify (18), G3 from (30),
    H4' = H4 + {H3, G3} + {{H2, G3}, G3}/2 (25; {H2, G4} only removes non-action terms),
    action part of H4' read with x y = -i I."""
    x1, y1, x2, y2 = sp.symbols("x1 y1 x2 y2")
    r = 1 / sp.sqrt(2)
    sub = {q1: r * (x1 + sp.I * y1), p1: r * (sp.I * x1 + y1),
           q2: r * (x2 + sp.I * y2), p2: r * (sp.I * x2 + y2)}
    lam = [sp.I * alpha[0], sp.I * alpha[1]]
    H2c = lam[0] * x1 * y1 + lam[1] * x2 * y2
    h3 = sp.expand(H3.xreplace(sub))
    h4 = sp.expand(H4.xreplace(sub))

    def pb(F, G):
        return sp.expand(sum(sp.diff(F, x) * sp.diff(G, y) - sp.diff(F, y) * sp.diff(G, x)
                             for x, y in ((x1, y1), (x2, y2))))
    G3 = 0
    for (j1, m1, j2, m2), c in sp.Poly(h3, x1, y1, x2, y2).terms():
        G3 += -c / (lam[0] * (m1 - j1) + lam[1] * (m2 - j2)) * x1**j1 * y1**m1 * x2**j2 * y2**m2
    assert sp.expand(pb(H2c, G3) + h3) == 0                        # (28)
    H4n = sp.expand(h4 + pb(h3, G3) + pb(pb(H2c, G3), G3) / 2)
    P = sp.Poly(H4n, x1, y1, x2, y2)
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
        nfm_ = ls.normalise(Hcm, [mp.mpc(0, 1) * wv, mp.mpc(0, 1) * mp.mpf("0.7")], 4,
                            is_zero=lambda d: abs(d) < mp.mpf(10) ** -30)
        got = -nfm_.hamiltonian[(2, 2, 0, 0)]
        want = 3 * cv / 2 - 15 * av**2 / (4 * wv)
        # measured 1.1e-41 (1 ulp at 40 digits) and 0
        assert abs(got - want) < 5 * mp.mpf(10) ** -41 and abs(got.imag) < 5 * mp.mpf(10) ** -41


# --------------------------------------------------------------------------- (b) L4

SQ3 = math.sqrt(3.0)


@lru_cache(maxsize=None)
def l4_taylor_parts(N):
    """Taylor expansion of the planar CR3BP Hamiltonian (rotating frame, unit distance, mean
    motion and total mass) H = (px^2 + py^2)/2 + y px - x py - (1 - mu)/r1 - mu/r2, primaries
    at (-mu, 0) and (1 - mu, 0), about L4 = (1/2 - mu, sqrt 3/2), p = (-sqrt 3/2, 1/2 - mu),
    in the displacements (X, PX, Y, PY) = (q1, p1, q2, p2).  From L4 both primaries are at unit
    distance, r0 = (1/2, sqrt 3/2) and (-1/2, sqrt 3/2), so (Legendre generating function)
        1/|r0 + d| = sum_n |d|^n P_n(-(r0.d)/|d|) = sum_n sum_j [u^j]P_n (-(r0.d))^j |d|^(n-j),
    exact and mu-independent; every coefficient of degree >= 2 is c0 + mu c1.  Returns
    ({e: (c0, c1)}, the degree-1 part as a SymPy expression) (the latter must vanish)."""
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
            parts[e] = (float(cm.coeff_monomial(1)), float(cm.coeff_monomial(mu)))
    return parts, sp.simplify(linear)


def l4_taylor(mu, N=6):
    parts, _ = l4_taylor_parts(N)
    return {e: c0 + mu * c1 for e, (c0, c1) in parts.items()}


def l4_exact_H(mu, X, PX, Y, PY):
    x, y = 0.5 - mu + X, SQ3 / 2 + Y
    px, py = -SQ3 / 2 + PX, 0.5 - mu + PY
    r1, r2 = math.hypot(x + mu, y), math.hypot(x - 1 + mu, y)
    return (px * px + py * py) / 2 + y * px - x * py - (1 - mu) / r1 - mu / r2


# Published values (Deprit & Deprit-Bartholome 1967, AJ 72, 173; Meyer, Hall & Offin,
# Introduction to Hamiltonian Dynamical Systems): mu_R = (1 - sqrt(23/27))/2, the 1:2 and 1:3
# resonances and the zero of D, printed to 10 digits.
MU_ROUTH = (1 - math.sqrt(23 / 27)) / 2
MU_ROUTH_PRINTED = 0.0385208965
MU_12_PRINTED, MU_13_PRINTED, MU_C_PRINTED = 0.0242938971, 0.0135160160, 0.0109136676


def D_published(w1, w2):
    """Arnold's determinant at L4, D = (36 - 541 w + 644 w^2)/(8 (1 - 4 w)(4 - 25 w)),
    w = omega1^2 omega2^2 (Deprit & Deprit-Bartholome 1967; Meyer-Hall-Offin)."""
    w = w1 * w1 * w2 * w2
    return (36 - 541 * w + 644 * w * w) / (8 * (1 - 4 * w) * (4 - 25 * w))


def ABC_recalled(w1, w2):
    """A, B, C of N = omega1 I1 - omega2 I2 + (A I1^2 + 2 B I1 I2 + C I2^2)/2 at L4,
    omega1 > omega2, as recalled from Meyer, Hall & Offin (after Deprit & Deprit-Bartholome
    1967), NOT re-checked against a printed copy (the search tool found none).  A and C
    agree with the normaliser as recalled; B only in magnitude: the sign used here is the one
    for which D = A omega2^2 + 2 B omega1 omega2 + C omega1^2 holds with the published D, and
    the one the normaliser gives (whose n_11 is checked independently for generic cubic and
    quartic terms in test_sympy_eqs_24_25_independent)."""
    A = w2**2 * (81 - 696 * w1**2 + 124 * w1**4) / (72 * (1 - 2 * w1**2) ** 2 * (1 - 5 * w1**2))
    B = w1 * w2 * (43 + 64 * w1**2 * w2**2) / (
        6 * (1 - 2 * w1**2) * (1 - 2 * w2**2) * (4 - 25 * w1**2 * w2**2))
    C = w1**2 * (81 - 696 * w2**2 + 124 * w2**4) / (72 * (1 - 2 * w2**2) ** 2 * (1 - 5 * w2**2))
    return A, B, C


def test_l4_taylor_expansion_is_right():
    """The degree-1 part vanishes identically in mu (L4 is an equilibrium), and the degree-6
    polynomial matches the exact H with an error falling like |d|^7 (observed order printed)."""
    parts, linear = l4_taylor_parts(6)
    assert linear == 0
    mu = 0.01
    tay = l4_taylor(mu)
    v = np.array([0.3, -0.5, 0.7, 0.2])
    h0 = l4_exact_H(mu, 0, 0, 0, 0)
    errs = []
    for s in (0.02, 0.01):
        z = s * v
        poly = sum(c * np.prod(z ** np.array(e)) for e, c in tay.items())
        errs.append(abs(l4_exact_H(mu, *z) - h0 - poly))
    order = math.log(errs[0] / errs[1], 2)
    print(f"L4 Taylor degree-6 truncation error order: {order:.2f} (expected 7)")
    assert abs(order - 7) < 0.2


def test_l4_frequencies_and_routh():
    """omega1^2 + omega2^2 = 1 and omega1^2 omega2^2 = 27 mu (1 - mu)/4 (characteristic equation of
    L4: lambda^4 + lambda^2 + 27 mu (1 - mu)/4 = 0); H2 = omega1 I1 - omega2 I2 (signs +1, -1, as in
    Meyer-Hall-Offin); above Routh's value the linearisation is unstable (stable False)."""
    assert abs(MU_ROUTH - MU_ROUTH_PRINTED) < 1e-10
    for mu in (0.001, 0.01, 0.03):
        r = kovalev_savchenko(l4_taylor(mu))
        w1, w2 = r.frequencies
        assert abs(w1**2 + w2**2 - 1) < 1e-15   # measured 2.2e-16
        assert rel(w1**2 * w2**2, 27 * mu * (1 - mu) / 4) < 1e-13
        assert r.signs == (1, -1)
    for mu in (MU_ROUTH * (1 + 1e-4), 0.04, 0.1, 0.5):
        r = kovalev_savchenko(l4_taylor(mu))
        assert r.stable is False and "unstable" in r.reason, mu
    assert kovalev_savchenko(l4_taylor(MU_ROUTH * (1 - 1e-4))).stable is not False
    r = kovalev_savchenko(l4_taylor(MU_ROUTH), tol=1e-6)
    assert r.stable is None and "double frequency" in r.reason


def test_l4_resonances():
    """1:2 (omega1 = 2 omega2) where omega2^2 = 1/5, i.e. mu (1 - mu) = 16/675; 1:3 where
    omega2^2 = 1/10, mu (1 - mu) = 1/75 (from omega1^2 + omega2^2 = 1 and
    omega1^2 omega2^2 = 27 mu (1 - mu)/4);
    both agree with the printed values; the theorem is silent there, and the 1:3 point (order 4)
    still has the fourth-order betas (G3 has no small divisor), with D0 = -D/2."""
    mu12 = (1 - math.sqrt(1 - 4 * 16 / 675)) / 2
    mu13 = (1 - math.sqrt(1 - 4 / 75)) / 2
    assert abs(mu12 - MU_12_PRINTED) < 1e-10 and abs(mu13 - MU_13_PRINTED) < 1e-10
    r = kovalev_savchenko(l4_taylor(mu12))
    assert r.stable is None and r.resonances == [(1, 2)] and r.beta is None
    r = kovalev_savchenko(l4_taylor(mu13))
    assert r.stable is None and r.resonances == [(1, 3)]
    assert rel(r.D0, -D_published(*r.frequencies) / 2) < 6e-12   # measured 2.0e-12
    assert r.normal_form6 is None                  # a resonance of order <= 6: no Birkhoff form
    with pytest.raises(ValueError, match=r"resonance \(k1, k2\) = \(1, 3\)"):
        normal_form(l4_taylor(mu13), 4)
    with pytest.raises(ValueError, match=r"resonance \(k1, k2\) = \(1, 2\)"):
        normal_form(l4_taylor(mu12), 4)


def test_l4_arnold_determinant_and_abc():
    """D0 = -D/2 (D of Deprit & Deprit-Bartholome) on the whole stable interval away from the
    resonances, and n_20 = A/2, n_11 = B, n_02 = C/2 (ABC_recalled)."""
    worst = 0.0
    for mu in (0.0005, 0.002, 0.005, 0.008, 0.012, 0.018, 0.022, 0.028, 0.033, 0.037):
        r = kovalev_savchenko(l4_taylor(mu))
        w1, w2 = r.frequencies
        worst = max(worst, rel(r.D0, -D_published(w1, w2) / 2))
        A, B, C = ABC_recalled(w1, w2)
        n = normal_form(l4_taylor(mu), 4)
        assert rel(n[(2, 0)], A / 2) < 1e-10, mu
        assert rel(n[(1, 1)], B) < 1e-10, mu
        assert rel(n[(0, 2)], C / 2) < 2e-11, mu   # measured 6.6e-12 (A/2: 4.2e-11, B: 3.1e-11)
        assert rel(A * w2**2 + 2 * B * w1 * w2 + C * w1**2, D_published(w1, w2)) < 1e-14   # measured 2.4e-15
    print(f"max relative deviation of D0 from -D/2: {worst:.1e}")
    assert worst < 1e-10


def test_l4_mu_c_root_of_D0():
    """mu_c: the zero of D0 in (0, mu_12), by Brent's method on the normaliser's D0; the printed
    0.0109136676 and the closed-form root of 36 - 541 w + 644 w^2 (w = 27 mu (1 - mu)/4)."""
    from scipy.optimize import brentq

    mu_c = brentq(lambda m: kovalev_savchenko(l4_taylor(m)).D0, 0.005, 0.013, xtol=1e-15,
                  rtol=1e-15)
    wc = (541 - math.sqrt(541**2 - 4 * 644 * 36)) / (2 * 644)
    mu_closed = (1 - math.sqrt(1 - 16 * wc / 27)) / 2
    print(f"mu_c: normaliser {mu_c:.12f}, closed form {mu_closed:.12f}, printed {MU_C_PRINTED}")
    assert abs(mu_c - mu_closed) < 2e-14   # measured 5.6e-15
    assert abs(mu_c - MU_C_PRINTED) < 1e-10   # one unit of the printed 10th decimal (measured 7.7e-11)
    r = kovalev_savchenko(l4_taylor(mu_c))
    assert r.stable is None and "condition 3" in r.reason
    assert isinstance(r.normal_form6, dict) and (3, 0) in r.normal_form6
    assert kovalev_savchenko(l4_taylor(0.005)).stable is True
    assert kovalev_savchenko(l4_taylor(0.02)).stable is True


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
        # measured 1.3e-13 relative
        assert max(abs(c.imag) for c in Pz.values()) < 5e-13 * max(abs(c) for c in Pz.values())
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
    for tay in (_random_dense_taylor(2), oscillators(1.3, -0.7), l4_taylor(0.01)):
        P = nfm.hessian(nfm.check_taylor(tay))
        lin = nfm.linear_normal_form(P)
        D = lin.D
        assert np.abs(D.T @ nfm.J @ D - nfm.J).max() < 4e-15   # measured 1.0e-15
        a1, a2 = lin.alpha
        assert np.abs(D.T @ P @ D - np.diag([a1, a1, a2, a2])).max() < 5e-15   # measured 1.3e-15
        M = nfm._complex_matrix(D)
        assert np.abs(M.T @ nfm.J @ M - nfm.J).max() < 3e-15   # measured 7.0e-16
        b = nfm.birkhoff(tay, 2)
        assert np.abs(b.M @ b.Minv - np.eye(4)).max() < 2e-15   # measured 4.5e-16
        assert b.h2_residual < 1e-14 and lin.residual < 1e-15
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
    assert max(abs(c - P.get(e, 0.0)) for e, c in back.items()) < 1e-15   # measured 2.2e-16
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
    identity through degree N; the canonicity check has teeth (a rescaled coordinate fails).
    Rounding scales (the tests must not depend on the conditioning): for degree d of a bracket,
    max_a m_a m_(d+2-a) (m_a the largest image coefficient of degree a), measured 1.8e-15
    relative (asserted 5e-15); for the composition, the same composition done with
    |coefficients| (the sum of the moduli of all contributions), measured 1.3e-16 relative
    (asserted 5e-16)."""
    for tay, N in ((_random_dense_taylor(6), 6), (l4_taylor(0.01), 6)):
        b = nfm.birkhoff(tay, N)
        gens, Hc, Hn = b.lie.generators, b.H_complex, b.lie.hamiltonian
        images = ls.transform_coordinates(gens, 4, N)
        m = {}
        for im in images:
            for d, v in _max_by_degree(im).items():
                m[d] = max(m.get(d, 0.0), v)
        defect = ls.canonicity_defect(images, N - 1)
        for d in range(N):
            scale = max(m[a] * m[d + 2 - a] for a in range(1, d + 2) if a in m and d + 2 - a in m)
            worst = max([abs(c) for P in defect.values() for e, c in P.items() if sum(e) == d]
                        or [0.0])
            assert worst <= 5e-15 * scale, (d, worst, scale)
        bound = _max_by_degree(ls.substitute(_abs(Hc), [_abs(im) for im in images], N))
        for result in (ls.substitute(Hc, images, N), ls.apply_transform(Hc, gens, N)):
            for d, err in _max_by_degree(ls.sub(result, Hn)).items():
                assert err <= 5e-16 * bound[d], (d, err, bound[d])
        big = max(m.values())
        for i in range(4):
            back = ls.inverse_transform(images[i], gens, N)
            d = ls.sub(back, ls.coordinate(4, i, 1.0))
            assert max((abs(c) for c in d.values()), default=0.0) < 1e-14 * big
        # only action monomials survive (non-resonant)
        assert all(e[0] == e[1] and e[2] == e[3] for e in Hn)
    bad = list(images)
    bad[0] = ls.scale(bad[0], 1.001)
    assert not ls.is_canonical(bad, N - 1, is_zero=lambda c: abs(c) < 1e-9)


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


def test_timings_orders_4_6_8():
    """Dense H (all monomials of degrees 2..N): the targets are < 1 s for orders 4 and 6 and
    ~2 s for order 8 (pure Python); asserted with a 3x margin for loaded machines."""
    times = {}
    for N in (4, 6, 8):
        tay = _random_dense_taylor(N)
        t0 = time.perf_counter()
        n = normal_form(tay, N)
        times[N] = time.perf_counter() - t0
        assert len(n) == sum(k + 1 for k in range(1, N // 2 + 1))
    print("normal_form timings: " + ", ".join(f"order {k}: {v:.3f} s" for k, v in times.items()))
    assert times[4] < 1.0 and times[6] < 1.0 and times[8] < 6.0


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
    assert kovalev_savchenko({**good, (0, 0, 0, 0): 0.0, (0, 1, 0, 0): 0.0}).frequencies
    with pytest.raises(ValueError, match=r"order must be an integer >= 2"):
        normal_form(good, 1)
    with pytest.raises(ValueError, match=r"order must be >= 4"):
        kovalev_savchenko(good, order=3)
    with pytest.raises(ValueError, match=r"no Birkhoff normal form: linearly unstable"):
        normal_form(l4_taylor(0.1), 4)
    with pytest.raises(ValueError, match=r"resonance \(k1, k2\) = \(1, -2\)"):
        normal_form(oscillators(1.4, 0.7), 4)
    r = kovalev_savchenko(oscillators(1.4, 0.7, {(4, 0, 0, 0): 0.1}))
    assert r.stable is None and r.resonances == [(1, -2)] and "condition 2" in r.reason
    r = kovalev_savchenko(oscillators(1.0, 1.0))
    assert r.stable is None and "double frequency" in r.reason
    r = kovalev_savchenko(oscillators(1.3, 0.7))          # no quartic terms: D0 = 0
    assert r.stable is None and "condition 3" in r.reason and r.normal_form6 is not None
    r = kovalev_savchenko(oscillators(1.3, 0.7, {(1, 3, 0, 0): 0.2}))   # <q p^3> = 0: D0 = 0
    assert r.stable is None and "condition 3" in r.reason


def test_runtime_is_sympy_free():
    """runtime.normal_form and derive.core.lie_series import neither SymPy nor scipy."""
    import subprocess
    import sys
    code = ("import sys; import runtime.normal_form; "
            "bad = [m for m in ('sympy', 'scipy', 'mpmath') if m in sys.modules]; print(bad)")
    root = __import__("pathlib").Path(__file__).resolve().parents[1]
    out = subprocess.run([sys.executable, "-c", code], cwd=root, capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "[]"
