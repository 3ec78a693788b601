"""The Lagrange point L4 of the planar circular restricted three-body problem: the classical
test case of the normaliser (runtime.normal_form) -- Deprit & Deprit-Bartholome 1967; Meyer,
Hall & Offin, Introduction to Hamiltonian Dynamical Systems.

Rotating frame, unit distance, mean motion and total mass; primaries mu at (1 - mu, 0) and
1 - mu at (-mu, 0):
    H = (px^2 + py^2)/2 + y px - x py - (1 - mu)/r1 - mu/r2,
L4 = (1/2 - mu, sqrt 3/2), p = (-sqrt 3/2, 1/2 - mu).  In the displacements (X, PX, Y, PY)
(= (q1, p1, q2, p2) of the normaliser) both primaries are at unit distance, r0 = (1/2, sqrt 3/2)
and (-1/2, sqrt 3/2), so the Legendre generating function gives the exact expansion
    1/|r0 + d| = sum_n |d|^n P_n(-(r0 . d)/|d|) = sum_n sum_j [u^j]P_n (-(r0 . d))^j |d|^(n - j)
(only j = n mod 2 occurs, so |d|^(n - j) is a polynomial).  Polynomial arithmetic:
common.lie_series (SymPy-free).
"""
from __future__ import annotations

import math
from functools import lru_cache

from numpy.polynomial import legendre as npleg

from common import lie_series as LS
from .validation import InputError

SQ3 = math.sqrt(3.0)
MU_ROUTH = (1 - math.sqrt(23 / 27)) / 2          # linear stability of L4 for mu < MU_ROUTH


def _poly(terms):
    return {e: c for e, c in terms.items() if c != 0}


@lru_cache(maxsize=None)
def _inverse_distance(r0x, r0y, N):
    """1/|r0 + d| to degree N in d = (X, Y), as {exponent (X, PX, Y, PY): coefficient}."""
    dot = _poly({(1, 0, 0, 0): -r0x, (0, 0, 1, 0): -r0y})          # -(r0 . d)
    d2 = _poly({(2, 0, 0, 0): 1.0, (0, 0, 2, 0): 1.0})
    total = {(0, 0, 0, 0): 1.0}
    for n in range(1, N + 1):
        coef = npleg.leg2poly([0] * n + [1])                       # P_n(u) = sum_j coef[j] u^j
        for j in range(n % 2, n + 1, 2):
            if coef[j] == 0:
                continue
            term = {(0, 0, 0, 0): float(coef[j])}
            for _ in range(j):
                term = LS.mul(term, dot)
            for _ in range((n - j) // 2):
                term = LS.mul(term, d2)
            total = LS.add(total, term)
    return total


def l4_taylor(mu: float, order: int = 6):
    """{(a1, b1, a2, b2): coefficient} of H about L4, degrees 2..order (the degree-1 part
    vanishes at L4; the constant is dropped)."""
    if not 0.0 < mu < 0.5:
        raise InputError(f"mu must be in (0, 1/2), got {mu}")
    x0, y0 = 0.5 - mu, SQ3 / 2
    px0, py0 = -SQ3 / 2, 0.5 - mu
    # kinetic + Coriolis part: (px^2 + py^2)/2 + y px - x py with x = x0 + X, ...
    kin = {(0, 2, 0, 0): 0.5, (0, 0, 0, 2): 0.5, (0, 1, 1, 0): 1.0, (1, 0, 0, 1): -1.0,
           (0, 1, 0, 0): px0 + y0, (0, 0, 0, 1): py0 - x0, (0, 0, 1, 0): px0, (1, 0, 0, 0): -py0}
    pot = LS.add(LS.scale(_inverse_distance(0.5, SQ3 / 2, order), -(1 - mu)),
                 LS.scale(_inverse_distance(-0.5, SQ3 / 2, order), -mu))
    H = LS.add(kin, pot)
    lin = [c for e, c in H.items() if sum(e) == 1]
    if lin and max(abs(c) for c in lin) > 1e-12:
        raise AssertionError("L4 is not an equilibrium of the expansion (degree-1 terms)")
    return {e: c for e, c in H.items() if 2 <= sum(e) <= order and c != 0}


def frequencies(mu: float):
    """(omega1, omega2) at L4: omega1^2 + omega2^2 = 1, omega1^2 omega2^2 = 27 mu (1 - mu)/4."""
    w = 27 * mu * (1 - mu) / 4
    disc = 1 - 4 * w
    if disc < 0:
        raise InputError(f"L4 is linearly unstable for mu = {mu} > mu_Routh = {MU_ROUTH}")
    return math.sqrt((1 + math.sqrt(disc)) / 2), math.sqrt((1 - math.sqrt(disc)) / 2)


def resonance_mu(k1: int, k2: int) -> float:
    """The mass ratio mu < mu_Routh where omega1/omega2 = k1/k2 (k1 >= k2 >= 1)."""
    from .validation import positive_int
    k1, k2 = positive_int("k1", k1), positive_int("k2", k2)
    if k1 < k2:
        raise InputError(f"k1 >= k2 is required (omega1 >= omega2), got k1 = {k1}, k2 = {k2}")
    r = k1 / k2
    # omega1 = r omega2, omega1^2 + omega2^2 = 1 -> omega2^2 = 1/(1 + r^2); w = r^2/(1 + r^2)^2
    w = r * r / (1 + r * r) ** 2
    return (1 - math.sqrt(1 - 16 * w / 27)) / 2
