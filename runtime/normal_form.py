"""Birkhoff normal form and the Kovalev-Savchenko stability test for 2-degree-of-freedom
Hamiltonians given by their Taylor expansion at an equilibrium (numeric, paper-neutral).

The method is that of de Moraes et al. (2009), Sections 3-6, with the polynomial algebra of
``common.lie_series`` (pure Python, no SymPy; numpy only for the 4x4 linear algebra).

Input and conventions
---------------------
``taylor``: ``{(a1, b1, a2, b2): c}``, c the real coefficient of q1^a1 p1^b1 q2^a2 p2^b2 in
H about the equilibrium (the origin); canonical pairs (q1, p1), (q2, p2), q-dot = dH/dp, i.e.
z-dot = J grad H with z = (q1, p1, q2, p2) and J = [[0,1,0,0],[-1,0,0,0],[0,0,0,1],[0,0,-1,0]]
(de Moraes Eq. 7).  Degree 0 entries (a constant) and degree 1 entries (not an equilibrium)
must be absent or zero.  Missing keys are zero.

Linear step (de Moraes Eqs. 9-15)
---------------------------------
P = Hessian of H at 0, A = J P.  For 2 DOF the characteristic polynomial of the Hamiltonian
matrix A is lambda^4 + b lambda^2 + c with b = -tr(A^2)/2, c = det A = det P; the eigenvalues
are +-sqrt(x), x the roots of x^2 + b x + c.  They are computed from these invariants (real
parts of a simple imaginary pair are then exactly 0, and a Krein collision shows as a small
|disc|, not as rounding noise of a general eigensolver), and the linear step is decided on the
invariants too (``linear_kind``; the tolerances below).  Elliptic case: x1, x2 < 0 distinct,
lambda = +-i omega_k, and the modes are ordered omega1 >= omega2.

For each omega the eigenvector v = a + i b of i omega (null vector of A - i omega I, by SVD)
gives A a = -omega b, A b = omega a.  A column pair (u, w) of D (the images of Q, P) turns
H2 into s omega (Q^2 + P^2)/2 iff A u = -s omega w, A w = s omega u, and is canonical iff
u^T J w = 1.  With c = a^T J b:  c > 0: (u, w) = (a, b)/sqrt(c), s = +1 (A u = -omega w,
A w = omega u);  c < 0: (u, w) = (b, a)/sqrt(-c), s = -1 (A u = A b/sqrt(-c) = omega w,
A w = A a/sqrt(-c) = -omega u).  (The sign of c is the
Krein signature of the mode; its sign, not the choice of v, decides s, since v -> e^{i t} v
rotates (a, b) and leaves c unchanged.)  The two modes are made exactly symplectic-orthogonal
(one step of symplectic Gram-Schmidt, which removes the O(eps/gap) loss of orthogonality of
numerically computed eigenvectors); then D^T J D = J is asserted to 1e-10 relative
(to max(1, max|D|^2)).  z = D Z, Z = (Q1, P1, Q2, P2):

    H2 = sum_k s_k omega_k (Q_k^2 + P_k^2)/2 = sum_k alpha_k I_k,   alpha_k = s_k omega_k.

Nonlinear step (Sections 4-5)
-----------------------------
Z = C X with the complexification of Eq. 18 per pair (Q = (x + i y)/sqrt 2,
P = (i x + y)/sqrt 2), so H2 = sum i alpha_k x_k y_k (lambda_k = i alpha_k, Eq. 20), and
``lie_series.normalise`` removes every monomial x^j y^m whose divisor
i sum_k alpha_k (m_k - j_k) is non-zero (|divisor| > tol * max omega) by successive Lie
transforms G3, G4, ..., G_order.  In the non-resonant case only action monomials
(x1 y1)^m1 (x2 y2)^m2 remain; with x y = -i I (I = (Q^2 + P^2)/2 in the new, "tilde",
normal coordinates) the coefficient c of (x1 y1)^m1 (x2 y2)^m2 becomes the real coefficient
c (-i)^(m1+m2) of I1^m1 I2^m2 (its imaginary part is checked to vanish to rounding).

Normal form coefficients vs de Moraes (41) and Arnold's determinant
-------------------------------------------------------------------
``normal_form`` returns N(I) = sum n_{m1 m2} I1^m1 I2^m2.  (41) writes
H = sum alpha_nu R_nu/2 + sum_{nu,mu} beta_{nu mu} R_nu R_mu/4 + O5 with R = Q^2 + P^2 = 2 I,
the double sum over both orders.  Hence

    n_10 = alpha1,  n_01 = alpha2,  n_20 = beta11,  n_11 = 2 beta12,  n_02 = beta22,
    D0 = -(beta11 alpha2^2 - 2 beta12 alpha1 alpha2 + beta22 alpha1^2)
       = -(n_20 alpha2^2 - n_11 alpha1 alpha2 + n_02 alpha1^2)
       = -H4(alpha2, -alpha1)    (H4 = the quartic part of N as a form in I),

i.e. -D0 is the quartic form evaluated on the direction (alpha2, -alpha1) along which H2 = 0:
Arnold's determinant condition.  In the notation N = omega1 I1 - omega2 I2 +
(A I1^2 + 2 B I1 I2 + C I2^2)/2 (Deprit & Deprit-Bartholome 1967; Meyer, Hall & Offin) one has
n_20 = A/2, n_11 = B, n_02 = C/2, alpha = (omega1, -omega2), so
D0 = -(A omega2^2 + 2 B omega1 omega2 + C omega1^2)/2 = -D_Arnold/2 (checked on L4 in
tests/test_normal_form.py).

Kovalev-Savchenko theorem (de Moraes Section 6), and the energy case
--------------------------------------------------------------------
A definite H2 (P positive or negative definite) makes the equilibrium Lyapunov stable by
Dirichlet's theorem (the energy is a Lyapunov function), whatever the resonances:
``kovalev_savchenko`` returns stable = True with that reason first, and lists the resonances of
order <= 4, the 1:1 (double frequency) included.  Otherwise the theorem: Lyapunov stable if
(1) the eigenvalues of A are purely imaginary and simple, (2)
k1 alpha1 + k2 alpha2 != 0 for 0 < |k1| + |k2| <= 4, (3) D0 != 0.  ``kovalev_savchenko``
returns stable = True when all hold, False when A has an eigenvalue with a non-zero real part
(linear instability), None when the theorem is silent (zero or double frequency, a resonance
of order <= 4, or D0 = 0 within tolerance).  Tolerances (``tol``, relative, default 1e-8):
the linear step decides on the invariants b, c of the characteristic polynomial
lambda^4 + b lambda^2 + c (``linear_kind``): with S = b^2 + |c| and d = b^2 - 4c, a zero
frequency is |c| <= tol S, a double one |d| <= tol S (degenerate), c < -tol S or d < -tol S is
unstable (bands in the invariants, where rounding is a few u S, not in the frequencies, which
are ill-conditioned at a double root of the characteristic polynomial: the band tol S in d is
a band ~ sqrt(tol) in (omega1 - omega2)/omega1); (k1, k2) is a resonance when
|k1 alpha1 + k2 alpha2| <= tol omega1; D0 is zero when |D0| <= tol * S with
S = max(|beta11| alpha2^2 + 2 |beta12 alpha1 alpha2| + |beta22| alpha1^2,
        omega1^2 (max|h4| + max|h3|^2 / min|divisor3|)),
h3, h4 the cubic and quartic coefficients in the complex normal coordinates (S is the size of
the terms from which the beta's and D0 are formed, so the test is insensitive to rounding
residues when the beta's vanish identically).
"""
from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

