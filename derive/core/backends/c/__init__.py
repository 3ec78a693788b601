"""The C backend: generated/c/<module>.h and <module>.c (C99, C11, C++11; libm only).

Every kernel <prefix><name> has a scalar form (a predicate returns int, one output a double,
several outputs or a matrix fill ``double out[M]``) and a batch form <prefix><name>_n over n
points (point-major arrays).  A kernel marked ``batch`` repeats its body inside the loop and
accumulates a predicate as a 1.0/0.0 mask, which is what lets compilers vectorise it; the
others loop over the static inline body.  All decisions are made here; the templates only lay
the text out.
"""
from __future__ import annotations

import pathlib

from ..base import Backend
from ..printing import dd_arguments
from .printer import CPrinter

def _param(arg):
    return f"const double {arg.name}[{arg.width}]" if arg.components else f"double {arg.name}"


class CBackend(Backend):
    name = "c"
    folder = pathlib.Path(__file__).resolve().parent
    outputs = (("header.h.j2", "c/{module}.h"), ("source.c.j2", "c/{module}.c"))

    def symbols(self, model, paper):
        c_name = paper.prefix + model.kernel.name
        return {"scalar": c_name, "batch": c_name + "_n"}

    def kernel_data(self, model, paper):
        k, pr = model.kernel, CPrinter()
        c_name = paper.prefix + k.name
        n_out = model.n_out
        rtype = {"predicate": "int", "value": "double", "array": "void"}[model.returns]
        params = ", ".join(_param(a) for a in k.args)
        if model.returns == "array":
            params += f", double out[{n_out}]"
        arg_names = ", ".join(a.name for a in k.args)
        impl_args = arg_names + (", out" if model.returns == "array" else "")
        outputs = [(name, pr.doprint(e)) for (name, _, _), e in zip(k.outputs, model.results)]

        doc = [f" * {c_name}: " + k.doc.replace("\n", "\n * "), " *"]
        for a in k.args:
            doc.append(f" *   {a.name}: {a.described}")
            if a.components:
                doc.append(f" *     {a.name}[i], i = 0..{a.width - 1}: {', '.join(a.components)}")
        if model.returns == "predicate":
            doc.append(" * Returns 1 if the predicate holds, else 0.")
        elif k.shape:
            doc.append(f" *   out[{n_out}]: {k.outputs[0][2]}, row-major {k.shape[0]}x{k.shape[1]}")
        elif model.returns == "value":
            doc.append(f" * Returns {k.outputs[0][0]}: {k.outputs[0][2]}")
        else:
            doc += [f" *   out[{i}] = {name}: {d}" for i, (name, _, d) in enumerate(k.outputs)]
        doc.append(f" * Implements: {', '.join(k.equations)}.  {model.ops_text()}.")

        batch_params = "long n, " + "".join(f"const double *{a.name}_v, " for a in k.args) + "double *out"
        restrict = paper.prefix.upper() + "RESTRICT"
        batch_params_restrict = ("long n, " + "".join(f"const double *{restrict} {a.name}_v, " for a in k.args)
                                 + f"double *{restrict} out")
        if k.batch:
            result = ("1.0 if the predicate holds at point i, else 0.0 (a double\n * mask: an int output "
                      "keeps compilers from vectorising the loop)" if model.returns == "predicate"
                      else "the result at point i")
            batch_doc = (f"/* {c_name}_n: {c_name} applied elementwise to n points (input arrays of length n,\n"
                         f" * not overlapping out); vectorised (the body is repeated in the loop).  out[i] = {result}. */")
        else:
            packed = "".join(f", {a.name}_v n x {a.width}" for a in k.args if a.components)
            index = "i" if model.returns != "array" else f"i * {n_out} + j"
            mask = " (1/0 as double)" if model.returns == "predicate" else ""
            batch_doc = f"/* {c_name}_n: {c_name} at n points{packed}; out[{index}]{mask}. */"
        point_args = [f"{a.name}_v + i * {a.width}" if a.components else f"{a.name}_v[i]" for a in k.args]
        if model.returns == "array":
            loop_call = f"{c_name}_impl({''.join(x + ', ' for x in point_args)}out + i * {n_out});"
        else:
            loop_call = f"out[i] = {c_name}_impl({', '.join(point_args)});"
        return dict(
            c_name=c_name, rtype=rtype, params=params, impl_args=impl_args,
            prototype=f"{rtype} {c_name}({params});", doc_lines=doc, batch_doc=batch_doc,
            batch_params=batch_params, batch_params_restrict=batch_params_restrict,
            equations=", ".join(k.equations),
            unused=model.unused, unpack=model.unpack,
            dd_ops=[(op.out, op.op, dd_arguments(op, pr)) for op in model.dd_ops],
            dd_outputs=model.dd_outputs,
            steps=[(str(s), pr.doprint(e)) for s, e in model.assignments],
            returns_value=model.returns != "array", outputs=outputs,
            vectorised=bool(k.batch),
            loads=[(a.name, a.name in model.unused) for a in k.args],
            conditions=[pr.doprint(c) for c in model.conditions],
            mask=model.returns == "predicate",
            loop_call=loop_call)

    def paper_data(self, models, items, paper):
        return dict(uses_dd=any(m.dd_ops for m in models))


BACKEND = CBackend()
