"""The C99 printer of the C backend (SymPy's C99CodePrinter with the shared rules of
derive/core/backends/printing.py)."""
from __future__ import annotations

from sympy.printing.c import C99CodePrinter

from ..printing import PrinterRules, sorted_args


class CPrinter(PrinterRules, C99CodePrinter):
    """C99 printer.  Boolean AND/OR of relationals are printed as the bitwise & | of the 0/1
    comparison results: no short-circuit branches, so batch loops can be vectorised."""
    _sqrt_name = "sqrt"

    def _print_And(self, expr):
        return " & ".join(f"({self._print(a)})" for a in sorted_args(expr))

    def _print_Or(self, expr):
        return " | ".join(f"({self._print(a)})" for a in sorted_args(expr))
