"""Appendix (A.11), group by group: the printed reading against the derived h1, and the
reconstructed (A.11).  With comparisons.py, the only modules that see the print.

Method.  The printed groups (derive.printed.de_moraes.A11_LINES) and the derived h1 (first order
in e, derive.de_moraes.potential) are both brought to the canonical Fourier form of
derive.de_moraes.fourier_terms: {(power of e, argument k): reduced coefficient}.  A group is
compared on its *families* (the argument without the mean anomaly, fourier_terms.family): all
derived terms of those families, at e^0 and e^1, against all printed terms of the group.  Each
difference is a coefficient that differs, a term printed but not derived (spurious) or derived
but not printed (missing).  RECONSTRUCTED holds the corrected groups in the paper's notation;
each must equal the derived families exactly, and together with the group that the print lost
they must give the derived h1 term for term (checked).
"""
from __future__ import annotations

import functools

import sympy as sp

from ..core.registry import ERRATUM, MATCH, Entry, checks_enabled
from ..printed import de_moraes as PR
from . import fourier_terms as FT
from . import geometry, potential
from .symbols import ANGLE_NAMES, II2, J2, g, h, i_orb, l, l2, l3

Rat, cos, sin = sp.Rational, sp.cos, sp.sin
theta, theta2 = cos(i_orb), cos(II2)
P2 = (3 * cos(J2) ** 2 - 1) / 2


# ------------------------------------------------------------------ the corrected groups

def _sum_eps(fn):
    return [t for eps in (1, -1) for t in fn(eps)]


def _sum_eps_delta(fn):
    return [t for eps in (1, -1) for delta in (1, -1) for t in fn(eps, delta)]


def _secular(terms):
    """{1 + 3e cos l} [sum c cos X]: (a/r)^3 = 1 + 3e cos l + O(e^2)."""
    out = list(terms)
    for c, p, X in terms:
        out += [(Rat(3, 2) * c, p + 1, X + l), (Rat(3, 2) * c, p + 1, X - l)]
    return out


def _periodic(c, X):
    """c [cos(2l + 2g + X) + e (-1/2 cos(l + 2g + X) + 7/2 cos(3l + 2g + X))]: the first-order
    Hansen series of (a/r)^3 cos(2f + ...)."""
    return [(c, 0, 2 * l + 2 * g + X), (-Rat(1, 2) * c, 1, l + 2 * g + X), (Rat(7, 2) * c, 1, 3 * l + 2 * g + X)]


