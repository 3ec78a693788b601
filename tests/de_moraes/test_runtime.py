"""runtime/de_moraes: satellites, equilibrium search, Taylor coefficients, verdict pipeline.

Expected values: the paper (Section 7 data, Tables 1-9), the theorem of registry entry
dm:sec7-equilibria (no regular equilibrium), the 50-digit reference of tests/de_moraes/
reference.py, and, for the verdicts at the printed points, computations that share no code with
the verdict pipeline: finite differences of the generated ``hamiltonian`` kernel (linear step) and
the fourth-order normal form measured from the flow (tests/frequency_shift.py)."""
import functools
import math

import numpy as np
import pytest

from runtime.de_moraes import equilibria as EQ
from runtime.de_moraes import satellites as S
from runtime.de_moraes import stability as ST


def test_paper_satellites_in_SI():
    sat = S.paper_satellite(1)
    # exact: kg km^2 -> kg m^2 is one correctly rounded product (printed value x 1e6, IEEE, the same
    # on every machine), which here lands on the double of the decimal literal
    assert (sat.A, sat.B, sat.C) == (3.9499e5, 3.9499e5, 1.0307e5)
    # exact: a and e are the printed literals; bound: model 1 u for i = math.radians(31.70), one
    # correctly rounded product on both sides (measured 0, AVX2 and noAVX2)
    assert sat.a == 6959.64e3 and sat.e == 0.0167 and sat.i == pytest.approx(math.radians(31.70), rel=1e-15, abs=0)
    s4 = S.paper_satellite(4)
    # exact: as above (one product by 1e6 each; a, e the printed literals)
    assert (s4.A, s4.B, s4.C) == (10.67, 9.855, 13.0) and s4.a == 7133.67e3 and s4.e == 0.00178


@pytest.mark.parametrize("kw, pattern", [
    (dict(A=-1.0), "A must be positive"), (dict(e=1.0), r"e must be in \[0, 1\)"), (dict(e=-0.1), "e must be"),
    (dict(C=50.0), "triangle inequality C <= A \\+ B"), (dict(a=float("nan")), "a must be finite"),
    (dict(mu=0.0), "mu must be positive")])
def test_satellite_rejects_bad_input(kw, pattern):
    base = dict(name="t", A=10.0, B=11.0, C=12.0, a=7e6, e=0.01, i=0.5)
    with pytest.raises(ValueError, match=pattern):
        S.Satellite(**{**base, **kw})


@pytest.mark.parametrize("args, pattern", [
    ((1.0, 0.0, 0.5, 0.1, 0.2), "L2 must be positive"), ((2.0, 1.0, 0.5, 0.1, 0.2), r"\|L1\| must be < L2"),
    ((0.2, 1.0, -1.5, 0.1, 0.2), r"\|L3\| must be < L2"), ((0.2, float("nan"), 0.5, 0.1, 0.2), "L2 must be finite")])
def test_point_validation(args, pattern):
    with pytest.raises(ValueError, match=pattern):
        ST.check_point(*args)


@pytest.mark.parametrize("table", [1, 4, 6])
def test_no_regular_equilibrium_exists(table):
    """The theorem of dm:sec7-equilibria, numerically: for the paper's satellites and L1 over
    four decades (in units of I n), no start converges to an equilibrium with L2 > 0 away from
    the Andoyer singularities."""
    sat = S.paper_satellite(table)
    P0 = max(sat.A, sat.B, sat.C) * sat.mean_motion
    for L1 in (1e-3 * P0, 0.1 * P0, -0.5 * P0, 3 * P0):
        assert EQ.find_equilibria(sat, L1, n_starts=25, seed=1) == []


