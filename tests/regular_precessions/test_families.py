"""The regular precessions: equilibria against the unreduced equations, chart invariance (issue
15, 7a), the classical limit beta = 1 against Wang-Gui-Xu's (45) (7b), and the verdict kernels
against the general normaliser.

Expected values: the three closed-form families (derive/regular_precessions/families.py) are
compared with a numerical equilibrium search of the unreduced rigid-body equations
(runtime/regular_precessions/dynamics.py: no chart, no reduction); the frequencies and D0 of the
generated kernels (chart "r" or "t") with runtime.normal_form (an independent numeric
normaliser) on Taylor coefficients derived in the other chart; the cylindrical family's
characteristic polynomial at beta = 1 with the roll-yaw factor that derive/wang_gui_xu/classical.py
derives from Wang-Gui-Xu's (38) in the small-body, J2 -> 0 limit.
"""
import functools
import math

import numpy as np
import pytest
import sympy as sp

from runtime.normal_form import kovalev_savchenko
from runtime.regular_precessions import dynamics as D
from runtime.regular_precessions import verdict as V

U = 2.0 ** -53


# --------------------------------------------------------------------------- equilibria

def _search(alpha, beta, starts=60, seed=1):
    """Axis directions s (unit vectors, orbital components) with zero drift in the unreduced
    equations at (alpha, beta): scipy root on the drift from random starts, deduplicated."""
    from scipy.optimize import root
    rng = np.random.default_rng(seed)

    def s_of(x):
        ct, ph = math.cos(x[0]), x[1]
        st = math.sin(x[0])
        return np.array([st * math.cos(ph), st * math.sin(ph), ct])

    def resid(x):
        # with the relative angular velocity along s (the ansatz of _state_with_axis) the axis does
        # not move at first order whatever s is; the state is a relative equilibrium iff the
        # relative angular velocity w - e_n stays along s: its body x, y rates vanish
        y = _state_with_axis(s_of(x), alpha, beta)
        dy = D.rhs(0.0, y, alpha)
        rel = dy[0:3] - dy[6:9]
        return [rel[0], rel[1]]
    found = []
    for _ in range(starts):
        x0 = [math.acos(rng.uniform(-1, 1)), rng.uniform(0, 2 * math.pi)]
        sol = root(resid, x0, method="hybr", tol=1e-13)
        if sol.success and max(abs(v) for v in resid(sol.x)) < 1e-12:
            s = s_of(sol.x)
            if not any(np.linalg.norm(s - f) < 1e-6 for f in found):
                found.append(s)
    return found


def _axis_rate(y, alpha):
    """d s/dt in orbital components from the unreduced vector field (analytically: s.e_r =
    gamma_3, s.e_t = tau_3 with tau = eta x gamma, s.e_n = eta_3)."""
    dy = D.rhs(0.0, y, alpha)
    g, e, dg, de = y[3:6], y[6:9], dy[3:6], dy[6:9]
    dtau = np.cross(de, g) + np.cross(e, dg)
    return np.array([dg[2], dtau[2], de[2]])


def _state_with_axis(s, alpha, beta):
    ref = np.array([0.0, 0.0, 1.0]) if abs(s[2]) < 0.999 else np.array([1.0, 0.0, 0.0])
    x = ref - (ref @ s) * s
    x /= np.linalg.norm(x)
    R = np.vstack([x, np.cross(s, x), s])
    w = R @ ((beta - s[2]) * s + np.array([0.0, 0.0, 1.0]))
    return np.concatenate([w, R @ [1.0, 0.0, 0.0], R @ [0.0, 0.0, 1.0]])


def _predicted(alpha, beta):
    """The closed forms: +-e_n; conical s.e_r = 0, s.e_n = alpha beta; hyperboloidal s.e_t = 0,
    s.e_n = alpha beta / (4 - 3 alpha); each inclined one with both signs of its in-plane
    component (the mirror images)."""
    out = [np.array([0.0, 0.0, 1.0]), np.array([0.0, 0.0, -1.0])]
    for c, plane in ((alpha * beta, 1), (alpha * beta / (4 - 3 * alpha), 0)):
        if abs(c) < 1:
            for sgn in (1, -1):
                s = np.zeros(3)
                s[plane], s[2] = sgn * math.sqrt(1 - c * c), c
                out.append(s)
    return out


@pytest.mark.parametrize("alpha, beta", [(0.9, 1.0), (1.5, 0.3), (0.5, 0.5), (1.8, 2.0), (1.2, -0.6)])
def test_every_equilibrium_of_the_unreduced_equations_is_a_family_member(alpha, beta):
    """The search finds exactly the predicted axes (no other equilibrium, none missed).  The
    axis direction of a member is exact to the root finder's tolerance: bound: model, 1e-6 is the
    deduplication radius, the roots converge to < 1e-9 in the drift (slope O(1))."""
    found = _search(alpha, beta)
    pred = _predicted(alpha, beta)
    # bound: model (docstring), the deduplication radius 1e-6
    for p in pred:
        assert any(np.linalg.norm(p - f) < 1e-6 for f in found), (p, found)   # bound: model (docstring)
    for f in found:
        assert any(np.linalg.norm(p - f) < 1e-6 for p in pred), (f, pred)     # bound: model (docstring)


