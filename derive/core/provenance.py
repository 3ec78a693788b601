"""The registry's provenance guard: a comparison must compare a derivation with the print.

``check`` (derive/core/registry.py) proves what an entry claims about its two sides; it cannot
see where they came from.  A "match" whose derived side was taken from the transcription
compares the print with itself and always holds; an erratum whose ``corrected`` side is the
derived value itself ("corrected == derived") cannot fail.  Object identity does not reveal
either: SymPy's cache hands out the same object for equal expressions built independently.

So the guard asks what *depends* on the transcription.  It builds a paper's entries twice, the
second time with its printed module ``derive/printed/<key>.py`` perturbed -- every non-zero
SymPy expression its functions return or its constants and tables hold multiplied by 1 + 2^-20
(the same symbols and structure, so the comparison code runs unchanged), every float moved by
2^-20 relative, every rational literal written with the module's ``Rat`` likewise; integers
(counts, indices, exponents) and symbols (the names formulas are written in) are left alone --
and compares:

  * ``derived`` must be unchanged: the derivation does not read the print;
  * ``printed`` must change (when the entry has one): it is the transcription, not text
    typed elsewhere;
  * ``corrected`` (errata) must change: it is the print with the documented repair, not the
    derivation restated.

The second build runs with the checks off (``registry.checks_disabled``): the perturbed sides
are not meant to agree.  Dataclass records of the printed module (tables) are perturbed field by
field; the callables they hold (de Moraes' A11Line.reading) are reached through ``Rat``.  Used by
each paper's registry test (tests/<key>/test_registry.py), which lists the entries exempt from a
rule, each with its reason.
"""
from __future__ import annotations

import contextlib
import dataclasses
import importlib
import inspect
import numbers

import sympy as sp

from . import registry

NUMBER_SHIFT = sp.Rational(1, 2 ** 20)


def _scale(expr):
    return expr * (1 + NUMBER_SHIFT) if expr != 0 else expr


def perturb(obj):
    """The perturbed copy of a printed object (module docstring); other objects unchanged."""
    if isinstance(obj, bool) or obj is None or isinstance(obj, str):
        return obj
    if isinstance(obj, sp.MatrixBase):
        return obj.applyfunc(perturb)
    if _is_symbolic_name(obj):
        return obj
    if isinstance(obj, sp.Rel):
        return obj.func(_scale(obj.lhs), _scale(obj.rhs))
    if isinstance(obj, sp.Expr):
        return _scale(obj)
    if isinstance(obj, sp.Basic):
        return obj
    if isinstance(obj, numbers.Integral):
        return obj                      # counts, indices, exponents, equation numbers: structure
    if isinstance(obj, numbers.Real):
        if float(obj).is_integer():     # counts and 0/1 truth values written as floats: structure
            return obj
        return obj * (1 + float(NUMBER_SHIFT))
    if isinstance(obj, tuple) and hasattr(obj, "_fields"):          # namedtuple
        return type(obj)(*(perturb(x) for x in obj))
    if isinstance(obj, (list, tuple)):
        return type(obj)(perturb(x) for x in obj)
    if isinstance(obj, dict):
        return {k: perturb(v) for k, v in obj.items()}
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):   # a printed table or record
        return dataclasses.replace(obj, **{f.name: perturb(getattr(obj, f.name))
                                           for f in dataclasses.fields(obj) if f.init})
    return obj


def _perturbed_rational(*args):
    return sp.Rational(*args) * (1 + NUMBER_SHIFT)


def _wrap(fn):
    def perturbed(*args, **kw):
        return perturb(fn(*args, **kw))
    perturbed.__wrapped__ = fn
    return perturbed


def _is_symbolic_name(value):
    """Symbols (and the imaginary unit, pi, ...) are names the transcription writes formulas in,
    shared with the derivation: they are not transcribed values and are left alone."""
    return isinstance(value, (sp.Symbol, sp.core.numbers.NumberSymbol, sp.core.numbers.ImaginaryUnit,
                              sp.core.function.AppliedUndef, sp.core.function.UndefinedFunction)) or (
        isinstance(value, (tuple, list)) and value and all(isinstance(v, sp.Symbol) for v in value))


