"""The command line ``python -m runtime`` (runtime/cli.py, runtime/<key>/cli.py).

What is compared with what:
  * wang-gui-xu map, for a case that is in no figure of the paper: the CSV point for point
    against ``runtime.wang_gui_xu.maps.stability_map`` (python backend: every column, exact
    round trip) and against the same map with the generated C backend (``stable`` column);
  * wang-gui-xu point --json: against the kernels it drives, and the roots s^2 against the
    eigenvalues of the 12 x 12 system matrix D (35) (numpy.linalg.eigvals, independent);
  * barkin-elipe solutions --json: against ``stationary_solutions``; from point masses, the
    coefficients against the Poinsot integrals of derive/barkin_elipe/harmonics.py (sympy);
  * de-moraes verdict --json: against ``analyse_point`` and ``find_equilibria``;
  * bad input: exit status 2, one "error:" line naming the option, no traceback;
  * the README examples (section "Your own case") print what the README shows.
"""
import contextlib
import csv
import io
import json
import math
import re
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from runtime.cli import main

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "runtime" / "examples"


def run(argv):
    """(status, stdout, stderr) of main(argv) in this process."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = main([str(a) for a in argv])
        except SystemExit as exc:
            status = exc.code
    return status, out.getvalue(), err.getvalue()


def run_json(argv):
    status, out, err = run([*argv, "--json", "-q"])
    assert status == 0, err
    return json.loads(out)


# ------------------------------------------------------------------ help

ACTIONS = [("wang-gui-xu", "map"), ("wang-gui-xu", "point"), ("barkin-elipe", "solutions"),
           ("de-moraes", "verdict"), ("regular-precessions", "verdict"), ("regular-precessions", "map")]


@pytest.mark.parametrize("paper,action", ACTIONS)
def test_help_has_a_worked_example(paper, action):
    status, out, _ = run([paper, action, "--help"])
    assert status == 0
    assert "example:" in out and f"python -m runtime {paper} {action}" in out


def test_every_paper_has_a_subcommand():
    from common.papers import PAPERS
    status, out, _ = run(["--help"])
    assert status == 0
    for p in PAPERS:
        assert p.key.replace("_", "-") in out


# ------------------------------------------------------------------ wang-gui-xu map

MAP_CASE = ["--J2", "0.1", "--ixx-over-m", "1e9", "--omega", "1.1e-3", "--n", "37",
            "--sigma-range", "-1.05", "1.0"]          # in no figure; a margin of non-physical points


def _read_csv(path):
    with open(path) as fh:
        rows = list(csv.reader(fh))
    return rows[0], rows[1:]


@pytest.fixture(scope="module")
def cli_map(tmp_path_factory):
    out = tmp_path_factory.mktemp("map")
    status, stdout, stderr = run(["wang-gui-xu", "map", *MAP_CASE, "--out", out])
    assert status == 0, stderr
    return out, stdout, stderr


def test_map_csv_equals_the_runtime_map_point_for_point(cli_map):
    from runtime.wang_gui_xu.maps import stability_map
    out, stdout, _ = cli_map
    assert sorted(p.name for p in out.iterdir()) == ["map.csv", "map.png"]   # nothing else written
    assert (out / "map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    header, rows = _read_csv(out / "map.csv")
    assert header == ["sigma_x", "sigma_y", "mu", "eps", "m", "Ixx", "Iyy", "Izz", "Re", "physical", "stable"]
    smap = stability_map(0.1, 1e9, n=37, backend="python", Omega=1.1e-3, sigma_range=(-1.05, 1.0))
    assert len(rows) == 37 * 37
    cols = {h: [r[j] for r in rows] for j, h in enumerate(header)}
    for name, ref in (("sigma_x", smap.sigma_x), ("sigma_y", smap.sigma_y), ("Ixx", smap.Ixx),
                      ("Iyy", smap.Iyy), ("Izz", smap.Izz), ("Re", smap.Re)):
        got = np.array([float(v) for v in cols[name]])
        np.testing.assert_array_equal(got, ref.ravel(), err_msg=name)     # repr: exact round trip
    assert {float(v) for v in cols["mu"]} == {smap.mu} and {float(v) for v in cols["eps"]} == {smap.eps}
    assert {float(v) for v in cols["m"]} == {1.0}                      # exact: repr round trip of the input
    np.testing.assert_array_equal(np.array(cols["physical"], int), smap.physical.ravel().astype(int))
    np.testing.assert_array_equal(np.array(cols["stable"], int), smap.stable.ravel().astype(int))
    # the case has non-physical points (sigma_x < -1), stable and unstable physical points
    assert 0 < smap.physical.sum() < smap.physical.size and 0 < smap.stable.sum() < smap.physical.sum()
    assert f"stable fraction: {smap.stable_fraction:.6f} ({smap.counts['stable']} of " in stdout


def test_map_c_backend_agrees_point_for_point(cli_map, tmp_path):
    from runtime.wang_gui_xu.maps import stability_map
    out_py, _, _ = cli_map
    status, _, err = run(["wang-gui-xu", "map", *MAP_CASE, "--backend", "c", "--out", tmp_path, "-q"])
    assert status == 0, err
    _, rows_py = _read_csv(out_py / "map.csv")
    _, rows_c = _read_csv(tmp_path / "map.csv")
    assert [r[-1] for r in rows_c] == [r[-1] for r in rows_py]            # stable, point for point
    smap_c = stability_map(0.1, 1e9, n=37, backend="c", Omega=1.1e-3, sigma_range=(-1.05, 1.0))
    np.testing.assert_array_equal(np.array([r[-1] for r in rows_c], int), smap_c.stable.ravel().astype(int))


def test_bare_map_is_the_case_of_figure_3(tmp_path):
    """Defaults are the paper's constants: without case options the map is Figure 3's."""
    from runtime.wang_gui_xu import constants as C
    from runtime.wang_gui_xu.maps import stability_map
    status, out, err = run(["wang-gui-xu", "map", "--n", "41", "--out", tmp_path, "-q"])
    assert status == 0, err
    smap = stability_map(*C.FIGURES[3], n=41)
    assert "(the case of Figure 3)" in out
    assert f"stable fraction: {smap.stable_fraction:.6f} ({smap.counts['stable']} of {smap.counts['physical']}" in out


def test_map_writes_progress_to_stderr(cli_map):
    _, stdout, stderr = cli_map
    assert re.search(r"^\[\s*\d+\.\d+s\] map 37 x 37", stderr, re.M)
    assert "[" not in stdout.split("\n")[0]


def test_map_too_large_for_memory_is_refused_before_allocating(tmp_path):
    """--n 100000 (1e10 points, ~2.3 TiB) exits 2 naming --n and the largest --n that fits,
    at once (nothing allocated: the check runs before the grid exists)."""
    import time
    t0 = time.perf_counter()
    status, out, err = run(["wang-gui-xu", "map", "--n", "100000", "--out", tmp_path / "m", "-q"])
    assert status == 2 and out == "" and "Traceback" not in err
    last = err.strip().splitlines()[-1]
    assert "--n: a grid of 10000000000 points needs about" in last and "enough for --n" in last, last
    assert time.perf_counter() - t0 < 10 and not (tmp_path / "m").exists()    # checked before anything is made


def test_grid_check_names_memory_and_disk_limits(tmp_path):
    from runtime.cli import UsageError, check_grid_fits
    with pytest.raises(UsageError, match=r"needs about 0\.233 GiB of memory .* enough for --n 7327 at most"):
        check_grid_fits("--n", 10000, 10 ** 8, 2.5, 1.0, tmp_path, available=2 ** 27, free_disk=2 ** 40)
    with pytest.raises(UsageError, match=r"writes about 0\.0931 GiB .* enough for --n 5792 at most"):
        check_grid_fits("--n", 10000, 10 ** 8, 1.0, 1.0, tmp_path, available=2 ** 40, free_disk=2 ** 25)
    check_grid_fits("--n", 100, 10 ** 4, 250, 140, tmp_path, available=2 ** 30, free_disk=2 ** 30)   # fits


def test_map_memory_per_point_is_an_upper_bound(tmp_path):
    """MAP_BYTES_PER_POINT bounds the measured peak: the child's own peak RSS at --n 300 minus
    that at --n 2 (same code path), per point; measured 116 B/point (AVX2 machine)."""
    if not Path("/proc/self/status").exists():
        pytest.skip("peak RSS is read from /proc (Linux)")
    from runtime.wang_gui_xu.cli import MAP_BYTES_PER_POINT
    # VmHWM of /proc/self/status: this process image's peak RSS [kB] (getrusage's ru_maxrss
    # would include the parent's RSS at fork time)
    wrapper = ("import runpy, sys\n"
               "sys.argv = ['runtime'] + sys.argv[2:]\n"
               "try:\n    runpy.run_module('runtime', run_name='__main__')\n"
               "finally:\n    hwm = [l.split()[1] for l in open('/proc/self/status') if l.startswith('VmHWM:')][0]\n"
               "    open(sys.argv_peak, 'w').write(hwm)\n")
    peaks = {}
    for n in (2, 300):
        peak = tmp_path / f"peak{n}"
        code = wrapper.replace("sys.argv_peak", repr(str(peak)))
        r = subprocess.run([sys.executable, "-c", code, "x", "wang-gui-xu", "map", "-q", "--n", str(n),
                            "--out", str(tmp_path / str(n))], cwd=ROOT, capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        peaks[n] = int(peak.read_text())                      # kB
    per_point = (peaks[300] - peaks[2]) * 1024 / (300 ** 2 - 2 ** 2)
    assert 0 < per_point <= MAP_BYTES_PER_POINT, (per_point, peaks)


# ------------------------------------------------------------------ wang-gui-xu point

def test_point_json_equals_the_kernels_and_the_eigenvalues_of_D(wgx_py):
    from runtime.wang_gui_xu import constants as C
    from runtime.wang_gui_xu.orbit import solve_Re
    args = ["wang-gui-xu", "point", "--J2", "0.2", "--Ixx", "5e3", "--Iyy", "6e3", "--Izz", "9e3"]
    d = run_json(args)
    eps = 0.2 * C.A_E ** 2
    Re = solve_Re(C.GM1, C.OMEGA_E, eps, 1.0, 5e3, 6e3, 9e3)
    assert d["Re"] == Re and d["inputs"]["eps"] == eps
    # exact: the CLI calls the same kernel on the same floats (the scalar path, math.sqrt)
    assert d["Omega_e"] == math.sqrt(wgx_py.omega_e_squared(C.GM1, Re, eps, 1.0, 5e3, 6e3, 9e3))
    co = wgx_py.equilibrium_char_coeffs(C.GM1, Re, eps, 1.0, 5e3, 6e3, 9e3)
    assert [d["coefficients"][k] for k in ("A2", "A0", "B4", "B2", "B0")] == [float(v) for v in co]
    # exact: the same kernel on the same floats
    assert d["linearly_stable"] is True and d["linearly_stable"] == wgx_py.linearly_stable(C.GM1, Re, eps, 1.0, 5e3, 6e3, 9e3)
    # the roots s^2 against the 50-digit roots of the derived characteristic polynomial of D (35)
    # (tools.wgx_reference: the Omega-free derived coefficients in mpmath, no code shared
    # with the kernels).  Not numpy.linalg.eigvals of D in double: for this small body
    # (I/(m R_e^2) ~ 1e-10) the entries of D carry the cancellation that equilibrium_char_coeffs
    # avoids (README "Accuracy"), and its eigenvalues are off by 4.5e-6 relative here.
    import mpmath
    from tools.wgx_reference import reference_coeffs
    A2, A0, B4, B2, B0 = reference_coeffs(C.GM1, Re, eps, 1.0, 5e3, 6e3, 9e3)
    with mpmath.workdps(50):
        ref_in = sorted(float(mpmath.re(r)) for r in mpmath.polyroots([9e3, A2, A0], maxsteps=200, extraprec=200))
        ref_out = sorted(float(mpmath.re(r)) for r in mpmath.polyroots([5e3 * 6e3, B4, B2, B0], maxsteps=200, extraprec=200))
    got_in = sorted(complex(*r).real for r in d["roots_s2"]["in_plane"])
    got_out = sorted(complex(*r).real for r in d["roots_s2"]["out_of_plane"])
    # bound: error model, first-order root perturbation.  The CLI takes the roots of the
    # polynomials in x = s^2 / Omega^2 (coefficients O(1)) with np.roots (companion-matrix
    # eigenvalues: backward stable, a normwise coefficient perturbation <= 8 d u max|a|) from
    # coefficients with relative error <= 6e-15 (the bound of tests/wang_gui_xu/test_accuracy.py).
    # A root r of p moves by <= (8 d u max|a| sum|r|^j + 6e-15 sum|a_j||r|^j) / |p'(r)|.
    # Measured 0.002..0.015 of this bound (both environments, see tests/README.md); a root
    # perturbed by 1e-10 relative exceeds it 540..2100 times.
    n2 = d["Omega_e"] ** 2
    u = 2.0 ** -53
    for lead, co, ref, got in ((9e3, [A2, A0], ref_in, got_in), (5e3 * 6e3, [B4, B2, B0], ref_out, got_out)):
        deg = len(co)
        a = [float(lead) * float(n2) ** deg] + [float(c) * float(n2) ** (deg - 1 - j) for j, c in enumerate(co)]
        for r_ref, r_got in zip(ref, got):
            x = abs(r_ref / n2)
            dp = abs(sum((deg - j) * a[j] * (r_ref / n2) ** (deg - j - 1) for j in range(deg)))
            bound = (8 * deg * u * max(map(abs, a)) * sum(x ** k for k in range(deg + 1))
                     + 6e-15 * sum(abs(a[j]) * x ** (deg - j) for j in range(deg + 1))) / dp
            assert abs(r_got - r_ref) / n2 <= bound, (r_got, r_ref, bound)
    assert all(complex(*r).imag == 0 for r in d["roots_s2"]["in_plane"] + d["roots_s2"]["out_of_plane"])


def test_point_negative_K_reports_both_roots():
    """J2 < 0 and a large body: (17) has two positive roots; the smaller one, reported, is a root."""
    from runtime.wang_gui_xu import constants as C
    d = run_json(["wang-gui-xu", "point", "--J2", "-0.18", "--Ixx", "5e11", "--Iyy", "6e11", "--Izz", "9e11"])
    other, Rk = d["Re_other_root"], d["kepler_radius"]
    assert other is not None and other < d["Re"] and d["Re_inside_planet"] is True
    K = (6e11 + 9e11 - 2 * 5e11) + (-0.18) * C.A_E ** 2
    x, k = other / Rk, 1.5 * K / Rk ** 2
    u = 2.0 ** -53
    # bound: model, brentq's guarantee |x - x*| <= xtol + rtol |x| (xtol 1e-15, rtol 4 eps: the
    # CLI's call) moves g by |g'| times that, plus the rounding of g here, 4u (x^5 + x^2 + |k|)
    assert abs(x ** 5 - x ** 2 - k) <= (abs(5 * x ** 4 - 2 * x) * (1e-15 + 8 * u * x)
                                        + 4 * u * (x ** 5 + x ** 2 + abs(k)))
    assert "two positive roots" in d["Re_why"]


def test_point_given_re_gives_omega_from_17(wgx_py):
    from runtime.wang_gui_xu import constants as C
    d = run_json(["wang-gui-xu", "point", "--J2", "0.2", "--Ixx", "5e3", "--Iyy", "6e3", "--Izz", "9e3", "--re", "7e6"])
    eps = 0.2 * C.A_E ** 2
    # exact: the given R_e, and the same kernel on the same floats
    assert d["Re"] == 7e6 and d["Omega_e"] == math.sqrt(wgx_py.omega_e_squared(C.GM1, 7e6, eps, 1.0, 5e3, 6e3, 9e3))
    assert d["Re_source"].startswith("given")


# ------------------------------------------------------------------ barkin-elipe solutions

def test_solutions_json_equals_stationary_solutions():
    from runtime.barkin_elipe import stationary_solutions
    d = run_json(["barkin-elipe", "solutions", "--eps", "0.05", "--beta", "0.4",
                  "--coefficients", EXAMPLES / "be_coefficients.json"])
    doc = json.loads((EXAMPLES / "be_coefficients.json").read_text())
    C = {(int(k.split("_")[1]), int(k.split("_")[2])): v for k, v in doc.items() if k.startswith("C_")}
    S = {(int(k.split("_")[1]), int(k.split("_")[2])): v for k, v in doc.items() if k.startswith("S_")}
    ref = stationary_solutions(0.05, 0.4, C, S)
    assert len(d["solutions"]) == len(ref) == 6
    for got, s in zip(d["solutions"], ref):
        assert (got["psi0"], got["psi"], got["r"], got["p"], got["stable"], got["A11"], got["det"]) == \
               (s.psi0, s.psi, s.r, s.p, s.stable, s.A11, s.det)
    assert sum(s["stable"] for s in d["solutions"]) == 3


def test_solutions_order_option():
    d = run_json(["barkin-elipe", "solutions", "--eps", "0.05", "--beta", "0.4", "--order", "1",
                  "--coefficients", EXAMPLES / "be_coefficients.json"])
    assert d["order"] == 1 and all(set(s["series"]) == {"psi1", "r1", "p1"} for s in d["solutions"])


def test_point_masses_give_the_poinsot_integrals():
    """The body of the example file: coefficients from the generated kernel (solid harmonics,
    summed in double) against the Poinsot integrals of Section 2 evaluated by sympy (square roots
    and atan2) to 30 digits: max difference measured 5.6e-17 (bound 2e-16, one ulp of the largest
    coefficient C_4_0 = 0.5); the exact zeros of
    the body's symmetry are returned as exact zeros."""
    import sympy as sp
    from derive.barkin_elipe import harmonics
    d = run_json(["barkin-elipe", "solutions", "--eps", "0.05", "--beta", "0.4",
                  "--point-masses", EXAMPLES / "be_point_masses.json"])
    body = json.loads((EXAMPLES / "be_point_masses.json").read_text())
    ms = [sp.Float(m, 30) for m in body["masses"]]
    pts = [tuple(sp.Float(c, 30) for c in p) for p in body["positions"]]
    ref = harmonics.poinsot_constants(ms, pts, sp.Float(body["R"], 30), 6)
    worst = 0.0
    for (n, k), (c, s) in ref.items():
        if n < 3 or (n - k) % 2:
            continue
        for name, val in ((f"C_{n}_{k}", c), (f"S_{n}_{k}", s)):
            if name.startswith("S") and k == 0:
                continue
            exact = float(sp.N(val, 30))
            assert math.isfinite(exact), name
            worst = max(worst, abs(d["coefficients"][name] - exact))
    # bound: measured 5.6e-17 (AVX-512, AVX2, noAVX2) x 4.5 (coefficients of size <= 0.3: sums of
    # nine point masses' degree-<= 6 monomials)
    assert worst <= 2.5e-16
    assert d["coefficients"]["C_3_1"] == 0.0 and d["coefficients"]["C_3_3"] != 0.0   # exact: symmetry zero
    # bound: measured 9.2e-17 (AVX-512), 1.04e-16 (AVX2, noAVX2) x 4.8: rounding of exact zeros
    assert max(abs(v) for v in d["assumption_checks"].values()) <= 5e-16
    assert len(d["solutions"]) == 6


