"""Force function of Barkin & Elipe, Section 2: Eq. (1) for any degree, the Poinsot integrals,
the symmetry restrictions.  Conventions: see symbols.py.

Derivation chain (nothing printed is used):
  * P_n^m(x) = (1-x^2)^(m/2) d^m P_n/dx^m (no Condon-Shortley phase) from sympy.legendre;
  * the weights of the addition theorem P_n(cos gamma) = sum_k w_{n,k} P_n^k(sin phi)
    P_n^k(sin phi') cos k(lambda - lambda') are solved for (addition_theorem_weights); they fix
    the normalisation delta_k of the Poinsot integrals (poinsot_delta);
  * U of Eq. (1) for the planar configuration phi = 0, lambda = pi - psi, in Kaula constants
    C^K, S^K; then rewritten in the paper's coefficients C = (-1)^k C^K (theta(n)).
"""
import functools

import sympy as sp

from .symbols import C, G, R, S, m, m0, psi, rho

x = sp.Symbol("x", real=True)


@functools.lru_cache(maxsize=None)
def assoc_legendre(nn, k):
    """P_n^k(x) without the Condon-Shortley phase, as a polynomial in x times (1-x^2)^(k/2)."""
    return sp.expand((1 - x ** 2) ** sp.Rational(k, 2) * sp.diff(sp.legendre(nn, x), x, k))


def legendre_at_zero(nn, k):
    """P_n^k(0) (derived; compare with the explicit formula printed after W)."""
    return assoc_legendre(nn, k).subs(x, 0)


@functools.lru_cache(maxsize=None)
def addition_theorem_weights(nn):
    """w_k such that P_n(cos gamma) = sum_k w_k P_n^k(sin phi) P_n^k(sin phi') cos k(l - l'),
    cos gamma = sin phi sin phi' + cos phi cos phi' cos(l - l'); solved, not assumed.

    The identity is sampled where every quantity is rational, so the linear system for the
    weights is solved over QQ (exact and fast): sin phi from Pythagorean triples (cos phi =
    sqrt(1 - sin^2 phi) rational) and cos(l - l') = c rational with cos k(l - l') = T_k(c).
    The system is overdetermined (2 (nn + 2) equations for nn + 1 weights); linsolve returns
    the empty set if no weights satisfy all of them, so the identity is checked as well."""
    w = sp.symbols(f"w0:{nn + 1}")
    pairs = [(sp.Rational(3, 5), sp.Rational(5, 13)), (sp.Rational(-8, 17), sp.Rational(7, 25))]
    eqs = []
    for s1, s2 in pairs:
        c1, c2 = sp.sqrt(1 - s1 ** 2), sp.sqrt(1 - s2 ** 2)
        p1 = [assoc_legendre(nn, k).subs(x, s1) for k in range(nn + 1)]
        p2 = [assoc_legendre(nn, k).subs(x, s2) for k in range(nn + 1)]
        for j in range(nn + 2):
            c = sp.Rational(2 * j + 1, 2 * nn + 5) - sp.Rational(1, 2)     # distinct, in (-1, 1)
            lhs = sp.legendre(nn, s1 * s2 + c1 * c2 * c)
            eqs.append(lhs - sum(w[k] * p1[k] * p2[k] * sp.chebyshevt(k, c) for k in range(nn + 1)))
    sol = sp.linsolve(eqs, w)
    if not sol:
        raise ArithmeticError(f"the addition theorem has no weights at degree {nn}")
    (values,) = sol
    if any(v.free_symbols for v in values):
        raise ArithmeticError(f"the samples do not fix the degree-{nn} weights: {values}")
    return tuple(sp.nsimplify(v) for v in values)


def poinsot_delta(nn, k):
    """delta_k of the Poinsot integrals C = 2/(m delta_k) (n-k)!/(n+k)! int ..., from the
    addition theorem: 2/delta_k * (n-k)!/(n+k)! = w_{n,k}."""
    w = addition_theorem_weights(nn)[k]
    return sp.nsimplify(2 * sp.factorial(nn - k) / sp.factorial(nn + k) / w)


def CK(nn, k):
    """Kaula (no-phase) Poinsot constant C^K_{n,k} = (-1)^k C_{n,k}."""
    return sp.Symbol(f"CK_{nn}_{k}", real=True)


def SK(nn, k):
    return sp.Symbol(f"SK_{nn}_{k}", real=True)


def kaula_to_paper():
    """Substitution C^K_{n,k} -> (-1)^k C_{n,k}, S^K_{n,k} -> (-1)^k S_{n,k}."""
    def sub(expr):
        rep = {}
        for s in expr.free_symbols:
            name = str(s)
            if name.startswith(("CK_", "SK_")):
                _, nn, k = name.split("_")
                base = C if name.startswith("CK") else S
                rep[s] = (-1) ** int(k) * base(int(nn), int(k))
        return expr.xreplace(rep)
    return sub


def U_term_eq1(nn):
    """Degree-n term of Eq. (1) at phi = 0, lambda = pi - psi, in Kaula constants."""
    lam = sp.pi - psi
    terms = sum(legendre_at_zero(nn, k) * (CK(nn, k) * sp.cos(k * lam) + (SK(nn, k) * sp.sin(k * lam) if k else 0))
                for k in range(nn + 1))
    return G * m0 * m / rho * (R / rho) ** nn * sp.expand(terms)


@functools.lru_cache(maxsize=None)
def theta(nn):
    """Theta_n(psi) with U_n = (G m0 m / rho) (R/rho)^n Theta_n(psi), paper coefficients."""
    u = kaula_to_paper()(U_term_eq1(nn))
    return sp.expand(sp.simplify(u / (G * m0 * m / rho * (R / rho) ** nn)))


