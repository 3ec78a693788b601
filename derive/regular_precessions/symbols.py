"""Symbols and conventions of the regular-precession problem (one place for them).

Orbital frame (rotating with the circular orbit): e_r radial (outward), e_t along-track, e_n
orbit normal, e_n the direction of the orbital angular velocity; it turns about e_n at the
orbital rate omega0 relative to inertial space.  Time unit 1/omega0, inertia unit A, energy
unit A omega0^2 (every quantity below is nondimensional).

Body: principal moments A = B (equatorial), C (about the symmetry axis s = body z-axis);
alpha = C/A > 0 (alpha <= 2 for a rigid body: C <= A + B).  Attitude matrix R: body
components of a vector v are R v (R's rows are the body axes in orbital components).
omega: absolute angular velocity, body components; r0 = omega . s (the spin component about
the symmetry axis, conserved for A = B); beta = r0/omega0, signed along s.  The relative
(orbital-frame) angular velocity is omega - omega0 R e_n.

Gravity gradient to second order (MacCullagh), circular orbit, mu/R^3 = omega0^2:
V = (3/2) omega0^2 gamma^T I gamma, gamma = R e_r; for A = B: V = (3/2)(1 + (alpha - 1)(s.e_r)^2).

Charts (canonical coordinates regular at a family's equilibrium): 3-1-3 Euler angles
(psi, theta, phi) about a reference axis e_ref of the orbital frame, R = R3(phi) R1(theta)
R3(psi) P_ref, frame rotations R1, R3, P_ref the permutation that makes e_ref the chart's third
axis: "r" (e_ref = e_r: chart axes (e_t, e_n, e_r)), "t" (e_ref = e_t: axes (e_n, e_r, e_t)), "n"
(e_ref = e_n: axes (e_r, e_t, e_n)).  A chart is singular where s = +-e_ref (theta = 0, pi).
The cylindrical precession (s = e_n) is regular in charts "r" and "t"; "n" is singular there.
Canonical pairs (q1, p1, q2, p2) = (psi, p_psi, theta, p_theta); phi is cyclic, p_phi = alpha beta.
"""
import sympy as sp

alpha = sp.Symbol("alpha", positive=True)          # C / A
beta = sp.Symbol("beta", real=True)                # r0 / omega0, signed along s
#: the precession angle between s and e_n (conical, hyperboloidal): its cosine and sine
c0, s0 = sp.symbols("c0 s0", real=True)
theta0 = sp.Symbol("theta0", real=True)

psi, theta, phi = sp.symbols("psi theta phi", real=True)
p_psi, p_theta, p_phi = sp.symbols("p_psi p_theta p_phi", real=True)
#: the canonical coordinates of the reduced problem, in the order of runtime.normal_form
#: (q1, p1, q2, p2) = (psi, p_psi, theta, p_theta)
Q1, P1, Q2, P2 = psi, p_psi, theta, p_theta
CANONICAL = (Q1, P1, Q2, P2)

CHARTS = ("r", "t", "n")
