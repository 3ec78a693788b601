"""The regular precessions' kernels against a reference that shares no code with them.

The reference (tests/regular_precessions/independent_model.py): the attitude Hamiltonian
H = T - omega0 K.e_n + V of the symmetric satellite written from scratch in mpmath, in tilted
Cardan angles (not the 3-1-3 charts of derive/regular_precessions/model.py), by a numerical
Legendre transform at 50 digits; the equilibrium found by mpmath.findroot on grad H = 0 from a
perturbed start near the family's known axis; the Taylor coefficients of degrees 2..4 by
100-digit central differences (error <= 1e-28, module docstring there).  Nothing is imported from
derive/ or runtime/regular_precessions by the model.

What is compared with what (at the points of ``POINTS``: energy, gyroscopic (Kovalev-Savchenko)
and linearly unstable points of every family that has them; the conical family has no
gyroscopic region):
  * the generated kernel <family>_normal_form (runtime.regular_precessions.verdict.kernel_data,
    chart "r" or "t" of derive/regular_precessions/kernels.py) against the chart invariants of
    the reference: b, c of lambda^4 + b lambda^2 + c and omega1 >= omega2 with their Krein
    signs (50 digits, from the reference's Hessian: independent_model.linear_invariants), the
    region (definiteness of the Hessian: Sylvester's law of inertia, invariant under the
    congruence of a change of chart), and beta11, beta12, beta22, D0 of runtime.normal_form.
    kovalev_savchenko on the REFERENCE's Taylor coefficients (rounded to double).  The
    fourth-order Birkhoff normal form of a non-resonant equilibrium is unique once the modes are
    ordered (omega1 >= omega2) and signed (alpha_k = sign_k omega_k): the beta's and D0 are the
    same in every canonical chart.  The two reductions differ by the origin of the cyclic spin
    angle, phi' = phi + f(q), i.e. by p -> p + p_phi grad f(q): a canonical change, so the
    reduced problems are canonically conjugate;
  * the generated Taylor kernel <family>_taylor (its outputs keyed by their names in
    generated/kernels.json) through the same normaliser against the same references
    (frequencies, signs, beta's, D0): what the earlier tests compared with code that shares its
    derivation (test_families.py); and verdict.taylor, the runtime's reading of that kernel,
    against the names (``test_verdict_taylor_reads_the_kernel_by_its_names``).

Bounds (``LINEAR_BOUND``, ``NORMAL_FORM_BOUND``, with their tags): relative errors of the kernels'
double evaluation, measured in both environments of tests/README.md x >= 4.  The reference's
own error (<= 1e-28 in the coefficients, 1e-16 from rounding them to double for the normaliser)
is inside.  A 1e-6 relative error of one Taylor coefficient, of a frequency, of a beta or of D0,
or a factor 2 in beta12, exceeds them by >= 1e3 (``test_planted_errors_fail_by_orders_of_magnitude``).
"""
import functools
import math

import mpmath
import pytest

from runtime.normal_form import kovalev_savchenko
from runtime.regular_precessions import verdict as V
from tests.regular_precessions import independent_model as M

#: (alpha, beta) per family.  Regions (from the reference, asserted in test_regions): cylindrical
#: energy, gyroscopic x 2, unstable (complex quadruple); conical energy x 2, unstable (real pair);
#: hyperboloidal energy, gyroscopic x 2, unstable.  Away from the region boundaries, from the
#: resonances of order <= 4 and from D0 = 0 (the kernel and the reference decide the same).
POINTS = {"cylindrical": [(1.5, 2.0), (0.9, 1.0), (1.3, -1.5), (0.5, 1.0)],
          "conical": [(1.4, 0.5), (1.2, -0.25), (0.5, 0.5)],
          "hyperboloidal": [(0.5, 0.5), (1.5, 0.3), (1.8, -0.75), (1.5, 0.02)]}
REGIONS = {"cylindrical": ["energy", "gyroscopic", "gyroscopic", "unstable"],
           "conical": ["energy", "energy", "unstable"],
           "hyperboloidal": ["energy", "gyroscopic", "gyroscopic", "unstable"]}
CASES = [(f, a, b) for f, pts in POINTS.items() for a, b in pts]

# bound: measured 2.9e-15 (AVX2), 2.9e-15 (noAVX2) x 6.9: the relative error of the kernel's b, c,
# omega1, omega2 (c and omega2 of the hyperboloidal gyroscopic points carry the largest, a
# cancellation b^2 - 4c of 0.95 b^2) against the 50-digit reference
LINEAR_BOUND = 2e-14
# bound: measured 1.4e-14 (AVX2), 1.6e-14 (noAVX2) x 4.7: beta_ij relative to max|beta| and D0
# relative to the size of its terms |beta11| a2^2 + 2 |beta12 a1 a2| + |beta22| a1^2 (the quantity
# of the D0 = 0 test), both from the kernel and from the Taylor kernel through the normaliser,
# against the normaliser on the reference's coefficients (two double normal forms)
NORMAL_FORM_BOUND = 7.5e-14


