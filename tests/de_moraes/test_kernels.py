"""Generated de Moraes kernels (numpy and C) against the 50-digit reference (the derived Fourier
series and its mpmath derivatives, tests/de_moraes/reference.py), and C == numpy bit for bit.

Points: a satellite of the paper's M type in SI units (Section 7: A = B = 3.9499e5 kg m^2,
C = 1.0307e5 kg m^2, a = 6959.64 km, e = 0.0167, i = 31.70 deg, mu = 3.986004418e14 m^3/s^2,
L2 of the order of A n) with A != B perturbed so that the (A - B) part is exercised, and a
nondimensional point.  Errors are relative to the largest component of each output (the
natural scale: the components of a derivative tensor differ by powers of L2)."""
import ctypes
import math

import mpmath as mp
import numpy as np
import pytest

from derive.de_moraes import kernels as K
from runtime.ckernels import CFrontEnd
from runtime.kernel_manifest import kernels
from runtime.loader import load_c_library
from tests.de_moraes import reference as ref

MU = 3.986004418e14
N_MEAN = math.sqrt(MU / 6959.64e3 ** 3)
POINTS = [
    # L1, L2, L3, l1, l2, l3, l, g, h, a, e, i, A, B, C, mu
    (-120.0, 3.9499e5 * N_MEAN, 190.0, 0.4, 0.785, -0.55, 0.0, 0.3, 0.2, 6959.64e3, 0.0167,
     math.radians(31.70), 3.9499e5, 3.8e5, 1.0307e5, MU),
    (0.31, 1.2, -0.45, 1.1, -0.7, 2.3, 0.9, -1.3, 0.5, 1.3, 0.05, 0.8, 1.0, 1.3, 1.7, 2.0),
]
KERNELS = ["gravity_gradient_F1", "hamiltonian", "equations_of_motion", "hessian", "derivatives3", "derivatives4"]
#: bound: measured x 4.3 -- maximum errors relative to the output scale (AVX-512, AVX2, noAVX2
#: alike): F1 2.3e-15, F 3.8e-16, equations of motion 9.5e-16, Hessian 6.3e-16, 3rd derivatives
#: 9.3e-16, 4th 7.5e-16
BOUND = 1e-14


def _outputs(py, name, p):
    out = getattr(py, name)(*p)
    return np.atleast_1d(np.array(out, dtype=float)).ravel()


def _reference(name, p):
    with mp.workdps(ref.DPS):
        if name == "gravity_gradient_F1":
            return [ref.F(p, kinetic=False)]
        if name == "hamiltonian":
            return [ref.F(p)]
        if name == "equations_of_motion":
            out = []
            for ang, mom in ((0, 1), (2, 3), (4, 5)):
                dL = [0] * 6
                dL[mom] = 1
                dl = [0] * 6
                dl[ang] = 1
                out += [ref.derivative(p, dL), -ref.derivative(p, dl)]
            return out
        if name == "hessian":
            out = []
            for r_ in (2, 3, 4, 5):
                for c_ in (2, 3, 4, 5):
                    o = [0] * 6
                    o[r_] += 1
                    o[c_] += 1
                    out.append(ref.derivative(p, o))
            return out
        order = int(name[-1])
        from derive.de_moraes.derivatives import multi_indices
        return [ref.derivative(p, alpha) for alpha in multi_indices(order, K.REDUCED)]


@pytest.mark.parametrize("name", KERNELS)
def test_numpy_kernel_against_50_digit_reference(dm_py, name):
    worst = 0.0
    for p in POINTS:
        got = _outputs(dm_py, name, p)
        want = [float(x) for x in _reference(name, p)]
        scale = max(abs(x) for x in want)
        err = max(abs(gv - wv) for gv, wv in zip(got, want)) / scale
        worst = max(worst, err)
    print(f"{name}: max error / scale = {worst:.2e}")
    assert worst < BOUND


