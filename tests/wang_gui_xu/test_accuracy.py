"""Generated kernels against the 50-digit evaluation of the derived expressions.

Error bounds asserted: |k - r| / max(|r|, 1e-25 * natural scale) for the equilibrium
coefficients (the issue's target was 1e-12), each measured on the tests' own points x 4
(tests/README.md): over the sigma square of all 15 figure cases (10 x 10 grids) 1.1e-14, at 100
random points 3.6e-15, and at the points nearest to the zeros of B2 that the previous,
double-only form got wrong by 1.3e-11, 2.8e-15.  Measured (`make accuracy`, 16 x 16 cell-centre
grids, 19200 coefficient values): max 2.0e-15, i.e. a few ulps.  The factors that can cancel
are evaluated in double-double (derive/core/doubledouble.py, kernels.accurate_form).  The
literal Appendix form loses ~log10(m Re^2/I) digits (10 at Ixx/m = 5e3): its median error there
is asserted to be worse than 1.8e-7 (measured >= 7.4e-7), so the cancellation is real.
"""
import mpmath
import numpy as np
import pytest

from runtime.wang_gui_xu import constants
from tools import wgx_reference as ref
from runtime.wang_gui_xu.accuracy import measure_case

from .test_runtime_kernels import omega_e_squared_model

# bound: measured 2.7e-15 (AVX-512), 2.7e-15 (AVX2), 2.7e-15 (noAVX2) x 4 (max over the 15 cases)
BOUND_GRID = 1.1e-14
# bound: measured 8.9e-16 (AVX-512), 8.9e-16 (AVX2), 8.9e-16 (noAVX2) x 4
BOUND_RANDOM = 3.6e-15
# bound: measured 6.9e-16 (AVX-512), 4.1e-16 (AVX2), 4.1e-16 (noAVX2) x 4 (max over the 4 points)
BOUND_NEAR_B2 = 2.8e-15
U = 2.0 ** -53          # unit roundoff of IEEE double


@pytest.mark.parametrize("fig", sorted(constants.FIGURES))
def test_equilibrium_coeffs_accurate_and_raw_form_cancels(fig, wgx_py, wgx_c):
    J2, a = constants.FIGURES[fig]
    r = measure_case(J2, a, n_acc=10, n_map=41, py=wgx_py, c=wgx_c)
    assert r["err_py"] <= BOUND_GRID and r["err_c"] <= BOUND_GRID, r
    assert r["acc_flips"] == 0, r          # no verdict differs from the 50-digit verdict
    if a == 5e3:
        # the printed form cancels catastrophically.  bound: measured (a lower bound, so divided
        # by 4): smallest median over the five Ixx/m = 5e3 cases 7.4e-7 (AVX-512), 8.0e-7 (AVX2),
        # 8.0e-7 (noAVX2) / 4 = 1.8e-7; the accurate form's errors are 1e-8 times smaller
        assert r["raw_median"] > 1.8e-7, r


def test_c_and_python_kernels_bitwise_equal(wgx_py, wgx_c):
    pts = ref.case_points(0.2, 5e7, 9)
    py = np.array(wgx_py.equilibrium_char_coeffs(*pts))
    assert pts[0].size == 81
    for i in range(pts[0].size):
        c = wgx_c.equilibrium_char_coeffs(*[float(v[i]) for v in pts])
        # exact: + - * / only (no libm call) in the same order in both, C built with
        # -ffp-contract=off: the same correctly rounded operations
        assert list(py[:, i]) == list(c)


def test_random_points_100(wgx_py, wgx_c):
    """(c) 100 random points (random m, sizes, J2, Re near Keplerian) vs the 50-digit reference."""
    rng = np.random.default_rng(2)
    worst = 0.0
    for _ in range(100):
        m = 10 ** rng.uniform(0, 20)
        a = 10 ** rng.uniform(3, 11.7)
        sx, sy = rng.uniform(-0.99, 0.99, 2)
        from runtime.wang_gui_xu.inertia import inertia_from_sigmas
        Ixx, Iyy, Izz = (float(v) for v in inertia_from_sigmas(a, sx, sy, m=m))
        eps = constants.eps_of_J2(rng.uniform(-0.2, 0.5))
        Re = constants.A_E * rng.uniform(1.05, 3)
        p = (constants.GM1, Re, eps, m, Ixx, Iyy, Izz)
        r, sc = ref.reference_coeffs(*p), ref.natural_scales(*p)
        for k in (wgx_py.equilibrium_char_coeffs(*p), wgx_c.equilibrium_char_coeffs(*p)):
            worst = max(worst, *ref.relative_errors(np.ravel(k), r, sc))
        # Eq. (17) as derived, at 50 digits (workdps: the lambdified expression runs at the
        # current mpmath precision, 15 digits by default)
        with mpmath.workdps(ref.DPS):
            w_ref = ref._lambdas()[1](*[mpmath.mpf(v) for v in p])
            errs = [abs(mpmath.mpf(float(w)) - w_ref) for w in (wgx_c.omega_e_squared(*p), wgx_py.omega_e_squared(*p))]
        # bound: model omega_e_squared_model (gamma_13 x the sum of the absolute terms, see
        # test_runtime_kernels); measured <= 2.8e-16 relative, <= 0.18 of the model (AVX2, noAVX2)
        assert max(errs) <= omega_e_squared_model(*p)
    # bound: BOUND_RANDOM (measured, above)
    assert worst <= BOUND_RANDOM, worst


# (J2, Ixx/m, index on the 16 x 16 cell-centre grid of ref.case_points): the four worst
# points of the former double-only Horner form (1.3e-11, 1.3e-11, 7.0e-12, 4.9e-12; B2 within
# 4e-3 of zero in natural units), measured with runtime/wang_gui_xu/accuracy.py at d669efc.
NEAR_B2_ZERO = [(-0.2, 5e3, 71), (0.0, 5e7, 31), (-0.2, 5e7, 71), (-0.2, 5e3, 232)]


@pytest.mark.parametrize("J2,a,i", NEAR_B2_ZERO)
def test_near_zero_of_B2(J2, a, i, wgx_py, wgx_c):
    pts = ref.case_points(J2, a, 16)
    p = tuple(float(v[i]) for v in pts)
    r, sc = ref.reference_coeffs(*p), ref.natural_scales(*p)
    # really near a zero of B2.  bound: the selection criterion of NEAR_B2_ZERO (|B2| within 4e-3
    # of its natural scale at d669efc; measured 9.8e-5 to 3.9e-3 now), rounded up to 5e-3
    assert abs(float(r[3])) < 5e-3 * sc[3]
    for k in (wgx_py.equilibrium_char_coeffs(*p), wgx_c.equilibrium_char_coeffs(*p)):
        # bound: BOUND_NEAR_B2 (measured, above)
        assert max(ref.relative_errors(np.ravel(k), r, sc)) <= BOUND_NEAR_B2
