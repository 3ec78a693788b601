"""Every CSV and JSON a command writes, column by column, against the verdict it reports,
recomputed without the writer.

tests/test_cli.py compares the outputs with the runtime objects the writers print (the CSV with
the same map, the JSON with the same verdict object), mostly the columns that object has under the
same name; a writer that swaps two columns of equal kind under an unchanged header (omega1 and
omega2, Iyy and Izz) or drops digits passes there.  Here each column is recomputed from what it
claims to be:

  * regular-precessions map (map.csv) and the ``make figures`` writers of
    runtime/regular_precessions/figures.py (``write_csv``) and long_runs.py (``write_csv``): the
    grid of cell centres (alpha outer, beta inner) from the ranges; region, omega1 >= omega2, D0,
    stable from runtime.regular_precessions.verdict.verdict at the row's (alpha, beta) and, for the
    frequencies and D0, from the generated kernel <family>_normal_form called directly with its
    outputs taken by the names of generated/kernels.json (not verdict.FIELDS); the long runs'
    summary columns from the run's arrays;
  * regular-precessions verdict --json: every key against verdict() and the kernel by name, the
    precession angle from its closed form, the resonances from alpha_k = sign_k omega_k;
  * wang-gui-xu map (map.csv): the grid; m, mu, eps from the inputs; Ixx = (Ixx/m) m and Eq. (42)
    sigma_x = (Izz - Iyy)/Ixx, sigma_y = (Izz - Ixx)/Iyy from the row's moments; physical from
    the positivity and triangle inequalities; Re as a root of Eq. (17); stable from the generated
    linearly_stable at the row's values;
  * wang-gui-xu point --json: inputs, (42), classical_stable, R_k, Eq. (17) at R_e, Vieta's
    relations between the roots s^2 and the coefficients A2..B0 of (38), the verdict against the
    roots;
  * barkin-elipe solutions --json: psi0 a root of h0 (Eq. 17, evaluated here), dh0/dpsi0 and the
    margin, the closed forms p1 = r1 = 0, p2 = 3 beta, r2 = -2 beta, the partial sums (16), the
    term sizes, A11, A12, A22 from the generated stability_form (by name, coefficients packed
    here from the manifest), det and the condition (20);
  * de-moraes verdict --json (the Table 6 point, Kovalev-Savchenko stable): the satellite and the
    point against the file, n = sqrt(mu/a^3), L1/(I n), the eigenvalues of J P from the generated
    Hessian in physical units, the frequencies against them, D0 against the beta's and
    alpha_k = sign_k omega_k/n (de Moraes (41)), the verdict against its conditions.
Found by these checks and fixed: map.csv and the figures' rp_<family>.csv wrote the kernel's omega1 on
'unstable' rows at a saddle-centre (c < 0), where the verdict has no frequencies; they now write nan
(test_rp_map_csv_has_no_frequency_on_unstable_rows).
``test_planted_writer_errors_are_caught`` plants a swap in four writers (in memory: the writer's
source with two columns exchanged, compiled and monkeypatched; the committed files untouched) and
shows that the checks fail, among them omega1 <-> omega2 in figures.write_csv.
"""
import csv
import inspect
import json
import math
import textwrap
from pathlib import Path

import numpy as np
import pytest

from tests.test_cli import run, run_json

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "runtime" / "examples"
U = 2.0 ** -53
# bound: model, two evaluations of one generated numpy kernel on the same inputs (the 0-d array path
# of verdict.kernel_data, the n x n path of the map, the plain-float path called here): each within
# BOUND = 2e-13 of the 50-digit reference relative to the output scale (tests/test_all_kernels.py),
# so within 2 BOUND of each other; a swapped column (|omega1 - omega2| >= 1e-3 at these rows) or a
# value printed with 12 digits (1e-12) exceeds it
KERNEL_PATHS = 4e-13


def read_csv(path):
    with open(path) as fh:
        rows = list(csv.reader(fh))
    return rows[0], rows[1:]


def manifest_outputs(paper, kernel):
    """The output names of a generated kernel, in order (generated/kernels.json)."""
    doc = json.loads((ROOT / "generated" / "kernels.json").read_text())
    (k,) = [k for p in doc["papers"] if p["key"] == paper for k in p["kernels"] if k["name"] == kernel]
    return k


def cell_centres(lo, hi, n):
    return [lo + (hi - lo) * (2 * i + 1) / (2 * n) for i in range(n)]


def num(text):
    """A CSV cell as a float, NaN if it is not a number (an empty cell where a number belongs)."""
    try:
        return float(text)
    except ValueError:
        return math.nan


def close(x, y, rel, scale=None):
    """|x - y| <= rel * scale (scale: max(|y|, 1) by default); NaN equals NaN."""
    if isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y):
        return True
    s = max(abs(y), 1.0) if scale is None else scale
    return abs(x - y) <= rel * s


def _planted(func, old, new):
    """``func`` with ``old`` replaced by ``new`` in its source (exactly once), compiled in its module."""
    src = textwrap.dedent(inspect.getsource(func))
    assert src.count(old) == 1, (func.__name__, old)
    ns = dict(func.__globals__)
    exec(compile(src.replace(old, new), inspect.getsourcefile(func), "exec"), ns)
    return ns[func.__name__]


# ============================================================ regular precessions

RP_COLUMNS = ["alpha", "beta", "region", "omega1", "omega2", "D0", "stable"]
RP_MAP = ("cylindrical", (0.3, 1.9), (-2.5, 2.5), 5)          # unstable, energy, gyroscopic rows
RP_FIG = ("hyperboloidal", (0.5, 1.9), (-0.8, 0.8), 5)        # none, unstable, energy, gyroscopic rows


def _rp():
    from runtime.loader import load_python
    return load_python("regular_precessions")


def cos_theta0(family, alpha, beta):
    """The existence relations (derive/regular_precessions/families.py docstring)."""
    return {"cylindrical": 1.0, "conical": alpha * beta, "hyperboloidal": alpha * beta / (4 - 3 * alpha)}[family]


def rp_kernel(family, alpha, beta):
    """<family>_normal_form at (alpha, beta), outputs by the manifest's names (NaN where the family
    does not exist)."""
    names = [o["name"] for o in manifest_outputs("regular_precessions", f"{family}_normal_form")["outputs"]]
    c = cos_theta0(family, alpha, beta)
    if family != "cylindrical" and not abs(c) < 1:
        return {k: math.nan for k in names}
    x = beta if family == "cylindrical" else math.acos(c)
    with np.errstate(all="ignore"):
        vals = getattr(_rp(), f"{family}_normal_form")(alpha, x)
    return dict(zip(names, (float(v) for v in vals)))


