"""Formula registry: derived vs printed, with a verdict that `make test` re-proves.

An Entry holds one equation of a paper: the derived SymPy object (never built from the
print), the printed transcription, the conditions of the comparison, and a verdict:
  match    derived == printed (symbolically, and numerically at sample points);
  erratum  derived != printed; `explanation` says why, `witness` is a point where they differ
           (with both values), and `corrected` (the printed form with the documented repair)
           must equal the derivation.
Objects compared are scalars, matrices, or lists of relationals ("relations": conditions of
the form  expr > 0 / expr >= 0, compared up to a positive factor), or numbers ("value": a
printed table value against a computed one, equal within ``tolerance`` relative, the
rounding of the print).
"""
from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import random
from typing import Any, Callable, Optional

import mpmath
import sympy as sp

MATCH, ERRATUM = "match", "erratum"
#: a derivation whose published form could not be read (no stored source states it): recorded with
#: the sources looked up, compared with nothing; ``explanation`` says what was searched
UNVERIFIED = "unverified"


@dataclasses.dataclass
class Entry:
    id: str                           # "wgx:eq17"
    title: str
    derived: Any
    printed: Any                      # None when the equation is lost from the text
    assumptions: str = "identity in all symbols"
    verdict: str = MATCH
    explanation: str = ""             # erratum: one paragraph (cause and evidence)
    category: str = ""                # erratum: OCR | typo | lost | convention | genuine
    corrected: Any = None             # erratum: printed form with the documented repair
    kind: str = "expr"                # "expr" | "relations" | "region" (sampled conjunction) | "value"
    tolerance: float = 0.0            # kind "value": relative tolerance (rounding of the print)
    domain: Optional[dict] = None     # symbol -> (lo, hi) for numeric sampling
    transform: Optional[Callable] = None   # applied to each side before comparing
    witness: Optional[dict] = None    # filled by `check`
    proof: Optional[dict] = None      # filled by `check`: what it established (see `check`)
    derived_from_print: str = ""      # a consistency check of the print (its derived side is
                                      # computed from printed values): what is checked, and why
    corrected_from: str = ""          # erratum whose correction is not built from the print by
                                      # the documented repair: how it is built instead
    prepared: dict = dataclasses.field(default_factory=dict, repr=False, compare=False)
                                      # cache of `_prepare`, keyed by (object, transform)
    details: str = ""                 # extra markdown for the report (e.g. term tables)
    exact_form: bool = False          # both sides are in a canonical form in which expand()
                                      # decides equality (no simplify: fast for large errata)


# ------------------------------------------------------------------------- comparison

def _as_list(obj):
    if isinstance(obj, sp.MatrixBase):
        return list(obj)
    if isinstance(obj, (list, tuple)):
        out = []
        for o in obj:
            out.extend(_as_list(o))
        return out
    return [sp.sympify(obj)]


def _prepare(entry, obj):
    """``obj`` (the derived, printed or corrected side) as a flat list, after the entry's
    transform.  Cached per entry and object: a check compares the same sides symbolically,
    numerically and for a witness, and a transform (a series expansion, a substitution) can
    cost more than the comparison."""
    key = (id(obj), id(entry.transform))
    hit = entry.prepared.get(key)
    if hit is None or hit[0] is not obj or hit[1] is not entry.transform:
        hit = entry.prepared[key] = (obj, entry.transform,
                                     _as_list(entry.transform(obj) if entry.transform else obj))
    return hit[2]


def is_zero(expr):
    """Symbolic zero test: cheap normal forms first, simplify last."""
    if expr == 0:
        return True
    e = sp.expand(sp.together(expr))
    if e == 0:
        return True
    return sp.simplify(e) == 0


def _normalise_relation(rel):
    """rel -> (expr, strict) meaning expr > 0 (strict) or expr >= 0."""
    if isinstance(rel, (sp.StrictGreaterThan, sp.GreaterThan)):
        e = rel.lhs - rel.rhs
    elif isinstance(rel, (sp.StrictLessThan, sp.LessThan)):
        e = rel.rhs - rel.lhs
    else:
        raise TypeError(f"not a relation: {rel!r}")
    return e, isinstance(rel, (sp.StrictGreaterThan, sp.StrictLessThan))


def relations_equivalent(a, b):
    """True if each relation of a equals the one of b up to a positive factor."""
    if len(a) != len(b):
        return False
    for ra, rb in zip(a, b):
        ea, sa = _normalise_relation(ra)
        eb, sb = _normalise_relation(rb)
        if sa != sb:
            return False
        ratio = sp.factor(sp.together(ea / eb))
        if not (ratio.is_positive or (ratio.is_number and ratio > 0)):
            return False
    return True


