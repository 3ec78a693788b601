"""Tests of runtime/barkin_elipe/stationary.py (Barkin & Elipe 1994, Section 5).

Every expected value names its source:
  * closed form -- h0 = A sin(psi - rho) + B sin(3 psi - 3 rho) = sin x (A + B (3 - 4 sin^2 x)),
    x = psi - rho, has the roots x = 0, pi and sin^2 x = (A + 3B)/(4B); the map to the
    paper's coefficients is C31 = A cos rho, S31 = -A sin rho, C33 = -B cos(3 rho)/30,
    S33 = B sin(3 rho)/30 (from h0 of Eq. (15)/(17));
  * independent scan -- sign changes of h0 on a 200001-point grid, each bracket refined by
    scipy.optimize.brentq (no polynomial, no Newton);
  * independent equilibrium -- the exact stationarity equations of the Hamiltonian (4),
    written here from the paper's force function (2) (n = 3..5) and the n = 6 term of W, and
    solved by Newton here (see ``exact_equilibrium``);
  * independent quadratic form -- the Schur complement of the Hessian of (4) (see
    ``schur_form``).
"""
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from runtime.barkin_elipe import stationary as rbe
from runtime.loader import load_python
from tests.barkin_elipe.unrestricted_reference import K, exact_equilibrium, theta_direct, u_direct

TWO_PI = 2.0 * math.pi
GRID = np.linspace(0.0, TWO_PI, 200001)


@pytest.fixture(scope="module")
def be():
    return load_python("barkin_elipe")


def h0_direct(psi, C, S):
    """h0 of Eq. (17), typed from the paper (not from the generated module)."""
    g = lambda d, k: d.get(k, 0.0)
    return (g(C, (3, 1)) * np.sin(psi) + g(S, (3, 1)) * np.cos(psi)
            - 30.0 * (g(C, (3, 3)) * np.sin(3 * psi) + g(S, (3, 3)) * np.cos(3 * psi)))


def scan_roots(C, S):
    """Independent scan: sign changes on GRID, refined by brentq."""
    f = lambda x: float(h0_direct(x, C, S))
    v = h0_direct(GRID, C, S)
    idx = np.nonzero(np.sign(v[:-1]) * np.sign(v[1:]) < 0)[0]
    return np.array([brentq(f, GRID[j], GRID[j + 1], xtol=1e-15, rtol=1e-15) for j in idx])


def rotated(A, B, rho):
    """Coefficients with h0 = A sin(psi - rho) + B sin(3 psi - 3 rho) (closed form, see top)."""
    C = {(3, 1): A * math.cos(rho), (3, 3): -B * math.cos(3 * rho) / 30.0}
    S = {(3, 1): -A * math.sin(rho), (3, 3): B * math.sin(3 * rho) / 30.0}
    return C, S


def rotated_roots(A, B, rho):
    """Closed-form roots of rotated(A, B, rho), sorted in [0, 2 pi)."""
    xs = [0.0, math.pi]
    s2 = (A + 3 * B) / (4 * B)
    if 0 < s2 < 1:
        s = math.asin(math.sqrt(s2))
        xs += [s, math.pi - s, math.pi + s, TWO_PI - s]
    return np.sort(np.mod(np.array(xs) + rho, TWO_PI))


def circ_diff(a, b):
    d = np.mod(np.asarray(a) - np.asarray(b) + math.pi, TWO_PI) - math.pi
    return np.abs(d)


# ---------------------------------------------------------------- error models of the roots

U = 2.0 ** -53           # unit roundoff of IEEE double


def _amplitudes(C, S):
    """(|a_j|, k_j) of the four terms a_j trig(k_j psi) of h0 (Eq. (17))."""
    g = lambda d, k: abs(d.get(k, 0.0))
    return ((g(C, (3, 1)), 1), (g(S, (3, 1)), 1), (30 * g(C, (3, 3)), 3), (30 * g(S, (3, 3)), 3))


def h_bound(C, S):
    """hb = |C31| + |S31| + 30 (|C33| + |S33|) >= |h0|: the scale of h0."""
    return sum(a for a, _ in _amplitudes(C, S))


def h0_prime_direct(psi, C, S):
    """dh0/dpsi of h0_direct (typed from (17), not from the generated module)."""
    g = lambda d, k: d.get(k, 0.0)
    return (g(C, (3, 1)) * np.cos(psi) - g(S, (3, 1)) * np.sin(psi)
            - 90.0 * (g(C, (3, 3)) * np.cos(3 * psi) - g(S, (3, 3)) * np.sin(3 * psi)))