import numpy as np

from common import lie_series as ls
from .validation import InputError

__all__ = ["J", "KS_ORDER", "KovalevSavchenko", "LinearNormalForm", "BirkhoffNormalForm",
           "check_taylor", "hessian", "invariants", "linear_normal_form", "birkhoff", "normal_form",
           "kovalev_savchenko", "resonances", "resonance_vectors", "resonant_mask", "LINEAR_KINDS",
           "linear_kind", "is_zero_frequency", "definite_sign", "d0_terms", "d0_is_zero"]

J = np.array([[0.0, 1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0],
              [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, -1.0, 0.0]])
_NVARS = 4
_DEFAULT_TOL = 1e-8
#: the order up to which condition 2 of the Kovalev-Savchenko theorem excludes resonances
KS_ORDER = 4


# --------------------------------------------------------------------------- input

def _plain(v) -> str:
    """A number printed plainly (no numpy repr such as np.float64(nan))."""
    if isinstance(v, complex) or np.iscomplexobj(v):
        return str(complex(v))
    try:
        return repr(float(v))
    except (TypeError, ValueError):
        return repr(v)


def _num(v) -> str:
    """A computed number in a human-readable reason: 12 significant digits, the digits that are
    the same on every machine (the last ones depend on the processor's BLAS and libm paths;
    the full values are fields of the results)."""
    if isinstance(v, complex) or np.iscomplexobj(v):
        z = complex(v)
        return f"({z.real + 0.0:.12g}{z.imag + 0.0:+.12g}j)"      # + 0.0: no "-0"
    return f"{float(v):.12g}"


def _key_text(key) -> str:
    try:
        return str(tuple(int(a) for a in key))
    except (TypeError, ValueError):
        return repr(key)