#: group -> (LaTeX of the corrected group, its terms).  Group "2a" is the family the print lost.
RECONSTRUCTED = {
    "1-2": (r"\{1 + 3e\cos l\}\, P_2(L_1/L_2) \Big[-\tfrac12 + \tfrac38(1 + \theta^2 + \theta_2^2 - 3\theta^2\theta_2^2)"
            r" - \tfrac38 \sin 2i \sin 2II_2 \cos(h - l_3) - \tfrac38 \sin^2 i \sin^2 II_2 \cos(2h - 2l_3)\Big]",
            lambda: _secular([(P2 * (Rat(-1, 2) + Rat(3, 8) * (1 + theta ** 2 + theta2 ** 2 - 3 * theta ** 2 * theta2 ** 2)), 0, sp.S.Zero),
                              (-Rat(3, 8) * P2 * sin(2 * i_orb) * sin(2 * II2), 0, h - l3),
                              (-Rat(3, 8) * P2 * sin(i_orb) ** 2 * sin(II2) ** 2, 0, 2 * h - 2 * l3)])),
    "3": (r"\{1 + 3e\cos l\} \Big[-\tfrac{3}{16}(1 - 3\theta^2)\sin 2II_2 \sin 2J_2 \cos l_2"
          r" + \tfrac{3}{16}(1 - 3\theta^2)\sin^2 II_2 \sin^2 J_2 \cos 2l_2\Big]",
          lambda: _secular([(-Rat(3, 16) * (1 - 3 * theta ** 2) * sin(2 * II2) * sin(2 * J2), 0, l2),
                            (Rat(3, 16) * (1 - 3 * theta ** 2) * sin(II2) ** 2 * sin(J2) ** 2, 0, 2 * l2)])),
    "4": (r"\{1 + 3e\cos l\} \sum_\epsilon \tfrac{3}{16}\sin 2i\,(1 + \epsilon\theta_2)(1 - 2\epsilon\theta_2)\sin 2J_2 \cos(h - l_3 - \epsilon l_2)",
          lambda: _secular(_sum_eps(lambda eps: [(Rat(3, 16) * sin(2 * i_orb) * (1 + eps * theta2) * (1 - 2 * eps * theta2)
                                                  * sin(2 * J2), 0, h - l3 - eps * l2)]))),
    "2a": (r"\{1 + 3e\cos l\} \sum_\epsilon \epsilon\,\tfrac{3}{16}\sin 2i \sin II_2 (1 + \epsilon\theta_2)\sin^2 J_2 \cos(h - l_3 - 2\epsilon l_2)",
           lambda: _secular(_sum_eps(lambda eps: [(eps * Rat(3, 16) * sin(2 * i_orb) * sin(II2) * (1 + eps * theta2)
                                                   * sin(J2) ** 2, 0, h - l3 - 2 * eps * l2)]))),
    "5": (r"\{1 + 3e\cos l\} \sum_\epsilon \epsilon\,\tfrac{3}{16}\sin^2 i \sin II_2 (1 - \epsilon\theta_2)\sin 2J_2 \cos(2h - 2l_3 + \epsilon l_2)",
          lambda: _secular(_sum_eps(lambda eps: [(eps * Rat(3, 16) * sin(i_orb) ** 2 * sin(II2) * (1 - eps * theta2)
                                                  * sin(2 * J2), 0, 2 * h - 2 * l3 + eps * l2)]))),
    "6": (r"-\{1 + 3e\cos l\} \sum_\epsilon \tfrac{3}{32}\sin^2 i\,(1 - \epsilon\theta_2)^2 \sin^2 J_2 \cos(2h - 2l_3 + 2\epsilon l_2)",
          lambda: _secular(_sum_eps(lambda eps: [(-Rat(3, 32) * sin(i_orb) ** 2 * (1 - eps * theta2) ** 2 * sin(J2) ** 2,
                                                  0, 2 * h - 2 * l3 + 2 * eps * l2)]))),
    "7-8": (r"P_2(L_1/L_2)\, \tfrac38 \sin^2 i\,(1 - 3\theta_2^2)\Big[\cos(2l + 2g) + e\big(-\tfrac12\cos(l + 2g) + \tfrac72\cos(3l + 2g)\big)\Big]",
            lambda: _periodic(P2 * Rat(3, 8) * sin(i_orb) ** 2 * (1 - 3 * theta2 ** 2), sp.S.Zero)),
    "9": (r"P_2(L_1/L_2) \sum_\epsilon \epsilon\,\tfrac38 \sin i\,(1 + \epsilon\theta)\sin 2II_2 \big[\cos(2l + 2g + \epsilon(h - l_3)) + e(\dots)\big]",
          lambda: _sum_eps(lambda eps: _periodic(eps * P2 * Rat(3, 8) * sin(i_orb) * (1 + eps * theta) * sin(2 * II2),
                                                 eps * (h - l3)))),
    "10": (r"-P_2(L_1/L_2) \sum_\epsilon \tfrac{3}{16}(1 + \epsilon\theta)^2 \sin^2 II_2 \big[\cos(2l + 2g + \epsilon(2h - 2l_3)) + e(\dots)\big]",
           lambda: _sum_eps(lambda eps: _periodic(-P2 * Rat(3, 16) * (1 + eps * theta) ** 2 * sin(II2) ** 2,
                                                  eps * (2 * h - 2 * l3)))),
    "11": (r"\sum_\epsilon \tfrac{9}{32}\sin^2 i \sin 2II_2 \sin 2J_2 \big[\cos(2l + 2g + \epsilon l_2) + e\big(-\tfrac12\cos(l + 2g + \epsilon l_2) + \tfrac72\cos(3l + 2g + \epsilon l_2)\big)\big]",
           lambda: _sum_eps(lambda eps: _periodic(Rat(9, 32) * sin(i_orb) ** 2 * sin(2 * II2) * sin(2 * J2), eps * l2))),
    "12": (r"-\sum_{\epsilon\delta} \epsilon\,\tfrac{3}{16}\sin i\,(1 + \epsilon\theta)(1 - \delta\theta_2)(1 + 2\delta\theta_2)\sin 2J_2 \big[\cos(2l + 2g + \epsilon(h - l_3) + \epsilon\delta l_2) + e(\dots)\big]",
           lambda: _sum_eps_delta(lambda eps, delta: _periodic(
               -eps * Rat(3, 16) * sin(i_orb) * (1 + eps * theta) * (1 - delta * theta2) * (1 + 2 * delta * theta2) * sin(2 * J2),
               eps * (h - l3) + eps * delta * l2))),
    "13": (r"\sum_{\epsilon\delta} \delta\,\tfrac{3}{32}\sin II_2 (1 + \epsilon\theta)^2 (1 - \delta\theta_2)\sin 2J_2 \big[\cos(2l + 2g + \epsilon(2h - 2l_3) + \epsilon\delta l_2) + e(\dots)\big]",
           lambda: _sum_eps_delta(lambda eps, delta: _periodic(
               delta * Rat(3, 32) * sin(II2) * (1 + eps * theta) ** 2 * (1 - delta * theta2) * sin(2 * J2),
               eps * (2 * h - 2 * l3) + eps * delta * l2))),
    "14": (r"-\sum_\epsilon \tfrac{9}{32}\sin^2 i \sin^2 II_2 \sin^2 J_2 \big[\cos(2l + 2g + 2\epsilon l_2) + e(\dots)\big]",
           lambda: _sum_eps(lambda eps: _periodic(-Rat(9, 32) * sin(i_orb) ** 2 * sin(II2) ** 2 * sin(J2) ** 2, 2 * eps * l2))),
    "15": (r"\sum_{\epsilon\delta} \epsilon\delta\,\tfrac{3}{16}\sin i\,(1 + \epsilon\theta)\sin II_2 (1 - \delta\theta_2)\sin^2 J_2 \big[\cos(2l + 2g + \epsilon(h - l_3) + 2\epsilon\delta l_2) + e(\dots)\big]",
           lambda: _sum_eps_delta(lambda eps, delta: _periodic(
               eps * delta * Rat(3, 16) * sin(i_orb) * (1 + eps * theta) * sin(II2) * (1 - delta * theta2) * sin(J2) ** 2,
               eps * (h - l3) + 2 * eps * delta * l2))),
    "16": (r"-\sum_{\epsilon\delta} \tfrac{3}{64}(1 + \epsilon\theta)^2 (1 - \delta\theta_2)^2 \sin^2 J_2 \big[\cos(2l + 2g + \epsilon(2h - 2l_3) + 2\epsilon\delta l_2) + e(\dots)\big]",
           lambda: _sum_eps_delta(lambda eps, delta: _periodic(
               -Rat(3, 64) * (1 + eps * theta) ** 2 * (1 - delta * theta2) ** 2 * sin(J2) ** 2,
               eps * (2 * h - 2 * l3) + 2 * eps * delta * l2))),
}
#: which printed groups each reconstructed group corrects (e(...) = the bracket of group 11)
GROUPS_OF = {"1-2": (1, 2), "3": (3,), "4": (4,), "2a": (), "5": (5,), "6": (6,), "7-8": (7, 8),
             "9": (9,), "10": (10,), "11": (11,), "12": (12,), "13": (13,), "14": (14,), "15": (15,), "16": (16,)}

