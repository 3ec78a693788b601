"""`make accuracy`: accuracy of the WGX kernels against the 50-digit derived reference.

    python -m runtime.wang_gui_xu.accuracy [--n-acc 16] [--n-map 201]

Prints, per figure case: max relative error of equilibrium_char_coeffs (Python, C) and of the
literal Appendix form char_coeffs with Omega_e from (17) in double, the digits lost by the latter,
and the number of stability verdicts (criterion on each form) that differ from the 50-digit
verdict on an n x n map.
"""
import argparse

import numpy as np

from . import constants
from tools import wgx_reference as ref
from .ckernels import load_c, load_python


def measure_case(J2, a, n_acc, n_map, py, c):
    pts = ref.case_points(J2, a, n_acc)
    mu, Re, eps, m, Ixx, Iyy, Izz = pts
    acc_py = np.array(py.equilibrium_char_coeffs(*pts))
    acc_c = np.array([c.equilibrium_char_coeffs(*[float(v[i]) for v in pts]) for i in range(Ixx.size)]).T
    Om = np.sqrt(py.omega_e_squared(*pts))
    raw = np.array(py.char_coeffs(mu, Om, Re, eps, m, Ixx, Iyy, Izz))
    e_py = e_c = e_raw = 0.0
    raw_errs = []
    for i in range(Ixx.size):
        p = [v[i] for v in pts]
        r, sc = ref.reference_coeffs(*p), ref.natural_scales(*p)
        e_py = max(e_py, *ref.relative_errors(acc_py[:, i], r, sc))
        e_c = max(e_c, *ref.relative_errors(acc_c[:, i], r, sc))
        er = ref.relative_errors(raw[:, i], r, sc)
        raw_errs.extend(er)
        e_raw = max(e_raw, *er)
    # verdicts on a map
    pts = ref.case_points(J2, a, n_map)
    mu, Re, eps, m, Ixx, Iyy, Izz = pts
    v_acc = py.linearly_stable(*pts)
    Om = np.sqrt(py.omega_e_squared(*pts))
    v_raw = py.stable_from_coeffs(m, Ixx, Iyy, Izz, *py.char_coeffs(mu, Om, Re, eps, m, Ixx, Iyy, Izz))
    differ = np.nonzero(v_acc != v_raw)[0]
    rng = np.random.default_rng(0)
    sample = rng.choice(Ixx.size, size=min(200, Ixx.size), replace=False)
    check = np.union1d(differ, sample)
    v_ref = {i: ref.reference_stable(*[v[i] for v in pts]) for i in check}
    boundary = [i for i in check if v_ref[i] is None]
    raw_flips = sum(v_raw[i] != v_ref[i] for i in check if v_ref[i] is not None)
    acc_flips = sum(v_acc[i] != v_ref[i] for i in check if v_ref[i] is not None)
    return dict(J2=J2, Ixx_over_m=a, err_py=e_py, err_c=e_c, err_raw=e_raw,
                raw_flips=int(raw_flips), acc_flips=int(acc_flips), n_map=n_map * n_map,
                checked=len(check) - len(boundary), differ=len(differ), boundary=len(boundary),
                raw_median=float(np.median(raw_errs)))


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m runtime.wang_gui_xu.accuracy", description=__doc__.splitlines()[0])
    ap.add_argument("--n-acc", type=int, default=16)
    ap.add_argument("--n-map", type=int, default=201)
    a = ap.parse_args(argv)
    py, c = load_python(), load_c()
    print(f"{'fig':>3} {'J2':>6} {'Ixx/m':>7} {'err eq py':>10} {'err eq C':>10} {'raw max':>10} "
          f"{'raw median':>10} {'digits lost':>11} {'raw flips':>12} {'acc flips':>9} {'boundary':>8}")
    for fig, (J2, am) in sorted(constants.FIGURES.items()):
        r = measure_case(J2, am, a.n_acc, a.n_map, py, c)
        lost = 16 + np.log10(max(r["raw_median"], 1e-16))
        print(f"{fig:>3} {J2:>6} {am:>7.0e} {r['err_py']:>10.2e} {r['err_c']:>10.2e} {r['err_raw']:>10.2e} "
              f"{r['raw_median']:>10.2e} {lost:>11.1f} {r['raw_flips']:>5}/{r['n_map']:<6} "
              f"{r['acc_flips']:>4}/{r['checked']:<4} {r['boundary']:>8}", flush=True)


if __name__ == "__main__":
    main()
