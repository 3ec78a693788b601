"""Registry entries for Barkin & Elipe (1994): each derived formula against its printed
transcription (derive/printed/barkin_elipe.py).  The only module of this package that imports
the transcription.
"""
import sympy as sp

from ..core.registry import ERRATUM, Entry, check
from ..printed import barkin_elipe as PR
from . import harmonics, restricted as RS, unrestricted as UN
from .symbols import (C, G, I, P_omega, P_psi, R, S, a, beta, eps, m, m0, mu, n, p, p0,
                      p_k, psi, psi_k, r, r0, r_k, rho)

t_half = sp.Symbol("t", real=True)


def trig_rational(expr):
    """Rational form in t = tan(psi/2) (Weierstrass): makes trigonometric identities in psi
    decidable by polynomial arithmetic (multiple angles expanded first)."""
    e = sp.expand_trig(sp.expand(expr))
    return sp.together(e.subs({sp.sin(psi): 2 * t_half / (1 + t_half ** 2),
                               sp.cos(psi): (1 - t_half ** 2) / (1 + t_half ** 2)}))


def _rel_transform(positive):
    """Relations: positive symbols made explicit, psi rationalised."""
    rep = {s: sp.Symbol(str(s), positive=True) for s in positive}
    def tr(obj):
        out = []
        for rel in obj:
            out.append(rel.func(trig_rational(rel.lhs.xreplace(rep)), trig_rational(rel.rhs.xreplace(rep))))
        return out
    return tr


def _expr_trig(obj):
    return [sp.expand(sp.expand_trig(sp.expand(sp.sympify(o)))) for o in (obj if isinstance(obj, (list, tuple)) else [obj])]


