"""Figures 1-4 of Barkin & Elipe (1994) (runtime/barkin_elipe/figures.py): files, and the roots and
stability flags behind them checked against the closed forms printed in Sections 3-4.

Paper: /work/shared/seeds/barkin_elipe_1994.txt.  The data come from the generated kernels
(restricted3/4, restricted3/4_reduced); the expectations below are the paper's closed forms,
typed here independently on purpose (this file is the check, not the computation).
"""
import math

import numpy as np
import pytest

from runtime.barkin_elipe import figures as bf

N = 41          # parameter values per family: c step 0.2, cc step 0.2, phi step 2 pi / 40
N_ROOT = 512    # root-search angles
U = 2.0 ** -53  # unit roundoff of IEEE double
#: find_stationary's brentq tolerances (xtol = 1e-15, rtol = 4 * finfo(float).eps = 8u): scipy
#: documents |x - x0| <= xtol + rtol |x0| for the returned x and a sign change x0 of the function
XTOL, RTOL = 1e-15, 8 * U
#: Roots matching a closed-form root (every other root is >= 0.226 away, measured).
# bound: measured 7.1e-15 (AVX-512 machine), 7.1e-15 (AVX2), 7.1e-15 (noAVX2) x 4 = 2.8e-14; it
# also covers the model root_error of the simple roots among them (<= 2.5e-14, at c = 3.2, next
# to the bifurcation).  The measured worst is the triple root psi = +-pi/2 at the pitchfork
# cc = -2, where E4 = -56 sin 2psi - 28 sin 4psi is exactly 0.0 in double within ~5e-9 of +-pi/2
# (sin x rounds to x there): brentq returns the first point of that plateau it evaluates, which
# no model bounds (deterministic, but not guaranteed to stay within TOL_ROOT)
TOL_ROOT = 3e-14
#: Parameter distance from a bifurcation value below which the flag is not checked.
# bound: decision threshold: the grid values (linspace, step 0.2) are the bifurcation values
# -1, 3, +-2 to <= 4.4e-15 (linspace's rounding) or >= 0.2 away from them
BIF = 1e-6

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def figs(tmp_path_factory):
    out = tmp_path_factory.mktemp("be_figures")
    return out, bf.make_figures(out, n=N, n_root=N_ROOT, verbose=False)


def _near(x, v):
    """|x - v| on the circle."""
    return np.abs(np.mod(x - v + math.pi, 2 * math.pi) - math.pi)


def eval_error(terms):
    """Error model of a generated existence function sum_j a_j trig(arg_j) evaluated in double
    (<= 4 terms): each trig value within 1 ulp (2u, glibc's sin/cos), its argument rounded (an
    absolute error <= argerr_j of the value), <= 2 roundings of each product and <= 3 of the sum:
    |error| <= sum_j |a_j| (7u + argerr_j).  terms: [(|a_j|, argerr_j)] (arrays broadcast)."""
    return sum(a * (7 * U + e) for a, e in terms)


def root_error(x, slope, eval_err):
    """Error model of a root x from find_stationary: brentq's guarantee XTOL + RTOL |x| for a sign
    change of the computed function, which lies within eval_err/|slope| of the true root."""
    assert np.all(slope != 0), x                   # simple roots only
    return XTOL + RTOL * np.abs(x) + eval_err / np.abs(slope)


def test_files_written(figs):
    out, data = figs
    assert set(data) == set(bf.FIGURE_KEYS)
    for key in bf.FIGURE_KEYS:
        p = out / bf.png_name(key)
        assert p.is_file() and data[key].png == p
        raw = p.read_bytes()
        assert raw[:8] == PNG_SIGNATURE and len(raw) > 10_000, key
    rows = (out / bf.SUMMARY_NAME).read_text().splitlines()
    assert rows[0] == "figure,points,stable_fraction"
    assert [r.split(",")[0] for r in rows[1:]] == list(bf.FIGURE_KEYS)
    for r in rows[1:]:
        key, pts, frac = r.split(",")
        assert int(pts) == data[key].n_points > 0
        # bound: rounding of a printed value: f"{x:.6f}" is within half a unit of the 6th decimal
        # (5e-7), plus the doubles of both sides (<= 2.2e-16)
        assert abs(float(frac) - data[key].stable_fraction) <= 5e-7 + 2.2e-16


