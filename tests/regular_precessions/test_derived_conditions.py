"""The conditions REPORT.md prints for the three families (derive/regular_precessions/linear.py,
entries rp:<family>-linear), point by point against an independent eigenvalue computation
(issue 20, "one source per rule").

REPORT.md prints b, c of lambda^4 + b lambda^2 + c, the linear-stability conditions b > 0, c > 0,
b^2 - 4c > 0 and the leading minors of the Hessian P (the energy region by Sylvester).  The code
decides with the generated kernel's b, c (derive/core/normal_form_program.py, another derivation)
through runtime.normal_form.linear_kind, and with the kernel's minors (linear.definiteness itself).
Here, at seeded points of each family and at points on the boundaries c = 0 and b^2 = 4c found by
root finding on the printed expressions:
  * the printed conditions are evaluated (SymPy lambdify) and compared with numpy's eigenvalues of
    J P and eigvalsh of P, P the Hessian of the Taylor kernel: linearly stable with simple
    frequencies iff all eigenvalues are imaginary and distinct, energy iff P is definite;
  * the printed b, c equal the kernel's b, c (two derivations) to rounding;
  * the printed resonance curves k^2 b^2 = (1 + k^2)^2 c pass through the points where the kernel's
    omega1 = k omega2.
A planted error in a printed condition (b^2 - 2c for b^2 - 4c, > for >=, a factor in c) fails.
"""
from __future__ import annotations

import functools
import math

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq

from runtime.normal_form import J
from runtime.regular_precessions import verdict as V

FAMILIES = V.FAMILIES


@functools.lru_cache(maxsize=None)
def printed(family):
    """The printed (derived) expressions as numpy functions of (alpha, beta): b, c, the three
    conditions' left-hand sides, the minors, and the resonance expressions for k = 1, 2, 3."""
    from derive.regular_precessions import linear
    from derive.regular_precessions.kernels import CHART
    from derive.regular_precessions.symbols import alpha, beta, c0
    ch = CHART[family]
    b, c = linear.invariants(family, ch)
    conds = linear.conditions(family, ch)
    minors = linear.definiteness(family, ch)
    res = {k: linear.resonance(family, k, ch) for k in (1, 2, 3)}
    # the existence relation of each family (REPORT rp:<family>-existence): c0 = cos theta0
    c0_of = {"cylindrical": sp.Integer(1), "conical": alpha * beta, "hyperboloidal": alpha * beta / (4 - 3 * alpha)}[family]
    sub = {c0: c0_of}
    lhs = [sp.sympify(r.lhs - r.rhs).xreplace(sub) for r in conds]
    kinds = [type(r) for r in conds]

    def f(expr):
        return sp.lambdify((alpha, beta), sp.sympify(expr).xreplace(sub), "numpy")
    return dict(b=f(b), c=f(c), lhs=[f(x) for x in lhs], kinds=kinds, minors=[f(m) for m in minors],
                resonance={k: f(r) for k, r in res.items()})


def printed_stable(family, a, bt):
    """The printed conditions at a point: (linearly stable, energy)."""
    p = printed(family)
    ok = []
    for g, kind in zip(p["lhs"], p["kinds"]):
        v = float(g(a, bt))
        ok.append(v > 0 if kind is sp.StrictGreaterThan else v >= 0 if kind is sp.GreaterThan else None)
    assert None not in ok, p["kinds"]
    m = [float(g(a, bt)) for g in p["minors"]]
    energy = all(x > 0 for x in m) or (m[0] < 0 < m[1] and m[2] < 0 < m[3])
    return all(ok), energy


def hessian(family, a, bt):
    """P from the Taylor kernel's degree-2 coefficients (runtime.normal_form.hessian: an assembly the
    printed conditions under test do not use)."""
    return V.nf.hessian(V.taylor(family, a, bt, order=2))


