"""Kernel specifications for generated/{c,python}/wang_gui_xu.*  (interface fixed by issue #2).

Forms chosen (see nondimensional.py for why):
  * char_coeffs: the Appendix form, Omega free, exactly as derived (prefactor times the
    expanded polynomial, like A.1-A.5).  Reference kernel: it cancels catastrophically on the
    equilibrium manifold.
  * equilibrium_char_coeffs / linearly_stable: Omega eliminated through (17) symbolically,
    nondimensional, factored; every linear factor (e.g. ix - iy, the factor Omega_e^2/n^2)
    is evaluated from the *dimensional* combination (Ixx - Iyy)/(m Re^2), which is exact
    up to one rounding (Sterbenz) where the inertias are close, and the remaining
    polynomial factors in Horner form.
"""
import sympy as sp

from ..core.codegen import Arg, Kernel
from ..core.doubledouble import DDProgram
from . import nondimensional as ND
from .linear import char_coefficients, direct_linearisation, system_matrix
from .stability import real_negative_roots_conditions_scaled
from .symbols import Ixx, Iyy, Izz, Re, eps, m, mu
from . import classical

ARG_DOCS = {
    "mu": "G*M1, gravitational parameter of the planet [m^3 s^-2]",
    "Omega": "orbital angular velocity Omega_e, free (not tied to Re by (17)) [s^-1]",
    "Re": "orbit radius of the relative equilibrium [m]",
    "eps": "J2 * a_E^2 [m^2] (either sign)",
    "m": "mass of the rigid body [kg]",
    "Ixx": "principal moment of inertia about body axis i (along R_e) [kg m^2]",
    "Iyy": "principal moment of inertia about body axis j (along P_e) [kg m^2]",
    "Izz": "principal moment of inertia about body axis k (spin axis, || e_3) [kg m^2]",
    "sigma_x": "(Izz - Iyy)/Ixx, Eq. (42) [-]",
    "sigma_y": "(Izz - Ixx)/Iyy, Eq. (42) [-]",
    "A2": "coefficient A2 of (38) [kg^4 m^2 s^-2]", "A0": "coefficient A0 of (38) [kg^4 m^2 s^-4]",
    "B4": "coefficient B4 of (38) [kg^3 m^4 s^-2]", "B2": "coefficient B2 of (38) [kg^3 m^4 s^-4]",
    "B0": "coefficient B0 of (38) [kg^3 m^4 s^-6]",
}
COEFF_DOCS = {k: ARG_DOCS[k].replace("coefficient ", "") for k in ("A2", "A0", "B4", "B2", "B0")}
#: documented domains (Arg.domain): positive parameters; the moments of inertia of a rigid body
#: (positive, the triangle inequalities; equivalent to |sigma_x|, |sigma_y| < 1, Eq. (42))
ARG_DOMAINS = {
    "mu": ("mu > 0",), "Omega": ("Omega > 0",), "Re": ("Re > 0",), "m": ("m > 0",),
    "Ixx": ("Ixx > 0",), "Iyy": ("Iyy > 0",),
    "Izz": ("Izz > 0", "Ixx < Iyy + Izz", "Iyy < Ixx + Izz", "Izz < Ixx + Iyy"),
    "sigma_x": ("-1 < sigma_x < 1",), "sigma_y": ("-1 < sigma_y < 1",),
}


def args(*names):
    return [Arg(n, ARG_DOCS[n], domain=ARG_DOMAINS.get(n, ())) for n in names]


# ---- nondimensional variables as generated-code steps -------------------------------------
L2inv = sp.Symbol("L2inv")
ND_STEPS = [
    (ND.n2, mu / Re ** 3),
    (L2inv, 1 / (m * Re ** 2)),
    (ND.ix, Ixx * L2inv), (ND.iy, Iyy * L2inv), (ND.iz, Izz * L2inv),
    (ND.e, eps / Re ** 2),
]
_DIMENSIONAL = {ND.ix: Ixx, ND.iy: Iyy, ND.iz: Izz}


def _linear_from_dimensional(f):
    """c0 + ce e + cx ix + cy iy + cz iz  ->  c0 + ce e + (cx Ixx + cy Iyy + cz Izz) L2inv."""
    p = sp.Poly(f, *ND.ND_VARS)
    c0 = p.coeff_monomial(1)
    ce = p.coeff_monomial(ND.e)
    inertial = sp.Add(*[p.coeff_monomial(v) * _DIMENSIONAL[v] for v in (ND.ix, ND.iy, ND.iz)])
    return c0 + ce * ND.e + sp.Mul(inertial, L2inv, evaluate=False)


def new_dd_program():
    """A dd program whose inputs are ix, iy, iz, e computed in double-double from the kernel
    arguments (so that the rounding of ix = Ixx/(m Re^2) etc. is not amplified either)."""
    prog = DDProgram(["mu", "Re", "eps", "m", "Ixx", "Iyy", "Izz"])
    prog.define(L2inv, 1 / (m * Re ** 2))
    for v, I in _DIMENSIONAL.items():
        prog.define(v, I * L2inv)
    prog.define(ND.e, eps / Re ** 2)
    return prog