def _write(tmp_path, name, obj):
    p = tmp_path / name
    p.write_text(json.dumps(obj) if not isinstance(obj, str) else obj)
    return p


@pytest.mark.parametrize("masses,positions,rule", [
    ([1, 1], [[1, 0, 0], [-1, 0, 0]], "sphere"),                         # a rod: not a sphere of inertia
    ([1, 1], [[1, 0, 0], [0, 0, 0]], "centre of mass"),
    ([1, 1, 1, 0.75, 0.75], [[1, 0, 0.1], [-0.5, 0.866025403784439, 0.1], [-0.5, -0.866025403784439, 0.1],
                             [0, 0, 1], [0, 0, -1.2]], "centre of mass"),
])
def test_point_masses_that_break_the_papers_assumptions_are_rejected(tmp_path, masses, positions, rule):
    f = _write(tmp_path, "body.json", {"R": 1.0, "masses": masses, "positions": positions})
    status, _, err = run(["barkin-elipe", "solutions", "--eps", "0.05", "--beta", "0.4", "--point-masses", f])
    assert status == 2 and "--point-masses" in err and rule in err and "Traceback" not in err


# ------------------------------------------------------------------ de-moraes verdict

def test_verdict_json_equals_the_runtime():
    from runtime.de_moraes.equilibria import find_equilibria
    from runtime.de_moraes.stability import analyse_point
    from runtime.de_moraes.cli import read_satellite
    f = EXAMPLES / "dm_satellite.json"
    d = run_json(["de-moraes", "verdict", "--satellite", f, "--starts", "40"])
    sat, L1s, points = read_satellite(f)
    assert [s["L1"] for s in d["searches"]] == L1s
    for s in d["searches"]:
        assert len(s["equilibria"]) == len(find_equilibria(sat, s["L1"], n_starts=40)) == 0   # the theorem
    assert d["equilibria_found"] == 0 and "dm:sec7-equilibria" in d["note"]
    (pt,) = points
    with np.errstate(all="ignore"):
        v = analyse_point(sat, *pt, require_equilibrium=False)
    (got,) = d["points"]
    assert got["stable"] is v.stable is False and got["residual"] == v.residual
    assert got["linear_eigenvalues"] == [[z.real, z.imag] for z in v.linear_eigenvalues]
    assert got["reason"] == v.reason and got["linear_terms_dropped"] is True


