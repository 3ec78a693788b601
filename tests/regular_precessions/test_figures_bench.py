"""`make figures` and `make bench` for the regular precessions: they run and write what they say.

The diagrams' content is checked elsewhere (the map against the per-point verdict in
tests/test_cli.py, the long runs against the linear motion in test_dynamics.py); here: the files,
their columns, their agreement with the per-point verdict at sampled rows, determinism of the
PNG writer, and the long runs wired into `make figures`."""
import csv
import math
import subprocess
import sys

import pytest

from runtime.loader import REPO_ROOT
from runtime.regular_precessions import verdict as V
from runtime.regular_precessions.figures import CSV_COLUMNS, main


@pytest.fixture(scope="module")
def figures(tmp_path_factory):
    out = tmp_path_factory.mktemp("rpfig")
    assert main(["--out", str(out / "a"), "--n", "21", "--n-fine", "61", "--orbits", "2"]) == 0
    assert main(["--out", str(out / "b"), "--n", "21", "--n-fine", "61", "--orbits", "0"]) == 0
    return out


def test_figures_written_with_csv(figures):
    a = figures / "a"
    assert sorted(p.name for p in a.iterdir()) == sorted(
        [f"rp_{f}.{x}" for f in V.FAMILIES for x in ("png", "csv")] + ["rp_long_runs.png", "rp_long_runs.csv"])
    for fam in V.FAMILIES:
        assert (a / f"rp_{fam}.png").stat().st_size > 10_000
        rows = list(csv.DictReader(open(a / f"rp_{fam}.csv")))
        assert tuple(rows[0].keys()) == CSV_COLUMNS and len(rows) == 21 * 21
        assert {r["region"] for r in rows} <= set(V.REGIONS)
        for r in rows[::37]:      # sampled rows against the per-point (numpy) verdict
            v = V.verdict(fam, float(r["alpha"]), float(r["beta"]))
            assert r["region"] == v.region, (fam, r)
    # --orbits 0 skips the long runs; the diagrams are byte-identical (deterministic PNG writer)
    assert sorted(p.name for p in (figures / "b").iterdir()) == sorted(
        f"rp_{f}.{x}" for f in V.FAMILIES for x in ("png", "csv"))
    for fam in V.FAMILIES:
        assert (a / f"rp_{fam}.png").read_bytes() == (figures / "b" / f"rp_{fam}.png").read_bytes(), fam


def test_long_runs_are_part_of_the_figures(figures):
    rows = list(csv.DictReader(open(figures / "a" / "rp_long_runs.csv")))
    assert len(rows) == 6 and {r["region"] for r in rows} == {"energy", "gyroscopic", "unstable"}
    assert all(float(r["orbits_run"]) <= 2 for r in rows)


def test_bench_quick():
    p = subprocess.run([sys.executable, "-m", "runtime.regular_precessions.bench", "--quick"], cwd=REPO_ROOT,
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    for text in ("rp_cylindrical_normal_form_n, 300 x 300", "whole map as the CLI computes it",
                 "general Python normaliser", "ratio normaliser / C kernel"):
        assert text in p.stdout, text
    us = float(p.stdout.split("us/point")[0].split(":")[-1])
    ratio = float(p.stdout.split("ratio normaliser / C kernel:")[1].split()[0])
    assert math.isfinite(us) and us > 0 and math.isfinite(ratio) and ratio > 0
