"""Printing rules shared by every backend's SymPy printer, so that all targets evaluate the
*same* sequence of floating-point operations (bit-identical results on IEEE hardware where
they call the same libm and nothing contracts a*b+c into an FMA):

  * small integer powers are written as repeated multiplication, negative ones as 1/(...);
    x**(1/2) as sqrt(x), x**(-1/2) as 1/sqrt(x);
  * rationals as (p/q) of two double literals; pi as a 21-digit literal (no M_PI: not ISO C);
  * the term order of each Add is SymPy's canonical one, memoised across printers.

A backend's printer is ``PrinterRules`` mixed into a SymPy code printer; it spells a double
literal with ``_literal(text)`` (text is a decimal such as "2.0": C and Python print it as
it is, Fortran appends its kind) and sqrt with ``_sqrt_name``.
"""
from __future__ import annotations

import sympy as sp

MAX_UNROLLED_POWER = 16

#: Term order of each Add printed, shared by every printer instance of a run: the backends
#: print the same expressions, and SymPy's canonical ordering (as_ordered_terms: a sort key per
#: term, evaluating each coefficient numerically) is most of the printing time.
_TERM_ORDER = {}

PI_DIGITS = "3.14159265358979323846"


class PrinterRules:
    """Shared printing rules: powers, rationals, integers, pi; the memoised term order."""

    _sqrt_name = "sqrt"

    def _literal(self, text):
        """A double constant spelt in the target language (``text``: a decimal like "2.0")."""
        return text

    def _as_ordered_terms(self, expr, order=None):
        key = (expr, order or self.order)
        hit = _TERM_ORDER.get(key)
        if hit is None:
            hit = _TERM_ORDER[key] = super()._as_ordered_terms(expr, order)
        return list(hit)

    def _sqrt_call(self, base):
        return f"{self._sqrt_name}({self._print(base)})"

    def _print_Pow(self, expr):
        base, exp = expr.base, expr.exp
        one = self._literal("1.0")
        if exp.is_Integer and 0 < abs(int(exp)) <= MAX_UNROLLED_POWER:
            b = self.parenthesize(base, sp.printing.precedence.PRECEDENCE["Mul"] + 1)
            prod = "*".join([b] * abs(int(exp)))
            if exp < 0:
                return f"{one}/({prod})"
            return prod if exp == 1 else f"({prod})"
        if exp == sp.S.Half:
            return self._sqrt_call(base)
        if exp == -sp.S.Half:
            return f"{one}/{self._sqrt_call(base)}"
        return super()._print_Pow(expr)

    def _print_Rational(self, expr):
        return f"{self._literal(f'{expr.p}.0')}/{self._literal(f'{expr.q}.0')}"

    def _print_Integer(self, expr):
        return self._literal(f"{int(expr)}.0")

    def _print_Pi(self, expr):
        return self._literal(PI_DIGITS)


def dd_arguments(op, printer, name=str):
    """The arguments of a double-double operation (derive.core.doubledouble.DDOp) as one
    comma-separated text: a name (a temporary or an argument) through ``name`` (a backend's
    renaming), an integer constant as the printer's double literal."""
    return ", ".join(name(a) if isinstance(a, str) else printer._literal(f"{a}.0") for a in op.args)


def sorted_args(expr):
    """The arguments of a Boolean And/Or in the order every backend prints them."""
    return sorted(expr.args, key=sp.default_sort_key)
