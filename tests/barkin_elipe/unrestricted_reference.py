"""The unrestricted problem typed from the paper, for tests: Theta_n of Eq. (2) (n = 3..5) and
of W (n = 6), and u = U/(mu n^2 a^2) with its derivatives (Hamiltonian (4)).  Shares no code with
derive/ or runtime/ (an independent reference for the stationarity and Hessian checks)."""
import math

import numpy as np

# Theta_n(psi) = sum_m K[n][m] (C_{n,m} cos m psi - S_{n,m} sin m psi): Eq. (2) for n = 3..5
# (printed coefficients), and for n = 6 the W term with P_{6,k} = P_6^{6-2k}(0) =
# (-1)^k (12 - 2k)!/(2^6 k! (6 - k)!) = 10395, -945/2, 105/8, -5/16.
K = {3: {3: 15.0, 1: -1.5},
     4: {4: 105.0, 2: -7.5, 0: 3.0 / 8.0},
     5: {5: 945.0, 3: -52.5, 1: 15.0 / 8.0},
     6: {6: 10395.0, 4: -472.5, 2: 105.0 / 8.0, 0: -5.0 / 16.0}}


def theta_direct(n, psi, C, S):
    """Theta_n(psi) of the table K (Eq. (2), typed here)."""
    return sum(kk * (C.get((n, m), 0.0) * math.cos(m * psi) - S.get((n, m), 0.0) * math.sin(m * psi))
               for m, kk in K[n].items())


def u_direct(r, psi, eps, C, S):
    """u = U/(mu n^2 a^2) = sum_n eps^n r^-(n+1) Theta_n (Theta_0 = 1, G m0 m = mu n^2 a^3) and
    its derivatives (u, u_r, u_psi, u_rr, u_rpsi, u_psipsi)."""
    out = np.array([1 / r, -1 / r**2, 0.0, 2 / r**3, 0.0, 0.0])
    for n, terms in K.items():
        th = dth = d2th = 0.0
        for m, kk in terms.items():
            c, s = C.get((n, m), 0.0), S.get((n, m), 0.0)
            cm, sm = math.cos(m * psi), math.sin(m * psi)
            th += kk * (c * cm - s * sm)
            dth += kk * m * (-c * sm - s * cm)
            d2th += kk * m * m * (-c * cm + s * sm)
        e = eps**n
        out += e * np.array([th * r**-(n + 1), -(n + 1) * th * r**-(n + 2), dth * r**-(n + 1),
                             (n + 1) * (n + 2) * th * r**-(n + 3), -(n + 1) * dth * r**-(n + 2),
                             d2th * r**-(n + 1)])
    return out


def exact_equilibrium(eps, beta, C, S, r, psi):
    """Stationary point of the Hamiltonian (4) with P_omega = mu n a^2, nondimensional
    (p = P_psi/(I n), r = rho/a, beta eps^2 = I/(mu a^2)):
      dH/dP_psi = 0  <=>  p (r^2 + beta eps^2) = 1               (f of (15) times r^2)
      dH/drho   = 0  <=>  (1 - beta eps^2 p)^2 / r^3 + u_r = 0  <=>  p^2 r + u_r = 0
      dH/dpsi   = 0  <=>  u_psi = 0                              (scaled by eps^-3 below)
    solved by Newton in (r, psi) from the given start.  Returns (r, psi, p)."""
    x = np.array([r, psi], dtype=float)
    for _ in range(50):
        r, psi = x
        p = 1.0 / (r * r + beta * eps * eps)
        u, ur, ups, urr, urp, upp = u_direct(r, psi, eps, C, S)
        F = np.array([p * p * r + ur, ups / eps**3])
        J = np.array([[p * p - 4 * r * r * p**3 + urr, urp], [urp / eps**3, upp / eps**3]])
        dx = np.linalg.solve(J, F)
        x = x - dx
        if np.max(np.abs(dx)) < 1e-16:
            break
    r, psi = x
    return r, psi, 1.0 / (r * r + beta * eps * eps)
