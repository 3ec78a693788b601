"""Stability maps over the shape square of Eqs. (42)-(44), one per (J2, Ixx/m) case.

For each grid point (sigma_x, sigma_y):
  1. moments from Eq. (42) inverted (``runtime.wang_gui_xu.inertia.inertia_from_sigmas``), Ixx = (Ixx/m) m;
  2. physicality mask (positive moments, triangle inequalities);
  3. R_e from Eq. (17) with the given Omega (``runtime.wang_gui_xu.orbit.solve_Re``, largest root);
  4. linear stability from the generated kernel, criterion (39)-(40) at the equilibrium
     (``linearly_stable(mu, Re, eps, m, Ixx, Iyy, Izz)``; the kernel recomputes Omega_e
     from Eq. (17), consistent with step 3 to rounding);
  5. classical region (45) (corrected: sigma_x sigma_y > 0) from the generated
     ``classical_stable`` / ``lagrange_region`` / ``debra_delp_region``.
Non-physical points, and points where (17) has no positive root, are never evaluated by
the kernel and are reported not stable.

Grid: cell centres sigma_i = -1 + (2 i + 1)/n, i = 0..n-1, on both axes.  This avoids
the singular line sigma_y = 1 of the inversion (and the non-physical edges sigma_x = 1,
corner (-1, -1)); for odd n it contains sigma = 0.  Arrays are indexed [i_x, i_y]:
rows = sigma_x (the paper's vertical axis), columns = sigma_y (horizontal axis), as on
"the sigma_y - sigma_x plane" of the paper (``imshow(..., origin="lower")`` draws them
the paper's way round).
"""
from __future__ import annotations

import types
from dataclasses import dataclass, field

import numpy as np

from . import constants as C
from ..validation import InputError, check_positive, plain, positive_int, real_scalar
from .inertia import inertia_from_sigmas, physical_mask
from .orbit import solve_Re

__all__ = ["StabilityMap", "cell_centres", "stability_map", "stable_fraction_table",
           "resolve_backend", "load_backend", "table_row", "TABLE_COLUMNS"]

TABLE_COLUMNS = ("figure", "J2", "Ixx_over_m", "n", "stable_fraction",
                 "classical_fraction", "agreement_with_classical")


def cell_centres(n: int, lo: float = C.SIGMA_RANGE[0], hi: float = C.SIGMA_RANGE[1]):
    """n cell centres of [lo, hi]: lo + (hi - lo)(2 i + 1)/(2 n), i = 0..n-1."""
    n = positive_int("n", n)
    lo, hi = real_scalar("lo", lo), real_scalar("hi", hi)
    if not lo < hi:
        raise InputError(f"the range must have lo < hi, got lo = {plain(lo)}, hi = {plain(hi)}")
    return lo + (hi - lo) * (2.0 * np.arange(n) + 1.0) / (2.0 * n)


@dataclass
class StabilityMap:
    """One stability map.  2-D arrays have shape (n, n), indexed [i_x, i_y].

    sigma_x, sigma_y : 2-D grids of Eq. (42) (dimensionless); ``axis`` the 1-D cell centres
    Ixx, Iyy, Izz    : moments [kg m^2];  Re : equilibrium radius [m] (NaN if unphysical
                       or no root of (17))
    physical         : moments physical (``runtime.wang_gui_xu.inertia.physical_mask``)
    has_root         : (17) has a positive root (subset of physical)
    stable           : criterion (39)-(40) holds (subset of has_root)
    classical, lagrange, debra_delp : classical region (45) and its parts I and II
    stable_fraction, classical_fraction : counts over the physical points
    agreement_with_classical : fraction of physical points where stable == classical
    counts           : dict of integer counts
    """
    J2: float
    Ixx_over_m: float
    n: int
    backend: str
    mu: float
    a_E: float
    Omega: float
    m: float
    axis: np.ndarray
    sigma_x: np.ndarray
    sigma_y: np.ndarray
    Ixx: np.ndarray
    Iyy: np.ndarray
    Izz: np.ndarray
    Re: np.ndarray
    physical: np.ndarray
    has_root: np.ndarray
    stable: np.ndarray
    classical: np.ndarray
    lagrange: np.ndarray
    debra_delp: np.ndarray
    stable_fraction: float
    classical_fraction: float
    agreement_with_classical: float
    counts: dict = field(default_factory=dict)

    @property
    def eps(self) -> float:
        """epsilon = J2 a_E^2 [m^2]."""
        return C.eps_of_J2(self.J2, self.a_E)

    @property
    def figure(self):
        """Paper figure number (3..17) if this is one of the 15 case-study maps, else None."""
        try:
            if (self.mu, self.a_E, self.Omega) != (C.GM1, C.A_E, C.OMEGA_E):
                return None
            return C.figure_number(self.J2, self.Ixx_over_m)
        except ValueError:
            return None