def check_taylor(taylor) -> Dict[Tuple[int, int, int, int], float]:
    """Validated copy {(a1, b1, a2, b2): float} of the Taylor coefficients (zeros dropped).

    ValueError (naming the key and the value) for: keys that are not 4-tuples of non-negative
    integers, non-real, NaN or infinite coefficients, non-zero degree-0 or degree-1 terms."""
    if not hasattr(taylor, "items"):
        raise InputError(f"taylor must be a dict {{(a1, b1, a2, b2): coefficient}}, "
                         f"got {type(taylor).__name__}")
    out = {}
    for key, value in taylor.items():
        if (not isinstance(key, tuple) or len(key) != _NVARS
                or not all(isinstance(a, numbers.Integral) and not isinstance(a, bool)
                           for a in key)):
            raise InputError(f"taylor key {key!r} must be a tuple of 4 non-negative integers "
                             "(a1, b1, a2, b2) for q1^a1 p1^b1 q2^a2 p2^b2")
        if any(a < 0 for a in key):
            raise InputError(f"taylor key {_key_text(key)} has a negative exponent")
        k = tuple(int(a) for a in key)
        if isinstance(value, (bool, np.bool_)) or isinstance(value, (str, bytes)):
            raise InputError(f"taylor[{k}] must be a real number, got {value!r}")
        if isinstance(value, numbers.Complex) and not isinstance(value, numbers.Real):
            raise InputError(f"taylor[{k}] must be real, got the complex value {_plain(value)}")
        try:
            x = float(value)
        except (TypeError, ValueError):
            raise InputError(f"taylor[{k}] must be a real number, got {value!r}") from None
        if not math.isfinite(x):
            raise InputError(f"taylor[{k}] must be finite, got {_plain(x)}")
        d = sum(k)
        if d < 2 and x != 0.0:
            what = "constant (degree-0)" if d == 0 else \
                "degree-1 (the origin is not an equilibrium)"
            raise InputError(f"taylor[{k}] is a {what} term; it must be zero, got {_plain(x)}")
        if x != 0.0 and d >= 2:
            out[k] = x
    return out


def hessian(taylor) -> np.ndarray:
    """The Hessian P of H at 0 from the degree-2 Taylor coefficients (de Moraes Eq. 9);
    ``taylor`` is validated as by ``check_taylor``."""
    P = np.zeros((_NVARS, _NVARS))
    for e, c in check_taylor(taylor).items():
        if sum(e) != 2:
            continue
        idx = [i for i, a in enumerate(e) for _ in range(a)]
        i, j = idx
        if i == j:
            P[i, i] += 2.0 * c
        else:
            P[i, j] += c
            P[j, i] += c
    return P


# --------------------------------------------------------------------------- the rules
# Each decision of the linear step and of the theorem is one function here, vectorised over numpy
# arrays (scalars in, numpy scalars out), so that the scalar pipeline below and the vectorised maps
# of the papers (runtime/regular_precessions/verdict.py) decide with the same rule and tolerance.

#: codes of ``linear_kind``
LINEAR_KINDS = ("unstable", "degenerate", "elliptic")


def _quadratic_roots(b, c):
    """The roots x1, x2 of x^2 + b x + c (complex arrays), by the stable quadratic formula: x1 the
    root of larger modulus, x2 = c / x1 (the square of the frequencies are -x)."""
    b, c = np.asarray(b, dtype=float), np.asarray(c, dtype=float)
    sq = np.sqrt((b * b - 4.0 * c).astype(complex))
    big = -0.5 * (b + np.where(b >= 0, sq, -sq))
    with np.errstate(divide="ignore", invalid="ignore"):
        x2 = np.where(big != 0, c / np.where(big != 0, big, 1.0), -b - big)
    return big, x2


def linear_kind(b, c, tol=_DEFAULT_TOL):
    """The linear step's classification from the invariants of lambda^4 + b lambda^2 + c (the
    characteristic polynomial of J P, module docstring): (kind, omega1, omega2) with kind an
    index into LINEAR_KINDS and omega1 >= omega2 the moduli of the imaginary parts of the
    eigenvalues (the square roots of -x, x the roots of x^2 + b x + c).

    The bands are relative to S = b^2 + |c| in the invariants themselves, c and the discriminant
    d = b^2 - 4c, not in the frequencies: a zero frequency (c = 0) and a double one (d = 0) are
    double roots of the characteristic polynomial, where the frequencies are ill-conditioned
    (omega1 - omega2 ~ sqrt(d)/b: an error u b^2 in d, the rounding of b and c, is an error
    sqrt(u) ~ 1.5e-8 in omega1 - omega2, larger than a band 1e-8 in the frequencies), while c and
    d are known to a few u S.  Hence, with tol >> u:

    elliptic    b > 0, c > tol S and d > tol S: simple imaginary eigenvalues +-i omega1, +-i omega2
                (then omega2/omega1 and (omega1 - omega2)/omega1 exceed ~ sqrt(tol) / 2);
    degenerate  otherwise, if b > 0, |c| <= tol S or |d| <= tol S, and neither c nor d is below
                -tol S: a zero or a double frequency to within the band, the others imaginary
                (and H2 = 0, b = c = 0);
    unstable    everything else: c < -tol S (a real pair), d < -tol S (a complex quadruple, the
                Krein collision passed), or b <= 0 (real eigenvalues); NaN in b or c."""
    b, c = np.asarray(b, dtype=float), np.asarray(c, dtype=float)
    x1, x2 = _quadratic_roots(b, c)
    l1, l2 = np.sqrt(x1), np.sqrt(x2)
    w1, w2 = np.maximum(np.abs(l1.imag), np.abs(l2.imag)), np.minimum(np.abs(l1.imag), np.abs(l2.imag))
    S = b * b + np.abs(c)
    d = b * b - 4.0 * c
    with np.errstate(invalid="ignore"):
        band = tol * S
        elliptic = (b > 0) & (c > band) & (d > band)
        degenerate = ((b > 0) & (is_zero_frequency(b, c, tol) | (np.abs(d) <= band)) & (c >= -band) & (d >= -band)) \
            | ((b == 0) & (c == 0))
    kind = np.where(elliptic, 2, np.where(degenerate, 1, 0))
    return kind, w1, w2


