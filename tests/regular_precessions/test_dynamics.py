"""The regular precessions against the UNREDUCED rigid-body equations (issue 15, checks (c) and (d)).

(c) Frequency shift: the quartic Birkhoff normal form measured from the unreduced flow
------------------------------------------------------------------------------------
At two gyroscopic Kovalev-Savchenko stable points (cylindrical alpha = 0.9, beta = 1: D0 = -1.6145;
hyperboloidal alpha = 1.5, beta = 0.3: D0 = -9.4986) the unreduced equations of
runtime/regular_precessions/dynamics.py (state y = (w, gamma, eta), body components; no chart, no
reduction) are integrated from small amplitudes, and the frequencies of the two modes, measured as
functions of the actions, are compared with N(I) = alpha1 I1 + alpha2 I2 + n20 I1^2 + n11 I1 I2 +
n02 I2^2 of the generated normal-form kernel (verdict(...).beta_nf, .D0: n20 = beta11, n11 =
2 beta12, n02 = beta22, runtime/normal_form.py).  This checks D0 (and the betas) without the
normaliser: what is measured shares with the kernel only the linear change of variables D (the
linear step is not what is checked) and the chart's definition.

- The chart map.  With R = R3(phi) R1(theta) R3(psi) P_ref (derive/regular_precessions/model.py)
  and the columns of R the body components of e_r, e_t = e_n x e_r, e_n (gamma, eta x gamma, eta),
  M = R P_ref^T gives cos theta = M33, (sin theta sin psi, -sin theta cos psi) = (M31, M32),
  (sin phi, cos phi) sin theta = (M13, M23); the momenta are p = W^T I w with W the kinematic
  matrix of model._kinematics: p_psi = (I w).(sin phi sin theta, cos phi sin theta, cos theta),
  p_theta = (I w).(cos phi, -sin phi, 0), p_phi = alpha w3 (= alpha beta on the level of the
  reduced problem).  ``to_chart`` / ``from_chart``; the chart is kernels.CHART ("r" cylindrical,
  "t" hyperboloidal), the equilibrium z_eq the image of dynamics.precession_state.  Checked:
  round trip, the axis, and J(from_chart(z_eq + x)) - J_eq - T(x) = O(|x|^5) for the kernel's
  Taylor polynomial T of degree 4 (an observed order 5 against the 2 of a wrong equilibrium or the
  3..4 of a wrong coefficient).
- Normal coordinates Z = D^-1 (z - z_eq), D of runtime.normal_form.linear_normal_form on the
  Hessian of the Taylor kernel; linear actions I_k = (Q_k^2 + P_k^2)/2, phases
  th_k = -arg(Q_k + i P_k) (Q + i P ~ e^{-i nu t} in the normal form: th_k' = nu_k = dN/dI_k, the
  sign convention of tests/frequency_shift.py), so
      nu_k(I) = alpha_k + sum_j N_kj I_j + O(I^2),  N = [[2 n20, n11], [n11, 2 n02]].
- Runs: from z_eq + D Z0, Z0 = (sqrt(2 I1), 0, sqrt(2 I2), 0), on the actions s (i b, j b), i, j
  in 1..3 (both modes excited, from mode-1-dominated (3, 1) to mode-2-dominated (1, 3)), b = 2.5e-5,
  at the scales s = 1 and s = 2 (18 runs per point), integrated as one stacked system of 18 copies
  of the unreduced equations (DOP853, rtol = atol = 1e-10: the same steps for every run).
- Means: the mean phase rate over [0, T] with the smooth window w(t) = exp(-c / (x (1 - x))),
  x = t/T, c = 2 (a weighted Birkhoff average: the error from an oscillation of frequency f falls
  faster than any power of f T), computed by parts as -int w' th dt / int w dt (no derivative of
  the phase: th sampled every 0.2, trapezoid rule, spectrally accurate for a window that vanishes
  with all its derivatives), and the mean action the same way.  T: the slowest combination
  |k1 omega1 + k2 omega2| (0 < |k| <= 4) is omega1 - 3 omega2 = 0.060 for the cylindrical point
  (a near 1:3 resonance) and omega2 = 0.204 for the hyperboloidal one; T = 1600 and 600 (f T = 96,
  122).
- Fit: tests.frequency_shift.fit (least squares of nu_k on 1, I1, I2, I1^2, I1 I2, I2^2, validated
  on closed forms in tests/test_frequency_shift.py); n20 = N11/2, n11 = (N12 + N21)/2, n02 = N22/2,
  D0 = -(n20 alpha2^2 - n11 alpha1 alpha2 + n02 alpha1^2).

Error model (per entry of N, summed): truncation |N(s=1) - N(s=2)|/3 (the O(I^3) remainder of
nu(I), which the quadratic fit leaves, biases N by O(s^2)); noise 2 x the fit's standard error (the
integration error and leakage that do not vary smoothly with I: 3 degrees of freedom); window
|N(T) - N(T/2)| (the leakage that does vary smoothly with I, e.g. the amplitude of the 0.060
combination, proportional to I, which biases the slope: a conservative estimate, the window's
error falling super-polynomially in T).  The integration tolerance: its part common to all runs
(the same steps) goes into the fitted intercept (asserted small), the rest into the noise term;
measured: rtol 1e-10 -> 1e-12 moves the coefficients by <= 3e-6 relative.  D0's error is the
same propagated through (41) (tests/frequency_shift.py).  The comparison |measured - kernel|
<= 3 x error (the factor of tests/test_frequency_shift.py for an asymptotic estimate), with
the error itself <= 1e-3 relative, so that a 1 % error of a beta or of D0 fails it (asserted on
planted errors, and by mutation of the generated kernel in a copy of the tree).

(d) Long integrations (runtime/regular_precessions/long_runs.py): evidence, not proof
-------------------------------------------------------------------------------------
The machinery of ``long_runs`` for 100 orbits at a gyroscopic Kovalev-Savchenko stable point
(cylindrical 0.9, 1.0) and for 50 orbits just past its Krein collision (cylindrical 0.85, 1.0,
linearly unstable, Re lambda = 0.083), from the axis tilted by 1e-3 rad.  Expected values from
the linearised reduced problem (the Hessian of the Taylor kernel, the chart map above): the stable
run's maximum deviation is the supremum of the linear quasi-periodic motion over its torus, the
unstable run follows the linear exponential growth e^{J P t} until it departs (0.1 rad), and the
Jacobi integral is conserved.
"""
import math
import time

