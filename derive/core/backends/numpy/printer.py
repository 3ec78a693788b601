"""The printers of the numpy backend: array code (NumPyPrinter, ``np.`` functions) and the
plain-float fast path (``math`` functions under module-level aliases), both with the shared
rules of derive/core/backends/printing.py, so that the two paths and the other languages
evaluate the same operations in the same order."""
from __future__ import annotations

from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

from ..printing import PrinterRules, sorted_args


class ArrayPrinter(PrinterRules, NumPyPrinter):
    _sqrt_name = "np.sqrt"

    def __init__(self, settings=None):
        super().__init__(settings)
        self._module = "np"

    def _module_format(self, fqn, register=True):
        return super()._module_format(fqn, register).replace("numpy.", "np.")

    def _chain(self, func, expr):
        args = [self._print(a) for a in sorted_args(expr)]
        out = args[0]
        for a in args[1:]:
            out = f"np.{func}({out}, {a})"
        return out

    def _print_And(self, expr):
        return self._chain("logical_and", expr)

    def _print_Or(self, expr):
        return self._chain("logical_or", expr)


class ScalarPrinter(PrinterRules, PythonCodePrinter):
    """Plain-Python printer for the scalar fast path of the numpy modules: the math functions
    under module-level aliases (``_m_sqrt``, ``_m_cos``: one global lookup per call instead of
    a global plus an attribute lookup, ~6 ns each), ``and``/``or``; the same operation order as
    the array printer (shared rules), so the two paths round alike except where math and numpy
    implement a function differently.  ``math_names`` collects the functions printed, for the
    module's ``from math import ... as _m_...`` line."""
    _sqrt_name = "_m_sqrt"

    def __init__(self, settings=None):
        super().__init__(settings)
        self.math_names = {"sqrt"}

    def _module_format(self, fqn, register=True):
        if fqn.startswith("math."):
            name = fqn.split(".", 1)[1]
            self.math_names.add(name)
            return f"_m_{name}"
        return super()._module_format(fqn, register)

    def _print_And(self, expr):
        return " and ".join(f"({self._print(a)})" for a in sorted_args(expr))

    def _print_Or(self, expr):
        return " or ".join(f"({self._print(a)})" for a in sorted_args(expr))
