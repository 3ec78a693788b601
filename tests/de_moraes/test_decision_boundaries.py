"""The de Moraes verdict pipeline (runtime/de_moraes/stability.py) on its decision boundaries
(issue 20): the equilibrium gate (scaled residual <= EQUILIBRIUM_TOL), the linear verdict
(``linearly_stable``, decided by runtime.normal_form.linear_kind) and the Kovalev-Savchenko verdict
along paths through the space of points where they change, found by root finding at test time.

Paths: the printed points of Table 6 (points 1 and 2, elliptic and Kovalev-Savchenko stable,
tests/de_moraes/test_runtime.py) and Table 4 (point 1, linearly unstable) are joined by a straight
line in (L1, L2, L3, l2, l3) (the satellite of Table 6), and the linear boundary on it is found by
brentq on the nondimensional invariants of J P, computed here from the generated ``hessian``
kernel with numpy (b = -tr((J P)^2)/2, c = det P): the measure m = c / (b^2 + |c|) or
(b^2 - 4c) / (b^2 + |c|), whose band |m| <= tol is the rule's (runtime.normal_form).  On the band
the linear verdict is "imaginary" and the theorem silent (condition 1); beside it (|m| = 2 tol) the
sides are decided, and numpy's eigenvalues of J P confirm which side is unstable.
"""
from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from runtime.de_moraes import satellites as S
from runtime.de_moraes import stability as ST
from runtime.normal_form import J

# bound: decision threshold -- runtime.normal_form's default tolerance (the band of its rules)
TOL = 1e-8


@functools.lru_cache(maxsize=None)
def printed_point(table, k):
    from derive.printed import de_moraes as PR
    tab = next(t for t in PR.EQUILIBRIUM_TABLES if t.number == table)
    return (tab.L1[k] * 1e6, tab.L2[k] * 1e6, tab.L3[k] * 1e6, math.radians(tab.l2_deg[k]), math.radians(tab.l3_deg[k]))


def nondimensional_P(sat, point):
    """P of analyse_point's Taylor input (x = (l2, L2/P0, l3, L3/P0), h = F/(P0 n)) from the
    generated ``hessian`` kernel directly."""
    dm = ST._dm()
    n = sat.mean_motion
    P0 = max(sat.A, sat.B, sat.C) * n
    L1, L2, L3, l2, l3 = point
    H = np.array(dm.hessian(L1, L2, L3, sat.l1, l2, l3, *sat.orbit_args()), dtype=float).reshape(4, 4)
    scale = np.array([1.0, P0, 1.0, P0])
    return H * np.outer(scale, scale) / (P0 * n)


def measure(kind, P):
    A = J @ P
    b, c = -0.5 * float(np.trace(A @ A)), float(np.linalg.det(P))
    return (c if kind == "zero" else b * b - 4 * c) / (b * b + abs(c)), b


def path(sat, p, q):
    def at(t):
        return tuple(a + t * (b - a) for a, b in zip(p, q))
    return at


def crossing(sat, at, kind, lo=0.0, hi=1.0, n=200):
    """The first sign change of the measure on [lo, hi] with b > 0 on both sides (a boundary of the
    linearly stable set), bracketed from n samples."""
    ts = np.linspace(lo, hi, n)
    vals = [measure(kind, nondimensional_P(sat, at(t))) for t in ts]
    for i in range(n - 1):
        (m0, b0), (m1, b1) = vals[i], vals[i + 1]
        if m0 * m1 < 0 and b0 > 0 and b1 > 0:
            return ts[i], ts[i + 1]
    return None


def solve(sat, at, kind, bracket, target):
    """t where the measure equals target, searched from the zero of the bracket towards the side of
    target's sign (brentq)."""
    f = lambda t: measure(kind, nondimensional_P(sat, at(t)))[0]
    t0 = brentq(f, *bracket, xtol=1e-16, rtol=4 * 2.0 ** -52)
    step = bracket[1] - bracket[0]
    side = bracket[0] if np.sign(f(bracket[0])) == np.sign(target) else bracket[1]
    direction = 1.0 if side > t0 else -1.0
    t = side
    while not (np.sign(f(t)) == np.sign(target) and abs(f(t)) >= abs(target)):
        t += direction * step
    return brentq(lambda s: f(s) - target, *sorted((t0, t)), xtol=1e-16, rtol=4 * 2.0 ** -52)


