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

Regions and verdicts, per point, from the generated kernel <family>_normal_form, decided by the
rules of runtime.normal_form (``linear_kind``, ``definite_sign``, ``resonance_vectors``,
``resonant_mask``, ``d0_terms``, ``d0_is_zero``: the same functions and tolerances as
``kovalev_savchenko``, in the same order):
  "none"        the family does not exist there                     stable = None
  "energy"      the Hessian P is definite (Sylvester on the kernel's  stable = True
                leading minors m1..m4): H2 is a Lyapunov function (Dirichlet), whatever the
                resonances (those of order <= 4, the 1:1 included, are listed)
  "unstable"    P indefinite and an eigenvalue of J P with a non-     stable = False
                zero real part beyond ``tol`` (linear_kind "unstable": c < 0, b^2 < 4c or b <= 0);
                convention: P indefinite and a zero or double frequency to within ``tol``
                (linear_kind "degenerate": c = 0 or b^2 = 4c, the boundaries of the linearly
                stable set) is also in this region, with stable = None (undecided, "degenerate")
  "gyroscopic"  P indefinite, simple imaginary eigenvalues (linear_kind "elliptic"):
                Kovalev-Savchenko
                  stable = True  without resonance of order <= 4 and with D0 != 0;
                  stable = None  (undecided) on a resonance k1 alpha1 + k2 alpha2 = 0,
                                 0 < |k1| + |k2| <= 4 (within ``tol`` omega1), or D0 = 0 (within
                                 tol x the size of its terms, ``d0_terms``).
                No double frequency is elliptic: d = b^2 - 4c > tol S gives (omega1 - omega2) /
                omega1 > sqrt(tol) / 2 (omega1^2 - omega2^2 = sqrt(d), omega1^2 <= b), far above
                the 1:1 band tol (tol < 1/4); a double frequency within the band is "degenerate".