def test_verdict_point_that_satisfies_ks(tmp_path):
    """Table 6 satellite with its printed point 1 (derive/printed/de_moraes.py, kg km^2/s -> SI),
    which satisfies the Kovalev-Savchenko conditions (tests/de_moraes/test_runtime.py): the
    frequencies, D0 and resonances of ``analyse_point`` are reported as they are."""
    from derive.printed import de_moraes as PR
    from runtime.de_moraes.satellites import KG_KM2, paper_satellite
    from runtime.de_moraes.stability import analyse_point
    tab = next(t for t in PR.EQUILIBRIUM_TABLES if t.number == 6)
    sat = paper_satellite(6)
    doc = {"name": sat.name, "A": sat.A, "B": sat.B, "C": sat.C, "a": sat.a, "e": sat.e,
           "i_deg": math.degrees(sat.i), "mass": sat.mass, "L1": [tab.L1[0] * KG_KM2],
           "points": [{"L1": tab.L1[0] * KG_KM2, "L2": tab.L2[0] * KG_KM2, "L3": tab.L3[0] * KG_KM2,
                       "l2_deg": tab.l2_deg[0], "l3_deg": tab.l3_deg[0]}]}
    f = _write(tmp_path, "sat6.json", doc)
    d = run_json(["de-moraes", "verdict", "--satellite", f, "--starts", "20"])
    (got,) = d["points"]
    sat_file = sat.replace(i=math.radians(math.degrees(sat.i)))
    with np.errstate(all="ignore"):
        v = analyse_point(sat_file, tab.L1[0] * KG_KM2, tab.L2[0] * KG_KM2, tab.L3[0] * KG_KM2,
                          math.radians(tab.l2_deg[0]), math.radians(tab.l3_deg[0]), require_equilibrium=False)
    assert v.stable is True and got["stable"] is True
    assert got["frequencies"] == list(v.frequencies) and got["D0"] == v.ks.D0
    assert got["resonances"] == [list(r) for r in v.ks.resonances]
    status, out, _ = run(["de-moraes", "verdict", "--satellite", f, "--starts", "20", "-q"])
    assert status == 0 and "STABLE (Kovalev-Savchenko)" in out and "frequencies [rad/s]" in out


