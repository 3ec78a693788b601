"""Taylor coefficients of the reduced Hamiltonian at a family's equilibrium, in closed form.

H(z0 + x) = sum_e c_e x^e, x = (d psi, d p_psi, d theta, d p_theta) = (q1, p1, q2, p2) (the
canonical order of runtime.normal_form), c_e = d^e H (z0) / e!.  H is quadratic in the momenta,
so only exponents with b1 + b2 <= 2 occur.  The derivatives are taken symbolically (one variable
at a time, each derivative reused for the next), then evaluated at the equilibrium's exact
trigonometric values and momenta (families.equilibrium) and reduced modulo c0^2 + s0^2 = 1.
Degree 0 and 1 are the energy and the stationarity (zero, checked).
"""
from __future__ import annotations

import functools

import sympy as sp

from . import families, model
from .families import _reduce, _sincos
from .symbols import beta, p_psi, p_theta, psi, theta

VARIABLES = (psi, p_psi, theta, p_theta)


def exponents(degree):
    """Exponent tuples (a1, b1, a2, b2) of total degree ``degree``, lexicographically descending
    (the packing order of the derivative kernels of de Moraes, derive/de_moraes/kernels.py)."""
    return [(a1, b1, a2, degree - a1 - b1 - a2) for a1 in range(degree, -1, -1)
            for b1 in range(degree - a1, -1, -1) for a2 in range(degree - a1 - b1, -1, -1)]


@functools.lru_cache(maxsize=None)
def coefficients(family, chart="r", order=4):
    """{e: c_e} for 2 <= |e| <= order (zeros included), closed form in the family's parameters."""
    eq = families.equilibrium(family, chart)
    H = _sincos(model.reduced_hamiltonian(chart)).xreplace({beta: eq.beta})
    memo = {(0, 0, 0, 0): H}

    def derivative(e):
        if e not in memo:
            k = next(i for i in range(4) if e[i] > 0)
            lower = tuple(e[j] - (j == k) for j in range(4))
            memo[e] = sp.diff(derivative(lower), VARIABLES[k])
        return memo[e]

    def at(expr):
        return _reduce(sp.expand(expr.xreplace(eq.trig).xreplace(eq.momenta)))

    for e in [(0, 0, 0, 0)] + exponents(1):
        if e != (0, 0, 0, 0) and at(derivative(e)) != 0:
            raise AssertionError(f"{family}: not an equilibrium (d^{e} H != 0)")
    out = {}
    for d in range(2, order + 1):
        for e in exponents(d):
            if e[1] + e[3] > 2:
                out[e] = sp.S.Zero
                continue
            fac = sp.factorial(e[0]) * sp.factorial(e[1]) * sp.factorial(e[2]) * sp.factorial(e[3])
            out[e] = at(derivative(e) / fac)
    return out


def hessian(family, chart="r"):
    """P = the Hessian of H at the equilibrium in (q1, p1, q2, p2) (de Moraes Eq. 9 convention)."""
    from ..core.normal_form_program import hessian_matrix
    return hessian_matrix(coefficients(family, chart, 2))
