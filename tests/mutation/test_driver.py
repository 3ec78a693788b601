"""tools/mutation.py: the enumeration of mutants agrees with mutmut's own naming, the equivalent
lists parse, and the staleness check fails on an entry that names a mutant that does not exist or
that makes another change (``make mutation-check`` runs this file after the check; mutmut is a
development requirement, requirements-dev.txt, so ``make test`` skips it on a fresh venv)."""
import pathlib

import pytest

pytest.importorskip("mutmut", reason="mutmut is a development requirement (make venv installs it)")

from tools import mutation as M  # noqa: E402


def test_every_listed_module_and_test_exists():
    root = pathlib.Path(M.__file__).resolve().parents[1]
    for g in M.GROUPS:
        for path in g.modules + g.tests:
            assert (root / path).is_file(), (g.name, path)


def test_every_scoped_function_has_mutants():
    """A group's ``functions`` name functions that mutmut mutates (a decorated function is not
    mutated: a cache is applied as ``f = lru_cache(_f)``), and the selection drops the others."""
    for g in M.GROUPS:
        if not g.functions:
            continue
        names = [n for p in g.modules for n, _ in M.mutants_of(p)]
        for glob in g.globs():
            assert any(M.fnmatch.fnmatch(n, glob) for n in names), (g.name, glob)
        assert any(not g.selects(n) for n in names) or g.name == "barkin_elipe", g.name


def test_enumeration_names_like_mutmut():
    """Names <module>.x_<function>__mutmut_<k>, numbered from 1 within each function, and the mutated
    line is the line the mutant adds (validation.py: its first function's first mutants)."""
    muts = M.mutants_of("runtime/validation.py")
    names = [n for n, _ in muts]
    assert len(names) == len(set(names)) > 100
    assert all(n.startswith("runtime.validation.x_") and "__mutmut_" in n for n in names)
    first = [n for n in names if n.startswith("runtime.validation.x_first_bad__mutmut_")]
    assert first[:3] == [f"runtime.validation.x_first_bad__mutmut_{k}" for k in (1, 2, 3)]
    lines = dict(muts)
    assert lines["runtime.validation.x_positive_int__mutmut_9"] == "if int(value) <= 1:"


def test_check_flags_stale_entries(tmp_path):
    good = "runtime.validation.x_positive_int__mutmut_9"
    line = dict(M.mutants_of("runtime/validation.py"))[good]
    (tmp_path / "g.md").write_text(f"# prose\n\n- `{good}` `{line}` -- a reason\n")
    assert M.check(folder=tmp_path) == 0
    (tmp_path / "g.md").write_text(f"- `{good}` `if int(value) < 3:` -- another change\n")
    assert M.check(folder=tmp_path) == 1
    (tmp_path / "g.md").write_text("- `runtime.validation.x_nothing__mutmut_1` `x` -- gone\n")
    assert M.check(folder=tmp_path) == 1
    (tmp_path / "g.md").write_text(f"- `{good}` `{line}` -- twice\n- `{good}` `{line}` -- twice\n")
    assert M.check(folder=tmp_path) == 1
    (tmp_path / "g.md").write_text("- `malformed entry\n")
    with pytest.raises(SystemExit):
        M.check(folder=tmp_path)


def test_committed_lists_are_current():
    assert M.check() == 0
