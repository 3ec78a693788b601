"""Registry entries of the regular precessions: the derived closed forms against the literature.

No paper is transcribed for this key.  The existence relations and the linear-stability
conditions of the three families are classical (Beletsky 1965, 1975; Likins 1965; Thomson 1962;
Pringle 1964), but no stored source that states them could be read (a search of the library's
corpora, December 2026: abstracts and reference lists only).  Each is therefore an entry with
the verdict "unverified": the derived form is shown with the sources looked up, compared with
nothing.  The checks that take the place of a print are tests (tests/regular_precessions/):
two charts, the classical limit beta = 1 against the Wang-Gui-Xu region (45), frequency shifts
and long integrations of the unreduced equations.
"""
from __future__ import annotations

import sympy as sp

from ..core.registry import UNVERIFIED, Entry, check
from . import families, linear
from .kernels import CHART

SOURCES = (
    "V. V. Beletsky, Motion of an Artificial Satellite about its Center of Mass (Nauka 1965; NASA TT F-429, "
    "1966) and Motion of a Satellite about its Centre of Mass in a Gravitational Field (MGU 1975): the "
    "regular-precession sections were not found in any stored source; "
    "P. W. Likins, J. Astronaut. Sci. 12 (1965) 18-24 and W. T. Thomson, J. Astronaut. Sci. 9 (1962) 31-33: "
    "cited (Beck & Hall, J. Astronaut. Sci.; Celest. Mech. BF01231472), not readable; "
    "E. A. Sukhov, Russian J. Nonlinear Dyn. (regular precessions, bifurcations): abstract only -- names the "
    "three families and third- and fourth-order resonances inside the hyperboloidal stability region, no formula")


def _relations_text(rels):
    return "; ".join(sp.sstr(r) for r in rels)


def entries(progress):
    out = []
    for fam in families.FAMILIES:
        ch = CHART[fam]
        eq = families.equilibrium(fam, ch)
        b, c = linear.invariants(fam, ch)
        conds = linear.conditions(fam, ch)
        minors = linear.definiteness(fam, ch)
        rel = {"cylindrical": "s = +e_n for every (alpha, beta)",
               "conical": "s perpendicular to e_r, cos theta0 = alpha beta (|alpha beta| < 1)",
               "hyperboloidal": "s perpendicular to e_t, cos theta0 = alpha beta/(4 - 3 alpha) "
                                "(|alpha beta| < |4 - 3 alpha|)"}[fam]
        out.append(Entry(
            f"rp:{fam}-existence", f"{fam} precession: existence", [eq.beta], None, verdict=UNVERIFIED,
            category="literature", assumptions=f"chart '{ch}': stationarity of the reduced Hamiltonian, checked",
            explanation=(f"Derived: {rel}; beta = {sp.sstr(eq.beta)} on the family (c0 = cos theta0), axis "
                         f"s = {tuple(sp.sstr(x) for x in eq.axis)} in (e_r, e_t, e_n). Sources looked up: "
                         f"{SOURCES}.")))
        out.append(Entry(
            f"rp:{fam}-linear", f"{fam} precession: linear stability and the energy region", conds, None,
            verdict=UNVERIFIED, category="literature",
            assumptions="lambda^4 + b lambda^2 + c = det(lambda - J P); energy region by Sylvester on P",
            explanation=(f"Derived: b = {sp.sstr(b)}, c = {sp.sstr(c)}; linearly stable with simple frequencies "
                         f"iff {_relations_text(conds)}; energy region (P definite) iff the leading minors "
                         f"{tuple(sp.sstr(m) for m in minors)} are all positive (or alternate, -m1, m2, -m3, m4 > 0). "
                         f"Sources looked up: {SOURCES}.")))
    progress(f"regular_precessions: checking {len(out)} registry entries")
    for en in out:
        check(en)
    notes = {"What takes the place of a print": (
        "Tests of tests/regular_precessions/: (a) chart invariance -- the frequencies and D0 of the cylindrical, "
        "conical and hyperboloidal families in two charts (reference axes e_r and e_t); (b) the classical limit "
        "beta = 1 of the cylindrical family against the corrected region (45) of Wang, Gui & Xu on A = B, "
        "J2 -> 0; (c) frequency shifts measured by integrating the unreduced rigid-body equations against the "
        "normal form's beta coefficients; (d) 10^4-orbit integrations per region (figure, evidence not proof).")}
    return out, notes
