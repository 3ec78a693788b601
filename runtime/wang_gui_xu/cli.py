"""``python -m runtime wang-gui-xu ...``: stability maps and single-point verdicts for your body.

Actions
  map    the stability map of Figures 3-17 for any (J2, Ixx/m, Omega_e, mu, a_E): PNG (the
         figures' drawing, classical regions of (45) included) and CSV, one row per grid point;
  point  one body (Ixx, Iyy, Izz, m) at one orbit: R_e (which root of (17) and why), Omega_e,
         A2..B0 (the accurate equilibrium form), the roots s^2 of both factors of (38), verdict.
Defaults are the paper's constants (``runtime.wang_gui_xu.constants``): GM_1, a_E, Omega_e,
and for ``map`` the case of Figure 3 (J2 = 0.5, Ixx/m = 5e3 m^2).
"""
from __future__ import annotations

import csv
import math

import numpy as np

from ..cli import (UsageError, add_action, check_grid_fits, finite_float, int_at_least, output_dir, plain,
                   positive_float, print_json)
from ..validation import InputError
from . import constants as C

HELP = "Wang, Gui & Xu: relative equilibria of a rigid body in a J2 field, linear stability"

MAP_EXAMPLE = """  python -m runtime wang-gui-xu map --J2 0.1 --ixx-over-m 1e9 --n 101 --out build/my-map

writes build/my-map/map.png and build/my-map/map.csv (columns sigma_x, sigma_y, mu, eps, m,
Ixx, Iyy, Izz, Re, physical, stable; SI units, shortest round-trip decimals; rows in the order
i_x (sigma_x) outer, i_y (sigma_y) inner) and prints the stable fraction."""

POINT_EXAMPLE = """  python -m runtime wang-gui-xu point --J2 0.2 --Ixx 5e3 --Iyy 6e3 --Izz 9e3
  python -m runtime wang-gui-xu point --J2 0.2 --Ixx 5e3 --Iyy 6e3 --Izz 9e3 --re 7e6 --json"""

#: Peak memory of ``map`` per grid point [bytes]: the map's arrays (6 float64 + 6 bool), the
#: temporaries of solve_Re and the kernels, the CSV rows and the drawing.  Measured peak RSS
#: minus the interpreter's: 173 B/point at --n 1000, 195 at --n 2000 (AVX2 machine); 250 is
#: that rounded up.  The CSV takes <= 140 bytes per row (133 measured at --n 2000).
MAP_BYTES_PER_POINT = 250
CSV_BYTES_PER_POINT = 140

CSV_COLUMNS = ("sigma_x", "sigma_y", "mu", "eps", "m", "Ixx", "Iyy", "Izz", "Re", "physical", "stable")


def _common(p):
    p.add_argument("--J2", type=finite_float, default=C.FIGURES[3][0], help="zonal harmonic J2 of the planet")
    p.add_argument("--mu", type=positive_float, default=C.GM1, help="G M_1 of the planet [m^3/s^2]")
    p.add_argument("--a-e", dest="a_E", type=positive_float, default=C.A_E, help="equatorial radius a_E [m]")