#: group -> (category, why the print differs).  Checked: the corrected group equals the derivation.
EXPLANATIONS = {
    1: ("match", "Agrees: P_2(L1/L2) [-1/2 + 3/8 (1 + theta^2 + theta2^2 - 3 theta^2 theta2^2)] = "
                 "-P_2(cos J2) (1 - 3 theta^2)(1 - 3 theta2^2)/8 is the secular term, and {1 + 3e cos l} is (a/r)^3 "
                 "to first order."),
    2: ("OCR", "Missing factor P_2(L1/L2): the bracket of P_2 closes before these two terms in the OCR "
               "(\\right. ... \\right]); the derived coefficients are exactly P_2(L1/L2) times the printed ones. "
               "'sin 2il' is OCR noise (read as nothing)."),
    3: ("typo", "Coefficients agree; the e-terms are missing: the {1 + 3e cos l} bracket closes after group 2, "
                "but every secular term carries (a/r)^3 = 1 + 3e cos l (the derived e^1 terms are 3/2 of the "
                "e^0 ones at argument +-l)."),
    4: ("typo", "The sign of epsilon is reversed: the printed (1 - eps theta2)(1 + 2 eps theta2) is the derived "
                "coefficient of cos(h - l3 + eps l2), not of cos(h - l3 - eps l2); and the e-terms are missing "
                "(outside the {1 + 3e cos l} bracket, as in group 3)."),
    5: ("OCR", "Spurious factor sin 2i (degree rule: a coefficient has degree <= 2 in cos, sin of i; "
               "sin^2 i sin 2i has degree 4); without it the e^0 terms agree.  e-terms missing as in group 3."),
    6: ("OCR", "Garbled: derived -3/32 sin^2 i (1 - eps theta2)^2 sin^2 J2 for cos(2h - 2l3 + 2 eps l2); the print "
               "has 3/16, a spurious factor eps, 'sin 2i sin 2i sin II2' (degree 4 in i: spurious) for sin^2 i, and "
               "(1 - eps theta2) for its square.  e-terms missing as in group 3."),
    7: ("OCR", "Vanishes as printed (sum_eps eps of an eps-free term); a damaged repeat of group 8. "
               "The derivation has no further cos(2l + 2g) term."),
    8: ("OCR", "sum_eps { stands where P_2(L1/L2) { belongs: the printed sum doubles the term and the factor "
               "P_2(L1/L2) is missing; with P_2 in place of the sum the group agrees (e^0 and e^1)."),
    9: ("OCR", "Four differences: sin II2 for sin 2II2 (a lost '2'); the factor eps is missing (the derived "
               "coefficient is odd in eps); the factor P_2(L1/L2) is missing (as in group 8); the 7/2 term has "
               "eps(2h - 2l3) for eps(h - l3) (copied from group 10)."),
    10: ("OCR", "Missing factor P_2(L1/L2) (the groups without l2 in the argument all carry it, see groups "
                "1, 2, 8, 9); otherwise agrees, e-terms included."),
    11: ("OCR", "e^0 terms agree; the e-bracket is damaged: its cosine has l3 for l2, and the 7/2 cos(3l + 2g "
                "+ eps l2) term is lost."),
    12: ("OCR", "(-delta theta2) stands for (1 - delta theta2) (a lost '1'); otherwise agrees, e-terms included."),
    13: ("OCR", "e^0 terms agree; the e-fragment is printed twice (OCR repeat), doubling the e^1 terms."),
    14: ("typo", "sum_{eps delta} of a delta-free term doubles it: the sum is over eps only."),
    15: ("match", "Agrees, e-terms included (after the bracket reading of READINGS)."),
    16: ("OCR", "Garbled: (1 - eps theta)^2 for (1 + eps theta)^2; the e^0 argument has eps(h - l3) for "
                "eps(2h - 2l3) (that family is group 15's); the e-fragment -1/2 cos(l + ...) is printed twice and "
                "the 7/2 term is lost."),
}


