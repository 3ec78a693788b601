"""Tests of runtime/ that do not need the generated kernels.

Every expected value names its source: a closed form, the paper
(/work/shared/seeds/wang_gui_xu_j2.txt), or an independent computation (mpmath at 50
digits, or Eq. (42) evaluated directly here).
"""
import math
import os

import mpmath as mp
import numpy as np
import pytest

from runtime.wang_gui_xu import constants as C
from runtime.wang_gui_xu.inertia import check_inertia, inertia_from_sigmas, physical_mask
from runtime.wang_gui_xu.orbit import K_CRIT, X_MIN, kepler_radius, solve_Re
from runtime.wang_gui_xu.maps import cell_centres

MU, OMEGA, AE = C.GM1, C.OMEGA_E, C.A_E
U = 2.0 ** -53          # unit roundoff of IEEE double: |fl(a op b) - a op b| <= U |a op b|


# ---------------------------------------------------------------- inertia, Eq. (42)

def test_inertia_round_trip_eq42():
    # Expected: Eq. (42) evaluated directly on the returned moments gives back the sigmas.
    rng = np.random.default_rng(0)
    sx = rng.uniform(-1, 1, 2000)
    sy = rng.uniform(-1, 1, 2000) * 0.999
    for a, m in ((5e3, 1.0), (5e11, 7.5)):
        Ixx, Iyy, Izz = inertia_from_sigmas(a, sx, sy, m=m)
        # exact: Ixx = (Ixx/m) m is the one multiplication a * m, here and in inertia_from_sigmas
        np.testing.assert_array_equal(Ixx, a * m)
        # bound: model, per point, first order in U.  inertia_from_sigmas rounds 1 - sx, Ixx (1 - sx),
        # 1 - sy, 1/(1 - sy) and the product: Iyy carries <= 5U relative; Izz likewise, plus the
        # rounding of sx sy, U |sx sy| Ixx r (r = 1/(1 - sy), up to 1000 here: Izz - Ixx cancels).
        # (42) as evaluated here adds a subtraction and a division (2U |sigma|) and, for sigma_y, the
        # division by the computed Iyy (5U more).  Coefficients +1 for the second-order terms.
        # Measured: largest error / model 0.34, 0.52 (sigma_x, sigma_y; AVX2 and noAVX2 identical:
        # only correctly rounded + - * /); errors up to 7.4e-14 and 1.2e-13 (the former atol 3e-13).
        r = 1.0 / (1.0 - sy)
        model_x = 6 * U * (np.abs(Iyy) + np.abs(Izz)) / Ixx + 2 * U * np.abs(r * sx * sy) + 3 * U * np.abs(sx)
        model_y = (6 * U * np.abs(Izz) + 2 * U * Ixx * np.abs(r * sx * sy)) / np.abs(Iyy) + 8 * U * np.abs(sy)
        assert (np.abs((Izz - Iyy) / Ixx - sx) <= model_x).all()      # (42)
        assert (np.abs((Izz - Ixx) / Iyy - sy) <= model_y).all()      # (42)


def test_inertia_closed_forms():
    # Closed forms of the inversion: sigma = (0, 0) is a sphere-like body Ixx = Iyy = Izz;
    # (sigma_x, sigma_y) = (1/2, 0): Izz = Ixx and Iyy = Ixx/2 (check: (Ixx - Ixx/2)/Ixx = 1/2).
    # exact: every operation is exact in binary (1 - 0, 1 - 0.5, 0.5 * 0, 1/1, 2 * 0.5, 2 * 1)
    assert tuple(map(float, inertia_from_sigmas(2.0, 0.0, 0.0))) == (2.0, 2.0, 2.0)
    # exact: (same operations)
    assert tuple(map(float, inertia_from_sigmas(2.0, 0.5, 0.0))) == (2.0, 1.0, 2.0)


