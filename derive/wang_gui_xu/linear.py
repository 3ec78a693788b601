"""Linear stability: Hessian (26)-(31), B(z_e) (32), D(z_e) (35), characteristic polynomial (38).

D(z_e) = B(z_e) Hess F(z_e)  (Eq. 22, Beck & Hall).  Omega is kept as a free symbol (the
Appendix does the same); the equilibrium relation Omega^2 = Omega_e^2 (Eq. 17) is imposed
separately (`at_equilibrium`).

Block structure, used instead of a 12x12 determinant: with the reflection z -> -z of the
out-of-plane components (Pi_x, Pi_y, gamma_x, gamma_y, R_z, P_z) the equilibrium (21) is
invariant, so D maps the in-plane subspace (Pi_z, gamma_z, R_x, R_y, P_x, P_y) and the
out-of-plane subspace into themselves.  `block_decomposition` permutes D and *verifies*
that the coupling blocks vanish before the two 6x6 characteristic polynomials are taken.
"""
import functools

import sympy as sp

from .equilibria import equilibrium_point, first_variation, mu1, mu2, solve_classical_equilibrium
from .model import gradient, poisson_tensor
from .symbols import Ixx, Iyy, Izz, Omega, Re, eps, m, mu, s, z

# indices into z = (Pi, gamma, R, P)
IN_PLANE = (2, 5, 6, 7, 9, 10)        # Pi_z, gamma_z, R_x, R_y, P_x, P_y
OUT_OF_PLANE = (0, 1, 3, 4, 8, 11)    # Pi_x, Pi_y, gamma_x, gamma_y, R_z, P_z


@functools.lru_cache(maxsize=None)
def hessian_F():
    """Hess F(z) with the multipliers mu1, mu2 as symbols (compare Eq. 26)."""
    g = first_variation()
    return g.jacobian(list(z))


def multipliers():
    sol = solve_classical_equilibrium(0, 2)
    return {mu1: sol["mu1"], mu2: sol["mu2"]}


@functools.lru_cache(maxsize=None)
def hessian_at_equilibrium():
    """Hess F(z_e), Eq. (29), Omega free."""
    return hessian_F().xreplace(multipliers()).xreplace(equilibrium_point()).applyfunc(sp.simplify)


@functools.lru_cache(maxsize=None)
def poisson_tensor_at_equilibrium():
    """B(z_e), Eq. (32)."""
    return poisson_tensor().xreplace(equilibrium_point())


@functools.lru_cache(maxsize=None)
def system_matrix():
    """D(z_e) = B(z_e) Hess F(z_e), Eq. (22)/(35), Omega free."""
    return (poisson_tensor_at_equilibrium() * hessian_at_equilibrium()).applyfunc(sp.simplify)


@functools.lru_cache(maxsize=None)
def direct_linearisation():
    """Jacobian of the vector field B(z) grad H(z) at z_e, Omega free.

    Independent of Hess F: this is the textbook linearisation of Eq. (16).  On the
    equilibrium manifold (Omega^2 = Omega_e^2) it equals D(z_e); off it, z_e is not an
    equilibrium and the two differ (checked in tests).
    """
    from .model import equations_of_motion
    return equations_of_motion().jacobian(list(z)).xreplace(equilibrium_point())


def block_decomposition(D):
    """Return (D_in, D_out) after checking that D couples neither way between the subspaces."""
    for a in IN_PLANE:
        for b in OUT_OF_PLANE:
            if sp.simplify(D[a, b]) != 0 or sp.simplify(D[b, a]) != 0:
                raise ValueError(f"D couples z[{a}] and z[{b}]: block structure fails")
    return D.extract(list(IN_PLANE), list(IN_PLANE)), D.extract(list(OUT_OF_PLANE), list(OUT_OF_PLANE))


def _charpoly(M):
    """det(s E - M) as a Poly in s (Berkowitz, division free)."""
    return M.charpoly(s)


@functools.lru_cache(maxsize=None)
def characteristic_factors():
    """(p_in, p_out): the monic characteristic polynomials of the two 6x6 blocks, as Polys in s."""
    D_in, D_out = block_decomposition(system_matrix())
    return _charpoly(D_in), _charpoly(D_out)


@functools.lru_cache(maxsize=None)
def char_coefficients():
    """A2, A0, B4, B2, B0 of Eq. (38), normalised so the leading coefficients are
    m^2 Izz (in-plane quartic) and m Ixx Iyy (out-of-plane sextic).  Omega free.

    Checks made here (they raise if the structure of (38) fails):
      p_in = s^2 * (s^4 + a2 s^2 + a0), p_out = s^6 + b4 s^4 + b2 s^2 + b0 (only even powers).
    """
    p_in, p_out = characteristic_factors()
    c_in = [sp.factor(c) for c in p_in.all_coeffs()]    # degree 6 .. 0
    c_out = [sp.factor(c) for c in p_out.all_coeffs()]
    if c_in[0] != 1 or c_out[0] != 1:
        raise ValueError("characteristic polynomials are not monic")
    odd_or_low = [c_in[k] for k in (1, 3, 5, 6)] + [c_out[k] for k in (1, 3, 5)]
    if any(sp.simplify(c) != 0 for c in odd_or_low):
        raise ValueError(f"(38) structure fails: {odd_or_low}")
    lead_A, lead_B = m ** 2 * Izz, m * Ixx * Iyy
    return {
        "A2": sp.factor(lead_A * c_in[2]), "A0": sp.factor(lead_A * c_in[4]),
        "B4": sp.factor(lead_B * c_out[2]), "B2": sp.factor(lead_B * c_out[4]),
        "B0": sp.factor(lead_B * c_out[6]),
    }


def potential_second_derivatives(at_equilibrium=False):
    """(d2V/dgamma dR, d2V/dR^2) of the derived V: entry (i, j) = d^2V/dR_i dgamma_j and
    d^2V/dR_i dR_j (the layout of the (R, gamma) and (R, R) blocks of Eq. 26)."""
    from .model import potential
    from .symbols import R, gamma
    V = potential()
    mixed = sp.Matrix(3, 3, lambda i, j: sp.diff(V, R[i], gamma[j]))
    rr = sp.hessian(V, list(R))
    if at_equilibrium:
        pt = equilibrium_point()
        mixed, rr = mixed.subs(pt).applyfunc(sp.simplify), rr.subs(pt).applyfunc(sp.simplify)
    return mixed, rr
