"""The Rust printer of the Rust backend: SymPy's RustCodePrinter with the shared rules of
derive/core/backends/printing.py, so that Rust evaluates the same floating-point operations in
the same order as C and numpy.

What differs from SymPy's RustCodePrinter, and why:

  * no float casts: RustCodePrinter rebuilds every Add and Mul with integers turned into Floats
    (``_cast_to_float``), which re-canonicalises the expression (a Float absorbs a Rational
    into one inexact constant) -- a different operation order from C.  Here Add, Mul and
    Relational are printed as CodePrinter prints them for C; integers are double literals
    already (``2.0``, the shared rules);
  * f64 methods on a receiver that binds: ``x.sin()``, ``t0.sqrt()`` for a symbol or a
    function call, ``(a + b).sin()`` / ``(-x).sqrt()`` for anything else (method calls bind
    tighter than unary minus and every binary operator in Rust, so ``-x.sqrt()`` is
    ``-(x.sqrt())``, what C's ``-sqrt(x)`` means); a constant receiver gets typed literals
    (``2.0_f64.sqrt()``: a method call on an untyped float literal does not compile);
  * pi as ``std::f64::consts::PI`` (the double the shared 21-digit literal rounds to) and a
    Float as the shortest spelling of the double C's 17 digits round to;
  * ``x**y`` beyond the unrolled powers as C prints it: ``x.cbrt()`` for y = 1/3, else
    ``x.powf(y)`` (libm's pow, as C's ``pow``; never ``powi``, which LLVM evaluates by
    repeated squaring, a different rounding);
  * And/Or as the non-short-circuit ``&`` / ``|`` of parenthesised operands, in the shared
    order (Rust's ``&`` binds tighter than comparisons, hence the parentheses; C prints the
    same);
  * a Piecewise (C's ``((c) ? (a) : (b))``) as ``(if c { a } else { b })``, the same
    conditions in the same order;
  * no parentheses rustc's unused_parens lint flags (a doubled or a statement-level pair);
  * never ``mul_add``: Rust (LLVM without fast-math flags) neither contracts a*b + c into an
    FMA nor reassociates, so the printed order is the evaluated order.
"""
from __future__ import annotations

import sympy as sp
from sympy.printing.codeprinter import CodePrinter
from sympy.printing.rust import RustCodePrinter

from ..printing import MAX_UNROLLED_POWER, PrinterRules, sorted_args

#: Rust keywords and reserved words that SymPy's list lacks (2021 edition)
_MORE_RESERVED = ("union", "try", "dyn", "async", "await")


def enclosed(text):
    """Whether ``text`` is one parenthesised group "(...)" (its first "(" closes at the end):
    adding parentheses around it, or keeping them at statement level, is what rustc's
    unused_parens lint flags."""
    if not (text.startswith("(") and text.endswith(")")):
        return False
    depth = 0
    for i, ch in enumerate(text):
        depth += ch == "("
        depth -= ch == ")"
        if depth == 0:
            return i == len(text) - 1
    return False


def statement(text):
    """A printed expression at statement level (a ``let`` initialiser, an array element, a
    function's tail): without one enclosing pair of parentheses (rustc's unused_parens)."""
    while enclosed(text):
        text = text[1:-1]
    return text


