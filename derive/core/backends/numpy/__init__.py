"""The numpy backend: generated/python/<module>.py (needs only numpy).

Every kernel is one broadcasting function with two paths: a plain-float fast path (math
module, no arrays) when every argument is one point, and a blocked array path (BLOCK points at
a time, step arrays deleted after their last use).  All decisions -- the fast-path test, the
return form of each path, the pack layout of a matrix -- are made here; the templates only lay
the text out.
"""
from __future__ import annotations

import pathlib

from ..base import Backend
from ..printing import dd_arguments
from .printer import ArrayPrinter, ScalarPrinter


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


class NumpyBackend(Backend):
    name = "numpy"
    folder = pathlib.Path(__file__).resolve().parent
    outputs = (("module.py.j2", "python/{module}.py"),)

    def symbols(self, model, paper):
        name = f"{paper.module}.{model.kernel.name}"      # one function: scalars and arrays
        return {"scalar": name, "batch": name}

    def kernel_data(self, model, paper):
        k = model.kernel
        ap, sp_ = ArrayPrinter(), ScalarPrinter()
        plain = [a.name for a in k.args if not a.components]
        packed = [a.name for a in k.args if a.components]
        tests = [" is ".join(f"type({a})" for a in plain) + " is float"] if plain else []
        tests += [f"_float_point({a})" for a in packed]

        params = []
        for a in k.args:
            params.append(f"    {a.name} : {a.described}")
            if a.components:
                params.append(f"        array of shape (..., {a.width}), last axis: {', '.join(a.components)}")
        if model.returns == "predicate":
            returns_doc = ["    bool ndarray: the predicate."]
        elif k.shape:
            returns_doc = [f"    ndarray of shape (...,) + {k.shape}: {k.outputs[0][2]}"]
        else:
            returns_doc = [f"    {name} : {doc}" for name, _, doc in k.outputs]

        sc_results = [sp_.doprint(e) for e in model.results]
        if model.returns == "predicate":
            fast_return = ("bool", [f"bool({sc_results[0]})"])
        elif k.shape:
            fast_return = ("matrix", [c for c, e in zip(sc_results, model.results) if e != 0])
        else:
            # constants wrapped in float(), the others are float already (the scalar printer
            # emits only float arithmetic and math functions)
            codes = [c if e.free_symbols else f"float({c})" for c, e in zip(sc_results, model.results)]
            fast_return = ("value" if len(codes) == 1 else "tuple", codes)
        sc_steps = [(str(s), sp_.doprint(e)) for s, e in model.assignments]
        dels = _last_uses(model.assignments, model.results)
        tails = ", ".join(f"{a.name}[..., 0]" if a.components else a.name for a in k.args)
        return dict(
            name=k.name, argnames=", ".join(a.name for a in k.args),
            doc=k.doc.replace("\n", "\n    "), params_doc=params, returns_doc=returns_doc,
            implements=f"Implements {', '.join(k.equations)}.  {model.ops_text()}.",
            layout=_pack_layout(model.results) if k.shape else None, shape=str(k.shape),
            fast_test=" and ".join(tests), packed=packed,
            unpack=model.unpack,
            dd_ops=[(op.out, op.op, dd_arguments(op, ap)) for op in model.dd_ops],
            dd_outputs=model.dd_outputs,
            sc_steps=sc_steps,
            fast_return=fast_return,
            scalar_point=f"_scalar_point(({''.join(a + ', ' for a in plain)}), ({''.join(a + ', ' for a in packed)}))",
            float_call=", ".join(f"[float(c) for c in {a.name}]" if a.components else f"float({a.name})" for a in k.args),
            blocked=f"({', '.join(a.name for a in k.args)},), ({''.join(('True' if a.components else 'False') + ', ' for a in k.args)})",
            py_steps=[(str(s), ap.doprint(e), d) for (s, e), d in zip(model.assignments, dels)],
            array_return="matrix" if k.shape else ("single" if len(k.outputs) == 1 else "tuple"),
            py_outputs=[ap.doprint(e) for e in model.results],
            tails=tails, dtype="bool" if model.returns == "predicate" else "float",
            math_names=sp_.math_names)           # read after every scalar-path print above

    def paper_data(self, models, items, paper):
        # the module's `from math import ... as _m_...` line: every function the fast paths call
        return dict(uses_dd=any(m.dd_ops for m in models),
                    scalar_math=sorted(set().union(*[it["math_names"] for it in items])))


BACKEND = NumpyBackend()
