"""Figures 1-4 of Barkin & Elipe (1994): stationary solutions of the restricted problem.

Usage (from the repository root):

    python -m runtime.barkin_elipe.figures --out build/figures [--n 401] [--n-root 2048]

Writes ``barkin_elipe_fig1.png`` ... ``barkin_elipe_fig4.png`` and
``barkin_elipe_fig_summary.csv`` (columns ``figure, points, stable_fraction``) into the output
directory, one progress line per figure on stdout.

Paper: Yu. V. Barkin, A. Elipe, "Stationary motions of a satellite with sphere of inertia and
their stabilities. Planar motions", Astron. Astrophys. Trans. 5 (1994) 211-232, Sections 3-4:

  Fig. 1  third harmonics, two planes of symmetry (S31 = S33 = 0): psi versus
          c = C31/(30 C33), C33 = 1 > 0 (Section 3.2).
  Fig. 2  third harmonics, one plane of symmetry: curves sin Phi + alpha sin(3 Phi + phi) = 0,
          alpha = 0.1, 0.3, 0.5, 0.7, 0.9 (Eq. 8, Section 3.3).
  Fig. 3  fourth harmonics, two planes of symmetry (S42 = S44 = 0): psi versus
          cc = C42/(28 C44), C44 = 1 > 0 (Eq. 11, Section 4.2).
  Fig. 4  fourth harmonics, one plane of symmetry: curves sin Phi + a~ sin(2 Phi + phi) = 0
          and the region where they are stable, for several a~ (Eq. 12, Section 4.3; the paper
          does not list its values, ``ALPHAS_FIG4`` is our choice).

Every number comes from the generated numpy kernels (``runtime.loader.load_python
("barkin_elipe")``): ``restricted3`` / ``restricted4`` / ``restricted3_reduced`` /
``restricted4_reduced`` return (existence, margin); a point is stationary iff existence = 0
and satisfies the sufficient stability condition (7) iff margin > 0.  No formula of the paper
is re-typed here.

Method: for each value of the horizontal parameter, the existence function is sampled on a
periodic grid of ``n_root`` angles (offset by half a step, so that the Lagrangian angles
0, pi/2, pi, ... fall inside intervals, never on grid points), every sign change is refined
with ``scipy.optimize.brentq``, and the margin is evaluated at each root.  For the drawing,
roots of consecutive parameter values are joined into branches (nearest-neighbour matching;
folds and pitchforks are closed by joining branch ends), and each branch is split into runs
of equal stability: solid = stable, dashed = unstable, as in the paper's captions.  Double
roots exactly at a tangency (a single parameter value) have no sign change and are missed.

Output is deterministic: Agg backend, fixed DPI and size, PNG metadata without the
matplotlib version.
"""
from __future__ import annotations

import argparse
import csv
import math
import numbers
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from .. import figure_style  # noqa: E402  (selects the Agg backend)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from scipy.optimize import brentq  # noqa: E402

from ..loader import load_python  # noqa: E402
from ..validation import InputError

__all__ = ["FigureData", "make_figures", "find_stationary", "trace_branches", "main",
           "C33", "C44", "C_RANGE", "CC_RANGE", "ALPHAS_FIG2", "ALPHAS_FIG4",
           "N_DEFAULT", "N_ROOT_DEFAULT", "FIGURE_KEYS", "SUMMARY_NAME", "png_name"]

TWO_PI = 2.0 * math.pi

#: C33 of Fig. 1 (> 0: the sign under which Section 3.2 and Table 3.1 hold); C31 = 30 c C33.
C33 = 1.0
#: C44 of Fig. 3 (> 0: the sign under which (11) and Section 4.2 hold); C42 = 28 cc C44.
C44 = 1.0
#: horizontal ranges of Fig. 1 (c) and Fig. 3 (cc)
C_RANGE = (-3.0, 5.0)
CC_RANGE = (-4.0, 4.0)
#: alpha of Fig. 2 (caption of Figure 2)
ALPHAS_FIG2 = (0.1, 0.3, 0.5, 0.7, 0.9)
#: alpha~ of Fig. 4 (not stated in the paper; chosen to match Fig. 2)
ALPHAS_FIG4 = (0.1, 0.3, 0.5, 0.7, 0.9)
#: default number of parameter values per curve family, and of root-search grid angles
N_DEFAULT = 401
N_ROOT_DEFAULT = 2048
N_MIN = 10
N_ROOT_MIN = 64