def test_singular_line_sigma_y_1_is_nan_and_unphysical():
    # Module docstring: the inversion is singular at sigma_y = 1 (determinant 1 - sigma_y).
    Ixx, Iyy, Izz = inertia_from_sigmas(1.0, np.array([0.3, 1.0]), np.array([1.0, 1.0]))
    assert np.isnan(Iyy).all() and np.isnan(Izz).all()
    assert not physical_mask(Ixx, Iyy, Izz).any()


def test_open_square_is_physical_and_edges_as_derived():
    # Hand derivation in runtime/wang_gui_xu/inertia.py: the whole open square is physical; the edge
    # sigma_x = 1 gives Iyy = 0 (not physical); the edge sigma_y = -1 is a flat body
    # Iyy + Izz = Ixx (physical limit); the corner (-1, -1) has Izz = 0.
    ax = cell_centres(101)
    sx, sy = np.meshgrid(ax, ax, indexing="ij")
    # bound: closed form (a verdict; 5e7 is the paper's Ixx/m, an input): inside the open square
    # every triangle inequality holds strictly; on this grid with relative margin >= 4.9e-5 (the
    # smallest, next to the corners) and every moment >= 5e-3 Ixx, far above rounding and above
    # physical_mask's 1e-12 slack
    assert physical_mask(*inertia_from_sigmas(5e7, sx, sy)).all()
    # exact: 1 - 1.0 = 0 exactly, so Iyy = 0 (not positive)
    assert not physical_mask(*inertia_from_sigmas(1.0, 1.0, 0.2))
    Ixx, Iyy, Izz = inertia_from_sigmas(1.0, 0.4, -1.0)
    # bound: model.  1 - (-1) = 2 and 1/2 are exact; 1 - 0.4 and 1 + 0.4 (sx sy = -0.4 exact) are
    # rounded once each (<= 0.6U and 1.4U), the products with 0.5 and 1 are exact and the sum is
    # rounded once (<= U): |Iyy + Izz - Ixx| <= 0.3U + 0.7U + U = 2U (measured 0, both environments)
    assert Iyy + Izz == pytest.approx(Ixx, rel=2 * U, abs=0) and physical_mask(Ixx, Iyy, Izz)
    # exact: sx sy = 1 exactly, so Izz = Ixx (1 - 1)/2 = 0
    assert not physical_mask(*inertia_from_sigmas(1.0, -1.0, -1.0))
    # outside the square: |sigma| > 1 violates a triangle inequality (same derivation); by
    # default such sigmas are rejected, check_square=False computes them for masking
    # bound: closed form (verdicts with margin): Iyy = 1 - 1.2 < 0; and (0, -1.3) gives
    # Iyy = Izz = 1/2.3, so Iyy + Izz = 0.87 Ixx < Ixx by 13 %
    assert not physical_mask(*inertia_from_sigmas(1.0, 1.2, 0.0, check_square=False))
    # bound: (same closed form)
    assert not physical_mask(*inertia_from_sigmas(1.0, 0.0, -1.3, check_square=False))
    with pytest.raises(ValueError, match=r"^sigma_x must be in \[-1.0, 1.0\], got 1.2$"):
        inertia_from_sigmas(1.0, 1.2, 0.0)


def test_triangle_inequality_rejected():
    # Izz = 3 > Ixx + Iyy = 2 violates the triangle inequality Izz <= Ixx + Iyy.
    # exact: small integers, 1 + 1 = 2 and 2 (1 + 1e-12) < 3 exactly
    assert not physical_mask(1.0, 1.0, 3.0)
    with pytest.raises(ValueError, match=r"Izz <= Ixx \+ Iyy violated.*Izz = 3\.0"):
        check_inertia(1.0, 1.0, 3.0)
    with pytest.raises(ValueError, match=r"Ixx <= Iyy \+ Izz violated"):
        check_inertia(5.0, 1.0, 2.0)
    # array input: the message names the index of the first offender
    with pytest.raises(ValueError, match=r"Iyy <= Ixx \+ Izz violated at \[1\]"):
        check_inertia([1.0, 1.0], [1.0, 9.0], [1.0, 1.0])
    check_inertia(1.0, 1.0, 2.0)         # flat body, equality: accepted


