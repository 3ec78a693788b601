"""A straight-line program from the Taylor coefficients of a 2-degree-of-freedom Hamiltonian at
an equilibrium to its linear frequencies and fourth-order Birkhoff normal form: the kernel form
of runtime.normal_form (the same steps, each in closed form), for code generation.

Input: symbols (or expressions) t[e] for the coefficients of q1^a1 p1^b1 q2^a2 p2^b2, degrees
2..4, e = (a1, b1, a2, b2) (canonical pairs (q1, p1), (q2, p2), z' = J grad H).  Steps:

 1. P = Hessian (P_ii = 2 t_ii, P_ij = t_ij), A = J P; b = -tr(A^2)/2, c = det P; the eigenvalues
    are +-i omega_k with omega_k^2 the roots of w^2 - b w + c (stable quadratic formula, larger
    first: omega1 >= omega2).  Non-elliptic points give NaN from here on (sqrt of a negative).
 2. The eigenvector v_k of i omega_k: a column of adj(A - i omega_k I) (rank 3: every column is a
    multiple of v_k); of columns 0 and 2 the one with the larger norm (a branch, generated as a
    conditional), split into v = a + i b (real and imaginary parts, in closed form).
 3. The symplectic basis as in runtime.normal_form.linear_normal_form: with c_k = a^T J b, the
    sign s_k = c_k/|c_k| (the Krein signature) and (u, w) = (a, b)/sqrt(c_k) if c_k > 0, (b, a)/
    sqrt(-c_k) otherwise; one symplectic Gram-Schmidt step for mode 2; D = [u1 w1 u2 w2],
    alpha_k = s_k omega_k.
 4. H3(D Z), H4(D Z): the substitution z = D Z done one variable at a time (four stages, each
    coefficient a step), so that no expression grows with the composition.
 5. The closed-form quartic normal form (derive.core.quartic_normal_form) of the transformed
    cubic and quartic terms: beta11, beta12, beta22 of de Moraes (41) and
    D0 = -(beta11 alpha2^2 - 2 beta12 alpha1 alpha2 + beta22 alpha1^2).

``program(t)`` returns (steps, outputs): steps [(symbol, expression)] in order, outputs
{name: expression} for b, c, omega1, omega2, sign1, sign2, beta11, beta12, beta22, D0.  Valid
where the linear part is elliptic with simple frequencies and no resonance of order <= 4 (the
caller classifies; the kernel only computes).
"""
from __future__ import annotations

import functools
import itertools
import math

import sympy as sp

from common import lie_series as LS
from . import quartic_normal_form as QNF

J4 = sp.Matrix([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1], [0, 0, -1, 0]])
OUTPUTS = ("b", "c", "omega1", "omega2", "sign1", "sign2", "beta11", "beta12", "beta22", "D0")


class _Steps:
    """Numbered intermediate symbols and their definitions, in order."""

    def __init__(self, prefix):
        self.prefix, self.items, self.n = prefix, [], 0

    def __call__(self, expr, name=None):
        expr = sp.sympify(expr)
        if expr.is_Atom:
            return expr
        sym = sp.Symbol(name or f"{self.prefix}{self.n}", real=True)
        self.n += 1
        self.items.append((sym, expr))
        return sym


def hessian_matrix(t):
    P = sp.zeros(4, 4)
    for e in LS.monomials(4, 2):
        c = t.get(e, 0)
        idx = [i for i in range(4) for _ in range(e[i])]
        i, j = idx
        if i == j:
            P[i, i] += 2 * c
        else:
            P[i, j] += c
            P[j, i] += c
    return P


@functools.lru_cache(maxsize=None)
def _adjugate_column(col):
    """Column ``col`` of adj(A - i w I) for a generic real 4x4 A (symbols a_ij) and real w, as
    (real parts, imaginary parts): closed form (cofactors)."""
    a = sp.Matrix(4, 4, lambda i, j: sp.Symbol(f"a{i}{j}", real=True))
    w = sp.Symbol("w", real=True)
    M = a - sp.I * w * sp.eye(4)
    re, im = [], []
    for i in range(4):
        # adj(M)[i, col] = cofactor of M at (col, i)
        minor = M.copy()
        minor.row_del(col)
        minor.col_del(i)
        cof = sp.expand((-1) ** (col + i) * minor.det(method="berkowitz"))
        re.append(sp.re(cof))
        im.append(sp.im(cof))
    return a, w, re, im


