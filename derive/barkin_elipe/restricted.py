"""Restricted problem (circular Keplerian orbit), Sections 3 and 4.

The orbit is rho = a, theta = n t; the attitude has one degree of freedom (psi, P_psi) with
  H = P_psi^2/(2I) - n P_psi - U_k(psi),    U_k = (G m0 m/a)(R/a)^k Theta_k(psi)
for the k-th harmonics alone (k = 3: Eq. 5; k = 4: Eq. 9 up to the constant C_{4,0} term).
(The -n P_psi term is the transformation to the rotating frame: psi = nu - theta.)
Conditions (7): dH/dP = 0 (P = I n), dH/dpsi = 0 (dU/dpsi = 0) and
H_PP H_psipsi - H_Ppsi^2 = -U''(psi)/I > 0, i.e. U''(psi) < 0.

Normalised functions (positive factors removed; the paper's E3 and E4 of Section 5):
  E3 = dU_3/dpsi / (3 G m0 m R^3/(2 a^4)),   E4 = dU_4/dpsi / (15 G m0 m R^4/a^5);
stationary iff E = 0, stable (Hessian positive definite) iff margin = -dE/dpsi > 0.
"""
import functools

import sympy as sp

from . import harmonics
from .symbols import C, G, I, P_psi, R, S, a, m, m0, n, psi

NORMALISATION = {3: sp.Rational(3, 2) * G * m0 * m * R ** 3 / a ** 4,
                 4: 15 * G * m0 * m * R ** 4 / a ** 5}

Phi, phi_, alpha = sp.symbols("Phi phi alpha", real=True)
phi1, phi3, K1, K3 = sp.symbols("phi_1 phi_3 K_1 K_3", real=True)
cpar, spar = sp.symbols("c s", real=True)                    # Section 3.1 c, s
cc, ss, cs, sc = sp.symbols("cc ss cs sc", real=True)        # Section 4.1


def potential(k):
    """U_k(psi) on the circular orbit rho = a."""
    return G * m0 * m / a * (R / a) ** k * harmonics.theta(k)


def hamiltonian(k, drop_constant=False):
    U = potential(k)
    if drop_constant:
        U = U - U.subs(psi, 0).subs({C(k, j): 0 for j in range(1, k + 1)})  # the psi-free term
    return P_psi ** 2 / (2 * I) - n * P_psi - sp.expand(U)


def equations_of_motion(k):
    """(dpsi/dt, dP_psi/dt) = (dH/dP, -dH/dpsi)."""
    H = hamiltonian(k)
    return sp.diff(H, P_psi), sp.expand(-sp.diff(H, psi))


def conditions(k):
    """(7): [dH/dP, dH/dpsi, H_PP H_psipsi - H_Ppsi^2]."""
    H = hamiltonian(k)
    return [sp.diff(H, P_psi), sp.diff(H, psi),
            sp.expand(sp.diff(H, P_psi, 2) * sp.diff(H, psi, 2) - sp.diff(H, P_psi, psi) ** 2)]


def existence_stability(k):
    """(E_k(psi), -dE_k/dpsi): stationary iff E_k = 0; (7) holds iff the margin is > 0."""
    E = sp.expand(sp.diff(potential(k), psi) / NORMALISATION[k])
    return E, sp.expand(-sp.diff(E, psi))


def hessian_margin_relation(k):
    """The stability condition of (7) for H_k, divided by the positive 1/I * NORMALISATION:
    equals the margin -dE_k/dpsi (so margin > 0 <=> (7))."""
    return sp.expand(conditions(k)[2] * I / NORMALISATION[k])


# ----------------------------------------------------------------- Lagrange tables (3.1, 4.1)

def ratio_substitution(k):
    """Section 3.1: c = C31/(30 C33), s = S31/(30 S33); Section 4.1: cc = C42/(28 C44),
    ss = S42/(28 S44), cs = C42/(28 S44), sc = S42/(28 C44)."""
    if k == 3:
        return {"c": {C(3, 1): 30 * cpar * C(3, 3)}, "s": {S(3, 1): 30 * spar * S(3, 3)}}
    return {"cc": {C(4, 2): 28 * cc * C(4, 4)}, "ss": {S(4, 2): 28 * ss * S(4, 4)},
            "cs": {C(4, 2): 28 * cs * S(4, 4)}, "sc": {S(4, 2): 28 * sc * C(4, 4)}}


def lagrange_row(k, psi_row, existence_ratio, stability_ratio):
    """Existence: the value of ``existence_ratio`` solving E_k(psi_row) = 0; stability: the
    margin at psi_row with the existence value substituted, in terms of ``stability_ratio``."""
    E, M = existence_stability(k)
    subs = ratio_substitution(k)
    ratio_sym = {"c": cpar, "s": spar, "cc": cc, "ss": ss, "cs": cs, "sc": sc}
    e_row = sp.expand(E.subs(psi, psi_row).subs(subs[existence_ratio]))
    sol = sp.solve(e_row, ratio_sym[existence_ratio])
    assert len(sol) == 1, (k, psi_row, sol)
    # the margin, with the existence value imposed, then the stability ratio introduced
    orig = list(subs[existence_ratio].items())[0]
    m_row = sp.expand(M.subs(psi, psi_row).subs(orig[0], orig[1].subs(ratio_sym[existence_ratio], sol[0])))
    m_row = sp.expand(m_row.subs(subs[stability_ratio]))
    return sol[0], m_row


# ----------------------------------------------------------------- reduced forms (8), (12)

