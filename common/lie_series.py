"""Polynomial Poisson algebra and the Lie-Hori (Birkhoff) normaliser, coefficient-agnostic.

The algebra of de Moraes et al. (2009), Sections 3-5 (complexification, Hori-Lie series,
homological equation), for the derivations (SymPy coefficients) and for the run time
(``runtime.normal_form``, float/complex coefficients).  Written once for every coefficient type: Python float/complex, mpmath mpf/mpc and SymPy expressions.
Coefficients are only combined with +, -, * and / (and multiplied by Python integers); every
decision that depends on a value being zero (a small divisor, a resonance) is delegated to a
caller-supplied test ``is_zero``.  No SymPy (and no numpy) is imported here: the run time uses
this module and must stay SymPy-free.

Polynomials
-----------
A polynomial in 2n variables is a dict ``{exponent tuple: coefficient}``; the variables are
ordered in canonical pairs, ``(a1, b1, a2, b2, ...)`` meaning ``q1^a1 p1^b1 q2^a2 p2^b2 ...``
(or ``x1^a1 y1^b1 ...`` in the complex variables below).  Polynomials need not be homogeneous;
``by_degree`` / ``homogeneous_part`` split them.  Exact zeros (``c == 0``) are dropped from
results, nothing else is (rounding residues are the caller's business).

Poisson bracket
---------------
    {F, G} = sum_k ( dF/dq_k dG/dp_k - dF/dp_k dG/dq_k )                (de Moraes Sec. 4)

so that q-dot = {q, H} = dH/dp, the convention of J = [[0, 1], [-1, 0]] per pair.  The same
function serves the complex variables (x_k, y_k) of the complexification (de Moraes Eq. 18)

    q = (x + i y)/sqrt(2),   p = (i x + y)/sqrt(2),

because it is canonical with valence 1:  dq ^ dp = (dx + i dy) ^ (i dx + dy)/2 = dx ^ dy,
i.e. C^T J C = J for C = [[1, i], [i, 1]]/sqrt(2).  (Its inverse is x = (q - i p)/sqrt(2),
y = (-i q + p)/sqrt(2), Eq. 19.)  Hence x y = -i (q^2 + p^2)/2 and
omega (q^2 + p^2)/2 = i omega x y:  H2 = sum_k lambda_k x_k y_k with lambda_k = i omega_k
(Eq. 20), and the real action is I_k = (q_k^2 + p_k^2)/2 = i x_k y_k.

Lie series and the transformation it defines
--------------------------------------------
    exp(L_G) F = F + {F, G} + {{F, G}, G}/2! + ...,    L_G F = {F, G}             (Eq. 21)

is F o phi_G, phi_G the time-1 flow of the Hamiltonian G (d/dt F(phi^t) = {F, G}(phi^t)).  For
a generator without terms of degree < 3 every bracket raises the lowest degree by >= 1, so
the series truncated at a degree is a finite sum and *exact* in every kept degree.  exp(L_G) is
an algebra automorphism ((FG) o phi = (F o phi)(G o phi)) and phi_G is symplectic: both are
checkable here (``substitute``, ``canonicity_defect``).

Homological equation
--------------------
With H2 = sum_k lambda_k x_k y_k and a monomial x^j y^m (multi-indices j, m),

    {H2, x^j y^m} = ( sum_k lambda_k (m_k - j_k) ) x^j y^m                      (Eq. 29)

so {H2, G_k} = -(non-resonant part of the degree-k terms) is solved monomial by monomial,
g = -h / divisor (Eq. 30, 33).  A monomial whose divisor is zero by the caller's test is
resonant and stays in the normal form; pure action monomials (j = m) have divisor exactly 0.

Normaliser: successive Lie transforms (the choice made here, and why)
----------------------------------------------------------------------
For k = 3, 4, ..., N:  solve {H2, G_k} = -(H_k)_nonresonant, then H <- exp(L_{G_k}) H
truncated at degree N.  After step k the degrees 3..k are in normal form; later steps do not
touch them (exp(L_{G_j}) H - H starts with {H2, G_j}, of degree j).  At order 4 this
reproduces de Moraes (24)-(25) term by term:
    H3' = H3 + {H2, G3},   H4' = H4 + {H3, G3} + {{H2, G3}, G3}/2 + {H2, G4}.
At higher orders the generators differ from those of Hori's single generating function
G = G3 + G4 + ... (and of Deprit's triangle), but the normal form is the same in the
non-resonant case (the Birkhoff normal form in the actions is unique), and each step is one
Lie series, which keeps the code and its checks (one flow per generator) simple.  The cost is
a few redundant brackets at high order (measured: a dense 2-DOF polynomial of degree 8, all
490 monomials, normalises to order 8 in ~0.1 s with complex floats; ``runtime.normal_form``).

The composed transformation:  H_new = exp(L_{G_N}) ... exp(L_{G_3}) H = H o phi_3 o ... o phi_N,
i.e. old variables = phi_3(phi_4(... phi_N(new))).  As polynomials in the *new* variables the
old ones are ``apply_transform(z_i, gens)`` (operators applied G3 first: F o phi_3 o phi_4 =
exp(L_{G4})[exp(L_{G3}) F]); a function F of the new variables, written in the old ones, is
``inverse_transform(F, gens)`` = exp(-L_{G3}) ... exp(-L_{G_N}) F (G_N first).

Where exactness is enforced
---------------------------
In step k the degree-k part of exp(L_{G_k}) H equals the resonant part R_k by construction; it
is *set* to R_k (rounding residues of the cancellation h + divisor*(-h/divisor) would otherwise
be carried as spurious non-resonant terms).  The degree-2 part of the input must be
sum lambda_k x_k y_k (checked with ``is_zero``) and is replaced by exactly that.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Sequence, Tuple

__all__ = [
    "Poly", "monomials", "degree", "by_degree", "homogeneous_part", "truncate", "clean",
    "add", "sub", "neg", "scale", "mul", "poisson_bracket", "poisson_bracket_complex",
    "coordinate", "substitute", "linear_substitute", "complexification_matrix",
    "decomplexification_matrix", "complexify", "realify", "lie_series", "divisor",
    "solve_homological", "NormalForm", "normalise", "apply_transform", "inverse_transform",
    "transform_coordinates", "canonicity_defect", "is_canonical", "exact_zero",
]

Exponent = Tuple[int, ...]
Poly = Dict[Exponent, object]

# Exponents are packed into one Python int (8 bits per variable) inside the product loops:
# adding two packed keys multiplies the monomials, and an int key hashes much faster than a
# tuple.  Public functions take and return tuple keys.
_BITS = 8
_MAX_EXP = (1 << _BITS) - 1


def exact_zero(c) -> bool:
    """Default zero test: structural equality with 0 (exact arithmetic, SymPy numbers)."""
    return c == 0


# --------------------------------------------------------------------------- basics

def _nvars(*polys) -> Optional[int]:
    for P in polys:
        for e in P:
            return len(e)
    return None


def monomials(nvars: int, deg: int) -> List[Exponent]:
    """All exponent tuples of total degree ``deg`` in ``nvars`` variables (lexicographic)."""
    if nvars == 1:
        return [(deg,)]
    out = []
    for a in range(deg, -1, -1):
        out.extend((a,) + rest for rest in monomials(nvars - 1, deg - a))
    return out


def degree(e: Exponent) -> int:
    return sum(e)


def by_degree(P: Poly) -> Dict[int, Poly]:
    """{d: homogeneous part of degree d}."""
    out: Dict[int, Poly] = {}
    for e, c in P.items():
        out.setdefault(sum(e), {})[e] = c
    return out


def homogeneous_part(P: Poly, d: int) -> Poly:
    return {e: c for e, c in P.items() if sum(e) == d}


def truncate(P: Poly, max_degree: int) -> Poly:
    """Terms of degree <= max_degree."""
    return {e: c for e, c in P.items() if sum(e) <= max_degree}


def clean(P: Poly, simplify: Optional[Callable] = None) -> Poly:
    """Apply ``simplify`` to every coefficient (if given) and drop exact zeros."""
    out = {}
    for e, c in P.items():
        if simplify is not None:
            c = simplify(c)
        if not (c == 0):
            out[e] = c
    return out


def add(*polys: Poly) -> Poly:
    out: Poly = {}
    for P in polys:
        for e, c in P.items():
            out[e] = out[e] + c if e in out else c
    return clean(out)


def neg(P: Poly) -> Poly:
    return {e: -c for e, c in P.items()}


def sub(P: Poly, Q: Poly) -> Poly:
    return add(P, neg(Q))


def scale(P: Poly, s) -> Poly:
    return clean({e: c * s for e, c in P.items()})


def coordinate(nvars: int, i: int, one=1) -> Poly:
    """The polynomial z_i (coefficient ``one``, e.g. 1.0, mpf(1), sympy.Integer(1))."""
    e = [0] * nvars
    e[i] = 1
    return {tuple(e): one}


# --------------------------------------------------------------------------- packed products

class _Packer:
    """Pack/unpack exponent tuples of ``nvars`` variables into ints (8 bits each)."""
    _cache: Dict[int, "_Packer"] = {}

    def __init__(self, nvars: int):
        self.nvars = nvars
        self.shifts = tuple(_BITS * i for i in range(nvars))
        self.units = tuple(1 << s for s in self.shifts)
        self._unpacked: Dict[int, Exponent] = {}

    @classmethod
    def get(cls, nvars: int) -> "_Packer":
        p = cls._cache.get(nvars)
        if p is None:
            p = cls._cache[nvars] = cls(nvars)
        return p

    def pack(self, e: Exponent) -> int:
        k = 0
        for a, s in zip(e, self.shifts):
            k |= a << s
        return k

    def unpack(self, k: int) -> Exponent:
        e = self._unpacked.get(k)
        if e is None:
            e = self._unpacked[k] = tuple((k >> s) & _MAX_EXP for s in self.shifts)
        return e


def _packed_by_degree(P: Poly, packer: _Packer) -> Dict[int, List[tuple]]:
    out: Dict[int, List[tuple]] = {}
    for e, c in P.items():
        d = sum(e)
        if d > _MAX_EXP:
            raise ValueError(f"degree {d} exceeds the supported maximum {_MAX_EXP}")
        out.setdefault(d, []).append((packer.pack(e), c))
    return out


def _accumulate(acc: dict, A: List[tuple], B: List[tuple]) -> None:
    """acc[kA + kB] += cA * cB over all pairs (the inner loop of every product)."""
    get = acc.get
    for k1, c1 in A:
        for k2, c2 in B:
            k = k1 + k2
            acc[k] = get(k, 0) + c1 * c2


def _unpack_poly(acc: dict, packer: _Packer, simplify=None) -> Poly:
    out = {}
    for k, c in acc.items():
        if simplify is not None:
            c = simplify(c)
        if not (c == 0):
            out[packer.unpack(k)] = c
    return out


def _check_degree_sum(dmax: int) -> None:
    if dmax > _MAX_EXP:
        raise ValueError(f"product degree {dmax} exceeds the supported maximum {_MAX_EXP}")


def mul(P: Poly, Q: Poly, max_degree: Optional[int] = None, simplify=None) -> Poly:
    """P * Q, terms of degree > max_degree not formed."""
    nv = _nvars(P, Q)
    if nv is None or not P or not Q:
        return {}
    packer = _Packer.get(nv)
    Pd, Qd = _packed_by_degree(P, packer), _packed_by_degree(Q, packer)
    _check_degree_sum(max(Pd) + max(Qd))
    acc: dict = {}
    for d1, A in Pd.items():
        for d2, B in Qd.items():
            if max_degree is None or d1 + d2 <= max_degree:
                _accumulate(acc, A, B)
    return _unpack_poly(acc, packer, simplify)


def _derivative_lists(P: Poly, packer: _Packer) -> List[Dict[int, List[tuple]]]:
    """For each variable i: {degree of P's monomial: [(packed key of dP/dz_i term, coeff)]}."""
    out: List[Dict[int, List[tuple]]] = [dict() for _ in range(packer.nvars)]
    units = packer.units
    for e, c in P.items():
        d = sum(e)
        k = packer.pack(e)
        for i, a in enumerate(e):
            if a:
                out[i].setdefault(d, []).append((k - units[i], a * c))
    return out


def poisson_bracket(F: Poly, G: Poly, max_degree: Optional[int] = None,
                    simplify=None) -> Poly:
    """{F, G} = sum_k dF/dq_k dG/dp_k - dF/dp_k dG/dq_k, variables (q1, p1, q2, p2, ...).

    Terms of degree > ``max_degree`` are not formed ({F_r, G_s} has degree r + s - 2)."""
    nv = _nvars(F, G)
    if nv is None or not F or not G:
        return {}
    if nv % 2:
        raise ValueError(f"a Poisson bracket needs an even number of variables, got {nv}")
    packer = _Packer.get(nv)
    dF, dG = _derivative_lists(F, packer), _derivative_lists(G, packer)
    acc: dict = {}
    for k in range(0, nv, 2):
        # + dF/dq dG/dp  and  - dF/dp dG/dq  (the minus carried by negated F coefficients)
        for Fi, Gi, sign in ((dF[k], dG[k + 1], 1), (dF[k + 1], dG[k], -1)):
            for d1, A in Fi.items():
                if sign < 0:
                    A = [(kk, -c) for kk, c in A]
                for d2, B in Gi.items():
                    if max_degree is None or d1 + d2 - 2 <= max_degree:
                        _check_degree_sum(d1 + d2)
                        _accumulate(acc, A, B)
    return _unpack_poly(acc, packer, simplify)


#: The bracket in the complex variables (x_k, y_k) of Eq. 18 has the same form (valence 1).
poisson_bracket_complex = poisson_bracket


# --------------------------------------------------------------------------- substitution

def substitute(P: Poly, images: Sequence[Poly], max_degree: Optional[int] = None,
               simplify=None) -> Poly:
    """P(images[0], images[1], ...) with terms of degree > max_degree dropped.

    ``images[i]`` is the polynomial substituted for variable i (in any number of new
    variables).  With a truncation, the images must have no constant term (then a monomial of
    degree d contributes only from degree d on, and the truncation is exact)."""
    if not P:
        return {}
    nv_old = _nvars(P)
    if len(images) != nv_old:
        raise ValueError(f"{len(images)} images for {nv_old} variables")
    nv_new = _nvars(*images)
    if nv_new is None:                      # every image is 0
        zero_e = tuple(0 for _ in range(nv_old))
        return {(): P[zero_e]} if zero_e in P else {}
    if max_degree is not None and any(sum(e) == 0 for im in images for e in im):
        raise ValueError("truncated substitution needs images without constant terms")
    packer = _Packer.get(nv_new)
    img = [_packed_by_degree(im, packer) for im in images]
    one_key = {0: [(0, 1)]}                 # the image of the monomial 1
    memo: Dict[Exponent, Dict[int, List[tuple]]] = {tuple([0] * nv_old): one_key}

    def image_of(e: Exponent):
        r = memo.get(e)
        if r is not None:
            return r
        i = next(j for j, a in enumerate(e) if a)
        parent = e[:i] + (e[i] - 1,) + e[i + 1:]
        base = image_of(parent)
        acc: dict = {}
        for d1, A in base.items():
            for d2, B in img[i].items():
                if max_degree is None or d1 + d2 <= max_degree:
                    _accumulate(acc, A, B)
        # regroup by degree (needed by the next multiplication's truncation)
        grouped: Dict[int, List[tuple]] = {}
        for k, c in acc.items():
            grouped.setdefault(sum(packer.unpack(k)), []).append((k, c))
        memo[e] = grouped
        return grouped

    out: dict = {}
    get = out.get
    for e, c in P.items():
        if max_degree is not None and sum(e) > max_degree:
            continue
        for terms in image_of(e).values():
            for k, ci in terms:
                out[k] = get(k, 0) + c * ci
    return _unpack_poly(out, packer, simplify)


def linear_substitute(P: Poly, M: Sequence[Sequence], simplify=None) -> Poly:
    """P(z) with z = M w, i.e. old variable z_i = sum_j M[i][j] w_j (degree preserved)."""
    nv = len(M)
    images = []
    for i in range(nv):
        im = {}
        for j, m in enumerate(M[i]):
            if not (m == 0):
                e = [0] * len(M[i])
                e[j] = 1
                im[tuple(e)] = m
        images.append(im)
    return substitute(P, images, simplify=simplify)


def complexification_matrix(n: int, i_unit=1j, r=0.5 ** 0.5):
    """Rows of z_old = C w for Eq. 18 per pair: q = r (x + i y), p = r (i x + y), r = 1/sqrt 2.

    Pass the caller's constants for other coefficient types (SymPy: ``sympy.I``,
    ``1/sympy.sqrt(2)``; mpmath: ``mpmath.mpc(0, 1)``, ``mpmath.sqrt(0.5)``)."""
    zero = r - r
    C = [[zero] * (2 * n) for _ in range(2 * n)]
    for k in range(n):
        q, p = 2 * k, 2 * k + 1
        C[q][q], C[q][p] = r, i_unit * r
        C[p][q], C[p][p] = i_unit * r, r
    return C


def decomplexification_matrix(n: int, i_unit=1j, r=0.5 ** 0.5):
    """Inverse of Eq. 18 (Eq. 19): x = r (q - i p), y = r (-i q + p)."""
    zero = r - r
    C = [[zero] * (2 * n) for _ in range(2 * n)]
    for k in range(n):
        x, y = 2 * k, 2 * k + 1
        C[x][x], C[x][y] = r, -(i_unit * r)
        C[y][x], C[y][y] = -(i_unit * r), r
    return C


def complexify(P: Poly, i_unit=1j, r=0.5 ** 0.5, simplify=None) -> Poly:
    """P(q, p) written in the complex variables (x, y) of Eq. 18."""
    nv = _nvars(P)
    if nv is None:
        return {}
    return linear_substitute(P, complexification_matrix(nv // 2, i_unit, r), simplify)


def realify(P: Poly, i_unit=1j, r=0.5 ** 0.5, simplify=None) -> Poly:
    """P(x, y) written back in the real variables (q, p) (Eq. 19)."""
    nv = _nvars(P)
    if nv is None:
        return {}
    return linear_substitute(P, decomplexification_matrix(nv // 2, i_unit, r), simplify)


# --------------------------------------------------------------------------- Lie series

def _min_degree(P: Poly) -> int:
    return min(sum(e) for e in P)


def lie_series(H: Poly, G: Poly, max_degree: int, simplify=None) -> Poly:
    """exp(L_G) H = H + {H, G} + {{H, G}, G}/2! + ... truncated at ``max_degree`` (Eq. 21).

    G must have no terms of degree < 3 (so that every bracket raises the degree and the
    truncated series is finite and exact in every kept degree)."""
    H = truncate(H, max_degree)
    if not G or not H:
        return dict(H)
    if _min_degree(G) < 3:
        raise ValueError("the generator must have no terms of degree < 3 "
                         f"(lowest degree {_min_degree(G)})")
    result = dict(H)
    term = H
    j = 0
    while term:
        j += 1
        term = poisson_bracket(term, G, max_degree, simplify)
        term = {e: c / j for e, c in term.items()}
        for e, c in term.items():
            result[e] = result[e] + c if e in result else c
    return clean(result, simplify)


def apply_transform(F: Poly, generators: Sequence[Poly], max_degree: int,
                    simplify=None) -> Poly:
    """exp(L_{G_N}) ... exp(L_{G_3}) F (G_3 applied first): F o phi_3 o ... o phi_N.

    With F = H (old variables) this is H_new; with F = z_i it is the old variable z_i as a
    polynomial in the new ones."""
    for G in generators:
        F = lie_series(F, G, max_degree, simplify)
    return F


def inverse_transform(F: Poly, generators: Sequence[Poly], max_degree: int,
                      simplify=None) -> Poly:
    """exp(-L_{G_3}) ... exp(-L_{G_N}) F (G_N first): a function of the new variables written
    in the old ones (e.g. the normal-form actions i x_k y_k as functions of the old x, y)."""
    for G in reversed(list(generators)):
        F = lie_series(F, neg(G), max_degree, simplify)
    return F


def transform_coordinates(generators: Sequence[Poly], nvars: int, max_degree: int,
                          one=1, simplify=None) -> List[Poly]:
    """The old variables z_i as polynomials in the new ones, truncated at ``max_degree``."""
    return [apply_transform(coordinate(nvars, i, one), generators, max_degree, simplify)
            for i in range(nvars)]


def canonicity_defect(images: Sequence[Poly], degree_max: int, simplify=None) -> Dict:
    """{(i, j): {Z_i, Z_j} - J_ij truncated at degree ``degree_max``} for i < j.

    For a map known (truncated) up to degree N, the brackets are exact up to degree N - 1:
    pass ``degree_max = N - 1``.  J_ij = 1 for (i, j) = (2k, 2k+1), else 0."""
    out = {}
    nv = len(images)
    zero_e = tuple(0 for _ in range(_nvars(*images) or nv))
    for i in range(nv):
        for j in range(i + 1, nv):
            b = poisson_bracket(images[i], images[j], degree_max, simplify)
            if i % 2 == 0 and j == i + 1:
                b = dict(b)
                b[zero_e] = b.get(zero_e, 0) - 1
            out[(i, j)] = clean(truncate(b, degree_max), simplify)
    return out


def is_canonical(images: Sequence[Poly], degree_max: int,
                 is_zero: Callable = exact_zero, simplify=None) -> bool:
    """True when every coefficient of ``canonicity_defect`` passes ``is_zero``."""
    return all(is_zero(c) for P in canonicity_defect(images, degree_max, simplify).values()
               for c in P.values())


# --------------------------------------------------------------------------- normal form

def divisor(e: Exponent, lambdas: Sequence):
    """sum_k lambda_k (m_k - j_k) for the monomial x^j y^m = e (Eq. 29): {H2, mono} = div*mono."""
    d = 0
    for k, lam in enumerate(lambdas):
        diff = e[2 * k + 1] - e[2 * k]
        if diff:
            d = d + lam * diff
    return d


def solve_homological(Hk: Poly, lambdas: Sequence, is_zero: Callable = exact_zero):
    """(G, R) with {H2, G} = -(Hk - R), R the resonant monomials of Hk (divisor zero by
    ``is_zero``), H2 = sum lambda_k x_k y_k (Eqs. 28-30, 33)."""
    G, R = {}, {}
    for e, c in Hk.items():
        dv = divisor(e, lambdas)
        if is_zero(dv):
            R[e] = c
        else:
            G[e] = -c / dv
    return G, R


@dataclass
class NormalForm:
    """Result of ``normalise``.

    hamiltonian: H_new in the new complex variables, degrees 2..order (resonant monomials
                 only, in degrees 3..order);
    generators:  [G_3, ..., G_order] (dicts, possibly empty), in the order applied;
    resonant:    {degree: [exponent tuples kept that are not pure action monomials]};
    lambdas, order as given."""
    hamiltonian: Poly
    generators: List[Poly]
    lambdas: Tuple
    order: int
    resonant: Dict[int, List[Exponent]] = field(default_factory=dict)


def normalise(H: Poly, lambdas: Sequence, order: int, is_zero: Callable = exact_zero,
              simplify=None) -> NormalForm:
    """Birkhoff/Lie-Hori normal form of H to degree ``order`` by successive Lie transforms.

    H is a polynomial in the complex variables (x1, y1, x2, y2, ...) whose degree-2 part is
    sum_k lambda_k x_k y_k (checked with ``is_zero`` on the differences, then replaced by it
    exactly); it must have no terms of degree 0 or 1.  ``is_zero(divisor)`` decides resonance
    (default: exact zero).  ``simplify`` is applied to every coefficient after each bracket
    (e.g. ``sympy.expand`` or ``sympy.cancel`` to control expression swell)."""
    if order < 2:
        raise ValueError(f"order must be >= 2, got {order}")
    n = len(lambdas)
    nv = _nvars(H)
    if nv is not None and nv != 2 * n:
        raise ValueError(f"H has {nv} variables but {n} frequencies were given")
    H = truncate(H, order)
    low = [e for e in H if sum(e) < 2]
    if low:
        raise ValueError(f"H has a term of degree {sum(low[0])}: {low[0]} "
                         "(the origin must be an equilibrium, constants removed)")
    H2_exact = {}
    for k, lam in enumerate(lambdas):
        e = [0] * (2 * n)
        e[2 * k] = e[2 * k + 1] = 1
        H2_exact[tuple(e)] = lam
    for e, c in homogeneous_part(H, 2).items():
        if not is_zero(c - H2_exact.get(e, 0)):
            raise ValueError(f"degree-2 part is not sum lambda_k x_k y_k: coefficient of {e} "
                             f"is {c}, expected {H2_exact.get(e, 0)}")
    for e in H2_exact:
        if e not in H:
            raise ValueError(f"degree-2 part lacks the term {e} (lambda)")
    H = {e: c for e, c in H.items() if sum(e) > 2}
    H.update(H2_exact)

    generators, resonant = [], {}
    for k in range(3, order + 1):
        Hk = homogeneous_part(H, k)
        G, R = solve_homological(Hk, lambdas, is_zero)
        resonant[k] = [e for e in R if any(e[2 * i] != e[2 * i + 1] for i in range(n))]
        if G:
            H = lie_series(H, G, order, simplify)
        # degree k is exactly R now (see module docstring: exactness enforced)
        H = {e: c for e, c in H.items() if sum(e) != k}
        H.update(clean(R))
        generators.append(G)
    return NormalForm(hamiltonian=H, generators=generators, lambdas=tuple(lambdas),
                      order=order, resonant=resonant)
