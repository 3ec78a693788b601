"""Code generation core: SymPy expressions -> one language-neutral model per kernel -> every
target language.

A paper's derivation describes each generated function as a :class:`Kernel` (arguments,
output expressions, optional double-double program).  The core turns it, once, into a
:class:`KernelModel`: the CSE'd straight-line program, which arguments are unused or packed,
the return kind (a predicate, one value, or an output array), the operation counts.  Every
backend in ``derive.core.backends.BACKENDS`` then prints the same model in its language
(derive/core/backends/<name>/: printer, templates, output files), so that all targets
evaluate the same sequence of floating-point operations.  The core never names a language.

The kernel manifest (generated/kernels.json, :func:`manifest_entry`) is made from the same
models: for every kernel its symbol in each language, its arguments (unit, documented domain,
packed widths), its outputs, equation ids, op count and description.
"""
from __future__ import annotations

import dataclasses
import hashlib
import re
from typing import Sequence

import sympy as sp


@dataclasses.dataclass(frozen=True)
class Arg:
    """One kernel argument.  ``doc`` is its meaning with its unit in brackets
    ("[rad]", "[-]" for a dimensionless one); ``components`` names the entries of a packed
    array argument, in order; ``domain`` is the documented domain: conditions in Python syntax
    on this argument and possibly others of the kernel (e.g. ``("L2 > 0",)``, ``("abs(L1) <= L2",)``,
    ``("0 <= e < 1",)``; names: the kernel's arguments, ``abs``, ``pi``), all of which must hold;
    empty for any real.  The headers print it; the kernel manifest carries it, and the tests
    evaluate it on the argument samplers' points (tests/test_kernel_manifest.py)."""
    name: str
    doc: str          # meaning and units
    components: tuple = ()   # packed array argument: names of its entries, in order
    domain: tuple = ()

    @property
    def described(self):
        """The doc followed by the domain ("...; domain: L2 > 0"), as every backend prints it."""
        return f"{self.doc}; domain: {', '.join(self.domain)}" if self.domain else self.doc

    @property
    def width(self):
        """Doubles per point: 1, or the number of components of a packed argument."""
        return len(self.components) if self.components else 1

    @property
    def unit(self):
        """The unit: the doc's last "[...]" (None if the doc states none)."""
        units = re.findall(r"\[([^\[\]]*)\]", self.doc)
        return units[-1] if units else None


@dataclasses.dataclass
class Kernel:
    """One generated function.

    name      : language-neutral name (a backend adds the paper's prefix where it needs one)
    args      : inputs, in interface order
    outputs   : (name, expression, doc) in order; a single output is returned as a scalar
    kind      : "real" (returns doubles) or "bool" (returns a predicate)
    steps     : definitions (symbol, expression) evaluated before the outputs, in order;
                they name the nondimensional variables and are not touched by CSE
    equations : registry ids of the equations implemented, e.g. ["wgx:eq17"]; every id must
                name an entry of the paper's registry (checked by `make derive`)
    """
    name: str
    doc: str
    args: Sequence[Arg]
    outputs: Sequence[tuple]
    kind: str = "real"
    steps: Sequence[tuple] = ()
    equations: Sequence[str] = ()
    batch: bool = False            # batch form with the body repeated in the loop, vectorisable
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


def _conjuncts(expr):
    """Top-level terms of a conjunction, in the printers' canonical order."""
    if isinstance(expr, sp.And):
        return sorted(expr.args, key=sp.default_sort_key)
    return [expr]


#: what a kernel returns: a 0/1 predicate, one double, or an array of doubles (several outputs
#: or a matrix, row-major)
RETURNS = ("predicate", "value", "array")


@dataclasses.dataclass
class KernelModel:
    """The language-neutral model of one kernel, handed to every backend.

    assignments : [(Symbol, expression)] evaluated in order (steps, then CSE temporaries)
    results     : output expressions in terms of the assignments and the arguments
    returns     : "predicate", "value" or "array" (RETURNS)
    conditions  : a predicate's conjuncts, in print order (batch loops mask them one by one)
    unused      : argument names the results do not depend on
    unpack      : [(packed argument, index, component name)] of the components used
    dd_ops      : the double-double program (derive.core.doubledouble.DDOp), evaluated first
    dd_outputs  : [(double name, dd temporary)] its results usable by the assignments
    """
    kernel: Kernel
    assignments: list
    results: list
    ops: int
    returns: str
    conditions: list
    unused: list
    unpack: list
    dd_ops: list
    dd_outputs: list

    @property
    def n_out(self):
        return len(self.kernel.outputs)

    @property
    def width(self):
        """Doubles per point over all arguments."""
        return sum(a.width for a in self.kernel.args)

    def ops_text(self):
        """ "Operation count (after CSE): N (+ M double-double operations)" -- shared wording of
        every backend's docs."""
        dd = f" (+ {len(self.dd_ops)} double-double operations)" if self.dd_ops else ""
        return f"Operation count (after CSE): {self.ops}{dd}"