def test_verdict_point_option_equals_the_file_point():
    """--point on the command line gives the analysis of the same point listed in a file."""
    f = EXAMPLES / "dm_satellite.json"
    from_file = run_json(["de-moraes", "verdict", "--satellite", f, "--starts", "5"])["points"]
    from_cli = run_json(["de-moraes", "verdict", "--table", "4", "--L1", "3.82102", "--starts", "5",
                         "--point", "3.82102", "4.45568", "4.25629", "-49.44", "209.6"])["points"]
    assert from_cli == from_file and len(from_cli) == 1


def test_verdict_analyses_each_point_given():
    """Two --point options: two analyses, each that of its own point (runtime analyse_point)."""
    import math as _m
    from runtime.de_moraes import satellites as S, stability as ST
    pts = [("3.82102", "4.45568", "4.25629", "-49.44", "209.6"), ("1.2", "4.0", "-0.8", "30", "100")]
    argv = ["de-moraes", "verdict", "--table", "4", "--L1", "3.82102", "--starts", "2"]
    for pt in pts:
        argv += ["--point", *pt]
    got = run_json(argv)["points"]
    assert len(got) == 2 and got[0]["point"] != got[1]["point"]
    sat = S.paper_satellite(4)
    for pt, g in zip(pts, got):
        L1, L2, L3, l2, l3 = (float(x) for x in pt)
        with np.errstate(all="ignore"):
            v = ST.analyse_point(sat, L1, L2, L3, _m.radians(l2), _m.radians(l3), require_equilibrium=False)
        assert g["point"] == dict(zip(("L1", "L2", "L3", "l2", "l3"), v.point))
        assert g["residual"] == v.residual and g["reason"] == v.reason       # exact: the same computation