def _pure_inertia_difference(poly):
    """cx ix + cy iy + cz iz: evaluated from (cx Ixx + cy Iyy + cz Izz)/(m Re^2), whose
    difference of exact inputs is correctly rounded where the inertias are close (Sterbenz)."""
    return (poly.total_degree() == 1 and poly.coeff_monomial(1) == 0
            and poly.degree(ND.e) == 0)


def accurate_form(expr, dd=None):
    """Rewrite a factored rational function of (ix, iy, iz, e) for accurate evaluation:
    linear factors from dimensional differences, other factors in Horner form, and (if a
    DDProgram ``dd`` is given) every other factor in double-double: a sum whose terms can
    cancel (e.g. B2's factor near a stability boundary, or 2 + 3e + ... when J2 < 0)
    loses log10(condition) digits in any double evaluation order."""
    num, den = sp.fraction(sp.factor(expr))
    const, factors = sp.factor_list(num, *ND.ND_VARS)
    pieces = [const]
    for f, k in factors:
        poly = sp.Poly(f, *ND.ND_VARS)
        if _pure_inertia_difference(poly) or (dd is None and poly.total_degree() == 1):
            g = _linear_from_dimensional(f)
        elif dd is not None and len(poly.terms()) > 1:
            g = dd.define(sp.Symbol(f"F{len(dd.outputs)}"), sp.horner(poly), output=True)
        else:
            g = sp.horner(poly)
        pieces.append(g ** k if k > 1 else g)
    return sp.Mul(*pieces, evaluate=False) / den


def cleared_factor(monic):
    """Monic coefficients c_j = P_j / Q of one factor of (38), Q > 0 the common denominator
    (a product of ix, iy, iz and a positive constant).  Returns (Q, [P_j]) as polynomials of
    (ix, iy, iz, e): the factor times Q, with the same roots and no division."""
    Q = sp.Integer(1)
    for c in monic:
        Q = sp.lcm(Q, sp.fraction(sp.factor(c))[1])
    q = sp.Poly(Q, *ND.ND_VARS)
    if not (q.is_monomial and q.LC() > 0 and q.degree(ND.e) == 0):
        raise ValueError(f"denominator {Q} is not a positive monomial in ix, iy, iz")
    return Q, [sp.factor(sp.cancel(c * Q)) for c in monic]


def criterion(quadratic, cubic):
    """Criterion (39)-(40): all roots x of both factors real and negative.  Each factor is
    given as (leading coefficient > 0, [lower coefficients]); see stability.py."""
    return sp.And(*real_negative_roots_conditions_scaled(*quadratic),
                  *real_negative_roots_conditions_scaled(*cubic))


def equilibrium_criterion():
    """(39)-(40) at the equilibrium, on the division-free factors  Q x^k + P_{k-1} x^(k-1) ...
    (valid for ix, iy, iz > 0, i.e. m, Ixx, Iyy, Izz > 0, which the runtime enforces)."""
    c = ND.monic_coefficients()
    qa, pa = cleared_factor([c["a2"], c["a0"]])
    qb, pb = cleared_factor([c["b4"], c["b2"], c["b0"]])
    return criterion((qa, [accurate_form(p) for p in pa]), (qb, [accurate_form(p) for p in pb]))


