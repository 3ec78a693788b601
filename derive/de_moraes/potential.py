"""The gravity-gradient potential (A.1) from first principles, and F1 as a Fourier series.

1. MacCullagh from the body integral: 1/|r - rho| to second order in rho/r, integrated over the
   body with the centre of mass at the origin and principal second moments
   int x^2 dm = (B + C - A)/2 (and cyclically), gives the potential energy
       U = -mu M / r - mu/(2 r^3) (A + B + C - 3 I_d),   I_d = A d_x^2 + B d_y^2 + C d_z^2,
   d the unit vector to the Earth's centre in the body frame (``potential_energy``).
2. The same U in the latitude/longitude form of (A.1) (``potential_energy_A1``) follows with
   d = (cos b cos lam, cos b sin lam, sin b): checked equal in the registry.
3. F1 = U - (-mu M / r) written with (a/r)^3 and the body components of d from the rotation
   matrices (derive.de_moraes.geometry), expanded in e with the Hansen series of
   derive.de_moraes.kepler: a Fourier series in (l, g, h, l1, l2, l3) with coefficients
   polynomial in e and in cos/sin of i, II2, J2 (``f1_series``).
"""
from __future__ import annotations

import functools

import sympy as sp
from sympy.polys.domains import QQ, QQ_I

from ..core.fourier import PoissonSeries, real_expression, to_ring
from . import geometry, kepler
from .symbols import ANGLE_NAMES, ANGLES, TRIG_OF, A, B, C, M, a, e, mu, r


def potential_energy(d, r_=r):
    """U of a rigid body (mass M, principal moments A, B, C) at distance r from a point mass
    mu/G, d = unit vector to the point mass in the body frame; derived from the body integral."""
    x = sp.symbols("x_rho y_rho z_rho", real=True)
    second_moment = {(0, 0): (B + C - A) / 2, (1, 1): (A + C - B) / 2, (2, 2): (A + B - C) / 2}
    # int rho_j rho_k dm in principal axes: diagonal; first moments vanish (centre of mass)
    rho2 = sum(xj ** 2 for xj in x)
    proj = sum(dj * xj for dj, xj in zip(d, x))
    integrand2 = (3 * proj ** 2 - rho2) / (2 * r_ ** 3)       # second-order term of 1/|r - rho|
    poly = sp.Poly(sp.expand(integrand2), *x)
    # products x_j x_k with j != k integrate to 0 in principal axes
    integral = sum(c * second_moment.get(tuple(sorted(j for j, p in enumerate(m) for _ in range(p))), 0)
                   for m, c in zip(poly.monoms(), poly.coeffs()))
    return -mu * M / r_ - mu * integral


def potential_energy_A1(beta, lam, r_=r):
    """The printed structure of (A.1) with P_2, P_2^2 in sin(beta), as derived from
    ``potential_energy`` (not the transcription: that lives in derive.printed.de_moraes)."""
    d = (sp.cos(beta) * sp.cos(lam), sp.cos(beta) * sp.sin(lam), sp.sin(beta))
    return potential_energy(d, r_)


def legendre_parts(d):
    """(P_2(sin beta), P_2^2(sin beta) cos 2 lambda) in terms of the body direction d (unit):
    (3 d_z^2 - 1)/2 and 3 (d_x^2 - d_y^2)."""
    return (3 * d[2] ** 2 - 1) / 2, 3 * (d[0] ** 2 - d[1] ** 2)


def gravity_gradient_exact(d, a_over_r):
    """F1 in closed form: (mu/a^3)(a/r)^3 [(2C-A-B)/2 P2 + (A-B)/4 P2^2 cos 2 lambda]."""
    p2, p22 = legendre_parts(d)
    return mu / a ** 3 * a_over_r ** 3 * ((2 * C - A - B) / 2 * p2 + (A - B) / 4 * p22)


# ------------------------------------------------------------------ Fourier series of F1

@functools.lru_cache(maxsize=None)
def angular_parts():
    """(Q1, Q2) = (P_2(sin beta), P_2^2(sin beta) cos 2 lambda) as Poisson series over
    (u, h, l1, l2, l3) (no eccentricity yet)."""
    dx, dy, dz = geometry.earth_direction_series()
    three = QQ_I(3, 0)
    q1 = (dz * dz * three - 1) * QQ_I(QQ(1, 2), 0)
    q2 = (dx * dx - dy * dy) * three
    return q1, q2


@functools.lru_cache(maxsize=None)
def f1_series(N: int):
    """(h1, h2): (a/r)^3 P_2(sin beta) and (a/r)^3 P_2^2(sin beta) cos 2 lambda as Poisson
    series in e (order N) over ANGLE_NAMES = (l, g, h, l1, l2, l3), so that
        F1 = (mu/a^3) [ (2C - A - B)/2 h1 + (A - B)/4 h2 ]   (to O(e^(N+1))).
    u = g + f enters only through exp(i m u), m in {0, +-2}: exp(i m u) (a/r)^3 =
    exp(i m g) (a/r)^3 exp(i m f), the Hansen series of the Kepler module."""
    R, _ = geometry.trig_ring()
    out = []
    for q in angular_parts():
        total = PoissonSeries.constant(R.zero, ANGLE_NAMES, R, N)
        for m, part in sorted(q.split("u").items()):
            han = kepler.hansen(m, N).map_coefficients(lambda c: to_ring(R, c), R).embed(ANGLE_NAMES)
            eg = PoissonSeries.exp_angle("g", m, ANGLE_NAMES, R, N)
            rest = PoissonSeries(part.terms, part.angles, R, N).embed(ANGLE_NAMES)
            total = total + han * eg * rest
        out.append(total)
    return tuple(out)


def coefficient_to_expr(c):
    """A ring coefficient as a SymPy expression in the symbols ci, si, cI, sI, cJ, sJ."""
    return c.as_expr() if hasattr(c, "ring") else QQ_I.to_sympy(c)


@functools.lru_cache(maxsize=None)
def f1_real_terms(N: int):
    """{(p, k): (a, b)} for h1 and h2: the real Fourier form (cos and sin coefficients of
    e^p and the argument k . (l, g, h, l1, l2, l3), k canonical), coefficients elements of
    the ring QQ_I[ci, si, cI, sI, cJ, sJ] (geometry.trig_ring; imaginary parts zero)."""
    return tuple(s.real_form() for s in f1_series(N))


def f1_expression(N: int, trig=True):
    """F1 to order e^N as one SymPy expression in the angles (and i, II2, J2 if ``trig``)."""
    h1, h2 = (real_expression(t, ANGLES, e, coefficient_to_expr) for t in f1_real_terms(N))
    expr = mu / a ** 3 * ((2 * C - A - B) / 2 * h1 + (A - B) / 4 * h2)
    # xreplace: TRIG_OF maps symbols to functions of other symbols, so the structural
    # replacement is the substitution (and 2x faster than subs on this ~3e4-operation tree)
    return expr.xreplace(TRIG_OF) if trig else expr


def f1_term_count(N: int):
    """Number of real Fourier terms (cos/sin coefficient pairs) of h1 and of h2 at order N."""
    return tuple(len(t) for t in f1_real_terms(N))


__all__ = ["potential_energy", "potential_energy_A1", "legendre_parts", "gravity_gradient_exact",
           "angular_parts", "f1_series", "f1_real_terms", "f1_expression", "f1_term_count"]