def eigen_verdict(family, a, bt):
    """(linearly stable with simple frequencies, definite) from numpy: eigvals of J P (imaginary and
    distinct, relative to max|lambda|) and eigvalsh of P."""
    P = hessian(family, a, bt)
    lam = np.linalg.eigvals(J @ P)
    scale = np.max(np.abs(lam))
    imag = np.all(np.abs(lam.real) <= 1e-9 * scale)
    w = np.sort(np.abs(lam.imag))[::2]
    distinct = w[0] > 1e-6 * scale and w[1] - w[0] > 1e-6 * scale
    ev = np.linalg.eigvalsh(P)
    return bool(imag and distinct), bool(np.all(ev > 0) or np.all(ev < 0))


#: where each family's regions lie (half the points are drawn there, half in 0.05 <= alpha <= 2,
#: |beta| <= 3): the hyperboloidal gyroscopic region is small (1.4 < alpha, |beta| < 0.7)
FOCUS = {"cylindrical": ((0.6, 2.0), (-3.0, 3.0)), "conical": ((0.9, 2.0), (-1.0, 1.0)),
         "hyperboloidal": ((1.4, 2.0), (-0.7, 0.7))}


def points(family, n=100, seed=7):
    """Seeded points where the family exists, away from the boundaries (|c|, |b^2 - 4c| and the
    minors above 1e-3 of b^2): there eigvals decides without doubt (its rounding is ~1e-15 and
    ~sqrt(u) at a double eigenvalue)."""
    rng = np.random.default_rng(seed)
    out = []
    p = printed(family)
    while len(out) < n:
        (alo, ahi), (blo, bhi) = FOCUS[family] if len(out) % 2 else ((0.05, 2.0), (-3.0, 3.0))
        a, bt = float(rng.uniform(alo, ahi)), float(rng.uniform(blo, bhi))
        if not V.exists(family, a, bt):
            continue
        b, c = float(p["b"](a, bt)), float(p["c"](a, bt))
        S = b * b + abs(c)
        margins = [abs(c), abs(b * b - 4 * c)] + [abs(float(m(a, bt))) ** (4 / (k + 1)) for k, m in enumerate(p["minors"])]
        # bound: decision margin -- far from every boundary, so that no rounding can decide
        if min(margins) > 1e-3 * S:
            out.append((a, bt))
    return out


@pytest.mark.parametrize("family", FAMILIES)
def test_printed_conditions_equal_the_eigenvalues(family):
    """At 100 seeded points per family: the printed linear conditions hold iff numpy's eigenvalues of
    J P are imaginary and distinct, the printed Sylvester conditions iff eigvalsh(P) is definite, and
    the verdict code's regions agree with both (the code decides with the kernel's b, c and minors)."""
    n_stable = n_energy = 0
    for a, bt in points(family):
        lin, energy = printed_stable(family, a, bt)
        e_lin, e_def = eigen_verdict(family, a, bt)
        assert lin == e_lin, (family, a, bt)
        assert energy == e_def, (family, a, bt)
        v = V.verdict(family, a, bt)
        assert v.region == ("energy" if energy else "gyroscopic" if lin else "unstable"), (family, a, bt, v.region)
        n_stable += lin
        n_energy += energy
    # not vacuous: each region is sampled (the conical family has no gyroscopic region; the
    # hyperboloidal one only a small one, ~2 % of its map)
    need_gyro = {"cylindrical": 10, "conical": 0, "hyperboloidal": 5}[family]
    assert n_energy > 10 and n_stable - n_energy >= need_gyro, (n_stable, n_energy)


@pytest.mark.parametrize("family", FAMILIES)
def test_printed_b_c_equal_the_kernels(family):
    """Two derivations of b, c (linear.invariants: the characteristic polynomial by SymPy; the kernel:
    normal_form_program's trace and determinant of the Taylor coefficients) agree to rounding."""
    p = printed(family)
    for a, bt in points(family, n=60, seed=3):
        d = V.kernel_data(family, a, bt)
        b, c = float(p["b"](a, bt)), float(p["c"](a, bt))
        S = b * b + abs(c)
        # bound: model -- b and c are polynomials of degree <= 4 in alpha, beta (c0) with O(10)
        # terms, each within |b| ~ sqrt(S) and S: 640 u sqrt(S) and 640 u S cover either
        # evaluation order with a factor 10 to spare (a wrong term is O(1) of S)
        assert abs(float(d["b"]) - b) <= 640 * 2.0 ** -53 * math.sqrt(S), (a, bt, d["b"], b)
        # bound: model -- the same for c
        assert abs(float(d["c"]) - c) <= 640 * 2.0 ** -53 * S, (a, bt, d["c"], c)


