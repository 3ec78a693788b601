"""de Moraes et al. (2009): figures for `make figures`, each PNG with a CSV beside it.

    python -m runtime.de_moraes.figures --out build/figures [--n 31]

1. dm_series_error.png: |F1(exact) - F1(series to e^k)| against e, log-log, k = 1, 2, 3, at a
   generic configuration; the exact side from rotation matrices and a Newton solve of Kepler's
   equation, the series from the derivation (this tool imports derive/: the e-orders 2 and 3
   are not in the committed kernels).  Reference slopes k + 1 drawn dashed.
2. dm_d0_l4.png: D0 of the Kovalev-Savchenko condition 3 along the Lagrange point L4 of the
   restricted three-body problem (runtime.restricted_three_body, runtime.normal_form), mu in
   (0, mu_Routh), with the critical mu_c (D0 = 0), the 1:2 and 1:3 resonances and mu_Routh marked.
3. dm_ks_map.png: Kovalev-Savchenko verdicts (stable / unstable / undecided) over C/A and the
   orbit inclination for the paper's S-type satellite (A = B), at the state of Table 4 scaled to
   each body (L = printed L * A / A_Table4) with the linear terms of the expansion dropped: the
   model has no regular equilibrium (registry entry dm:sec7-equilibria), so this is the paper's
   Steps II-IV applied where it applied them, mapped over the family.
Deterministic: runtime.figure_style.
"""
from __future__ import annotations

import argparse
import csv
import math
import sys
import time
from pathlib import Path

from .. import figure_style  # noqa: E402  (selects the Agg backend)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from .. import restricted_three_body as R3B  # noqa: E402
from ..normal_form import kovalev_savchenko  # noqa: E402
from . import satellites as S  # noqa: E402
from . import stability as ST  # noqa: E402

ES = tuple(float(x) for x in np.geomspace(0.002, 0.2, 13))
CONFIG = dict(l=0.7, g=1.1, h=-0.4, i=0.9, l1=0.3, l2=1.7, l3=-2.2, J=0.8, I=1.3, A=1.0, B=1.4, C=1.9)
TABLE4_POINT = (3.82102e-6, 4.45568e-6, 4.25629e-6, -49.44, 209.6)     # kg km^2/s, deg (Table 4)


def _write_csv(path, header, rows):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for r in rows:
            w.writerow([repr(float(x)) if isinstance(x, (float, np.floating)) else x for x in r])


# ------------------------------------------------------------------ 1. series error

def series_errors(orders=(1, 2, 3), es=ES):
    """{k: [|exact - series_k|(e) for e in es]} at CONFIG (mpmath, 40 digits)."""
    import mpmath as mp
    from derive.de_moraes import potential
    P = CONFIG

    def rot1(t):
        c, s = mp.cos(t), mp.sin(t)
        return mp.matrix([[1, 0, 0], [0, c, s], [0, -s, c]])

    def rot3(t):
        c, s = mp.cos(t), mp.sin(t)
        return mp.matrix([[c, s, 0], [-s, c, 0], [0, 0, 1]])

    def exact(ecc):
        E = mp.mpf(P["l"])
        for _ in range(100):
            E -= (E - ecc * mp.sin(E) - P["l"]) / (1 - ecc * mp.cos(E))
        f = 2 * mp.atan2(mp.sqrt(1 + ecc) * mp.sin(E / 2), mp.sqrt(1 - ecc) * mp.cos(E / 2))
        d = (rot3(P["l1"]) * rot1(P["J"]) * rot3(P["l2"]) * rot1(P["I"]) * rot3(P["l3"])
             * rot3(P["h"]).T * rot1(P["i"]).T * rot3(P["g"] + f).T * mp.matrix([1, 0, 0]))
        A, B, C = P["A"], P["B"], P["C"]
        return (1 / (1 - ecc * mp.cos(E))) ** 3 * ((2 * C - A - B) / 2 * (3 * d[2] ** 2 - 1) / 2
                                                   + (A - B) / 4 * 3 * (d[0] ** 2 - d[1] ** 2))

    def powers_of_e(k):
        """{p: coefficient of e^p} of the series of order k at CONFIG (each term evaluated once;
        the series at any e is then a polynomial in e)."""
        ang = [P["l"], P["g"], P["h"], P["l1"], P["l2"], P["l3"]]
        trig = [mp.cos(P["i"]), mp.sin(P["i"]), mp.cos(P["I"]), mp.sin(P["I"]), mp.cos(P["J"]), mp.sin(P["J"])]
        A, B, C = P["A"], P["B"], P["C"]
        weights = ((2 * C - A - B) / 2, (A - B) / 4)          # F1 = w1 h1 + w2 h2
        coeff = {}
        for w, terms in zip(weights, potential.f1_real_terms(k)):
            for (pw, kk), (ca, cb) in terms.items():
                arg = sum(n * x for n, x in zip(kk, ang))
                poly = lambda c: sum(mp.mpf(v.x.numerator) / v.x.denominator  # noqa: E731
                                     * mp.fprod(t ** n for t, n in zip(trig, mono)) for mono, v in c.items())
                coeff[pw] = coeff.get(pw, mp.mpf(0)) + w * (poly(ca) * mp.cos(arg) + poly(cb) * mp.sin(arg))
        return coeff

    with mp.workdps(40):
        ex = [exact(mp.mpf(x)) for x in es]
        out = {}
        for k in orders:
            coeff = powers_of_e(k)
            out[k] = [float(abs(x - sum(c * mp.mpf(ecc) ** pw for pw, c in coeff.items()))) for x, ecc in zip(ex, es)]
        return out


