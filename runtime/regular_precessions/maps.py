"""Stability maps of a family over a grid of (alpha, beta): the region and verdict of every point
(runtime.regular_precessions.verdict), computed by the batch kernels (C or numpy)."""
from __future__ import annotations

import dataclasses

import numpy as np

from ..validation import InputError, positive_int, real_scalar
from .verdict import DEFAULT_TOL, FIELDS, REGIONS, check_backend, check_family, classify, kernel_data


@dataclasses.dataclass
class PrecessionMap:
    """(n, n) arrays indexed [i_alpha, i_beta]: alpha, beta, region (index into REGIONS), stable
    (1 True, 0 False, -1 None), and the kernel fields (omega1, omega2, D0, ...)."""
    family: str
    alpha: np.ndarray
    beta: np.ndarray
    region: np.ndarray
    stable: np.ndarray
    data: dict

    def fraction(self, region):
        return float(np.mean(self.region == REGIONS.index(region)))


def grid(lo, hi, n):
    """n cell centres of [lo, hi]."""
    return lo + (hi - lo) * (2.0 * np.arange(n) + 1.0) / (2.0 * n)


def precession_map(family, alpha_range=(0.05, 2.0), beta_range=(-3.0, 3.0), n=201, backend="c", tol=DEFAULT_TOL):
    """The map of ``family`` on an n x n grid of cell centres."""
    family = check_family(family)
    n = positive_int("n", n)
    (alo, ahi), (blo, bhi) = ((real_scalar("alpha_range", v) for v in r) for r in (alpha_range, beta_range))
    if not (0 < alo < ahi <= 2):
        raise InputError(f"alpha_range must satisfy 0 < lo < hi <= 2, got ({alo}, {ahi})")
    if not blo < bhi:
        raise InputError(f"beta_range must have lo < hi, got ({blo}, {bhi})")
    check_backend(backend)
    A, B = np.meshgrid(grid(alo, ahi, n), grid(blo, bhi, n), indexing="ij")
    data = kernel_data(family, A, B, backend=backend)
    region, stable = classify(data, tol)
    return PrecessionMap(family, A, B, region, stable, data)


__all__ = ["PrecessionMap", "precession_map", "grid", "FIELDS"]