@pytest.fixture(scope="module")
def linear_boundary():
    """The satellite of Table 6, the path from its point 1 (elliptic) to Table 4's point 1
    (unstable), and the kind and bracket of the first linear boundary on it."""
    sat = S.paper_satellite(6)
    at = path(sat, printed_point(6, 0), printed_point(4, 0))
    for kind in ("double", "zero"):
        br = crossing(sat, at, kind)
        if br is not None:
            return sat, at, kind, br
    raise AssertionError("no linear boundary on the path")


def test_linear_boundary_on_and_beside(linear_boundary):
    """Inside the band (|m| = tol/2): linearly_stable (imaginary within the band), the theorem
    silent with the reason of condition 1; beside it (|m| = 2 tol): the side with m < 0 unstable
    (an eigenvalue with a real part, numpy), the side with m > 0 elliptic."""
    sat, at, kind, br = linear_boundary
    for m, expect in ((0.5 * TOL, "band"), (-0.5 * TOL, "band"), (2 * TOL, "elliptic"), (-2 * TOL, "unstable")):
        t = solve(sat, at, kind, br, m)
        v = ST.analyse_point(sat, *at(t), require_equilibrium=False)
        lam = np.linalg.eigvals(J @ nondimensional_P(sat, at(t)))
        re = float(np.max(np.abs(lam.real)) / np.max(np.abs(lam)))
        if expect == "band":
            assert v.linearly_stable is True, (kind, m)
            assert v.stable is None and v.reason.startswith("condition 1 fails: "
                                                           + ("double frequency" if kind == "double" else "zero frequency")), v.reason
        elif expect == "elliptic":
            assert v.linearly_stable is True and v.ks.frequencies is not None
            assert not v.reason.startswith("condition 1"), v.reason
        else:
            assert v.linearly_stable is False and v.stable is False
            assert v.reason.startswith("linearly unstable: eigenvalue "), v.reason
            # bound: model -- |m| = 2 tol puts |Re lambda| at ~sqrt(tol) |lambda| ~ 1e-4; numpy's
            # eigvals is accurate to ~sqrt(u) ~ 1e-8 there
            assert re > 10 * TOL, re


def test_linear_verdict_is_the_normalisers_rule(linear_boundary):
    """linearly_stable is True exactly where runtime.normal_form's linear step is not "unstable",
    along the whole path (100 points), and the theorem's verdict is False exactly where it is False."""
    from runtime import normal_form as nf
    sat, at, _, _ = linear_boundary
    for t in np.linspace(0.0, 1.0, 100):
        v = ST.analyse_point(sat, *at(t), require_equilibrium=False)
        kind = nf.linear_normal_form(nondimensional_P(sat, at(t))).kind
        assert v.linearly_stable is (kind != "unstable"), (t, kind)
        assert (v.stable is False) is (kind == "unstable"), (t, kind, v.reason)


def test_equilibrium_gate_edge(monkeypatch):
    """The gate rejects a point whose scaled residual exceeds EQUILIBRIUM_TOL and accepts one at the
    tolerance exactly (the rule is ``residual > EQUILIBRIUM_TOL`` rejects); the message names the
    residual, the tolerance and the way out."""
    sat = S.paper_satellite(6)
    pt = printed_point(6, 0)
    tol = ST.EQUILIBRIUM_TOL
    # exact: the documented threshold (module docstring of runtime.de_moraes.stability)
    assert tol == 1e-8
    for res, accepted in ((tol, True), (np.nextafter(tol, 0), True), (np.nextafter(tol, 1), False), (0.0, True)):
        monkeypatch.setattr(ST, "scaled_residual", lambda *a, r=res: r)
        if accepted:
            v = ST.analyse_point(sat, *pt)
            assert v.residual == res and v.stable is True
        else:
            with pytest.raises(ST.InputError) as err:
                ST.analyse_point(sat, *pt)
            assert str(err.value) == (
                f"the point is not an equilibrium of (4): scaled residual {res:.3g} > 1e-08 (the model has no "
                "regular equilibrium, registry entry dm:sec7-equilibria; pass require_equilibrium=False to "
                "analyse the Taylor expansion without its linear terms)")