def plot_series_error(out_dir):
    errs = series_errors()
    f, ax = plt.subplots(figsize=(5.6, 4.4))
    for k, col in zip((1, 2, 3), ("#1b9e77", "#d95f02", "#7570b3")):
        ax.loglog(ES, errs[k], "o-", color=col, ms=3.5, lw=1.2, label=f"series to $e^{k}$")
        ref = [errs[k][-1] * (x / ES[-1]) ** (k + 1) for x in ES]
        ax.loglog(ES, ref, "--", color=col, lw=0.8, label=f"slope {k + 1}")
    ax.set_xlabel("eccentricity e")
    ax.set_ylabel(r"$|F_1^{exact} - F_1^{(k)}|$  [$\mu/a^3$ units]")
    ax.set_title("de Moraes (A.11): truncation error of the e-series")
    ax.legend(fontsize=7, ncol=2)
    f.tight_layout()
    figure_style.save(f, Path(out_dir) / "dm_series_error.png")
    _write_csv(Path(out_dir) / "dm_series_error.csv", ["e", "err_k1", "err_k2", "err_k3"],
               [(e, errs[1][j], errs[2][j], errs[3][j]) for j, e in enumerate(ES)])
    return errs


# ------------------------------------------------------------------ 2. D0 along L4

def d0_along_l4(n=240):
    mus = np.linspace(1e-4, R3B.MU_ROUTH * 0.999, n)
    rows = []
    for mu in mus:
        ks = kovalev_savchenko(R3B.l4_taylor(float(mu), 4), order=4)
        rows.append((float(mu), ks.D0 if ks.D0 is not None else float("nan"), "" if ks.stable is None else str(ks.stable)))
    return rows


def plot_d0_l4(out_dir):
    from scipy.optimize import brentq
    rows = d0_along_l4()
    mu = np.array([r[0] for r in rows])
    d0 = np.array([r[1] for r in rows])
    f_d0 = lambda m: kovalev_savchenko(R3B.l4_taylor(m, 4), order=4).D0  # noqa: E731
    mu_c = brentq(f_d0, 0.005, 0.013, xtol=1e-15)
    f, ax = plt.subplots(figsize=(5.6, 4.4))
    ax.plot(mu, d0, "k-", lw=1.2)
    ax.set_yscale("symlog", linthresh=1.0)
    ax.set_ylim(-1e3, 1e3)
    ax.axhline(0, color="0.6", lw=0.6)
    marks = [(mu_c, f"$\\mu_c$ = {mu_c:.10f} ($D_0$ = 0)", "#d7191c"), (R3B.resonance_mu(2, 1), "1:2 resonance", "#2c7bb6"),
             (R3B.resonance_mu(3, 1), "1:3 resonance", "#2c7bb6"), (R3B.MU_ROUTH, "$\\mu_{Routh}$", "#fdae61")]
    for m, lab, col in marks:
        ax.axvline(m, color=col, lw=1.0, ls="--")
        ax.text(m, 0.97, " " + lab, color=col, fontsize=7, rotation=90, va="top", ha="right",
                transform=ax.get_xaxis_transform())
    ax.set_xlabel(r"mass ratio $\mu$")
    ax.set_ylabel(r"$D_0$ (Kovalev-Savchenko condition 3)")
    ax.set_title("L4 of the restricted three-body problem: normaliser check")
    f.tight_layout()
    figure_style.save(f, Path(out_dir) / "dm_d0_l4.png")
    _write_csv(Path(out_dir) / "dm_d0_l4.csv", ["mu", "D0", "stable"], rows)
    return mu_c