def add_commands(actions):
    p = add_action(actions, "map", run=run_map, help="stability map over the (sigma_x, sigma_y) square",
                   description="The stability map of Figures 3-17 (criterion (39)-(40) over the shape square "
                               "(44)) for any J2, Ixx/m, Omega_e, mu, a_E: PNG with the classical regions of "
                               "(45), and CSV with one row per grid point.  Defaults: the paper's constants "
                               "and the case of Figure 3.", example=MAP_EXAMPLE)
    _common(p)
    p.add_argument("--ixx-over-m", dest="ixx_over_m", type=positive_float, default=C.FIGURES[3][1],
                   help="Ixx/m [m^2] (the body's size squared)")
    p.add_argument("--omega", type=positive_float, default=C.OMEGA_E,
                   help="orbital = spin rate Omega_e [1/s]; R_e from (17)")
    p.add_argument("--m", type=positive_float, default=1.0, help="mass [kg] (the verdict depends on I/m only)")
    p.add_argument("--n", type=int_at_least(2), default=201, help="grid points per axis (cell centres)")
    p.add_argument("--sigma-range", nargs=2, type=finite_float, metavar=("LO", "HI"), default=list(C.SIGMA_RANGE),
                   help="range of both sigmas; beyond [-1, 1] the points are non-physical (masked)")
    p.add_argument("--backend", choices=("python", "c"), default="python",
                   help="generated numpy module or compiled C library")
    p.add_argument("--out", default="build/wang-gui-xu-map", help="output directory (map.png, map.csv)")

    q = add_action(actions, "point", run=run_point, help="one body at one orbit: R_e, A2..B0, roots, verdict",
                   description="One body (Ixx, Iyy, Izz, m) at one orbit: R_e (which root of (17) and why), "
                               "Omega_e, A2..B0 of (38) in the accurate equilibrium form, the roots s^2 of both "
                               "factors of (38), and the verdict (39)-(40).  Defaults: the paper's GM_1, a_E, "
                               "Omega_e.", example=POINT_EXAMPLE)
    _common(q)
    q.add_argument("--Ixx", type=positive_float, required=True, help="moment about body axis i (along R_e) [kg m^2]")
    q.add_argument("--Iyy", type=positive_float, required=True, help="moment about body axis j (along the orbit) [kg m^2]")
    q.add_argument("--Izz", type=positive_float, required=True, help="moment about body axis k (spin axis) [kg m^2]")
    q.add_argument("--m", type=positive_float, default=1.0, help="mass [kg]")
    orbit = q.add_mutually_exclusive_group()
    orbit.add_argument("--omega", type=positive_float, default=None,
                       help=f"orbital rate Omega_e [1/s] (R_e solved from (17); default {C.OMEGA_E})")
    orbit.add_argument("--re", type=positive_float, default=None, help="orbit radius R_e [m] (Omega_e from (17))")
    q.add_argument("--json", action="store_true", help="one JSON document on stdout")


# ------------------------------------------------------------------ map

def write_map_csv(path, smap):
    """One row per grid point, ``CSV_COLUMNS``, floats as repr (exact round trip), 0/1 flags."""
    eps = smap.eps
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(CSV_COLUMNS)
        sx, sy = smap.sigma_x.ravel(), smap.sigma_y.ravel()
        Ixx, Iyy, Izz, Re = (a.ravel() for a in (smap.Ixx, smap.Iyy, smap.Izz, smap.Re))
        ph, st = smap.physical.ravel(), smap.stable.ravel()
        mu, m = repr(smap.mu), repr(smap.m)
        for j in range(sx.size):
            w.writerow((repr(float(sx[j])), repr(float(sy[j])), mu, repr(eps), m, repr(float(Ixx[j])),
                        repr(float(Iyy[j])), repr(float(Izz[j])), repr(float(Re[j])), int(ph[j]), int(st[j])))


def run_map(args, progress):
    from .. import figure_style
    from .figures import classical_fine, save_figure
    from .maps import resolve_backend, stability_map
    lo, hi = args.sigma_range
    if not lo < hi:
        raise UsageError("--sigma-range", f"needs LO < HI, got {plain(lo)} {plain(hi)}")
    check_grid_fits("--n", args.n, args.n * args.n, MAP_BYTES_PER_POINT, CSV_BYTES_PER_POINT, args.out)
    out = output_dir("--out", args.out)
    progress(f"map {args.n} x {args.n}: J2 = {args.J2:g}, Ixx/m = {args.ixx_over_m:g} m^2, "
             f"Omega = {args.omega:g} 1/s, backend {args.backend}")
    smap = stability_map(args.J2, args.ixx_over_m, n=args.n, backend=args.backend, mu=args.mu,
                         a_E=args.a_E, Omega=args.omega, m=args.m, sigma_range=(lo, hi))
    progress(f"writing {out / 'map.csv'}")
    write_map_csv(out / "map.csv", smap)
    progress(f"drawing {out / 'map.png'}")
    figure_style.apply()
    _, _, classical_mod = resolve_backend("python")
    title = (f"$J_2$ = {args.J2:g}, $I_{{xx}}/m$ = {args.ixx_over_m:.3g} m$^2$, "
             f"$\\Omega_e$ = {args.omega:.6g} s$^{{-1}}$\nstable {100 * smap.stable_fraction:.1f}% of "
             f"physical points (classical {100 * smap.classical_fraction:.1f}%), n = {smap.n}")
    save_figure(out / "map.png", smap, smap.figure, classical_fine(classical_mod), title=title)
    c = smap.counts
    fig = f" (the case of Figure {smap.figure})" if smap.figure else ""
    print(f"Wang, Gui & Xu stability map{fig}: J2 = {plain(args.J2)}, Ixx/m = {plain(args.ixx_over_m)} m^2, "
          f"Omega_e = {plain(args.omega)} 1/s, mu = {plain(args.mu)} m^3/s^2, a_E = {plain(args.a_E)} m")
    print(f"grid {args.n} x {args.n} over sigma in [{plain(lo)}, {plain(hi)}], backend {smap.backend}")
    print(f"stable fraction: {smap.stable_fraction:.6f} ({c['stable']} of {c['physical']} physical points)")
    print(f"classical region (45): {smap.classical_fraction:.6f}; agreement with it: "
          f"{smap.agreement_with_classical:.6f}")
    if c["no_root"]:
        print(f"no root of (17) at {c['no_root']} physical points (counted not stable)")
    if c["inside_planet"]:
        print(f"R_e < a_E at {c['inside_planet']} points (formal: inside the planet)")
    print(f"wrote {out / 'map.csv'} and {out / 'map.png'}")
    return 0


