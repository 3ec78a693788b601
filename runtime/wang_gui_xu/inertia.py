"""Moments of inertia from the paper's shape parameters, and input validation.

Conventions: principal moments Ixx, Iyy, Izz [kg m^2] about the body axes i, j, k of the
relative equilibrium (21) (R_e along i, P_e along j, spin along k); mass m [kg].

Eq. (42):  sigma_x = (Izz - Iyy) / Ixx,   sigma_y = (Izz - Ixx) / Iyy.

Inversion (exact).  With Ixx given, (42) is linear in (Iyy, Izz):
    Izz - Iyy = sigma_x Ixx,      Izz - sigma_y Iyy = Ixx.
Subtracting, (sigma_y - 1) Iyy = (sigma_x - 1) Ixx, hence
    Iyy = Ixx (1 - sigma_x) / (1 - sigma_y),
    Izz = Ixx + sigma_y Iyy = Ixx (1 - sigma_x sigma_y) / (1 - sigma_y).
Singular line sigma_y = 1: the system is singular (determinant 1 - sigma_y).  sigma_y = 1
means Izz = Ixx + Iyy (a lamina in the i-j plane), which by (42) forces sigma_x = 1 as
well; the point (1, 1) is then a one-parameter family (Iyy free), and the rest of the line
sigma_y = 1 (sigma_x != 1) is the limit Iyy/Ixx -> infinity.  We return NaN there.

Which part of the square [-1, 1]^2 of Eq. (44) is physical (derivation by hand)
------------------------------------------------------------------------------
Physical = all three moments positive (and finite) and the triangle inequalities
    Ixx <= Iyy + Izz,   Iyy <= Ixx + Izz,   Izz <= Ixx + Iyy.
For positive moments:
    |sigma_x| <= 1  <=>  |Izz - Iyy| <= Ixx  <=>  (Izz <= Ixx + Iyy  and  Iyy <= Ixx + Izz),
    |sigma_y| <= 1  <=>  |Izz - Ixx| <= Iyy  <=>  (Izz <= Ixx + Iyy  and  Ixx <= Iyy + Izz),
so the triangle inequalities are *equivalent* to (sigma_x, sigma_y) in [-1, 1]^2: the
square covers exactly the physical bodies ("which have covered all the possible mass
distributions", after (44)).  Conversely, from the inversion, for Ixx > 0:
  * open square (-1, 1)^2: 1 - sigma_x > 0, 1 - sigma_y > 0, 1 - sigma_x sigma_y > 0, so
    Iyy > 0 and Izz > 0 and all triangle inequalities hold strictly -> every interior point
    is a physical (non-flat) body, one-to-one up to scale;
  * edge sigma_y = -1 (sigma_x > -1):  Iyy + Izz = Ixx, a lamina in the j-k plane (physical
    limit, triangle equality);
  * edge sigma_x = -1 (sigma_y < 1):  Iyy = Ixx + Izz, a lamina in the i-k plane (same);
  * corner (-1, -1): Izz = 0, Iyy = Ixx (thin rod along k): zero moment, not physical;
  * edge sigma_x = 1 (sigma_y < 1): Iyy = 0 (rod along j), not physical;
  * edge sigma_y = 1: singular (see above); only the corner (1, 1) is realised (laminae in
    the i-j plane), non-uniquely.
So the non-physical set inside the closed square is only part of its boundary; a grid of
cell centres never touches it.  ``physical_mask`` is nevertheless applied everywhere, so
that any grid (or a range wider than (44)) is handled correctly.
"""
from __future__ import annotations

import numpy as np

from ..validation import InputError, check_finite, check_interval, check_positive, first_bad as _first_bad, plain

__all__ = [
    "inertia_from_sigmas",
    "sigmas_from_inertia",
    "physical_mask",
    "check_inertia",
]

#: Relative slack admitted in the triangle inequalities, so that flat bodies computed in
#: floating point (edges sigma = -1 of the square) are not rejected by rounding.
TRIANGLE_RTOL = 1e-12


