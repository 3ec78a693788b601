"""The verdict of the regular precessions on its decision boundaries (issue 20).

Every rule of runtime/regular_precessions/verdict.py is tested at points ON its boundary and just
beside it.  The boundaries are found here, at test time, by root finding (scipy's brentq) along
search lines through each family's map; no boundary point is typed.  The rules decide with a
tolerance tol (1e-8, runtime.normal_form): each boundary is a band |m| <= tol of a normalised
measure m, so "on the boundary" means |m| = tol/2 (inside the band: the documented undecided
verdict or convention) and "beside" means |m| = 2 tol on either side (outside it: the decided
verdict).  The measures, computed here from the kernel outputs (b, c, omega1, omega2, sign_k,
beta_ij, D0), not from the rules' helpers (the linear bands are in the invariants, where rounding
is a few u, not in the frequencies, ill-conditioned at a double root: runtime.normal_form's
``linear_kind``):

  zero frequency   m = c / (b^2 + |c|);
  double frequency m = (b^2 - 4c) / (b^2 + |c|);
  resonance 1:k    m = (omega1 - k omega2)/omega1, k = 2, 3 (orders 3 and 4; with omega1 >= omega2
                   these are the only resonances of order <= 4 besides the 1:1 and the zero
                   frequency: |k1| omega1 = |k2| omega2 needs |k2| >= |k1|);
  D0 = 0           m = D0 / (|beta11| alpha2^2 + 2 |beta12 alpha1 alpha2| + |beta22| alpha1^2);
  existence        m = 1 - |cos theta0| (no tolerance: the relation is strict; on the edge, at a
                   representable root, the family does not exist).

The decided side is checked against the eigenvalues of J P computed by numpy from the Hessian of
the Taylor kernel (a different route than the kernel's b, c formulas), and the resonance lists
against an enumeration written here.  Invariants that must hold at every point of every map are
stated once and searched for counter-examples by hypothesis.
"""
from __future__ import annotations

import functools
import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.optimize import brentq

from runtime.normal_form import J
from runtime.regular_precessions import verdict as V
from tests.data_cache import cached, file_hash

TOL = V.DEFAULT_TOL
# bound: model -- the decision bands of the rules are |m| <= TOL; the test points sit at half and
# at twice the band edge, far from it in both directions compared with the rounding of m (~1e-15)
INSIDE, OUTSIDE = 0.5, 2.0


# --------------------------------------------------------------------------- kernel data at a point

def data_at(family, alpha, beta):
    return {k: float(v) for k, v in V.kernel_data(family, alpha, beta).items()}


def m_zero(d):
    return d["c"] / (d["b"] ** 2 + abs(d["c"]))


def m_double(d):
    return (d["b"] ** 2 - 4 * d["c"]) / (d["b"] ** 2 + abs(d["c"]))


def m_resonance(k):
    def m(d):
        return (d["omega1"] - k * d["omega2"]) / d["omega1"]
    return m


def m_d0(d):
    a1, a2 = d["sign1"] * d["omega1"], d["sign2"] * d["omega2"]
    terms = abs(d["beta11"]) * a2 ** 2 + 2 * abs(d["beta12"] * a1 * a2) + abs(d["beta22"]) * a1 ** 2
    return d["D0"] / terms


def m_exist(family):
    def m(alpha, beta):
        return 1.0 - abs(float(V.cos_theta0(family, alpha, beta)))
    return m


# --------------------------------------------------------------------------- independent side checks

def eigen_real_part(family, alpha, beta):
    """max |Re lambda| / max |lambda| over the eigenvalues of J P, P the Hessian of the Taylor
    kernel at the family's equilibrium, by numpy.linalg.eigvals."""
    P = V.nf.hessian(V.taylor(family, alpha, beta, order=2))
    lam = np.linalg.eigvals(J @ P)
    return float(np.max(np.abs(lam.real)) / np.max(np.abs(lam))), bool(np.all(np.linalg.eigvalsh(P) > 0)
                                                                        or np.all(np.linalg.eigvalsh(P) < 0))


def expected_resonances(alpha1, alpha2, max_order=4, tol=TOL):
    """(k1, k2) with 0 < |k1| + |k2| <= max_order and |k1 alpha1 + k2 alpha2| <= tol max|alpha|,
    normalised to a positive first non-zero entry, sorted by order then lexicographically with k2
    descending: an enumeration of the whole square, independent of runtime.normal_form's."""
    scale = max(abs(alpha1), abs(alpha2))
    found = set()
    for k1 in range(-max_order, max_order + 1):
        for k2 in range(-max_order, max_order + 1):
            if 0 < abs(k1) + abs(k2) <= max_order and abs(k1 * alpha1 + k2 * alpha2) <= tol * scale:
                if k1 < 0 or (k1 == 0 and k2 < 0):
                    k1, k2 = -k1, -k2
                found.add((k1, k2))
    return sorted(found, key=lambda k: (abs(k[0]) + abs(k[1]), k[0], -k[1]))


# --------------------------------------------------------------------------- finding the boundaries

