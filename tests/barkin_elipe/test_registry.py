"""Barkin & Elipe registry: each entry is a test (match proven equal, errata proven different
as documented, with a numeric witness and a correction equal to the derivation)."""
import pytest
import sympy as sp

from derive.core.registry import ERRATUM, MATCH, check, symbolically_equal
from tests.registry_support import assert_proved, assert_provenance


BE_IDS = ['be:eq2', 'be:T',
           'be:Pnk0',
           'be:W',
           'be:C20-C22',
           'be:delta',
           'be:symmetry-1',
           'be:symmetry-2',
           'be:symmetry-3',
           'be:eq5',
           'be:eq6',
           'be:eq9',
           'be:eq10',
           'be:eq7',
           'be:tab3.1-0-existence',
           'be:tab3.1-0-stability',
           'be:tab3.1-pi-existence',
           'be:tab3.1-pi-stability',
           'be:tab3.1-pi/2-existence',
           'be:tab3.1-pi/2-stability',
           'be:tab3.1-3pi/2-existence',
           'be:tab3.1-3pi/2-stability',
           'be:tab4.1-0-existence',
           'be:tab4.1-0-stability',
           'be:tab4.1-pi-existence',
           'be:tab4.1-pi-stability',
           'be:tab4.1-pi/4-existence',
           'be:tab4.1-pi/4-stability',
           'be:tab4.1-5pi/4-existence',
           'be:tab4.1-5pi/4-stability',
           'be:tab4.1-pi/2-existence',
           'be:tab4.1-pi/2-stability',
           'be:tab4.1-3pi/2-existence',
           'be:tab4.1-3pi/2-stability',
           'be:tab4.1-3pi/4-existence',
           'be:tab4.1-3pi/4-stability',
           'be:tab4.1-7pi/4-existence',
           'be:tab4.1-7pi/4-stability',
           'be:sec3.2-existence',
           'be:sec3.2-stability',
           'be:sec3.2-roots',
           'be:eq8-existence',
           'be:eq8-stability',
           'be:eq12-existence',
           'be:eq12-stability',
           'be:sec4.2-U',
           'be:eq11-existence',
           'be:eq11-stability',
           'be:sec4.2-0',
           'be:sec4.2-pi/2',
           'be:eq14',
           'be:eq15-f0',
           'be:eq15-f2',
           'be:eq15-g0',
           'be:eq15-g3',
           'be:eq15-g4',
           'be:eq15-h0',
           'be:eq15-h1',
           'be:eq15-h2',
           'be:eq15-h3',
           'be:expansion-f-general',
           'be:expansion-g-general',
           'be:expansion-h-general',
           'be:expansion-f-reduced',
           'be:expansion-g-reduced',
           'be:expansion-h-reduced',
           'be:eq19',
           'be:order2-system',
           'be:order2',
           'be:p3-r3',
           'be:psi3',
           'be:Delta',
           'be:Delta-reduced',
           'be:bifurcation-3',
           'be:bifurcation-4',
           'be:sec5.2-Delta',
           'be:sec5.2-Delta-reduced',
           'be:sec5.2-psi1',
           'be:eq21',
           'be:eq22',
           'be:eq23-first',
           'be:eq23-second',
           'be:eq23-eq8',
           'be:eq3', 'be:canonical', 'be:eq4', 'be:eq13', 'be:eq17', 'be:eq18', 'be:eq20', 'be:eq24']
EXPECTED_ERRATA = {'be:W': 'convention',
                   'be:C20-C22': 'typo',
                   'be:delta': 'typo',
                   'be:tab4.1-0-stability': 'convention',
                   'be:tab4.1-pi-stability': 'convention',
                   'be:tab4.1-pi/4-stability': 'convention',
                   'be:tab4.1-5pi/4-stability': 'convention',
                   'be:tab4.1-pi/2-stability': 'convention',
                   'be:tab4.1-3pi/2-stability': 'convention',
                   'be:tab4.1-3pi/4-stability': 'convention',
                   'be:tab4.1-7pi/4-stability': 'convention',
                   'be:expansion-h-general': 'typo',
                   'be:expansion-h-reduced': 'typo',
                   'be:psi3': 'genuine',
                   'be:eq21': 'typo',
                   'be:eq22': 'convention',
                   'be:eq23-first': 'typo',
                   'be:eq23-second': 'convention'}


def test_registry_covers_every_compared_equation(be_entries):
    assert sorted(be_entries) == sorted(BE_IDS)


@pytest.mark.parametrize("eid", BE_IDS)
def test_entry(be_entries, eid):
    e = be_entries[eid]
    if eid in EXPECTED_ERRATA:
        assert e.verdict == ERRATUM and e.category == EXPECTED_ERRATA[eid]
        assert e.witness is not None and e.witness["printed"] != e.witness["derived"]
    else:
        assert e.verdict == MATCH
    assert_proved(e)


def test_comparison_can_fail(be_entries):
    """Perturbing one printed coefficient of (2) is caught."""
    e = be_entries["be:eq2"]
    bad = type(e)(**{**e.__dict__, "printed": [e.printed[0] * (1 + sp.Rational(1, 10 ** 9))] + e.printed[1:]})
    assert not symbolically_equal(bad, bad.printed)
    with pytest.raises(AssertionError):
        check(bad)


@pytest.mark.parametrize("row", ["0", "pi", "pi/4", "5pi/4", "pi/2", "3pi/2", "3pi/4", "7pi/4"])
def test_table_41_is_right_for_negative_C44(be_entries, row):
    """The documented explanation: with C44 < 0 the printed stability column is the derivation."""
    from derive.barkin_elipe.symbols import C
    e = be_entries[f"be:tab4.1-{row}-stability"]
    neg = sp.Symbol("C44n", positive=True)
    flipped = [sp.Gt(rel.lhs.xreplace({C(4, 4): -neg}), 0) for rel in e.derived]
    assert symbolically_equal(type(e)(**{**e.__dict__, "derived": flipped, "transform": None}), e.printed)


def test_psi3_difference_is_exactly_the_three_documented_terms(be_entries):
    from derive.printed import barkin_elipe as PR
    e = be_entries["be:psi3"]
    bracket = lambda x: sp.expand(x * (-3 * PR.dE3 ** 5 / 10))
    diff = sp.expand(bracket(e.derived) - bracket(e.printed))
    documented = (-6 * sp.Symbol("beta", positive=True) * PR.E4 * PR.dE3 ** 4 + 42 * PR.E6 * PR.dE3 ** 4
                  + 450 * PR.E4 ** 2 * PR.dE3 * PR.d2E3 - 450 * PR.E4 ** 2 * PR.dE3 * PR.d2E3 * PR.dE4)
    assert sp.expand(diff - documented.subs(sp.Symbol("beta", positive=True), PR.beta)) == 0


def test_provenance_of_every_entry(be_build):
    """tests/registry_support.py:assert_provenance on the build's entries."""
    assert_provenance("barkin_elipe", be_build.entries)