def force_function(n_max, n_min=3):
    """U(rho, psi) of Eq. (1): Kepler term + harmonics n_min..n_max (n = 1, 2 vanish: centre
    of mass at O, sphere of inertia), paper coefficients."""
    return G * m0 * m / rho + sum(G * m0 * m / rho * (R / rho) ** nn * theta(nn)
                                  for nn in range(n_min, n_max + 1))


def poinsot_constants(masses, positions, Rref, n_max, delta=poinsot_delta):
    """Paper coefficients {(n,k): (C, S)} of a body made of point masses, from the integrals of
    Section 2 (sums here), with the derived normalisation delta_k.  Works on sympy numbers or
    symbols; positions are (xi, eta, zeta) in the body frame (zeta normal to the orbit)."""
    mtot = sum(masses)
    out = {}
    for nn in range(n_max + 1):
        for k in range(nn + 1):
            cs = ss = 0
            for mi, (xi, eta, zeta) in zip(masses, positions):
                r2 = xi ** 2 + eta ** 2 + zeta ** 2
                rr = sp.sqrt(r2)
                sinphi = zeta / rr
                # on the zeta axis lambda is undefined (atan2(0, 0) = nan) and irrelevant:
                # P_n^k(+-1) = 0 for k > 0 and cos(0 lambda) = 1
                on_axis = sp.sympify(xi).is_zero and sp.sympify(eta).is_zero
                lam = sp.Integer(0) if on_axis else sp.atan2(eta, xi)
                Pnk = assoc_legendre(nn, k).subs(x, sinphi)
                cs += mi * (rr / Rref) ** nn * Pnk * sp.cos(k * lam)
                ss += mi * (rr / Rref) ** nn * Pnk * sp.sin(k * lam)
            f = 2 / (mtot * delta(nn, k)) * sp.factorial(nn - k) / sp.factorial(nn + k)
            out[(nn, k)] = ((-1) ** k * f * cs, (-1) ** k * f * ss)     # paper convention
    return out


def point_mass_harmonics(nn, k, xi, eta, zeta):
    """(C, S) contribution of ONE unit point mass at (xi, eta, zeta) (in units of R) to the paper
    coefficients C_{n,k}, S_{n,k} of a body of unit total mass: the Poinsot integrand of
    ``poinsot_constants`` rewritten as a polynomial (a solid harmonic), so that a kernel can
    evaluate it without square roots or atan2.  Derivation (no printed formula used):
      r^n P_n^k(zeta/r) = (xi^2 + eta^2)^(k/2) * r^(n-k) P_n^(k)(zeta/r),  P_n^(k) = d^k P_n/dx^k,
      r^(n-k) P_n^(k)(zeta/r) = sum_j d_j zeta^j r^(n-k-j)   (only n-k-j even: P_n^(k) has the
      parity of n-k, so r enters squared),
      (xi^2 + eta^2)^(k/2) (cos k lambda, sin k lambda) = (Re, Im) (xi + i eta)^k;
    times the normalisation (-1)^k 2/delta_k (n-k)!/(n+k)! of ``poinsot_constants``
    (tests/barkin_elipe/test_harmonics.py checks the two forms against each other)."""
    d = sp.Poly(sp.diff(sp.legendre(nn, x), x, k), x)
    r2 = xi ** 2 + eta ** 2 + zeta ** 2
    radial = sum(c * zeta ** j * r2 ** sp.Rational(nn - k - j, 2)
                 for (j,), c in d.terms() if (nn - k - j) % 2 == 0)
    z = sp.expand((xi + sp.I * eta) ** k)
    re, im = sp.re(z), sp.im(z)
    f = (-1) ** k * 2 / poinsot_delta(nn, k) * sp.factorial(nn - k) / sp.factorial(nn + k)
    return sp.expand(f * radial * re), sp.expand(f * radial * im)


# ---------------------------------------------------------------- symmetry restrictions (Sec. 2)

def symmetry_zeros(n_max, planes):
    """Coefficients that vanish for a body symmetric in ``planes`` (subset of
    {"xi-eta", "xi-zeta", "eta-zeta"}), derived from the parity of the integrands:
      zeta -> -zeta (plane xi-eta):  P_n^k(-x) = (-1)^(n-k) P_n^k(x): C, S with n-k odd;
      eta -> -eta (plane xi-zeta):   lambda -> -lambda: all S;
      xi -> -xi (plane eta-zeta):    lambda -> pi - lambda: C with k odd, S with k even.
    Returns the set of (name, n, k) with name in {"C", "S"}."""
    zeros = set()
    for nn in range(n_max + 1):
        for k in range(nn + 1):
            if "xi-eta" in planes and (nn - k) % 2:
                zeros |= {("C", nn, k), ("S", nn, k)}
            if "xi-zeta" in planes:
                zeros.add(("S", nn, k))
            if "eta-zeta" in planes:
                zeros.add(("C", nn, k) if k % 2 else ("S", nn, k))
            if k == 0:
                zeros.add(("S", nn, k))
    return zeros


def apply_symmetry(coeffs, planes):
    """Zero the coefficients that the symmetry ``planes`` forces to vanish: coeffs is
    {(n,k): (C, S)}; returns a new dict."""
    zeros = symmetry_zeros(max(nn for nn, _ in coeffs), planes)
    return {(nn, k): (0 if ("C", nn, k) in zeros else cv, 0 if ("S", nn, k) in zeros else sv)
            for (nn, k), (cv, sv) in coeffs.items()}