#: search lines (family, fixed name, fixed value, the other parameter's interval): where the map has
#: every kind of boundary (a survey of the maps, not boundary points: those are found below)
LINES = [
    ("cylindrical", "alpha", 0.9, (-3.0, 3.0)),
    ("cylindrical", "alpha", 1.2, (-3.0, 3.0)),
    ("cylindrical", "alpha", 1.9, (-3.0, 3.0)),
    ("cylindrical", "beta", -0.2, (0.3, 2.0)),
    ("conical", "alpha", 1.5, (-0.66, 0.66)),
    ("conical", "beta", 0.5, (0.05, 2.0)),
    ("hyperboloidal", "alpha", 0.5, (-2.4, 2.4)),
    ("hyperboloidal", "alpha", 1.9, (-1.0, 1.0)),
    ("hyperboloidal", "beta", 0.1, (0.05, 2.0)),
]
SAMPLES = 400

MEASURES = {"zero": m_zero, "double": m_double, "resonance2": m_resonance(2), "resonance3": m_resonance(3),
            "D0": m_d0}


def point(line, x):
    family, name, value, _ = line
    return (value, x) if name == "alpha" else (x, value)


def _search_key():
    """What the boundary points depend on: the generated module, the search lines and bands."""
    return [file_hash("generated/python/regular_precessions.py"), repr(LINES), SAMPLES, TOL, INSIDE, OUTSIDE]


@functools.lru_cache(maxsize=1)
def _boundary_data():
    """{kind: {"crossings": [[line, lo, hi]], "points": [[line, {label: [alpha, beta]}]]}} for every
    measure, found by root finding (below) and kept in build/test-cache (tests/data_cache.py: found
    again when the kernel module or the search changes; never written by a mutant)."""
    def compute():
        out = {}
        for kind in MEASURES:
            cr = _crossings(kind)
            out[kind] = {"crossings": [[list(ln), lo, hi] for ln, lo, hi in cr],
                         "points": [[list(ln), pts] for ln, pts in _band_points(kind, cr)]}
        return out
    return cached("rp_decision_boundaries", _search_key(), compute)


def _line(x):
    family, name, value, rng = x
    return (family, name, value, tuple(rng))


def crossings(kind):
    return [(_line(ln), lo, hi) for ln, lo, hi in _boundary_data()[kind]["crossings"]]


def band_points(kind):
    """[(line, {label: (alpha, beta)})] with labels 'on+', 'on-' (m = +-TOL/2) and 'beside+',
    'beside-' (m = +-2 TOL) at every crossing of ``kind``."""
    return [(_line(ln), {k: tuple(v) for k, v in pts.items()}) for ln, pts in _boundary_data()[kind]["points"]]


def _crossings(kind):
    """[(family, alpha, beta of the bracket ends, line)] where the measure ``kind`` changes sign
    along a search line with the family existing on both ends and, for the resonance and D0
    measures, the rules reaching that test (the gyroscopic or energy region on both ends)."""
    out = []
    for line in LINES:
        family = line[0]
        xs = np.linspace(*line[3], SAMPLES)
        A, B = zip(*(point(line, x) for x in xs))
        data = V.kernel_data(family, np.array(A), np.array(B))
        region, _ = V.classify(data)
        rows = [{k: float(v[i]) for k, v in data.items()} for i in range(SAMPLES)]
        f = MEASURES[kind]
        vals = []
        for d, reg in zip(rows, region):
            ok = not math.isnan(d["b"]) and (kind in ("zero", "double") or reg in (2, 3))
            try:
                vals.append(f(d) if ok else math.nan)
            except (ValueError, ZeroDivisionError):
                vals.append(math.nan)
        for i in range(SAMPLES - 1):
            a, b = vals[i], vals[i + 1]
            if not (np.isfinite(a) and np.isfinite(b) and a * b < 0):
                continue
            if kind not in ("zero", "double") and region[i] != region[i + 1]:
                continue
            # the linear boundaries that bound the stable set: b > 0 on both sides (c = 0 or
            # b^2 = 4c with b < 0 separates two kinds of instability), and c > 0 for b^2 = 4c
            if not all(rows[j]["b"] > 0 and (kind != "double" or rows[j]["c"] > 0) for j in (i, i + 1)):
                continue
            if _is_zero_crossing(line, xs[i], xs[i + 1], kind):
                out.append((line, xs[i], xs[i + 1]))
    return out


def _is_zero_crossing(line, lo, hi, kind):
    """The sign change in [lo, hi] is a zero of the measure, not a pole (D0 changes sign through
    infinity at a third-order resonance, where the normal form does not exist) nor a gap where
    the kernel is not defined: brentq converges to a point where |m| is at the rounding level."""
    f = MEASURES[kind]
    try:
        x0 = brentq(lambda x: f(data_at(line[0], *point(line, x))), lo, hi, xtol=1e-15,
                    rtol=4 * 2.0 ** -52, maxiter=200)
    except ValueError:                      # NaN inside the bracket
        return False
    # bound: decision threshold -- at a zero |m| ends at the rounding level (~1e-15), at a pole it
    # stays O(1) (the measure is a ratio of terms of the same size); 1e-10 separates the two
    return abs(f(data_at(line[0], *point(line, x0)))) < 1e-10


def solve(line, lo, hi, kind, target):
    """The parameter on ``line`` near the sign change in [lo, hi] where the measure equals
    ``target``: the zero x0 of the measure first (brentq), then a bracket [x0, x] on the side where
    the measure has the sign of ``target``, widened by the sample spacing until it reaches
    |target|, and brentq again."""
    f = MEASURES[kind]
    family = line[0]

    def m(x):
        return f(data_at(family, *point(line, x)))
    x0 = brentq(m, lo, hi, xtol=1e-15, rtol=4 * 2.0 ** -52, maxiter=200)
    end = lo if np.sign(m(lo)) == np.sign(target) else hi
    step = (hi - lo) * (1.0 if end == hi else -1.0)
    x = end
    for _ in range(20):
        v = m(x)
        if np.sign(v) == np.sign(target) and abs(v) >= abs(target):
            break
        x += step
    else:
        raise AssertionError(f"no bracket for m = {target} near {x0} on {line}")
    return brentq(lambda y: m(y) - target, min(x0, x), max(x0, x), xtol=1e-15, rtol=4 * 2.0 ** -52, maxiter=200)


