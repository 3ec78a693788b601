"""The stability pipeline of Sections 3-6: point -> Taylor coefficients -> normal form -> verdict.

Taylor coefficients of F in w = (l2, L2, l3, L3) about a point come from the generated
derivative kernels (``hessian``, ``derivatives3``, ``derivatives4``, and ``derivatives5..`` when
the build has them: ``make derive DM_TAYLOR_ORDER=N``), exactly, without finite differences:
    coefficient of dl2^a1 dL2^b1 dl3^a2 dL3^b2 = (derivative) / (a1! b1! a2! b2!).
They are made nondimensional before normalising: with P0 = I n (I = max(A, B, C), n the mean
motion), the canonical scaling (q, p) -> (q, p/P0) with H -> H / (P0 n) keeps the equations
and makes the frequencies come out in units of n (reported back in rad/s).  The verdict is
runtime.normal_form.kovalev_savchenko (the general normaliser).

An equilibrium of the stated model does not exist for L2 > 0 (registry entry
dm:sec7-equilibria); ``analyse_point`` therefore requires, by default, that the point be an
equilibrium (scaled residual below ``EQUILIBRIUM_TOL``) and raises ValueError otherwise.  With
``require_equilibrium=False`` it analyses the Taylor expansion with the linear terms dropped:
the quadratic and higher terms the paper's Steps II-IV use at its printed points.
"""
from __future__ import annotations

import dataclasses
import math
from functools import lru_cache

import numpy as np

from .. import normal_form as nf
from ..normal_form import kovalev_savchenko
from ..validation import InputError
from .equilibria import check_point, equations
from .satellites import Satellite

EQUILIBRIUM_TOL = 1e-8
VARIABLE_ORDER = ("l2", "L2", "l3", "L3")


@lru_cache(maxsize=1)
def _dm():
    from ..loader import load_python
    return load_python("de_moraes")


def _exponents(order):
    """Exponent tuples of degree ``order`` in the packing order of the generated kernels."""
    # derive/de_moraes/kernels.py: lexicographic, descending, over (l2, L2, l3, L3)
    out = [(a1, b1, a2, order - a1 - b1 - a2) for a1 in range(order, -1, -1) for b1 in range(order - a1, -1, -1)
           for a2 in range(order - a1 - b1, -1, -1)]
    return out


def available_order() -> int:
    """The highest Taylor degree the generated module provides (4 in the committed build)."""
    k = 4
    while hasattr(_dm(), f"derivatives{k + 1}"):
        k += 1
    return k


def taylor_coefficients(sat: Satellite, L1, L2, L3, l2, l3, order=4):
    """{(a1, b1, a2, b2): coefficient} of F about the point, nondimensional (module docstring),
    degrees 2..order (order <= available_order())."""
    L1, L2, L3, l2, l3 = check_point(L1, L2, L3, l2, l3)
    top = available_order()
    if not isinstance(order, int) or not 2 <= order <= top:
        raise InputError(f"order must be an integer in 2..{top} (make derive DM_TAYLOR_ORDER=N for more), got {order!r}")
    n = sat.mean_motion
    P0 = max(sat.A, sat.B, sat.C) * n
    args = (L1, L2, L3, sat.l1, l2, l3, *sat.orbit_args())
    taylor = {}
    H = np.array(_dm().hessian(*args), dtype=float).reshape(4, 4)
    for r in range(4):
        for c in range(r, 4):
            e = [0, 0, 0, 0]
            e[r] += 1
            e[c] += 1
            taylor[tuple(e)] = H[r, c] / (math.factorial(e[0]) * math.factorial(e[1]) * math.factorial(e[2]) * math.factorial(e[3]))
    for k in range(3, order + 1):
        vals = np.array(getattr(_dm(), f"derivatives{k}")(*args), dtype=float)
        for e, v in zip(_exponents(k), vals):
            taylor[e] = v / (math.factorial(e[0]) * math.factorial(e[1]) * math.factorial(e[2]) * math.factorial(e[3]))
    return {e: c * P0 ** (e[1] + e[3]) / (P0 * n) for e, c in taylor.items()}