def h0_eval_error(psi, C, S):
    """Error model of h0 evaluated in double at psi (restricted3 and h0_direct alike): four terms
    a_j trig(k_j psi); each trig value within 1 ulp (<= 2u, glibc's sin/cos), its argument
    k_j psi rounded once (an absolute error <= k_j |psi| u of the trig value), <= 2 roundings
    of the product (30.0 * C33 * t) and <= 3 of the sum: |error| <= u sum_j |a_j| (7 + k_j |psi|)."""
    return U * sum(a * (7.0 + k * np.abs(psi)) for a, k in _amplitudes(C, S))


def root_error(psi, C, S):
    """Error model of a simple root psi returned by zero_order_roots, against the true root x*
    of h0 with the given (double) coefficients.  First-order perturbation: x* moves by
    dh/|dh0/dpsi| under a perturbation dh of h0.  The safeguarded Newton refinement (_refine)
    stops when a step no longer decreases the computed |h0|, i.e. when the computed |h0| is at
    the rounding level 2E of the next iterate (E = h0_eval_error): so the true |h0(psi)| <= 3E and
    |psi - x*| <= 3E / |dh0/dpsi|."""
    out = 3.0 * h0_eval_error(psi, C, S) / np.abs(h0_prime_direct(psi, C, S))
    assert np.all(np.isfinite(out)), psi          # a simple root: dh0/dpsi != 0
    return out


def closed_form_error(psi, C, S, rho):
    """Error model of rotated_roots(A, B, rho) against the true root x* of h0 with the double
    coefficients C, S of rotated(A, B, rho), first-order as in root_error:
    (i) rotated() rounds the coefficients (cos rho, sin rho: 1 ulp and the product; cos 3 rho:
        1 ulp and its argument 3 rho, 3 |rho| u; /30 and the product), a perturbation of h0 by
        <= (4 + 3 |rho|) u hb;
    (ii) s2 = (A + 3B)/(4B) errs by <= (3u |B| + 2u |A + 3B|)/(4 |B|) and sqrt by u/2; at an
        extra root dh0/dpsi = -4 B sin x sin 2x, so x = asin(sqrt(s2)) moves by
        <= (2 |A| + 13 |B|) u / |dh0/dpsi| <= 13 u hb / |dh0/dpsi| (hb >= |A| + |B|); asin adds
        1 ulp of x (<= pi u);
    (iii) x + rho (<= 4u) and the doubles pi, 2 pi of the mod (<= 3u).
    In all (17 + 3 |rho|) u hb / |dh0/dpsi| + (pi + 7) u."""
    return ((17.0 + 3.0 * abs(rho)) * U * h_bound(C, S) / np.abs(h0_prime_direct(psi, C, S))
            + (math.pi + 7.0) * U)


def expected_root_tol(got, exp, C, S, rho):
    """|got - exp| <= root_error(got) + closed_form_error(exp) (both against the same x*)."""
    return root_error(got, C, S) + closed_form_error(exp, C, S, rho)


def random_full_set(rng, scale=1e-2):
    C, S = {}, {}
    for n in range(3, 7):
        for k in range(n, -1, -2):
            C[(n, k)] = rng.normal() * scale
            if k:
                S[(n, k)] = rng.normal() * scale
    return C, S


# ---------------------------------------------------------------- zero order, Eq. (17)

#: The roots of a multiple root (the centroid of its cluster of polynomial roots, not refined:
#: no simple-root model applies) against the closed form.
# bound: measured 8.9e-16 (AVX-512 machine), 8.9e-16 (AVX2), 8.9e-16 (noAVX2) x 4: one ulp of
# the values in [4, 8) (the mod 2 pi of the closed form); a wrong centroid (a candidate of the
# cluster instead, off by ~sqrt(u) = 1e-8 for a double root) exceeds it 3e6 times
MULTIPLE_ROOT_ATOL = 3.6e-15


@pytest.mark.parametrize("c", [0.5, -0.9, 2.5, 5.0, -3.0])
def test_roots_closed_form_c31_c33(c):
    # Expected: closed form.  Only C31, C33: h0 = C31 sin psi - 30 C33 sin 3 psi; with
    # c = C31/(30 C33) the roots are 0, pi and sin^2 psi = (3 - c)/4: 6 roots iff -1 < c < 3.
    C33 = 1e-3
    C = {(3, 3): C33, (3, 1): 30 * C33 * c}
    got, mult = rbe.zero_order_roots(C, {}, return_multiple=True)
    expected = rotated_roots(30 * C33 * c, -30 * C33, 0.0)
    assert len(got) == (6 if -1 < c < 3 else 2)
    # bound: model, expected_root_tol (root_error + closed_form_error); measured <= 0.17 of it
    # (AVX2 and noAVX2 alike)
    assert np.all(circ_diff(got, expected) <= expected_root_tol(got, expected, C, {}, 0.0))
    assert not mult.any()