@contextlib.contextmanager
def perturbed_module(module):
    """Within the block the module's own public functions return perturbed results and its public
    constants (other than symbols) are perturbed; restored afterwards."""
    saved = {}
    if getattr(module, "Rat", None) is sp.Rational:     # the transcription's rational literals
        saved["Rat"] = sp.Rational
        module.Rat = _perturbed_rational
    for name, value in list(vars(module).items()):
        if name.startswith("_") or name in saved:
            continue
        if inspect.isfunction(value) and value.__module__ == module.__name__:
            saved[name] = value
            setattr(module, name, _wrap(value))
        elif not (inspect.ismodule(value) or inspect.isclass(value) or callable(value) or _is_symbolic_name(value)):
            new = perturb(value)
            if new is not value:
                saved[name] = value
                setattr(module, name, new)
    try:
        yield
    finally:
        for name, value in saved.items():
            setattr(module, name, value)


def _same(a, b):
    """Structural equality of two registry sides (SymPy objects, numbers, nested lists)."""
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, sp.MatrixBase) or isinstance(b, sp.MatrixBase):
        return isinstance(a, sp.MatrixBase) and isinstance(b, sp.MatrixBase) and a.shape == b.shape and \
            all(_same(x, y) for x, y in zip(a, b))
    try:
        return bool(a == b)
    except (TypeError, ValueError):
        return a is b


def _clear_comparison_caches(key):
    """Empty the lru_caches of the paper's comparisons modules (they may hold results computed
    from the print); the derivation's caches are kept (they never read it)."""
    import sys
    for name, mod in list(sys.modules.items()):
        if mod is not None and name.startswith(f"derive.{key}.comparisons"):
            for value in vars(mod).values():
                if callable(getattr(value, "cache_clear", None)):
                    value.cache_clear()


def audit(key, build_entries, entries=None):
    """Problems of provenance of a paper's entries: [(entry id, what)].

    ``build_entries()`` returns the list of the paper's registry entries (the comparisons
    module's ``entries(progress)[0]``).  It is called with ``derive.printed.<key>`` perturbed and
    the checks disabled, and compared with ``entries`` (the paper's build, if given) or with a
    plain call."""
    printed = importlib.import_module(f"derive.printed.{key}")
    with registry.checks_disabled():
        plain = {e.id: e for e in (entries if entries is not None else build_entries())}
        _clear_comparison_caches(key)
        try:
            with perturbed_module(printed):
                moved = {e.id: e for e in build_entries()}
        finally:
            _clear_comparison_caches(key)
    problems = []
    if sorted(plain) != sorted(moved):
        problems.append(("*", f"the entries differ when the print is perturbed: {sorted(set(plain) ^ set(moved))}"))
    for eid, e in plain.items():
        m = moved.get(eid)
        if m is None:
            continue
        if not _same(e.derived, m.derived) and not e.derived_from_print:
            problems.append((eid, "derived side depends on the transcription"))
        if _same(e.derived, m.derived) and e.derived_from_print:
            problems.append((eid, "declared derived_from_print, but the derived side does not depend on the print"))
        # a print that carries nothing perturbable (a claim "= 0", integers, truth values) cannot
        # show where it, or a correction of it, came from
        informative = e.printed is not None and not _same(e.printed, perturb(e.printed))
        if informative and _same(e.printed, m.printed):
            problems.append((eid, "printed side does not come from the transcription"))
        if (informative and e.verdict == registry.ERRATUM and e.corrected is not None
                and _same(e.corrected, m.corrected) and not e.corrected_from):
            problems.append((eid, "corrected side does not come from the transcription (is it the derivation?); "
                                  "build it from the print with the documented repair, or say how it is built "
                                  "(Entry.corrected_from)"))
    return problems