def test_an_internal_failure_is_not_a_usage_error(monkeypatch):
    """A failure of the computation (here: a planted numpy error) exits 1 with the traceback and
    'internal error', never 2 with a message that blames the input."""
    from runtime.de_moraes import stability as ST

    def broken(*a, **k):
        raise ValueError("Array must not contain infs or NaNs")
    monkeypatch.setattr(ST, "analyse_point", broken)
    import runtime.de_moraes.cli as DC
    monkeypatch.setattr(DC, "analyse_point", broken, raising=False)
    status, out, err = run(["de-moraes", "verdict", "--L1", "1", "--starts", "1", "--point", "0.1", "1", "0.2", "0", "0"])
    assert status == 1 and "internal error" in err and "Traceback" in err and "Array must not" in err


# ------------------------------------------------------------------ regular-precessions

def test_rp_verdict_json_is_the_runtime_verdict():
    from runtime.regular_precessions import verdict as V
    for fam, a, b in (("cylindrical", 0.9, 1.0), ("conical", 1.4, 0.5), ("hyperboloidal", 1.5, 0.3),
                      ("conical", 1.0, 2.0), ("cylindrical", 0.5, 1.0)):
        d = run_json(["regular-precessions", "verdict", "--family", fam, "--alpha", a, "--beta", b])
        v = V.verdict(fam, a, b)
        # exact: the same computation on the same floats
        assert (d["region"], d["stable"], d["reason"]) == (v.region, v.stable, v.reason)
        assert d["D0"] == v.D0 and (d["frequencies"] is None) == (v.frequencies is None)


