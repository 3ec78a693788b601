"""Verdicts on the regular precessions of a dynamically symmetric satellite (A = B, C) on a
circular orbit: which family exists at (alpha, beta), its linear stability, and the Lyapunov
stability that Dirichlet's theorem (definite H2) or the Kovalev-Savchenko theorem (indefinite H2)
gives.  Conventions: derive/regular_precessions/symbols.py (alpha = C/A, beta = r0/omega0 the
absolute spin about the symmetry axis over the orbital rate; time unit 1/omega0).

Families (derive/regular_precessions/families.py):
  cylindrical    axis s = +e_n; every (alpha, beta);
  conical        s perpendicular to e_r, cos theta0 = alpha beta, exists iff |alpha beta| < 1;
  hyperboloidal  s perpendicular to e_t, cos theta0 = alpha beta / (4 - 3 alpha), exists iff
                 |alpha beta| < |4 - 3 alpha| (alpha != 4/3).
The mirror images (s_t or s_r of the other sign) have the same verdict (the orbital frame's
reflections e_t -> -e_t, e_r -> -e_r leave the problem invariant).

Regions and verdicts, per point, from the generated kernel <family>_normal_form:
  "none"        the family does not exist there                     stable = None
  "unstable"    not (b > 0, c > 0, b^2 > 4c): an eigenvalue with    stable = False
                non-zero real part (c = 0 or b^2 = 4c: a zero or double frequency, degenerate,
                reported as "unstable" only if also unstable, else undecided)
  "energy"      linearly stable and the Hessian definite: H2 is a   stable = True
                Lyapunov function (Dirichlet), whatever the resonances
  "gyroscopic"  linearly stable, Hessian indefinite: Kovalev-Savchenko
                  stable = True  without resonance of order <= 4 and with D0 != 0;
                  stable = None  (undecided) on a resonance k1 alpha1 + k2 alpha2 = 0,
                                 |k1| + |k2| <= 4 (within ``tol`` omega1), or D0 = 0 (within
                                 tol x the size of its terms), or a double frequency.
"""
from __future__ import annotations

import dataclasses
import math
from typing import List, Optional, Tuple

import numpy as np

from ..loader import load_python
from ..normal_form import resonances as _resonances
from ..validation import InputError, real_scalar

FAMILIES = ("cylindrical", "conical", "hyperboloidal")
DEFAULT_TOL = 1e-8
REGIONS = ("none", "unstable", "energy", "gyroscopic")
#: kernel outputs of <family>_normal_form, in order
FIELDS = ("b", "c", "m1", "m2", "m3", "m4", "omega1", "omega2", "sign1", "sign2", "beta11", "beta12", "beta22", "D0")


def _rp():
    return load_python("regular_precessions")


def check_family(family):
    if family not in FAMILIES:
        raise InputError(f"family must be one of {', '.join(FAMILIES)}, got {family!r}")
    return family


def check_alpha(alpha):
    a = np.asarray(alpha, dtype=float)
    if not np.all(np.isfinite(a)) or np.any(a <= 0):
        bad = a[~(np.isfinite(a) & (a > 0))].ravel()[0]
        raise InputError(f"alpha = C/A must be finite and positive, got {float(bad)!r}")
    if np.any(a > 2):
        bad = a[a > 2].ravel()[0]
        raise InputError(f"alpha = C/A must be <= 2 for a rigid body (C <= A + B = 2A), got {float(bad)!r}")
    return a if a.ndim else float(a)


def check_beta(beta):
    b = np.asarray(beta, dtype=float)
    if not np.all(np.isfinite(b)):
        raise InputError(f"beta must be finite, got {float(b[~np.isfinite(b)].ravel()[0])!r}")
    return b if b.ndim else float(b)


def cos_theta0(family, alpha, beta):
    """cos theta0 of the family at (alpha, beta) (1 for the cylindrical precession): the
    existence relation; |cos theta0| < 1 where the conical and hyperboloidal families exist."""
    alpha, beta = np.asarray(alpha, dtype=float), np.asarray(beta, dtype=float)
    if family == "cylindrical":
        return np.ones(np.broadcast(alpha, beta).shape)
    if family == "conical":
        return alpha * beta
    with np.errstate(divide="ignore", invalid="ignore"):
        return alpha * beta / (4.0 - 3.0 * alpha)