# ------------------------------------------------------------------ the comparison

def _terms_of(fn):
    return FT.collect(fn())


@functools.lru_cache(maxsize=None)
def derived_h1():
    """{(p, k): reduced coefficient} of h1 to first order in e."""
    return FT.from_real_terms(potential.f1_real_terms(1)[0])


@functools.lru_cache(maxsize=None)
def derived_h2():
    return FT.from_real_terms(potential.f1_real_terms(1)[1])


def _restrict(terms, families):
    return {key: v for key, v in terms.items() if FT.family(key[1]) in families}


def _argument_text(k):
    parts = []
    for v, n in zip(k, ANGLE_NAMES):
        if v:
            parts.append(("+" if v > 0 else "-") + (f"{abs(v)}" if abs(v) != 1 else "") + n)
    s = " ".join(parts).lstrip("+")
    return s or "0"


@functools.lru_cache(maxsize=None)
def _coefficient_text(c):
    """Factored text of a ring coefficient (cached: the report's tables repeat coefficients)."""
    return sp.sstr(sp.factor(FT.to_expr(c, trig=False))) if c != 0 else "0"


@functools.lru_cache(maxsize=None)
def group_comparisons():
    """Per printed group: (printed terms, derived terms of its families, differences)."""
    D = derived_h1()
    out = []
    for line in PR.A11_LINES:
        raw = line.reading()
        printed = FT.collect(raw)
        # the families of the printed arguments (before collecting: a group may cancel to 0)
        fams = frozenset(FT.family(FT.flip_to_canonical(FT.angle_vector(arg))) for _, _, arg in raw)
        derived = _restrict(D, fams)
        diffs = []
        for key in sorted(set(printed) | set(derived)):
            pv, dv = printed.get(key, _ZERO()), derived.get(key, _ZERO())
            if pv != dv:
                kind = "spurious" if dv == 0 else "missing" if pv == 0 else "coefficient"
                diffs.append((key, kind, pv, dv))
        out.append((line, fams, printed, derived, diffs))
    return tuple(out)


