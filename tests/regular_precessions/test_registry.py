"""Regular precessions: the registry entries (derive/regular_precessions/comparisons.py).  No paper
is transcribed for this key: every entry is "unverified" (the published closed forms could not
be read), says which sources were looked up, and carries the derived forms; and no module of the
key imports a transcription (there is none: derive/printed/ has no regular_precessions)."""
import ast
import pathlib

import pytest

from derive.core.registry import UNVERIFIED
from tests.registry_support import assert_proved

ROOT = pathlib.Path(__file__).resolve().parents[2]
IDS = [f"rp:{f}-{k}" for f in ("cylindrical", "conical", "hyperboloidal") for k in ("existence", "linear")]


@pytest.fixture(scope="module")
def rp_entries(rp_build):
    return {e.id: e for e in rp_build.entries}


def test_entries(rp_entries):
    assert sorted(rp_entries) == sorted(IDS)
    for e in rp_entries.values():
        assert e.verdict == UNVERIFIED and e.printed is None and e.corrected is None
        assert "Beletsky" in e.explanation and "Derived:" in e.explanation
        assert_proved(e)


def test_no_transcription_exists_or_is_imported():
    assert not (ROOT / "derive" / "printed" / "regular_precessions.py").exists()
    for p in (ROOT / "derive" / "regular_precessions").glob("*.py"):
        for node in ast.walk(ast.parse(p.read_text())):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                names = [a.name for a in node.names] + [getattr(node, "module", "") or ""]
                assert not any("printed" in n for n in names), (p.name, names)
