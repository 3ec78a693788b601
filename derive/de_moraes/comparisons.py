"""Registry entries for de Moraes et al. (2009): each derived formula against its printed
transcription (derive/printed/de_moraes.py).  With comparisons_a11.py (Appendix A.11, group by
group) the only modules of this package that import the transcription.
"""
from __future__ import annotations

import math

import sympy as sp

from common import lie_series as LS
from ..core.registry import ERRATUM, Entry, check, checks_enabled
from ..printed import de_moraes as PR
from ..core import quartic_normal_form as NF
from . import comparisons_a11, geometry, hamiltonian as HM, potential
from .symbols import A, B, C, L1, L2, L3, M, a, l1, l2, l3, mu, phi, psi, r, theta_e

POS = {A: (0.5, 2), B: (0.5, 2), C: (0.5, 2), M: (0.5, 2), a: (0.5, 2), mu: (0.5, 2), r: (0.5, 2)}


def _weierstrass(*angles):
    """Transform for trigonometric identities: sin, cos of each angle by tan(angle/2), then
    cancel (a canonical rational form, so that expand decides equality quickly)."""
    ts = [sp.Symbol(f"t_{x}", real=True) for x in angles]
    sub = {}
    for x, t in zip(angles, ts):
        sub[sp.sin(x)] = 2 * t / (1 + t ** 2)
        sub[sp.cos(x)] = (1 - t ** 2) / (1 + t ** 2)

    def tr(obj):
        return [sp.cancel(sp.sympify(o).subs(sub)) for o in (obj if isinstance(obj, (list, tuple)) else [obj])]
    return tr


