"""Double-double ("dd") evaluation of selected polynomials in the generated kernels.

Why: a polynomial that nearly vanishes (e.g. the B2 factor of the WGX characteristic
polynomial near a stability boundary) loses log10(condition number) digits in double
precision whatever the evaluation order; the condition numbers met in the paper's ranges
reach ~1e5, i.e. errors ~1e-11.  Evaluating such a factor in double-double arithmetic
(an unevaluated sum hi + lo of two doubles, ~32 digits) makes its error ~1e-16 + cond*1e-32.

Why hand-written: neither C99 nor numpy has a double-double type (mpmath is scalar and far
slower).  The primitives are the classical error-free transformations, implemented in the
backends' templates (derive/core/backends/c/templates/doubledouble.c.j2,
derive/core/backends/numpy/templates/doubledouble.py.j2):

  two_sum (Knuth 1969), quick_two_sum, split and two_prod (Veltkamp/Dekker 1971), and the
  accurate dd add / mul / div of the QD library (Hida, Li, Bailey 2001, "ieee_add",
  "mul", "accurate_div").

No fused multiply-add is used, so the C and numpy kernels produce bit-identical results
(the C is compiled with -ffp-contract=off; see runtime/loader.py).  split() needs
|x| < 2^996 (no overflow of 134217729*x), far beyond any physical input here.

This module turns a SymPy expression (sums, products, integer powers, quotients of
arguments, dd variables and integer constants) into a linear list of dd operations
(target-neutral), which both templates print:

  DDOp(out, op, args)   op in {"from", "add", "mul", "mul_d", "div"};
                        args are names (str) of dd temporaries or arguments, or integer
                        constants (int, exact in double) that each backend spells as a
                        double literal of its language.
"""
from __future__ import annotations

import dataclasses

import sympy as sp

@dataclasses.dataclass(frozen=True)
class DDOp:
    out: str
    op: str
    args: tuple


class DDProgram:
    """Collects dd steps of one kernel.

    ``define(sym, expr)``: evaluate ``expr`` in dd and name the result ``sym`` (its dd
    value is ``<sym>_dd``; the double ``sym`` = hi part is then usable by ordinary steps).
    Names that are kernel arguments are promoted with "from" when first used.
    """

    def __init__(self, arg_names):
        self.arg_names = set(arg_names)
        self.ops: list[DDOp] = []
        self.defined: dict = {}          # sympy Symbol -> dd temporary name
        self.outputs: list = []          # (double symbol, dd temporary name)
        self.definitions: list = []      # (sympy Symbol, exact expression), in order: the
        #                                  program's meaning, for references evaluated elsewhere
        self._promoted: dict = {}
        self._n = 0
        self._cache: dict = {}

    def _tmp(self):
        name = f"dd{self._n}"
        self._n += 1
        return name

    def _emit(self, op, *args):
        key = (op, args)
        if key in self._cache:           # tiny CSE: identical operation on identical inputs
            return self._cache[key]
        out = self._tmp()
        self.ops.append(DDOp(out, op, tuple(args)))
        self._cache[key] = out
        return out

    @staticmethod
    def _const(c):
        if not (c.is_Integer and abs(int(c)) < 2 ** 53):
            raise ValueError(f"dd evaluation needs integer constants exact in double, got {c}")
        return int(c)

    def _leaf(self, s):
        if s in self.defined:
            return self.defined[s]
        if str(s) in self.arg_names:
            if s not in self._promoted:
                self._promoted[s] = self._emit("from", str(s))
            return self._promoted[s]
        raise ValueError(f"dd evaluation: unknown symbol {s}")

    def _eval(self, e):
        if e.is_Symbol:
            return self._leaf(e)
        if e.is_Integer:
            return self._emit("from", self._const(e))
        if e.is_Add:
            terms = sorted(e.args, key=sp.default_sort_key)
            acc = self._eval(terms[0])
            for t in terms[1:]:
                acc = self._emit("add", acc, self._eval(t))
            return acc
        if e.is_Mul:
            const = sp.Integer(1)
            num, den = [], []
            for f in sorted(e.args, key=sp.default_sort_key):
                if f.is_Integer:
                    const *= f
                elif f.is_Rational:
                    raise ValueError(f"dd evaluation: rational constant {f} (clear denominators)")
                elif f.is_Pow and f.exp.is_Integer and f.exp < 0:
                    den.append(f.base ** (-f.exp))
                else:
                    num.append(f)
            acc = None
            for f in num:
                v = self._eval(f)
                acc = v if acc is None else self._emit("mul", acc, v)
            if acc is None:
                acc = self._emit("from", self._const(const))
            elif const != 1:
                acc = self._emit("mul_d", acc, self._const(const))
            for f in den:
                acc = self._emit("div", acc, self._eval(f))
            return acc
        if e.is_Pow and e.exp.is_Integer:
            k = int(e.exp)
            if k < 0:
                return self._emit("div", self._emit("from", 1), self._eval(e.base ** (-k)))
            base = self._eval(e.base)
            acc = base
            for _ in range(k - 1):
                acc = self._emit("mul", acc, base)
            return acc
        raise ValueError(f"dd evaluation: unsupported expression {e!r}")

    def define(self, sym, expr, *, output=False):
        name = self._eval(sp.sympify(expr))
        self.defined[sym] = name
        self.definitions.append((sym, sp.sympify(expr)))
        if output:
            self.outputs.append((sym, name))
        return sym

    def used_args(self):
        return {a for op in self.ops if op.op == "from" for a in op.args if a in self.arg_names}