def exists(family, alpha, beta):
    """Where the family exists (module docstring); a bool array (or bool)."""
    c = cos_theta0(family, alpha, beta)
    out = np.ones(c.shape, bool) if family == "cylindrical" else (np.abs(c) < 1.0)
    return out if out.ndim else bool(out)


def kernel_data(family, alpha, beta, backend="python"):
    """The outputs of <family>_normal_form at (alpha, beta) (arrays, NaN where the family does
    not exist or the linear part is not elliptic), as a dict of FIELDS."""
    family = check_family(family)
    alpha, beta = np.broadcast_arrays(np.asarray(check_alpha(alpha), dtype=float), np.asarray(check_beta(beta), dtype=float))
    x = beta if family == "cylindrical" else np.arccos(np.clip(cos_theta0(family, alpha, beta), -1.0, 1.0))
    ok = exists(family, alpha, beta)
    ok = np.asarray(ok) & np.ones(alpha.shape, bool)
    if backend == "c":
        from . import ckernels
        out = ckernels.normal_form(family, alpha, x)
    else:
        fn = getattr(_rp(), f"{family}_normal_form")
        with np.errstate(all="ignore"):
            out = fn(alpha, x)
        out = np.stack([np.broadcast_to(np.asarray(o, dtype=float), alpha.shape) for o in out], axis=-1)
    out = np.where(ok[..., None], out, np.nan)
    return {f: out[..., k] for k, f in enumerate(FIELDS)}


def classify(data, tol=DEFAULT_TOL):
    """(region index into REGIONS, stable code: 1 True, 0 False, -1 None (undecided)) arrays from
    kernel_data (vectorised; the module docstring's rules)."""
    b, c = data["b"], data["c"]
    m1, m2, m3, m4 = data["m1"], data["m2"], data["m3"], data["m4"]
    with np.errstate(invalid="ignore"):
        none = np.isnan(b)
        disc = b * b - 4.0 * c
        lin_stable = (b > 0) & (c > 0) & (disc > 0)
        degenerate = ~none & ~lin_stable & (b > 0) & (c >= 0) & (disc >= 0)     # c = 0 or b^2 = 4c
        definite = ((m1 > 0) & (m2 > 0) & (m3 > 0) & (m4 > 0)) | ((m1 < 0) & (m2 > 0) & (m3 < 0) & (m4 > 0))
        energy = lin_stable & definite
        gyro = lin_stable & ~definite
        region = np.where(none, 0, np.where(energy, 2, np.where(gyro, 3, 1)))
        w1, w2 = data["omega1"], data["omega2"]
        a1, a2 = data["sign1"] * w1, data["sign2"] * w2
        res = np.zeros(b.shape, bool)
        for k1, k2 in _KS_RESONANCES:
            res |= np.abs(k1 * a1 + k2 * a2) <= tol * w1
        double = np.abs(w1 - w2) <= tol * w1
        b11, b12, b22, D0 = data["beta11"], data["beta12"], data["beta22"], data["D0"]
        scale = np.abs(b11) * a2 ** 2 + 2 * np.abs(b12 * a1 * a2) + np.abs(b22) * a1 ** 2
        d0zero = ~(np.abs(D0) > tol * scale)
        ks_ok = gyro & ~res & ~double & ~d0zero
        stable = np.where(none, -1, np.where(energy | ks_ok, 1, np.where(gyro | degenerate, -1, 0)))
    return region, stable


#: (k1, k2), 0 < |k1| + |k2| <= 4, one of each pair +-k: the resonances of condition 2
_KS_RESONANCES = [(k1, k2) for order in range(1, 5) for k1 in range(0, order + 1)
                  for k2 in sorted({order - k1, -(order - k1)}, reverse=True) if not (k1 == 0 and k2 <= 0)]


@dataclasses.dataclass(frozen=True)
class Verdict:
    """One point.  region: REGIONS; stable: True / False / None; reason: why; frequencies (omega1,
    omega2) [omega0], signs (Krein), alpha_k = sign_k omega_k, D0 and beta = (beta11, beta12,
    beta22) of the normal form (None where they do not exist), resonances (k1, k2) of order <= 4
    (the 1:1 included), cos_theta0 of the family, and the kernel's b, c, minors."""
    family: str
    alpha: float
    beta: float
    region: str
    stable: Optional[bool]
    reason: str
    cos_theta0: float
    frequencies: Optional[Tuple[float, float]]
    signs: Optional[Tuple[int, int]]
    D0: Optional[float]
    beta_nf: Optional[Tuple[float, float, float]]
    resonances: List[Tuple[int, int]]
    b: float
    c: float
    minors: Tuple[float, float, float, float]


