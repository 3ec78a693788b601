"""Case-study parameters of Wang, Gui & Xu (section "Case Studies") and the figure numbering.

Provenance: /work/shared/seeds/wang_gui_xu_j2.txt, section "Case Studies", Eqs. (41)-(44),
and section "Some Discussions on the Linear Stability", items (a)-(c).

Units: SI throughout (m, kg, s).  eps = J2 * a_E**2 [m^2] is the paper's epsilon.

Figure numbering (Figures 3-17, one per (J2, Ixx/m) case)
--------------------------------------------------------
The figures themselves are not in the text; the numbering is reconstructed from the text:

* "The points ... are plotted on the sigma_y - sigma_x plane in the 15 cases of different
  values of I_xx/m and J_2 in Figures (3)-(17) respectively."  -> 15 = 5 (J2) x 3 (Ixx/m).
* (b): "When the characteristic dimension of the rigid body is large enough, such as
  I_xx/m = 5e11, ... as shown by Figures (5), (8), (11) and (14)."  -> the 5e11 cases are
  every third figure starting at 5, so Ixx/m is the inner (fastest) index in the order of
  (43): 5e3, 5e7, 5e11.  (Ixx/m outer would put the 5e11 cases at 13-17.)
* The same sentence opens with "For a given value of the zonal harmonic J_2 (except
  J_2 = -0.2)": four 5e11 figures are listed, not five, and the missing one is Figure 17,
  so J2 = -0.2 is the *last* J2 block (Figures 15-17).
* (b): "In the case of J_2 = -0.18, also the ... analogue of the DeBra-Delp region, is
  reduced by the large characteristic dimension of the rigid body, as shown by Figure (14)."
  -> Figure 14 is (J2 = -0.18, Ixx/m = 5e11), i.e. the fourth J2 block.
* Both facts fix J2 as the outer index in the order of (41): 0.5, 0.2, 0, -0.18, -0.2
  (the reverse order would make Figure 14 the J2 = 0.2 case and Figure 5 a J2 = -0.2 case,
  contradicting both sentences).
* Consistency with (a): "when the planet P is very elongated with J_2 = -0.2, for a small
  rigid body there is no linear stability region; only in the case of a very large rigid
  body with I_xx/m = 5e11, there is a linear stability region" -> Figures 15, 16 empty,
  Figure 17 with a Lagrange-analogue region only; and (c) speaks of J2 increasing "from
  -0.18 to 0.5", i.e. the blocks 3-14 - again consistent.

Hence figure = 3 + 3 * index(J2 in (41)) + index(Ixx/m in (43)).
"""
from __future__ import annotations

import numpy as np
from ..validation import InputError

# --- Planet P: same mass and equatorial radius as the Earth ("Case Studies") -------------
GM1 = 3.986005e14        # m^3/s^2, "GM_1 = 3.986005 x 10^14 m^3/s^2"
A_E = 6.37814e6          # m, "a_E = 6.37814 x 10^6 m" (equatorial radius)

# Orbital (= spin) angular velocity at the equilibrium: "The orbital angular velocity
# Omega_e is assumed to be equal to 1.163553 x 10^-3 s^-1 with the orbital period equal to
# 1.5 hours."  (2*pi/5400 s = 1.1635528e-3 s^-1.)
OMEGA_E = 1.163553e-3    # 1/s

# Eq. (41): "Five different values of the zonal harmonic J_2 are considered"
J2_VALUES = (0.5, 0.2, 0.0, -0.18, -0.2)

# Eq. (43): characteristic dimension of order 100 m, 10 km, 1000 km respectively
IXX_OVER_M_VALUES = (5e3, 5e7, 5e11)   # m^2

# Eq. (44): -1 <= sigma_x <= 1, -1 <= sigma_y <= 1
SIGMA_RANGE = (-1.0, 1.0)


def eps_of_J2(J2: float, a_E: float = A_E) -> float:
    """The paper's epsilon = J2 * a_E**2 [m^2] (definition under Eq. (8)); J2 finite (any sign),
    a_E > 0 (ValueError otherwise)."""
    from ..validation import check_finite, check_positive
    J2 = check_finite("J2", J2)
    a_E = check_positive("a_E", a_E)
    out = J2 * a_E * a_E
    return float(out) if np.ndim(out) == 0 else out


def figure_number(J2: float, Ixx_over_m: float) -> int:
    """Figure number (3..17) of the case (J2, Ixx/m); see the module docstring for evidence.
    ValueError for a case the paper does not have."""
    if J2 not in J2_VALUES or Ixx_over_m not in IXX_OVER_M_VALUES:
        raise InputError(f"(J2, Ixx/m) = ({J2}, {Ixx_over_m}) is not a case of the paper: J2 in {J2_VALUES}, "
                         f"Ixx/m in {IXX_OVER_M_VALUES}")
    return 3 + 3 * J2_VALUES.index(J2) + IXX_OVER_M_VALUES.index(Ixx_over_m)


# figure number -> (J2, Ixx/m [m^2])
FIGURES = {figure_number(j, a): (j, a) for j in J2_VALUES for a in IXX_OVER_M_VALUES}
assert sorted(FIGURES) == list(range(3, 18))
assert FIGURES[14] == (-0.18, 5e11) and {FIGURES[k][1] for k in (5, 8, 11, 14, 17)} == {5e11}