def rp_row_mismatches(family, row, alpha=None, beta=None, strict=False):
    """[(column, written, expected)] for one row of alpha, beta, region, omega1, omega2, D0, stable;
    omega1, omega2 NaN on every row without frequencies (``strict`` is kept for the callers)."""
    from runtime.regular_precessions import verdict as V
    bad = []
    a, b = num(row[0]), num(row[1])
    for name, got, want in (("alpha", a, alpha), ("beta", b, beta)):
        # bound: model, three roundings of the cell-centre formula lo + (hi - lo)(2i + 1)/(2n)
        if want is not None and not close(got, want, 4 * U):
            bad.append((name, got, want))
    v = V.verdict(family, a, b)
    k = rp_kernel(family, a, b)
    if row[2] != v.region:
        bad.append(("region", row[2], v.region))
    st = {True: "1", False: "0", None: ""}[v.stable]
    if row[6] != st:
        bad.append(("stable", row[6], st))
    w1, w2, D0 = (num(x) for x in row[3:6])
    if v.frequencies is None:
        # no elliptic pair of frequencies: both NaN (the kernel's omega1 is finite at a saddle-centre,
        # c < 0, the frequency of its elliptic mode; the writer must not print it)
        if not (math.isnan(w2) and math.isnan(w1)):
            bad.append(("omega1/omega2", (w1, w2), "nan (no frequencies)"))
    else:
        if not w1 >= w2:
            bad.append(("omega1 >= omega2", w1, w2))
        for name, got, want, kern in (("omega1", w1, v.frequencies[0], k["omega1"]),
                                      ("omega2", w2, v.frequencies[1], k["omega2"])):
            if not (close(got, want, KERNEL_PATHS) and close(got, kern, KERNEL_PATHS)):
                bad.append((name, got, (want, kern)))
    want_D0 = math.nan if v.D0 is None else v.D0
    if not (close(D0, want_D0, KERNEL_PATHS) and (v.D0 is None or close(D0, k["D0"], KERNEL_PATHS))):
        bad.append(("D0", D0, (want_D0, k["D0"])))
    return bad