@pytest.mark.parametrize("rho", [0.0, 0.3, 1.1, 2.0, 4.4])
def test_roots_closed_form_rotated(rho):
    # Expected: closed form of rotated(A, B, rho) (6 roots for (A + 3B)/(4B) in (0, 1)).
    for A, B in ((0.2, 0.1), (1.0, -0.2), (0.05, 1.0), (2.0, 0.1)):
        C, S = rotated(A, B, rho)
        got = rbe.zero_order_roots(C, S)
        exp = rotated_roots(A, B, rho)
        assert len(got) == len(exp)
        # bound: model, expected_root_tol; measured <= 0.19 of it (AVX2 and noAVX2 alike)
        assert np.all(circ_diff(got, exp) <= expected_root_tol(got, exp, C, S, rho)), (A, B)


def scan_error(x, C, S):
    """Error model of scan_roots: brentq's documented guarantee |x - x0| <= xtol + rtol |x0|
    (xtol = rtol = 1e-15) for a sign change x0 of the computed h0_direct, which lies within
    E/|dh0/dpsi| of the true root (E = h0_eval_error)."""
    return 1e-15 * (1.0 + np.abs(x)) + h0_eval_error(x, C, S) / np.abs(h0_prime_direct(x, C, S))


def test_roots_random_vs_scan():
    # Expected: independent scan (sign changes + brentq), for seeded random sets spanning
    # four decades of |C3k|; both generic root counts (2 and 6) must occur.
    rng = np.random.default_rng(20240611)
    counts = set()
    for _ in range(60):
        C = {(3, 1): rng.normal() * 10 ** rng.uniform(-4, 0),
             (3, 3): rng.normal() * 10 ** rng.uniform(-4, 0)}
        S = {(3, 1): rng.normal() * 10 ** rng.uniform(-4, 0),
             (3, 3): rng.normal() * 10 ** rng.uniform(-4, 0)}
        got = rbe.zero_order_roots(C, S)
        ref = scan_roots(C, S)
        assert len(got) == len(ref), (C, S, got, ref)
        # bound: model, root_error (ours) + scan_error (the scan's), both against the true root
        # (measured |got - ref| <= 1.8e-15 on AVX-512, AVX2 and noAVX2; <= 0.17 of the bound)
        assert np.all(np.abs(got - ref) <= root_error(got, C, S) + scan_error(ref, C, S)), (C, S)
        counts.add(len(got))
        # root structure: h0(psi + pi) = -h0(psi), so the roots come in pairs psi, psi + pi.
        # bound: model, each root of a pair within root_error of its true root (the true roots
        # are exactly pi apart), plus the test's own psi + pi and mod 2 pi (<= 4u + the doubles
        # pi, 2 pi: 3u) (measured 1.8e-15 on AVX-512, AVX2 and noAVX2; <= 0.23 of the bound)
        mirror = np.sort(np.mod(got + math.pi, TWO_PI))
        assert np.all(circ_diff(mirror, got) <= 2 * np.max(root_error(got, C, S)) + 7 * U)
    assert counts == {2, 6}


def test_roots_residual(be):
    # Expected: h0(psi0) = 0 (definition of a root), evaluated by the paper's formula typed
    # here and by the generated restricted3.
    rng = np.random.default_rng(5)
    for _ in range(20):
        C, S = random_full_set(rng, scale=10 ** rng.uniform(-2, 0))
        roots = rbe.zero_order_roots(C, S)
        assert roots.size >= 2
        assert np.all((roots >= 0) & (roots < TWO_PI)) and np.all(np.diff(roots) > 0)
        # bound: model, the true |h0| at a refined root is <= 3E (root_error), the evaluation
        # here adds E (E = h0_eval_error, <= 26 u hb): 4E; measured |h0| <= 1.45e-15 hb, 0.21 of
        # the bound (AVX-512 machine: 6.5e-14, 6.4e-14 absolute; AVX2, noAVX2: 6.45e-14, 6.39e-14)
        tol = 4 * h0_eval_error(roots, C, S)
        assert np.all(np.abs(h0_direct(roots, C, S)) <= tol)
        h, _ = be.restricted3(roots, C[(3, 1)], S[(3, 1)], C[(3, 3)], S[(3, 3)])
        assert np.all(np.abs(h) <= tol)           # bound: model, as above


@pytest.mark.parametrize("rho", [0.0, 0.7, 2.5])
def test_roots_double_are_flagged(rho):
    # Expected: closed form.  A = B: h0 = A (sin x + sin 3x) = 4 A sin x cos^2 x, simple roots
    # x = 0, pi, double roots x = pi/2, 3pi/2: the only way to get 4 distinct roots (h0 has
    # odd harmonics only, so generically 2 or 6).
    C, S = rotated(0.1, 0.1, rho)
    got, mult = rbe.zero_order_roots(C, S, return_multiple=True)
    exp = np.mod(rho + np.array([0.0, 0.5, 1.0, 1.5]) * math.pi, TWO_PI)
    order = np.argsort(exp)
    exp, exp_mult = exp[order], np.array([False, True, False, True])[order]
    assert len(got) == 4
    # bound: MULTIPLE_ROOT_ATOL (measured x 4, above)
    np.testing.assert_allclose(circ_diff(got, exp), 0.0, rtol=0, atol=MULTIPLE_ROOT_ATOL)
    assert list(mult) == list(exp_mult)