def _num(v):
    return f"{v:.12g}"


def verdict(family, alpha, beta, tol=DEFAULT_TOL, backend="python") -> Verdict:
    """The verdict at one point (module docstring), with its reason."""
    family = check_family(family)
    alpha, beta = real_scalar("alpha", alpha), real_scalar("beta", beta)
    check_alpha(alpha)
    d = {k: float(v) for k, v in kernel_data(family, alpha, beta, backend).items()}
    region, stable = (int(x) for x in classify({k: np.asarray(v) for k, v in d.items()}, tol))
    ct = float(cos_theta0(family, alpha, beta))
    minors = (d["m1"], d["m2"], d["m3"], d["m4"])
    if region == 0:
        rel = {"conical": "|alpha beta| < 1", "hyperboloidal": "|alpha beta| < |4 - 3 alpha|"}[family]
        return Verdict(family, alpha, beta, "none", None, f"the {family} precession does not exist here: it needs "
                       f"{rel} (cos theta0 = {_num(ct)})", ct, None, None, None, None, [], d["b"], d["c"], minors)
    disc = d["b"] ** 2 - 4 * d["c"]
    if region == 1:
        why = ("c = det P < 0: a real pair of eigenvalues" if d["c"] < 0 else
               "b^2 < 4c: a complex quadruple of eigenvalues (Krein collision passed)" if disc < 0 else
               "b <= 0: the squared frequencies are not positive")
        if stable == -1:
            why = ("a zero frequency (c = 0)" if d["c"] == 0 else "a double frequency (b^2 = 4c)") + ": degenerate"
        return Verdict(family, alpha, beta, "unstable", False if stable == 0 else None,
                       f"linearly unstable: {why} (b = {_num(d['b'])}, c = {_num(d['c'])})" if stable == 0 else why,
                       ct, None, None, None, None, [], d["b"], d["c"], minors)
    w = (d["omega1"], d["omega2"])
    s = (int(d["sign1"]), int(d["sign2"]))
    alphas = (s[0] * w[0], s[1] * w[1])
    res = _resonances(alphas, 4, tol)
    D0, bnf = d["D0"], (d["beta11"], d["beta12"], d["beta22"])
    if region == 2:
        return Verdict(family, alpha, beta, "energy", True,
                       "energy: the Hessian is definite, H2 a Lyapunov function (Dirichlet): stable"
                       + (f" (resonances {res} listed)" if res else ""), ct, w, s, D0, bnf, res, d["b"], d["c"], minors)
    if stable == 1:
        why = f"Kovalev-Savchenko: simple frequencies, no resonance of order <= 4, D0 = {_num(D0)} != 0"
    elif res:
        why = f"undecided: resonance(s) {res} of order <= 4 (condition 2 of Kovalev-Savchenko fails)"
    elif abs(w[0] - w[1]) <= tol * w[0]:
        why = "undecided: a double frequency"
    else:
        why = f"undecided: D0 = {_num(D0)} is zero within tolerance (condition 3 fails)"
    return Verdict(family, alpha, beta, "gyroscopic", True if stable == 1 else None, why, ct, w, s, D0, bnf, res,
                   d["b"], d["c"], minors)


def taylor(family, alpha, beta, order=4):
    """{(a1, b1, a2, b2): coefficient} of the reduced Hamiltonian at the family's equilibrium
    (the generated <family>_taylor kernel), for runtime.normal_form (an independent normaliser)."""
    family = check_family(family)
    alpha, beta = real_scalar("alpha", alpha), real_scalar("beta", beta)
    if not exists(family, alpha, beta):
        raise InputError(f"the {family} precession does not exist at alpha = {alpha}, beta = {beta}")
    x = beta if family == "cylindrical" else math.acos(float(cos_theta0(family, alpha, beta)))
    vals = getattr(_rp(), f"{family}_taylor")(alpha, x)
    keys = [(a1, b1, a2, d - a1 - b1 - a2) for d in range(2, order + 1) for a1 in range(d, -1, -1)
            for b1 in range(d - a1, -1, -1) for a2 in range(d - a1 - b1, -1, -1)]
    return {k: float(v) for k, v in zip(keys, vals) if float(v) != 0.0}
