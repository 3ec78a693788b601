"""What the registry tests of every paper assert about an entry checked by its build."""
from derive.core.registry import MATCH, UNVERIFIED


def assert_proved(e):
    """The build checked the entry (derive/core/registry.py:check, run by the paper's build in
    this test run) and recorded what it proved; re-running the check would repeat the same work."""
    assert e.proof is not None, f"{e.id} was not checked"
    if e.verdict == MATCH:
        assert e.proof["symbolically_equal"] is True
        # bound: model, both sides evaluated to 40 digits at the same points: equal expressions
        # differ by rounding (<= 1e-38 relative), a wrong one by far more (registry DIFFER_RTOL)
        assert e.proof["numeric_difference"] <= (e.tolerance if e.kind == "value" else 1e-38)
    elif e.verdict == UNVERIFIED:
        assert e.proof == {"unverified": True} and e.explanation
    else:
        assert e.proof["witness"] and e.witness is not None
        assert e.proof["corrected_equals_derived"] in (True, None)
        assert (e.proof["corrected_equals_derived"] is True) == (e.corrected is not None)


def assert_provenance(key, entries):
    """The registry's provenance guard (derive/core/provenance.py) on a paper's entries: with the
    transcription derive/printed/<key>.py perturbed, no derived side moves (unless declared a
    consistency check of the print), every informative printed side moves, and every correction
    moves (unless it says how it is built instead)."""
    import importlib
    from derive.core import provenance
    from derive.core.build import Progress
    comparisons = importlib.import_module(f"derive.{key}.comparisons")
    assert provenance.audit(key, lambda: comparisons.entries(Progress(quiet=True))[0], entries=entries) == []