def test_search_finds_an_equilibrium_when_one_exists(monkeypatch):
    """The search itself works: on a Hamiltonian with a known regular equilibrium (F shifted by
    a linear term so that a chosen point becomes one), it finds exactly that point."""
    sat = S.paper_satellite(4)
    P0 = max(sat.A, sat.B, sat.C) * sat.mean_motion
    target = (0.3 * P0, 0.9 * P0, 0.2 * P0, 1.1, 2.0)
    g0 = np.array(EQ.equations(sat, *target))
    real = EQ._rhs                     # the search's right-hand side (equations() without its checks)
    monkeypatch.setattr(EQ, "_rhs", lambda s, *p: tuple(np.array(real(s, *p)) - g0))
    found = EQ.find_equilibria(sat, target[0], n_starts=40, seed=2)
    # measured 4.6e-13, 2.8e-11, 5.6e-11, 2.8e-12 at residual 7.4e-13; a point accepted at the
    # search's RESIDUAL_TOL = 1e-10 may be off by ~75 x 1e-10 = 7.5e-9: 1e-8
    hits = [q for q in found if abs(q.L2 - target[1]) < 1e-8 * P0 and abs(q.L3 - target[2]) < 1e-8 * P0
            and EQ._angle_distance(q.l2, target[3]) < 1e-8 and EQ._angle_distance(q.l3, target[4]) < 1e-8]
    assert len(hits) == 1 and hits[0].residual < EQ.RESIDUAL_TOL


def test_taylor_coefficients_against_the_50_digit_reference():
    """Nondimensional Taylor coefficients = derivative / multi-index factorial * P0^(b1+b2)/(P0 n),
    the derivatives from the independent reference."""
    from tests.de_moraes import reference as ref
    sat = S.paper_satellite(4)
    n = sat.mean_motion
    P0 = max(sat.A, sat.B, sat.C) * n
    pt = (0.31 * P0, 0.87 * P0, -0.22 * P0, 0.9, 2.1)
    tay = ST.taylor_coefficients(sat, *pt, order=4)
    args = (pt[0], pt[1], pt[2], sat.l1, pt[3], pt[4], *sat.orbit_args())
    worst = 0.0
    for e in [(2, 0, 0, 0), (1, 1, 0, 0), (0, 0, 1, 1), (1, 0, 1, 1), (0, 3, 0, 0), (2, 0, 0, 2), (1, 1, 1, 1), (0, 0, 0, 4)]:
        alpha = (0, 0, e[0], e[1], e[2], e[3])
        d = float(ref.derivative(args, alpha))
        want = d / (math.factorial(e[0]) * math.factorial(e[1]) * math.factorial(e[2]) * math.factorial(e[3])) \
            * P0 ** (e[1] + e[3]) / (P0 * n)
        scale = max(abs(v) for k, v in tay.items() if sum(k) == sum(e))
        worst = max(worst, abs(tay[e] - want) / scale)
    print(f"Taylor coefficients vs reference: {worst:.2e}")
    # bound: measured 1.26e-16 (AVX2), 1.26e-16 (noAVX2) x 4 (relative to the largest coefficient
    # of the degree)
    assert worst < 5e-16


def test_analyse_point_requires_an_equilibrium():
    sat = S.paper_satellite(4)
    P0 = max(sat.A, sat.B, sat.C) * sat.mean_motion
    with pytest.raises(ValueError, match="not an equilibrium"):
        ST.analyse_point(sat, 0.3 * P0, 0.9 * P0, 0.2 * P0, 1.1, 2.0)


# --------------------------------------------------------------------------- the printed points
# The verdicts of ``analyse_point(..., require_equilibrium=False)`` at the printed points of Tables
# 1, 3-7, against expectations that share no code with the verdict pipeline:
# - linear: the Hessian P of F in w = (l2, L2, l3, L3) by central differences of the generated
#   scalar kernel ``hamiltonian`` (not the analytic ``hessian`` kernel), with an error bound E per
#   entry, and the eigenvalues of J P (numpy) with first-order componentwise error bounds;
# - Kovalev-Savchenko: condition 1 from those eigenvalues, condition 2 from their frequencies,
#   condition 3 from D0 measured from the flow of the Taylor polynomial (tests/frequency_shift.py,
#   validated in tests/test_frequency_shift.py), not by the normaliser; its input, the cubic and
#   quartic Taylor terms, checked by finite differences of ``hamiltonian`` along random directions.
# Nondimensional as in runtime.de_moraes.stability: x = (l2, L2/P0, l3, L3/P0), h = F / (P0 n),
# P0 = I n, I = max(A, B, C).

