"""runtime.normal_form's decisions where the mutation run (issue 20, group ``normal_form`` of
tools/mutation.py) found them untested: the input rule's messages and its zeros, Sylvester's rule
on realisable minors, the D0 = 0 test's scale (its band on a Hamiltonian with a cubic part, at two
time scales; its homogeneity), the caller's ``tol`` reaching every rule of ``kovalev_savchenko``
and of the energy case, the definiteness test of the energy case (relative, strict), and the
fields of each verdict (eigenvalues, frequencies, alpha, beta, D0) as KovalevSavchenko documents
them.

The Hamiltonians are built in closed form:
  * H2 = a1 (q1^2 + p1^2)/2 + a2 (q2^2 + p2^2)/2 (diagonal, alpha = (a1, a2); opposite signs:
    indefinite, the theorem decides; equal signs: definite, the energy decides);
  * the quartic beta11 I1^2 + 2 beta12 I1 I2 + beta22 I2^2 (I_k = (q_k^2 + p_k^2)/2), whose
    Birkhoff coefficients are the betas themselves (tests/test_normal_form_boundaries.py);
  * a cubic c q1^3 in the first pair (alpha1 > 0): by the classical second-order Birkhoff
    result (tests/test_normal_form.py, "a cubic term at second order") it adds
    -15 c^2 / (4 alpha1) to beta11 and nothing to beta12, beta22.
Band points are found by root finding on these closed forms at test time: "inside" is
|D0| = tol S / 2, "beside" is 2 tol S (runtime.normal_form's module docstring: zero is
|D0| <= tol S).
"""
from __future__ import annotations

import decimal
import fractions
import itertools
import math
import re
import warnings

import numpy as np
import pytest

from runtime import normal_form as nf
from runtime.normal_form import kovalev_savchenko, linear_normal_form
from tests.test_normal_form_boundaries import expected_d0, oscillators, quartic, solve

# bound: decision threshold -- runtime.normal_form's default tolerance (the band of its rules)
TOL = 1e-8
# bound: model -- the test points sit at half and at twice the band edge |m| = tol (module docstring)
INSIDE, OUTSIDE = 0.5, 2.0
BETAS = (0.3, -0.2, 0.5)            # a quartic part with D0 far from 0 at the frequencies used here


def add(*parts):
    out = {}
    for p in parts:
        for k, v in p.items():
            out[k] = out.get(k, 0.0) + v
    return out


def quartic_scale(b11, b12, b22, a1, a2):
    """S of the D0 = 0 test without a cubic part: max(terms, omega1^2 max|h4|), max|h4| =
    max(|beta11|, 2|beta12|, |beta22|) (the quartic in complex normal coordinates)."""
    terms = abs(b11) * a2 ** 2 + 2 * abs(b12 * a1 * a2) + abs(b22) * a1 ** 2
    return max(terms, max(abs(a1), abs(a2)) ** 2 * max(abs(b11), 2 * abs(b12), abs(b22)))


def eigenvalues_of(H):
    """The eigenvalues of J P by numpy's general eigensolver (independent of the invariants)."""
    return np.linalg.eigvals(nf.J @ nf.hessian(H))


def same_multiset(got, want, bound):
    got, want = sorted(got, key=lambda z: (z.real, z.imag)), sorted(want, key=lambda z: (z.real, z.imag))
    return len(got) == len(want) and all(abs(g - w) <= bound for g, w in zip(got, want))


# --------------------------------------------------------------------------- input


def test_check_taylor_drops_zero_coefficients():
    """check_taylor returns the coefficients "zeros dropped": zero entries of every degree vanish
    from the copy (and do not count as terms)."""
    H = {(2, 0, 0, 0): 0.5, (0, 2, 0, 0): 0.0, (1, 1, 0, 0): 0.0, (3, 0, 0, 0): -0.0, (0, 0, 0, 0): 0.0,
         (0, 0, 1, 0): 0.0, (0, 0, 2, 2): 0.25}
    # exact: the copy holds the input floats themselves
    assert nf.check_taylor(H) == {(2, 0, 0, 0): 0.5, (0, 0, 2, 2): 0.25}
    # exact: as above (no entry at all)
    assert nf.check_taylor({(2, 0, 0, 0): 0, (0, 4, 0, 0): 0.0}) == {}


def test_check_taylor_messages_name_the_rule_and_the_value():
    """The messages of the input rule in full (the key and the value named, README: "a message
    naming the option and the rule it breaks")."""
    cases = [
        ([((2, 0, 0, 0), 1.0)], "taylor must be a dict {(a1, b1, a2, b2): coefficient}, got list"),
        ("H", "taylor must be a dict {(a1, b1, a2, b2): coefficient}, got str"),
        ({(2, 0, 0): 1.0}, "taylor key (2, 0, 0) must be a tuple of 4 non-negative integers "
                           "(a1, b1, a2, b2) for q1^a1 p1^b1 q2^a2 p2^b2"),
        ({(2, 0, 0, 0): [1.0]}, "taylor[(2, 0, 0, 0)] must be a real number, got [1.0]"),
        ({(0, 0, 1, 1): None}, "taylor[(0, 0, 1, 1)] must be a real number, got None"),
    ]
    for H, msg in cases:
        with pytest.raises(nf.InputError) as info:
            nf.check_taylor(H)
        assert str(info.value) == msg


def hessian_with(entries, size=4):
    P = [[0.0] * size for _ in range(size)]
    for k in range(size):
        P[k][k] = 1.0
    for (i, j), v in entries.items():
        P[i][j] = v
    return P


