"""Parse the printed polynomial sums of a paper (LaTeX-like OCR text) into signed terms.

Written by hand because ``sympy.parsing.latex.parse_latex`` needs antlr and fails on the
OCR quirks of the appendices (``\\ `` spaces, ``&``/``\\\\`` line breaks of ``aligned``).

Scope: a flat sum of monomials with integer coefficients, e.g.
``3I_{yy} I_{zz} \\ \\mu - 2 R_{e}^{4} m^{2} \\mu \\\\ &+ 9\\mu^{2}m^{2}\\varepsilon^{2}``.
Brackets, fractions and ``*`` are NOT part of a monomial sum: the caller cuts the sums out
of the surrounding formula and types the prefactors itself.

Grammar (whitespace, ``\\ ``, ``\\,``, ``\\;``, ``\\:``, ``\\!``, ``\\\\`` and ``&`` are ignored)::

    sum      := [sign] term (sign term)*
    term     := [integer] factor* ,  at least one of the two
    factor   := symbol [ '^{' digits '}' | '^' digit ]
    symbol   := ('\\' letters | letter) [ '_{' ... '}' | '_' alnum ]

A symbol is looked up by its written name with the subscript braced (``I_x`` -> ``I_{x}``).
Anything else -- an unknown symbol, a bracket, an integer inside a monomial, two signs in a
row, a dangling sign, an empty sum -- raises :class:`LatexPolyError` naming the position,
so OCR damage is noticed instead of swallowed.
"""
import re

import sympy as sp

__all__ = ["LatexPolyError", "parse_monomial_sum", "terms_to_expr"]


class LatexPolyError(ValueError):
    """The text is not a flat sum of monomials over the given symbols."""


_TOKEN = re.compile(
    r"(?P<skip>\\\\|\\[ ,;:!]|\s+|&)"
    r"|(?P<sign>[+-])"
    r"|(?P<int>\d+)"
    r"|(?P<sym>\\[A-Za-z]+|[A-Za-z])(?P<sub>_\{[^{}]*\}|_[A-Za-z0-9])?"
    r"(?:\^\{(?P<exp>\d+)\}|\^(?P<exp1>\d))?"
)


def _fail(latex, pos, why):
    context = latex[max(0, pos - 25):pos + 25].replace("\n", " ")
    raise LatexPolyError(f"{why} at position {pos}: ...{context}...")


def parse_monomial_sum(latex, symbols):
    """Signed terms ``[(coefficient, monomial), ...]`` of a printed sum, in printed order.

    ``symbols`` maps written names (``"I_{xx}"``, ``"R_{e}"``, ``"\\Omega_{e}"``, ``"\\mu"``,
    ``"m"``, ...) to sympy symbols.  Coefficients are ``sympy.Integer`` (a Rational) carrying
    the sign; monomials are products of symbol powers (``1`` for a bare number).  Repeated
    terms are kept: nothing is collected or reordered.
    """
    terms = []
    sign, coef, factors, pos = None, None, [], 0

    def flush(at):
        if coef is None and not factors:
            _fail(latex, at, "sign without a term" if sign else "empty sum")
        terms.append((sp.Integer((sign or 1) * (coef if coef is not None else 1)),
                      sp.Mul(*factors)))

    while pos < len(latex):
        tok = _TOKEN.match(latex, pos)
        if tok is None:
            _fail(latex, pos, f"unrecognised token {latex[pos]!r}")
        kind = next(k for k in ("skip", "sign", "int", "sym") if tok.group(k) is not None)
        if kind == "sign":
            if coef is not None or factors:
                flush(pos)
                coef, factors = None, []
            elif sign is not None:
                _fail(latex, pos, "two signs in a row")
            sign = 1 if tok.group() == "+" else -1
        elif kind == "int":
            if coef is not None or factors:
                _fail(latex, pos, "integer inside a monomial")
            coef = int(tok.group())
        elif kind == "sym":
            sub = tok.group("sub") or ""
            if sub and not sub.startswith("_{"):
                sub = "_{" + sub[1:] + "}"
            name = tok.group("sym") + sub
            if name not in symbols:
                _fail(latex, pos, f"unknown symbol {name!r}")
            exp = tok.group("exp") or tok.group("exp1") or "1"
            factors.append(symbols[name] ** int(exp))
        pos = tok.end()
    flush(pos)
    return terms


def terms_to_expr(terms):
    """Sum ``coefficient * monomial`` over the terms (sympy merges repeats here, not before)."""
    return sp.Add(*[c * mono for c, mono in terms])