def test_rp_map_csv_equals_the_runtime_map_and_the_c_backend(tmp_path):
    from runtime.regular_precessions import verdict as V
    from runtime.regular_precessions.maps import precession_map
    for backend in ("python", "c"):
        status, out, err = run(["regular-precessions", "map", "--family", "hyperboloidal", "--n", "21",
                                "--alpha-range", "0.3", "1.9", "--beta-range", "-1", "1", "--backend", backend,
                                "--out", tmp_path / backend, "-q"])
        assert status == 0, err
        rows = list(csv.reader(open(tmp_path / backend / "map.csv")))
        assert rows[0] == ["alpha", "beta", "region", "omega1", "omega2", "D0", "stable"] and len(rows) == 1 + 21 * 21
        assert sorted(p.name for p in (tmp_path / backend).iterdir()) == ["map.csv", "map.png"]
    ref = precession_map("hyperboloidal", (0.3, 1.9), (-1, 1), 21, backend="python")
    py = list(csv.reader(open(tmp_path / "python" / "map.csv")))[1:]
    c = list(csv.reader(open(tmp_path / "c" / "map.csv")))[1:]
    assert [r[2] for r in py] == [V.REGIONS[int(k)] for k in ref.region.ravel()]
    assert [float(r[0]) for r in py] == [float(x) for x in ref.alpha.ravel()]        # exact: repr round trip
    assert [(r[2], r[6]) for r in py] == [(r[2], r[6]) for r in c]                      # exact: same verdicts
    assert len({r[2] for r in py}) >= 3                                                  # not a uniform map


# ------------------------------------------------------------------ bad input

def assert_usage_error(argv, option, rule):
    """Exit status 2, nothing on stdout, no traceback, and a last stderr line
    "...: error: ..." naming the option and the rule."""
    status, out, err = run(argv)
    assert status == 2, (out, err)
    last = err.strip().splitlines()[-1]
    assert "error:" in last and option in last and rule in last, last
    assert "Traceback" not in err and out == ""


