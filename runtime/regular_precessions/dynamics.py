"""The unreduced attitude equations of a rigid satellite on a circular orbit (nondimensional:
time 1/omega0, inertia A), with no chart: for checks of the reduced analysis.

State y = (w, gamma, eta) in body components: w the absolute angular velocity, gamma = e_r
(radial), eta = e_n (orbit normal).  e_n is fixed in inertial space, e_r turns about it at the
orbital rate 1; a vector v fixed in inertial space has body components with v' = v x w, so

    I w'    = (I w) x w + 3 gamma x (I gamma)         (Euler, gravity-gradient torque)
    gamma'  = gamma x w + eta x gamma                 (e_r' = e_n x e_r in inertial space)
    eta'    = eta x w

with I = diag(1, 1, alpha).  |gamma| = |eta| = 1, gamma.eta = 0 and the Jacobi integral
w.I w/2 - (I w).eta + (3/2) gamma.I gamma are conserved (checked in tests).  The symmetry axis
s = body z = e3; its orbital components are (gamma_3, tau_3, eta_3) with tau = eta x gamma (e_t).
"""
from __future__ import annotations

import math

import numpy as np


def rhs(t, y, alpha):
    w, g, e = y[0:3], y[3:6], y[6:9]
    I = np.array([1.0, 1.0, alpha])
    Iw, Ig = I * w, I * g
    dw = (np.cross(Iw, w) + 3.0 * np.cross(g, Ig)) / I
    dg = np.cross(g, w) + np.cross(e, g)
    de = np.cross(e, w)
    return np.concatenate([dw, dg, de])


def jacobi(y, alpha):
    w, g, e = y[0:3], y[3:6], y[6:9]
    I = np.array([1.0, 1.0, alpha])
    return 0.5 * w @ (I * w) - (I * w) @ e + 1.5 * g @ (I * g)


def axis_orbital(y):
    """The symmetry axis s in orbital components (e_r, e_t, e_n)."""
    g, e = y[3:6], y[6:9]
    tau = np.cross(e, g)
    return np.array([g[2], tau[2], e[2]])


def precession_state(family, alpha, beta, deviation=None):
    """The state of the family's regular precession at (alpha, beta) (axis s and spin), optionally
    displaced: ``deviation`` = (d_axis (2 angles [rad]), d_w (3, body)).  The body is oriented
    with its z-axis along s and its x-axis in the plane of s and e_n (phi = 0); the absolute
    angular velocity is (beta - s.e_n) s + e_n (spin about s relative to the orbital frame, plus
    the frame's rotation), so that r0 = w.s = beta."""
    from .verdict import cos_theta0, exists
    if not exists(family, alpha, beta):
        raise ValueError(f"the {family} precession does not exist at alpha = {alpha}, beta = {beta}")
    c0 = float(cos_theta0(family, alpha, beta))
    s0 = math.sqrt(max(0.0, 1.0 - c0 * c0))
    s = {"cylindrical": np.array([0.0, 0.0, 1.0]), "conical": np.array([0.0, s0, c0]),
         "hyperboloidal": np.array([s0, 0.0, c0])}[family]
    if deviation is not None:
        (da, db), dw = deviation
        # tilt s by two small angles about two axes perpendicular to it
        u = np.cross(s, [0.0, 0.0, 1.0]) if abs(s[2]) < 0.9 else np.cross(s, [1.0, 0.0, 0.0])
        u /= np.linalg.norm(u)
        v = np.cross(s, u)
        s = s * math.cos(math.hypot(da, db)) + (da * u + db * v) * (math.sin(math.hypot(da, db)) / max(math.hypot(da, db), 1e-300))
    else:
        dw = np.zeros(3)
    # body axes in orbital components: z = s, x in the plane of s and a reference direction
    ref = np.array([0.0, 0.0, 1.0]) if abs(s[2]) < 0.999 else np.array([1.0, 0.0, 0.0])
    x = ref - (ref @ s) * s
    x /= np.linalg.norm(x)
    yb = np.cross(s, x)
    R = np.vstack([x, yb, s])                  # rows: body axes; body comps = R orbital comps
    e_r, e_n = np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])
    w_orb = (beta - s @ e_n) * s + e_n
    w = R @ w_orb + np.asarray(dw, dtype=float)
    return np.concatenate([w, R @ e_r, R @ e_n])


def integrate(y0, alpha, t_end, n_out=2001, rtol=1e-11, atol=1e-13):
    """solve_ivp (DOP853) of ``rhs`` from y0: (t, Y) with Y of shape (n_out, 9)."""
    from scipy.integrate import solve_ivp
    t = np.linspace(0.0, t_end, n_out)
    sol = solve_ivp(rhs, (0.0, t_end), y0, args=(alpha,), method="DOP853", rtol=rtol, atol=atol, t_eval=t)
    if not sol.success:
        raise RuntimeError(sol.message)
    return sol.t, sol.y.T


def axis_drift(family, alpha, beta):
    """d s / dt in orbital components at the family's state (zero at a regular precession): the
    rate of the axis relative to the orbital frame, from the unreduced equations."""
    y = precession_state(family, alpha, beta)
    h = 1e-6
    return (axis_orbital(y + h * rhs(0.0, y, alpha)) - axis_orbital(y - h * rhs(0.0, y, alpha))) / (2 * h)
