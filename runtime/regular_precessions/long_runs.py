"""Long integrations of the unreduced equations from small deviations of the regular precessions
(issue 15, check (d)): EVIDENCE, NOT PROOF.

A finite integration can neither prove Lyapunov stability (the motion may leave after the last
step; Arnold diffusion is not excluded by 10^4 orbits) nor instability (a departure could be an
integration artefact); it only shows whether the motion agrees with the verdicts of
runtime.regular_precessions.verdict.  The figure's title says so.

What is integrated
------------------
The unreduced rigid-body equations of runtime/regular_precessions/dynamics.py (state y = (w,
gamma = e_r, eta = e_n) in body components, no chart, no reduction; time unit 1/omega0, one orbit
= 2 pi), rewritten with scalar arithmetic for speed (``scalar_rhs``: the same expressions,
simplified exactly for A = B = 1, C = alpha; tests/regular_precessions/test_dynamics.py checks it
against dynamics.rhs to rounding).  The start is dynamics.precession_state(family, alpha, beta,
deviation = ((tilt, tilt)/sqrt 2, 0)): the symmetry axis tilted by ``tilt`` rad from the
precession's axis s0 (fixed in the orbital frame), the spin r0 = w.s = beta unchanged (so the
motion stays on the reduced problem's level p_phi = alpha beta), no rate perturbation.
Integrator: DOP853 (the compiled one of scipy.integrate.ode, ``rtol`` = ``atol`` = 1e-12 by default);
at every accepted step the deviation angle(s(t), s0) (atan2 of |s x s0| and s.s0: accurate at
small angles) and the Jacobi integral's change J(y) - J(y0) are recorded.  A run stops at
``orbits`` orbits, or when the deviation reaches ``stop`` (1 rad: the axis has left the
neighbourhood of the precession; after that the deviation is O(1) and says nothing more).  The
departure time is the first time the deviation reaches ``departure`` (0.1 rad = 100 x the tilt).

Points (``POINTS``): two per region, across the families: energy (Dirichlet: the Hessian is
definite), gyroscopic Kovalev-Savchenko stable (the Hessian indefinite, no resonance of order
<= 4, D0 != 0), and linearly unstable (one with a real pair of eigenvalues, fast departure; one
just past the Krein collision of the cylindrical family at alpha = (3 sqrt 5 - 5)/2 = 0.8541,
beta = 1: a slow oscillatory departure, Re lambda = 0.083; its motion then stays within 0.29
rad, a bounded nonlinear oscillation 285 times the tilt: not Lyapunov stable, and not stopped by
``stop``).  Their regions are the verdict's, computed here (not assumed).

Output: rp_long_runs.png (per point, against time in orbits, log-log: the running maximum of the
deviation, thick, labelled with the point's region and verdict, and its envelope, the maximum over
log-spaced time bins, thin) and
rp_long_runs.csv (one row per point: point, family, alpha, beta, region, stable, max_deviation
[rad], t_departure [orbits] (empty if none), orbits_run, max_jacobi_error, steps).

    python -m runtime.regular_precessions.long_runs --out build/figures [--orbits 10000]

Cost (measured, rtol 1e-12): 1.0e3 - 3.5e3 DOP853 steps per 100 orbits per point that stays near
its precession; 10^4 orbits of the six points: 84 s on one core of the (shared) development
machine, 1.0e5 - 3.5e5 steps per point (printed per point).  The Jacobi integral drifts by at most
3.6e-9 over 10^4 orbits (G2; rp_long_runs.csv), well below the energy of the 1e-3 rad deviation.
"""
from __future__ import annotations

import argparse
import csv
import dataclasses
import math
import sys
import time
from pathlib import Path
from typing import Optional

import numpy as np

from . import dynamics
from .verdict import verdict

DEFAULT_TILT = 1e-3
DEFAULT_RTOL = 1e-12
DEPARTURE = 0.1
STOP = 1.0
CSV_COLUMNS = ("point", "family", "alpha", "beta", "region", "stable", "max_deviation", "t_departure",
               "orbits_run", "max_jacobi_error", "steps")