def is_zero_frequency(b, c, tol=_DEFAULT_TOL):
    """|c| <= tol (b^2 + |c|): the band of a zero frequency (``linear_kind``); where the linear step
    is degenerate and this is False, the frequency is double."""
    b, c = np.asarray(b, dtype=float), np.asarray(c, dtype=float)
    with np.errstate(invalid="ignore"):
        return np.abs(c) <= tol * (b * b + np.abs(c))


def resonance_vectors(max_order):
    """(k1, k2) with 0 < |k1| + |k2| <= max_order, one of each pair +-k (the first non-zero entry
    positive), ordered by |k1| + |k2|, then by k1, then k2 descending: the resonances condition 2
    of the theorem excludes for max_order = KS_ORDER."""
    if isinstance(max_order, bool) or not isinstance(max_order, numbers.Integral) or max_order < 1:
        raise InputError(f"max_order must be an integer >= 1, got {max_order!r}")
    out = []
    for order in range(1, max_order + 1):
        for k1 in range(0, order + 1):
            k2a = order - k1
            for k2 in sorted({k2a, -k2a}, reverse=True):
                if not (k1 == 0 and k2 <= 0):
                    out.append((k1, k2))
    return out


def resonant_mask(alpha1, alpha2, max_order, tol=_DEFAULT_TOL):
    """Boolean array (..., len(resonance_vectors(max_order))): for each (k1, k2) of
    ``resonance_vectors``, |k1 alpha1 + k2 alpha2| <= tol max(|alpha1|, |alpha2|) -- the
    resonance test of condition 2, vectorised over points and resonances."""
    a1, a2 = np.asarray(alpha1, dtype=float)[..., None], np.asarray(alpha2, dtype=float)[..., None]
    k = np.array(resonance_vectors(max_order), dtype=float)
    with np.errstate(invalid="ignore"):
        return np.abs(k[:, 0] * a1 + k[:, 1] * a2) <= tol * np.maximum(np.abs(a1), np.abs(a2))


def definite_sign(minors):
    """+1 (-1) where the symmetric matrix with leading principal minors m1..mn is positive
    (negative) definite, 0 elsewhere (Sylvester: all m_k > 0; (-1)^k m_k > 0).  ``minors``: a
    sequence of arrays."""
    ms = [np.asarray(m, dtype=float) for m in minors]
    with np.errstate(invalid="ignore"):
        pos = np.logical_and.reduce([m > 0 for m in ms])
        neg = np.logical_and.reduce([(m < 0) if k % 2 == 0 else (m > 0) for k, m in enumerate(ms)])
    return np.where(pos, 1, np.where(neg, -1, 0))


def d0_terms(beta11, beta12, beta22, alpha1, alpha2):
    """|beta11| alpha2^2 + 2 |beta12 alpha1 alpha2| + |beta22| alpha1^2: the size of the terms
    D0 is formed from (the scale of the D0 = 0 test)."""
    a1, a2 = np.asarray(alpha1, dtype=float), np.asarray(alpha2, dtype=float)
    return np.abs(beta11) * a2 ** 2 + 2.0 * np.abs(beta12 * a1 * a2) + np.abs(beta22) * a1 ** 2


def d0_is_zero(D0, scale, tol=_DEFAULT_TOL):
    """not |D0| > tol * scale: condition 3 fails (NaN counts as zero: not decided)."""
    with np.errstate(invalid="ignore"):
        return ~(np.abs(D0) > tol * np.asarray(scale))


# --------------------------------------------------------------------------- linear step

@dataclass(frozen=True)
class LinearNormalForm:
    """The linear step.  kind: 'elliptic', 'unstable' or 'degenerate' (zero/double frequency).

    eigenvalues: the 4 eigenvalues of J P; for 'elliptic': omega = (omega1, omega2),
    omega1 >= omega2 > 0, signs (+-1 energy signs), alpha = signs*omega, D (real 4x4,
    D^T J D = J, z = D Z), residual = max|D^T P D - diag(alpha1, alpha1, alpha2, alpha2)|
    relative to max|P| max(1, max|D|^2) (the part of H2 the normaliser drops)."""
    kind: str
    reason: str
    eigenvalues: Tuple[complex, ...]
    omega: Optional[Tuple[float, float]] = None
    signs: Optional[Tuple[int, int]] = None
    alpha: Optional[Tuple[float, float]] = None
    D: Optional[np.ndarray] = None
    residual: Optional[float] = None


def invariants(P: np.ndarray):
    """(b, c) of lambda^4 + b lambda^2 + c = det(lambda - J P): b = -tr(A^2)/2, c = det P."""
    A = J @ P
    return -0.5 * float(np.trace(A @ A)), float(np.linalg.det(P))          # det J = 1