@pytest.mark.parametrize("rho", [0.0, 1.0, 2.0, math.pi])
def test_roots_triple_are_flagged(rho):
    # Expected: closed form.  A = 3/4, B = -1/4: h0 = sin^3(psi - rho), triple roots rho, rho + pi.
    C, S = rotated(0.75, -0.25, rho)
    got, mult = rbe.zero_order_roots(C, S, return_multiple=True)
    exp = np.sort(np.mod(rho + np.array([0.0, math.pi]), TWO_PI))
    assert len(got) == 2 and mult.all()
    # bound: MULTIPLE_ROOT_ATOL (measured x 4, above)
    np.testing.assert_allclose(circ_diff(got, exp), 0.0, rtol=0, atol=MULTIPLE_ROOT_ATOL)


@pytest.mark.parametrize("rho", [0.4, 2.2, 5.0])
@pytest.mark.parametrize("A0, B0", [(0.1, 0.1), (0.75, -0.25)])
@pytest.mark.parametrize("delta", [1e-2, 1e-4, 1e-6, -1e-2, -1e-4, -1e-6])
def test_roots_near_bifurcation(rho, A0, B0, delta):
    # Expected: closed form (rotated_roots) and the independent scan; next to the double and
    # triple cases above, A = A0 (1 + delta): the roots near the multiple root split (6 simple
    # roots, separated by >= ~1e-3 rad) or disappear (2 simple roots).
    C, S = rotated(A0 * (1 + delta), B0, rho)
    got, mult = rbe.zero_order_roots(C, S, return_multiple=True)
    exp = rotated_roots(A0 * (1 + delta), B0, rho)
    ref = scan_roots(C, S)
    assert len(got) == len(exp) == len(ref) and not mult.any()
    # conditioning: |dh0/dpsi| drops to ~sqrt|delta| (next to the double root) or ~|delta| (next
    # to the triple root) of its scale at the split roots; the error models divide by it.
    # bound: model, expected_root_tol and root_error + scan_error (measured max |error| =
    # 6.8e-16 hb/|dh0/dpsi| vs the closed form, 1.3e-15 hb/|dh0/dpsi| vs the scan, on AVX2 and
    # noAVX2 alike: <= 0.08 of the bounds, which are 1.5e-12, 1.5e-10, 1.5e-8 at the worst root
    # for |delta| = 1e-2, 1e-4, 1e-6)
    assert np.all(circ_diff(got, exp) <= expected_root_tol(got, exp, C, S, rho))
    assert np.all(circ_diff(got, ref) <= root_error(got, C, S) + scan_error(ref, C, S))
    # bound: model, 4E as in test_roots_residual (measured 2.8e-16 hb, <= 0.05 of it)
    assert np.all(np.abs(h0_direct(got, C, S)) <= 4 * h0_eval_error(got, C, S))


def test_roots_first_harmonic_only():
    # Expected: closed form.  C33 = S33 = 0: C31 sin psi + S31 cos psi = 0, tan psi = -S31/C31.
    C, S = {(3, 1): 0.3}, {(3, 1): -0.2}
    got = rbe.zero_order_roots(C, S)
    p = math.atan(0.2 / 0.3) % math.pi
    assert got.shape == (2,)
    # bound: model, root_error + the closed form's 0.2/0.3, atan, % pi and + pi (<= 4 roundings
    # of values <= 2 pi: 4 * 4u) (measured 0)
    assert np.all(np.abs(got - [p, p + math.pi]) <= root_error(got, C, S) + 16 * U)


def test_roots_section_5_2_raises():
    # C3k = S3k = 0: h0 = 0 identically; the paper's Section 5.2 case.
    with pytest.raises(ValueError, match="Section 5.2"):
        rbe.zero_order_roots({(4, 2): 0.1, (4, 4): 0.01}, {(4, 4): 0.02})
    with pytest.raises(ValueError, match="Section 5.2"):
        rbe.stationary_solutions(0.01, 0.3, {(3, 1): 0.0}, {})


# ---------------------------------------------------------------- independent equilibrium



