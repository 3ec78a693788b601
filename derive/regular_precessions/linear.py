"""Linear stability of each family, in closed form: the characteristic polynomial, the regions,
the resonance curves.

With P the Hessian at the equilibrium (taylor.hessian) and A = J P (J of runtime.normal_form),
the characteristic polynomial of A is  lambda^4 + b lambda^2 + c  with b = -tr(A^2)/2, c = det P
(2 degrees of freedom).  The eigenvalues are +-i omega_k, omega_k^2 the roots of
w^2 - b w + c = 0, exactly when

    b > 0,   c > 0,   b^2 - 4 c > 0          (linear stability, simple frequencies)

(``conditions``).  The linearly stable set splits into
  * the energy region: P definite (H2 a Lyapunov function: stable by the energy integral,
    Dirichlet), Sylvester's criterion on P (``definiteness``);
  * the gyroscopic region: P indefinite but the frequencies real: the normal form decides.
Resonance omega1 = k omega2 (k = 1, 2, 3): omega1^2 + omega2^2 = b, omega1^2 omega2^2 = c give
k^2 b^2 = (1 + k^2)^2 c (``resonance``); k = 1 is the boundary b^2 = 4 c.
"""
from __future__ import annotations

import functools

import sympy as sp

from . import taylor

J = sp.Matrix([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1], [0, 0, -1, 0]])


def _invariants(family, chart="r"):
    """(b, c): lambda^4 + b lambda^2 + c = det(lambda - J P)."""
    P = taylor.hessian(family, chart)
    A = J * P
    b = sp.factor(-(A * A).trace() / 2)
    c = sp.factor(P.det())
    lam = sp.Symbol("lambda")
    if sp.expand((lam * sp.eye(4) - A).det() - (lam ** 4 + b * lam ** 2 + c)) != 0:
        raise AssertionError(f"{family}: the characteristic polynomial is not lambda^4 + b lambda^2 + c")
    return b, c


#: cached (the function itself is undecorated, so that mutation testing reaches its body)
invariants = functools.lru_cache(maxsize=None)(_invariants)


def conditions(family, chart="r"):
    """[b > 0, c > 0, b^2 - 4c > 0]: linear stability with simple frequencies."""
    b, c = invariants(family, chart)
    return [sp.Gt(b, 0), sp.Gt(c, 0), sp.Gt(sp.factor(b ** 2 - 4 * c), 0)]


def definiteness(family, chart="r"):
    """Leading principal minors (m1, m2, m3, m4) of P: P > 0 iff all > 0, P < 0 iff
    -m1, m2, -m3, m4 > 0 (Sylvester)."""
    P = taylor.hessian(family, chart)
    return tuple(sp.factor(P[:k, :k].det()) for k in range(1, 5))


def resonance(family, k, chart="r"):
    """k^2 b^2 - (1 + k^2)^2 c: zero on the resonance curve omega1 = k omega2."""
    b, c = invariants(family, chart)
    return sp.factor(k ** 2 * b ** 2 - (1 + k ** 2) ** 2 * c)