def _band_points(kind, brackets):
    out = []
    for line, lo, hi in brackets:
        pts = {}
        for label, target in (("on+", INSIDE * TOL), ("on-", -INSIDE * TOL), ("beside+", OUTSIDE * TOL),
                              ("beside-", -OUTSIDE * TOL)):
            pts[label] = point(line, solve(line, lo, hi, kind, target))
        out.append((line, pts))
    return out


def verdict(line, ab):
    return V.verdict(line[0], *ab)


# --------------------------------------------------------------------------- the boundaries

def test_every_kind_of_boundary_is_found():
    """The search lines cross every boundary the tests below need (not vacuous)."""
    for kind in MEASURES:
        assert crossings(kind), kind
    families = {line[0] for line, _, _ in crossings("D0")}
    assert families == set(V.FAMILIES), families


def test_zero_frequency_boundary_c_equals_zero():
    """c = 0: inside the band a zero frequency -- undecided ("degenerate", region "unstable") unless
    the Hessian is definite (then stable by the energy); beside it, c < 0 is linearly unstable (a
    real pair, confirmed by eigvals) and c > 0 linearly stable."""
    for line, pts in band_points("zero"):
        for label in ("on+", "on-"):
            v = verdict(line, pts[label])
            if v.region == "energy":
                assert v.stable is True
            else:
                assert (v.region, v.stable) == ("unstable", None), (line, label, v)
                assert v.reason == "a zero frequency (c = 0 within tolerance): degenerate", v.reason
        v = verdict(line, pts["beside-"])
        assert (v.region, v.stable) == ("unstable", False), (line, v)
        assert v.reason.startswith("linearly unstable: c = det P < 0: a real pair of eigenvalues"), v.reason
        re_part, _ = eigen_real_part(line[0], *pts["beside-"])
        # bound: model -- c = -2 TOL S puts the real pair at |Re lambda| ~ sqrt(2 TOL) |lambda|
        # ~ 1e-4 |lambda|; eigvals' rounding is ~1e-15 of |lambda|: compared with TOL
        assert re_part > TOL, re_part
        v = verdict(line, pts["beside+"])
        assert v.region in ("energy", "gyroscopic"), (line, v)
        re_part, _ = eigen_real_part(line[0], *pts["beside+"])
        # bound: model -- purely imaginary eigenvalues: eigvals' rounding ~1e-15 |lambda| << TOL
        assert re_part < TOL / 100, re_part


def test_double_frequency_boundary_b2_equals_4c():
    """b^2 = 4c: inside the band a double frequency (the 1:1 resonance) -- undecided ("degenerate")
    unless the Hessian is definite; beside it, b^2 < 4c is a Krein collision passed (unstable,
    confirmed by eigvals) and b^2 > 4c linearly stable (energy, or gyroscopic decided by
    Kovalev-Savchenko)."""
    for line, pts in band_points("double"):
        for label in ("on+", "on-"):
            v = verdict(line, pts[label])
            if v.region == "energy":
                assert v.stable is True and (1, -1) in v.resonances, v
                assert v.reason.startswith("energy: the Hessian is definite"), v.reason
            else:
                assert (v.region, v.stable) == ("unstable", None), (line, label, v)
                assert v.reason == "a double frequency (b^2 = 4c within tolerance): degenerate", v.reason
        v = verdict(line, pts["beside-"])
        if v.region != "energy":
            assert (v.region, v.stable) == ("unstable", False), (line, v)
            assert v.reason.startswith("linearly unstable: b^2 < 4c: a complex quadruple"), v.reason
            re_part, _ = eigen_real_part(line[0], *pts["beside-"])
            # bound: model -- d = -2 TOL S puts |Re lambda| at ~ sqrt(2 TOL) |lambda| / 2 ~ 7e-5
            # |lambda|; eigvals' rounding near a double eigenvalue is ~sqrt(u) |lambda| ~ 1e-8
            assert re_part > TOL, re_part
        v = verdict(line, pts["beside+"])
        assert v.region in ("energy", "gyroscopic"), (line, v)
        assert v.resonances == [], v.resonances
        if v.region == "gyroscopic":
            assert v.stable is True, v


@pytest.mark.parametrize("k", [2, 3])
def test_resonance_boundaries_omega1_equals_k_omega2(k):
    """omega1 = k omega2 (order k + 1): inside the band the resonance is listed, as the only one of
    order <= 4, with the sign the Krein signs give (k1 alpha1 + k2 alpha2 = 0); gyroscopic points
    are undecided (condition 2), energy points stable whatever the resonance; beside it nothing is
    listed and gyroscopic points are Kovalev-Savchenko stable (D0 far from 0 there)."""
    for line, pts in band_points(f"resonance{k}"):
        for label in ("on+", "on-"):
            v = verdict(line, pts[label])
            a1, a2 = v.signs[0] * v.frequencies[0], v.signs[1] * v.frequencies[1]
            kk = (1, -k) if v.signs[0] == v.signs[1] else (1, k)
            assert v.resonances == [kk] == expected_resonances(a1, a2), (line, label, v.resonances)
            if v.region == "gyroscopic":
                assert v.stable is None, v
                assert v.reason == (f"undecided: resonance(s) [{kk}] of order <= 4 (condition 2 of "
                                    "Kovalev-Savchenko fails)"), v.reason
            else:
                assert v.region == "energy" and v.stable is True, v
                assert v.reason.endswith(f"stable (resonances [{kk}] listed)"), v.reason
        for label in ("beside+", "beside-"):
            v = verdict(line, pts[label])
            assert v.resonances == [] == expected_resonances(v.signs[0] * v.frequencies[0],
                                                             v.signs[1] * v.frequencies[1]), v
            assert v.stable is True, (line, label, v)
            if v.region == "gyroscopic":
                assert v.reason.startswith("Kovalev-Savchenko: simple frequencies, no resonance of order <= 4"), v


