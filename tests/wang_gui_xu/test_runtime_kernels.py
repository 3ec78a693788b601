"""Tests of runtime/ against the generated kernels (generated/python, generated/c).

These fail (FileNotFoundError "run `make derive`") until generated/ exists - by design,
no importorskip.  Every expected value names its source: closed form, the paper
(/work/shared/seeds/wang_gui_xu_j2.txt), or an independent computation.
"""
import csv

import mpmath
import numpy as np
import pytest

from runtime.wang_gui_xu import constants as C
from runtime.wang_gui_xu.inertia import inertia_from_sigmas, physical_mask
from runtime.wang_gui_xu.ckernels import load_c, load_python
from runtime.wang_gui_xu.maps import cell_centres, stability_map, stable_fraction_table
from runtime.wang_gui_xu.orbit import solve_Re

MU, OMEGA, AE = C.GM1, C.OMEGA_E, C.A_E
FIGS = sorted(C.FIGURES)
U = 2.0 ** -53          # unit roundoff of IEEE double


@pytest.fixture(scope="module")
def py():
    return load_python()


@pytest.fixture(scope="module")
def ck():
    return load_c()


def _grid(n):
    ax = cell_centres(n)
    return np.meshgrid(ax, ax, indexing="ij")


# ---------------------------------------------------------------- the kernels themselves

def test_python_module_interface(py):
    for name in ("omega_e_squared", "char_coeffs", "equilibrium_char_coeffs", "linearly_stable",
                 "classical_stable", "lagrange_region", "debra_delp_region"):
        assert callable(getattr(py, name)), name


def omega_e_squared_model(mu, Re, eps, m, Ixx, Iyy, Izz):
    """Error model of the generated omega_e_squared (+ - * / only, see its source):
    n2 = mu/(Re Re Re), L2inv = 1/(Re Re m), e = eps/(Re Re),
    0.5 n2 (3 L2inv (-2 Ixx + Iyy + Izz) + 3 e + 2): the longest path from an input to the result
    has 13 roundings (3 in n2, 3 in L2inv, 1 for 3 L2inv, 2 in the sum of the moments, 1 product,
    2 additions, the final product), so |computed - exact| <= gamma_13 times the sum of the
    absolute values of the expanded terms (Higham, Accuracy and Stability of Numerical
    Algorithms, ch. 3)."""
    g13 = 13 * U / (1 - 13 * U)
    return g13 * (mu / Re**3 + 1.5 * mu * (2 * abs(Ixx) + abs(Iyy) + abs(Izz)) / (m * Re**5)
                  + 1.5 * mu * abs(eps) / Re**5)


def test_omega_e_squared_is_eq17(py):
    # Closed form, Eq. (17): mu/Re^3 + 3 mu/(2 Re^5) ((-2 Ixx + Iyy + Izz)/m + eps), at 50 digits.
    Re = np.array([6.5e6, 7.2e6, 4.2e7])
    eps, m, Ixx, Iyy, Izz = C.eps_of_J2(0.2), 2.0, 1e12, 1.3e12, 1.9e12
    got = py.omega_e_squared(MU, Re, eps, m, Ixx, Iyy, Izz)
    for i in range(3):
        with mpmath.workdps(50):
            mu_, R_, e_, m_, a, b, c = (mpmath.mpf(float(v)) for v in (MU, Re[i], eps, m, Ixx, Iyy, Izz))
            want = mu_ / R_**3 + 3 * mu_ / (2 * R_**5) * ((-2 * a + b + c) / m_ + e_)
            err = float(abs(mpmath.mpf(float(got[i])) - want))
        # bound: model omega_e_squared_model (1.5e-15 relative here); measured <= 2.1e-16
        # relative, <= 0.14 of the model (AVX2, noAVX2: + - * / only, identical)
        assert err <= omega_e_squared_model(MU, Re[i], eps, m, Ixx, Iyy, Izz)


def test_equilibrium_coeffs_are_coeffs_at_eq17_omega(py):
    # Definition: equilibrium_char_coeffs = char_coeffs with Omega^2 from Eq. (17).  The
    # Appendix form cancels at the equilibrium by ~ Ixx/(m Re^2) (~1e-2 here, so ~1e-14
    # relative noise); a large body keeps the comparison meaningful (measured 7.4e-15).
    Ixx, Iyy, Izz = inertia_from_sigmas(5e11, 0.4, 0.7)
    Re = 7.1e6
    eps = C.eps_of_J2(0.5)
    Om = np.sqrt(py.omega_e_squared(MU, Re, eps, 1.0, Ixx, Iyy, Izz))
    a = py.equilibrium_char_coeffs(MU, Re, eps, 1.0, Ixx, Iyy, Izz)
    b = py.char_coeffs(MU, Om, Re, eps, 1.0, Ixx, Iyy, Izz)
    # bound: measured 7.4e-15 (AVX-512), 7.4e-15 (AVX2), 7.4e-15 (noAVX2) x 4
    np.testing.assert_allclose(np.array(a, float), np.array(b, float), rtol=3e-14)


