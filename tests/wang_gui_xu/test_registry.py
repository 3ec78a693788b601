"""Each registry entry is a test: match entries proven equal, errata proven different as documented."""
import pytest
import sympy as sp

from derive.core.registry import ERRATUM, MATCH, check, find_witness, symbolically_equal
from tests.registry_support import assert_proved, assert_provenance


WGX_IDS = ["wgx:eq8", "wgx:eq13", "wgx:casimirs", "wgx:eq16", "wgx:eq17", "wgx:eq18", "wgx:eq19",
           "wgx:eq20", "wgx:eq21", "wgx:eq24", "wgx:eq25", "wgx:eq26", "wgx:eq27", "wgx:eq28",
           "wgx:eq29", "wgx:eq30", "wgx:eq31", "wgx:eq32", "wgx:eq33-34", "wgx:eq35", "wgx:eq38",
           "wgx:A.1", "wgx:A.2", "wgx:A.3", "wgx:A.4", "wgx:A.5", "wgx:eq39", "wgx:eq40", "wgx:eq42",
           "wgx:eq45"]
EXPECTED_ERRATA = {"wgx:eq20": "lost", "wgx:A.4": "OCR", "wgx:eq45": "typo"}


def test_registry_covers_every_compared_equation(wgx_entries):
    assert sorted(wgx_entries) == sorted(WGX_IDS)


@pytest.mark.parametrize("eid", WGX_IDS)
def test_entry(wgx_entries, eid):
    e = wgx_entries[eid]
    if eid in EXPECTED_ERRATA:
        assert e.verdict == ERRATUM and e.category == EXPECTED_ERRATA[eid]
    else:
        assert e.verdict == MATCH
    assert_proved(e)   # the build's check: for match, symbolic + 40-digit numeric equality


def test_registry_detects_a_wrong_print(wgx_entries):
    """The comparison can fail: perturbing one printed coefficient is caught (A.1)."""
    e = wgx_entries["wgx:A.1"]
    bad = type(e)(**{**e.__dict__, "printed": e.printed * (1 + sp.Rational(1, 10 ** 9))})
    assert not symbolically_equal(bad, bad.printed)
    with pytest.raises(AssertionError):
        check(bad)


def test_A4_documented_difference(wgx_entries):
    """printed - derived is exactly the sum of the documented damage, term by term."""
    from derive.printed import wang_gui_xu as PR
    from derive.wang_gui_xu import comparisons as C
    e = wgx_entries["wgx:A.4"]
    printed = [c * mon for c, mon in PR.appendix_A4_terms()]
    assert len(printed) == 49
    assert len(C.A4_EXACT_REPEATS) == 9 and len(C.A4_LOST) == 2
    dropped = set(C.A4_EXACT_REPEATS) | set(C.A4_DAMAGED_REPEATS) | set(C.A4_UNEXPLAINED)
    damage = (sum(printed[k - 1] for k in dropped)
              + sum(printed[k - 1] - C.A4_MISREAD[k][0] for k in C.A4_MISREAD) - sum(C.A4_LOST))
    diff = sp.expand((e.printed - e.derived) / PR.appendix_A4_prefactor())
    assert sp.expand(diff - damage) == 0
    # the exact repeats really are textual repeats of earlier terms
    for k in C.A4_EXACT_REPEATS:
        assert printed[k - 1] in printed[:k - 1]
    assert e.witness is not None and e.witness["printed"] != e.witness["derived"]


def test_eq45_printed_condition_is_void_and_corrected_matches(wgx_entries):
    e = wgx_entries["wgx:eq45"]
    w = find_witness(e)
    assert w["printed"] == "not real" and w["derived"] == "False"
    assert symbolically_equal(e, e.corrected)


def test_provenance_of_every_entry(wgx_build):
    """tests/registry_support.py:assert_provenance on the build's entries."""
    assert_provenance("wang_gui_xu", wgx_build.entries)
