"""The numpy backend: generated/python/<module>.py (needs only numpy).

Every kernel is one broadcasting function with two paths: a plain-float fast path (math
module, no arrays) when every argument is one point, and a blocked array path (BLOCK points at
a time) in three-address form: every operation a ufunc call writing into a reused work buffer
or straight into the output (buffers.py), so that a call allocates no temporary per operation.
All decisions -- the fast-path test, the return form of each path, the pack layout of a
matrix, the buffers of the array path -- are made here; the templates only lay the text out.
"""
from __future__ import annotations

import pathlib

import numpy as np

from ..base import Backend
from ..printing import dd_arguments
from .buffers import compile_block
from .printer import ArrayPrinter, ScalarPrinter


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


def _block_program(model, ap):
    """The block function of the array path (buffers.compile_block): its lines, its work
    buffers, its output views and the output specification of ``_blocked`` (dtype, trailing
    shape, zero-filled: a matrix's zero entries are not written)."""
    k = model.kernel
    inputs = [a.name for a in k.args] + [comp for _, _, comp in model.unpack]
    prologue = [f"{comp} = {arr}[..., {i}]" for arr, i, comp in model.unpack]
    statements = [(op.out, f"_dd_{op.op}({dd_arguments(op, ap)})") for op in model.dd_ops]
    statements += [(name, f"{ddname}[0]") for name, ddname in model.dd_outputs]
    statements += [(str(s), ap.doprint(e)) for s, e in model.assignments]
    if k.shape:
        dests = ["_o0"]
        outputs = [(ap.doprint(e), f"_o0[..., {', '.join(str(int(j)) for j in np.unravel_index(p, k.shape))}]")
                   for p, e in enumerate(model.results) if e != 0]
        spec = f"((float, {tuple(k.shape)}, True),)"
    else:
        dests = [f"_o{j}" for j in range(len(model.results))]
        outputs = [(ap.doprint(e), d) for e, d in zip(model.results, dests)]
        dtype = "bool" if model.returns == "predicate" else "float"
        spec = "(" + "".join(f"({dtype}, (), False), " for _ in dests) + ")"
    prog = compile_block(inputs, prologue, statements, outputs)
    return dict(lines=prog.lines, n_float=prog.n_float, n_bool=prog.n_bool, dests=dests, spec=spec,
                constants=prog.constants,
                float_names=[f"_f{j}" for j in range(prog.n_float)],
                bool_names=[f"_b{j}" for j in range(prog.n_bool)])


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
        block = _block_program(model, ap)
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
            blocked=(f"({', '.join(a.name for a in k.args)},), "
                     f"({''.join(('True' if a.components else 'False') + ', ' for a in k.args)}), "
                     f"_{k.name.upper()}_OUTPUTS, {block['n_float']}, {block['n_bool']}"),
            block_params=", ".join([a.name for a in k.args] + block["dests"] + ["_wf", "_wb"]),
            block_lines=block["lines"], block_float=block["float_names"], block_bool=block["bool_names"],
            outputs_spec=block["spec"], constants=block["constants"],
            math_names=sp_.math_names)           # read after every scalar-path print above

    def paper_data(self, models, items, paper):
        # the module's `from math import ... as _m_...` line: every function the fast paths call
        # the constants of the array paths, each defined once (buffers.constant_name: one name
        # per value), in the order of their names
        consts = {}
        for it in items:
            for name, text in it["constants"].items():
                consts.setdefault(name, text)
        return dict(uses_dd=any(m.dd_ops for m in models),
                    scalar_math=sorted(set().union(*[it["math_names"] for it in items])),
                    array_constants=[(n, consts[n], "bool" if n in ("_cTrue", "_cFalse") else "float")
                                     for n in sorted(consts)])


BACKEND = NumpyBackend()
