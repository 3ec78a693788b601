"""Kernel specifications for generated/{c,python}/barkin_elipe.*  (interface: issue #3).

Coefficients are the paper's C_{n,k}, S_{n,k} (convention of Eq. 2 and (15); symbols.py),
passed as one packed array ``coeffs`` in the order of ``coefficient_names(n_max)``:
for n = 3..n_max, k = n, n-2, ..., : C_{n,k} then S_{n,k} (no S_{n,0}).  The Python module adds
``series_coefficients(psi0, beta, C, S)`` taking dicts {(n, k): value} (python_api.py.j2).
"""
import sympy as sp

from ..core.codegen import Arg, Kernel
from . import harmonics, restricted, unrestricted as UN
from .symbols import beta, coefficient_symbols, psi, r
from .symbols import C as Csym, S as Ssym

FORCE_DEGREE = 6          # U and derivatives, stability test: harmonics 3..6


def coefficient_names(n_max):
    return tuple(str(s) for s in coefficient_symbols(3, n_max))


def coeff_arg(n_max):
    return Arg("coeffs", f"paper coefficients C_n_k, S_n_k, 3 <= n <= {n_max} (Eq. 2 convention) [-]",
               components=coefficient_names(n_max))


def trig_steps(angle, kmax, prefix):
    """cos(k angle), sin(k angle) for k = 1..kmax as named steps (and the substitution)."""
    steps, sub = [], {}
    for k in range(1, kmax + 1):
        ck, sk = sp.Symbol(f"{prefix}c{k}"), sp.Symbol(f"{prefix}s{k}")
        steps += [(ck, sp.cos(k * angle)), (sk, sp.sin(k * angle))]
        sub[sp.cos(k * angle)], sub[sp.sin(k * angle)] = ck, sk
    return steps, sub


def series_kernel(N):
    psi0 = sp.Symbol("psi0", real=True)
    sol = UN.series_solution(N)
    used = set().union(*[v.free_symbols for v in sol.values()])
    steps, sub = trig_steps(psi0, N + 3, "t")
    values = {}
    for nn in range(3, N + 4):
        values.update(UN.harmonic_values(nn, N))
    for s in sorted(used - {beta}, key=str):
        steps.append((s, sp.expand(values[s].subs(psi, psi0)).xreplace(sub)))
    outs = []
    for name in ("psi", "r", "p"):
        for k in range(1, N + 1):
            key = {"psi": UN.psi_k, "r": UN.r_k, "p": UN.p_k}[name](k)
            outs.append((f"{name}{k}", sol[key], f"coefficient of eps^{k} in the series (16) of {name}"))
    return Kernel(
        "series_coefficients_packed",
        f"Coefficients of the eps-series (16) of the stationary solution of the unrestricted\n"
        f"problem, orders 1..{N}: psi = psi0 + sum psi_k eps^k, r = rho/a = 1 + sum r_k eps^k,\n"
        f"p = P_psi/(I n) = 1 + sum p_k eps^k.  psi0 must be a simple root of h0 = E3 = 0\n"
        f"(dE3/dpsi0 != 0).  Derived by the recursive algorithm of derive/barkin_elipe/\n"
        f"unrestricted.py (order N = {N}; harmonics 3..{N + 3}).",
        [Arg("psi0", "zero-order angle, a root of h0(psi0) = 0 [rad]"),
         Arg("beta", "beta = c m / mu = I/(mu R^2) [-]", domain=("beta > 0",)), coeff_arg(N + 3)],
        # the entries that check the coefficients of orders 1..3; the series (16) itself is the
        # ansatz (a definition, no registry entry)
        outs, steps=steps, equations=["be:eq19", "be:order2", "be:p3-r3", "be:psi3"])


