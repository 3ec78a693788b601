"""Kernel specifications for generated/{c,python}/de_moraes.*  (interface: issue #8).

Every attitude kernel takes the same arguments, in this order:
    (L1, L2, L3, l1, l2, l3, l, g, h, a, e, i, A, B, C, mu)
Andoyer momenta L [kg m^2/s] and angles l [rad]; Delaunay angles l, g, h [rad]; the orbit's
semi-major axis a [m], eccentricity e [-], inclination i [rad]; principal moments A, B, C
[kg m^2] about the body x, y, z axes; mu = G M_Earth [m^3/s^2].  (Any consistent unit system
works: F scales as mu (inertia)/a^3.)  Domain: |L1| < L2, |L3| < L2, 0 <= e < 1.
F is the attitude Hamiltonian T_r + F1, energy units [kg m^2/s^2]; the Kepler energy
-mu M/(2a) of (A.8), a constant, is left out (the kernels do not take the mass M).
F1 is truncated at order e^N, N = DM_E_ORDER (committed: the paper's N = 1).
"""
from __future__ import annotations


from ..core.codegen import Arg, Kernel
from . import derivatives as DV
from .derivatives import VARIABLES, multi_indices
from .symbols import A, B, C, L1, L2, L3, a, e, g, h, i_orb, l, l1, l2, l3, mu

ARGS = [
    Arg("L1", "Andoyer L1 = L2 cos J2, angular momentum along the body z-axis [kg m^2/s]", domain=("abs(L1) <= L2",)),
    Arg("L2", "Andoyer L2, modulus of the rotational angular momentum [kg m^2/s]", domain=("L2 > 0",)),
    Arg("L3", "Andoyer L3 = L2 cos II2, angular momentum along the equatorial Z-axis [kg m^2/s]",
        domain=("abs(L3) <= L2",)),
    Arg("l1", "Andoyer l1 [rad]"), Arg("l2", "Andoyer l2 [rad]"), Arg("l3", "Andoyer l3 [rad]"),
    Arg("l", "mean anomaly [rad]"), Arg("g", "argument of perigee [rad]"),
    Arg("h", "longitude of the ascending node [rad]"),
    Arg("a", "semi-major axis [m]", domain=("a > 0",)), Arg("e", "eccentricity [-]", domain=("0 <= e < 1",)), Arg("i", "orbital inclination [rad]"),
    Arg("A", "principal moment about body x [kg m^2]", domain=("A > 0",)),
    Arg("B", "principal moment about body y [kg m^2]", domain=("B > 0",)),
    Arg("C", "principal moment about body z [kg m^2]", domain=("C > 0", "A < B + C", "B < A + C", "C < A + B")),
    Arg("mu", "G M_Earth [m^3/s^2]", domain=("mu > 0",)),
]
ARG_SYMBOLS = (L1, L2, L3, l1, l2, l3, l, g, h, a, e, i_orb, A, B, C, mu)

#: the reduced phase space of Section 3: w = (l2, L2, l3, L3) = (q1, p1, q2, p2)
REDUCED = (2, 3, 4, 5)            # positions in derivatives.VARIABLES


def reduced_exponents(order):
    """Exponent tuples (a1, b1, a2, b2) of (l2, L2, l3, L3) of total degree ``order``, in the
    packing order of the derivative kernels (lexicographic, descending)."""
    return [tuple(alpha[j] for j in REDUCED) for alpha in multi_indices(order, REDUCED)]


def _attitude_kernel(name, doc, alphas, labels, N, include_kinetic=True, shape=(), equations=()):
    steps, outs = DV.build(alphas, N, include_kinetic)
    outputs = [(lab, o, d) for (lab, d), o in zip(labels, outs)]
    return Kernel(name, doc, ARGS, outputs, steps=steps, shape=shape, equations=list(equations), cse=False)


def gravity_gradient_F1_kernel(N):
    return _attitude_kernel(
        "gravity_gradient_F1",
        f"The gravity-gradient part F1 of the Hamiltonian (A.1), (3): F1 = (mu/a^3)(a/r)^3\n"
        f"[(2C - A - B)/2 P2(sin beta) + (A - B)/4 P2^2(sin beta) cos 2 lambda], (a/r)^3 and the true\n"
        f"anomaly expanded in the mean anomaly to order e^{N}, including the (A - B) part.\n"
        f"Energy units [kg m^2/s^2].  Conventions (derive/de_moraes/symbols.py): body components\n"
        f"v_b = R3(l1) R1(J2) R3(l2) R1(II2) R3(l3) v_eq, orbit r_hat = R3(h)^T R1(i)^T R3(g + f)^T e1,\n"
        f"R1, R3 frame rotations; cos J2 = L1/L2, cos II2 = L3/L2; sign of (A.1): U is the\n"
        f"potential energy (F = T + U); these reproduce the legible lines of (A.11).",
        [(0,) * 6], [("F1", "F1 [kg m^2/s^2]")], N, include_kinetic=False, equations=["dm:A.1", "dm:eq3", "dm:A.11"])


def hamiltonian_kernel(N):
    return _attitude_kernel(
        "hamiltonian",
        "Attitude Hamiltonian F = T_r (A.7) + F1 (A.11, derived) [kg m^2/s^2]; the Kepler energy\n"
        "-mu M/(2a) of (A.8) (constant on the fixed orbit) is omitted.",
        [(0,) * 6], [("F", "F [kg m^2/s^2]")], N, equations=["dm:A.7", "dm:A.10"])


