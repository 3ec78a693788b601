"""Symbols of Barkin & Elipe (1994) and the conventions used in this package.

Angles.  psi = nu - theta: angle from the radius vector rho (primary O_0 -> satellite O) to the
body axis O-xi, counter-clockwise in the orbital plane (Section 2).  The primary seen from the
satellite has latitude phi = 0 and longitude lambda = pi - psi in the body frame.

Legendre functions.  P_n^m(x) = (1 - x^2)^(m/2) d^m P_n/dx^m, WITHOUT the Condon-Shortley
phase (-1)^m: this is the convention of the explicit formula printed after W,
P_n^{n-2k}(0) = (-1)^k (2n-2k)! / (2^n k! (n-k)!).  The Poinsot constants computed from the
integrals of Section 2 with these functions are called C^K, S^K here ("Kaula" constants).

The paper's own coefficients.  Eq. (2), the Hamiltonians (5), (9), the equations (6), (10),
(14), the functions f, g, h of (15), E_3..E_6, D_3 and the tables are all written in the
coefficients C_{n,k} = (-1)^k C^K_{n,k}, S_{n,k} = (-1)^k S^K_{n,k} (equivalently: Legendre
functions WITH the Condon-Shortley phase in the Poinsot integrals).  This package and its
generated kernels use these paper coefficients C(n, k), S(n, k) everywhere (the issue fixes
the interface to them); harmonics.py derives the relation.  See comparisons.py for the
printed forms (W, P_{n,k}, Eq. 22) that use the other sign.

Masses.  m0 primary, m satellite, mu = m0 m/(m0 + m) the REDUCED MASS (not a gravitational
parameter), G the constant of gravitation, I the (single) moment of inertia, R the mean radius
of the satellite, a the radius of the unperturbed circular orbit, n^2 = G (m0 + m)/a^3.
"""
import sympy as sp

psi, rho, lam, phi = sp.symbols("psi rho lambda phi", real=True)
G, m0, m, mu, I, R, a, n = sp.symbols("G m0 m mu I R a n", positive=True)
P_rho, P_psi, P_omega = sp.symbols("P_rho P_psi P_omega", real=True)

# nondimensional variables of (15)
p, r = sp.symbols("p r", positive=True)
eps, beta, c = sp.symbols("eps beta c", positive=True)


def C(nn, k):
    """Paper coefficient C_{n,k} (the convention of Eq. 2)."""
    return sp.Symbol(f"C_{nn}_{k}", real=True)


def S(nn, k):
    """Paper coefficient S_{n,k} (the convention of Eq. 2)."""
    return sp.Symbol(f"S_{nn}_{k}", real=True)


def coefficient_symbols(n_min, n_max, include_zero_order=True):
    """All C(n,k), S(n,k) that occur in the planar force function for n_min <= n <= n_max:
    k = n - 2j (the others multiply P_n^k(0) = 0); S(n, 0) never occurs."""
    out = []
    for nn in range(n_min, n_max + 1):
        for k in range(nn, -1, -2):
            if k == 0 and not include_zero_order:
                continue
            out.append(C(nn, k))
            if k > 0:
                out.append(S(nn, k))
    return out


# the eps-series (16) and the paper's harmonic functions of Section 5
p0, r0, psi0 = sp.symbols("p0 r0 psi0", real=True)


def psi_k(k):
    return sp.Symbol(f"psi{k}", real=True)


def p_k(k):
    return sp.Symbol(f"p{k}", real=True)


def r_k(k):
    return sp.Symbol(f"r{k}", real=True)


def E(nn, j=0):
    """The paper's E_n(psi_0) (Section 5) and its j-th derivative d^j E_n / d psi_0^j."""
    return sp.Symbol(f"E{nn}" + (f"_d{j}" if j else ""), real=True)


def D(nn, j=0):
    """The paper's D_n(psi_0) and its derivatives."""
    return sp.Symbol(f"D{nn}" + (f"_d{j}" if j else ""), real=True)
