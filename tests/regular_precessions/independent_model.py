"""An independent 50-digit model of the regular precessions: chart, Hamiltonian, equilibrium and
Taylor coefficients written from scratch in mpmath, sharing nothing with what it checks.

Nothing here is imported from derive/ or runtime/regular_precessions; the conventions followed
(read, not reused) are those of derive/regular_precessions/symbols.py: orbital frame (e_r, e_t,
e_n) turning at omega0 e_n, time unit 1/omega0, inertia unit A, body I = diag(1, 1, alpha),
alpha = C/A, the symmetry axis s = body z-axis, beta = r0/omega0 = w.s (absolute spin along s),
body components of a vector v = R v (R's rows are the body axes in orbital components).

Chart: tilted Cardan angles (not the 3-1-3 Euler charts "r", "t", "n" of model.py)
-----------------------------------------------------------------------------------
    R(psi, theta, phi) = R3(phi) R2(theta) R1(psi) Q
with the frame rotations R1, R2, R3 about the 1-, 2-, 3-axes (Rk(a) v: the components of v in a
frame turned by a about axis k) and a fixed rotation Q (orbital -> reference frame) whose rows
are the reference axes in orbital components:
    u1 = (1, 1, 0)/sqrt 2,  u2 = (-1, 1, sqrt 2)/2,  u3 = u1 x u2 = (1/2, -1/2, 1/sqrt 2).
The body axis s = third row of R = (sin theta, -cos theta sin psi, cos theta cos psi) in the
reference frame; the chart is singular where cos theta = 0, i.e. s = +-u1.  Every member of the
three families is >= 45 deg from +-u1 (cylindrical s = e_n: 90 deg; conical s in the (e_t, e_n)
plane and hyperboloidal s in the (e_r, e_n) plane: |u1.s| <= 1/sqrt 2), so one chart serves all
three, and none of its coordinate lines is aligned with a family's axis.  phi is the last
rotation, about the body symmetry axis: cyclic for A = B.

Hamiltonian: a numerical Legendre transform (no closed form)
-------------------------------------------------------------
For (q, p) = ((psi, theta, phi), (p_psi, p_theta, p_phi)):
  * relative angular velocity, body components: [w_rel]x = -R' R^T, so w_rel = W q' with the
    k-th column of W the axial vector of -(dR/dq_k) R^T (dR/dq_k from the derivatives of the
    elementary rotations, exact: ``kinematics_matrices``).  Evaluated fast (``kinematics``) by
    composing the rate axes vee(-(dRk/da) Rk^T) of the elementary rotations (computed from the
    matrices) with the rotations that follow them; ``self_check`` verifies the skew-symmetry of
    (dR/dq_k) R^T and that the fast W equals the general formula;
  * absolute angular velocity w = W q' + c, c = R e_n (omega0 = 1);
  * L = w^T I w / 2 - V, V = (3/2) gamma^T I gamma, gamma = R e_r (gravity gradient, circular
    orbit, mu/R^3 = omega0^2);
  * p = dL/dq' = W^T I (W q' + c): the linear system (W^T I W) q' = p - W^T I c is solved for q'
    (the adjugate over the determinant), and H = p.q' - L.
``self_check`` verifies at a seeded point that H = T - K.e_n + V (K = I w, K.e_n = K.c), that
p_phi = alpha (w.s), and that H does not depend on phi.  The reduced Hamiltonian of the 2-degree-
of-freedom problem is H at phi = PHI0 (any value: cyclic) with p_phi = alpha beta, in the
canonical pairs (q1, p1, q2, p2) = (psi, p_psi, theta, p_theta).

Equilibrium (mpmath.findroot, 50 digits)
----------------------------------------
grad H = 0 is solved by Newton's method (mpmath.findroot, mdnewton) at mp.dps = 50, with the
gradient and the Jacobian (the Hessian) by central differences evaluated at DIFF_DPS = 100
digits (step 1e-30 for the gradient: truncation h^2 |H'''| ~ 1e-60, rounding 1e-100/h = 1e-70;
step 1e-25 for the Hessian, recomputed until the iterate moves by less than FREEZE = 1e-9, then
kept: chord steps with a Jacobian that accurate gain ~9 digits each); findroot stops when
|grad H| < 1e-45 max(1, |z|).  The start is the family's known axis (cylindrical s = +e_n;
conical s perpendicular to e_r with s.e_n = cos theta0 = alpha beta; hyperboloidal s
perpendicular to e_t with cos theta0 = alpha beta/(4 - 3 alpha)) turned into chart angles, the
angles then perturbed by START_OFFSET = 3e-3 rad and the momenta taken at the perturbed angles for
psi' = theta' = 0 (so that findroot has to find the point, not only confirm it).  Returned with
the converged axis and |grad H| there (the tests compare the axis with the family's).

Taylor coefficients (central differences, error model)
------------------------------------------------------
c_e = d^e H(z0) / e!, e = (a1, b1, a2, b2), 1 <= |e| <= 4, from the tensor product of central
differences of step h = STEP = 1e-18 in each variable,
    d^e H ~ (2h)^-|e| sum_j prod_i (-1)^j_i binom(e_i, j_i) H(z0 + h (e - 2 j)),
evaluated at DIFF_DPS = 100 digits around the 50-digit z0 (the expansion point is z0 as stored:
its own error, <= 1e-45, moves the coefficients by ~1e-45 |H^(5)|).  Error model per coefficient:
  truncation  sum_i (e_i h^2 / 6) |d^(e + 2 u_i) H| <= 4 h^2 / 6 x max|d^6 H| ~ 1e-36 x max|d^6 H|,
  rounding    2^|e| 10^-DIFF_DPS max|H| / (2h)^|e| <= 16e-100 / 1.6e-71 x max|H| = 1e-28 max|H|,
both far below 1e-20 for the O(1..10^2) derivatives of this problem (alpha <= 2, |beta| <= 3).
``coefficients(..., check=True)`` verifies the model by comparing with a second step 2h (the
difference is 3 x the truncation term at h plus the rounding at h and 2h) and returns that
difference; the tests assert it is below 1e-26 (measured 1e-30 .. 6e-30).  Degree 1 (the
gradient) is returned for the check of the equilibrium; ``degree`` = 2 computes only what the
linear invariants need (33 of the 245 stencil points; the values are cached per point and
step, so a later degree 4 reuses them).  H is
exactly quadratic in (p_psi, p_theta) (the Legendre transform of a Lagrangian quadratic in q'),
so the exponents with b1 + b2 > 2 are exactly zero and are not computed (their stencils are
evaluated once at a check point by ``self_check``, where they are at the rounding level).

Output: ``taylor(family, alpha, beta)`` -> {(a1, b1, a2, b2): mpf} of degrees 2..4 (the format of
runtime.regular_precessions.verdict.taylor: canonical pairs (q1, p1, q2, p2), zeros dropped);
``linear_invariants`` -> b, c of lambda^4 + b lambda^2 + c, omega1 >= omega2 and their Krein
signs, at 50 digits, from the Hessian of those coefficients.
"""
from __future__ import annotations

