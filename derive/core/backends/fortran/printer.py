"""The Fortran 2008 printer of the Fortran backend (SymPy's FCodePrinter, free form, with the
shared rules of derive/core/backends/printing.py), and the layout of long statements.

The printer emits the same operations in the same order as the C printer: both are SymPy code
printers on the same term order with the same rules for powers and constants.  Where the two
languages parse the printed text differently, the values are the same:

  * unary minus binds looser than * and / in Fortran (``-a*b`` is -(a*b), in C (-a)*b):
    negation is exact, so both round alike;
  * C's ``(c) ? (x) : (y)`` is ``merge(x, y, c)`` (both operands are evaluated, one is kept);
  * C's bitwise ``&``/``|`` of 0/1 comparisons are ``.and.``/``.or.`` of logicals.

Identifiers are Fortran's: case-insensitive, a letter first, at most 63 characters.  The
backend renames the kernel's names that would collide (``L1`` and ``l1`` in de Moraes) before
printing (``names``: sympy name -> Fortran name).
"""
from __future__ import annotations

import re

import sympy as sp
from sympy.printing.codeprinter import CodePrinter
from sympy.printing.fortran import FCodePrinter

from ..printing import MAX_UNROLLED_POWER, PrinterRules, sorted_args

#: the kind parameter of every real literal and variable (iso_fortran_env's real64)
KIND = "dp"

#: free-form line limit (F2008 3.3.2.1) and continuation lines per statement (F2008 3.3.2.6)
MAX_LINE = 132
MAX_CONTINUATIONS = 255
#: code lines are wrapped at this width (the trailing " &" included), below MAX_LINE
WRAP = 120


#: SymPy functions whose Fortran intrinsic calls the libm function the C printer calls (abs of a
#: real is C's fabs); others raise: floor and ceiling return integers in Fortran, max and min
#: treat NaN differently from fmax and fmin, sign is C's copysign-free expression
SAME_AS_C = frozenset(("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
                       "exp", "log", "Abs"))


class FortranPrinter(PrinterRules, FCodePrinter):
    """Fortran 2008 free-form printer.  Real literals carry the kind ``_dp``; symbols are
    printed under their Fortran names (``names``); unsupported constructs raise."""

    _sqrt_name = "sqrt"

    def __init__(self, names=None, settings=None):
        settings = dict(settings or {}, standard=2008, source_format="free", name_mangling=False,
                        strict=True)
        super().__init__(settings)
        self.names = dict(names or {})

    # -- literals and names --------------------------------------------------------------------
    def _literal(self, text):
        return f"{text}_{KIND}"

    def _print_Float(self, expr):
        # the digits of the C printer (17 significant, trailing zeros dropped), so that both
        # compilers round the same decimal
        num = str(expr.evalf(17))
        if "e" not in num and "." not in num:
            num += ".0"
        parts = num.split("e")
        parts[0] = parts[0].rstrip("0")
        if parts[0].endswith("."):
            parts[0] += "0"
        return self._literal("e".join(parts))

    def _print_Symbol(self, expr):
        return self.names.get(expr.name, expr.name)

    def _print_BooleanTrue(self, expr):
        return ".true."

    def _print_BooleanFalse(self, expr):
        return ".false."

    # -- operators -----------------------------------------------------------------------------
    def _print_Pow(self, expr):
        base, exp = expr.base, expr.exp
        if (exp.is_Integer and 0 < abs(int(exp)) <= MAX_UNROLLED_POWER) or exp in (sp.S.Half, -sp.S.Half):
            return super()._print_Pow(expr)                       # the shared rules
        if exp == sp.Rational(1, 3):
            raise NotImplementedError("x**(1/3): C prints cbrt(x), which Fortran 2008 lacks (an "
                                      "interface to libm's cbrt through bind(c) would be needed)")
        # anything else: base**exponent with a real exponent, i.e. libm's pow as C's pow(b, e)
        # (an integer exponent of kind integer would be expanded by the compiler instead)
        b = self._print(base) if base.is_Symbol else f"({self._print(base)})"
        return f"{b}**({self._print(exp)})"

    def _print_And(self, expr):
        return " .and. ".join(f"({self._print(a)})" for a in sorted_args(expr))

    def _print_Or(self, expr):
        return " .or. ".join(f"({self._print(a)})" for a in sorted_args(expr))

    def _print_Not(self, expr):
        return f".not. ({self._print(expr.args[0])})"

    def _print_Relational(self, expr):
        op = {"==": "==", "!=": "/=", "<": "<", "<=": "<=", ">": ">", ">=": ">="}[expr.rel_op]
        return f"{self._print(expr.lhs)} {op} {self._print(expr.rhs)}"

    def _print_Piecewise(self, expr):
        if expr.args[-1].cond != True:  # noqa: E712 (SymPy's true)
            raise ValueError("Piecewise without a final (expr, True) branch")
        code = self._print(expr.args[-1].expr)
        for e, c in reversed(expr.args[:-1]):
            code = f"merge({self._print(e)}, {code}, {self._print(c)})"
        return code

    def _print_Function(self, expr):
        name = type(expr).__name__
        if name not in SAME_AS_C:
            raise NotImplementedError(f"{name}: no Fortran intrinsic known to compute what C's does")
        # as the C printer: no numerical evaluation of constant arguments (FCodePrinter's)
        return CodePrinter._print_Function(self, expr)

    def _print_Max(self, expr):
        raise NotImplementedError("Max: Fortran's max treats NaN unlike C's fmax")

    def _print_Min(self, expr):
        raise NotImplementedError("Min: Fortran's min treats NaN unlike C's fmin")

    def _print_sign(self, expr):
        raise NotImplementedError("sign: FCodePrinter's merge/dsign is not C's expression")

    def _print_not_supported(self, expr):
        raise NotImplementedError(f"the Fortran backend cannot print {type(expr).__name__}: {expr}")

    def doprint(self, expr, assign_to=None):
        """The expression as one line of Fortran (laid out by ``wrap`` and ``StatementSplitter``)."""
        return self._print(sp.sympify(expr))


