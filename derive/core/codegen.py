"""Code generation: SymPy expressions -> C99 and numpy kernels through Jinja templates.

One small core, one printer per target.  Templates (templates/c, templates/python) hold layout
and names only; every mathematical decision (variables, CSE, printing) is made here.

Printer pitfalls fixed for both targets, so that C and numpy evaluate the *same* sequence of
floating-point operations (and give bit-identical results on IEEE hardware without FMA
contraction, which ISO C99 mode leaves off by default):
  * small integer powers are written as repeated multiplication, negative ones as 1.0/(...);
    x**(1/2) as sqrt(x);
  * rationals as (p.0/q.0); no M_PI (not ISO C), no long-double 'L' suffixes;
  * relational / boolean expressions as && || in C and numpy.logical_and/or in Python.
"""
from __future__ import annotations

import dataclasses
import hashlib
from typing import Sequence

import jinja2
import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

MAX_UNROLLED_POWER = 16


#: Term order of each Add printed, shared by every printer instance of a run: the C, numpy and
#: scalar printers print the same expressions, and SymPy's canonical ordering (as_ordered_terms:
#: a sort key per term, evaluating each coefficient numerically) is most of the printing time.
_TERM_ORDER = {}


class _KernelPrinterMixin:
    """Shared printing rules: powers, rationals, pi; the memoised term order."""

    def _as_ordered_terms(self, expr, order=None):
        key = (expr, order or self.order)
        hit = _TERM_ORDER.get(key)
        if hit is None:
            hit = _TERM_ORDER[key] = super()._as_ordered_terms(expr, order)
        return list(hit)

    def _print_Pow(self, expr):
        base, exp = expr.base, expr.exp
        if exp.is_Integer and 0 < abs(int(exp)) <= MAX_UNROLLED_POWER:
            b = self.parenthesize(base, sp.printing.precedence.PRECEDENCE["Mul"] + 1)
            prod = "*".join([b] * abs(int(exp)))
            if exp < 0:
                return f"1.0/({prod})"
            return prod if exp == 1 else f"({prod})"
        if exp == sp.S.Half:
            return f"{self._sqrt_name}({self._print(base)})"
        if exp == -sp.S.Half:
            return f"1.0/{self._sqrt_name}({self._print(base)})"
        return super()._print_Pow(expr)

    def _print_Rational(self, expr):
        return f"{expr.p}.0/{expr.q}.0"

    def _print_Pi(self, expr):
        return "3.14159265358979323846"


class CPrinter(_KernelPrinterMixin, C99CodePrinter):
    """C99 printer.  Boolean AND/OR of relationals are printed as the bitwise & | of the 0/1
    comparison results: no short-circuit branches, so batch loops can be vectorised."""
    _sqrt_name = "sqrt"

    def _print_And(self, expr):
        return " & ".join(f"({self._print(a)})" for a in sorted(expr.args, key=sp.default_sort_key))

    def _print_Or(self, expr):
        return " | ".join(f"({self._print(a)})" for a in sorted(expr.args, key=sp.default_sort_key))

    def _print_Integer(self, expr):
        return f"{int(expr)}.0"


class PythonPrinter(_KernelPrinterMixin, NumPyPrinter):
    _sqrt_name = "np.sqrt"

    def __init__(self, settings=None):
        super().__init__(settings)
        self._module = "np"

    def _module_format(self, fqn, register=True):
        return super()._module_format(fqn, register).replace("numpy.", "np.")

    def _print_Integer(self, expr):
        return f"{int(expr)}.0"

    def _chain(self, func, expr):
        args = [self._print(a) for a in sorted(expr.args, key=sp.default_sort_key)]
        out = args[0]
        for a in args[1:]:
            out = f"np.{func}({out}, {a})"
        return out

    def _print_And(self, expr):
        return self._chain("logical_and", expr)

    def _print_Or(self, expr):
        return self._chain("logical_or", expr)


