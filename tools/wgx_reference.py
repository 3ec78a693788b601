"""High-precision reference for the WGX kernels: the *derived* expressions at 50 digits.

The reference evaluates the Omega-free derived coefficients (derive.wang_gui_xu.linear) with
Omega = sqrt(Omega_e^2) from the derived (17), all in mpmath at 50 significant digits, at the
exact double inputs given.  It shares no code path with the generated kernels (which use the
nondimensional factored form, derive.wang_gui_xu.kernels).
"""
import functools

import mpmath
import numpy as np
import sympy as sp

from derive.wang_gui_xu import equilibria, linear
from derive.wang_gui_xu.symbols import PARAMS_EQUILIBRIUM, PARAMS_FREE_OMEGA, Omega

from runtime.wang_gui_xu import constants
from runtime.wang_gui_xu.inertia import inertia_from_sigmas
from runtime.wang_gui_xu.orbit import solve_Re

DPS = 50
NAMES = ("A2", "A0", "B4", "B2", "B0")


@functools.lru_cache(maxsize=None)
def _lambdas():
    c = linear.char_coefficients()
    coeffs = sp.lambdify(PARAMS_FREE_OMEGA, [c[k] for k in NAMES], modules="mpmath")
    w2 = sp.lambdify(PARAMS_EQUILIBRIUM, equilibria.omega_e_squared(), modules="mpmath")
    return coeffs, w2


def reference_coeffs(mu, Re, eps, m, Ixx, Iyy, Izz):
    """(A2, A0, B4, B2, B0) at the equilibrium, as mpf (50 digits)."""
    coeffs, w2 = _lambdas()
    with mpmath.workdps(DPS):
        args = [mpmath.mpf(float(v)) for v in (mu, Re, eps, m, Ixx, Iyy, Izz)]
        Om = mpmath.sqrt(w2(*args))
        return coeffs(args[0], Om, *args[1:])


def reference_stable(mu, Re, eps, m, Ixx, Iyy, Izz):
    """Criterion (39)-(40) evaluated on the 50-digit reference coefficients; None on the
    boundary (a coefficient is zero to the reference's resolution, see ZERO_FLOOR)."""
    A2, A0, B4, B2, B0 = reference_coeffs(mu, Re, eps, m, Ixx, Iyy, Izz)
    scales = natural_scales(mu, Re, eps, m, Ixx, Iyy, Izz)
    if any(abs(c) < ZERO_FLOOR * sc for c, sc in zip((A2, A0, B4, B2, B0), scales)):
        return None
    with mpmath.workdps(DPS):
        la, lb = mpmath.mpf(m) ** 2 * Izz, mpmath.mpf(m) * Ixx * Iyy
        a, b = A2 / la, A0 / la
        p, q, r = B4 / lb, B2 / lb, B0 / lb
        dq = a * a - 4 * b
        dc = p * p * q * q - 4 * q ** 3 - 4 * p ** 3 * r - 27 * r * r + 18 * p * q * r
        return bool(dq >= 0 and a > 0 and b > 0 and dc >= 0 and p > 0 and q > 0 and r > 0)


def case_points(J2, Ixx_over_m, n, m=1.0):
    """Cell-centre grid of the sigma square for one figure case; arrays mu, Re, eps, m, I's."""
    c = (np.arange(n) + 0.5) / n * 2 - 1
    sx, sy = np.meshgrid(c, c, indexing="ij")
    Ixx, Iyy, Izz = inertia_from_sigmas(Ixx_over_m, sx.ravel(), sy.ravel(), m=m)
    eps = constants.eps_of_J2(J2)
    mu = constants.GM1
    Re = solve_Re(mu, constants.OMEGA_E, eps, m, Ixx, Iyy, Izz)
    N = Ixx.size
    full = lambda v: np.full(N, float(v))
    return full(mu), np.asarray(Re, float), full(eps), full(m), Ixx, Iyy, Izz


def natural_scales(mu, Re, eps, m, Ixx, Iyy, Izz):
    """Size of each coefficient's terms: lead * n2^k with n2 = mu/Re^3 (see nondimensional.py)."""
    n2 = float(mu) / float(Re) ** 3
    la, lb = float(m) ** 2 * float(Izz), float(m) * float(Ixx) * float(Iyy)
    return (la * n2, la * n2 ** 2, lb * n2, lb * n2 ** 2, lb * n2 ** 3)


ZERO_FLOOR = 1e-25   # reference values below 1e-25 * natural scale count as zero: the 50-digit
                     # reference evaluates the Appendix form, which cancels by up to ~1e-14
                     # (I/(m Re^2) ~ 1e-10, squared terms), so it resolves ~1e-35 of the scale


def relative_errors(values, refs, scales):
    """|v - r| / max(|r|, ZERO_FLOOR * scale) per coefficient."""
    out = []
    for v, r, sc in zip(values, refs, scales):
        r = mpmath.mpf(r)
        den = max(abs(r), mpmath.mpf(ZERO_FLOOR * sc))
        out.append(float(abs(mpmath.mpf(float(v)) - r) / den))
    return out