import numpy as np
import pytest

from derive.regular_precessions import kernels as RP_KERNELS
from derive.regular_precessions import model as RP_MODEL
from runtime import normal_form as NF
from runtime.regular_precessions import dynamics as D
from runtime.regular_precessions import long_runs as L
from runtime.regular_precessions import verdict as V
from tests import frequency_shift as FS

U = 2.0 ** -53
#: the chart of the generated Taylor and normal-form kernels, and P_ref (orbital -> chart
#: components), imported from the derivation so that the test cannot drift from it
CHART = dict(RP_KERNELS.CHART)
PERM = {ref: np.array(RP_MODEL.chart_permutation(ref).tolist(), dtype=float) for ref in "rtn"}


# --------------------------------------------------------------------------- the chart map

def to_chart(Y, alpha, chart):
    """(psi, p_psi, theta, p_theta, phi) of unreduced states Y (..., 9) (module docstring)."""
    Y = np.asarray(Y, dtype=float)
    w, g, e = Y[..., 0:3], Y[..., 3:6], Y[..., 6:9]
    R = np.stack([g, np.cross(e, g), e], axis=-1)      # columns: body components of e_r, e_t, e_n
    M = R @ PERM[chart].T                               # R3(phi) R1(theta) R3(psi)
    th = np.arctan2(np.hypot(M[..., 2, 0], M[..., 2, 1]), M[..., 2, 2])
    ps = np.arctan2(M[..., 2, 0], -M[..., 2, 1])
    ph = np.arctan2(M[..., 0, 2], M[..., 1, 2])
    K = w * np.array([1.0, 1.0, alpha])                # I w
    sph, cph, sth, cth = np.sin(ph), np.cos(ph), np.sin(th), np.cos(th)
    p_ps = K[..., 0] * sph * sth + K[..., 1] * cph * sth + K[..., 2] * cth
    p_th = K[..., 0] * cph - K[..., 1] * sph
    return np.stack([ps, p_ps, th, p_th, ph], axis=-1)


def _R1(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])


