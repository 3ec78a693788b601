"""``python -m runtime de-moraes verdict``: equilibria and Kovalev-Savchenko verdicts for a satellite.

For a satellite (a JSON file, or one of the paper's inertia sets with ``--table``) on a frozen
Keplerian orbit: the equilibria of the reduced system (Section 3) found at each L1
(``runtime.de_moraes.equilibria``), each with its linear and Kovalev-Savchenko verdict,
frequencies, D0 and resonances (``runtime.de_moraes.stability``); and the same analysis, with
the linear terms dropped as in the paper's Steps II-IV, at any points the file lists.  The
stated model has no equilibrium with L2 > 0 (registry entry dm:sec7-equilibria): an empty
list of equilibria is the expected answer, and is said so.
"""
from __future__ import annotations

import math

from ..cli import UsageError, add_action, finite_float, json_number, plain, positive_int, print_json, read_json
from ..validation import InputError

HELP = "de Moraes et al. (2009): gravity-gradient attitude equilibria, Kovalev-Savchenko verdicts"

EXAMPLE = """  python -m runtime de-moraes verdict --satellite runtime/examples/dm_satellite.json
  python -m runtime de-moraes verdict --table 6 --json
  python -m runtime de-moraes verdict --table 4 --L1 3.82102 --point 3.82102 4.45568 4.25629 -49.44 209.6

--satellite FILE: {"name": "...", "A": .., "B": .., "C": .. [kg m^2], "a": .. [m], "e": ..,
  "i_deg": .., "mass": .. [kg], optional "mu" [m^3/s^2] (default Earth), "frozen": {"l_deg",
  "g_deg", "h_deg", "l1_deg"} (default 0: perigee), "L1": [..] [kg m^2/s] (default: the scan
  below), "points": [{"L1", "L2", "L3" [kg m^2/s], "l2_deg", "l3_deg"}, ...]}.
Without --satellite: the satellite of --table (default 4), at the L1 scan
  L1 / (I n) = +-0.1, +-1, +-10, +-100 (I = max(A, B, C), n the mean motion)."""

SCAN = (-100.0, -10.0, -1.0, -0.1, 0.1, 1.0, 10.0, 100.0)
_SAT_KEYS = {"name", "A", "B", "C", "a", "e", "i_deg", "mass", "mu", "frozen", "L1", "points"}
_FROZEN_KEYS = ("l_deg", "g_deg", "h_deg", "l1_deg")
_POINT_KEYS = ("L1", "L2", "L3", "l2_deg", "l3_deg")


def add_commands(actions):
    from .satellites import INERTIA_SETS
    p = add_action(actions, "verdict", run=run_verdict, help="equilibria and their stability verdicts",
                   description=__doc__.split("\n\n")[1].replace("\n", " "), example=EXAMPLE)
    src = p.add_mutually_exclusive_group()
    src.add_argument("--satellite", metavar="FILE", help="JSON file of the satellite (see example)")
    src.add_argument("--table", type=int, choices=sorted(INERTIA_SETS), default=None,
                     help="the paper's satellite of this table (default 4 when no --satellite)")
    p.add_argument("--L1", type=finite_float, nargs="+", metavar="L1", default=None,
                   help="L1 values [kg m^2/s] to search at (overrides the file and the scan)")
    p.add_argument("--point", type=finite_float, nargs=5, action="append", metavar=("L1", "L2", "L3", "L2_DEG", "L3_DEG"),
                   help="a point to analyse with the linear terms dropped: L1 L2 L3 [kg m^2/s] l2 l3 [deg] "
                        "(repeatable; added to the points of the file)")
    p.add_argument("--starts", type=positive_int, default=200, help="starting points of the search per L1")
    p.add_argument("--seed", type=int, default=0, help="seed of the starting points")
    p.add_argument("--json", action="store_true", help="one JSON document on stdout")


def _angle(opt, d, key):
    return math.radians(json_number(opt, key, d.get(key, 0.0)))