@pytest.mark.parametrize("args, pattern", [
    ((math.nan, 1.0, 1.0), r"Ixx must be finite, got nan"),
    ((1.0, math.inf, 1.0), r"Iyy must be finite, got inf"),
    ((1.0, 1.0, -2.0), r"Izz must be positive, got -2\.0 \(negative\)"),
    ((0.0, 1.0, 1.0), r"Ixx must be positive, got 0\.0 \(zero\)"),
])
def test_inertia_nan_inf_nonpositive_rejected(args, pattern):
    with pytest.raises(ValueError, match=pattern):
        check_inertia(*args)
    assert not physical_mask(*args)


# ---------------------------------------------------------------- orbit, Eq. (17)

def _eq17_relative_residual(Re, mu, Omega, K):
    """Independent: |Omega^2 - mu/Re^3 - 3 mu K/(2 Re^5)| / Omega^2 at 50 digits."""
    with mp.workdps(50):
        Re, mu, Omega, K = (mp.mpf(float(v)) for v in (Re, mu, Omega, K))
        rhs = mu / Re**3 + 3 * mu / (2 * Re**5) * K
        return float(abs(Omega**2 - rhs) / Omega**2)


# bound: model of R_k = cbrt(mu / (Omega Omega)) (orbit.kepler_radius): the argument is rounded
# twice (2U relative, a third of it after the cube root) and cbrt itself is within 4 ulp = 8U
# (glibc's libm-test-ulps for x86_64 lists 4 ulp for double cbrt; numpy's AVX-512 SVML cbrt is
# validated to 2 ulp): |R_k / R_k* - 1| <= (2/3 + 8) U = 9.6e-16.
RK_REL = (2 / 3 + 8) * U


def _eq17_residual_model(Re, Rk, K):
    """Error model of solve_Re: bound on the relative residual |g(x)| / x^5 of Eq. (17) at the
    returned Re (what _eq17_relative_residual measures), g(x) = x^5 - x^2 - k, x = Re / R_k,
    k = 3K / (2 R_k^2); Rk = kepler_radius(mu, Omega), K the double solve_Re used.

    * the iteration (orbit._largest_root_scaled) stops one step after |g| <= 4 eps (x^5 + x^2 + |k|)
      (eps = 2U) or a step / bracket <= 2 eps x, i.e. |g| <= 4U x |g'(x)|; x 2 for the rounding
      of g itself and the last step;
    * the scaling: R_k carries RK_REL, the product R_k x one more U, which moves x by <= 10U x
      relative, g by 10U x |g'(x)|; k = 1.5 K / R_k^2 carries 2 RK_REL + 3U <= 21U of |k|.
    (Relative residual |g| / x^5: Omega^2 Re^5 - mu Re^2 - 3 mu K/2 = Omega^2 R_k^5 g(x).)"""
    x = Re / Rk
    k = 1.5 * K / Rk**2
    xdg = x * abs(5 * x**4 - 2 * x)
    stop = 8 * U * (x**5 + x**2 + abs(k)) + 4 * U * xdg
    return (2 * stop + 10 * U * xdg + 21 * U * abs(k)) / x**5


def _root_model(Re, Rk, K):
    """Relative error bound of Re against the exact root of (17) for the same double inputs:
    the residual model over the relative slope x |g'(x)| / x^5 (first order, mean value)."""
    x = Re / Rk
    return _eq17_residual_model(Re, Rk, K) * x**4 / abs(5 * x**4 - 2 * x)


