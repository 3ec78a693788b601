"""Figures 3-17 of Wang, Gui & Xu: linear-stability maps on the sigma_y - sigma_x plane.

Usage (from the repository root):

    python -m runtime.wang_gui_xu.figures --out build/figures [--n 201] [--backend python|c]

Writes fig03.png ... fig17.png (one map per (J2, Ixx/m) case, numbering in
``runtime.wang_gui_xu.constants``), overview.png (5 x 3 grid: rows J2 in the order of Eq. (41), columns
Ixx/m in the order of (43)) and stable_fraction.csv.

Axes as in the paper ("plotted on the sigma_y - sigma_x plane"; the Lagrange region is
"the isosceles right triangle region in the first quadrant ... below the straight line
sigma_y - sigma_x = 0"): sigma_y horizontal, sigma_x vertical.  Stable points are filled;
non-physical points (if any; none inside the open square, see ``runtime.wang_gui_xu.inertia``) are
hatched grey; the classical Lagrange region I and DeBra-Delp region II of Eq. (45) are
drawn as contour lines of the generated ``lagrange_region`` / ``debra_delp_region`` on a
finer grid.

Output is deterministic: Agg backend, fixed DPI and size, PNG metadata without the
matplotlib version (``metadata={'Software': None}``; Agg writes no date).
"""
from __future__ import annotations

import argparse
import csv
import sys
import time
from pathlib import Path

from .. import figure_style  # noqa: E402  (selects the Agg backend)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from . import constants as C  # noqa: E402
from .maps import TABLE_COLUMNS, load_backend, cell_centres, resolve_backend, stable_fraction_table  # noqa: E402

FIGSIZE = (5.6, 5.2)
OVERVIEW_FIGSIZE = (10.5, 16.5)
STABLE_COLOR = "#2c7bb6"
LAGRANGE_STYLE = dict(colors="#d7191c", linewidths=1.4, linestyles="solid")
DEBRA_STYLE = dict(colors="#fdae61", linewidths=1.4, linestyles="dashed")


def classical_fine(classical_mod, n_fine=801):
    """(axis, lagrange, debra_delp) masks on an n_fine cell-centre grid, [i_x, i_y]."""
    ax1 = cell_centres(n_fine)
    sx, sy = np.meshgrid(ax1, ax1, indexing="ij")
    return (ax1, np.asarray(classical_mod.lagrange_region(sx, sy), float),
            np.asarray(classical_mod.debra_delp_region(sx, sy), float))


def draw_map(ax, smap, fine, small=False):
    """Draw one ``StabilityMap`` on a matplotlib axes (sigma_y horizontal, sigma_x vertical)."""
    h = 0.5 * (smap.axis[1] - smap.axis[0]) if smap.n > 1 else 1.0
    lo, hi = smap.axis[0] - h, smap.axis[-1] + h
    ext = (lo, hi, lo, hi)
    # rows = sigma_x (vertical), columns = sigma_y (horizontal): imshow draws [row, col]
    ax.imshow(np.where(smap.stable, 1.0, np.nan), origin="lower", extent=ext,
              cmap=ListedColormap([STABLE_COLOR]), vmin=0, vmax=1,
              interpolation="nearest", aspect="equal")
    nonphys = ~smap.physical
    if nonphys.any():
        ax.contourf(smap.axis, smap.axis, nonphys.astype(float), levels=[0.5, 1.5],
                    colors=["0.8"], hatches=["////"])
    fax, lag, deb = fine
    if lag.any():
        ax.contour(fax, fax, lag, levels=[0.5], **LAGRANGE_STYLE)
    if deb.any():
        ax.contour(fax, fax, deb, levels=[0.5], **DEBRA_STYLE)
    for f, mask in (("I", lag), ("II", deb)):
        if mask.any():
            sxm, sym = np.meshgrid(fax, fax, indexing="ij")
            w = mask > 0.5
            ax.text(sym[w].mean(), sxm[w].mean(), f, ha="center", va="center",
                    fontsize=7 if small else 10, color="k", fontweight="bold")
    ax.axhline(0.0, color="0.5", lw=0.5)
    ax.axvline(0.0, color="0.5", lw=0.5)
    ax.plot([lo, hi], [lo, hi], color="0.6", lw=0.5, ls=":")
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    if (lo, hi) == (-1.0, 1.0):
        ax.set_xticks([-1, -0.5, 0, 0.5, 1])
        ax.set_yticks([-1, -0.5, 0, 0.5, 1])
    if not small:
        ax.set_xlabel(r"$\sigma_y = (I_{zz}-I_{xx})/I_{yy}$")
        ax.set_ylabel(r"$\sigma_x = (I_{zz}-I_{yy})/I_{xx}$")


def _title(fig, smap):
    return (f"Figure {fig}: $J_2$ = {smap.J2:g}, $I_{{xx}}/m$ = {smap.Ixx_over_m:.0e} m$^2$\n"
            f"stable {100 * smap.stable_fraction:.1f}% of physical points "
            f"(classical {100 * smap.classical_fraction:.1f}%), n = {smap.n}")


