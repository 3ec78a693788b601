"""The Rust backend: the crate generated/rust/ (package ``satstab_kernels``, edition 2021, no
dependencies, ``#![forbid(unsafe_code)]``), one module src/<paper key>.rs per paper.

Every kernel is a safe function of the module: ``pub fn <name>(a: f64, coeffs: &[f64; K])``
returning ``bool`` (a predicate), ``f64`` (one output) or ``[f64; M]`` (several outputs or a
matrix, row-major as in C), and a batch form ``pub fn <name>_n(a: &[f64], coeffs: &[f64],
out: &mut [f64])`` over n points, laid out as C's ``_n`` (packed arguments point-major, n x K;
out n x M; a predicate as 1.0/0.0), which panics if the lengths disagree.  The operations are
printed in the same order as C (derive/core/backends/rust/printer.py), and rustc neither
contracts nor reassociates floating-point arithmetic, so on the same libm the results are C's
bit for bit (tests/test_backend_rust.py).

The crate's Cargo.toml, src/lib.rs and its test tests/kernels.rs (scalar == batch at sample
points, for every kernel of the kernel manifest) are made from the manifest
(``package_files``).  All decisions are made here; the templates only lay the text out.
"""
from __future__ import annotations

import pathlib
import re

from ..base import Backend
from ..printing import dd_arguments
from .printer import RustPrinter, statement

#: the crate's package (and library) name
CRATE = "satstab_kernels"

#: double-double primitives (templates/doubledouble.rs.j2) and the ones each one calls
_DD_NEEDS = {"from": (), "neg": (), "quick_two_sum": (), "two_sum": (), "two_prod": (),
             "add": ("two_sum", "quick_two_sum"), "mul": ("two_prod", "quick_two_sum"),
             "mul_d": ("two_prod", "quick_two_sum"),
             "div": ("add", "neg", "mul_d", "quick_two_sum", "from")}


def _dd_closure(ops):
    need, todo = set(), list(ops)
    while todo:
        op = todo.pop()
        if op not in need:
            need.add(op)
            todo.extend(_DD_NEEDS[op])
    return need


_MARKDOWN = re.compile(r"([\\`*\[\]<>])")


def doc_text(text):
    """Plain text for a ``///`` line: Markdown's active characters escaped (rustdoc reads
    "[kg]" as a link, "a*b*c" as emphasis, "<x>" as HTML)."""
    return _MARKDOWN.sub(r"\\\1", text)


def _fresh(base, taken):
    """``base``, or ``base`` with a numeric suffix, not in ``taken``."""
    name, i = base, 1
    while name in taken:
        name, i = f"{base}{i}", i + 1
    return name