import functools
import itertools
import math

import mpmath
from mpmath import mpf

FAMILIES = ("cylindrical", "conical", "hyperboloidal")
DPS = 50
DIFF_DPS = 100
STEP = "1e-18"
STEP_GRAD = "1e-30"
STEP_HESS = "1e-25"
START_OFFSET = "3e-3"
FREEZE = "1e-9"
PHI0 = "0.7"


# --------------------------------------------------------------------------- rotations

def _rot(k, a):
    """(Rk(a), dRk/da) as nested lists: the frame rotation about axis k (1, 2, 3)."""
    c, s = mpmath.cos(a), mpmath.sin(a)
    z, o = mpf(0), mpf(1)
    if k == 1:
        return ([[o, z, z], [z, c, s], [z, -s, c]], [[z, z, z], [z, -s, c], [z, -c, -s]])
    if k == 2:
        return ([[c, z, -s], [z, o, z], [s, z, c]], [[-s, z, -c], [z, z, z], [c, z, -s]])
    return ([[c, s, z], [-s, c, z], [z, z, o]], [[-s, c, z], [-c, -s, z], [z, z, z]])


def _mul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def _T(A):
    return [[A[j][i] for j in range(3)] for i in range(3)]


_PER_PRECISION = {}


def _constant(name, make):
    """``make()`` once per working precision (the tilt Q and the rate axes)."""
    key = (name, mpmath.mp.prec)
    if key not in _PER_PRECISION:
        _PER_PRECISION[key] = make()
    return _PER_PRECISION[key]