def _c_call(lib, name, p, nout):
    """The C kernel ``name`` through the manifest-typed front end (runtime.ckernels)."""
    out = np.asarray(getattr(CFrontEnd("de_moraes", lib, kernels("de_moraes")), name)(*p), dtype=float).ravel()
    assert out.shape == (nout,)          # a matrix (the Hessian) row-major, as the numpy side
    return out


@pytest.fixture(scope="module")
def dm_c():
    return load_c_library("de_moraes")


@pytest.mark.parametrize("name", KERNELS)
def test_c_equals_numpy_bitwise(dm_py, dm_c, name):
    rng = np.random.default_rng(7)
    for p in POINTS + [tuple(q * (1 + 0.01 * rng.standard_normal()) if j not in (3, 4, 5, 6, 7, 8) else q
                             for j, q in enumerate(POINTS[1])) for _ in range(5)]:
        py = _outputs(dm_py, name, p)
        c = _c_call(dm_c, name, p, py.size)
        assert np.array_equal(c, py), (name, np.max(np.abs(c - py)))


def _random_nf_input(rng):
    a1, a2 = rng.uniform(0.6, 1.0), -rng.uniform(0.15, 0.3)
    h3 = rng.uniform(-1, 1, 20)
    h4 = rng.uniform(-1, 1, 35)
    return a1, a2, h3, h4


def test_normal_form4_kernel_against_the_numeric_normaliser(dm_py, dm_c):
    """normal_form4 (the closed form of (24)-(30) for generic H3, H4) against
    runtime.normal_form.kovalev_savchenko (the general Lie-Hori normaliser) on random inputs in
    real symplectic normal coordinates; and C == numpy."""
    from derive.core import quartic_normal_form as NF
    from runtime.normal_form import kovalev_savchenko
    rng = np.random.default_rng(11)
    dp = ctypes.POINTER(ctypes.c_double)
    fn = CFrontEnd("de_moraes", dm_c, kernels("de_moraes")).normal_form4.raw     # typed from kernels.json
    worst = 0.0
    for _ in range(10):
        a1, a2, h3, h4 = _random_nf_input(rng)
        taylor = {(2, 0, 0, 0): a1 / 2, (0, 2, 0, 0): a1 / 2, (0, 0, 2, 0): abs(a2) / 2 * np.sign(a2),
                  (0, 0, 0, 2): a2 / 2}
        taylor.update(dict(zip(NF.CUBIC, h3)))
        taylor.update(dict(zip(NF.QUARTIC, h4)))
        ks = kovalev_savchenko(taylor, order=4)
        b11, b12, b22, D0 = (float(x) for x in dm_py.normal_form4(a1, a2, h3, h4))
        # the numeric normaliser orders the modes by frequency (omega1 >= omega2): here |a1| > |a2|
        # bound: model, 9 u: the frequencies from the invariants of J P (trace, determinant,
        # quadratic formula, square roots; runtime.normal_form._eigenvalues) -- measured 1.5e-16
        assert ks.alpha[0] == pytest.approx(a1, rel=1e-15, abs=0)
        assert ks.alpha[1] == pytest.approx(a2, rel=1e-15, abs=0)       # bound: model (above)
        want = (ks.beta[0][0], ks.beta[0][1], ks.beta[1][1], ks.D0)
        scale = max(abs(x) for x in want)
        worst = max(worst, max(abs(g_ - w_) for g_, w_ in zip((b11, b12, b22, D0), want)) / scale)
        out = np.zeros(4)
        fn(a1, a2, np.ascontiguousarray(h3).ctypes.data_as(dp), np.ascontiguousarray(h4).ctypes.data_as(dp),
           out.ctypes.data_as(dp))
        assert np.array_equal(out, np.array([b11, b12, b22, D0]))   # exact: C == numpy scalar path (same libm, order)
    print(f"normal_form4 vs normaliser: max error / scale = {worst:.2e}")
    assert worst < 1e-14       # bound: measured 2.2e-15 (AVX-512, AVX2, noAVX2) x 4.5