@pytest.mark.parametrize("J2", C.J2_VALUES)
@pytest.mark.parametrize("a", C.IXX_OVER_M_VALUES)
@pytest.mark.parametrize("sx, sy", [(0.5, 0.8), (-0.9, -0.05), (0.0, 0.0), (-1.0, -0.999), (0.9, 0.995)])
def test_solve_Re_residual_eq17(J2, a, sx, sy):
    # Expected: Eq. (17) satisfied to rounding, within the error model of solve_Re.
    m = 3.0
    Ixx, Iyy, Izz = inertia_from_sigmas(a, sx, sy, m=m)
    eps = C.eps_of_J2(J2)
    Re = solve_Re(MU, OMEGA, eps, m, Ixx, Iyy, Izz)
    K = (Iyy + Izz - 2 * Ixx) / m + eps          # the operations of orbit.potential_K: the same double
    # bound: model _eq17_residual_model (9.5e-15 at x = 1); measured residual <= 9.3e-16 over the
    # 75 cases, <= 0.09 of the model (AVX2, noAVX2); Re * (1 + 1e-10) exceeds it >= 1.4e4-fold
    assert _eq17_relative_residual(Re, MU, OMEGA, K) < _eq17_residual_model(Re, kepler_radius(MU, OMEGA), K)


def test_solve_Re_inverse_of_eq17():
    # Independent: pick Re0, compute Omega from (17) in 50-digit arithmetic, solve back.
    for Re0, K in ((7.0e6, 2.0e13), (6.0e6, -7.0e12), (4.2e7, 1e9), (8e6, -1e3)):
        with mp.workdps(50):
            Om = float(mp.sqrt(mp.mpf(MU) / mp.mpf(Re0)**3 + 3 * mp.mpf(MU) * mp.mpf(K) / (2 * mp.mpf(Re0)**5)))
        # K enters only through eps here (sphere-like body Ixx = Iyy = Izz)
        Re = solve_Re(MU, Om, K, 1.0, 10.0, 10.0, 10.0)
        x = Re / kepler_radius(MU, Om)
        # bound: model _root_model, plus the rounding of Omega to double (<= U, so Omega^2 2U),
        # which moves the exact root by 2U x^3 / |5x^3 - 2| relative (implicit differentiation of
        # (17)); 3.2e-15 to 4.9e-15 here; measured <= 2.2e-16 (AVX2, noAVX2), 1.8e-16 (AVX-512)
        assert Re == pytest.approx(Re0, rel=_root_model(Re, kepler_radius(MU, Om), K)
                                   + 2 * U * x**3 / abs(5 * x**3 - 2))


def test_keplerian_limit_closed_form():
    # K = 0 -> Re = (mu/Omega^2)^(1/3) (Eq. (17) with the bracket zero).  Two ways to K = 0:
    # eps = 0 with Ixx = Iyy = Izz; and Ixx = 2, Iyy = Izz = 1, m = 1, eps = 2 (K = -2 + 2).
    # Expected: the closed form at 50 digits (value: 6652.555 km for the paper's Omega_e).
    with mp.workdps(50):
        Rk = float(mp.cbrt(mp.mpf(MU) / mp.mpf(OMEGA)**2))
    # bound: model RK_REL (cbrt and its argument, see above); measured 1.4e-16 (AVX2, noAVX2)
    assert kepler_radius(MU, OMEGA) == pytest.approx(Rk, rel=RK_REL)
    # exact: K = 0 exactly (5 + 5 - 10; 1 + 1 - 4 + 2), so g(1) = 1 (1 - 1) - 0 = 0 exactly, the
    # iteration stops at x = 1 and Re = R_k * 1 is the same cbrt call as kepler_radius (0-d arrays)
    assert solve_Re(MU, OMEGA, 0.0, 1.0, 5.0, 5.0, 5.0) == kepler_radius(MU, OMEGA)
    # exact: (the same)
    assert solve_Re(MU, OMEGA, 2.0, 1.0, 2.0, 1.0, 1.0) == kepler_radius(MU, OMEGA)


def _positive_real_roots(mu, Omega, K):
    """Independent: positive real roots of Omega^2 Re^5 - mu Re^2 - 3 mu K/2 (mpmath)."""
    with mp.workdps(50):
        Rk = mp.cbrt(mp.mpf(mu) / mp.mpf(Omega)**2)
        k = 3 * mp.mpf(K) / (2 * Rk**2)
        roots = mp.polyroots([1, 0, 0, -1, 0, -k], maxsteps=200, extraprec=200)  # x^5 - x^2 - k
        return sorted(float(Rk * mp.re(r)) for r in roots if abs(mp.im(r)) < 1e-30 and mp.re(r) > 0)