def _Q():
    """The fixed tilt (module docstring): rows u1, u2, u3 in orbital components."""
    def make():
        r2 = mpmath.sqrt(2)
        return [[1 / r2, 1 / r2, mpf(0)], [mpf(-1) / 2, mpf(1) / 2, r2 / 2], [mpf(1) / 2, mpf(-1) / 2, 1 / r2]]
    return _constant("Q", make)


def attitude(q):
    """(R, [dR/dpsi, dR/dtheta, dR/dphi]) at q = (psi, theta, phi)."""
    psi, theta, phi = q
    (R1, D1), (R2, D2), (R3, D3) = _rot(1, psi), _rot(2, theta), _rot(3, phi)
    Q = _Q()
    R21Q = _mul(R2, _mul(R1, Q))
    R = _mul(R3, R21Q)
    dpsi = _mul(R3, _mul(R2, _mul(D1, Q)))
    dtheta = _mul(R3, _mul(D2, _mul(R1, Q)))
    dphi = _mul(D3, R21Q)
    return R, [dpsi, dtheta, dphi]


def _vee(M):
    return [M[2][1], M[0][2], M[1][0]]


def kinematics_matrices(q):
    """(R, W) by the general formula: w_rel = W q' (body components), the k-th column of W the
    axial vector of -(dR/dq_k) R^T (full 3 x 3 products; the reference for ``kinematics``)."""
    R, dR = attitude(q)
    RT = _T(R)
    cols = [_vee([[-x for x in row] for row in _mul(d, RT)]) for d in dR]
    return R, [[cols[j][i] for j in range(3)] for i in range(3)]


def _rotv(k, cs, v):
    """Rk(a) v for (cos a, sin a) = cs, without forming the matrix."""
    c, s = cs
    if k == 1:
        return [v[0], c * v[1] + s * v[2], -s * v[1] + c * v[2]]
    if k == 2:
        return [c * v[0] - s * v[2], v[1], s * v[0] + c * v[2]]
    return [c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2]]


def rate_axis(k, angle="0.37"):
    """vee(-(dRk/da) Rk(a)^T): the body-frame axis of the rate a' of one elementary rotation, computed
    from the matrices at a seeded angle (``self_check``: the same at any angle)."""
    def make():
        R, D = _rot(k, mpf(angle))
        return _vee([[-x for x in row] for row in _mul(D, _T(R))])
    return _constant(("E", k, angle), make)


def kinematics(q):
    """(c, gamma, W) at q: c = R e_n, gamma = R e_r and W (w_rel = W q') by composing the
    elementary rotations' rate axes (the rate of R1(psi) is carried to the body by R3 R2, that of
    R2(theta) by R3; R = R3 R2 R1 Q), with rotations applied to vectors (fast path; checked
    against ``kinematics_matrices`` by ``self_check``)."""
    psi, theta, phi = q
    c1, c2, c3 = mpmath.cos_sin(psi), mpmath.cos_sin(theta), mpmath.cos_sin(phi)
    Q = _Q()
    E = [rate_axis(k) for k in (1, 2, 3)]

    def R(v):
        return _rotv(3, c3, _rotv(2, c2, _rotv(1, c1, v)))
    c = R([Q[i][2] for i in range(3)])
    gamma = R([Q[i][0] for i in range(3)])
    cols = [_rotv(3, c3, _rotv(2, c2, E[0])), _rotv(3, c3, E[1]), E[2]]
    return c, gamma, [[cols[j][i] for j in range(3)] for i in range(3)]