@functools.lru_cache(maxsize=None)
def reference(family, alpha, beta):
    """The reference's invariants at (alpha, beta) (50 digits, then floats) and its normal form."""
    inv = M.linear_invariants(M.taylor(family, alpha, beta, degree=2))   # degree 4 only where needed
    out = {"b": float(inv["b"]), "c": float(inv["c"]), "definite": inv["definite"], "omega": None,
           "signs": None, "region": "unstable", "ks": None}
    if inv["omega"] is not None:
        out["omega"] = tuple(float(w) for w in inv["omega"])
        out["signs"] = inv["signs"]
        out["region"] = "energy" if inv["definite"] else "gyroscopic"
        out["ks"] = kovalev_savchenko(M.taylor_float(family, alpha, beta))
    return out


def _manifest(kernel):
    import json
    from pathlib import Path
    doc = json.loads((Path(__file__).resolve().parents[2] / "generated" / "kernels.json").read_text())
    (k,) = [k for p in doc["papers"] if p["key"] == "regular_precessions" for k in p["kernels"] if k["name"] == kernel]
    return k


def _taylor_kernel(family):
    from runtime.loader import load_python
    return getattr(load_python("regular_precessions"), f"{family}_taylor")


_ORIGINAL = {f: _taylor_kernel(f) for f in V.FAMILIES}


@functools.lru_cache(maxsize=None)
def _taylor_cached(family, alpha, beta):
    return tuple(sorted(_taylor_values(family, alpha, beta).items()))


def _taylor_values(family, alpha, beta):
    """The generated <family>_taylor at (alpha, beta), each output keyed by its exponents, read from
    its name in generated/kernels.json ("t" a1 b1 a2 b2); x = beta or theta0 = acos(cos theta0) from
    the existence relation (the kernel's argument, derive/regular_precessions/kernels.py)."""
    names = [o["name"] for o in _manifest(f"{family}_taylor")["outputs"]]
    c0 = {"cylindrical": None, "conical": alpha * beta, "hyperboloidal": alpha * beta / (4 - 3 * alpha)}[family]
    x = beta if c0 is None else math.acos(c0)
    vals = _taylor_kernel(family)(alpha, x)
    return {tuple(int(ch) for ch in n[1:]): float(v) for n, v in zip(names, vals) if float(v) != 0.0}


def kernel_taylor(family, alpha, beta):
    """The Taylor kernel's coefficients at (alpha, beta), cached (one kernel call per point); a
    monkeypatched kernel (the planted errors) is called as it is."""
    if _taylor_kernel(family) is _ORIGINAL[family]:
        return dict(_taylor_cached(family, alpha, beta))
    return _taylor_values(family, alpha, beta)


@functools.lru_cache(maxsize=None)
def _normalise(items):
    return kovalev_savchenko(dict(items))


def _nf(ks):
    (b11, b12), (_, b22) = ks.beta
    return b11, b12, b22


def _errors(tag, ref, omega, signs, betas, D0):
    """{quantity: relative error} against the reference; exact mismatches as inf."""
    out = {}
    for k in (0, 1):
        out[f"{tag}omega{k + 1}"] = abs(omega[k] - ref["omega"][k]) / ref["omega"][k]
    out[f"{tag}signs"] = 0.0 if tuple(signs) == tuple(ref["signs"]) else math.inf
    rb = _nf(ref["ks"])
    scale = max(abs(x) for x in rb)
    for name, x, y in zip(("beta11", "beta12", "beta22"), betas, rb):
        out[f"{tag}{name}"] = abs(x - y) / scale
    (a1, a2) = ref["ks"].alpha
    terms = abs(rb[0]) * a2 ** 2 + 2 * abs(rb[1] * a1 * a2) + abs(rb[2]) * a1 ** 2
    out[f"{tag}D0"] = abs(D0 - ref["ks"].D0) / terms
    return out