# -- identifiers --------------------------------------------------------------------------------

_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]{0,62}$")


def fortran_names(names, reserved):
    """{name: Fortran name} for ``names`` in order: a valid identifier, unique without regard
    to case among themselves and against ``reserved`` (lower case); a name that would collide
    gets trailing underscores (the first of a family keeps its spelling)."""
    taken = set(reserved)
    originals = {n.lower() for n in names}
    out = {}
    for name in names:
        if name in out:
            continue
        cand = re.sub(r"[^A-Za-z0-9_]", "_", name)
        if not cand[:1].isalpha():
            cand = "v" + cand
        while cand.lower() in taken or (cand != name and cand.lower() in originals):
            cand += "_"
        if not _NAME.match(cand):
            raise ValueError(f"{name!r}: no valid Fortran identifier (at most 63 characters)")
        taken.add(cand.lower())
        out[name] = cand
    return out


# -- long statements ----------------------------------------------------------------------------
#
# The printer writes each statement on one line; the backend lays it out here.  Free form allows
# MAX_LINE characters per line and MAX_CONTINUATIONS continuation lines per statement; a longer
# statement is rewritten into several, each operation unchanged (StatementSplitter).

_RELATIONAL = re.compile(r" (?:>=|<=|==|/=|>|<) ")
_LOGICAL = re.compile(r"\.(?:and|or|not|eqv|neqv|true|false)\.")


def _depths(text):
    """Parenthesis depth before each character of ``text``."""
    depth, out = 0, []
    for ch in text:
        if ch == ")":
            depth -= 1
        out.append(depth)
        if ch == "(":
            depth += 1
    return out


def _top_cuts(text, pattern):
    """Matches of ``pattern`` in ``text`` outside every parenthesis."""
    d = _depths(text)
    return [m for m in re.finditer(pattern, text) if d[m.start()] == 0 and d[m.end() - 1] == 0]


def split_sum(text):
    """The operands of a top-level sum, each after the first with its operator:
    "a*b + c - d*e" -> ["a*b", "+ c", "- d*e"].  The printers write a binary + or - with a
    blank each side and a unary minus with none."""
    cuts = [m.start() for m in _top_cuts(text, r" [+-] ")]
    bounds = [0] + [c + 1 for c in cuts] + [len(text)]
    return [text[a:b].strip() for a, b in zip(bounds, bounds[1:])]


def _is_real(text):
    """A real-valued expression: no relational or logical operator, no top-level comma."""
    return not (_RELATIONAL.search(text) or _LOGICAL.search(text) or _top_cuts(text, ","))


def _groups(text):
    """(start, end) of the contents of the top-level parenthesised groups of ``text``."""
    out, start = [], None
    for i, (ch, d) in enumerate(zip(text, _depths(text))):
        if ch == "(" and d == 0:
            start = i + 1
        elif ch == ")" and d == 0:
            out.append((start, i))
    return out


def _real_spans(text, base=0, whole=False):
    """Disjoint (start, end) spans of complete real operands inside ``text`` that can be
    evaluated first into a temporary without changing the parse: the contents of a real
    parenthesised group, an argument of merge(...), a side of a relational.  ``whole``: ``text``
    is itself such an operand."""
    if whole and _is_real(text):
        return [(base, base + len(text))]
    cuts = sorted([(m.start(), m.end()) for m in _top_cuts(text, ",")]
                  + [(m.start(), m.end()) for m in _top_cuts(text, _RELATIONAL.pattern)])
    bounds = [0] + [x for c in cuts for x in c] + [len(text)]
    spans = []
    for a, b in zip(bounds[::2], bounds[1::2]):
        seg = text[a:b]
        lead = len(seg) - len(seg.lstrip())
        seg = seg.strip()
        if cuts and _is_real(seg):
            spans.append((base + a + lead, base + a + lead + len(seg)))
        else:
            for gs, ge in _groups(seg):
                spans += _real_spans(seg[gs:ge], base + a + lead + gs, whole=True)
    return spans