def section2_entries():
    out = []
    Lp = PR.delaunay_L()
    Ld = HM.delaunay_L()
    out.append(Entry(
        "dm:L", "Delaunay L (Section 2)", Ld, Lp, verdict=ERRATUM, category="typo", corrected=M * Lp,
        assumptions="mu, a, M > 0", domain=POS,
        explanation=("The paper defines L = sqrt(mu a), the Delaunay momentum per unit mass. But F0 (2)/(A.10) "
                     "contains -mu^2 M^3/(2 L^2), (A.8) equates it with the Kepler energy -mu M/r + p^2/(2M) "
                     "= -mu M/(2a), and the prefactor of (3) is mu^4 M^6/L^6: all three need L = M sqrt(mu a) "
                     "(then -mu^2 M^3/(2 L^2) = -mu M/(2a) and mu^4 M^6/L^6 = mu/a^3, the factor of the "
                     "MacCullagh term). With L = sqrt(mu a), F0 would be -mu M^3/(2a) and the gravity-"
                     "gradient torque would scale as M^6.")))
    out.append(Entry("dm:A.8", "(A.8): the Kepler energy -mu M/r + p^2/(2M) = -mu^2 M^3/(2 L^2)",
                     HM.orbital_energy(), PR.eqA8(L=Ld), assumptions="L = M sqrt(mu a) (entry dm:L)", domain=POS))
    Tr = HM.rotational_kinetic_energy()
    out.append(Entry("dm:A.7", "(A.7): rotational kinetic energy in Andoyer variables", Tr,
                     sp.expand(PR.eqA7_Tr().subs({sp.cos(2 * l1): sp.cos(2 * l1)})),
                     assumptions="body angular momentum (L2 sin J2 sin l1, L2 sin J2 cos l1, L1)", domain=POS))
    lb = HM.body_angular_momentum()
    out.append(Entry("dm:A.3", "(A.3): T_r = (A wx^2 + B wy^2 + C wz^2)/2 with w = l_body/I",
                     sp.expand(sum(lb[k] ** 2 / (2 * I) for k, I in enumerate((A, B, C)))),
                     sp.expand(PR.eqA3_Tr(lb[0] / A, lb[1] / B, lb[2] / C)), domain=POS))
    for key, fn in (("dm:A.10", PR.eqA10_F0), ("dm:eq2", PR.eq2_F0)):
        out.append(Entry(key, f"({key.split(':')[1].replace('eq', '')}) F0: Kepler energy + T_r",
                         sp.expand(HM.F0()), sp.expand(fn(L=Ld)),
                         assumptions="L = M sqrt(mu a) (entry dm:L)", domain=POS))
    # (A.4)-(A.6): the Euler momenta and the Andoyer momenta
    Te, rates, w = HM.euler_kinetic_energy()
    pe = [sp.diff(Te, q) for q in rates]                     # (p_phi, p_theta, p_psi)
    lbody = sp.Matrix([A * w[0], B * w[1], C * w[2]])
    R = geometry.euler_313(phi, theta_e, psi)
    L_space = R.T * lbody
    derived = [lbody[2], sp.sqrt(sp.expand(sum(x ** 2 for x in lbody))), L_space[2]]
    printed = list(PR.eqA4_A6(pe[0], pe[1], pe[2], theta_e))
    names = (("dm:A.4", "(A.4): L1 = p_psi (the body-z component of the angular momentum)"),
             ("dm:A.5", "(A.5): L2 = (p_theta^2 + p_psi^2 + ((p_phi - p_psi cos theta)/sin theta)^2)^(1/2) = |L|"),
             ("dm:A.6", "(A.6): L3 = p_phi (the Z component of the angular momentum)"))
    for (eid, title), dv, pv in zip(names, derived, printed):
        out.append(Entry(eid, title, sp.expand(dv ** 2), sp.expand(pv ** 2),
                         assumptions="3-1-3 Euler angles, momenta p = dT/d(rates); compared squared (L2 >= 0)",
                         transform=_weierstrass(theta_e, psi), domain={**POS, theta_e: (0.2, 2.9)}))
    # A.1: the MacCullagh potential in latitude/longitude form
    beta_, lam_ = sp.symbols("beta lambda", real=True)
    out.append(Entry("dm:A.1", "(A.1): potential energy of the satellite (MacCullagh, to second order)",
                     sp.expand(potential.potential_energy_A1(beta_, lam_)), sp.expand(PR.eqA1(beta_, lam_)),
                     assumptions="U = potential energy (F = T + U); beta, lambda: latitude and longitude of the "
                                 "Earth's centre in the body frame",
                     transform=lambda obj: [sp.expand(sp.expand_trig(sp.sympify(x)).subs(
                         sp.sin(beta_) ** 2, 1 - sp.cos(beta_) ** 2)) for x in (obj if isinstance(obj, list) else [obj])],
                     domain=POS))
    # (3) and the prefactor of (A.11)
    h1s, h2s = sp.symbols("h1 h2")
    pr3, _ = PR.eq3_prefactor(L=Ld)
    out.append(Entry("dm:eq3", "(3): F1 = (mu^4 M^6/L^6)[(2C - A - B)/2 h1 + (A - B)/4 h2]",
                     mu / a ** 3 * ((2 * C - A - B) / 2 * h1s + (A - B) / 4 * h2s), pr3,
                     assumptions="L = M sqrt(mu a) (entry dm:L); h1, h2 as derived (potential.py)", domain=POS))
    out.append(Entry("dm:A.11.prefactor", "(A.11): the prefactor mu^4 M^7/L^6 (2C - A - B)/(2M) of h1",
                     mu / a ** 3 * (2 * C - A - B) / 2, PR.eqA11_prefactor(L=Ld),
                     assumptions="L = M sqrt(mu a) (entry dm:L)", domain=POS))
    # (A.12)-(A.14): theta2 = L3/L2 = cos II2 and L1/L2 = cos J2 from the geometry
    Ls = (geometry.equatorial_to_body().T * lb)
    out.append(Entry("dm:A.13-A.14", "(A.13), (A.14): L3/L2 = cos II2, L1/L2 = cos J2 (projections of L2)",
                     [sp.simplify(Ls[2] / L2), sp.simplify(lb[2] / L2)],
                     [PR.eqA12_A14()["theta2_angle"], PR.eqA12_A14()["L1/L2"]],
                     assumptions="Andoyer attitude of symbols.py"))
    # l1 cyclic
    cos2l1, wh2 = HM.l1_dependence()
    out.append(Entry(
        "dm:l1-cyclic", "Section 2: 'A ~ B ... the Hamiltonian does not depend upon l1'",
        [cos2l1, wh2], [0, 0], verdict=ERRATUM, category="genuine",
        corrected=[(1 / B - 1 / A) * (L2 ** 2 - L1 ** 2) / 4, (A - B) / 4],
        corrected_from="the dependence stated in the explanation, typed there and here (the print, 'does not "
                       "depend upon l1', has nothing to repair)",
        assumptions="F = F0 + F1: the coefficient of cos 2 l1 in (A.7) and the weight of h2 (which holds l1)",
        domain={**POS, L1: (0.1, 0.4), L2: (0.5, 1)},
        explanation=("l1 enters F0 through (1/4)(1/B - 1/A)(L2^2 - L1^2) cos 2 l1 and F1 through the (A - B)/4 h2 "
                     "part (derived; A.11 does not print it): l1 is cyclic if and only if A = B. 'A close to B' "
                     "makes these terms small, not zero; the reduction of Section 3 to (l2, L2, l3, L3) is exact "
                     "only for A = B, yet Tables 4, 6, 7 (A != B) use it. The correction states the dependence "
                     "(1/4)(1/B - 1/A)(L2^2 - L1^2) cos 2 l1 and (A - B)/4 h2; it must equal the derivation.")))
    return out