def kernel_model(k: Kernel) -> KernelModel:
    """The model of kernel ``k`` (runs CSE)."""
    assignments, reduced, ops = k.body()
    used = set().union(*[e.free_symbols for _, e in assignments], *[e.free_symbols for e in reduced])
    used_names = {str(u) for u in used} | (k.dd.used_args() if k.dd is not None else set())
    unpack = [(a.name, i, comp) for a in k.args for i, comp in enumerate(a.components)
              if comp in used_names]
    used_names |= {a.name for a in k.args if any(u[0] == a.name for u in unpack)}
    if k.kind == "bool":
        returns = "predicate"
    elif len(k.outputs) == 1 and not k.shape:
        returns = "value"
    else:
        returns = "array"
    return KernelModel(
        kernel=k, assignments=assignments, results=reduced, ops=ops, returns=returns,
        conditions=_conjuncts(reduced[0]) if returns == "predicate" else [],
        unused=[a.name for a in k.args if a.name not in used_names], unpack=unpack,
        dd_ops=list(k.dd.ops) if k.dd is not None else [],
        dd_outputs=[(str(sym), name) for sym, name in k.dd.outputs] if k.dd is not None else [])


@dataclasses.dataclass
class PaperContext:
    """What every backend needs of the paper besides its kernels.

    module     : generated file stem (the paper key)
    prefix     : the paper's symbol prefix ("wgx_"): C symbols, registry ids
    header     : template values of the generated file headers (title, paper, equations,
                 derive_step, tool_versions) and the paper's own template values
    extensions : {backend name: template path}: the paper's own addition to that backend's
                 module (e.g. derive/barkin_elipe/templates/numpy_api.py.j2), rendered with the
                 module's data and placed where the backend's template puts ``extension``
    """
    module: str
    prefix: str
    header: dict
    extensions: dict = dataclasses.field(default_factory=dict)


def manifest_entry(model: KernelModel, paper: PaperContext, backends) -> dict:
    """The kernel's record in generated/kernels.json (JSON types only, deterministic)."""
    k = model.kernel
    return {
        "paper": paper.module,
        "name": k.name,
        "description": k.doc,
        "equations": list(k.equations),
        "returns": model.returns,
        "args": [{"name": a.name, "doc": a.doc, "unit": a.unit, "domain": list(a.domain),
                  "width": a.width, "components": list(a.components)} for a in k.args],
        "outputs": [{"name": name, "doc": doc} for name, _, doc in k.outputs],
        "shape": list(k.shape) if k.shape else [len(k.outputs)] if model.returns == "array" else [],
        "packing": "row-major" if k.shape else ("point-major" if model.returns == "array" else "scalar"),
        "vectorised_batch": bool(k.batch),
        "ops": model.ops,
        "dd_ops": len(model.dd_ops),
        "symbols": {b.name: b.symbols(model, paper) for b in backends},
    }


def render_paper(kernels, paper: PaperContext, backends=None):
    """Render a paper's kernels in every backend: ({path under generated/: text},
    [kernel manifest entries])."""
    if backends is None:
        from .backends import BACKENDS as backends
    models = [kernel_model(k) for k in kernels]
    files = {}
    for backend in backends:
        files.update(backend.paper_files(models, paper))
    return files, [manifest_entry(m, paper, backends) for m in models]


def render_kernels(kernels, *, module, prefix, header_info, extensions=None, backends=None):
    """{relative path: text} of a list of kernels in every backend (see render_paper)."""
    paper = PaperContext(module=module, prefix=prefix, header=dict(header_info),
                         extensions=dict(extensions or {}))
    return render_paper(kernels, paper, backends)[0]


def sha256_text(text):
    return hashlib.sha256(text.encode()).hexdigest()