U = 2.0 ** -53
J4 = np.array([[0.0, 1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, -1.0, 0.0]])
# bound: measured 9.64 (AVX2), 9.64 (noAVX2) x 4.1: the rounding noise of the generated
# ``hamiltonian`` at the printed points, max |h - quadratic fit| / (u |h|) over 41 evaluations
# within 1e-9 (relative) of the point along each coordinate (at the noise floor: the fit takes
# the smooth part)
KERNEL_NOISE = 40 * U


def _printed_points():
    """[((table, k), satellite, (L1, L2, L3, l2, l3))]: the printed points with |L1|, |L3| < L2
    (the others are outside Andoyer's domain; Table 8 has no L3)."""
    from derive.printed import de_moraes as PR
    out = []
    for tab in PR.EQUILIBRIUM_TABLES:
        sat = S.paper_satellite(tab.number)
        for k in range(len(tab.labels)):
            if tab.L3[k] is None or abs(tab.L1[k]) >= tab.L2[k] or abs(tab.L3[k]) >= tab.L2[k]:
                continue
            out.append(((tab.number, k), sat, (tab.L1[k] * 1e6, tab.L2[k] * 1e6, tab.L3[k] * 1e6,
                                               math.radians(tab.l2_deg[k]), math.radians(tab.l3_deg[k]))))
    return out


@functools.lru_cache(maxsize=1)
def _kernels():
    from runtime.loader import load_python
    return load_python("de_moraes")


def nondimensional_hamiltonian(sat, point):
    """(h, x0, g): h(x) = F / (P0 n) by the generated scalar kernel ``hamiltonian`` (arguments
    L1, L2, L3, l1, l2, l3, then the satellite's orbit_args), x = (l2, L2/P0, l3, L3/P0) at L1
    fixed; x0 the point; g = (L2 - max(|L1|, |L3|)) / P0 its distance to Andoyer's singularities."""
    L1, L2, L3, l2, l3 = point
    dm, n = _kernels(), sat.mean_motion
    P0 = max(sat.A, sat.B, sat.C) * n

    def h(x):
        return dm.hamiltonian(L1, x[1] * P0, x[3] * P0, sat.l1, x[0], x[2], *sat.orbit_args()) / (P0 * n)
    return h, np.array([l2, L2 / P0, l3, L3 / P0]), (L2 - max(abs(L1), abs(L3))) / P0


def _central_hessian(h, x0, d):
    """Central differences: (f(+d_i) - 2 f + f(-d_i)) / d_i^2, (f(++) - f(+-) - f(-+) + f(--)) /
    (4 d_i d_j); and the largest |f| of the stencil."""
    E = np.eye(4)
    f0 = h(x0)
    fp = [h(x0 + d[i] * E[i]) for i in range(4)]
    fm = [h(x0 - d[i] * E[i]) for i in range(4)]
    P, big = np.zeros((4, 4)), max(abs(f) for f in [f0, *fp, *fm])
    for i in range(4):
        P[i, i] = (fp[i] - 2.0 * f0 + fm[i]) / d[i] ** 2
        for j in range(i + 1, 4):
            v = [h(x0 + a * d[i] * E[i] + b * d[j] * E[j]) for a, b in ((1, 1), (1, -1), (-1, 1), (-1, -1))]
            P[i, j] = P[j, i] = (v[0] - v[1] - v[2] + v[3]) / (4.0 * d[i] * d[j])
            big = max(big, *map(abs, v))
    return P, big