def fdot(x, y):
    """x.y (plain sums: faster than mpmath.fdot for 3-vectors)."""
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]


def _solve3(M, r):
    """M x = r for a 3 x 3 matrix (the adjugate over the determinant: Cramer's rule)."""
    adj = [[M[(j + 1) % 3][(i + 1) % 3] * M[(j + 2) % 3][(i + 2) % 3]
            - M[(j + 1) % 3][(i + 2) % 3] * M[(j + 2) % 3][(i + 1) % 3] for j in range(3)] for i in range(3)]
    det = fdot(M[0], [adj[0][0], adj[1][0], adj[2][0]])
    return [fdot(adj[i], r) / det for i in range(3)]


# --------------------------------------------------------------------------- Hamiltonian

def state(alpha, q, p):
    """Everything at (q, p): dict with c, gamma, W, the rates q', w, T, V, H (= p.q' - L), K.e_n."""
    alpha = mpf(alpha)
    I = [mpf(1), mpf(1), alpha]
    c, gamma, W = kinematics(q)                      # R e_n, R e_r: body components of e_n, e_r
    cols = [[W[k][j] for k in range(3)] for j in range(3)]
    Icols = [[I[k] * col[k] for k in range(3)] for col in cols]
    M = [[fdot(Icols[i], cols[j]) for j in range(3)] for i in range(3)]      # W^T I W
    a = [fdot(Icols[i], c) for i in range(3)]                                 # W^T I c
    qdot = _solve3(M, [p[i] - a[i] for i in range(3)])
    w = [fdot(W[i], qdot) + c[i] for i in range(3)]
    Iw = [I[i] * w[i] for i in range(3)]
    T = fdot(Iw, w) / 2
    V = mpf(3) / 2 * fdot([I[i] * gamma[i] for i in range(3)], gamma)
    H = fdot(p, qdot) - (T - V)
    return {"c": c, "gamma": gamma, "W": W, "qdot": qdot, "w": w, "T": T, "V": V, "H": H, "Ken": fdot(Iw, c)}


def reduced_h(alpha, beta):
    """H(z), z = (psi, p_psi, theta, p_theta), at phi = PHI0 and p_phi = alpha beta."""
    alpha, beta = mpf(alpha), mpf(beta)

    def h(z):
        return state(alpha, (z[0], z[2], mpf(PHI0)), (z[1], z[3], alpha * beta))["H"]
    return h


# --------------------------------------------------------------------------- families

def axis(family, alpha, beta):
    """The family's symmetry axis s (orbital components (e_r, e_t, e_n)) from its known relation
    (at the working precision, DPS digits or more)."""
    with mpmath.workprec(max(mpmath.mp.prec, _DPS_PREC)):
        return _axis(family, mpf(alpha), mpf(beta))


_DPS_PREC = mpmath.libmp.dps_to_prec(DPS)


def _axis(family, alpha, beta):
    if family == "cylindrical":
        return [mpf(0), mpf(0), mpf(1)]
    c0 = alpha * beta if family == "conical" else alpha * beta / (4 - 3 * alpha)
    if not abs(c0) < 1:
        raise ValueError(f"the {family} precession does not exist at alpha = {alpha}, beta = {beta}")
    s0 = mpmath.sqrt(1 - c0 * c0)
    return [mpf(0), s0, c0] if family == "conical" else [s0, mpf(0), c0]


def chart_angles(s):
    """(psi, theta) of the axis s (orbital components): s in the reference frame is
    (sin theta, -cos theta sin psi, cos theta cos psi)."""
    Q = _Q()
    sr = [sum(Q[i][j] * s[j] for j in range(3)) for i in range(3)]
    return mpmath.atan2(-sr[1], sr[2]), mpmath.asin(sr[0])


def axis_of(psi, theta):
    """s in orbital components at chart angles (psi, theta) (the third row of R)."""
    R, _ = attitude((psi, theta, mpf(PHI0)))
    return [R[2][j] for j in range(3)]