def read_satellite(path):
    """(Satellite, L1 list or None, points) from a satellite JSON file (see EXAMPLE)."""
    from .satellites import Satellite
    opt = "--satellite"
    doc = read_json(opt, path)
    if not isinstance(doc, dict):
        raise UsageError(opt, f"{path} must hold a JSON object")
    unknown = sorted(k for k in doc if not k.startswith("_") and k not in _SAT_KEYS)
    if unknown:
        raise UsageError(opt, f"unknown entries {unknown} (expected {sorted(_SAT_KEYS)})")
    for key in ("A", "B", "C", "a", "e", "i_deg"):
        if key not in doc:
            raise UsageError(opt, f"entry {key!r} is missing")
    frozen = doc.get("frozen", {})
    if not isinstance(frozen, dict) or any(k not in _FROZEN_KEYS for k in frozen):
        raise UsageError(opt, f"frozen must be an object with entries among {list(_FROZEN_KEYS)}")
    kw = {k: json_number(opt, k, doc[k]) for k in ("A", "B", "C", "a", "e")}
    kw["i"] = math.radians(json_number(opt, "i_deg", doc["i_deg"]))
    for key in ("mass", "mu"):
        if key in doc:
            kw[key] = json_number(opt, key, doc[key], positive=True)
    kw.update(l=_angle(opt, frozen, "l_deg"), g=_angle(opt, frozen, "g_deg"), h=_angle(opt, frozen, "h_deg"),
              l1=_angle(opt, frozen, "l1_deg"))
    try:
        sat = Satellite(name=str(doc.get("name", path)), **kw)
    except InputError as exc:
        raise UsageError(opt, str(exc)) from None
    L1 = doc.get("L1")
    if L1 is not None:
        if not isinstance(L1, list) or not L1:
            raise UsageError(opt, "L1 must be a non-empty list of numbers [kg m^2/s]")
        L1 = [json_number(opt, "L1", v) for v in L1]
    points = []
    for j, pt in enumerate(doc.get("points", [])):
        if not isinstance(pt, dict) or sorted(pt) != sorted(_POINT_KEYS):
            raise UsageError(opt, f"points[{j}] must have exactly the entries {list(_POINT_KEYS)}")
        points.append((json_number(opt, f"points[{j}].L1", pt["L1"]),
                       json_number(opt, f"points[{j}].L2", pt["L2"], positive=True),
                       json_number(opt, f"points[{j}].L3", pt["L3"]),
                       math.radians(json_number(opt, f"points[{j}].l2_deg", pt["l2_deg"])),
                       math.radians(json_number(opt, f"points[{j}].l3_deg", pt["l3_deg"]))))
    return sat, L1, points


def _verdict_dict(v):
    ks = v.ks
    return {"point": dict(zip(("L1", "L2", "L3", "l2", "l3"), v.point)), "residual": v.residual,
            "linear_eigenvalues": v.linear_eigenvalues, "linearly_stable": v.linearly_stable,
            "stable": v.stable, "reason": v.reason, "frequencies": v.frequencies,
            "signs": ks.signs, "beta": ks.beta, "D0": ks.D0, "resonances": ks.resonances,
            "taylor_degree": v.taylor_degree}


def _verdict_word(stable):
    return {True: "STABLE (Kovalev-Savchenko)", False: "UNSTABLE", None: "theorem silent"}[stable]


def _print_verdict(v, label):
    L1, L2, L3, l2, l3 = v.point
    print(f"  {label}: L1 = {L1:.6g}, L2 = {L2:.6g}, L3 = {L3:.6g} kg m^2/s, l2 = {math.degrees(l2):.4f} deg, "
          f"l3 = {math.degrees(l3):.4f} deg; scaled residual {v.residual:.3g}")
    scale = max(abs(z) for z in v.linear_eigenvalues) or 1.0
    clean = [complex(0.0 if abs(z.real) <= 1e-12 * scale else z.real, 0.0 if abs(z.imag) <= 1e-12 * scale else z.imag)
             for z in v.linear_eigenvalues]       # rounding noise (|part| <= 1e-12 max|lambda|) shown as 0
    eig = ", ".join(f"{z.real:.4g}{z.imag:+.4g}i" for z in clean)
    print(f"    linear: {'stable (all eigenvalues imaginary)' if v.linearly_stable else 'unstable'}; "
          f"eigenvalues of J P [rad/s]: {eig}")
    print(f"    verdict: {_verdict_word(v.stable)}: {v.reason} (normaliser units: n = 1)")
    if v.frequencies is not None:
        print(f"    frequencies [rad/s]: {v.frequencies[0]:.9g}, {v.frequencies[1]:.9g}; "
              f"D0 = {plain(v.ks.D0) if v.ks.D0 is not None else 'n/a'}; resonances (k1, k2), |k| <= 4: "
              f"{v.ks.resonances if v.ks.resonances else 'none'}")