def force_function_kernel():
    u = UN.nondimensional_force_function(FORCE_DEGREE)
    steps, sub = trig_steps(psi, FORCE_DEGREE, "t")
    derivs = [("u", u), ("u_r", sp.diff(u, r)), ("u_psi", sp.diff(u, psi)),
              ("u_rr", sp.diff(u, r, 2)), ("u_rpsi", sp.diff(u, r, psi)), ("u_psipsi", sp.diff(u, psi, 2))]
    return Kernel(
        "force_function",
        f"Force function (1) in the planar configuration and its first and second derivatives,\n"
        f"nondimensional: u = U/(mu n^2 a^2) = (1/r)[1 + sum_(n=3..{FORCE_DEGREE}) (eps/r)^n Theta_n(psi)],\n"
        f"with G m0 m = mu n^2 a^3 (harmonics.py).",
        [Arg("r", "rho/a [-]", domain=("r > 0",)), Arg("psi", "angle from the radius vector to the body axis xi [rad]"),
         Arg("eps", "R/a [-]", domain=("0 < eps < 1",)), coeff_arg(FORCE_DEGREE)],
        [(name, sp.expand(e).xreplace(sub), f"{name} [-]") for name, e in derivs],
        steps=steps, equations=["be:eq2", "be:W"])


def stability_kernels():
    A = UN.nondimensional_stability(FORCE_DEGREE)
    steps, sub = trig_steps(psi, FORCE_DEGREE, "t")
    A = [sp.expand(sp.together(a)).xreplace(sub) for a in A]
    args = [Arg("r", "rho/a [-]", domain=("r > 0",)), Arg("p", "P_psi/(I n) [-]"), Arg("psi", "angle psi [rad]"),
            Arg("eps", "R/a [-]", domain=("0 < eps < 1",)), Arg("beta", "c m / mu [-]", domain=("beta > 0",)), coeff_arg(FORCE_DEGREE)]
    num11, den11 = sp.fraction(sp.together(A[0]))
    return [
        Kernel("stability_form",
               "Coefficients (21) of the quadratic form whose positive definiteness is the\n"
               "sufficient stability condition (20), nondimensional: A11/(mu n^2), A12/(mu n^2 a),\n"
               "A22/(mu n^2 a^2) (derived, with the corrected A11 of the erratum on Eq. 21).",
               args, [("A11", A[0], "A11/(mu n^2)"), ("A12", A[1], "A12/(mu n^2 a)"),
                      ("A22", A[2], "A22/(mu n^2 a^2)")],
               steps=steps, equations=["be:eq20", "be:eq21", "be:eq22"]),
        Kernel("stationary_stable",
               "Sufficient stability condition (20): A11 > 0 and A11 A22 - A12^2 > 0.",
               args, [("stable", sp.And(sp.Gt(A[0], 0), sp.Gt(A[0] * A[2] - A[1] ** 2, 0)), "(20) holds")],
               kind="bool", steps=steps, equations=["be:eq20"]),
    ]