def beta_line(family, a, n=241):
    """n values of beta in [-3, 3] where the family exists at alpha = a (existence relations of
    REPORT rp:<family>-existence: |alpha beta| < 1, |alpha beta| < |4 - 3 alpha|)."""
    B = {"cylindrical": 3.0, "conical": 1.0 / a, "hyperboloidal": abs(4 - 3 * a) / a}[family]
    B = min(3.0, B * (1 - 1e-9))
    return np.linspace(-B, B, n)


def _boundary_points(family, which):
    """Roots (alpha, beta) of the printed c (which = 'c') or b^2 - 4c ('disc') along lines of fixed
    alpha and of fixed beta, where b > 0 on both sides (the boundaries of the linearly stable set)."""
    p = printed(family)

    def f(a, bt):
        b, c = float(p["b"](a, bt)), float(p["c"](a, bt))
        return c if which == "c" else b * b - 4 * c
    lines = [(lambda x, a=a: (a, x), beta_line(family, a, 121)) for a in (0.3, 0.9, 1.5, 1.9)]
    lines += [(lambda x, bt=bt: (x, bt), np.linspace(0.05, 2.0, 121)) for bt in (-0.3, 0.1, 0.4)]
    out = []
    for at, xs in lines:
        vals = [f(*at(x)) if V.exists(family, *at(x)) else math.nan for x in xs]
        for i in range(len(xs) - 1):
            if np.isfinite(vals[i]) and np.isfinite(vals[i + 1]) and vals[i] * vals[i + 1] < 0 \
                    and float(p["b"](*at(xs[i]))) > 0 and float(p["b"](*at(xs[i + 1]))) > 0:
                x0 = brentq(lambda x: f(*at(x)), xs[i], xs[i + 1], xtol=1e-15)
                out.append((at, x0))
    return out


@pytest.mark.parametrize("family, which", [(f, w) for f in FAMILIES for w in ("c", "disc")])
def test_printed_boundaries_are_where_the_eigenvalues_change(family, which):
    """On the printed boundary c = 0 (b^2 = 4c) the eigenvalues of J P are a zero (double) pair, and
    a step of 1e-4 across it changes the eigenvalue verdict: stable on the side the printed
    conditions call stable, unstable on the other."""
    pts = _boundary_points(family, which)
    if not pts:
        pytest.skip(f"the {family} family has no {which} = 0 boundary with b > 0 on these lines")
    for at, x0 in pts:
        a, bt = at(x0)
        sides = []
        for step in (-1e-4, 1e-4):
            pa, pb = at(x0 + step * max(1.0, abs(x0)))
            if not V.exists(family, pa, pb):
                continue
            lin, _ = printed_stable(family, pa, pb)
            e_lin, _ = eigen_verdict(family, pa, pb)
            assert lin == e_lin, (family, which, pa, pb)
            sides.append(lin)
        assert len(sides) < 2 or sides[0] != sides[1], (family, which, a, bt, sides)
        lam = np.linalg.eigvals(J @ hessian(family, a, bt))
        w = np.sort(np.abs(lam))
        # bound: model -- on the boundary a zero pair (c = 0) or a double pair (b^2 = 4c); eigvals
        # resolves a double eigenvalue to ~sqrt(u) |lambda| ~ 1e-8, a zero one to ~1e-15 |lambda|
        if which == "c":
            # bound: model -- a zero pair: eigvals' rounding ~1e-15 |lambda| << 1e-6
            assert w[0] < 1e-6 * w[-1], w
        else:
            # bound: model -- the same (a double pair: sqrt(u) ~ 1e-8 << 1e-6)
            assert w[-1] - w[0] < 1e-6 * w[-1], w


def test_every_family_has_a_linear_boundary():
    """Not vacuous: the lines cross both boundaries for at least two families."""
    n = {(f, w): len(_boundary_points(f, w)) for f in FAMILIES for w in ("c", "disc")}
    assert sum(1 for f in FAMILIES if n[(f, "c")]) >= 2 and sum(1 for f in FAMILIES if n[(f, "disc")]) >= 2, n


