"""Validation of tests/frequency_shift.py (the fourth-order Birkhoff coefficients measured from the
flow, without the normaliser) on Hamiltonians whose normal form is known in closed form, before
it is used on de Moraes' satellite (tests/de_moraes/test_runtime.py).

Closed forms (first- and second-order averaging; Q_k = sqrt(2 I_k) sin th_k, P_k = sqrt(2 I_k)
cos th_k, th_k' = alpha_k, non-resonant frequencies, so the angles are independent):
- H = sum_k (p_k^2 + w_k^2 q_k^2)/2 + c_k q_k^4: with Q = sqrt(w) q, P = p / sqrt(w) (canonical),
  H2 = w (Q^2 + P^2)/2 and c q^4 = (c / w^2) Q^4; <Q^4> = 4 I^2 <sin^4> = 3 I^2 / 2, so
  n20 = 3 c1 / (2 w1^2), n02 = 3 c2 / (2 w2^2) (= 3 c / 2 for H = w (q^2 + p^2)/2 + c q^4);
- + c12 q1^2 q2^2: <Q1^2 Q2^2> = (2 I1)(2 I2) <sin^2><sin^2> = I1 I2: n11 = c12 / (w1 w2);
- a negative-energy mode, H2 = w1 I1 - w2 I2 ((p2^2 + w2^2 q2^2) with a minus sign): alpha =
  (w1, -w2), the averages are the same, D0 = -(n20 w2^2 + n11 w1 w2 + n02 w1^2);
- a cubic term, second order: for H = alpha . I + V, V = sum_k V_k(I) e^{i k . th}, the
  Lie-Deprit second-order mean is N4 = -(1/2) sum_{k != 0} k . d|V_k|^2/dI / (k . alpha).  (For
  V = b Q^3 = b (2 I)^{3/2} (3 sin th - sin 3 th)/4: |V_{+-1}|^2 = 9 b^2 I^3 / 8, |V_{+-3}|^2 =
  b^2 I^3 / 8, N4 = -(1/2) (2 (27/8) + 2 (3/8)) b^2 I^2 / w = -15 b^2 I^2 / (4 w): Landau &
  Lifshitz, Mechanics, Sec. 28.)  For V = b Q1^2 Q2 = b I1 sqrt(2 I2) (1 - cos 2 th1) sin th2:
  |V_{0,+-1}|^2 = b^2 I1^2 I2 / 2, |V_{+-2,+-1}|^2 = b^2 I1^2 I2 / 8, hence
      n20 = -(b^2/2) [1/alpha2 + 1/(4 (2 alpha1 + alpha2)) - 1/(4 (2 alpha1 - alpha2))],
      n11 = -(b^2/2) [1/(2 alpha1 + alpha2) + 1/(2 alpha1 - alpha2)],   n02 = 0:
  the small divisor alpha2 of de Moraes' satellite (its n20 is mostly this term);
- at order 4 the quartic (first-order) and cubic (second-order) parts add, and N is invariant
  under a linear symplectic change of variables z = S z'.

The systems use the regime of de Moraes' satellite: omega1 / omega2 = 61.8 (155 there), the
same window (one slow period, four one-period fast boxes, 16 slow nodes) and tolerance, all
integrated together in one stacked system (the module fixture).

Error model checked (tests/frequency_shift.py): |measured - exact| <= the helper's ``error`` =
|N(s=1) - N(s=2)|/3 (the fit's O(I^2) truncation, asymptotically exact) + 2 standard errors of
the fit (integration error and rounding); asserted with a factor 3 for the asymptotic estimate.
"""
import math
import time

import numpy as np
import pytest
from scipy.linalg import expm

from tests import frequency_shift as FS

W1, W2 = 1.0, 0.0161803            # omega1 / omega2 = 61.8, no resonance of order <= 60
C1, C2, C12, B = 0.11, -0.07, 0.05, 0.1     # normalised: c Q^4 etc.
BASE = (5e-5, 5e-5)
#: the window and tolerance of the satellite's measurement (tests/de_moraes/test_runtime.py)
WINDOW = FS.WIDELY_SEPARATED


def unnormalised(w1, w2, extra):
    """(p1^2 + w1^2 q1^2)/2 +- (p2^2 + w2^2 q2^2)/2 + extra, the sign of w2 the energy sign."""
    s2 = math.copysign(1.0, w2)
    H = {(2, 0, 0, 0): w1 * w1 / 2, (0, 2, 0, 0): 0.5, (0, 0, 2, 0): s2 * w2 * w2 / 2, (0, 0, 0, 2): s2 / 2}
    H.update(extra)
    return H


def normalised(a1, a2, extra):
    """a1 (Q1^2 + P1^2)/2 + a2 (Q2^2 + P2^2)/2 + extra."""
    H = {(2, 0, 0, 0): a1 / 2, (0, 2, 0, 0): a1 / 2, (0, 0, 2, 0): a2 / 2, (0, 0, 0, 2): a2 / 2}
    H.update(extra)
    return H


