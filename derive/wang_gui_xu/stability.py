"""Linear-stability criterion (39)-(40) and the classical region (45), derived.

Criterion: the eigenvalues of D(z_e) are s = +-sqrt(x) with x the roots of the quadratic
(in-plane) and cubic (out-of-plane) factors of (38) in x = s^2.  Linear stability needs all
s on the imaginary axis (Property 1), i.e. all x real and negative.  For a real monic
polynomial of degree <= 3 this holds iff its discriminant is >= 0 (all roots real) and all
coefficients are > 0 (Descartes / Vieta: real roots all negative iff the coefficients have no
sign change).  On the boundary: a double root (discriminant = 0) counts as stable, a root x = 0
(constant coefficient = 0) does not.  From degree 4 on, a discriminant >= 0 no longer means real
roots (two complex pairs: (x^2 + 2x + 2)(x^2 + 2x + 5) has positive coefficients and
discriminant), so the functions below refuse degrees other than 1, 2, 3.

Classical region: the small-body, J2 = 0 limit of (38).  With i = I/(m Re^2) -> 0 the quartic
and sextic factor into the Keplerian orbital factors (x + n^2) and the attitude factors of a
rigid body on a circular orbit (pitch; roll-yaw), from which the conditions follow with the
same criterion.  Nothing from (45) is used.
"""
import sympy as sp

from .symbols import Ixx, Iyy, Izz

x = sp.Symbol("x")      # x = s^2 / n^2 where used nondimensionally


#: the degrees k for which the conditions below decide "all roots real and negative"
DEGREES = (1, 2, 3)


def _check_degree(k):
    if k not in DEGREES:
        raise ValueError(f"discriminant >= 0 and positive coefficients decide real negative roots for "
                         f"degree 1, 2 or 3 only, got degree {k}")


def real_negative_roots_conditions(coeffs):
    """Conditions for all roots of the monic x^k + c_{k-1} x^{k-1} + ... + c_0 (k = 1, 2, 3) to be
    real and negative: [discriminant >= 0, c_{k-1} > 0, ..., c_0 > 0]."""
    _check_degree(len(coeffs))
    generic = sp.symbols(f"c0:{len(coeffs)}")      # discriminant of the generic polynomial,
    disc = sp.discriminant(sp.Poly([1, *generic], x), x)   # then substituted (fast, no expansion)
    disc = disc.xreplace(dict(zip(generic, coeffs)))
    return [sp.Ge(disc, 0)] + [sp.Gt(c, 0) for c in coeffs]


def real_negative_roots_conditions_scaled(leading, coeffs):
    """The same conditions for  leading x^k + c_{k-1} x^{k-1} + ... + c_0  with leading > 0
    (the caller's assumption): [disc >= 0, c_{k-1} > 0, ..., c_0 > 0].  The discriminant of
    the non-monic polynomial is leading^(2k-2) times that of the monic one, so every sign is
    unchanged, and no division is needed (fewer operations, no rounding of quotients)."""
    _check_degree(len(coeffs))
    generic = sp.symbols(f"c0:{len(coeffs) + 1}")
    disc = sp.discriminant(sp.Poly(list(generic), x), x)
    disc = disc.xreplace(dict(zip(generic, [leading, *coeffs])))
    return [sp.Ge(disc, 0)] + [sp.Gt(c, 0) for c in coeffs]


def sigmas(Ixx=Ixx, Iyy=Iyy, Izz=Izz):
    """sigma_x = (Izz - Iyy)/Ixx, sigma_y = (Izz - Ixx)/Iyy as defined in Eq. (42)."""
    return (Izz - Iyy) / Ixx, (Izz - Ixx) / Iyy
