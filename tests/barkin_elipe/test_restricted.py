"""Restricted problem: the stability verdicts confirmed by integrating the equations of motion.

Nondimensional form of (6)/(10): time tau = n t, P_psi = I n (1 + q); then
  dpsi/dtau = q,   dq/dtau = kappa E_k(psi),   kappa = NORMALISATION_k / (I n^2) > 0,
with E_k the generated existence function (restricted3/restricted4: dU/dpsi divided by a
positive constant).  A stationary solution is Lyapunov stable for the Hessian test (7) when
-dE/dpsi > 0; a perturbation of 1e-4 then stays O(1e-4), otherwise it grows to O(1).
"""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

U = 2.0 ** -53   # unit roundoff of IEEE double
#: Scale of the nondimensional time (dq/dtau = KAPPA E_k); any KAPPA > 0 gives the same verdict.
# bound: not a tolerance, a time scale: with |dE/dpsi| = 56..84 at the equilibria tested the
# linear frequency (or growth rate) sqrt(KAPPA |dE/dpsi|) is 1.7..2.0, so t_end = 400 holds
# > 100 periods, or the ~5 time units an unstable orbit needs from PERT to O(1)
KAPPA = 0.05
#: Initial offset from the equilibrium (zero initial velocity).
# bound: not a tolerance, the initial condition: in the linear regime (PERT |E''/E'| <= 1e-5 at
# the centers here) and far above the integrator's atol 1e-13
PERT = 1e-4
#: A stable (center) orbit keeps the amplitude PERT; an unstable one follows the separatrix.
# bound: decision midpoint (geometric) between PERT and 1.05 rad, the smallest separatrix
# excursion of the unstable cases here (the turning points of the saddle's energy level of
# V = -KAPPA int E dpsi: 3.14, 1.05, 6.28 (a rotation: the next saddle is psi_eq + 2 pi) and
# 2.21 rad): sqrt(1e-4 * 1.05) = 1.0e-2
EXC_THRESHOLD = 1e-2


def max_excursion(E, psi_eq, t_end=400.0):
    def rhs(t, y):
        return [y[1], KAPPA * float(E(y[0]))]
    sol = solve_ivp(rhs, (0, t_end), [psi_eq + PERT, 0.0], rtol=1e-10, atol=1e-13, max_step=1.0)
    assert sol.success and sol.t[-1] == t_end
    return float(np.max(np.abs(sol.y[0] - psi_eq)))


def check_verdict(exc, stable):
    """The integration's verdict is ``stable``: EXC_THRESHOLD decides; a stable orbit keeps the
    amplitude PERT."""
    assert (exc < EXC_THRESHOLD) == stable, exc
    if stable:
        # bound: model, energy conservation: the turning points of a center's level
        # V(psi_eq + PERT) are within PERT^2 |E''/E'| / 3 <= 3e-10 of +-PERT (|E''/E'| <= 0.08
        # here), the integrator (rtol 1e-10, atol 1e-13) adds <= 1e-9 over t_end: 1.001 PERT
        # leaves 1e-7 (measured exc/PERT = 1 to 6 digits)
        assert exc <= 1.001 * PERT, exc


def _E4(be, C42, S42, C44, S44):
    return lambda x: be.restricted4(x, C42, S42, C44, S44)[0]


@pytest.mark.parametrize("cc,derived_stable", [(0.5, True), (3.0, False)])
def test_table_41_row_psi0_with_positive_C44(be_py, cc, derived_stable):
    """psi = 0, ss = 1 (exists), C44 = 1 > 0: derived stable iff cc < 2 (Section 4.2), while
    Table 4.1 prints 'cc > 2'.  The integration sides with the derivation."""
    C44, S44 = 1.0, 0.01
    C42, S42 = 28 * cc * C44, 28 * 1.0 * S44
    E = _E4(be_py, C42, S42, C44, S44)
    # exact: psi = 0 is stationary: sin 0 = 0.0, cos 0 = 1.0, so E4(0) = S42 - 28.0*S44 with
    # S42 = 28 * 1.0 * S44 the same product (28 * 1.0 = 28.0 exactly)
    assert float(E(0.0)) == 0.0
    margin = float(be_py.restricted4(0.0, C42, S42, C44, S44)[1])
    assert (margin > 0) == derived_stable
    check_verdict(max_excursion(E, 0.0), derived_stable)


@pytest.mark.parametrize("cc,table_stable", [(3.0, True), (0.5, False)])
def test_table_41_row_psi0_with_negative_C44(be_py, cc, table_stable):
    """With C44 < 0 the printed table ('cc > 2' stable) is what the integration shows."""
    C44, S44 = -1.0, 0.01
    C42, S42 = 28 * cc * C44, 28 * 1.0 * S44
    E = _E4(be_py, C42, S42, C44, S44)
    check_verdict(max_excursion(E, 0.0), table_stable)


@pytest.mark.parametrize("c,stable", [(1.0, True), (5.0, False)])
def test_table_31_row_psi0(be_py, c, stable):
    """Table 3.1, psi = 0 (s = 1), C33 = 1 > 0: stable iff c < 3 (printed and derived agree)."""
    C33, S33 = 1.0, 0.02
    C31, S31 = 30 * c * C33, 30 * S33
    E = lambda x: be_py.restricted3(x, C31, S31, C33, S33)[0]
    assert float(E(0.0)) == 0.0     # exact: E3(0) = S31 - 30.0*S33, S31 = 30 * S33 the same product
    check_verdict(max_excursion(E, 0.0), stable)


def test_section_42_inner_solutions_unstable(be_py):
    """cos 2psi = cc/2 (|cc| < 2): never stable (Section 4.2), margin < 0 and the orbit leaves."""
    cc, C44 = 1.2, 1.0
    psi_eq = 0.5 * np.arccos(cc / 2)
    E = _E4(be_py, 28 * cc * C44, 0.0, C44, 0.0)
    C42 = 28 * cc * C44
    slope = 2 * C42 * math.cos(2 * psi_eq) - 112 * C44 * math.cos(4 * psi_eq)   # dE4/dpsi, typed here
    # bound: model, first-order root perturbation: psi_eq is off the true root of E4 (with the
    # double C42) by <= 2u psi_eq (arccos: 1 ulp) + u x/(2 sqrt(1 - x^2)) (C42 rounded, x = cc/2);
    # the evaluation of E4 adds <= 7u (|C42| + 28 C44) (eval_error of test_figures, 2 psi and
    # 4 psi exact); measured 3.6e-15 (AVX-512 machine, AVX2, noAVX2), 0.06 of the bound
    x = cc / 2
    tol = abs(slope) * U * (2 * psi_eq + x / (2 * math.sqrt(1 - x * x))) + 7 * U * (abs(C42) + 28 * C44)
    assert abs(float(E(psi_eq))) <= tol
    assert float(be_py.restricted4(psi_eq, C42, 0.0, C44, 0.0)[1]) < 0   # bound: closed form, a sign
    check_verdict(max_excursion(E, psi_eq), False)


@pytest.mark.parametrize("k", [3, 4])
def test_margin_is_the_hessian_condition_of_eq7(k):
    """The kernels' stability margin -dE_k/dpsi is exactly the third condition of (7),
    H_PP H_psipsi - H_Ppsi^2, divided by the positive factor NORMALISATION_k / I."""
    import sympy as sp
    from derive.barkin_elipe import restricted as RS
    assert sp.expand(RS.hessian_margin_relation(k) - RS.existence_stability(k)[1]) == 0
