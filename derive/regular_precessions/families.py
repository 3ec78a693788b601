"""The three families of regular precessions: equilibria of the reduced Hamiltonian.

In chart "r" (model.py) the symmetry axis is s = (cos theta, sin psi sin theta, -sin theta cos psi)
(orbital components (e_r, e_t, e_n)); at dH/dp = 0 (p_psi = (alpha beta + sin theta cos psi) cos theta,
p_theta = sin psi) the remaining conditions factor (``stationarity``):

  dH/dpsi   = -(alpha beta + sin theta cos psi) sin psi sin theta = 0
  dH/dtheta = cos theta (alpha beta cos psi + sin theta (cos^2 psi + 3 - 3 alpha)) = 0

whose solutions away from the chart's singularity (sin theta != 0) and for alpha != 1 are
  * cylindrical:   cos theta = 0, sin psi = 0:  s = -+e_n; every (alpha, beta);
  * conical:       cos theta = 0, cos psi = -alpha beta:  s = (0, sin theta0, cos theta0),
                   cos theta0 = alpha beta (s perpendicular to e_r), for |alpha beta| < 1;
  * hyperboloidal: sin psi = 0, sin theta (4 - 3 alpha) = alpha beta (psi = pi):
                   s = (sin theta0, 0, cos theta0), cos theta0 = alpha beta / (4 - 3 alpha)
                   (s perpendicular to e_t), for |alpha beta| < |4 - 3 alpha|.
(The fourth branch alpha beta + sin theta cos psi = 0 with cos theta != 0 requires alpha = 1: a
dynamically spherical body, for which V is constant.)  theta0 is the precession angle between
s and e_n; the conical and hyperboloidal families are parametrised by (alpha, theta0), beta
following from their relation; the cylindrical one by (alpha, beta), s = +e_n.
"""
from __future__ import annotations

import dataclasses
import functools

import sympy as sp

from . import model
from .symbols import alpha, beta, c0, p_psi, p_theta, psi, s0, theta

FAMILIES = ("cylindrical", "conical", "hyperboloidal")


@dataclasses.dataclass(frozen=True)
class Equilibrium:
    """One family's equilibrium in a chart: the values of cos, sin of psi and theta, the momenta,
    and beta as a function of the family's parameters (``params``)."""
    family: str
    chart: str
    params: tuple            # (alpha, beta) or (alpha, c0, s0) with c0 = cos theta0, s0 = sin theta0
    trig: dict               # {sin(psi): .., cos(psi): .., sin(theta): .., cos(theta): ..}
    momenta: dict            # {p_psi: .., p_theta: ..}
    beta: sp.Expr            # beta in terms of params
    axis: tuple              # s in orbital components


def beta_of(family):
    """beta in terms of the family's parameters (symbols.py): the existence relation."""
    return {"cylindrical": beta, "conical": c0 / alpha, "hyperboloidal": (4 - 3 * alpha) * c0 / alpha}[family]


#: (psi, theta) of each family in each regular chart, as (cos psi, sin psi, cos theta, sin theta)
_ANGLES = {
    ("cylindrical", "r"): (-1, 0, 0, 1),          # psi = pi, theta = pi/2: s = +e_n
    ("conical", "r"): (-c0, s0, 0, 1),            # theta = pi/2, cos psi = -cos theta0
    ("hyperboloidal", "r"): (-1, 0, s0, c0),      # psi = pi, sin theta = cos theta0
    ("cylindrical", "t"): (0, 1, 0, 1),           # psi = pi/2, theta = pi/2
    ("conical", "t"): (0, 1, s0, c0),             # psi = pi/2, cos theta = sin theta0
    ("hyperboloidal", "t"): (-s0, c0, 0, 1),      # theta = pi/2, cos psi = -sin theta0
}


def _reduce(expr):
    """Canonical form modulo s0^2 + c0^2 = 1 (s0 kept to the first power)."""
    expr = sp.expand(expr)
    if not expr.has(s0):
        return sp.factor(expr) if expr != 0 else expr
    P = sp.Poly(expr, s0)
    out = 0
    for (k,), c in P.terms():
        out += c * (1 - c0 ** 2) ** (k // 2) * s0 ** (k % 2)
    return sp.expand(out)


@functools.lru_cache(maxsize=None)
def equilibrium(family, chart="r"):
    """The family's equilibrium in ``chart`` ("r" or "t"), with the stationarity of the reduced
    Hamiltonian checked there (every first derivative zero)."""
    cp, sp_, ct, st = _ANGLES[(family, chart)]
    trig = {sp.cos(psi): sp.sympify(cp), sp.sin(psi): sp.sympify(sp_), sp.cos(theta): sp.sympify(ct),
            sp.sin(theta): sp.sympify(st)}
    b = beta_of(family)
    H = _sincos(model.reduced_hamiltonian(chart)).xreplace({beta: b})
    dHdp = [_at(sp.diff(H, v), trig) for v in (p_psi, p_theta)]
    mom = sp.solve(dHdp, [p_psi, p_theta], dict=True)[0]
    mom = {k: _reduce(v) for k, v in mom.items()}
    for v in (psi, theta):
        g = _reduce(_at(sp.diff(H, v), trig).xreplace(mom))
        if g != 0:
            raise AssertionError(f"{family} in chart {chart}: dH/d{v} = {g} at the equilibrium")
    axis = tuple(_reduce(_at(x, trig)) for x in model.symmetry_axis(chart))
    params = (alpha, beta) if family == "cylindrical" else (alpha, c0, s0)
    return Equilibrium(family, chart, params, trig, mom, b, axis)


def _sincos(expr):
    """tan -> sin/cos (the chart Hamiltonians are written with both)."""
    return expr.replace(sp.tan, lambda x: sp.sin(x) / sp.cos(x))


def _at(expr, trig):
    return expr.xreplace(trig)


def stationarity(chart="r"):
    """(dH/dpsi, dH/dtheta) on dH/dp = 0, factored: the equations of the module docstring."""
    H = _sincos(model.reduced_hamiltonian(chart))
    mom = sp.solve([sp.diff(H, p_psi), sp.diff(H, p_theta)], [p_psi, p_theta], dict=True)[0]
    return tuple(sp.factor(sp.trigsimp(sp.diff(H, v).xreplace(mom))) for v in (psi, theta))
