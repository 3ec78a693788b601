"""PRINTED formulas of Barkin & Elipe (1994), transcribed literally from the OCR text
``/work/shared/seeds/barkin_elipe_1994.txt``.

A transcription, not a derivation: each function types what is printed, without simplifying
or correcting it.  Where the OCR text itself is damaged, the reading used is marked
``# OCR repair:`` where it is made and listed in REPAIRS; where the print is legible but looks
wrong it is kept and marked ``# NOTE:`` (the comparison with the derivation decides).

Symbols: derive.barkin_elipe.symbols (C(n,k), S(n,k) are the paper's coefficients).  Derivatives
of the paper's E_n, D_n with respect to psi_0 are the symbols E(n, j), D(n, j) of
derive.barkin_elipe.unrestricted (E3_d1 = dE_3/dpsi_0, ...).
"""
import sympy as sp

from derive.barkin_elipe.symbols import (C, G, I, P_omega, P_psi, P_rho, R, S, a, beta,
                                         m, m0, mu, n, p, psi, r, rho)

cos, sin, sqrt, Rat = sp.cos, sp.sin, sp.sqrt, sp.Rational

REPAIRS = [
    {"eq": "be:eq6", "literal": r"\Big[(C_{3,1}\sin\psi + S_{3,1}\cos\psi - 30(S_{3,3}\cos 3\psi + C_{3,3}\sin 3\psi) \Big]",
     "used": "[(C31 sin psi + S31 cos psi) - 30 (S33 cos 3psi + C33 sin 3psi)]",
     "reason": "unbalanced parenthesis in the OCR; the only reading with balanced brackets"},
    {"eq": "be:eq14", "literal": r"-\frac{P_{\psi} - P_{\psi}}{\mu \rho^2}",
     "used": "-(P_omega - P_psi)/(mu rho^2)",
     "reason": "OCR turned omega into psi (P_psi - P_psi = 0); the next line prints (P_omega - P_psi)^2"},
    {"eq": "be:eq14", "literal": r"- \frac{-105}{2}(C_{5,3}\cos 3\psi - S_{5,3}\sin 3\psi)",
     "used": "- 105/2 (C53 cos 3psi - S53 sin 3psi)",
     "reason": "doubled minus sign; (2) prints -105/2 for the same term"},
    {"eq": "be:eq15", "literal": r"h_2 = \frac{10}{r^2}[-\frac18(..) + \frac{21}{2}(..)] - 315(C_{5,5}..)",
     "used": "h2 = 10/r^2 [ -1/8 (..) + 21/2 (..) - 315 (C55 sin 5psi + S55 cos 5psi) ]",
     "reason": "closing bracket misplaced by the OCR line break; (14) has the 315 term inside"},
    {"eq": "be:eq15", "literal": r"h_3 = -\frac{140}{r^3}[\frac18(..) - 9(..)] + 297(C_{6,6}..)",
     "used": "h3 = -140/r^3 [ 1/8 (..) - 9 (..) + 297 (C66 sin 6psi + S66 cos 6psi) ]",
     "reason": "closing bracket misplaced by the OCR line break (same layout as h2)"},
]


# ------------------------------------------------------------------- Section 2

def eq2_terms():
    """The n = 3, 4, 5 terms of Eq. (2) (without the Kepler term and W)."""
    return {
        3: 3 * G * m0 / (2 * rho ** 4) * m * R ** 3 * ((-C(3, 1) * cos(psi) + S(3, 1) * sin(psi))
                                                     + 10 * (C(3, 3) * cos(3 * psi) - S(3, 3) * sin(3 * psi))),
        4: G * m0 / rho ** 5 * m * R ** 4 * (Rat(3, 8) * C(4, 0) - Rat(15, 2) * (C(4, 2) * cos(2 * psi) - S(4, 2) * sin(2 * psi))
                                           + 105 * (C(4, 4) * cos(4 * psi) - S(4, 4) * sin(4 * psi))),
        5: G * m0 / rho ** 6 * m * R ** 5 * (Rat(15, 8) * (C(5, 1) * cos(psi) - S(5, 1) * sin(psi))
                                           - Rat(105, 2) * (C(5, 3) * cos(3 * psi) - S(5, 3) * sin(3 * psi))
                                           + 945 * (C(5, 5) * cos(5 * psi) - S(5, 5) * sin(5 * psi))),
    }