@pytest.mark.parametrize("family", FAMILIES)
@pytest.mark.parametrize("k", [2, 3])
def test_printed_resonance_curves_pass_through_the_kernels_resonances(family, k):
    """k^2 b^2 - (1 + k^2)^2 c (linear.resonance) vanishes where the kernel's omega1 = k omega2
    (found by brentq along lines of fixed alpha), and has opposite signs on the two sides.  (k = 1
    is b^2 = 4c, where omega1 - omega2 touches 0 without a sign change: the boundary test above.)"""
    p = printed(family)
    found = 0
    for a in (0.9, 1.2, 1.5, 1.9):
        xs = beta_line(family, a)

        def r(x):
            d = V.kernel_data(family, a, x)
            return float(d["omega1"]) - k * float(d["omega2"])
        vals = [r(x) for x in xs]
        for i in range(len(xs) - 1):
            if np.isfinite(vals[i]) and np.isfinite(vals[i + 1]) and vals[i] * vals[i + 1] < 0:
                x0 = brentq(r, xs[i], xs[i + 1], xtol=1e-15)
                b = float(p["b"](a, x0))
                val = float(p["resonance"][k](a, x0))
                # bound: model -- the curve's expression at the kernel's root: the root is exact to
                # ~1e-15 relative and the expression has terms of size b^2 (1 + k^2)^2
                assert abs(val) < 1e-10 * b * b * (1 + k * k) ** 2, (family, k, a, x0, val)
                lo, hi = float(p["resonance"][k](a, xs[i])), float(p["resonance"][k](a, xs[i + 1]))
                if k > 1:
                    assert lo * hi < 0, (family, k, a, lo, hi)
                found += 1
    assert found >= 1, (family, k)


# --------------------------------------------------------------------------- each function called itself
# (printed() is cached: mutation testing runs, per mutant, only the tests that called the mutated
# function when its stats were taken, so the tests below call linear.* directly)

def _lambdified(family, expr):
    from derive.regular_precessions.symbols import alpha, beta, c0
    c0_of = {"cylindrical": sp.Integer(1), "conical": alpha * beta, "hyperboloidal": alpha * beta / (4 - 3 * alpha)}[family]
    return sp.lambdify((alpha, beta), sp.sympify(expr).xreplace({c0: c0_of}), "numpy")


@pytest.mark.parametrize("family", FAMILIES)
def test_minors_are_the_leading_minors_of_the_hessian(family):
    """linear.definiteness: exactly (m1, m2, m3, m4), the leading principal minors of the family's
    Hessian, against numpy's determinants of the leading blocks of the Taylor kernel's Hessian."""
    from derive.regular_precessions import linear
    from derive.regular_precessions.kernels import CHART
    minors = linear.definiteness(family, CHART[family])
    assert len(minors) == 4
    fs = [_lambdified(family, m) for m in minors]
    for a, bt in points(family, n=12, seed=3):
        P = hessian(family, a, bt)
        want = [float(np.linalg.det(P[:k, :k])) for k in range(1, 5)]
        got = [float(f(a, bt)) for f in fs]
        scale = [float(np.max(np.abs(P))) ** k for k in range(1, 5)]
        # bound: model -- a k x k determinant of entries ~ max|P| to ~ 8 k u max|P|^k (LU), both sides
        assert all(abs(g - w) <= 1e-13 * s for g, w, s in zip(got, want, scale)), (family, a, bt, got, want)