#: Points per call of a numpy kernel: a few hundred temporaries of this size stay in cache,
#: ~2x faster than one call on a whole 40401-point map (`make bench`, diagnostics).
NUMPY_BLOCK = 16384


def blocked(fn, block=NUMPY_BLOCK):
    """Elementwise numpy kernel ``fn(*arrays)`` -> the same function evaluated on blocks of
    ``block`` points of the broadcast, flattened inputs (same results, less memory traffic)."""
    def run(*args):
        arrs = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in args))
        shape = arrs[0].shape
        flat = [a.reshape(-1) for a in arrs]
        n = flat[0].size
        if n <= block:
            return np.asarray(fn(*arrs))
        parts = [np.asarray(fn(*(a[i:i + block] for a in flat))) for i in range(0, n, block)]
        return np.concatenate(parts).reshape(shape)
    run.__doc__ = f"{fn.__name__} evaluated in blocks of {block} points."
    return run


def resolve_backend(backend):
    """Return (label, stable_fn, classical_module) for ``backend``:
    "python" (generated numpy module), "c" (compiled C library, classical region from the
    numpy module), or an already loaded kernel object (module or ``CKernels``)."""
    from .ckernels import load_c, load_python
    if isinstance(backend, str):
        if backend == "python":
            mod = load_python()
            return "python", blocked(mod.linearly_stable), mod
        if backend == "c":
            ck = load_c()
            return "c", ck.linearly_stable_n, load_python()
        raise InputError(f"backend must be 'python' or 'c', got {backend!r}")
    from .ckernels import CKernels
    fn = getattr(backend, "linearly_stable_n", None) or blocked(backend.linearly_stable)
    # the classical region broadcasts in the numpy module (the C front end's scalar forms do not)
    classical = backend if hasattr(backend, "classical_stable") and not isinstance(backend, CKernels) else load_python()
    label = ("c" if isinstance(backend, CKernels) else
             "python" if isinstance(backend, types.ModuleType) else type(backend).__name__)
    return label, fn, classical


def load_backend(backend):
    """Load a string backend once (for loops over many maps)."""
    from .ckernels import load_c, load_python
    if backend == "python":
        return load_python()
    if backend == "c":
        return load_c()
    return backend