def _momenta_at_rest(alpha, beta, psi, theta):
    """(p_psi, p_theta) at (psi, theta) with psi' = theta' = 0 on p_phi = alpha beta."""
    alpha, beta = mpf(alpha), mpf(beta)
    I = [mpf(1), mpf(1), alpha]
    c, _, W = kinematics((psi, theta, mpf(PHI0)))
    # w = W (0, 0, phi') + c; p_phi = (W^T I w)_3 = alpha beta fixes phi'
    Iw = lambda ph: [I[i] * (W[i][2] * ph + c[i]) for i in range(3)]
    col = [W[i][2] for i in range(3)]
    p3_0 = sum(col[i] * Iw(0)[i] for i in range(3))
    slope = sum(col[i] * I[i] * col[i] for i in range(3))
    ph = (alpha * beta - p3_0) / slope
    v = Iw(ph)
    return [sum(W[i][j] * v[i] for i in range(3)) for j in range(2)]


def _grad(h, z, step):
    out = []
    for k in range(4):
        e = [mpf(0)] * 4
        e[k] = step
        out.append((h([z[i] + e[i] for i in range(4)]) - h([z[i] - e[i] for i in range(4)])) / (2 * step))
    return out


def _hess(h, z, step):
    f0 = h(z)
    def at(d):
        return h([z[i] + d[i] for i in range(4)])
    out = [[None] * 4 for _ in range(4)]
    for i in range(4):
        for j in range(i, 4):
            if i == j:
                d = [mpf(0)] * 4
                d[i] = step
                v = (at(d) - 2 * f0 + at([-x for x in d])) / step ** 2
            else:
                vals = []
                for si, sj in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
                    d = [mpf(0)] * 4
                    d[i], d[j] = si * step, sj * step
                    vals.append(si * sj * at(d))
                v = sum(vals) / (4 * step ** 2)
            out[i][j] = out[j][i] = v
    return out


@functools.lru_cache(maxsize=None)
def equilibrium(family, alpha, beta):
    """(z0, s, |grad H(z0)|): the equilibrium in the chart (50 digits), its axis, the residual."""
    with mpmath.workdps(DPS):
        h = reduced_h(alpha, beta)
        psi, theta = chart_angles(axis(family, alpha, beta))
        off = mpf(START_OFFSET)
        psi, theta = psi + off, theta - off
        pp, pt = _momenta_at_rest(alpha, beta, psi, theta)
        z_start = (psi, pp, theta, pt)

        def f(*z):
            with mpmath.workdps(DIFF_DPS):
                g = _grad(h, [mpf(x) for x in z], mpf(STEP_GRAD))
            return [+x for x in g]

        frozen = {}

        def J(*z):
            # the Hessian, recomputed until the iterate moves by less than FREEZE, then kept (a
            # chord step with a Jacobian that accurate gains >= 9 digits)
            if "z" in frozen and max(abs(x - y) for x, y in zip(z, frozen["z"])) < mpf(FREEZE):
                return frozen["J"]
            with mpmath.workdps(DIFF_DPS):
                H2 = _hess(h, [mpf(x) for x in z], mpf(STEP_HESS))
            frozen.update(z=z, J=mpmath.matrix([[+x for x in row] for row in H2]))
            return frozen["J"]
        # findroot stops when |grad H| < tol max(1, |z|) (its error is the norm of f), tol = 1e-45,
        # a few units above the 50-digit rounding level of grad H (measured 1e-52 .. 1e-46)
        z0 = mpmath.findroot(f, z_start, J=J, tol=mpf(10) ** (5 - DPS), maxsteps=30)
        z0 = tuple(+z0[i] for i in range(4))
        res = max(abs(x) for x in f(*z0))
        s = axis_of(z0[0], z0[2])
    return z0, tuple(s), res


# --------------------------------------------------------------------------- Taylor coefficients

def exponents(degree, max_momentum=2):
    """(a1, b1, a2, b2) of total degree ``degree`` with b1 + b2 <= max_momentum."""
    return [e for e in itertools.product(range(degree + 1), repeat=4)
            if sum(e) == degree and e[1] + e[3] <= max_momentum]


