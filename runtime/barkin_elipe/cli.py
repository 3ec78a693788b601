"""``python -m runtime barkin-elipe ...``: stationary solutions of Section 5 for your satellite.

Action ``solutions``: the stationary solutions psi0 -> (psi, r, p) of the unrestricted problem
(the eps-series (16) to order N) with the sufficient stability condition (20), for the
coefficients C_{n,k}, S_{n,k} of a JSON file or of a body of point masses
(``runtime.barkin_elipe.bodies``).  Thin layer over ``runtime.barkin_elipe.stationary``.
"""
from __future__ import annotations

import math
import re
import warnings

from ..cli import UsageError, add_action, json_number, plain, positive_float, positive_int, print_json, read_json
from ..validation import InputError

HELP = "Barkin & Elipe (1994): stationary motions of a satellite with a sphere of inertia"

EXAMPLE = """  python -m runtime barkin-elipe solutions --eps 0.05 --beta 0.4 \\
      --coefficients runtime/examples/be_coefficients.json
  python -m runtime barkin-elipe solutions --eps 0.05 --beta 0.4 \\
      --point-masses runtime/examples/be_point_masses.json --json

--coefficients FILE: {"C_3_1": 0.02, "S_3_3": 0.005, ...} (paper convention of Eq. (2),
  3 <= n <= N + 3, n - k even; missing entries 0; keys starting with "_" are comments).
--point-masses FILE: {"R": 1.0, "masses": [m1, ...], "positions": [[xi, eta, zeta], ...]}
  (body frame, zeta normal to the orbit plane, O the centre of mass; R the mean radius, the
  unit of eps = R/a).  The centre of mass, the sphere of inertia and the plane of dynamical
  symmetry O-xi-eta are checked."""

_NAME = re.compile(r"^([CS])_(\d+)_(\d+)$")


def add_commands(actions):
    from .stationary import series_order
    N = series_order()
    p = add_action(actions, "solutions", run=run_solutions,
                   help="stationary solutions (16) and their stability (20)",
                   description=__doc__.split("\n\n")[1].replace("\n", " "), example=EXAMPLE)
    p.add_argument("--eps", type=positive_float, required=True, help="eps = R/a, 0 < eps < 1")
    p.add_argument("--beta", type=positive_float, required=True, help="beta = I/(mu R^2) > 0")
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--coefficients", metavar="FILE", help="JSON file of C_n_k, S_n_k")
    src.add_argument("--point-masses", metavar="FILE", help="JSON file of a body of point masses")
    p.add_argument("--order", type=positive_int, default=N,
                   help=f"terms of the series (16), 1..{N} (the generated SERIES_ORDER; "
                        "make derive BE_ORDER=K for more)")
    p.add_argument("--json", action="store_true", help="one JSON document on stdout")


def _read_coefficients(path, n_max):
    doc = read_json("--coefficients", path)
    if not isinstance(doc, dict):
        raise UsageError("--coefficients", f"{path} must hold a JSON object {{\"C_3_1\": value, ...}}")
    C, S = {}, {}
    for key, value in doc.items():
        if key.startswith("_"):
            continue
        m = _NAME.match(key)
        if not m:
            raise UsageError("--coefficients", f"entry {key!r} is not a coefficient name C_n_k or S_n_k")
        kind, n, k = m.group(1), int(m.group(2)), int(m.group(3))
        if not (3 <= n <= n_max and 0 <= k <= n):
            raise UsageError("--coefficients", f"entry {key}: needs 3 <= n <= {n_max} and 0 <= k <= n")
        (C if kind == "C" else S)[(n, k)] = json_number("--coefficients", key, value)
    return C, S


def _read_point_masses(path):
    from .bodies import coefficients_from_point_masses
    doc = read_json("--point-masses", path)
    if not isinstance(doc, dict):
        raise UsageError("--point-masses", f"{path} must hold a JSON object with R, masses, positions")
    extra = sorted(k for k in doc if not k.startswith("_") and k not in ("R", "masses", "positions"))
    if extra:
        raise UsageError("--point-masses", f"unknown entries {extra} (expected R, masses, positions)")
    for key in ("R", "masses", "positions"):
        if key not in doc:
            raise UsageError("--point-masses", f"entry {key!r} is missing")
    R = json_number("--point-masses", "R", doc["R"], positive=True)
    masses, positions = doc["masses"], doc["positions"]
    if not isinstance(masses, list) or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in masses):
        raise UsageError("--point-masses", "masses must be a list of numbers")
    if not isinstance(positions, list) or not all(
            isinstance(p, list) and len(p) == 3 and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in p)
            for p in positions):
        raise UsageError("--point-masses", "positions must be a list of [xi, eta, zeta] number triples")
    try:
        C, S, low = coefficients_from_point_masses(masses, positions, R)
    except InputError as exc:
        raise UsageError("--point-masses", str(exc)) from None
    return C, S, low