class ScalarPythonPrinter(_KernelPrinterMixin, PythonCodePrinter):
    """Plain-Python printer for the scalar fast path of the numpy modules: the math functions
    under module-level aliases (``_m_sqrt``, ``_m_cos``: one global lookup per call instead of
    a global plus an attribute lookup, ~6 ns each), ``and``/``or``; the same operation order as
    the numpy printer (shared mixin), so the two paths round alike except where math and numpy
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

    def _print_Integer(self, expr):
        return f"{int(expr)}.0"

    def _print_And(self, expr):
        return " and ".join(f"({self._print(a)})" for a in sorted(expr.args, key=sp.default_sort_key))

    def _print_Or(self, expr):
        return " or ".join(f"({self._print(a)})" for a in sorted(expr.args, key=sp.default_sort_key))


@dataclasses.dataclass(frozen=True)
class Arg:
    name: str
    doc: str          # meaning and units
    components: tuple = ()   # packed array argument: names of its entries, in order

    def c_param(self):
        return f"const double {self.name}[{len(self.components)}]" if self.components else f"double {self.name}"


@dataclasses.dataclass
class Kernel:
    """One generated function.

    name      : Python name (the C name is prefix + name)
    args      : inputs, in interface order
    outputs   : (name, expression, doc) in order; a single output is returned as a scalar
    kind      : "real" (returns doubles) or "bool" (returns a predicate)
    steps     : definitions (symbol, expression) evaluated before the outputs, in order;
                they name the nondimensional variables and are not touched by CSE
    equations : ids of the equations implemented, e.g. ["wgx:eq17"]
    """
    name: str
    doc: str
    args: Sequence[Arg]
    outputs: Sequence[tuple]
    kind: str = "real"
    steps: Sequence[tuple] = ()
    equations: Sequence[str] = ()
    batch: bool = False            # also emit a C loop over arrays (prefix + name + "_n")
    shape: tuple = ()              # matrix-valued kernel: outputs are the row-major entries
    dd: object = None              # doubledouble.DDProgram: dd-evaluated values, computed first;
                                   # its output symbols are doubles usable in steps/outputs
    cse: bool = True               # False: the steps already share every subexpression (e.g. a
                                   # product rule written out step by step); skip sympy.cse

    def body(self):
        """Steps + CSE of the outputs -> (assignments, output expressions, op count)."""
        exprs = [e for _, e, _ in self.outputs]
        if self.cse:
            repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("t"), optimizations="basic",
                                   order="canonical")
        else:
            repl, reduced = [], [sp.sympify(x) for x in exprs]
        assignments = _prune(list(self.steps) + list(repl), reduced)
        ops = sum(sp.count_ops(e) for _, e in assignments) + sum(sp.count_ops(e) for e in reduced)
        return assignments, reduced, int(ops)


def _prune(assignments, results):
    """Drop definitions that no result depends on (C compilers warn on unused variables)."""
    needed = set().union(*[e.free_symbols for e in results])
    kept = []
    for sym, expr in reversed(assignments):
        if sym in needed:
            kept.append((sym, expr))
            needed |= expr.free_symbols
    return kept[::-1]


def _last_uses(assignments, results):
    """For each step i, the step names whose last use is step i (not used by any result): the
    array path deletes them there, so that a block's working set holds only live arrays."""
    in_results = set().union(*[e.free_symbols for e in results]) if results else set()
    names = {s for s, _ in assignments}
    last = {}
    for i, (_, e) in enumerate(assignments):
        for u in e.free_symbols & names:
            last[u] = i
    dels = [[] for _ in assignments]
    for u, i in last.items():
        if u not in in_results:
            dels[i].append(str(u))
    return [sorted(d) for d in dels]


def _pack_layout(entries):
    """struct format (native byte order, no alignment) writing the nonzero entries of a
    row-major float64 array in place: '8x' per zero entry, 'd' per other one."""
    fmt, zeros = "=", 0
    for e in entries:
        if e == 0:
            zeros += 1
            continue
        fmt += (f"{8 * zeros}x" if zeros else "") + "d"
        zeros = 0
    return fmt


