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
import warnings

import numpy as np
import pytest
from scipy.optimize import brentq

from runtime import normal_form as nf
from runtime.normal_form import kovalev_savchenko, linear_normal_form

# bound: decision threshold -- runtime.normal_form's default tolerance (the band of its rules)
TOL = 1e-8
# bound: model -- the test points sit at half and at twice the band edge |m| = tol (module docstring)
INSIDE, OUTSIDE = 0.5, 2.0
XTOL = dict(xtol=1e-300, rtol=4 * 2.0 ** -52, maxiter=500)
BETAS = (0.3, -0.2, 0.5)            # a quartic part with D0 far from 0 at the frequencies used here


def oscillators(a1, a2):
    """H2 = a1 (q1^2 + p1^2)/2 + a2 (q2^2 + p2^2)/2."""
    return {(2, 0, 0, 0): a1 / 2, (0, 2, 0, 0): a1 / 2, (0, 0, 2, 0): a2 / 2, (0, 0, 0, 2): a2 / 2}


def quartic(b11, b12, b22):
    """beta11 I1^2 + 2 beta12 I1 I2 + beta22 I2^2 with I_k = (q_k^2 + p_k^2)/2, as Taylor entries."""
    H = {}
    for pair, coef in (((0, 1), b11), ((2, 3), b22)):
        for e, c in (((4, 0), 0.25), ((2, 2), 0.5), ((0, 4), 0.25)):
            key = [0, 0, 0, 0]
            key[pair[0]], key[pair[1]] = e
            H[tuple(key)] = H.get(tuple(key), 0.0) + coef * c
    for e1, c1 in (((2, 0), 0.5), ((0, 2), 0.5)):
        for e2, c2 in (((2, 0), 0.5), ((0, 2), 0.5)):
            key = (e1[0], e1[1], e2[0], e2[1])
            H[key] = H.get(key, 0.0) + 2 * b12 * c1 * c2
    return H


def add(*parts):
    out = {}
    for p in parts:
        for k, v in p.items():
            out[k] = out.get(k, 0.0) + v
    return out


def expected_d0(b11, b12, b22, a1, a2):
    return -(b11 * a2 ** 2 - 2 * b12 * a1 * a2 + b22 * a1 ** 2)


def quartic_scale(b11, b12, b22, a1, a2):
    """S of the D0 = 0 test without a cubic part: max(terms, omega1^2 max|h4|), max|h4| =
    max(|beta11|, 2|beta12|, |beta22|) (the quartic in complex normal coordinates)."""
    terms = abs(b11) * a2 ** 2 + 2 * abs(b12 * a1 * a2) + abs(b22) * a1 ** 2
    return max(terms, max(abs(a1), abs(a2)) ** 2 * max(abs(b11), 2 * abs(b12), abs(b22)))


def solve(f, lo, hi):
    return brentq(f, lo, hi, **XTOL)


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