def test_d0_equals_zero_boundary():
    """D0 = 0 in the gyroscopic region: inside the band undecided (condition 3 fails), beside it
    Kovalev-Savchenko stable on both sides; in the energy region stable on and beside it."""
    n_gyro = 0
    for line, pts in band_points("D0"):
        for label in ("on+", "on-"):
            v = verdict(line, pts[label])
            if v.region == "gyroscopic":
                n_gyro += 1
                assert v.stable is None, (line, label, v)
                assert v.reason.startswith("undecided: D0 = ") and v.reason.endswith(
                    "is zero within tolerance (condition 3 fails)"), v.reason
            else:
                assert v.region == "energy" and v.stable is True, v
        for label in ("beside+", "beside-"):
            v = verdict(line, pts[label])
            assert v.stable is True, (line, label, v)
            if v.region == "gyroscopic":
                assert v.reason == (f"Kovalev-Savchenko: simple frequencies, no resonance of order <= 4, "
                                    f"D0 = {v.D0:.12g} != 0"), v.reason
    assert n_gyro >= 2, n_gyro


@pytest.mark.parametrize("family, alpha", [("conical", 0.5), ("conical", 1.25), ("hyperboloidal", 1.0),
                                           ("hyperboloidal", 0.5)])
def test_existence_edge(family, alpha):
    """|cos theta0| = 1: the conical (alpha beta = +-1) and hyperboloidal (alpha beta = +-(4 - 3 alpha))
    families end where they reach the cylindrical one.  At alphas where the edge is a representable
    number the root found is exact, and the family does not exist there (the strict relation);
    one ulp inside it exists, beyond it does not."""
    m = m_exist(family)
    for sign in (1.0, -1.0):
        lo, hi = (0.0, sign * 10.0) if sign > 0 else (sign * 10.0, 0.0)
        beta = brentq(lambda b: m(alpha, b), lo, hi, xtol=1e-300, rtol=4 * 2.0 ** -52)
        # exact: alpha and the edge beta are binary fractions here, the root is exact
        assert m(alpha, beta) == 0.0, (family, alpha, beta)
        v = V.verdict(family, alpha, beta)
        assert (v.region, v.stable) == ("none", None), v
        assert v.reason.startswith(f"the {family} precession does not exist here: it needs"), v.reason
        inside = np.nextafter(beta, 0.0)
        assert V.exists(family, alpha, inside) and V.verdict(family, alpha, inside).region != "none"
        outside = np.nextafter(beta, sign * np.inf)
        assert not V.exists(family, alpha, outside)
        assert V.verdict(family, alpha, outside).region == "none"


def test_cylindrical_family_exists_everywhere():
    alphas = np.linspace(0.05, 2.0, 7)
    assert np.all(V.exists("cylindrical", alphas[:, None], np.linspace(-50, 50, 9)[None, :]))
    # exact: a predicate at an input far outside the others' ranges (no tolerance)
    assert V.exists("cylindrical", 1.3, 1e6) is True


# --------------------------------------------------------------------------- invariants

ALPHA = st.floats(0.05, 2.0)
BETA = st.floats(-3.0, 3.0)


def _check_invariants(family, alpha, beta):
    v = V.verdict(family, alpha, beta)
    region, stable = (int(x) for x in V.classify({k: np.asarray(val) for k, val in
                                                   V.kernel_data(family, alpha, beta).items()}))
    assert V.REGIONS[region] == v.region
    assert {1: True, 0: False, -1: None}[stable] == v.stable
    assert (v.region == "none") == (not V.exists(family, alpha, beta))
    if v.region == "none":
        assert v.stable is None
        return
    re_part, definite = eigen_real_part(family, alpha, beta)
    if v.region == "energy":
        assert v.stable is True and definite
    if v.region == "gyroscopic":
        assert not definite
        a1, a2 = v.signs[0] * v.frequencies[0], v.signs[1] * v.frequencies[1]
        assert v.resonances == expected_resonances(a1, a2)
        if v.stable:
            # gyroscopic and stable => no resonance of order <= 4, simple frequencies, D0 != 0
            assert v.resonances == [] and v.frequencies[0] - v.frequencies[1] > TOL * v.frequencies[0]
            assert abs(m_d0(data_at(family, alpha, beta))) > TOL
        # bound: model -- simple imaginary eigenvalues: eigvals' rounding ~1e-15 |lambda| (far from
        # a double eigenvalue, which the band excludes) against the TOL of the rules
        assert re_part < TOL
    if v.region == "unstable" and v.stable is False:
        # bound: model -- the rules call it unstable beyond |Re| > TOL |lambda|; eigvals agrees to
        # ~sqrt(u) near a double eigenvalue: compared with TOL/10
        assert re_part > TOL / 10, (family, alpha, beta, re_part)


