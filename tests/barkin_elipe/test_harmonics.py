"""Independent checks of the force function (1): a body made of point masses.

The exact mutual potential of a point primary m0 and point masses m_i is
U = G m0 sum_i m_i / |d - x_i|, with d the position of the primary in the body frame; by
Section 2 of the paper d = rho (cos phi cos lambda, cos phi sin lambda, sin phi) with phi = 0,
lambda = pi - psi.  Nothing of the series (1) is used to compute it.
"""
import math

import numpy as np
import pytest
import sympy as sp

from derive.barkin_elipe import harmonics
from derive.barkin_elipe.symbols import G, R, m, m0, psi, rho


def _body(seed, n=5, symmetric=()):
    rng = np.random.default_rng(seed)
    pts = [tuple(sp.Rational(int(v * 1000), 1000) for v in rng.uniform(-1, 1, 3)) for _ in range(n)]
    ms = [sp.Rational(int(v * 1000), 1000) for v in rng.uniform(0.5, 1.5, n)]
    for plane in symmetric:                      # mirror every point in the plane(s)
        idx = {"xi-eta": 2, "xi-zeta": 1, "eta-zeta": 0}[plane]
        pts = pts + [tuple(-c if j == idx else c for j, c in enumerate(p)) for p in pts]
        ms = ms + ms
    # centre of mass at the origin (the paper's frame)
    M = sum(ms)
    cm = [sum(mi * p[j] for mi, p in zip(ms, pts)) / M for j in range(3)]
    pts = [tuple(p[j] - cm[j] for j in range(3)) for p in pts]
    return ms, pts


def _series_U(ms, pts, n_max, rho_v, psi_v):
    """(1) with Kaula constants from the Poinsot integrals (derived delta_k), all degrees."""
    Rr = sp.Integer(1)
    co = harmonics.poinsot_constants(ms, pts, Rr, n_max)
    total = 0
    for nn in range(n_max + 1):
        term = harmonics.U_term_eq1(nn)
        rep = {}
        for k in range(nn + 1):
            cval, sval = co[(nn, k)]
            rep[harmonics.CK(nn, k)] = (-1) ** k * cval      # paper -> Kaula: C^K = (-1)^k C
            rep[harmonics.SK(nn, k)] = (-1) ** k * sval
        total += term.xreplace(rep)
    M = sum(ms)
    return sp.N(total.subs({G: 1, m0: 1, m: M, R: Rr, rho: rho_v, psi: psi_v}), 30)


def _truncation_bound(ms, pts, rho_v, n_max):
    """Error model of (1) truncated at degree n_max, relative to U: with |P_n| <= 1,
    |1/|d - x_i| - sum_{n <= N} |x_i|^n P_n / rho^(n+1)| <= q_i^(N+1) / (rho (1 - q_i)),
    q_i = |x_i|/rho < 1, and U >= sum_i m_i / (rho + |x_i|)."""
    xs = [math.sqrt(sum(float(c) ** 2 for c in p)) for p in pts]
    assert max(xs) < rho_v
    err = sum(float(mi) * (x / rho_v) ** (n_max + 1) / (rho_v * (1 - x / rho_v)) for mi, x in zip(ms, xs))
    return err / sum(float(mi) / (rho_v + x) for mi, x in zip(ms, xs))


def _exact_U(ms, pts, rho_v, psi_v):
    lam = math.pi - psi_v
    d = np.array([rho_v * math.cos(lam), rho_v * math.sin(lam), 0.0])
    return sum(float(mi) / np.linalg.norm(d - np.array([float(c) for c in p])) for mi, p in zip(ms, pts))


@pytest.mark.parametrize("seed", [0, 1])
def test_series_reproduces_point_mass_potential(seed):
    """Truncation error of (1) at degree N falls like (|x_i|/rho)^(N+1): at rho = 8 (|x_i| <= 1.4
    here) the relative error at N = 2, 4, 6, 8 is within _truncation_bound (0.01 .. 0.37 of it,
    measured; the double rounding of the exact sum, ~1e-15, is far below the errors, >= 1.7e-9),
    and falls with N."""
    ms, pts = _body(seed)
    psi_v, rho_v = 0.7, 8.0
    exact = _exact_U(ms, pts, rho_v, psi_v)
    errs = {N: abs(float(_series_U(ms, pts, N, rho_v, psi_v)) - exact) / exact for N in (2, 4, 6, 8)}
    for N, err in errs.items():
        assert err <= _truncation_bound(ms, pts, rho_v, N), (N, errs)   # bound: model (docstring)
    assert errs[8] < errs[6] < errs[4] < errs[2], errs


