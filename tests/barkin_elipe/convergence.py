"""Check of the eps-series (16) of Barkin & Elipe: solve f = g = h = 0 of (15) numerically at
high precision (mpmath, 40 digits) for a sequence of eps and measure how fast the order-k
truncation error falls.  Used by tests/barkin_elipe/test_series.py.

The exact system is the derived (15) with harmonics 3..N_EXACT (derive.barkin_elipe.
unrestricted.fgh): the equilibrium equations of H (4) themselves, which the series engine
expands.  So this checks the perturbation solution (the expansion, its orders, the kernel) against
the equations it solves, not the equations: those are checked independently, typed from the
paper, by tests/barkin_elipe/test_runtime.py (exact_equilibrium).  Orders 1..3 come from the
generated numpy kernel, orders 4..N_MAX from the derivation itself (series_solution(N_MAX),
evaluated in mpmath).

Floor of the computation (observed_orders fits only far above it): the Newton stopping test of
exact_solution (|dx| < 10^-(DPS - 5)) and, for orders 1..3, the double rounding of the kernel's
coefficients, known exactly here (kernel - derivation, at 40 digits).
"""
import functools

import mpmath
import numpy as np
import sympy as sp

from derive.barkin_elipe import unrestricted as UN
from derive.barkin_elipe.symbols import beta, coefficient_symbols, eps, p, psi, r

N_MAX = 5
N_EXACT = N_MAX + 3
DPS = 40
EPS_SEQUENCE = (2.5e-4, 5e-4, 1e-3, 2e-3)   # inside the radius of convergence (see random_case)
#: points of an order fit count only where the error exceeds this many times its floor
# bound: model, far above the floor (tests/README.md): a floor <= 1e-3 of the error changes a
# least-squares slope over the 4 points of EPS_SEQUENCE (spacing ln 2) by <= 1e-3 * 4/(5 ln 2)
# = 1.2e-3, against the decision margin 0.5 of the order tests
FLOOR_FACTOR = 1e3


@functools.lru_cache(maxsize=None)
def _exact_system():
    names = coefficient_symbols(3, N_EXACT)
    f, g, h = UN.fgh(N_EXACT)
    args = (p, r, psi, eps, beta, *names)
    fn = sp.lambdify(args, [f, g, h], modules="mpmath")
    jac = sp.lambdify(args, sp.Matrix([f, g, h]).jacobian([p, r, psi]).tolist(), modules="mpmath")
    h0 = sp.lambdify((psi, *names), UN.fgh_by_order(N_EXACT)["h"][0], modules="mpmath")
    return names, (fn, jac), h0


@functools.lru_cache(maxsize=None)
def _series_mp():
    sol = UN.series_solution(N_MAX)
    vals = {}
    for nn in range(3, N_MAX + 4):
        vals.update(UN.harmonic_values(nn, N_MAX))
    names = coefficient_symbols(3, N_EXACT)
    out = {}
    for k, v in sol.items():
        out[str(k)] = sp.lambdify((psi, beta, *names), v.xreplace(vals), modules="mpmath")
    return out


def random_case(seed):
    """Random paper coefficients and beta; the simple root psi0 of h0 with the largest |dh0/dpsi|.
    Degree 3: uniform in [-1, 1] (C33, S33 divided by 30 so that both terms of h0 compete);
    degree n >= 4: uniform in [-1, 1] times 0.1^(n-3) times the inverse of the largest
    P_n^{n-2k}(0) of that degree (a body whose harmonics decrease, as real ones do, so that the
    series converges for eps up to ~1e-2)."""
    from derive.barkin_elipe.harmonics import legendre_at_zero
    rng = np.random.default_rng(seed)
    names, _, h0 = _exact_system()
    coeffs = {}
    for s in names:
        _, nn, k = str(s).split("_")
        nn = int(nn)
        scale = 1.0 if nn == 3 else 0.1 ** (nn - 3) / max(abs(float(legendre_at_zero(nn, j))) for j in range(nn + 1))
        coeffs[str(s)] = float(rng.uniform(-1, 1)) * scale
    coeffs["C_3_3"] /= 30
    coeffs["S_3_3"] /= 30
    b = float(rng.uniform(0.1, 1.0))
    with mpmath.workdps(DPS):
        vals = [mpmath.mpf(coeffs[str(s)]) for s in names]   # mpf: no float products like 30*C33
        grid = np.linspace(0, 2 * np.pi, 721)
        hv = [float(h0(x, *vals)) for x in grid]
        roots = [mpmath.findroot(lambda x: h0(x, *vals), (grid[i], grid[i + 1]), solver="anderson")
                 for i in range(720) if hv[i] * hv[i + 1] < 0]
        psi0 = max(roots, key=lambda x: abs(mpmath.diff(lambda y: h0(y, *vals), x)))
        psi0 = mpmath.findroot(lambda x: h0(x, *vals), psi0, tol=mpmath.mpf(10) ** (-DPS + 3))
    return coeffs, b, psi0