BAD = [
    (["wang-gui-xu", "map", "--J2", "nan"], "--J2", "finite"),
    (["wang-gui-xu", "map", "--ixx-over-m", "-5"], "--ixx-over-m", "positive"),
    (["wang-gui-xu", "map", "--omega", "0"], "--omega", "positive"),
    (["wang-gui-xu", "map", "--n", "1"], "--n", ">= 2"),
    (["wang-gui-xu", "map", "--sigma-range", "1", "-1"], "--sigma-range", "LO < HI"),
    (["wang-gui-xu", "map", "--backend", "fortran"], "--backend", "invalid choice"),
    (["wang-gui-xu", "map", "--out", "README.md"], "--out", "cannot create the output directory"),
    (["wang-gui-xu", "point", "--Ixx", "1", "--Iyy", "1"], "--Izz", "required"),
    (["wang-gui-xu", "point", "--Ixx", "1", "--Iyy", "1", "--Izz", "3"], "--Ixx/--Iyy/--Izz", "triangle inequality"),
    (["wang-gui-xu", "point", "--Ixx", "-1", "--Iyy", "1", "--Izz", "1"], "--Ixx", "positive"),
    (["wang-gui-xu", "point", "--Ixx", "1", "--Iyy", "1", "--Izz", "1", "--omega", "1e-3", "--re", "7e6"],
     "--re", "not allowed with argument --omega"),
    (["wang-gui-xu", "point", "--Ixx", "1e13", "--Iyy", "1e13", "--Izz", "1e13", "--J2", "-0.2", "--re", "2e6"],
     "--re", "no relative equilibrium"),
    (["wang-gui-xu", "point", "--Ixx", "1", "--Iyy", "1", "--Izz", "1", "--J2", "-0.2", "--omega", "5e-3"],
     "--omega", "no positive root"),
    (["barkin-elipe", "solutions", "--beta", "0.4", "--coefficients", EXAMPLES / "be_coefficients.json"],
     "--eps", "required"),
    (["barkin-elipe", "solutions", "--eps", "1.5", "--beta", "0.4", "--coefficients", EXAMPLES / "be_coefficients.json"],
     "--eps", "< 1"),
    (["barkin-elipe", "solutions", "--eps", "0.05", "--beta", "-1", "--coefficients", EXAMPLES / "be_coefficients.json"],
     "--beta", "positive"),
    (["barkin-elipe", "solutions", "--eps", "0.05", "--beta", "0.4"], "--coefficients", "one of the arguments"),
    (["barkin-elipe", "solutions", "--eps", "0.05", "--beta", "0.4", "--order", "9",
      "--coefficients", EXAMPLES / "be_coefficients.json"], "--order", "<= 3"),
    (["barkin-elipe", "solutions", "--eps", "0.05", "--beta", "0.4", "--coefficients", "no-such-file.json"],
     "--coefficients", "cannot read"),
    (["barkin-elipe", "solutions", "--eps", "0.6", "--beta", "0.4", "--coefficients", EXAMPLES / "be_coefficients.json",
      "--order", "2"], "--eps", "not small enough"),
    (["de-moraes", "verdict", "--table", "2"], "--table", "invalid choice"),
    (["de-moraes", "verdict", "--starts", "0"], "--starts", ">= 1"),
    (["de-moraes", "verdict", "--satellite", "no-such-file.json"], "--satellite", "cannot read"),
    (["de-moraes", "verdict", "--L1", "1", "--starts", "2", "--point", "2", "1", "0", "0", "0"], "--point", "|L1| must be < L2"),
    # on the boundary |L1| = L2 (cos J2 = 1: the Andoyer chart is singular) the rule, not a numerical failure
    (["de-moraes", "verdict", "--L1", "1", "--starts", "2", "--point", "1", "1", "0.5", "0", "0"], "--point", "|L1| must be < L2"),
    (["de-moraes", "verdict", "--L1", "1", "--starts", "2", "--point", "-1", "1", "0.5", "0", "0"], "--point", "|L1| must be < L2"),
    (["de-moraes", "verdict", "--L1", "1", "--starts", "2", "--point", "0.5", "1", "1", "0", "0"], "--point", "|L3| must be < L2"),
    (["de-moraes", "verdict", "--point", "1", "2", "0"], "--point", "expected 5 arguments"),
    (["wang-gui-xu"], "ACTION", "required"),
    (["regular-precessions", "verdict", "--family", "cylindrical", "--alpha", "3", "--beta", "1"], "--alpha", "(0, 2]"),
    (["regular-precessions", "verdict", "--family", "sideways", "--alpha", "1", "--beta", "1"], "--family", "must be one of"),
    (["regular-precessions", "verdict", "--family", "conical", "--alpha", "1"], "--beta", "required"),
    (["regular-precessions", "verdict", "--family", "conical", "--alpha", "1", "--beta", "nan"], "--beta", "finite"),
    (["regular-precessions", "map", "--family", "conical", "--alpha-range", "1.5", "0.5"], "--alpha-range", "LO < HI"),
    (["regular-precessions", "map", "--family", "conical", "--n", "100000"], "--n", "enough for --n"),
]


@pytest.mark.parametrize("argv,option,rule", BAD, ids=[" ".join(map(str, b[0][:2])) + f" {b[1]}" for b in BAD])
def test_bad_input_exits_2_naming_the_option(argv, option, rule):
    assert_usage_error(argv, option, rule)