def reduced_substitution(k):
    """Sections 3.3 / 4.3: amplitude-phase form of the coefficients and Phi, phi."""
    if k == 3:
        return ({C(3, 1): K1 * sp.cos(phi1), S(3, 1): K1 * sp.sin(phi1),
                 C(3, 3): -K3 * sp.cos(phi3), S(3, 3): -K3 * sp.sin(phi3)},
                {psi: Phi - phi1, phi3: phi_ + 3 * phi1, K3: alpha * K1 / 30}, K1)
    return ({C(4, 2): K1 * sp.cos(phi1), S(4, 2): K1 * sp.sin(phi1),
             C(4, 4): -K3 * sp.cos(phi3), S(4, 4): -K3 * sp.sin(phi3)},
            {psi: (Phi - phi1) / 2, phi3: phi_ + 2 * phi1, K3: alpha * K1 / 28}, K1)


def _reduced_conditions(k):
    """(existence, margin) of (8) (k = 3) / (12) (k = 4), derived by substituting the
    amplitude-phase form into E_k and -dE_k/dpsi and collecting (positive factor K1 removed;
    for k = 4 the margin is divided by the positive d(Phi)/d(psi) = 2 as well)."""
    E, M = existence_stability(k)
    amp, angles, scale = reduced_substitution(k)
    out = []
    for expr, extra in ((E, 1), (M, 1 if k == 3 else 2)):
        e = expr.subs(amp).subs(angles) / scale / extra
        # the result cannot depend on phi_1 (Phi, phi absorb it): collect at phi_1 = 0 in the
        # basis of (8)/(12), then prove the independence (and the collection) symbolically
        e0 = _collect_reduced(sp.expand(e.subs(phi1, 0)), k)
        assert _trig_identically_zero(e - e0, (Phi, phi_, phi1)), (k, e, e0)
        out.append(e0)
    return tuple(out)


#: cached (SymPy work); a plain function under the cache, so that mutation testing reaches its body
reduced_conditions = functools.lru_cache(maxsize=None)(_reduced_conditions)


def _trig_identically_zero(e, angles):
    """True iff e, a polynomial in sin and cos of ``angles`` (and their integer multiples),
    vanishes identically: after expand_trig, the remainder modulo {s^2 + c^2 - 1} per angle
    (a Groebner basis: coprime leading monomials, so the remainder is unique) is zero."""
    e = sp.expand(sp.expand_trig(sp.expand(e)))
    rep, gens, basis = {}, [], []
    for i, ang in enumerate(angles):
        s_, c_ = sp.Dummy(f"s{i}"), sp.Dummy(f"c{i}")
        rep.update({sp.sin(ang): s_, sp.cos(ang): c_})
        gens += [s_, c_]
        basis.append(s_ ** 2 + c_ ** 2 - 1)
    _, r = sp.reduced(e.xreplace(rep), basis, *gens)
    return sp.expand(r) == 0


def _trig_normal_form(e):
    """Polynomial in sin/cos of Phi and phi with cos^2 reduced to 1 - sin^2 (a unique form)."""
    sP, cP, sf, cf = sp.symbols("sP cP sf cf")
    e = sp.expand(sp.expand_trig(sp.expand(e)))
    e = e.subs({sp.sin(Phi): sP, sp.cos(Phi): cP, sp.sin(phi_): sf, sp.cos(phi_): cf})
    poly = sp.Poly(e, sP, cP, sf, cf)
    out = 0
    for (a1, b1, a2, b2), coef in poly.terms():
        term = coef * sP ** a1 * sf ** a2
        term *= (1 - sP ** 2) ** (b1 // 2) * cP ** (b1 % 2) * (1 - sf ** 2) ** (b2 // 2) * cf ** (b2 % 2)
        out += term
    return sp.Poly(sp.expand(out), sP, cP, sf, cf)


def _collect_reduced(e, k):
    """Rewrite a trig polynomial in Phi, phi as q0 sin Phi + q1 cos Phi + q2 sin(k'Phi + phi)
    + q3 cos(k'Phi + phi) (k' = 3 or 2) when it is one (coefficients solved exactly)."""
    kp = 3 if k == 3 else 2
    basis = [sp.sin(Phi), sp.cos(Phi), sp.sin(kp * Phi + phi_), sp.cos(kp * Phi + phi_)]
    qs = sp.symbols("q0:4")
    diff = _trig_normal_form(sum(q * b for q, b in zip(qs, basis)) - e)
    sol = sp.solve(diff.coeffs(), qs, dict=True)
    if not sol:
        return e
    return sum(sol[0].get(q, q) * b for q, b in zip(qs, basis))


def fourier_coefficients(E, kmax):
    """[(name, value)] of E(psi) = sum a_k cos k psi + b_k sin k psi (k present in E)."""
    E = sp.expand(E)
    out = []
    for k in range(1, kmax + 1):
        a_k, b_k = E.coeff(sp.cos(k * psi)), E.coeff(sp.sin(k * psi))
        if a_k != 0 or b_k != 0:
            out += [(f"a{k}", a_k), (f"b{k}", b_k)]
    return out


# ----------------------------------------------------------------- bifurcation (Sec. 5, 5.2)

def bifurcation_relation(k):
    """Eliminate alpha between existence = 0 and d(existence)/dPhi = 0 (the Jacobian of
    Section 5 vanishes): returns the expression that must vanish, times cos Phi cos(k'Phi+phi)."""
    E, _ = reduced_conditions(k)
    kp = 3 if k == 3 else 2
    dE = sp.diff(E, Phi)
    al = sp.solve(E, alpha)[0]
    rel = sp.simplify(dE.subs(alpha, al) * sp.sin(kp * Phi + phi_))
    return sp.simplify(rel / (sp.cos(Phi) * sp.cos(kp * Phi + phi_)))