class RustPrinter(PrinterRules, RustCodePrinter):
    """Rust (f64) printer; see the module docstring."""

    _sqrt_name = "sqrt"

    def __init__(self, settings=None):
        super().__init__(dict(settings or {}))
        self.reserved_words |= set(_MORE_RESERVED)
        self._typed = 0          # > 0 while printing a constant method receiver

    # -- literals ----------------------------------------------------------------------------
    def _literal(self, text):
        return f"{text}_f64" if self._typed else text

    def _print_Float(self, expr, _type=False):
        # the double that C's literal denotes (C89CodePrinter prints 17 significant digits),
        # in its shortest round-trip spelling (clippy's excessive_precision)
        value = float(str(expr.evalf(17)))
        if value != value or value in (float("inf"), float("-inf")):
            return {"nan": "f64::NAN", "inf": "f64::INFINITY", "-inf": "f64::NEG_INFINITY"}[repr(value)]
        text = repr(value)
        return self._literal(text if ("." in text or "e" in text) else text + ".0")

    def _print_Integer(self, expr, _type=False):
        return super()._print_Integer(expr)

    def _print_Rational(self, expr, _type=False):
        return super()._print_Rational(expr)

    def _print_Pi(self, expr, _type=False):
        # std's PI is the double nearest pi, the one the shared 21-digit literal rounds to
        # (and clippy's approx_constant rejects that literal)
        return "std::f64::consts::PI"

    # -- arithmetic: C's order, no casts --------------------------------------------------------
    def _print_Add(self, expr, order=None):
        return CodePrinter._print_Add(self, expr, order=order)

    def _print_Mul(self, expr, **kwargs):
        return CodePrinter._print_Mul(self, expr, **kwargs)

    def _print_Relational(self, expr):
        return f"{self._print(expr.lhs)} {expr.rel_op} {self._print(expr.rhs)}"

    def _print_Pow(self, expr):
        base, exp = expr.base, expr.exp
        if exp == -1:
            # the shared rule's 1.0/(b); without doubled parentheses when b is "(x + y)"
            b = self.parenthesize(base, sp.printing.precedence.PRECEDENCE["Mul"] + 1)
            return f"{self._literal('1.0')}/{b if enclosed(b) else f'({b})'}"
        if (exp.is_Integer and 0 < abs(int(exp)) <= MAX_UNROLLED_POWER) or exp in (sp.S.Half, -sp.S.Half):
            return PrinterRules._print_Pow(self, expr)      # unrolled powers, sqrt, 1/sqrt
        if exp == sp.Rational(1, 3):
            return f"{self._receiver(base)}.cbrt()"
        return f"{self._receiver(base)}.powf({self._print(exp)})"

    # -- method calls --------------------------------------------------------------------------
    def _receiver(self, expr):
        """``expr`` printed as the receiver of a method call."""
        if expr.is_number:
            self._typed += 1
            try:
                text = self._print(expr)
            finally:
                self._typed -= 1
            return text if (expr.is_Integer or expr.is_Float) and expr >= 0 else f"({text})"
        text = self._print(expr)
        if expr.is_Symbol or (expr.is_Function and expr.func.__name__ in self.known_functions):
            return text                         # a name, or a method call: postfix, binds
        return text if enclosed(text) else f"({text})"

    _print_caller_var = _receiver

    def _sqrt_call(self, base):
        return f"{self._receiver(base)}.sqrt()"

    def _print_Piecewise(self, expr):
        """C's nested ternary ``((c1) ? (e1) : ((c2) ? ... : (e)))`` as one parenthesised
        ``if`` expression, same conditions in the same order (only the branch taken is
        evaluated in both languages)."""
        if expr.args[-1].cond != True:      # noqa: E712 (a SymPy Boolean)
            raise ValueError("a Piecewise needs a final (expr, True) branch, as in C")
        parts = []
        for i, (e, c) in enumerate(expr.args):
            body = statement(self._print(e))
            if i == 0:
                parts.append(f"if {statement(self._print(c))} {{ {body} }}")
            elif c == True:                 # noqa: E712
                parts.append(f"else {{ {body} }}")
            else:
                parts.append(f"else if {statement(self._print(c))} {{ {body} }}")
        return f"({' '.join(parts)})"

    # -- Booleans ------------------------------------------------------------------------------
    def _print_And(self, expr):
        return " & ".join(f"({self._print(a)})" for a in sorted_args(expr))

    def _print_Or(self, expr):
        return " | ".join(f"({self._print(a)})" for a in sorted_args(expr))

    def _print_Not(self, expr):
        return f"!({self._print(expr.args[0])})"

    def _print_BooleanTrue(self, expr, _type=False):
        return "true"

    def _print_BooleanFalse(self, expr, _type=False):
        return "false"

    def ident(self, name):
        """A kernel argument's or temporary's name as a Rust identifier (a keyword gets the
        printer's suffix, exactly as the printed expressions spell the symbol)."""
        return self._print(sp.Symbol(name))
