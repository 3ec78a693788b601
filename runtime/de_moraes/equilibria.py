"""Equilibria of the attitude Hamiltonian F = T_r + F1 on a frozen orbit (Section 5, Step I).

The problem (as the paper describes it, with what it leaves open fixed in
runtime.de_moraes.satellites): the orbit is Keplerian and frozen at the satellite's position
(mean anomaly l, default 0 = perigee; g, h given), l1 is frozen (cyclic for A = B) and its
conjugate L1 is a parameter (the reduced 2-degree-of-freedom system of Section 3).  An
equilibrium is a zero of the right-hand sides of Hamilton's equations (4) in
w = (l2, L2, l3, L3) at that L1:

    dl2/dt = dF/dL2 = 0,   dl3/dt = dF/dL3 = 0,   dL2/dt = -dF/dl2 = 0,   dL3/dt = -dF/dl3 = 0.

Asking also dl1/dt = dF/dL1 = 0 leaves no regular equilibrium for A = B (derive/de_moraes/
tables.py: it needs cos^2 J2 = C/(C - A)); for A != B, dL1/dt = -dF/dl1 does not vanish in
general at the frozen l1: it is reported as ``dL1dt`` (the paper's reduction neglects it).

Method: scipy.optimize.root (MINPACK hybrd) on the equations scaled to order one, from many
starting points (deterministic pseudo-random), in the variables
    L2 = exp(sigma) I n,  L1 = L2 cos J,  L3 = L2 cos I2,  l2,  l3
(I = max(A, B, C), n the mean motion), which keep L2 > 0 and |L1|, |L3| <= L2 by
construction.  Converged points (scaled residual < RESIDUAL_TOL) are reduced mod 2 pi and
deduplicated; points at an Andoyer singularity (sin J2 or sin II2 ~ 0) are rejected.
"""
from __future__ import annotations

import dataclasses
import math
from functools import lru_cache

import numpy as np
from scipy.optimize import root

from .satellites import Satellite
from ..validation import InputError, real_scalar

RESIDUAL_TOL = 1e-10
SINGULAR_TOL = 1e-7          # |cos J2|, |cos II2| > 1 - SINGULAR_TOL: an Andoyer singularity
DEDUP_TOL = 1e-6             # two points closer than this (scaled variables, angles in rad) are one
TWO_PI = 2.0 * math.pi


@lru_cache(maxsize=1)
def _dm():
    from ..loader import load_python
    return load_python("de_moraes")


@dataclasses.dataclass(frozen=True)
class Equilibrium:
    """An equilibrium (Andoyer momenta [kg m^2/s], angles [rad] in [0, 2 pi)) and its residual
    (largest scaled equation); dL1dt is -dF/dl1 there (0 for A = B)."""
    L1: float
    L2: float
    L3: float
    l2: float
    l3: float
    residual: float
    dL1dt: float

    @property
    def J2(self) -> float:
        """J2 = arccos(L1/L2) [rad]."""
        return math.acos(max(-1.0, min(1.0, self.L1 / self.L2)))

    @property
    def II2(self) -> float:
        """II2 = arccos(L3/L2) [rad]."""
        return math.acos(max(-1.0, min(1.0, self.L3 / self.L2)))


def check_point(L1, L2, L3, l2, l3):
    """Validate an Andoyer point; returns floats.  L2 > 0, |L1| < L2, |L3| < L2, all finite."""
    L1, L2, L3 = (real_scalar(n, v) for n, v in (("L1", L1), ("L2", L2), ("L3", L3)))
    l2, l3 = real_scalar("l2", l2), real_scalar("l3", l3)
    if L2 <= 0:
        raise InputError(f"L2 must be positive, got {L2}")
    if abs(L1) >= L2:
        raise InputError(f"|L1| must be < L2 (cos J2 = L1/L2), got L1 = {L1}, L2 = {L2}")
    if abs(L3) >= L2:
        raise InputError(f"|L3| must be < L2 (cos II2 = L3/L2), got L3 = {L3}, L2 = {L2}")
    return L1, L2, L3, l2, l3