def _stencil_coefficients(h, z0, step, keys, cache=None):
    """{e: d^e h(z0)/e!} by the tensor-product central differences of the module docstring;
    ``cache``: {k: h(z0 + step k)}, shared by the calls at one point and step."""
    cache = {} if cache is None else cache

    def value(k):
        if k not in cache:
            cache[k] = h([z0[i] + step * k[i] for i in range(4)])
        return cache[k]
    out = {}
    for e in keys:
        acc = mpf(0)
        for j in itertools.product(*(range(n + 1) for n in e)):
            w = 1
            for n, ji in zip(e, j):
                w *= (-1) ** ji * math.comb(n, ji)
            acc += w * value(tuple(n - 2 * ji for n, ji in zip(e, j)))
        fac = math.prod(math.factorial(n) for n in e)
        out[e] = acc / ((2 * step) ** sum(e) * fac)
    return out, len(cache)


@functools.lru_cache(maxsize=None)
def _values(family, alpha, beta, step):
    """The stencil's values of H at one equilibrium and step (filled by ``_coefficients``)."""
    return {}


def _coefficients(family, alpha, beta, step, degree):
    z0, _, _ = equilibrium(family, alpha, beta)
    keys = [e for d in range(1, degree + 1) for e in exponents(d)]
    with mpmath.workdps(DIFF_DPS):
        out, _ = _stencil_coefficients(reduced_h(alpha, beta), [mpf(x) for x in z0], mpf(step), keys,
                                       _values(family, alpha, beta, step))
    with mpmath.workdps(DPS):
        return {e: +v for e, v in out.items()}


def coefficients(family, alpha, beta, check=False, degree=4):
    """{e: c_e} of degrees 1..``degree`` (b1 + b2 <= 2) at the equilibrium, as 50-digit mpf; with
    ``check``, also the largest difference against the step 2h (the truncation estimate)."""
    out = _coefficients(family, alpha, beta, STEP, degree)
    if not check:
        return out
    with mpmath.workdps(DIFF_DPS):
        out2 = _coefficients(family, alpha, beta, str(2 * mpf(STEP)), degree)
    with mpmath.workdps(DPS):
        return out, +max(abs(out[e] - out2[e]) for e in out)


def taylor(family, alpha, beta, degree=4):
    """{(a1, b1, a2, b2): mpf} of degrees 2..``degree`` (the format of runtime's verdict.taylor;
    exact zeros, the momentum degrees > 2, dropped)."""
    return {e: v for e, v in coefficients(family, alpha, beta, degree=degree).items() if sum(e) >= 2}


def taylor_float(family, alpha, beta, degree=4):
    """The same rounded to double (the input of runtime.normal_form)."""
    return {e: float(v) for e, v in taylor(family, alpha, beta, degree).items()}


# --------------------------------------------------------------------------- linear invariants

def hessian(tay):
    """P = Hessian at the equilibrium in (q1, p1, q2, p2) from the degree-2 coefficients."""
    P = [[mpf(0)] * 4 for _ in range(4)]
    for e, v in tay.items():
        if sum(e) != 2:
            continue
        idx = [i for i in range(4) for _ in range(e[i])]
        if idx[0] == idx[1]:
            P[idx[0]][idx[0]] = 2 * v
        else:
            P[idx[0]][idx[1]] = P[idx[1]][idx[0]] = v
    return P