@pytest.mark.parametrize("family", V.FAMILIES)
@settings(max_examples=60, deadline=None, derandomize=True)
@given(alpha=ALPHA, beta=BETA)
def test_invariants_hold_everywhere(family, alpha, beta):
    """At any (alpha, beta): the scalar verdict equals the vectorised classify; 'none' iff the family
    does not exist; energy => definite Hessian and stable; gyroscopic => indefinite, imaginary
    eigenvalues and the resonances an independent enumeration lists; gyroscopic and stable => no
    resonance of order <= 4, simple frequencies, D0 != 0; unstable and decided => an eigenvalue with
    a real part (eigvals)."""
    _check_invariants(family, alpha, beta)


@pytest.mark.parametrize("family", V.FAMILIES)
def test_map_classification_equals_the_pointwise_verdict(family):
    """The vectorised classify of a map (the CLI's and the figures' path) equals the scalar verdict
    at every point of a small grid spanning every region."""
    from runtime.regular_precessions.maps import precession_map
    mp = precession_map(family, n=13, backend="python")
    for i in range(13):
        for j in range(13):
            v = V.verdict(family, float(mp.alpha[i, j]), float(mp.beta[i, j]))
            assert V.REGIONS[mp.region[i, j]] == v.region
            assert {1: True, 0: False, -1: None}[int(mp.stable[i, j])] == v.stable


# --------------------------------------------------------------------------- the verdict records

def expected_record(family, alpha, beta, region, stable, reason):
    """The Verdict the rules must return at a point, its fields built here from the kernel outputs
    and the family's existence relation (REPORT rp:<family>-existence), the region, verdict and
    reason being the test's expectation."""
    d = data_at(family, alpha, beta)
    ct = {"cylindrical": 1.0, "conical": alpha * beta, "hyperboloidal": alpha * beta / (4 - 3 * alpha)}[family]
    minors = (d["m1"], d["m2"], d["m3"], d["m4"])
    if region in ("none", "unstable"):
        return V.Verdict(family, alpha, beta, region, stable, reason, ct, None, None, None, None, [], d["b"], d["c"], minors)
    w, s = (d["omega1"], d["omega2"]), (int(d["sign1"]), int(d["sign2"]))
    res = expected_resonances(s[0] * w[0], s[1] * w[1])
    return V.Verdict(family, alpha, beta, region, stable, reason, ct, w, s, d["D0"], (d["beta11"], d["beta12"], d["beta22"]),
                     res, d["b"], d["c"], minors)


def _same(a, b):
    """Verdicts equal field by field, NaN equal to NaN."""
    for f in a.__dataclass_fields__:
        x, y = getattr(a, f), getattr(b, f)
        flat_x, flat_y = (np.asarray(x, dtype=object).ravel().tolist() if isinstance(x, tuple) else [x],
                          np.asarray(y, dtype=object).ravel().tolist() if isinstance(y, tuple) else [y])
        assert len(flat_x) == len(flat_y), (f, x, y)
        for p, q in zip(flat_x, flat_y):
            assert p == q or (isinstance(p, float) and isinstance(q, float) and math.isnan(p) and math.isnan(q)), (f, x, y)


def _unstable_reason(family, alpha, beta, why):
    d = data_at(family, alpha, beta)
    return f"linearly unstable: {why} (b = {d['b']:.12g}, c = {d['c']:.12g})"


RECORDS = [
    # (family, alpha, beta, region, stable, reason or a function of the kernel data) at points far from
    # every boundary, one per branch of the rules (the regions of the maps, README)
    ("conical", 1.0, 2.0, "none", None,
     "the conical precession does not exist here: it needs |alpha beta| < 1 (cos theta0 = 2)"),
    ("hyperboloidal", 1.5, 1.0, "none", None,
     "the hyperboloidal precession does not exist here: it needs |alpha beta| < |4 - 3 alpha| (cos theta0 = -3)"),
    ("cylindrical", 0.9, 1.3, "unstable", False, "c = det P < 0: a real pair of eigenvalues"),
    ("cylindrical", 0.9, 0.0, "unstable", False, "b^2 < 4c: a complex quadruple of eigenvalues (Krein collision passed)"),
    ("hyperboloidal", 1.9, 0.0, "unstable", False, "b <= 0: the squared frequencies are not positive"),
    ("cylindrical", 1.5, 2.0, "energy", True, "energy: the Hessian is definite, H2 a Lyapunov function (Dirichlet): stable"),
    ("conical", 1.4, 0.5, "energy", True, "energy: the Hessian is definite, H2 a Lyapunov function (Dirichlet): stable"),
    ("cylindrical", 0.9, 1.0, "gyroscopic", True, None),
    ("hyperboloidal", 1.5, 0.3, "gyroscopic", True, None),
]


@pytest.mark.parametrize("family, alpha, beta, region, stable, reason", RECORDS)
def test_verdict_records(family, alpha, beta, region, stable, reason):
    """Every field of the Verdict at a point of each branch: the kernel outputs it reports, the
    existence relation's cos theta0, the resonances, and the reason verbatim."""
    d = data_at(family, alpha, beta)
    if region == "unstable":
        reason = _unstable_reason(family, alpha, beta, reason)
    if reason is None:
        reason = f"Kovalev-Savchenko: simple frequencies, no resonance of order <= 4, D0 = {d['D0']:.12g} != 0"
    v = V.verdict(family, alpha, beta)
    _same(v, expected_record(family, alpha, beta, region, stable, reason))


