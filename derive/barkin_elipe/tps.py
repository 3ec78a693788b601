"""Truncated power series in eps with SymPy coefficients: lists [c0, c1, ..., cN].

Why hand-written: the recursive ("recurrent power series", Steffensen 1956) solution of
Section 5 needs only products, integer powers of a series with a nonzero constant term and
Taylor composition f(x0 + dx(eps)) with f known through its derivatives at x0.  Doing these on
coefficient lists, truncated at order N and expanded term by term, keeps the expressions
polynomial and is much faster than sympy.series on the composed expression (which would
re-expand everything at every order).
"""
import sympy as sp


def zero(N):
    return [sp.Integer(0)] * (N + 1)


def const(c, N):
    out = zero(N)
    out[0] = sp.sympify(c)
    return out


def add(*series):
    N = len(series[0]) - 1
    return [sp.Add(*[s[k] for s in series]) for k in range(N + 1)]


def scale(s, c):
    return [sp.expand(c * x) for x in s]


def shift(s, j):
    """eps^j * s (truncated)."""
    N = len(s) - 1
    return [sp.Integer(0)] * min(j, N + 1) + list(s[: max(N + 1 - j, 0)])


def mul(a, b):
    N = len(a) - 1
    return [sp.expand(sp.Add(*[a[i] * b[k - i] for i in range(k + 1)])) for k in range(N + 1)]


def compose(derivs, d):
    """f(x0 + d) = sum_j f^(j)(x0) d^j / j!  with derivs[j] = f^(j)(x0), d[0] == 0."""
    N = len(d) - 1
    out = zero(N)
    dj = const(1, N)
    for j in range(N + 1):
        if j > 0:
            dj = mul(dj, d)
        if j >= len(derivs):
            break
        out = add(out, scale(dj, derivs[j] / sp.factorial(j)))
    return out


def power(base0, d, exponent):
    """(base0 + d)^exponent for integer (or any) exponent, base0 != 0, d[0] == 0: binomial
    series base0^e (1 + d/base0)^e."""
    N = len(d) - 1
    base0, exponent = sp.sympify(base0), sp.sympify(exponent)   # no Python int**negative floats
    derivs = [sp.expand(sp.ff(exponent, j) * base0 ** (exponent - j)) for j in range(N + 1)]
    return compose(derivs, d)


def coefficient_list(expr, eps, N):
    """Coefficients of a polynomial in eps up to order N."""
    p = sp.Poly(sp.expand(expr), eps)
    return [p.coeff_monomial(eps ** k) for k in range(N + 1)]