def linear_invariants(tay):
    """At 50 digits, from the Hessian P: b = -tr((J P)^2)/2, c = det P (lambda^4 + b lambda^2 + c,
    the characteristic polynomial of the Hamiltonian matrix J P), definite (+1, -1 or 0: the
    signs of the eigenvalues of P), and where the linear part is elliptic (b > 0, c > 0,
    b^2 > 4c) omega1 >= omega2 (omega^2 = (b +- sqrt(b^2 - 4c))/2) with their Krein signs: the sign
    of H2 = z^T P z/2 on the mode's invariant plane, sampled at u_k = ((J P)^2 + omega_j^2) x
    (j != k, x a fixed generic vector; (J P)^2 = -omega_k^2 on mode k's plane, so the factor kills
    mode j and keeps mode k)."""
    with mpmath.workdps(DPS):
        P = mpmath.matrix(hessian(tay))
        J = mpmath.matrix([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1], [0, 0, -1, 0]])
        A = J * P
        A2 = A * A
        b = -sum(A2[i, i] for i in range(4)) / 2
        c = mpmath.det(P)
        ev = mpmath.eigsy(P)[0]
        definite = 1 if all(x > 0 for x in ev) else -1 if all(x < 0 for x in ev) else 0
        out = {"b": b, "c": c, "definite": definite, "omega": None, "signs": None}
        disc = b * b - 4 * c
        if b > 0 and c > 0 and disc > 0:
            w1, w2 = mpmath.sqrt((b + mpmath.sqrt(disc)) / 2), mpmath.sqrt((b - mpmath.sqrt(disc)) / 2)
            x = mpmath.matrix([mpf(1), mpf("0.37"), mpf("-0.71"), mpf("0.23")])
            signs = []
            for wj in (w2, w1):                      # mode 1 (omega1): kill mode 2, and vice versa
                u = (A2 + wj ** 2 * mpmath.eye(4)) * x
                q = (u.T * P * u)[0]
                signs.append(1 if q > 0 else -1)
            out.update(omega=(w1, w2), signs=tuple(signs))
    return out


# --------------------------------------------------------------------------- self check

def self_check(alpha="1.3", beta="0.7"):
    """The identities of the module docstring at a seeded point (50 digits): the skew-symmetry of
    (dR/dq_k) R^T, R orthogonal with det 1, H = T - K.e_n + V, p_phi = alpha (w.s), H independent
    of phi, and the stencils of momentum degree 3, 4 (exactly zero) at the rounding level.
    Returns {name: residual}."""
    out = {}
    with mpmath.workdps(DPS):
        alpha, beta = mpf(alpha), mpf(beta)
        q = (mpf("0.31"), mpf("-0.52"), mpf("1.13"))
        p = (mpf("0.4"), mpf("-0.25"), alpha * beta)
        R, dR = attitude(q)
        RRT = _mul(R, _T(R))
        out["orthogonal"] = max(abs(RRT[i][j] - (i == j)) for i in range(3) for j in range(3))
        out["det"] = abs(mpmath.det(mpmath.matrix(R)) - 1)
        out["skew"] = max(abs(M[i][j] + M[j][i]) for M in (_mul(d, _T(R)) for d in dR)
                          for i in range(3) for j in range(3))
        st = state(alpha, q, p)
        out["H = T - K.e_n + V"] = abs(st["H"] - (st["T"] - st["Ken"] + st["V"]))
        s = [R[2][j] for j in range(3)]
        # w.s: s is the body z-axis, w in body components: w.s = w_3
        out["p_phi = alpha w.s"] = abs(p[2] - alpha * st["w"][2])
        st2 = state(alpha, (q[0], q[1], q[2] + 1), p)
        out["phi cyclic"] = abs(st2["H"] - st["H"])
        out["axis unit"] = abs(sum(x * x for x in s) - 1)
        _, W_ref = kinematics_matrices(q)
        c, gamma, W = kinematics(q)
        out["W fast = W general"] = max(abs(W[i][j] - W_ref[i][j]) for i in range(3) for j in range(3))
        out["c, gamma = R e_n, R e_r"] = max(max(abs(c[i] - R[i][2]), abs(gamma[i] - R[i][0])) for i in range(3))
        out["rate axes constant"] = max(abs(x - y) for k in (1, 2, 3)
                                        for x, y in zip(rate_axis(k), rate_axis(k, "-2.1")))
    with mpmath.workdps(DIFF_DPS):
        h = reduced_h(alpha, beta)
        z = [mpf("0.2"), mpf("0.1"), mpf("-0.3"), mpf("0.05")]
        keys = [e for d in (3, 4) for e in exponents(d, 4) if e[1] + e[3] > 2]
        co, _ = _stencil_coefficients(h, z, mpf(STEP), keys)
        out["momentum degree > 2"] = max(abs(v) for v in co.values())
    with mpmath.workdps(DPS):
        return {k: +v for k, v in out.items()}