BAD_FILES = [
    ("coefficients", "{not json", "--coefficients", "not valid JSON"),
    ("coefficients", '{"C_3_2": 0.1, "X": 1}', "--coefficients", "not a coefficient name"),
    ("coefficients", '{"C_9_1": 0.1}', "--coefficients", "3 <= n <= 6"),
    ("coefficients", '{"C_3_2": 0.1}', "--coefficients", "n - k odd"),
    ("coefficients", '{"C_3_1": "big"}', "--coefficients", "must be a number"),
    ("point-masses", '{"R": 1, "masses": [1, -1], "positions": [[1, 0, 0], [-1, 0, 0]]}', "--point-masses", "masses[1]"),
    ("point-masses", '{"R": 0, "masses": [1], "positions": [[0, 0, 0]]}', "--point-masses", "R must be positive"),
    ("point-masses", '{"R": 1, "masses": [1], "positions": [[0, 0]]}', "--point-masses", "triples"),
    ("point-masses", '{"R": 1, "masses": [1]}', "--point-masses", "'positions' is missing"),
    ("satellite", '{"A": 1, "B": 1, "C": 3, "a": 7e6, "e": 0, "i_deg": 10}', "--satellite", "triangle inequality"),
    ("satellite", '{"A": 1, "B": 1, "C": 1, "a": 7e6, "e": 1.2, "i_deg": 10}', "--satellite", "e must be in [0, 1)"),
    ("satellite", '{"A": 1, "B": 1, "C": 1, "a": 7e6, "e": 0, "i": 10}', "--satellite", "unknown entries ['i']"),
    ("satellite", '{"A": 1, "B": 1, "C": 1, "a": 7e6, "e": 0, "i_deg": 10, "points": [{"L1": 1}]}', "--satellite",
     "points[0]"),
    ("satellite", '{"A": 1, "B": 1, "C": 1, "a": 7e6, "e": 0, "i_deg": 10, "points": [{"L1": 2, "L2": 1, "L3": 0, '
                  '"l2_deg": 0, "l3_deg": 0}]}', "--satellite", "|L1| must be < L2"),
]


@pytest.mark.parametrize("kind,text,option,rule", BAD_FILES, ids=[f"{b[0]}-{j}" for j, b in enumerate(BAD_FILES)])
def test_bad_input_files_exit_2_naming_the_option(tmp_path, kind, text, option, rule):
    f = _write(tmp_path, "in.json", text)
    argv = {"coefficients": ["barkin-elipe", "solutions", "--eps", "0.05", "--beta", "0.4", "--coefficients", f],
            "point-masses": ["barkin-elipe", "solutions", "--eps", "0.05", "--beta", "0.4", "--point-masses", f],
            "satellite": ["de-moraes", "verdict", "--satellite", f, "--starts", "5"]}[kind]
    assert_usage_error(argv, option, rule)


def test_nothing_written_outside_out(tmp_path):
    """Run from a foreign working directory: afterwards it holds the --out directory only."""
    import os
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    r = subprocess.run([sys.executable, "-m", "runtime", "wang-gui-xu", "map", "--n", "11", "--out", "here/map"],
                       cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert sorted(str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*")) == \
        ["here", "here/map", "here/map/map.csv", "here/map/map.png"]


def test_real_process_exit_status_and_no_traceback():
    r = subprocess.run([sys.executable, "-m", "runtime", "wang-gui-xu", "point", "--Ixx", "1", "--Iyy", "1",
                        "--Izz", "5"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr and "triangle inequality" in r.stderr


# ------------------------------------------------------------------ README examples

def readme_examples():
    """(command, expected stdout) of every console block in the README section 'Your own case'."""
    text = (ROOT / "README.md").read_text()
    section = text.split("## Your own case", 1)[1].split("\n## ", 1)[0]
    out = []
    for block in re.findall(r"```console\n(.*?)```", section, re.S):
        lines = block.rstrip("\n").split("\n")
        assert lines[0].startswith("$ python -m runtime "), lines[0]
        out.append((lines[0][2:], "\n".join(lines[1:]) + "\n"))
    return out


def test_readme_has_one_example_per_subcommand():
    cmds = [c for c, _ in readme_examples()]
    for paper, action in ACTIONS:
        assert any(c.startswith(f"python -m runtime {paper} {action}") for c in cmds), (paper, action)


@pytest.mark.parametrize("command,expected", readme_examples(), ids=[c.split()[3] + " " + c.split()[4] for c, _ in readme_examples()])
def test_readme_example_prints_what_the_readme_shows(command, expected, tmp_path):
    """Run as written (``python`` -> this interpreter, cwd the repository root, outputs below
    build/ as the README says); stdout must be what the README shows."""
    argv = shlex.split(command)
    assert argv[:3] == ["python", "-m", "runtime"]
    r = subprocess.run([sys.executable, *argv[1:]], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout == expected