def lost_families():
    """Families of the derived h1 that no printed group contains."""
    covered = set()
    for _, fams, _, _, _ in group_comparisons():
        covered |= fams
    return sorted({FT.family(k) for _, k in derived_h1()} - covered)


def _ZERO():
    return geometry.trig_ring()[0].zero


def _vector(terms, keys):
    """Coefficients at ``keys`` as SymPy expressions in cos/sin of i, II2, J2 (reduced: expand
    decides equality, hence Entry.exact_form)."""
    return [FT.to_expr(terms[key]) if key in terms else sp.S.Zero for key in keys]


_DOMAIN = {i_orb: (0.1, 3.0), II2: (0.1, 3.0), J2: (0.1, 3.0)}


def _details(line, diffs):
    rows = ["| e^p | argument | printed | derived | difference |", "|---|---|---|---|---|"]
    for (p, k), kind, pv, dv in diffs:
        rows.append(f"| {p} | cos({_argument_text(k)}) | `{_coefficient_text(pv)}` | `{_coefficient_text(dv)}` | {kind} |")
    return (f"Printed (OCR): `{line.literal}`\n\n" + (f"Reading: {line.note}.\n\n" if line.note else "")
            + ("\n".join(rows) if diffs else "All terms agree."))


def entries():
    """Registry entries: one per printed group of (A.11), the lost family, the lost (A - B)
    part h2, and (A.11) as a whole (printed reading vs derived h1, corrected = reconstruction)."""
    out = []
    recon = {name: _terms_of(fn) for name, (_, fn) in RECONSTRUCTED.items()}
    by_group = {}
    for name, groups in GROUPS_OF.items():
        for gnum in groups:
            by_group.setdefault(gnum, []).append(name)
    for line, fams, printed, derived, diffs in group_comparisons():
        keys = sorted(set(printed) | set(derived))
        category, why = EXPLANATIONS[line.number]
        # the corrected group: the reconstruction on this group's families (a misplaced argument
        # of the print, e.g. group 9's 7/2 term, is corrected by the group that owns the family)
        corrected = {}
        for name in by_group.get(line.number, []) + [n for n in recon if n not in by_group.get(line.number, [])]:
            for key, v in _restrict(recon[name], fams).items():
                corrected[key] = corrected.get(key, _ZERO()) + v
        verdict = MATCH if not diffs else ERRATUM
        e = Entry(id=f"dm:A.11.{line.number}", title=f"(A.11) group {line.number}",
                  derived=_vector(derived, keys), printed=_vector(printed, keys),
                  assumptions="first order in e; terms of the group's argument families, e^0 and e^1",
                  verdict=verdict, explanation="" if verdict == MATCH else why,
                  category="" if verdict == MATCH else category,
                  corrected=None if verdict == MATCH or not derived else _vector(corrected, keys),
                  corrected_from="the reconstructed (A.11) of RECONSTRUCTED (typed in the paper's notation, "
                                 "REPORT '(A.11) reconstructed'), restricted to the group's families",
                  domain=_DOMAIN, details=_details(line, diffs), exact_form=True)
        if checks_enabled() and verdict == MATCH and category != "match":
            raise AssertionError(f"A.11 group {line.number} agrees but is documented as {category}")
        if checks_enabled() and verdict == ERRATUM and category == "match":
            raise AssertionError(f"A.11 group {line.number} differs but is documented as agreeing")
        out.append(e)
    # the lost secular family and the lost h2
    lost = lost_families()
    lost_terms = _restrict(derived_h1(), set(lost))
    lost_keys = sorted(lost_terms)
    out.append(Entry(id="dm:A.11.lost", title="(A.11): the family cos(h - l3 +- 2 l2), not printed",
                     derived=_vector(lost_terms, lost_keys), printed=None, verdict=ERRATUM, category="lost",
                     explanation=("No printed group contains the secular family cos(h - l3 -+ 2 l2) "
                                  "(families " + ", ".join(str(f) for f in lost) + "); the derivation gives "
                                  + RECONSTRUCTED["2a"][0].replace("\\", "") + " (group 2a of the reconstruction)."),
                     corrected=_vector(recon["2a"], lost_keys), domain=_DOMAIN, exact_form=True))
    h2 = derived_h2()
    out.append(Entry(id="dm:A.11.h2", title="(A.11): the (A - B)/(4M) P_2^2 cos 2 lambda part (h2 of (3)), not printed",
                     derived=[len(h2)], printed=None, verdict=ERRATUM, category="lost",
                     explanation=(f"(A.11) prints only the (2C - A - B) part; the (A - B)/4 h2 part of (3) is "
                                  f"absent.  It is derived here ({len(h2)} cosine terms at first order in e, listed "
                                  "in the reconstruction below); it vanishes for A = B, the case the paper's "
                                  "applications assume, but Tables 4, 6, 7 have A != B."),
                     exact_form=True))
    # (A.11) as a whole
    D = derived_h1()
    allp, allr = {}, {}
    for _, _, printed, _, _ in group_comparisons():
        for key, v in printed.items():
            allp[key] = allp.get(key, _ZERO()) + v
    for terms in recon.values():
        for key, v in terms.items():
            allr[key] = allr.get(key, _ZERO()) + v
    allp = {k: v for k, v in allp.items() if v != 0}
    allr = {k: v for k, v in allr.items() if v != 0}
    if allr != D:
        raise AssertionError("the reconstructed (A.11) does not equal the derived h1")
    keys = sorted(set(D) | set(allp))
    n_agree = sum(1 for k in D if allp.get(k) == D[k])
    out.append(Entry(id="dm:A.11", title="(A.11), h1 as a whole (first order in e)",
                     derived=_vector(D, keys), printed=_vector(allp, keys), verdict=ERRATUM, category="OCR",
                     explanation=(f"Of the {len(D)} derived cosine terms of h1 (e^0 and e^1), {n_agree} are printed "
                                  f"correctly; the groups below say what differs and why.  The reconstruction "
                                  f"(groups 1-2 ... 16 and the lost group 2a) equals the derived h1 term for term."),
                     corrected=_vector(allr, keys), domain=_DOMAIN, exact_form=True,
                     corrected_from="the reconstructed (A.11) of RECONSTRUCTED, all groups (typed in the paper's notation)"))
    return out