# --------------------------------------------------------------------------- 7(a) charts

@functools.lru_cache(maxsize=None)
def _other_chart_taylor(family):
    """Taylor coefficients in the other regular chart, derived (derive/regular_precessions/taylor.py),
    as a function of (alpha, x) (x = beta or theta0), evaluated in double."""
    from derive.regular_precessions import taylor as T
    from derive.regular_precessions.kernels import CHART
    from derive.regular_precessions.symbols import alpha, beta, c0, s0, theta0
    other = {"r": "t", "t": "r"}[CHART[family]]
    coeffs = T.coefficients(family, other, 4)
    keys = [k for k, v in coeffs.items() if v != 0]
    if family == "cylindrical":
        f = sp.lambdify([alpha, beta], [coeffs[k] for k in keys], modules="math")
        return lambda a, x: dict(zip(keys, f(a, x)))
    f = sp.lambdify([alpha, c0, s0], [coeffs[k] for k in keys], modules="math")
    return lambda a, x: dict(zip(keys, f(a, math.cos(x), math.sin(x))))


POINTS_7A = {"cylindrical": [(0.9, 1.0), (1.5, -1.0), (1.2, -2.0), (1.7, 2.2)],
             "conical": [(1.4, 0.5), (1.9, -0.3)],
             "hyperboloidal": [(1.5, 0.3), (0.7, 1.0), (0.6, 1.5)]}


@pytest.mark.parametrize("family", V.FAMILIES)
def test_frequencies_and_D0_are_the_same_in_two_charts(family):
    """Issue 15, 7(a).  The kernel (chart of kernels.CHART) against runtime.normal_form on the
    Taylor coefficients derived in the other chart.  The Birkhoff normal form is a symplectic
    invariant: the frequencies, the Krein signs and D0 agree, D0 with the factor 1 (measured
    ratio 1 - O(1e-12)).  bound: model, both sides are double evaluations of ~700 operations on
    O(1) coefficients with condition ~ 1/(omega1 - omega2), and chart "r" carries 1/c0^2 for the
    hyperboloidal family (points kept at |c0| >= 0.35): 1e-11 relative (measured <= 1e-12 on these
    points, AVX2 and noAVX2); a Taylor coefficient wrong by 1e-8 moves D0 by ~1e-8."""
    for a, beta in POINTS_7A[family]:
        v = V.verdict(family, a, beta)
        assert v.region in ("energy", "gyroscopic"), (family, a, beta, v.reason)
        x = beta if family == "cylindrical" else math.acos(float(V.cos_theta0(family, a, beta)))
        ks = kovalev_savchenko(_other_chart_taylor(family)(a, x))
        assert ks.frequencies is not None and ks.signs == v.signs, (ks.reason, v.signs)
        for w_k, w_o in zip(v.frequencies, ks.frequencies):
            assert abs(w_k - w_o) <= 1e-11 * w_k          # bound: model (docstring)
        assert ks.D0 is not None and abs(v.D0 - ks.D0) <= 1e-11 * abs(v.D0), (v.D0, ks.D0)   # bound: model (docstring)
        assert v.D0 / ks.D0 > 0


# --------------------------------------------------------------------------- 7(b) classical limit

def test_beta_1_is_the_classical_roll_yaw_condition_of_wang_gui_xu():
    """Issue 15, 7(b).  At beta = 1 (at rest in the orbital frame) the cylindrical precession is
    the relative equilibrium of a symmetric body (Ixx = Iyy = A, Izz = C) with its axis along the
    normal.  Wang-Gui-Xu's (38) in the small-body, J2 -> 0 limit factors into the orbital, pitch
    and roll-yaw polynomials (derive/wang_gui_xu/classical.py); on A = B, sigma_x = sigma_y =
    alpha - 1, the pitch root is zero (a symmetric body has no pitch stiffness: the cyclic spin
    angle here) and the roll-yaw quadratic x^2 + (1 + 3 s_y + s_x s_y) x + 4 s_x s_y (x = s^2/n^2)
    must be this family's lambda^4 + b lambda^2 + c (exact: a polynomial identity).  The stability
    boundary in alpha is then the same: b^2 = 4c at alpha = (3 sqrt 5 - 5)/2 = 0.8541 (c > 0, b > 0
    there), stable for 0.8541 < alpha < 1 (gyroscopic) and alpha > 1 (energy)."""
    from derive.regular_precessions import linear
    from derive.regular_precessions.symbols import alpha, beta
    from derive.wang_gui_xu import classical
    pitch, roll_yaw = classical.attitude_factors()
    s = alpha - 1
    ry = [sp.expand(c.subs({classical.sigma_x: s, classical.sigma_y: s})) for c in roll_yaw.all_coeffs()]
    b, c = (sp.expand(x.subs(beta, 1)) for x in linear.invariants("cylindrical"))
    assert ry == [1, b, c], (ry, b, c)
    c0_pitch, _ = classical.pitch_condition_in_sigmas()
    assert sp.simplify(c0_pitch.subs({classical.sigma_x: s, classical.sigma_y: s})) == 0   # exact: no pitch stiffness on A = B
    crit = sp.nsolve(b * b - 4 * c, alpha, 0.85)
    assert abs(float(crit) - (3 * math.sqrt(5) - 5) / 2) < 1e-12          # bound: model, nsolve to 15 digits
    for a, want in ((0.80, "unstable"), (0.86, "gyroscopic"), (0.95, "gyroscopic"), (1.05, "energy"), (1.9, "energy")):
        assert V.verdict("cylindrical", a, 1.0).region == want, a    # exact: the alphas are inputs, away from 0.8541
    # and Wang-Gui-Xu's own classical kernel on the diagonal: the roll-yaw part of (45)
    from runtime.loader import load_python
    wgx = load_python("wang_gui_xu")
    for a in (0.80, 0.86, 0.95, 1.05, 1.5):
        sx = sy = a - 1
        ry_ok = (1 + 3 * sy + sx * sy > 0) and (sx * sy > 0) and ((1 + 3 * sy + sx * sy) ** 2 > 16 * sx * sy)
        assert ry_ok == (V.verdict("cylindrical", a, 1.0).region != "unstable"), a    # exact: inputs away from the boundary
        assert bool(wgx.lagrange_region(sx, sy)) is False          # exact: the pitch condition sy > sx fails on A = B


