"""Every numerical bound in tests/ says where it comes from (tests/README.md, "Bounds").

A statement "has a bound" when it is an ``assert``, a call of a comparison helper (approx,
isclose, allclose, assert_allclose, ...) or a module-level constant named like a tolerance
(BOUND, ..._TOL, ..._LIMIT, ...), and its code
(strings and comments removed) holds a float literal (1e-13, 0.2, 5.) or a tolerance keyword
(rel=, abs=, atol=, rtol=, tol=).  Such a statement must carry a tag, on one of its own lines or
in the comment block directly above it:

    # bound: model ...     an error model (k n u cond, a truncation term, ...), terms named
    # bound: measured ...  the largest value seen in >= 2 numerical environments, x >= 4
    # bound: <other> ...   the rounding of a printed value, a decision midpoint, a closed form
    # exact: ...           exact equality, and why the arithmetic is identical by construction

The check is textual, so it cannot judge a bound; it makes sure none is left without a reason.
``python -m tests.test_bounds_documented [paths]`` lists the untagged statements.
"""
from __future__ import annotations

import ast
import io
import pathlib
import re
import sys
import tokenize

TESTS = pathlib.Path(__file__).resolve().parent

FLOAT = re.compile(r"(?<![\w.])(?:\d+\.\d*(?:e[-+]?\d+)?|\.\d+(?:e[-+]?\d+)?|\d+e[-+]?\d+)(?![\w.])", re.I)
TOLERANCE_KW = re.compile(r"\b(?:rel|abs|atol|rtol|tol)\s*=")
HELPERS = {"approx", "isclose", "allclose", "assert_allclose", "assert_array_almost_equal", "assert_almost_equal"}
TAG = re.compile(r"#.*\b(?:bound|exact)\s*:", re.I)
#: module-level constants named like a tolerance (inputs such as MU = 3.986e14 are not bounds)
TOLERANCE_NAME = re.compile(r"BOUND|TOL|LIMIT|THRESH|MARGIN|BAND|ULP")


def _code_only(text: str) -> str:
    """``text`` with comments and string literals removed (tokenizer, not regex)."""
    out = []
    try:
        for tok in tokenize.generate_tokens(io.StringIO(text).readline):
            if tok.type not in (tokenize.COMMENT, tokenize.STRING):
                out.append(tok.string)
    except (tokenize.TokenError, IndentationError):
        return re.sub(r"#.*", "", text)
    return " ".join(out)


def _statements(tree):
    """(node, first line, last line) of every statement that may hold a bound."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Assert):
            yield node
        elif isinstance(node, ast.Expr) and isinstance(node.value, ast.Call):
            f = node.value.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
            if name in HELPERS:
                yield node
    for node in tree.body:                                  # module-level tolerance constants
        if isinstance(node, ast.Assign) and all(isinstance(t, ast.Name) and TOLERANCE_NAME.search(t.id)
                                                for t in node.targets):
            if isinstance(node.value, ast.Constant) and isinstance(node.value.value, float):
                yield node


def untagged(paths=(TESTS,)):
    """["path:line: statement"] of bound-carrying statements without a tag."""
    out = []
    files = []
    for p in paths:
        p = pathlib.Path(p)
        files += sorted(p.rglob("*.py")) if p.is_dir() else [p]
    for path in files:
        if path.resolve() == pathlib.Path(__file__).resolve():
            continue
        src = path.read_text()
        lines = src.splitlines()
        for node in _statements(ast.parse(src)):
            seg = "\n".join(lines[node.lineno - 1:node.end_lineno])
            code = _code_only(seg)
            if not (FLOAT.search(code) or TOLERANCE_KW.search(code)):
                continue
            ctx, j = seg, node.lineno - 2
            while j >= 0 and lines[j].strip().startswith("#"):
                ctx = lines[j] + "\n" + ctx
                j -= 1
            if not TAG.search(ctx):
                try:
                    rel = path.resolve().relative_to(TESTS.parent)
                except ValueError:
                    rel = path
                out.append(f"{rel}:{node.lineno}: {lines[node.lineno - 1].strip()[:100]}")
    return out


def test_every_bound_says_where_it_comes_from():
    bad = untagged()
    assert not bad, (f"{len(bad)} bound(s) without '# bound: ...' or '# exact: ...' "
                     "(tests/README.md, 'Bounds'):\n" + "\n".join(bad))


def test_the_check_finds_an_untagged_bound(tmp_path):
    """The lint can fail: an untagged tolerance is found, a tagged one is not."""
    f = tmp_path / "t.py"
    f.write_text("def t():\n    assert abs(x) < 1e-13\n    # bound: model 4 u\n    assert abs(y) < 1e-13\n"
                 "    assert z == approx(1.0, rel=1e-15)   # exact: same operations\n"
                 "TOL = 3e-14\nMU = 3.986e14\n")
    bad = untagged([f])
    assert len(bad) == 2 and ":2:" in bad[0] and ":6:" in bad[1], bad


if __name__ == "__main__":
    found = untagged(sys.argv[1:] or (TESTS,))
    print("\n".join(found))
    print(f"{len(found)} untagged", file=sys.stderr)
