"""Independent checks of the WGX derivation and kernels (issue #2, section 5)."""
import mpmath
import numpy as np
import pytest
import sympy as sp

from derive.wang_gui_xu import equilibria, linear, model
from derive.wang_gui_xu.symbols import PARAMS_FREE_OMEGA, Omega, z
from runtime.wang_gui_xu import constants
from runtime.wang_gui_xu.inertia import inertia_from_sigmas
from runtime.wang_gui_xu.maps import stability_map
from runtime.wang_gui_xu.orbit import solve_Re


# ---- structure of the derivation ------------------------------------------------------------

def test_poisson_tensor_is_antisymmetric_satisfies_jacobi_and_has_the_casimirs():
    B = model.poisson_tensor()
    assert B + B.T == sp.zeros(12, 12)
    # Jacobi: sum_l (B_il d_l B_jk + B_jl d_l B_ki + B_kl d_l B_ij) = 0 for all i, j, k
    dB = [B.diff(v) for v in z]
    for i in range(12):
        for j in range(12):
            for k in range(12):
                J = sum(B[i, l] * dB[l][j, k] + B[j, l] * dB[l][k, i] + B[k, l] * dB[l][i, j] for l in range(12))
                assert sp.expand(J) == 0
    for C in model.casimirs():
        assert (B * model.gradient(C)).applyfunc(sp.expand) == sp.zeros(12, 1)


def test_eom_from_poisson_structure_equals_newton_euler():
    d = (model.equations_of_motion() - model.newton_euler_rhs()).applyfunc(sp.simplify)
    assert d == sp.zeros(12, 1)


def test_direct_linearisation_equals_D_on_the_equilibrium_manifold_only():
    J, D = linear.direct_linearisation(), linear.system_matrix()
    on = {Omega: sp.sqrt(equilibria.omega_e_squared())}
    assert (J - D).subs(on).applyfunc(sp.simplify) == sp.zeros(12, 12)
    assert (J - D).applyfunc(sp.simplify) != sp.zeros(12, 12)   # off it, z_e is no equilibrium


def test_full_12x12_determinant_equals_printed_structure_38_numerically():
    """det(sI - D) at random numbers (mpmath LU, no block structure) vs s^2 (quartic)(sextic)."""
    c = linear.char_coefficients()
    f_D = sp.lambdify(PARAMS_FREE_OMEGA, linear.system_matrix(), modules="mpmath")
    f_c = sp.lambdify(PARAMS_FREE_OMEGA, [c[k] for k in ("A2", "A0", "B4", "B2", "B0")], modules="mpmath")
    rng = np.random.default_rng(1)
    with mpmath.workdps(40):
        for _ in range(5):
            p = [mpmath.mpf(float(v)) for v in rng.uniform(0.5, 2, 8)]
            s = mpmath.mpf(float(rng.uniform(0.3, 1.5)))
            mu, Om, Re, eps, m, Ixx, Iyy, Izz = p
            A2, A0, B4, B2, B0 = f_c(*p)
            det = mpmath.det(s * mpmath.eye(12) - mpmath.matrix(f_D(*p).tolist()))
            lead = m ** 2 * Izz * m * Ixx * Iyy
            printed = s ** 2 * (m ** 2 * Izz * s ** 4 + A2 * s ** 2 + A0) * (m * Ixx * Iyy * s ** 6 + B4 * s ** 4 + B2 * s ** 2 + B0)
            # measured 1.7e-38 relative at 40 digits
            assert abs(det * lead - printed) <= mpmath.mpf(10) ** -37 * abs(printed)


# ---- (a) eigenvalues of the direct linearisation vs roots of the generated polynomial -------

def _eq_points(k=12, seed=3):
    rng = np.random.default_rng(seed)
    pts = []
    for fig in sorted(constants.FIGURES)[:k]:
        J2, a = constants.FIGURES[fig]
        sx, sy = rng.uniform(-0.95, 0.95, 2)
        Ixx, Iyy, Izz = (float(v) for v in inertia_from_sigmas(a, sx, sy))
        eps = constants.eps_of_J2(J2)
        Re = float(solve_Re(constants.GM1, constants.OMEGA_E, eps, 1.0, Ixx, Iyy, Izz))
        pts.append((constants.GM1, Re, eps, 1.0, Ixx, Iyy, Izz))
    return pts