def test_K_positive_single_root():
    # Descartes (signs + - -): exactly one positive root; solve_Re returns it.
    K = C.eps_of_J2(0.5)
    roots = _positive_real_roots(MU, OMEGA, K)
    assert len(roots) == 1
    Re = solve_Re(MU, OMEGA, K, 1.0, 1.0, 1.0, 1.0)
    # bound: model _root_model (3.2e-15 here, x = 1.15); measured 2.0e-16 (AVX2, noAVX2), 0 (AVX-512)
    assert Re == pytest.approx(roots[0], rel=_root_model(Re, kepler_radius(MU, OMEGA), K))


@pytest.mark.parametrize("J2", [-0.18, -0.2, -0.01])
def test_K_negative_two_roots_picks_larger(J2):
    # Descartes (signs + - +): zero or two positive roots; for the paper's J2 < 0 there are
    # two (independent mpmath roots); solve_Re returns the larger, which is above the
    # minimum of f at Re = (2/5)^(1/3) R_k and below R_k.
    K = C.eps_of_J2(J2)
    roots = _positive_real_roots(MU, OMEGA, K)
    assert len(roots) == 2
    Re = solve_Re(MU, OMEGA, K, 1.0, 1.0, 1.0, 1.0)
    # bound: model _root_model (3.2e-15 to 6.0e-15 here); measured <= 2.5e-16 (AVX2, noAVX2),
    # 1.6e-16 (AVX-512)
    assert Re == pytest.approx(roots[1], rel=_root_model(Re, kepler_radius(MU, OMEGA), K))
    Rk = kepler_radius(MU, OMEGA)
    assert X_MIN * Rk < Re < Rk
    if J2 <= -0.18:
        # the small root is far inside the planet (Re^2 ~ -3K/2 only roughly, k ~ 0.25)
        # bound: closed form, rough: Re^2 ~ -3K/2 = 1.5 |J2| a_E^2 gives 0.52 a_E, 0.55 a_E; the
        # 50-digit roots are 0.567 a_E, 0.614 a_E; 0.7 a_E says "well inside", with margin
        assert roots[0] < 0.7 * AE
        # noticed: even the large root is below a_E for these cases (Re/a_E ~ 0.92, 0.89)
        assert Re < AE


def test_no_root_raises_or_nan():
    # No positive root iff k = 3K/(2 R_k^2) < k_crit = -(3/5)(2/5)^(2/3) (closed form of
    # the minimum of x^5 - x^2 at x = (2/5)^(1/3)).  Expected: the closed forms at 50 digits.
    with mp.workdps(50):
        x_min = float(mp.cbrt(mp.mpf(2) / 5))
        k_crit = float(-mp.mpf(3) / 5 * (mp.mpf(2) / 5) ** (mp.mpf(2) / 3))
    # bound: model.  X_MIN = (2.0/5.0) ** (1.0/3.0): 2/5 rounded (U, a third after the root),
    # 1/3 rounded (|d| <= U/4, times |ln 0.4| = 0.92), pow within 1 ulp = 2U (glibc's
    # libm-test-ulps, x86_64): 2.56U.  K_CRIT = (-0.6 X_MIN) X_MIN: 0.6 rounded and two products,
    # 3U, plus twice X_MIN's: 8.2U.  Measured 3.6e-18 and 1.1e-17 (AVX2, noAVX2)
    assert X_MIN == pytest.approx(x_min, rel=2.6 * U, abs=0)
    # bound: (the same model)
    assert K_CRIT == pytest.approx(k_crit, rel=8.2 * U, abs=0)
    Rk = kepler_radius(MU, OMEGA)
    K_bad = 1.01 * K_CRIT * Rk**2 / 1.5
    with pytest.raises(ValueError, match="no positive root"):
        solve_Re(MU, OMEGA, K_bad, 1.0, 1.0, 1.0, 1.0)
    out = solve_Re(MU, OMEGA, np.array([K_bad, 0.0]), 1.0, 1.0, 1.0, 1.0, nan_if_no_root=True)
    with mp.workdps(50):
        Rk_exact = float(mp.cbrt(mp.mpf(MU) / mp.mpf(OMEGA)**2))
    # bound: model RK_REL (K = 0: x = 1 exactly, Re = R_k; array path of cbrt); measured 1.4e-16
    assert np.isnan(out[0]) and out[1] == pytest.approx(Rk_exact, rel=RK_REL)
    # just above the threshold: a root exists, near the double root x = X_MIN; it sits
    # sqrt(2e-6 |k_crit| / f''(X_MIN)) / X_MIN = 4.5e-4 relative above it (f'' = 6; measured 4.5e-4)
    K_ok = 0.999999 * K_CRIT * Rk**2 / 1.5
    Re = solve_Re(MU, OMEGA, K_ok, 1.0, 1.0, 1.0, 1.0)
    assert Re == pytest.approx(X_MIN * Rk, rel=1e-3)      # bound: closed form 4.5e-4 above (x 2.2)
    # bound: model _eq17_residual_model (x = 0.737, near the double root, where g' ~ 0: 1.2e-14);
    # measured 1.3e-16 (AVX-512 machine), 6.9e-16 (AVX2), 6.9e-16 (noAVX2); Re * (1 + 1e-10)
    # gives 6.7e-13, 54 x the model (the residual is insensitive to Re at a double root)
    assert _eq17_relative_residual(Re, MU, OMEGA, K_ok) < _eq17_residual_model(Re, Rk, K_ok)


