"""The attitude Hamiltonian in the orbital frame, H = T - omega0 K.e_n + V, in a chart.

Derived, not assumed (conventions in symbols.py).  With R = R3(phi) R1(theta) R3(psi) P_ref and
the Euler angles q = (psi, theta, phi) relative to the orbital frame, which turns at omega0 e_n:

  relative angular velocity, body components:  [w_rel]x = -R' R^T  =>  w_rel = W(q) q'
  absolute angular velocity:                   w = W q' + c(q),  c = R e_n   (units omega0)
  kinetic energy:                              T = (W q' + c)^T I (W q' + c) / 2
  potential (circular orbit, mu/R^3 = omega0^2): V = (3/2) gamma^T I gamma, gamma = R e_r

L = T - V is quadratic in q': L = q'^T M q'/2 + q'.a + T0 - V with M = W^T I W, a = W^T I c,
T0 = c^T I c / 2, so the momenta are p = M q' + a and the Legendre transform gives

  H = (p - a)^T M^-1 (p - a)/2 - T0 + V,   M^-1 = W^-1 I^-1 W^-T.

That this equals T - K.e_n + V (K = I w the angular momentum, K.e_n = K.c in body components)
is checked symbolically in ``hamiltonian`` (the issue's form).  phi is cyclic for A = B:
p_phi = dL/dphi' = (I w)_3 = alpha r0 -> alpha beta; the reduced Hamiltonian of the 2-degree-of-
freedom problem is H with p_phi = alpha beta (Routh's reduction: phi is cyclic, its momentum a
constant of the motion).
"""
from __future__ import annotations

import functools

import sympy as sp

from .symbols import alpha, beta, p_phi, p_psi, p_theta, phi, psi, theta

E_R, E_T, E_N = (sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1]))
INERTIA = sp.diag(1, 1, alpha)          # units A: diag(A, A, C)/A


def R1(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[1, 0, 0], [0, c, s], [0, -s, c]])


def R3(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, s, 0], [-s, c, 0], [0, 0, 1]])


def chart_permutation(ref):
    """P_ref: orbital components -> chart components, the chart's third axis e_ref."""
    return {"n": sp.eye(3),
            "r": sp.Matrix([[0, 1, 0], [0, 0, 1], [1, 0, 0]]),     # chart axes (e_t, e_n, e_r)
            "t": sp.Matrix([[0, 0, 1], [1, 0, 0], [0, 1, 0]])}[ref]  # chart axes (e_n, e_r, e_t)


def attitude_matrix(ref, q=(psi, theta, phi)):
    """R (body components = R orbital components) in chart ``ref``."""
    ps, th, ph = q
    return R3(ph) * R1(th) * R3(ps) * chart_permutation(ref)


def symmetry_axis(ref, ps=psi, th=theta):
    """s = body z-axis in orbital components (the third row of R; independent of phi)."""
    return attitude_matrix(ref, (ps, th, 0)).row(2).T


def _kinematics(ref):
    """W(q) with w_rel = W q' (body components): the composition of the elementary rotations,
    w_rel = phi' e3 + R3(phi) theta' e1 + R3(phi) R1(theta) psi' e3 (each rate about its own axis,
    carried to the body frame by the rotations that follow it).  Checked against
    [w]x = -R' R^T at seeded points (``_check_kinematics``)."""
    e1, e3 = sp.Matrix([1, 0, 0]), sp.Matrix([0, 0, 1])
    col_psi = R3(phi) * R1(theta) * e3
    col_theta = R3(phi) * e1
    col_phi = e3
    return sp.Matrix.hstack(col_psi, col_theta, col_phi)