@pytest.mark.parametrize("family", FAMILIES)
@pytest.mark.parametrize("k", [1, 2, 3])
def test_resonance_expression_from_the_eigenvalues(family, k):
    """linear.resonance(k) = k^2 b^2 - (1 + k^2)^2 c with b = omega1^2 + omega2^2, c = omega1^2 omega2^2:
    evaluated from numpy's eigenvalues of J P at seeded linearly stable points, against the printed
    expression; it factors as omega2^4 (k r - 1)(r - k)(k r^2 + (1 + k^2) r + k) with r = omega1/omega2,
    so its sign says on which side of omega1 = k omega2 the point lies."""
    from derive.regular_precessions import linear
    from derive.regular_precessions.kernels import CHART
    f = _lambdified(family, linear.resonance(family, k, CHART[family]))
    done = 0
    for a, bt in points(family, n=40, seed=11):
        lin, _ = eigen_verdict(family, a, bt)
        if not lin:
            continue
        lam = np.linalg.eigvals(J @ hessian(family, a, bt))
        w2, w1 = sorted(np.abs(lam.imag))[::2]
        want = k * k * (w1 ** 2 + w2 ** 2) ** 2 - (1 + k * k) ** 2 * w1 ** 2 * w2 ** 2
        got = float(f(a, bt))
        # bound: model -- terms of size (1 + k^2)^2 b^2 with b = omega1^2 + omega2^2, each side to
        # ~1e3 u of it (eigvals of a 4 x 4 and a SymPy expression of ~100 operations)
        assert abs(got - want) <= 1e-12 * (1 + k * k) ** 2 * (w1 ** 2 + w2 ** 2) ** 2, (family, k, a, bt, got, want)
        r = w1 / w2
        # bound: decision margin -- the seeded points keep |b^2 - 4c| > 1e-3 b^2 (points()), so r is
        # known to ~1e-12 and the sign is in doubt only within 1e-9 of the curve r = k
        assert np.sign(got) == np.sign((k * r - 1) * (r - k)) or abs(r - k) < 1e-9, (family, k, r, got)
        done += 1
    assert done >= 5, (family, done)


@pytest.mark.parametrize("family", FAMILIES)
def test_invariants_are_chart_independent(family):
    """b and c are the coefficients of the characteristic polynomial of the linearised flow: every
    canonical chart gives the same functions of (alpha, beta), where the chart is regular (hence the
    printed conditions and resonance curves are those of any chart; the minors are not)."""
    from derive.regular_precessions import linear
    from derive.regular_precessions.symbols import CHARTS
    vals = {}
    for ch in CHARTS:
        try:
            b, c = linear.invariants(family, ch)
        except (ValueError, ZeroDivisionError, KeyError):
            continue                    # a chart singular at the family's equilibrium
        fb, fc = _lambdified(family, b), _lambdified(family, c)
        vals[ch] = [(float(fb(a, bt)), float(fc(a, bt))) for a, bt in points(family, n=8, seed=5)]
    assert len(vals) >= 2, (family, list(vals))
    ref = next(iter(vals.values()))
    for ch, v in vals.items():
        for (b1, c1), (b2, c2) in zip(ref, v):
            # bound: model -- the same quantity by two SymPy expressions of ~100 operations: 1e3 u
            # of b^2 + |c| (b enters squared in every decision)
            assert abs(b1 - b2) <= 1e-12 * (abs(b1) + 1) and abs(c1 - c2) <= 1e-12 * (b1 * b1 + abs(c1)), (family, ch)


def test_default_chart_is_r():
    from derive.regular_precessions import linear
    for family in FAMILIES:
        # exact: the same cached SymPy expressions
        assert linear.invariants(family) == linear.invariants(family, "r")
        assert linear.conditions(family) == linear.conditions(family, "r")
        assert linear.definiteness(family) == linear.definiteness(family, "r")
        assert linear.resonance(family, 2) == linear.resonance(family, 2, "r")
    assert linear._invariants("conical") == linear.invariants("conical", "r")


def test_invariants_check_the_form_of_the_characteristic_polynomial(monkeypatch):
    """The derivation's self-check: a matrix that is not a Hessian (A = J P not Hamiltonian) has odd
    powers of lambda in det(lambda - A), and the derivation stops, naming the family."""
    from derive.regular_precessions import linear
    P = sp.Matrix([[1, 1, 0, 0], [0, 2, 0, 0], [0, 0, 1, 0], [0, 0, 1, 3]])
    monkeypatch.setattr(linear.taylor, "hessian", lambda family, chart="r": P)
    with pytest.raises(AssertionError) as err:
        linear._invariants("conical")
    assert str(err.value) == "conical: the characteristic polynomial is not lambda^4 + b lambda^2 + c"
