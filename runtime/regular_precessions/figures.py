"""Stability diagrams of the regular precessions in the (alpha, beta) plane: PNG + CSV.

Each diagram shows the regions of runtime.regular_precessions.verdict (white: the family does not
exist; grey: linearly unstable; blue: energy region (stable by Dirichlet); green: gyroscopic and
Kovalev-Savchenko stable; orange: gyroscopic, undecided), the existence boundary, the
resonance curves omega1 = 3 omega2 and omega1 = omega2 + ... drawn from their closed forms
(k^2 b^2 = (1 + k^2)^2 c for k = 1, 2, 3: derive/regular_precessions/linear.py, contoured
on a fine grid), and the D0 = 0 curves (contoured from the kernel's D0 inside the gyroscopic
region).  CSV: one row per grid point, columns alpha, beta, region, omega1, omega2, D0, stable;
omega1, omega2 and D0 where the verdict reports them (regions energy and gyroscopic), nan
elsewhere.
Then the long integrations of check 7(d) (runtime/regular_precessions/long_runs.py:
rp_long_runs.png + .csv, about 85 s for 10^4 orbits).

    python -m runtime.regular_precessions.figures --out build/figures [--n 301] [--n-fine 401] [--orbits 10000]
"""
from __future__ import annotations

import argparse
import csv
import math
import sys
from pathlib import Path

import numpy as np

from .. import figure_style
from .long_runs import long_runs
from .maps import grid, precession_map
from .verdict import FAMILIES, REGIONS

CSV_COLUMNS = ("alpha", "beta", "region", "omega1", "omega2", "D0", "stable")
DEFAULT_RANGES = {"cylindrical": ((0.05, 2.0), (-3.0, 3.0)), "conical": ((0.05, 2.0), (-3.0, 3.0)),
                  "hyperboloidal": ((0.05, 2.0), (-3.0, 3.0))}
COLORS = {"none": "#ffffff", "unstable": "#bdbdbd", "energy": "#6baed6", "ks": "#74c476", "undecided": "#fd8d3c"}


def write_csv(path, pmap):
    """The map as CSV (module docstring); floats as repr, stable as 1 / 0 / '' (undecided, none).
    The frequencies and D0 are written where the verdict has them (energy, gyroscopic): the
    kernel's omega1 is finite at a saddle-centre (c < 0), which the verdict calls unstable."""
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(CSV_COLUMNS)
        st = {1: "1", 0: "0", -1: ""}
        for a, b, r, w1, w2, d, s in zip(pmap.alpha.ravel(), pmap.beta.ravel(), pmap.region.ravel(),
                                         pmap.data["omega1"].ravel(), pmap.data["omega2"].ravel(),
                                         pmap.data["D0"].ravel(), pmap.stable.ravel()):
            has = REGIONS[int(r)] in ("energy", "gyroscopic")
            w1, w2, d = (float(x) if has else math.nan for x in (w1, w2, d))
            w.writerow((repr(float(a)), repr(float(b)), REGIONS[int(r)], repr(w1), repr(w2), repr(d), st[int(s)]))


def resonance_function(family, k, alpha, beta):
    """k^2 b^2 - (1 + k^2)^2 c at (alpha, beta), from the generated kernel's b and c (zero on the
    resonance curve omega1 = k omega2; the closed form is linear.resonance)."""
    from .verdict import kernel_data
    d = kernel_data(family, alpha, beta, backend="python")
    return k * k * d["b"] ** 2 - (1 + k * k) ** 2 * d["c"]