def cubic_closed_form(a1, a2, b):
    """(n20, n11, n02) of b Q1^2 Q2 (module docstring)."""
    return (-(b * b / 2) * (1 / a2 + 1 / (4 * (2 * a1 + a2)) - 1 / (4 * (2 * a1 - a2))),
            -(b * b / 2) * (1 / (2 * a1 + a2) + 1 / (2 * a1 - a2)), 0.0)


def d0(n, alpha):
    a1, a2 = alpha
    return -(n[0] * a2 ** 2 - n[1] * a1 * a2 + n[2] * a1 ** 2)


def _mul(P, Q):
    out = {}
    for e, c in P.items():
        for f, d in Q.items():
            k = tuple(a + b for a, b in zip(e, f))
            out[k] = out.get(k, 0.0) + c * d
    return out


def substitute(H, S):
    """H(S z') as a polynomial in z' (plain expansion, written here)."""
    rows = [{tuple(int(m == j) for m in range(4)): float(S[i, j]) for j in range(4)} for i in range(4)]
    out = {}
    for e, c in H.items():
        term = {(0, 0, 0, 0): c}
        for i in range(4):
            for _ in range(e[i]):
                term = _mul(term, rows[i])
        for k, v in term.items():
            out[k] = out.get(k, 0.0) + v
    return out


def _symplectic(seed=5, scale=0.3):
    rng = np.random.default_rng(seed)
    K = rng.normal(scale=scale, size=(4, 4))
    return expm(FS.J @ (K + K.T))


QUARTIC_N = (3 * C1 / 2, C12, 3 * C2 / 2)                  # normalised coefficients
COMBINED = normalised(W1, -W2, {(4, 0, 0, 0): C1, (0, 0, 4, 0): C2, (2, 0, 2, 0): C12, (2, 0, 1, 0): B})
COMBINED_N = tuple(q + c for q, c in zip(QUARTIC_N, cubic_closed_form(W1, -W2, B)))

#: name -> (Hamiltonian, exact (n20, n11, n02), exact signs)
CASES = {
    "uncoupled": (unnormalised(W1, W2, {(4, 0, 0, 0): C1 * W1 ** 2, (0, 0, 4, 0): C2 * W2 ** 2}),
                  (3 * C1 / 2, 0.0, 3 * C2 / 2), (1, 1)),
    "coupled": (unnormalised(W1, W2, {(4, 0, 0, 0): C1 * W1 ** 2, (0, 0, 4, 0): C2 * W2 ** 2,
                                      (2, 0, 2, 0): C12 * W1 * W2}), QUARTIC_N, (1, 1)),
    "negative": (unnormalised(W1, -W2, {(4, 0, 0, 0): C1 * W1 ** 2, (0, 0, 4, 0): C2 * W2 ** 2,
                                        (2, 0, 2, 0): C12 * W1 * W2}), QUARTIC_N, (1, -1)),
    "cubic": (normalised(W1, W2, {(2, 0, 1, 0): B}), cubic_closed_form(W1, W2, B), (1, 1)),
    "cubic-negative": (normalised(W1, -W2, {(2, 0, 1, 0): B}), cubic_closed_form(W1, -W2, B), (1, -1)),
    "combined-mixed": (substitute(COMBINED, _symplectic()), COMBINED_N, (1, -1)),
}


@pytest.fixture(scope="module")
def measured():
    t0 = time.perf_counter()
    out = FS.birkhoff4([(H, BASE) for H, _, _ in CASES.values()], **WINDOW)
    r = out[0].runs
    print(f"\nfrequency_shift: {len(CASES)} systems x 18 runs in one integration: {r.steps} steps, "
          f"{r.nfev} evaluations, {time.perf_counter() - t0:.2f} s")
    return dict(zip(CASES, out))


def test_substitution_is_symplectic_and_mixes():
    """The change of variables of "combined-mixed" is symplectic and mixes the modes (its Hessian
    is full), so the eigenvectors are generic there."""
    S = _symplectic()
    # bound: model 64 u |S|^2 (|S| = 1.40 here): expm of a 4 x 4 Hamiltonian matrix (a few u
    # relative per entry), then 4-term dot products; measured 2.2e-16 (AVX2, noAVX2)
    assert np.abs(S.T @ FS.J @ S - FS.J).max() < 64 * 2.0 ** -53 * 1.4 ** 2
    P = FS.hessian(CASES["combined-mixed"][0])
    # bound: closed form: the off-diagonal blocks of P vanish only for a block-diagonal S; here
    # they are O(|S - I|) (measured 0.35), far above 0.05
    assert np.abs(P[:2, 2:]).max() > 0.05