def reconstruction_markdown():
    """The reconstructed (A.11): h1 in the paper's notation, and h2 as a table of terms."""
    lines = ["Reconstructed from the derivation (first order in e; theta = cos i, theta_2 = cos II_2, "
             "P_2 = P_2(L_1/L_2); e(...) = e[-1/2 cos(l + 2g + X) + 7/2 cos(3l + 2g + X)] for the argument "
             "2l + 2g + X; every group is checked to equal the derived terms):", "",
             r"F_1 = \frac{\mu^4 M^6}{L^6}\Big[\frac{2C - A - B}{2}\, h_1 + \frac{A - B}{4}\, h_2\Big],"
             r"\quad L = M\sqrt{\mu a},\quad h_1 = ", ""]
    for name, (tex, _) in RECONSTRUCTED.items():
        lines.append(f"- group {name}: $${tex}$$")
    h2 = derived_h2()
    lines += ["", f"h_2 = (a/r)^3 P_2^2(sin beta) cos 2 lambda, {len(h2)} terms (e^p, argument: coefficient with "
              "ci = cos i, si = sin i, cI = cos II2, sI = sin II2, cJ = cos J2, sJ = sin J2):", "",
              "| e^p | argument | coefficient |", "|---|---|---|"]
    for (p, k), c in sorted(h2.items()):
        lines.append(f"| {p} | cos({_argument_text(k)}) | `{_coefficient_text(c)}` |")
    return "\n".join(lines)