# ------------------------------------------------------------------ 3. KS verdict map

VERDICT_CODES = {True: 2, None: 1, False: 0}


def ks_map(n=31, c_over_a=(0.5, 1.5), incl_deg=(0.0, 90.0)):
    """(C/A grid, inclination grid [deg], verdict codes 0/1/2) for the S-type satellite."""
    base = S.paper_satellite(4)
    A0 = S.INERTIA_SETS[4][1] * S.KG_KM2
    ca = np.linspace(*c_over_a, n)
    inc = np.linspace(*incl_deg, n)
    codes = np.zeros((n, n), dtype=int)
    for r, i_deg in enumerate(inc):
        for c, q in enumerate(ca):
            sat = base.replace(B=base.A, C=q * base.A, i=math.radians(i_deg))
            s = sat.A / A0
            L1, L2, L3 = (x * S.KG_KM2 * s for x in TABLE4_POINT[:3])
            with np.errstate(all="ignore"):
                v = ST.analyse_point(sat, L1, L2, L3, math.radians(TABLE4_POINT[3]), math.radians(TABLE4_POINT[4]),
                                     require_equilibrium=False)
            codes[r, c] = VERDICT_CODES[v.stable]
    return ca, inc, codes


def plot_ks_map(out_dir, n=31):
    ca, inc, codes = ks_map(n)
    f, ax = plt.subplots(figsize=(5.6, 4.6))
    cmap = ListedColormap(["#f4a582", "#f7f7f7", "#4393c3"])
    ax.pcolormesh(ca, inc, codes, cmap=cmap, vmin=-0.5, vmax=2.5, shading="nearest")
    ax.set_xlabel("C/A (A = B)")
    ax.set_ylabel("orbit inclination i [deg]")
    ax.set_title("Kovalev-Savchenko verdict, S-type satellite at the Table 4 state\n(linear terms dropped: "
                 "no regular equilibrium exists)", fontsize=8)
    ax.legend(handles=[Patch(color="#4393c3", label="stable (KS)"), Patch(color="#f7f7f7", label="undecided"),
                       Patch(color="#f4a582", label="unstable")], fontsize=7, loc="upper right")
    f.tight_layout()
    figure_style.save(f, Path(out_dir) / "dm_ks_map.png")
    _write_csv(Path(out_dir) / "dm_ks_map.csv", ["C_over_A", "inclination_deg", "verdict"],
               [(q, i, {2: "stable", 1: "undecided", 0: "unstable"}[codes[r, c]])
                for r, i in enumerate(inc) for c, q in enumerate(ca)])
    return codes


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m runtime.de_moraes.figures", description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="build/figures")
    ap.add_argument("--n", type=int, default=31, help="KS map grid size (default 31)")
    a = ap.parse_args(argv)
    if a.n < 3:
        ap.error("--n must be >= 3")
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    figure_style.apply()
    t0 = time.perf_counter()
    say = lambda m: print(f"[{time.perf_counter() - t0:6.1f}s] {m}", file=sys.stderr, flush=True)  # noqa: E731
    errs = plot_series_error(out)
    say(f"series error: k=1..3 at e = {ES[0]:.3g}: {errs[1][0]:.2e}, {errs[2][0]:.2e}, {errs[3][0]:.2e} -> dm_series_error.png")
    mu_c = plot_d0_l4(out)
    say(f"D0 along L4: mu_c = {mu_c:.12f} -> dm_d0_l4.png")
    codes = plot_ks_map(out, a.n)
    say(f"KS map {a.n}x{a.n}: stable {np.mean(codes == 2):.1%}, undecided {np.mean(codes == 1):.1%}, "
        f"unstable {np.mean(codes == 0):.1%} -> dm_ks_map.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