def restricted_kernels():
    C31, S31, C33, S33 = Csym(3, 1), Ssym(3, 1), Csym(3, 3), Ssym(3, 3)
    C42, S42, C44, S44 = Csym(4, 2), Ssym(4, 2), Csym(4, 4), Ssym(4, 4)
    e3, m3 = restricted.existence_stability(3)
    e4, m4 = restricted.existence_stability(4)
    Phi, ph, al = restricted.Phi, restricted.phi_, restricted.alpha
    r3 = restricted.reduced_conditions(3)
    r4 = restricted.reduced_conditions(4)
    f3 = restricted.fourier_coefficients(e3, 3)
    a = lambda *names: [Arg(nm, f"coefficient {nm} (Eq. 2 convention) [-]") for nm in names]
    psi_arg = [Arg("psi", "angle psi [rad]")]
    red_args = [Arg("Phi", "Phi = psi + phi_1 (3rd) or 2 psi + phi_2 (4th) [rad]"),
                Arg("phi", "phi = phi_3 - 3 phi_1 (3rd) or phi_4 - 2 phi_2 (4th) [rad]"),
                Arg("alpha", "alpha (3rd) or alpha~ (4th harmonics) [-]")]
    return [
        Kernel("restricted3", "Restricted problem, third harmonics (Section 3): existence function\n"
               "h0 = E3 = dU/dpsi / (3 G m0 m R^3 / (2 a^4)) (stationary iff 0) and stability\n"
               "margin -dE3/dpsi (the Hessian (7) is positive definite iff > 0).",
               psi_arg + a("C_3_1", "S_3_1", "C_3_3", "S_3_3"),
               [("existence", e3, "E3(psi)"), ("margin", m3, "-dE3/dpsi")], equations=["be:eq6", "be:eq7"]),
        Kernel("restricted4", "Restricted problem, fourth harmonics (Section 4): existence function\n"
               "E4 = dU/dpsi / (15 G m0 m R^4 / a^5) and stability margin -dE4/dpsi (> 0: stable).",
               psi_arg + a("C_4_2", "S_4_2", "C_4_4", "S_4_4"),
               [("existence", e4, "E4(psi)"), ("margin", m4, "-dE4/dpsi")], equations=["be:eq10", "be:eq7"]),
        Kernel("restricted3_reduced", "Conditions (8) in the reduced form: existence\n"
               "sin Phi + alpha sin(3 Phi + phi) and stability margin -(cos Phi + 3 alpha cos(3 Phi + phi)).",
               red_args, [("existence", r3[0], "(8) existence"), ("margin", r3[1], "(8) margin, > 0 stable")],
               equations=["be:eq8-existence", "be:eq8-stability"]),
        Kernel("restricted4_reduced", "Conditions (12): existence sin Phi + alpha~ sin(2 Phi + phi) and\n"
               "stability margin -(cos Phi + 2 alpha~ cos(2 Phi + phi)).",
               red_args, [("existence", r4[0], "(12) existence"), ("margin", r4[1], "(12) margin, > 0 stable")],
               equations=["be:eq12-existence", "be:eq12-stability"]),
        Kernel("zero_order_fourier", "Fourier coefficients of h0(psi) = E3 = sum_k a_k cos k psi + b_k sin k psi,\n"
               "k = 1, 3 (for finding all roots psi0 of the zero-order condition).",
               a("C_3_1", "S_3_1", "C_3_3", "S_3_3"),
               [(nm, v, nm) for nm, v in f3], equations=["be:eq17"]),
    ]


def point_mass_kernel(degree):
    """Poinsot integrands of one point mass as solid harmonics (harmonics.point_mass_harmonics),
    degrees 0..degree, every k (n = 1, 2 and n - k odd included: they test the paper's
    assumptions on a body, see runtime.barkin_elipe.bodies)."""
    xi, eta, zeta = sp.symbols("xi eta zeta", real=True)
    outs = []
    for nn in range(degree + 1):
        for k in range(nn + 1):
            c, s_ = harmonics.point_mass_harmonics(nn, k, xi, eta, zeta)
            outs.append((f"C_{nn}_{k}", c, f"contribution to C_{{{nn},{k}}} [-]"))
            if k:
                outs.append((f"S_{nn}_{k}", s_, f"contribution to S_{{{nn},{k}}} [-]"))
    return Kernel(
        "point_mass_coefficients",
        f"Contribution of one point mass at (xi, eta, zeta) R (body frame, zeta normal to the\n"
        f"orbit plane) to the paper coefficients C_n_k, S_n_k (Eq. 2 convention), n = 0..{degree},\n"
        f"of a body of unit mass: the Poinsot integrals of Section 2 are the sums of m_i/M\n"
        f"times these.  A solid harmonic (polynomial) with the derived normalisation delta_k.",
        [Arg("xi", "xi / R, body axis O-xi [-]"), Arg("eta", "eta / R, body axis O-eta [-]"),
         Arg("zeta", "zeta / R, body axis O-zeta (normal to the orbit plane) [-]")],
        outs, equations=["be:delta", "be:C20-C22"])


def kernels(N):
    return (restricted_kernels() + [force_function_kernel()] + stability_kernels() + [series_kernel(N)]
            + [point_mass_kernel(max(FORCE_DEGREE, N + 3))])