def schur_form(r, p, psi, eps, beta, C, S):
    """Quadratic form of (20)-(21), nondimensional, derived here: the Hessian of (4) in
    (rho, psi, P_rho, P_psi) is positive definite iff 1/mu > 0, H_PP = 1/(mu rho^2) + 1/I > 0
    and the Schur complement in (rho, psi) is; with P_psi - P_omega = -mu n a^2 p r^2:
      A11 = 3 p^2 - u_rr - 4 p^2 beta eps^2/(r^2 + beta eps^2),  A12 = -u_rpsi,  A22 = -u_psipsi."""
    u, ur, ups, urr, urp, upp = u_direct(r, psi, eps, C, S)
    return 3 * p * p - urr - 4 * p * p * beta * eps**2 / (r * r + beta * eps**2), -urp, -upp


@pytest.fixture(scope="module")
def full_set():
    return random_full_set(np.random.default_rng(1))


def test_generated_force_function_matches_eq2(be, full_set):
    # Expected: u_direct (Eq. (2) and the W term typed here).
    C, S = full_set
    packed = be.pack_coefficients(C, S, names=rbe.STABILITY_NAMES)
    for r, psi, eps in ((1.03, 0.7, 0.05), (0.9, 4.0, 0.2)):
        # bound: measured 5.8e-16 (AVX-512 machine), 5.8e-16 (AVX2), 5.8e-16 (noAVX2) x 4, relative
        # per output (two independent evaluations of ~90 operations, no sharp model; the
        # harmonics' share is eps^3..eps^6 of u, so this also pins the eps^3 terms of u_psi)
        np.testing.assert_allclose(np.array(be.force_function(r, psi, eps, packed)),
                                   u_direct(r, psi, eps, C, S), rtol=2.4e-15, atol=0)


def test_series_tends_to_zero_order(full_set):
    # Expected: psi -> psi0 as eps -> 0 and |psi - psi0 - psi1 eps| <= K eps^2, with
    # K = 2 |psi2| + 1 (the remainder psi2 eps^2 + psi3 eps^3 for eps |psi3| <= |psi2| + 1);
    # r, p -> 1 with |r - 1| <= (2 beta + 1) eps^2 (r1 = 0, r2 = -2 beta: Eq. (19) and below).
    C, S = full_set
    beta = 0.3
    base = {s.psi0: s for s in rbe.stationary_solutions(1e-6, beta, C, S)}
    for s0 in base.values():
        c = s0.coefficients
        # exact: r1 = p1 = 0.0 are constants of the generated kernel, and r2 = -2.0*beta,
        # p2 = 3.0*beta one correctly rounded product each there, the same product as here
        assert c["r1"] == 0.0 and c["p1"] == 0.0
        assert c["r2"] == -2 * beta and c["p2"] == 3 * beta     # exact: as above
    for eps in (1e-2, 3e-3, 1e-3, 1e-4, 1e-5):
        sols = rbe.stationary_solutions(eps, beta, C, S)
        assert sorted(s.psi0 for s in sols) == sorted(base)
        for s in sols:
            Kc = 2 * abs(s.coefficients["psi2"]) + 1
            assert abs(s.psi - s.psi0 - s.coefficients["psi1"] * eps) <= Kc * eps**2
            assert abs(s.psi - s.psi0) <= (abs(s.coefficients["psi1"]) + 1) * eps
            assert abs(s.r - 1) <= (2 * beta + 1) * eps**2
            assert abs(s.p - 1) <= (3 * beta + 1) * eps**2


#: Window of the observed-order fit of test_series_vs_exact_equilibrium.
SERIES_EPS = (2e-3, 1e-3, 5e-4)


@pytest.mark.parametrize("order", [1, 2, 3])
def test_series_vs_exact_equilibrium(full_set, order):
    # Expected: independent equilibrium.  The partial sum to eps^order differs from the exact
    # stationary point by ~c eps^(order+1): its observed order, the least-squares slope of
    # log(err) against log(eps) over the window SERIES_EPS = 2e-3, 1e-3, 5e-4, must be
    # order + 1.  Points count only where err > 1e3 u (1 + |psi|), far above the floor of the
    # computation: the double rounding of the partial sums s.psi, s.r, s.p and of
    # exact_equilibrium (Newton in double, |dx| < 1e-16, ~u |psi| cond); all 3 must count
    # (measured: err >= 300 times 1e3 u (1 + |psi|) <= 7.6e-13, the least at order 3, eps = 5e-4),
    # else the test fails rather than fit fewer points.  Measured orders 1.96..2.03, 2.96..3.04,
    # 3.98..4.02 (AVX2 and noAVX2 alike).
    if order > rbe.series_order():
        pytest.skip("series order too low")
    C, S = full_set
    beta = 0.3
    errors = {}
    for eps in SERIES_EPS:
        for s in rbe.stationary_solutions(eps, beta, C, S, order=order):
            r, psi, p = exact_equilibrium(eps, beta, C, S, s.r, s.psi)
            c = s.coefficients
            # the exact point tends to (psi0, 1, 1): the bounds of test_series_tends_to_zero_order
            assert abs(psi - s.psi0) <= (abs(c["psi1"]) + 1) * eps
            assert abs(r - 1) <= (2 * beta + 1) * eps**2 and abs(p - 1) <= (3 * beta + 1) * eps**2
            err = max(abs(s.psi - psi), abs(s.r - r), abs(s.p - p))
            floor = 1e3 * U * (1 + abs(psi))       # bound: model, 1e3 u of the scale (docstring)
            errors.setdefault(round(s.psi0, 12), []).append((eps, err, floor))
    assert len(errors) == 6
    for psi0, pts in errors.items():
        keep = [(e, x) for e, x, f in pts if x > f]
        assert len(keep) == len(SERIES_EPS), (psi0, pts)
        slope = np.polyfit(np.log([e for e, _ in keep]), np.log([x for _, x in keep]), 1)[0]
        # bound: decision midpoint between order + 1 (the truncation error) and order (a wrong
        # or missing eps^order term in the partial sum)
        assert abs(slope - (order + 1)) < 0.5, (psi0, slope, pts)


