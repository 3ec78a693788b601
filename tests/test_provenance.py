"""The registry's provenance guard (derive/core/provenance.py) catches a comparison that compares
the print with itself, and a correction that restates the derivation -- on entries built here
from the real de Moraes transcription (the audit of every paper's own entries is in
tests/<key>/test_registry.py)."""
import sympy as sp

from derive.core import provenance
from derive.core.registry import ERRATUM, Entry
from derive.printed import de_moraes as PR

b11, b12, b22, a1, a2 = sp.symbols("beta11 beta12 beta22 alpha1 alpha2", real=True)


def _derived_D0():
    arnold = sp.Matrix([[2 * b11, 2 * b12, a1], [2 * b12, 2 * b22, a2], [a1, a2, 0]]).det()
    return sp.expand(arnold / 2)


def test_a_match_of_the_print_with_itself_is_refused():
    """The mutation that no test caught before: the derived side of dm:eq41 replaced by the
    transcription (the match then holds whatever the paper prints)."""
    good = lambda: [Entry("dm:eq41", "t", _derived_D0(), PR.eq41_D0(b11, b12, b22, a1, a2))]   # noqa: E731
    bad = lambda: [Entry("dm:eq41", "t", PR.eq41_D0(b11, b12, b22, a1, a2), PR.eq41_D0(b11, b12, b22, a1, a2))]  # noqa: E731
    assert provenance.audit("de_moraes", good) == []
    assert provenance.audit("de_moraes", bad) == [("dm:eq41", "derived side depends on the transcription")]


def test_a_correction_that_restates_the_derivation_is_refused():
    w1, w2 = sp.symbols("omega1 omega2", positive=True)
    x1, y1, x2, y2 = sp.symbols("x1 y1 x2 y2")
    derived = w1 * x1 * y1 + w2 * x2 * y2          # (20) with lambda = omega, as a derivation gives it

    def build(correct, note=""):
        # the sides are built inside, as comparisons.entries() does: the audit calls it twice
        return lambda: [Entry("dm:eq37", "t", derived, PR.eq37_H2new([sp.I * w1, sp.I * w2], x1, y1, x2, y2),
                              verdict=ERRATUM, category="typo", explanation="x", corrected=correct(),
                              corrected_from=note)]
    repaired = lambda: sp.expand(PR.eq37_H2new([w1, w2], x1, y1, x2, y2) / sp.I)   # noqa: E731  i lambda -> lambda
    assert provenance.audit("de_moraes", build(repaired)) == []
    (eid, what), = provenance.audit("de_moraes", build(lambda: derived))
    assert eid == "dm:eq37" and what.startswith("corrected side does not come from the transcription")
    assert provenance.audit("de_moraes", build(lambda: derived, note="typed from the explanation")) == []


def test_a_printed_side_typed_outside_the_transcription_is_refused():
    typed = lambda: [Entry("dm:x", "t", _derived_D0(), -(b11 * a2 ** 2 - 2 * b12 * a1 * a2 + b22 * a1 ** 2))]  # noqa: E731
    assert provenance.audit("de_moraes", typed) == [("dm:x", "printed side does not come from the transcription")]


def test_the_printed_module_is_restored():
    before = PR.eq41_D0(b11, b12, b22, a1, a2)
    provenance.audit("de_moraes", lambda: [Entry("dm:eq41", "t", _derived_D0(), PR.eq41_D0(b11, b12, b22, a1, a2))])
    assert PR.eq41_D0(b11, b12, b22, a1, a2) == before and PR.Rat is sp.Rational