def test_energy_at_a_double_frequency_reports_the_linear_steps_frequencies(monkeypatch):
    """Where the Hessian is definite but the kernel's frequency formulas are not defined (NaN at a
    double frequency: sqrt of a negative rounding residue), the verdict is the energy's, with the
    frequencies of the linear step (runtime.normal_form.linear_kind), both of the energy's sign, and
    the 1:1 listed.  Synthetic kernel data: b = 2, c = 1 (frequencies 1, 1), minors of a negative
    definite matrix."""
    data = {f: np.float64(np.nan) for f in V.FIELDS}
    data.update(b=np.float64(2.0), c=np.float64(1.0), m1=np.float64(-1.0), m2=np.float64(1.0), m3=np.float64(-1.0),
                m4=np.float64(1.0))
    monkeypatch.setattr(V, "kernel_data", lambda *a, **k: dict(data))
    v = V.verdict("cylindrical", 1.0, 1.0)
    assert (v.region, v.stable) == ("energy", True)
    # exact: the roots of x^2 + 2x + 1 are -1, -1: frequencies 1, 1
    assert v.frequencies == (1.0, 1.0) and v.signs == (-1, -1)
    assert v.resonances == [(1, -1), (2, -2)]
    assert v.reason == ("energy: the Hessian is definite, H2 a Lyapunov function (Dirichlet): stable "
                        "(resonances [(1, -1), (2, -2)] listed)")


def test_the_tolerance_reaches_every_rule():
    """A wider tol widens every band the same way in the scalar verdict and in classify: at a point
    1e-5 (relative) off the 1:2 resonance the default tol decides (stable), tol = 1e-4 lists the
    resonance (undecided); at a point 1e-5 off D0 = 0 likewise."""
    checked = set()
    for kind, (line, lo, hi) in [("resonance2", c) for c in crossings("resonance2") if c[0][0] == "cylindrical"] + \
            [("D0", c) for c in crossings("D0")]:
        if kind in checked:
            continue
        x = solve(line, lo, hi, kind, 1e-5)
        a, b = point(line, x)
        v1, v2 = V.verdict(line[0], a, b), V.verdict(line[0], a, b, tol=1e-4)
        if v1.region != "gyroscopic":      # the energy region decides without these rules
            continue
        checked.add(kind)
        assert v1.stable is True and v2.stable is None, (kind, v1.reason, v2.reason)
        data = V.kernel_data(line[0], np.array([a]), np.array([b]))
        if kind == "resonance2":       # the scalar verdict's list too (the reason names it)
            assert v1.resonances == [] and v2.resonances and v2.reason.startswith("undecided: resonance(s)")
        # bound: decision band -- tol = 1e-4 is 10x the point's 1e-5 offset (inside the band),
        # the default 1e-8 is 1e-3x of it (outside)
        assert V.classify(data)[1].tolist() == [1] and V.classify(data, tol=1e-4)[1].tolist() == [-1]
        # bound: decision band -- as above (the point lies 1e-5 off the boundary, inside tol = 1e-4)
        assert V.conditions(data, tol=1e-4)["resonant" if kind == "resonance2" else "d0zero"].tolist() == [True]
    assert checked == {"resonance2", "D0"}


def _crafted(monkeypatch, **fields):
    """verdict() on kernel outputs given here (the others NaN), the family's own checks kept: the
    branches of the reason on exact invariants that no (alpha, beta) reaches exactly.  Returns
    the list of backends kernel_data was asked for."""
    asked = []

    def fake(family, alpha, beta, backend="python"):
        asked.append(backend)
        return {f: np.float64(fields.get(f, math.nan)) for f in V.FIELDS}
    monkeypatch.setattr(V, "kernel_data", fake)
    return asked


INDEFINITE = dict(m1=1.0, m2=-1.0, m3=1.0, m4=1.0)
#: (b, c, the reason's clause) in the unstable region: every branch, at its ties (c = 0 with
#: b <= 0, b^2 = 4c with b < 0: exact in binary) and inside
UNSTABLE_REASONS = [(-1.0, 0.0, "b <= 0"), (-2.0, 1.0, "b <= 0"), (-2.0, 0.9, "b <= 0"), (1.0, -1.0, "c = det P < 0"),
                    (1.0, 1.0, "b^2 < 4c"), (0.0, 1.0, "b^2 < 4c"), (-1.0, -1.0, "c = det P < 0")]


@pytest.mark.parametrize("b, c, clause", UNSTABLE_REASONS)
def test_unstable_reason_on_exact_invariants(monkeypatch, b, c, clause):
    _crafted(monkeypatch, b=b, c=c, **INDEFINITE)
    v = V.verdict("cylindrical", 1.0, 1.0)
    assert (v.region, v.stable) == ("unstable", False)
    assert v.reason.startswith(f"linearly unstable: {clause}"), v.reason
    assert v.reason.endswith(f"(b = {b:.12g}, c = {c:.12g})")