def legendre_at_zero(nn, k):
    """P_n^{n-2k}(0) = (-1)^k (2n-2k)! / (2^n k! (n-k)!)  (printed after W)."""
    return (-1) ** k * sp.factorial(2 * nn - 2 * k) / (2 ** nn * sp.factorial(k) * sp.factorial(nn - k))


def P_nk(nn, k):
    """P_{n,k} = (-1)^n P_n^{n-2k}(0)."""
    return (-1) ** nn * legendre_at_zero(nn, k)


def W_term(nn, P=P_nk):
    """Degree-n term of W(rho, psi) (printed for n >= 6; the same rule applied to any n).
    ``P`` is the printed P_{n,k} (a parameter only so that a comparison can swap it)."""
    return G * m0 * m / rho * (R / rho) ** nn * sum(
        P(nn, k) * (C(nn, nn - 2 * k) * cos((nn - 2 * k) * psi) - S(nn, nn - 2 * k) * sin((nn - 2 * k) * psi))
        for k in range(nn // 2 + 1))


def C20_C22(A, B, Cm, mass):
    """C_{2,0} = (2C - A - B)/(2 m R^2), C_{2,2} = (A - B)/(4 m R^2)."""
    return (2 * Cm - A - B) / (2 * mass * R ** 2), (A - B) / (4 * mass * R ** 2)


def delta(k):
    """delta_0 = 2, delta_k = 0 (k in N)."""
    # NOTE: as printed; the integrals would divide by zero for k >= 1.
    return 2 if k == 0 else 0


def symmetry_zero_sets(n_max):
    """The printed restrictions, as sets of (name, n, k) that vanish (S_{n,0} multiplies
    sin 0 = 0 and is included in every set).  'Two planes' and 'three planes' include the
    restrictions of the plane O xi eta (they contain it)."""
    one = {("S", nn, 0) for nn in range(n_max + 1)}
    for nn in range(n_max + 1):
        for kp in range(0, (nn - 1) // 2 + 1):
            k = nn - 2 * kp - 1
            if k >= 0:
                one |= {("C", nn, k), ("S", nn, k)}
    two = one | {("S", nn, k) for nn in range(n_max + 1) for k in range(nn + 1)}
    three = two | {("C", 2 * q + 1, k) for q in range((n_max - 1) // 2 + 1) for k in range(2 * q + 2)
                   if 2 * q + 1 <= n_max}
    return {("xi-eta",): one, ("xi-eta", "xi-zeta"): two, ("xi-eta", "xi-zeta", "eta-zeta"): three}


# ------------------------------------------------------------------- Section 3

def eq5():
    """H = P_psi^2/(2I) - n P_psi - U(psi), U = (G m0/a^4)(m R^3)[3/2(-C31 cos + S31 sin) + 15(C33 cos 3 - S33 sin 3)]."""
    U = G * m0 / a ** 4 * (m * R ** 3) * (Rat(3, 2) * (-C(3, 1) * cos(psi) + S(3, 1) * sin(psi))
                                         + 15 * (C(3, 3) * cos(3 * psi) - S(3, 3) * sin(3 * psi)))
    return P_psi ** 2 / (2 * I) - n * P_psi - U


def eq6():
    """(dpsi/dt, dP_psi/dt)."""
    # OCR repair: unbalanced bracket, see REPAIRS
    return (P_psi / I - n,
            3 * G * m0 / (2 * a ** 4) * m * R ** 3 * ((C(3, 1) * sin(psi) + S(3, 1) * cos(psi))
                                                    - 30 * (S(3, 3) * cos(3 * psi) + C(3, 3) * sin(3 * psi))))


def eq7(H):
    """The conditions (7) for a Hamiltonian H(psi, P_psi)."""
    return [sp.diff(H, P_psi), sp.diff(H, psi),
            sp.diff(H, P_psi, 2) * sp.diff(H, psi, 2) - sp.diff(H, P_psi, psi) ** 2]


c_, s_ = sp.symbols("c s", real=True)

# Table of Section 3.1: psi -> (existence: (ratio, value), stability: relation)
TABLE_31 = {
    0: (("s", 1), c_ < 3),
    sp.pi: (("s", 1), c_ > 3),
    sp.pi / 2: (("c", -1), s_ > -3),
    3 * sp.pi / 2: (("c", -1), s_ < -3),
}


def sec32():
    """Section 3.2 (S31 = S33 = 0): existence, stability, and the extra roots."""
    return {"existence": sin(psi) * (3 - c_ - 4 * sin(psi) ** 2),
            "stability": cos(psi) * (3 - c_ - 12 * sin(psi) ** 2) > 0,
            "roots": [Rat(1, 2) * sqrt(3 - c_), -Rat(1, 2) * sqrt(3 - c_)],
            "range": (-1, 3)}


Phi, phi_, alpha = sp.symbols("Phi phi alpha", real=True)


def eq8():
    return {"existence": sin(Phi) + alpha * sin(3 * Phi + phi_),
            "stability": cos(Phi) + 3 * alpha * cos(3 * Phi + phi_) < 0}


# ------------------------------------------------------------------- Section 4

def eq9():
    return (P_psi ** 2 / (2 * I) - n * P_psi + 15 * G * m0 / (2 * a ** 5) * m * R ** 4
            * ((C(4, 2) * cos(2 * psi) - S(4, 2) * sin(2 * psi)) + 14 * (S(4, 4) * sin(4 * psi) - C(4, 4) * cos(4 * psi))))


def eq10():
    return (P_psi / I - n,
            -15 * G * m0 / a ** 5 * m * R ** 4 * ((-C(4, 2) * sin(2 * psi) - S(4, 2) * cos(2 * psi))
                                                 + 28 * (S(4, 4) * cos(4 * psi) + C(4, 4) * sin(4 * psi))))


cc, ss, cs, sc = sp.symbols("cc ss cs sc", real=True)

# Table of Section 4.1 (rows with two angles: both angles are listed)
TABLE_41 = {
    0: (("ss", 1), cc > 2), sp.pi: (("ss", 1), cc > 2),
    sp.pi / 4: (("cs", -1), sc < 2), 5 * sp.pi / 4: (("cs", -1), sc < 2),
    sp.pi / 2: (("ss", -1), cc < -2), 3 * sp.pi / 2: (("ss", -1), cc < -2),
    3 * sp.pi / 4: (("cs", 1), sc > -2), 7 * sp.pi / 4: (("cs", 1), sc > -2),
}


def sec42():
    """Section 4.2 (S42 = S44 = 0): U, conditions (11), statements on the solutions."""
    return {"U": Rat(15, 2) * G * m0 / a ** 5 * (m * R ** 4) * (-C(4, 2) * cos(2 * psi) + 14 * C(4, 4) * cos(4 * psi)),
            "existence": sin(2 * psi) * (cc - 2 * cos(2 * psi)),
            "stability": 2 + cc * cos(2 * psi) - 4 * cos(2 * psi) ** 2 < 0,
            "stable_0": cc < 2, "stable_pi2": cc > -2}


def eq12():
    return {"existence": sin(Phi) + alpha * sin(2 * Phi + phi_),
            "stability": cos(Phi) + 2 * alpha * cos(2 * Phi + phi_) < 0}


# ------------------------------------------------------------------- Section 5

W = sp.Function("W")(rho, psi)


def eq4():
    return (P_rho ** 2 + (P_psi - P_omega) ** 2 / rho ** 2) / (2 * mu) + P_psi ** 2 / (2 * I)


def eq14():
    """[dH/dP_psi, dH/drho, dH/dpsi]."""
    # OCR repair: P_psi - P_psi -> P_omega - P_psi (REPAIRS)
    dP = -(P_omega - P_psi) / (mu * rho ** 2) + P_psi / I
    # OCR repair: "- -105/2" -> "- 105/2" (REPAIRS)
    drho = (-(P_omega - P_psi) ** 2 / (mu * rho ** 3) + G * m * m0 / rho ** 2
            + 6 * G * m0 * (m * R ** 3) / rho ** 5 * ((-C(3, 1) * cos(psi) + S(3, 1) * sin(psi))
                                                   + 10 * (C(3, 3) * cos(3 * psi) - S(3, 3) * sin(3 * psi)))
            + 5 * G * m0 * (m * R ** 4) / rho ** 6 * (Rat(3, 8) * C(4, 0) - Rat(15, 2) * (C(4, 2) * cos(2 * psi) - S(4, 2) * sin(2 * psi))
                                                   + 105 * (C(4, 4) * cos(4 * psi) - S(4, 4) * sin(4 * psi)))
            + 6 * G * m0 * (m * R ** 5) / rho ** 7 * (Rat(15, 8) * (C(5, 1) * cos(psi) - S(5, 1) * sin(psi))
                                                   - Rat(105, 2) * (C(5, 3) * cos(3 * psi) - S(5, 3) * sin(3 * psi))
                                                   + 945 * (C(5, 5) * cos(5 * psi) - S(5, 5) * sin(5 * psi)))
            - sp.diff(W, rho))
    dpsi = (-3 * G * m0 * (m * R ** 3) / (2 * rho ** 4) * ((C(3, 1) * sin(psi) + S(3, 1) * cos(psi))
                                                        - 30 * (C(3, 3) * sin(3 * psi) + S(3, 3) * cos(3 * psi)))
            - 15 * G * m0 * (m * R ** 4) / rho ** 5 * ((C(4, 2) * sin(2 * psi) + S(4, 2) * cos(2 * psi))
                                                     - 28 * (C(4, 4) * sin(4 * psi) + S(4, 4) * cos(4 * psi)))
            - 15 * G * m0 * (m * R ** 5) / rho ** 6 * (-Rat(1, 8) * (C(5, 1) * sin(psi) + S(5, 1) * cos(psi))
                                                     + Rat(21, 2) * (C(5, 3) * sin(3 * psi) + S(5, 3) * cos(3 * psi))
                                                     - 315 * (C(5, 5) * sin(5 * psi) + S(5, 5) * cos(5 * psi)))
            - sp.diff(W, psi))
    return [dP, drho, dpsi]


def eq15():
    """f_i, g_i, h_i of (15)."""
    sc_ = lambda nn, k: C(nn, k) * sin(k * psi) + S(nn, k) * cos(k * psi)
    return {
        "f0": p - 1 / r ** 2, "f2": beta * p / r ** 2,
        "g0": -p ** 2 + 1 / r ** 3,
        "g3": 6 / r ** 6 * ((-C(3, 1) * cos(psi) + S(3, 1) * sin(psi)) + 10 * (C(3, 3) * cos(3 * psi) - S(3, 3) * sin(3 * psi))),
        "g4": 5 / r ** 7 * (Rat(3, 8) * C(4, 0) - Rat(15, 2) * (C(4, 2) * cos(2 * psi) - S(4, 2) * sin(2 * psi))
                            + 105 * (C(4, 4) * cos(4 * psi) - S(4, 4) * sin(4 * psi))),
        "h0": sc_(3, 1) - 30 * sc_(3, 3),
        "h1": 10 / r * (sc_(4, 2) - 28 * sc_(4, 4)),
        # OCR repair: bracket closes after the 315 term (REPAIRS)
        "h2": 10 / r ** 2 * (-Rat(1, 8) * sc_(5, 1) + Rat(21, 2) * sc_(5, 3) - 315 * sc_(5, 5)),
        # OCR repair: bracket closes after the 297 term (REPAIRS)
        "h3": -140 / r ** 3 * (Rat(1, 8) * sc_(6, 2) - 9 * sc_(6, 4) + 297 * sc_(6, 6)),
    }


# ------------------------------------------------------------------- Section 5: the series

from derive.barkin_elipe.symbols import D, E, p0, p_k, psi_k, r0, r_k  # noqa: E402

p1, p2, p3 = p_k(1), p_k(2), p_k(3)
r1, r2, r3 = r_k(1), r_k(2), r_k(3)
psi1, psi2, psi3 = psi_k(1), psi_k(2), psi_k(3)
E3, E4, E5, E6, D3 = E(3), E(4), E(5), E(6), D(3)
dE3, d2E3, d3E3 = E(3, 1), E(3, 2), E(3, 3)
dE4, d2E4, dE5 = E(4, 1), E(4, 2), E(5, 1)


def expansions_general():
    """f, g, h after substituting (16), through eps^3: {name: [c0, c1, c2, c3]}."""
    f = [p0 - 1 / r0 ** 2,
         p1 + 2 * r1 / r0 ** 3,
         p2 + beta * p0 / r0 ** 2 - 3 * r1 ** 2 / r0 ** 4 + 2 * r2 / r0 ** 3,
         p3 + beta * p1 / r0 ** 2 - 2 * beta * p0 * r1 / r0 ** 3 + 4 * r1 ** 3 / r0 ** 5 - 6 * r1 * r2 / r0 ** 4 + 2 * r3 / r0 ** 3]
    # OCR repair: the eps^3 bracket of g is not closed in the OCR (lost ")")
    g = [1 / r0 ** 3 - p0 ** 2,
         -2 * p0 * p1 - 3 * r1 / r0 ** 4,
         -2 * p0 * p2 - p1 ** 2 + 6 * r1 ** 2 / r0 ** 5 - 3 * r2 / r0 ** 4,
         -2 * p1 * p2 - 2 * p0 * p3 - 10 * r1 ** 3 / r0 ** 6 + 12 * r1 * r2 / r0 ** 5 - 3 * r3 / r0 ** 4 + 6 * D3 / r0 ** 6]
    h = [E3,
         10 * E4 / r0 + psi1 * dE3,
         -10 * r1 * E4 / r0 ** 2 + 10 * E5 / r0 ** 2 + psi2 * dE3 + 10 * psi1 / r0 * dE4 + Rat(1, 2) * psi1 ** 2 * d2E3,
         (-10 * r2 * E4 / r0 ** 2 + 10 * r1 ** 2 * E4 / r0 ** 3 - 20 * r1 * E5 / r0 ** 3 + psi3 * dE3
          + 10 * psi2 / r0 * dE4 - 10 * psi1 * r1 / r0 ** 2 * dE4 + 10 * psi1 / r0 ** 2 * dE5
          # NOTE: printed "psi_1 psi_2 dE_3/dpsi_0" (first derivative) - kept as printed
          + psi1 * psi2 * dE3 + 5 * psi1 ** 2 / r0 * d2E4 + Rat(1, 6) * psi1 ** 3 * d3E3 + 140 / r0 ** 3 * E6)]
    return {"f": f, "g": g, "h": h}


def expansions_reduced():
    """The same with r0 = p0 = 1 and h0(psi0) = 0 substituted (printed next)."""
    f = [0, p1 + 2 * r1, beta + p2 - 3 * r1 ** 2 + 2 * r2,
         beta * p1 + p3 - 2 * beta * r1 + 4 * r1 ** 3 - 6 * r1 * r2 + 2 * r3]
    g = [0, -2 * p1 - 3 * r1, -p1 ** 2 - 2 * p2 + 6 * r1 ** 2 - 3 * r2,
         -2 * p1 * p2 - 2 * p3 - 10 * r1 ** 3 + 12 * r1 * r2 - 3 * r3 + 6 * D3]
    # OCR repair: "10 psi1 dE5/dpsi0 psi1 psi2 dE3/dpsi0": a "+" lost between the two terms
    h = [0, 10 * E4 + psi1 * dE3,
         -10 * r1 * E4 + 10 * E5 + psi2 * dE3 + 10 * psi1 * dE4 + Rat(1, 2) * psi1 ** 2 * d2E3,
         (-10 * r2 * E4 + 10 * r1 ** 2 * E4 - 20 * r1 * E5 + psi3 * dE3 + 10 * psi2 * dE4
          - 10 * psi1 * r1 * dE4 + 10 * psi1 * dE5
          # NOTE: again "psi_1 psi_2 dE_3/dpsi_0", kept as printed
          + psi1 * psi2 * dE3 + 5 * psi1 ** 2 * d2E4 + Rat(1, 6) * psi1 ** 3 * d3E3 + 140 * E6)]
    return {"f": f, "g": g, "h": h}


def eq19():
    return {p1: 0, r1: 0, psi1: -10 * E4 / dE3}


def order2_system():
    return [beta + p2 + 2 * r2, -2 * p2 - 3 * r2,
            10 * E5 + psi2 * dE3 + 10 * psi1 * dE4 + Rat(1, 2) * psi1 ** 2 * d2E3]


def order2_solution():
    return {p2: 3 * beta, r2: -2 * beta,
            psi2: -(10 * E5 * dE3 ** 2 - 100 * E4 * dE3 * dE4 + 50 * E4 ** 2 * d2E3) / dE3 ** 3}


def order3_solution():
    """p3, r3 and psi3 as printed (psi3 in full)."""
    bracket = (12 * beta * E4 * dE3 ** 4 - 30 * E5 * dE3 ** 3 * dE4
               + 300 * E4 * dE3 ** 2 * dE4 ** 2 - 30 * E4 * dE3 ** 3 * dE5
               + 30 * E4 * E5 * dE3 ** 2 * d2E3
               # NOTE: printed "-450 E4^2 (dE3/dpsi0)(d^2E3/dpsi0^2)": no dE4 factor
               - 450 * E4 ** 2 * dE3 * d2E3
               + 150 * E4 ** 3 * d2E3 ** 2 + 150 * E4 ** 2 * dE3 ** 2 * d2E4
               - 50 * E4 ** 3 * dE3 * d3E3)
    return {p3: 12 * D3, r3: -6 * D3, psi3: -10 / (3 * dE3 ** 5) * bracket}


def jacobian_statements():
    """Section 5: Delta = Delta_1 dh0/dpsi0, Delta_1 = 1, dh0/dpsi0, the reduced form and the
    bifurcation relation."""
    return {"Delta1": 1,
            "dh0": (C(3, 1) * cos(psi) - S(3, 1) * sin(psi)) - 90 * (C(3, 3) * cos(3 * psi) - S(3, 3) * sin(3 * psi)),
            "reduced": cos(Phi) + 3 * alpha * cos(3 * Phi + phi_),
            "bifurcation": (3 * sp.tan(Phi), sp.tan(3 * Phi + phi_))}


def sec52():
    """Section 5.2 (third harmonics zero)."""
    bracket5 = (-Rat(1, 8) * (C(5, 1) * sin(psi) + S(5, 1) * cos(psi)) + Rat(21, 2) * (C(5, 3) * sin(3 * psi) + S(5, 3) * cos(3 * psi))
                - 315 * (C(5, 5) * sin(5 * psi) + S(5, 5) * cos(5 * psi)))
    dh1 = (C(4, 2) * cos(2 * psi) - S(4, 2) * sin(2 * psi)) - 56 * (C(4, 4) * cos(4 * psi) - S(4, 4) * sin(4 * psi))
    return {"dh1": dh1, "reduced": cos(Phi) + 2 * alpha * cos(2 * Phi + phi_),
            "bifurcation": (2 * sp.tan(Phi), sp.tan(2 * Phi + phi_)),
            "psi1": -bracket5 / (2 * dh1)}


# ------------------------------------------------------------------- Section 5.1: stability

def eq20(A11, A12, A22):
    """(20): the quadratic form is positive definite: A11 > 0, A11 A22 - A12^2 > 0."""
    return [sp.Gt(A11, 0), sp.Gt(A11 * A22 - A12 ** 2, 0)]


def eq21(Urr, Urpsi, Upsipsi):
    """A11, A12, A22 in terms of the second derivatives of U."""
    # NOTE: as printed, (3 m rho^2 - I) with no denominator; not dimensionally homogeneous
    return (mu * P_psi ** 2 / I ** 2 * (3 * m * rho ** 2 - I) - Urr, -Urpsi, -Upsipsi)


def eq22(n_max, P=P_nk):
    """d^2U/drho^2, d^2U/dpsi^2, d^2U/drho dpsi as printed (sums truncated at n_max; the
    rho-rho sum from n = 0 with P_{0,0} = 1, C_{0,0} = 1; n = 1, 2 vanish)."""
    def cs(nn, k):
        return C(nn, nn - 2 * k) * cos((nn - 2 * k) * psi) - S(nn, nn - 2 * k) * sin((nn - 2 * k) * psi)
    def sc_(nn, k):
        return C(nn, nn - 2 * k) * sin((nn - 2 * k) * psi) + S(nn, nn - 2 * k) * cos((nn - 2 * k) * psi)
    degrees = [0] + list(range(3, n_max + 1))
    Urr = G * m * m0 / rho ** 3 * (2 + sum((R / rho) ** nn * (nn + 2) * (nn + 1) * P(nn, k) * cs(nn, k)
                                           for nn in degrees[1:] for k in range(nn // 2 + 1)))
    Upp = G * m * m0 / rho * sum((R / rho) ** nn * (nn - 2 * k) ** 2 * P(nn, k) * (-cs(nn, k))
                                 for nn in degrees[1:] for k in range(nn // 2 + 1))
    Urp = G * m * m0 / rho ** 2 * sum((R / rho) ** nn * (nn + 1) * (nn - 2 * k) * P(nn, k) * sc_(nn, k)
                                      for nn in degrees[1:] for k in range(nn // 2 + 1))
    return Urr, Upp, Urp


def eq23():
    """(23): the eps = 0 form of (20)."""
    lhs = 3 * mu * n ** 2 - G * m * m0 / rho ** 3       # printed "= mu n^2 > 0"
    second = (C(3, 1) * cos(psi) - S(3, 1) * sin(psi)) - 90 * (C(3, 3) * cos(3 * psi) - S(3, 3) * sin(3 * psi)) > 0
    return {"first_lhs": lhs, "first_rhs": mu * n ** 2, "second": second}


# ------------------------------------------------------------------- Section 2: H (3), (4); Section 5 extras

theta_, nu_, P_theta, P_nu = sp.symbols("theta nu P_theta P_nu", real=True)
omega_ = sp.Symbol("omega", real=True)
Uf = sp.Function("U")


def kinetic_energy():
    """T = mu/2 (rhodot^2 + rho^2 thetadot^2) + I/2 nudot^2 (velocities as symbols)."""
    rd, td, nd = sp.symbols("rhodot thetadot nudot", real=True)
    return mu / 2 * (rd ** 2 + rho ** 2 * td ** 2) + I / 2 * nd ** 2, (rd, td, nd)


def eq3():
    return (P_rho ** 2 + P_theta ** 2 / rho ** 2) / (2 * mu) + P_nu ** 2 / (2 * I) - Uf(rho, nu_ - theta_)


def canonical_transformation():
    """psi = nu - theta, omega = theta, P_psi = P_nu, P_omega = P_nu + P_theta."""
    return {"psi": nu_ - theta_, "omega": theta_, "P_psi": P_nu, "P_omega": P_nu + P_theta}


def eq4_with_U():
    return (P_rho ** 2 + (P_psi - P_omega) ** 2 / rho ** 2) / (2 * mu) + P_psi ** 2 / (2 * I) - Uf(rho, psi)


def eq13_first():
    """'From the first one, we have only the trivial solution P_rho = 0.'"""
    return 0


def eq17():
    return {"r0": 1, "p0": 1}


x0_, y0_, x1_, y1_, x2_, y2_ = sp.symbols("x0 y0 x1 y1 x2 y2", real=True)
Ff = sp.Function("F")


def eq18():
    """The expansion (18) of F(x, y) through eps^2, coefficient list [eps^0, eps^1, eps^2]."""
    d = lambda *a: sp.Derivative(Ff(x0_, y0_), *a)
    return [Ff(x0_, y0_),
            d(x0_) * x1_ + d(y0_) * y1_,
            d(x0_) * x2_ + d(y0_) * y2_ + Rat(1, 2) * d((x0_, 2)) * x1_ ** 2 + d(x0_, y0_) * x1_ * y1_
            + Rat(1, 2) * d((y0_, 2)) * y1_ ** 2]


def eq24():
    """(24): with the third harmonics zero, the eps-orders of f, g and h/eps: {name: {order: expr}}."""
    pr = eq15()
    return {"f": {0: pr["f0"], 2: pr["f2"]}, "g": {0: pr["g0"], 4: pr["g4"]},
            "h": {0: pr["h1"], 1: pr["h2"], 2: pr["h3"]}}