def rp_csv_mismatches(path, family, arange, brange, n, strict=False):
    header, rows = read_csv(path)
    bad = [] if header == RP_COLUMNS else [("-", "header", header, RP_COLUMNS)]
    if len(rows) != n * n:
        return bad + [("-", "rows", len(rows), n * n)]
    A, B = cell_centres(*arange, n), cell_centres(*brange, n)
    for idx, row in enumerate(rows):                      # rows alpha outer, beta inner
        bad += [(idx, *m) for m in rp_row_mismatches(family, row, A[idx // n], B[idx % n], strict)]
    return bad


def _run_rp_map(out, family, arange, brange, n):
    status, _, err = run(["regular-precessions", "map", "--family", family, "--n", n, "--alpha-range", *arange,
                          "--beta-range", *brange, "--backend", "python", "--out", out, "-q"])
    assert status == 0, err
    return out / "map.csv"


def _regions(path):
    return {r[2] for r in read_csv(path)[1]}


@pytest.fixture(scope="module")
def rp_map_csv(tmp_path_factory):
    return _run_rp_map(tmp_path_factory.mktemp("rp-map"), *RP_MAP)


def test_rp_map_csv_every_column(rp_map_csv):
    fam, ar, br, n = RP_MAP
    path = rp_map_csv
    assert _regions(path) == {"unstable", "energy", "gyroscopic"}      # every kind of row is checked
    assert rp_csv_mismatches(path, fam, ar, br, n) == []


def test_rp_map_csv_has_no_frequency_on_unstable_rows(rp_map_csv):
    """The rows without an elliptic pair (region none or unstable) carry no omega1 (a bug of the
    writer found by this file: it printed the kernel's omega1 at saddle-centres), and the grid has
    such rows (c < 0 somewhere: not vacuous)."""
    fam, ar, br, n = RP_MAP
    bad = rp_csv_mismatches(rp_map_csv, fam, ar, br, n, strict=True)
    assert bad == [], bad
    from runtime.regular_precessions import verdict as V
    rows = read_csv(rp_map_csv)[1]
    assert any(V.verdict(fam, num(r[0]), num(r[1])).c < 0 for r in rows if r[2] == "unstable")


def test_rp_figures_write_csv_every_column(tmp_path):
    """runtime/regular_precessions/figures.write_csv (``make figures``) on a small map: against the
    map it was given (repr round trip: exact) and against the verdicts."""
    from runtime.regular_precessions import figures
    from runtime.regular_precessions.maps import precession_map
    fam, ar, br, n = RP_FIG
    pmap = precession_map(fam, ar, br, n, backend="python")
    figures.write_csv(tmp_path / "rp.csv", pmap)
    assert _regions(tmp_path / "rp.csv") == {"none", "unstable", "energy", "gyroscopic"}
    assert rp_csv_mismatches(tmp_path / "rp.csv", fam, ar, br, n) == []
    _, rows = read_csv(tmp_path / "rp.csv")
    has = np.isin(pmap.region.ravel(), [2, 3])              # energy, gyroscopic: the verdict's frequencies
    for name, j in (("omega1", 3), ("omega2", 4), ("D0", 5)):
        got = np.array([float(r[j]) for r in rows])
        # exact: repr of a float64 round-trips; nan where the verdict reports no frequencies
        np.testing.assert_array_equal(got, np.where(has, pmap.data[name].ravel(), np.nan), err_msg=name)


LONG_COLUMNS = ["point", "family", "alpha", "beta", "region", "stable", "max_deviation", "t_departure",
                "orbits_run", "max_jacobi_error", "steps"]


def long_run_mismatches(path, results):
    """The long runs' CSV (runtime/regular_precessions/long_runs.write_csv) against the runs."""
    from runtime.regular_precessions import verdict as V
    header, rows = read_csv(path)
    bad = [] if header == LONG_COLUMNS else [("-", "header", header, LONG_COLUMNS)]
    for row, r in zip(rows, results):
        d = dict(zip(LONG_COLUMNS, row))
        p = r.point
        v = V.verdict(p.family, p.alpha, p.beta)
        exact = {"point": p.name, "family": p.family, "alpha": repr(float(p.alpha)), "beta": repr(float(p.beta)),
                 "region": v.region, "stable": {True: "1", False: "0", None: ""}[v.stable], "steps": str(r.t.size - 1)}
        bad += [(p.name, k, d[k], want) for k, want in exact.items() if d[k] != want]
        hit = np.flatnonzero(r.deviation >= 0.1)                   # the departure threshold, 0.1 rad
        t_dep = r.t[hit[0]] / (2 * math.pi) if hit.size else None
        # bound: the rounding of the printed value: %.6e and %.6g keep 7 and 6 significant digits
        # (half a unit: 5e-7, 5e-6 relative), %.3e 4 (5e-4)
        for k, want, rel in (("max_deviation", float(np.max(r.deviation)), 5e-7),
                             ("orbits_run", r.t[-1] / (2 * math.pi), 5e-6),
                             ("max_jacobi_error", float(np.max(np.abs(r.jacobi_error))), 5e-4)):
            if not close(num(d[k]), want, rel, abs(want)):
                bad.append((p.name, k, d[k], want))
        if (d["t_departure"] == "") != (t_dep is None) or (t_dep is not None and not close(num(d["t_departure"]), t_dep, 5e-6, t_dep)):
            bad.append((p.name, "t_departure", d["t_departure"], t_dep))
    return bad + ([("-", "rows", len(rows), len(results))] if len(rows) != len(results) else [])


@pytest.fixture(scope="module")
def long_results():
    """One orbit from the energy point E1 (stays) and the unstable U2 (departs, lambda = 1.21)."""
    from runtime.regular_precessions import long_runs as L
    pts = [p for p in L.POINTS if p.name in ("E1", "U2")]
    return [L.run(p, 1.0) for p in pts]


def test_long_runs_csv_every_column(tmp_path, long_results):
    from runtime.regular_precessions import long_runs as L
    L.write_csv(tmp_path / "long.csv", long_results)
    assert long_results[1].t_departure is not None and long_results[0].t_departure is None   # both kinds
    assert long_run_mismatches(tmp_path / "long.csv", long_results) == []


RP_VERDICT_KEYS = {"family", "alpha", "beta", "cos_theta0", "region", "stable", "reason", "frequencies", "signs", "D0",
                   "beta_normal_form", "resonances", "b", "c", "minors"}
RP_VERDICT_POINTS = [("cylindrical", 0.9, 1.0), ("conical", 1.4, 0.5), ("hyperboloidal", 1.5, 0.3),
                     ("cylindrical", 0.5, 1.0), ("conical", 1.0, 2.0), ("cylindrical", 1.0, 0.5)]


def rp_verdict_mismatches(d, family, alpha, beta):
    """regular-precessions verdict --json against verdict() and the kernel by name."""
    from runtime.regular_precessions import verdict as V
    v = V.verdict(family, alpha, beta)
    k = rp_kernel(family, alpha, beta)
    bad = [] if set(d) == RP_VERDICT_KEYS else [("keys", sorted(d), sorted(RP_VERDICT_KEYS))]
    # exact: the CLI prints verdict()'s floats, JSON keeps repr (a round trip)
    for key, want in (("family", family), ("alpha", alpha), ("beta", beta), ("region", v.region),
                      ("stable", v.stable), ("reason", v.reason)):
        if d.get(key) != want:
            bad.append((key, d.get(key), want))
    # bound: model, one or two roundings of the closed form
    if not close(d["cos_theta0"], cos_theta0(family, alpha, beta), 2 * U):
        bad.append(("cos_theta0", d["cos_theta0"], cos_theta0(family, alpha, beta)))
    if v.region == "none":
        bad += [(key, d[key], None) for key in ("b", "c") if d[key] is not None]
        bad += [("minors", d["minors"], None)] if any(x is not None for x in d["minors"]) else []
        return bad + [(key, d[key], None) for key in ("frequencies", "signs", "D0", "beta_normal_form") if d[key] is not None]
    for key, got, want in (("b", d["b"], k["b"]), ("c", d["c"], k["c"])) + tuple(
            (f"minors[{j}]", d["minors"][j], k[f"m{j + 1}"]) for j in range(4)):
        if not close(got, want, KERNEL_PATHS):
            bad.append((key, got, want))
    if v.region == "unstable":
        return bad + [(key, d[key], None) for key in ("frequencies", "signs", "D0", "beta_normal_form") if d[key] is not None]
    w1, w2 = d["frequencies"]
    s1, s2 = d["signs"]
    want = [("omega1", w1, k["omega1"]), ("omega2", w2, k["omega2"]), ("D0", d["D0"], k["D0"])]
    want += [(f"beta_normal_form[{j}]", d["beta_normal_form"][j], k[n]) for j, n in enumerate(("beta11", "beta12", "beta22"))]
    bad += [(key, got, exp) for key, got, exp in want if not close(got, exp, KERNEL_PATHS)]
    if [s1, s2] != [int(k["sign1"]), int(k["sign2"])]:
        bad.append(("signs", [s1, s2], [k["sign1"], k["sign2"]]))
    if not w1 >= w2:
        bad.append(("frequencies order", w1, w2))
    a1, a2 = s1 * w1, s2 * w2
    res = {(k1, k2) for order in range(1, 5) for k1 in range(order + 1) for k2 in {order - k1, k1 - order}
           # bound: decision threshold, verdict's resonance tolerance DEFAULT_TOL = 1e-8 x omega1
           if not (k1 == 0 and k2 <= 0) and abs(k1 * a1 + k2 * a2) <= 1e-8 * w1}
    written = {tuple(r) if (r[0], r[1]) > (0, 0) else (-r[0], -r[1]) for r in d["resonances"]}   # up to sign
    if written != res or len(d["resonances"]) != len(res):
        bad.append(("resonances", d["resonances"], sorted(res)))
    return bad


@pytest.mark.parametrize("family,alpha,beta", RP_VERDICT_POINTS)
def test_rp_verdict_json_every_key(family, alpha, beta):
    d = run_json(["regular-precessions", "verdict", "--family", family, "--alpha", alpha, "--beta", beta])
    assert rp_verdict_mismatches(d, family, alpha, beta) == []


def test_rp_verdict_points_cover_every_case():
    """none, unstable, energy, gyroscopic stable and resonant (undecided) (exact: decisions)."""
    from runtime.regular_precessions import verdict as V
    got = [(V.verdict(*p).region, V.verdict(*p).stable, bool(V.verdict(*p).resonances)) for p in RP_VERDICT_POINTS]
    assert got == [("gyroscopic", True, False), ("energy", True, False), ("gyroscopic", True, False),
                   ("unstable", False, False), ("none", None, False), ("gyroscopic", None, True)]


# ============================================================ Wang, Gui & Xu

WGX_COLUMNS = ["sigma_x", "sigma_y", "mu", "eps", "m", "Ixx", "Iyy", "Izz", "Re", "physical", "stable"]
WGX_CASE = dict(J2=0.1, ixx_over_m=1e9, omega=1.1e-3, mu=3.986004418e14, a_E=6378137.0, m=2.5, n=6, lo=-1.6, hi=1.0)


def _wgx():
    from runtime.loader import load_python
    return load_python("wang_gui_xu")


def wgx_map_mismatches(path, case):
    """Every column of wang-gui-xu map's map.csv (module docstring)."""
    header, rows = read_csv(path)
    bad = [] if header == WGX_COLUMNS else [("-", "header", header, WGX_COLUMNS)]
    n = case["n"]
    sig = cell_centres(case["lo"], case["hi"], n)
    eps = case["J2"] * case["a_E"] ** 2
    mu, m, Om = case["mu"], case["m"], case["omega"]
    for idx, row in enumerate(rows):
        d = dict(zip(WGX_COLUMNS, row))
        sx, sy, Ixx, Iyy, Izz, Re = (num(d[k]) for k in ("sigma_x", "sigma_y", "Ixx", "Iyy", "Izz", "Re"))
        # bound: model, three roundings of the cell-centre formula (rows sigma_x outer, sigma_y inner)
        for name, got, want in (("sigma_x", sx, sig[idx // n]), ("sigma_y", sy, sig[idx % n])):
            if not close(got, want, 4 * U):
                bad.append((idx, name, got, want))
        # exact: the inputs printed with repr
        for name, want in (("mu", mu), ("m", m), ("Ixx", case["ixx_over_m"] * m)):
            if num(d[name]) != want:
                bad.append((idx, name, d[name], want))
        # bound: model, one rounding each of J2 a_E^2
        if not close(num(d["eps"]), eps, 2 * U, eps):
            bad.append((idx, "eps", d["eps"], eps))
        phys = (Ixx > 0 and Iyy > 0 and Izz > 0 and Ixx <= Iyy + Izz and Iyy <= Ixx + Izz and Izz <= Ixx + Iyy)
        if d["physical"] != str(int(phys)) or phys != (abs(sx) <= 1 and abs(sy) <= 1):
            bad.append((idx, "physical", d["physical"], phys))
        if Iyy > 0 and Ixx > 0:
            # Eq. (42) from the row's moments; bound: model, the inversion's <= 3 roundings per moment and
            # 2 here: 8 u (|Izz| + |Iyy| + |Ixx|)/I
            for name, got, top, den in (("sigma_x (42)", sx, Izz - Iyy, Ixx), ("sigma_y (42)", sy, Izz - Ixx, Iyy)):
                if not close(got, top / den, 8 * U, (abs(Izz) + abs(Iyy) + abs(Ixx)) / den):
                    bad.append((idx, name, got, top / den))
        if not phys:
            if not (math.isnan(Re) and d["stable"] == "0"):
                bad.append((idx, "Re/stable (non-physical)", (d["Re"], d["stable"]), ("nan", "0")))
            continue
        K = (Iyy + Izz - 2 * Ixx) / m + eps
        terms = Om ** 2 * Re ** 5 + mu * Re ** 2 + 1.5 * mu * abs(K)
        # Eq. (17) Omega^2 Re^5 - mu Re^2 - (3/2) mu K = 0; bound: model, the root to 2 ulp (orbit.py)
        # moves it by 5 x 2u Omega^2 Re^5, plus 8 u of rounding of the terms: 20 u
        if not abs(Om ** 2 * Re ** 5 - mu * Re ** 2 - 1.5 * mu * K) <= 20 * U * terms:
            bad.append((idx, "Re (17)", Re, (Om ** 2 * Re ** 5 - mu * Re ** 2 - 1.5 * mu * K) / terms))
        st = int(bool(_wgx().linearly_stable(mu, Re, eps, m, Ixx, Iyy, Izz)))
        if d["stable"] != str(st):
            bad.append((idx, "stable", d["stable"], st))
    return bad + ([("-", "rows", len(rows), n * n)] if len(rows) != n * n else [])


def _run_wgx_map(out, case):
    status, _, err = run(["wang-gui-xu", "map", "--J2", case["J2"], "--ixx-over-m", case["ixx_over_m"], "--omega",
                          case["omega"], "--mu", case["mu"], "--a-e", case["a_E"], "--m", case["m"], "--n", case["n"],
                          "--sigma-range", case["lo"], case["hi"], "--out", out, "-q"])
    assert status == 0, err
    return out / "map.csv"


def test_wgx_map_csv_every_column(tmp_path):
    path = _run_wgx_map(tmp_path, WGX_CASE)
    kinds = {(r[9], r[10]) for r in read_csv(path)[1]}
    assert kinds == {("0", "0"), ("1", "0"), ("1", "1")}        # non-physical, unstable, stable rows
    assert wgx_map_mismatches(path, WGX_CASE) == []


WGX_POINT = dict(J2=0.2, Ixx=5e3, Iyy=6e3, Izz=9e3, m=3.0, mu=3.986004418e14, a_E=6378137.0, omega=1.2e-3)


WGX_POINT_KEYS = {"inputs", "Re", "Re_source", "Re_why", "Re_other_root", "kepler_radius", "Omega_e", "Re_inside_planet",
                  "coefficients", "roots_s2", "factor_verdicts", "linearly_stable", "sigma_x", "sigma_y", "classical_stable"}


def wgx_point_mismatches(d, c):
    """wang-gui-xu point --json (module docstring)."""
    bad = [] if set(d) == WGX_POINT_KEYS else [("keys", sorted(d), sorted(WGX_POINT_KEYS))]
    eps = c["J2"] * c["a_E"] ** 2
    inputs = {"J2": c["J2"], "mu": c["mu"], "a_E": c["a_E"], "m": c["m"], "Ixx": c["Ixx"], "Iyy": c["Iyy"], "Izz": c["Izz"]}
    bad += [(f"inputs.{k}", d["inputs"].get(k), v) for k, v in inputs.items() if d["inputs"].get(k) != v]   # exact: repr
    # bound: model, one rounding each of J2 a_E^2
    if not close(d["inputs"]["eps"], eps, 2 * U, eps):
        bad.append(("inputs.eps", d["inputs"]["eps"], eps))
    m, Ixx, Iyy, Izz, mu, Re = c["m"], c["Ixx"], c["Iyy"], c["Izz"], c["mu"], d["Re"]
    sx, sy = (Izz - Iyy) / Ixx, (Izz - Ixx) / Iyy
    # bound: model, (42) rounded twice
    for k, want in (("sigma_x", sx), ("sigma_y", sy)):
        if not close(d[k], want, 2 * U):
            bad.append((k, d[k], want))
    if d["classical_stable"] != bool(_wgx().classical_stable(sx, sy)):
        bad.append(("classical_stable", d["classical_stable"], not d["classical_stable"]))
    Rk = math.cbrt(mu / c["omega"] ** 2)
    # bound: model, a square, a division and a cube root (1 ulp): 4 u
    if not close(d["kepler_radius"], Rk, 4 * U, Rk):
        bad.append(("kepler_radius", d["kepler_radius"], Rk))
    if d["Re_inside_planet"] != (Re < c["a_E"]):
        bad.append(("Re_inside_planet", d["Re_inside_planet"], Re < c["a_E"]))
    K = (Iyy + Izz - 2 * Ixx) / m + eps
    W2 = mu / Re ** 3 + 1.5 * mu * K / Re ** 5
    # Eq. (17) at R_e (the orbit rate of the equilibrium); bound: model, 6 roundings of two positive
    # terms here and the kernel's own <= 8 u: 16 u relative
    if not close(d["Omega_e"] ** 2, W2, 16 * U, W2):
        bad.append(("Omega_e (17)", d["Omega_e"], math.sqrt(W2)))
    # and the rate we asked for: R_e solved to 2 ulp moves Omega^2 by 5 x 2u; bound: model 16 u
    if not close(d["Omega_e"], c["omega"], 16 * U, c["omega"]):
        bad.append(("Omega_e (input)", d["Omega_e"], c["omega"]))
    co = d["coefficients"]
    for key, lead, cs in (("in_plane", m * m * Izz, [co["A2"], co["A0"]]), ("out_of_plane", m * Ixx * Iyy, [co["B4"], co["B2"], co["B0"]])):
        roots = [complex(*r) for r in d["roots_s2"][key]]
        if len(roots) != len(cs):
            bad.append((f"roots_s2.{key}", len(roots), len(cs)))
            continue
        # Vieta: e_k(roots) = (-1)^k c_k / lead, the roots s^2 all negative (no cancellation in e_k)
        e = [1.0]
        for r in roots:
            e = [x + (e[j - 1] * r if j else 0) for j, x in enumerate(e + [0.0])]
        for j, cj in enumerate(cs, start=1):
            want = (-1) ** j * cj / lead
            # bound: measured 1.1e-15 (AVX2), 1.1e-15 (noAVX2) relative x 4.6: np.roots (companion
            # eigenvalues) on the polynomial in s^2/Omega^2, elementary symmetric functions of same-sign roots
            if not abs(e[j] - want) <= 5e-15 * abs(want):
                bad.append((f"roots_s2.{key} e{j}", e[j], want))
        neg = all(r.imag == 0 and r.real < 0 for r in roots)
        if neg != d["factor_verdicts"][key].startswith("all real and negative"):
            bad.append((f"factor_verdicts.{key}", d["factor_verdicts"][key], neg))
    ok = all(complex(*r).imag == 0 and complex(*r).real < 0 for k in ("in_plane", "out_of_plane") for r in d["roots_s2"][k])
    if d["linearly_stable"] != ok:
        bad.append(("linearly_stable", d["linearly_stable"], ok))
    return bad


def test_wgx_point_json_every_key():
    c = WGX_POINT
    d = run_json(["wang-gui-xu", "point", "--J2", c["J2"], "--Ixx", c["Ixx"], "--Iyy", c["Iyy"], "--Izz", c["Izz"],
                  "--m", c["m"], "--mu", c["mu"], "--a-e", c["a_E"], "--omega", c["omega"]])
    assert d["linearly_stable"] is True and d["Re_other_root"] is None       # K > 0: one root (17)
    assert wgx_point_mismatches(d, c) == []


# ============================================================ Barkin & Elipe

BE_KEYS = {"eps", "beta", "order", "source", "coefficients", "assumption_checks", "notes", "solutions"}
BE_SOLUTION_KEYS = {"psi0", "psi", "r", "p", "stable", "dh0_dpsi0", "margin0", "A11", "A12", "A22", "det", "last_term_size",
                    "terms", "series"}


def be_solution_mismatches(d, eps, beta, C, S):
    """barkin-elipe solutions --json (module docstring); C, S: {(n, k): value} from the input file."""
    from runtime.loader import load_python
    be = load_python("barkin_elipe")
    bad = [] if set(d) == BE_KEYS else [("keys", sorted(d), sorted(BE_KEYS))]
    bad += [(j, "solution keys", sorted(s)) for j, s in enumerate(d["solutions"]) if set(s) != BE_SOLUTION_KEYS]
    for key, want in (("eps", eps), ("beta", beta), ("order", int(be.SERIES_ORDER))):
        if d[key] != want:
            bad.append((key, d[key], want))
    given = {f"C_{n}_{k}": v for (n, k), v in C.items()} | {f"S_{n}_{k}": v for (n, k), v in S.items()}
    bad += [(f"coefficients.{k}", d["coefficients"].get(k), v) for k, v in given.items() if d["coefficients"].get(k) != v]
    bad += [(f"coefficients.{k}", v, 0.0) for k, v in d["coefficients"].items() if k not in given and v != 0.0]
    C31, S31, C33, S33 = C.get((3, 1), 0.0), S.get((3, 1), 0.0), C.get((3, 3), 0.0), S.get((3, 3), 0.0)
    size = abs(C31) + abs(S31) + 30 * (abs(C33) + abs(S33))
    spec = manifest_outputs("barkin_elipe", "stability_form")
    comps = next(a["components"] for a in spec["args"] if a["name"] == "coeffs")
    packed = np.array([(C if n[0] == "C" else S).get((int(n.split("_")[1]), int(n.split("_")[2])), 0.0) for n in comps])
    names = [o["name"] for o in spec["outputs"]]
    N = d["order"]
    for j, s in enumerate(d["solutions"]):
        psi0 = s["psi0"]
        h0 = (C31 * math.sin(psi0) + S31 * math.cos(psi0)) - 30 * (C33 * math.sin(3 * psi0) + S33 * math.cos(3 * psi0))
        dh0 = (C31 * math.cos(psi0) - S31 * math.sin(psi0)) - 90 * (C33 * math.cos(3 * psi0) - S33 * math.sin(3 * psi0))
        # Eq. (17): h0(psi0) = 0; bound: model, the runtime's acceptance |h0| <= 1e-11 x the bound of
        # |h0| (stationary._RESIDUAL_RTOL) after Newton, plus 8 u of rounding here
        if not abs(h0) <= (1e-11 + 8 * U) * size:
            bad.append((j, "psi0 (h0 = 0)", psi0, h0))
        # bound: model, 8 roundings of terms of size <= 3 x the bound of |h0|
        if not close(s["dh0_dpsi0"], dh0, 24 * U, 3 * size):
            bad.append((j, "dh0_dpsi0", s["dh0_dpsi0"], dh0))
        if s["margin0"] != -s["dh0_dpsi0"]:                                # exact: a sign
            bad.append((j, "margin0", s["margin0"], -s["dh0_dpsi0"]))
        ser = s["series"]
        if set(ser) != {f"{v}{k}" for v in ("psi", "r", "p") for k in range(1, N + 1)}:
            bad.append((j, "series keys", sorted(ser), N))
            continue
        # exact: Eq. (19) p1 = r1 = 0; bound: model, one rounding: p2 = 3 beta, r2 = -2 beta (closed forms)
        if ser["p1"] != 0 or ser["r1"] != 0 or not close(ser["p2"], 3 * beta, 2 * U) or not close(ser["r2"], -2 * beta, 2 * U):
            bad.append((j, "series p1, r1, p2, r2", (ser["p1"], ser["r1"], ser["p2"], ser["r2"]), (0, 0, 3 * beta, -2 * beta)))
        for v, start in (("psi", psi0), ("r", 1.0), ("p", 1.0)):
            terms = [ser[f"{v}{k}"] * eps ** k for k in range(1, N + 1)]
            want = start + sum(terms)
            # bound: model, N + 1 additions and N powers: 2 (N + 1) u of the sum of magnitudes
            if not close(s[v], want, 2 * (N + 1) * U, abs(start) + sum(map(abs, terms))):
                bad.append((j, v, s[v], want))
        T = [max(abs(ser[f"psi{k}"]), abs(ser[f"r{k}"]), abs(ser[f"p{k}"])) * eps ** k for k in range(1, N + 1)]
        # bound: model, a power and a product: 2 N u
        if len(s["terms"]) != N or not all(close(x, y, 2 * N * U, y) for x, y in zip(s["terms"], T)):
            bad.append((j, "terms", s["terms"], T))
        if s["last_term_size"] != s["terms"][-1]:                          # exact: the same float
            bad.append((j, "last_term_size", s["last_term_size"], s["terms"][-1]))
        # exact: the generated kernel on the same floats and the same packed array type
        A = dict(zip(names, (float(x) for x in be.stability_form(s["r"], s["p"], s["psi"], eps, beta, packed))))
        bad += [(j, k, s[k], A[k]) for k in ("A11", "A12", "A22") if s[k] != A[k]]
        det = A["A11"] * A["A22"] - A["A12"] ** 2
        # bound: model, two products and a difference: 3 u of the sum of magnitudes
        if not close(s["det"], det, 3 * U, abs(A["A11"] * A["A22"]) + A["A12"] ** 2):
            bad.append((j, "det", s["det"], det))
        if s["stable"] != (A["A11"] > 0 and det > 0):                      # Eq. (20)
            bad.append((j, "stable", s["stable"], A["A11"] > 0 and det > 0))
    return bad


BE_CASE = (0.05, 0.4)          # eps, beta: the README's example


def test_be_solutions_json_every_key():
    doc = json.loads((EXAMPLES / "be_coefficients.json").read_text())
    C = {(int(k.split("_")[1]), int(k.split("_")[2])): v for k, v in doc.items() if k.startswith("C_")}
    S = {(int(k.split("_")[1]), int(k.split("_")[2])): v for k, v in doc.items() if k.startswith("S_")}
    eps, beta = BE_CASE
    d = run_json(["barkin-elipe", "solutions", "--eps", eps, "--beta", beta, "--coefficients", EXAMPLES / "be_coefficients.json"])
    assert {s["stable"] for s in d["solutions"]} == {True, False} and d["assumption_checks"] is None
    assert be_solution_mismatches(d, eps, beta, C, S) == []


# ============================================================ de Moraes et al.

@pytest.fixture(scope="module")
def dm_case(tmp_path_factory):
    return dm_run(tmp_path_factory.mktemp("dm"))


def dm_run(directory):
    """The Table 6 satellite with its printed point 1 (Kovalev-Savchenko stable, as in test_cli):
    (the satellite file's document, the JSON of de-moraes verdict on it)."""
    from derive.printed import de_moraes as PR
    from runtime.de_moraes.satellites import KG_KM2, paper_satellite
    tab = next(t for t in PR.EQUILIBRIUM_TABLES if t.number == 6)
    sat = paper_satellite(6)
    doc = {"name": sat.name, "A": sat.A, "B": sat.B, "C": sat.C, "a": sat.a, "e": sat.e, "i_deg": math.degrees(sat.i),
           "mass": sat.mass, "L1": [tab.L1[0] * KG_KM2],
           "points": [{"L1": tab.L1[0] * KG_KM2, "L2": tab.L2[0] * KG_KM2, "L3": tab.L3[0] * KG_KM2,
                       "l2_deg": tab.l2_deg[0], "l3_deg": tab.l3_deg[0]}]}
    f = Path(directory) / "sat6.json"
    f.write_text(json.dumps(doc))
    return doc, run_json(["de-moraes", "verdict", "--satellite", f, "--starts", "1"]), f


DM_KEYS = {"source", "satellite", "starts", "seed", "searches", "equilibria_found", "note", "points"}
DM_POINT_KEYS = {"point", "residual", "linear_eigenvalues", "linearly_stable", "stable", "reason", "frequencies", "signs",
                 "beta", "D0", "resonances", "taylor_degree", "linear_terms_dropped"}


def krein_signs(Hm, w):
    """The sign of H2 = z^T Hm z/2 on each mode's invariant plane (the Krein signature), sampled at
    u_k = ((J Hm)^2 + omega_j^2) x, j != k ((J Hm)^2 = -omega_k^2 on mode k's plane)."""
    Jm = np.array([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1], [0, 0, -1, 0]], dtype=float)
    A2 = (Jm @ Hm) @ (Jm @ Hm)
    x = np.array([1.0, 0.37, -0.71, 0.23])
    out = []
    for wj in (w[1], w[0]):
        u = (A2 + wj ** 2 * np.eye(4)) @ x
        out.append(1 if u @ Hm @ u > 0 else -1)
    return out


def dm_mismatches(d, doc, path):
    """de-moraes verdict --json (module docstring); ``path``: the satellite file."""
    from runtime.de_moraes.cli import read_satellite
    from runtime.de_moraes.stability import available_order, scaled_residual, taylor_coefficients
    from runtime.loader import load_python
    from runtime.normal_form import kovalev_savchenko
    dm = load_python("de_moraes")
    bad = [] if set(d) == DM_KEYS else [("keys", sorted(d), sorted(DM_KEYS))]
    sat = d["satellite"]
    for k in ("A", "B", "C", "a", "e", "mass"):
        if sat[k] != doc[k]:                                           # exact: repr of the file's numbers
            bad.append((f"satellite.{k}", sat[k], doc[k]))
    # bound: model, one rounding of the conversion to radians
    if not close(sat["i"], math.radians(doc["i_deg"]), 2 * U):
        bad.append(("satellite.i", sat["i"], math.radians(doc["i_deg"])))
    if any(sat[k] != 0.0 for k in ("l", "g", "h", "l1")):               # exact: no "frozen" entry: 0
        bad.append(("satellite frozen angles", [sat[k] for k in ("l", "g", "h", "l1")], 0.0))
    n = math.sqrt(sat["mu"] / sat["a"] ** 3)
    # bound: model, a power, a division and a square root: 3 u
    if not close(sat["mean_motion"], n, 3 * U, n):
        bad.append(("satellite.mean_motion", sat["mean_motion"], n))
    In = max(doc["A"], doc["B"], doc["C"]) * n
    if [s["L1"] for s in d["searches"]] != doc["L1"]:
        bad.append(("searches.L1", [s["L1"] for s in d["searches"]], doc["L1"]))
    for s in d["searches"]:
        # bound: model, two roundings of L1 / (I n) and 3 u in n
        if not close(s["L1_over_In"], s["L1"] / In, 6 * U, abs(s["L1"] / In)):
            bad.append(("searches.L1_over_In", s["L1_over_In"], s["L1"] / In))
    if d["equilibria_found"] != sum(len(s["equilibria"]) for s in d["searches"]):
        bad.append(("equilibria_found", d["equilibria_found"], sum(len(s["equilibria"]) for s in d["searches"])))
    satellite, _, _ = read_satellite(path)
    for pt, got in zip(doc["points"], d["points"]):
        if set(got) != DM_POINT_KEYS:
            bad.append(("point keys", sorted(got), sorted(DM_POINT_KEYS)))
        want = {"L1": pt["L1"], "L2": pt["L2"], "L3": pt["L3"], "l2": math.radians(pt["l2_deg"]), "l3": math.radians(pt["l3_deg"])}
        # exact: the same function of the same floats
        if got["residual"] != scaled_residual(satellite, *(got["point"][k] for k in ("L1", "L2", "L3", "l2", "l3"))):
            bad.append(("residual", got["residual"], "scaled_residual"))
        if got["taylor_degree"] != max(4, min(available_order(), 6)) or got["linear_terms_dropped"] is not True:
            bad.append(("taylor_degree / linear_terms_dropped", (got["taylor_degree"], got["linear_terms_dropped"]), 4))
        # bound: model, one rounding of the conversion to radians
        bad += [(f"point.{k}", got["point"][k], v) for k, v in want.items() if not close(got["point"][k], v, 2 * U)]
        # the eigenvalues of J H in physical units, H the generated Hessian (by the manifest's argument names)
        spec = manifest_outputs("de_moraes", "hessian")
        vals = dict(want, l1=0.0, l=0.0, g=0.0, h=0.0, a=sat["a"], e=sat["e"], i=sat["i"], A=sat["A"], B=sat["B"], C=sat["C"], mu=sat["mu"])
        H = np.array(dm.hessian(*(vals[a["name"]] for a in spec["args"])), dtype=float).reshape(4, 4)
        Jm = np.array([[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1], [0, 0, -1, 0]], dtype=float)
        lam = np.linalg.eigvals(Jm @ H)
        scale = float(np.max(np.abs(lam)))
        written = [complex(*z) for z in got["linear_eigenvalues"]]
        # bound: model, a backward-stable eigensolver (LAPACK dgeev) on the scaled (nondimensional) matrix
        # of the CLI and on the physical one here: k n u max|lambda| with n = 4, k = 4, eigenvalue
        # condition ~1 (simple, well separated): 16 u.  (A measured 2.9e-18 x 35 = 1e-16 held on an
        # AVX2 EPYC and failed by 1.6x on an AVX-512 Xeon: below one ulp of max|lambda|.)
        unmatched = [z for z in written if not min(abs(z - l) for l in lam) <= 16 * U * scale]
        if len(written) != 4 or unmatched:
            bad.append(("linear_eigenvalues", written, list(lam)))
        # bound: decision threshold, analyse_point's |Re lambda| <= tol max|lambda| (tol = 1e-8)
        lin = bool(np.all(np.abs(lam.real) <= 1e-8 * scale))
        if got["linearly_stable"] != lin:
            bad.append(("linearly_stable", got["linearly_stable"], lin))
        if got["frequencies"] is None:
            continue
        w = sorted((abs(l.imag) for l in lam if l.imag > 0), reverse=True)
        # bound: measured 2.9e-16 (AVX2), 2.9e-16 (noAVX2) of max|lambda| x 5.1: the normaliser's
        # frequencies (from the invariants b, c of J P) against the eigenvalues here
        if not all(abs(x - y) <= 1.5e-15 * scale for x, y in zip(got["frequencies"], w)):
            bad.append(("frequencies", got["frequencies"], w))
        if got["signs"] != krein_signs(H, w):
            bad.append(("signs", got["signs"], krein_signs(H, w)))
        (b11, b12), (b21, b22) = got["beta"]
        if b12 != b21:                                                  # exact: one symmetric matrix
            bad.append(("beta symmetric", b12, b21))
        taylor = {e: c for e, c in taylor_coefficients(satellite, *(got["point"][k] for k in ("L1", "L2", "L3", "l2", "l3")),
                                                       order=4).items() if sum(e) >= 2}
        ks = kovalev_savchenko(taylor, order=4)
        if [list(r) for r in ks.beta] != got["beta"]:                  # exact: the same normaliser on the same floats
            bad.append(("beta", got["beta"], ks.beta))
        a1, a2 = (sg * f / n for sg, f in zip(got["signs"], got["frequencies"]))
        D0 = -(b11 * a2 ** 2 - 2 * b12 * a1 * a2 + b22 * a1 ** 2)
        terms = abs(b11) * a2 ** 2 + 2 * abs(b12 * a1 * a2) + abs(b22) * a1 ** 2
        # de Moraes (41) from the written beta's and alpha_k = sign_k omega_k / n; bound: model, the
        # frequencies' round trip through rad/s (2 u each) and 8 roundings here: 16 u of the terms
        if not close(got["D0"], D0, 16 * U, terms):
            bad.append(("D0 (41)", got["D0"], D0))
        res = [(k1, k2) for order in range(1, 5) for k1 in range(order + 1) for k2 in {order - k1, k1 - order}
               # bound: decision threshold, the normaliser's tol = 1e-8 x omega1
               if not (k1 == 0 and k2 <= 0) and abs(k1 * a1 + k2 * a2) <= 1e-8 * abs(a1)]
        # bound: decision threshold, D0 = 0 within 1e-8 x its terms
        ks = lin and not res and abs(D0) > 1e-8 * terms
        if got["stable"] != ks or (got["resonances"] != []) != bool(res):
            bad.append(("stable / resonances", (got["stable"], got["resonances"]), (ks, res)))
        if got["stable"] and not got["reason"].startswith("Kovalev-Savchenko conditions hold"):
            bad.append(("reason", got["reason"], "Kovalev-Savchenko conditions hold ..."))
    return bad


def test_dm_verdict_json_every_key(dm_case):
    doc, d, path = dm_case
    assert d["points"][0]["stable"] is True and d["points"][0]["signs"] == [1, -1]   # the case is the KS one
    assert dm_mismatches(d, doc, path) == []


# ============================================================ the checks can fail

def test_planted_writer_errors_are_caught(tmp_path, monkeypatch, long_results):
    """Each writer with two columns exchanged under an unchanged header (in memory: its source with the
    two expressions swapped, compiled and monkeypatched), run as the command runs it: the checks above
    report exactly those columns."""
    from runtime.regular_precessions import cli as rp_cli, figures, long_runs as L
    from runtime.wang_gui_xu import cli as wgx_cli
    swap_w = _planted(figures.write_csv, 'pmap.data["omega1"].ravel(), pmap.data["omega2"].ravel()',
                      'pmap.data["omega2"].ravel(), pmap.data["omega1"].ravel()')
    with monkeypatch.context() as mp:                     # omega1 <-> omega2 in figures.write_csv
        mp.setattr(figures, "write_csv", swap_w)
        path = _run_rp_map(tmp_path / "rp", *RP_MAP)      # the CLI imports write_csv at run time
        bad_cli = rp_csv_mismatches(path, *RP_MAP)
        from runtime.regular_precessions.maps import precession_map
        fam, ar, br, n = RP_FIG
        figures.write_csv(tmp_path / "fig.csv", precession_map(fam, ar, br, n, backend="python"))
        bad_fig = rp_csv_mismatches(tmp_path / "fig.csv", *RP_FIG)
    # (and "omega1/omega2" on the saddle-centre rows, whose lone omega1 moves to the omega2 column)
    swapped = {"omega1 >= omega2", "omega1", "omega2"}
    for bad in (bad_cli, bad_fig):
        assert swapped <= {m[1] for m in bad} <= swapped | {"omega1/omega2"}, bad
    swap_i = _planted(wgx_cli.write_map_csv, "repr(float(Iyy[j])), repr(float(Izz[j]))", "repr(float(Izz[j])), repr(float(Iyy[j]))")
    with monkeypatch.context() as mp:                     # Iyy <-> Izz in wang-gui-xu's write_map_csv
        mp.setattr(wgx_cli, "write_map_csv", swap_i)
        bad = wgx_map_mismatches(_run_wgx_map(tmp_path / "wgx", WGX_CASE), WGX_CASE)
    assert {"sigma_x (42)", "sigma_y (42)"} <= {m[1] for m in bad}, bad
    swap_t = _planted(L.write_csv, '"" if r.t_departure is None else f"{r.t_departure / (2 * math.pi):.6g}",\n'
                      '                        f"{r.orbits_run:.6g}"',
                      'f"{r.orbits_run:.6g}",\n                        "" if r.t_departure is None else '
                      'f"{r.t_departure / (2 * math.pi):.6g}"')
    swap_t(tmp_path / "long.csv", long_results)           # t_departure <-> orbits_run in long_runs.write_csv
    bad = long_run_mismatches(tmp_path / "long.csv", long_results)
    assert {m[1] for m in bad} == {"orbits_run", "t_departure"}, bad
    swap_v = _planted(rp_cli._verdict_dict, '"b": v.b, "c": v.c', '"b": v.c, "c": v.b')
    with monkeypatch.context() as mp:                     # b <-> c in regular-precessions verdict --json
        mp.setattr(rp_cli, "_verdict_dict", swap_v)
        point = RP_VERDICT_POINTS[0]
        d = run_json(["regular-precessions", "verdict", "--family", point[0], "--alpha", point[1], "--beta", point[2]])
    assert {m[0] for m in rp_verdict_mismatches(d, *point)} == {"b", "c"}


def _swap(doc, path_a, path_b):
    """A copy of the JSON document with the values at two key paths exchanged."""
    import copy
    out = copy.deepcopy(doc)

    def slot(path):
        node = out
        for k in path[:-1]:
            node = node[k]
        return node, path[-1]
    (na, ka), (nb, kb) = slot(path_a), slot(path_b)
    na[ka], nb[kb] = nb[kb], na[ka]
    return out


def test_planted_document_errors_are_caught(dm_case):
    """Two values of one JSON document exchanged (after the command wrote it): the checks name them."""
    c = WGX_POINT
    wgx = run_json(["wang-gui-xu", "point", "--J2", c["J2"], "--Ixx", c["Ixx"], "--Iyy", c["Iyy"], "--Izz", c["Izz"],
                    "--m", c["m"], "--mu", c["mu"], "--a-e", c["a_E"], "--omega", c["omega"]])
    bad = wgx_point_mismatches(_swap(wgx, ("sigma_x",), ("sigma_y",)), c)
    assert {m[0] for m in bad} == {"sigma_x", "sigma_y"}, bad
    bad = wgx_point_mismatches(_swap(wgx, ("coefficients", "A2"), ("coefficients", "B2")), c)
    assert {m[0] for m in bad} == {"roots_s2.in_plane e1", "roots_s2.out_of_plane e2"}, bad
    doc = json.loads((EXAMPLES / "be_coefficients.json").read_text())
    C = {(int(k.split("_")[1]), int(k.split("_")[2])): v for k, v in doc.items() if k.startswith("C_")}
    S = {(int(k.split("_")[1]), int(k.split("_")[2])): v for k, v in doc.items() if k.startswith("S_")}
    eps, beta = BE_CASE
    be = run_json(["barkin-elipe", "solutions", "--eps", eps, "--beta", beta, "--coefficients", EXAMPLES / "be_coefficients.json"])
    bad = be_solution_mismatches(_swap(be, ("solutions", 0, "A12"), ("solutions", 0, "A22")), eps, beta, C, S)
    assert {m[1] for m in bad} == {"A12", "A22"} and {m[0] for m in bad} == {0}, bad
    sdoc, dm, path = dm_case
    bad = dm_mismatches(_swap(dm, ("points", 0, "signs", 0), ("points", 0, "signs", 1)), sdoc, path)
    assert {m[0] for m in bad} == {"signs"}, bad
    bad = dm_mismatches(_swap(dm, ("points", 0, "beta", 0, 0), ("points", 0, "beta", 1, 1)), sdoc, path)
    assert {m[0] for m in bad} == {"beta", "D0 (41)"}, bad
