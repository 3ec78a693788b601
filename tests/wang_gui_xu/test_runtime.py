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


# ---------------------------------------------------------------- inertia, Eq. (42)

def test_inertia_round_trip_eq42():
    # Expected: Eq. (42) evaluated directly on the returned moments gives back the sigmas.
    rng = np.random.default_rng(0)
    sx = rng.uniform(-1, 1, 2000)
    sy = rng.uniform(-1, 1, 2000) * 0.999
    for a, m in ((5e3, 1.0), (5e11, 7.5)):
        Ixx, Iyy, Izz = inertia_from_sigmas(a, sx, sy, m=m)
        np.testing.assert_allclose(Ixx, a * m, rtol=0)          # definition Ixx = (Ixx/m) m
        # (42); measured 7.4e-14 and 1.1e-13 (sigma_y up to 0.999: Izz - Ixx cancels)
        np.testing.assert_allclose((Izz - Iyy) / Ixx, sx, rtol=0, atol=3e-13)   # (42)
        np.testing.assert_allclose((Izz - Ixx) / Iyy, sy, rtol=0, atol=3e-13)   # (42)


def test_inertia_closed_forms():
    # Closed forms of the inversion: sigma = (0, 0) is a sphere-like body Ixx = Iyy = Izz;
    # (sigma_x, sigma_y) = (1/2, 0): Izz = Ixx and Iyy = Ixx/2 (check: (Ixx - Ixx/2)/Ixx = 1/2).
    assert tuple(map(float, inertia_from_sigmas(2.0, 0.0, 0.0))) == (2.0, 2.0, 2.0)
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
    assert physical_mask(*inertia_from_sigmas(5e7, sx, sy)).all()
    assert not physical_mask(*inertia_from_sigmas(1.0, 1.0, 0.2))
    Ixx, Iyy, Izz = inertia_from_sigmas(1.0, 0.4, -1.0)
    assert Iyy + Izz == pytest.approx(Ixx, rel=1e-15, abs=0) and physical_mask(Ixx, Iyy, Izz)
    assert not physical_mask(*inertia_from_sigmas(1.0, -1.0, -1.0))
    # outside the square: |sigma| > 1 violates a triangle inequality (same derivation); by
    # default such sigmas are rejected, check_square=False computes them for masking
    assert not physical_mask(*inertia_from_sigmas(1.0, 1.2, 0.0, check_square=False))
    assert not physical_mask(*inertia_from_sigmas(1.0, 0.0, -1.3, check_square=False))
    with pytest.raises(ValueError, match=r"^sigma_x must be in \[-1.0, 1.0\], got 1.2$"):
        inertia_from_sigmas(1.0, 1.2, 0.0)


def test_triangle_inequality_rejected():
    # Izz = 3 > Ixx + Iyy = 2 violates the triangle inequality Izz <= Ixx + Iyy.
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
    mp.mp.dps = 50
    Re, mu, Omega, K = (mp.mpf(float(v)) for v in (Re, mu, Omega, K))
    rhs = mu / Re**3 + 3 * mu / (2 * Re**5) * K
    return float(abs(Omega**2 - rhs) / Omega**2)


@pytest.mark.parametrize("J2", C.J2_VALUES)
@pytest.mark.parametrize("a", C.IXX_OVER_M_VALUES)
@pytest.mark.parametrize("sx, sy", [(0.5, 0.8), (-0.9, -0.05), (0.0, 0.0), (-1.0, -0.999), (0.9, 0.995)])
def test_solve_Re_residual_eq17(J2, a, sx, sy):
    # Expected: Eq. (17) satisfied to double precision (relative residual ~ few ulp).
    m = 3.0
    Ixx, Iyy, Izz = inertia_from_sigmas(a, sx, sy, m=m)
    eps = C.eps_of_J2(J2)
    Re = solve_Re(MU, OMEGA, eps, m, Ixx, Iyy, Izz)
    K = (Iyy + Izz - 2 * Ixx) / m + eps
    assert _eq17_relative_residual(Re, MU, OMEGA, K) < 1e-15


def test_solve_Re_inverse_of_eq17():
    # Independent: pick Re0, compute Omega from (17) in 50-digit arithmetic, solve back.
    mp.mp.dps = 50
    for Re0, K in ((7.0e6, 2.0e13), (6.0e6, -7.0e12), (4.2e7, 1e9), (8e6, -1e3)):
        Om = float(mp.sqrt(mp.mpf(MU) / mp.mpf(Re0)**3 + 3 * mp.mpf(MU) * mp.mpf(K) / (2 * mp.mpf(Re0)**5)))
        # K enters only through eps here (sphere-like body Ixx = Iyy = Izz)
        Re = solve_Re(MU, Om, K, 1.0, 10.0, 10.0, 10.0)
        assert Re == pytest.approx(Re0, rel=5e-16)              # measured 1.8e-16