def _eigenvalues(P: np.ndarray) -> Tuple[complex, ...]:
    x1, x2 = (complex(x) for x in _quadratic_roots(*invariants(P)))
    lams = []
    for x in (x1, x2):
        r = complex(np.sqrt(x))
        lams.extend([r, -r])
    return tuple(lams)


def _null_vector(M: np.ndarray) -> np.ndarray:
    """Unit null vector of M with a canonical phase: its largest-modulus component (the first
    of those within 1e-6 of the largest) is real and positive.  The SVD alone fixes v only up
    to e^{i t}, and which t it returns depends on the LAPACK/BLAS kernels of the machine; with
    the phase fixed, D (and everything built from it) is the same on every machine up to
    rounding."""
    _, _, vh = np.linalg.svd(M)
    v = vh[-1].conj()
    mags = np.abs(v)
    k = int(np.flatnonzero(mags >= (1.0 - 1e-6) * mags.max())[0])
    return v * (abs(v[k]) / v[k])


def _check_hessian(P) -> np.ndarray:
    """P as a 4x4 float array; InputError unless it is real, finite and symmetric (to 1e-12 of
    its size: a Hessian assembled in floating point)."""
    try:
        A = np.asarray(P, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"the Hessian P must be a 4x4 real matrix, got {P!r}") from None
    if A.shape != (_NVARS, _NVARS):
        raise InputError(f"the Hessian P must be 4x4, got shape {A.shape}")
    if not np.all(np.isfinite(A)):
        i, j = (int(k) for k in np.argwhere(~np.isfinite(A))[0])
        raise InputError(f"the Hessian P[{i}, {j}] must be finite, got {_plain(A[i, j])}")
    if np.max(np.abs(A - A.T)) > 1e-12 * max(1.0, float(np.max(np.abs(A)))):
        raise InputError("the Hessian P must be symmetric")
    return A


def linear_normal_form(P, tol: float = _DEFAULT_TOL) -> LinearNormalForm:
    """Classify the equilibrium of H2 = z^T P z / 2 and build the symplectic D (see module
    docstring).  ``P`` is the 4x4 real symmetric Hessian."""
    P = _check_hessian(P)
    lams = _eigenvalues(P)
    b, c = invariants(P)
    kind, w1, w2 = (k.item() for k in linear_kind(b, c, tol))
    if LINEAR_KINDS[kind] == "unstable":
        worst = max(lams, key=lambda l: abs(l.real))
        return LinearNormalForm(
            "unstable", f"linearly unstable: eigenvalue {_num(worst)} of J*Hessian has a "
            f"non-zero real part ({_num(worst.real)})", lams)
    if LINEAR_KINDS[kind] == "degenerate":
        if w1 == 0.0:
            return LinearNormalForm("degenerate", "zero frequencies (H2 = 0)", lams)
        why = (f"zero frequency: omega2 = {_num(w2)}" if is_zero_frequency(b, c, tol) else
               f"double frequency: omega1 = {_num(w1)}, omega2 = {_num(w2)}")
        return LinearNormalForm("degenerate", why, lams, omega=(w1, w2))
    A = J @ P
    cols, signs = [], []
    for w in (w1, w2):
        v = _null_vector(A - 1j * w * np.eye(_NVARS))
        a, b = v.real.copy(), v.imag.copy()
        c = float(a @ J @ b)
        # c = Omega(a, b) against |a| |b| (not against 1: a stretched pair of coordinates,
        # (q, p) -> (q / sqrt k, sqrt k p), a symplectic change that changes no verdict, makes
        # c ~ 1/k with |v| = 1; |c| / (|a| |b|) stays 1 there and -> 0 only at a collision of modes)
        if not abs(c) > tol * float(np.linalg.norm(a) * np.linalg.norm(b)):
            return LinearNormalForm("degenerate", f"eigenvector of i*{_num(w)} has "
                                    f"a^T J b = {_num(c)} (modes not separable)", lams,
                                    omega=(w1, w2))
        if c > 0:
            u, ww, s = a / math.sqrt(c), b / math.sqrt(c), 1
        else:
            u, ww, s = b / math.sqrt(-c), a / math.sqrt(-c), -1
        cols.append((u, ww))
        signs.append(s)
    (u1, w1v), (u2, w2v) = cols
    # symplectic Gram-Schmidt: make mode 2 Omega-orthogonal to mode 1 (Omega(x,y) = x^T J y,
    # Omega(u1, w1) = 1): x <- x - Omega(x, w1) u1 + Omega(x, u1) w1.
    def omega_(x, y):
        return float(x @ J @ y)
    u2, w2v = [x - omega_(x, w1v) * u1 + omega_(x, u1) * w1v for x in (u2, w2v)]
    c2 = omega_(u2, w2v)
    u2, w2v = u2 / math.sqrt(c2), w2v / math.sqrt(c2)
    D = np.column_stack([u1, w1v, u2, w2v])
    dscale = max(1.0, float(np.max(np.abs(D))) ** 2)
    err = float(np.max(np.abs(D.T @ J @ D - J)))
    if not err <= 1e-10 * dscale:
        raise AssertionError(f"D^T J D != J: max error {err:.3e} (scale {dscale:.3e})")
    alpha = (signs[0] * w1, signs[1] * w2)
    target = np.diag([alpha[0], alpha[0], alpha[1], alpha[1]])
    res = float(np.max(np.abs(D.T @ P @ D - target))) / (float(np.max(np.abs(P))) * dscale)
    return LinearNormalForm("elliptic", "simple imaginary eigenvalues", lams,
                            omega=(w1, w2), signs=(signs[0], signs[1]), alpha=alpha, D=D,
                            residual=res)