def discrepancies(family, alpha, beta):
    """{quantity: (error, bound)} of the two kernels at (alpha, beta) against the reference
    (module docstring); exact quantities (region, signs) have bound 0 and error 0 or inf."""
    ref = reference(family, alpha, beta)
    d = {k: float(v) for k, v in V.kernel_data(family, alpha, beta).items()}
    v = V.verdict(family, alpha, beta)
    out = {"b": (abs(d["b"] - ref["b"]) / abs(ref["b"]), LINEAR_BOUND),
           "c": (abs(d["c"] - ref["c"]) / abs(ref["c"]), LINEAR_BOUND),
           # exact: a decision on quantities far from its thresholds at these points
           "region": (0.0 if v.region == ref["region"] else math.inf, 0.0)}
    if ref["omega"] is None:
        return out
    kern = _errors("", ref, (d["omega1"], d["omega2"]), (int(d["sign1"]), int(d["sign2"])),
                   (d["beta11"], d["beta12"], d["beta22"]), d["D0"])
    ks = _normalise(tuple(sorted(kernel_taylor(family, alpha, beta).items())))
    tayl = _errors("taylor kernel: ", ref, ks.frequencies, ks.signs, _nf(ks), ks.D0)
    for name, err in {**kern, **tayl}.items():
        base = name.split(": ")[-1]
        bound = 0.0 if base == "signs" else LINEAR_BOUND if base.startswith("omega") else NORMAL_FORM_BOUND
        out[name] = (err, bound)
    # the stability verdict itself (energy, or Kovalev-Savchenko: no resonance of order <= 4, D0 != 0)
    out["stable"] = (0.0 if v.stable is ref["ks"].stable is True else math.inf, 0.0)
    return out


def worst(family, alpha, beta):
    """(largest error / bound, its quantity); exact quantities count as inf when they differ."""
    r = {k: (e / b if b > 0 else (0.0 if e == 0 else math.inf)) for k, (e, b) in discrepancies(family, alpha, beta).items()}
    k = max(r, key=r.get)
    return r[k], k


# --------------------------------------------------------------------------- the reference itself

def test_the_model_is_a_hamiltonian_of_the_stated_problem():
    """independent_model.self_check: R orthogonal, the kinematics (fast path = general formula
    vee(-(dR/dq) R^T), skew-symmetric), H = p.q' - L = T - K.e_n + V, p_phi = alpha w.s, phi
    cyclic; and the exactly vanishing momentum degrees > 2 at the level of the stencil's rounding."""
    r = M.self_check()
    big = r.pop("momentum degree > 2")
    # bound: model, O(100) operations on O(1) numbers at 50 digits: <= 1e-47 (measured 8e-51)
    assert max(r.values()) < mpmath.mpf("1e-47"), r
    # bound: model, the stencil's rounding 2^4 10^-100 max|H| / (2h)^4 = 1e-28 max|H| (|H| < 10 here)
    assert big < mpmath.mpf("1e-27"), big


@pytest.mark.parametrize("family", V.FAMILIES)
def test_equilibrium_is_the_family_axis(family):
    """findroot, started 3e-3 rad away in both angles, converges to a zero of grad H whose axis is
    the family's (its existence relation, independent_model.axis): the closed forms of
    derive/regular_precessions/families.py confirmed by a search in another chart."""
    for a, b in POINTS[family]:
        z0, s, res = M.equilibrium(family, a, b)
        # bound: model, findroot's stopping test |grad H| < 1e-45 max(1, |z|) (50-digit Newton), |z| < 10
        assert res < mpmath.mpf("1e-44"), (a, b, res)
        want = M.axis(family, a, b)
        # bound: model, the angles' error <= |Hessian^-1| |grad H| <= 1e3 x 1e-45 (|c| >= 0.04)
        assert max(abs(x - y) for x, y in zip(s, want)) < mpmath.mpf("1e-42"), (a, b, s, want)


@pytest.mark.parametrize("family", V.FAMILIES)
def test_stencil_error_model(family):
    """The step h against 2h at the first point of each family: the difference (the truncation
    term x 3/4 plus rounding) is below the error model's 1e-28, far below the 1e-20 the floats
    need; and the gradient at z0 from the same stencil is at its truncation level."""
    a, b = POINTS[family][0]
    coeffs, diff = M.coefficients(family, a, b, check=True)
    # bound: model (independent_model docstring), truncation 4 h^2/6 max|d^6 H| ~ 1e-36 and
    # rounding <= 1e-28 max|H| (measured 2.5e-30 .. 3.3e-30)
    assert diff < mpmath.mpf("1e-26"), diff
    grad = max(abs(v) for e, v in coeffs.items() if sum(e) == 1)
    # bound: model, the first-derivative stencil's truncation h^2/6 |H'''| = 1.7e-37 |H'''|
    assert grad < mpmath.mpf("1e-34"), grad


def test_regions():
    """The reference classifies the points as listed (exact: sign decisions on the 50-digit Hessian
    away from the thresholds), so every family is compared at energy, gyroscopic (where the family
    has them) and unstable points."""
    for fam, pts in POINTS.items():
        assert [reference(fam, a, b)["region"] for a, b in pts] == REGIONS[fam]