@dataclasses.dataclass(frozen=True)
class Point:
    name: str
    family: str
    alpha: float
    beta: float


#: two points per region (module docstring); the regions are checked against the verdict at run time
POINTS = (
    Point("E1", "conical", 1.4, 0.5),            # energy
    Point("E2", "hyperboloidal", 0.5, 0.5),      # energy
    Point("G1", "cylindrical", 0.9, 1.0),        # gyroscopic, Kovalev-Savchenko stable (D0 = -1.61)
    Point("G2", "hyperboloidal", 1.5, 0.3),      # gyroscopic, Kovalev-Savchenko stable (D0 = -9.50)
    Point("U1", "cylindrical", 0.85, 1.0),       # unstable: complex quadruple, Re lambda = 0.083
    Point("U2", "conical", 0.5, 0.5),            # unstable: real pair, lambda = 1.21
)
EXPECTED_REGIONS = {"E1": "energy", "E2": "energy", "G1": "gyroscopic", "G2": "gyroscopic",
                    "U1": "unstable", "U2": "unstable"}


def scalar_rhs(alpha):
    """dynamics.rhs for I = diag(1, 1, alpha) in scalar arithmetic: with u = w - eta (the angular
    velocity relative to the orbital frame)
        w1' = (1 - alpha)(w2 w3 - 3 g2 g3),  w2' = (1 - alpha)(3 g1 g3 - w1 w3),  w3' = 0,
        gamma' = gamma x u,  eta' = eta x w
    (Euler's equations with the gravity-gradient torque divided out by I; gamma x w + eta x gamma
    = gamma x (w - eta))."""
    k = 1.0 - float(alpha)

    def f(t, y):
        w1, w2, w3, g1, g2, g3, e1, e2, e3 = y
        u1, u2, u3 = w1 - e1, w2 - e2, w3 - e3
        return [k * (w2 * w3 - 3.0 * g2 * g3), k * (3.0 * g1 * g3 - w1 * w3), 0.0,
                g2 * u3 - g3 * u2, g3 * u1 - g1 * u3, g1 * u2 - g2 * u1,
                e2 * w3 - e3 * w2, e3 * w1 - e1 * w3, e1 * w2 - e2 * w1]
    return f


def scalar_jacobi(y, alpha):
    """dynamics.jacobi in scalar arithmetic: w.I w/2 - (I w).eta + (3/2) gamma.I gamma."""
    w1, w2, w3, g1, g2, g3, e1, e2, e3 = y
    return (0.5 * (w1 * w1 + w2 * w2 + alpha * w3 * w3) - (w1 * e1 + w2 * e2 + alpha * w3 * e3)
            + 1.5 * (g1 * g1 + g2 * g2 + alpha * g3 * g3))


@dataclasses.dataclass(frozen=True)
class LongRun:
    """One run: the point and its verdict (region, stable, reason), the step times ``t`` [1/omega0],
    the deviation angle ``deviation`` [rad] and ``jacobi_error`` = J(y(t)) - J(y0) at every
    accepted step (t = 0 included), the start ``y0`` and the end state ``y_end``; summary:
    max_deviation, t_departure (first t with deviation >= ``departure``, None if never),
    t_end, stopped (the deviation reached ``stop``), steps, seconds."""
    point: Point
    region: str
    stable: Optional[bool]
    reason: str
    tilt: float
    rtol: float
    t: np.ndarray
    deviation: np.ndarray
    jacobi_error: np.ndarray
    y0: np.ndarray
    y_end: np.ndarray
    max_deviation: float
    t_departure: Optional[float]
    t_end: float
    stopped: bool
    steps: int
    seconds: float

    @property
    def orbits_run(self):
        return self.t_end / (2 * math.pi)

    @property
    def max_jacobi_error(self):
        return float(np.max(np.abs(self.jacobi_error)))


def start_state(family, alpha, beta, tilt=DEFAULT_TILT):
    """(y0, s0): the precession's state with its axis tilted by ``tilt`` rad (module docstring) and
    the precession's axis s0 (orbital components)."""
    d = tilt / math.sqrt(2.0)
    y0 = dynamics.precession_state(family, alpha, beta, deviation=((d, d), np.zeros(3)))
    s0 = dynamics.axis_orbital(dynamics.precession_state(family, alpha, beta))
    return y0, s0