def test_data_consistent(figs):
    _, data = figs
    for d in data.values():
        assert d.param.shape == d.root.shape == d.stable.shape == d.margin.shape
        assert np.array_equal(d.stable, d.margin > 0)
        assert np.all((d.root >= d.root_lo) & (d.root < d.root_lo + 2 * math.pi))


def test_fig1_third_harmonics_two_planes(figs):
    # Section 3.2 (S31 = S33 = 0): existence sin psi (3 - c - 4 sin^2 psi) = 0, stability
    # cos psi (3 - c - 12 sin^2 psi) > 0; the stability form holds for C33 > 0 (REPORT.md
    # be:sec3.2-stability, hidden assumption), and make_figures uses C33 = 1.
    # Table 3.1: psi = 0 stable iff c < 3, psi = pi stable iff c > 3.
    d = figs[1]["fig1"]
    c, psi, st = d.param, d.root, d.stable
    assert np.unique(c).size == N
    n_extra = 0
    for cv in np.unique(c):
        m = c == cv
        r, s = psi[m], st[m]
        z = _near(r, 0.0) < TOL_ROOT                        # bound: TOL_ROOT (above)
        p = _near(r, math.pi) < TOL_ROOT                    # bound: TOL_ROOT (above)
        assert z.sum() == 1 and p.sum() == 1, cv          # psi = 0, pi exist for every c
        # bound: closed form, Table 3.1: the bifurcation value c = 3 (the flag is not checked
        # within BIF of it)
        if abs(cv - 3.0) > BIF:
            assert bool(s[z][0]) == (cv < 3.0), cv        # bound: closed form (Table 3.1)
            assert bool(s[p][0]) == (cv > 3.0), cv        # bound: closed form (Table 3.1)
        extra = ~(z | p)
        if extra.any():
            n_extra += extra.sum()
            # sin psi = +-(1/2) sqrt(3 - c), only for -1 <= c <= 3 (Section 3.2).
            # bound: closed form, with the decision margin 1e-12 between the grid's rounding
            # (<= 4.4e-15) and its step 0.2
            assert -1.0 - 1e-12 <= cv <= 3.0 + 1e-12, cv
            # bound: model, d(sin^2 psi)/dpsi = sin 2psi times root_error (E3 = 30 c sin psi -
            # 30 sin 3psi, the argument 3 psi rounded), + the test's sin^2 and (3 - c)/4 (<= 6u)
            # and C31 = 30 c rounded (|c| u/4); measured 7.8e-16 (AVX-512 machine), 7.8e-16
            # (AVX2, noAVX2), <= 0.23 of the bound
            x = r[extra]
            slope = 30 * (cv * np.cos(x) - 3 * np.cos(3 * x))      # dE3/dpsi, typed here
            err = eval_error([(30 * abs(cv), 0.0), (30.0, 3 * np.abs(x) * U)])
            tol = np.abs(np.sin(2 * x)) * root_error(x, slope, err) + (6 + abs(cv) / 4) * U
            assert np.all(np.abs(np.sin(x) ** 2 - (3.0 - cv) / 4.0) <= tol), cv   # bound: model (above)
            # substituting sin^2 psi = (3 - c)/4 in the stability condition gives
            # -2 (3 - c) cos psi > 0: stable iff cos psi < 0 (derived from Section 3.2)
            assert np.array_equal(s[extra], np.cos(x) < 0.0), cv   # bound: closed form (the sign)
        # bound: closed form, away (>= 0.1) from the fold c = -1 and the pitchfork c = 3
        if -0.9 <= cv <= 2.9:
            assert extra.sum() == 4, cv
    assert n_extra > 0


