"""The Fortran backend: generated/fortran/<module>.f90, one Fortran 2008 module
``<module>_kernels`` per paper (free form; needs only the intrinsic module iso_fortran_env).

Every kernel <prefix><name> has a scalar form -- a ``pure elemental`` function for one output
(real(dp)) or a predicate (logical), a ``pure`` function if it takes a packed array argument
(``real(dp), intent(in) :: coeffs(K)``, not allowed in an elemental procedure), a ``pure``
subroutine filling ``real(dp), intent(out) :: out(M)`` (row-major for a matrix, as C) for
several outputs -- and a batch form <prefix><name>_n(n, ..., out), a ``pure`` subroutine over
explicit-shape arrays: a(n), a packed argument coeffs(K, n) (column-major: the same bytes as
C's point-major n x K), out(n) (logical for a predicate) or out(M, n).

The code evaluates the same floating-point operations in the same order as the C kernels
(printer.py); long statements are laid out in free-form lines, split where the F2008 limits
require it without changing an operation (printer.StatementSplitter).  Fortran names are
case-insensitive: a kernel's names that differ only in case get trailing underscores
(printer.fortran_names), listed in the kernel's comment.  All decisions are made here; the
templates only lay the text out.
"""
from __future__ import annotations

import pathlib
import textwrap

from ..base import Backend
from ..printing import dd_arguments
from .printer import KIND, MAX_LINE, FortranPrinter, StatementSplitter, fortran_names, wrap

INDENT = 4          # statements of a procedure body (the procedure itself at 2)

#: names of the templates and of the intrinsics the printer emits: never a kernel's name
TEMPLATE_NAMES = ("dp", "dd", "hi", "lo", "res", "out", "n", "ipt", "real64", "iso_fortran_env")
INTRINSICS = ("sqrt", "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
              "exp", "log", "log10", "abs", "sign", "merge", "min", "max", "mod", "modulo", "floor",
              "ceiling", "real", "int", "dble", "erf", "gamma")
DD_FUNCTIONS = ("dd_quick_two_sum", "dd_two_sum", "dd_two_prod", "dd_from", "dd_add", "dd_mul",
                "dd_mul_d", "dd_neg", "dd_div")


def comment(text, indent=0, hang=2):
    """``text`` as free-form comment lines ("! ..."), wrapped to fit MAX_LINE; its own line
    breaks are kept, continuations of a wrapped line are indented by ``hang`` more."""
    lead = " " * indent + "!"
    out = []
    for line in str(text).split("\n"):
        body = line.rstrip()
        if not body:
            out.append(lead)
            continue
        first = " " * (1 + len(body) - len(body.lstrip()))
        out += [lead + ln for ln in textwrap.wrap(body.lstrip(), width=MAX_LINE - len(lead), initial_indent=first,
                                                  subsequent_indent=first + " " * hang,
                                                  break_long_words=False, break_on_hyphens=False)]
    return "\n".join(out)


def _declarations(type_spec, names, indent=INDENT):
    """``type :: a, b, ...`` for ``names`` (several statements, each on one line)."""
    lines, current = [], []
    lead = " " * indent + type_spec + " :: "
    for name in names:
        if current and len(lead) + len(", ".join(current + [name])) > MAX_LINE - 12:
            lines.append(lead + ", ".join(current))
            current = []
        current.append(name)
    if current:
        lines.append(lead + ", ".join(current))
    return lines