def test_stability_form_and_verdict(full_set):
    # Expected: independent quadratic form (schur_form) at the returned (r, p, psi); the
    # verdict is (20) applied to it; at small eps it equals the zero-order margin sign
    # (-dh0/dpsi0 > 0, Eq. (23) with the sign corrected), A11 -> 1.
    C, S = full_set
    beta = 0.3
    for eps in (1e-3, 1e-2):
        sols = rbe.stationary_solutions(eps, beta, C, S)
        assert {s.stable for s in sols} == {True, False}
        for s in sols:
            A11, A12, A22 = schur_form(s.r, s.p, s.psi, eps, beta, C, S)
            # bound: measured x 4 (two independent evaluations of the Schur form, no sharp
            # model): A11 1.3e-15 relative (AVX-512 machine), 1.33e-15 (AVX2), 1.33e-15 (noAVX2);
            # A22 (~1.2 eps^3) and A12 (1e-4..4e-2 eps^3, which cancels) |difference| / eps^3
            # 4.1e-16 and 2.2e-16 (AVX-512 machine), 4.14e-16 and 2.17e-16 (AVX2, noAVX2)
            assert s.A11 == pytest.approx(A11, rel=5.4e-15, abs=0)
            assert s.A22 == pytest.approx(A22, rel=0, abs=1.7e-15 * eps**3)   # bound: as above
            assert s.A12 == pytest.approx(A12, rel=0, abs=8.8e-16 * eps**3)   # bound: as above
            assert s.stable == (A11 > 0 and A11 * A22 - A12**2 > 0)
            assert s.stable == (s.margin0 > 0)
            # bound: model, the expansion of A11 = 3 p^2 - u_rr - 4 p^2 beta eps^2/(r^2 + beta eps^2)
            # with p2 = 3 beta, r2 = -2 beta, p3 = 8 Theta3, r3 = -4 Theta3 (from f, g of (15)):
            # A11 = 1 + 2 beta eps^2 + 4 Theta3(psi0) eps^3 + a4 eps^4, the remainder |a4| eps^4 <= eps^3
            # for eps |a4| <= 1 (|a4| <= 27 here, measured).  A p2 off by 1 % moves A11 by
            # 0.18 beta eps^2, 3x (eps = 1e-2) to 34x (eps = 1e-3) this bound (|Theta3| <= 0.15)
            th3 = theta_direct(3, s.psi0, C, S)
            assert abs(s.A11 - (1 + 2 * beta * eps**2)) <= (4 * abs(th3) + 1) * eps**3
            assert s.margin0 == -s.dh0_dpsi0     # exact: margin0 = -d of the same double d


def test_skips_double_roots_with_warning():
    # Expected: closed form (test_roots_double_are_flagged): simple roots 0, pi remain.
    C, S = rotated(0.1, 0.1, 0.0)
    with pytest.warns(RuntimeWarning, match="bifurcation"):
        sols = rbe.stationary_solutions(0.01, 0.3, C, S)
    got = np.array([s.psi0 for s in sols])
    assert got.shape == (2,)
    # bound: model, root_error (the coefficients of rotated(0.1, 0.1, 0) are exact multiples of
    # cos 0 = 1, sin 0 = 0: the true roots are 0 and pi) + the double pi (<= u pi); measured 0
    assert np.all(np.abs(got - [0.0, math.pi]) <= root_error(got, C, S) + math.pi * U)


def test_order_default_and_terms(full_set):
    C, S = full_set
    N = rbe.series_order()
    s = rbe.stationary_solutions(0.01, 0.3, C, S)[0]
    assert s.order == N and len(s.terms) == N and s.last_term_size == s.terms[-1]
    assert set(s.coefficients) == {f"{v}{k}" for v in ("psi", "r", "p") for k in range(1, N + 1)}
    # T_k by its definition, from the returned coefficients
    for k in range(1, N + 1):
        c = s.coefficients
        # exact: the same operations on the same doubles as stationary_solutions (max of the
        # three |c|, times eps ** k)
        assert s.terms[k - 1] == max(abs(c[f"psi{k}"]), abs(c[f"r{k}"]), abs(c[f"p{k}"])) * 0.01**k