def program(t, prefix="nf"):
    """(steps, outputs) of the module docstring for Taylor coefficients ``t`` (dict e -> expr)."""
    st = _Steps(prefix)
    P = hessian_matrix(t).applyfunc(lambda x: st(x))
    A = (J4 * P).applyfunc(lambda x: st(x))
    b = st(sp.expand(-(A * A).trace() / 2), f"{prefix}_b")
    c = st(sp.expand(P.det(method="berkowitz")), f"{prefix}_c")
    sq = st(sp.sqrt(b * b - 4 * c))
    x1 = st(-(b + sq) / 2)                    # b > 0 on the elliptic set: no cancellation
    x2 = st(c / x1)
    omegas = (st(sp.sqrt(-x1), f"{prefix}_omega1"), st(sp.sqrt(-x2), f"{prefix}_omega2"))
    cols, signs = [], []
    for k, w in enumerate(omegas):
        parts = []
        for col in (0, 2):
            asym, wsym, re, im = _adjugate_column(col)
            sub = {asym[i, j]: A[i, j] for i in range(4) for j in range(4)}
            sub[wsym] = w
            ra = [st(r.xreplace(sub)) for r in re]
            ia = [st(x.xreplace(sub)) for x in im]
            norm = st(sum(x * x for x in ra + ia))
            parts.append((ra, ia, norm))
        (r0, i0, n0), (r2, i2, n2) = parts
        pick = lambda u, v: st(sp.Piecewise((u, n0 >= n2), (v, True)))      # noqa: E731
        av = sp.Matrix([pick(u, v) for u, v in zip(r0, r2)])
        bv = sp.Matrix([pick(u, v) for u, v in zip(i0, i2)])
        cJ = st((av.T * J4 * bv)[0])
        # the Krein sign as cJ/|cJ| (exactly +-1; NaN propagates, and cJ = 0, modes that cannot be
        # separated, gives NaN rather than a sign)
        s = st(cJ / sp.Abs(cJ), f"{prefix}_sign{k + 1}")
        root = st(sp.sqrt(sp.Abs(cJ)))
        hi, lo = (1 + s) / 2, (1 - s) / 2
        u = [st((hi * av[i] + lo * bv[i]) / root) for i in range(4)]
        ww = [st((hi * bv[i] + lo * av[i]) / root) for i in range(4)]
        cols.append((sp.Matrix(u), sp.Matrix(ww)))
        signs.append(s)
    (u1, w1), (u2, w2) = cols

    def omega_(x, y):
        return (x.T * J4 * y)[0]
    o_w1, o_u1 = [st(omega_(u2, w1)), st(omega_(w2, w1))], [st(omega_(u2, u1)), st(omega_(w2, u1))]
    u2 = (u2 - o_w1[0] * u1 + o_u1[0] * w1).applyfunc(lambda x: st(x))
    w2 = (w2 - o_w1[1] * u1 + o_u1[1] * w1).applyfunc(lambda x: st(x))
    n2 = st(sp.sqrt(omega_(u2, w2)))
    u2, w2 = u2.applyfunc(lambda x: st(x / n2)), w2.applyfunc(lambda x: st(x / n2))
    D = sp.Matrix.hstack(u1, w1, u2, w2)
    alpha = [st(signs[0] * omegas[0]), st(signs[1] * omegas[1])]
    # H3(D Z), H4(D Z): substitute z_i = sum_j D_ij Z_j for i = 0..3 in turn
    new = {}
    for deg in (3, 4):
        poly = {e + (0, 0, 0, 0): t.get(e, 0) for e in LS.monomials(4, deg)}      # (z exps, Z exps)
        for i in range(4):
            nxt = {}
            for e, coef in poly.items():
                if coef == 0:
                    continue
                k = e[i]
                base = list(e)
                base[i] = 0
                for m in _compositions(k, 4):
                    mult = math.factorial(k) // math.prod(math.factorial(x) for x in m)
                    term = mult * coef * sp.Mul(*[D[i, j] ** m[j] for j in range(4)])
                    key = list(base)
                    for j in range(4):
                        key[4 + j] += m[j]
                    key = tuple(key)
                    nxt[key] = nxt.get(key, 0) + term
            poly = {e: st(v) for e, v in nxt.items()}
        for e, v in poly.items():
            new[e[4:]] = v
    nf = QNF.quartic_normal_form()
    sub = {QNF.alpha1: alpha[0], QNF.alpha2: alpha[1]}
    sub.update({s_: new.get(e, 0) for e, s_ in zip(QNF.CUBIC, QNF.H3_SYMBOLS)})
    sub.update({s_: new.get(e, 0) for e, s_ in zip(QNF.QUARTIC, QNF.H4_SYMBOLS)})
    outputs = {"b": b, "c": c, "omega1": omegas[0], "omega2": omegas[1], "sign1": signs[0], "sign2": signs[1]}
    for name in ("beta11", "beta12", "beta22", "D0"):
        outputs[name] = nf[name].xreplace(sub)
    return st.items, outputs


def _compositions(k, parts):
    """All m = (m_1..m_parts) of non-negative integers with sum k."""
    for cut in itertools.combinations(range(k + parts - 1), parts - 1):
        prev, m = -1, []
        for c_ in cut:
            m.append(c_ - prev - 1)
            prev = c_
        m.append(k + parts - 2 - prev)
        yield tuple(m)