def test_degenerate_reason_follows_the_tolerance(monkeypatch):
    """c = 1e-5 b^2: a zero frequency within tol = 1e-4 (undecided, "degenerate"), elliptic at the
    default tol; b^2 - 4c = 1e-5 b^2 likewise a double frequency within tol = 1e-4."""
    for c, what in ((1e-5, "a zero frequency (c = 0 within tolerance)"),
                    (0.25 - 2.5e-6, "a double frequency (b^2 = 4c within tolerance)")):
        _crafted(monkeypatch, b=1.0, c=c, **INDEFINITE)
        v = V.verdict("cylindrical", 1.0, 1.0, tol=1e-4)
        assert (v.region, v.stable, v.reason) == ("unstable", None, what + ": degenerate")
        # bound: decision band -- c and b^2 - 4c are 1e-5 b^2, outside the default band 1e-8
        assert V.nf.LINEAR_KINDS[int(V.nf.linear_kind(1.0, c)[0])] == "elliptic"


def test_energy_at_a_double_frequency_uses_the_linear_step(monkeypatch):
    """Definite Hessian, b = 8, c = 16 (the double root x = -4: frequencies 2, 2), the kernel's
    frequencies undefined (NaN): both modes take the energy's sign, and the 1:1 and 2:2
    resonances of (2, 2) are listed."""
    _crafted(monkeypatch, b=8.0, c=16.0, m1=1.0, m2=1.0, m3=1.0, m4=1.0)
    v = V.verdict("cylindrical", 1.0, 1.0)
    # exact: sqrt(-x) of the exact double root -4
    assert (v.region, v.stable, v.frequencies, v.signs) == ("energy", True, (2.0, 2.0), (1, 1))
    assert v.resonances == [(1, -1), (2, -2)]
    _crafted(monkeypatch, b=8.0, c=16.0, m1=-1.0, m2=1.0, m3=-1.0, m4=1.0)
    v = V.verdict("cylindrical", 1.0, 1.0)
    # exact: as above, the signs from the negative definite minors
    assert (v.frequencies, v.signs, v.resonances) == ((2.0, 2.0), (-1, -1), [(1, -1), (2, -2)])


def test_verdict_passes_its_backend(monkeypatch):
    asked = _crafted(monkeypatch, b=1.0, c=-1.0, **INDEFINITE)
    V.verdict("cylindrical", 1.0, 1.0)
    V.verdict("cylindrical", 1.0, 1.0, backend="c")
    assert asked == ["python", "c"]


def test_backend_is_checked():
    for call in (lambda: V.kernel_data("cylindrical", 1.0, 1.0, backend="fortran"),
                 lambda: V.verdict("cylindrical", 1.0, 1.0, backend=None)):
        with pytest.raises(V.InputError) as err:
            call()
        assert str(err.value).startswith("backend must be 'python' or 'c', got ")
    # the C kernels and the numpy ones decide alike (bit for bit equal outputs: README "numpy")
    a = V.verdict("conical", 1.4, 0.5, backend="c")
    # exact: the C and numpy kernels print the same expression trees (test_all_kernels: bit for bit)
    assert a == V.verdict("conical", 1.4, 0.5)


def test_input_checks_return_floats_and_name_the_first_bad_value():
    """check_alpha / check_beta: a scalar in, a Python float out; an array (of ints, Fractions) in, a
    float array out; the message names the first offending entry, not the first entry."""
    from fractions import Fraction
    for check in (V.check_alpha, V.check_beta):
        # exact: types, not values (0.5 is exact in float32)
        assert type(check(1)) is float and type(check(np.float32(0.5))) is float
        a = check([1, Fraction(1, 2)])
        # exact: 1 and 1/2 are floats
        assert a.dtype == np.float64 and a.tolist() == [1.0, 0.5]
    for values, msg in (([0.5, -1.0], "alpha = C/A must be finite and positive, got -1.0"),
                        ([1.0, 2.0, 2.5], "alpha = C/A must be <= 2 for a rigid body (C <= A + B = 2A), got 2.5"),
                        ([1.5, math.inf], "alpha = C/A must be finite and positive, got inf")):
        with pytest.raises(V.InputError) as err:
            V.check_alpha(np.array(values))
        assert str(err.value) == msg
    for values, msg in (([1.0, math.nan, math.inf], "beta must be finite, got nan"),
                        ([1.0, 2.0, -math.inf], "beta must be finite, got -inf")):
        with pytest.raises(V.InputError) as err:
            V.check_beta(np.array(values))
        assert str(err.value) == msg
    with pytest.raises(V.InputError) as err:
        V.kernel_data("cylindrical", np.array([1.0, 1.5]), np.array([0.5, math.nan]))
    assert str(err.value) == "beta must be finite, got nan"


def test_cos_theta0_shapes_types_and_the_singular_alpha():
    """cos theta0 broadcasts alpha against beta (the cylindrical ones as well), is float for int or
    Fraction inputs, and is inf / nan at alpha = 4/3 (hyperboloidal) without a warning."""
    from fractions import Fraction
    for family in V.FAMILIES:
        for a, b, shape in ((np.ones(3), 0.5, (3,)), (0.5, np.ones(3), (3,)), (np.ones((2, 1)), np.ones(3), (2, 3))):
            assert np.shape(V.cos_theta0(family, a, b)) == shape, (family, shape)
        assert V.cos_theta0(family, [Fraction(1, 2)], [Fraction(1, 2)]).dtype == np.float64
        assert V.cos_theta0(family, np.array([1]), np.array([0])).dtype == np.float64
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        # exact: 4 - 3 * (4/3) is 0.0 in binary64 (3 * 1.3333333333333333 rounds to 4)
        c = V.cos_theta0("hyperboloidal", np.array([4 / 3, 4 / 3]), np.array([1.0, 0.0]))
    assert math.isinf(c[0]) and math.isnan(c[1])