# ---------------------------------------------------------------- "eps too large" rule

def test_convergence_rule_helper():
    # The rule compares given term sizes T_1..T_N (inputs, not tolerances): each case says
    # what the rule of the stationary module's docstring decides for it.
    cases = [((1e-2, 1e-3, 1e-4), True),
             ((1e-2, 1e-3, 1e-3), False),        # T3 = T2: not smaller
             ((1e-2, 1e-4, 2e-4), False),
             ((0.0, 1e-4, 1e-5), True),
             ((1e-2, 0.0, 5e-3), True),          # T2 = 0: compare T3 with T1
             ((1e-2, 0.0, 2e-2), False),
             ((0.0, 0.0, 0.5), True),            # T1 = T2 = 0: compare with T0 = 1
             ((1.5,), False)]                    # order 1: T1 < T0 = 1
    for terms, verdict in cases:
        assert rbe._convergence_ok(terms)[0] is verdict, terms


def test_eps_too_large_for_series(full_set):
    # For this set psi3/psi2 ~ 30 at some root: T3 >= T2 at eps = 0.1, fine at 0.01.
    C, S = full_set
    rbe.stationary_solutions(0.01, 0.3, C, S)
    with pytest.raises(ValueError, match="not small enough for the series"):
        rbe.stationary_solutions(0.1, 0.3, C, S)
    with pytest.raises(ValueError, match="not small enough for the series"):
        rbe.stationary_solutions(0.5, 0.3, C, S, order=1)


def test_vanishing_psi1_not_rejected():
    # No fourth harmonics: psi1 = 0 (Eq. 19, E4 = 0), so T1 = 0; order 2 compares with T0.
    C = {(3, 3): 1e-3, (3, 1): 0.015}
    sols = rbe.stationary_solutions(0.01, 0.3, C, {}, order=2)
    # exact: psi1 = -E4/(dE3/dpsi0) with every fourth-harmonic coefficient 0.0 is -0.0/x, and
    # r1 = p1 = 0.0 are constants: T1 = max(|psi1|, |r1|, |p1|) eps is exactly 0
    assert len(sols) == 6 and all(s.terms[0] == 0.0 for s in sols)


# ---------------------------------------------------------------- bad input

GOOD_C = {(3, 3): 1e-3, (3, 1): 0.015, (4, 2): 1e-3}


@pytest.mark.parametrize("eps, match", [
    (0.0, "must be positive"), (-0.01, "must be positive"), (float("nan"), "finite"),
    (float("inf"), "finite"), (1.0, "not small enough"), (3.0, "not small enough"),
    (0.01 + 0j, "must be real"), ("0.01", "string"), (np.array([0.01, 0.02]), "scalar"),
    (True, "boolean")])
def test_bad_eps(eps, match):
    with pytest.raises(ValueError, match=match):
        rbe.stationary_solutions(eps, 0.3, GOOD_C, {})


@pytest.mark.parametrize("beta, match", [
    (0.0, "non-physical"), (-1.0, "non-physical"), (float("nan"), "finite"),
    (float("-inf"), "finite"), (1j, "must be real")])
def test_bad_beta(beta, match):
    with pytest.raises(ValueError, match=match):
        rbe.stationary_solutions(0.01, beta, GOOD_C, {})


@pytest.mark.parametrize("order", [0, -1, 99, 1.5, True, "3"])
def test_bad_order(order):
    with pytest.raises(ValueError, match="order must be"):
        rbe.stationary_solutions(0.01, 0.3, GOOD_C, {}, order=order)


N_MAX = None  # set lazily: SERIES_ORDER + 3