# --------------------------------------------------------------------------- the kernels

@pytest.mark.parametrize("family,alpha,beta", CASES)
def test_kernels_equal_the_independent_reference(family, alpha, beta):
    """Every quantity of ``discrepancies`` within its bound (module docstring)."""
    bad = {k: (e, b) for k, (e, b) in discrepancies(family, alpha, beta).items() if not e <= b}
    assert not bad, bad


def test_the_normaliser_on_the_reference_agrees_with_its_50_digit_linear_algebra():
    """runtime.normal_form's linear step on the reference's coefficients (double) against the
    reference's 50-digit frequencies and Krein signs: the conventions (omega1 >= omega2, the sign of
    H2 on each mode) are the same on both sides of the comparisons above."""
    for fam, a, b in CASES:
        ref = reference(fam, a, b)
        if ref["omega"] is None:
            continue
        ks = ref["ks"]
        assert ks.signs == ref["signs"] and ks.frequencies[0] >= ks.frequencies[1]
        for w, r in zip(ks.frequencies, ref["omega"]):
            # bound: measured 4.8e-15 (AVX2), 4.8e-15 (noAVX2) relative x 5.2: the normaliser's linear
            # step in double on the rounded coefficients (worst: the hyperboloidal omega2 = 0.11 omega1)
            assert abs(w - r) <= 2.5e-14 * r, (fam, a, b, w, r)


# --------------------------------------------------------------------------- the test can fail

def _plant(monkeypatch, family, field=None, factor=1.0, taylor_key=None):
    """Kernel outputs with one planted error: ``field`` of kernel_data times ``factor``, or the output
    ``taylor_key`` of the generated <family>_taylor kernel times ``factor``."""
    from runtime.loader import load_python
    kd = V.kernel_data
    if field is not None:
        def kernel_data(*a, **k):
            d = dict(kd(*a, **k))
            d[field] = d[field] * factor
            return d
        monkeypatch.setattr(V, "kernel_data", kernel_data)
    if taylor_key is not None:
        names = [o["name"] for o in _manifest(f"{family}_taylor")["outputs"]]
        j = names.index("t" + "".join(map(str, taylor_key)))
        orig = _ORIGINAL[family]

        def planted(*a, **k):
            vals = list(orig(*a, **k))
            vals[j] = vals[j] * factor
            return tuple(vals)
        monkeypatch.setattr(load_python("regular_precessions"), f"{family}_taylor", planted)


PLANT_POINTS = [("cylindrical", 0.9, 1.0), ("hyperboloidal", 1.5, 0.3), ("conical", 1.4, 0.5)]


@pytest.mark.parametrize("family,alpha,beta", PLANT_POINTS)
def test_planted_errors_fail_by_orders_of_magnitude(family, alpha, beta, monkeypatch):
    """A 1e-6 relative error in one output of the normal-form kernel (b, c, a frequency, a beta,
    D0), a factor 2 in beta12, or a 1e-6 relative error in the largest Taylor coefficient of each
    degree 2, 3, 4 of the Taylor kernel (the generated function's output, monkeypatched), breaks a
    bound by a factor >= 1e3 (planted in memory)."""
    # exact: the unplanted kernels pass (test_kernels_equal_the_independent_reference)
    assert worst(family, alpha, beta)[0] <= 1
    plants = [dict(field=f, factor=1 + 1e-6) for f in ("b", "c", "omega1", "omega2", "beta11", "beta12", "beta22", "D0")]
    plants.append(dict(field="beta12", factor=2.0))
    tay = kernel_taylor(family, alpha, beta)
    for deg in (2, 3, 4):
        keys = [e for e in tay if sum(e) == deg]          # no cubic terms on the cylindrical family
        if keys:
            plants.append(dict(taylor_key=max(keys, key=lambda e: abs(tay[e])), factor=1 + 1e-6))
    for plant in plants:
        with monkeypatch.context() as mp:
            _plant(mp, family, **plant)
            ratio, what = worst(family, alpha, beta)
        # bound: decision threshold, a planted 1e-6 against the bounds' 2e-14 .. 7.5e-14: >= 1e3
        # leaves a margin of 10 for a plant that moves a quantity 1e-4 times its own size
        assert ratio >= 1e3, (plant, ratio, what)


def test_verdict_taylor_reads_the_kernel_by_its_names():
    """runtime.regular_precessions.verdict.taylor (its own packing of the kernel's outputs) equals the
    kernel's outputs keyed by their manifest names (exact: the same kernel call on the same floats)."""
    for fam in V.FAMILIES:
        a, b = POINTS[fam][0]
        assert V.taylor(fam, a, b) == kernel_taylor(fam, a, b), fam