def test_kernel_data_paths(monkeypatch):
    """One point with backend python: the plain-float path (the kernel called with floats); arrays:
    the array path; backend c: the compiled kernels, for one point too; mixed array / float inputs
    broadcast.  Points where the family does not exist, or the kernel is undefined (c < 0), give
    NaN without a warning (no arccos outside [-1, 1], no sqrt of a negative number warned)."""
    from runtime.regular_precessions import ckernels
    calls = []
    real_c = ckernels.normal_form
    monkeypatch.setattr(ckernels, "normal_form", lambda *a: calls.append("c") or real_c(*a))
    rp = V._rp()

    class Spy:
        def __getattr__(self, name):
            fn = getattr(rp, name)
            return lambda *a: calls.append(("py", type(a[0]).__name__)) or fn(*a)
    monkeypatch.setattr(V, "_rp", lambda: Spy())
    one = V.kernel_data("conical", 1.4, 0.5)
    assert calls == [("py", "float")] and all(type(v) is np.float64 for v in one.values())
    calls.clear()
    V.kernel_data("conical", np.array([1.4]), np.array([0.5]))
    assert calls == [("py", "ndarray")]
    calls.clear()
    c_one = V.kernel_data("conical", 1.4, 0.5, backend="c")
    assert calls == ["c"]
    # exact: the C and numpy kernels print the same expression trees (test_all_kernels: bit for bit)
    assert {k: float(v) for k, v in c_one.items()} == {k: float(v) for k, v in one.items()}
    calls.clear()
    mixed = V.kernel_data("conical", np.array([1.4, 0.9]), 0.5)
    assert calls == [("py", "ndarray")] and mixed["b"].shape == (2,)
    # exact: the same kernel on the same floats, elementwise
    assert float(mixed["b"][0]) == float(one["b"])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for backend in V.BACKENDS:
            # alpha beta = 1.8 and -1.8: no conical precession; the kernel's frequencies undefined
            # (NaN: sqrt of a negative number) at b < 0 (cylindrical 0.3, 0.1; hyperboloidal 1.9,
            # 0.2), b^2 < 4c (cylindrical 0.5, 0.5) and c < 0 (conical 0.5, 1.0: omega2)
            d = V.kernel_data("conical", np.array([1.8, 1.8, 1.4]), np.array([1.0, -1.0, 0.5]), backend=backend)
            assert np.isnan(d["b"][:2]).all() and not np.isnan(d["b"][2])
            for family, a, b in (("cylindrical", 0.3, 0.1), ("hyperboloidal", 1.9, 0.2), ("conical", 1.8, 1.0),
                                 ("cylindrical", 0.5, 0.5), ("conical", 0.5, 1.0)):
                for d in (V.kernel_data(family, a, b, backend=backend),
                          V.kernel_data(family, np.array([a]), np.array([b]), backend=backend)):
                    assert np.isnan(d["omega2"]).all()


BAD = [
    (dict(family="sideways", alpha=1.0, beta=1.0), "family must be one of cylindrical, conical, hyperboloidal, got 'sideways'"),
    (dict(family="cylindrical", alpha="a", beta=1.0), "alpha must be a real number, got the string 'a'"),
    (dict(family="cylindrical", alpha=1.0, beta="b"), "beta must be a real number, got the string 'b'"),
    (dict(family="cylindrical", alpha=1.0, beta=math.nan), "beta must be finite, got nan"),
    (dict(family="cylindrical", alpha=0.0, beta=1.0), "alpha = C/A must be finite and positive, got 0.0"),
    (dict(family="cylindrical", alpha=2.5, beta=1.0), "alpha = C/A must be <= 2 for a rigid body (C <= A + B = 2A), got 2.5"),
]


@pytest.mark.parametrize("kw, msg", BAD)
def test_bad_input_messages(kw, msg):
    for fn in (V.verdict, V.taylor):
        with pytest.raises(V.InputError) as err:
            fn(**kw)
        assert str(err.value) == msg


def test_taylor_packing_and_order():
    """taylor() maps the kernel's outputs to exponents in the packing of the derivation
    (derive/regular_precessions/taylor.py ``exponents``), degrees 2..order, zeros dropped; order is
    validated; a point where the family does not exist is refused."""
    from derive.regular_precessions.taylor import exponents
    for family, a, b in (("cylindrical", 0.9, 1.0), ("conical", 1.4, 0.5), ("hyperboloidal", 1.5, 0.3)):
        x = b if family == "cylindrical" else math.acos(float(V.cos_theta0(family, a, b)))
        vals = getattr(V._rp(), f"{family}_taylor")(a, x)
        keys = [e for d in range(2, 5) for e in exponents(d)]
        want = {e: float(v) for e, v in zip(keys, vals) if float(v) != 0.0}
        assert V.taylor(family, a, b) == want
        assert V.taylor(family, a, b, order=3) == {e: c for e, c in want.items() if sum(e) <= 3}
        assert {sum(e) for e in V.taylor(family, a, b, order=2)} == {2}
        for bad in (1, 5, 2.0, True):
            with pytest.raises(V.InputError) as err:
                V.taylor(family, a, b, order=bad)
            assert str(err.value) == f"order must be an integer in 2..4 (make derive RP_TAYLOR_ORDER=N for more), got {bad!r}"
    with pytest.raises(V.InputError) as err:
        V.taylor("conical", 1.0, 2.0)
    assert str(err.value) == "the conical precession does not exist at alpha = 1.0, beta = 2.0"
