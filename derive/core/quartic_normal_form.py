"""The fourth-order Birkhoff normal form in closed form, for generic cubic and quartic terms (the
method of de Moraes et al. 2009, Sections 3-6, the generic form of their (38)-(41)), with the
polynomial algebra of common.lie_series.  Paper-neutral: the de Moraes kernel normal_form4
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
from sympy.polys.domains import QQ_I

from common import lie_series as LS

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


class _Divisor:
    """k1 alpha1 + k2 alpha2 with integer k: what lie_series.divisor builds from the lambdas
    (alpha1, alpha2) (the i of lambda = i alpha is applied separately)."""
    __slots__ = ("k",)

    def __init__(self, k):
        self.k = tuple(k)

    def __mul__(self, n):
        return _Divisor((self.k[0] * n, self.k[1] * n))

    __rmul__ = __mul__

    def __add__(self, other):
        if isinstance(other, int) and other == 0:
            return self
        return _Divisor((self.k[0] + other.k[0], self.k[1] + other.k[1]))

    __radd__ = __add__

    def __eq__(self, other):
        return isinstance(other, int) and other == 0 and self.k == (0, 0)

    __hash__ = None


class _Coeff:
    """A coefficient of the Lie-Hori computation for generic H3, H4: a sum of terms
    w * (product of coefficient symbols) * rho^r / (product of divisors k . alpha), w a Gaussian
    rational, stored as {(symbol indices, r, divisor vectors): w}.  rho stands for r^3 of the
    complexification (r = 1/sqrt 2; only rho^2 = 1/8 survives in the resonant coefficients), so
    every weight is exact and rational: products and sums are dictionary operations, with no
    symbolic expansion (the Expr version of this computation took ~5 s, this one < 0.5 s)."""
    __slots__ = ("t",)

    def __init__(self, t=None):
        self.t = t or {}

    @staticmethod
    def _scalar(x):
        return QQ_I.convert(x) if not isinstance(x, type(QQ_I.one)) else x

    def __add__(self, other):
        if isinstance(other, int) and other == 0:
            return self
        out = dict(self.t)
        for k, w in other.t.items():
            v = out.get(k)
            v = w if v is None else v + w
            if v.x == 0 and v.y == 0:
                out.pop(k, None)
            else:
                out[k] = v
        return _Coeff(out)

    __radd__ = __add__

    def __neg__(self):
        return _Coeff({k: -w for k, w in self.t.items()})

    def __sub__(self, other):
        return self + (-other)

    def __mul__(self, other):
        if isinstance(other, _Coeff):
            out = {}
            for (m1, r1, d1), w1 in self.t.items():
                for (m2, r2, d2), w2 in other.t.items():
                    k = (tuple(sorted(m1 + m2)), r1 + r2, tuple(sorted(d1 + d2)))
                    v = out.get(k)
                    out[k] = w1 * w2 if v is None else v + w1 * w2
            return _Coeff({k: w for k, w in out.items() if not (w.x == 0 and w.y == 0)})
        c = self._scalar(other)
        if c.x == 0 and c.y == 0:
            return _Coeff()
        return _Coeff({k: w * c for k, w in self.t.items()})

    __rmul__ = __mul__

    def __truediv__(self, d):
        k = d.k
        sign = 1
        if k[0] < 0 or (k[0] == 0 and k[1] < 0):
            k, sign = (-k[0], -k[1]), -1
        return _Coeff({(m, r, tuple(sorted(dv + (k,)))): w * sign for (m, r, dv), w in self.t.items()})

    def __eq__(self, other):
        return isinstance(other, int) and other == 0 and not self.t

    __hash__ = None

    def to_expr(self, symbols):
        """(real part, imaginary part) as SymPy expressions, rho^2 = 1/8."""
        re, im = [], []
        for (m, r, dv), w in self.t.items():
            if r % 2:
                raise AssertionError("an odd power of rho in a resonant coefficient")
            base = sp.Mul(*[symbols[i] for i in m]) * sp.Rational(1, 8) ** (r // 2) / \
                sp.Mul(*[k1 * alpha1 + k2 * alpha2 for k1, k2 in dv])
            if w.x:
                re.append(sp.Rational(int(w.x.numerator), int(w.x.denominator)) * base)
            if w.y:
                im.append(sp.Rational(int(w.y.numerator), int(w.y.denominator)) * base)
        return sp.Add(*re), sp.Add(*im)


def _generic(symbols, offset, scale):
    """{e: coefficient} of a generic homogeneous part with the symbols numbered from ``offset``,
    each term carrying ``scale`` = (rho power, rational factor)."""
    r, f = scale
    return [_Coeff({((offset + j,), r, ()): QQ_I.convert(f)}) for j in range(len(symbols))]


@functools.lru_cache(maxsize=None)
def quartic_normal_form():
    """{'H2c', 'resonant', 'beta11', 'beta12', 'beta22', 'D0'} for generic h3, h4 (closed form in
    alpha1, alpha2 and the 55 coefficients).

    The complexification (18) with r = 1/sqrt 2 gives every degree-d term the factor r^d: with
    the complexification taken at r = 1, the cubic coefficients carry rho (= r^3) and the quartic
    ones r^4 = 1/4 (``_Coeff``).  G3 solves {H2, G3} = -H3 with the divisors i (k . alpha): solved
    with the real lambdas (alpha1, alpha2) and divided by i afterwards.  The resonant coefficients
    of H4 + 1/2 {H3, G3} must be real (their imaginary parts vanish: checked at 40 digits)."""
    H2c = complexify(real_H2())
    syms = H3_SYMBOLS + H4_SYMBOLS
    I_ = QQ_I.convert(sp.I)
    h3 = dict(zip(CUBIC, _generic(H3_SYMBOLS, 0, (1, 1))))
    h4 = dict(zip(QUARTIC, _generic(H4_SYMBOLS, len(H3_SYMBOLS), (0, sp.Rational(1, 4)))))
    H3c = LS.complexify(h3, i_unit=I_, r=QQ_I.one)
    H4c = LS.complexify(h4, i_unit=I_, r=QQ_I.one)
    div = [_Divisor((1, 0)), _Divisor((0, 1))]
    G3r, R3 = LS.solve_homological(H3c, div, is_zero=lambda d: d == 0)
    if R3:
        raise AssertionError("generic cubic terms have no resonant monomial")
    G3 = {e: g * (-I_) for e, g in G3r.items()}
    br = LS.poisson_bracket(H3c, G3)
    half = QQ_I.convert(sp.Rational(1, 2))
    resonant = {}
    for e in RESONANT:
        v = H4c.get(e, 0) + br.get(e, 0) * half
        re, im = v.to_expr(syms)
        _assert_zero(im, f"imaginary part of the resonant coefficient {e}")
        resonant[e] = re
    n20, n11, n02 = (-resonant[e] for e in RESONANT)   # (x y)^2 = -I^2, x1 y1 x2 y2 = -I1 I2
    b11, b12, b22 = n20, n11 / 2, n02
    D0 = -(b11 * alpha2 ** 2 - 2 * b12 * alpha1 * alpha2 + b22 * alpha1 ** 2)
    return {"H2c": H2c, "resonant": resonant, "beta11": b11, "beta12": b12, "beta22": b22, "D0": D0}


def _assert_zero(expr, what, n=3):
    """expr == 0 at n seeded points, 40 digits (the partial fractions need not cancel term by
    term; as a function the imaginary part is zero)."""
    import random
    import mpmath
    if expr == 0:
        return
    rng = random.Random(7)
    fs = sorted(expr.free_symbols, key=str)
    f = sp.lambdify(fs, expr, modules="mpmath")
    with mpmath.workdps(40):
        for _ in range(n):
            v = f(*[mpmath.mpf(rng.uniform(0.3, 1.7)) * (1 if s in (alpha1, alpha2) else rng.choice((-1, 1))) for s in fs])
            if abs(v) > mpmath.mpf(10) ** -30:
                raise AssertionError(f"{what} is not zero: {v}")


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