def _name(kind, n, k):
    return f"{kind}_{n}_{k}"


def run_solutions(args, progress):
    from .stationary import series_order, stationary_solutions, validate_coefficients
    N = series_order()
    if args.order > N:
        raise UsageError("--order", f"must be <= {N} (SERIES_ORDER of the generated module; "
                                    f"make derive BE_ORDER={args.order} builds more), got {args.order}")
    if args.eps >= 1.0:
        raise UsageError("--eps", f"must be < 1 (eps = R/a >= 1: the expansion (1) diverges), got {plain(args.eps)}")
    low = None
    if args.coefficients is not None:
        C, S = _read_coefficients(args.coefficients, N + 3)
        source = {"coefficients": str(args.coefficients)}
    else:
        progress(f"Poinsot integrals of the point masses in {args.point_masses}")
        C, S, low = _read_point_masses(args.point_masses)
        source = {"point_masses": str(args.point_masses)}
    try:
        validate_coefficients(C, S)
    except InputError as exc:
        raise UsageError("--coefficients" if args.coefficients is not None else "--point-masses", str(exc)) from None
    progress(f"roots of h0 = E3 and the series (16) to order {args.order}")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            sols = stationary_solutions(args.eps, args.beta, C, S, order=args.order)
        except InputError as exc:     # inputs validated above: what is left is eps (too large)
            raise UsageError("--eps", str(exc)) from None
    notes = [str(w.message) for w in caught]
    for note in notes:
        progress(f"note: {note}")
    coeffs = {_name("C", n, k): v for (n, k), v in sorted(C.items())}
    coeffs.update({_name("S", n, k): v for (n, k), v in sorted(S.items())})
    if args.json:
        print_json({
            "eps": args.eps, "beta": args.beta, "order": args.order, "source": source,
            "coefficients": coeffs, "assumption_checks": low, "notes": notes,
            "solutions": [{
                "psi0": s.psi0, "psi": s.psi, "r": s.r, "p": s.p, "stable": s.stable,
                "dh0_dpsi0": s.dh0_dpsi0, "margin0": s.margin0, "A11": s.A11, "A12": s.A12,
                "A22": s.A22, "det": s.det, "last_term_size": s.last_term_size,
                "terms": s.terms, "series": s.coefficients} for s in sols]})
        return 0
    print(f"Barkin & Elipe (1994), Section 5: stationary solutions at eps = {plain(args.eps)}, "
          f"beta = {plain(args.beta)}, series (16) to eps^{args.order}")
    shown = {k: v for k, v in coeffs.items() if v != 0.0}
    print("coefficients (Eq. 2 convention; others 0): "
          + ", ".join(f"{k} = {v:.6g}" for k, v in shown.items()))
    if low is not None:
        print("body checks (centre of mass, sphere of inertia): max |C_1_k|, |C_2_k|, |S_..| = "
              f"{max(abs(v) for v in low.values()):.2g}")
    if not sols:
        print("no simple root of h0 = E3: no stationary solution of the series (16)")
        return 0
    head = (f"{'psi0 [deg]':>12} {'psi [deg]':>12} {'r = rho/a':>12} {'p':>12} "
            f"{'-dh0/dpsi0':>11} {'A11':>11} {'det A':>11} {'T_N':>9}  stable (20)")
    print(head)
    print("-" * len(head))
    for s in sols:
        print(f"{math.degrees(s.psi0):12.6f} {math.degrees(s.psi) % 360.0:12.6f} {s.r:12.9f} {s.p:12.9f} "
              f"{s.margin0:11.4g} {s.A11:11.4g} {s.det:11.4g} {s.last_term_size:9.2g}  "
              f"{'yes' if s.stable else 'no'}")
    print(f"{sum(s.stable for s in sols)} of {len(sols)} solutions satisfy the sufficient condition (20); "
          "T_N: size of the last series term (truncation estimate); psi shown mod 360 deg")
    return 0