def test_linearly_stable_broadcasts(py):
    sx, sy = _grid(11)
    Ixx, Iyy, Izz = inertia_from_sigmas(5e3, sx, sy)
    Re = solve_Re(MU, OMEGA, 0.0, 1.0, Ixx, Iyy, Izz)
    out = np.asarray(py.linearly_stable(MU, Re, 0.0, 1.0, Ixx, Iyy, Izz))
    assert out.shape == (11, 11) and out.dtype == bool


def _classical_independent(sx, sy):
    """Corrected Eq. (45), written out here: sigma_y > sigma_x, sigma_x sigma_y > 0,
    1 + 3 sigma_y + sigma_x sigma_y > 4 sqrt(sigma_x sigma_y)."""
    p = sx * sy
    with np.errstate(invalid="ignore"):
        return (sy > sx) & (p > 0) & (1 + 3 * sy + p > 4 * np.sqrt(np.where(p > 0, p, 0.0)))


def test_classical_region_eq45(py):
    sx, sy = _grid(401)
    cl = np.asarray(py.classical_stable(sx, sy), bool)
    lag = np.asarray(py.lagrange_region(sx, sy), bool)
    deb = np.asarray(py.debra_delp_region(sx, sy), bool)
    np.testing.assert_array_equal(cl, _classical_independent(sx, sy))
    np.testing.assert_array_equal(cl, lag | deb)
    assert not (lag & deb).any()
    assert ((sx[lag] > 0) & (sy[lag] > 0)).all() and ((sx[deb] < 0) & (sy[deb] < 0)).all()
    # Paper after (45): Lagrange region = the triangle 0 < sigma_x < sigma_y (< 1)
    np.testing.assert_array_equal(lag, (sx > 0) & (sy > sx))
    assert deb.any()


def test_c_scalar_functions_match_python(py, ck):
    # The same formulas printed in two languages (numpy vs C) from the same expressions in the
    # same operation order (a check of the printers and the C build, not of the derivation,
    # which is checked against independent references elsewhere): bitwise equal at all 50 points for
    # omega_e_squared, char_coeffs (Appendix form, Omega free, compared at an Omega away from
    # the equilibrium, 1.3 x Keplerian, where its terms do not cancel) and
    # equilibrium_char_coeffs (derive/wang_gui_xu/kernels.py, double-double factors), so
    # asserted bitwise (as tests/test_all_kernels.py does for the batch forms).  (For the record: the Appendix form
    # evaluated *at* the equilibrium loses ~ -log10(Ixx/(m Re^2)) digits - measured against
    # 60-digit mpmath 1e-7 relative at Ixx/m = 5e3, 4e-11 at 5e7 - so it is not compared there.)
    rng = np.random.default_rng(1)
    for _ in range(50):
        J2 = rng.choice(C.J2_VALUES)
        a = rng.choice(C.IXX_OVER_M_VALUES)
        sx, sy = rng.uniform(-0.99, 0.99, 2)
        Ixx, Iyy, Izz = (float(v) for v in inertia_from_sigmas(a, sx, sy, m=2.0))
        eps = C.eps_of_J2(J2)
        Re = float(solve_Re(MU, OMEGA, eps, 2.0, Ixx, Iyy, Izz))
        args = (MU, Re, eps, 2.0, Ixx, Iyy, Izz)
        # exact: the generated C and numpy kernels are + - * / only (no libm call), in the same
        # order, compiled with -ffp-contract=off (no FMA): the same correctly rounded operations
        assert ck.omega_e_squared(*args) == float(py.omega_e_squared(*args))
        Om = 1.3 * np.sqrt(MU / Re**3)
        # exact: (the same reason)
        np.testing.assert_array_equal(ck.char_coeffs(MU, Om, *args[1:]),
                                      np.array(py.char_coeffs(MU, Om, *args[1:]), float))
        # exact: (the same reason)
        np.testing.assert_array_equal(ck.equilibrium_char_coeffs(*args),
                                      np.array(py.equilibrium_char_coeffs(*args), float))
        assert ck.linearly_stable(*args) == bool(py.linearly_stable(*args))
        assert ck.linearly_stable_n(*args).item() == ck.linearly_stable(*args)