def test_series_matches_exact_potential_to_high_order():
    """Far away (rho = 40) the degree-8 series equals the exact potential to the rounding of the
    double-precision exact sum (measured 2.1e-16 on the AVX-512 machine, 0 on AVX2 and noAVX2;
    the truncation bound is 1.2e-16)."""
    ms, pts = _body(3)
    exact = _exact_U(ms, pts, 40.0, 2.1)
    # bound: model, _truncation_bound + the rounding of _exact_U: per term d (cos, sin, the
    # product: 3u), the differences (u), squares and sum under the root (3u, halved by it),
    # sqrt (u/2), the doubles of x_i and m_i (u), the division (u): 8u; the sum of 5 positive
    # terms (4u); the double of the series value (u/2): 12.5u in all
    tol = _truncation_bound(ms, pts, 40.0, 8) + 12.5 * 2.0 ** -53
    assert abs(float(_series_U(ms, pts, 8, 40.0, 2.1)) - exact) / exact <= tol   # bound: model (above)


@pytest.mark.parametrize("planes", [("xi-eta",), ("xi-eta", "xi-zeta"), ("xi-eta", "xi-zeta", "eta-zeta")])
def test_symmetry_restrictions_on_symmetric_bodies(planes):
    """Bodies built symmetric (mirrored point masses): exactly the coefficients named by
    harmonics.symmetry_zeros vanish; the others are generically nonzero."""
    ms, pts = _body(5, n=3, symmetric=planes)
    co = harmonics.poinsot_constants(ms, pts, sp.Integer(1), 5)
    zeros = harmonics.symmetry_zeros(5, set(planes))
    n_zero = n_generic = 0
    for (nn, k), (cv, sv) in co.items():
        for name, v in (("C", cv), ("S", sv)):
            v = float(sp.N(v, 30))
            if (name, nn, k) in zeros:
                # exact: the mirrored masses give terms that cancel symbolically (sympy, no
                # rounding): measured exactly 0
                assert v == 0, (name, nn, k, v)
                n_zero += 1
            elif nn >= 2:                            # degree 1 vanishes: centre of mass at origin
                # bound: decision midpoint (geometric) between a 30-digit evaluation of an exact
                # zero (<= 1e-30) and the smallest generic coefficient of these bodies (5.8e-5,
                # exact arithmetic: the same on every machine)
                assert abs(v) > 1e-17, (name, nn, k, v)
                n_generic += 1
    assert n_zero > 0 and n_generic > 0
    # and apply_symmetry zeroes them
    ones = {(n_, k): (1.0, 1.0) for n_ in range(6) for k in range(n_ + 1)}
    cleaned = harmonics.apply_symmetry(ones, set(planes))
    assert set(cleaned) == set(ones)
    assert all((cleaned[key][j] == 0) == ((name, *key) in zeros)     # exact: 0 or the input 1.0
               for key in cleaned for j, name in enumerate("CS"))


def test_point_mass_harmonics_equal_the_poinsot_integrals():
    """The polynomial (solid-harmonic) form of one point mass's Poinsot integrand, summed with
    the masses, equals ``poinsot_constants`` (square roots and atan2, the integrals as written
    in Section 2) for every (n, k) up to degree 7, to 40 digits (measured: 0, both are exact)."""
    xi, eta, zeta = sp.symbols("xi eta zeta", real=True)
    ms, pts = _body(3, n=4)
    ref = harmonics.poinsot_constants(ms, pts, sp.Integer(1), 7)
    M = sum(ms)
    for (nn, k), (cref, sref) in ref.items():
        c, s = harmonics.point_mass_harmonics(nn, k, xi, eta, zeta)
        cs = sum(mi * c.subs({xi: p[0], eta: p[1], zeta: p[2]}) for mi, p in zip(ms, pts)) / M
        ss = sum(mi * s.subs({xi: p[0], eta: p[1], zeta: p[2]}) for mi, p in zip(ms, pts)) / M
        # bound: model, 40-digit evaluation of the difference of two exact expressions of size
        # <= 1 (|C|, |S| <= 1 here): <= 1e-40 per term, x 100 for the <= 4 terms of each side
        assert abs(sp.N(cs - cref, 40)) <= 1e-38 and abs(sp.N(ss - sref, 40)) <= 1e-38, (nn, k)