def section2_entries():
    out = []
    prefactor = lambda k: G * m0 * m / rho * (R / rho) ** k
    derived = [prefactor(k) * harmonics.theta(k) for k in (3, 4, 5)]
    printed = PR.eq2_terms()
    out.append(Entry("be:eq2", "force function (2): the n = 3, 4, 5 terms of (1) at phi = 0, lambda = pi - psi",
                     derived, [printed[k] for k in (3, 4, 5)],
                     assumptions="paper coefficients C = (-1)^k C^K (symbols.py)", transform=_expr_trig))
    pairs = [(nn, k) for nn in range(0, 9) for k in range(nn // 2 + 1)]
    out.append(Entry("be:Pnk0", "P_n^{n-2k}(0) = (-1)^k (2n-2k)!/(2^n k! (n-k)!), n <= 8",
                     [harmonics.legendre_at_zero(nn, nn - 2 * k) for nn, k in pairs],
                     [PR.legendre_at_zero(nn, k) for nn, k in pairs],
                     assumptions="Legendre functions without the Condon-Shortley phase"))
    out.append(Entry(
        "be:W", "remainder W and P_{n,k} = (-1)^n P_n^{n-2k}(0), applied to n = 3..7, against (1)/(2)",
        [prefactor(k) * harmonics.theta(k) for k in range(3, 8)], [PR.W_term(k) for k in range(3, 8)],
        assumptions="the coefficients of (2) (the paper's convention for h0..h3, E3..E6)",
        verdict=ERRATUM, category="convention", transform=_expr_trig,
        corrected=[PR.W_term(k, P=lambda nn, j: PR.legendre_at_zero(nn, j)) for k in range(3, 8)],
        explanation=(
            "The two printed forms of the force function contradict each other for odd n. Eq. (2) (and "
            "everything built on it: (5)-(15), E3..E6, the tables) has the n = 3 and n = 5 coefficients "
            "+15, -3/2, ... = P_n^{n-2k}(0); the rule P_{n,k} = (-1)^n P_n^{n-2k}(0) printed with W gives "
            "their negatives. Deriving U from (1) with lambda = pi - psi decides: (2) is right if the "
            "Poinsot constants are built with Condon-Shortley-phase Legendre functions (C = (-1)^k C^K), "
            "and W/P_{n,k} are right with the no-phase functions of the printed P_n^{n-2k}(0) formula. "
            "In the convention of (2) the factor (-1)^n must be dropped (corrected form); even n agree.")))
    # C20, C22 and delta_k from a point-mass body (symbolic masses, fixed rational positions)
    ms = sp.symbols("m1:4", positive=True)
    pos = [(1, 2, 3), (-2, 1, sp.Rational(1, 2)), (sp.Rational(3, 2), -1, -2)]
    coeffs = harmonics.poinsot_constants(ms, pos, R, 2)
    M = sum(ms)
    A = sum(mi * (y ** 2 + z ** 2) for mi, (x, y, z) in zip(ms, pos))
    B = sum(mi * (x ** 2 + z ** 2) for mi, (x, y, z) in zip(ms, pos))
    Cm = sum(mi * (x ** 2 + y ** 2) for mi, (x, y, z) in zip(ms, pos))
    out.append(Entry(
        "be:C20-C22", "C_{2,0}, C_{2,2} of the Poinsot integrals in terms of the moments A, B, C",
        [sp.simplify(coeffs[(2, 0)][0]), sp.simplify(coeffs[(2, 2)][0])], list(PR.C20_C22(A, B, Cm, M)),
        assumptions="a body of three point masses m1, m2, m3 at fixed positions (xi, eta, zeta)",
        verdict=ERRATUM, category="typo", corrected=[-x for x in PR.C20_C22(A, B, Cm, M)],
        explanation=(
            "The Poinsot integrals of Section 2 give C_{2,0} = (A + B - 2C)/(2 m R^2) and C_{2,2} = "
            "(B - A)/(4 m R^2) (the classical MacCullagh relations, C_{2,0} = -J_2); the print has both "
            "signs reversed. Harmless here (A = B = C makes both zero), but a user computing C_{n,k} "
            "from the printed relations gets the wrong sign.")))
    out.append(Entry(
        "be:delta", "normalisation delta_k of the Poinsot integrals (k = 0..4)",
        [harmonics.poinsot_delta(4, k) for k in range(5)], [PR.delta(k) for k in range(5)],
        assumptions="delta_k read off the derived addition theorem of P_n", verdict=ERRATUM, category="typo",
        corrected=[2, 1, 1, 1, 1],
        explanation=(
            "Printed delta_0 = 2, delta_k = 0 (k >= 1): the integrals would divide by zero. The addition "
            "theorem (solved for its weights in harmonics.addition_theorem_weights) requires delta_k = 1 "
            "for k >= 1, i.e. the usual factor (2 - delta_{0k}).")))
    nmax = 6
    for planes, printed in PR.symmetry_zero_sets(nmax).items():
        universe = sorted({(t, nn, k) for t in "CS" for nn in range(nmax + 1) for k in range(nn + 1)})
        d = harmonics.symmetry_zeros(nmax, set(planes))
        out.append(Entry(f"be:symmetry-{len(planes)}", f"coefficients that vanish with the symmetry plane(s) {', '.join(planes)}",
                         [int(u in d) for u in universe], [int(u in printed) for u in universe],
                         assumptions=f"n <= {nmax}; parity of the Poinsot integrands"))
    return out


def section3_4_entries():
    out = []
    for k, eq_h, eq_m, eqid in ((3, PR.eq5(), PR.eq6(), "5"), (4, PR.eq9(), PR.eq10(), "9")):
        H = RS.hamiltonian(k, drop_constant=(k == 4))
        out.append(Entry(f"be:eq{eqid}", f"Hamiltonian of the restricted problem, harmonics of degree {k}",
                         H, eq_h, transform=_expr_trig,
                         assumptions="circular orbit rho = a" + ("; up to the constant C_{4,0} term" if k == 4 else "")))
        out.append(Entry(f"be:eq{int(eqid) + 1}", f"equations of motion ({int(eqid) + 1}) from the derived H ({eqid})",
                         list(RS.equations_of_motion(k)), list(eq_m), transform=_expr_trig))
    out.append(Entry("be:eq7", "conditions (7) applied to H of (5)", RS.conditions(3), PR.eq7(PR.eq5()),
                     transform=_expr_trig))
    ratio = {"c": RS.cpar, "s": RS.spar, "cc": RS.cc, "ss": RS.ss, "cs": RS.cs, "sc": RS.sc}
    # --- Table 3.1
    for psi_row, ((er, ev), stab) in PR.TABLE_31.items():
        sr = "c" if er == "s" else "s"
        value, margin = RS.lagrange_row(3, psi_row, er, sr)
        sign_sym = C(3, 3) if sr == "c" else S(3, 3)
        tag = sp.sstr(psi_row).replace("*", "")
        out.append(Entry(f"be:tab3.1-{tag}-existence", f"Table 3.1, psi = {tag}: existence", value, ev))
        out.append(Entry(f"be:tab3.1-{tag}-stability", f"Table 3.1, psi = {tag}: stability",
                         [sp.Gt(margin, 0)], [stab], kind="relations",
                         assumptions=f"{sign_sym} > 0 (hidden assumption: the print does not state it)",
                         transform=_rel_transform([sign_sym])))
    # --- Table 4.1
    for psi_row, ((er, ev), stab) in PR.TABLE_41.items():
        sr = {"ss": "cc", "cs": "sc"}[er]
        value, margin = RS.lagrange_row(4, psi_row, er, sr)
        tag = sp.sstr(psi_row).replace("*", "")
        out.append(Entry(f"be:tab4.1-{tag}-existence", f"Table 4.1, psi = {tag}: existence", value, ev))
        out.append(Entry(
            f"be:tab4.1-{tag}-stability", f"Table 4.1, psi = {tag}: stability",
            [sp.Gt(margin, 0)], [stab], kind="relations", verdict=ERRATUM, category="convention",
            assumptions="C_{4,4} > 0, the sign under which (11) and the text of Section 4.2 hold",
            transform=_rel_transform([C(4, 4)]), corrected=[_flip(stab)],
            explanation=(
                "The stability column of Table 4.1 contradicts Section 4.2: for psi = 0 the table says "
                "cc > 2, Section 4.2 (same Hamiltonian, S_{4,k} = 0) says the solution psi = 0 is stable "
                "for cc < 2, and likewise for the other rows. The derived condition (Hessian (7) positive "
                "definite) is margin = -dE4/dpsi > 0, which is proportional to C_{4,4}: with C_{4,4} > 0 "
                "it gives the inequalities of Section 4.2 (corrected form), with C_{4,4} < 0 exactly the "
                "printed table. The paper states neither sign. Confirmed by integrating (10) "
                "(tests/barkin_elipe/test_restricted.py).")))
    # --- Section 3.2
    E3, M3 = RS.existence_stability(3)
    two = {S(3, 1): 0, S(3, 3): 0, C(3, 1): 30 * RS.cpar * C(3, 3)}
    s32 = PR.sec32()
    out.append(Entry("be:sec3.2-existence", "Section 3.2: existence sin psi (3 - c - 4 sin^2 psi) = 0",
                     sp.expand(E3.subs(two) / (-30 * C(3, 3))), s32["existence"], transform=_expr_trig,
                     assumptions="S31 = S33 = 0; the derived E3 divided by -30 C33 (nonzero)"))
    out.append(Entry("be:sec3.2-stability", "Section 3.2: stability cos psi (3 - c - 12 sin^2 psi) > 0",
                     [sp.Gt(M3.subs(two), 0)], [s32["stability"]], kind="relations",
                     assumptions="C33 > 0 (hidden assumption)", transform=_rel_transform([C(3, 3)])))
    sinpsi = sp.Symbol("sinpsi", real=True)
    factor = sp.factor(sp.expand_trig(sp.expand(E3.subs(two) / (-30 * C(3, 3)))) / sp.sin(psi)).subs(sp.sin(psi), sinpsi)
    out.append(Entry("be:sec3.2-roots", "Section 3.2: sin psi = +-(1/2) sqrt(3 - c), for -1 <= c <= 3",
                     sorted(sp.solve(factor, sinpsi), key=sp.default_sort_key) + [sp.solve(sp.Eq(3 - RS.cpar, 4), RS.cpar)[0], 3],
                     sorted(s32["roots"], key=sp.default_sort_key) + list(s32["range"]),
                     assumptions="range: |sin psi| <= 1"))
    # --- (8), (12)
    for k, pr, eqid in ((3, PR.eq8(), "8"), (4, PR.eq12(), "12")):
        ex, mg = RS.reduced_conditions(k)
        out.append(Entry(f"be:eq{eqid}-existence", f"({eqid}) existence in Phi, phi, alpha", ex,
                         pr["existence"].subs({PR.Phi: RS.Phi, PR.phi_: RS.phi_, PR.alpha: RS.alpha}),
                         transform=_expr_trig, assumptions="amplitude-phase form, positive factor K1 removed"))
        out.append(Entry(f"be:eq{eqid}-stability", f"({eqid}) stability", [sp.Gt(mg, 0)],
                         [pr["stability"].subs({PR.Phi: RS.Phi, PR.phi_: RS.phi_, PR.alpha: RS.alpha})],
                         kind="relations"))
    # --- Section 4.2
    E4, M4 = RS.existence_stability(4)
    two4 = {S(4, 2): 0, S(4, 4): 0}
    s42 = PR.sec42()
    U4 = RS.potential(4).subs(two4)
    out.append(Entry("be:sec4.2-U", "Section 4.2: force function with S42 = S44 = 0",
                     sp.expand(U4 - U4.subs({C(4, 2): 0, C(4, 4): 0})), s42["U"], transform=_expr_trig,
                     assumptions="up to the constant C_{4,0} term"))
    cc42 = {C(4, 2): 28 * RS.cc * C(4, 4)}
    out.append(Entry("be:eq11-existence", "(11) existence sin 2psi (cc - 2 cos 2psi) = 0",
                     sp.expand(E4.subs(two4).subs(cc42) / (28 * C(4, 4))), s42["existence"].subs(PR.cc, RS.cc),
                     transform=_expr_trig, assumptions="S42 = S44 = 0; derived E4 divided by 28 C44"))
    out.append(Entry("be:eq11-stability", "(11) stability 2 + cc cos 2psi - 4 cos^2 2psi < 0",
                     [sp.Gt(M4.subs(two4).subs(cc42), 0)], [s42["stability"].subs(PR.cc, RS.cc)], kind="relations",
                     assumptions="C44 > 0 (hidden assumption)", transform=_rel_transform([C(4, 4)])))
    for tag, at, key in (("0", 0, "stable_0"), ("pi/2", sp.pi / 2, "stable_pi2")):
        out.append(Entry(f"be:sec4.2-{tag}", f"Section 4.2: stability of psi = {tag}",
                         [sp.Gt(sp.expand(M4.subs(two4).subs(cc42).subs(psi, at)), 0)], [s42[key].subs(PR.cc, RS.cc)],
                         kind="relations", assumptions="C44 > 0", transform=_rel_transform([C(4, 4)])))
    return out


def _flip(rel):
    """a < b -> a > b and vice versa (the documented correction of Table 4.1)."""
    return {sp.StrictLessThan: sp.StrictGreaterThan, sp.StrictGreaterThan: sp.StrictLessThan}[type(rel)](rel.lhs, rel.rhs)


def _paper(expr):
    """e/d symbols of the series engine -> the paper's E_n, D_3."""
    return sp.expand(sp.sympify(expr).xreplace(UN.paper_E_substitution()))


def section5_entries(progress):
    out = []
    W = PR.W
    eqs = UN.equilibrium_equations(5, W=W)
    Wr, Wp = sp.symbols("W_rho W_psi", real=True)

    def w_symbols(obj):
        return _expr_trig([o.subs({sp.Derivative(W, rho): Wr, sp.Derivative(W, psi): Wp}) for o in obj])
    out.append(Entry("be:eq14", "equilibrium equations (14): dH/dP_psi, dH/drho, dH/dpsi",
                     eqs[1:], PR.eq14(), transform=w_symbols,
                     assumptions="harmonics 3..5 explicit, the rest in W(rho, psi); OCR repairs in REPAIRS"))
    fo = UN.fgh_by_order(6)
    pr = PR.eq15()
    for name, (fn, k) in {"f0": ("f", 0), "f2": ("f", 2), "g0": ("g", 0), "g3": ("g", 3), "g4": ("g", 4),
                          "h0": ("h", 0), "h1": ("h", 1), "h2": ("h", 2), "h3": ("h", 3)}.items():
        out.append(Entry(f"be:eq15-{name}", f"(15): {name}", fo[fn][k], pr[name], transform=_expr_trig,
                         assumptions={"f": "f = (dH/dP_psi)/n",
                                      "g": "g = (dH/drho)/(mu n^2 a r) on f = 0 (as the paper's g0 requires)",
                                      "h": "h = -(dH/dpsi)/(3 G m0 m R^3/(2 rho^4))"}[fn]))
    progress("barkin-elipe: series expansions (orders 0..3)")
    sym_base = UN.expanded_system(3, base=(p0, r0))
    red = UN.expanded_system(3)
    gen_pr, red_pr = PR.expansions_general(), PR.expansions_reduced()
    for label, derived, printed, extra in (("general", sym_base, gen_pr, {}),
                                           ("reduced", red, red_pr, {UN.e_sym(3, 0): 0})):
        for name, ser in zip("fgh", derived):
            d = [_paper(c.xreplace(extra)) for c in ser]
            kwargs = {}
            if name == "h":
                fix = {PR.psi1 * PR.psi2 * PR.dE3: PR.psi1 * PR.psi2 * PR.d2E3}
                corrected = list(printed[name][:3]) + [sp.expand(printed[name][3]) - PR.psi1 * PR.psi2 * PR.dE3
                                                        + PR.psi1 * PR.psi2 * PR.d2E3]
                kwargs = dict(verdict=ERRATUM, category="typo", corrected=corrected, explanation=(
                    "In the eps^3 coefficient of h the term psi_1 psi_2 multiplies dE_3/dpsi_0; Taylor's "
                    "formula (18) gives the second derivative d^2E_3/dpsi_0^2 (the product of the first-order "
                    "increments psi_1 and psi_2 comes with the second derivative). Both printings of h "
                    "(general and with r0 = p0 = 1) have it; the printed psi_3 is computed with the right "
                    "term (it contains E_4 E_5 d^2E_3 with coefficient 30, from psi_1 psi_2 E_3'')."))
            out.append(Entry(f"be:expansion-{name}-{label}", f"{name} expanded in eps through eps^3 ({label})",
                             d, [sp.sympify(x) for x in printed[name]],
                             assumptions=("base point (p0, r0, psi0) symbolic" if label == "general"
                                          else "r0 = p0 = 1, h0(psi0) = 0"), **kwargs))
    progress("barkin-elipe: series solution to order 3")
    sol = {k: _paper(v) for k, v in UN.series_solution(3).items()}
    e19 = PR.eq19()
    out.append(Entry("be:eq19", "(19): first order p1, r1, psi1", [sol[x] for x in e19], list(e19.values())))
    sys2 = [_paper(s[2].xreplace({UN.e_sym(3, 0): 0, p_k(1): 0, r_k(1): 0})) for s in red]
    out.append(Entry("be:order2-system", "second-order system", sys2, PR.order2_system(),
                     assumptions="p1 = r1 = 0"))
    o2 = PR.order2_solution()
    out.append(Entry("be:order2", "p2, r2, psi2", [sol[x] for x in o2], list(o2.values())))
    o3 = PR.order3_solution()
    out.append(Entry("be:p3-r3", "p3, r3", [sol[p_k(3)], sol[r_k(3)]], [o3[p_k(3)], o3[r_k(3)]]))
    dE3, E4, E6, dE4 = PR.dE3, PR.E4, PR.E6, PR.dE4
    psi3_fixed = -10 / (3 * dE3 ** 5) * sp.expand(
        sp.expand(o3[psi_k(3)] * (-3 * dE3 ** 5 / 10))
        - 6 * beta * E4 * dE3 ** 4 + 42 * E6 * dE3 ** 4
        + 450 * E4 ** 2 * dE3 * PR.d2E3 - 450 * E4 ** 2 * dE3 * PR.d2E3 * dE4)
    out.append(Entry(
        "be:psi3", "psi3 (third order), in terms of E3..E6 and their derivatives",
        sol[psi_k(3)], o3[psi_k(3)], verdict=ERRATUM, category="genuine", corrected=psi3_fixed,
        explanation=(
            "Three differences, each traced: (i) the beta term: the printed bracket has 12 beta E4 (E3')^4, "
            "the derivation 6 beta E4 (E3')^4. It comes only from -10 r2 E4 in the eps^3 coefficient of h "
            "with r2 = -2 beta, both printed by the paper itself, giving psi3 = -20 beta E4/E3' + ... , i.e. "
            "6 in the bracket; (ii) the term 140 E6 of that same coefficient (the sixth harmonics) is "
            "missing from the printed psi3: the derivation has 42 E6 (E3')^4 in the bracket "
            "(-10/3 * 42 = -140); (iii) the term -450 E4^2 E3' E3'' lacks the factor dE4/dpsi0 (every "
            "other term has the weight of psi3; this one does not). With exactly these three repairs "
            "the print equals the derivation (checked); the derived psi3 is confirmed numerically by the "
            "convergence test (tests/barkin_elipe/test_series.py).")))
    # --- Jacobian and bifurcation (Section 5)
    js = PR.jacobian_statements()
    f0, g0 = UN.fgh_by_order(4)["f"][0], UN.fgh_by_order(4)["g"][0]
    J = sp.Matrix([[sp.diff(f0, p), sp.diff(f0, r)], [sp.diff(g0, p), sp.diff(g0, r)]]).subs({p: 1, r: 1})
    E3, M3 = RS.existence_stability(3)
    out.append(Entry("be:Delta", "Section 5: Delta_1 = 1 and dh0/dpsi0", [J.det(), -M3], [js["Delta1"], js["dh0"]],
                     transform=_expr_trig))
    ex3, mg3 = RS.reduced_conditions(3)
    out.append(Entry("be:Delta-reduced", "Section 5: cos Phi + 3 alpha cos(3 Phi + phi) != 0", -mg3,
                     js["reduced"].subs({PR.Phi: RS.Phi, PR.phi_: RS.phi_, PR.alpha: RS.alpha}), transform=_expr_trig))
    for k, key, sd in ((3, "bifurcation", js), (4, "bifurcation", PR.sec52())):
        lhs, rhs = sd[key]
        pr_rel = (rhs - lhs).subs({PR.Phi: RS.Phi, PR.phi_: RS.phi_})
        out.append(Entry(f"be:bifurcation-{k}", f"bifurcation relation {'3' if k == 3 else '2'} tan Phi = tan({k if k == 3 else 2} Phi + phi)",
                         RS.bifurcation_relation(k), pr_rel,
                         transform=lambda e: [sp.simplify(sp.expand_trig(sp.sympify(x).rewrite(sp.cos))) for x in (e if isinstance(e, list) else [e])],
                         assumptions="alpha eliminated between existence and the vanishing Jacobian"))
    # --- Section 5.2
    s52 = PR.sec52()
    E4f, M4 = RS.existence_stability(4)
    out.append(Entry("be:sec5.2-Delta", "Section 5.2: the Jacobian condition (dh1/dpsi, halved)", -M4 / 2, s52["dh1"],
                     transform=_expr_trig))
    ex4, mg4 = RS.reduced_conditions(4)
    out.append(Entry("be:sec5.2-Delta-reduced", "Section 5.2: cos Phi + 2 alpha cos(2 Phi + phi) != 0", -mg4,
                     s52["reduced"].subs({PR.Phi: RS.Phi, PR.phi_: RS.phi_, PR.alpha: RS.alpha}), transform=_expr_trig))
    vals = {}
    for nn in (4, 5):
        vals.update(UN.harmonic_values(nn, 2))
    out.append(Entry("be:sec5.2-psi1", "Section 5.2: first-order psi1 with the third harmonics zero",
                     UN.psi1_without_third_harmonics().xreplace(vals), s52["psi1"], transform=_expr_trig,
                     assumptions="C_{3,k} = S_{3,k} = 0; psi0 a root of h1"))
    # --- stability (20)-(23)
    A11, A12, A22 = UN.stability_quadratic_form(6)
    U = harmonics.force_function(6)
    Urr, Urp, Upp = sp.diff(U, rho, 2), sp.diff(U, rho, psi), sp.diff(U, psi, 2)
    pr21 = PR.eq21(Urr, Urp, Upp)
    # the documented repair of the printed A11: m -> mu, and the lost factor 1/(mu rho^2 + I) on
    # its first term (A12, A22 as printed)
    corr21 = (((pr21[0] + Urr).subs(m, mu)) / (mu * rho ** 2 + I) - Urr, pr21[1], pr21[2])
    out.append(Entry(
        "be:eq21", "(21): A11, A12, A22", [A11, A12, A22], list(pr21), verdict=ERRATUM, category="typo",
        corrected=list(corr21), assumptions="on f = 0; harmonics 3..6",
        explanation=(
            "A12 and A22 agree. The printed A11 = mu P_psi^2 (3 m rho^2 - I)/I^2 - U_rhorho is not even "
            "dimensionally homogeneous (kg^2 m^2 s^-2 against kg s^-2). Completing the square in "
            "P_psi (Schur complement of the Hessian of (4)) on f = 0 gives A11 = mu P_psi^2 (3 mu rho^2 - I)"
            "/(I^2 (mu rho^2 + I)) - U_rhorho: the denominator mu rho^2 + I is lost and m stands for mu.")))
    p22 = PR.eq22(7)
    U7 = harmonics.force_function(7)
    out.append(Entry(
        "be:eq22", "(22): second derivatives of U, harmonics up to n = 7",
        [sp.diff(U7, rho, 2), sp.diff(U7, psi, 2), sp.diff(U7, rho, psi)], list(p22),
        verdict=ERRATUM, category="convention", transform=_expr_trig,
        corrected=list(PR.eq22(7, P=lambda nn, j: PR.legendre_at_zero(nn, j))),
        assumptions="the coefficients of (2)",
        explanation=("Same sign conflict as for W: the sums use P_{n,k} = (-1)^n P_n^{n-2k}(0), which "
                     "reverses the odd-n terms relative to (2), (14), (15). With P_n^{n-2k}(0) (corrected) "
                     "they are the derivatives of (2).")))
    # (23)
    nd = UN.nondimensional_stability(6)
    lim11 = sp.limit(nd[0].subs({p: 1, r: 1}), eps, 0) * mu * n ** 2
    pr23 = PR.eq23()
    printed_lhs = sp.expand(pr23["first_lhs"].subs(rho, a).subs(G, mu * n ** 2 * a ** 3 / (m * m0)))
    out.append(Entry(
        "be:eq23-first", "(23): A11 at eps = 0", lim11, printed_lhs, verdict=ERRATUM, category="typo",
        # the documented repair: the Kepler term of U_rhorho is 2 G m m0/rho^3 (G -> 2 G in the print)
        corrected=sp.expand(pr23["first_lhs"].subs(G, 2 * G).subs(rho, a).subs(G, mu * n ** 2 * a ** 3 / (m * m0))),
        assumptions="rho = a, P_psi = I n, G m m0 = mu n^2 a^3",
        explanation=("Printed '3 mu n^2 - G m m0/rho^3 = mu n^2': the left side is 2 mu n^2. The Kepler "
                     "term of U_rhorho is 2 G m m0/rho^3 (the second derivative of 1/rho), so "
                     "3 mu n^2 - 2 G m m0/rho^3 = mu n^2 (corrected; the conclusion A11 > 0 stands).")))
    lead22 = sp.expand(sp.limit(nd[2] / eps ** 3, eps, 0).subs(r, 1))
    out.append(Entry(
        "be:eq23-second", "(23): A22 > 0 at leading order", [sp.Gt(lead22, 0)], [pr23["second"]],
        kind="relations", verdict=ERRATUM, category="convention", corrected=[_flip(pr23["second"])],
        transform=_rel_transform([]),
        explanation=("In the coefficients of (2), A22 = -U_psipsi > 0 reads (C31 cos psi0 - S31 sin psi0) - 90 "
                     "(C33 cos 3psi0 - S33 sin 3psi0) < 0; the print has '> 0', which is the form the odd-n "
                     "sign of (22) produces. The paper says (23) coincides with (8); it does only with '< 0' "
                     "(entry be:eq23-eq8).")))
    ex_red = RS.reduced_conditions(3)[1]
    amp, angles, scale = RS.reduced_substitution(3)
    out.append(Entry("be:eq23-eq8", "(23) (corrected) coincides with the stability condition (8)",
                     [sp.Gt(sp.simplify(lead22.subs(amp).subs(angles) / (sp.Rational(3, 2) * scale)), 0)],
                     [PR.eq8()["stability"].subs({PR.Phi: RS.Phi, PR.phi_: RS.phi_, PR.alpha: RS.alpha})],
                     kind="relations", transform=lambda rels: [x.func(sp.simplify(sp.expand_trig(sp.expand(x.lhs))), sp.expand_trig(x.rhs)) for x in rels],
                     assumptions="amplitude-phase substitution of Section 3.3"))
    return out


def entries(progress):
    out = section2_entries()
    progress("barkin-elipe: restricted problem (Sections 3, 4)")
    out += section3_4_entries()
    progress("barkin-elipe: unrestricted problem (Section 5)")
    out += section5_entries(progress)
    out += structural_entries()
    progress(f"barkin-elipe: checking {len(out)} registry entries")
    for e in out:
        check(e)
    notes = {"Conventions": (
        "psi: angle from the radius vector to the body axis xi; lambda = pi - psi. Legendre functions "
        "without the Condon-Shortley phase in (1) and the Poinsot integrals (C^K); the paper's (2), "
        "(5)-(15) and the tables use C = (-1)^k C^K. The generated kernels take the paper's C, S. "
        "mu is the reduced mass. Hidden assumptions found: Table 3.1 needs C33 > 0 (rows 0, pi) and "
        "S33 > 0 (rows pi/2, 3pi/2); (11) and Section 4.2 need C44 > 0; Table 4.1 is right for C44 < 0."),
        "Not compared (definitions)": (
        "(1) is the starting point of the derivation (the force function as a harmonic series); it "
        "is checked numerically: with the Poinsot constants of point-mass bodies it reproduces their "
        "exact potential, the error falling with the degree (tests/barkin_elipe/test_harmonics.py). "
        "(16) is the series ansatz of the recursive solver; the solver's results are compared with "
        "(19), p2, r2, psi2, p3, r3, psi3 and checked against a 40-digit numerical solution of (15) "
        "(observed orders k + 1 for k = 1..5, tests/barkin_elipe/test_series.py)."),
        "Textual slips (no formula affected)": (
        "Section 5.1 says (23) coincides with the conditions (8) 'obtained for the unrestricted "
        "problem'; (8) belongs to the restricted problem. Section 5.2 says 'equations (5) for the "
        "equilibria become (24)'; the equations meant are (15). Section 2 calls the plane O xi eta "
        "a plane of 'dynamical' symmetry; the restrictions listed are those of a plane of symmetry "
        "of the density (checked on point-mass bodies). Fig. 4's values of alpha~ are not given in "
        "the text; runtime/barkin_elipe/figures.py uses those of Fig. 2.")}
    return out, notes


def structural_entries():
    """(3), (4), (13), (17), (18), (20), (24)."""
    out = []
    th, nu_, Pth, Pnu = PR.theta_, PR.nu_, PR.P_theta, PR.P_nu
    T, vel = UN.kinetic_energy(th, nu_)
    Tp, velp = PR.kinetic_energy()
    out.append(Entry("be:T", "Section 2: kinetic energy T = mu/2 (rhodot^2 + rho^2 thetadot^2) + I/2 nudot^2",
                     T, Tp.xreplace(dict(zip(velp, vel))),
                     assumptions="two bodies about their barycentre, mu = m m0/(m + m0), planar rotation nu"))
    Prho = UN.P_rho
    # Legendre transform of T (the potential part -U(rho, nu - theta) is velocity-free)
    moms = [sp.diff(T, v) for v in vel]
    sol = sp.solve([sp.Eq(Pm, mm) for Pm, mm in zip((Prho, Pth, Pnu), moms)], vel, dict=True)[0]
    H3 = sp.simplify((sum(Pm * v for Pm, v in zip((Prho, Pth, Pnu), vel)) - T).subs(sol)) - PR.Uf(rho, nu_ - th)
    Usym = sp.Symbol("U_value", real=True)

    def u_value(obj):
        """U(., .) is an undetermined function here: one symbol for its value."""
        return [sp.sympify(o).replace(PR.Uf, lambda *a: Usym) for o in (obj if isinstance(obj, list) else [obj])]
    out.append(Entry("be:eq3", "Hamiltonian (3) from the kinetic energy T (Legendre transform)", H3, PR.eq3(),
                     transform=u_value))
    # canonical transformation by the generating function F2 = (nu - theta) P_psi + theta P_omega
    F2 = (nu_ - th) * P_psi + th * P_omega
    rel = {Pnu: sp.diff(F2, nu_), Pth: sp.diff(F2, th)}        # P_nu = P_psi, P_theta = P_omega - P_psi
    ct = PR.canonical_transformation()
    out.append(Entry("be:canonical", "the canonical transformation to (rho, omega, psi): P_nu, P_theta from F2",
                     [rel[Pnu], rel[Pth]],
                     [sp.solve(sp.Eq(P_psi, ct["P_psi"]), Pnu)[0], sp.solve(sp.Eq(P_omega, ct["P_omega"]), Pth)[0].subs(Pnu, P_psi)],
                     assumptions="generating function F2 = (nu - theta) P_psi + theta P_omega"))
    H4 = H3.subs(rel)                 # the derived (3), not the print
    H4 = H4.subs(PR.Uf(rho, nu_ - th), PR.Uf(rho, psi))
    out.append(Entry("be:eq4", "Hamiltonian (4) after the transformation", sp.expand(H4), sp.expand(PR.eq4_with_U()),
                     transform=u_value))
    eqs = UN.equilibrium_equations(4)
    out.append(Entry("be:eq13", "(13): dH/dP_rho = 0 gives P_rho = 0", sp.solve(eqs[0], Prho)[0], PR.eq13_first()))
    f0, g0 = UN.fgh_by_order(4)["f"][0], UN.fgh_by_order(4)["g"][0]
    z = sp.solve([f0, g0], [p, r], dict=True)
    out.append(Entry("be:eq17", "(17): zero-order solution r0 = p0 = 1 (the positive root)",
                     [z[0][r], z[0][p]], [PR.eq17()["r0"], PR.eq17()["p0"]],
                     assumptions="p, r > 0 (the only solution)"))
    # (18): the engine's Taylor composition against the printed expansion
    x1, y1, x2, y2, x0, y0 = PR.x1_, PR.y1_, PR.x2_, PR.y2_, PR.x0_, PR.y0_
    X, Y = sp.symbols("X Y")
    # a generic polynomial stands for F: its Taylor coefficients are the derivatives at (x0, y0)
    cs = sp.symbols("a0:6")
    Fp = cs[0] + cs[1] * X + cs[2] * Y + cs[3] * X ** 2 + cs[4] * X * Y + cs[5] * Y ** 2
    ser = sp.expand(Fp.subs({X: x0 + eps * x1 + eps ** 2 * x2, Y: y0 + eps * y1 + eps ** 2 * y2}))
    derived = [ser.coeff(eps, k) for k in range(3)]
    out.append(Entry("be:eq18", "(18): expansion of F(x0 + eps x1 + ..., y0 + eps y1 + ...) through eps^2",
                     derived, [_eval_derivs(c, Fp, X, Y, x0, y0) for c in PR.eq18()],
                     assumptions="F a generic quadratic (exact through eps^2)"))
    # (20): Sylvester's criterion for the 2x2 form [[A11, A12], [A12, A22]]
    A11s, A12s, A22s = sp.symbols("A11 A12 A22", real=True)
    M = sp.Matrix([[A11s, A12s], [A12s, A22s]])
    out.append(Entry("be:eq20", "(20): positive definiteness of the quadratic form (leading minors)",
                     [sp.Gt(M[0, 0], 0), sp.Gt(M.det(), 0)], PR.eq20(A11s, A12s, A22s),
                     kind="relations"))
    # (24): third harmonics zero; h divided by eps
    fo = UN.fgh_by_order(6)
    zero3 = {C(3, k): 0 for k in (1, 3)} | {S(3, k): 0 for k in (1, 3)}
    pr24 = PR.eq24()
    d24 = [fo["f"][0], fo["f"][2], fo["g"][0], sp.expand(fo["g"][3].xreplace(zero3)), fo["g"][4],
           fo["h"][1], fo["h"][2], fo["h"][3]]
    p24 = [pr24["f"][0], pr24["f"][2], pr24["g"][0], 0, pr24["g"][4], pr24["h"][0], pr24["h"][1], pr24["h"][2]]
    out.append(Entry("be:eq24", "(24): the equations with the third harmonics zero (g3 = 0, h/eps)",
                     d24, p24, transform=_expr_trig, assumptions="C_{3,k} = S_{3,k} = 0"))
    return out


def _eval_derivs(c, Fp, X, Y, x0, y0):
    """Printed (18) term with F replaced by the generic polynomial Fp (derivatives evaluated)."""
    rep = {}
    for d in c.atoms(sp.Derivative):
        vars_ = [v for v, k in d.variable_count for _ in range(k)]
        e = Fp
        for v in vars_:
            e = sp.diff(e, X if v == x0 else Y)
        rep[d] = e.subs({X: x0, Y: y0})
    c = c.xreplace(rep)
    return sp.expand(c.xreplace({PR.Ff(x0, y0): Fp.subs({X: x0, Y: y0})}))
