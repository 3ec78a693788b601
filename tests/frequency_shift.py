"""Fourth-order Birkhoff coefficients of a 2-degree-of-freedom polynomial Hamiltonian, measured
from its flow.  A test helper: it shares no code with the normaliser (runtime/normal_form.py,
common/lie_series.py) nor with the runtime's linear step; validated on closed forms in
tests/test_frequency_shift.py.

Input: ``{(a1, b1, a2, b2): c}``, c the coefficient of q1^a1 p1^b1 q2^a2 p2^b2; the terms of
degree 2..4 are used.  z = (q1, p1, q2, p2), z' = J grad H, J = [[0,1,0,0],[-1,0,0,0],[0,0,0,1],
[0,0,-1,0]]: the conventions of runtime/normal_form.py.

What is measured
----------------
Linear modes: the eigenvalues +-i omega_k of J P (P the Hessian; numpy.linalg.eig), omega1 >
omega2 > 0; v_k the eigenvector of +i omega_k; s_k = sign(v_k^H P v_k), the energy sign of the
mode; alpha_k = s_k omega_k, so that H2 = alpha1 I1 + alpha2 I2 with actions I_k >= 0.  The
linear-mode amplitude is c_k = Omega(conj v_k, z) (Omega(x, y) = x^T J y; Omega(conj v_j, v_k)
= Omega(conj v_j, conj v_k) = 0 for j != k, so c_k picks the v_k component of z), the linear
action I_k = |c_k|^2 / |Omega(conj v_k, v_k)| (= (Q^2 + P^2)/2 in the mode's symplectic
coordinates).

In the Birkhoff normal form N(I) = alpha1 I1 + alpha2 I2 + n20 I1^2 + n11 I1 I2 + n02 I2^2 +
O(I^3) the normal-form angle of mode k turns at nu_k = dN/dI_k: Q_k' = nu_k P_k, P_k' = -nu_k Q_k,
so Q_k + i P_k ~ e^{-i nu_k t}, and the v_k component (phase rate +omega_k = s_k alpha_k in the
linear flow) turns at s_k nu_k.  Hence

    nu_k = s_k <d arg c_k / dt>,   d arg c_k / dt = Im(c_k' / c_k),  c_k' = Omega(conj v_k, J grad H),

the mean along the orbit (the phase advance per unit time), and <I_k> = I_k + O(I^2) (the
near-identity change to normal coordinates adds oscillating cubic terms with zero mean and
O(I^2) mean terms).  So

    nu_k(I) = alpha_k + sum_j N_kj I_j + O(I^2),   N = [[2 n20, n11], [n11, 2 n02]],
    D0 = -(n20 alpha2^2 - n11 alpha1 alpha2 + n02 alpha1^2)            (runtime/normal_form.py).

The mean: phase advance over whole periods
------------------------------------------
Along a quasi-periodic orbit the phase rate is sum_k a_k e^{i (k1 nu1 + k2 nu2) t}.  It is
averaged with the discrete window W = comb2 * box1^{*p} (convolution): comb2 = n2 nodes spread
uniformly over m2 periods T2 = 2 pi / |nu2| (the mean over n2 start times), box1 = the mean over
n1 = fast_nodes x m1 nodes spread uniformly over m1 periods T1 (the phase advance over m1
periods / m1 T1, by the trapezoid rule of a periodic function), p = ``fast_boxes`` of them.  Its
transform is the product of the transforms (``window_transform``): exactly 0 at every
harmonic k2 |nu2| / m2 (k2 != 0 mod n2) and k1 |nu1| / m1 (k1 != 0 mod n1), so the pure
harmonics of either mode do not leak; a combination f = k1 nu1 + k2 nu2 (k1, k2 != 0) leaks by
|W(f)|, reported as ``leak`` (the largest over 0 < |k1| + |k2| <= 4, both non-zero).  For widely
separated frequencies (omega1 / omega2 = 155 for the satellite of de Moraes Table 6) the
combinations are fast, f = k1 nu1 + O(nu2), and box1^{*p} alone suppresses them by
~(k2 nu2 / nu1)^p: a few tens of comb2 nodes and p = 4 suffice.  The periods come from alpha in
a first pass and from each run's measured nu in the next (a period mismatch delta leaks the
harmonics by ~delta: two passes take it from O(shift / nu) to O(error / nu)).

Fit and error model
-------------------
Runs: from z0 = sqrt(I1) a1 + sqrt(I2) a2 (a_k = Re v_k scaled to linear action 1: both modes
at phase 0) with the actions s (i b1, j b2), i, j in 1..3 (9 runs), at the two scales s = 1 and
s = 2, integrated as one stacked system (DOP853, rtol, atol = rtol x the run's amplitude): the same
steps for every run, so the integrator's phase error of the linear flow, the same for every run,
goes into the fitted intercept.  Per mode and scale: least squares of nu_k on (1, I1, I2, I1^2,
I1 I2, I2^2), the intercept (alpha_k refitted; its distance from alpha_k is reported), N_k1,
N_k2 and the O(I^2) terms.  Errors of N (scale 1), in ``error``:
- truncation: the O(I^3) term of nu(I) biases the fitted N by O(s^2): |N(s=1) - N(s=2)| / 3;
- noise (integration error, rounding, leakage that does not vary smoothly with I): 2 x the
  standard error of N from the residuals of the fit (9 runs, 6 parameters);
and N12, N21 are two measurements of n11 from different modes (equal for a Hamiltonian flow:
``asymmetry`` is a check of the whole).  ``D0_error`` = alpha2^2 e11/2 + |alpha1 alpha2| (e12 +
e21)/2 + alpha1^2 e22/2.  Limits: the truncation estimate is asymptotic (exact to relative O(s);
on the closed forms of tests/test_frequency_shift.py the actual error is <= 1.23 x ``error``,
hence the factor 3 of the tests); a leakage that varies smoothly with I (a combination frequency
through the window: ``leak`` x its amplitude) is not in ``error`` and must be made small by the
window (``leak`` is reported for that).  Cost: the integration covers m2 T2 + p m1 T1 (one slow
period for the satellite: 2534 DOP853 steps of the 36-run stacked system, ~1.3 s).
"""
from __future__ import annotations