def stability_map(J2, Ixx_over_m, n=201, backend="python", mu=C.GM1, a_E=C.A_E,
                  Omega=C.OMEGA_E, m=1.0, sigma_range=C.SIGMA_RANGE) -> StabilityMap:
    """Stability map of the relative equilibrium (21) on the n x n cell-centre grid of
    the square (44), for zonal harmonic ``J2`` (eps = J2 a_E^2) and Ixx/m [m^2].

    mu [m^3/s^2], a_E [m], Omega [1/s] (orbital rate of the equilibrium, R_e solved from
    (17)), m [kg] (the criterion depends on I/m only).  ``backend``: "python", "c" or a
    loaded kernel object (see ``resolve_backend``).  ``sigma_range`` (lo, hi) applies to
    both axes; the default is (44), a wider range adds non-physical points (|sigma| > 1),
    which are masked.  Returns a ``StabilityMap``.
    """
    J2 = real_scalar("J2", J2)
    Ixx_over_m = float(check_positive("Ixx_over_m", real_scalar("Ixx_over_m", Ixx_over_m)))
    for name, v in (("mu", mu), ("a_E", a_E), ("Omega", Omega), ("m", m)):
        check_positive(name, real_scalar(name, v))
    if not (isinstance(sigma_range, (tuple, list)) and len(sigma_range) == 2):
        raise InputError(f"sigma_range must be (lo, hi), got {sigma_range!r}")
    label, stable_fn, classical_mod = resolve_backend(backend)
    axis = cell_centres(n, *sigma_range)
    sx, sy = np.meshgrid(axis, axis, indexing="ij")       # [i_x, i_y]
    Ixx, Iyy, Izz = inertia_from_sigmas(Ixx_over_m, sx, sy, m=m, check_square=False)
    phys = physical_mask(Ixx, Iyy, Izz)
    eps = C.eps_of_J2(J2, a_E)

    Re = np.full(sx.shape, np.nan)
    Re[phys] = solve_Re(mu, Omega, eps, m, Ixx[phys], Iyy[phys], Izz[phys],
                        nan_if_no_root=True)
    has_root = phys & np.isfinite(Re)

    stable = np.zeros(sx.shape, dtype=bool)
    if has_root.any():
        sel = has_root
        res = stable_fn(mu, Re[sel], eps, m, Ixx[sel], Iyy[sel], Izz[sel])
        stable[sel] = np.asarray(res, dtype=bool)

    classical = np.asarray(classical_mod.classical_stable(sx, sy), dtype=bool)
    lagrange = np.asarray(classical_mod.lagrange_region(sx, sy), dtype=bool)
    debra = np.asarray(classical_mod.debra_delp_region(sx, sy), dtype=bool)

    n_phys = int(phys.sum())
    counts = {
        "points": int(sx.size),
        "physical": n_phys,
        "no_root": int((phys & ~has_root).sum()),
        "stable": int(stable.sum()),
        "classical": int((classical & phys).sum()),
        "stable_in_lagrange": int((stable & lagrange).sum()),
        "stable_in_debra_delp": int((stable & debra).sum()),
        "stable_first_quadrant": int((stable & (sx > 0) & (sy > 0)).sum()),
        "stable_third_quadrant": int((stable & (sx < 0) & (sy < 0)).sum()),
        "inside_planet": int((has_root & (Re < a_E)).sum()),
    }
    frac = (lambda k: counts[k] / n_phys) if n_phys else (lambda k: float("nan"))
    agree = float(np.mean(stable[phys] == classical[phys])) if n_phys else float("nan")
    return StabilityMap(
        J2=float(J2), Ixx_over_m=float(Ixx_over_m), n=int(n), backend=label, mu=float(mu),
        a_E=float(a_E), Omega=float(Omega), m=float(m), axis=axis, sigma_x=sx, sigma_y=sy,
        Ixx=Ixx, Iyy=Iyy, Izz=Izz, Re=Re, physical=phys, has_root=has_root, stable=stable,
        classical=classical, lagrange=lagrange, debra_delp=debra,
        stable_fraction=frac("stable"), classical_fraction=frac("classical"),
        agreement_with_classical=agree, counts=counts)


def table_row(smap: StabilityMap) -> dict:
    """One row of ``stable_fraction_table`` (keys ``TABLE_COLUMNS``) for a map."""
    return {
        "figure": smap.figure, "J2": smap.J2, "Ixx_over_m": smap.Ixx_over_m, "n": smap.n,
        "stable_fraction": smap.stable_fraction,
        "classical_fraction": smap.classical_fraction,
        "agreement_with_classical": smap.agreement_with_classical,
    }


def stable_fraction_table(n=201, backend="python", return_maps=False, progress=None, figures=None, **kw):
    """Rows (dicts with keys ``TABLE_COLUMNS``) for the 15 case-study maps, Figures 3-17
    in order (or only ``figures``, a subset of their numbers).  ``kw`` is passed to
    ``stability_map`` (mu, a_E, Omega, m).  With ``return_maps`` returns (rows, maps).
    ``progress``: optional callable(fig, smap)."""
    rows, maps = [], []
    backend = load_backend(backend)
    chosen = sorted(C.FIGURES) if figures is None else sorted(set(figures))
    bad = [f for f in chosen if f not in C.FIGURES]
    if bad:
        raise InputError(f"figures must be among {sorted(C.FIGURES)}, got {bad}")
    for fig in chosen:
        J2, a = C.FIGURES[fig]
        smap = stability_map(J2, a, n=n, backend=backend, **kw)
        row = table_row(smap)
        row["figure"] = fig
        rows.append(row)
        maps.append(smap)
        if progress is not None:
            progress(fig, smap)
    return (rows, maps) if return_maps else rows
