"""Independent check of the eccentricity series of F1 (issue #8, section 1): the exact
gravity-gradient potential, evaluated directly from rotation matrices and a numerical Kepler
solve (no series), against the derived Fourier series truncated at e^k, for k = 1, 2, 3.

Expected: the truncation error is O(e^(k+1)); the observed order is the slope of log(error)
against log(e) over e = 0.04, 0.02, 0.01, 0.005 (mpmath, 40 digits), approaching k + 1 as e
decreases.  The exact side shares no
code with the series: its own matrices (numeric), its own Newton solve of l = E - e sin E.
"""
import functools
import math

import mpmath as mp
import pytest

from derive.de_moraes import potential

DPS = 40
ES = (0.04, 0.02, 0.01, 0.005)
# a generic configuration (angles in rad); inertia chosen with A != B so that h2 is exercised
POINT = dict(l=0.7, g=1.1, h=-0.4, i=0.9, l1=0.3, l2=1.7, l3=-2.2, J=0.8, I=1.3,
             A=1.0, B=1.4, C=1.9, mu=1.0, a=1.0)


def _R1(t):
    c, s = mp.cos(t), mp.sin(t)
    return mp.matrix([[1, 0, 0], [0, c, s], [0, -s, c]])


def _R3(t):
    c, s = mp.cos(t), mp.sin(t)
    return mp.matrix([[c, s, 0], [-s, c, 0], [0, 0, 1]])


def exact_F1(ecc, P=POINT):
    """(mu/r^3) [(2C - A - B)/2 P2(d_z) + (A - B)/4 * 3 (d_x^2 - d_y^2)], d = R_A r_hat."""
    with mp.workdps(DPS):
        ecc = mp.mpf(ecc)
        M = mp.mpf(P["l"])
        E = M
        for _ in range(100):                                  # Newton on E - e sin E = M
            E = E - (E - ecc * mp.sin(E) - M) / (1 - ecc * mp.cos(E))
        r_over_a = 1 - ecc * mp.cos(E)
        f = 2 * mp.atan2(mp.sqrt(1 + ecc) * mp.sin(E / 2), mp.sqrt(1 - ecc) * mp.cos(E / 2))
        u = P["g"] + f
        rhat = _R3(P["h"]).T * _R1(P["i"]).T * _R3(u).T * mp.matrix([1, 0, 0])
        RA = _R3(P["l1"]) * _R1(P["J"]) * _R3(P["l2"]) * _R1(P["I"]) * _R3(P["l3"])
        d = RA * rhat
        p2 = (3 * d[2] ** 2 - 1) / 2
        p22 = 3 * (d[0] ** 2 - d[1] ** 2)
        Am, Bm, Cm = (mp.mpf(P[k]) for k in ("A", "B", "C"))
        return mp.mpf(P["mu"]) / (mp.mpf(P["a"]) * r_over_a) ** 3 * ((2 * Cm - Am - Bm) / 2 * p2 + (Am - Bm) / 4 * p22)


@functools.lru_cache(maxsize=None)
def series_F1(k):
    """The derived Fourier series of F1 truncated at e^k, evaluated term by term in mpmath from
    its exact rational coefficients (potential.f1_real_terms: polynomials in cos, sin of i, II2,
    J2 times cos/sin of integer combinations of (l, g, h, l1, l2, l3))."""
    h1, h2 = potential.f1_real_terms(k)
    P = POINT

    def value(ecc):
        with mp.workdps(DPS):
            ang = [mp.mpf(P[n]) for n in ("l", "g", "h", "l1", "l2", "l3")]
            trig = [mp.cos(P["i"]), mp.sin(P["i"]), mp.cos(P["I"]), mp.sin(P["I"]), mp.cos(P["J"]), mp.sin(P["J"])]

            def poly(c):
                tot = mp.mpf(0)
                for mono, v in c.items():
                    term = mp.mpf(v.x.numerator) / v.x.denominator
                    for t, n in zip(trig, mono):
                        term *= t ** n
                    tot += term
                return tot

            def series(terms):
                tot = mp.mpf(0)
                for (pw, kk), (ca, cb) in terms.items():
                    arg = sum(n * x for n, x in zip(kk, ang))
                    tot += mp.mpf(ecc) ** pw * (poly(ca) * mp.cos(arg) + poly(cb) * mp.sin(arg))
                return tot
            Am, Bm, Cm = (mp.mpf(P[n]) for n in ("A", "B", "C"))
            return mp.mpf(P["mu"]) / mp.mpf(P["a"]) ** 3 * ((2 * Cm - Am - Bm) / 2 * series(h1) + (Am - Bm) / 4 * series(h2))
    return value