# --- The paper's verbal description ------------------------------------------------------
# Quotations (verbatim, LaTeX stripped to plain text) from "Some Discussions on the Linear
# Stability".  DISCUSSION_GENERAL applies to every figure.
DISCUSSION_GENERAL = (
    "(a). Similar to the classical linear attitude stability region, which is consisted of "
    "the Lagrange region and the DeBra-Delp region, the linear stability region of the "
    "relative equilibrium of the rigid body in our problem is also consisted of two regions "
    "located in the first and third quadrant of the sigma_y - sigma_x plane, which are the "
    "analogues of the Lagrange region and the DeBra-Delp region respectively."
)

_A_J2M02 = (
    "(a). However, when the planet P is very elongated with J_2 = -0.2, for a small rigid "
    "body there is no linear stability region; only in the case of a very large rigid body "
    "with I_xx/m = 5 x 10^11, there is a linear stability region that is the analogue of the "
    "Lagrange region located in the first quadrant of the sigma_y - sigma_x plane."
)
_B_SMALL = (
    "(b). For a given value of the zonal harmonic J_2 (except J_2 = -0.2), when the "
    "characteristic dimension of the rigid body is small, the characteristic dimension of "
    "the rigid body have no influence on the linear stability region, as shown by the linear "
    "stability region in the cases of I_xx/m = 5 x 10^3 and I_xx/m = 5 x 10^7. In these "
    "cases, the linear stability region in the first quadrant of the sigma_y - sigma_x "
    "plane, the analogue of the Lagrange region, is actually the Lagrange region."
)
_B_LARGE = (
    "(b). When the characteristic dimension of the rigid body is large enough, such as "
    "I_xx/m = 5 x 10^11, the linear stability region in the first quadrant of the "
    "sigma_y - sigma_x plane, the right part of the first quadrant of the sigma_y - sigma_x "
    "plane, as shown by Figures (5), (8), (11) and (14)."
    # [sic: the sentence has no verb; the Conclusion reads "the analogue of the Lagrange
    #  region is reduced by a triangle and this triangle expands as the zonal harmonic J_2
    #  increases."]
)
_B_14 = (
    "(b). In the case of J_2 = -0.18, also the linear stability region in the third "
    "quadrant of the sigma_y - sigma_x plane, the analogue of the DeBra-Delp region, is "
    "reduced by the large characteristic dimension of the rigid body, as shown by "
    "Figure (14)."
)
_C_DEBRA = (
    "(c). For a given value of the characteristic dimension of the rigid body, as the zonal "
    "harmonic J_2 increases from -0.18 to 0.5, the linear stability region in the third "
    "quadrant of the sigma_y - sigma_x plane, the analogue of the DeBra-Delp region, expands "
    "in the direction of the boundary of the DeBra-Delp region, and cross the boundary of "
    "the DeBra-Delp region at J_2 = 0."
)
_C_SMALL = (
    "(c). For a small value of the characteristic dimension of the rigid body, such as "
    "I_xx/m = 5 x 10^3 and I_xx/m = 5 x 10^7, as the zonal harmonic J_2 increases from "
    "-0.18 to 0.5, the linear stability region in the first quadrant of the "
    "sigma_y - sigma_x plane, the analogue of the Lagrange region, keeps equal to the "
    "Lagrange region."
)
_C_LARGE = (
    "(c). Whereas for a large value of the characteristic dimension of the rigid body "
    "I_xx/m = 5 x 10^11, as the zonal harmonic J_2 increases from -0.18 to 0.5, the linear "
    "stability region in the first quadrant of the sigma_y - sigma_x plane, the analogue of "
    "the Lagrange region, is shrunk by the influence of the zonal harmonic J_2."
)

# Conclusion section (not "Some Discussions"), quoted because it completes the verb-less
# sentence of (b) about Figures 5, 8, 11, 14.
CONCLUSION_LARGE_BODY = (
    "When the characteristic dimension of the rigid body is large enough, the analogue of "
    "the Lagrange region is reduced by a triangle and this triangle expands as the zonal "
    "harmonic J_2 increases."
)


def _description(fig: int) -> tuple[str, ...]:
    J2, a = FIGURES[fig]
    if J2 == -0.2:
        return (_A_J2M02,)
    out = [_B_SMALL, _C_SMALL] if a < 5e11 else [_B_LARGE, _C_LARGE]
    if fig == 14:
        out.append(_B_14)
    out.append(_C_DEBRA)
    return tuple(out)


# figure number -> sentences of "Some Discussions" concerning it (DISCUSSION_GENERAL applies
# to all of them in addition).
FIGURE_DESCRIPTIONS = {fig: _description(fig) for fig in FIGURES}

# Condensed expectation per figure, for captions and eyeballing (paraphrase, not a quote):
FIGURE_EXPECTATION = {
    fig: (
        "no stable region" if FIGURES[fig] in ((-0.2, 5e3), (-0.2, 5e7)) else
        "Lagrange analogue only" if FIGURES[fig] == (-0.2, 5e11) else
        "Lagrange region exactly; DeBra-Delp analogue" if FIGURES[fig][1] < 5e11 else
        "Lagrange region reduced by a triangle; DeBra-Delp analogue"
        + (" reduced" if fig == 14 else "")
    )
    for fig in FIGURES
}