def section3_6_entries():
    out = []
    # (4)-(7): w-dot = J F_w
    # a test function with distinct derivatives in every variable (the identities are structural)
    Fs = sp.exp(l2 / 3) * sp.cos(L2 * l3) + L3 ** 3 * sp.sin(l2 + 2 * L2) + L2 ** 2 * L3 * l3 ** 4
    w = [l2, L2, l3, L3]
    hamilton = sp.Matrix([sp.diff(Fs, L2), -sp.diff(Fs, l2), sp.diff(Fs, L3), -sp.diff(Fs, l3)])
    out.append(Entry("dm:eq5-7", "(4)-(7): w-dot = J F_w with w = (l2, L2, l3, L3) and J of (7)",
                     list(hamilton), list(PR.eq5_rhs([sp.diff(Fs, v) for v in w])),
                     assumptions="for a test function F(l2, L2, l3, L3) with distinct partial derivatives"))
    out.append(Entry("dm:eq9", "(9): the Hessian P of F in w", sp.hessian(Fs, w), PR.eq9_hessian(Fs, w),
                     assumptions="test function as for (4)-(7); f34 read as d2F/dl3 dL3"))
    # (13)-(15): D = Gamma N is symplectic when R = Gamma^T J Gamma has the block form
    r1, r2 = sp.symbols("r1 r2", positive=True)
    Jm = PR.eq7_J()
    Nm = PR.eq14_N(r1, r2)
    out.append(Entry("dm:eq15", "(13)-(15): D = Gamma N with R = Gamma^T J Gamma of (13) and N of (14) satisfies D^T J D = J",
                     Nm.T * PR.eq13_R(r1, r2) * Nm, Jm, assumptions="r1, r2 > 0 (for r < 0 sqrt r is imaginary; "
                     "the real construction of runtime/normal_form.py swaps the columns instead)",
                     derived_from_print="the printed (13) and (14) must combine into a symplectic D (15): a "
                                        "consistency check of the print; runtime/normal_form.py builds its own D"))
    # (17)/(34)/(39): H2 = sum nu (q^2 + p^2), nu = omega/2
    w1, w2 = sp.symbols("omega1 omega2", positive=True)
    q1, p1, q2, p2 = sp.symbols("q1 p1 q2 p2", real=True)
    H2_derived = w1 / 2 * (q1 ** 2 + p1 ** 2) + w2 / 2 * (q2 ** 2 + p2 ** 2)
    H2_printed = PR.eq17_H2([sp.I * w1, sp.I * w2], [q1, q2], [p1, p2])
    out.append(Entry("dm:eq17", "(17) (and (34), (39)): H2 = sum nu_i (q_i^2 + p_i^2) with nu_i = lambda_i/2",
                     H2_derived, H2_printed, verdict=ERRATUM, category="typo",
                     corrected=PR.eq17_H2([w1, w2], [q1, q2], [p1, p2]), domain={w1: (0.5, 2), w2: (0.5, 2)},
                     assumptions="the eigenvalues of J P are lambda_i = +-i omega_i (centre-centre)",
                     explanation=("With lambda_i = i omega_i purely imaginary (as the text says), nu_i = lambda_i/2 "
                                  "makes H2 imaginary. The linear normal form of a centre-centre point is "
                                  "sum omega_i/2 (q_i^2 + p_i^2) (sign_i omega_i for a negative-energy mode): nu_i = "
                                  "omega_i/2 = lambda_i/(2i). The paper's own (20), HC2 = sum lambda_i x_i y_i, "
                                  "follows from (18) only with nu_i = omega_i/2 (entry dm:eq20). (34) and (39) repeat "
                                  "lambda_i/2.")))
    out.append(Entry("dm:eq39", "(39): H2new = upsilon_1 (q1^2 + p1^2) + upsilon_2 (q2^2 + p2^2), upsilon_i = lambda_i/2",
                     H2_derived, H2_printed, verdict=ERRATUM, category="typo",
                     corrected=PR.eq17_H2([w1, w2], [q1, q2], [p1, p2]), domain={w1: (0.5, 2), w2: (0.5, 2)},
                     assumptions="the real normal variables after Step IV; lambda_i = i omega_i",
                     explanation="The same slip as (17): upsilon_i = lambda_i/2 is imaginary; it must be omega_i/2."))
    # (18)-(19) and canonicity of the complexification
    # the complexification the normaliser uses (common.lie_series; its canonicity, valence 1,
    # is tested in tests/test_normal_form.py) against the printed (18) and its inverse (19)
    Cm = sp.Matrix(LS.complexification_matrix(1, i_unit=sp.I, r=1 / sp.sqrt(2)))
    Cinv = sp.Matrix(LS.decomplexification_matrix(1, i_unit=sp.I, r=1 / sp.sqrt(2)))
    if sp.simplify(Cinv * Cm - sp.eye(2)) != sp.zeros(2) or \
            sp.simplify(Cm.T * sp.Matrix([[0, 1], [-1, 0]]) * Cm - sp.Matrix([[0, 1], [-1, 0]])) != sp.zeros(2):
        raise AssertionError("lie_series complexification is not canonical with its inverse")
    out.append(Entry("dm:eq19", "(19): the inverse of the complexification (18)", Cinv, PR.eq19_matrix(),
                     assumptions="the normaliser's decomplexification (lie_series), checked to invert (18)"))
    out.append(Entry("dm:eq18", "(18): the complexification q = (x + i y)/sqrt 2, p = (i x + y)/sqrt 2, canonical "
                     "with valence 1 (C^T J2 C = J2)", Cm, PR.eq18_matrix(),
                     assumptions="the normaliser's complexification (lie_series), checked canonical"))
    # (20): HC2 from H2 by (18)
    x1, y1, x2, y2 = sp.symbols("x1 y1 x2 y2")
    sub = {q1: (x1 + sp.I * y1) / sp.sqrt(2), p1: (sp.I * x1 + y1) / sp.sqrt(2),
           q2: (x2 + sp.I * y2) / sp.sqrt(2), p2: (sp.I * x2 + y2) / sp.sqrt(2)}
    HC2_derived = sp.expand(H2_derived.subs(sub))
    out.append(Entry("dm:eq20", "(20): HC2 = sum lambda_i x_i y_i, from H2 = sum omega_i/2 (q^2 + p^2) by (18)",
                     HC2_derived, PR.eq20_HC2([sp.I * w1, sp.I * w2], [x1, x2], [y1, y2]),
                     assumptions="lambda_i = i omega_i"))
    # (37); the documented repair: i lambda_k -> lambda_k, i.e. (37) evaluated at lambda_k / i
    out.append(Entry("dm:eq37", "(37): H2new = i lambda1 x p_x + i lambda2 y p_y",
                     HC2_derived,
                     PR.eq37_H2new([sp.I * w1, sp.I * w2], x1, y1, x2, y2), verdict=ERRATUM, category="typo",
                     corrected=sp.expand(PR.eq37_H2new([sp.I * w1 / sp.I, sp.I * w2 / sp.I], x1, y1, x2, y2)),
                     domain={w1: (0.5, 2), w2: (0.5, 2)}, assumptions="lambda_i = i omega_i; (x, p_x) = (x1, y1)",
                     explanation=("(37) writes i lambda_k where (20) and the derivation have lambda_k: with lambda_k = "
                                  "i omega_k, i lambda_k x p_x = -omega_k x p_x is not the complexified H2. The "
                                  "correction is (20).")))
    # (21)-(25): the Lie series by degree
    (n2, n3, n4), gen = NF.lie_series_by_degree()
    H2g, H3g, H4g, G3g, G4g = (_Poly(P) for P in gen)
    pr = PR.eq23_25(H2g, H3g, H4g, G3g, G4g, _bracket)
    keys = [sorted(set(P) | set(Q)) for P, Q in ((n2, pr[0]), (n3, pr[1]), (n4, pr[2]))]
    out.append(Entry("dm:eq23-25", "(21) -> (23)-(25): the Lie series exp(L_G) H by degree, G = G3 + G4",
                     [n.get(k, 0) for n, ks in zip((n2, n3, n4), keys) for k in ks],
                     [p.get(k, 0) for p, ks in zip(pr, keys) for k in ks],
                     assumptions="generic homogeneous H2, H3, H4, G3, G4 in 2 degrees of freedom; L_G H = {H, G}"))
    # (29), (30), (33): the homological equation for one monomial
    lam = sp.Symbol("lambda")
    jx, jy = sp.symbols("j_x j_y", integer=True, positive=True)
    x, y, gco, hco = sp.symbols("x y g h")
    mono = gco * x ** jx * y ** jy
    H2_1 = lam * x * y
    bracket = sp.diff(H2_1, x) * sp.diff(mono, y) - sp.diff(H2_1, y) * sp.diff(mono, x)
    out.append(Entry("dm:eq29", "(29): {H2, g x^jx y^jy} = lambda (jy - jx) g x^jx y^jy (last line)",
                     sp.expand(bracket), PR.eq29_last(lam, jx, jy, gco, x, y), verdict=ERRATUM, category="typo",
                     corrected=sp.expand(PR.eq29_last(lam, jx, jy, gco, x, y) * y),
                     domain={x: (0.5, 2), y: (0.5, 2), jx: (1, 3), jy: (1, 3)},
                     assumptions="H2 = lambda x y (one degree of freedom, as printed)",
                     explanation=("The last line of (29) has y^(jy - 1); the first line (printed correctly) and the "
                                  "derivation give lambda (jy - jx) g x^jx y^jy: the exponent was copied from the "
                                  "derivative term of the line above.")))
    out.append(Entry("dm:eq30", "(30): g = -h/(lambda (jy - jx)) solves {H2, G3} = -H3 monomial by monomial",
                     sp.solve(sp.Eq(lam * (jy - jx) * gco, -hco), gco)[0], PR.eq30_g(lam, jx, jy, hco)))
    rco = sp.Symbol("r")
    # (31): {G4, H2} + H4new = F4 -> the eliminated part r = {G4, H2} coefficient = lambda (jx - jy) g
    out.append(Entry("dm:eq33", "(31), (33): G4 coefficient r/(lambda (jx - jy)) for {G4, H2} = F4 - H4new",
                     sp.solve(sp.Eq(-lam * (jy - jx) * gco, rco), gco)[0], PR.eq33_G(lam, jx, jy, rco)))
    # (22)/(26): the normal form in the actions has coefficients
    I1, I2 = sp.symbols("Im1 Im2")
    c20, c11, c02 = sp.symbols("c20 c11 c02")
    # derived: the structure of the derived normal form (quartic_normal_form, generic H3, H4) in
    # I_k = x_k y_k: its H2 coefficients, and a symbol c_{m1 m2} for each resonant quartic monomial
    # whose derived coefficient is not zero
    nf = NF.quartic_normal_form()
    al = {NF.alpha1: w1, NF.alpha2: w2}
    cs = {(2, 2, 0, 0): c20 * I1 ** 2, (1, 1, 1, 1): c11 * I1 * I2, (0, 0, 2, 2): c02 * I2 ** 2}
    nf_structure = (nf["H2c"][(1, 1, 0, 0)].xreplace(al) * I1 + nf["H2c"][(0, 0, 1, 1)].xreplace(al) * I2
                    + sum(term for e, term in cs.items() if sp.expand(nf["resonant"][e]) != 0))
    printed22 = PR.eq22_normal_form([sp.I * w1, sp.I * w2], I1, I2, order=4)
    out.append(Entry("dm:eq22", "(22) = (26): H_new = lambda1 I1 + lambda2 I2 + sum_{m1+m2>2} I1^m1 I2^m2 (to degree 4)",
                     nf_structure, printed22, verdict=ERRATUM, category="typo",
                     # the documented repair: the sum starts at m1 + m2 = 2 and every term has its coefficient
                     corrected=printed22 + c20 * I1 ** 2 + c11 * I1 * I2 + c02 * I2 ** 2,
                     domain={w1: (0.5, 2), w2: (0.5, 2)},
                     assumptions="I_k = x_k y_k (the paper's fraktur I); degree 4 = I1^2, I1 I2, I2^2",
                     explanation=("As printed the sum has no coefficients and starts at m1 + m2 > 2: it would have no "
                                  "term of degree 4 (m1 + m2 = 2) and fix every higher coefficient to 1. The normal "
                                  "form is lambda1 I1 + lambda2 I2 + sum_{m1 + m2 >= 2} c_{m1 m2} I1^m1 I2^m2; the "
                                  "c_{m1 m2} are what Step IV computes (delta_ij of (40)).")))
    # counts of Step III
    out.append(Entry("dm:H3-H4-count", "Step III: H3 has 20 monomials, H4 has 35",
                     [len(NF.CUBIC), len(NF.QUARTIC)], [PR.H3_MONOMIALS, PR.H4_MONOMIALS]))
    # (38): the divisors of G3
    div = NF.g3_divisors()
    printed_div = PR.eq38_denominators(NF.alpha1, NF.alpha2)
    printed_set = sorted({d if not d.could_extract_minus_sign() else -d for d in printed_div}, key=sp.default_sort_key)
    out.append(Entry(
        "dm:eq38", "(38): G3 (its frequency divisors; the printed G3 is garbled)",
        [sp.Mul(*div)], [sp.Mul(*printed_set)], verdict=ERRATUM, category="OCR",
        # the documented repair: the divisors 3 omega1, 3 omega2, omega1 + 2 omega2 added to the legible ones
        corrected=[sp.Mul(*printed_set) * 3 * NF.alpha1 * 3 * NF.alpha2 * (NF.alpha1 + 2 * NF.alpha2)],
        domain={NF.alpha1: (0.5, 2), NF.alpha2: (2.1, 3)},
        assumptions="divisors of the 20 cubic monomials (divided by i, up to sign) for alpha = signed frequencies",
        explanation=("What can be read: G3 = (1/12){120 + sqrt 2 [...]} with the divisors omega1, omega1 - 2 omega2, "
                     "omega2, omega2 - 2 omega1 and twice omega2 + 2 omega1, and complex numerical coefficients "
                     "(12 + 3i, 3 - 12i, ...) of one satellite's H3, which the paper does not give. A homogeneous "
                     "cubic G3 cannot contain the constant 120. The derivation gives, for generic H3, the divisors "
                     + ", ".join(str(d) for d in div) + " (each monomial x^j y^m has divisor "
                     "sum alpha_k (m_k - j_k)); the print lacks 3 omega1, 3 omega2 and omega1 + 2 omega2 and repeats "
                     "omega2 + 2 omega1. The closed-form G3 is the kernel normal_form4's input stage; its generic "
                     "form is in derive/core/quartic_normal_form.py.")))
    # (40), (41)
    q1_, p1_, q2_, p2_ = sp.symbols("q1 p1 q2 p2", real=True)
    d11, d12, d22 = sp.symbols("delta11 delta12 delta22")
    R1, R2 = q1_ ** 2 + p1_ ** 2, q2_ ** 2 + p2_ ** 2
    out.append(Entry("dm:eq40", "(40): H4new is a quadratic form in R_k = q_k^2 + p_k^2",
                     sp.expand(d11 * R1 ** 2 + d12 * R1 * R2 + d22 * R2 ** 2),
                     sp.expand(PR.eq40_H4new(d11, d12, d22, q1_, p1_, q2_, p2_)),
                     assumptions="the resonant quartic monomials in real normal coordinates"))
    b11, b12, b22, a1, a2 = sp.symbols("beta11 beta12 beta22 alpha1 alpha2", real=True)
    arnold = sp.Matrix([[2 * b11, 2 * b12, a1], [2 * b12, 2 * b22, a2], [a1, a2, 0]]).det()
    out.append(Entry("dm:eq41", "(41): D0 = -(beta11 alpha2^2 - 2 beta12 alpha1 alpha2 + beta22 alpha1^2)",
                     sp.expand(arnold / 2), PR.eq41_D0(b11, b12, b22, a1, a2),
                     assumptions="H = sum alpha/2 R + sum beta/4 R R; in the actions tau = R/2: H = alpha.tau + "
                                 "tau^T beta tau; derived: half the isoenergetic (Arnold) determinant "
                                 "det[[H_tautau, H_tau], [H_tau^T, 0]] = H4 on the resonance line alpha.tau = 0"))
    return out


