"""Unrestricted problem, Section 5: Hamiltonian (4), equilibrium equations (13)-(15), the
eps-series of the stationary solution to any order N, stability (20)-(23).

Nondimensional variables (15): p = P_psi/(I n), r = rho/a, c = I/(m R^2), eps = R/a,
beta = c m/mu, P_omega = mu n a^2, and G m0 m = mu n^2 a^3 (exact: n^2 = G(m0+m)/a^3 and mu
is the reduced mass).  With U = (G m0 m/rho) [1 + sum_n (R/rho)^n Theta_n(psi)] (harmonics.py):

  f = (dH/dP_psi)/n                              = p - 1/r^2 + eps^2 beta p/r^2
  g = (dH/drho)/(mu n^2 a r), on f = 0            = -p^2 + 1/r^3 + sum_n (n+1) eps^n Theta_n/r^(n+3)
  h = -(dH/dpsi)/(3 G m0 m R^3/(2 rho^4))         = (2/3) sum_n (eps/r)^(n-3) Theta_n'(psi)

(f = 0 gives P_psi - P_omega = -mu rho^2 P_psi/I exactly, which turns the centrifugal term of
dH/drho into -mu rho P_psi^2/I^2: that is how the paper's g0 = -p^2 + 1/r^3 arises.)

Series.  The functions of psi enter only through their derivatives at psi_0:
  e_n^(j) = d^j/dpsi^j (2/3) Theta_n'(psi) |psi0   (h-functions; e_3 = h_0 = E_3, e_4 = 10 E_4,
  d_n^(j) = (n+1) d^j Theta_n/dpsi^j |psi0         e_5 = 10 E_5, e_6 = 140 E_6; d_3 = 6 D_3)
Order k of (f, g, h) is linear in (p_k, r_k, psi_k) with the zero-order Jacobian
  [[1, 2, 0], [-2, -3, 0], [0, 0, e_3']]  (det = e_3' = d h_0/d psi_0, the condition of Sec. 5),
so every order is one 2x2 solve and one division by e_3'.
"""
import functools

import sympy as sp

from . import harmonics, tps
from .symbols import D, E, p_k, psi_k, r_k
from .symbols import G, I, P_omega, P_psi, P_rho, R, a, beta, eps, m, m0, mu, n, p, psi, r, rho


def kinetic_energy(theta, nu):
    """T of the planar problem from the motion of the two bodies, and the velocity symbols.

    Planet (point mass m0) at r0 and satellite (mass m, moment I about the orbit normal) at r1,
    barycentre at rest: r0 = -m/(m0 + m) x, r1 = m0/(m0 + m) x with the relative position
    x = rho (cos theta, sin theta); the satellite turns by the angle nu.  T = m0/2 |r0'|^2 +
    m/2 |r1'|^2 + I/2 nu'^2 = mu/2 |x'|^2 + I/2 nu'^2, mu = m m0/(m + m0) (checked below, not
    assumed).  Returns (T in the velocity symbols rhodot, thetadot, nudot; those symbols)."""
    t = sp.Symbol("t", real=True)
    rho_t, th_t, nu_t = (sp.Function(nm)(t) for nm in ("rho_t", "theta_t", "nu_t"))
    x = sp.Matrix([rho_t * sp.cos(th_t), rho_t * sp.sin(th_t)])
    r0, r1 = -m / (m0 + m) * x, m0 / (m0 + m) * x
    T = (m0 * r0.diff(t).dot(r0.diff(t)) + m * r1.diff(t).dot(r1.diff(t)) + I * nu_t.diff(t) ** 2) / 2
    rd, td, nd = sp.symbols("rhodot thetadot nudot", real=True)
    T = T.subs({rho_t.diff(t): rd, th_t.diff(t): td, nu_t.diff(t): nd}).subs({rho_t: rho, th_t: theta, nu_t: nu})
    T = sp.simplify(sp.trigsimp(sp.expand(T)).subs(m * m0 / (m + m0), mu))
    reduced = sp.simplify(T - (mu / 2 * (rd ** 2 + rho ** 2 * td ** 2) + I / 2 * nd ** 2)).subs(mu, m * m0 / (m + m0))
    if sp.simplify(reduced) != 0:
        raise AssertionError(f"two-body kinetic energy is not mu/2 |x'|^2 + I/2 nu'^2: {reduced}")
    return mu / 2 * (rd ** 2 + rho ** 2 * td ** 2) + I / 2 * nd ** 2, (rd, td, nd)


def hamiltonian(n_max, W=None):
    """Eq. (4) with U from harmonics (3..n_max), plus an undetermined remainder W(rho, psi)."""
    U = harmonics.force_function(n_max)
    if W is not None:
        U = U + W
    return (P_rho ** 2 + (P_psi - P_omega) ** 2 / rho ** 2) / (2 * mu) + P_psi ** 2 / (2 * I) - U


def equilibrium_equations(n_max, W=None):
    """(13): [dH/dP_rho, dH/dP_psi, dH/drho, dH/dpsi]."""
    H = hamiltonian(n_max, W)
    return [sp.diff(H, v) for v in (P_rho, P_psi, rho, psi)]