def draw(path, pmap, title, n_fine=401):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    figure_style.apply()
    code = np.where(pmap.region == 0, 0, np.where(pmap.region == 1, 1, np.where(pmap.region == 2, 2,
                    np.where(pmap.stable == 1, 3, 4))))
    cmap = ListedColormap([COLORS[k] for k in ("none", "unstable", "energy", "ks", "undecided")])
    a, b = pmap.alpha[:, 0], pmap.beta[0, :]
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    ax.imshow(code.T, origin="lower", aspect="auto", cmap=cmap, vmin=-0.5, vmax=4.5, interpolation="nearest",
              extent=(a[0] - (a[1] - a[0]) / 2, a[-1] + (a[1] - a[0]) / 2, b[0] - (b[1] - b[0]) / 2, b[-1] + (b[1] - b[0]) / 2))
    fa, fb = grid(a[0], a[-1], n_fine), grid(b[0], b[-1], n_fine)
    A, B = np.meshgrid(fa, fb, indexing="ij")
    with np.errstate(all="ignore"):
        for k, style in ((1, ":"), (2, "-."), (3, "--")):
            R = resonance_function(pmap.family, k, A, B)
            R = np.where(np.isfinite(R), R, np.nan)
            if np.isfinite(R).any() and np.nanmin(R) < 0 < np.nanmax(R):
                ax.contour(A, B, R, levels=[0.0], colors="k", linestyles=style, linewidths=0.8)
        fine = precession_map(pmap.family, (fa[0], fa[-1]), (fb[0], fb[-1]), n_fine, backend="c")
        D = np.where(fine.region == 3, fine.data["D0"], np.nan)
        if np.isfinite(D).any() and np.nanmin(D) < 0 < np.nanmax(D):
            ax.contour(fine.alpha, fine.beta, D, levels=[0.0], colors="m", linewidths=1.0)
        if pmap.family != "cylindrical":
            E = np.where(fine.region == 0, -1.0, 1.0)
            ax.contour(fine.alpha, fine.beta, E, levels=[0.0], colors="0.3", linewidths=1.2)
    ax.set_xlabel(r"$\alpha = C/A$")
    ax.set_ylabel(r"$\beta = r_0/\omega_0$")
    ax.set_title(title, fontsize=9)
    from matplotlib.patches import Patch
    from matplotlib.lines import Line2D
    handles = [Patch(color=COLORS[k], label=lab) for k, lab in
               (("unstable", "linearly unstable"), ("energy", "stable: energy (Dirichlet)"),
                ("ks", "stable: Kovalev-Savchenko"), ("undecided", "undecided"))]
    handles += [Line2D([], [], color="k", ls=s, lw=0.8, label=f"omega1 = {k} omega2") for k, s in ((1, ":"), (2, "-."), (3, "--"))]
    handles += [Line2D([], [], color="m", lw=1.0, label="D0 = 0")]
    ax.legend(handles=handles, fontsize=6, loc="upper left", framealpha=0.9)
    figure_style.save(fig, path)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m runtime.regular_precessions.figures", description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="build/figures")
    ap.add_argument("--n", type=int, default=301, help="grid points per axis")
    ap.add_argument("--n-fine", type=int, default=401, help="grid points per axis of the curves (resonances, D0 = 0)")
    ap.add_argument("--orbits", type=float, default=10_000,
                    help="length of the long integrations of check 7(d) (rp_long_runs.png; 0: skip them)")
    a = ap.parse_args(argv)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    for fam in FAMILIES:
        ar, br = DEFAULT_RANGES[fam]
        pmap = precession_map(fam, ar, br, a.n, backend="c")
        stem = f"rp_{fam}"
        write_csv(out / f"{stem}.csv", pmap)
        frac = {r: pmap.fraction(r) for r in REGIONS}
        draw(out / f"{stem}.png", pmap, n_fine=a.n_fine, title=f"{fam} precession: energy {100 * frac['energy']:.1f} %, gyroscopic "
                                        f"{100 * frac['gyroscopic']:.1f} %, unstable {100 * frac['unstable']:.1f} % of the grid")
        print(f"{stem}: " + ", ".join(f"{r} {100 * v:.1f} %" for r, v in frac.items()) + f" -> {out / stem}.png", flush=True)
    if a.orbits > 0:
        long_runs(out, a.orbits, log=lambda line: print(line, flush=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
