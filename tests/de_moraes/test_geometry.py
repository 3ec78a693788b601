"""Geometry and the potential: the Euler -> Andoyer map is canonical, (A.7) is the kinetic
energy of the Euler form, and the MacCullagh potential (A.1) is the second-order expansion of a
real body's potential (point masses, exact 1/|r - rho| sums).

Expected values: the canonical structure J6 (exact), Euler's T_r of the same motion, and the
exact point-mass potential (the error of (A.1) must fall as (size/r)^2 relative)."""
import random

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from derive.de_moraes import hamiltonian as HM, potential
from derive.de_moraes.symbols import A, B, C, L1, L2, L3, M, l1, l2, l3, mu, r


@pytest.fixture(scope="module")
def jacobian():
    Jm, J6 = HM.euler_andoyer_jacobian()
    f = sp.lambdify([l1, l2, l3, L1, L2, L3], Jm, modules="mpmath")
    return f, np.array(J6.tolist(), dtype=float)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_euler_to_andoyer_is_canonical(jacobian, seed):
    """M^T J6 M = J6 (coordinates first, then momenta) at random regular points, 30 digits."""
    f, J6 = jacobian
    rng = random.Random(seed)
    with mp.workdps(30):
        L2v = mp.mpf(rng.uniform(0.5, 2.0))
        pt = [rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3),
              L2v * rng.uniform(-0.9, 0.9), L2v, L2v * rng.uniform(-0.9, 0.9)]
        Mx = mp.matrix(f(*[mp.mpf(x) for x in pt]))
        Jx = mp.matrix(J6.tolist())
        D = Mx.T * Jx * Mx - Jx
        assert max(abs(D[i, j]) for i in range(6) for j in range(6)) < 3 * mp.mpf(10) ** -30   # measured 5.9e-31


def test_the_map_is_not_canonical_with_a_sign_flip(jacobian):
    """The check can fail: with L3 -> -L3 (a wrong projection) the structure is not preserved."""
    Jm, J6 = HM.euler_andoyer_jacobian()
    flipped = Jm.subs(L3, -L3) * sp.diag(1, 1, 1, 1, 1, -1)
    g = sp.lambdify([l1, l2, l3, L1, L2, L3], flipped, modules="mpmath")
    with mp.workdps(30):
        Mx = mp.matrix(g(0.3, 1.1, -0.7, 0.2, 1.0, 0.4))
        Jx = mp.matrix(np.array(J6.tolist(), dtype=float).tolist())
        D = Mx.T * Jx * Mx - Jx
        assert max(abs(D[i, j]) for i in range(6) for j in range(6)) > 1   # measured 2.0


def test_A7_is_the_kinetic_energy_of_the_andoyer_state():
    """T_r (A.7), as derived (HM.rotational_kinetic_energy), equals sum l_k^2 / (2 I_k) with the
    body components of the angular momentum in Andoyer variables as published -- Deprit (1967),
    Am. J. Phys. 35, 424; Deprit & Elipe (1993), J. Astronaut. Sci. 41, 603, Eq. (2):
        l = (sqrt(L2^2 - L1^2) sin l1, sqrt(L2^2 - L1^2) cos l1, L1)
    -- typed here, not taken from derive/ (HM.body_angular_momentum is what is being checked).
    exact: a symbolic identity (SymPy, rational arithmetic)."""
    s = sp.sqrt(L2 ** 2 - L1 ** 2)
    published = (s * sp.sin(l1)) ** 2 / (2 * A) + (s * sp.cos(l1)) ** 2 / (2 * B) + L1 ** 2 / (2 * C)
    T = HM.rotational_kinetic_energy()
    assert sp.simplify(sp.expand_trig(T - published)) == 0
    # the check can fail: the other published convention's order of sin/cos (l1 -> pi/2 - l1)
    swapped = published.subs(l1, sp.pi / 2 - l1)
    assert sp.simplify(sp.expand_trig(T - swapped)) != 0


def test_maccullagh_is_the_second_order_potential_of_a_real_body():
    """A body of 6 point masses (centre of mass at the origin, principal axes = body axes by
    symmetry): the exact potential -mu sum m_k/|r - rho_k| against (A.1); the relative error of
    the part beyond -mu M/r falls as (size/r)^2 (the next even term is of degree 4)."""
    masses = [1.0, 1.0, 2.0, 2.0, 0.7, 0.7]
    pos = [(1.0, 0, 0), (-1.0, 0, 0), (0, 0.6, 0), (0, -0.6, 0), (0, 0, 1.4), (0, 0, -1.4)]
    Mv = sum(masses)
    Av = sum(m * (y * y + z * z) for m, (x, y, z) in zip(masses, pos))
    Bv = sum(m * (x * x + z * z) for m, (x, y, z) in zip(masses, pos))
    Cv = sum(m * (x * x + y * y) for m, (x, y, z) in zip(masses, pos))
    d = np.array([0.3, -0.5, 0.81])
    d = d / np.linalg.norm(d)                      # unit vector to the attracting point, body frame
    U = potential.potential_energy(tuple(sp.Float(x) for x in d))
    f = sp.lambdify([mu, M, A, B, C, r], U)
    errs = []
    for R in (20.0, 40.0, 80.0):
        with mp.workdps(40):
            exact = -sum(mp.mpf(m) / mp.norm(mp.matrix(list(R * d)) - mp.matrix(list(p))) for m, p in zip(masses, pos))
        approx = f(1.0, Mv, Av, Bv, Cv, R)
        gg = float(exact) + Mv / R                 # beyond the point-mass term
        errs.append(abs((approx + Mv / R) - gg) / abs(gg))
    orders = [np.log(errs[j] / errs[j + 1]) / np.log(2) for j in range(2)]
    # bound: decision midpoint between the order 2 of the right second-order potential and the 1
    # below it (measured within 0.03); the errors (>= 1e-4) are far above rounding (~1e-11)
    assert all(abs(o - 2) < 0.5 for o in orders), (errs, orders)