On the existence edge |cos theta0| = 1 the conical and hyperboloidal families reach the
cylindrical one; there, and beyond, they do not exist ("none").
"""
from __future__ import annotations

import dataclasses
import itertools
import math
from typing import List, Optional, Tuple

import numpy as np

from .. import normal_form as nf
from ..loader import load_python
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


#: the kernels kernel_data evaluates: the generated numpy module or the compiled C library
BACKENDS = ("python", "c")


def check_backend(backend):
    if backend not in BACKENDS:
        raise InputError(f"backend must be 'python' or 'c', got {backend!r}")
    return backend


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
    family, backend = check_family(family), check_backend(backend)
    alpha, beta = check_alpha(alpha), check_beta(beta)
    if backend == "python" and isinstance(alpha, float) and isinstance(beta, float):
        # one point: the generated module's plain-float path (its results equal the array path's,
        # README "numpy"), about 50 times faster than the array path for one point
        if not exists(family, alpha, beta):
            return {f: np.float64(np.nan) for f in FIELDS}
        x = beta if family == "cylindrical" else math.acos(float(cos_theta0(family, alpha, beta)))
        with np.errstate(all="ignore"):
            out = getattr(_rp(), f"{family}_normal_form")(alpha, x)
        return {f: np.float64(v) for f, v in zip(FIELDS, out)}
    alpha, beta = np.broadcast_arrays(np.asarray(alpha, dtype=float), np.asarray(beta, dtype=float))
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


def conditions(data, tol=DEFAULT_TOL):
    """The conditions the rules decide with, at every point of kernel_data (arrays; module
    docstring): ``exists``, ``kind`` (runtime.normal_form.linear_kind: index into LINEAR_KINDS),
    ``definite`` (Sylvester on the minors), ``alpha1``, ``alpha2`` (sign_k omega_k),
    ``resonant`` (some resonance of order <= KS_ORDER), ``d0zero``, and the
    frequencies ``w1``, ``w2`` of the linear step (finite where the kernel's are NaN: at a double
    or zero frequency)."""
    b, c = data["b"], data["c"]
    kind, lw1, lw2 = nf.linear_kind(b, c, tol)
    w1, w2 = data["omega1"], data["omega2"]
    a1, a2 = data["sign1"] * w1, data["sign2"] * w2
    resonant = np.any(nf.resonant_mask(a1, a2, nf.KS_ORDER, tol), axis=-1)
    terms = nf.d0_terms(data["beta11"], data["beta12"], data["beta22"], a1, a2)
    return dict(exists=~np.isnan(b), kind=kind, w1=lw1, w2=lw2,
                definite=nf.definite_sign((data["m1"], data["m2"], data["m3"], data["m4"])) != 0,
                alpha1=a1, alpha2=a2, resonant=resonant,
                d0zero=nf.d0_is_zero(data["D0"], terms, tol))


def decide(cond):
    """(region index into REGIONS, stable code: 1 True, 0 False, -1 None (undecided)) from
    ``conditions`` (module docstring; the order of runtime.normal_form.kovalev_savchenko: the
    energy first, then the linear step, then conditions 2 and 3)."""
    exists, kind, definite = cond["exists"], cond["kind"], cond["definite"]
    elliptic = kind == nf.LINEAR_KINDS.index("elliptic")
    degenerate = kind == nf.LINEAR_KINDS.index("degenerate")
    energy = exists & definite
    gyro = exists & ~definite & elliptic
    ks_ok = gyro & ~cond["resonant"] & ~cond["d0zero"]
    region = np.where(~exists, 0, np.where(energy, 2, np.where(gyro, 3, 1)))
    undecided = ~exists | (gyro & ~ks_ok) | (exists & ~definite & degenerate)
    stable = np.where(energy | ks_ok, 1, np.where(undecided, -1, 0))
    return region, stable


def classify(data, tol=DEFAULT_TOL):
    """(region, stable code) arrays from kernel_data: ``decide(conditions(data, tol))``."""
    return decide(conditions(data, tol))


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
    """The verdict at one point (module docstring), with its reason: ``decide`` on the point's
    ``conditions`` (the rules of the maps), the reason from the same conditions."""
    family = check_family(family)
    alpha, beta = real_scalar("alpha", alpha), real_scalar("beta", beta)
    check_alpha(alpha)
    d = {k: float(v) for k, v in kernel_data(family, alpha, beta, backend).items()}
    cond = conditions({k: np.asarray(v) for k, v in d.items()}, tol)
    region, stable = (int(x) for x in decide(cond))
    ct = float(cos_theta0(family, alpha, beta))
    minors = (d["m1"], d["m2"], d["m3"], d["m4"])
    if region == 0:
        rel = {"conical": "|alpha beta| < 1", "hyperboloidal": "|alpha beta| < |4 - 3 alpha|"}[family]
        return Verdict(family, alpha, beta, "none", None, f"the {family} precession does not exist here: it needs "
                       f"{rel} (cos theta0 = {_num(ct)})", ct, None, None, None, None, [], d["b"], d["c"], minors)
    if region == 1:
        disc = d["b"] ** 2 - 4 * d["c"]
        if stable == -1:
            why = ("a zero frequency (c = 0 within tolerance)" if nf.is_zero_frequency(d["b"], d["c"], tol) else
                   "a double frequency (b^2 = 4c within tolerance)") + ": degenerate"
        else:
            why = ("linearly unstable: " + ("c = det P < 0: a real pair of eigenvalues" if d["c"] < 0 else
                                            "b^2 < 4c: a complex quadruple of eigenvalues (Krein collision passed)"
                                            if disc < 0 else "b <= 0: the squared frequencies are not positive")
                   + f" (b = {_num(d['b'])}, c = {_num(d['c'])})")
        return Verdict(family, alpha, beta, "unstable", False if stable == 0 else None, why,
                       ct, None, None, None, None, [], d["b"], d["c"], minors)
    w = (d["omega1"], d["omega2"])
    s = (int(d["sign1"]), int(d["sign2"])) if all(math.isfinite(d[k]) for k in ("sign1", "sign2")) else None
    alphas = (float(cond["alpha1"]), float(cond["alpha2"]))
    if not all(math.isfinite(x) for x in w + alphas):
        # energy region at a double frequency: the kernel's formulas are not defined there, the
        # linear step's frequencies are; both modes have the energy's sign
        sign = int(nf.definite_sign(minors))
        w = (float(cond["w1"]), float(cond["w2"]))
        s, alphas = (sign, sign), tuple(sign * x for x in w)
    res = nf.resonances(alphas, nf.KS_ORDER, tol)
    D0, bnf = d["D0"], (d["beta11"], d["beta12"], d["beta22"])
    if region == 2:
        return Verdict(family, alpha, beta, "energy", True,
                       "energy: the Hessian is definite, H2 a Lyapunov function (Dirichlet): stable"
                       + (f" (resonances {res} listed)" if res else ""), ct, w, s, D0, bnf, res, d["b"], d["c"], minors)
    if stable == 1:
        why = f"Kovalev-Savchenko: simple frequencies, no resonance of order <= 4, D0 = {_num(D0)} != 0"
    elif res:
        why = f"undecided: resonance(s) {res} of order <= 4 (condition 2 of Kovalev-Savchenko fails)"
    else:
        why = f"undecided: D0 = {_num(D0)} is zero within tolerance (condition 3 fails)"
    return Verdict(family, alpha, beta, "gyroscopic", True if stable == 1 else None, why, ct, w, s, D0, bnf, res,
                   d["b"], d["c"], minors)


def taylor(family, alpha, beta, order=4):
    """{(a1, b1, a2, b2): coefficient} of the reduced Hamiltonian at the family's equilibrium
    (the generated <family>_taylor kernel), for runtime.normal_form (an independent normaliser)."""
    family = check_family(family)
    alpha, beta = real_scalar("alpha", alpha), real_scalar("beta", beta)
    check_alpha(alpha)
    if not exists(family, alpha, beta):
        raise InputError(f"the {family} precession does not exist at alpha = {alpha}, beta = {beta}")
    x = beta if family == "cylindrical" else math.acos(float(cos_theta0(family, alpha, beta)))
    vals = getattr(_rp(), f"{family}_taylor")(alpha, x)
    # the kernel's packing: degrees 2, 3, ... each in descending lexicographic order of
    # (a1, b1, a2, b2) (derive/regular_precessions/taylor.py, exponents)
    # (degrees 2 .. len(vals) + 1 hold more than len(vals) keys: a bounded search, never a hang)
    keys = list(itertools.islice(((a1, b1, a2, d - a1 - b1 - a2) for d in range(2, len(vals) + 2)
                                  for a1 in range(d, -1, -1) for b1 in range(d - a1, -1, -1)
                                  for a2 in range(d - a1 - b1, -1, -1)), len(vals)))
    top = max(sum(k) for k in keys)
    if isinstance(order, bool) or not isinstance(order, int) or not 2 <= order <= top:
        raise InputError(f"order must be an integer in 2..{top} (make derive RP_TAYLOR_ORDER=N for more), "
                         f"got {order!r}")
    return {k: float(v) for k, v in zip(keys, vals) if sum(k) <= order and float(v) != 0.0}
