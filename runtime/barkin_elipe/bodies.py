"""The paper's coefficients C_{n,k}, S_{n,k} of a body given as point masses (Section 2).

The Poinsot integrals of Section 2 become sums over the masses; each mass contributes the
solid harmonic evaluated by the generated kernel ``point_mass_coefficients`` (derived in
derive/barkin_elipe/harmonics.py:point_mass_harmonics, normalisation delta_k derived from
the addition theorem; paper convention C = (-1)^k C^K, see derive/barkin_elipe/symbols.py):

    C_{n,k} = sum_i (m_i / M) c_{n,k}(xi_i/R, eta_i/R, zeta_i/R),   S likewise,  M = sum_i m_i.

Frame: body axes O-xi, O-eta in the orbit plane, O-zeta normal to it, O the centre of mass.
R: the satellite's mean radius (the unit of eps = R/a).

The paper's assumptions are checked, not assumed (ValueError naming the one that fails):
  * centre of mass at O:                C_{1,0}, C_{1,1}, S_{1,1} = 0;
  * inertia ellipsoid a sphere:         C_{2,k}, S_{2,k} = 0 (k = 0, 1, 2);
  * O-xi-eta a plane of dynamical symmetry (Section 2): C_{n,k}, S_{n,k} = 0 for n - k odd.
"Zero" means at most ``rtol`` times the size bound s_n = sum_i (m_i/M) (r_i/R)^n of degree n
(|c_{n,k}| <= s_n up to the normalisation, which is <= 1 for n <= 7).  Every returned
coefficient that small is set to exactly 0: it is the rounding of an exact zero (a symmetry
of the body), and it changes nothing above that relative level.
"""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from ..validation import InputError, plain

__all__ = ["coefficients_from_point_masses", "ASSUMPTION_RTOL"]

#: Relative size below which a coefficient the paper's assumptions make zero counts as zero.
ASSUMPTION_RTOL = 1e-10


@lru_cache(maxsize=1)
def _be():
    from ..loader import load_python
    return load_python("barkin_elipe")


def _names(degree):
    out = []
    for n in range(degree + 1):
        for k in range(n + 1):
            out.append(("C", n, k))
            if k:
                out.append(("S", n, k))
    return out


def _as_array(name, value, shape_desc):
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be {shape_desc} of numbers") from None
    return arr


def coefficients_from_point_masses(masses, positions, R, *, rtol=ASSUMPTION_RTOL):
    """(C, S, low): the paper's coefficients {(n, k): value} for 3 <= n <= D (D the degree of
    the generated kernel, SERIES_ORDER + 3 or 6 whichever is larger) of a body of point
    masses, ready for ``stationary_solutions``, and ``low`` = {"C_1_0": ..., ...} the degree
    1 and 2 values that the assumptions make zero (as computed, before dropping).

    masses : (n,) positive masses [kg] (any unit: only m_i/M enters)
    positions : (n, 3) positions (xi, eta, zeta) [m] in the body frame (module docstring)
    R : mean radius [m] > 0 (the unit of eps = R/a)
    Raises ValueError naming the input or the assumption of the paper that fails."""
    m = _as_array("masses", masses, "a list")
    pos = _as_array("positions", positions, "a list of [xi, eta, zeta] triples")
    if m.ndim != 1 or m.size == 0:
        raise InputError(f"masses must be a non-empty list of numbers, got shape {m.shape}")
    if pos.shape != (m.size, 3):
        raise InputError(f"positions must be {m.size} triples [xi, eta, zeta] (one per mass), "
                         f"got shape {pos.shape}")
    bad = np.flatnonzero(~np.isfinite(m) | ~(m > 0))
    if bad.size:
        raise InputError(f"masses[{bad[0]}] must be finite and positive, got {plain(m[bad[0]])}")
    badp = np.argwhere(~np.isfinite(pos))
    if badp.size:
        i, j = badp[0]
        raise InputError(f"positions[{i}][{j}] must be finite, got {plain(pos[i, j])}")
    R = float(R)
    if not (math.isfinite(R) and R > 0):
        raise InputError(f"R must be finite and positive, got {plain(R)}")
    x = pos / R
    w = m / m.sum()
    values = _be().point_mass_coefficients(x[:, 0], x[:, 1], x[:, 2])
    degree = math.isqrt(len(values)) - 1
    names = _names(degree)
    assert len(names) == len(values), "point_mass_coefficients: unexpected output count"
    coef = {nm: float(np.dot(w, np.asarray(v, dtype=float))) for nm, v in zip(names, values)}
    r = np.sqrt(np.sum(x * x, axis=1))
    size = [float(np.dot(w, r ** n)) for n in range(degree + 1)]

    def label(key):
        return f"{key[0]}_{key[1]}_{key[2]}"

    def small(key):
        return abs(coef[key]) <= rtol * size[key[1]]

    def fail(keys, what):
        listed = ", ".join(f"{label(k)} = {coef[k]:.6g}" for k in keys if not small(k))
        raise InputError(f"the body does not satisfy the paper's assumption: {what} ({listed}; "
                         f"zero means <= {rtol:g} x the degree's size bound)")

    first = [k for k in names if k[1] == 1]
    second = [k for k in names if k[1] == 2]
    if not all(small(k) for k in first):
        fail(first, "centre of mass at the origin O of the body frame")
    if not all(small(k) for k in second):
        fail(second, "inertia ellipsoid a sphere (A = B = C, zero products of inertia)")
    odd = [k for k in names if k[1] >= 3 and (k[1] - k[2]) % 2 == 1]
    if not all(small(k) for k in odd):
        fail(odd, "O-xi-eta a plane of dynamical symmetry (coefficients with n - k odd vanish)")
    C, S = {}, {}
    for key in names:
        kind, n, k = key
        if n < 3 or (n - k) % 2 == 1:
            continue
        (C if kind == "C" else S)[(n, k)] = 0.0 if small(key) else coef[key]
    low = {label(k): coef[k] for k in first + second}
    return C, S, low