# ---------------------------------------------------------------- maps

@pytest.fixture(scope="module")
def maps41(py):
    return {fig: stability_map(*C.FIGURES[fig], n=41, backend=py) for fig in FIGS}


def test_stable_fraction_in_unit_interval(maps41):
    assert sorted(maps41) == FIGS
    for fig, m in maps41.items():
        # bound: closed form, fractions of counts lie in [0, 1]
        assert 0.0 <= m.stable_fraction <= 1.0, fig
        # bound: (the same closed form)
        assert 0.0 <= m.classical_fraction <= 1.0 and 0.0 <= m.agreement_with_classical <= 1.0
        assert m.counts["physical"] == 41 * 41      # inertia.py: open square all physical
        assert m.counts["no_root"] == 0             # K >= -Ixx/m + eps > K_crit for (41), (43)
        assert m.figure == fig


def test_nonphysical_never_stable_nor_evaluated(py):
    # A range wider than (44) has non-physical points (|sigma| > 1, inertia.py); a spy
    # backend checks the kernel only ever sees physical moments.
    seen = []

    class Spy:
        classical_stable = staticmethod(py.classical_stable)
        lagrange_region = staticmethod(py.lagrange_region)
        debra_delp_region = staticmethod(py.debra_delp_region)

        @staticmethod
        def linearly_stable(mu, Re, eps, m, Ixx, Iyy, Izz):
            seen.append(physical_mask(Ixx, Iyy, Izz).all() and np.isfinite(Re).all())
            return py.linearly_stable(mu, Re, eps, m, Ixx, Iyy, Izz)

    for J2, a in ((0.5, 5e11), (0.0, 5e3)):
        seen.clear()                             # each case must call the kernel itself
        m = stability_map(J2, a, n=41, backend=Spy(), sigma_range=(-1.6, 1.6))
        assert (~m.physical).sum() > 0
        assert not (m.stable & ~m.physical).any()
        assert seen and all(seen)


def test_c_and_python_maps_identical_41(maps41, ck):
    # Same criterion in two languages -> identical maps (brief).  Points on the degenerate
    # lines sigma_x = 0 (Izz = Iyy), sigma_y = 0 (Izz = Ixx), sigma_x = sigma_y (Ixx = Iyy),
    # which odd cell-centre grids contain, are marginal: a mismatch there means the two
    # kernels round differently; the message says where.
    assert sum(m.counts["stable"] for m in maps41.values()) > 0        # not all-False maps
    for fig, mp_ in maps41.items():
        mc = stability_map(*C.FIGURES[fig], n=41, backend=ck)
        bad = mp_.stable != mc.stable
        if bad.any():
            sx, sy = mp_.sigma_x[bad], mp_.sigma_y[bad]
            degenerate = (sx == 0) | (sy == 0) | (sx == sy)
            pytest.fail(f"Figure {fig}: {bad.sum()} points differ, {degenerate.sum()} on "
                        f"degenerate lines; first (sigma_x, sigma_y) = {list(zip(sx, sy))[:5]}")


def test_stable_fraction_table_rows(py):
    rows = stable_fraction_table(n=11, backend=py)
    assert [r["figure"] for r in rows] == FIGS
    assert [(r["J2"], r["Ixx_over_m"]) for r in rows] == [C.FIGURES[f] for f in FIGS]


# ---------------------------------------------------------------- the paper's statements
# "Some Discussions on the Linear Stability" (a)-(c), quoted in runtime.wang_gui_xu.constants.  These
# test the derivation through the runtime; grid n = 81 (off-diagonal, strict quadrants).

@pytest.fixture(scope="module")
def maps81(py):
    return {fig: stability_map(*C.FIGURES[fig], n=81, backend=py) for fig in FIGS}


def _q(m, which):
    sx, sy = m.sigma_x, m.sigma_y
    sel = {1: (sx > 0) & (sy > 0), 3: (sx < 0) & (sy < 0), 24: sx * sy < 0}[which]
    return int((m.stable & sel).sum())


def test_paper_a_two_regions_first_and_third_quadrant(maps81):
    # (a): stable regions lie in the first and third quadrants.
    for fig, m in maps81.items():
        assert _q(m, 24) == 0, fig