def run(point, orbits, tilt=DEFAULT_TILT, rtol=DEFAULT_RTOL, departure=DEPARTURE, stop=STOP) -> LongRun:
    """Integrate from the tilted precession of ``point`` for ``orbits`` orbits (module docstring)."""
    from scipy.integrate import ode
    v = verdict(point.family, point.alpha, point.beta)
    if v.region == "none":
        raise ValueError(f"{point}: {v.reason}")
    alpha = float(point.alpha)
    y0, s0 = start_state(point.family, alpha, point.beta, tilt)
    x0, x1, x2 = (float(c) for c in s0)
    J0 = scalar_jacobi(y0, alpha)
    ts, devs, jerr = [], [], []

    def record(t, y):
        w1, w2, w3, g1, g2, g3, e1, e2, e3 = y
        sr, st, sn = g3, e1 * g2 - e2 * g1, e3          # s in orbital components: (gamma, tau, eta)_3
        c = sr * x0 + st * x1 + sn * x2
        cx, cy, cz = st * x2 - sn * x1, sn * x0 - sr * x2, sr * x1 - st * x0
        d = math.atan2(math.sqrt(cx * cx + cy * cy + cz * cz), c)
        ts.append(t)
        devs.append(d)
        jerr.append(scalar_jacobi(y, alpha) - J0)
        return -1 if d >= stop else 0

    solver = ode(scalar_rhs(alpha)).set_integrator("dop853", rtol=rtol, atol=rtol, nsteps=2 ** 31 - 1)
    solver.set_solout(record)
    solver.set_initial_value(y0, 0.0)
    t_final = 2 * math.pi * orbits
    t0 = time.perf_counter()
    solver.integrate(t_final)
    seconds = time.perf_counter() - t0
    t, dev, je = np.array(ts), np.array(devs), np.array(jerr)
    stopped = bool(dev[-1] >= stop)
    if not stopped and not solver.successful():
        raise RuntimeError(f"{point}: DOP853 failed (code {solver.get_return_code()}) at t = {solver.t}")
    hit = np.flatnonzero(dev >= departure)
    return LongRun(point, v.region, v.stable, v.reason, float(tilt), float(rtol), t, dev, je, np.asarray(y0),
                   np.asarray(solver.y, dtype=float).copy(), float(dev.max()),
                   float(t[hit[0]]) if hit.size else None, float(t[-1]), stopped, int(t.size - 1), seconds)


def envelope(t, deviation, t_min, t_max, bins=400):
    """(bin right edges, max deviation in each log-spaced bin of [t_min, t_max]); empty bins
    dropped.  The first bin also holds the samples before t_min."""
    edges = np.geomspace(t_min, t_max, bins + 1)
    idx = np.clip(np.searchsorted(edges, t, side="left"), 1, bins)
    out = np.full(bins + 1, np.nan)
    np.fmax.at(out, idx, deviation)
    keep = ~np.isnan(out[1:])
    return edges[1:][keep], out[1:][keep]


def _label(r):
    p = r.point
    what = {"energy": "energy (Dirichlet): stable", "unstable": "linearly unstable"}.get(r.region)
    if what is None:
        what = "gyroscopic: " + ("Kovalev-Savchenko stable" if r.stable else "undecided")
    dep = f", departs at {r.t_departure / (2 * math.pi):.3g} orbits" if r.t_departure is not None else ""
    return (f"{p.name} {p.family} a={p.alpha:g} b={p.beta:g}: {what}; max {r.max_deviation:.2e} rad{dep}")