class _Poly(dict):
    """A lie_series polynomial with + and * by numbers, so that the printed (23)-(25) can be
    evaluated as written."""

    def __add__(self, other):
        return _Poly({k: sp.expand(v) for k, v in LS.add(self, other).items()})

    __radd__ = __add__

    def __rmul__(self, c):
        return _Poly(LS.scale(self, c))


def _bracket(F, G):
    return _Poly({k: sp.expand(v) for k, v in LS.poisson_bracket(F, G).items()})


def section7_entries():
    """Tables 1-10: each printed equilibrium point, the stable-solution tables and the summary."""
    from . import tables as TB
    out = []
    for tab in PR.EQUILIBRIUM_TABLES:
        for k, label in enumerate(tab.labels):
            ev = TB.check_point(tab, k, PR)
            eid = f"dm:T{tab.number}.{k + 1}"
            title = (f"Table {tab.number}, point {k + 1} ({label}): A = {tab.A:g}, B = {tab.B:g}, C = {tab.C:g} kg km^2, "
                     f"L = ({tab.L1[k]:g}, {tab.L2[k]:g}, {tab.L3[k] if tab.L3[k] is not None else 'lost'}) kg km^2/s")
            if ev["lost"]:
                out.append(Entry(eid, title, [1.0], None, kind="value", verdict=ERRATUM, category="lost",
                                 explanation=f"The OCR text of Table {tab.number} ends after the L2 row ({tab.note}); "
                                             f"the point cannot be checked. |L1| <= L2 holds: {ev['valid']}."))
                continue
            derived = [1.0 if ev["valid"] else 0.0,
                       1.0 if (ev["residual"] is not None and ev["residual"] < TB.EQUILIBRIUM_TOL) else 0.0]
            if not ev["valid"]:
                why = (f"Not a point of the Andoyer phase space: L1/L2 = {ev['cosJ2']:.6g}, L3/L2 = {ev['cosII2']:.6g} "
                       f"(|cos J2|, |cos II2| <= 1 is required, (A.13)-(A.14)).")
            else:
                why = (f"Not an equilibrium of the reduced system (Section 3) at the printed L1: with l = 0 (perigee), "
                       f"g = h = 0 the relative residual of dF/dl2 = dF/dL2 = dF/dl3 = dF/dL3 = 0 is {ev['residual']:.3g}, "
                       f"and the smallest over a {TB.GRID}x{TB.GRID} grid of (g, h) is {ev['residual_any_gh']:.3g} (an "
                       f"equilibrium has < {TB.EQUILIBRIUM_TOL:g}). The rate dl2/dt = dF/dL2 ~ L2/A = "
                       f"{tab.L2[k] / tab.A:.3g} rad/s against the mean motion "
                       f"{(TB.MU_KM / PR.SATELLITE_TYPES[tab.satellite]['a_km'] ** 3) ** 0.5:.3g} rad/s: at an "
                       f"equilibrium L2^2 = A cJ dF1/dcJ makes L2/A of the order of the mean motion; the printed "
                       f"angular momentum is too large for the gravity-gradient torque to hold l2 still.")
                if tab.A != tab.B:
                    why += f" (A != B: dF/dl1 relative {ev['dl1_residual']:.3g} at l1 = 0.)"
            if tab.note:
                why += f" Note: {tab.note}."
            out.append(Entry(eid, title, derived, [1.0, 1.0], kind="value", verdict=ERRATUM, category="genuine",
                             assumptions="components: (a valid Andoyer point, an equilibrium of (4)); the printed claim is (1, 1)",
                             explanation=why + " The printed stability verdict cannot be checked at a point that is not an "
                                               "equilibrium."))
    for tab in PR.STABLE_SOLUTION_TABLES:
        ev = TB.stable_solution_checks(tab, PR)
        n = tab.number
        two_pi = 2 * sp.pi
        wt_ok = abs(ev["W_T_rad"] - float(two_pi)) <= 1e-6 * float(two_pi)
        out.append(Entry(
            f"dm:T{n}.W-T", f"Table {n}: W (printed in rpm) and the period T", [float(two_pi)],
            [ev["W_T_if_rpm"]], kind="value", tolerance=1e-6, verdict=ERRATUM,
            category="convention" if wt_ok else "genuine", corrected=[ev["W_T_rad"]] if wt_ok else None,
            assumptions="T = 2 pi / W for the rotation period",
            explanation=(f"With W in rpm as printed, W T = {ev['W_T_if_rpm']:.7g} rad, not 2 pi. " +
                         (f"W T = {ev['W_T_rad']:.9g} = 2 pi to 1e-7 with W in rad/s: the unit label is wrong "
                          "(the correction reads W in rad/s)." if wt_ok else
                          f"Nor is W T = 2 pi with W in rad/s ({ev['W_T_rad']:.7g}); 2 pi/T = {2 * math.pi / tab.T_s:.7g} rad/s. "
                          f"For comparison L2/C = {ev['L2_over_C']:.7g}, L2/A = {ev['L2_over_A']:.7g} rad/s."))))
        ratios_ok = (abs(ev["A_over_B"] - tab.A_over_B) <= 5e-6 * tab.A_over_B
                     and abs(ev["A_over_C"] - tab.A_over_C) <= 5e-6 * tab.A_over_C)
        out.append(Entry(f"dm:T{n}.ratios", f"Table {n}: A/B and A/C from the printed A, B, C",
                         [ev["A_over_B"], ev["A_over_C"]], [tab.A_over_B, tab.A_over_C], kind="value", tolerance=5e-6,
                         verdict="match" if ratios_ok else ERRATUM, category="" if ratios_ok else "typo",
                         corrected=None if ratios_ok else [round(ev["A_over_B"], 5), tab.A_over_C],
                         corrected_from="" if ratios_ok else "A/B recomputed from the printed A and B and rounded as "
                                                             "printed (a ratio of two printed values)",
                         explanation="" if ratios_ok else (
                             f"A/B = {tab.A:g}/{tab.B:g} = {ev['A_over_B']:.6g}, printed {tab.A_over_B} (transposed digits); "
                             f"A/C agrees.")))
        out.append(Entry(f"dm:T{n}.L2", f"Table {n}: L2 equals that of the stable point of Table {tab.of_table}",
                         [ev["L2_source"]], [tab.L2], kind="value", tolerance=5e-6,
                         derived_from_print=f"two printed tables against each other: Table {n} and the stable point "
                                            f"of Table {tab.of_table}"))
        jd = ev["J2_from_source_deg"]
        out.append(Entry(
            f"dm:T{n}.J2", f"Table {n}: cos J2 against L1/L2 of the stable point of Table {tab.of_table}",
            [ev["cosJ2_source"]], [math.cos(math.radians(tab.J2_deg))], kind="value", tolerance=5e-3, verdict=ERRATUM,
            category="genuine",
            explanation=(f"cos J2 = L1/L2 = {ev['cosJ2_source']:.6g} in Table {tab.of_table}" +
                         (" has no real solution" if jd is None else f" gives J2 = {jd:.4g} deg") +
                         f"; Table {n} prints J2 = {tab.J2_deg} deg (cos = {math.cos(math.radians(tab.J2_deg)):.4g}). "
                         "J2 in [0, 180] deg by (A.14); a negative J2 is outside the Andoyer range.")))
    # no regular equilibrium exists in the stated model (a theorem, checked symbolically)
    Tr = HM.rotational_kinetic_energy()
    dT = sp.factor(sp.diff(Tr, L2).subs({sp.cos(2 * l1): sp.cos(l1) ** 2 - sp.sin(l1) ** 2}))
    out.append(Entry(
        "dm:sec7-equilibria", "Section 7: equilibria of (4) with L2 > 0 (the points of Tables 1, 3-8)",
        [sp.simplify(dT / L2)], [0], verdict=ERRATUM, category="genuine",
        corrected=[sp.sin(l1) ** 2 / A + sp.cos(l1) ** 2 / B], domain={**POS, l1: (0, 3)},
        assumptions="at a point where dF/dl2 = dF/dl3 = dF/dL3 = 0 (part of any equilibrium): derived "
                    "(dF/dL2)/L2 there; printed: the tables claim equilibria, i.e. dF/dL2 = 0",
        explanation=("No equilibrium with L2 > 0 exists for F = T_r + F1 on a frozen orbit, for any A, B, C, "
                     "orbit and l1. F1 depends on the attitude only through the orientation R_A; dF/dl2 = dF/dl3 = 0 "
                     "and dF/dL3 = F1_cI / L2 = 0 make F1 stationary along the three Euler-type directions (l2, "
                     "II2, l3) which, at fixed (l1, J2) and sin II2 != 0, span all of SO(3): so F1 is stationary on "
                     "SO(3), in particular dF1/dJ2 = 0, i.e. F1_cJ = 0. Then dF/dL2 = dT_r/dL2 - (cJ F1_cJ + cI F1_cI)/L2 "
                     "= dT_r/dL2 = L2 (sin^2 l1/A + cos^2 l1/B) > 0. The only equilibria are the Andoyer singularities "
                     "(L2 -> 0: the body at rest; sin J2 = 0 or sin II2 = 0). The numerical search of runtime/de_moraes "
                     "confirms it (no regular equilibrium from any start, tests/de_moraes/test_equilibria.py); the "
                     "printed points have L2/A up to 10^4 times the mean motion (entries dm:T*). The correction is the "
                     "derived (dF/dL2)/L2 at such points.")))
    # Table 10 against the tables it summarises
    counted = {}
    for tab in PR.EQUILIBRIUM_TABLES:
        c = counted.setdefault(tab.satellite, [0, 0, 0, 0])
        c[0] += 1
        c[1] += len(tab.labels)
        c[2] += tab.labels.count("Stable")
        c[3] += tab.labels.count("Unstable")
    for t in ("M", "S"):
        out.append(Entry(f"dm:T10.{t}", f"Table 10, type {t}: data sets, points, stable, unstable (against Tables 1, 3-8)",
                         [float(x) for x in counted[t]], [float(x) for x in PR.TABLE10[t][:4]], kind="value"))
    return out


