"""Poisson series: polynomials in a small parameter with Fourier series in angles as coefficients.

    S = sum_{p, k} c_{p,k} eps^p exp(i k . theta),   0 <= p <= order,  k in Z^n,

the working form of celestial-mechanics expansions (the Kepler problem in the mean anomaly,
a potential in Delaunay and Andoyer angles).  Coefficients c_{p,k} live in a SymPy domain
or polynomial ring over the Gaussian rationals QQ_I (exact, and fast: no SymPy expression
trees until the end); their generators stand for *real* quantities (cos i, sin i, ...), so
that complex conjugation acts on the QQ_I coefficients only.

Why hand-written: SymPy's ``series`` and ``fu`` work on expression trees and are orders of
magnitude slower on trigonometric products in several angles; here a product is a
convolution of dictionaries with exact arithmetic, truncated at ``order`` as it is formed.
A real series (c_{p,-k} = conj c_{p,k}) is read back in real form by :meth:`real_form`:
    sum over k in a half-lattice of  a_k cos(k . theta) + b_k sin(k . theta).
"""
from __future__ import annotations

import math
from typing import Dict, Sequence, Tuple

import sympy as sp
from sympy.polys.domains import QQ, QQ_I

Key = Tuple[int, Tuple[int, ...]]


def _conj_coeff(c):
    """Complex conjugate of a QQ_I element or of a polynomial over QQ_I (real generators)."""
    if hasattr(c, "ring"):                                   # PolyElement
        return c.ring({m: QQ_I(v.x, -v.y) for m, v in c.items()})
    return QQ_I(c.x, -c.y)


def _part(c, imaginary):
    """Real (or imaginary) part of a QQ_I element or of a polynomial over QQ_I (real generators)."""
    if hasattr(c, "ring"):
        return c.ring({m: QQ_I(v.y if imaginary else v.x, 0) for m, v in c.items()})
    return QQ_I(c.y if imaginary else c.x, 0)


def to_ring(ring, c):
    """c (int, Fraction-like, QQ_I element or ring element) as an element of ``ring``."""
    if hasattr(c, "ring") and c.ring == ring:
        return c
    if hasattr(ring, "ground_new"):                          # PolyRing over QQ_I
        return ring.ground_new(ring.domain.convert(c))
    return ring.convert(c)


def canonical(k: Sequence[int]) -> bool:
    """True if the first non-zero entry of k is positive (or k = 0): one of each pair +-k."""
    for v in k:
        if v:
            return v > 0
    return True