def fd_hessian(sat, point):
    """(P, E, d): P by central differences with steps d; E the error bound per entry,
        E = 2 T + R,  T = |P(d) - P(2 d)| / 3,  R = KERNEL_NOISE max|h| (4 or 1) / (d_i d_j):
    T the h^2 truncation term (P(d) - P(2d) = -3 C d^2 + O(d^4)), doubled for the O(d^4) rest;
    R the rounding of the stencil (weights 1, 2, 1 over d^2; 1, 1, 1, 1 over 4 d_i d_j) from the
    kernel's noise.  Steps: first d0 = 0.02 rad for the angles and 1 % of g = (L2 - max(|L1|,
    |L3|)) / P0 (the distance to Andoyer's singularities, the scale on which F varies in L) for
    the momenta; then per coordinate the minimiser of T + R, d_i = d0_i (R_ii / T_ii)^(1/4) (at
    most 5 d0_i)."""
    h, x0, g = nondimensional_hamiltonian(sat, point)
    d0 = np.array([0.02, 0.01 * g, 0.02, 0.01 * g])

    def terms(d):
        P1, b1 = _central_hessian(h, x0, d)
        P2, b2 = _central_hessian(h, x0, 2 * d)
        R = KERNEL_NOISE * max(b1, b2) / np.outer(d, d)
        R[np.diag_indices(4)] *= 4
        return P1, np.abs(P1 - P2) / 3, R
    _, T, R = terms(d0)
    d = d0 * np.minimum((np.diag(R) / np.maximum(np.diag(T), 1e-300)) ** 0.25, 5.0)
    P, T, R = terms(d)
    return P, 2 * T + R, d


def eigen_bounds(P, E):
    """(lambda, r, gap): the eigenvalues of J P (numpy.linalg.eigvals), the first-order bound of
    their change under |dP| <= E, r_i = |y_i|^T |J| E |x_i| / |y_i^T x_i| (x_i, y_i right and
    left eigenvectors: componentwise condition), and the distance of each to the nearest other."""
    A = J4 @ P
    lam = np.linalg.eigvals(A)
    lr, X = np.linalg.eig(A)
    ll, Y = np.linalg.eig(A.T)
    X = X[:, [int(np.argmin(np.abs(lr - x))) for x in lam]]
    Y = Y[:, [int(np.argmin(np.abs(ll - x))) for x in lam]]
    r = np.array([np.abs(Y[:, i]) @ np.abs(J4) @ E @ np.abs(X[:, i]) / abs(Y[:, i] @ X[:, i]) for i in range(4)])
    gap = np.array([min(abs(lam[i] - lam[j]) for j in range(4) if j != i) for i in range(4)])
    return lam, r, gap


#: "far above the error bound": a real part > FAR x r is an instability, the eigenvalues of an
#: elliptic point must be FAR x (r_i + r_j) apart (no collision within the bound), the deciding
#: eigenvalues FAR x r from the others (first-order regime), the frequencies' combinations of
#: order <= 4 FAR x their bound from 0, D0 FAR x its bound from 0
# bound: decision threshold between "within the bound" (ratio <= 1) and the smallest margin
# measured, 70 (Re/r at Table 3 point 2; AVX2 and noAVX2): a factor 10 on the boundary's side
FAR = 10.0


@pytest.fixture(scope="module")
def printed():
    """key -> dict(sat, point, v = analyse_point verdict, P, E, lam, r, gap)."""
    out = {}
    for key, sat, pt in _printed_points():
        with np.errstate(all="ignore"):
            v = ST.analyse_point(sat, *pt, require_equilibrium=False)
        P, E, _ = fd_hessian(sat, pt)
        lam, r, gap = eigen_bounds(P, E)
        out[key] = dict(sat=sat, point=pt, v=v, P=P, E=E, lam=lam, r=r, gap=gap)
    return out