def test_check_hessian_messages_and_the_symmetry_band():
    """linear_normal_form's Hessian rule: the messages name the entry and the value; symmetric means
    max|P - P^T| <= 1e-12 max(1, max|P|), the tie accepted, the scale max(1, max|P|)."""
    cases = [
        ([["a"] * 4] * 4, "the Hessian P must be a 4x4 real matrix, got " + repr([["a"] * 4] * 4)),
        (np.eye(3), "the Hessian P must be 4x4, got shape (3, 3)"),
        (hessian_with({(2, 3): math.nan, (3, 2): math.nan}), "the Hessian P[2, 3] must be finite, got nan"),
        (hessian_with({(1, 3): -math.inf}), "the Hessian P[1, 3] must be finite, got -inf"),
        (hessian_with({(0, 1): 1e-9}), "the Hessian P must be symmetric"),
    ]
    for P, msg in cases:
        with pytest.raises(nf.InputError) as info:
            linear_normal_form(P)
        assert str(info.value) == msg
    # bound: decision threshold -- the rule's band 1e-12 max(1, max|P|): the tie (1e-12 x 1.0,
    # exact) and a value inside at scale 100 are symmetric; 1.5e-12 at scale 1 is not
    for P, ok in ((hessian_with({(1, 0): 1e-12}), True), (hessian_with({(1, 0): 1.5e-12}), False),
                  ([[100.0 * x for x in row] for row in hessian_with({(1, 0): 0.9e-12})], True),
                  ([[100.0 * x for x in row] for row in hessian_with({(1, 0): 1.1e-12})], False)):
        if ok:
            assert linear_normal_form(P).kind == "degenerate"        # a double frequency 1 = 1
        else:
            with pytest.raises(nf.InputError, match="^the Hessian P must be symmetric$"):
                linear_normal_form(P)


def test_linear_normal_form_of_an_exact_hessian():
    """An exact Hessian (Fractions, as from a symbolic derivation) is used as floats: the same
    linear step as for its float image."""
    F = fractions.Fraction
    P = [[F(13, 10), 0, 0, 0], [0, F(13, 10), 0, 0], [0, 0, F(-7, 10), 0], [0, 0, 0, F(-7, 10)]]
    got, want = linear_normal_form(P), linear_normal_form(np.array(P, dtype=float))
    # exact: the same float matrix after conversion, the same operations
    assert got.kind == want.kind == "elliptic" and got.alpha == want.alpha and np.array_equal(got.D, want.D)


# --------------------------------------------------------------------------- rule helpers


def leading_minors(M):
    """Exact leading principal minors of an integer/Fraction matrix (Bareiss-free cofactor expansion
    by fractions: no rounding, so a zero minor is exactly zero)."""
    def det(A):
        if len(A) == 1:
            return A[0][0]
        return sum((-1) ** j * A[0][j] * det([row[:j] + row[j + 1:] for row in A[1:]]) for j in range(len(A)))
    M = [[fractions.Fraction(x) for x in row] for row in M]
    return [det([row[:k] for row in M[:k]]) for k in range(1, len(M) + 1)]


