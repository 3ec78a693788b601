"""Smoke test of the benchmark (`python -m runtime.wang_gui_xu.bench --quick --json ...`).

Checks only that the run completes and reports sane numbers - no timing targets (those
depend on the machine; `make bench` prints PASS/MISS for them).  The eigenvalue check is
an independent cross-check of the generated criterion: on the eigvals sub-batch the
criterion (39)-(40) and "max Re(lambda) <= tol * max|lambda|" of D (35) must agree on
all of the points (measured: 100 %).
"""
import json
import math
import subprocess
import sys

from runtime.loader import REPO_ROOT


def _positive(x):
    return isinstance(x, (int, float)) and math.isfinite(x) and x > 0


def test_bench_quick_json(tmp_path):
    out = tmp_path / "bench.json"
    # --no-derive: a cold derive is already run once by tests/test_generated_fresh.py
    proc = subprocess.run([sys.executable, "-m", "runtime.wang_gui_xu.bench", "--quick", "--no-derive", "--json", str(out)],
                          cwd=REPO_ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    for text in ("ns/point", "eigvals", "operation count", "machine:"):
        assert text in proc.stdout, text
    assert "PASS" in proc.stdout or "MISS" in proc.stdout
    res = json.loads(out.read_text())

    for key in ("config", "timings_ns_per_point", "ratios", "targets", "verdicts",
                "op_counts", "machine", "derive"):
        assert key in res, key
    assert res["config"]["quick"] is True and res["config"]["repeat"] == 1
    assert res["config"]["n"] > 0 and 0 < res["config"]["n_eig"] <= res["config"]["n"]

    t = res["timings_ns_per_point"]
    for key in ("c_batch", "numpy", "eigvals", "c_raw_ctypes", "numpy_blocked"):
        assert _positive(t[key]), (key, t[key])
    for key in ("eigvals_over_c", "eigvals_over_numpy"):
        assert _positive(res["ratios"][key]), key
    for key in ("c", "numpy"):
        assert isinstance(res["targets"][key]["pass"], bool)
        assert res["targets"][key]["target_ratio"] > 0

    v = res["verdicts"]
    assert v["n_sub"] == res["config"]["n_eig"] and v["tol_rel"] > 0
    # The eigenvalue verdict (max Re(lambda) <= tol |lambda|_max, tol = 1e-8) is decided far from
    # its tolerance on both classes of the criterion, so the two cannot disagree by rounding:
    # bound: measured 2.5e-15 (AVX2), 2.6e-15 (noAVX2) x 4 (rounding of eigvals at stable points)
    assert v["max_rel_re_where_criterion_stable"] <= 1.1e-14, v
    # bound: measured 6.26e-3 (AVX2), 6.26e-3 (noAVX2) / 4 (a lower bound: the least unstable
    # point of the seeded batch; a property of the points, not of rounding)
    assert v["min_rel_re_where_criterion_unstable"] >= 1.5e-3, v
    # exact: fractions of agreeing verdicts (counts, no rounding); with the separation above
    # (<= 1.1e-14 and >= 1.5e-3 around tol = 1e-8) every point agrees (measured 100 % in every run)
    assert v["agreement_c_eigvals"] == 1.0, v
    # exact: (the same)
    assert v["agreement_numpy_eigvals"] == 1.0, v
    # exact: the C and numpy kernels run the same + - * / in the same order (no libm call,
    # -ffp-contract=off), so their verdicts are identical
    assert v["agreement_c_numpy_full"] == 1.0, v

    oc = res["op_counts"]
    for name in ("linearly_stable", "equilibrium_char_coeffs"):
        assert isinstance(oc[name]["python"], int) and oc[name]["python"] > 0, (name, oc[name])
        assert oc[name]["python"] == oc[name]["c_header"], (name, oc[name])

    assert res["derive"] is None and "derive timing: skipped (--no-derive)" in proc.stdout

    m = res["machine"]
    assert m["numpy"] and m["cpu"] and m["cc"]