def test_keplerian_limit_closed_form():
    # K = 0 -> Re = (mu/Omega^2)^(1/3) (Eq. (17) with the bracket zero).  Two ways to K = 0:
    # eps = 0 with Ixx = Iyy = Izz; and Ixx = 2, Iyy = Izz = 1, m = 1, eps = 2 (K = -2 + 2).
    Rk = (MU / OMEGA**2) ** (1.0 / 3.0)
    assert solve_Re(MU, OMEGA, 0.0, 1.0, 5.0, 5.0, 5.0) == pytest.approx(Rk, rel=1e-15)
    assert solve_Re(MU, OMEGA, 2.0, 1.0, 2.0, 1.0, 1.0) == pytest.approx(Rk, rel=1e-15)
    assert kepler_radius(MU, OMEGA) == pytest.approx(Rk, rel=1e-15)
    # value itself (closed form, 50 digits): 6652.555 km for the paper's Omega_e
    mp.mp.dps = 50
    assert Rk == pytest.approx(float(mp.cbrt(mp.mpf(MU) / mp.mpf(OMEGA)**2)), rel=1e-15)


def _positive_real_roots(mu, Omega, K):
    """Independent: positive real roots of Omega^2 Re^5 - mu Re^2 - 3 mu K/2 (mpmath)."""
    mp.mp.dps = 50
    Rk = mp.cbrt(mp.mpf(mu) / mp.mpf(Omega)**2)
    k = 3 * mp.mpf(K) / (2 * Rk**2)
    roots = mp.polyroots([1, 0, 0, -1, 0, -k], maxsteps=200, extraprec=200)  # x^5 - x^2 - k
    return sorted(float(Rk * mp.re(r)) for r in roots if abs(mp.im(r)) < 1e-30 and mp.re(r) > 0)


def test_K_positive_single_root():
    # Descartes (signs + - -): exactly one positive root; solve_Re returns it.
    K = C.eps_of_J2(0.5)
    roots = _positive_real_roots(MU, OMEGA, K)
    assert len(roots) == 1
    assert solve_Re(MU, OMEGA, K, 1.0, 1.0, 1.0, 1.0) == pytest.approx(roots[0], rel=5e-16)   # measured 0


@pytest.mark.parametrize("J2", [-0.18, -0.2, -0.01])
def test_K_negative_two_roots_picks_larger(J2):
    # Descartes (signs + - +): zero or two positive roots; for the paper's J2 < 0 there are
    # two (independent mpmath roots); solve_Re returns the larger, which is above the
    # minimum of f at Re = (2/5)^(1/3) R_k and below R_k.
    K = C.eps_of_J2(J2)
    roots = _positive_real_roots(MU, OMEGA, K)
    assert len(roots) == 2
    Re = solve_Re(MU, OMEGA, K, 1.0, 1.0, 1.0, 1.0)
    assert Re == pytest.approx(roots[1], rel=5e-16)           # measured 1.6e-16
    Rk = kepler_radius(MU, OMEGA)
    assert X_MIN * Rk < Re < Rk
    if J2 <= -0.18:
        # the small root is far inside the planet (Re^2 ~ -3K/2 only roughly, k ~ 0.25)
        assert roots[0] < 0.7 * AE
        # noticed: even the large root is below a_E for these cases (Re/a_E ~ 0.92, 0.89)
        assert Re < AE


def test_no_root_raises_or_nan():
    # No positive root iff k = 3K/(2 R_k^2) < k_crit = -(3/5)(2/5)^(2/3) (closed form of
    # the minimum of x^5 - x^2 at x = (2/5)^(1/3)).
    assert K_CRIT == pytest.approx(-0.6 * 0.4 ** (2 / 3), rel=1e-15, abs=0)
    Rk = kepler_radius(MU, OMEGA)
    K_bad = 1.01 * K_CRIT * Rk**2 / 1.5
    with pytest.raises(ValueError, match="no positive root"):
        solve_Re(MU, OMEGA, K_bad, 1.0, 1.0, 1.0, 1.0)
    out = solve_Re(MU, OMEGA, np.array([K_bad, 0.0]), 1.0, 1.0, 1.0, 1.0, nan_if_no_root=True)
    assert np.isnan(out[0]) and out[1] == pytest.approx(Rk, rel=1e-15)
    # just above the threshold: a root exists, near the double root x = X_MIN; it sits
    # sqrt(2e-6 |k_crit| / f''(X_MIN)) / X_MIN = 4.5e-4 relative above it (f'' = 6; measured 4.5e-4)
    K_ok = 0.999999 * K_CRIT * Rk**2 / 1.5
    Re = solve_Re(MU, OMEGA, K_ok, 1.0, 1.0, 1.0, 1.0)
    assert Re == pytest.approx(X_MIN * Rk, rel=1e-3)      # bound: closed form 4.5e-4 above (x 2.2)
    # bound: error model.  The relative residual of (17) is |g(x)| / x^5 (g = x^5 - x^2 - k,
    # x = Re/R_k).  solve_Re stops at |g| <= 4u (x^5 + x^2 + |k|) (its rounding-level test);
    # k = 1.5 K / R_k^2 carries <= 8u |k| (cbrt, divisions, product); R_k's <= 3u relative error
    # moves x by 3u x, i.e. g by 3u x |g'(x)|; factor 2 for the rounding of g itself.  Here
    # (x = 0.737, near the double root) that is 7.3e-15; measured 1.3e-16 (AVX-512 machine),
    # 6.9e-16 (AVX2); Re * (1 + 1e-10) gives 5.8e-13.
    u = 2.0 ** -53
    x = Re / Rk
    k = 1.5 * K_ok / Rk ** 2
    model = 2 * (4 * u * (x**5 + x**2 + abs(k)) + 8 * u * abs(k) + 3 * u * x * abs(5 * x**4 - 2 * x)) / x**5
    assert _eq17_relative_residual(Re, MU, OMEGA, K_ok) < model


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
            assert Re[i, j] == solve_Re(MU, OMEGA, eps[i, 0], 1.0, Ixx[0, j], 1.2 * Ixx[0, j],
                                        1.5 * Ixx[0, j])