#: symmetric matrices (exact entries); definite or not is read off their eigenvalues in the test
DEFINITE_MATRICES = [
    [[-1, 0, 1, 0], [0, -1, 0, 0], [1, 0, -1, 0], [0, 0, 0, 1]],           # minors -1, 1, 0, 0: semidefinite
    [[fractions.Fraction(1, 2), 0, 0, 0], [0, 2, 0, 0], [0, 0, -1, 0], [0, 0, 0, -1]],   # m1 in (0, 1)
    [[fractions.Fraction(-1, 2), 0, 0, 0], [0, -2, 0, 0], [0, 0, -1, 0], [0, 0, 0, -3]],  # negative definite
    [[2, 1, 0, 0], [1, 2, 1, 0], [0, 1, 2, 1], [0, 0, 1, 2]],              # positive definite
    [[-2, 1, 0, 0], [1, -2, 1, 0], [0, 1, -2, 1], [0, 0, 1, -2]],          # negative definite
    [[0, 1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],              # m1 = 0: indefinite
]


def test_definite_sign_agrees_with_the_eigenvalues():
    """Sylvester's rule on the exact leading minors of realisable symmetric matrices gives the
    sign of definiteness that the eigenvalues give (all > 0: +1, all < 0: -1, else 0) -- among
    them a first minor between 0 and 1 with the others alternating from +."""
    for M in DEFINITE_MATRICES:
        ev = np.linalg.eigvalsh(np.array(M, dtype=float))
        # bound: model -- integer/Fraction matrices whose eigenvalues are exactly 0 or >= 0.38 in
        # modulus; eigvalsh is accurate to a few u |M| << 0.1, so the sign of each is certain
        want = 1 if np.all(ev > 0.1) else (-1 if np.all(ev < -0.1) else 0)
        minors = leading_minors(M)
        assert int(nf.definite_sign([float(m) for m in minors])) == want, (M, minors, ev)


#: leading minors (rule inputs, as computed in floating point by a kernel) and Sylvester's sign:
#: (-1)^k m_k > 0 strictly, so a zero minor in the negative pattern is not definite
ZERO_IN_NEGATIVE_PATTERN = [((0.0, 1.0, -1.0, 1.0), 0), ((-1.0, 1.0, 0.0, 1.0), 0), ((-1.0, 1.0, -1.0, 0.0), 0),
                            ((-1e-300, 1.0, -1.0, 1.0), -1)]


def test_definite_sign_zero_minor_in_the_negative_pattern():
    """(-1)^k m_k > 0 for every k: a minor that is exactly 0 where the pattern wants a negative one
    is not definite (however tiny a negative minor, -1e-300, would be)."""
    for minors, sign in ZERO_IN_NEGATIVE_PATTERN:
        assert int(nf.definite_sign(minors)) == sign, minors


def test_definite_sign_treats_missing_minors_as_undefined():
    """Minors given as an object array with gaps (None, as read from a table) are converted like
    NaN: not definite there, decided elsewhere."""
    minors = [np.array([1.0, None, -1.0], dtype=object), np.array([2.0, 1.0, 2.0], dtype=object),
              np.array([3.0, 1.0, -3.0], dtype=object), np.array([4.0, 1.0, 4.0], dtype=object)]
    assert nf.definite_sign(minors).tolist() == [1, 0, -1]


def test_d0_terms_at_general_frequencies():
    """d0_terms = |beta11| a2^2 + 2 |beta12 a1 a2| + |beta22| a1^2 where |a2| != 1 (the middle term
    is a product of the frequencies)."""
    # exact: products and sums of binary fractions
    assert nf.d0_terms(0.0, 1.0, 0.0, 3.0, 2.0) == 12.0
    # exact: as above
    assert nf.d0_terms(-0.5, 0.25, -2.0, -3.0, 0.5) == 0.5 * 0.25 + 2 * 0.25 * 1.5 + 2.0 * 9.0


def test_d0_terms_converts_the_frequencies_to_float():
    """The frequencies may be given as exact numbers (Python integers beyond 2^31.5, whose square
    overflows int64; Decimals): they are used as floats."""
    a1, a2 = 2 ** 33, 2 ** 32 + 1
    want = float(0.5 * a2 ** 2 + 2 * 0.25 * a1 * a2 + 2.0 * a1 ** 2)
    got = float(nf.d0_terms(0.5, -0.25, 2.0, a1, a2))
    # bound: model -- three float products and two sums of floats of the exact values: a few u
    assert abs(got - want) <= 8 * 2.0 ** -53 * want
    got = float(nf.d0_terms(0.5, -0.25, 2.0, decimal.Decimal("1.5"), decimal.Decimal("-0.5")))
    # exact: the Decimals are binary fractions; products and sums of binary fractions
    assert got == 0.5 * 0.25 + 2 * 0.25 * 0.75 + 2.0 * 2.25


def test_d0_is_zero_is_silent_where_the_band_is_undefined():
    """tol = 0 with an infinite scale: the band 0 x inf is undefined (NaN), which counts as zero
    (not decided), silently -- the vectorised maps evaluate the rule on whole grids."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = nf.d0_is_zero(np.array([1.0, np.nan, np.inf]), np.array([np.inf, 1.0, np.inf]), 0.0)
    assert got.tolist() == [True, True, True]


# --------------------------------------------------------------------------- condition 3: the scale


CUBIC = 0.1                 # c of the cubic part c q1^3 (before the time scaling)
DETUNING = 1e-3             # alpha = lam (1, -(1/2 - DETUNING)): |alpha1 + 2 alpha2| = 2 lam DETUNING


def cubic_point(lam, t):
    """lam (H2 + c q1^3 + t I1^2) with alpha = lam (1, -(1/2 - DETUNING)): a Hamiltonian whose
    D0 = 0 test is dominated by its cubic part (the smallest cubic divisor, 2 lam DETUNING, is
    small; the cubic monomials themselves are not resonant: q1^3 has divisors lam and 3 lam)."""
    a1, a2 = lam, -lam * (0.5 - DETUNING)
    return add(oscillators(a1, a2), {(3, 0, 0, 0): lam * CUBIC}, quartic(lam * t, 0.0, 0.0)), (a1, a2)


def cubic_closed_form(lam, t):
    """beta11, D0 and the scale S of the D0 = 0 test for ``cubic_point`` from the module docstring:
    S = max(terms, omega1^2 (max|h4| + max|h3|^2 / min|divisor3|)); in the complex normal
    coordinates (q1 = (x1 + i y1)/sqrt 2 up to a phase per pair, which leaves |coefficients|
    unchanged) c q1^3 has max|h3| = 3 |c| / 2^(3/2), t I1^2 = -t (x1 y1)^2 has |h4| = |t|; the
    divisors of the cubic monomials x^j y^m are |alpha . (m - j)|, enumerated here."""
    a1, a2 = lam, -lam * (0.5 - DETUNING)
    b11 = lam * t - 15 * (lam * CUBIC) ** 2 / (4 * a1)
    d0 = expected_d0(b11, 0.0, 0.0, a1, a2)
    div3 = [abs(a1 * (e[1] - e[0]) + a2 * (e[3] - e[2]))
            for e in itertools.product(range(4), repeat=4) if sum(e) == 3]
    h3 = 3 * abs(lam * CUBIC) / 2 ** 1.5
    S = max(abs(b11) * a2 ** 2, a1 ** 2 * (abs(lam * t) + h3 ** 2 / min(d for d in div3 if d > 0)))
    return b11, d0, S


@pytest.mark.parametrize("lam", [0.2, 5.0])
def test_condition_3_band_with_a_cubic_part(lam):
    """The D0 = 0 band where the scale is set by the cubic part (omega1^2 max|h3|^2 / min divisor
    dominates the terms of D0): t of the quartic t I1^2 is varied until D0 = m S, with D0 and S
    the closed forms; undecided inside (|m| = tol/2), stable beside (2 tol).  At two time scales
    lam (omega1 = 0.2 and 5: the powers of omega1 and of the divisors in S are distinguished)."""
    t0 = 15 * CUBIC ** 2 / 4                     # beta11 = 0: D0 = 0
    for m, stable in ((INSIDE * TOL, None), (-INSIDE * TOL, None), (OUTSIDE * TOL, True), (-OUTSIDE * TOL, True)):
        t = solve(lambda t: cubic_closed_form(lam, t)[1] - m * cubic_closed_form(lam, t)[2], t0 - 0.01, t0 + 0.01)
        b11, d0, S = cubic_closed_form(lam, t)
        # bound: model -- the cubic part dominates the scale by >= 100 (so that S is its term)
        assert S > 100 * abs(b11) * (lam / 2) ** 2
        H, alpha = cubic_point(lam, t)
        r = kovalev_savchenko(H)
        assert r.stable is stable, (m, r.reason)
        # bound: model -- D0 is a difference of terms of size ~ lam^3 CUBIC^2 ~ 1e-2 S formed to
        # a few u each, plus the rounding of the Lie series (~1e2 u of its terms): <= 1e-12 S,
        # far below the band 1e-8 S
        assert abs(r.D0 - d0) < 1e-12 * S, (r.D0, d0, S)
        assert r.resonances == []
        # bound: model -- alpha of a diagonal H2 from the quadratic formula: a few u
        assert abs(r.alpha[0] - alpha[0]) < 1e-14 * lam and abs(r.alpha[1] - alpha[1]) < 1e-14 * lam


@pytest.mark.parametrize("mu", [1e-6, 1.0, 1e3])
def test_condition_3_is_homogeneous_in_the_cubic_part(mu):
    """A cubic part alone (no quartic term, h4 empty): D0 = 15 c^2 alpha2^2 / (4 alpha1) and the
    scale both grow as c^2, so the verdict does not depend on the size c of the cubic part (a
    change of the unit of length): stable for c = mu * 0.3 from 3e-7 to 300."""
    a1, a2 = 1.3, -0.7
    c = 0.3 * mu
    r = kovalev_savchenko(add(oscillators(a1, a2), {(3, 0, 0, 0): c}))
    d0 = 15 * c ** 2 * a2 ** 2 / (4 * a1)
    assert r.stable is True, r.reason
    # bound: model -- D0 from the Lie series of a diagonal H2: a few hundred roundings of terms of
    # size ~ D0 (measured 2e-16 relative); 1e-12 keeps it far below the band and far above noise
    assert abs(r.D0 - d0) < 1e-12 * d0


# --------------------------------------------------------------------------- tol reaches every rule


def test_tol_of_the_linear_step():
    """kovalev_savchenko(tol=1e-4): the linear step's bands are tol wide.  Indefinite H2 with a
    zero frequency inside the band c/S <= 1e-4 (c/S = 1e-6): condition 1 fails; definite H2 with
    a double frequency inside d/S <= 1e-4 (d/S = 1e-6): stable by the energy, and no Birkhoff form
    (the frequencies are not simple within tol), hence no beta, no D0."""
    tol = 1e-4
    # bound: model -- the test point sits at 1/100 of the band tol (and 100 times outside the default)
    m = 1e-6
    w2 = solve(lambda w: w * w / ((1 + w * w) ** 2 + w * w) - m, 1e-6, 0.5)
    H = add(oscillators(1.0, -w2), quartic(*BETAS))
    r = kovalev_savchenko(H, tol=tol)
    assert r.stable is None and r.reason == f"condition 1 fails: zero frequency: omega2 = {w2:.12g}", r.reason
    assert kovalev_savchenko(H).stable is not None               # outside the default band
    w1 = solve(lambda w: (w * w - 1) ** 2 / ((w * w + 1) ** 2 + w * w) - m, 1.0, 1.5)
    H = add(oscillators(w1, 1.0), quartic(*BETAS))
    r = kovalev_savchenko(H, tol=tol)
    assert r.stable is True and r.resonances == [] and r.beta is None and r.D0 is None
    assert kovalev_savchenko(H).beta is not None                 # simple frequencies at the default


def test_tol_of_the_resonance_rule():
    """kovalev_savchenko(tol=1e-5) lists (1, 2) at alpha = (2 (1 + 1e-6), -1), |k.alpha| =
    2e-6 <= tol omega1 (not at the default 1e-8): the theorem is silent (order 3); with equal
    signs the energy decides and lists it."""
    tol, a1 = 1e-5, 2 * (1 + 1e-6)
    r = kovalev_savchenko(add(oscillators(a1, -1.0), quartic(*BETAS)), tol=tol)
    assert r.stable is None and r.resonances == [(1, 2)]
    assert r.reason == "condition 2 fails: resonance(s) [(1, 2)] (order <= 3: no fourth-order Birkhoff form)"
    r = kovalev_savchenko(add(oscillators(a1, 1.0), quartic(*BETAS)), tol=tol)
    assert r.stable is True and r.resonances == [(1, -2)]
    assert r.reason.endswith(" (resonances [(1, -2)] listed)")
    # bound: not a tolerance: the 1.0 is an input frequency (at the default tol nothing is listed)
    assert kovalev_savchenko(add(oscillators(a1, 1.0), quartic(*BETAS))).resonances == []


def test_tol_of_the_d0_rule():
    """kovalev_savchenko(tol=1e-4): D0 = m S with |m| = tol/2 is zero (condition 3 fails), 2 tol is
    not -- the band is the caller's tol, not the default."""
    tol = 1e-4
    a1, a2 = 1.3, -0.7
    _, b12, b22 = BETAS
    for m, stable in ((INSIDE * tol, None), (OUTSIDE * tol, True)):
        b11 = solve(lambda t: expected_d0(t, b12, b22, a1, a2) - m * quartic_scale(t, b12, b22, a1, a2), -10, 10)
        r = kovalev_savchenko(add(oscillators(a1, a2), quartic(b11, b12, b22)), tol=tol)
        assert r.stable is stable, (m, r.reason)
        if stable is None:
            assert r.reason.startswith(f"condition 3 fails: D0 = {r.D0:.12g} is zero within tolerance (0.0001 x ")


@pytest.mark.parametrize("krein", [-1, 1])
def test_tol_of_the_normaliser_near_a_resonance(krein):
    """tol = 1e-12 at alpha = (2 (1 + 1e-10), krein): the 1:2 detuning 2e-10 is not a resonance at
    this tol, so the cubic term q1 q2^2 is normalised away with its small divisor, and beta grows
    like 1/detuning; beta and D0 are those of normal_form at the same tol (the Birkhoff form the
    caller asked for), in the theorem's case and in the energy case."""
    tol = 1e-12
    ratio = []
    for delta in (1e-10, 2e-10):
        H = add(oscillators(2 * (1 + delta), krein * 1.0), {(1, 0, 2, 0): 0.1}, quartic(*BETAS))
        r = kovalev_savchenko(H, tol=tol)
        n = nf.normal_form(H, 4, tol=tol)
        # exact: the same normaliser on the same Taylor coefficients, tol and linear step
        assert r.beta == ((n[(2, 0)], n[(1, 1)] / 2), (n[(1, 1)] / 2, n[(0, 2)]))
        assert r.resonances == [] and (r.stable is True)
        ratio.append(r.beta[1][1] - BETAS[2])
    # bound: model -- see above: the O(1) part of beta22 over its ~6e6 resonant part, ~1e-9
    # (measured 9.0e-10, AVX-512); 1e-6 is far below the O(1) change a lost divisor makes
    assert abs(ratio[0] / ratio[1] - 2.0) < 1e-6, ratio


# --------------------------------------------------------------------------- the energy case


def test_definiteness_is_strict_and_relative():
    """The energy case needs P definite beyond tol relative to its largest eigenvalue: the tie
    (smallest eigenvalue = tol x largest, binary fractions) and an eigenvalue of the other sign
    inside the band are not definite (the linear step then finds a zero frequency: condition 1);
    the test is relative, so P and 100 P decide alike; H2 = 0 is not definite."""
    tol = 2.0 ** -10
    H = {(2, 0, 0, 0): 0.5, (0, 2, 0, 0): 0.5, (0, 0, 2, 0): tol / 2, (0, 0, 0, 2): 0.5}
    for s in (1, -1):
        r = kovalev_savchenko({k: s * v for k, v in H.items()}, tol=tol)
        # sqrt(tol) = 2^-5 exactly
        assert r.stable is None and r.reason == "condition 1 fails: zero frequency: omega2 = 0.03125", r.reason
    # one eigenvalue of the other sign inside the band (+-TOL/2 against -+1): not definite
    for s in (1, -1):
        P = {(2, 0, 0, 0): s * 0.5, (0, 2, 0, 0): s * 0.5, (0, 0, 2, 0): s * 0.5, (0, 0, 0, 2): -s * TOL / 4}
        r = kovalev_savchenko(P)
        assert r.stable is None and r.reason.startswith("condition 1 fails: zero frequency"), r.reason
    # relative: eigenvalue ratio 1e-5 < tol = 1e-4, at scales 1 and 100 (and 1/100)
    for lam in (1.0, 100.0, 0.01):
        for s in (1, -1):
            P = {(2, 0, 0, 0): 0.5, (0, 2, 0, 0): 0.5, (0, 0, 2, 0): 0.5e-5, (0, 0, 0, 2): 0.5}
            r = kovalev_savchenko({k: s * lam * v for k, v in P.items()}, tol=1e-4)
            assert r.stable is None and r.reason.startswith("condition 1 fails: zero frequency"), (lam, s, r.reason)
    r = kovalev_savchenko(quartic(*BETAS))
    assert r.stable is None and r.reason == "condition 1 fails: zero frequencies (H2 = 0)"
    # exact: b = c = 0, the roots of x^2 are 0 and their square roots 0
    assert r.frequencies is None and r.eigenvalues == (0j, 0j, 0j, 0j)


@pytest.mark.parametrize("sign", [1, -1])
def test_energy_case_fields(sign):
    """Definite H2 = sign (w1 I1 + w2 I2): alpha = sign (w1, w2) with w2 != 1, the resonances of that
    alpha; at a resonance of order 3 (2:1) no Birkhoff form (beta, D0 None) but alpha, signs,
    frequencies and eigenvalues; at one of order 4 (3:1) and without resonance the form exists and
    beta is the quartic's, D0 its closed form."""
    for (w1, w2), res, has_beta in (((1.0, 0.5), [(1, -2)], False), ((1.5, 0.5), [(1, -3)], True),
                                    ((1.7, 0.3), [], True)):
        r = kovalev_savchenko(add(oscillators(sign * w1, sign * w2), quartic(*BETAS)))
        assert r.stable is True and r.reason.startswith("energy: H2 is " + ("positive" if sign > 0 else "negative"))
        assert r.resonances == res and r.signs == (sign, sign)
        # bound: model -- the frequencies of a diagonal H2 from the quadratic formula: a few u
        assert abs(r.alpha[0] - sign * w1) < 1e-15 and abs(r.alpha[1] - sign * w2) < 1e-15, r.alpha
        # bound: model -- as above
        assert abs(r.frequencies[0] - w1) < 1e-15 and abs(r.frequencies[1] - w2) < 1e-15
        # bound: model -- eigenvalues +-i w_k by the invariants and by eigvals: a few u each
        assert same_multiset(r.eigenvalues, eigenvalues_of(oscillators(w1, w2)), 1e-14)
        if has_beta:
            (g11, g12), (_, g22) = r.beta
            # bound: model -- diagonal H2: the betas are the inputs (size <= 0.5) to a few roundings
            assert abs(g11 - BETAS[0]) + abs(g12 - BETAS[1]) + abs(g22 - BETAS[2]) < 1e-13
            d0 = expected_d0(*BETAS, sign * w1, sign * w2)
            # bound: model -- the same, times alpha^2 <= 3
            assert abs(r.D0 - d0) < 1e-12
        else:
            assert r.beta is None and r.D0 is None


# --------------------------------------------------------------------------- the fields of each verdict


def test_fields_of_the_theorem_verdicts():
    """KovalevSavchenko's fields: eigenvalues (of J P) in every case; frequencies in the elliptic
    and degenerate cases (omega1 >= omega2, the zero or double one included), None when unstable."""
    # unstable: a saddle in the second pair, eigenvalues +-i, +-1
    H = {(2, 0, 0, 0): 0.5, (0, 2, 0, 0): 0.5, (0, 0, 2, 0): 0.5, (0, 0, 0, 2): -0.5}
    r = kovalev_savchenko(H)
    assert r.stable is False and r.frequencies is None
    # bound: model -- eigenvalues of a diagonal system from the quadratic formula: a few u
    assert same_multiset(r.eigenvalues, [1j, -1j, 1, -1], 1e-15)
    # degenerate: a zero frequency omega2 = 1e-5 (c/S = 1e-10, inside the band)
    H = add(oscillators(1.0, -1e-5), quartic(*BETAS))
    r = kovalev_savchenko(H)
    assert r.stable is None and r.reason.startswith("condition 1 fails: zero frequency")
    # bound: model -- omega2^2 = c / x1 by the stable quadratic formula: relative error a few u
    assert abs(r.frequencies[0] - 1.0) < 1e-15 and abs(r.frequencies[1] / 1e-5 - 1.0) < 1e-14, r.frequencies
    # bound: model -- as above, absolute on eigenvalues of size <= 1
    assert same_multiset(r.eigenvalues, eigenvalues_of(H), 1e-14)
    # degenerate: a double frequency (opposite Krein signs, omega1 = omega2 = 1)
    r = kovalev_savchenko(add(oscillators(1.0, -1.0), quartic(*BETAS)))
    assert r.stable is None and r.reason.startswith("condition 1 fails: double frequency")
    # bound: model -- d = 0 exactly: the roots are -1, -1 to a few u
    assert abs(r.frequencies[0] - 1.0) < 1e-15 and abs(r.frequencies[1] - 1.0) < 1e-15
    # bound: model -- as above
    assert same_multiset(r.eigenvalues, [1j, 1j, -1j, -1j], 1e-15)
    # elliptic (the theorem decides), and silent at a resonance of order 4 and of order 3
    for (a1, a2), stable in (((1.3, -0.7), True), ((1.5, -0.5), None), ((1.4, -0.7), None)):
        H = add(oscillators(a1, a2), quartic(*BETAS))
        r = kovalev_savchenko(H)
        assert r.stable is stable, r.reason
        # bound: model -- as above
        assert abs(r.frequencies[0] - a1) < 1e-15 and abs(r.frequencies[1] + a2) < 1e-15
        # bound: model -- as above
        assert same_multiset(r.eigenvalues, [1j * a1, -1j * a1, 1j * a2, -1j * a2], 1e-15)
        assert r.normal_form6 is None                   # resonant at order <= 6, or decided


def stretched(H, k):
    """H in the coordinates (q1, p1) -> (q1 / sqrt k, sqrt k p1): a symplectic change (it keeps
    dq1 ^ dp1), so every verdict is unchanged; a coefficient of q1^i p1^j scales by k^((j - i)/2)."""
    return {e: c * k ** ((e[1] - e[0]) / 2) for e, c in H.items()}


@pytest.mark.parametrize("k", [1.0, 1e3, 1e6, 1e9, 1e12])
def test_verdict_is_invariant_under_a_stretched_pair_of_coordinates(k):
    """A real bug found by mutation testing (the mutants of the mode-separation test survived):
    linear_normal_form compared c = a^T J b of the unit eigenvector with tol itself, and c ~ 1/k
    in stretched coordinates: at k = 1e9 an elliptic equilibrium was reported "degenerate (modes
    not separable)" and the theorem stayed silent.  Now c is compared with tol |a| |b|."""
    H = add(oscillators(1.3, -0.35), quartic(*BETAS))
    want = kovalev_savchenko(H)
    got = kovalev_savchenko(stretched(H, k))
    assert want.stable is True and got.stable is True, got.reason
    lin = linear_normal_form(nf.hessian(stretched(H, k)))
    assert lin.kind == "elliptic" and lin.signs == (1, -1)
    # bound: model, each stretched coefficient is rounded once (u) and the normaliser's steps act on
    # each pair separately (the stretch only rescales the eigenvector's components): a few dozen
    # roundings, 64 u relative (measured 1.6e-16 at every k, AVX-512)
    assert abs(got.D0 - want.D0) <= 64 * 2.0 ** -53 * abs(want.D0)


# --------------------------------------------------------------------------- the linear step's roots and rules


def test_quadratic_roots_of_exact_and_large_integer_invariants():
    """_quadratic_roots and linear_kind take any real b, c as floats (the invariants of an exact
    Hessian: Fractions, Decimals, Python ints beyond 2^31, where an integer b*b would wrap in int64):
    the same results as for their float images, and the roots are complex arrays."""
    F, Dec = fractions.Fraction, decimal.Decimal
    for b, c in ((2 ** 32, 1), (2 ** 32, 2 ** 60), (Dec("2.5"), Dec("1")), (Dec("2.5"), 1.0), (2.5, Dec("1")),
                 (F(5, 2), F(1, 1)), (3, -2), (True, False)):
        x1, x2 = nf._quadratic_roots(b, c)
        y1, y2 = nf._quadratic_roots(float(b), float(c))
        assert x1.dtype == x2.dtype == np.complex128
        # exact: the same float invariants, the same operations
        assert (complex(x1), complex(x2)) == (complex(y1), complex(y2)), (b, c)
        got, want = nf.linear_kind(b, c), nf.linear_kind(float(b), float(c))
        # exact: as above
        assert [float(g) for g in got] == [float(w) for w in want], (b, c)
        # exact: as above
        assert bool(nf.is_zero_frequency(b, c)) is bool(nf.is_zero_frequency(float(b), float(c))), (b, c)
    # exact: b = 2^32, c = 1: roots -2^32 (to the rounding of sqrt(2^64 - 4) = 2^32) and -2^-32
    assert nf._quadratic_roots(2 ** 32, 1)[0] == -(2.0 ** 32)
    assert int(nf.linear_kind(2 ** 32, 2 ** 60)[0]) == 2    # elliptic: c = S/5, d = 3 S/5 (S = 5 2^60)
    assert bool(nf.is_zero_frequency(2 ** 32, 1))            # c = 1 <= tol 2^64
    # exact: the same float frequencies, the same operations
    assert np.array_equal(nf.resonant_mask(Dec("1.5"), Dec("-0.5"), 4), nf.resonant_mask(1.5, -0.5, 4))


def test_quadratic_roots_follow_the_stable_formula():
    """x1 = -(b + sign(b) sqrt(d))/2, the root of larger modulus, and x2 = c / x1 exactly (the
    docstring), so that neither root is formed by cancellation: a pair of real roots 1e8, 1e-8
    (b < 0), roots 1 and 0.1 (x1 = 1 exactly: x2 is c itself, not -b - x1), and the branch
    x1 = 0 (c = 0, b = 0 or the least subnormal, where -b/2 rounds to 0) gives x2 = -b."""
    x1, x2 = (complex(x) for x in nf._quadratic_roots(-1e8, 1.0))
    # bound: model -- the stable formula: a few u relative on each root (cancellation would
    # lose 8 digits of the small one)
    assert abs(x1 - 1e8) <= 4 * 2.0 ** -52 * 1e8 and abs(x2 - 1e-8) <= 4 * 2.0 ** -52 * 1e-8
    x1, x2 = nf._quadratic_roots(-1.1, 0.1)
    # exact: x1 = (1.1 + sqrt(1.21 - 0.4))/2 rounds to 1 and x2 = 0.1 / 1
    assert complex(x1) == 1.0 and complex(x2) == 0.1
    for b in (0.0, 5e-324, -5e-324):
        x1, x2 = nf._quadratic_roots(b, 0.0)
        # exact: x1 is 0 and x2 = -b - x1 = -b
        assert complex(x1) == 0 and complex(x2) == -b, (b, x1, x2)


def test_small_real_eigenvalues_of_a_saddle_saddle():
    """H2 = q1 p1 + 1e-4 q2 p2 (real eigenvalues +-1, +-1e-4, b < 0): the eigenvalues from the
    invariants are accurate to a few u relative each, the small pair included (the stable formula
    forms neither root of x^2 + b x + c by cancellation)."""
    r = linear_normal_form(nf.hessian({(1, 1, 0, 0): 1.0, (0, 0, 1, 1): 1e-4}))
    assert r.kind == "unstable"
    got = sorted((l.real for l in r.eigenvalues))
    # bound: model -- b, c exact to u, the roots x to a few u, their square roots to a few u
    for g, w in zip(got, (-1.0, -1e-4, 1e-4, 1.0)):
        assert abs(g - w) <= 8 * 2.0 ** -52 * abs(w), (got, w)     # bound: model -- as above


def test_the_rules_are_quiet_on_undefined_input():
    """The vectorised rules decide NaN and infinite inputs without a floating-point warning (a map
    passes NaN where a point has no linear step): linear_kind of NaN invariants is unstable,
    resonant_mask of NaN or infinite frequencies gives no warning and False where k.alpha is NaN."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for b, c in ((0.0, math.nan), (1.0, math.nan), (math.nan, 1.0), (math.nan, math.nan)):
            assert int(nf.linear_kind(b, c)[0]) == 0, (b, c)
        assert not nf.resonant_mask(math.nan, 1.0, 4).any()      # exact: NaN compares false
        mask = nf.resonant_mask(np.array([math.inf, 1.0]), np.array([1.0, -math.inf]), 4)
    k = nf.resonance_vectors(4)
    # (0, 1) at alpha1 = inf: |0 inf + 1| is NaN: not resonant; likewise (1, 0) at alpha2 = -inf
    assert not mask[0, k.index((0, 1))] and not mask[1, k.index((1, 0))]


def test_the_zero_frequency_band_is_closed_below():
    """linear_kind: c = -tol S exactly (a float tie, S = b^2 + |c|) is not below -tol S: degenerate
    (a zero frequency); the next float below is unstable (a real pair)."""
    tol = TOL
    for b in (1.0, 2.0, 0.5):
        c0 = -tol * b * b / (1 - tol)
        ties = [c for c in (c0 + k * np.spacing(c0) for k in range(-8, 9)) if c == -(tol * (b * b + abs(c)))]
        assert ties, b
        c = ties[0]
        assert int(nf.linear_kind(b, c, tol)[0]) == 1 and bool(nf.is_zero_frequency(b, c, tol))
        # exact: one float below the tie
        assert int(nf.linear_kind(b, np.nextafter(c, -1.0), tol)[0]) == 0


# --------------------------------------------------------------------------- the symplectic D


def symplectic(seed, size=0.5):
    """A random symplectic 4x4 matrix exp(J M), M symmetric (scipy's expm, not the code under test)."""
    from scipy.linalg import expm
    M = np.random.default_rng(seed).normal(size=(4, 4))
    return expm(nf.J @ ((M + M.T) / 2 * size))


def conjugated(S, a1, a2):
    """The Hessian P = S^-T diag(a1, a1, a2, a2) S^-1 of H2 = a1 I1 + a2 I2 in the coordinates
    z = S Z: its modes are not the coordinate pairs, so its eigenvectors carry rounding in every
    component (not Omega-orthogonal to the last bit)."""
    Si = np.linalg.inv(S)
    P = Si.T @ np.diag([a1, a1, a2, a2]) @ Si
    return (P + P.T) / 2


@pytest.mark.parametrize("seed", [0, 1, 3])
def test_d_is_symplectic_to_rounding_near_a_collision(seed):
    """linear_normal_form of a non-diagonal Hessian with the frequencies 1 and 0.999 of opposite
    Krein signs (the eigenvectors lose Omega-orthogonality ~ u / gap = 1e3 u): the symplectic
    Gram-Schmidt step restores D^T J D = J to rounding, D^T P D = diag(alpha) to rounding, and
    alpha, signs are those of the construction."""
    P = conjugated(symplectic(seed), 1.0, -0.999)
    r = linear_normal_form(P)
    assert r.kind == "elliptic" and r.signs == (1, -1)
    D = r.D
    m2 = float(np.max(np.abs(D))) ** 2
    u = 2.0 ** -53
    # bound: model -- Gram-Schmidt, the normalisation and the product D^T J D each round a few
    # times on terms of size max|D|^2: 32 u max|D|^2 (measured <= 1.1 u max|D|^2, AVX-512; a sign
    # error in the step leaves the loss ~ u / gap: measured >= 5e3 u max|D|^2)
    assert np.max(np.abs(D.T @ nf.J @ D - nf.J)) <= 32 * u * m2
    # bound: model -- the eigenvectors' error ~ u / gap (1e3 u) times max|P| max|D|^2, x 10
    assert np.max(np.abs(D.T @ P @ D - np.diag([1.0, 1.0, -0.999, -0.999]))) <= 1e4 * u * np.max(np.abs(P)) * m2
    # bound: model -- the frequencies from the invariants of a rounded P: ~ u / gap relative, x 10
    assert abs(r.alpha[0] - 1.0) <= 1e4 * u and abs(r.alpha[1] + 0.999) <= 1e4 * u


def test_residual_is_relative_to_the_size_of_d():
    """LinearNormalForm.residual = max|D^T P D - diag(alpha1, alpha1, alpha2, alpha2)| relative to
    max|P| max|D|^2, at a Hessian whose D has entries above 1 (max|D| = 1.32) and a residual of
    rounding (non-zero)."""
    P = conjugated(symplectic(0), 1.3, -0.7)
    r = linear_normal_form(P)
    m = float(np.max(np.abs(r.D)))
    # bound: model -- the window where max(1, m^2), 2 m, m^3 and max(2, m^2) all differ from m^2
    assert r.kind == "elliptic" and 1.0 < m < math.sqrt(2.0)
    a1, a2 = r.alpha
    num = float(np.max(np.abs(r.D.T @ P @ r.D - np.diag([a1, a1, a2, a2]))))
    assert num > 0.0                   # exact: a residue of rounding, not zero (so the scale shows)
    # exact: the documented quotient, the same operations on the same D and P
    assert r.residual == num / (float(np.max(np.abs(P))) * m ** 2)
    # bound: model -- rounding of the eigenvectors and of D^T P D: a few dozen u
    assert r.residual < 64 * 2.0 ** -53


def contaminated_null_vector(monkeypatch, t):
    """Replace runtime.normal_form._null_vector so that the vector of the second frequency carries
    t times the (complex) eigenvector of the first -- the error an eigensolver makes between two
    close modes, magnified: the symplectic Gram-Schmidt step of linear_normal_form has to remove it."""
    orig, seen = nf._null_vector, []

    def fake(M):
        v = orig(M)
        seen.append(v)
        return v if len(seen) == 1 else v + t * seen[0]
    monkeypatch.setattr(nf, "_null_vector", fake)


def test_gram_schmidt_removes_a_mode_from_the_other(monkeypatch):
    """With the second mode's eigenvector contaminated by 0.3 of the first (same Krein sign, a
    definite non-diagonal Hessian), the Gram-Schmidt step and the renormalisation still give a
    symplectic D with D^T P D = diag(alpha) to rounding, and the same alpha and signs."""
    P = conjugated(symplectic(1), 1.3, 0.7)
    want = linear_normal_form(P)
    contaminated_null_vector(monkeypatch, 0.3)
    r = linear_normal_form(P)
    assert r.kind == "elliptic" and r.signs == want.signs == (1, 1) and r.alpha == want.alpha
    m2 = float(np.max(np.abs(r.D))) ** 2
    # bound: model -- as in test_d_is_symplectic_to_rounding_near_a_collision, the contamination
    # (0.3) removed by Gram-Schmidt adds a few roundings of terms <= max|D|^2: 64 u max|D|^2
    # (an unnormalised second pair is off by 1 - Omega ~ 0.1)
    assert np.max(np.abs(r.D.T @ nf.J @ r.D - nf.J)) <= 64 * 2.0 ** -53 * m2
    # bound: model -- as above, times max|P|
    assert np.max(np.abs(r.D.T @ P @ r.D - np.diag([1.3, 1.3, 0.7, 0.7]))) <= 64 * 2.0 ** -53 * m2 * np.max(np.abs(P))


def test_the_self_check_of_d_raises(monkeypatch):
    """The D^T J D = J self-check is live: with the second eigenvector dominated 1e9 : 1 by the
    first, Gram-Schmidt's cancellation leaves a loss ~ 1e9 u ~ 1e-7 >> 1e-10 max|D|^2, and
    linear_normal_form raises AssertionError naming the error and the scale (not a wrong D)."""
    P = conjugated(symplectic(1), 1.3, 0.7)
    contaminated_null_vector(monkeypatch, 1e9)
    with pytest.raises(AssertionError, match=r"^D\^T J D != J: max error (\S+) \(scale (\S+)\)$") as info:
        linear_normal_form(P)
    err, scale = (float(x) for x in re.match(r".*max error (\S+) \(scale (\S+)\)", str(info.value)).groups())
    # bound: decision threshold -- the check's 1e-10 relative, and far below an O(1) error
    assert 1e-10 * scale < err < 1e-3 * scale, (err, scale)


def forced_elliptic(monkeypatch):
    """linear_kind that calls a degenerate linear step elliptic: the guard of linear_normal_form
    against inseparable modes must catch what a wrong rule would let through."""
    orig = nf.linear_kind

    def fake(b, c, tol=TOL):
        _, w1, w2 = orig(b, c, tol)
        return np.asarray(2), w1, w2
    monkeypatch.setattr(nf, "linear_kind", fake)


def test_inseparable_modes_are_degenerate(monkeypatch):
    """At a non-semisimple 1:-1 collision, H2 = (p1 q2 - p2 q1) + (q1^2 + q2^2)/2 (Williamson's
    normal form: eigenvalues +-i double with one eigenvector, which is isotropic, a^T J b = 0), and
    at a zero frequency, the linear step -- told "elliptic" -- returns "degenerate" with the
    frequencies and the eigenvalues, the reason naming the eigenvector's a^T J b."""
    forced_elliptic(monkeypatch)
    H = {(1, 0, 0, 1): -1.0, (0, 1, 1, 0): 1.0, (2, 0, 0, 0): 0.5, (0, 0, 2, 0): 0.5}
    P = nf.hessian(H)
    # exact: b = 2, c = 1, d = 0 from the integer Hessian
    assert nf.invariants(P) == (2.0, 1.0)
    r = linear_normal_form(P)
    # exact: the square roots of the exact double root -1
    assert r.kind == "degenerate" and r.omega == (1.0, 1.0), r
    assert re.fullmatch(r"eigenvector of i\*1 has a\^T J b = \S+ \(modes not separable\)", r.reason), r.reason
    # exact: the roots of x^2 + 2 x + 1 are -1, -1: eigenvalues +-i
    assert sorted(r.eigenvalues, key=lambda z: z.imag) == [-1j, -1j, 1j, 1j]
    # the zero frequency: the eigenvector of 0 is real (b = 0, a^T J b = 0 = tol |a| |b|)
    r = linear_normal_form(nf.hessian({(2, 0, 0, 0): 0.5, (0, 2, 0, 0): 0.5, (0, 0, 2, 0): 0.5}))
    # exact: the roots -1 and 0 of x^2 + x
    assert r.kind == "degenerate" and r.omega == (1.0, 0.0)
    assert r.reason == "eigenvector of i*0 has a^T J b = 0 (modes not separable)", r.reason
    r = kovalev_savchenko(add(H, quartic(*BETAS)))
    assert r.stable is None and r.reason.startswith("condition 1 fails: eigenvector of i*1 has a^T J b = ")


def test_reason_of_the_elliptic_linear_step():
    """The elliptic linear step's reason is the rule's text (linear_kind: "simple imaginary
    eigenvalues +-i omega1, +-i omega2")."""
    r = linear_normal_form(nf.hessian(oscillators(1.3, -0.7)))
    assert r.kind == "elliptic" and r.reason == "simple imaginary eigenvalues"


def test_order_must_be_an_integer():
    """order is an integer >= 2 (normal_form, birkhoff) and >= 4 (kovalev_savchenko): a float, even
    an integral one, a string or a bool is rejected with the rule's message."""
    H = add(oscillators(1.3, -0.7), quartic(*BETAS))
    for order in (4.0, 2.5, "4", True, np.float64(4.0)):
        with pytest.raises(nf.InputError) as info:
            nf.normal_form(H, order)
        assert str(info.value) == f"order must be an integer >= 2, got {order!r}"
        with pytest.raises(nf.InputError, match="^order must be an integer >= 2, got "):
            kovalev_savchenko(H, order=order)
    assert nf.normal_form(H, np.int64(4)) == nf.normal_form(H, 4)