def _legend_handles(nonphysical=True):
    h = [Patch(color=STABLE_COLOR, label="linearly stable, (39)-(40)"),
            Line2D([], [], color=LAGRANGE_STYLE["colors"], lw=1.4, label="Lagrange region I, (45)"),
            Line2D([], [], color=DEBRA_STYLE["colors"], lw=1.4, ls="--",
                   label="DeBra-Delp region II, (45)")]
    if nonphysical:
        h.append(Patch(facecolor="0.8", hatch="////", label="non-physical"))
    return h


def save_figure(path, smap, fig, fine, title=None):
    """Write one map as a PNG (deterministic); ``title`` defaults to the paper's figure caption
    line for figure number ``fig``."""
    f, ax = plt.subplots(figsize=FIGSIZE)
    draw_map(ax, smap, fine)
    ax.set_title(title if title is not None else _title(fig, smap))
    ax.legend(handles=_legend_handles((~smap.physical).any()), loc="upper left", fontsize=7, framealpha=0.9)
    f.tight_layout()
    figure_style.save(f, path)


def save_overview(path, maps_by_fig, fine):
    """5 x 3 grid of all maps: rows J2 (order of (41)), columns Ixx/m (order of (43))."""
    nr, nc = len(C.J2_VALUES), len(C.IXX_OVER_M_VALUES)
    f, axes = plt.subplots(nr, nc, figsize=OVERVIEW_FIGSIZE, sharex=True, sharey=True)
    for i, J2 in enumerate(C.J2_VALUES):
        for j, a in enumerate(C.IXX_OVER_M_VALUES):
            fig = C.figure_number(J2, a)
            ax = axes[i, j]
            smap = maps_by_fig[fig]
            draw_map(ax, smap, fine, small=True)
            ax.set_title(f"Fig. {fig}: $J_2$={J2:g}, $I_{{xx}}/m$={a:.0e}\n"
                         f"stable {100 * smap.stable_fraction:.1f}%", fontsize=8)
            if i == nr - 1:
                ax.set_xlabel(r"$\sigma_y$")
            if j == 0:
                ax.set_ylabel(r"$\sigma_x$")
    anyn = any((~m.physical).any() for m in maps_by_fig.values())
    f.legend(handles=_legend_handles(anyn), loc="lower center", ncol=4, fontsize=8)
    f.tight_layout(rect=(0, 0.025, 1, 1))
    figure_style.save(f, path)


def write_csv(path, rows):
    """stable_fraction.csv with columns ``TABLE_COLUMNS`` (fixed formatting)."""
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(TABLE_COLUMNS)
        for r in rows:
            w.writerow([r["figure"], f"{r['J2']:g}", f"{r['Ixx_over_m']:.0e}", r["n"],
                        f"{r['stable_fraction']:.6f}", f"{r['classical_fraction']:.6f}",
                        f"{r['agreement_with_classical']:.6f}"])


def main(argv=None):
    """Command-line entry point; returns 0 on success."""
    p = argparse.ArgumentParser(prog="python -m runtime.wang_gui_xu.figures", description=__doc__.split("\n")[0])
    p.add_argument("--out", default="build/figures", help="output directory")
    p.add_argument("--n", type=int, default=201, help="grid points per axis (cell centres)")
    p.add_argument("--backend", choices=("python", "c"), default="python")
    p.add_argument("--n-fine", type=int, default=801,
                   help="grid for the classical-region contour lines")
    p.add_argument("--figures", type=int, nargs="+", default=None, metavar="N",
                   help="only these figures (numbers 3-17); the overview needs all of them")
    args = p.parse_args(argv)

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    figure_style.apply()
    kern = load_backend(args.backend)
    _, _, classical_mod = resolve_backend(kern)
    fine = classical_fine(classical_mod, args.n_fine)
    t0 = time.perf_counter()
    maps_by_fig = {}

    def progress(fig, smap):
        path = out / f"fig{fig:02d}.png"
        save_figure(path, smap, fig, fine)
        maps_by_fig[fig] = smap
        c = smap.counts
        note = ""
        if c["inside_planet"]:
            note = f"; R_e < a_E at {c['inside_planet']}/{c['physical']} points"
        if c["no_root"]:
            note += f"; no root of (17) at {c['no_root']} points"
        print(f"[{time.perf_counter() - t0:7.1f}s] fig{fig:02d} J2={smap.J2:g} "
              f"Ixx/m={smap.Ixx_over_m:.0e}: stable {100 * smap.stable_fraction:.2f}% "
              f"(classical {100 * smap.classical_fraction:.2f}%, agreement "
              f"{100 * smap.agreement_with_classical:.2f}%){note} -> {path}", flush=True)

    rows = stable_fraction_table(n=args.n, backend=kern, progress=progress, figures=args.figures)
    if args.figures is None:
        save_overview(out / "overview.png", maps_by_fig, fine)
        print(f"[{time.perf_counter() - t0:7.1f}s] overview -> {out / 'overview.png'}", flush=True)
    write_csv(out / "stable_fraction.csv", rows)
    print(f"[{time.perf_counter() - t0:7.1f}s] table -> {out / 'stable_fraction.csv'}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