def run_verdict(args, progress):
    import numpy as np
    from .equilibria import find_equilibria
    from .satellites import paper_satellite
    from .stability import analyse_point
    if args.satellite is not None:
        sat, L1s, points = read_satellite(args.satellite)
        source = {"satellite": str(args.satellite)}
    else:
        table = 4 if args.table is None else args.table
        sat, L1s, points = paper_satellite(table), None, []
        source = {"table": table}
    n_file_points = len(points)
    for L1, L2, L3, l2, l3 in args.point or ():
        points.append((L1, L2, L3, math.radians(l2), math.radians(l3)))
    In = max(sat.A, sat.B, sat.C) * sat.mean_motion
    if args.L1 is not None:
        L1s = list(args.L1)
    scan = L1s is None
    if scan:
        L1s = [x * In for x in SCAN]
    searches = []
    for j, L1 in enumerate(L1s):
        progress(f"equilibrium search {j + 1}/{len(L1s)}: L1 = {L1:.6g} kg m^2/s ({args.starts} starts)")
        eqs = find_equilibria(sat, L1, n_starts=args.starts, seed=args.seed)
        found = []
        for q in eqs:
            with np.errstate(all="ignore"):
                found.append((q, analyse_point(sat, q.L1, q.L2, q.L3, q.l2, q.l3)))
        searches.append((L1, found))
    analysed = []
    for j, pt in enumerate(points):
        progress(f"point {j + 1}/{len(points)}: Taylor expansion, normal form, verdict")
        try:
            with np.errstate(all="ignore"):
                analysed.append(analyse_point(sat, *pt, require_equilibrium=False))
        except InputError as exc:
            raise UsageError("--satellite" if j < n_file_points else "--point", f"points[{j}]: {exc}") from None
    n_eq = sum(len(f) for _, f in searches)
    theorem = ("the stated model (frozen orbit) has no equilibrium with L2 > 0 for any inertia, orbit and l1 "
               "(registry entry dm:sec7-equilibria); none found is the expected result. Posed in the orbital frame "
               "the problem has equilibria, the regular precessions of a symmetric satellite: python -m runtime "
               "regular-precessions verdict --family cylindrical --alpha C/A --beta r0/omega0")
    if args.json:
        print_json({
            "source": source, "satellite": {"name": sat.name, "A": sat.A, "B": sat.B, "C": sat.C, "a": sat.a,
                                            "e": sat.e, "i": sat.i, "mass": sat.mass, "mu": sat.mu, "l": sat.l,
                                            "g": sat.g, "h": sat.h, "l1": sat.l1, "mean_motion": sat.mean_motion},
            "starts": args.starts, "seed": args.seed,
            "searches": [{"L1": L1, "L1_over_In": L1 / In,
                          "equilibria": [dict(_verdict_dict(v), dL1dt=q.dL1dt) for q, v in found]}
                         for L1, found in searches],
            "equilibria_found": n_eq, "note": theorem,
            "points": [dict(_verdict_dict(v), linear_terms_dropped=True) for v in analysed]})
        return 0
    print(f"de Moraes et al. (2009): {sat.name}")
    print(f"A, B, C = {sat.A:.6g}, {sat.B:.6g}, {sat.C:.6g} kg m^2; a = {sat.a:.9g} m, e = {sat.e:g}, "
          f"i = {math.degrees(sat.i):.6g} deg; n = {sat.mean_motion:.9g} rad/s; frozen l, g, h, l1 = "
          f"{', '.join(f'{math.degrees(x):g}' for x in (sat.l, sat.g, sat.h, sat.l1))} deg")
    print(f"equilibrium search ({args.starts} starts per L1, seed {args.seed})"
          + (f" at L1 / (I n) = {', '.join(f'{x:g}' for x in SCAN)}, I n = {In:.6g} kg m^2/s" if scan else ""))
    for L1, found in searches:
        print(f"  L1 = {L1:.6g} kg m^2/s (L1 / (I n) = {L1 / In:.6g}): {len(found)} equilibria")
        for k, (q, v) in enumerate(found):
            _print_verdict(v, f"equilibrium {k + 1}")
            print(f"    dL1/dt = -dF/dl1 there: {q.dL1dt:.3g} (neglected by the reduction; 0 for A = B)")
    print(f"{n_eq} equilibria in all" + (f": {theorem}" if n_eq == 0 else ""))
    if analysed:
        print("points of the file, linear terms dropped (the paper's Steps II-IV at its printed points):")
        for k, v in enumerate(analysed):
            _print_verdict(v, f"point {k + 1}")
    return 0