import dataclasses
import time

import numpy as np
from scipy.integrate import solve_ivp

J = np.array([[0.0, 1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, -1.0, 0.0]])
GRID = tuple((i, j) for i in (1, 2, 3) for j in (1, 2, 3))
#: the window and tolerance for omega1 >> omega2 (de Moraes' satellite, Table 6: 155; validated at
#: 61.8 in tests/test_frequency_shift.py): one slow period, 16 slow nodes, four one-period fast
#: boxes of 8 nodes (6 nodes alias: measured, n20 of the satellite off by 1e-3), rtol 1e-11
WIDELY_SEPARATED = dict(rtol=1e-11, slow_periods=1, slow_nodes=16, fast_periods=1, fast_nodes=8, fast_boxes=4)
#: the combinations k1 nu1 + k2 nu2 whose leakage is reported (both non-zero, order <= 4)
MIXED = tuple((k1, k2) for k1 in range(1, 4) for k2 in range(-3, 4) if k2 and k1 + abs(k2) <= 4)

_PAIRS = [(i, j) for i in range(4) for j in range(i, 4)]
_TRIPLES = [(i, j, k) for i in range(4) for j in range(i, 4) for k in range(j, 4)]
#: the 34 monomials of degree 1..3 in z, as exponent tuples, in the order VectorField builds them
MONOMIALS = ([tuple(int(m == i) for m in range(4)) for i in range(4)]
             + [tuple((m == i) + (m == j) for m in range(4)) for i, j in _PAIRS]
             + [tuple((m == i) + (m == j) + (m == k) for m in range(4)) for i, j, k in _TRIPLES])


def hessian(taylor) -> np.ndarray:
    """The Hessian P of the degree-2 part (H2 = z^T P z / 2)."""
    P = np.zeros((4, 4))
    for e, c in taylor.items():
        if sum(e) != 2:
            continue
        i, j = [k for k in range(4) for _ in range(e[k])]
        if i == j:
            P[i, i] += 2.0 * c
        else:
            P[i, j] += c
            P[j, i] += c
    return P