def entries(progress):
    progress("de_moraes: Section 2 and Appendix (A.1)-(A.14)")
    out = section2_entries()
    progress("de_moraes: (A.11) group by group")
    out += comparisons_a11.entries()
    progress("de_moraes: Sections 3-6 (normal form)")
    out += section3_6_entries()
    progress("de_moraes: Section 7, Tables 1-10")
    out += section7_entries()
    progress(f"de_moraes: checking {len(out)} registry entries")
    for en in out:
        check(en)
    if not checks_enabled():
        # a build whose sides are not checked (the provenance guard's perturbed build) needs no report
        return out, {}
    notes = {
        "(A.11) reconstructed": comparisons_a11.reconstruction_markdown(),
        "Textual slips (no formula affected)": (
            "Section 6, condition 2 of the Kovalev-Savchenko theorem: '|k1| + |k3| <= 4' should read |k1| + |k2| "
            "(there is no k3). Section 4, (32): 'R4 = F4 - H4new' is called the resonant terms; by (31) "
            "F4 - H4new = {G4, H2} is the eliminated (non-resonant) part. Section 3 says l1 is cyclic 'since' A ~ B; "
            "exactly only for A = B (entry dm:l1-cyclic)."),
        "Checks that are tests, not entries": (
            "The Euler -> Andoyer map is canonical: the Jacobian M of (phi, theta, psi, p_phi, p_theta, p_psi) in "
            "(l1, l2, l3, L1, L2, L3) satisfies M^T J M = J (tests/de_moraes/test_geometry.py). The truncated series "
            "of F1 agrees with the exact potential (rotation matrices and a numerical Kepler solve) to O(e^(k+1)) "
            "(tests/de_moraes/test_series.py)."),
    }
    return out, notes