def _R3(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


def from_chart(z, alpha, beta, chart, phi=0.0):
    """The unreduced state of the chart point z = (psi, p_psi, theta, p_theta), p_phi = alpha beta."""
    ps, p_ps, th, p_th = (float(x) for x in z)
    R = _R3(phi) @ _R1(th) @ _R3(ps) @ PERM[chart]
    W = np.column_stack([_R3(phi) @ _R1(th) @ [0.0, 0.0, 1.0], _R3(phi) @ [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    K = np.linalg.solve(W.T, [p_ps, p_th, alpha * beta])
    return np.concatenate([K / np.array([1.0, 1.0, alpha]), R[:, 0], R[:, 2]])


def axis_of_chart(ps, th, chart):
    """s (orbital components) = the third row of R: (sin th sin ps, -sin th cos ps, cos th) P_ref;
    and its derivatives d s/d psi, d s/d theta (3 x 2)."""
    P = PERM[chart]
    s = np.array([math.sin(th) * math.sin(ps), -math.sin(th) * math.cos(ps), math.cos(th)]) @ P
    G = np.column_stack([np.array([math.sin(th) * math.cos(ps), math.sin(th) * math.sin(ps), 0.0]) @ P,
                         np.array([math.cos(th) * math.sin(ps), -math.cos(th) * math.cos(ps), -math.sin(th)]) @ P])
    return s, G


def _wrap(x):
    return (x + np.pi) % (2 * np.pi) - np.pi


class Linear:
    """The linearised reduced problem at a family's equilibrium: chart, z_eq (the image of
    dynamics.precession_state), the Taylor kernel, its Hessian P, D and D^-1 = -J D^T J."""

    def __init__(self, family, alpha, beta):
        self.family, self.alpha, self.beta, self.chart = family, alpha, beta, CHART[family]
        self.y_eq = D.precession_state(family, alpha, beta)
        self.z_eq = to_chart(self.y_eq, alpha, self.chart)[:4]
        self.taylor = V.taylor(family, alpha, beta)
        self.P = NF.hessian(self.taylor)
        self.lin = NF.linear_normal_form(self.P)
        if self.lin.kind == "elliptic":
            self.D = self.lin.D
            self.Dinv = -NF.J @ self.D.T @ NF.J

    def dz(self, Y):
        """z - z_eq of states Y (psi wrapped to (-pi, pi])."""
        z = to_chart(Y, self.alpha, self.chart)[..., :4] - self.z_eq
        z[..., 0] = _wrap(z[..., 0])
        return z


def _taylor_value(taylor, x):
    return sum(c * math.prod(x[i] ** e[i] for i in range(4)) for e, c in taylor.items())


@pytest.mark.parametrize("family, alpha, beta", [("cylindrical", 0.9, 1.0), ("hyperboloidal", 1.5, 0.3),
                                                 ("conical", 1.4, 0.5)])
def test_chart_map_is_the_kernels_coordinates(family, alpha, beta):
    """The chart map of the module docstring: round trip, the axis, and the Jacobi integral of the
    unreduced state equals the Taylor kernel's polynomial to fifth order."""
    lin = Linear(family, alpha, beta)
    z = to_chart(lin.y_eq, alpha, lin.chart)
    y = from_chart(z[:4], alpha, beta, lin.chart, z[4])
    # bound: model 16 u: the round trip is a few rotations and one 3 x 3 solve of unit-size values
    assert np.abs(y - lin.y_eq).max() < 16 * U
    s, _ = axis_of_chart(z[0], z[2], lin.chart)
    # bound: model 8 u: atan2 and sin/cos of unit-size values, correctly rounded to an ulp or so
    assert np.abs(s - D.axis_orbital(lin.y_eq)).max() < 8 * U
    rng = np.random.default_rng(7)
    xs = rng.normal(size=(4, 4))
    xs /= np.abs(xs).max(axis=1, keepdims=True)
    J_eq = D.jacobi(lin.y_eq, alpha)
    errs = []
    for eps in (0.08, 0.04):
        errs.append(sum(abs(D.jacobi(from_chart(lin.z_eq + eps * x, alpha, beta, lin.chart), alpha) - J_eq
                            - _taylor_value(lin.taylor, eps * x)) for x in xs))
    order = math.log2(errs[0] / errs[1])
    print(f"{family}: sum over 4 directions of |J - J_eq - T4| = {errs[0]:.2e}, {errs[1]:.2e}: order {order:.2f}")
    # bound: decision threshold between hypotheses: order >= 5 (the map and the kernel agree; the
    # remainder is of degree 5, or 6 where the degree-5 part vanishes by symmetry (cylindrical);
    # 1e-9..1e-6 here, far above the rounding floor 1e-15) against <= 4 (a wrong equilibrium or
    # Hessian: 2, a wrong cubic or quartic coefficient: 3, 4): midpoint 4.5; measured 4.9..6.0
    # (AVX2, noAVX2)
    assert order > 4.5


# --------------------------------------------------------------------------- unreduced equations, stacked

class StackedRHS:
    """dynamics.rhs for n copies (alpha per copy), state component-major (copy j's component k at
    k n + j): the same equations, simplified exactly for I = diag(1, 1, alpha)
    (long_runs.scalar_rhs: w1' = (1 - alpha)(w2 w3 - 3 g2 g3), w2' = (1 - alpha)(3 g1 g3 - w1 w3),
    w3' = 0, gamma' = gamma x (w - eta), eta' = eta x w), on arrays, the two cross products as one
    on (gamma, eta) x (w - eta, w); checked against dynamics.rhs below."""
    _A = np.array([1, 2, 0, 4, 5, 3])
    _B = np.array([2, 0, 1, 5, 3, 4])

    def __init__(self, alpha):
        self.k = 1.0 - np.asarray(alpha, dtype=float)
        self.n = self.k.size

    def __call__(self, t, y):
        Y = y.reshape(9, self.n)
        B = np.empty((6, self.n))
        np.subtract(Y[0:3], Y[6:9], out=B[0:3])
        B[3:6] = Y[0:3]
        A = Y[3:9]
        o = np.empty((9, self.n))
        o[3:9] = A.take(self._A, axis=0) * B.take(self._B, axis=0) - A.take(self._B, axis=0) * B.take(self._A, axis=0)
        w1, w2, w3, g1, g2, g3 = Y[0], Y[1], Y[2], Y[3], Y[4], Y[5]
        o[0] = self.k * (w2 * w3 - 3.0 * g2 * g3)
        o[1] = self.k * (3.0 * g1 * g3 - w1 * w3)
        o[2] = 0.0
        return o.ravel()


def test_fast_right_hand_sides_are_the_unreduced_equations():
    """The stacked (this file) and scalar (long_runs) right-hand sides and Jacobi integral are
    dynamics.rhs / dynamics.jacobi, at random states and inertia ratios."""
    rng = np.random.default_rng(3)
    n = 40
    alpha = rng.uniform(0.2, 2.0, n)
    Y = rng.normal(size=(9, n))
    ref = np.stack([D.rhs(0.0, Y[:, j], alpha[j]) for j in range(n)], axis=1)
    got = StackedRHS(alpha)(0.0, Y.ravel()).reshape(9, n)
    scal = np.stack([L.scalar_rhs(alpha[j])(0.0, Y[:, j]) for j in range(n)], axis=1)
    scale = np.abs(Y).max() ** 2 * 3 * 2
    # bound: model 16 u x the size of the terms (|y|^2 x 3 x |1 - alpha|... <= 6 |y|^2): the same
    # products and sums in another order (the torque's factor 1 - alpha taken out)
    assert np.abs(got - ref).max() <= 16 * U * scale
    assert np.abs(scal - ref).max() <= 16 * U * scale     # bound: model (above)
    Jref = np.array([D.jacobi(Y[:, j], alpha[j]) for j in range(n)])
    Js = np.array([L.scalar_jacobi(Y[:, j], alpha[j]) for j in range(n)])
    assert np.abs(Js - Jref).max() <= 16 * U * scale      # bound: model (above)


# --------------------------------------------------------------------------- (c) frequency shift

#: (family, alpha, beta, T [1/omega0]): the window per point (module docstring)
SHIFT_POINTS = (("cylindrical", 0.9, 1.0, 1600.0), ("hyperboloidal", 1.5, 0.3, 600.0))
BASE = 2.5e-5
# bound: model: DOP853's tolerance, an input of the measurement; its effect is a term of the error
# model (module docstring: common part -> intercept, the rest -> noise; 3e-6 relative measured)
RTOL = 1e-10
DT = 0.2
BUMP = 2.0


def window(t, T, c=BUMP):
    """w and dw/dt of exp(-c / (x (1 - x))), x = t / T (0 outside (0, 1))."""
    x = np.asarray(t, dtype=float) / T
    w, dw = np.zeros_like(x), np.zeros_like(x)
    m = (x > 0) & (x < 1)
    xm = x[m]
    w[m] = np.exp(-c / (xm * (1 - xm)))
    dw[m] = w[m] * c * (1 - 2 * xm) / (xm * (1 - xm)) ** 2 / T
    return w, dw


class Shift:
    """The measured quartic normal form at one point (module docstring)."""

    def __init__(self, family, alpha, beta, T):
        t0 = time.perf_counter()
        self.verdict = V.verdict(family, alpha, beta)
        self.lin = lin = Linear(family, alpha, beta)
        self.alpha_nf = lin.lin.alpha
        acts = [s * np.array(g, dtype=float) * BASE for s in (1, 2) for g in FS.GRID]
        y0 = np.array([from_chart(lin.z_eq + lin.D @ [math.sqrt(2 * a[0]), 0.0, math.sqrt(2 * a[1]), 0.0],
                                  alpha, beta, lin.chart) for a in acts])
        n = len(acts)
        t = np.arange(0.0, T + DT / 2, DT)
        from scipy.integrate import solve_ivp
        sol = solve_ivp(StackedRHS(np.full(n, alpha)), (0.0, t[-1]), y0.T.ravel(), method="DOP853",
                        rtol=RTOL, atol=RTOL, t_eval=t)
        assert sol.success, sol.message
        self.nfev = int(sol.nfev)
        Y = np.moveaxis(sol.y.reshape(9, n, t.size), 0, -1)           # n x time x 9
        Z = lin.dz(Y) @ lin.Dinv.T                                       # n x time x 4
        phase = np.unwrap(-np.arctan2(Z[..., [1, 3]], Z[..., [0, 2]]), axis=1)
        action = 0.5 * (Z[..., [0, 2]] ** 2 + Z[..., [1, 3]] ** 2)
        self.jacobi_drift = max(abs(D.jacobi(Y[j, -1], alpha) - D.jacobi(Y[j, 0], alpha)) for j in range(n))
        k = len(FS.GRID)
        fits = {}
        for key, TT in (("T", T), ("T/2", T / 2)):
            m = t <= TT + DT / 4
            w, dw = window(t[m], TT)
            nu = -np.einsum("t,jtk->jk", dw, phase[:, m]) / w.sum()
            I = np.einsum("t,jtk->jk", w, action[:, m]) / w.sum()
            icept, N, se = FS.fit(I[:k], nu[:k], self.alpha_nf)
            _, Nc, _ = FS.fit(I[k:], nu[k:], self.alpha_nf)
            fits[key] = (icept, N, se, Nc)
        self.intercept, self.N, se, Nc = fits["T"]
        self.truncation = np.abs(self.N - Nc) / 3
        self.noise = 2 * se
        self.window = np.abs(self.N - fits["T/2"][1])
        e = self.error = self.truncation + self.noise + self.window
        N = self.N
        self.n20, self.n11, self.n02 = N[0, 0] / 2, (N[0, 1] + N[1, 0]) / 2, N[1, 1] / 2
        a1, a2 = self.alpha_nf
        self.D0 = -(self.n20 * a2 ** 2 - self.n11 * a1 * a2 + self.n02 * a1 ** 2)
        self.errors = (e[0, 0] / 2, (e[0, 1] + e[1, 0]) / 2, e[1, 1] / 2)
        self.D0_error = a2 ** 2 * e[0, 0] / 2 + abs(a1 * a2) * (e[0, 1] + e[1, 0]) / 2 + a1 ** 2 * e[1, 1] / 2
        self.asymmetry = abs(N[0, 1] - N[1, 0])
        self.seconds = time.perf_counter() - t0

    def measured(self):
        return {"n20": self.n20, "n11": self.n11, "n02": self.n02, "D0": self.D0}

    def error_of(self):
        return dict(zip(("n20", "n11", "n02"), self.errors), D0=self.D0_error)


def predicted(v, scale=None):
    """The kernel's n20 = beta11, n11 = 2 beta12, n02 = beta22 and D0; ``scale`` = (name, factor)
    plants an error: one beta (and D0 through (41)) or D0 alone scaled by the factor."""
    b11, b12, b22 = v.beta_nf
    a1, a2 = v.signs[0] * v.frequencies[0], v.signs[1] * v.frequencies[1]
    betas = {"beta11": b11, "beta12": b12, "beta22": b22}
    D0 = v.D0
    if scale is not None:
        name, f = scale
        if name == "D0":
            D0 = D0 * f
        else:
            betas[name] *= f
            D0 = -(betas["beta11"] * a2 ** 2 - 2 * betas["beta12"] * a1 * a2 + betas["beta22"] * a1 ** 2)
    return {"n20": betas["beta11"], "n11": 2 * betas["beta12"], "n02": betas["beta22"], "D0": D0}


def disagreements(meas, pred, err):
    """The coefficients whose |measured - predicted| exceeds 3 x the error estimate."""
    return [k for k in pred if not abs(meas[k] - pred[k]) <= 3 * err[k]]


@pytest.fixture(scope="module")
def shifts():
    out = {}
    for fam, a, b, T in SHIFT_POINTS:
        s = Shift(fam, a, b, T)
        print(f"\nfrequency shift {fam} alpha={a} beta={b}: 18 runs x T = {T:g}, {s.nfev} evaluations of the "
              f"stacked right-hand side (DOP853, 15 per step with dense output), {s.seconds:.2f} s")
        out[fam] = s
    return out


@pytest.mark.parametrize("family", [p[0] for p in SHIFT_POINTS])
def test_frequency_shift_of_the_unreduced_flow_is_the_kernels_normal_form(shifts, family):
    """Issue 15 (c): n20, n11, n02 and D0 measured from the unreduced flow against the kernel's
    beta11, 2 beta12, beta22 and D0, within 3 x the error estimate (module docstring), the
    estimate itself <= 1e-3 relative."""
    s = shifts[family]
    v = s.verdict
    assert v.region == "gyroscopic" and v.stable is True, v.reason
    pred, meas, err = predicted(v), s.measured(), s.error_of()
    for k in pred:
        print(f"{family} {k}: measured {meas[k]:.9g} kernel {pred[k]:.9g} relative difference "
              f"{(meas[k] - pred[k]) / pred[k]:+.2e}, estimate {err[k] / abs(pred[k]):.2e}")
    i = {"n20": (0, 0), "n11": (0, 1), "n02": (1, 1)}
    for k, ij in i.items():
        print(f"    {k}: truncation {s.truncation[ij] / 2:.1e}, noise {s.noise[ij] / 2:.1e}, window "
              f"{s.window[ij] / 2:.1e} (absolute, of N/2)")
    print(f"  intercept - alpha = {s.intercept}, N12 - N21 = {s.asymmetry:.2e}, Jacobi drift {s.jacobi_drift:.1e}")
    # bound: model 3 x the error estimate (truncation + noise + window, module docstring; the
    # factor of tests/test_frequency_shift.py for an asymptotic estimate); measured |difference| /
    # estimate <= 0.4 (AVX2, noAVX2)
    assert disagreements(meas, pred, err) == []
    for k in pred:
        # bound: measured estimate / |coefficient| <= 1.2e-4 (cylindrical n20; AVX2, noAVX2) x 8:
        # not vacuous, 3 x the estimate stays below a third of a planted 1 % error
        assert err[k] <= 1e-3 * abs(pred[k]), (k, err[k], pred[k])
    # bound: model N12 = N21 for a Hamiltonian flow: within the two errors; measured <= 0.05 of
    # them (AVX2, noAVX2)
    assert s.asymmetry <= s.error[0, 1] + s.error[1, 0]
    # bound: measured |intercept - alpha_k| / omega1 <= 3.1e-9 (cylindrical; AVX2, noAVX2) x 32: the
    # frequency at I -> 0, the integrator's phase error common to all runs and the window's leakage
    # at zero amplitude; 1e-7 omega1 is < 1 % of the smallest shift N I of the runs (0.58 x 2.5e-5)
    assert np.all(np.abs(s.intercept) <= 1e-7 * s.verdict.frequencies[0])
    # bound: measured 9.9e-9 (hyperboloidal; AVX2, noAVX2) x 10: DOP853 at rtol 1e-10 over ~2500
    # steps; the energy of the deviations is ~1e-4
    assert s.jacobi_drift < 1e-7


@pytest.mark.parametrize("family", [p[0] for p in SHIFT_POINTS])
@pytest.mark.parametrize("planted", [("beta11", 1.01), ("beta12", 1.01), ("beta22", 1.01), ("D0", 1.01)])
def test_frequency_shift_check_fails_on_a_planted_error(shifts, family, planted):
    """The same comparison rejects the kernel with one beta or D0 wrong by 1 % (as it did for a 1 %
    and a 0.1 % mutation of the generated kernel's outputs in a copy of the tree, tried when this
    test was written: each failed on exactly the mutated coefficient)."""
    s = shifts[family]
    bad = disagreements(s.measured(), predicted(s.verdict, planted), s.error_of())
    want = {"beta11": "n20", "beta12": "n11", "beta22": "n02", "D0": "D0"}[planted[0]]
    assert want in bad, (planted, bad)


# --------------------------------------------------------------------------- (d) long runs

STABLE = L.Point("G1", "cylindrical", 0.9, 1.0)
UNSTABLE = L.Point("U1", "cylindrical", 0.85, 1.0)


def linear_supremum(lin, y0):
    """The supremum over the torus of the linearised deviation angle |d s| of the linear motion
    from y0: d z = sum_k r_k (u_k cos f_k + w_k sin f_k) (D's columns u_k, w_k, r_k = the mode's
    amplitude), d s = G (d psi, d theta); sup |d s| = max over unit n (perpendicular to s0) of
    sum_k r_k |n^T M_k|, M_k = G D[(psi, theta), mode k] (the support function of a sum of
    ellipses), by a scan of n over 3601 angles (relative error <= (pi/3600)^2/2)."""
    Z0 = lin.Dinv @ lin.dz(y0)
    r = np.hypot(Z0[[0, 2]], Z0[[1, 3]])
    s0, G = axis_of_chart(lin.z_eq[0], lin.z_eq[2], lin.chart)
    e1 = np.cross(s0, [0.3, 0.5, 0.7])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(s0, e1)
    f = np.linspace(0.0, np.pi, 3601)
    n = np.outer(np.cos(f), e1) + np.outer(np.sin(f), e2)
    total = sum(r[k] * np.linalg.norm(n @ (G @ lin.D[[0, 2]][:, 2 * k:2 * k + 2]), axis=1) for k in range(2))
    return float(total.max())


def linear_deviation(lin, y0, t):
    """|G d(psi, theta)(t)| of the linear flow d z(t) = expm(J P t) d z(0)."""
    from scipy.linalg import expm
    _, G = axis_of_chart(lin.z_eq[0], lin.z_eq[2], lin.chart)
    z0 = lin.dz(y0)
    A = NF.J @ lin.P
    return np.array([np.linalg.norm(G @ (expm(A * tt) @ z0)[[0, 2]]) for tt in t])


@pytest.fixture(scope="module")
def long_stable():
    return L.run(STABLE, 100)


@pytest.fixture(scope="module")
def long_unstable():
    return L.run(UNSTABLE, 50)


def test_long_run_at_a_stable_point_is_the_bounded_linear_motion(long_stable):
    """Issue 15 (d), 100 orbits at a gyroscopic Kovalev-Savchenko point: the deviation stays at the
    linear motion's supremum (bounded: 3.0 x the tilt, nothing grows)."""
    r = long_stable
    assert (r.region, r.stable) == ("gyroscopic", True)
    lin = Linear(STABLE.family, STABLE.alpha, STABLE.beta)
    sup = linear_supremum(lin, r.y0)
    print(f"\n{STABLE}: max deviation {r.max_deviation:.6e} rad over {r.orbits_run:g} orbits, linear supremum "
          f"{sup:.6e} (ratio {r.max_deviation / sup:.5f}), max |J - J0| {r.max_jacobi_error:.1e}, "
          f"{r.steps} steps, {r.seconds:.2f} s")
    assert not r.stopped and r.t_departure is None and r.orbits_run == pytest.approx(100, rel=1e-12)  # bound: model, t_end = 200 pi by construction
    # bound: model: the linear motion's supremum (an upper bound of the linear motion, approached by
    # its quasi-periodic orbit) times 1 + O(tilt) for the nonlinear terms; measured ratio
    # 0.99983 here, 1.0016 at the hyperboloidal point G2 (AVX2, noAVX2); 1 +- 1e-2: a growth of
    # the deviation by 1 % in 100 orbits breaks it
    assert abs(r.max_deviation / sup - 1) <= 1e-2
    # bound: measured 1.4e-14 (AVX2, noAVX2) x 100 -> 1e-12: DOP853 at rtol 1e-12 over 1016
    # steps of a slow motion (no spin relative to the orbital frame at beta = 1)
    assert r.max_jacobi_error < 1e-12


def test_long_run_at_an_unstable_point_departs_as_the_linear_flow_predicts(long_unstable):
    """Issue 15 (d), just past the Krein collision (alpha = 0.85 < 0.8541, beta = 1): the deviation
    follows the linear flow's exponential growth (Re lambda = 0.083) and departs (0.1 rad =
    100 x the tilt) within 50 orbits."""
    r = long_unstable
    assert (r.region, r.stable) == ("unstable", False)
    lin = Linear(UNSTABLE.family, UNSTABLE.alpha, UNSTABLE.beta)
    m = r.t <= r.t_departure if r.t_departure is not None else slice(None)
    pred = linear_deviation(lin, r.y0, r.t[m])
    dev = r.deviation[m]
    small = pred <= 3e-2
    ratio = dev[small] / pred[small]
    print(f"\n{UNSTABLE}: departs (0.1 rad) at {r.t_departure / (2 * math.pi):.3f} orbits, max deviation "
          f"{r.max_deviation:.3f} rad; measured / linear deviation while the linear one is <= 3e-2: "
          f"{ratio.min():.5f} .. {ratio.max():.5f} ({small.sum()} steps up to t = {r.t[m][small].max():.1f}); "
          f"max |J - J0| {r.max_jacobi_error:.1e}; {r.steps} steps, {r.seconds:.2f} s")
    # bound: decision threshold between hypotheses: bounded motion stays at a few x the tilt (3.0e-3
    # at the stable point above) against a departure to O(1): 0.1 rad
    assert r.t_departure is not None and r.max_deviation >= L.DEPARTURE
    # bound: model: the linear flow's e^{Re lambda t} e^{...} growth from 1e-3 reaches 0.1 rad in ~6
    # orbits here (measured 6.07, AVX2, noAVX2); 50 orbits is 8 times that, and a linear growth
    # (not exponential) from 1e-3 would not get there
    assert r.t_departure <= 2 * math.pi * 50
    # bound: model: the deviation is the linear one to O(deviation) relative (the quadratic terms
    # of the flow) plus the integrator's error: measured |ratio - 1| <= 3.8e-3 while the linear
    # deviation is <= 3e-2 (AVX2, noAVX2) x 5 -> 2e-2; the linear part (the kernel's Hessian) 1 %
    # wrong moves the ratio by up to 14 % (measured)
    assert np.all(np.abs(ratio - 1) <= 2e-2)
    # bound: measured 1.7e-12 (AVX2, noAVX2) x 20: DOP853 at rtol 1e-12 over the run (the departed
    # motion, which stays within 0.29 rad, included)
    assert r.max_jacobi_error < 3.4e-11


def test_long_runs_writes_the_figure_and_the_table(tmp_path):
    """long_runs(out_dir, orbits): the PNG and the CSV with one row per point, the verdicts' regions,
    the departure of the fast unstable point; a few orbits only (the real run is `make figures`)."""
    res = L.long_runs(tmp_path, orbits=3, log=None)
    import csv
    rows = list(csv.DictReader(open(tmp_path / "rp_long_runs.csv")))
    assert tuple(rows[0]) == L.CSV_COLUMNS
    assert [r["point"] for r in rows] == [p.name for p in L.POINTS]
    assert [r["region"] for r in rows] == [L.EXPECTED_REGIONS[p.name] for p in L.POINTS]
    assert (tmp_path / "rp_long_runs.png").stat().st_size > 10_000
    by = {r.point.name: r for r in res}
    assert by["U2"].stopped and by["U2"].t_departure is not None
    for name in ("E1", "E2", "G1", "G2"):
        # bound: model: 3 orbits of the bounded linear motion from a 1e-3 tilt stay below 5e-3
        # (the linear suprema are 1.2e-3 .. 3.9e-3, rp_long_runs.csv), far from the departure 0.1
        assert by[name].max_deviation < 5e-3 and by[name].t_departure is None