@pytest.mark.parametrize("kw, pattern", [
    (dict(mu=-1.0), r"mu must be positive"), (dict(Omega=0.0), r"Omega must be positive"),
    (dict(m=-2.0), r"m must be positive, got -2\.0"), (dict(eps=math.nan), r"eps must be finite"),
    (dict(Ixx=math.inf), r"Ixx must be finite"),
])
def test_solve_Re_validates_inputs(kw, pattern):
    args = dict(mu=MU, Omega=OMEGA, eps=0.0, m=1.0, Ixx=1.0, Iyy=1.0, Izz=1.0)
    args.update(kw)
    with pytest.raises(ValueError, match=pattern):
        solve_Re(**args)


def test_solve_Re_broadcasts():
    # Independent: scalar calls agree with the vectorised call element by element.
    eps = np.array(C.J2_VALUES)[:, None] * AE**2
    Ixx = np.array([5e3, 5e7, 5e11])[None, :]
    Re = solve_Re(MU, OMEGA, eps, 1.0, Ixx, 1.2 * Ixx, 1.5 * Ixx)
    assert Re.shape == (5, 3)
    for i in range(5):
        for j in range(3):
            # exact: solve_Re is elementwise (each element's Newton sequence is independent of the
            # others'), the scalar call runs the same numpy loops on 0-d arrays
            assert Re[i, j] == solve_Re(MU, OMEGA, eps[i, 0], 1.0, Ixx[0, j], 1.2 * Ixx[0, j],
                                        1.5 * Ixx[0, j])


# ---------------------------------------------------------------- constants, grid

def test_figure_numbering_matches_paper_text():
    # Paper, "Some Discussions" (b): Figures 5, 8, 11, 14 are the Ixx/m = 5e11 cases with
    # J2 != -0.2; Figure 14 is J2 = -0.18; (a): J2 = -0.2 (last block) has Ixx/m 5e3, 5e7, 5e11.
    # exact: the paper's printed parameters, the same decimal literals parsed to the same doubles
    assert [C.FIGURES[f] for f in (5, 8, 11, 14)] == [(0.5, 5e11), (0.2, 5e11), (0.0, 5e11),
                                                        (-0.18, 5e11)]
    # exact: (the same literals)
    assert [C.FIGURES[f] for f in (15, 16, 17)] == [(-0.2, 5e3), (-0.2, 5e7), (-0.2, 5e11)]
    # exact: (the same literals)
    assert C.FIGURES[3] == (0.5, 5e3)
    assert sorted(C.FIGURES) == list(range(3, 18))
    assert all(C.FIGURE_DESCRIPTIONS[f] for f in C.FIGURES)
    assert any("Figure (14)" in s for s in C.FIGURE_DESCRIPTIONS[14])