class PoissonSeries:
    """Truncated Poisson series over ``angles`` (names) with coefficients in ``ring``.

    ``ring`` is QQ_I or a sympy PolyRing over QQ_I; ``order`` is the highest power of the
    small parameter kept (None: no truncation, the series is then a plain Fourier sum).
    """

    __slots__ = ("terms", "angles", "order", "ring")

    def __init__(self, terms: Dict[Key, object], angles: Sequence[str], ring=QQ_I, order=None):
        self.angles = tuple(angles)
        self.ring = ring
        self.order = order
        zero = ring.zero
        self.terms = {key: c for key, c in terms.items()
                      if c != zero and (order is None or key[0] <= order)}

    # ------------------------------------------------------------------ constructors
    def _new(self, terms, order="same"):
        return PoissonSeries(terms, self.angles, self.ring, self.order if order == "same" else order)

    @classmethod
    def constant(cls, c, angles, ring=QQ_I, order=None):
        return cls({(0, (0,) * len(angles)): to_ring(ring, c)},
                   angles, ring, order)

    @classmethod
    def exp_angle(cls, angle, m, angles, ring=QQ_I, order=None):
        """exp(i m angle)."""
        k = [0] * len(angles)
        k[list(angles).index(angle)] = m
        return cls({(0, tuple(k)): ring.one}, angles, ring, order)

    @classmethod
    def cos(cls, angle, angles, ring=QQ_I, order=None, m=1):
        half = to_ring(ring, QQ_I(QQ(1, 2), 0))
        return (cls.exp_angle(angle, m, angles, ring, order) + cls.exp_angle(angle, -m, angles, ring, order)) * half

    @classmethod
    def sin(cls, angle, angles, ring=QQ_I, order=None, m=1):
        minus_half_i = to_ring(ring, QQ_I(0, QQ(-1, 2)))         # sin x = (e^{ix} - e^{-ix}) / (2i)
        return (cls.exp_angle(angle, m, angles, ring, order) - cls.exp_angle(angle, -m, angles, ring, order)) * minus_half_i

    @classmethod
    def small(cls, angles, ring=QQ_I, order=None, power=1):
        """The small parameter eps^power."""
        return cls({(power, (0,) * len(angles)): ring.one}, angles, ring, order)

    # ------------------------------------------------------------------ arithmetic
    def _coerce(self, other):
        if isinstance(other, PoissonSeries):
            if other.angles != self.angles:
                raise ValueError(f"angle sets differ: {self.angles} vs {other.angles}")
            return other
        return PoissonSeries.constant(to_ring(self.ring, other), self.angles, self.ring, self.order)

    def _min_order(self, other):
        orders = [o for o in (self.order, other.order) if o is not None]
        return min(orders) if orders else None

    def __add__(self, other):
        other = self._coerce(other)
        out = dict(self.terms)
        for key, c in other.terms.items():
            out[key] = out[key] + c if key in out else c
        return self._new(out, self._min_order(other))

    __radd__ = __add__

    def __neg__(self):
        return self._new({key: -c for key, c in self.terms.items()})

    def __sub__(self, other):
        return self + (-self._coerce(other))

    def __rsub__(self, other):
        return self._coerce(other) - self

    def __mul__(self, other):
        if not isinstance(other, PoissonSeries):
            c = to_ring(self.ring, other)
            return self._new({key: v * c for key, v in self.terms.items()})
        other = self._coerce(other)
        order = self._min_order(other)
        out: Dict[Key, object] = {}
        for (p1, k1), c1 in self.terms.items():
            for (p2, k2), c2 in other.terms.items():
                p = p1 + p2
                if order is not None and p > order:
                    continue
                key = (p, tuple(a + b for a, b in zip(k1, k2)))
                v = c1 * c2
                out[key] = out[key] + v if key in out else v
        return self._new(out, order)

    __rmul__ = __mul__

    def __pow__(self, n: int):
        if n < 0:
            raise ValueError("negative powers: use inverse_one_plus")
        result = PoissonSeries.constant(1, self.angles, self.ring, self.order)
        base = self
        while n:
            if n & 1:
                result = result * base
            base = base * base
            n >>= 1
        return result

    def conjugate(self):
        return self._new({(p, tuple(-v for v in k)): _conj_coeff(c) for (p, k), c in self.terms.items()})

    def min_power(self) -> int:
        return min((p for p, _ in self.terms), default=math.inf)

    def taylor(self, coefficients):
        """sum_j coefficients[j] * self**j; self must be O(eps) so that the sum truncates."""
        if self.order is None or self.min_power() < 1:
            raise ValueError("taylor() needs a truncated series that is O(small parameter)")
        out = PoissonSeries.constant(0, self.angles, self.ring, self.order)
        power = PoissonSeries.constant(1, self.angles, self.ring, self.order)
        for j, a in enumerate(coefficients):
            if j > self.order:
                break
            if a:
                out = out + power * to_ring(self.ring, QQ_I.convert(a))
            power = power * self
        return out

    def exp_i(self):
        """exp(i * self) for self = O(eps), truncated."""
        N = self.order
        return self.taylor([QQ_I(0, 1) ** j * QQ_I(QQ(1, math.factorial(j)), 0) for j in range(N + 1)])

    def inverse_one_minus(self):
        """1 / (1 - self) for self = O(eps), truncated."""
        return self.taylor([1] * (self.order + 1))

    # ------------------------------------------------------------------ structure
    def split(self, angle):
        """{m: series without ``angle``} with self = sum_m exp(i m angle) * series_m."""
        j = self.angles.index(angle)
        rest = self.angles[:j] + self.angles[j + 1:]
        parts: Dict[int, dict] = {}
        for (p, k), c in self.terms.items():
            parts.setdefault(k[j], {})[(p, k[:j] + k[j + 1:])] = c
        return {m: PoissonSeries(t, rest, self.ring, self.order) for m, t in parts.items()}

    def embed(self, angles: Sequence[str]):
        """The same series over a larger set of angles (names of self.angles must be in it)."""
        idx = [list(angles).index(a) for a in self.angles]
        out = {}
        for (p, k), c in self.terms.items():
            kk = [0] * len(angles)
            for i, v in zip(idx, k):
                kk[i] = v
            out[(p, tuple(kk))] = c
        return PoissonSeries(out, angles, self.ring, self.order)

    def map_coefficients(self, fn, ring):
        return PoissonSeries({key: fn(c) for key, c in self.terms.items()}, self.angles, ring, self.order)

    def by_power(self, p):
        """The coefficient of eps^p: a Fourier series (order None)."""
        return PoissonSeries({(0, k): c for (q, k), c in self.terms.items() if q == p},
                             self.angles, self.ring, None)

    def real_form(self):
        """{(p, k): (a, b)} over canonical k with  sum_{p,k} eps^p (a cos k.theta + b sin k.theta)
        = self; a, b are (real) elements of the coefficient ring.  Raises ValueError if the
        series is not real (c_{p,-k} != conj c_{p,k})."""
        out = {}
        two = to_ring(self.ring, 2)
        for (p, k), c in self.terms.items():
            if not canonical(k):
                if (p, tuple(-v for v in k)) not in self.terms:
                    raise ValueError(f"series is not real at eps^{p} exp(i {k} . theta)")
                continue
            cneg = self.terms.get((p, tuple(-v for v in k)), self.ring.zero)
            if _conj_coeff(c) != cneg:
                raise ValueError(f"series is not real at eps^{p} exp(i {k} . theta)")
            if not any(k):
                out[(p, k)] = (c, self.ring.zero)
            else:
                out[(p, k)] = (_part(c, False) * two, -(_part(c, True) * two))
        return out

    def __repr__(self):
        return f"PoissonSeries({len(self.terms)} terms over {self.angles}, order={self.order})"


def angle_combination(k, angle_symbols):
    """k . theta as a SymPy expression."""
    return sum((int(v) * s for v, s in zip(k, angle_symbols)), sp.S.Zero)


def real_expression(real_terms, angle_symbols, small=None, to_expr=None):
    """sum eps^p (a cos k.theta + b sin k.theta) as a SymPy expression (from real_form);
    ``to_expr`` converts a ring coefficient (default: ``as_expr``)."""
    to_expr = to_expr or (lambda c: c.as_expr() if hasattr(c, "as_expr") else QQ_I.to_sympy(c))
    parts = []                           # one Add at the end: += would re-sort the sum every term
    for (p, k), (a, b) in sorted(real_terms.items(), key=lambda kv: (kv[0][0], kv[0][1])):
        a, b = to_expr(a), to_expr(b)
        arg = angle_combination(k, angle_symbols)
        w = small ** p if (small is not None and p) else 1
        parts.append(w * (a * sp.cos(arg) + b * sp.sin(arg)) if any(k) else w * a)
    return sp.Add(*parts)