def _conjuncts(expr):
    """Top-level terms of a conjunction, in the printers' canonical order."""
    if isinstance(expr, sp.And):
        return sorted(expr.args, key=sp.default_sort_key)
    return [expr]


def render_kernels(kernels, *, template_env, module, prefix, header_info):
    """Render the C header, C source and Python module for a list of kernels.

    Returns {relative path: text}.
    """
    cprint, pprint, sprint = CPrinter(), PythonPrinter(), ScalarPythonPrinter()
    items = []
    for k in kernels:
        assignments, reduced, ops = k.body()
        used = set().union(*[e.free_symbols for _, e in assignments], *[e.free_symbols for e in reduced])
        used_names = {str(u) for u in used} | (k.dd.used_args() if k.dd is not None else set())
        unpack = [(a.name, i, comp) for a in k.args for i, comp in enumerate(a.components)
                  if comp in used_names]
        used_names |= {a.name for a in k.args if any(u[0] == a.name for u in unpack)}
        dd_ops = list(k.dd.ops) if k.dd is not None else []
        dd_outputs = [(str(sym), name) for sym, name in k.dd.outputs] if k.dd is not None else []
        items.append({
            "kernel": k,
            "unused": [a.name for a in k.args if a.name not in used_names],
            "c_name": prefix + k.name,
            "ops": ops,
            "c_steps": [(str(s), cprint.doprint(e)) for s, e in assignments],
            "py_steps": [(str(s), pprint.doprint(e)) for s, e in assignments],
            "py_dels": _last_uses(assignments, reduced),
            "c_outputs": [(name, cprint.doprint(e), doc) for (name, _, doc), e in zip(k.outputs, reduced)],
            "py_outputs": [(name, pprint.doprint(e), doc) for (name, _, doc), e in zip(k.outputs, reduced)],
            "sc_steps": [(str(s), sprint.doprint(e)) for s, e in assignments],
            "sc_outputs": [(name, sprint.doprint(e), doc) for (name, _, doc), e in zip(k.outputs, reduced)],
            # scalar-path return values: constants wrapped in float(), the others are float
            # already (the scalar printer emits only float arithmetic and math functions)
            "sc_returns": [sprint.doprint(e) if e.free_symbols else f"float({sprint.doprint(e)})"
                           for e in reduced],
            # a matrix is written into np.zeros(shape) by one struct.pack_into whose format
            # skips the identically zero entries (pad bytes): three times cheaper than
            # np.array(list of all entries), and bit-identical ('d' is the IEEE double)
            "sc_layout": _pack_layout(reduced) if k.shape else None,
            "sc_packed": [sprint.doprint(e) for e in reduced if e != 0] if k.shape else None,
            "c_conditions": [cprint.doprint(c) for c in _conjuncts(reduced[0])] if k.kind == "bool" else [],
            "dd_ops": dd_ops,
            "unpack": unpack,
            "c_params": ", ".join(a.c_param() for a in k.args),
            "dd_outputs": dd_outputs,
        })
    ctx = dict(module=module, prefix=prefix, items=items, scalar_math=sorted(sprint.math_names),
               uses_dd=any(it["dd_ops"] for it in items), **header_info)
    files = {}
    for tpl, path in (("c/header.h.j2", f"c/{module}.h"), ("c/source.c.j2", f"c/{module}.c"),
                      ("python/module.py.j2", f"python/{module}.py")):
        files[path] = template_env.get_template(tpl).render(**ctx).rstrip() + "\n"
    return files


def template_environment(template_dir):
    return jinja2.Environment(loader=jinja2.FileSystemLoader(str(template_dir)),
                              keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True,
                              undefined=jinja2.StrictUndefined)


def sha256_text(text):
    return hashlib.sha256(text.encode()).hexdigest()