#: |x_eig - x_root| / n^2 for the roots of the generated double-precision coefficients by
#: numpy.roots (LAPACK eigenvalues of the companion matrix, OpenBLAS), against 40-digit
#: eigenvalues; a double root would degrade to ~sqrt(eps), none occurs here
# bound: measured 6e-15 (AVX-512), 4.5e-15 (AVX2), 4.5e-15 (noAVX2) x 4
BOUND_ROOTS = 2.4e-14


def test_eigenvalues_of_linearised_eom_are_roots_of_generated_polynomial(wgx_py):
    f_J = sp.lambdify(PARAMS_FREE_OMEGA, linear.direct_linearisation(), modules="mpmath")
    w2 = sp.lambdify(PARAMS_FREE_OMEGA[:1] + PARAMS_FREE_OMEGA[2:], equilibria.omega_e_squared(), modules="mpmath")
    worst = []
    for p in _eq_points():
        mu, Re, eps, m, Ixx, Iyy, Izz = p
        with mpmath.workdps(40):
            mp = [mpmath.mpf(v) for v in p]
            Om = mpmath.sqrt(w2(*mp))
            ev = mpmath.eig(mpmath.matrix(f_J(mp[0], Om, *mp[1:]).tolist()), left=False, right=False)
            x_eig = [complex(e ** 2) for e in ev]
        A2, A0, B4, B2, B0 = (float(v) for v in wgx_py.equilibrium_char_coeffs(*p))
        roots = list(np.roots([m * m * Izz, A2, A0])) + list(np.roots([m * Ixx * Iyy, B4, B2, B0]))
        # the 12 eigenvalues are 0, 0 (Casimirs) and +-sqrt(x) for the 5 roots x: each x twice
        expected = [0j, 0j] + [complex(r) for r in roots] * 2
        scale = float(mu / Re ** 3)
        for xe in x_eig:                       # greedy nearest matching of the multisets
            k = min(range(len(expected)), key=lambda i: abs(expected[i] - xe))
            worst.append(abs(expected[k] - xe) / scale)
            expected.pop(k)
        assert not expected
    assert len(worst) == 12 * 12
    print(f"eigenvalues vs generated polynomial roots: max |x_eig - x_root| / n^2 = {max(worst):.1e}")
    assert max(worst) <= BOUND_ROOTS


# ---- (b) small body, J2 = 0: the map is the classical region except on a thin band -----------

#: band half-width in sigma around the classical boundary; measured: all 12 differing points lie
#: on the boundary itself (the diagonal sigma_x = sigma_y, distance 0; AVX-512, AVX2, noAVX2)
# bound: model: a step of BAND moves a point with |sigma| < 1 across a boundary it lies on if it
# exceeds the rounding of sigma + BAND (half an ulp, <= 2^-54); 1e-15 = 18 of those.  The cell
# centre nearest to another piece of the boundary is 1.6e-7 from the curve of (45) (5e-3 from the
# axes), so no point off the diagonal is admitted
BAND = 1e-15


def test_small_body_J2_zero_map_is_classical_region_up_to_thin_band():
    smap = stability_map(0.0, 5e3, n=200, backend="c")
    differ = np.argwhere(smap.stable != smap.classical)
    from runtime.wang_gui_xu.ckernels import load_python
    cl = load_python().classical_stable
    for i, j in differ:
        sx, sy = smap.sigma_x[i, j], smap.sigma_y[i, j]
        near = {bool(cl(sx + dx, sy + dy)) for dx in (-BAND, 0, BAND) for dy in (-BAND, 0, BAND)}
        assert len(near) == 2, f"disagreement at ({sx}, {sy}) is not within {BAND} of the boundary"
    # bound: measured 12 of 40000 (AVX-512, AVX2, noAVX2) x 4 (the marginal diagonal Ixx = Iyy,
    # where the verdict is decided by rounding)
    assert len(differ) <= 48