def resonances(alpha, max_order: int, tol: float = _DEFAULT_TOL) -> List[Tuple[int, int]]:
    """The (k1, k2) of ``resonance_vectors(max_order)`` that ``resonant_mask`` marks: 0 < |k1| + |k2| <= max_order, first non-zero entry positive (one of each pair +-k),
    |k1 alpha1 + k2 alpha2| <= tol max|alpha|; ordered by |k1| + |k2|.  InputError for non-finite
    or zero alpha and max_order < 1."""
    try:
        a1, a2 = (float(a) for a in alpha)
    except (TypeError, ValueError):
        raise InputError(f"alpha must be two real numbers, got {alpha!r}") from None
    if not (math.isfinite(a1) and math.isfinite(a2)) or (a1 == 0.0 and a2 == 0.0):
        raise InputError(f"alpha must be finite and not both zero, got ({_plain(a1)}, {_plain(a2)})")
    return [k for k, hit in zip(resonance_vectors(max_order), resonant_mask(a1, a2, max_order, tol)) if hit]


# --------------------------------------------------------------------------- nonlinear step

@dataclass(frozen=True)
class BirkhoffNormalForm:
    """Everything the normaliser builds (for checks).

    linear:   the LinearNormalForm (D, omega, signs, alpha);
    M:        z = M X, the composed linear map D C (real -> complex normal coordinates);
    Minv:     X = Minv z;
    H_complex: H in the complex normal coordinates X = (x1, y1, x2, y2), degrees 2..order
              (degree-2 part replaced by sum i alpha_k x_k y_k);
    lie:      the ``lie_series.NormalForm`` (hamiltonian, generators G3..G_order, resonant);
    actions:  {(m1, m2): real coefficient of I1^m1 I2^m2} from the action monomials;
    h2_residual: max |H2 coefficient - exact| relative to max omega (rounding of the linear
              step)."""
    linear: LinearNormalForm
    M: np.ndarray
    Minv: np.ndarray
    H_complex: Dict
    lie: ls.NormalForm
    actions: Dict[Tuple[int, int], float]
    h2_residual: float


def _complex_matrix(D: np.ndarray) -> np.ndarray:
    C = np.array(ls.complexification_matrix(2), dtype=complex)
    return D @ C


def birkhoff(taylor, order: int, tol: float = _DEFAULT_TOL, check_resonance: bool = True,
             linear: Optional[LinearNormalForm] = None) -> BirkhoffNormalForm:
    """Normalise H (Taylor coefficients, degrees 2..order) to degree ``order``.

    With ``check_resonance`` a ValueError names the first resonance (k1, k2) of order
    <= ``order`` (Birkhoff form in actions only); without it resonant monomials are kept in
    ``lie.hamiltonian`` (and listed in ``lie.resonant``)."""
    tay = check_taylor(taylor)
    order = _check_order(order)
    lin = linear if linear is not None else linear_normal_form(hessian(tay), tol)
    if lin.kind != "elliptic":
        raise InputError(f"no Birkhoff normal form: {lin.reason}")
    if check_resonance:
        res = resonances(lin.alpha, order, tol)
        if res:
            raise InputError(f"resonance (k1, k2) = {res[0]}: k1*alpha1 + k2*alpha2 = 0 within "
                             f"tolerance (alpha = {lin.alpha}); the normal form to order "
                             f"{order} is not a function of the actions")
    M = _complex_matrix(lin.D)
    # M^-1 = C^-1 D^-1 with D^-1 = -J D^T J (D symplectic) and C^-1 from Eq. 19: no inversion
    Minv = np.array(ls.decomplexification_matrix(2), dtype=complex) @ (-J @ lin.D.T @ J)
    Mrows = [[complex(M[i, j]) for j in range(_NVARS)] for i in range(_NVARS)]
    Hreal = {e: c for e, c in tay.items() if sum(e) <= order}
    Hc = ls.linear_substitute(Hreal, Mrows)
    a1, a2 = lin.alpha
    lambdas = (1j * a1, 1j * a2)
    wmax = lin.omega[0]
    # H2 in the complex coordinates must be i alpha_k x_k y_k; the rest is rounding of D.
    exact2 = {(1, 1, 0, 0): lambdas[0], (0, 0, 1, 1): lambdas[1]}
    h2res = max((abs(c - exact2.get(e, 0)) for e, c in Hc.items() if sum(e) == 2),
                default=0.0) / wmax
    Hc = {e: c for e, c in Hc.items() if sum(e) > 2}
    Hc.update(exact2)

    def is_zero(d):
        return abs(d) <= tol * wmax
    nf = ls.normalise(Hc, lambdas, order, is_zero=is_zero)
    actions = {}
    for e, c in nf.hamiltonian.items():
        if e[0] == e[1] and e[2] == e[3]:
            m1, m2 = e[0], e[2]
            v = c * (-1j) ** (m1 + m2)
            actions[(m1, m2)] = v
    big = max((abs(v) for v in actions.values()), default=0.0)
    for key, v in actions.items():
        if abs(v.imag) > 1e-8 * max(big, 1e-300):
            raise AssertionError(f"normal form coefficient {key} not real: {v}")
    actions = {k: v.real for k, v in sorted(actions.items())}
    return BirkhoffNormalForm(lin, M, Minv, Hc, nf, actions, h2res)


