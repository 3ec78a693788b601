"""Canonical Fourier form of expressions in the angles (l, g, h, l1, l2, l3): the common
ground on which printed and derived F1 terms are compared.

A term c(i, II2, J2) e^p cos(k . theta) is keyed by (p, k) with k canonical (first non-zero
entry positive; cos is even).  Its coefficient is an element of the ring
QQ_I[ci, si, cI, sI, cJ, sJ] (derive.de_moraes.geometry.trig_ring: cos and sin of i, II2, J2)
and is *reduced*: every s^2 replaced by 1 - c^2, so that it has degree <= 1 in each sine;
two coefficients are equal as functions iff their reduced forms are equal polynomials, so
comparisons are exact ring operations.

Degree rule (used to name spurious factors): the body components of the direction to the
Earth are linear in (cos, sin) of each of i, II2, J2 (one rotation each), and P_2, P_2^2 cos 2
lambda are quadratic in them; so every coefficient of h1 and h2 has degree <= 2 in
(cos, sin) of each angle.  A printed coefficient of higher degree carries a spurious factor.
"""
from __future__ import annotations

import functools

import sympy as sp

from . import geometry
from .symbols import ANGLES, II2, J2, TRIG, TRIG_OF, ci, cI, cJ, i_orb, si, sI, sJ

_TO_SYMBOLS = {sp.sin(i_orb): si, sp.cos(i_orb): ci, sp.sin(II2): sI, sp.cos(II2): cI,
               sp.sin(J2): sJ, sp.cos(J2): cJ}


@functools.lru_cache(maxsize=None)
def _one_minus_c2_powers(n=4):
    """[(1 - c^2)^q for q = 0..n] for each of ci, cI, cJ (ring elements)."""
    R, G = geometry.trig_ring()
    out = []
    for c in (ci, cI, cJ):
        base = R.one - G[c] ** 2
        out.append([base ** q for q in range(n + 1)])
    return out


def reduce_trig(c):
    """Reduce a ring element: s^2 -> 1 - c^2 for each (sin, cos) pair (exponent order of TRIG:
    ci, si, cI, sI, cJ, sJ)."""
    R, G = geometry.trig_ring()
    if not hasattr(c, "ring"):
        c = R.ground_new(c) if c else R.zero
    powers = _one_minus_c2_powers()
    gens = [G[s] for s in TRIG]
    out = R.zero
    for m, v in c.items():
        term = R.ground_new(v)
        for j in range(3):
            cexp, sexp = m[2 * j], m[2 * j + 1]
            term *= gens[2 * j] ** cexp * gens[2 * j + 1] ** (sexp % 2) * powers[j][sexp // 2]
        out += term
    return out


def to_ring_coefficient(expr):
    """A coefficient written with sin/cos of (multiples of) i, II2, J2 -> reduced ring element."""
    R, _ = geometry.trig_ring()
    poly = sp.expand(sp.expand_trig(sp.sympify(expr)).subs(_TO_SYMBOLS))
    return reduce_trig(R.from_expr(poly) if poly != 0 else R.zero)


def degree_excess(expr):
    """The largest degree in (cos, sin) of one angle, minus 2, of a printed coefficient before
    reduction (> 0: a spurious factor by the degree rule)."""
    R, _ = geometry.trig_ring()
    poly = sp.expand(sp.expand_trig(sp.sympify(expr)).subs(_TO_SYMBOLS))
    if poly == 0:
        return -2
    worst = max(m[j] + m[j + 1] for m in R.from_expr(poly).monoms() for j in range(0, 6, 2))
    return worst - 2


def angle_vector(arg):
    """Integer vector k with arg = k . (l, g, h, l1, l2, l3)."""
    arg = sp.expand(arg)
    k = tuple(int(arg.coeff(s)) for s in ANGLES)
    if sp.expand(arg - sum(v * s for v, s in zip(k, ANGLES))) != 0:
        raise ValueError(f"not an integer combination of the angles: {arg}")
    return k


def flip_to_canonical(k):
    for v in k:
        if v:
            return k if v > 0 else tuple(-x for x in k)
    return k


def collect(terms):
    """[(coefficient, p, argument)] (cosines) -> {(p, k canonical): reduced ring coefficient}."""
    R, _ = geometry.trig_ring()
    out = {}
    cache = {}
    for c, p, arg in terms:
        k = flip_to_canonical(angle_vector(arg))
        if c not in cache:
            cache[c] = to_ring_coefficient(c)
        out[(p, k)] = out.get((p, k), R.zero) + cache[c]
    return {key: v for key, v in out.items() if v != 0}


def from_real_terms(real_terms):
    """The derivation's real_form dict {(p, k): (a, b)} -> {(p, k): reduced a}; b must vanish
    (h1 and h2 are even in the angles: cosines only)."""
    out = {}
    for key, (a_, b_) in real_terms.items():
        if reduce_trig(b_) != 0:
            raise ValueError(f"sine term at {key}")
        ra = reduce_trig(a_)
        if ra != 0:
            out[key] = ra
    return out


def family(k):
    """The term family of k: (k_g, k_h, k_l1, k_l2, k_l3), sign-normalised (the e-expansion
    only changes k_l)."""
    return flip_to_canonical(tuple(k[1:]))


def to_expr(c, trig=True):
    """Ring coefficient -> SymPy expression (in cos/sin of i, II2, J2 if ``trig``, else ci..sJ)."""
    if not hasattr(c, "ring"):
        return sp.S.Zero if c == 0 else sp.sympify(c)
    e = c.as_expr()
    return e.xreplace(TRIG_OF) if trig else e      # symbols -> cos/sin: one structural pass


def as_expression(terms, small=None, trig=True):
    """{(p, k): c} -> sum c e^p cos(k . theta)."""
    total = sp.S.Zero
    for (p, k), c in sorted(terms.items()):
        arg = sum(v * s for v, s in zip(k, ANGLES))
        w = small ** p if (small is not None and p) else 1
        total += w * to_expr(c, trig) * sp.cos(arg)
    return total