def test_scaled_residual_is_the_largest_scaled_derivative(monkeypatch):
    """scaled_residual = max(|dl2|/n, |dl3|/n, |dL2|/(n^2 I), |dL3|/(n^2 I)) of equations(): each
    of the four terms is the maximum in turn."""
    sat = S.paper_satellite(6)
    n, I = sat.mean_motion, max(sat.A, sat.B, sat.C)
    pt = printed_point(6, 0)
    for k, big in enumerate(((5.0, 0, 0, 0), (0, 5.0, 0, 0), (0, 0, 5.0, 0), (0, 0, 0, 5.0))):
        dl2, dL2, dl3, dL3 = big
        monkeypatch.setattr(ST, "equations", lambda *a, v=(0.0, 0.0, dl2 * n, dL2 * n * n * I, dl3 * n, dL3 * n * n * I): v)
        # exact: the kernel values are set so that the largest scaled term is 5 (a quotient of exact
        # products is within 1 ulp of 5)
        assert ST.scaled_residual(sat, *pt) == pytest.approx(5.0, rel=4 * 2.0 ** -52), k


def test_taylor_degree_and_order_rules():
    """analyse_point feeds degrees 2..max(order, min(available, 6)) to the theorem; order 4 is the
    theorem's; taylor_coefficients validates the order against the build's."""
    sat = S.paper_satellite(6)
    pt = printed_point(6, 0)
    top = ST.available_order()
    v = ST.analyse_point(sat, *pt, require_equilibrium=False)
    assert v.taylor_degree == max(4, min(top, 6))
    t = ST.taylor_coefficients(sat, *pt, order=3)
    assert {sum(e) for e in t} == {2, 3} and len([e for e in t if sum(e) == 2]) == 10
    for bad in (1, top + 1, 2.0, "4"):
        with pytest.raises(ST.InputError) as err:
            ST.taylor_coefficients(sat, *pt, order=bad)
        assert str(err.value) == (f"order must be an integer in 2..{top} (make derive DM_TAYLOR_ORDER=N for more), "
                                  f"got {bad!r}")
    assert ST._exponents(2) == [(2, 0, 0, 0), (1, 1, 0, 0), (1, 0, 1, 0), (1, 0, 0, 1), (0, 2, 0, 0), (0, 1, 1, 0),
                                (0, 1, 0, 1), (0, 0, 2, 0), (0, 0, 1, 1), (0, 0, 0, 2)]


# --------------------------------------------------------------------------- the fields of a verdict

def test_point_verdict_fields_against_the_hessian_kernel():
    """At a printed point (Table 6, point 1; its linear terms dropped): linear_eigenvalues [rad/s] are
    n times the eigenvalues of J P, P from the generated ``hessian`` kernel directly (not from
    analyse_point's assembly of the Taylor coefficients, and with its off-diagonal entries);
    ``frequencies`` [rad/s] are n times the theorem's; ``point`` is the input."""
    sat = S.paper_satellite(6)
    pt = printed_point(6, 0)
    v = ST.analyse_point(sat, *pt, require_equilibrium=False)
    n = sat.mean_motion
    P = nondimensional_P(sat, pt)
    # bound: not vacuous -- off-diagonal entries far above rounding (the assembly of P is exercised)
    assert np.count_nonzero(np.abs(P - np.diag(np.diag(P))) > 1e-6 * np.max(np.abs(P))) >= 2
    want = np.linalg.eigvals(J @ P) * n
    got = np.array(v.linear_eigenvalues)
    scale = float(np.max(np.abs(want)))
    for z in got:
        # bound: model -- two backward-stable eigensolves of the same matrix assembled two ways (each
        # entry to a few u): 16 u max|lambda| per eigenvalue (simple, well separated), with n's rounding
        assert min(abs(z - w) for w in want) <= 16 * 2.0 ** -53 * scale, (z, want)
    assert len(got) == 4 and v.point == pt
    # exact: the documented conversion w n of the theorem's frequencies
    assert v.frequencies == tuple(w * n for w in v.ks.frequencies)
    w = sorted({round(abs(z.imag) / scale, 12) for z in want}, reverse=True)
    # bound: model -- as above, relative to max|lambda|
    assert all(abs(a / scale - b) <= 1e-12 for a, b in zip(v.frequencies, w)), (v.frequencies, w)
    assert v.stable is v.ks.stable and v.reason == v.ks.reason and v.linearly_stable is True