def draw(path, results, orbits):
    from .. import figure_style
    import matplotlib.pyplot as plt
    figure_style.apply()
    fig, ax = plt.subplots(figsize=(7.2, 4.8))
    styles = {"energy": "-", "gyroscopic": "--", "unstable": ":"}
    colors = ["#08519c", "#6baed6", "#006d2c", "#74c476", "#a50f15", "#fb6a4a"]
    t_min = 1e-2
    for r, col in zip(results, colors):
        to = r.t / (2 * math.pi)
        te, de = envelope(to, r.deviation, t_min, max(orbits, 2 * t_min))
        ax.plot(te, de, "-", color=col, lw=0.5, alpha=0.35)
        running = np.maximum.accumulate(r.deviation)
        k = np.clip(np.searchsorted(to, te, side="right") - 1, 0, to.size - 1)
        ax.plot(te, running[k], styles.get(r.region, "-"), color=col, lw=1.4, label=_label(r))
    tilt = results[0].tilt if results else DEFAULT_TILT
    ax.axhline(tilt, color="0.6", lw=0.6)
    ax.axhline(DEPARTURE, color="0.3", lw=0.6, ls="-.")
    ax.text(t_min * 1.1, DEPARTURE * 1.15, "departure (0.1 rad)", fontsize=6, color="0.3")
    ax.text(t_min * 1.1, tilt * 1.15, "initial tilt", fontsize=6, color="0.4")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(t_min, max(orbits, 2 * t_min))
    ax.set_ylim(tilt / 10, 3.0)
    ax.set_xlabel("time [orbits]")
    ax.set_ylabel("max angle between the symmetry axis and its precession direction [rad]")
    ax.set_title(f"Regular precessions, unreduced equations (DOP853, rtol {results[0].rtol:g}), {orbits:g} orbits "
                 f"from a {tilt:g} rad tilt.\nEVIDENCE, NOT PROOF: a finite integration neither proves nor "
                 f"disproves Lyapunov stability.", fontsize=8)
    ax.legend(fontsize=5.5, loc="upper right", framealpha=0.9)
    figure_style.save(fig, path)


def write_csv(path, results):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(CSV_COLUMNS)
        st = {True: "1", False: "0", None: ""}
        for r in results:
            p = r.point
            w.writerow((p.name, p.family, repr(float(p.alpha)), repr(float(p.beta)), r.region, st[r.stable],
                        f"{r.max_deviation:.6e}",
                        "" if r.t_departure is None else f"{r.t_departure / (2 * math.pi):.6g}",
                        f"{r.orbits_run:.6g}", f"{r.max_jacobi_error:.3e}", r.steps))


def long_runs(out_dir, orbits=10_000, points=POINTS, tilt=DEFAULT_TILT, rtol=DEFAULT_RTOL, log=print):
    """Run every point of ``points`` for ``orbits`` orbits and write rp_long_runs.png and rp_long_runs.csv
    into ``out_dir`` (module docstring); the [LongRun] results.  ``log``: a callable taking one line
    of progress (None: silent)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    results = []
    t0 = time.perf_counter()
    for p in points:
        r = run(p, orbits, tilt, rtol)
        want = EXPECTED_REGIONS.get(p.name) if points is POINTS else None
        if want is not None and r.region != want:
            raise RuntimeError(f"{p}: the verdict is {r.region}, expected {want} ({r.reason})")
        results.append(r)
        if log:
            dep = "" if r.t_departure is None else f", departed at {r.t_departure / (2 * math.pi):.3g} orbits"
            log(f"long_runs {p.name} {p.family} alpha={p.alpha:g} beta={p.beta:g} [{r.region}, stable={r.stable}]: "
                f"{r.orbits_run:.6g} orbits, max deviation {r.max_deviation:.3e} rad{dep}, max |J - J0| "
                f"{r.max_jacobi_error:.2e}, {r.steps} steps, {r.seconds:.1f} s")
    write_csv(out / "rp_long_runs.csv", results)
    draw(out / "rp_long_runs.png", results, orbits)
    if log:
        log(f"long_runs: {len(results)} points x {orbits:g} orbits in {time.perf_counter() - t0:.1f} s "
            f"-> {out / 'rp_long_runs.png'}")
    return results


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m runtime.regular_precessions.long_runs",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="build/figures")
    ap.add_argument("--orbits", type=float, default=10_000)
    a = ap.parse_args(argv)
    long_runs(a.out, a.orbits)
    return 0


if __name__ == "__main__":
    sys.exit(main())