# --------------------------------------------------------------------------- kernels vs normaliser

@pytest.mark.parametrize("family", V.FAMILIES)
def test_kernel_normal_form_equals_the_general_normaliser(family):
    """On 30 random linearly stable points per family: the kernel's frequencies, signs and D0
    against runtime.normal_form.kovalev_savchenko on the same family's Taylor kernel.  bound:
    measured 2.1e-14 (AVX2), 2.1e-14 (noAVX2) relative x 4.8 -> 1e-13; a wrong normal-form
    coefficient breaks it by orders of magnitude.  This check shares the kernel's Taylor output
    with what it checks, and its margin is thin (an accuracy loss of 1.5x its measured value
    passed it once, issue 20): the orders-of-magnitude check of the same quantities is
    tests/regular_precessions/test_independent_references.py (a 50-digit Hamiltonian of its own,
    finite-difference Taylor coefficients, its bounds from an error model; planted errors of 1e-6
    fail it by 1e5-1e9x)."""
    rng = np.random.default_rng(4)
    done = 0
    while done < 30:
        a = float(rng.uniform(0.3, 2.0))
        b = float(rng.uniform(-3, 3))
        v = V.verdict(family, a, b)
        if v.region not in ("energy", "gyroscopic") or v.resonances:
            continue
        ks = kovalev_savchenko(V.taylor(family, a, b))
        if ks.D0 is None:
            continue
        assert ks.signs == v.signs and ks.stable is True
        assert max(abs(x - y) / x for x, y in zip(v.frequencies, ks.frequencies)) < 1e-13   # bound: (docstring)
        # D0 relative to the size of its terms (it cancels near D0 = 0)
        (b11, b12, b22), (a1, a2) = v.beta_nf, (v.signs[0] * v.frequencies[0], v.signs[1] * v.frequencies[1])
        scale = abs(b11) * a2 ** 2 + 2 * abs(b12 * a1 * a2) + abs(b22) * a1 ** 2
        assert abs(v.D0 - ks.D0) <= 1e-13 * scale                                       # bound: (docstring)
        done += 1


def test_regions_at_known_points():
    """A point of each region and the non-existence of the inclined families (their existence
    relations); exact: the classification of exact closed-form signs away from the boundaries."""
    cases = [("cylindrical", 1.5, 2.0, "energy", True), ("cylindrical", 0.9, 1.0, "gyroscopic", True),
             ("cylindrical", 0.5, 1.0, "unstable", False), ("conical", 1.4, 0.5, "energy", True),
             ("conical", 0.5, 0.5, "unstable", False), ("conical", 1.0, 2.0, "none", None),
             ("hyperboloidal", 1.5, 0.3, "gyroscopic", True), ("hyperboloidal", 0.5, 0.5, "energy", True),
             ("hyperboloidal", 1.5, 1.0, "none", None)]
    for fam, a, b, region, stable in cases:
        v = V.verdict(fam, a, b)
        assert (v.region, v.stable) == (region, stable), (fam, a, b, v.reason)


def test_bad_input():
    for kw, msg in ((dict(family="sideways", alpha=1.0, beta=1.0), "family must be one of"),
                    (dict(family="cylindrical", alpha=0.0, beta=1.0), "alpha = C/A must be finite and positive"),
                    (dict(family="cylindrical", alpha=2.5, beta=1.0), "alpha = C/A must be <= 2"),
                    (dict(family="cylindrical", alpha=1.0, beta=math.nan), "beta must be a real number|beta must be finite")):
        with pytest.raises(ValueError, match=msg):
            V.verdict(**kw)