def test_paper_a_J2_minus_02(maps81):
    # (a): J2 = -0.2: no stable region for the small bodies (Figures 15, 16); for
    # Ixx/m = 5e11 (Figure 17) only the Lagrange analogue, first quadrant.
    assert maps81[15].counts["stable"] == 0 and maps81[16].counts["stable"] == 0
    assert _q(maps81[17], 1) > 0 and _q(maps81[17], 3) == 0


def test_paper_b_c_small_bodies_lagrange_exact(maps81):
    # (b), (c): for Ixx/m = 5e3, 5e7 (J2 != -0.2) the first-quadrant region "is actually
    # the Lagrange region".  Compared off the diagonal sigma_x = sigma_y (marginal line).
    for fig in (3, 4, 6, 7, 9, 10, 12, 13):
        m = maps81[fig]
        sel = (m.sigma_x > 0) & (m.sigma_y > 0) & (m.sigma_x != m.sigma_y)
        agree = np.mean(m.stable[sel] == m.lagrange[sel])
        print(f"fig {fig}: agreement with the Lagrange region {agree:.6f}")
        assert m.lagrange[sel].any()             # not vacuous: the region is there to agree with
        # exact: a fraction of agreeing verdicts (counts, no rounding): every point agrees
        assert agree == 1.0, (fig, agree)


def test_paper_b_c_large_bodies_lagrange_reduced(maps81):
    # (b) + Conclusion: for Ixx/m = 5e11 the Lagrange analogue is reduced by a triangle
    # that expands as J2 increases; (c): "shrunk by the influence of J2".
    q1 = {f: _q(maps81[f], 1) for f in (5, 8, 11, 14)}
    small = {f: _q(maps81[f - 1], 1) for f in (5, 8, 11, 14)}        # same J2, 5e7
    for f in q1:
        assert q1[f] < small[f], (f, q1[f], small[f])
    assert q1[5] < q1[8] < q1[11] < q1[14], q1                         # J2 = 0.5 ... -0.18


def test_paper_c_debra_delp_analogue_expands_with_J2(maps81):
    # (c): as J2 increases from -0.18 to 0.5 the third-quadrant region expands and crosses
    # the DeBra-Delp boundary at J2 = 0 (J2 > 0: larger than region II; -0.18: smaller).
    for j, a in enumerate(C.IXX_OVER_M_VALUES):
        figs = [C.figure_number(J2, a) for J2 in (-0.18, 0.0, 0.2, 0.5)]
        q3 = [_q(maps81[f], 3) for f in figs]
        assert q3 == sorted(q3) and q3[0] < q3[-1], (a, q3)
        nDD = int(maps81[figs[0]].debra_delp.sum())
        assert q3[0] < nDD < q3[2], (a, q3, nDD)


def test_paper_b_figure14_debra_delp_reduced(maps81):
    # (b): "In the case of J2 = -0.18, also the ... analogue of the DeBra-Delp region, is
    # reduced by the large characteristic dimension ..., as shown by Figure (14)."
    assert _q(maps81[14], 3) < _q(maps81[13], 3)


# ---------------------------------------------------------------- figures CLI

def test_figures_cli_smoke_and_deterministic(tmp_path, capsys):
    """All figures, the overview and the table; a second run of two figures gives the same bytes
    (deterministic PNG writer: runtime.figure_style)."""
    from runtime.wang_gui_xu.figures import main
    assert main(["--out", str(tmp_path / "a"), "--n", "15", "--n-fine", "101"]) == 0
    assert main(["--out", str(tmp_path / "b"), "--n", "15", "--n-fine", "101", "--figures", "17", "3"]) == 0
    names = sorted(p.name for p in (tmp_path / "a").iterdir())
    assert names == sorted([f"fig{f:02d}.png" for f in FIGS] + ["overview.png", "stable_fraction.csv"])
    assert sorted(p.name for p in (tmp_path / "b").iterdir()) == ["fig03.png", "fig17.png", "stable_fraction.csv"]
    for name in ("fig03.png", "fig17.png"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    rows_b = list(csv.DictReader(open(tmp_path / "b" / "stable_fraction.csv")))
    rows_a = {r["figure"]: r for r in csv.DictReader(open(tmp_path / "a" / "stable_fraction.csv"))}
    assert [r["figure"] for r in rows_b] == ["3", "17"] and all(r == rows_a[r["figure"]] for r in rows_b)
    rows = list(csv.DictReader(open(tmp_path / "a" / "stable_fraction.csv")))
    assert [int(r["figure"]) for r in rows] == FIGS
    assert all(0 <= float(r["stable_fraction"]) <= 1 for r in rows)
    assert "fig17" in capsys.readouterr().out