class FortranBackend(Backend):
    name = "fortran"
    folder = pathlib.Path(__file__).resolve().parent
    outputs = (("module.f90.j2", "fortran/{module}.f90"),)

    def __init__(self):
        self._reserved = set()

    @staticmethod
    def module_name(paper):
        """The Fortran module of a paper: ``<paper key>_kernels``."""
        return f"{paper.module}_kernels"

    def symbols(self, model, paper):
        name = paper.prefix + model.kernel.name
        return {"scalar": name, "batch": name + "_n"}

    def environment(self, extra_dirs=()):
        env = super().environment(extra_dirs)
        env.filters["comment"] = comment
        return env

    def paper_files(self, models, paper):
        procedures = [s for m in models for s in self.symbols(m, paper).values()]
        lower = [p.lower() for p in procedures]
        clash = sorted({p for p in procedures if lower.count(p.lower()) > 1})
        if clash:
            raise ValueError(f"{paper.module}: Fortran procedure names equal up to case: {clash}")
        self._reserved = set(lower) | {self.module_name(paper).lower()} | set(TEMPLATE_NAMES) \
            | set(INTRINSICS) | set(DD_FUNCTIONS)
        return super().paper_files(models, paper)

    def paper_data(self, models, items, paper):
        return dict(uses_dd=any(m.dd_ops for m in models), fortran_module=self.module_name(paper),
                    public=_declarations("public", [s for m in models for s in self.symbols(m, paper).values()],
                                         indent=2))

    # -- one kernel ---------------------------------------------------------------------------
    def kernel_data(self, model, paper):
        k = model.kernel
        f_name = paper.prefix + k.name
        # every name of the kernel, in order of appearance: arguments, components, the
        # double-double temporaries, the steps
        order = [a.name for a in k.args] + [comp for a in k.args for comp in a.components]
        order += [op.out for op in model.dd_ops] + [name for name, _ in model.dd_outputs]
        order += [str(s) for s, _ in model.assignments]
        names = fortran_names(order, self._reserved)
        pr = FortranPrinter(names)
        taken = {v.lower() for v in names.values()} | self._reserved
        split_temps = []

        def new_temp():
            i = len(split_temps) + 1
            while f"split{i}_" in taken:
                i += 1
            taken.add(f"split{i}_")
            split_temps.append(f"split{i}_")
            return split_temps[-1]

        split = StatementSplitter(new_temp, INDENT)
        args = [names[a.name] for a in k.args]
        elemental = model.returns != "array" and not any(a.components for a in k.args)

        body = []
        for name in model.unused:        # C's (void)x: a reference to x, no operation
            body += [f"{' ' * INDENT}associate ({names[name]} => {names[name]})  "
                     "! unused: kept for a uniform interface", f"{' ' * INDENT}end associate"]
        for arr, i, comp in model.unpack:
            body.append(f"{' ' * INDENT}{names[comp]} = {names[arr]}({i + 1})")
        for op in model.dd_ops:
            call = f"dd_{op.op}({dd_arguments(op, pr, names.__getitem__)})"
            body += wrap(f"{names[op.out]} = {call}", INDENT)
        for name, ddname in model.dd_outputs:
            body.append(f"{' ' * INDENT}{names[name]} = {names[ddname]}%hi  ! evaluated in double-double")
        for sym, expr in model.assignments:
            body += split.lines(names[str(sym)], pr.doprint(expr))
        if model.returns == "array":
            for j, ((oname, _, _), e) in enumerate(zip(k.outputs, model.results)):
                lines = split.lines(f"out({j + 1})", pr.doprint(e))
                lines[-1] += f"  ! {oname}" if len(lines[-1]) + len(oname) + 4 <= MAX_LINE else ""
                body += lines
        else:
            body += split.lines("res", pr.doprint(model.results[0]), logical=model.returns == "predicate")

        # declarations (after the body: the splitter may add temporaries)
        decl = []
        for a in k.args:
            shape = f"({a.width})" if a.components else ""
            decl.append(f"{' ' * INDENT}real({KIND}), intent(in) :: {names[a.name]}{shape}")
        if model.returns == "array":
            decl.append(f"{' ' * INDENT}real({KIND}), intent(out) :: out({model.n_out})")
        else:
            decl.append(f"{' ' * INDENT}{'logical' if model.returns == 'predicate' else f'real({KIND})'} :: res")
        reals = [names[c] for _, _, c in model.unpack] + [names[n] for n, _ in model.dd_outputs]
        reals += [names[str(s)] for s, _ in model.assignments] + split_temps
        decl += _declarations(f"real({KIND})", reals)
        decl += _declarations("type(dd)", [names[op.out] for op in model.dd_ops])

        if model.returns == "array":
            opening = f"pure subroutine {f_name}({', '.join(args + ['out'])})"
            closing = f"end subroutine {f_name}"
        else:
            opening = f"{'pure elemental' if elemental else 'pure'} function {f_name}({', '.join(args)}) result(res)"
            closing = f"end function {f_name}"

        # batch form
        b_name = f_name + "_n"
        b_decl = [f"{' ' * INDENT}integer, intent(in) :: n"]
        for a in k.args:
            shape = f"({a.width}, n)" if a.components else "(n)"
            b_decl.append(f"{' ' * INDENT}real({KIND}), intent(in) :: {names[a.name]}{shape}")
        out_shape = f"({model.n_out}, n)" if model.returns == "array" else "(n)"
        out_type = "logical" if model.returns == "predicate" else f"real({KIND})"
        b_decl += [f"{' ' * INDENT}{out_type}, intent(out) :: out{out_shape}", f"{' ' * INDENT}integer :: ipt"]
        point = [f"{names[a.name]}(:, ipt)" if a.components else f"{names[a.name]}(ipt)" for a in k.args]
        if model.returns == "array":
            call = f"call {f_name}({', '.join(point + ['out(:, ipt)'])})"
        else:
            call = f"out(ipt) = {f_name}({', '.join(point)})"

        return dict(
            f_name=f_name, b_name=b_name, doc=self._doc(model, paper, names, elemental),
            opening=wrap(opening, 2), closing=closing, declarations=decl, body=body,
            b_opening=wrap(f"pure subroutine {b_name}({', '.join(['n'] + args + ['out'])})", 2),
            b_declarations=b_decl, b_call=wrap(call, INDENT + 2))

    def _doc(self, model, paper, names, elemental):
        """The kernel's comment block (text; the template wraps it)."""
        k = model.kernel
        f_name = paper.prefix + k.name
        kind = ("pure elemental function" if elemental else
                "pure function" if model.returns != "array" else "pure subroutine")
        lines = [f"{f_name}: {k.doc}", ""]
        for a in k.args:
            lines.append(f"  {names[a.name]}: {a.described}")
            if a.components:
                lines.append(f"    {names[a.name]}(i), i = 1..{a.width}: {', '.join(a.components)}")
        if model.returns == "predicate":
            lines.append("Returns .true. if the predicate holds.")
        elif k.shape:
            rows, cols = k.shape
            lines.append(f"  out({model.n_out}): {k.outputs[0][2]}, row-major {rows}x{cols}: "
                         f"entry (r, c) in out({cols}*(r - 1) + c)")
        elif model.returns == "value":
            lines.append(f"Returns {k.outputs[0][0]}: {k.outputs[0][2]}")
        else:
            lines += [f"  out({i + 1}) = {name}: {d}" for i, (name, _, d) in enumerate(k.outputs)]
        lines.append(f"Implements: {', '.join(k.equations)}.  {model.ops_text()}.")
        renamed = [f"{v} = {n}" for n, v in names.items()
                   if v != n and n in {a.name for a in k.args} | {c for a in k.args for c in a.components}]
        if renamed:
            lines.append(f"Fortran names (case-insensitive): {', '.join(renamed)}.")
        out = ("out(n), .true. where the predicate holds" if model.returns == "predicate"
               else f"out({model.n_out}, n)" if model.returns == "array" else "out(n)")
        packed = "".join(f", {names[a.name]}({a.width}, n)" for a in k.args if a.components)
        lines.append(f"Scalar form: {kind}.  Batch form {f_name}_n(n, ..., out): every argument an array "
                     f"of n points{packed}; {out}.")
        return "\n".join(lines)


BACKEND = FortranBackend()