def inertia_from_sigmas(Ixx_over_m, sigma_x, sigma_y, m=1.0, *, check_square=True):
    """Principal moments (Ixx, Iyy, Izz) [kg m^2] from Ixx/m [m^2] and the shape
    parameters of Eq. (42), inverted exactly:

        Ixx = (Ixx/m) m,
        Iyy = Ixx (1 - sigma_x) / (1 - sigma_y),
        Izz = Ixx (1 - sigma_x sigma_y) / (1 - sigma_y).

    Broadcasts over numpy arrays.  Ixx/m and m must be finite and positive, the sigmas finite
    and (``check_square``, the default) in the square [-1, 1]^2 of Eq. (44), the only place
    where they describe a body (ValueError naming the argument otherwise; with
    check_square=False a wider range is allowed and gives non-physical moments, to be masked
    with ``physical_mask``, as ``runtime.wang_gui_xu.maps`` does).  On the singular line
    sigma_y == 1 the moments Iyy and Izz are returned as NaN (see module docstring).
    """
    a = check_positive("Ixx_over_m", Ixx_over_m)
    m = check_positive("m", m)
    if check_square:
        sx = check_interval("sigma_x", sigma_x, -1.0, 1.0)
        sy = check_interval("sigma_y", sigma_y, -1.0, 1.0)
    else:
        sx = check_finite("sigma_x", sigma_x)
        sy = check_finite("sigma_y", sigma_y)
    Ixx = a * m
    den = 1.0 - sy
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(den == 0.0, np.nan, 1.0 / np.where(den == 0.0, 1.0, den))
        Iyy = Ixx * (1.0 - sx) * ratio
        Izz = Ixx * (1.0 - sx * sy) * ratio
    Ixx, Iyy, Izz = np.broadcast_arrays(Ixx, Iyy, Izz)
    return Ixx.copy(), Iyy.copy(), Izz.copy()


def sigmas_from_inertia(Ixx, Iyy, Izz):
    """Eq. (42): (sigma_x, sigma_y) = ((Izz - Iyy)/Ixx, (Izz - Ixx)/Iyy), dimensionless; the
    moments must be finite and positive (ValueError naming the moment otherwise)."""
    Ixx = check_positive("Ixx", Ixx)
    Iyy = check_positive("Iyy", Iyy)
    Izz = check_finite("Izz", Izz)
    return (Izz - Iyy) / Ixx, (Izz - Ixx) / Iyy


def physical_mask(Ixx, Iyy, Izz, rtol=TRIANGLE_RTOL):
    """Boolean array: True where (Ixx, Iyy, Izz) [kg m^2] can be the principal moments of a
    rigid body: all finite, all > 0, and the triangle inequalities
    Ixx <= Iyy + Izz, Iyy <= Ixx + Izz, Izz <= Ixx + Iyy hold (with relative slack
    ``rtol`` on the right-hand side, default 1e-12, to admit flat bodies).  NaN -> False.
    """
    Ixx, Iyy, Izz = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (Ixx, Iyy, Izz)))
    with np.errstate(invalid="ignore", over="ignore"):
        ok = np.isfinite(Ixx) & np.isfinite(Iyy) & np.isfinite(Izz)
        ok &= (Ixx > 0) & (Iyy > 0) & (Izz > 0)
        k = 1.0 + rtol
        ok &= Ixx <= (Iyy + Izz) * k
        ok &= Iyy <= (Ixx + Izz) * k
        ok &= Izz <= (Ixx + Iyy) * k
    return ok


def check_inertia(Ixx, Iyy, Izz, rtol=TRIANGLE_RTOL):
    """Validate principal moments [kg m^2]: finite, strictly positive, and satisfying the
    three triangle inequalities (relative slack ``rtol``).  Raises ValueError naming the
    offending moment / inequality and the values; returns the broadcast float arrays."""
    Ixx = check_positive("Ixx", Ixx)
    Iyy = check_positive("Iyy", Iyy)
    Izz = check_positive("Izz", Izz)
    Ixx, Iyy, Izz = np.broadcast_arrays(Ixx, Iyy, Izz)
    k = 1.0 + rtol
    for a, b, c, (na, nb, nc) in (
        (Ixx, Iyy, Izz, ("Ixx", "Iyy", "Izz")),
        (Iyy, Ixx, Izz, ("Iyy", "Ixx", "Izz")),
        (Izz, Ixx, Iyy, ("Izz", "Ixx", "Iyy")),
    ):
        bad = ~(a <= (b + c) * k)
        if bad.any():
            where, va = _first_bad(a, bad)
            _, vb = _first_bad(b, bad)
            _, vc = _first_bad(c, bad)
            raise InputError(
                f"triangle inequality {na} <= {nb} + {nc} violated{(' at ' + where) if where else ''}: "
                f"{na} = {plain(va)} > {nb} + {nc} = {plain(vb)} + {plain(vc)} = {plain(vb + vc)}"
            )
    return Ixx, Iyy, Izz