def test_fig3_fourth_harmonics_two_planes(figs):
    # Section 4.2 (S42 = S44 = 0, cc = C42/(28 C44)), Eq. (11): existence
    # sin 2psi (cc - 2 cos 2psi) = 0; "psi = 0, +-pi are stable for cc < 2, and psi = +-pi/2
    # are stable for cc > -2"; "cos 2psi = cc/2 ... always unstable".  (11) holds for C44 > 0
    # (REPORT.md be:tab4.1-*-stability: Table 4.1 has the opposite sign); C44 = 1 here.
    d = figs[1]["fig3"]
    cc, psi, st = d.param, d.root, d.stable
    assert np.unique(cc).size == N
    n_extra = 0
    for cv in np.unique(cc):
        m = cc == cv
        r, s = psi[m], st[m]
        # bound: TOL_ROOT (above)
        lag = {v: _near(r, v) < TOL_ROOT for v in (0.0, math.pi / 2, math.pi, -math.pi / 2)}
        for v, mk in lag.items():
            assert mk.sum() == 1, (cv, v)
        # bound: closed form, Section 4.2: the bifurcation values cc = 2 (psi = 0, pi) and
        # cc = -2 (psi = +-pi/2) (the flag is not checked within BIF of them)
        if abs(cv - 2.0) > BIF:
            assert bool(s[lag[0.0]][0]) == (cv < 2.0), cv               # bound: closed form
            assert bool(s[lag[math.pi]][0]) == (cv < 2.0), cv           # bound: closed form
        if abs(cv + 2.0) > BIF:
            assert bool(s[lag[math.pi / 2]][0]) == (cv > -2.0), cv      # bound: closed form
            assert bool(s[lag[-math.pi / 2]][0]) == (cv > -2.0), cv     # bound: closed form
        extra = ~np.logical_or.reduce(list(lag.values()))
        if extra.any():
            n_extra += extra.sum()
            # bound: closed form (|cc| <= 2), with the decision margin 1e-12 between the grid's
            # rounding (<= 4.4e-15) and its step 0.2
            assert abs(cv) <= 2.0 + 1e-12, cv
            # bound: model, d(cos 2psi)/dpsi = -2 sin 2psi times root_error (E4 = 28 cc sin 2psi
            # - 28 sin 4psi, the arguments 2 psi, 4 psi exact), + the test's cos 2psi - cc/2
            # (<= 3u) and C42 = 28 cc rounded (|cc| u/2); measured 1.3e-15 (AVX-512 machine),
            # 1.28e-15 (AVX2, noAVX2), <= 0.22 of the bound
            x = r[extra]
            slope = 28 * (2 * cv * np.cos(2 * x) - 4 * np.cos(4 * x))   # dE4/dpsi, typed here
            err = eval_error([(28 * abs(cv), 0.0), (28.0, 0.0)])
            tol = 2 * np.abs(np.sin(2 * x)) * root_error(x, slope, err) + (3 + abs(cv) / 2) * U
            assert np.all(np.abs(np.cos(2 * x) - cv / 2.0) <= tol), cv   # bound: model (above)
            assert not s[extra].any(), cv                 # never stable
        # bound: closed form, away (>= 0.1) from the pitchforks cc = +-2
        if abs(cv) <= 1.9:
            assert extra.sum() == 4, cv
    assert n_extra > 0


def test_fig2_roots_satisfy_eq8(figs):
    # (8): existence sin Phi + alpha sin(3 Phi + phi) = 0, stability
    # cos Phi + 3 alpha cos(3 Phi + phi) < 0 (margin = minus that), alpha of the Figure 2 caption
    d = figs[1]["fig2"]
    Phi, phi, a = d.root, d.param, d.alpha
    assert set(np.unique(a)) == set(bf.ALPHAS_FIG2) and np.unique(phi).size == N
    t0 = 3 * Phi + phi
    margin = -(np.cos(Phi) + 3 * a * np.cos(t0))
    # exact: the generated margin -3.0*alpha*cos(t0) - cos(Phi), t0 = 3.0*Phi + phi, is the same
    # numpy operations on the same doubles (-(x + y) and -y - x round alike); measured 0
    assert np.array_equal(d.margin, margin)
    # bound: model, |f(Phi)| <= |f'| (XTOL + RTOL |Phi|) + E (brentq's sign change is within E/|f'|
    # of the root) + E (this evaluation), E = eval_error with the argument 3 Phi + phi rounded
    # twice; measured 4.3e-15 (AVX-512 machine), 4.33e-15 (AVX2, noAVX2), <= 0.20 of the bound
    err = eval_error([(1.0, 0.0), (a, (3 * np.abs(Phi) + np.abs(t0)) * U)])
    tol = np.abs(margin) * (XTOL + RTOL * np.abs(Phi)) + 2 * err
    assert np.all(np.abs(np.sin(Phi) + a * np.sin(t0)) <= tol)
    # Phi = 0 and Phi = pi solve (8) at phi = 0 for every alpha: both are found
    for av in bf.ALPHAS_FIG2:
        # exact: phi = 0.0 is linspace's first value, exactly 0.0
        m = (a == av) & (phi == 0.0)
        assert (_near(Phi[m], 0.0) < TOL_ROOT).sum() == 1         # bound: TOL_ROOT (above)
        assert (_near(Phi[m], math.pi) < TOL_ROOT).sum() == 1     # bound: TOL_ROOT (above)