def test_tol_reaches_the_linear_rule_and_the_theorem(linear_boundary):
    """1e-5 (relative, in the invariants) on the unstable side of the linear boundary: the default
    tol says linearly unstable (the theorem: False); tol = 1e-4 puts the point in the degenerate
    band (on the imaginary axis: linearly stable; the theorem undecided)."""
    sat, at, kind, br = linear_boundary
    t = solve(sat, at, kind, br, -1e-5)
    v1 = ST.analyse_point(sat, *at(t), require_equilibrium=False)
    v2 = ST.analyse_point(sat, *at(t), require_equilibrium=False, tol=1e-4)
    assert (v1.linearly_stable, v1.stable) == (False, False), v1.reason
    assert (v2.linearly_stable, v2.stable) == (True, None), v2.reason
    assert "degenerate" in v2.reason or "frequency" in v2.reason, v2.reason


def test_theorem_order_and_taylor_degree(monkeypatch):
    """analyse_point asks taylor_coefficients for degrees up to max(order, min(available, 6)) and runs
    the theorem at order min(order, 4) with the caller's tol (recorded calls; a build of degree 8
    simulated by available_order, the coefficients of the real build returned)."""
    sat = S.paper_satellite(6)
    pt = printed_point(6, 0)
    asked = []
    real_tc, real_ks, top = ST.taylor_coefficients, ST.kovalev_savchenko, ST.available_order()

    def tc(*args, **kw):
        asked.append(("degree", args[6] if len(args) > 6 else kw.get("order", 4)))
        return real_tc(*args[:6], min(args[6] if len(args) > 6 else kw.get("order", 4), top))

    def ks(taylor, order=4, tol=1e-8):
        asked.append(("theorem", order, tol))
        return real_ks(taylor, order=4, tol=tol)
    monkeypatch.setattr(ST, "taylor_coefficients", tc)
    monkeypatch.setattr(ST, "kovalev_savchenko", ks)
    monkeypatch.setattr(ST, "available_order", lambda: 8)
    for order, tol, want in ((4, 1e-8, [("degree", 6), ("theorem", 4, 1e-8)]),
                             (3, 1e-6, [("degree", 6), ("theorem", 3, 1e-6)]),
                             (7, 1e-8, [("degree", 7), ("theorem", 4, 1e-8)])):
        asked.clear()
        v = ST.analyse_point(sat, *pt, order=order, tol=tol, require_equilibrium=False)
        assert asked == want and v.taylor_degree == want[0][1], (order, asked)


def test_scaled_residual_scales_by_the_largest_moment(monkeypatch):
    """The angular-momentum terms are scaled by n^2 max(A, B, C), whichever moment is largest."""
    import dataclasses
    base = S.paper_satellite(6)
    pt = printed_point(6, 0)
    for A, B, C in ((3.0, 2.0, 1.5), (2.0, 3.0, 1.5), (1.5, 2.0, 3.0)):
        sat = dataclasses.replace(base, A=A * base.A, B=B * base.A, C=C * base.A)
        n, I = sat.mean_motion, max(sat.A, sat.B, sat.C)
        monkeypatch.setattr(ST, "equations", lambda *a, v=(0.0, 0.0, 0.0, 5.0 * n * n * I, 0.0, 0.0): v)
        # exact: as test_scaled_residual_is_the_largest_scaled_derivative (within 1 ulp of 5)
        assert ST.scaled_residual(sat, *pt) == pytest.approx(5.0, rel=4 * 2.0 ** -52), (A, B, C)


def test_verdicts_pass_every_equilibrium_on(monkeypatch):
    """verdicts(): the stated model has no equilibrium (dm:sec7-equilibria), so the list is empty; with
    equilibria found (a recorded stand-in for find_equilibria), each is passed on to analyse_point
    with its own coordinates, and n_starts (default 200) and seed (default 0) reach the search."""
    import collections
    from runtime.de_moraes import equilibria as EQ
    sat = S.paper_satellite(6)
    L1 = printed_point(6, 0)[0]
    assert ST.verdicts(sat, L1, n_starts=4) == []
    Q = collections.namedtuple("Q", "L1 L2 L3 l2 l3")
    qs = [Q(L1, 1.0, 2.0, 0.3, 0.4), Q(L1, 5.0, 6.0, 0.7, 0.8)]
    calls = []
    monkeypatch.setattr(EQ, "find_equilibria", lambda s, l1, *, n_starts, seed: calls.append((s, l1, n_starts, seed)) or qs)
    monkeypatch.setattr(ST, "analyse_point", lambda s, *p: (s, p))
    assert ST.verdicts(sat, L1) == [(sat, tuple(q)) for q in qs]
    assert ST.verdicts(sat, L1, n_starts=7, seed=3) == [(sat, tuple(q)) for q in qs]
    assert calls == [(sat, L1, 200, 0), (sat, L1, 7, 3)]