# ------------------------------------------------------------------ nondimensional (15)

def nondimensionalise(expr):
    """Substitute (15): P_psi = I n p, P_omega = mu n a^2, rho = a r, R = eps a, then
    I = c m R^2 = beta mu eps^2 a^2 (in this order)."""
    expr = expr.subs({P_psi: I * n * p, P_omega: mu * n * a ** 2, rho: a * r, R: eps * a})
    return expr.subs(I, beta * mu * eps ** 2 * a ** 2)


def fgh(n_max):
    """(f, g, h) of (15), derived from (13) with the harmonics 3..n_max (no remainder)."""
    _, dHdP, dHdrho, dHdpsi = equilibrium_equations(n_max)
    Gm0m = mu * n ** 2 * a ** 3
    f = sp.expand(nondimensionalise(dHdP / n))
    # on f = 0: P_psi - P_omega = -mu rho^2 P_psi / I (solved here, not assumed)
    dP = sp.solve(sp.Eq(dHdP, 0), P_omega)[0] - P_psi           # P_omega - P_psi
    g_dim = dHdrho.subs(P_omega, P_psi + dP)
    g = sp.expand(nondimensionalise((g_dim / (mu * n ** 2 * rho)).subs(G, Gm0m / (m0 * m))))
    h = sp.expand(nondimensionalise(-dHdpsi / (3 * G * m0 * m * R ** 3 / (2 * rho ** 4))))
    return f, g, h


def fgh_by_order(n_max):
    """{name: [coefficient of eps^k]} of f, g, h in powers of eps (15)."""
    f, g, h = fgh(n_max)
    top = n_max + 1
    return {"f": tps.coefficient_list(f, eps, top), "g": tps.coefficient_list(g, eps, top),
            "h": tps.coefficient_list(h, eps, n_max - 3)}


# ------------------------------------------------------------------ the eps-series

def e_sym(nn, j):
    """e_n^(j): j-th psi-derivative at psi_0 of the degree-n h-function (2/3) Theta_n'."""
    return sp.Symbol(f"e{nn}_{j}", real=True)


def d_sym(nn, j):
    """d_n^(j): j-th psi-derivative at psi_0 of the degree-n g-function (n+1) Theta_n."""
    return sp.Symbol(f"d{nn}_{j}", real=True)


def harmonic_values(nn, jmax):
    """{e_n^(j), d_n^(j)} -> expressions in psi (to be evaluated at psi_0)."""
    th = harmonics.theta(nn)
    out = {}
    for j in range(jmax + 1):
        out[e_sym(nn, j)] = sp.Rational(2, 3) * sp.diff(th, psi, j + 1)
        out[d_sym(nn, j)] = (nn + 1) * sp.diff(th, psi, j)
    return out


def expanded_system(N, base=(1, 1), known=None):
    """(f, g, h) as eps-series to order N, with p = p0 + sum p_k eps^k etc. substituted.
    base = (p0, r0); unknowns are the symbols p_k, r_k, psi_k (or their values in ``known``)."""
    known = known or {}
    p0, r0 = base
    dp = [sp.Integer(0)] + [known.get(p_k(k), p_k(k)) for k in range(1, N + 1)]
    dr = [sp.Integer(0)] + [known.get(r_k(k), r_k(k)) for k in range(1, N + 1)]
    dpsi = [sp.Integer(0)] + [known.get(psi_k(k), psi_k(k)) for k in range(1, N + 1)]
    P = tps.add(tps.const(p0, N), dp)
    inv_r = {j: tps.power(r0, dr, -j) for j in range(2, N + 4)}
    # f = p - 1/r^2 + eps^2 beta p / r^2
    f = tps.add(P, tps.scale(inv_r[2], -1), tps.shift(tps.scale(tps.mul(P, inv_r[2]), beta), 2))
    # g = -p^2 + 1/r^3 + sum_{n=3}^{N} eps^n d_n(psi) / r^(n+3)
    g = tps.add(tps.scale(tps.mul(P, P), -1), inv_r[3])
    for nn in range(3, N + 1):
        dn = tps.compose([d_sym(nn, j) for j in range(N + 1)], dpsi)
        g = tps.add(g, tps.shift(tps.mul(dn, tps.power(r0, dr, -(nn + 3))), nn))
    # h = sum_{n=3}^{N+3} eps^(n-3) e_n(psi) / r^(n-3)
    h = tps.zero(N)
    for nn in range(3, N + 4):
        en = tps.compose([e_sym(nn, j) for j in range(N + 1)], dpsi)
        if nn > 3:
            en = tps.mul(en, tps.power(r0, dr, -(nn - 3)))
        h = tps.add(h, tps.shift(en, nn - 3))
    return f, g, h