def _conjunction(values):
    """Three-valued AND: False if any False, else 'not real' if any is undefined, else True."""
    if any(v is False for v in values):
        return False
    return "not real" if any(v == "not real" for v in values) else True


REGION_SAMPLES = 400


def _values_equal(entry, other):
    d, o = _as_list(entry.derived), _as_list(other)
    return len(d) == len(o) and all(abs(float(x) - float(y)) <= entry.tolerance * max(abs(float(x)), abs(float(y)))
                                    for x, y in zip(d, o))


def symbolically_equal(entry, other, *, numeric_first=True):
    """True iff ``other`` equals the entry's derived object (kind-specific test).  For
    expressions, ``numeric_first`` tries a cheap numeric disproof before the symbolic zero test
    (worth it where inequality is likely; ``check`` turns it off where equality is expected)."""
    if entry.kind == "value":
        return _values_equal(entry, other)
    if entry.kind == "region":      # regions: equal conjunction at every sample point
        d, o = _prepare(entry, entry.derived), _prepare(entry, other)
        syms = set().union(*[x.free_symbols for x in d + o])
        return all(_conjunction(_evaluate(d, p, "relations")) == _conjunction(_evaluate(o, p, "relations"))
                   for p in sample_points(entry, REGION_SAMPLES, syms))
    if entry.kind == "relations":
        return relations_equivalent(_prepare(entry, entry.derived), _prepare(entry, other))
    d, o = _prepare(entry, entry.derived), _prepare(entry, other)
    if len(d) != len(o):
        return False
    if numeric_first and _differ_numerically(entry, d, o):
        return False          # a point where the two differ proves it: no simplify needed
    zero = (lambda v: sp.expand(v) == 0) if entry.exact_form else is_zero
    return all(zero(x - y) for x, y in zip(d, o))


#: Two 40-digit values farther apart than this (relative to max(|a|, |b|, 1)) are different:
#: rounding at 40 digits cannot produce it.  Used by the numeric disproof and the witnesses.
DIFFER_RTOL = 1e-20


def _numbers_differ(a, b):
    return abs(a - b) > DIFFER_RTOL * max(abs(a), abs(b), 1)


def _differ_numerically(entry, d, o, n=2):
    """True if at one of n sample points some component differs by more than 1e-20 relative
    (40-digit evaluation: rounding cannot produce that): a proof that the two are not equal.
    False says nothing (equal, or not evaluable there): the symbolic test decides."""
    syms = set().union(*[x.free_symbols for x in d + o])
    for p in sample_points(entry, n, syms):
        try:
            vd, vo = _evaluate(d, p, "expr"), _evaluate(o, p, "expr")
            if any(a.is_number and b.is_number and _numbers_differ(a, b) for a, b in zip(vd, vo)):
                return True
        except (TypeError, ValueError, ZeroDivisionError):
            continue
    return False


def sample_points(entry, n, symbols):
    """Deterministic sample points (seeded by the entry id) as {symbol: mpf}."""
    rng = random.Random(int(hashlib.sha256(entry.id.encode()).hexdigest()[:12], 16))
    dom = entry.domain or {}
    pts = []
    for _ in range(n):
        p = {}
        for s in sorted(symbols, key=str):
            lo, hi = dom.get(s, (-2, 2) if not s.is_positive else (0.5, 2))
            lo, hi = sp.Rational(str(lo)), sp.Rational(str(hi))     # exact: no 15-digit Floats
            p[s] = sp.Rational(rng.randint(0, 10 ** 6), 10 ** 6) * (hi - lo) + lo
        pts.append(p)
    return pts


def _evaluate(obj_list, point, kind):
    with mpmath.workdps(40):
        out = []
        for o in obj_list:
            if kind == "relations":
                e, strict = _normalise_relation(o)
                v = sp.N(e.xreplace(point), 40)
                if not v.is_real:
                    out.append("not real")
                else:
                    out.append(bool(v > 0) if strict else bool(v >= 0))
            else:
                out.append(sp.N(o.xreplace(point), 40))
        return out


def numeric_difference(entry, other, n=8):
    """Largest relative difference (expr, value) or number of disagreeing points (relations)."""
    if entry.kind == "value":
        d, o = _as_list(entry.derived), _as_list(other)
        return max((abs(float(x) - float(y)) / max(abs(float(x)), abs(float(y)), 1e-300) for x, y in zip(d, o)),
                   default=0.0)
    if entry.kind == "region":
        return 0 if symbolically_equal(entry, other) else 1
    d, o = _prepare(entry, entry.derived), _prepare(entry, other)
    syms = set().union(*[x.free_symbols for x in d + o])
    worst = 0
    for p in sample_points(entry, n, syms):
        vd, vo = _evaluate(d, p, entry.kind), _evaluate(o, p, entry.kind)
        if entry.kind == "relations":
            worst += int(any(a != b for a, b in zip(vd, vo)))
        else:
            for a, b in zip(vd, vo):
                scale = max(abs(a), abs(b), sp.Float(1e-30))
                worst = max(worst, float(abs(a - b) / scale))
    return worst