FIGURE_KEYS = ("fig1", "fig2", "fig3", "fig4")
SUMMARY_NAME = "barkin_elipe_fig_summary.csv"
SUMMARY_COLUMNS = ("figure", "points", "stable_fraction")

PAPER = "Barkin & Elipe (1994)"
LINE_COLOR = "k"
STABLE_REGION_COLOR = "#c6dbef"
#: the angle axes extend this far [rad] beyond the period, so that the branches at the ends
#: (psi = +-pi, Phi = 0 = 2 pi) are not cut in half; the periodic images are drawn there
ANGLE_PAD = 0.12


def png_name(key: str) -> str:
    """File name of the PNG of figure ``key`` ("fig1" -> "barkin_elipe_fig1.png")."""
    return f"barkin_elipe_{key}.png"


@dataclass
class FigureData:
    """Stationary solutions behind one figure, one entry per (parameter value, root).

    Attributes
    ----------
    key : "fig1" ... "fig4"
    number : the paper's figure number
    title : plot title
    param_name, root_name : names of the horizontal parameter (c, cc, phi) and of the root
        (psi, Phi)
    param : parameter value of each root
    root : the root, in [root_lo, root_lo + 2 pi)
    margin : stability margin of the generated kernel at the root
    stable : margin > 0 (the sufficient condition (7); margin == 0 counts as not stable)
    existence : the existence function at the root (residual, ~1e-15)
    alpha : alpha (Fig. 2) or alpha~ (Fig. 4) of each root; None for Figs 1 and 3
    root_lo : lower end of the root interval (-pi for psi, 0 for Phi)
    png : path of the written PNG (None until written)
    """

    key: str
    number: int
    title: str
    param_name: str
    root_name: str
    param: np.ndarray
    root: np.ndarray
    margin: np.ndarray
    stable: np.ndarray
    existence: np.ndarray
    alpha: np.ndarray | None = None
    root_lo: float = -math.pi
    png: Path | None = field(default=None)

    @property
    def n_points(self) -> int:
        """Number of stationary solutions found (roots over all parameter values)."""
        return int(self.root.size)

    @property
    def stable_fraction(self) -> float:
        """Fraction of the roots with margin > 0 (nan if there are none)."""
        return float(np.mean(self.stable)) if self.root.size else float("nan")


# ------------------------------------------------------------------------------ validation

def _check_int(name, value, minimum):
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer >= {minimum}, got {value!r}")
    if value < minimum:
        raise InputError(f"{name} must be >= {minimum}, got {value}")
    return int(value)


