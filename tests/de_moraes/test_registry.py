"""de Moraes et al. (2009) registry: each entry is a test (match proven equal, errata proven
different as documented, with a numeric witness and a correction equal to the derivation), and
the (A.11) comparison finds exactly the documented differences."""
import pytest
import sympy as sp

from derive.core.registry import ERRATUM, MATCH
from tests.registry_support import assert_proved, assert_provenance


EXPECTED = {
    "dm:L": "typo", "dm:A.8": None, "dm:A.7": None, "dm:A.3": None, "dm:A.10": None, "dm:eq2": None,
    "dm:A.4": None, "dm:A.5": None, "dm:A.6": None, "dm:A.1": None, "dm:eq3": None, "dm:A.11.prefactor": None, "dm:A.13-A.14": None,
    "dm:l1-cyclic": "genuine",
    "dm:A.11.1": None, "dm:A.11.2": "OCR", "dm:A.11.3": "typo", "dm:A.11.4": "typo", "dm:A.11.5": "OCR",
    "dm:A.11.6": "OCR", "dm:A.11.7": "OCR", "dm:A.11.8": "OCR", "dm:A.11.9": "OCR", "dm:A.11.10": "OCR",
    "dm:A.11.11": "OCR", "dm:A.11.12": "OCR", "dm:A.11.13": "OCR", "dm:A.11.14": "typo", "dm:A.11.15": None,
    "dm:A.11.16": "OCR", "dm:A.11.lost": "lost", "dm:A.11.h2": "lost", "dm:A.11": "OCR",
    "dm:eq5-7": None, "dm:eq9": None, "dm:eq15": None, "dm:eq17": "typo", "dm:eq39": "typo", "dm:eq19": None, "dm:eq18": None,
    "dm:eq20": None, "dm:eq37": "typo", "dm:eq23-25": None, "dm:eq29": "typo", "dm:eq30": None,
    "dm:eq33": None, "dm:eq22": "typo", "dm:H3-H4-count": None, "dm:eq38": "OCR", "dm:eq40": None,
    "dm:eq41": None,
    "dm:T1.1": "genuine", "dm:T1.2": "genuine", "dm:T1.3": "genuine",
    "dm:T3.1": "genuine", "dm:T3.2": "genuine", "dm:T3.3": "genuine", "dm:T4.1": "genuine",
    "dm:T5.1": "genuine", "dm:T5.2": "genuine", "dm:T5.3": "genuine",
    "dm:T6.1": "genuine", "dm:T6.2": "genuine", "dm:T6.3": "genuine", "dm:T7.1": "genuine", "dm:T7.2": "genuine",
    "dm:T8.1": "lost", "dm:T8.2": "lost",
    "dm:T2.W-T": "genuine", "dm:T2.ratios": None, "dm:T2.L2": None, "dm:T2.J2": "genuine",
    "dm:T9.W-T": "convention", "dm:T9.ratios": "typo", "dm:T9.L2": None, "dm:T9.J2": "genuine",
    "dm:sec7-equilibria": "genuine", "dm:T10.M": None, "dm:T10.S": None,
}


def test_registry_covers_the_compared_equations(dm_entries):
    assert list(dm_entries) == list(EXPECTED)


@pytest.mark.parametrize("eid", list(EXPECTED))
def test_entry(dm_entries, eid):
    e = dm_entries[eid]
    if EXPECTED[eid] is None:
        assert e.verdict == MATCH
    else:
        assert e.verdict == ERRATUM and e.category == EXPECTED[eid]
        assert e.explanation
    assert_proved(e)


def _diffs(number):
    from derive.de_moraes import comparisons_a11 as CA
    for line, fams, printed, derived, diffs in CA.group_comparisons():
        if line.number == number:
            return printed, derived, diffs
    raise KeyError(number)


def _ratio(kind_filter, number):
    from derive.de_moraes import fourier_terms as FT
    _, _, diffs = _diffs(number)
    return {sp.factor(FT.to_expr(pv, False) / FT.to_expr(dv, False)) for _, kind, pv, dv in diffs if kind == kind_filter}


def test_a11_group2_differs_by_exactly_P2():
    """Group 2: every printed term is the derived one divided by P2(cos J2) (the misplaced bracket)."""
    from derive.de_moraes.symbols import cJ
    _, _, diffs = _diffs(2)
    assert diffs and {d[1] for d in diffs} == {"coefficient"}
    assert _ratio("coefficient", 2) == {sp.factor(2 / (3 * cJ ** 2 - 1))}


def test_a11_groups_3_to_6_lack_exactly_the_e_terms():
    """Groups 3-6 stand outside the {1 + 3e cos l} bracket: all their missing terms are e^1, and
    each missing term is 3/2 of the derived e^0 term of the same family."""
    from derive.de_moraes import fourier_terms as FT
    for number in (3, 4, 5, 6):
        printed, derived, diffs = _diffs(number)
        missing = [(key, dv) for key, kind, pv, dv in diffs if kind == "missing"]
        assert missing and all(key[0] == 1 for key, _ in missing)
        for (p, k), dv in missing:
            base = (0, (0,) + k[1:])
            if base not in derived:
                base = (0, FT.flip_to_canonical((0,) + tuple(-v for v in k[1:])))
            assert sp.expand(FT.to_expr(dv, False) - sp.Rational(3, 2) * FT.to_expr(derived[base], False)) == 0


def test_a11_group14_is_twice_the_derivation():
    assert _ratio("coefficient", 14) == {2}


def test_a11_group13_doubles_only_the_e_terms():
    _, _, diffs = _diffs(13)
    assert diffs and all(key[0] == 1 and kind == "coefficient" for key, kind, _, _ in diffs)
    assert _ratio("coefficient", 13) == {2}


def test_a11_group7_vanishes_and_group15_agrees():
    printed7, derived7, _ = _diffs(7)
    assert printed7 == {} and len(derived7) == 3
    assert _diffs(15)[2] == [] and _diffs(1)[2] == []


def test_a11_lost_family_is_cos_h_minus_l3_plus_minus_2l2():
    from derive.de_moraes import comparisons_a11 as CA
    assert CA.lost_families() == [(0, 1, 0, -2, -1), (0, 1, 0, 2, -1)]


def test_reconstruction_equals_the_derived_h1_term_for_term(dm_entries):
    """The documented correction of (A.11) as a whole (the reconstruction) equals the derivation
    (checked by the registry); and the print agrees with it on exactly the counted terms."""
    e = dm_entries["dm:A.11"]
    assert e.corrected == e.derived
    agree = sum(1 for d, p in zip(e.derived, e.printed) if sp.expand(d - p) == 0 and d != 0)
    assert f"{agree} are printed correctly" in e.explanation


def test_l1_cyclic_exactly_for_A_equal_B():
    from derive.de_moraes import hamiltonian as HM
    from derive.de_moraes.symbols import A, B
    c2, w = HM.l1_dependence()
    assert sp.simplify(c2.subs(B, A)) == 0 and w.subs(B, A) == 0
    assert sp.simplify(c2.subs(B, 2 * A)) != 0


def test_provenance_of_every_entry(dm_build):
    """tests/registry_support.py:assert_provenance on the build's entries."""
    assert_provenance("de_moraes", dm_build.entries)