def linear_expectation(lam, r, gap):
    """'unstable' (an eigenvalue with Re > FAR r), 'elliptic' (every |Re| <= r and the eigenvalues
    FAR x (r_i + r_j) apart: no collision within the bound); AssertionError if neither (a point
    within the error bound of the boundary).  The eigenvalues that decide must be in the regime of
    the first-order bound, r_i < gap_i / FAR.  Elliptic is then exact: the true eigenvalue within
    r of an isolated imaginary one is unique there, and the spectrum of the real Hamiltonian J P
    is symmetric under lambda -> -conj(lambda), which maps that disk onto itself."""
    i = int(np.argmax(lam.real))
    if lam.real[i] > FAR * r[i]:
        assert r[i] < gap[i] / FAR, ("first-order bound not valid", lam, r, gap)
        return "unstable"
    far_apart = all(abs(lam[a] - lam[b]) > FAR * (r[a] + r[b]) for a in range(4) for b in range(a))
    assert np.all(np.abs(lam.real) <= r) and far_apart, ("within the error bound of the boundary", lam, r, gap)
    return "elliptic"


def test_printed_points_are_not_equilibria(printed):
    assert len(printed) == 13
    for key, p in printed.items():
        # bound: decision threshold between an equilibrium (scaled residual <= EQUILIBRIUM_TOL =
        # 1e-8) and the printed points, measured >= 40.9 (registry entries dm:T*): none is one
        assert p["v"].residual > 10, key


def test_linear_verdicts_by_finite_differences(printed):
    """The runtime's ``linearly_stable`` against the eigenvalues of the finite-difference Hessian;
    the error model holds (|P_fd - P| <= E against the analytic Hessian of the Taylor
    coefficients, whose own check is test_taylor_coefficients_against_the_50_digit_reference)
    and is in its first-order regime (r << gap)."""
    from runtime import normal_form as NF
    margins = {}
    for key, p in printed.items():
        lam, r, gap = p["lam"], p["r"], p["gap"]
        expected = linear_expectation(lam, r, gap)
        v = p["v"]
        assert v.linearly_stable is (expected == "elliptic"), (key, expected, lam, r)
        taylor = ST.taylor_coefficients(p["sat"], *p["point"], order=2)
        P_analytic = NF.hessian({e: c for e, c in taylor.items() if sum(e) == 2})
        # bound: model E = 2 T + R (fd_hessian): measured |P_fd - P| / E <= 0.498 (AVX2, noAVX2):
        # the actual error is the h^2 term that T estimates
        assert np.all(np.abs(p["P"] - P_analytic) <= p["E"]), key
        # the runtime's eigenvalues (analytic Hessian) lie within the bound of the FD ones
        lam_rt = np.array(v.linear_eigenvalues) / p["sat"].mean_motion
        # bound: model r (eigen_bounds): measured distance / r <= 0.492 (AVX2, noAVX2)
        assert all(np.min(np.abs(lam_rt - x)) <= ri for x, ri in zip(lam, r)), key
        i = int(np.argmax(lam.real))
        margins[key] = (expected, lam.real[i] / r[i], float(np.max(r / gap)))
    print("linear verdicts (Re/r of the largest real part, max r/gap):",
          {k: (e, f"{m:.3g}", f"{g:.2g}") for k, (e, m, g) in margins.items()})
    assert sorted(k for k, (e, _, _) in margins.items() if e == "elliptic") == [(6, 0), (6, 1)]


def _non_resonance(omega, r):
    """min over 0 < |k1| + |k2| <= 4 of |k1 omega1 + k2 omega2| / (|k1| r1 + |k2| r2)."""
    return min(abs(k1 * omega[0] + k2 * omega[1]) / (abs(k1) * r[0] + abs(k2) * r[1])
               for k1 in range(0, 5) for k2 in range(-4, 5) if 0 < abs(k1) + abs(k2) <= 4)


def _taylor_form(taylor, degree, x):
    return sum(c * math.prod(xi ** a for xi, a in zip(x, e)) for e, c in taylor.items() if sum(e) == degree)