class RustBackend(Backend):
    name = "rust"
    folder = pathlib.Path(__file__).resolve().parent
    outputs = (("module.rs.j2", "rust/src/{module}.rs"),)

    def symbols(self, model, paper):
        path = f"{CRATE}::{paper.module}::{model.kernel.name}"
        return {"scalar": path, "batch": path + "_n"}

    # -- one kernel ------------------------------------------------------------------------
    def kernel_data(self, model, paper):
        k, pr = model.kernel, RustPrinter()
        ident = pr.ident
        args = [(ident(a.name), a) for a in k.args]
        n_out = model.n_out
        rtype = {"predicate": "bool", "value": "f64", "array": f"[f64; {n_out}]"}[model.returns]
        params = ", ".join(f"{nm}: &[f64; {a.width}]" if a.components else f"{nm}: f64" for nm, a in args)
        taken = {nm for nm, _ in args}
        p, o, n, out = (_fresh(b, taken) for b in ("p", "o", "n", "out"))

        doc = [doc_text(line) for line in k.doc.splitlines()] + ["", "# Arguments", ""]
        for nm, a in args:
            line = f"* `{nm}`: {doc_text(a.described)}"
            doc.append(line)
            if a.components:
                doc.append(f"  (packed, {a.width} components: " + ", ".join(
                    f"`{nm}[{i}]` = {doc_text(c)}" for i, c in enumerate(a.components)) + ")")
        doc += ["", "# Returns", ""]
        if model.returns == "predicate":
            doc.append(f"`true` if {doc_text(k.outputs[0][2])}.")
        elif k.shape:
            doc.append(f"{doc_text(k.outputs[0][2])}: the {k.shape[0]}x{k.shape[1]} matrix, "
                       f"row-major (entry (r, c) at index r*{k.shape[1]} + c).")
        elif model.returns == "value":
            doc.append(f"`{k.outputs[0][0]}`: {doc_text(k.outputs[0][2])}")
        else:
            doc += [f"* `[{i}]` {name}: {doc_text(d)}" for i, (name, _, d) in enumerate(k.outputs)]
        doc += ["", f"Implements {', '.join(k.equations)}.  {model.ops_text()}."]

        codes = [statement(pr.doprint(e)) for e in model.results]
        if model.returns == "array":
            labels = ([f"({i // k.shape[1]}, {i % k.shape[1]})" for i in range(n_out)] if k.shape
                      else [name for name, _, _ in k.outputs])
            tail = None
            elements = list(zip(codes, labels))
        else:
            tail, elements = codes[0], []

        batch_params = ", ".join(f"{nm}: &[f64]" for nm, _ in args) + f", {out}: &mut [f64]"
        first_nm, first = args[0]
        count = f"{first_nm}.len()" if first.width == 1 else f"{first_nm}.len() / {first.width}"
        checks = []
        if first.width > 1:
            checks.append((f"{first_nm}.len()", f"{n} * {first.width}", f"{first_nm}: n x {first.width} values"))
        for nm, a in args[1:]:
            want = n if a.width == 1 else f"{n} * {a.width}"
            checks.append((f"{nm}.len()", want, f"{nm}: " + ("n values" if a.width == 1 else f"n x {a.width} values")))
        width = n_out if model.returns == "array" else 1
        checks.append((f"{out}.len()", n if width == 1 else f"{n} * {width}",
                       f"{out}: " + ("n values" if width == 1 else f"n x {width} values")))
        call_args = ", ".join(f"packed_point({nm}, {p})" if a.components else f"{nm}[{p}]" for nm, a in args)
        call = f"{'self::' if k.name in taken else ''}{k.name}({call_args})"   # not a slice argument
        if model.returns == "array":
            loop_head = f"for ({p}, {o}) in {out}.chunks_exact_mut({n_out}).enumerate()"
            loop_body = f"{o}.copy_from_slice(&{call});"
        else:
            loop_head = f"for ({p}, {o}) in {out}.iter_mut().enumerate()"
            loop_body = f"*{o} = f64::from({call});" if model.returns == "predicate" else f"*{o} = {call};"
        packed = [f"`{nm}` n x {a.width}" for nm, a in args if a.components]
        layout = "every argument n values" + (f" ({', '.join(packed)}, point-major)" if packed else "")
        result = ("1.0 where the predicate holds at point i, else 0.0" if model.returns == "predicate"
                  else f"point i's outputs at `{out}[i * {n_out}..(i + 1) * {n_out}]`" if model.returns == "array"
                  else f"point i's result at `{out}[i]`")
        batch_doc = [f"[`{k.name}`] at n points: {layout}, `{out}` n"
                     + (f" x {n_out}" if model.returns == "array" else "") + f" values; {result}.",
                     "", "# Panics", "",
                     f"If the lengths disagree (n is taken from `{first_nm}`)."]
        return dict(
            name=k.name, params=params, rtype=rtype, doc_lines=doc, batch_doc=batch_doc,
            unused=[ident(u) for u in model.unused],
            unpack=[(ident(arr), i, ident(comp)) for arr, i, comp in model.unpack],
            dd_ops=[(ident(op.out), op.op, dd_arguments(op, pr, ident)) for op in model.dd_ops],
            dd_outputs=[(ident(nm), ident(dd)) for nm, dd in model.dd_outputs],
            steps=[(ident(str(s)), statement(pr.doprint(e))) for s, e in model.assignments],
            tail=tail, elements=elements,
            batch_params=batch_params, count=count, n=n, checks=checks,
            loop_head=loop_head, loop_body=loop_body,
            packed=any(a.components for a in k.args))

    def paper_data(self, models, items, paper):
        dd = _dd_closure({op.op for m in models for op in m.dd_ops})
        return dict(crate=CRATE, dd=sorted(dd), uses_dd=bool(dd),
                    uses_packed=any(it["packed"] for it in items))

    # -- the crate ---------------------------------------------------------------------------
    def package_files(self, manifest):
        env = self.environment()
        ident = RustPrinter().ident
        papers, seed = [], 0
        for p in manifest["papers"]:
            kernels = []
            for k in p["kernels"]:
                args = [(ident(a["name"]), a["width"]) for a in k["args"]]
                samples = []
                for a, w in args:
                    seed += 1
                    samples.append((a, w, seed))
                kernels.append(dict(
                    name=k["name"], returns=k["returns"], n_out=len(k["outputs"]), args=args,
                    samples=samples, i=_fresh("i", {a for a, _ in args}),
                    scalar=k["symbols"][self.name]["scalar"], batch=k["symbols"][self.name]["batch"]))
            papers.append(dict(key=p["key"], kernels=kernels))
        ctx = dict(crate=CRATE, papers=papers, n_kernels=sum(len(p["kernels"]) for p in papers))
        files = {}
        for template, path in (("Cargo.toml.j2", "rust/Cargo.toml"), ("lib.rs.j2", "rust/src/lib.rs"),
                               ("kernels_test.rs.j2", "rust/tests/kernels.rs")):
            ctx["template_path"] = self.template_path(template)
            files[path] = env.get_template(template).render(**ctx).rstrip() + "\n"
        return files


BACKEND = RustBackend()