def exact_solution(coeffs, b, psi0, e, guess):
    """Newton's method with the exact Jacobian, 40 digits, from the series guess."""
    names, (fn, jac), _ = _exact_system()
    with mpmath.workdps(DPS):
        vals = [mpmath.mpf(coeffs[str(s)]) for s in names]
        rest = (mpmath.mpf(e), mpmath.mpf(b), *vals)
        x = mpmath.matrix([mpmath.mpf(v) for v in guess])
        for _ in range(50):
            F = mpmath.matrix(fn(x[0], x[1], x[2], *rest))
            dx = mpmath.lu_solve(mpmath.matrix(jac(x[0], x[1], x[2], *rest)), F)
            x = x - dx
            if mpmath.norm(dx) < mpmath.mpf(10) ** (-DPS + 5):
                break
        else:
            raise RuntimeError("Newton did not converge")
        assert mpmath.norm(mpmath.matrix(fn(x[0], x[1], x[2], *rest))) < mpmath.mpf(10) ** (-DPS + 8)
    return [x[0], x[1], x[2]]


def truncation_errors(be_py, seed):
    """(errors, floors, deviations):
    errors {(var, k): [|exact - partial sum of order k| for eps in EPS_SEQUENCE]};
    floors {(var, k): [floor of that error for eps in EPS_SEQUENCE]}: the Newton stopping test
        10^-(DPS - 5) plus, for k <= 3, sum_j |kernel_j - derived_j| eps^j (the double rounding of
        the kernel's coefficients, which the partial sum carries, known exactly here);
    deviations {(var, k): |kernel_k - derived_k| / |derived_k|} for k = 1..3 (0 where both are 0,
        inf where only the derived one is): a wrong kernel coefficient must not pass for rounding
        in the floor, so the caller bounds these (test_series.py)."""
    coeffs, b, psi0 = random_case(seed)
    names = coefficient_symbols(3, N_EXACT)
    C = {(int(s.name.split("_")[1]), int(s.name.split("_")[2])): coeffs[s.name] for s in names if s.name[0] == "C"}
    S = {(int(s.name.split("_")[1]), int(s.name.split("_")[2])): coeffs[s.name] for s in names if s.name[0] == "S"}
    order3 = {k: v for k, v in C.items() if k[0] <= 6}, {k: v for k, v in S.items() if k[0] <= 6}
    gen = be_py.series_coefficients(float(psi0), b, *order3)
    mp = _series_mp()
    vals = [mpmath.mpf(coeffs[str(s)]) for s in names]
    with mpmath.workdps(DPS):
        # orders 1..3 from the generated double kernel (its ~1e-16 relative rounding is far below
        # the truncation errors measured); all orders also from the 40-digit derivation, which
        # orders 4..N_MAX use (double-rounded lower orders would mask eps^5, eps^6)
        derived = {name: [mp[f"{name}{k}"](psi0, mpmath.mpf(b), *vals) for k in range(1, N_MAX + 1)]
                   for name in ("p", "r", "psi")}
        kernel = {name: [mpmath.mpf(float(gen[f"{name}{k}"])) for k in range(1, 4)] for name in ("p", "r", "psi")}
    deviations = {}
    with mpmath.workdps(DPS):
        for v in ("p", "r", "psi"):
            for k in range(1, 4):
                g, d = kernel[v][k - 1], derived[v][k - 1]
                deviations[(v, k)] = (float(abs(g - d) / abs(d)) if d != 0
                                      else (0.0 if g == 0 else float("inf")))
    errors, floors = {}, {}
    newton = mpmath.mpf(10) ** (-DPS + 5)
    base = {"p": mpmath.mpf(1), "r": mpmath.mpf(1), "psi": psi0}
    for e in EPS_SEQUENCE:
        with mpmath.workdps(DPS):
            guess = [base[v] + sum(derived[v][k - 1] * mpmath.mpf(e) ** k for k in range(1, N_MAX + 1)) for v in ("p", "r", "psi")]
            ex = dict(zip(("p", "r", "psi"), exact_solution(coeffs, b, psi0, e, guess)))
            for v in ("p", "r", "psi"):
                for k in range(1, N_MAX + 1):
                    coef = kernel if k <= 3 else derived
                    part = base[v] + sum(coef[v][j - 1] * mpmath.mpf(e) ** j for j in range(1, k + 1))
                    errors.setdefault((v, k), []).append(float(abs(ex[v] - part)))
                    rounding = sum(abs(coef[v][j - 1] - derived[v][j - 1]) * mpmath.mpf(e) ** j
                                   for j in range(1, k + 1))
                    floors.setdefault((v, k), []).append(float(newton + rounding))
    return errors, floors, deviations


def observed_orders(errors, floors):
    """{(variable, order): (slope, n)}: least-squares slope of log(error) against log(eps) over
    the n points of EPS_SEQUENCE whose error exceeds FLOOR_FACTOR times its floor (n < 2: nan)."""
    out = {}
    for key, v in errors.items():
        keep = [j for j, (err, fl) in enumerate(zip(v, floors[key])) if err > FLOOR_FACTOR * fl]
        x = np.log(np.array(EPS_SEQUENCE)[keep])
        y = np.log(np.array(v)[keep])
        out[key] = (float(np.polyfit(x, y, 1)[0]) if len(keep) >= 2 else float("nan"), len(keep))
    return out