def gradient_matrix(taylor) -> np.ndarray:
    """G (4 x 34) with J grad H(z) = G @ monomials(z), H the degree-2..4 part of ``taylor``."""
    index = {m: k for k, m in enumerate(MONOMIALS)}
    grad = np.zeros((34, 4))
    for e, c in taylor.items():
        if not 2 <= sum(e) <= 4:
            continue
        for i in range(4):
            if e[i]:
                m = list(e)
                m[i] -= 1
                grad[index[tuple(m)], i] += c * e[i]
    return (grad @ J.T).T


class VectorField:
    """z' = J grad H of several systems at once: ``matrices``, one ``gradient_matrix`` per copy;
    the state component-major (z_k of copy j at k * n + j).  Monomials as products of components
    (z_i z_j, then (z_i z_j) z_k), then one contraction."""

    def __init__(self, matrices):
        self.C = np.ascontiguousarray(np.moveaxis(np.asarray(matrices, dtype=float), 0, -1))   # 4 x 34 x n
        self.a2 = np.array([p[0] for p in _PAIRS])
        self.b2 = np.array([p[1] for p in _PAIRS])
        self.c3 = np.array([_PAIRS.index((t[0], t[1])) for t in _TRIPLES])
        self.d3 = np.array([t[2] for t in _TRIPLES])

    def monomials(self, Z):
        m2 = Z.take(self.a2, axis=0) * Z.take(self.b2, axis=0)
        return np.concatenate([Z, m2, m2.take(self.c3, axis=0) * Z.take(self.d3, axis=0)])

    def __call__(self, t, y):
        return np.einsum("dmj,mj->dj", self.C, self.monomials(y.reshape(4, -1))).ravel()


@dataclasses.dataclass(frozen=True)
class Modes:
    """The linear modes: eigenvalues of J P; omega (omega1 > omega2), signs, alpha = signs * omega;
    rows r_k (c_k = r_k . z), norms |Omega(conj v_k, v_k)|, starts a_k = Re v_k at linear action 1."""
    eigenvalues: tuple
    omega: tuple
    signs: tuple
    alpha: tuple
    rows: np.ndarray
    norms: np.ndarray
    starts: np.ndarray


def linear_modes(P, tol=1e-8) -> Modes:
    """The linear modes of H2 = z^T P z / 2; ValueError unless J P has two distinct pairs of
    purely imaginary eigenvalues (|Re| <= tol max|lambda|, gap > tol max|lambda|)."""
    P = np.asarray(P, dtype=float)
    lam, V = np.linalg.eig(J @ P)
    scale = np.max(np.abs(lam))
    if np.max(np.abs(lam.real)) > tol * scale:
        raise ValueError(f"not elliptic: eigenvalues {lam}")
    up = sorted((k for k in range(4) if lam[k].imag > 0), key=lambda k: -lam[k].imag)
    if len(up) != 2 or lam[up[0]].imag - lam[up[1]].imag <= tol * scale:
        raise ValueError(f"degenerate frequencies: eigenvalues {lam}")
    omega, signs, rows, norms, starts = [], [], [], [], []
    for k in up:
        v = V[:, k]
        r = v.conj() @ J
        norm = abs(r @ v)
        starts.append(v.real / np.sqrt(abs(r @ v.real) ** 2 / norm))
        omega.append(float(lam[k].imag))
        signs.append(1 if float(np.real(v.conj() @ P @ v)) > 0 else -1)
        rows.append(r)
        norms.append(norm)
    return Modes(tuple(complex(x) for x in lam), tuple(omega), tuple(signs),
                 tuple(s * w for s, w in zip(signs, omega)), np.array(rows), np.array(norms), np.array(starts))


def window_transform(f, T1, T2, *, m1, m2, n1, n2, p):
    """|W(f)| of the averaging window (module docstring) at angular frequency ``f``."""
    f = np.asarray(f, dtype=float)[..., None]
    comb = np.abs(np.mean(np.exp(1j * f * np.arange(n2) * (m2 * T2 / n2)), axis=-1))
    box = np.abs(np.mean(np.exp(1j * f * np.arange(n1) * (m1 * T1 / n1)), axis=-1))
    return comb * box ** p