def equations_of_motion_kernel(N):
    # (4): dl_i/dt = dF/dL_i, dL_i/dt = -dF/dl_i
    rows = []
    for j, (ang, mom) in enumerate(((0, 1), (2, 3), (4, 5))):
        dL = [0] * 6
        dL[mom] = 1
        dl = [0] * 6
        dl[ang] = 1
        rows.append((tuple(dL), f"dl{j + 1}dt", f"dl{j + 1}/dt = dF/dL{j + 1} [rad/s]", 1))
        rows.append((tuple(dl), f"dL{j + 1}dt", f"dL{j + 1}/dt = -dF/dl{j + 1} [kg m^2/s^2]", -1))
    steps, outs = DV.build([r[0] for r in rows], N)
    outputs = [(name, sgn * o, doc) for (alpha, name, doc, sgn), o in zip(rows, outs)]
    return Kernel("equations_of_motion",
                  "Hamilton's equations (4) for F = T_r + F1: the time derivatives of (l1, L1, l2, L2, l3, L3).",
                  ARGS, outputs, steps=steps, equations=["dm:eq5-7"], cse=False)


def hessian_kernel(N):
    alphas, labels = [], []
    for r_ in REDUCED:
        for c_ in REDUCED:
            alpha = [0] * 6
            alpha[r_] += 1
            alpha[c_] += 1
            alphas.append(tuple(alpha))
            labels.append((f"P_{VARIABLES[r_]}_{VARIABLES[c_]}", f"d2F/d{VARIABLES[r_]} d{VARIABLES[c_]}"))
    return _attitude_kernel(
        "hessian",
        "Hessian P (9) of F in w = (l2, L2, l3, L3), row-major 4x4 (L1 and the orbit are parameters).",
        alphas, labels, N, shape=(4, 4), equations=["dm:eq9"])


def derivative_tensor_kernel(order, N):
    alphas = multi_indices(order, REDUCED)
    exps = reduced_exponents(order)
    labels = [(f"d{order}_{''.join(map(str, ex))}",
               f"d^{order}F / dl2^{ex[0]} dL2^{ex[1]} dl3^{ex[2]} dL3^{ex[3]}") for ex in exps]
    packing = ", ".join("".join(map(str, ex)) for ex in exps)
    return _attitude_kernel(
        f"derivatives{order}",
        f"All distinct derivatives of order {order} of F in w = (l2, L2, l3, L3), packed by the exponent\n"
        f"tuples (a1, b1, a2, b2) of (l2, L2, l3, L3) in this order: {packing}.\n"
        f"The Taylor coefficient of l2^a1 L2^b1 l3^a2 L3^b2 is the derivative / (a1! b1! a2! b2!).",
        alphas, labels, N, equations=["dm:eq9"])


def kernels(N=1, taylor_order=4):
    ks = [gravity_gradient_F1_kernel(N), hamiltonian_kernel(N), equations_of_motion_kernel(N), hessian_kernel(N)]
    ks += [derivative_tensor_kernel(k, N) for k in range(3, taylor_order + 1)]
    ks.append(normal_form4_kernel())
    return ks


def normal_form4_kernel():
    """beta11, beta12, beta22, D0 of (41) from the signed frequencies and the real cubic and
    quartic Taylor coefficients in symplectic normal coordinates (normal_form.py)."""
    from ..core import quartic_normal_form as NF
    nf = NF.quartic_normal_form()
    cubic = Arg("h3", "coefficients of q1^a1 p1^b1 q2^a2 p2^b2, a1+b1+a2+b2 = 3, in the order of the "
                      "components (q, p dimensionless: the unit of H, that of alpha1) [1/s]", components=tuple(str(s) for s in NF.H3_SYMBOLS))
    quartic = Arg("h4", "coefficients of the degree-4 monomials, same convention [1/s]", components=tuple(str(s) for s in NF.H4_SYMBOLS))
    return Kernel(
        "normal_form4",
        "Fourth-order Birkhoff normal form of H = alpha1 (q1^2+p1^2)/2 + alpha2 (q2^2+p2^2)/2 + H3 + H4\n"
        "in real symplectic normal coordinates: H = sum alpha/2 R + sum beta/4 R R + O5 (41), and\n"
        "D0 = -(beta11 alpha2^2 - 2 beta12 alpha1 alpha2 + beta22 alpha1^2).  Closed form of the Lie-Hori\n"
        "steps (24)-(30) for generic H3, H4 (derive/core/quartic_normal_form.py).  Valid without resonance of\n"
        "order <= 4 (alpha1, alpha2 != 0, alpha1 != +-2 alpha2, +-3 alpha2, +-alpha2, alpha2 != +-3 alpha1 ...).",
        [Arg("alpha1", "signed frequency of mode 1 [1/s]", domain=("alpha1 != 0",)),
         Arg("alpha2", "signed frequency of mode 2 [1/s]", domain=("alpha2 != 0",)),
         cubic, quartic],
        [("beta11", nf["beta11"], "beta11 of (41)"), ("beta12", nf["beta12"], "beta12 of (41)"),
         ("beta22", nf["beta22"], "beta22 of (41)"), ("D0", nf["D0"], "D0 of (41), condition 3")],
        equations=["dm:eq38", "dm:eq40", "dm:eq41"])