def test_case_constants_from_paper():
    # Paper, "Case Studies": GM1, a_E, Omega_e, (41), (43); Omega_e = 2 pi / 1.5 h to 7 digits.
    # exact: the printed values, the same decimal literals parsed to the same doubles
    assert (C.GM1, C.A_E, C.OMEGA_E) == (3.986005e14, 6.37814e6, 1.163553e-3)
    # bound: rounding of a printed value: 1.163553e-3 has 7 significant digits, half a unit of the
    # last is 5e-10 = 4.3e-7 relative (2 pi / 5400 = 1.16355283e-3 differs by 1.4e-7)
    assert C.OMEGA_E == pytest.approx(2 * math.pi / 5400.0, rel=4.3e-7)
    # exact: (printed values, same literals)
    assert C.J2_VALUES == (0.5, 0.2, 0.0, -0.18, -0.2)
    # exact: (printed values, same literals)
    assert C.IXX_OVER_M_VALUES == (5e3, 5e7, 5e11)


def test_cell_centres_avoid_singular_edges():
    # Closed form: lo + (hi - lo)(2i + 1)/(2n); never +-1, symmetric, contains 0 for odd n.
    from fractions import Fraction
    ax = cell_centres(201)
    assert ax.shape == (201,)
    # bound: model.  hi - lo = 2, 2 (2i + 1) and 2n are exact; q = (2i + 1)/n is rounded once
    # (q < 2: <= 2^-53 absolute), -1 + q is exact for q in [1/2, 2] (Sterbenz) and rounded once
    # (<= 2^-54) for q < 1/2, where q's own error is <= 2^-55: every centre is within 2^-53 of
    # the exact (2i + 1)/201 - 1 (compared in exact rational arithmetic; measured 0.995 x 2^-53)
    err = max(abs(Fraction(float(v)) - Fraction(2 * i + 1, 201) + 1) for i, v in enumerate(ax))
    assert err <= Fraction(1, 2**53)
    # bound: model, twice the above
    np.testing.assert_allclose(ax, -ax[::-1], rtol=0, atol=2.0 ** -52)
    # exact: q = 201/201 = 1 exactly and -1 + 1 = 0
    assert (np.abs(ax) < 1).all() and ax[100] == 0.0


# ---------------------------------------------------------------- C front end (toy library, no generated/ needed)

_TOY_C = r"""
#include <math.h>
#include "toy.h"
double wgx_omega_e_squared(double mu, double Re, double eps, double m, double Ixx, double Iyy, double Izz)
{ return mu/(Re*Re*Re) + 1.5*mu/(Re*Re*Re*Re*Re)*((-2*Ixx+Iyy+Izz)/m + eps); }
void wgx_char_coeffs(double mu, double Omega, double Re, double eps, double m, double Ixx, double Iyy, double Izz, double out[5])
{ out[0]=mu; out[1]=Omega; out[2]=Re; out[3]=eps; out[4]=m+Ixx+Iyy+Izz; }
void wgx_equilibrium_char_coeffs(double mu, double Re, double eps, double m, double Ixx, double Iyy, double Izz, double out[5])
{ wgx_char_coeffs(mu, sqrt(wgx_omega_e_squared(mu,Re,eps,m,Ixx,Iyy,Izz)), Re, eps, m, Ixx, Iyy, Izz, out); }
int wgx_linearly_stable(double mu, double Re, double eps, double m, double Ixx, double Iyy, double Izz)
{ return Izz > Iyy + TOYSHIFT; }
void wgx_linearly_stable_n(long n, const double *mu, const double *Re, const double *eps, const double *m, const double *Ixx, const double *Iyy, const double *Izz, double *out)
{ for (long i = 0; i < n; i++) out[i] = wgx_linearly_stable(mu[i], Re[i], eps[i], m[i], Ixx[i], Iyy[i], Izz[i]); }
"""