def _check_order(order) -> int:
    if isinstance(order, bool) or not isinstance(order, numbers.Integral) or order < 2:
        raise InputError(f"order must be an integer >= 2, got {order!r}")
    return int(order)


def normal_form(taylor, order: int, tol: float = _DEFAULT_TOL) -> Dict[Tuple[int, int], float]:
    """Birkhoff normal form in the actions I_k = (Q_k^2 + P_k^2)/2 to degree ``order`` in the
    original variables (I^(order//2)): {(m1, m2): coefficient of I1^m1 I2^m2} (real).

    Non-resonant case only: ValueError naming (k1, k2) when k1 alpha1 + k2 alpha2 = 0 within
    tolerance for some 0 < |k1| + |k2| <= order, and when the linearisation is not a simple
    centre.  n_10 = alpha1, n_01 = alpha2, n_20 = beta11, n_11 = 2 beta12, n_02 = beta22 of
    de Moraes (41); modes ordered omega1 >= omega2 (module docstring)."""
    return dict(birkhoff(taylor, order, tol).actions)


# --------------------------------------------------------------------------- the theorem

@dataclass(frozen=True)
class KovalevSavchenko:
    """Result of ``kovalev_savchenko``.

    stable: True (all three conditions hold), False (linearly unstable), None (silent);
    reason: which condition decided;
    eigenvalues: of J*Hessian;  frequencies: (omega1, omega2), omega1 >= omega2 > 0;
    signs: energy signs (H2 = sum signs_k omega_k (Q_k^2 + P_k^2)/2);  alpha = signs*omega;
    beta: 2x2 symmetric ((beta11, beta12), (beta12, beta22)) of (41);  D0: of (41);
    resonances: (k1, k2), 0 < |k1|+|k2| <= 4, up to overall sign, |k.alpha| <= tol omega1;
    normal_form6: {(m1, m2): coeff} to order 6 (I^3), when stable is None and it exists
    (no resonance of order <= 6, simple frequencies), else None.  Fields that do not exist
    for the case (frequencies of an unstable equilibrium, beta with a 3rd-order resonance)
    are None."""
    stable: Optional[bool]
    reason: str
    eigenvalues: Tuple[complex, ...]
    frequencies: Optional[Tuple[float, float]] = None
    signs: Optional[Tuple[int, int]] = None
    alpha: Optional[Tuple[float, float]] = None
    beta: Optional[Tuple[Tuple[float, float], Tuple[float, float]]] = None
    D0: Optional[float] = None
    resonances: List[Tuple[int, int]] = field(default_factory=list)
    normal_form6: Optional[Dict[Tuple[int, int], float]] = None