def test_fig4_roots_satisfy_eq12(figs):
    # (12): sin Phi + a~ sin(2 Phi + phi) = 0, stable iff cos Phi + 2 a~ cos(2 Phi + phi) < 0
    d = figs[1]["fig4"]
    Phi, phi, a = d.root, d.param, d.alpha
    assert set(np.unique(a)) == set(bf.ALPHAS_FIG4) and np.unique(phi).size == N
    t0 = 2 * Phi + phi
    margin = -(np.cos(Phi) + 2 * a * np.cos(t0))
    # exact: as in Fig. 2 (-2.0*alpha*cos(t0) - cos(Phi), t0 = 2.0*Phi + phi); measured 0
    assert np.array_equal(d.margin, margin)
    # bound: model, as in Fig. 2 (2 Phi exact, + phi rounded once); measured 3.0e-15 (AVX-512
    # machine), 3.0e-15 (AVX2, noAVX2), <= 0.19 of the bound
    err = eval_error([(1.0, 0.0), (a, np.abs(t0) * U)])
    tol = np.abs(margin) * (XTOL + RTOL * np.abs(Phi)) + 2 * err
    assert np.all(np.abs(np.sin(Phi) + a * np.sin(t0)) <= tol)


def test_find_stationary_simple():
    # sin(2x): roots -pi, -pi/2, 0, pi/2 on [-pi, pi), none lost at the grid ends
    def kern(x, p):
        return np.sin(2 * x) * np.ones_like(p), -2 * np.cos(2 * x) * np.ones_like(p)
    p, r, ex, mg = bf.find_stationary(kern, np.array([0.0]), n_root=64)
    assert r.shape == (4,)
    # bound: model, root_error with |f'| = 2 (sin 2x: 1 ulp and the exact 2x); measured 0
    tol = root_error(r, 2.0, eval_error([(1.0, 0.0)]))
    assert np.all(np.abs(r - [-math.pi, -math.pi / 2, 0.0, math.pi / 2]) <= tol)   # bound: model (above)
    # bound: model, |f| <= |f'| (XTOL + RTOL |x|) + 2E as in Fig. 2; measured 2.4e-16 (AVX-512
    # machine, AVX2, noAVX2: sin(2 fl(-pi)) = 2.4e-16, the nearest double to -pi)
    assert np.all(np.abs(ex) <= 2.0 * (XTOL + RTOL * np.abs(r)) + 2 * eval_error([(1.0, 0.0)]))


@pytest.mark.parametrize("n, exc", [(5, ValueError), (9, ValueError), (10.0, TypeError),
                                    (True, TypeError), ("20", TypeError)])
def test_bad_n(tmp_path, n, exc):
    with pytest.raises(exc, match="n must"):
        bf.make_figures(tmp_path, n=n)


def test_bad_out_dir(tmp_path):
    f = tmp_path / "a_file"
    f.write_text("x")
    with pytest.raises(NotADirectoryError):
        bf.make_figures(f, n=10)
    with pytest.raises(ValueError):
        bf.make_figures("", n=10)


def test_cli_rejects_small_n(tmp_path, capsys):
    with pytest.raises(SystemExit) as ei:
        bf.main(["--out", str(tmp_path), "--n", "3"])
    assert ei.value.code == 2
    assert "n must be >= 10" in capsys.readouterr().err