@dataclasses.dataclass(frozen=True)
class PointVerdict:
    """The verdict at one point.  ``residual``: the scaled equilibrium residual there;
    ``linear_eigenvalues`` of J P [rad/s]; ``linearly_stable``: all purely imaginary, decided by
    runtime.normal_form.linear_kind on the invariants of J P (the rule of the Kovalev-Savchenko
    test: "elliptic", or "degenerate" -- a zero or double frequency within its band, still on the
    imaginary axis); ``ks``: the runtime.normal_form.KovalevSavchenko result (nondimensional), with
    ``frequencies`` [rad/s], ``D0`` (nondimensional, units of n^-1 ... see the module docstring)."""
    point: tuple
    residual: float
    linear_eigenvalues: tuple
    linearly_stable: bool
    ks: object
    frequencies: tuple
    stable: object
    reason: str
    taylor_degree: int            # degrees 2..taylor_degree entered; ks.normal_form6 (when the theorem
                                  # is silent) is that of this truncation if taylor_degree < 6


def scaled_residual(sat: Satellite, L1, L2, L3, l2, l3):
    """Largest of |dF/dL_k| / n and |dF/dl_k| / (n^2 I) over w = (l2, L2, l3, L3)."""
    n = sat.mean_motion
    Iref = max(sat.A, sat.B, sat.C)
    L1, L2, L3, l2, l3 = check_point(L1, L2, L3, l2, l3)
    _, _, dl2, dL2, dl3, dL3 = equations(sat, L1, L2, L3, l2, l3)
    return max(abs(dl2) / n, abs(dl3) / n, abs(dL2) / (n * n * Iref), abs(dL3) / (n * n * Iref))


def analyse_point(sat: Satellite, L1, L2, L3, l2, l3, *, order=4, require_equilibrium=True, tol=1e-8):
    """Linear and Kovalev-Savchenko verdict of F about (L1, L2, L3, l2, l3); see the module
    docstring for ``require_equilibrium``."""
    L1, L2, L3, l2, l3 = check_point(L1, L2, L3, l2, l3)
    res = scaled_residual(sat, L1, L2, L3, l2, l3)
    if require_equilibrium and res > EQUILIBRIUM_TOL:
        raise InputError(f"the point is not an equilibrium of (4): scaled residual {res:.3g} > {EQUILIBRIUM_TOL:g} "
                         "(the model has no regular equilibrium, registry entry dm:sec7-equilibria; pass "
                         "require_equilibrium=False to analyse the Taylor expansion without its linear terms)")
    degree = max(order, min(available_order(), 6))      # the order-6 normal form wants degrees 5, 6
    taylor = {e: c for e, c in taylor_coefficients(sat, L1, L2, L3, l2, l3, degree).items() if sum(e) >= 2}
    n = sat.mean_motion
    P = np.zeros((4, 4))
    for e, c in taylor.items():
        if sum(e) == 2:
            idx = [j for j in range(4) for _ in range(e[j])]
            if idx[0] == idx[1]:
                P[idx[0], idx[0]] = 2 * c
            else:
                P[idx[0], idx[1]] = P[idx[1], idx[0]] = c
    eig = np.linalg.eigvals(nf.J @ P) * n
    kind = int(nf.linear_kind(*nf.invariants(P), tol)[0])
    lin_stable = nf.LINEAR_KINDS[kind] != "unstable"
    ks = kovalev_savchenko(taylor, order=min(order, 4), tol=tol)
    freqs = tuple(w * n for w in ks.frequencies) if ks.frequencies is not None else None
    return PointVerdict(point=(L1, L2, L3, l2, l3), residual=res, linear_eigenvalues=tuple(complex(x) for x in eig),
                        linearly_stable=lin_stable, ks=ks, frequencies=freqs, stable=ks.stable, reason=ks.reason,
                        taylor_degree=degree)


def verdicts(sat: Satellite, L1, *, n_starts=200, seed=0):
    """The equilibria of the reduced system at L1 (runtime.de_moraes.equilibria) with their
    verdicts: a list (empty for the stated model, see dm:sec7-equilibria)."""
    from .equilibria import find_equilibria
    return [analyse_point(sat, q.L1, q.L2, q.L3, q.l2, q.l3) for q in find_equilibria(sat, L1, n_starts=n_starts, seed=seed)]