def kovalev_savchenko(taylor, order: int = 4, tol: float = _DEFAULT_TOL) -> KovalevSavchenko:
    """Kovalev-Savchenko test (de Moraes Section 6) at the equilibrium z = 0 of H.

    ``taylor``: see module docstring; the test uses the terms of degree 2..``order``
    (``order`` >= 4; the theorem needs only degree <= 4, higher orders change nothing in
    alpha, beta, D0).  When the theorem is silent, ``normal_form6`` is computed from the
    entries of degree <= 6 (those above ``order`` included, if present), for a higher-order
    analysis; see ``KovalevSavchenko`` for the fields and the module docstring for the
    tolerances."""
    tay = check_taylor(taylor)
    order = _check_order(order)
    if order < 4:
        raise InputError(f"order must be >= 4 for the Kovalev-Savchenko test, got {order}")
    P = hessian(tay)
    energy = _definite(P, tol)
    if energy:
        return _energy_verdict(tay, P, energy, order, tol)
    lin = linear_normal_form(P, tol)
    if lin.kind == "unstable":
        return KovalevSavchenko(False, lin.reason, lin.eigenvalues)
    if lin.kind == "degenerate":
        return KovalevSavchenko(None, f"condition 1 fails: {lin.reason}", lin.eigenvalues,
                                frequencies=lin.omega)
    alpha = lin.alpha
    res4 = resonances(alpha, KS_ORDER, tol)
    common = dict(eigenvalues=lin.eigenvalues, frequencies=lin.omega, signs=lin.signs,
                  alpha=alpha, resonances=res4)
    if any(abs(k1) + abs(k2) <= 3 for k1, k2 in res4):
        # G3 has a vanishing divisor: beta (Birkhoff form at order 4) does not exist.
        return KovalevSavchenko(None, f"condition 2 fails: resonance(s) {res4} "
                                "(order <= 3: no fourth-order Birkhoff form)", **common)
    bnf = birkhoff(tay, order, tol, check_resonance=False, linear=lin)
    n = bnf.actions
    b11, b12, b22 = n.get((2, 0), 0.0), n.get((1, 1), 0.0) / 2.0, n.get((0, 2), 0.0)
    a1, a2 = alpha
    D0 = -(b11 * a2 ** 2 - 2.0 * b12 * a1 * a2 + b22 * a1 ** 2)
    beta = ((b11, b12), (b12, b22))
    common.update(beta=beta, D0=D0)
    if res4:
        return KovalevSavchenko(None, f"condition 2 fails: resonance(s) {res4} of order "
                                "4", normal_form6=_nf6(tay, lin, tol), **common)
    scale = _d0_scale(bnf, beta, alpha)
    if d0_is_zero(D0, scale, tol):
        return KovalevSavchenko(None, f"condition 3 fails: D0 = {_num(D0)} is zero within "
                                f"tolerance ({tol:g} x {_num(scale)})",
                                normal_form6=_nf6(tay, lin, tol), **common)
    return KovalevSavchenko(True, "Kovalev-Savchenko conditions hold: simple imaginary "
                            "eigenvalues, no resonance of order <= 4, "
                            f"D0 = {_num(D0)} != 0", **common)


def _definite(P: np.ndarray, tol: float) -> int:
    """+1 (-1) if the Hessian P is positive (negative) definite beyond ``tol`` relative to its
    largest eigenvalue, 0 otherwise (eigvalsh of the symmetric P)."""
    ev = np.linalg.eigvalsh(P)
    scale = float(np.max(np.abs(ev)))
    if scale == 0.0:
        return 0
    if np.all(ev > tol * scale):
        return 1
    if np.all(ev < -tol * scale):
        return -1
    return 0


def _energy_verdict(tay, P, sign, order, tol) -> KovalevSavchenko:
    """Definite H2: Lyapunov stable by Dirichlet's theorem (H itself is a Lyapunov function near
    the equilibrium), whatever the resonances; they are listed, the 1:1 (double frequency) among
    them.  The normal form is computed when it exists (no resonance of order <= 3, simple
    frequencies), for information."""
    lams = _eigenvalues(P)
    w1, w2 = sorted([abs(l.imag) for l in lams[0::2]], reverse=True)
    alpha = (sign * w1, sign * w2)
    res4 = resonances(alpha, KS_ORDER, tol)
    reason = (f"energy: H2 is {'positive' if sign > 0 else 'negative'} definite, a Lyapunov function "
              "(Dirichlet): stable whatever the resonances"
              + (f" (resonances {res4} listed)" if res4 else ""))
    common = dict(eigenvalues=lams, frequencies=(w1, w2), signs=(sign, sign), alpha=alpha, resonances=res4)
    if res4 and any(abs(k1) + abs(k2) <= 3 for k1, k2 in res4):
        return KovalevSavchenko(True, reason, **common)
    lin = linear_normal_form(P, tol)
    if lin.kind != "elliptic":
        return KovalevSavchenko(True, reason, **common)
    n = birkhoff(tay, order, tol, check_resonance=False, linear=lin).actions
    b11, b12, b22 = n.get((2, 0), 0.0), n.get((1, 1), 0.0) / 2.0, n.get((0, 2), 0.0)
    a1, a2 = lin.alpha
    D0 = -(b11 * a2 ** 2 - 2.0 * b12 * a1 * a2 + b22 * a1 ** 2)
    common.update(alpha=lin.alpha, signs=lin.signs, beta=((b11, b12), (b12, b22)), D0=D0)
    return KovalevSavchenko(True, reason, **common)


def _nf6(tay, lin, tol):
    if resonances(lin.alpha, 6, tol):
        return None
    return dict(birkhoff(tay, 6, tol, check_resonance=False, linear=lin).actions)


def _d0_scale(bnf: BirkhoffNormalForm, beta, alpha) -> float:
    (b11, b12), (_, b22) = beta
    terms = float(d0_terms(b11, b12, b22, *alpha))
    h3 = [abs(c) for e, c in bnf.H_complex.items() if sum(e) == 3]
    h4 = [abs(c) for e, c in bnf.H_complex.items() if sum(e) == 4]
    lambdas = bnf.lie.lambdas
    div3 = [abs(ls.divisor(e, lambdas)) for e in ls.monomials(_NVARS, 3)]
    dmin = min(d for d in div3 if d > 0)
    inputs = max(h4, default=0.0) + max(h3, default=0.0) ** 2 / dmin
    return max(terms, bnf.linear.omega[0] ** 2 * inputs)