def test_load_c_toy_library_cache_and_marshalling(tmp_path):
    # A toy C source with the generated interface (written here, in tmp_path): checks
    # compilation, the sha256 cache (no rebuild unless sources change), argument order and
    # broadcasting of linearly_stable_n.  Expected values are the toy's own closed forms.
    from runtime import loader
    from runtime.wang_gui_xu import ckernels
    try:
        loader.find_c_compiler()
    except RuntimeError:
        pytest.skip("no C compiler")
    gen = tmp_path / "generated"
    (gen / "c").mkdir(parents=True)
    (gen / "c" / "toy.h").write_text("#define TOYSHIFT 0.0\n")
    (gen / "c" / "toy.c").write_text(_TOY_C)
    bdir = tmp_path / "build"
    ck = ckernels.load_c("toy", generated_dir=gen, build_dir=bdir)
    # exact: the toy returns its inputs and 5 + 6 + 7 + 8 = 26 (small integers)
    assert ck.char_coeffs(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0) == (1.0, 2.0, 3.0, 4.0, 26.0)
    w2 = ck.omega_e_squared(MU, 7e6, 0.0, 1.0, 1.0, 1.0, 1.0)
    # exact: 7e6^3 = 343 5^18 2^18 is a double (343 5^18 < 2^53), so Re*Re*Re is exact on both
    # sides and both are the one correctly rounded division mu / 3.43e20; the second toy term is
    # 1.5 mu / Re^5 times (-2 + 1 + 1)/1 + 0 = 0 exactly (-ffp-contract=off, no FMA)
    assert w2 == MU / (7e6 * 7e6 * 7e6)
    A = ck.equilibrium_char_coeffs(MU, 7e6, 0.0, 1.0, 1.0, 1.0, 1.0)
    # exact: sqrt is correctly rounded (IEEE 754) in C and in math.sqrt, of the same double
    assert A[1] == math.sqrt(MU / (7e6 * 7e6 * 7e6))
    assert ck.linearly_stable(1, 1, 0, 1, 1, 1, 2) is True
    Izz = np.array([[0.5], [2.0]])
    out = ck.linearly_stable_n(MU, 7e6, 0.0, 1.0, 1.0, np.array([1.0, 3.0]), Izz)
    assert out.dtype == bool and out.shape == (2, 2)
    assert out.tolist() == [[False, False], [True, False]]
    # exact: a shape (the literals are inputs)
    assert ck.linearly_stable_n(1.0, 1.0, 0.0, 1.0, 1.0, np.empty(0), 1.0).shape == (0,)
    # cache: same sources -> same .so, not rebuilt
    so = ck.path
    mtime = so.stat().st_mtime_ns
    assert ckernels.load_c("toy", generated_dir=gen, build_dir=bdir).path == so
    assert so.stat().st_mtime_ns == mtime
    # header change -> new key, new library with the new behaviour
    (gen / "c" / "toy.h").write_text("#define TOYSHIFT 10.0\n")
    ck2 = ckernels.load_c("toy", generated_dir=gen, build_dir=bdir)
    assert ck2.path != so and ck2.linearly_stable(1, 1, 0, 1, 1, 1, 2) is False
    assert not [p for p in os.listdir(bdir) if p.startswith(".")]   # no temp files left


def test_blocked_numpy_kernel_equals_one_call(wgx_py):
    # runtime.wang_gui_xu.maps.blocked: same verdicts as one whole-array call (the kernel is elementwise),
    # including a ragged last block and broadcasting of scalar arguments.
    from runtime.wang_gui_xu.maps import blocked
    from tools import wgx_reference as ref
    pts = ref.case_points(0.2, 5e7, 23)                       # 529 points
    whole = wgx_py.linearly_stable(*pts)
    got = blocked(wgx_py.linearly_stable, block=100)(pts[0][0], *pts[1:])
    assert got.shape == whole.shape and np.array_equal(got, whole)
    assert 0 < whole.sum() < whole.size                        # both verdicts occur