def kernels():
    eq_args = args("mu", "Re", "eps", "m", "Ixx", "Iyy", "Izz")
    coeff_names = ("A2", "A0", "B4", "B2", "B0")
    derived = char_coefficients()
    dd = new_dd_program()
    c = ND.monic_coefficients()
    a2, a0, b4, b2, b0 = [accurate_form(c[k], dd) for k in ("a2", "a0", "b4", "b2", "b0")]
    n2 = ND.n2
    scale = {"A2": m * m * Izz * n2, "A0": m * m * Izz * n2 * n2, "B4": m * Ixx * Iyy * n2,
             "B2": m * Ixx * Iyy * n2 * n2, "B0": m * Ixx * Iyy * n2 * n2 * n2}
    w = accurate_form(ND.omega_ratio_squared())

    def appendix_layout(expr):
        """prefactor * expanded polynomial, the layout of A.1-A.5."""
        num, den = sp.fraction(sp.factor(expr))
        const, factors = sp.factor_list(num)
        return sp.Mul(const, *[sp.expand(f) ** k for f, k in factors], evaluate=False) / den

    sx, sy = classical.sigma_x, classical.sigma_y
    free_args = args("mu", "Omega", "Re", "eps", "m", "Ixx", "Iyy", "Izz")
    D = system_matrix()
    J = direct_linearisation()
    return [
        Kernel("omega_e_squared",
               "Omega_e^2 at the relative equilibrium (21) with R_e along body axis i, Eq. (17).",
               eq_args, [("Omega_e_squared", n2 * w, "Omega_e^2 [s^-2]")],
               steps=ND_STEPS, equations=["wgx:eq17"]),
        Kernel("char_coeffs",
               "Coefficients A2, A0, B4, B2, B0 of the characteristic equation (38), Appendix form\n"
               "with Omega_e a free input (as in A.1-A.5), normalised so that the leading\n"
               "coefficients are m^2 Izz and m Ixx Iyy.  REFERENCE KERNEL: on the equilibrium\n"
               "manifold its terms cancel catastrophically; use equilibrium_char_coeffs.",
               args("mu", "Omega", "Re", "eps", "m", "Ixx", "Iyy", "Izz"),
               [(k, appendix_layout(derived[k]), COEFF_DOCS[k]) for k in coeff_names],
               equations=["wgx:A.1", "wgx:A.2", "wgx:A.3", "wgx:A.4", "wgx:A.5"]),
        Kernel("equilibrium_char_coeffs",
               "A2, A0, B4, B2, B0 of (38) at the relative equilibrium, Omega_e eliminated through\n"
               "(17) symbolically; nondimensional factored form.  The factors that can cancel\n"
               "(of A2, B4, B2) are evaluated in double-double arithmetic, the rest in double:\n"
               "accurate to a few units of 1e-16 relative (tests/wang_gui_xu/test_accuracy.py).",
               eq_args,
               [(k, scale[k] * f, COEFF_DOCS[k]) for k, f in zip(coeff_names, (a2, a0, b4, b2, b0))],
               steps=ND_STEPS, equations=["wgx:A.1", "wgx:A.2", "wgx:A.3", "wgx:A.4", "wgx:A.5",
                                         "wgx:eq17", "wgx:eq38"], dd=dd),
        Kernel("linearly_stable",
               "Linear-stability criterion (39)-(40) at the relative equilibrium (21):\n"
               "all roots s^2 of both factors of (38) real and negative.  Assumes m, Ixx, Iyy,\n"
               "Izz > 0 (positive denominators are cleared from the sign tests).",
               eq_args, [("stable", equilibrium_criterion(), "criterion holds")],
               kind="bool", steps=ND_STEPS, equations=["wgx:eq39", "wgx:eq40", "wgx:eq17"],
               batch=True),
        Kernel("stable_from_coeffs",
               "Criterion (39)-(40) evaluated on given coefficients A2..B0 (e.g. from char_coeffs).\n"
               "Assumes m, Ixx, Iyy, Izz > 0 (the leading coefficients m^2 Izz, m Ixx Iyy > 0).",
               args("m", "Ixx", "Iyy", "Izz", *coeff_names),
               [("stable", criterion((m * m * Izz, [sp.Symbol(k) for k in coeff_names[:2]]),
                                     (m * Ixx * Iyy, [sp.Symbol(k) for k in coeff_names[2:]])),
                 "criterion holds")],
               kind="bool", equations=["wgx:eq39", "wgx:eq40"]),
        Kernel("classical_stable",
               "Classical linear attitude stability region (corrected Eq. 45): small-body, J2 = 0\n"
               "limit of (38); union of the Lagrange and DeBra-Delp regions.",
               args("sigma_x", "sigma_y"), [("stable", classical.region(), "inside the region")],
               kind="bool", equations=["wgx:eq45"]),
        Kernel("lagrange_region", "Lagrange region I: classical region with sigma_x > 0.",
               args("sigma_x", "sigma_y"),
               [("stable", sp.And(classical.region(), sp.Gt(sx, 0)), "inside region I")],
               kind="bool", equations=["wgx:eq45"]),
        Kernel("debra_delp_region", "DeBra-Delp region II: classical region with sigma_x < 0.",
               args("sigma_x", "sigma_y"),
               [("stable", sp.And(classical.region(), sp.Lt(sx, 0)), "inside region II")],
               kind="bool", equations=["wgx:eq45"]),
        Kernel("system_matrix",
               "Linear system matrix D(z_e) = B(z_e) Hess F(z_e), Eq. (35), Omega free; state order\n"
               "z = (Pi, gamma, R, P) of Eq. (9).  For eigenvalue cross-checks and benchmarks.",
               free_args, [(f"D{i}{j}", D[i, j], "D(z_e)") for i in range(12) for j in range(12)],
               # (22) is the rule D = B Hess F by which (35) is computed (no entry of its own)
               shape=(12, 12), equations=["wgx:eq35"]),
        Kernel("linearisation_matrix",
               "Jacobian of the equations of motion (16), d(B grad H)/dz at z_e, Omega free.\n"
               "Equals system_matrix on the equilibrium manifold (Omega^2 = Omega_e^2).",
               free_args, [(f"J{i}{j}", J[i, j], "d(zdot)/dz at z_e") for i in range(12) for j in range(12)],
               shape=(12, 12), equations=["wgx:eq16"]),
    ]