# ------------------------------------------------------------------ point

def _small_root(k):
    """The smaller positive root x of x^5 - x^2 - k for K_CRIT <= k < 0 (in (0, X_MIN))."""
    from scipy.optimize import brentq
    from .orbit import X_MIN
    return brentq(lambda x: x ** 5 - x * x - k, 0.0, X_MIN, xtol=1e-15, rtol=4 * np.finfo(float).eps)


def _roots(lead, coeffs, scale):
    """Roots x = s^2 of lead x^d + c_{d-1} x^{d-1} + ... (x scaled by ``scale`` = Omega^2)."""
    d = len(coeffs)
    poly = [lead * scale ** d] + [c * scale ** (d - 1 - j) for j, c in enumerate(coeffs)]
    return [complex(r) * scale for r in np.roots(poly)]


def _describe(roots):
    tol = 1e-9 * max(abs(r) for r in roots)
    real = all(abs(r.imag) <= tol for r in roots)
    if real and all(r.real < 0 for r in roots):
        return True, "all real and negative (s on the imaginary axis)"
    if not real:
        return False, "complex roots (s off the imaginary axis)"
    return False, "a real root >= 0 (real s)"


def run_point(args, progress):
    from ..loader import load_python
    from .inertia import check_inertia, sigmas_from_inertia
    from .orbit import X_MIN, kepler_radius, potential_K, solve_Re
    wgx = load_python("wang_gui_xu")
    try:
        check_inertia(args.Ixx, args.Iyy, args.Izz)
    except InputError as exc:
        raise UsageError("--Ixx/--Iyy/--Izz", str(exc)) from None
    mu, m, Ixx, Iyy, Izz = args.mu, args.m, args.Ixx, args.Iyy, args.Izz
    eps = C.eps_of_J2(args.J2, args.a_E)
    K = float(potential_K(eps, m, Ixx, Iyy, Izz))
    info = {}
    if args.re is None:
        Omega = C.OMEGA_E if args.omega is None else args.omega
        Rk = float(kepler_radius(mu, Omega))
        k = 1.5 * K / Rk ** 2
        try:
            Re = float(solve_Re(mu, Omega, eps, m, Ixx, Iyy, Izz))
        except InputError as exc:
            raise UsageError("--omega", str(exc)) from None
        if K >= 0:
            why = ("K = (Iyy + Izz - 2 Ixx)/m + eps >= 0: (17) has exactly one positive root "
                   "(Descartes: coefficient signs +, -, -)")
            other = None
        else:
            other = _small_root(k) * Rk
            why = (f"K < 0: (17) has two positive roots; the larger (used) is the branch continuous "
                   f"with the Keplerian radius R_k = {Rk:.9g} m, the smaller R = {other:.9g} m "
                   f"(~ sqrt(-3K/2)) is rejected")
        info = {"Re_source": "largest positive root of (17) at the given Omega_e", "Re_why": why,
                "Re_other_root": other, "kepler_radius": Rk}
    else:
        Re = args.re
        Omega2 = float(wgx.omega_e_squared(mu, Re, eps, m, Ixx, Iyy, Izz))
        if not Omega2 > 0:
            raise UsageError("--re", f"Omega_e^2 = {Omega2:.6g} 1/s^2 <= 0 at R_e = {plain(Re)} m: "
                                     "no relative equilibrium (21) there (Eq. 17)")
        Omega = math.sqrt(Omega2)
        Rk = float(kepler_radius(mu, Omega))
        x = Re / Rk
        branch = ("the largest root (branch continuous with the Keplerian radius)" if x >= X_MIN
                  else "the SMALLER root of (17) (not the Keplerian branch)")
        info = {"Re_source": "given (--re); Omega_e from (17)",
                "Re_why": f"R_e / R_k = {x:.9g} with R_k = (mu/Omega_e^2)^(1/3) = {Rk:.9g} m: {branch}",
                "Re_other_root": None, "kepler_radius": Rk}
    Omega2 = float(wgx.omega_e_squared(mu, Re, eps, m, Ixx, Iyy, Izz))
    A2, A0, B4, B2, B0 = (float(v) for v in wgx.equilibrium_char_coeffs(mu, Re, eps, m, Ixx, Iyy, Izz))
    in_plane = _roots(m * m * Izz, [A2, A0], Omega2)
    out_plane = _roots(m * Ixx * Iyy, [B4, B2, B0], Omega2)
    stable = bool(wgx.linearly_stable(mu, Re, eps, m, Ixx, Iyy, Izz))
    sx, sy = (float(v) for v in sigmas_from_inertia(Ixx, Iyy, Izz))
    classical = bool(wgx.classical_stable(sx, sy))
    ok_in, why_in = _describe(in_plane)
    ok_out, why_out = _describe(out_plane)
    result = {
        "inputs": {"J2": args.J2, "mu": mu, "a_E": args.a_E, "eps": eps, "m": m, "Ixx": Ixx, "Iyy": Iyy, "Izz": Izz},
        "Re": Re, **info, "Omega_e": math.sqrt(Omega2), "Re_inside_planet": Re < args.a_E,
        "coefficients": {"A2": A2, "A0": A0, "B4": B4, "B2": B2, "B0": B0},
        "roots_s2": {"in_plane": in_plane, "out_of_plane": out_plane},
        "factor_verdicts": {"in_plane": why_in, "out_of_plane": why_out},
        "linearly_stable": stable, "sigma_x": sx, "sigma_y": sy, "classical_stable": classical,
    }
    if args.json:
        print_json(result)
        return 0
    print(f"Wang, Gui & Xu: relative equilibrium (21), J2 = {plain(args.J2)}, eps = J2 a_E^2 = {eps:.9g} m^2")
    print(f"body: m = {plain(m)} kg, Ixx = {plain(Ixx)}, Iyy = {plain(Iyy)}, Izz = {plain(Izz)} kg m^2 "
          f"(sigma_x = {sx:.6g}, sigma_y = {sy:.6g})")
    print(f"R_e = {Re:.12g} m ({info['Re_source']})")
    print(f"  {info['Re_why']}")
    if Re < args.a_E:
        print(f"  R_e < a_E = {plain(args.a_E)} m: inside the planet (the truncated potential (8) is formal there)")
    print(f"Omega_e = {math.sqrt(Omega2):.12g} 1/s")
    print("coefficients of (38) (equilibrium form, double-double where terms cancel):")
    for name, v in result["coefficients"].items():
        print(f"  {name} = {v:.12g}")
    fmt = lambda r: f"{r.real:.9g}" if r.imag == 0 else f"{r.real:.9g} {r.imag:+.9g}i"
    print(f"roots s^2 [1/s^2] of m^2 Izz s^4 + A2 s^2 + A0:  " + ", ".join(fmt(r) for r in in_plane))
    print(f"  {why_in}")
    print(f"roots s^2 [1/s^2] of m Ixx Iyy s^6 + B4 s^4 + B2 s^2 + B0:  " + ", ".join(fmt(r) for r in out_plane))
    print(f"  {why_out}")
    print(f"verdict (39)-(40): {'linearly STABLE' if stable else 'linearly UNSTABLE'}"
          f"  (classical region (45): {'inside' if classical else 'outside'})")
    return 0