@dataclasses.dataclass(frozen=True)
class Runs:
    """The runs of one system: mean linear actions ``I`` (n x 2), frequencies ``nu`` (n x 2,
    nu_k = dN/dI_k), ``leak`` (n: the window's largest |W| at a MIXED combination), the linear
    modes, and the work of the (shared) integration."""
    I: np.ndarray
    nu: np.ndarray
    leak: np.ndarray
    modes: Modes
    nfev: int
    steps: int
    seconds: float


def measure(systems, *, rtol=1e-11, slow_periods=1, slow_nodes=None, fast_periods=1, fast_nodes=8,
            fast_boxes=4, passes=2, chunk=8_000_000):
    """[Runs] for ``systems`` = [(taylor, actions)], ``actions`` the (I1, I2) of the runs (linear
    mode actions at t = 0, both phases 0), all integrated as one stacked system.  Window (module
    docstring): m1 = ``fast_periods``, n1 = ``fast_nodes`` x m1 (node spacing T1 / fast_nodes),
    p = ``fast_boxes``, m2 = ``slow_periods``, n2 = ``slow_nodes`` (default: the spacing of the
    fast nodes; a few tens suffice when omega1 >> omega2).  ``chunk`` bounds one dense-output
    evaluation (floats)."""
    t0 = time.perf_counter()
    m1, m2, p = fast_periods, slow_periods, fast_boxes
    n1 = fast_nodes * m1
    copies, z0 = [], []
    for taylor, actions in systems:
        modes = linear_modes(hessian(taylor))
        G = gradient_matrix(taylor)
        for a in np.asarray(actions, dtype=float).reshape(-1, 2):
            copies.append((modes, G))
            z0.append(np.sqrt(a[0]) * modes.starts[0] + np.sqrt(a[1]) * modes.starts[1])
    n = len(copies)
    z0 = np.array(z0)
    field = VectorField([G for _, G in copies])
    periods = np.array([2 * np.pi / np.array(m.omega) for m, _ in copies])           # n x 2: T1, T2
    n2 = slow_nodes or int(np.ceil(fast_nodes * m2 * np.max(periods[:, 1] / periods[:, 0])))
    t_end = 1.01 * np.max(m2 * periods[:, 1] + p * m1 * periods[:, 0])
    amp = np.tile(np.abs(z0).max(axis=1), 4)
    sol = solve_ivp(field, (0.0, t_end), z0.T.ravel(), method="DOP853", rtol=rtol, atol=rtol * amp,
                    dense_output=True)
    if not sol.success:
        raise RuntimeError(sol.message)
    box = np.ones(1)
    for _ in range(p):
        box = np.convolve(box, np.ones(n1) / n1)
    weights = np.outer(np.full(n2, 1.0 / n2), box).ravel()
    npts = weights.size
    per_call = max(1, chunk // (4 * n * npts))
    for _ in range(passes):
        times = (np.arange(n2)[None, :, None] * (m2 * periods[:, 1] / n2)[:, None, None]
                 + np.arange(box.size)[None, None, :] * (m1 * periods[:, 0] / n1)[:, None, None]).reshape(n, -1)
        if times.max() > t_end:
            raise RuntimeError("the measured periods exceed the integration interval")
        nu = np.empty((n, 2))
        I = np.empty((n, 2))
        for j0 in range(0, n, per_call):
            js = range(j0, min(n, j0 + per_call))
            Y = sol.sol(times[j0:js.stop].ravel()).reshape(4, n, len(js), npts)
            for i, j in enumerate(js):
                modes, G = copies[j]
                Z = Y[:, j, i, :]                                    # copy j at its own times
                c = modes.rows @ Z
                cdot = modes.rows @ (G @ field.monomials(Z))
                nu[j] = np.array(modes.signs) * ((cdot / c).imag @ weights)
                I[j] = (np.abs(c) ** 2 / modes.norms[:, None]) @ weights
        used, periods = periods, 2 * np.pi / np.abs(nu)
    k = np.array(MIXED, dtype=float)
    leak = np.array([np.max(window_transform(k @ np.abs(nu[j]), *used[j], m1=m1, m2=m2, n1=n1, n2=n2, p=p))
                     for j in range(n)])
    seconds = time.perf_counter() - t0
    out, j = [], 0
    for _, actions in systems:
        r = len(np.asarray(actions, dtype=float).reshape(-1, 2))
        out.append(Runs(I[j:j + r], nu[j:j + r], leak[j:j + r], copies[j][0], int(sol.nfev), int(sol.t.size - 1),
                        seconds))
        j += r
    return out


def fit(I, nu, alpha):
    """(intercept - alpha, N, se) of the least-squares quadratic fit of nu_k(I), k = 1, 2; se[k, j]
    the standard error of N[k, j] from the residuals (len(I) - 6 degrees of freedom)."""
    X = np.column_stack([np.ones(len(I)), I[:, 0], I[:, 1], I[:, 0] ** 2, I[:, 0] * I[:, 1], I[:, 1] ** 2])
    s = np.max(np.abs(X), axis=0)                  # columns scaled to unit size
    Xs = X / s
    coef = np.linalg.lstsq(Xs, nu, rcond=None)[0]
    sigma = np.sqrt(np.sum((nu - Xs @ coef) ** 2, axis=0) / (len(I) - X.shape[1]))
    se = sigma[:, None] * (np.sqrt(np.diag(np.linalg.inv(Xs.T @ Xs)))[1:3] / s[1:3])[None, :]
    coef = coef / s[:, None]
    return coef[0] - np.array(alpha), coef[1:3].T, se


def grid(base, scale):
    """The actions scale x (i b1, j b2), i, j in 1..3."""
    return [scale * np.array(g, dtype=float) * np.asarray(base, dtype=float) for g in GRID]


@dataclasses.dataclass(frozen=True)
class Birkhoff4:
    """The measured fourth-order normal form (module docstring): ``N`` (scale 1, not
    symmetrised), ``N_coarse`` (scale 2); n20 = N11/2, n11 = (N12 + N21)/2, n02 = N22/2, D0;
    ``truncation`` = |N - N_coarse|/3, ``se`` (standard errors), ``error`` = truncation + 2 se,
    ``D0_error``; ``asymmetry`` = |N12 - N21|; ``intercept`` = fitted intercept - alpha;
    ``leak`` = the largest of the runs'."""
    omega: tuple
    signs: tuple
    alpha: tuple
    N: np.ndarray
    N_coarse: np.ndarray
    n20: float
    n11: float
    n02: float
    D0: float
    truncation: np.ndarray
    se: np.ndarray
    error: np.ndarray
    D0_error: float
    asymmetry: float
    intercept: tuple
    leak: float
    runs: Runs

    def coefficient_errors(self):
        """(e_n20, e_n11, e_n02) from ``error``."""
        e = self.error
        return e[0, 0] / 2, (e[0, 1] + e[1, 0]) / 2, e[1, 1] / 2


def birkhoff4(problems, **kw):
    """[Birkhoff4] for ``problems`` = [(taylor, (b1, b2))]: runs on ``grid(base, 1)`` and
    ``grid(base, 2)``, all problems integrated together; ``kw`` go to ``measure``."""
    k = len(GRID)
    out = []
    for runs in measure([(t, grid(b, 1) + grid(b, 2)) for t, b in problems], **kw):
        icept, N, se = fit(runs.I[:k], runs.nu[:k], runs.modes.alpha)
        _, Nc, _ = fit(runs.I[k:], runs.nu[k:], runs.modes.alpha)
        n20, n11, n02 = N[0, 0] / 2, (N[0, 1] + N[1, 0]) / 2, N[1, 1] / 2
        a1, a2 = runs.modes.alpha
        D0 = -(n20 * a2 ** 2 - n11 * a1 * a2 + n02 * a1 ** 2)
        trunc = np.abs(N - Nc) / 3
        e = trunc + 2 * se
        D0_err = a2 ** 2 * e[0, 0] / 2 + abs(a1 * a2) * (e[0, 1] + e[1, 0]) / 2 + a1 ** 2 * e[1, 1] / 2
        out.append(Birkhoff4(runs.modes.omega, runs.modes.signs, runs.modes.alpha, N, Nc, float(n20), float(n11),
                             float(n02), float(D0), trunc, se, e, float(D0_err), float(abs(N[0, 1] - N[1, 0])),
                             tuple(float(x) for x in icept), float(np.max(runs.leak)), runs))
    return out