# ---------------------------------------------------------------- constants, grid

def test_figure_numbering_matches_paper_text():
    # Paper, "Some Discussions" (b): Figures 5, 8, 11, 14 are the Ixx/m = 5e11 cases with
    # J2 != -0.2; Figure 14 is J2 = -0.18; (a): J2 = -0.2 (last block) has Ixx/m 5e3, 5e7, 5e11.
    assert [C.FIGURES[f] for f in (5, 8, 11, 14)] == [(0.5, 5e11), (0.2, 5e11), (0.0, 5e11),
                                                        (-0.18, 5e11)]
    assert [C.FIGURES[f] for f in (15, 16, 17)] == [(-0.2, 5e3), (-0.2, 5e7), (-0.2, 5e11)]
    assert C.FIGURES[3] == (0.5, 5e3)
    assert sorted(C.FIGURES) == list(range(3, 18))
    assert all(C.FIGURE_DESCRIPTIONS[f] for f in C.FIGURES)
    assert any("Figure (14)" in s for s in C.FIGURE_DESCRIPTIONS[14])


def test_case_constants_from_paper():
    # Paper, "Case Studies": GM1, a_E, Omega_e, (41), (43); Omega_e = 2 pi / 1.5 h to 7 digits.
    assert (C.GM1, C.A_E, C.OMEGA_E) == (3.986005e14, 6.37814e6, 1.163553e-3)
    assert C.OMEGA_E == pytest.approx(2 * math.pi / 5400.0, rel=1e-6)
    assert C.J2_VALUES == (0.5, 0.2, 0.0, -0.18, -0.2)
    assert C.IXX_OVER_M_VALUES == (5e3, 5e7, 5e11)


def test_cell_centres_avoid_singular_edges():
    # Closed form: lo + (hi - lo)(2i + 1)/(2n); never +-1, symmetric, contains 0 for odd n.
    ax = cell_centres(201)
    # measured 1.1e-16 (1 ulp) for the three
    assert ax[0] == pytest.approx(-1 + 1 / 201, abs=3e-16)
    assert ax[-1] == pytest.approx(1 - 1 / 201, abs=3e-16)
    assert (np.abs(ax) < 1).all() and ax[100] == 0.0
    np.testing.assert_allclose(ax, -ax[::-1], rtol=0, atol=3e-16)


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
    assert ck.char_coeffs(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0) == (1.0, 2.0, 3.0, 4.0, 26.0)
    w2 = ck.omega_e_squared(MU, 7e6, 0.0, 1.0, 1.0, 1.0, 1.0)
    assert w2 == pytest.approx(MU / 7e6**3, rel=1e-15, abs=0)
    A = ck.equilibrium_char_coeffs(MU, 7e6, 0.0, 1.0, 1.0, 1.0, 1.0)
    assert A[1] == pytest.approx(math.sqrt(MU / 7e6**3), rel=1e-15, abs=0)
    assert ck.linearly_stable(1, 1, 0, 1, 1, 1, 2) is True
    Izz = np.array([[0.5], [2.0]])
    out = ck.linearly_stable_n(MU, 7e6, 0.0, 1.0, 1.0, np.array([1.0, 3.0]), Izz)
    assert out.dtype == bool and out.shape == (2, 2)
    assert out.tolist() == [[False, False], [True, False]]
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
    from runtime.wang_gui_xu import reference as ref
    pts = ref.case_points(0.2, 5e7, 23)                       # 529 points
    whole = wgx_py.linearly_stable(*pts)
    got = blocked(wgx_py.linearly_stable, block=100)(pts[0][0], *pts[1:])
    assert got.shape == whole.shape and np.array_equal(got, whole)
    assert 0 < whole.sum() < whole.size                        # both verdicts occur