def test_cubic_and_quartic_taylor_forms_by_finite_differences(printed):
    """At the Kovalev-Savchenko points the verdict rests on the cubic and quartic Taylor terms
    (the input of the flow measurement below): their forms T3, T4 from taylor_coefficients against
    finite differences of ``hamiltonian`` along 12 fixed random directions v (angles, momenta x g
    as in fd_hessian), independent of the linear term:
        q3(s) = [h(2 s v) - h(-2 s v) - 2 (h(s v) - h(-s v))] / (12 s^3) = T3(v) + 2.5 s^2 T5(v) + ...
        q4(s) = [h(2 s v) + h(-2 s v) - 4 (h(s v) + h(-s v)) + 6 h(0)] / (24 s^4) = T4(v) + 2.5 s^2 T6(v)
    with the error bound 2 |q(s) - q(2 s)| / 3 (the s^2 term, doubled) + the rounding (weights
    6/12, 16/24 of KERNEL_NOISE max|h|, over s^3, s^4).  A wrong cubic coefficient (e.g. the sign of
    the l2^2 l3 one flipped) moves T3 by ~0.18 max|T3|."""
    steps = {3: 0.025, 4: 0.04}                         # the balance of the s^2 term and the rounding
    for key in [(6, 0), (6, 1)]:
        p = printed[key]
        h, x0, g = nondimensional_hamiltonian(p["sat"], p["point"])
        taylor = ST.taylor_coefficients(p["sat"], *p["point"], order=4)
        rng = np.random.default_rng(1)
        rows = {3: [], 4: []}                           # (finite difference, T(v), bound)
        for _ in range(12):
            v = rng.normal(size=4)
            v *= np.array([1.0, g, 1.0, g]) / np.linalg.norm(v)
            for deg, s in steps.items():
                f = {t: h(x0 + t * s * v) for t in (-4, -2, -1, 0, 1, 2, 4)}
                noise = KERNEL_NOISE * max(map(abs, f.values()))
                if deg == 3:
                    def q(k):
                        return ((f[2 * k] - f[-2 * k]) - 2 * (f[k] - f[-k])) / (12 * (k * s) ** 3)
                    rounding = noise * (6 / 12) / s ** 3
                else:
                    def q(k):
                        return ((f[2 * k] + f[-2 * k]) - 4 * (f[k] + f[-k]) + 6 * f[0]) / (24 * (k * s) ** 4)
                    rounding = noise * (16 / 24) / s ** 4
                rows[deg].append((q(1), _taylor_form(taylor, deg, v), 2 * abs(q(1) - q(2)) / 3 + rounding))
        for deg, r in rows.items():
            fd, exact, bound = map(np.array, zip(*r))
            print(f"Table {key[0]} point {key[1] + 1}: T{deg} by finite differences: max |error| / bound "
                  f"{np.max(np.abs(fd - exact) / bound):.2f}, "
                  f"max bound / max|T{deg}| {bound.max() / np.abs(exact).max():.1e}")
            # bound: model 2 |q(s) - q(2 s)|/3 + rounding (docstring); measured |error| / bound <= 0.47
            # (AVX2, noAVX2)
            assert np.all(np.abs(fd - exact) <= bound), (key, deg, fd, exact, bound)
            # bound: measured max bound / max|T| 2.0e-3 (T3), 1.4e-2 (T4) (AVX2, noAVX2) x 10, x 4.3:
            # below the 0.18 of a sign-flipped cubic coefficient, the O(1) of a sign-flipped quartic one
            assert bound.max() < {3: 0.02, 4: 0.06}[deg] * np.abs(exact).max(), (key, deg)


# Actions of the flow measurement at the Kovalev-Savchenko points (units of the nondimensional
# Taylor polynomial): the shifts 2 n20 I1 ~ 6e-8 of omega1 = 0.18 and n11 I1 ~ 3e-10,
# 2 n02 I2 ~ 6e-12 of omega2 = 1.1e-3 stay far above the integration floor (~1e-15), the O(I^2)
# truncation below 3e-4 of N (measured, printed)
KS_BASE = (5e-8, 5e-7)
# bound: model 3 x D0_error of tests/frequency_shift.py (truncation |N(1) - N(2)|/3 + 2 standard
# errors, propagated through (41)); the factor 3 covers the asymptotic truncation estimate
# (actual / estimate <= 1.23 on the closed forms of tests/test_frequency_shift.py); measured
# |D0 - D0_runtime| / D0_error <= 0.266 here (AVX2, noAVX2)
D0_FACTOR = 3.0