def _check_kinematics(ref, W):
    """[w]x = -R' R^T with w = W q' at seeded points (30 digits)."""
    t = sp.Symbol("t", real=True)
    fs = [sp.Function(n)(t) for n in ("psi_t", "theta_t", "phi_t")]
    R = attitude_matrix(ref, fs)
    Wx = -R.diff(t) * R.T
    w = sp.Matrix([Wx[2, 1], Wx[0, 2], Wx[1, 0]])
    rates = sp.symbols("dpsi dtheta dphi", real=True)
    w = w.xreplace({f.diff(t): r for f, r in zip(fs, rates)}).xreplace(dict(zip(fs, (psi, theta, phi))))
    diff = w - W * sp.Matrix(rates)
    if not all(_numerically_equal(d, sp.S.Zero, (psi, theta, phi) + rates) for d in diff):
        raise AssertionError(f"chart {ref}: the angular velocity of the Euler angles is wrong")


def _numerically_equal(a, b, symbols, n=3, seed=1):
    """a == b at n seeded points (30 digits): the check of an identity too large for simplify."""
    import random
    import mpmath
    rng = random.Random(seed)
    symbols = list(symbols)
    fa, fb = (sp.lambdify(symbols, sp.sympify(x), modules="mpmath") for x in (a, b))
    with mpmath.workdps(30):
        for _ in range(n):
            pt = [mpmath.mpf(rng.randint(1, 999)) / 1000 * (2 if s != alpha else 1) for s in symbols]
            va, vb = fa(*pt), fb(*pt)
            if abs(va - vb) > mpmath.mpf(10) ** -25 * max(1, abs(va)):
                return False
    return True


def _legendre(W, R, simplify=True):
    """H = (p - a)^T M^-1 (p - a)/2 - T0 + V for the kinematics W and attitude R (module docstring);
    ``simplify=False`` for a form that is only evaluated numerically."""
    c, gamma, I = R * E_N, R * E_R, INERTIA
    Winv = W.inv().applyfunc(lambda x: sp.trigsimp(sp.cancel(x))) if simplify else W.inv()
    M_inv = Winv * I.inv() * Winv.T
    a = W.T * I * c
    p = sp.Matrix([p_psi, p_theta, p_phi])
    T0 = (c.T * I * c)[0] / 2
    V = sp.Rational(3, 2) * (gamma.T * I * gamma)[0]
    H = ((p - a).T * M_inv * (p - a))[0] / 2 - T0 + V
    w = W * M_inv * (p - a) + c                      # the absolute angular velocity
    return H, w, V, c


@functools.lru_cache(maxsize=None)
def hamiltonian(ref):
    """H(psi, theta, p_psi, p_theta, p_phi) = T - K.e_n + V in chart ``ref`` (nondimensional; phi,
    cyclic, does not appear)."""
    W = _kinematics(ref)
    _check_kinematics(ref, W)
    syms = (psi, theta, phi, p_psi, p_theta, p_phi, alpha)
    H_full, w, V, c = _legendre(W, attitude_matrix(ref), simplify=False)
    # phi is cyclic (A = B): H at any phi equals H at phi = 0 (checked), built and simplified there
    W0, R0 = W.xreplace({phi: 0}), attitude_matrix(ref).xreplace({phi: 0})
    H0, _, _, _ = _legendre(W0, R0)
    if not _numerically_equal(H_full, H0, syms):
        raise AssertionError(f"chart {ref}: phi is not cyclic for A = B")
    H = sp.trigsimp(sp.expand(H0))
    # checks: the form T - K.e_n + V; p_phi is the angular momentum about the symmetry axis
    K = INERTIA * w
    alt = (w.T * INERTIA * w)[0] / 2 - (K.T * c)[0] + V
    if not _numerically_equal(alt, H, syms):
        raise AssertionError(f"chart {ref}: the Legendre transform is not T - K.e_n + V")
    if not _numerically_equal(K[2], p_phi, syms):
        raise AssertionError(f"chart {ref}: p_phi is not the angular momentum about the symmetry axis")
    return H


@functools.lru_cache(maxsize=None)
def reduced_hamiltonian(ref):
    """H of the 2-degree-of-freedom problem in (psi, p_psi, theta, p_theta): p_phi = alpha beta."""
    return hamiltonian(ref).xreplace({p_phi: alpha * beta})


def spin_component(ref):
    """r0 = w . s in terms of the chart variables: p_phi / alpha (checked in ``hamiltonian``)."""
    return p_phi / alpha
