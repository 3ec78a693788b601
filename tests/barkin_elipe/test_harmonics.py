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


def _exact_U(ms, pts, rho_v, psi_v):
    lam = math.pi - psi_v
    d = np.array([rho_v * math.cos(lam), rho_v * math.sin(lam), 0.0])
    return sum(float(mi) / np.linalg.norm(d - np.array([float(c) for c in p])) for mi, p in zip(ms, pts))


@pytest.mark.parametrize("seed", [0, 1])
def test_series_reproduces_point_mass_potential(seed):
    """Truncation error of (1) at degree N falls like (size/rho)^(N+1): at rho = 8 (body size
    <= sqrt(3)) degree 6 is within 1e-5 relative (the a priori (sqrt(3)/8)^7 = 2.2e-5; measured
    1.5e-7) and degree 8 at least 1000x better than degree 4 (measured 2700x; a priori
    (sqrt(3)/8)^4 = 2.2e-3)."""
    ms, pts = _body(seed)
    psi_v, rho_v = 0.7, 8.0
    exact = _exact_U(ms, pts, rho_v, psi_v)
    errs = {N: abs(float(_series_U(ms, pts, N, rho_v, psi_v)) - exact) / exact for N in (2, 4, 6, 8)}
    assert errs[6] < 1e-5, errs
    assert errs[8] < errs[4] / 1000, errs
    assert errs[4] < errs[2], errs


def test_series_matches_exact_potential_to_high_order():
    """Far away (rho = 40) the degree-8 series equals the exact potential to the rounding of the
    double-precision exact sum (measured 2.1e-16; the truncation error is below it)."""
    ms, pts = _body(3)
    exact = _exact_U(ms, pts, 40.0, 2.1)
    assert abs(float(_series_U(ms, pts, 8, 40.0, 2.1)) - exact) / exact < 1e-15


@pytest.mark.parametrize("planes", [("xi-eta",), ("xi-eta", "xi-zeta"), ("xi-eta", "xi-zeta", "eta-zeta")])
def test_symmetry_restrictions_on_symmetric_bodies(planes):
    """Bodies built symmetric (mirrored point masses): exactly the coefficients named by
    harmonics.symmetry_zeros vanish; the others are generically nonzero."""
    ms, pts = _body(5, n=3, symmetric=planes)
    co = harmonics.poinsot_constants(ms, pts, sp.Integer(1), 5)
    zeros = harmonics.symmetry_zeros(5, set(planes))
    for (nn, k), (cv, sv) in co.items():
        for name, v in (("C", cv), ("S", sv)):
            v = float(sp.N(v, 30))
            if (name, nn, k) in zeros:
                assert v == 0, (name, nn, k, v)           # exact rationals: measured exactly 0
            elif nn >= 1 and not (nn == 1):          # degree 1 vanishes: centre of mass at origin
                assert abs(v) > 1e-5, (name, nn, k, v)    # measured >= 5.8e-5
    # and apply_symmetry zeroes them
    cleaned = harmonics.apply_symmetry({(n_, k): (1.0, 1.0) for n_ in range(6) for k in range(n_ + 1)}, set(planes))
    assert all((cleaned[(n_, k)][0] == 0) == (("C", n_, k) in zeros) for (n_, k) in cleaned)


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
        assert abs(sp.N(cs - cref, 40)) <= 1e-38 and abs(sp.N(ss - sref, 40)) <= 1e-38, (nn, k)