def find_witness(entry, n=50):
    """A sample point where derived and printed differ, with both values."""
    if entry.kind == "value":
        for k, (x, y) in enumerate(zip(_as_list(entry.derived), _as_list(entry.printed))):
            if abs(float(x) - float(y)) > entry.tolerance * max(abs(float(x)), abs(float(y))):
                return {"point": {}, "component": k, "printed": sp.sstr(sp.N(y, 8)), "derived": sp.sstr(sp.N(x, 8))}
        return None
    d, o = _prepare(entry, entry.derived), _prepare(entry, entry.printed)
    syms = sorted(set().union(*[x.free_symbols for x in d + o]), key=str)
    for p in sample_points(entry, n, syms):
        if entry.kind == "region":
            vd = [_conjunction(_evaluate(d, p, "relations"))]
            vo = [_conjunction(_evaluate(o, p, "relations"))]
            if vd != vo:
                return {"point": {str(s): str(p[s]) for s in syms}, "component": 0,
                        "printed": str(vo[0]), "derived": str(vd[0])}
            continue
        vd, vo = _evaluate(d, p, entry.kind), _evaluate(o, p, entry.kind)
        for k, (a, b) in enumerate(zip(vd, vo)):
            differs = (a != b) if entry.kind == "relations" else _numbers_differ(a, b)
            if differs:
                fmt = (lambda v: str(v)) if entry.kind == "relations" else (lambda v: sp.sstr(sp.N(v, 12)))
                return {"point": {str(s): str(p[s]) for s in syms}, "component": k,
                        "printed": fmt(b), "derived": fmt(a)}
    return None


#: A match is proved symbolically; the 40-digit evaluation at this many seeded points confirms
#: it independently of the symbolic test (an error in that test would have to agree at every
#: point by chance).
MATCH_NUMERIC_POINTS = 3


_CHECKS_ENABLED = [True]


@contextlib.contextmanager
def checks_disabled():
    """Within the block ``check`` returns the entry unchecked: for builds whose sides are not
    meant to agree (the provenance guard's perturbed build, derive/core/provenance.py)."""
    _CHECKS_ENABLED.append(False)
    try:
        yield
    finally:
        _CHECKS_ENABLED.pop()


def checks_enabled() -> bool:
    """False inside ``checks_disabled``: comparison code that asserts its own consistency (a
    documented category against the verdict found) skips those assertions too."""
    return _CHECKS_ENABLED[-1]


def check(entry):
    """Prove the verdict; raise AssertionError with a message if it does not hold.  Records in
    ``entry.proof`` what was established: for a match, symbolic equality and the largest 40-digit
    difference at MATCH_NUMERIC_POINTS sample points; for an erratum, the witness and corrected == derived."""
    if not _CHECKS_ENABLED[-1]:
        return entry
    if entry.verdict == MATCH:
        assert symbolically_equal(entry, entry.printed, numeric_first=False), f"{entry.id}: printed != derived"
        limit = entry.tolerance if entry.kind == "value" else 1e-25
        diff = numeric_difference(entry, entry.printed, n=MATCH_NUMERIC_POINTS)
        assert diff <= limit, f"{entry.id}: numeric mismatch"
        entry.proof = {"symbolically_equal": True, "numeric_difference": float(diff), "limit": limit}
    elif entry.verdict == ERRATUM:
        assert entry.explanation, f"{entry.id}: erratum without explanation"
        if entry.printed is not None:
            # the witness is the proof: a point where the two differ (by more than 1e-20 relative
            # at 40 digits, or in truth value) shows printed != derived; no symbolic test needed
            entry.witness = find_witness(entry)
            assert entry.witness is not None, f"{entry.id}: erratum but no point where printed and derived differ"
        else:
            entry.witness = {"point": {}, "component": 0, "printed": "(missing from the text)",
                             "derived": sp.sstr(entry.derived)}
        corrected_ok = None
        if entry.corrected is not None:
            assert symbolically_equal(entry, entry.corrected, numeric_first=False), f"{entry.id}: corrected != derived"
            corrected_ok = True
        entry.proof = {"witness": entry.witness is not None, "corrected_equals_derived": corrected_ok}
    elif entry.verdict == UNVERIFIED:
        assert entry.explanation, f"{entry.id}: unverified without the sources looked up"
        assert entry.printed is None and entry.corrected is None, f"{entry.id}: unverified has no print"
        entry.proof = {"unverified": True}
    else:
        raise ValueError(f"{entry.id}: unknown verdict {entry.verdict}")
    return entry