def equations(sat: Satellite, L1, L2, L3, l2, l3):
    """The six right-hand sides of (4) (dl1/dt, dL1/dt, dl2/dt, dL2/dt, dl3/dt, dL3/dt) at the point
    (validated by ``check_point``)."""
    L1, L2, L3, l2, l3 = check_point(L1, L2, L3, l2, l3)
    return _rhs(sat, L1, L2, L3, l2, l3)


def _rhs(sat, L1, L2, L3, l2, l3):
    """equations() without the check: the root finder probes points beyond the singularities."""
    return tuple(float(v) for v in _dm().equations_of_motion(L1, L2, L3, sat.l1, l2, l3, *sat.orbit_args()))


def _scales(sat):
    n = sat.mean_motion
    Iref = max(sat.A, sat.B, sat.C)
    return n, Iref


def _residual_reduced(x, sat, n, Iref, L1):
    sigma, I2, l2, l3 = x
    L2 = math.exp(sigma) * Iref * n
    L3 = L2 * math.cos(I2)
    _, _, dl2, dL2, dl3, dL3 = _rhs(sat, L1, L2, L3, l2, l3)
    return [dl2 / n, dl3 / n, dL2 / (n * n * Iref), dL3 / (n * n * Iref)]


def _canonical_angle(x):
    y = math.fmod(x, TWO_PI)
    return y + TWO_PI if y < 0 else y


def _angle_distance(a, b):
    d = abs(a - b) % TWO_PI
    return min(d, TWO_PI - d)


def find_equilibria(sat: Satellite, L1: float, *, n_starts: int = 200, seed: int = 0,
                    sigma_range=(-4.0, 2.0)):
    """All equilibria of the reduced system at this L1 [kg m^2/s] found from ``n_starts``
    starting points, sorted by L2.  Raises ValueError for a non-finite L1 or n_starts < 1."""
    if not isinstance(n_starts, int) or isinstance(n_starts, bool) or n_starts < 1:
        raise InputError(f"n_starts must be a positive integer, got {n_starts!r}")
    try:
        L1 = float(L1)
    except (TypeError, ValueError) as exc:
        raise InputError(f"L1 must be a real number, got {L1!r}") from exc
    if not math.isfinite(L1):
        raise InputError(f"L1 must be finite, got {L1}")
    n, Iref = _scales(sat)
    P0 = Iref * n
    rng = np.random.default_rng(seed)
    found = []
    for _ in range(n_starts):
        sigma = rng.uniform(*sigma_range)
        if abs(L1) >= math.exp(sigma) * P0:                 # start with |L1| < L2
            sigma = math.log(abs(L1) / P0) + abs(rng.normal()) + 0.05
        I2 = rng.uniform(0.05, math.pi - 0.05)
        l2, l3 = rng.uniform(0, TWO_PI, 2)
        with np.errstate(all="ignore"):        # the solver probes points beyond the singularities
            sol = root(_residual_reduced, [sigma, I2, l2, l3], args=(sat, n, Iref, L1), method="hybr")
        x = sol.x
        if not np.all(np.isfinite(x)):
            continue
        with np.errstate(all="ignore"):
            resid = max(abs(v) for v in _residual_reduced(x, sat, n, Iref, L1))
        L2v = math.exp(x[0]) * P0
        L3v, l2v, l3v = L2v * math.cos(x[1]), x[2], x[3]
        if resid >= RESIDUAL_TOL or abs(L1) >= L2v:
            continue
        if abs(L1 / L2v) > 1 - SINGULAR_TOL or abs(L3v / L2v) > 1 - SINGULAR_TOL:
            continue
        cand = (L1, L2v, L3v, _canonical_angle(l2v), _canonical_angle(l3v))
        if any(abs(cand[1] - q.L2) / P0 < DEDUP_TOL and abs(cand[2] - q.L3) / P0 < DEDUP_TOL
               and _angle_distance(cand[3], q.l2) < DEDUP_TOL and _angle_distance(cand[4], q.l3) < DEDUP_TOL
               for q in found):
            continue
        found.append(Equilibrium(*cand, residual=resid, dL1dt=equations(sat, *cand)[1]))
    return sorted(found, key=lambda q: (q.L2, q.L3, q.l2, q.l3))