@pytest.mark.parametrize("k", [1, 2, 3])
def test_series_error_falls_as_e_to_the_k_plus_1(k):
    f = series_F1(k)
    errs = [abs(exact_F1(x) - f(x)) for x in ES]
    orders = [float(mp.log(errs[j] / errs[j + 1]) / mp.log(ES[j] / ES[j + 1])) for j in range(len(ES) - 1)]
    print(f"k = {k}: errors {[float(x) for x in errs]}, observed orders {[round(o, 3) for o in orders]}")
    # measured: k = 1: 2.119, 2.060, 2.030; k = 2: 3.044, 3.023, 3.011; k = 3: 4.002, 4.002, 4.001 --
    # the deviation from k + 1 (the next order's share) halves with e, as it must
    # bound: decision midpoint between the order k + 1 of a right series and the k of one wrong
    # at e^k (measured deviations <= 0.030 on the last interval, mpmath: every environment);
    # and the deviation, the next order's O(e) share, must fall with e (asymptotic regime)
    assert abs(orders[-1] - (k + 1)) < 0.5 and abs(orders[-1] - k - 1) <= abs(orders[0] - k - 1), orders
    # bound: the leading error constant is of order one (the series is the Taylor series of F1
    # in e): measured 2.1 .. 13.8, a decade of margin each side
    assert 0.5 < float(errs[-1] / mp.mpf(ES[-1]) ** (k + 1)) < 50


def test_zero_eccentricity_is_exact():
    """At e = 0 every order agrees with the exact potential to working precision."""
    for k in (1, 2, 3):
        # bound: model, a few roundings at 40 digits (1e-40 relative each, F1 ~ 1): measured 1.1e-41
        assert abs(exact_F1(0) - series_F1(k)(0)) < 5 * mp.mpf(10) ** (-41)


def test_series_is_real_and_even():
    """h1 and h2 contain cosines only (sine coefficients vanish identically): the potential is even
    in the angles jointly (a reflection of the configuration)."""
    from derive.de_moraes import fourier_terms as FT
    for terms in potential.f1_real_terms(2):
        assert FT.from_real_terms(terms)         # raises if a sine term were present


def _kernel_args(ecc):
    P = POINT
    L2 = 1.0                                     # F1 depends on the momenta only through cos J2, cos II2
    return (L2 * math.cos(P["J"]), L2, L2 * math.cos(P["I"]), P["l1"], P["l2"], P["l3"], P["l"], P["g"], P["h"],
            P["a"], ecc, P["i"], P["A"], P["B"], P["C"], P["mu"])


def test_generated_kernel_against_the_exact_potential():
    """The generated gravity_gradient_F1 (numpy and C, committed order e^1) against the exact
    potential (rotation matrices and a Kepler solve, exact_F1: no Hansen series, nothing shared
    with the kernel's derivation).  The difference is the truncation error O(e^2) plus rounding:
      e = 0: rounding only.  bound: model, 64 u (the kernel's ~40 operations on O(1) terms,
             u = 2^-53, each relative to the largest term 1.4) -- measured 2.2e-16 (AVX2, noAVX2);
      e > 0: observed order of the error over e = 0.04 .. 0.005 within 0.5 of 2 (decision
             midpoint between the order N + 1 = 2 of a right e^1 series and the order 1 of a
             wrong e^1 term); the errors are >= 1e-6, far above rounding (fitting window: all
             four, each > 1e6 x the e = 0 rounding bound).
    A Hansen coefficient wrong by 1e-10 relative (in the kernel or in its derivation) moves
    the e = 0.005 value by ~1e-12 -- invisible here; the e^1 term of a wrong order would not be."""
    from runtime.ckernels import CFrontEnd
    from runtime.kernel_manifest import kernels
    from runtime.loader import load_c_library, load_python
    py = load_python("de_moraes")
    c = CFrontEnd("de_moraes", load_c_library("de_moraes"), kernels("de_moraes")).gravity_gradient_F1
    u = 2.0 ** -53
    for fn in (lambda *a: float(py.gravity_gradient_F1(*a)), c):
        with mp.workdps(DPS):
            e0 = abs(mp.mpf(fn(*_kernel_args(0.0))) - exact_F1(0))
        assert e0 <= 64 * u * 1.4, float(e0)     # bound: model (docstring)
        errs = []
        for x in ES:
            with mp.workdps(DPS):
                errs.append(abs(mp.mpf(fn(*_kernel_args(x))) - exact_F1(x)))
        assert min(errs) > 1e6 * 64 * u * 1.4   # bound: fitting window (docstring)
        order = float(mp.log(errs[0] / errs[-1]) / mp.log(mp.mpf(ES[0]) / ES[-1]))
        print(f"kernel vs exact: errors {[float(v) for v in errs]}, observed order {order:.3f}")
        assert abs(order - 2) < 0.5             # bound: decision midpoint (docstring)