@pytest.mark.parametrize("name", list(CASES))
def test_linear_modes_signs_and_alpha(measured, name):
    """Energy signs, omega1 > omega2 and alpha = s omega (the conventions of runtime/normal_form.py)."""
    r = measured[name]
    assert r.signs == CASES[name][2]
    # bound: model 64 u |A| cond / omega2: eigenvalues of a 4 x 4 matrix by LAPACK (backward
    # stable, O(10 u |A|), |A| <= 1), the condition of a simple eigenvalue of J P at most |S|^2 < 5
    # after the symplectic change, relative to omega2 = 0.016; measured <= 1.3e-15 relative
    # (AVX2, noAVX2)
    assert r.omega == pytest.approx((W1, W2), rel=64 * 2.0 ** -53 * 5 / W2, abs=0)
    assert r.alpha == (r.signs[0] * r.omega[0], r.signs[1] * r.omega[1])


@pytest.mark.parametrize("name", list(CASES))
def test_coefficients_against_closed_forms(measured, name):
    """n20, n11, n02 and D0 within 3 x the helper's error estimate of the closed forms, the
    estimate itself small, the two measurements of n11 consistent and the window's leakage
    negligible."""
    r = measured[name]
    exact = CASES[name][1]
    errs = r.coefficient_errors()
    scale = max(abs(x) for x in exact)
    got = (r.n20, r.n11, r.n02)
    for key, g, x, e in zip(("n20", "n11", "n02"), got, exact, errs):
        print(f"{name} {key}: measured {g:.9g} exact {x:.9g} error {g - x:.2e} estimate {e:.2e}")
        # bound: model 3 x (truncation |N(1) - N(2)|/3 + 2 standard errors), the truncation
        # estimate asymptotic (exact to O(I) relative); measured |error| / estimate <= 1.23 (n02 of
        # "uncoupled"; AVX2, noAVX2)
        assert abs(g - x) <= 3 * e, (name, key, g, x, e)
        # bound: measured estimate / max|n| <= 3.8e-4 ("combined-mixed"; AVX2, noAVX2) x 5.2: not
        # vacuous, an error of 1 % of a coefficient breaks the comparison above
        assert e <= 2e-3 * scale, (name, key, e)
    D0x = d0(exact, r.alpha)
    print(f"{name} D0: measured {r.D0:.9g} exact {D0x:.9g} error {r.D0 - D0x:.2e} estimate {r.D0_error:.2e}")
    # bound: model 3 x D0_error (the same estimate propagated through (41)); measured
    # |error| / D0_error <= 0.80 (AVX2, noAVX2)
    assert abs(r.D0 - D0x) <= 3 * r.D0_error
    # bound: model N12 = N21 for a Hamiltonian flow: their difference within the two errors;
    # measured <= 0.33 of it (AVX2, noAVX2)
    assert r.asymmetry <= r.error[0, 1] + r.error[1, 0]
    # bound: measured 2.8e-6 (AVX2, noAVX2) x 7: the window's largest |W| at a mixed combination
    # of order <= 4 (a leak of that relative size of a mixed oscillation of the phase rate, whose
    # amplitude is of the order of the shifts), below the relative errors asserted above
    assert r.leak < 2e-5


def test_window_kills_pure_harmonics():
    """The window's transform vanishes at every pure harmonic of either mode (to rounding) and
    is ~(k2 omega2/omega1)^4 at the fast mixed combinations."""
    T1, T2 = 2 * np.pi / W1, 2 * np.pi / W2
    kw = dict(m1=1, m2=1, n1=8, n2=16, p=4)
    pure = [k * W1 for k in range(1, 8)] + [k * W2 for k in range(1, 16)]
    # bound: model 2 x 2 pi 16 u: each factor a mean of unit roots exp(i f t) whose phases f t
    # (<= 2 pi 16) are rounded to <= 2 pi 16 u, the other factors <= 1; measured 1.1e-15 (AVX2,
    # noAVX2)
    assert np.max(FS.window_transform(pure, T1, T2, **kw)) < 2 * 2 * np.pi * 16 * 2.0 ** -53
    w = FS.window_transform([W1 + W2, W1 - 2 * W2], T1, T2, **kw)
    print(f"window at omega1 + omega2, omega1 - 2 omega2: {w}")
    # bound: closed form: the box factor at omega1 (1 + x) is sin(pi x)/(8 sin(pi (1 + x)/8)) ~
    # 1.03 x (x = k2 W2/W1), to the 4th power; the comb factor <= 1; x 2 for the O(x^2) terms
    assert w[0] < 2 * (1.03 * W2 / W1) ** 4 and w[1] < 2 * (1.03 * 2 * W2 / W1) ** 4


def test_rejects_what_it_cannot_measure():
    with pytest.raises(ValueError, match="not elliptic"):
        FS.linear_modes(FS.hessian(normalised(1.0, 0.5, {(0, 0, 2, 0): -0.5, (0, 0, 0, 2): 0.3})))
    with pytest.raises(ValueError, match="degenerate"):
        FS.linear_modes(FS.hessian(normalised(0.7, 0.7, {})))