@functools.lru_cache(maxsize=None)
def series_solution(N, progress=None):
    """{p_k, r_k, psi_k: expression} for k = 1..N, the stationary solution near
    (p, r, psi) = (1, 1, psi_0) with h_0(psi_0) = e3_0 = 0, in the symbols beta, e_n^(j),
    d_n^(j).  psi_k is returned as (numerator) / e3_1^(2k-1), numerator expanded."""
    sol = {}
    for k in range(1, N + 1):
        if progress:
            progress(f"barkin-elipe: eps-series order {k}/{N}")
        f, g, h = expanded_system(k, known=sol)
        fk, gk, hk = (sp.expand(s[k].subs(e_sym(3, 0), 0)) for s in (f, g, h))
        pk, rk, sk = p_k(k), r_k(k), psi_k(k)
        lin = sp.solve([fk, gk], [pk, rk], dict=True)[0]
        sol[pk], sol[rk] = sp.expand(lin[pk]), sp.expand(lin[rk])
        hk = sp.expand(hk.subs({pk: sol[pk], rk: sol[rk]}))
        a1 = hk.coeff(sk, 1)
        assert sp.expand(a1 - e_sym(3, 1)) == 0, a1      # the zero-order Jacobian
        num = sp.expand(-hk.coeff(sk, 0) * e_sym(3, 1) ** (2 * k - 2))
        sol[sk] = sp.together(num / e_sym(3, 1) ** (2 * k - 1))
        sol[sk] = sp.cancel(sol[sk])
    return sol


def paper_E_substitution():
    """e_n^(j), d_n^(j) -> the paper's E_n, D_3 and their derivatives (definitions after the
    expansion of h: E_3 = h_0, E_4 = r h_1/10, E_5 = r^2 h_2/10, E_6 = r^3 h_3/140,
    D_3 = r^6 g_3/6)."""
    factor = {3: 1, 4: 10, 5: 10, 6: 140}
    sub = {}
    for nn, fct in factor.items():
        for j in range(8):
            sub[e_sym(nn, j)] = fct * E(nn, j)
    for j in range(8):
        sub[d_sym(3, j)] = 6 * D(3, j)
    return sub


def psi1_without_third_harmonics():
    """Section 5.2: third harmonics zero, h/eps = h1 + eps h2 + ...; zero order e4(psi0) = 0,
    first order psi1 (with p1 = r1 = 0 from f, g).  In e-symbols e_n^(j)."""
    f, g, h = expanded_system(2)
    zero3 = {e_sym(3, j): 0 for j in range(4)}
    h1 = sp.expand(h[2].xreplace(zero3))              # eps^2 of h = eps^1 of h/eps
    lin = sp.solve([f[1], g[1]], [p_k(1), r_k(1)], dict=True)[0]
    h1 = sp.expand(h1.subs(lin).subs(e_sym(4, 0), 0))
    return sp.solve(h1, psi_k(1))[0]


# ------------------------------------------------------------------ stability (20)-(22)

def _kinetic_A11():
    """The P_psi-elimination part of A11: T_rr - T_rP^2/T_PP on f = 0, T the kinetic part of
    (4) (U does not depend on P_psi, so H_rP = T_rP and H_PP = T_PP)."""
    T = (P_psi - P_omega) ** 2 / (2 * mu * rho ** 2) + P_psi ** 2 / (2 * I)
    A = sp.diff(T, rho, 2) - sp.diff(T, rho, P_psi) ** 2 / sp.diff(T, P_psi, 2)
    return sp.factor(sp.simplify(A.subs(P_omega, P_psi + mu * rho ** 2 * P_psi / I)))


def stability_quadratic_form(n_max):
    """(A11, A12, A22) of (20)-(21), derived: the Hessian of H (4) in (rho, P_psi, psi)
    (P_rho decouples with 1/mu > 0) is positive definite iff H_PP > 0 and the Schur complement
    with respect to P_psi is, i.e. A11 = H_rr - H_rP^2/H_PP, A12 = H_r psi, A22 = H_psi psi;
    evaluated on f = 0 (P_psi - P_omega = -mu rho^2 P_psi / I)."""
    U = harmonics.force_function(n_max)
    return _kinetic_A11() - sp.diff(U, rho, 2), -sp.diff(U, rho, psi), -sp.diff(U, psi, 2)


def nondimensional_force_function(n_max):
    """u = U/(mu n^2 a^2) = (1/r) [1 + sum_{n=3}^{n_max} (eps/r)^n Theta_n(psi)]."""
    U = harmonics.force_function(n_max)
    return sp.expand(nondimensionalise(U.subs(G, mu * n ** 2 * a ** 3 / (m0 * m)) / (mu * n ** 2 * a ** 2)))


def nondimensional_stability(n_max):
    """(A11/(mu n^2), A12/(mu n^2 a), A22/(mu n^2 a^2)) in (p, r, psi, eps, beta): same signs
    as (A11, A12, A22), so (20) holds for these iff it holds for the dimensional ones.
    With u = U/(mu n^2 a^2) and rho = a r: U_rhorho/(mu n^2) = u_rr, U_rhopsi/(mu n^2 a) = u_rpsi,
    U_psipsi/(mu n^2 a^2) = u_psipsi."""
    kin = sp.factor(sp.simplify(nondimensionalise(_kinetic_A11()) / (mu * n ** 2)))
    u = nondimensional_force_function(n_max)
    return kin - sp.diff(u, r, 2), -sp.diff(u, r, psi), -sp.diff(u, psi, 2)