def test_verdicts_at_the_printed_points(printed):
    """Expected verdict at every printed point, from the three conditions established without the
    verdict code: False where the FD Hessian is linearly unstable (the runtime returns False for
    linear instability); True where it is elliptic, the FD frequencies are non-resonant to order
    4 and the D0 measured from the flow is non-zero far beyond its error (Kovalev-Savchenko).  The
    runtime's D0 must agree with the measured one."""
    from tests import frequency_shift as FS
    expected, ks_points = {}, []
    for key, p in printed.items():
        if linear_expectation(p["lam"], p["r"], p["gap"]) == "unstable":
            expected[key] = False
        else:
            ks_points.append(key)
    taylors = {}
    for key in ks_points:                               # degrees 2..4, the linear terms dropped
        full = ST.taylor_coefficients(printed[key]["sat"], *printed[key]["point"], order=4)
        taylors[key] = {e: c for e, c in full.items() if sum(e) >= 2}
    measured = dict(zip(ks_points, FS.birkhoff4([(taylors[k], KS_BASE) for k in ks_points], **FS.WIDELY_SEPARATED)))
    for key in ks_points:
        p, m, ks = printed[key], measured[key], printed[key]["v"].ks
        lam, r = p["lam"], p["r"]
        up = [i for i in range(4) if lam[i].imag > 0]
        up.sort(key=lambda i: -lam[i].imag)
        omega, r_omega = [lam[i].imag for i in up], [r[i] for i in up]
        nonres = _non_resonance(omega, r_omega)
        # the frequencies of the flow measurement (the Taylor polynomial's analytic quadratic part)
        # within the FD bound of the FD ones
        # bound: model r (eigen_bounds), the same check as in test_linear_verdicts_by_finite_differences
        assert all(abs(a - b) <= rb for a, b, rb in zip(m.omega, omega, r_omega)), key
        rel = abs(m.D0 - ks.D0) / abs(ks.D0)
        print(f"Table {key[0]} point {key[1] + 1}: D0 measured {m.D0:.7e} runtime {ks.D0:.7e} (rel {rel:.1e}, "
              f"error estimate {m.D0_error / abs(m.D0):.1e}); n20 {m.n20:.6g} ({ks.beta[0][0]:.6g}), n11 "
              f"{m.n11:.6g} ({2 * ks.beta[0][1]:.6g}), n02 {m.n02:.6g} ({ks.beta[1][1]:.6g}); non-resonance "
              f"margin {nonres:.3g}; signs {m.signs}; integration {m.runs.steps} steps, {m.runs.seconds:.2f} s")
        assert m.signs == ks.signs
        assert abs(m.D0 - ks.D0) <= D0_FACTOR * m.D0_error, (key, m.D0, ks.D0, m.D0_error)
        # bound: measured D0_error / |D0| <= 3.10e-4 (AVX2), 3.10e-4 (noAVX2) x 6.5: the comparison
        # above must be sharp enough that a 1 % error of the runtime's D0 breaks it (3 x 2e-3 < 1e-2)
        assert m.D0_error <= 2e-3 * abs(m.D0), key
        # condition 3, D0 != 0: FAR x 3 beyond its error (measured |D0| / D0_error >= 3224)
        assert abs(m.D0) > FAR * D0_FACTOR * m.D0_error, key
        # condition 2: no k1 omega1 + k2 omega2 within FAR x its error bound of 0 (order <= 4)
        assert nonres > FAR, (key, nonres)
        expected[key] = True                        # condition 1: elliptic (linear_expectation)
    got = {key: p["v"].stable for key, p in printed.items()}
    assert got == expected
    # the printed column: Table 4's "Stable" point is linearly unstable here; Table 6's points 1, 2,
    # printed "Unstable", satisfy the Kovalev-Savchenko conditions
    assert expected[(4, 0)] is False and expected[(6, 0)] is True and expected[(6, 1)] is True