@pytest.mark.parametrize("C, S, match", [
    ({(3, 3): float("nan")}, {}, "finite"),
    ({(3, 3): 1e-3}, {(3, 1): float("inf")}, "finite"),
    ({(3, 3): 1e-3 + 1e-4j}, {}, "must be real"),
    ({(3, 3): np.complex128(1e-3)}, {}, "must be real"),
    ({(3, 3): "1e-3"}, {}, "string"),
    ({(3, 3): [1e-3]}, {}, "scalar"),
    ({(3, 3): None}, {}, "real number"),
    ({(3, 3): True}, {}, "boolean"),
    ({(2, 0): 0.1, (3, 3): 1e-3}, {}, "outside 3 <= n"),
    ({(99, 1): 0.1, (3, 3): 1e-3}, {}, "outside 3 <= n"),
    ({(3, 5): 0.1}, {}, "0 <= k <= n"),
    ({(3, -1): 0.1}, {}, "0 <= k <= n"),
    ({"C33": 0.1}, {}, "integer pairs"),
    ({(3.0, 3): 0.1}, {}, "integer pairs"),
    ({(3, 3, 0): 0.1}, {}, "integer pairs"),
    ({(3, 3): 1e-3, (3, 2): 0.1}, {}, "plane of dynamical symmetry"),
    ({(3, 3): 1e-3}, {(4, 1): 0.1}, "plane of dynamical symmetry"),
    ({(3, 3): 1e-3}, {(4, 0): 0.1}, "does not exist"),
    ([(3, 3)], {}, "must be a dict"),
    ({(3, 3): 1e-3}, None, "must be a dict"),
])
def test_bad_coefficients(C, S, match):
    with pytest.raises(ValueError, match=match):
        rbe.stationary_solutions(0.01, 0.3, C, S)
    with pytest.raises(ValueError, match=match):
        rbe.zero_order_roots(C, S)


def test_coefficient_range_is_series_order(be):
    n_top = be.SERIES_ORDER + 3
    rbe.validate_coefficients({(3, 3): 1e-3, (n_top, n_top): 1e-6}, {})
    with pytest.raises(ValueError, match=f"3 <= n <= {n_top}"):
        rbe.validate_coefficients({(3, 3): 1e-3, (n_top + 1, n_top + 1): 1e-6}, {})
    # zeros where the symmetry forces zeros are accepted (and dropped)
    C, S = rbe.validate_coefficients({(3, 2): 0.0, (3, 3): 1}, {(4, 0): 0})
    assert C == {(3, 3): 1.0} and S == {}        # exact: float(1) is 1.0


def test_stability_names_match_generated(be):
    # The 22 names of the n = 3..6 packed array, built here, equal the generated order.
    assert len(rbe.STABILITY_NAMES) == 22
    if be.SERIES_ORDER == 3:
        assert rbe.STABILITY_NAMES == tuple(be.SERIES_COEFFICIENTS)
    else:
        assert tuple(be.SERIES_COEFFICIENTS[:22]) == rbe.STABILITY_NAMES


# ---------------------------------------------------------------- beta_from_masses

def test_beta_from_masses_closed_form():
    # Expected: closed form.  I = 2, m = 3, m0 = 6: mu = 18/9 = 2, R = 0.5 -> beta = 2/(2/4) = 4.
    # bound: model, beta = I/((m (m0/(m0 + m))) R R): 6 correctly rounded operations, relative
    # error <= 6u = 6.7e-16 (here and in the next case)
    assert rbe.beta_from_masses(2.0, 3.0, 6.0, 0.5) == pytest.approx(4.0, rel=1e-15, abs=0)
    # m0 >> m: mu -> m, beta -> c = I/(m R^2) (Section 5: beta = c m/mu); the exact beta is
    # 1 + m/m0 = 1 + 1.7e-22.  bound: model, as above
    assert rbe.beta_from_masses(1e3, 1e3, 6e24, 1.0) == pytest.approx(1.0, rel=1e-15, abs=0)
    # sphere of inertia of a homogeneous ball: I = 2/5 m R^2, m0 = m: mu = m/2, beta = 4/5
    # bound: model, 6u as above + the test's I = 0.4 * 7.0 * 9.0 (the double 0.4 and 2 products,
    # 3u) + the double 0.8 (u/2): 9.5u = 1.06e-15
    assert rbe.beta_from_masses(0.4 * 7.0 * 9.0, 7.0, 7.0, 3.0) == pytest.approx(0.8, rel=1.1e-15, abs=0)
    # bound: model, 6u as above (the array path does the same 6 operations elementwise)
    np.testing.assert_allclose(rbe.beta_from_masses([2.0, 4.0], 3.0, 6.0, 0.5), [4.0, 8.0], rtol=1e-15)


@pytest.mark.parametrize("args, match", [
    ((0.0, 1.0, 1.0, 1.0), "I must be positive"),
    ((-1.0, 1.0, 1.0, 1.0), "non-physical"),
    ((1.0, 0.0, 1.0, 1.0), "m must be positive"),
    ((1.0, 1.0, -5.0, 1.0), "m0 must be positive"),
    ((1.0, 1.0, 1.0, 0.0), "R must be positive"),
    ((float("nan"), 1.0, 1.0, 1.0), "I must be finite"),
    ((1.0, float("nan"), 1.0, 1.0), "m must be finite"),
    ((1.0, 1.0, float("inf"), 1.0), "m0 must be finite"),
    ((1.0, 1.0, 1.0, 1j), "R must be real"),
    ((1.0, [1.0, -1.0], 1.0, 1.0), "m must be positive"),
])
def test_beta_from_masses_bad(args, match):
    with pytest.raises(ValueError, match=match):
        rbe.beta_from_masses(*args)
