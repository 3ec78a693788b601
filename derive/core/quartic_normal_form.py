"""The fourth-order Birkhoff normal form in closed form, for generic cubic and quartic terms (the
method of de Moraes et al. 2009, Sections 3-6, the generic form of their (38)-(41)), with the
polynomial algebra of derive.core.lie_series.  Paper-neutral: the de Moraes kernel normal_form4
and the regular-precession verdict kernels are built from it.

Input: a 2-degree-of-freedom Hamiltonian in real symplectic normal coordinates
(q1, p1, q2, p2) (after the linear step (10)-(15)),
    H = alpha1 (q1^2 + p1^2)/2 + alpha2 (q2^2 + p2^2)/2 + H3 + H4 + ...,
alpha_k = sign_k * omega_k the signed frequencies (negative for a negative-energy mode),
H3 = sum h3_e q^e (20 monomials), H4 = sum h4_e q^e (35), exponent tuples e = (a1, b1, a2, b2)
in the order of ``lie_series.monomials``.  Complexification (18): q = (x + i y)/sqrt 2,
p = (i x + y)/sqrt 2 turns H2 into sum lambda_k x_k y_k, lambda_k = i alpha_k (20).
Lie-Hori (21)-(30): G3 = -sum h_e/(divisor_e) x^j y^m solves {H2, G3} = -H3 (no cubic term
is resonant unless alpha1 = +-2 alpha2 or a frequency vanishes), and at degree 4
    H4new = H4 + {H3, G3} + 1/2 {{H2, G3}, G3} + {H2, G4} = H4 + 1/2 {H3, G3} + {H2, G4}
(since {H2, G3} = -H3), whose resonant part (the terms x^j y^j, untouched by {H2, G4}) is
the normal form.  In the actions I_k = (q_k^2 + p_k^2)/2 = i x_k y_k:
    H4new = n20 I1^2 + n11 I1 I2 + n02 I2^2,   n20 = -[(x1 y1)^2],  n11 = -[x1 y1 x2 y2], ...
and in the form (41) (R = 2I): beta11 = n20, beta12 = n11/2, beta22 = n02, with
D0 = -(beta11 alpha2^2 - 2 beta12 alpha1 alpha2 + beta22 alpha1^2).
Valid when alpha1, alpha2 != 0 and alpha1 != +-2 alpha2, alpha1 != +-alpha2... (no resonance of
order <= 4: the divisors of G3 and of the non-resonant quartic terms are non-zero).
"""
from __future__ import annotations

import functools

import sympy as sp

from . import lie_series as LS

alpha1, alpha2 = sp.symbols("alpha1 alpha2", real=True)
CUBIC = tuple(LS.monomials(4, 3))
QUARTIC = tuple(LS.monomials(4, 4))


def _name(prefix, e):
    return f"{prefix}_{''.join(map(str, e))}"


H3_SYMBOLS = tuple(sp.Symbol(_name("h3", e), real=True) for e in CUBIC)
H4_SYMBOLS = tuple(sp.Symbol(_name("h4", e), real=True) for e in QUARTIC)
RESONANT = ((2, 2, 0, 0), (1, 1, 1, 1), (0, 0, 2, 2))


def _expand(c):
    return sp.expand(c)


def _exactly_zero(c):
    return sp.expand(c) == 0


def real_H2(a1=alpha1, a2=alpha2):
    return {(2, 0, 0, 0): a1 / 2, (0, 2, 0, 0): a1 / 2, (0, 0, 2, 0): a2 / 2, (0, 0, 0, 2): a2 / 2}


def complexify(P):
    return LS.complexify(P, i_unit=sp.I, r=1 / sp.sqrt(2), simplify=_expand)


@functools.lru_cache(maxsize=None)
def quartic_normal_form():
    """{'G3', 'H2c', 'H3c', 'H4c', 'resonant', 'beta11', 'beta12', 'beta22', 'D0'} for generic
    h3, h4 (closed form in alpha1, alpha2 and the 55 coefficients)."""
    H2c = complexify(real_H2())
    H3c = complexify(dict(zip(CUBIC, H3_SYMBOLS)))
    H4c = complexify(dict(zip(QUARTIC, H4_SYMBOLS)))
    # the divisors are i (k . alpha): solved with the real lambdas (alpha1, alpha2) and divided by
    # i afterwards, so that i stands as a factor, never inside a sum in a denominator (the
    # coefficients are then real rational functions of alpha times powers of i)
    G3r, R3 = LS.solve_homological(H3c, [alpha1, alpha2], is_zero=_exactly_zero)
    if R3:
        raise AssertionError("generic cubic terms have no resonant monomial")
    G3 = {e: _expand(-sp.I * g) for e, g in G3r.items()}
    br = LS.poisson_bracket(H3c, G3, simplify=_expand)
    resonant = {}
    for e in RESONANT:
        v = _expand(H4c.get(e, 0) + br.get(e, 0) / 2)
        conj = v.subs(sp.I, -sp.I)                      # every symbol is real
        if _expand(v - conj) != 0:
            raise AssertionError(f"resonant coefficient {e} is not real")
        resonant[e] = _expand((v + conj) / 2)
    n20, n11, n02 = (-resonant[e] for e in RESONANT)   # (x y)^2 = -I^2, x1 y1 x2 y2 = -I1 I2
    b11, b12, b22 = n20, n11 / 2, n02
    D0 = -(b11 * alpha2 ** 2 - 2 * b12 * alpha1 * alpha2 + b22 * alpha1 ** 2)
    return {"G3": G3, "H2c": H2c, "H3c": H3c, "H4c": H4c, "resonant": resonant,
            "beta11": b11, "beta12": b12, "beta22": b22, "D0": D0}


def g3_divisors():
    """The set of divisors (up to sign, divided by i) of the 20 cubic monomials of G3."""
    out = set()
    for e in CUBIC:
        d = sp.expand(LS.divisor(e, [alpha1, alpha2]))
        out.add(d if (d.could_extract_minus_sign() is False) else -d)
    return sorted(out, key=sp.default_sort_key)


def lie_series_by_degree():
    """((H2new, H3new, H4new), (H2, H3, H4, G3, G4)): exp(L_G) H for H = H2 + H3 + H4 and
    G = G3 + G4, generic homogeneous polynomials with symbolic coefficients, read off the Lie
    series (21) by degree."""
    n = 4

    def generic(prefix, deg):
        return {e: sp.Symbol(_name(prefix, e)) for e in LS.monomials(n, deg)}
    H = LS.add(generic("a", 2), generic("b", 3), generic("c", 4))
    G = LS.add(generic("g", 3), generic("k", 4))
    Hn = LS.lie_series(H, G, 4, simplify=_expand)
    return tuple(LS.homogeneous_part(Hn, d) for d in (2, 3, 4)), (generic("a", 2), generic("b", 3), generic("c", 4),
                                                                  generic("g", 3), generic("k", 4))
