"""`make figures` and `make bench` for de Moraes: they run, write what they say, and print
numbers that agree with the independent checks (the L4 critical mass ratio of Deprit &
Deprit-Bartholome 1967, 0.0109136676; the e-orders of tests/de_moraes/test_series.py)."""
import csv
import math
import subprocess
import sys

import pytest

from runtime.loader import REPO_ROOT


@pytest.fixture(scope="module")
def figures(tmp_path_factory):
    out = tmp_path_factory.mktemp("dmfig")
    p = subprocess.run([sys.executable, "-m", "runtime.de_moraes.figures", "--out", str(out), "--n", "5"],
                       cwd=REPO_ROOT, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    return out, p.stderr


def test_figures_written_with_csv(figures):
    out, _ = figures
    for stem in ("dm_series_error", "dm_d0_l4", "dm_ks_map"):
        assert (out / f"{stem}.png").stat().st_size > 10_000
        rows = list(csv.reader(open(out / f"{stem}.csv")))
        assert len(rows) > 5
    assert len(list(csv.reader(open(out / "dm_ks_map.csv")))) == 1 + 25


def test_series_error_csv_shows_the_orders(figures):
    out, _ = figures
    rows = [list(map(float, r)) for r in list(csv.reader(open(out / "dm_series_error.csv")))[1:]]
    for k in (1, 2, 3):
        e0, e1 = rows[0][0], rows[1][0]
        slope = math.log(rows[1][k] / rows[0][k]) / math.log(e1 / e0)
        # bound: decision midpoint between the order k + 1 of a right e^k series and the k of a
        # wrong one (measured within 0.03 at the smallest e, mpmath: every environment alike)
        assert abs(slope - (k + 1)) < 0.5, (k, slope)


def test_mu_c_printed_matches_the_published_value(figures):
    _, err = figures
    line = next(x for x in err.splitlines() if "mu_c =" in x)
    mu_c = float(line.split("mu_c =")[1].split()[0])
    # bound: the print's rounding, one unit of its 10th decimal (Deprit & Deprit-Bartholome's
    # 0.0109136676 is truncated: measured 7.7e-11 above it, tests/test_normal_form.py)
    assert abs(mu_c - 0.0109136676) < 1e-10


def test_bench_quick():
    p = subprocess.run([sys.executable, "-m", "runtime.de_moraes.bench", "--quick"], cwd=REPO_ROOT,
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    for text in ("e-order 1:", "order 4:", "order 8:", "one full verdict", "C, direct call",
                 "sympy.lambdify", "agreement numpy vs lambdify"):
        assert text in p.stdout, text
    agree = float(p.stdout.split("agreement numpy vs lambdify")[1].split(":")[1].split()[0])
    assert agree < 6e-15      # bound: measured 1.5e-15 (AVX-512, AVX2, noAVX2) x 4