def _prepare_out_dir(out_dir) -> Path:
    """Create ``out_dir`` (with parents) and check that a file can be written in it."""
    if out_dir is None or (isinstance(out_dir, str) and not out_dir.strip()):
        raise InputError("output directory must be a non-empty path")
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise NotADirectoryError(f"output path {out} exists and is not a directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise PermissionError(f"cannot create output directory {out}: {exc}") from exc
    try:
        with tempfile.NamedTemporaryFile(dir=out, prefix=".be_figures-probe-"):
            pass
    except OSError as exc:
        raise PermissionError(f"output directory {out} is not writable: {exc}") from exc
    return out


# ------------------------------------------------------------------------------ root finding

def find_stationary(kernel, params, *, root_lo=-math.pi, n_root=N_ROOT_DEFAULT, xtol=1e-15):
    """All stationary solutions of a 2 pi-periodic existence function, per parameter value.

    Parameters
    ----------
    kernel : callable ``kernel(x, p) -> (existence, margin)``, broadcasting over numpy arrays
        (a thin wrapper around a generated kernel); 2 pi-periodic in ``x``
    params : 1-D array of parameter values
    root_lo : roots are searched and returned in [root_lo, root_lo + 2 pi)
    n_root : number of sample angles on the circle (sign changes between neighbours are refined)
    xtol : absolute tolerance passed to brentq

    Returns
    -------
    (param, root, existence, margin) : 1-D arrays, one entry per root found, sorted by
    parameter then root.  Roots closer than 1e-10 rad (on the circle) are merged.
    """
    params = np.asarray(params, dtype=float).reshape(-1)
    n_root = _check_int("n_root", n_root, N_ROOT_MIN)
    h = TWO_PI / n_root
    # M + 1 points: the last one is the first shifted by 2 pi, so the intervals cover the circle
    x = root_lo + (np.arange(n_root + 1) + 0.5) * h
    F = np.asarray(kernel(x[None, :], params[:, None])[0], dtype=float)
    F = np.broadcast_to(F, (params.size, n_root + 1))
    out_p, out_r = [], []
    for i, p in enumerate(params):
        f = F[i]
        roots = list(x[:-1][f[:-1] == 0.0])
        idx = np.nonzero(f[:-1] * f[1:] < 0.0)[0]

        def g(t, p=p):
            return float(kernel(t, p)[0])

        for k in idx:
            a, b = float(x[k]), float(x[k + 1])
            fa, fb = g(a), g(b)
            if fa == 0.0:
                r = a
            elif fb == 0.0:
                r = b
            elif fa * fb > 0.0:     # scalar and vector evaluation disagree in sign: |f| ~ 1 ulp
                r = a if abs(fa) <= abs(fb) else b
            else:
                r = brentq(g, a, b, xtol=xtol, rtol=4.0 * np.finfo(float).eps, maxiter=200)
            roots.append(r)
        if not roots:
            continue
        r = np.sort(root_lo + np.mod(np.asarray(roots) - root_lo, TWO_PI))
        r[r >= root_lo + TWO_PI] = root_lo
        r = np.sort(r)
        keep = np.ones(r.size, dtype=bool)
        keep[1:] = np.diff(r) > 1e-10
        if r.size > 1 and (r[0] + TWO_PI - r[-1]) <= 1e-10:
            keep[-1] = False
        r = r[keep]
        out_r.append(r)
        out_p.append(np.full(r.size, p))
    if not out_r:
        e = np.empty(0)
        return e, e.copy(), e.copy(), e.copy()
    param = np.concatenate(out_p)
    root = np.concatenate(out_r)
    ex, margin = kernel(root, param)
    return (param, root, np.broadcast_to(np.asarray(ex, float), root.shape).copy(),
            np.broadcast_to(np.asarray(margin, float), root.shape).copy())


# ------------------------------------------------------------------------------ branch tracing

def _greedy_match(ya, yb, thr):
    """Pairs (i, j) of nearest values of ya and yb, each used once, distance < thr."""
    if ya.size == 0 or yb.size == 0:
        return []
    d = np.abs(ya[:, None] - yb[None, :])
    order = np.argsort(d, axis=None, kind="stable")
    used_a, used_b, pairs = set(), set(), []
    for flat in order:
        i, j = divmod(int(flat), yb.size)
        if d[i, j] >= thr:
            break
        if i in used_a or j in used_b:
            continue
        used_a.add(i)
        used_b.add(j)
        pairs.append((i, j))
    return pairs


def _pair_ends(ys, idx, thr):
    """Join unmatched branch ends within one column pairwise (folds): nearest first."""
    pairs = _greedy_match(ys[idx], ys[idx], thr)
    seen, out = set(), []
    for i, j in pairs:
        a, b = idx[i], idx[j]
        if a == b or a in seen or b in seen:
            continue
        seen.update((a, b))
        out.append((a, b))
    return out


def trace_branches(param, root, stable, *, root_lo=-math.pi, match=0.35, join=0.7, ghost=1.0):
    """Join roots into branches and split them into runs of equal stability (for plotting).

    Roots of consecutive parameter values are matched nearest-first (distance < ``match``);
    a branch that ends (starts) is joined to the nearest root of the next (previous) column
    within ``join`` (pitchfork), else to another ending (starting) branch of the same column
    (fold).  Roots within ``ghost`` of an end of [root_lo, root_lo + 2 pi] are copied across
    it, so that branches run continuously through the edges (the axes clip them).

    Returns a list of ``(p, r, stable)`` runs: coordinate arrays and one bool per run.  An
    edge between a stable and an unstable root is split at its midpoint.
    """
    param = np.asarray(param, float)
    root = np.asarray(root, float)
    stable = np.asarray(stable, bool)
    hi = root_lo + TWO_PI
    lo_g = root < root_lo + ghost
    hi_g = root > hi - ghost
    P = np.concatenate([param, param[lo_g], param[hi_g]])
    R = np.concatenate([root, root[lo_g] + TWO_PI, root[hi_g] - TWO_PI])
    S = np.concatenate([stable, stable[lo_g], stable[hi_g]])
    cols = np.unique(P)
    col_nodes = []
    for c in cols:
        ids = np.nonzero(P == c)[0]
        col_nodes.append(ids[np.argsort(R[ids], kind="stable")])
    edges = set()

    def add(a, b):
        if a != b:
            edges.add((min(a, b), max(a, b)))

    for j in range(len(cols) - 1):
        A, B = col_nodes[j], col_nodes[j + 1]
        pairs = _greedy_match(R[A], R[B], match)
        for i, k in pairs:
            add(A[i], B[k])
        ma = {i for i, _ in pairs}
        mb = {k for _, k in pairs}
        ends = [i for i in range(A.size) if i not in ma]
        starts = [k for k in range(B.size) if k not in mb]
        lone = []
        for i in ends:
            d = np.abs(R[B] - R[A[i]]) if B.size else np.empty(0)
            if d.size and d.min() < join:
                add(A[i], B[int(np.argmin(d))])
            else:
                lone.append(A[i])
        for a, b in _pair_ends(R, np.asarray(lone, int), join):
            add(a, b)
        lone = []
        for k in starts:
            d = np.abs(R[A] - R[B[k]]) if A.size else np.empty(0)
            if d.size and d.min() < join:
                add(B[k], A[int(np.argmin(d))])
            else:
                lone.append(B[k])
        for a, b in _pair_ends(R, np.asarray(lone, int), join):
            add(a, b)

    adj = {}
    for a, b in sorted(edges):
        adj.setdefault(a, []).append(b)
        adj.setdefault(b, []).append(a)
    visited = set()
    chains = []

    def walk(start, nxt):
        path = [start, nxt]
        visited.add((min(start, nxt), max(start, nxt)))
        prev, cur = start, nxt
        while len(adj[cur]) == 2:
            cand = adj[cur][0] if adj[cur][1] == prev else adj[cur][1]
            e = (min(cur, cand), max(cur, cand))
            if e in visited:
                break
            visited.add(e)
            path.append(cand)
            prev, cur = cur, cand
        return path

    for node in sorted(adj):
        if len(adj[node]) != 2:
            for nb in adj[node]:
                if (min(node, nb), max(node, nb)) not in visited:
                    chains.append(walk(node, nb))
    for node in sorted(adj):                       # closed loops
        for nb in adj[node]:
            if (min(node, nb), max(node, nb)) not in visited:
                chains.append(walk(node, nb))

    runs = []
    for path in chains:
        cur_p, cur_r, cur_s = [P[path[0]]], [R[path[0]]], bool(S[path[0]])
        for a, b in zip(path[:-1], path[1:]):
            if bool(S[b]) == cur_s and bool(S[a]) == cur_s:
                cur_p.append(P[b])
                cur_r.append(R[b])
                continue
            if bool(S[a]) != cur_s:                 # cannot happen, kept for safety
                runs.append((np.array(cur_p), np.array(cur_r), cur_s))
                cur_p, cur_r, cur_s = [P[a]], [R[a]], bool(S[a])
            mp, mr = 0.5 * (P[a] + P[b]), 0.5 * (R[a] + R[b])
            cur_p.append(mp)
            cur_r.append(mr)
            runs.append((np.array(cur_p), np.array(cur_r), cur_s))
            cur_p, cur_r, cur_s = [mp, P[b]], [mr, R[b]], bool(S[b])
        if len(cur_p) > 1:
            runs.append((np.array(cur_p), np.array(cur_r), cur_s))
    return runs


# ------------------------------------------------------------------------------ plotting

def _angle_ticks(ax, lo, axis="y", step=0.5):
    """Ticks at multiples of step*pi on [lo, lo + 2 pi], labelled as fractions of pi."""
    ks = np.arange(0, int(round(2.0 / step)) + 1)
    vals = lo + ks * step * math.pi
    labels = []
    for v in vals:
        q = v / math.pi
        if abs(q) < 1e-12:
            labels.append("0")
        elif abs(q - round(q)) < 1e-12:
            n = int(round(q))
            labels.append(r"$\pi$" if n == 1 else r"$-\pi$" if n == -1 else rf"${n}\pi$")
        else:
            n2 = int(round(2 * q))
            labels.append(rf"${'-' if n2 < 0 else ''}{abs(n2) if abs(n2) != 1 else ''}\pi/2$")
    if axis == "y":
        ax.set_yticks(vals, labels)
    else:
        ax.set_xticks(vals, labels)


def _draw_runs(ax, runs, color=LINE_COLOR, swap=False, lw=1.3, label=None):
    first = True
    for p, r, s in runs:
        xs, ys = (r, p) if swap else (p, r)
        style = dict(ls="-") if s else dict(ls="--", dashes=(4, 2.5))
        ax.plot(xs, ys, color=color, lw=lw, solid_capstyle="butt",
                label=label if (first and label) else None, **style)
        first = False


def _stability_handles(extra=()):
    return list(extra) + [
        Line2D([], [], color=LINE_COLOR, lw=1.3, ls="-", label="stable (margin > 0)"),
        Line2D([], [], color=LINE_COLOR, lw=1.3, ls="--", dashes=(4, 2.5),
               label="unstable (margin < 0)")]


def _period_lines(ax, lo, axis="y"):
    """Thin grey lines at both ends of the period [lo, lo + 2 pi]."""
    for v in (lo, lo + TWO_PI):
        (ax.axhline if axis == "y" else ax.axvline)(v, color="0.55", lw=0.6, zorder=0)


def _plot_bifurcation(d: FigureData, path, xlabel, vlines, note):
    f, ax = plt.subplots(figsize=(6.4, 5.2))
    runs = trace_branches(d.param, d.root, d.stable, root_lo=d.root_lo)
    _draw_runs(ax, runs)
    for v in vlines:
        ax.axvline(v, color="0.6", lw=0.6, ls=":")
    _period_lines(ax, d.root_lo, "y")
    ax.set_xlim(d.param.min(), d.param.max())
    ax.set_ylim(d.root_lo - ANGLE_PAD, d.root_lo + TWO_PI + ANGLE_PAD)
    _angle_ticks(ax, d.root_lo, "y", 0.5)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(r"stationary angle $\psi$ [rad]")
    ax.set_title(d.title + "\n" + note)
    ax.grid(True, color="0.9", lw=0.5)
    f.legend(handles=_stability_handles(), loc="lower center", ncol=2, fontsize=8)
    f.tight_layout(rect=(0, 0.05, 1, 1))
    figure_style.save(f, path)


def _alpha_colors(alphas):
    cmap = plt.get_cmap("viridis")
    k = max(len(alphas) - 1, 1)
    return [cmap(0.05 + 0.85 * i / k) for i in range(len(alphas))]


def _plot_fig2(d: FigureData, path, alphas):
    f, ax = plt.subplots(figsize=(7.8, 6.2))
    colors = _alpha_colors(alphas)
    handles = []
    for a, col in zip(alphas, colors):
        m = d.alpha == a
        runs = trace_branches(d.param[m], d.root[m], d.stable[m], root_lo=d.root_lo)
        _draw_runs(ax, runs, color=col, swap=True, lw=1.2)
        handles.append(Line2D([], [], color=col, lw=2.0, label=rf"$\alpha$ = {a:g}"))
    _period_lines(ax, d.root_lo, "x")
    ax.set_xlim(d.root_lo - ANGLE_PAD, d.root_lo + TWO_PI + ANGLE_PAD)
    ax.set_ylim(d.param.min(), d.param.max())
    _angle_ticks(ax, d.root_lo, "x", 0.5)
    _angle_ticks(ax, float(d.param.min()), "y", 0.5)
    ax.set_xlabel(r"$\Phi = \psi + \phi_1$ [rad]")
    ax.set_ylabel(r"$\phi = \phi_3 - 3\phi_1$ [rad]")
    ax.set_title(d.title)
    ax.grid(True, color="0.9", lw=0.5)
    ax.legend(handles=_stability_handles(handles), loc="upper left", bbox_to_anchor=(1.01, 1.0),
              fontsize=8, framealpha=0.92)
    f.tight_layout()
    figure_style.save(f, path)


def _plot_fig4(d: FigureData, path, alphas, be, n_region=241):
    ncol = 3
    nrow = int(math.ceil((len(alphas) + 1) / ncol))
    f, axes = plt.subplots(nrow, ncol, figsize=(11.0, 3.7 * nrow + 0.4), sharex=True,
                           sharey=True, squeeze=False)
    colors = _alpha_colors(alphas)
    lo = d.root_lo
    Phi = np.linspace(lo - ANGLE_PAD, lo + TWO_PI + ANGLE_PAD, n_region)
    phi = np.linspace(float(d.param.min()), float(d.param.max()), n_region)
    PP, pp = np.meshgrid(Phi, phi)     # margin is 2 pi-periodic: the pad is its image
    flat = axes.ravel()
    for i, (a, col) in enumerate(zip(alphas, colors)):
        ax = flat[i]
        _, margin = be.restricted4_reduced(PP, pp, a)
        margin = np.asarray(margin, dtype=float)
        if margin.max() > 0:
            ax.contourf(PP, pp, margin, levels=[0.0, margin.max() + 1.0],
                        colors=[STABLE_REGION_COLOR])
        m = d.alpha == a
        runs = trace_branches(d.param[m], d.root[m], d.stable[m], root_lo=lo)
        _draw_runs(ax, runs, color=LINE_COLOR, swap=True, lw=1.2)
        _draw_runs(flat[len(alphas)], runs, color=col, swap=True, lw=1.1)
        ax.set_title(rf"$\tilde\alpha$ = {a:g}: {int(m.sum())} roots, "
                     f"{100 * np.mean(d.stable[m]):.0f}% stable", fontsize=8)
    flat[len(alphas)].set_title(r"all $\tilde\alpha$", fontsize=8)
    flat[len(alphas)].legend(
        handles=[Line2D([], [], color=c, lw=2.0, label=rf"$\tilde\alpha$ = {a:g}")
                 for a, c in zip(alphas, colors)], fontsize=7, loc="upper right",
        framealpha=0.92)
    for ax in flat[len(alphas) + 1:]:
        ax.set_visible(False)
    for k, ax in enumerate(flat[:len(alphas) + 1]):
        _period_lines(ax, lo, "x")
        ax.set_xlim(lo - ANGLE_PAD, lo + TWO_PI + ANGLE_PAD)
        ax.set_ylim(phi[0], phi[-1])
        _angle_ticks(ax, lo, "x", 0.5)
        _angle_ticks(ax, float(phi[0]), "y", 0.5)
        ax.grid(True, color="0.9", lw=0.5)
        if k % ncol == 0:
            ax.set_ylabel(r"$\phi = \phi_4 - 2\phi_2$ [rad]")
        if k >= len(flat) - ncol or k + ncol > len(alphas):
            ax.set_xlabel(r"$\Phi = 2\psi + \phi_2$ [rad]")
            ax.tick_params(labelbottom=True)
    f.suptitle(d.title, fontsize=10)
    f.legend(handles=[
        Patch(color=STABLE_REGION_COLOR, label=r"margin $-(\cos\Phi + 2\tilde\alpha\cos(2\Phi+\phi)) > 0$"),
        Line2D([], [], color=LINE_COLOR, lw=1.3, ls="-", label="stable solutions"),
        Line2D([], [], color=LINE_COLOR, lw=1.3, ls="--", dashes=(4, 2.5),
               label="unstable solutions")],
        loc="lower center", ncol=3, fontsize=8)
    f.tight_layout(rect=(0, 0.04, 1, 0.97))
    figure_style.save(f, path)


# ------------------------------------------------------------------------------ figures

def _fig1(be, n, n_root):
    c = np.linspace(*C_RANGE, n)

    def kern(psi, c):
        return be.restricted3(psi, 30.0 * c * C33, 0.0, C33, 0.0)

    p, r, ex, mg = find_stationary(kern, c, root_lo=-math.pi, n_root=n_root)
    return FigureData("fig1", 1, f"{PAPER}, Figure 1: third harmonics, two planes of symmetry\n"
                      r"($S_{3,1} = S_{3,3} = 0$, $C_{3,3} = 1 > 0$): stationary $\psi$ versus $c$",
                      "c", "psi", p, r, mg, mg > 0.0, ex, None, -math.pi)


def _fig3(be, n, n_root):
    cc = np.linspace(*CC_RANGE, n)

    def kern(psi, cc):
        return be.restricted4(psi, 28.0 * cc * C44, 0.0, C44, 0.0)

    p, r, ex, mg = find_stationary(kern, cc, root_lo=-math.pi, n_root=n_root)
    return FigureData("fig3", 3, f"{PAPER}, Figure 3: fourth harmonics, two planes of symmetry\n"
                      r"($S_{4,2} = S_{4,4} = 0$, $C_{4,4} = 1 > 0$): stationary $\psi$ versus $cc$",
                      "cc", "psi", p, r, mg, mg > 0.0, ex, None, -math.pi)


def _reduced(key, number, title, kernel, alphas, n, n_root):
    phi = np.linspace(0.0, TWO_PI, n)
    parts = []
    for a in alphas:
        def kern(Phi, phi, a=a):
            return kernel(Phi, phi, a)
        p, r, ex, mg = find_stationary(kern, phi, root_lo=0.0, n_root=n_root)
        parts.append((p, r, ex, mg, np.full(r.size, a)))
    p, r, ex, mg, al = (np.concatenate(x) for x in zip(*parts))
    return FigureData(key, number, title, "phi", "Phi", p, r, mg, mg > 0.0, ex, al, 0.0)


def make_figures(out_dir, n=N_DEFAULT, *, n_root=N_ROOT_DEFAULT, verbose=True, be=None):
    """Compute and write Figures 1-4 of Barkin & Elipe (1994) and the summary CSV.

    Parameters
    ----------
    out_dir : output directory (created if missing; must be writable)
    n : number of parameter values per curve family (c, cc, phi grids), integer >= 10
    n_root : number of sample angles for the root search on [0, 2 pi), integer >= 64
    verbose : print one progress line per figure to stdout
    be : the generated module (default ``load_python("barkin_elipe")``)

    Returns
    -------
    dict {"fig1": FigureData, ..., "fig4": FigureData}; each holds the arrays ``param``,
    ``root``, ``margin``, ``stable`` (and ``alpha`` for Figs 2 and 4) and the ``png`` path.
    The summary CSV is ``out_dir / SUMMARY_NAME``.

    Raises TypeError / ValueError for a bad ``n`` or ``n_root``, NotADirectoryError or
    PermissionError for an unusable ``out_dir``, FileNotFoundError if the generated module
    is missing (run ``make derive``).
    """
    n = _check_int("n", n, N_MIN)
    n_root = _check_int("n_root", n_root, N_ROOT_MIN)
    out = _prepare_out_dir(out_dir)
    if be is None:
        be = load_python("barkin_elipe")
    figure_style.apply()
    t0 = time.perf_counter()
    result = {}

    def done(d):
        d.png = out / png_name(d.key)
        result[d.key] = d
        if verbose:
            print(f"[{time.perf_counter() - t0:6.1f}s] Fig. {d.number}: {d.n_points} solution "
                  f"points, {100 * d.stable_fraction:.1f}% stable -> {d.png}", flush=True)

    d = _fig1(be, n, n_root)
    _plot_bifurcation(d, out / png_name("fig1"), r"$c = C_{3,1}/(30\,C_{3,3})$", (-1.0, 3.0),
                      r"$\psi = 0, \pi$ for all $c$;  $\sin\psi = \pm\frac{1}{2}\sqrt{3-c}$"
                      r" for $-1 \leq c \leq 3$ (Section 3.2)")
    done(d)

    d = _reduced("fig2", 2, f"{PAPER}, Figure 2: third harmonics, one plane of symmetry\n"
                 r"$\sin\Phi + \alpha\sin(3\Phi+\phi) = 0$, stable where "
                 r"$\cos\Phi + 3\alpha\cos(3\Phi+\phi) < 0$ (Eq. 8)",
                 be.restricted3_reduced, ALPHAS_FIG2, n, n_root)
    _plot_fig2(d, out / png_name("fig2"), ALPHAS_FIG2)
    done(d)

    d = _fig3(be, n, n_root)
    _plot_bifurcation(d, out / png_name("fig3"), r"$cc = C_{4,2}/(28\,C_{4,4})$", (-2.0, 2.0),
                      r"$\psi = 0, \pm\pi/2, \pm\pi$ for all $cc$;  $\cos 2\psi = cc/2$"
                      r" for $|cc| \leq 2$ (Eq. 11)")
    done(d)

    d = _reduced("fig4", 4, f"{PAPER}, Figure 4: fourth harmonics, one plane of symmetry: "
                 r"$\sin\Phi + \tilde\alpha\sin(2\Phi+\phi) = 0$, stable where "
                 r"$\cos\Phi + 2\tilde\alpha\cos(2\Phi+\phi) < 0$ (Eq. 12)",
                 be.restricted4_reduced, ALPHAS_FIG4, n, n_root)
    _plot_fig4(d, out / png_name("fig4"), ALPHAS_FIG4, be)
    done(d)

    with open(out / SUMMARY_NAME, "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(SUMMARY_COLUMNS)
        for key in FIGURE_KEYS:
            dd = result[key]
            w.writerow([key, dd.n_points, f"{dd.stable_fraction:.6f}"])
    return result


def main(argv=None):
    """Command-line entry point; returns 0 on success, 2 on bad arguments."""
    p = argparse.ArgumentParser(prog="python -m runtime.barkin_elipe.figures",
                                description=__doc__.split("\n")[0])
    p.add_argument("--out", required=True, help="output directory (created if missing)")
    p.add_argument("--n", type=int, default=N_DEFAULT,
                   help=f"parameter values per curve family (>= {N_MIN}, default {N_DEFAULT})")
    p.add_argument("--n-root", type=int, default=N_ROOT_DEFAULT,
                   help=f"sample angles of the root search (>= {N_ROOT_MIN}, "
                        f"default {N_ROOT_DEFAULT})")
    args = p.parse_args(argv)
    try:
        make_figures(args.out, args.n, n_root=args.n_root)
    except (TypeError, ValueError, NotADirectoryError, PermissionError) as exc:
        p.error(str(exc))
    print(f"summary -> {Path(args.out) / SUMMARY_NAME}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
