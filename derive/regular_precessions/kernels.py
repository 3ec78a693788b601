"""Kernel specifications for generated/{c,python}/regular_precessions.* (prefix rp_).

Per family F in (cylindrical, conical, hyperboloidal), the family's parameters are
(alpha, beta) for the cylindrical one and (alpha, theta0) for the others (theta0 the precession
angle between the symmetry axis and e_n [rad]; beta follows from it, families.beta_of):

  F_taylor(alpha, x)     Taylor coefficients of the reduced Hamiltonian at the equilibrium,
                         degrees 2..order (RP_TAYLOR_ORDER, committed 4), in the chart regular on
                         the whole family (cylindrical, conical: "r"; hyperboloidal: "t");
  F_beta(alpha, theta0)  beta on the family (conical, hyperboloidal);
  F_normal_form(alpha, x) b, c of lambda^4 + b lambda^2 + c; the leading principal minors of the
                         Hessian (Sylvester: the energy region); omega1 >= omega2, their Krein signs,
                         beta11, beta12, beta22 and D0 of the fourth-order Birkhoff normal form
                         (derive/core/normal_form_program.py: the steps of runtime.normal_form in
                         closed form).  NaN where the linear part is not elliptic.
Nondimensional throughout: time 1/omega0, inertia A, energy A omega0^2 (symbols.py).
"""
from __future__ import annotations

import sympy as sp

from ..core import normal_form_program as NP
from ..core.codegen import Arg, Kernel
from . import families, linear, taylor
from .symbols import c0, s0, theta0

#: the chart used for each family's kernels: regular on the whole family
CHART = {"cylindrical": "r", "conical": "r", "hyperboloidal": "t"}

ALPHA = Arg("alpha", "C/A, the axial over the equatorial moment of inertia [-]", domain=("0 < alpha <= 2",))
BETA = Arg("beta", "r0/omega0, the absolute spin about the symmetry axis over the orbital rate, signed along "
                   "the axis (+e_n for the cylindrical precession; beta = 1: at rest in the orbital frame) [-]")
THETA0 = Arg("theta0", "precession angle between the symmetry axis and the orbit normal e_n [rad]",
             domain=("0 < theta0 < pi",))


def _args(family):
    return [ALPHA, BETA] if family == "cylindrical" else [ALPHA, THETA0]


def _trig_steps(family):
    """c0 = cos theta0, s0 = sin theta0 as the first steps (families with a precession angle)."""
    return [] if family == "cylindrical" else [(c0, sp.cos(theta0)), (s0, sp.sin(theta0))]


def _name(e):
    return "t" + "".join(map(str, e))


def taylor_kernel(family, order=4):
    t = taylor.coefficients(family, CHART[family], order)
    keys = [e for d in range(2, order + 1) for e in taylor.exponents(d)]
    packing = ", ".join("".join(map(str, e)) for e in keys)
    return Kernel(
        f"{family}_taylor",
        f"Taylor coefficients of the reduced Hamiltonian (nondimensional) at the {family} precession,\n"
        f"degrees 2..{order}, in (q1, p1, q2, p2) = (psi, p_psi, theta, p_theta) of chart '{CHART[family]}'\n"
        f"(derive/regular_precessions/symbols.py), packed by exponent tuples (a1, b1, a2, b2) in this\n"
        f"order: {packing}.",
        _args(family), [(_name(e), t[e], f"coefficient of q1^{e[0]} p1^{e[1]} q2^{e[2]} p2^{e[3]}") for e in keys],
        # no registry entry compares the Taylor coefficients (nothing printed): tests/regular_precessions
        steps=_trig_steps(family), equations=[f"rp:{family}-existence"])


def beta_kernel(family):
    return Kernel(
        f"{family}_beta", f"beta = r0/omega0 on the {family} precession of angle theta0 "
                          f"(families.beta_of: {sp.sstr(families.beta_of(family))}, c0 = cos theta0).",
        [ALPHA, THETA0], [("beta", families.beta_of(family), "beta [-]")], steps=[(c0, sp.cos(theta0))],
        equations=[f"rp:{family}-existence"])


def normal_form_kernel(family):
    ch = CHART[family]
    t = taylor.coefficients(family, ch, 4)
    tsym = {e: sp.Symbol(_name(e), real=True) for e in t}
    steps = _trig_steps(family) + [(tsym[e], v) for e, v in t.items() if v != 0]
    prog_steps, outs = NP.program({e: (tsym[e] if t[e] != 0 else 0) for e in t}, prefix="n")
    minors = linear.definiteness(family, ch)
    outputs = [("b", outs["b"], "b of lambda^4 + b lambda^2 + c"), ("c", outs["c"], "c = det P")]
    outputs += [(f"m{k + 1}", m, f"leading principal minor {k + 1} of the Hessian P") for k, m in enumerate(minors)]
    outputs += [("omega1", outs["omega1"], "the larger frequency [omega0]"),
                ("omega2", outs["omega2"], "the smaller frequency [omega0]"),
                ("sign1", outs["sign1"], "Krein (energy) sign of mode 1"), ("sign2", outs["sign2"], "of mode 2"),
                ("beta11", outs["beta11"], "beta11 of the normal form (de Moraes (41))"),
                ("beta12", outs["beta12"], "beta12"), ("beta22", outs["beta22"], "beta22"),
                ("D0", outs["D0"], "D0 = -(beta11 alpha2^2 - 2 beta12 alpha1 alpha2 + beta22 alpha1^2)")]
    return Kernel(
        f"{family}_normal_form",
        f"Linear and fourth-order normal-form data of the {family} precession (chart '{ch}'): b, c\n"
        f"(linear stability: b > 0, c > 0, b^2 > 4c), the leading minors m1..m4 of the Hessian (energy\n"
        f"region: all > 0, or -m1, m2, -m3, m4 > 0), omega1 >= omega2 > 0, their Krein signs, and the\n"
        f"normal form's beta11, beta12, beta22, D0 (Kovalev-Savchenko: D0 != 0 without resonance of\n"
        f"order <= 4).  NaN where the linear part is not elliptic (the caller classifies).",
        _args(family), outputs, steps=steps + list(prog_steps), cse=False,
        # the normal-form outputs (omega, Krein signs, beta, D0) have no registry entry (no print):
        # tests/regular_precessions check them (two charts, frequency shifts)
        equations=[f"rp:{family}-linear"])


def kernels(order=4):
    ks = []
    for fam in families.FAMILIES:
        ks.append(taylor_kernel(fam, order))
        if fam != "cylindrical":
            ks.append(beta_kernel(fam))
        ks.append(normal_form_kernel(fam))
    return ks