def _break_after(text, i):
    """May a line end after text[i]?  After a blank, a comma, an opening parenthesis, or a
    * or / that is a whole operator (not part of **, /= or //): never inside a token."""
    ch = text[i]
    if ch in " ,(":
        return True
    if ch in "*/":
        return text[i - 1:i] not in ("*", "/") and text[i + 1:i + 2] not in ("*", "/", "=")
    return False


def wrap(text, indent, width=WRAP):
    """Free-form lines of one statement, broken between tokens (a blank preferred, _break_after)
    with a trailing ``&``; continuation lines are indented 4 more."""
    lines, lead = [], " " * indent
    while len(lead) + len(text) > width:
        room = min(width - len(lead) - 2, len(text) - 1)
        cut = text.rfind(" ", 0, room) + 1
        if cut < room // 3:
            cut = max([cut] + [i + 1 for i in range(room) if _break_after(text, i)])
        if cut < 8:
            raise ValueError(f"cannot break the Fortran statement {text[:80]!r}...")
        lines.append(lead + text[:cut].rstrip() + " &")
        text, lead = text[cut:].lstrip(), " " * (indent + 4)
    return lines + [lead + text]


class StatementSplitter:
    """Lays out ``lhs = rhs`` in lines that fit free form (wrap; at most MAX_CONTINUATIONS
    continuation lines).  A statement too long is rewritten without changing a floating-point
    operation or its order:

      * a sum ``x1 + x2 - x3 ...`` (Fortran and C evaluate it left to right) becomes partial
        sums ``v = x1 + x2`` then ``v = v - x3 ...``: the same additions in the same order;
      * an operand, or a parenthesised real subexpression, still too long is evaluated first
        into a new real temporary: the value the parenthesised operand has anyway.

    ``new_temp()`` returns the name of a fresh real(dp) temporary (declared by the caller)."""

    MIN_HOIST = 100        # characters: shorter subexpressions are not worth a temporary

    def __init__(self, new_temp, indent):
        self.new_temp = new_temp
        self.indent = indent

    def fits(self, stmt):
        try:
            return len(wrap(stmt, self.indent)) <= MAX_CONTINUATIONS + 1
        except ValueError:
            return False

    def lines(self, lhs, rhs, logical=False):
        return [line for stmt in self.statements(lhs, rhs, logical) for line in wrap(stmt, self.indent)]

    def statements(self, lhs, rhs, logical=False):
        if self.fits(f"{lhs} = {rhs}"):
            return [f"{lhs} = {rhs}"]
        parts = [] if logical else split_sum(rhs)
        if len(parts) > 1:
            return self._partial_sums(lhs, parts)
        return self._hoisted(lhs, rhs, logical)

    def _partial_sums(self, lhs, parts):
        out, chunk = [], None
        for part in parts:
            if not self.fits(f"{lhs} = {lhs} {part}"):          # one operand too long: first
                sign, body = (part[:2], part[2:]) if part[:2] in ("+ ", "- ") else ("", part)
                if body.startswith("-"):                        # the leading unary minus
                    sign, body = sign + "-", body[1:]
                tmp = self.new_temp()
                out += self.statements(tmp, body)
                part = sign + tmp
            if chunk is None:
                chunk = part
            elif self.fits(f"{lhs} = {chunk} {part}"):
                chunk = f"{chunk} {part}"
            else:
                out.append(f"{lhs} = {chunk}")
                chunk = f"{lhs} {part}"
        return out + [f"{lhs} = {chunk}"]

    def _hoisted(self, lhs, rhs, logical):
        spans = sorted((s for s in _real_spans(rhs, whole=False) if s[1] - s[0] >= self.MIN_HOIST),
                       key=lambda s: s[0] - s[1])
        out, chosen = [], []
        text = rhs
        for start, end in spans:
            tmp = self.new_temp()
            out += self.statements(tmp, rhs[start:end])
            chosen.append((start, end, tmp))
            text = rhs
            for s, e, t in sorted(chosen, reverse=True):
                text = text[:s] + t + text[e:]
            if self.fits(f"{lhs} = {text}"):
                return out + [f"{lhs} = {text}"]
        raise ValueError(f"the Fortran statement for {lhs} ({len(rhs)} characters) is too long "
                         "and has no real subexpression to evaluate first")
